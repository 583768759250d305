//! Noise-assisted decompositions: CEEMDAN and EEMD against plain EMD on a
//! mode-mixing signal, CEEMDAN's exact completeness, and bit-identical results
//! for a seed on one and two threads, and CEEMDAN's noise decomposed once for
//! all the signals of a decomposer.

use empiq_emd::{
    Decomposer, Decomposition, EmdOptions, EnsembleMethod, EnsembleOptions, NoiseDensity, decompose,
};
use empiq_mesh::{SphereMesh, SpherePositions};
use empiq_testkit::{geodesic_sphere, icosphere, mixing_score, mixing_signal};

fn sphere_of(mesh: &SphereMesh) -> SpherePositions {
    SpherePositions::new(mesh.positions().to_vec()).unwrap()
}

fn ensemble(method: EnsembleMethod, trials: u32, seed: u64) -> EmdOptions {
    with_noise(method, trials, seed, 0.1)
}

fn with_noise(method: EnsembleMethod, trials: u32, seed: u64, noise: f64) -> EmdOptions {
    EmdOptions {
        ensemble: Some(EnsembleOptions {
            method,
            trials,
            noise,
            seed,
            density: NoiseDensity::Vertex,
        }),
        ..EmdOptions::default()
    }
}

fn run(mesh: &SphereMesh, x: &[f64], options: &EmdOptions) -> Decomposition {
    decompose(mesh, &sphere_of(mesh), x, options, &mut |_| {}).unwrap()
}

/// The IMFs' and the residual's bits, for comparing decompositions exactly.
fn bits(d: &Decomposition) -> Vec<u64> {
    d.imfs
        .iter()
        .chain(&d.residual)
        .map(|v| v.to_bits())
        .collect()
}

fn first(d: &Decomposition) -> Option<&[f64]> {
    (d.imf_count() > 0).then(|| d.imf(0))
}

/// A fine band on one hemisphere over a coarse band everywhere (20,252
/// vertices): plain EMD puts the coarse band into IMF 1 where the fine one is
/// absent (correlation 0.25, 93% of IMF 1's energy on the empty hemisphere);
/// CEEMDAN with 10 trials and noise 0.05 keeps the band in IMF 1 (correlation
/// 0.974–0.975, 0.01% of its energy on the empty hemisphere, 0.844–0.851 of the
/// band's amplitude on seeds 1–3; docs/EMD.md, "Ensembles").
#[test]
fn ceemdan_keeps_a_one_sided_band_in_imf_1_where_plain_emd_mixes_modes() {
    let mesh = geodesic_sphere(45);
    let signal = mixing_signal(mesh.positions());
    let plain = run(&mesh, &signal.signal, &EmdOptions::default());
    let (plain_corr, plain_leak, _) = mixing_score(first(&plain), &signal);
    assert!(
        plain_corr < 0.5 && plain_leak > 0.5,
        "{plain_corr} {plain_leak}"
    );
    for seed in [1, 2, 3] {
        let d = run(
            &mesh,
            &signal.signal,
            &with_noise(EnsembleMethod::Ceemdan, 10, seed, 0.05),
        );
        let (corr, leak, amplitude) = mixing_score(first(&d), &signal);
        assert!(
            corr >= plain_corr + 0.3,
            "seed {seed}: {corr} vs {plain_corr}"
        );
        assert!(
            leak < 0.1 * plain_leak,
            "seed {seed}: {leak} vs {plain_leak}"
        );
        assert!((amplitude - 1.0).abs() <= 0.25, "seed {seed}: {amplitude}");
        // Exactly complete, and the spread is reported for every IMF.
        let max_abs = signal.signal.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            d.reconstruction_error <= 1e-12 * max_abs,
            "{}",
            d.reconstruction_error
        );
        let spread = &d.ensemble.as_ref().unwrap().spread;
        assert_eq!(spread.len(), d.imf_count());
        assert!(spread.iter().all(|s| s.is_finite() && *s >= 0.0));
    }
}

