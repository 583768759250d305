//! One timed conformal map of a ~1M-vertex mesh with its peak memory.
//!
//! Why a separate process: peak memory (VmHWM in /proc/self/status) is a
//! per-process high-water mark, so it is only meaningful in a fresh process.
//!
//! ```text
//! cargo run --release -p xtask --example million -- [MESH] [SUBDIVISIONS] [amd|nd] [SOUTH_FRACTION]
//! ```
//!
//! Default: `../shared/data/genus0/vtk-data/turbineblade.ply` midpoint-subdivided
//! twice (99,519 -> 1,592,274 vertices; new vertices at edge midpoints, not
//! projected). Prints vertices, seconds of the map alone, flips, distortion
//! and VmHWM before and after the map.

use std::path::PathBuf;

use empiq_mesh::{SphereMesh, shapes};
use empiq_sphere::{ConformalOptions, FillOrdering, LinearMapOptions, ParamOptions, parametrize};

fn vm_hwm_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let path = args.next().map(PathBuf::from).unwrap_or_else(|| {
        empiq_corpus::shared_data_dir().join("genus0/vtk-data/turbineblade.ply")
    });
    let subdivisions: usize = args
        .next()
        .map(|s| s.parse().expect("subdivision count"))
        .unwrap_or(2);
    let ordering = match args.next().as_deref() {
        Some("amd") | None => FillOrdering::Amd,
        Some("nd") => FillOrdering::NestedDissection,
        Some(other) => panic!("unknown ordering {other} (amd or nd)"),
    };
    let south_fraction: f64 = args
        .next()
        .map(|s| s.parse().expect("south fraction"))
        .unwrap_or(ConformalOptions::default().south_fraction);
    let mut soup = empiq_io::read_mesh(&path).expect("readable mesh").soup;
    for _ in 0..subdivisions {
        soup = shapes::midpoint_subdivide(&soup);
    }
    let mesh = SphereMesh::from_soup(soup).expect("genus-0 mesh");
    let before = vm_hwm_mib().unwrap_or(f64::NAN);
    let options = ParamOptions::Conformal(ConformalOptions {
        south_fraction,
        linear: LinearMapOptions {
            ordering,
            ..LinearMapOptions::default()
        },
    });
    let map = parametrize(&mesh, &options).expect("parametrisation");
    let after = vm_hwm_mib().unwrap_or(f64::NAN);
    let r = &map.report;
    println!(
        "{} subdivided {subdivisions}x, {ordering:?}: {} vertices, {:.2} s, method {}, flips {}, mean angle {:.3}°, max {:.2}°, area {:.4}, factor values {}, VmHWM before map {before:.0} MiB, after {after:.0} MiB",
        path.display(),
        mesh.vertex_count(),
        r.seconds,
        r.method,
        r.quality.flipped_triangles,
        r.quality.mean_angle_distortion_deg,
        r.quality.max_angle_distortion_deg,
        r.quality.mean_log_area_ratio,
        r.diagnostics.factor_nonzeros
    );
    println!("{r:?}");
}
