//! Properties the decomposition promises: lossless, deterministic for any
//! rayon pool, invariant under rotation and scale, exact interpolation by every
//! envelope, regularised (never NaN) Kriging on antipodal extrema, and the extrema
//! tie-break. Each test compares against an independent definition or a second run.

mod support;

use empiq_emd::envelope::{Biharmonic, BiharmonicOperator, KrigingLinear, RbfCubic};
use empiq_emd::{
    BiharmonicOptions, Decomposition, Domain, EmdError, EmdOptions, Envelope, EnvelopeKind,
    EnvelopeOptions, LaplacianKind, Signal, SolverChoice, StopReason, StopRule, decompose,
    find_extrema,
};
use empiq_mesh::Vec3;
use proptest::prelude::*;
use support::*;

/// The default biharmonic operator of a mesh's sphere.
fn sphere_operator(mesh: &empiq_mesh::SphereMesh, sphere: &[Vec3]) -> BiharmonicOperator {
    BiharmonicOperator::new(sphere, mesh.triangles(), LaplacianKind::default(), "sphere").unwrap()
}

fn quiet() -> impl FnMut(&empiq_emd::Progress) {
    |_| {}
}

fn run(
    mesh: &empiq_mesh::SphereMesh,
    sphere: &empiq_mesh::SpherePositions,
    x: &[f64],
    o: &EmdOptions,
) -> Decomposition {
    decompose(mesh, sphere, x, o, &mut quiet()).expect("decomposition succeeds")
}

fn lossless_error(d: &Decomposition, x: &[f64]) -> f64 {
    d.reconstruct()
        .iter()
        .zip(x)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    /// Σ IMFs + residual == x to 1e-12·max|x| for random signals of random scale.
    #[test]
    fn decomposition_is_lossless(level in 1u32..=3, seed in any::<u64>(), scale_exp in -6i32..8, offset in -5.0f64..5.0) {
        let mesh = icosphere(level);
        let sphere = empiq_mesh::SpherePositions::new(mesh.positions().to_vec()).unwrap();
        let scale = 10f64.powi(scale_exp);
        let x: Vec<f64> = noise(seed, mesh.vertex_count()).iter().map(|v| scale * (v + offset)).collect();
        let d = run(&mesh, &sphere, &x, &EmdOptions::default());
        let max_abs = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        prop_assert!(lossless_error(&d, &x) <= 1e-12 * max_abs, "error {} vs max {}", lossless_error(&d, &x), max_abs);
        prop_assert!(d.reconstruction_error <= 1e-12 * max_abs);
        prop_assert_eq!(d.imfs.len(), d.imf_count() * mesh.vertex_count());
        prop_assert!(d.imf_count() >= 1);
    }
}

#[test]
fn every_envelope_is_lossless_and_finite() {
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let x = smooth_random_field(&sphere, 7, 0.05);
    for envelope in EnvelopeKind::ALL {
        let o = EmdOptions {
            envelope: envelope.into(),
            stop: StopRule::Fixed(4),
            max_imfs: 6,
            ..Default::default()
        };
        let d = run(&mesh, &sphere, &x, &o);
        assert!(
            d.imfs.iter().chain(&d.residual).all(|v| v.is_finite()),
            "{envelope}"
        );
        assert!(
            lossless_error(&d, &x) <= 1e-12 * 5.0,
            "{envelope}: {}",
            lossless_error(&d, &x)
        );
        assert!(
            d.diagnostics.iter().all(|g| g.sifts >= 1 && g.sifts <= 4),
            "{envelope}"
        );
    }
}

