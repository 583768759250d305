//! Benchmarks of the default (conformal) parametrisation on the reference
//! meshes david, brain, lion and igea, against the published MATLAB figures of
//! Choi et al.
//!
//! Why it loads files here: the targets for david, brain, lion and igea
//! include loading, so each iteration reads the file with `empiq-io` (a
//! dev-dependency pointing upward), validates it and parametrises it.
//!
//! `conformal_1m` (only with `EMPIQ_BENCH_1M=1`, it takes minutes with
//! criterion's 10 samples) maps turbineblade.ply midpoint-subdivided twice
//! (99,519 -> 398,072 -> 1,592,282 vertices, new vertices at edge midpoints,
//! not projected); the subdivision is set-up, not timed. For its peak memory
//! run the `million` example, which reports VmHWM in a fresh process.
//!
//! Meshes are found at `../shared/data` from the workspace root; missing
//! files are skipped with a notice.

use std::path::PathBuf;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use empiq_mesh::{SphereMesh, shapes};
use empiq_sphere::{ParamOptions, parametrize};

fn data_dir() -> PathBuf {
    empiq_corpus::shared_data_dir().join("genus0")
}

fn load(path: &std::path::Path) -> SphereMesh {
    let soup = empiq_io::read_mesh(path).expect("readable mesh").soup;
    SphereMesh::from_soup(soup).expect("genus-0 mesh")
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("sphere");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10))
        .warm_up_time(Duration::from_secs(1));
    let options = ParamOptions::default();
    for (id, file) in [
        ("conformal_david", "spherical-conformal-map/david.obj"),
        ("conformal_brain", "spherical-conformal-map/brain.obj"),
        ("conformal_lion", "spherical-conformal-map/lion.obj"),
        ("conformal_igea", "common-3d-test-models/igea_triangles.ply"),
    ] {
        let path = data_dir().join(file);
        if !path.exists() {
            eprintln!("skipping {id}: {} not found", path.display());
            continue;
        }
        let report = parametrize(&load(&path), &options).unwrap().report;
        eprintln!(
            "{id}: method {} flips {} mean angle {:.3}° area {:.4}",
            report.method,
            report.quality.flipped_triangles,
            report.quality.mean_angle_distortion_deg,
            report.quality.mean_log_area_ratio
        );
        group.bench_function(id, |b| {
            b.iter(|| parametrize(&load(&path), &options).unwrap())
        });
    }
    let turbine = data_dir().join("vtk-data/turbineblade.ply");
    if std::env::var("EMPIQ_BENCH_1M").as_deref() == Ok("1") && turbine.exists() {
        let soup = empiq_io::read_mesh(&turbine).unwrap().soup;
        let soup = shapes::midpoint_subdivide(&shapes::midpoint_subdivide(&soup));
        let mesh = SphereMesh::from_soup(soup).unwrap();
        eprintln!("conformal_1m: {} vertices", mesh.vertex_count());
        group.measurement_time(Duration::from_secs(60));
        group.bench_function("conformal_1m", |b| {
            b.iter(|| parametrize(&mesh, &options).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
