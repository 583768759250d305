//! Validation verdicts on procedural shapes, one per kind of problem.

use empiq_mesh::{Problem, SphereMesh, TriangleSoup, Vec3, analyze, shapes, weld};

fn problems(soup: &TriangleSoup) -> Vec<Problem> {
    analyze(soup).problems
}

/// A torus of `n × m` quads, each split in two (genus 1).
fn torus(n: u32, m: u32) -> TriangleSoup {
    let mut positions = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let (u, v) = (
                i as f64 / n as f64 * std::f64::consts::TAU,
                j as f64 / m as f64 * std::f64::consts::TAU,
            );
            positions.push(Vec3::new(
                (2.0 + v.cos()) * u.cos(),
                (2.0 + v.cos()) * u.sin(),
                v.sin(),
            ));
        }
    }
    let id = |i: u32, j: u32| (i % n) * m + (j % m);
    let mut triangles = Vec::new();
    for i in 0..n {
        for j in 0..m {
            triangles.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            triangles.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    TriangleSoup::new(positions, triangles)
}

#[test]
fn icospheres_are_spheres() {
    for level in 0..5 {
        let soup = shapes::icosphere(level);
        let report = analyze(&soup);
        assert!(report.is_sphere(), "level {level}: {:?}", report.problems);
        assert_eq!(report.euler_characteristic, 2);
        assert_eq!(report.genus, Some(0));
        assert_eq!(report.components, 1);
        assert_eq!(report.vertices, 10 * 4usize.pow(level) + 2);
        let mesh = SphereMesh::from_soup(soup).unwrap();
        mesh.topology().check_invariants().unwrap();
        assert_eq!(
            mesh.edge_count(),
            mesh.vertex_count() + mesh.face_count() - 2
        );
    }
}

#[test]
fn torus_is_genus_one() {
    let report = analyze(&torus(12, 8));
    assert_eq!(report.genus, Some(1));
    assert_eq!(report.problems, vec![Problem::Genus(1)]);
    let err = SphereMesh::from_soup(torus(12, 8)).unwrap_err();
    assert!(err.to_string().contains("genus 1"), "{err}");
}

#[test]
fn removing_a_face_opens_one_boundary_loop() {
    let mut soup = shapes::icosphere(2);
    soup.triangles.remove(7);
    soup.triangles.remove(100);
    let report = analyze(&soup);
    assert_eq!(report.boundary_loops, vec![3, 3]);
    assert_eq!(report.genus, Some(0));
    let text = SphereMesh::from_soup(soup).unwrap_err().to_string();
    assert!(text.contains("2 boundary loops"), "{text}");
}

#[test]
fn flipped_face_is_an_orientation_conflict() {
    let mut soup = shapes::icosphere(1);
    soup.triangles[3].swap(0, 1);
    match &problems(&soup)[..] {
        [Problem::InconsistentOrientation(e)] => {
            assert_eq!(e.count, 3);
            assert!(e.first.iter().all(|c| c.face_a == 3 || c.face_b == 3));
        }
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn duplicated_face_makes_non_manifold_edges_and_is_named() {
    let mut soup = shapes::icosphere(1);
    soup.triangles.push(soup.triangles[5]);
    let p = problems(&soup);
    let nm = p
        .iter()
        .find_map(|p| match p {
            Problem::NonManifoldEdges(e) => Some(e.clone()),
            _ => None,
        })
        .expect("non-manifold edges");
    assert_eq!(nm.count, 3);
    assert!(nm.first[0].faces.contains(&5));
    assert!(
        p.iter()
            .any(|p| matches!(p, Problem::DuplicateFaces(e) if e.first == vec![(80, 5)]))
    );
}

#[test]
fn two_spheres_touching_at_a_vertex_are_pinched() {
    let a = shapes::icosphere(1);
    let mut b = shapes::icosphere(1);
    let offset = a.positions.len() as u32 - 1; // b's vertex 0 becomes a's last vertex
    let shift = |i: u32| if i == 0 { offset } else { i + offset };
    let mut soup = a.clone();
    soup.positions.extend(b.positions.drain(1..));
    soup.triangles
        .extend(b.triangles.iter().map(|t| t.map(shift)));
    let p = problems(&soup);
    assert!(
        p.iter()
            .any(|p| matches!(p, Problem::PinchedVertices(e) if e.first == vec![offset])),
        "{p:?}"
    );
    assert_eq!(analyze(&soup).components, 1);
}

#[test]
fn separate_spheres_are_several_components() {
    let a = shapes::icosphere(1);
    let b = shapes::icosphere(0);
    let mut soup = a.clone();
    let n = a.positions.len() as u32;
    soup.positions.extend(b.positions);
    soup.triangles
        .extend(b.triangles.iter().map(|t| t.map(|i| i + n)));
    assert_eq!(
        problems(&soup),
        vec![Problem::SeveralComponents {
            face_counts: vec![80, 20]
        }]
    );
}

#[test]
fn bad_indices_and_coordinates_are_reported_with_their_elements() {
    let mut soup = shapes::icosphere(1);
    soup.positions[4].y = f64::NAN;
    soup.triangles[2] = [1, 1, 2];
    soup.triangles[9] = [0, 1, 999];
    soup.positions.push(Vec3::new(5.0, 5.0, 5.0));
    let p = problems(&soup);
    let text: Vec<String> = p.iter().map(|p| p.to_string()).collect();
    let all = text.join("\n");
    assert!(
        all.contains("1 vertex has a NaN or infinite coordinate (vertices 4)"),
        "{all}"
    );
    assert!(all.contains("face 9 uses vertex 999"), "{all}");
    assert!(
        all.contains("1 face uses one vertex twice (faces 2)"),
        "{all}"
    );
    assert!(
        all.contains("1 vertex is in no face (vertices 42)"),
        "{all}"
    );
}

#[test]
fn empty_soup_has_no_faces() {
    assert_eq!(problems(&TriangleSoup::default()), vec![Problem::NoFaces]);
}

#[test]
fn welding_a_soup_of_corners_restores_the_sphere() {
    let sphere = shapes::icosphere(2);
    let mut soup = TriangleSoup::default();
    for t in &sphere.triangles {
        let base = soup.positions.len() as u32;
        soup.positions
            .extend(t.map(|i| sphere.positions[i as usize]));
        soup.triangles.push([base, base + 1, base + 2]);
    }
    assert!(!analyze(&soup).is_sphere());
    let (welded, report) = weld(&soup, 0.0);
    assert_eq!(report.vertices_after, sphere.positions.len());
    assert_eq!(report.collapsed_faces, 0);
    assert!(analyze(&welded).is_sphere());
    // A small jitter defeats exact welding but not an epsilon weld.
    for (i, p) in soup.positions.iter_mut().enumerate() {
        p.x += 1e-9 * (i % 3) as f64;
    }
    assert!(!analyze(&weld(&soup, 0.0).0).is_sphere());
    let (welded, _) = weld(&soup, 1e-6);
    assert!(analyze(&welded).is_sphere());
}

#[test]
fn zero_area_faces_are_a_warning_not_a_problem() {
    let mut soup = shapes::icosphere(1);
    // Move vertex 0 onto the midpoint of one of its opposite edges is awkward; instead
    // collapse a whole face's corners onto one line by moving one corner.
    let t = soup.triangles[0];
    let (a, b) = (soup.positions[t[1] as usize], soup.positions[t[2] as usize]);
    soup.positions[t[0] as usize] = (a + b) * 0.5;
    let report = analyze(&soup);
    assert!(report.is_sphere());
    assert!(!report.warnings.is_empty());
}

#[test]
fn smoothing_lowers_roughness_and_keeps_constants() {
    use empiq_mesh::smoothing::{rms_laplacian, smooth_positions, smooth_scalar};
    let mesh = SphereMesh::from_soup(shapes::planet(3, 7)).unwrap();
    let smoothed = smooth_positions(&mesh, mesh.positions(), 5, 0.5);
    assert!(rms_laplacian(&mesh, &smoothed) < 0.9 * rms_laplacian(&mesh, mesh.positions()));
    let constant = vec![2.5; mesh.vertex_count()];
    assert_eq!(smooth_scalar(&mesh, &constant, 3, 0.5), constant);
    // Maximum principle: values stay within the original range.
    let x: Vec<f64> = mesh.positions().iter().map(|p| p.x).collect();
    let s = smooth_scalar(&mesh, &x, 4, 1.0);
    let (lo, hi) = x
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
    assert!(s.iter().all(|&v| v >= lo && v <= hi));
}
