//! End-to-end tests of every method on procedural meshes: the required
//! properties (icosphere onto itself, no flips, determinism, honest errors).

use empiq_mesh::{SphereMesh, TriangleSoup, Vec3, shapes};

use crate::test_shapes::{bumpy, deformed, dumbbell, ellipsoid, horseshoe};
use crate::{
    ConformalOptions, Method, ParamError, ParamOptions, RelaxOptions, RelaxStart,
    SphericalParametrizer, Sweep, evaluate, parametrize,
};

fn icosphere_mesh(level: u32) -> SphereMesh {
    SphereMesh::from_soup(shapes::icosphere(level)).unwrap()
}

/// Best rotation (Kabsch) taking `from` onto `to`; returns the max residual.
fn residual_after_best_rotation(from: &[Vec3], to: &[Vec3]) -> f64 {
    let mut h = nalgebra::Matrix3::zeros();
    for (a, b) in from.iter().zip(to) {
        h += a * b.transpose();
    }
    let svd = h.svd(true, true);
    let (u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
    let mut d = nalgebra::Matrix3::identity();
    if (v_t.transpose() * u.transpose()).determinant() < 0.0 {
        d[(2, 2)] = -1.0;
    }
    let r = v_t.transpose() * d * u.transpose();
    from.iter()
        .zip(to)
        .map(|(a, b)| (r * a - b).norm())
        .fold(0.0, f64::max)
}

#[test]
fn conformal_maps_icosphere_onto_itself_up_to_rotation() {
    // Level 3 (642 vertices) gives about 0.2° mean: the discretisation error
    // of the two cotangent solves, largest at the seam of the south-pole step
    // (whose fixed cap is only 32 vertices there).
    for level in [4, 5] {
        let mesh = icosphere_mesh(level);
        let map = crate::parametrize_solving(&mesh, &ParamOptions::default()).unwrap();
        let q = &map.report.quality;
        assert_eq!(map.report.method, Method::Conformal, "{:?}", map.report);
        assert_eq!(q.flipped_triangles, 0);
        assert!(q.mean_angle_distortion_deg < 0.1, "level {level}: {q:?}");
        assert!(q.max_angle_distortion_deg < 1.5, "level {level}: {q:?}");
        assert!(q.centroid_distance < 1e-8, "{q:?}");
        let residual = residual_after_best_rotation(mesh.positions(), &map.positions);
        assert!(
            residual < 5e-3,
            "level {level}: residual after rotation {residual}"
        );
        assert!(map.positions.iter().all(|p| (p.norm() - 1.0).abs() < 1e-12));
    }
}

#[test]
fn a_mesh_on_a_sphere_is_its_own_conformal_map() {
    // An icosphere of radius 2 about (1, -2, 3): scaled onto the unit sphere,
    // unchanged otherwise, with nothing solved.
    let mut soup = shapes::icosphere(4);
    let centre = Vec3::new(1.0, -2.0, 3.0);
    let unit: Vec<Vec3> = soup.positions.iter().map(|p| p.normalize()).collect();
    for (p, u) in soup.positions.iter_mut().zip(&unit) {
        *p = centre + 2.0 * u;
    }
    let mesh = SphereMesh::from_soup(soup).unwrap();
    let map = parametrize(&mesh, &ParamOptions::default()).unwrap();
    let r = &map.report;
    assert!(r.diagnostics.on_sphere, "{r:?}");
    assert_eq!((r.method, r.iterations), (Method::Conformal, 0));
    assert_eq!(r.quality.flipped_triangles, 0);
    let moved = map
        .positions
        .iter()
        .zip(&unit)
        .map(|(p, u)| (p - u).norm())
        .fold(0.0, f64::max);
    assert!(moved < 1e-12, "moved by {moved}");
    // A mesh off the sphere by more than the tolerance is solved as before.
    let bumped = deformed(4, |p| p * (1.0 + 1e-4 * p.x));
    let map = parametrize(&bumped, &ParamOptions::default()).unwrap();
    assert!(!map.report.diagnostics.on_sphere);
    assert!(map.report.iterations > 0, "{:?}", map.report);
}

#[test]
fn conformal_and_tutte_have_no_flips_on_procedural_shapes() {
    let meshes = [
        ("icosphere", icosphere_mesh(4)),
        ("bumpy", bumpy(4)),
        ("ellipsoid", ellipsoid(4)),
        ("dumbbell", dumbbell(4)),
        (
            "planet",
            SphereMesh::from_soup(shapes::planet(4, 7)).unwrap(),
        ),
    ];
    for (name, mesh) in &meshes {
        for method in [Method::Conformal, Method::Tutte] {
            let map = crate::parametrize_solving(mesh, &ParamOptions::with_method(method).unwrap())
                .unwrap();
            let r = &map.report;
            assert_eq!(r.quality.flipped_triangles, 0, "{name} {method}: {r:?}");
            assert!(r.quality.centroid_distance < 1e-6, "{name} {method}: {r:?}");
            assert_eq!(r.diagnostics.planar_folds, 0, "{name} {method}");
            if method == Method::Conformal {
                assert_eq!(r.method, Method::Conformal, "{name} fell back: {r:?}");
                assert!(
                    r.diagnostics.south_fixed_vertices.is_some(),
                    "{name}: {r:?}"
                );
            }
        }
    }
}

#[test]
fn conformal_is_more_conformal_than_tutte() {
    let mesh = bumpy(4);
    let conformal = parametrize(&mesh, &ParamOptions::default())
        .unwrap()
        .report
        .quality;
    let tutte = parametrize(&mesh, &ParamOptions::with_method(Method::Tutte).unwrap())
        .unwrap()
        .report
        .quality;
    assert!(
        conformal.mean_angle_distortion_deg < 0.5 * tutte.mean_angle_distortion_deg,
        "{conformal:?} vs {tutte:?}"
    );
}

#[test]
fn south_pole_step_reduces_distortion() {
    // With every vertex fixed the Beltrami step changes nothing: that is the
    // uncorrected north-step map, which must be worse.
    let mesh = ellipsoid(4);
    let corrected = parametrize(&mesh, &ParamOptions::default())
        .unwrap()
        .report
        .quality;
    let uncorrected = parametrize(
        &mesh,
        &ParamOptions::Conformal(ConformalOptions {
            south_fraction: 1.0,
            ..ConformalOptions::default()
        }),
    )
    .unwrap()
    .report
    .quality;
    assert!(
        corrected.mean_angle_distortion_deg < uncorrected.mean_angle_distortion_deg,
        "{corrected:?} vs {uncorrected:?}"
    );
}

#[test]
fn results_are_bit_identical_across_thread_counts() {
    let mesh = bumpy(3);
    for options in [
        ParamOptions::default(),
        ParamOptions::with_method(Method::Tutte).unwrap(),
        ParamOptions::Relax(RelaxOptions {
            sweep: Sweep::Jacobi,
            max_iters: 200,
            ..RelaxOptions::default()
        }),
        ParamOptions::with_method(Method::Relax).unwrap(),
        ParamOptions::Relax(RelaxOptions {
            start: RelaxStart::Multilevel,
            max_iters: 200,
            ..RelaxOptions::default()
        }),
    ] {
        let run = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| parametrize(&mesh, &options).unwrap().positions)
        };
        let (one, two) = (run(1), run(2));
        let same = one.iter().zip(two.iter()).all(|(a, b)| {
            a.iter()
                .zip(b.iter())
                .all(|(x, y)| x.to_bits() == y.to_bits())
        });
        assert!(
            same,
            "{:?} differs between 1 and 2 threads",
            options.method()
        );
    }
}

