//! Benchmarks of the decomposition (group "emd"), release profile, on a 10,242-vertex bumpy,
//! sheared, rippled icosphere (`support::detailed_sphere(5, 0.05)`): a proxy for the
//! david mesh (10,671 vertices) of similar size whose radius has about as many
//! extrema at the first sift (73 maxima, 78 minima; david: 78 maxima). The real david
//! run is wired up by the CLI benchmarks.
//! * `default_10k`: the default options (envelope, stop rule) to the residual;
//! * `paper_kriging_fixed10_imfs11_10k`: the paper-faithful work, kriging-linear,
//!   fixed:10, at most 11 IMFs (target: ≤ 0.37 s for david).

#[path = "../tests/support/mod.rs"]
mod support;

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use empiq_emd::{EmdOptions, EnvelopeKind, Signal, StopRule, decompose};

fn emd(c: &mut Criterion) {
    let (mesh, sphere) = support::detailed_sphere(5, 0.05);
    let radius = Signal::radius(&mesh, None)
        .unwrap()
        .channels
        .remove(0)
        .values;
    let mut group = c.benchmark_group("emd");
    group.sample_size(10);
    let default = EmdOptions::default();
    group.bench_function("default_10k", |b| {
        b.iter(|| decompose(&mesh, &sphere, black_box(&radius), &default, &mut |_| {}).unwrap())
    });
    let paper = EmdOptions {
        envelope: EnvelopeKind::KrigingLinear.into(),
        stop: StopRule::Fixed(10),
        max_imfs: 11,
        ..Default::default()
    };
    group.bench_function("paper_kriging_fixed10_imfs11_10k", |b| {
        b.iter(|| decompose(&mesh, &sphere, black_box(&radius), &paper, &mut |_| {}).unwrap())
    });
    group.finish();
}

criterion_group!(benches, emd);
criterion_main!(benches);
