//! JSON shapes of the CLI's `--json` output that have no `.emq` counterpart.

use serde::Serialize;

/// `--json` of `empiq param`.
#[derive(Serialize)]
pub struct ParamReportJson {
    pub requested: String,
    pub method: String,
    pub iterations: usize,
    pub seconds: f64,
    pub flipped_triangles: usize,
    pub mean_angle_distortion_deg: f64,
    pub max_angle_distortion_deg: f64,
    pub mean_log_area_ratio: f64,
    pub centroid_distance: f64,
    pub fallback: Option<String>,
    pub collapse_detected: bool,
    pub spread: f64,
}

/// The parametrisation report as JSON.
pub fn param_report(r: &empiq_sphere::ParamReport) -> ParamReportJson {
    let q = &r.quality;
    ParamReportJson {
        requested: r.requested.to_string(),
        method: r.method.to_string(),
        iterations: r.iterations,
        seconds: r.seconds,
        flipped_triangles: q.flipped_triangles,
        mean_angle_distortion_deg: q.mean_angle_distortion_deg,
        max_angle_distortion_deg: q.max_angle_distortion_deg,
        mean_log_area_ratio: q.mean_log_area_ratio,
        centroid_distance: q.centroid_distance,
        fallback: r.diagnostics.fallback.as_ref().map(|f| format!("{f:?}")),
        collapse_detected: r.diagnostics.collapse_detected,
        spread: r.diagnostics.spread,
    }
}