#[test]
fn relax_converges_on_a_convex_shape_without_flips() {
    let mesh = ellipsoid(3);
    for sweep in [Sweep::GaussSeidel, Sweep::Jacobi] {
        let options = ParamOptions::Relax(RelaxOptions {
            sweep,
            max_iters: 5000,
            tolerance: 1e-6,
            ..RelaxOptions::default()
        });
        let map = parametrize(&mesh, &options).unwrap();
        let r = &map.report;
        assert!(r.diagnostics.converged, "{sweep:?}: {r:?}");
        assert_eq!(r.quality.flipped_triangles, 0, "{sweep:?}: {r:?}");
        assert!(r.iterations > 1 && r.iterations < 5000);
        assert!(!r.diagnostics.collapse_detected, "{sweep:?}: {r:?}");
        assert!(r.diagnostics.spread > 0.05, "{sweep:?}: {r:?}");
        assert!(map.positions.iter().all(|p| (p.norm() - 1.0).abs() < 1e-12));
    }
}

/// The horseshoe folds under the relaxation from the central projection (a
/// few sweeps leave flips); the default start ends fold-free.
#[test]
fn relax_with_default_options_ends_fold_free_where_the_central_start_folds() {
    let mesh = horseshoe(4);
    let central = ParamOptions::Relax(RelaxOptions {
        start: RelaxStart::Central,
        max_iters: 20,
        ..RelaxOptions::default()
    });
    let folded = parametrize(&mesh, &central).unwrap().report;
    assert!(folded.quality.flipped_triangles > 0, "{folded:?}");
    assert!(!folded.diagnostics.converged, "{folded:?}");
    let r = parametrize(&mesh, &ParamOptions::with_method(Method::Relax).unwrap())
        .unwrap()
        .report;
    assert_eq!(r.quality.flipped_triangles, 0, "{r:?}");
    assert!(r.diagnostics.converged, "{r:?}");
    assert!(r.diagnostics.final_change <= RelaxOptions::default().tolerance);
    assert!(r.iterations >= 1 && r.iterations < RelaxOptions::default().max_iters);
}