/// EEMD's IMFs and residual are means over the trials, so they rebuild the
/// signal only up to the mean noise left in them: the error is measured and
/// reported, never forced to zero, and it shrinks with more trials.
#[test]
fn eemd_reports_its_completeness_error_and_it_shrinks_with_the_trials() {
    let mesh = icosphere(4);
    let signal = mixing_signal(mesh.positions());
    let error = |trials| {
        let d = run(
            &mesh,
            &signal.signal,
            &ensemble(EnsembleMethod::Eemd, trials, 5),
        );
        let rebuilt = d.reconstruct();
        let measured = rebuilt
            .iter()
            .zip(&signal.signal)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f64, f64::max);
        assert_eq!(d.reconstruction_error, measured);
        measured
    };
    let (few, many) = (error(2), error(16));
    assert!(few > 1e-6, "{few}");
    assert!(many < few, "{many} vs {few}");
}

/// The same seed gives the same bits on one and two threads, and another
/// seed gives another decomposition; per-area noise differs from per-vertex.
#[test]
fn an_ensemble_is_bit_identical_for_a_seed_on_any_number_of_threads() {
    let mesh = icosphere(4);
    let signal = mixing_signal(mesh.positions());
    for method in [EnsembleMethod::Ceemdan, EnsembleMethod::Eemd] {
        let options = ensemble(method, 5, 11);
        let on = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| run(&mesh, &signal.signal, &options))
        };
        let (one, two) = (on(1), on(2));
        assert_eq!(bits(&one), bits(&two), "{method}");
        assert_eq!(bits(&one), bits(&on(2)), "{method}: a second run");
        let other = run(&mesh, &signal.signal, &ensemble(method, 5, 12));
        assert_ne!(bits(&one), bits(&other), "{method}");
        let mut area = options.clone();
        area.ensemble.as_mut().unwrap().density = NoiseDensity::Area;
        assert_ne!(
            bits(&one),
            bits(&run(&mesh, &signal.signal, &area)),
            "{method}"
        );
    }
}

/// CEEMDAN's noise modes depend on the mesh, the options and the seed only, so
/// one decomposer decomposes them for its first signal and reuses them for the
/// next (the channels of an xyz signal): the second signal reports no noise
/// decompositions, and its result is the same bits as on a decomposer of its own.
#[test]
fn ceemdan_decomposes_its_noise_once_for_every_signal_of_a_decomposer() {
    let mesh = icosphere(4);
    let sphere = sphere_of(&mesh);
    let first_signal = mixing_signal(mesh.positions()).signal;
    let second_signal: Vec<f64> = first_signal
        .iter()
        .zip(mesh.positions())
        .map(|(x, p)| p.z - 2.0 * x)
        .collect();
    let options = ensemble(EnsembleMethod::Ceemdan, 4, 3);
    // The stages (0: the noise's own decompositions) for which trials finished.
    let decompose_with = |d: &mut Decomposer, x: &[f64]| {
        let mut stages = Vec::new();
        let result = d
            .decompose(x, &mut |p| {
                if p.trials_done > 0 {
                    stages.push(p.imf);
                }
            })
            .unwrap();
        (result, stages)
    };
    let mut shared = Decomposer::new(&mesh, &sphere, &options).unwrap();
    let (_, stages) = decompose_with(&mut shared, &first_signal);
    assert!(stages.contains(&0), "the first signal decomposes the noise");
    let (reused, stages) = decompose_with(&mut shared, &second_signal);
    assert!(
        !stages.contains(&0) && !stages.is_empty(),
        "the second signal reuses the noise modes: {stages:?}"
    );
    let mut own = Decomposer::new(&mesh, &sphere, &options).unwrap();
    let (alone, stages) = decompose_with(&mut own, &second_signal);
    assert!(stages.contains(&0));
    assert!(reused.imf_count() >= 2);
    assert_eq!(bits(&reused), bits(&alone));
}

#[test]
fn ensemble_options_parse_and_refuse_bad_values() {
    let e: EnsembleOptions = "ceemdan:50:0.2".parse().unwrap();
    assert_eq!(
        (e.method, e.trials, e.noise),
        (EnsembleMethod::Ceemdan, 50, 0.2)
    );
    assert_eq!(e.to_string(), "ceemdan:50:0.2");
    for bad in [
        "ceemdan",
        "emd:5:0.1",
        "eemd:0:0.1",
        "eemd:5:-1",
        "eemd:5:nan",
        "eemd:x:0.1",
    ] {
        let error = bad.parse::<EnsembleOptions>().unwrap_err();
        assert!(!error.detail.is_empty(), "{bad}");
    }
}
