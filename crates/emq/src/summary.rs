//! The summary of a decomposition that `empiq decompose --json`, `empiq info
//! --json` and the Python package's `info` show: one JSON shape in one place,
//! so the three cannot drift apart (`docs/CLI.md` documents it).

use serde_json::{Value, json};

use crate::{EmqFile, SignalDescriptor};

/// Per IMF, its share of the IMFs' total energy, and the residual's share of
/// the whole signal's energy, in percent. (The residual of a radius signal
/// carries nearly all the energy, so shares among the IMFs are the informative ones.)
pub fn energy_shares(file: &EmqFile, channel: usize) -> (Vec<f64>, f64) {
    let c = &file.channels[channel];
    let residual: f64 = c.residual.iter().map(|r| r * r).sum();
    let imfs: f64 = c.diagnostics.iter().map(|d| d.energy).sum();
    let percent = |part: f64, whole: f64| {
        if whole > 0.0 {
            100.0 * part / whole
        } else {
            0.0
        }
    };
    (
        c.diagnostics
            .iter()
            .map(|d| percent(d.energy, imfs))
            .collect(),
        percent(residual, imfs + residual),
    )
}

/// The summary printed by `decompose --json` and `info FILE.emq --json`.
pub fn summary_json(file: &EmqFile) -> Value {
    let channels: Vec<Value> = (0..file.channels.len())
        .map(|i| {
            let c = &file.channels[i];
            let (shares, residual_share) = energy_shares(file, i);
            let imfs: Vec<Value> = c
                .diagnostics
                .iter()
                .zip(&shares)
                .enumerate()
                .map(|(k, (d, share))| {
                    json!({
                        "sifts": d.sifts,
                        "stop_reason": d.stop.to_string(),
                        "maxima_first_sift": d.first_sift.maxima,
                        "minima_first_sift": d.first_sift.minima,
                        "maxima_last_sift": d.last_sift.maxima,
                        "minima_last_sift": d.last_sift.minima,
                        "rms": d.rms,
                        "energy": d.energy,
                        "energy_share_of_imfs_percent": share,
                        "regularised": d.regularised,
                        // An ensemble's spread across its trials; null for plain EMD.
                        "ensemble_spread": c.ensemble_spread.as_ref().map(|s| s[k]),
                    })
                })
                .collect();
            json!({
                "name": c.name,
                "imf_count": c.imf_count(),
                "imfs": imfs,
                "residual_energy_share_of_signal_percent": residual_share,
                "orthogonality_index": c.orthogonality_index,
                "reconstruction_error": c.reconstruction_error,
                "signal_max_abs": c.signal_max_abs,
                "seconds": c.timings.map(|t| t.total),
                "fallback": c.fallback,
            })
        })
        .collect();
    let signal = match &file.signal {
        SignalDescriptor::Radius { centre, .. } => {
            json!({"kind": "radius", "centre": [centre.x, centre.y, centre.z]})
        }
        SignalDescriptor::Property { name } => json!({"kind": "property", "name": name}),
        other => json!({"kind": other.kind_name()}),
    };
    let o = &file.options;
    let biharmonic = o.envelope.biharmonic();
    json!({
        "vertices": file.vertex_count(),
        "faces": file.face_count(),
        // Null for a mesh without a sphere, which has its topology instead.
        "parametrization": file.param_report.as_ref().map(|r| json!({
            "method": r.method.to_string(),
            "flipped_triangles": r.quality.flipped_triangles,
            "mean_angle_distortion_deg": r.quality.mean_angle_distortion_deg,
            "max_angle_distortion_deg": r.quality.max_angle_distortion_deg,
            "mean_log_area_ratio": r.quality.mean_log_area_ratio,
            "seconds": r.seconds,
        })),
        "topology": file.shape.as_ref().map(|s| json!({
            "components": s.components,
            "boundary_loops": s.boundary_loops.len(),
            "genus": s.genus,
            "unreferenced_vertices": s.unreferenced_vertices,
            "pinched_vertices": s.pinched_vertices,
            "summary": s.to_string(),
        })),
        "signal": signal,
        "channels": channels,
        "options": {
            "envelope": o.envelope.to_string(),
            // The biharmonic envelope's settings; null for the dense ones.
            "domain": biharmonic.map(|b| b.domain.to_string()),
            "laplacian": biharmonic.map(|b| b.laplacian.to_string()),
            "solver": biharmonic.map(|b| b.solver.to_string()),
            "stop": o.stop.to_string(),
            "max_sifts": o.max_sifts,
            "max_imfs": o.max_imfs,
            "imf_stop": o.imf_stop.to_string(),
            "preset": file.preset,
            "ensemble": o.ensemble.map(|e| json!({
                "method": e.method.to_string(),
                "trials": e.trials,
                "noise": e.noise,
                "seed": e.seed,
                "noise_density": e.density.to_string(),
            })),
        },
        "provenance": {
            "tool_version": file.provenance.tool_version,
            "input_file": file.provenance.input_file,
            "mesh_crc32": format!("{:08x}", file.mesh_crc32()),
            "created": file.provenance.created,
        },
    })
}
