//! Decomposition without a parameter sphere: a torus, an open patch, several
//! components and unused vertices, on the surface domain (docs/EMD.md,
//! "Meshes that are not closed genus 0").

use empiq_emd::{Domain, EmdError, EmdOptions, EnvelopeKind, SurfaceDecomposer};
use empiq_mesh::{SurfaceMesh, TriangleSoup, Vec3};
use empiq_testkit::{band_signal, correlation, cut, icosphere, jittered_torus, near_boundary, rms};

/// The default options with the envelopes fitted on the surface.
fn on_surface() -> EmdOptions {
    let mut options = EmdOptions::default();
    options.envelope.biharmonic_mut().unwrap().domain = Domain::Surface;
    options
}

/// RMS 1 over the vertices.
fn unit_rms(v: Vec<f64>) -> Vec<f64> {
    let r = rms(&v);
    v.into_iter().map(|x| x / r).collect()
}

/// The torus's two bands: a fine Fourier mode (16 around, 12 across) at 0.05
/// and a coarse one (2 around, 1 across) at 0.2, over 1.
fn torus_bands(angles: &[(f64, f64)]) -> (Vec<f64>, Vec<f64>) {
    let fine = unit_rms(
        angles
            .iter()
            .map(|&(u, v)| (16.0 * u).cos() * (12.0 * v).cos())
            .collect(),
    );
    let coarse = unit_rms(
        angles
            .iter()
            .map(|&(u, v)| (2.0 * u + 0.3).cos() * (v + 0.5).cos())
            .collect(),
    );
    let fine: Vec<f64> = fine.iter().map(|f| 0.05 * f).collect();
    let signal = fine
        .iter()
        .zip(&coarse)
        .map(|(f, c)| 1.0 + f + 0.2 * c)
        .collect();
    (signal, fine)
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

#[test]
fn a_torus_separates_its_fine_mode_into_imf_1() {
    let (mesh, angles) = jittered_torus(200, 100, 0.4, 7);
    assert_eq!(mesh.shape().genus, Some(1));
    let (x, fine) = torus_bands(&angles);
    let d = SurfaceDecomposer::new(&mesh, &on_surface())
        .unwrap()
        .decompose(&x, &mut |_| {})
        .unwrap();
    let score = correlation(d.imf(0), &fine);
    println!(
        "torus {} vertices: IMF 1 correlation with the fine mode {score:.4}, {} IMFs, {:?}",
        mesh.vertex_count(),
        d.imf_count(),
        d.options.envelope
    );
    assert!(score >= 0.95, "IMF 1 correlation {score}");
    assert!(d.reconstruction_error <= 1e-12 * max_abs(&x));
}

#[test]
fn an_open_hemisphere_separates_its_bands_and_names_the_boundary_error() {
    let sphere = icosphere(6);
    let (patch, _) = cut(&sphere, |p| p.z > 0.0);
    assert_eq!(patch.shape().boundary_loops.len(), 1);
    let band = band_signal(patch.positions());
    let d = SurfaceDecomposer::new(&patch, &on_surface())
        .unwrap()
        .decompose(&band.signal, &mut |_| {})
        .unwrap();
    let score = correlation(d.imf(0), &band.fine);
    // The error of IMF 1 against the fine band near the boundary and inside.
    let near = near_boundary(&patch, 3);
    let error = |inside: bool| {
        let e: Vec<f64> = (0..patch.vertex_count())
            .filter(|&v| near[v] != inside)
            .map(|v| d.imf(0)[v] - band.fine[v])
            .collect();
        rms(&e) / rms(&band.fine)
    };
    let (boundary, interior) = (error(false), error(true));
    println!(
        "hemisphere {} vertices: IMF 1 correlation {score:.4}; relative RMS error of IMF 1 \
         within 3 rings of the boundary {boundary:.4}, elsewhere {interior:.4}",
        patch.vertex_count()
    );
    assert!(score >= 0.93, "IMF 1 correlation {score}");
    assert!(d.reconstruction_error <= 1e-12 * max_abs(&band.signal));
}

/// The torus, a lone triangle far away and an unused vertex, in one mesh.
fn pieces() -> (SurfaceMesh, usize, Vec<f64>) {
    let (torus, angles) = jittered_torus(60, 30, 0.3, 3);
    let mut soup = torus.to_soup();
    let n = soup.positions.len() as u32;
    soup.positions.push(Vec3::new(9.0, 9.0, 9.0)); // used by no face
    soup.positions.extend([
        Vec3::new(5.0, 0.0, 0.0),
        Vec3::new(6.0, 0.0, 0.0),
        Vec3::new(5.0, 1.0, 0.0),
    ]);
    soup.triangles.push([n + 1, n + 2, n + 3]);
    let (mut x, _) = torus_bands(&angles);
    x.extend([7.0, 2.0, 3.0, 4.0]);
    let mesh = SurfaceMesh::from_soup(TriangleSoup::new(soup.positions, soup.triangles)).unwrap();
    (mesh, n as usize, x)
}

#[test]
fn each_component_sifts_on_its_own_and_unused_vertices_pass_through() {
    let (mesh, torus_vertices, x) = pieces();
    let mut decomposer = SurfaceDecomposer::new(&mesh, &on_surface()).unwrap();
    assert_eq!(decomposer.piece_count(), 2);
    let d = decomposer.decompose(&x, &mut |_| {}).unwrap();
    assert!(d.imf_count() >= 1);
    // The torus alone gives the same IMFs on its vertices, bit for bit.
    let (torus, angles) = jittered_torus(60, 30, 0.3, 3);
    let alone = SurfaceDecomposer::new(&torus, &on_surface())
        .unwrap()
        .decompose(&torus_bands(&angles).0, &mut |_| {})
        .unwrap();
    assert_eq!(alone.imf_count(), d.imf_count());
    for k in 0..d.imf_count() {
        let whole = &d.imf(k)[..torus_vertices];
        assert!(
            whole
                .iter()
                .zip(alone.imf(k))
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
        // The triangle has one maximum and one minimum: it sifts nothing.
        assert!(d.imf(k)[torus_vertices..].iter().all(|&c| c == 0.0));
    }
    assert_eq!(&d.residual[torus_vertices..], &x[torus_vertices..]);
    assert!(d.reconstruction_error <= 1e-12 * max_abs(&x));
}

#[test]
fn without_a_sphere_only_the_surface_biharmonic_envelope_runs() {
    let (torus, _) = jittered_torus(20, 10, 0.0, 1);
    let sphere_domain = EmdOptions::default();
    let e = SurfaceDecomposer::new(&torus, &sphere_domain)
        .err()
        .expect("domain sphere needs a sphere");
    assert!(
        matches!(e, EmdError::InvalidOption { name: "domain", .. }),
        "{e}"
    );
    let kriging = EmdOptions {
        envelope: EnvelopeKind::KrigingLinear.into(),
        ..EmdOptions::default()
    };
    let e = SurfaceDecomposer::new(&torus, &kriging)
        .err()
        .expect("kriging needs a sphere");
    assert!(e.to_string().contains("parameter sphere"), "{e}");
}

#[test]
fn surface_decompositions_are_the_same_on_one_and_two_threads() {
    let (mesh, _, x) = pieces();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                SurfaceDecomposer::new(&mesh, &on_surface())
                    .unwrap()
                    .decompose(&x, &mut |_| {})
                    .unwrap()
            })
    };
    let (one, two) = (run(1), run(2));
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&one.imfs), bits(&two.imfs));
    assert_eq!(bits(&one.residual), bits(&two.residual));
}
