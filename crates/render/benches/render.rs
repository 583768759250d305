//! How long one figure panel takes: the `empiq render` budget is 0.3 s for a
//! 1024 x 1024 panel of a 50k-vertex mesh on a 2-core machine.
//!
//! The mesh is procedural (a frequency-71 geodesic sphere, 50,412 vertices and
//! 100,820 triangles, with a bumpy radius) so the bench needs no data files.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use empiq_render::{Colouring, Panel, RenderOptions, render_panel};

#[path = "../tests/support/mod.rs"]
mod support;

fn render(c: &mut Criterion) {
    let (unit, triangles) = support::geodesic_sphere(71);
    let positions = empiq_testkit::radially_bumped(&unit, 0.15);
    let imf: Vec<f64> = positions
        .iter()
        .map(|p| 2e-3 * (9.0 * p.x).sin() * (7.0 * p.z).cos())
        .collect();
    let colouring = Colouring::diverging(&imf, None).expect("the field varies");
    let panel = Panel::new(
        &positions,
        &triangles,
        colouring,
        "IMF 3, 412 extrema, 4.1% energy",
    );
    let options = RenderOptions::default();

    let mut group = c.benchmark_group("render");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(8));
    group.bench_function("panel_1024_50k", |b| {
        b.iter(|| render_panel(black_box(&panel), 1024, 1024, &options).expect("renders"))
    });
    group.finish();
}

criterion_group!(benches, render);
criterion_main!(benches);