#[test]
fn relax_capped_with_flips_left_is_not_converged() {
    // A loose tolerance passes the change test at once, so only the flips
    // keep the run going until the cap.
    let mesh = horseshoe(4);
    for start in [RelaxStart::Central, RelaxStart::Multilevel] {
        let options = ParamOptions::Relax(RelaxOptions {
            start,
            max_iters: 5,
            tolerance: 1.0,
            ..RelaxOptions::default()
        });
        let r = parametrize(&mesh, &options).unwrap().report;
        if r.quality.flipped_triangles > 0 {
            assert_eq!(r.iterations, 5, "{start}: {r:?}");
            assert!(!r.diagnostics.converged, "{start}: {r:?}");
        } else {
            assert!(r.diagnostics.converged, "{start}: {r:?}");
        }
    }
    let options = ParamOptions::Relax(RelaxOptions {
        start: RelaxStart::Central,
        max_iters: 5,
        tolerance: 1.0,
        ..RelaxOptions::default()
    });
    let r = parametrize(&mesh, &options).unwrap().report;
    assert!(r.quality.flipped_triangles > 0, "{r:?}");
    assert!(!r.diagnostics.converged, "{r:?}");
}

#[test]
fn relax_reports_unconverged_runs_honestly() {
    let mesh = dumbbell(3);
    let options = ParamOptions::Relax(RelaxOptions {
        max_iters: 3,
        tolerance: 0.0,
        ..RelaxOptions::default()
    });
    let r = parametrize(&mesh, &options).unwrap().report;
    assert_eq!(r.iterations, 3);
    assert!(!r.diagnostics.converged);
    assert!(r.diagnostics.final_change > 0.0);
    // The flip count is the one `evaluate` finds.
    let map = parametrize(&mesh, &options).unwrap();
    assert_eq!(
        evaluate(&mesh, &map.positions).unwrap().flipped_triangles,
        r.quality.flipped_triangles
    );
}

#[test]
fn eta_zero_leaves_the_central_projection() {
    let mesh = icosphere_mesh(2);
    let options = ParamOptions::Relax(RelaxOptions {
        start: RelaxStart::Central,
        eta: 0.0,
        ..RelaxOptions::default()
    });
    let map = parametrize(&mesh, &options).unwrap();
    assert!(map.report.diagnostics.converged);
    assert_eq!(map.report.iterations, 1);
    let residual = map
        .positions
        .iter()
        .zip(mesh.positions())
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(residual < 1e-12);
}

