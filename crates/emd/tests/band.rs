//! The band-separation test for the default envelope and stopping rule:
//! on a level-5 icosphere, x = 1 + 0.05·Y24^12 + 0.2·Y5^2 (each band at RMS 1 on the
//! vertices); IMF 1 must correlate ≥ 0.95 with the Y24 band and hold its RMS to 25%.

mod support;

use empiq_emd::{EmdOptions, decompose};
use support::*;

#[test]
fn legendre_recurrence_matches_closed_forms() {
    for &x in &[-0.9, -0.3, 0.0, 0.4, 0.77] {
        let s: f64 = 1.0 - x * x;
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12 * (1.0 + b.abs());
        assert!(close(legendre(2, 0, x), 0.5 * (3.0 * x * x - 1.0)));
        assert!(close(legendre(2, 1, x), -3.0 * x * s.sqrt()));
        assert!(close(legendre(2, 2, x), 3.0 * s));
        assert!(close(
            legendre(3, 1, x),
            -1.5 * (5.0 * x * x - 1.0) * s.sqrt()
        ));
        assert!(close(legendre(4, 4, x), 105.0 * s * s));
    }
}

#[test]
fn harmonics_of_different_degree_are_orthogonal_on_the_icosphere() {
    let mesh = icosphere(5);
    let y24 = normalised_band(mesh.positions(), |p| real_harmonic(24, 12, p));
    let y5 = normalised_band(mesh.positions(), |p| real_harmonic(5, 2, p));
    assert!(correlation(&y24, &y5).abs() < 0.02);
}

#[test]
fn default_options_separate_the_fine_band() {
    let mesh = icosphere(5);
    assert_eq!(mesh.vertex_count(), 10_242);
    let sphere = empiq_mesh::SpherePositions::new(mesh.positions().to_vec()).unwrap();
    let band = band_signal(&sphere);
    let d = decompose(
        &mesh,
        &sphere,
        &band.signal,
        &EmdOptions::default(),
        &mut |_| {},
    )
    .unwrap();
    let (corr, amplitude) = band_score(&d, &band.fine);
    assert!(corr >= 0.95, "IMF 1 correlates {corr:.3} with the Y24 band");
    assert!(
        (0.75..=1.25).contains(&amplitude),
        "IMF 1 holds {amplitude:.3} of the band's RMS"
    );
}
