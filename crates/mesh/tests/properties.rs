//! Property tests: half-edge invariants and genus survive vertex permutations,
//! face rotations and subdivision.

use empiq_mesh::{
    SphereMesh, TriangleSoup, analyze, cotangent_laplacian, shapes, uniform_laplacian,
};
use proptest::prelude::*;

fn permuted(soup: &TriangleSoup, seed: u64) -> TriangleSoup {
    let n = soup.positions.len();
    let mut rng = shapes::SplitMix64::new(seed);
    let mut order: Vec<u32> = (0..n as u32).collect();
    for i in (1..n).rev() {
        order.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
    // order[new] = old
    let mut new_of_old = vec![0u32; n];
    for (new, &old) in order.iter().enumerate() {
        new_of_old[old as usize] = new as u32;
    }
    let positions = order.iter().map(|&o| soup.positions[o as usize]).collect();
    let mut triangles: Vec<[u32; 3]> = soup
        .triangles
        .iter()
        .map(|t| {
            let t = t.map(|i| new_of_old[i as usize]);
            let r = (rng.next_u64() % 3) as usize;
            [t[r], t[(r + 1) % 3], t[(r + 2) % 3]]
        })
        .collect();
    for i in (1..triangles.len()).rev() {
        triangles.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
    TriangleSoup::new(positions, triangles)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn permutation_and_subdivision_keep_invariants(
        level in 0u32..3, subdivisions in 0u32..2, seed in any::<u64>(), planet in any::<bool>()
    ) {
        let mut soup = if planet { shapes::planet(level, seed) } else { shapes::icosphere(level) };
        for _ in 0..subdivisions {
            soup = shapes::midpoint_subdivide(&soup);
        }
        let soup = permuted(&soup, seed);
        let report = analyze(&soup);
        prop_assert!(report.is_sphere(), "{:?}", report.problems);
        prop_assert_eq!(report.genus, Some(0));
        let mesh = SphereMesh::from_soup(soup).unwrap();
        prop_assert_eq!(mesh.topology().check_invariants(), Ok(()));
        let total_degree: usize = (0..mesh.vertex_count() as u32).map(|v| mesh.neighbours(v).len()).sum();
        prop_assert_eq!(total_degree, 2 * mesh.edge_count());
    }

    #[test]
    fn laplacian_of_a_constant_vanishes(level in 0u32..4, seed in any::<u64>()) {
        let mesh = SphereMesh::from_soup(shapes::planet(level, seed)).unwrap();
        for l in [cotangent_laplacian(mesh.positions(), mesh.triangles()), uniform_laplacian(&mesh)] {
            let scale = l.data().iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for (row, entries) in l.outer_iterator().enumerate() {
                let value: f64 = entries.iter().map(|(_, w)| w).sum();
                prop_assert!(value.abs() <= 1e-12 * scale.max(1.0), "row {} gives {}", row, value);
            }
        }
    }
}