#[test]
fn invalid_options_are_named() {
    let mesh = icosphere_mesh(1);
    for (options, name) in [
        (
            ParamOptions::Relax(RelaxOptions {
                eta: 1.5,
                ..RelaxOptions::default()
            }),
            "eta",
        ),
        (
            ParamOptions::Relax(RelaxOptions {
                eta: f64::NAN,
                ..RelaxOptions::default()
            }),
            "eta",
        ),
        (
            ParamOptions::Relax(RelaxOptions {
                tolerance: -1.0,
                ..RelaxOptions::default()
            }),
            "tolerance",
        ),
        (
            ParamOptions::Conformal(ConformalOptions {
                south_fraction: 0.0,
                ..ConformalOptions::default()
            }),
            "south_fraction",
        ),
    ] {
        match parametrize(&mesh, &options) {
            Err(ParamError::InvalidOption { option, .. }) => assert_eq!(option, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    assert!(
        "spectral"
            .parse::<Method>()
            .unwrap_err()
            .to_string()
            .contains("spectral")
    );
    assert_eq!("tutte".parse::<Method>().unwrap(), Method::Tutte);
}

#[test]
fn external_sphere_is_normalised_checked_and_measured() {
    let mesh = ellipsoid(3);
    // The ellipsoid's own icosphere, scaled: a valid sphere of radius 2.
    let soup = shapes::icosphere(3);
    let scaled = TriangleSoup::new(
        soup.positions.iter().map(|p| p * 2.0).collect(),
        soup.triangles.clone(),
    );
    let options = ParamOptions::External(scaled.clone());
    let map = parametrize(&mesh, &options).unwrap();
    assert_eq!(map.report.method, Method::External);
    assert_eq!(map.report.quality.flipped_triangles, 0);
    assert!(
        map.positions
            .iter()
            .zip(&soup.positions)
            .all(|(a, b)| (a - b).norm() < 1e-15)
    );
    assert_eq!(
        crate::parametrize_external(&mesh, &scaled)
            .unwrap()
            .positions,
        map.positions
    );

    // A mirrored sphere: every face flipped, reported, not an error.
    let mirrored = TriangleSoup::new(
        soup.positions
            .iter()
            .map(|p| Vec3::new(p.x, -p.y, p.z))
            .collect(),
        soup.triangles.clone(),
    );
    let r = crate::parametrize_external(&mesh, &mirrored)
        .unwrap()
        .report;
    assert_eq!(r.quality.flipped_triangles, mesh.face_count());

    // Mismatches name the problem.
    let mut swapped = soup.clone();
    swapped.triangles[17] = [
        swapped.triangles[17][1],
        swapped.triangles[17][2],
        swapped.triangles[17][0],
    ];
    assert!(matches!(
        crate::parametrize_external(&mesh, &swapped),
        Err(ParamError::FaceMismatch { face: 17, .. })
    ));
    let mut short = soup.clone();
    short.positions.pop();
    assert!(matches!(
        crate::parametrize_external(&mesh, &short),
        Err(ParamError::VertexCountMismatch { found, .. }) if found == mesh.vertex_count() - 1
    ));
    let mut nan = soup.clone();
    nan.positions[5].x = f64::NAN;
    assert!(matches!(
        crate::parametrize_external(&mesh, &nan),
        Err(ParamError::BadSphereVertex { vertex: 5, .. })
    ));
    let mut origin = soup;
    origin.positions[9] = Vec3::zeros();
    let err = crate::parametrize_external(&mesh, &origin).unwrap_err();
    assert!(err.to_string().contains("vertex 9"), "{err}");
    assert_eq!(
        ParamOptions::with_method(Method::External),
        Err(ParamError::MissingExternalSphere)
    );
}

#[test]
fn parametrizer_reuses_analysis_and_rejects_other_connectivity() {
    let mesh = bumpy(3);
    let solver = SphericalParametrizer::new(&mesh).unwrap();
    let first = solver.parametrize(&mesh, &ParamOptions::default()).unwrap();
    let moved = mesh
        .with_positions(mesh.positions().iter().map(|p| p * 3.0).collect())
        .unwrap();
    let second = solver
        .parametrize(&moved, &ParamOptions::default())
        .unwrap();
    assert_eq!(second.report.quality.flipped_triangles, 0);
    assert!(second.report.diagnostics.factor_nonzeros > 0);
    // Scaling the surface does not change a conformal map's quality (the big
    // triangle may change on a tie of rounding, giving another rotation).
    let (a, b) = (&first.report.quality, &second.report.quality);
    assert!(
        (a.mean_angle_distortion_deg - b.mean_angle_distortion_deg).abs() < 1e-9,
        "{a:?} vs {b:?}"
    );
    assert!(
        (a.mean_log_area_ratio - b.mean_log_area_ratio).abs() < 1e-9,
        "{a:?} vs {b:?}"
    );
    let other = icosphere_mesh(2);
    assert!(matches!(
        solver.parametrize(&other, &ParamOptions::default()),
        Err(ParamError::ConnectivityChanged { .. })
    ));
}

#[test]
fn smallest_closed_meshes_do_not_panic() {
    // Tetrahedron and octahedron: every vertex is on or next to the big triangle.
    let tetra = TriangleSoup::new(
        vec![
            Vec3::new(1.0, 1.0, 1.0),
            Vec3::new(1.0, -1.0, -1.0),
            Vec3::new(-1.0, 1.0, -1.0),
            Vec3::new(-1.0, -1.0, 1.0),
        ],
        vec![[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]],
    );
    let tetra = SphereMesh::from_soup(tetra).unwrap();
    for method in [Method::Conformal, Method::Tutte, Method::Relax] {
        let map = parametrize(&tetra, &ParamOptions::with_method(method).unwrap()).unwrap();
        assert_eq!(map.positions.len(), 4);
        assert!(
            map.positions.iter().all(|p| (p.norm() - 1.0).abs() < 1e-9),
            "{method}"
        );
        assert_eq!(
            map.report.quality.flipped_triangles, 0,
            "{method}: {:?}",
            map.report
        );
    }
}

#[test]
fn evaluate_checks_lengths() {
    let mesh = icosphere_mesh(1);
    assert!(matches!(
        evaluate(&mesh, &[Vec3::x()]),
        Err(ParamError::VertexCountMismatch { found: 1, .. })
    ));
    assert_eq!(
        evaluate(&mesh, mesh.positions()).unwrap().flipped_triangles,
        0
    );
}