/// Same input, pools of 1 and 2 threads: bit-identical IMFs for every envelope.
#[test]
fn output_is_bit_identical_with_one_or_two_threads() {
    let (mesh, sphere) = bumpy_sphere(4, 0.04);
    let x = Signal::radius(&mesh, None)
        .unwrap()
        .channels
        .remove(0)
        .values;
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    for envelope in EnvelopeKind::ALL {
        let o = EmdOptions {
            envelope: envelope.into(),
            stop: StopRule::Cauchy(0.2),
            max_sifts: 6,
            max_imfs: 4,
            ..Default::default()
        };
        let a = one.install(|| run(&mesh, &sphere, &x, &o));
        let b = two.install(|| run(&mesh, &sphere, &x, &o));
        assert!(a.imf_count() >= 2, "{envelope}");
        let bits = |d: &Decomposition| {
            d.imfs
                .iter()
                .chain(&d.residual)
                .map(|v| v.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(
            bits(&a),
            bits(&b),
            "{envelope} differs between 1 and 2 threads"
        );
        assert_eq!(a.diagnostics, b.diagnostics);
        assert_eq!(
            a.orthogonality_index.to_bits(),
            b.orthogonality_index.to_bits()
        );
    }
}

/// Rotating mesh and sphere together leaves the IMFs unchanged (to 1e-9); scaling the
/// mesh by s scales the radius IMFs by s.
#[test]
fn rotation_and_scale_invariance() {
    let (mesh, sphere) = bumpy_sphere(4, 0.04);
    let rot = rotation();
    let rotated = with_positions(&mesh, mesh.positions().iter().map(|p| rot * p).collect());
    let rotated_sphere =
        empiq_mesh::SpherePositions::new(sphere.iter().map(|p| rot * p).collect()).unwrap();
    let s = 3.0;
    let scaled = with_positions(&mesh, mesh.positions().iter().map(|p| s * p).collect());
    let radius =
        |m: &empiq_mesh::SphereMesh| Signal::radius(m, None).unwrap().channels.remove(0).values;
    for (envelope, domain) in [
        (EnvelopeKind::Biharmonic, Domain::Sphere),
        (EnvelopeKind::Biharmonic, Domain::Surface),
        (EnvelopeKind::RbfCubic, Domain::Sphere),
        (EnvelopeKind::KrigingLinear, Domain::Sphere),
    ] {
        let mut envelope = EnvelopeOptions::from(envelope);
        if let Some(b) = envelope.biharmonic_mut() {
            b.domain = domain;
        }
        let o = EmdOptions {
            envelope,
            stop: StopRule::Fixed(3),
            max_imfs: 3,
            ..Default::default()
        };
        let base = run(&mesh, &sphere, &radius(&mesh), &o);
        let turned = run(&rotated, &rotated_sphere, &radius(&rotated), &o);
        let grown = run(&scaled, &sphere, &radius(&scaled), &o);
        assert_eq!(base.imf_count(), turned.imf_count(), "{envelope} {domain}");
        assert_eq!(base.imf_count(), grown.imf_count(), "{envelope} {domain}");
        let worst_rot = base
            .imfs
            .iter()
            .zip(&turned.imfs)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let worst_scale = base
            .imfs
            .iter()
            .zip(&grown.imfs)
            .map(|(a, b)| (s * a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst_rot <= 1e-9,
            "{envelope} {domain}: rotation changed IMFs by {worst_rot}"
        );
        assert!(
            worst_scale <= 1e-9 * s,
            "{envelope} {domain}: scaling is off by {worst_scale}"
        );
    }
}

/// Every engine reproduces the values at the interpolated vertices.
#[test]
fn every_envelope_interpolates_exactly_at_its_vertices() {
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let n = mesh.vertex_count();
    let ids: Vec<u32> = (0..n as u32)
        .filter(|v| v % 7 == 3 || v % 11 == 0)
        .collect();
    let values: Vec<f64> = noise(99, ids.len()).iter().map(|v| 2.0 + v).collect();
    let op = std::sync::Arc::new(sphere_operator(&mesh, &sphere));
    let mut engines: Vec<(Box<dyn Envelope>, f64)> = vec![
        (Box::new(KrigingLinear::new(&sphere, 10_000, 2)), 1e-9),
        (Box::new(RbfCubic::new(&sphere, 10_000, 2)), 1e-9),
        (Box::new(Biharmonic::new(op, 2)), 0.0),
    ];
    for (engine, tolerance) in &mut engines {
        let mut out = vec![f64::NAN; n];
        let fit = engine.fit(&ids, &values, &mut out).unwrap();
        assert!(!fit.regularised, "{}", engine.kind());
        assert!(out.iter().all(|v| v.is_finite()), "{}", engine.kind());
        for (&v, &z) in ids.iter().zip(&values) {
            assert!(
                (out[v as usize] - z).abs() <= *tolerance * 3.0,
                "{} at {v}: {} vs {z}",
                engine.kind(),
                out[v as usize]
            );
        }
        // Away from the data the envelope is not trivially constant.
        let spread = out.iter().fold(f64::NEG_INFINITY, |m, v| m.max(*v))
            - out.iter().fold(f64::INFINITY, |m, v| m.min(*v));
        assert!(spread > 0.5, "{}", engine.kind());
    }
}

/// The biharmonic engine's two exact paths (refactor with identity rows, cached Green's
/// functions of the pinned operator) give the same envelope, also after the cache is
/// partly reused by a second fit.
#[test]
fn biharmonic_paths_agree() {
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let n = mesh.vertex_count();
    let op = std::sync::Arc::new(sphere_operator(&mesh, &sphere));
    let mut direct = Biharmonic::new(op.clone(), 2).with_few_constraints(0);
    let mut green = Biharmonic::new(op, 2);
    for (round, step) in [(0u32, 23u32), (1, 29)] {
        let ids: Vec<u32> = (0..n as u32)
            .filter(|v| v % step == round)
            .take(30)
            .collect();
        let values: Vec<f64> = noise(u64::from(step), ids.len())
            .iter()
            .map(|v| 1.0 + v)
            .collect();
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        direct.fit(&ids, &values, &mut a).unwrap();
        green.fit(&ids, &values, &mut b).unwrap();
        let worst = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(worst <= 1e-8, "round {round}: paths differ by {worst}");
        for (&v, &z) in ids.iter().zip(&values) {
            assert_eq!(b[v as usize], z);
        }
    }
}

/// A reset engine returns the same bits as a fresh one, whatever it fitted
/// before: an ensemble runs its trials on reset engines (both paths: few
/// constraints, whose cached columns are history, and the refactored system).
#[test]
fn a_reset_biharmonic_engine_fits_the_same_bits_as_a_fresh_one() {
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let n = mesh.vertex_count();
    let op = std::sync::Arc::new(sphere_operator(&mesh, &sphere));
    let fit = |step: u32, count: usize| {
        let ids: Vec<u32> = (0..n as u32).step_by(step as usize).take(count).collect();
        let values: Vec<f64> = noise(u64::from(step), ids.len())
            .iter()
            .map(|v| 1.0 + v)
            .collect();
        (ids, values)
    };
    // Few constraints, then many, each sharing vertices with what came before.
    let history = [fit(26, 25), fit(3, 500)];
    let after = [fit(13, 50), fit(2, 700), fit(26, 20)];
    let mut used = Biharmonic::new(op.clone(), 2);
    let mut out = vec![0.0; n];
    for (ids, values) in &history {
        used.fit(ids, values, &mut out).unwrap();
    }
    assert!(used.reset());
    let mut fresh = Biharmonic::new(op, 2);
    for (ids, values) in &after {
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        used.fit(ids, values, &mut a).unwrap();
        fresh.fit(ids, values, &mut b).unwrap();
        let first_difference = a
            .iter()
            .zip(&b)
            .position(|(x, y)| x.to_bits() != y.to_bits());
        assert_eq!(first_difference, None, "{} constraints", ids.len());
    }
}

/// On an icosphere (centrally symmetric) two antipodal pairs make Kriging singular:
/// the engine detects it, adds a nugget, flags it, and stays finite.
#[test]
fn kriging_on_antipodal_extrema_is_regularised_and_finite() {
    let mesh = icosphere(2);
    let sphere = empiq_mesh::SpherePositions::new(mesh.positions().to_vec()).unwrap();
    let antipode = |v: usize| {
        sphere
            .iter()
            .position(|q| (q + sphere[v]).norm() < 1e-12)
            .unwrap() as u32
    };
    let mut ids = vec![0u32, antipode(0), 5, antipode(5), 17, 40];
    ids.sort_unstable();
    ids.dedup();
    let values = [1.0, 0.2, 0.7, -0.4, 0.9, 0.1];
    let mut kriging = KrigingLinear::new(&sphere, 1000, 2);
    let mut out = vec![0.0; sphere.len()];
    let fit = kriging.fit(&ids, &values[..ids.len()], &mut out).unwrap();
    assert!(fit.regularised && fit.nugget > 0.0);
    assert!(out.iter().all(|v| v.is_finite()));
    assert!(fit.max_interpolation_error.is_finite());

    // The whole decomposition on the icosphere: finite, lossless, flagged.
    let mesh4 = icosphere(4);
    let band = band_signal(mesh4.positions());
    let o = EmdOptions {
        envelope: EnvelopeKind::KrigingLinear.into(),
        stop: StopRule::Fixed(3),
        max_imfs: 3,
        ..Default::default()
    };
    let sphere4 = empiq_mesh::SpherePositions::new(mesh4.positions().to_vec()).unwrap();
    let d = run(&mesh4, &sphere4, &band.signal, &o);
    assert!(d.imfs.iter().all(|v| v.is_finite()));
    assert!(
        d.diagnostics.iter().any(|g| g.regularised),
        "no IMF was flagged as regularised"
    );
}

/// find_extrema agrees with the definition written with tuple ordering, on signals
/// full of plateaus.
#[test]
fn extrema_follow_the_value_index_order_on_plateaus() {
    let mesh = icosphere(3);
    let n = mesh.vertex_count();
    let rings = {
        let mut r = vec![std::collections::BTreeSet::new(); n];
        for t in mesh.triangles() {
            for k in 0..3 {
                r[t[k] as usize].insert(t[(k + 1) % 3] as usize);
                r[t[(k + 1) % 3] as usize].insert(t[k] as usize);
            }
        }
        r
    };
    for seed in 0..5 {
        // Three levels only: large plateaus.
        let h: Vec<f64> = noise(seed, n).iter().map(|v| (v * 1.5).round()).collect();
        let key = |v: usize| (h[v], v);
        let expect_max: Vec<u32> = (0..n)
            .filter(|&v| rings[v].iter().all(|&u| key(v) > key(u)))
            .map(|v| v as u32)
            .collect();
        let expect_min: Vec<u32> = (0..n)
            .filter(|&v| rings[v].iter().all(|&u| key(v) < key(u)))
            .map(|v| v as u32)
            .collect();
        let e = find_extrema(&mesh, &h).unwrap();
        assert_eq!(e.maxima, expect_max);
        assert_eq!(e.minima, expect_min);
        for &v in &e.maxima {
            assert!(
                rings[v as usize]
                    .iter()
                    .all(|&u| !e.maxima.contains(&(u as u32))),
                "adjacent maxima"
            );
        }
    }
    // A constant signal: the top index is a maximum, index 0 a minimum.
    let e = find_extrema(&mesh, &vec![1.0; n]).unwrap();
    assert!(e.maxima.contains(&(n as u32 - 1)) && e.minima.contains(&0));
    // A flat cap keeps its highest-index vertex as a maximum.
    let h: Vec<f64> = mesh.positions().iter().map(|p| p.z.min(0.5)).collect();
    let top = (0..n).filter(|&v| h[v] == 0.5).max().unwrap() as u32;
    assert!(find_extrema(&mesh, &h).unwrap().maxima.contains(&top));
}

#[test]
fn radius_and_xyz_signals_rebuild_the_mesh() {
    let (mesh, _) = bumpy_sphere(3, 0.1);
    let diag = 2.0 * 1.1 * 3f64.sqrt();
    let radius = Signal::radius(&mesh, None).unwrap();
    let back = radius.positions(&[&radius.channels[0].values]).unwrap();
    let worst = back
        .iter()
        .zip(mesh.positions())
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(worst <= 1e-12 * diag, "{worst}");
    // Through a decomposition: Σ IMFs + residual, then positions.
    let d = run(
        &mesh,
        &empiq_mesh::SpherePositions::from_directions(mesh.positions()).unwrap(),
        &radius.channels[0].values,
        &EmdOptions::default(),
    );
    let back = radius.positions(&[&d.reconstruct()]).unwrap();
    let worst = back
        .iter()
        .zip(mesh.positions())
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(worst <= 1e-9 * diag, "{worst}");
    // An explicit centre is honoured.
    let c = Vec3::new(0.1, -0.2, 0.05);
    let r = Signal::radius(&mesh, Some(c)).unwrap();
    assert!((r.channels[0].values[0] - (mesh.positions()[0] - c).norm()).abs() < 1e-15);
    let xyz = Signal::xyz(&mesh);
    let parts: Vec<&[f64]> = xyz.channels.iter().map(|c| c.values.as_slice()).collect();
    assert_eq!(xyz.positions(&parts).unwrap(), mesh.positions());
    assert!(matches!(
        xyz.positions(&parts[..2]),
        Err(EmdError::ChannelCount {
            expected: 3,
            found: 2
        })
    ));
    let values = Signal::values(&mesh, "thickness", vec![1.0; mesh.vertex_count()]).unwrap();
    assert!(matches!(
        values.positions(&[&values.channels[0].values]),
        Err(EmdError::NotGeometric { .. })
    ));
}

/// A constant has plateau extrema (by index) but nothing to extract: no IMF at the
/// rounding level is produced, and the residual is the signal itself.
#[test]
fn a_constant_signal_is_its_own_residual() {
    let mesh = icosphere(3);
    let sphere = empiq_mesh::SpherePositions::new(mesh.positions().to_vec()).unwrap();
    for envelope in EnvelopeKind::ALL {
        let o = EmdOptions {
            envelope: envelope.into(),
            ..Default::default()
        };
        let x = vec![2.5; mesh.vertex_count()];
        let d = run(&mesh, &sphere, &x, &o);
        assert_eq!(d.imf_count(), 0, "{envelope}: {:?}", d.diagnostics);
        assert_eq!(d.residual, x, "{envelope}");
    }
}

/// An envelope that interpolates like the biharmonic one but adds a fixed vertex
/// pattern, a tenth of the data's spread, away from the extrema: an engine that makes
/// extrema of its own, as surface envelopes of a few extrema did on meshes with
/// protrusions.
struct ExtremaMaking {
    inner: Biharmonic,
    pattern: Vec<f64>,
}

impl ExtremaMaking {
    /// The engine over the sphere operator `op` of an `n`-vertex mesh, its pattern
    /// seeded by `seed`.
    fn engine(op: &std::sync::Arc<BiharmonicOperator>, seed: u64, n: usize) -> Box<dyn Envelope> {
        Box::new(Self {
            inner: Biharmonic::new(op.clone(), 2),
            pattern: noise(seed, n),
        })
    }
}

impl Envelope for ExtremaMaking {
    fn kind(&self) -> empiq_emd::EnvelopeKind {
        empiq_emd::EnvelopeKind::Biharmonic
    }

    fn fit(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<empiq_emd::EnvelopeFit, EmdError> {
        let fit = self.inner.fit(vertices, values, out)?;
        let (lo, hi) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &z| {
                (l.min(z), h.max(z))
            });
        let amplitude = 0.1 * (hi - lo);
        let mut constrained = vec![false; out.len()];
        for &v in vertices {
            constrained[v as usize] = true;
        }
        for ((o, p), c) in out.iter_mut().zip(&self.pattern).zip(constrained) {
            if !c {
                *o += amplitude * p;
            }
        }
        Ok(fit)
    }
}

/// IMF extraction stops when the remainder is no coarser than the one the last IMF
/// came from, instead of running to the IMF cap on envelope artefacts; the rule does
/// not cut a decomposition whose remainders do get coarser.
#[test]
fn extraction_stops_when_the_remainder_is_no_coarser() {
    use empiq_emd::Decomposer;
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let n = mesh.vertex_count();
    let x = smooth_random_field(&sphere, 5, 0.05);
    let o = EmdOptions {
        max_imfs: 12,
        ..Default::default()
    };
    let op = std::sync::Arc::new(sphere_operator(&mesh, &sphere));
    let engine = |seed| ExtremaMaking::engine(&op, seed, n);
    let mut decomposer = Decomposer::with_envelopes(&mesh, &o, engine(7), engine(8)).unwrap();
    let d = decomposer.decompose(&x, &mut quiet()).unwrap();
    let remainder_extrema: Vec<usize> = d
        .diagnostics
        .iter()
        .map(|g| g.first_sift.maxima + g.first_sift.minima)
        .collect();
    assert!(
        (1..12).contains(&d.imf_count()),
        "{} IMFs, remainders' extrema {remainder_extrema:?}",
        d.imf_count()
    );
    assert!(
        remainder_extrema.windows(2).all(|w| w[1] < w[0]),
        "{remainder_extrema:?}"
    );
    let last = find_extrema(&mesh, &d.residual).unwrap();
    let residual_extrema = last.maxima.len() + last.minima.len();
    assert!(
        residual_extrema >= *remainder_extrema.last().unwrap()
            && last.maxima.len() >= 2
            && last.minima.len() >= 2,
        "residual {residual_extrema} extrema after {remainder_extrema:?}"
    );
    let max_abs = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(lossless_error(&d, &x) <= 1e-12 * max_abs);

    // The same signal with the plain engine: every remainder is coarser than the last,
    // and extraction ends because the residual runs out of extrema.
    let d = run(&mesh, &sphere, &x, &o);
    let last = find_extrema(&mesh, &d.residual).unwrap();
    assert!(
        last.maxima.len() < 2 || last.minima.len() < 2,
        "{:?}",
        d.diagnostics
    );
}

/// Under `--imf-stop extrema` the same extrema-making engine runs until the remainder
/// has too few extrema or the cap is reached, as in 1-D EMD: more IMFs than the
/// default rule gives.
#[test]
fn the_extrema_rule_extracts_until_the_cap_or_too_few_extrema() {
    use empiq_emd::{Decomposer, ImfStop};
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let n = mesh.vertex_count();
    let x = smooth_random_field(&sphere, 5, 0.05);
    let op = std::sync::Arc::new(sphere_operator(&mesh, &sphere));
    let engine = |seed| ExtremaMaking::engine(&op, seed, n);
    let count = |imf_stop| {
        let o = EmdOptions {
            max_imfs: 6,
            imf_stop,
            ..Default::default()
        };
        let mut decomposer = Decomposer::with_envelopes(&mesh, &o, engine(7), engine(8)).unwrap();
        let d = decomposer.decompose(&x, &mut quiet()).unwrap();
        assert_eq!(d.options.imf_stop, imf_stop);
        let max_abs = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(lossless_error(&d, &x) <= 1e-12 * max_abs);
        let last = find_extrema(&mesh, &d.residual).unwrap();
        (d.imf_count(), last.maxima.len().max(last.minima.len()))
    };
    let (coarser, _) = count(ImfStop::Coarser);
    let (extrema, residual_extrema) = count(ImfStop::Extrema);
    assert!(extrema > coarser, "extrema {extrema}, coarser {coarser}");
    // Under `extrema` only the cap or a remainder of one maximum and one minimum ends it.
    assert!(extrema == 6 || residual_extrema < 2, "{extrema} IMFs");
}

/// `rms-mean:T` is scale-free: the signal times 1000 takes the same sifts, and its
/// IMFs are the first's times 1000 (to rounding), where `rms:T` changes the sifts.
#[test]
fn the_mean_scaled_rms_rule_does_not_depend_on_units() {
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let x = Signal::radius(&mesh, None).unwrap().channels[0]
        .values
        .clone();
    let scaled: Vec<f64> = x.iter().map(|v| v * 1000.0).collect();
    let sifts = |d: &Decomposition| d.diagnostics.iter().map(|g| g.sifts).collect::<Vec<_>>();
    let options = |stop| EmdOptions {
        stop,
        ..Default::default()
    };
    let rule = StopRule::RmsMean(0.001);
    let a = run(&mesh, &sphere, &x, &options(rule));
    let b = run(&mesh, &sphere, &scaled, &options(rule));
    assert!(a.imf_count() >= 1);
    assert_eq!(sifts(&a), sifts(&b));
    let worst = a
        .imfs
        .iter()
        .zip(&b.imfs)
        .map(|(p, q)| (p * 1000.0 - q).abs())
        .fold(0.0f64, f64::max);
    let scale = scaled.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(worst <= 1e-9 * scale, "{worst:e}");
    // The absolute rule in the same units as the scaled mean would be: a different run.
    let mean = x.iter().map(|v| v.abs()).sum::<f64>() / x.len() as f64;
    let absolute = run(
        &mesh,
        &sphere,
        &scaled,
        &options(StopRule::Rms(0.001 * mean)),
    );
    assert_ne!(sifts(&absolute), sifts(&b));
}

#[test]
fn bad_input_is_rejected_with_the_offending_index() {
    let mesh = icosphere(2);
    let sphere = empiq_mesh::SpherePositions::new(mesh.positions().to_vec()).unwrap();
    let n = mesh.vertex_count();
    let o = EmdOptions::default();
    let e = decompose(&mesh, &sphere, &vec![0.0; n - 1], &o, &mut quiet()).unwrap_err();
    assert!(
        matches!(e, EmdError::LengthMismatch { expected, found, .. } if expected == n && found == n - 1)
    );
    let mut x = vec![0.5; n];
    x[17] = f64::NAN;
    let e = decompose(&mesh, &sphere, &x, &o, &mut quiet()).unwrap_err();
    assert!(matches!(e, EmdError::NonFinite { index: 17, .. }), "{e}");
    // A sphere with a zero vector cannot be made, so it never reaches a decomposition.
    let mut bad_sphere = sphere.to_vec();
    bad_sphere[3] = Vec3::zeros();
    let e = empiq_mesh::SpherePositions::from_directions(&bad_sphere).unwrap_err();
    assert_eq!(e, empiq_mesh::SpherePositionsError::Zero { vertex: 3 });
    let tight = EmdOptions {
        envelope: EnvelopeOptions::RbfCubic(empiq_emd::DenseOptions { max_extrema: 3 }),
        ..Default::default()
    };
    let e = decompose(&mesh, &sphere, &noise(1, n), &tight, &mut quiet()).unwrap_err();
    assert!(
        matches!(e, EmdError::TooManyExtrema { limit: 3, .. }),
        "{e}"
    );
}

#[test]
fn stopping_rules_and_caps_are_reported() {
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let x = smooth_random_field(&sphere, 3, 0.1);
    let o = EmdOptions {
        stop: StopRule::Fixed(5),
        max_imfs: 2,
        ..Default::default()
    };
    let d = run(&mesh, &sphere, &x, &o);
    assert_eq!(d.imf_count(), 2);
    assert!(
        d.diagnostics
            .iter()
            .all(|g| g.sifts == 5 && g.stop == StopReason::FixedCount
                || g.stop == StopReason::TooFewExtrema)
    );
    let o = EmdOptions {
        stop: StopRule::Rms(1e-300),
        max_sifts: 3,
        max_imfs: 1,
        ..Default::default()
    };
    let d = run(&mesh, &sphere, &x, &o);
    assert_eq!(d.diagnostics[0].sifts, 3);
    assert_eq!(d.diagnostics[0].stop, StopReason::MaxSifts);
    for stop in [
        "rms-rel:0.05",
        "cauchy:0.2",
        "snumber:2",
        "rilling",
        "rms:0.001",
    ] {
        let o = EmdOptions {
            stop: stop.parse().unwrap(),
            max_sifts: 40,
            ..Default::default()
        };
        let mut calls = 0;
        let d = decompose(&mesh, &sphere, &x, &o, &mut |p| {
            calls += 1;
            assert!(p.imf >= 1 && p.sift >= 1 && p.maxima >= 2 && p.minima >= 2);
        })
        .unwrap();
        let total: u32 = d.diagnostics.iter().map(|g| g.sifts).sum();
        assert_eq!(calls, total as usize, "{stop}");
        assert!(d.diagnostics.iter().all(|g| g.sifts <= 40), "{stop}");
        assert!(
            d.diagnostics
                .iter()
                .any(|g| g.stop == StopReason::Converged),
            "{stop}: {:?}",
            d.diagnostics
        );
        // The last remainder has too few extrema to continue, or is no coarser than
        // the last IMF's (or the IMF cap was hit).
        let last = find_extrema(&mesh, &d.residual).unwrap();
        let first = d.diagnostics.last().unwrap().first_sift;
        assert!(
            last.maxima.len() < 2
                || last.minima.len() < 2
                || last.maxima.len() + last.minima.len() >= first.maxima + first.minima
                || d.imf_count() == o.max_imfs as usize,
            "{stop}"
        );
        assert!(d.orthogonality_index.is_finite());
        let energy: f64 = d.imf(0).iter().map(|v| v * v).sum();
        assert!((d.diagnostics[0].energy - energy).abs() <= 1e-9 * energy);
    }
}

/// Decompositions of a smooth field on a bumpy sphere (`level`) with the direct
/// solver and with `solver`, checked lossless, recorded and repeatable; returns
/// both, max |x| and the largest difference between their IMFs.
fn against_direct(
    level: u32,
    solver: empiq_emd::BiharmonicSolver,
) -> (Decomposition, Decomposition, f64, f64) {
    let (mesh, sphere) = bumpy_sphere(level, 0.05);
    let x = smooth_random_field(&sphere, 11, 0.05);
    let options = |solver| EmdOptions {
        envelope: BiharmonicOptions {
            solver,
            ..Default::default()
        }
        .into(),
        stop: StopRule::Fixed(3),
        max_imfs: 3,
        ..EmdOptions::default()
    };
    let direct = run(
        &mesh,
        &sphere,
        &x,
        &options(empiq_emd::BiharmonicSolver::Direct),
    );
    let other = run(&mesh, &sphere, &x, &options(solver));
    let solver_of = |d: &empiq_emd::Decomposition| d.options.envelope.biharmonic().unwrap().solver;
    assert_eq!(solver_of(&direct), empiq_emd::BiharmonicSolver::Direct);
    assert_eq!(solver_of(&other), solver);
    assert_eq!(direct.imf_count(), other.imf_count());
    let max_abs = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(lossless_error(&other, &x) <= 1e-12 * max_abs);
    let again = run(&mesh, &sphere, &x, &options(solver));
    assert!(
        again
            .imfs
            .iter()
            .zip(&other.imfs)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
    let worst = direct
        .imfs
        .iter()
        .zip(&other.imfs)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    (direct, other, max_abs, worst)
}

/// The iterative solver decomposes like the direct one (same problem, solved to a
/// 1e-10 relative residual), records which solver ran, and is deterministic.
#[test]
fn iterative_and_direct_solvers_agree() {
    let (_, _, max_abs, worst) = against_direct(4, empiq_emd::BiharmonicSolver::Iterative);
    assert!(
        worst <= 1e-6 * max_abs,
        "IMFs differ by {worst:e} (max |x| {max_abs})"
    );
}

/// The coarse solver decomposes losslessly, near the direct one (the same IMF count
/// on this smooth field, IMFs within a few percent of its largest), records itself,
/// and repeats bit for bit.
#[test]
fn the_coarse_solver_is_lossless_and_near_the_direct_one() {
    let (direct, _, _, worst) = against_direct(5, empiq_emd::BiharmonicSolver::Coarse);
    let largest = direct.imfs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(worst > 0.0, "the coarse solver is approximate");
    assert!(
        worst <= 0.05 * largest,
        "IMFs differ by {worst:e} (largest {largest:e})"
    );
}

/// `Auto` takes the direct solver on a small mesh whatever the memory limit; the
/// limit only refuses, naming the solvers that fit, and the prediction is what the
/// symbolic analysis says.
#[test]
fn the_memory_limit_refuses_and_never_changes_the_solver() {
    use empiq_emd::{BiharmonicSolver, Decomposer};
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let choose = |solver, max_memory| {
        let options = EmdOptions {
            envelope: BiharmonicOptions {
                solver,
                max_memory,
                ..Default::default()
            }
            .into(),
            ..EmdOptions::default()
        };
        Decomposer::new(&mesh, &sphere, &options).map(|d| d.solver_choice().unwrap())
    };
    let roomy = choose(BiharmonicSolver::Auto, 1 << 30).unwrap();
    assert_eq!(roomy.solver, BiharmonicSolver::Direct);
    let predicted = roomy.predicted_bytes;
    let op = sphere_operator(&mesh, &sphere);
    // At least the three factors, at most twice everything else on top.
    assert!(predicted >= 3 * 8 * op.factor_nnz() as u64, "{predicted}");
    assert!(
        predicted <= 6 * 8 * op.factor_nnz() as u64 + (1 << 30) / 4,
        "{predicted}"
    );
    assert_eq!(
        choose(BiharmonicSolver::Auto, predicted).unwrap(),
        SolverChoice {
            limit: predicted,
            ..roomy
        }
    );
    for solver in [BiharmonicSolver::Auto, BiharmonicSolver::Direct] {
        match choose(solver, predicted - 1) {
            Err(e @ EmdError::OverMemoryLimit { .. }) => {
                let text = e.to_string();
                assert!(text.contains("the direct biharmonic solver"), "{text}");
                assert!(text.contains("--solver coarse"), "{text}");
            }
            other => panic!("expected OverMemoryLimit, got {other:?}"),
        }
    }
    // The coarse solver triangulates the sphere; asking for it on the surface is
    // refused.
    let on_surface = |solver, max_memory| {
        let options = EmdOptions {
            envelope: BiharmonicOptions {
                solver,
                max_memory,
                domain: empiq_emd::Domain::Surface,
                ..Default::default()
            }
            .into(),
            ..EmdOptions::default()
        };
        Decomposer::new(&mesh, &sphere, &options).map(|d| d.solver_choice().unwrap())
    };
    assert_eq!(
        on_surface(BiharmonicSolver::Auto, 1 << 30).unwrap().solver,
        BiharmonicSolver::Direct
    );
    match on_surface(BiharmonicSolver::Coarse, 1 << 30) {
        Err(e @ EmdError::InvalidOption { name: "solver", .. }) => {
            assert!(e.to_string().contains("domain sphere"), "{e}")
        }
        other => panic!("expected InvalidOption, got {other:?}"),
    }
    let iterative = choose(BiharmonicSolver::Iterative, 1 << 30).unwrap();
    assert_eq!(
        (iterative.solver, iterative.predicted_bytes),
        (
            BiharmonicSolver::Iterative,
            empiq_emd::modelled_bytes(BiharmonicSolver::Iterative, mesh.vertex_count())
        )
    );
    assert!(matches!(
        choose(BiharmonicSolver::Iterative, 1),
        Err(EmdError::OverMemoryLimit { .. })
    ));
}

/// The same decomposition under a tight and a roomy memory limit, and on one and two
/// threads: bit-identical output.
#[test]
fn the_output_does_not_depend_on_the_memory_limit_or_the_threads() {
    let (mesh, sphere) = bumpy_sphere(3, 0.05);
    let x = empiq_emd::Signal::radius(&mesh, None).unwrap().channels[0]
        .values
        .clone();
    let run = |max_memory, threads| {
        let options = EmdOptions::default().with_memory_limit(max_memory);
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| decompose(&mesh, &sphere, &x, &options, &mut |_| {}).unwrap())
    };
    let reference = run(1 << 30, 2);
    assert!(reference.imf_count() >= 1);
    let predicted = empiq_emd::Decomposer::new(&mesh, &sphere, &EmdOptions::default())
        .unwrap()
        .solver_choice()
        .unwrap()
        .predicted_bytes;
    for (limit, threads) in [(predicted, 2), (1 << 30, 1), (predicted, 1)] {
        let other = run(limit, threads);
        assert_eq!(
            other.imfs, reference.imfs,
            "limit {limit}, {threads} threads"
        );
        assert_eq!(other.residual, reference.residual);
    }
}
