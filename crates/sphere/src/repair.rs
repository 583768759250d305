//! Local repair of flipped faces on the sphere.
//!
//! Why: a cotangent-harmonic map is not guaranteed fold-free (obtuse
//! triangles give negative weights), and on coarse meshes a chord triangle
//! whose circumcircle exceeds a great circle reads as flipped even when its
//! planar preimage was not. Such defects are local, so they are removed
//! locally: every vertex of a flipped face, and its 1-ring grown by one ring
//! per failed round, is moved to the normalised average of its neighbours
//! (one Gauss-Seidel step of the uniform relaxation, in ascending vertex
//! order, so the result is deterministic). The rest of the map is untouched.

use empiq_mesh::Vec3;

use crate::pattern::MeshPattern;
use crate::quality::{count_flips, orientation};

/// At most this many rounds.
const MAX_ROUNDS: usize = 60;
/// Gauss-Seidel sweeps over the region per round.
const SWEEPS_PER_ROUND: usize = 5;

/// Flipped faces, by index.
fn flipped_faces(sphere: &[Vec3], triangles: &[[u32; 3]]) -> Vec<usize> {
    triangles
        .iter()
        .enumerate()
        .filter(|(_, t)| {
            let det = orientation(
                &sphere[t[0] as usize],
                &sphere[t[1] as usize],
                &sphere[t[2] as usize],
            );
            det <= 0.0 || det.is_nan()
        })
        .map(|(f, _)| f)
        .collect()
}

/// Repairs flips in place; returns how many distinct vertices were moved.
pub(crate) fn repair_flips(
    sphere: &mut [Vec3],
    triangles: &[[u32; 3]],
    pattern: &MeshPattern,
) -> usize {
    if count_flips(sphere, triangles) == 0 {
        return 0;
    }
    let n = sphere.len();
    let mut moved = vec![false; n];
    for round in 0..MAX_ROUNDS {
        let flipped = flipped_faces(sphere, triangles);
        if flipped.is_empty() {
            break;
        }
        let mut in_region = vec![false; n];
        let mut region: Vec<u32> = Vec::new();
        for &f in &flipped {
            for &v in &triangles[f] {
                if !in_region[v as usize] {
                    in_region[v as usize] = true;
                    region.push(v);
                }
            }
        }
        for _ in 0..=round / 2 {
            let frontier = region.clone();
            for v in frontier {
                for &u in pattern.ring(v as usize) {
                    if !in_region[u as usize] {
                        in_region[u as usize] = true;
                        region.push(u);
                    }
                }
            }
        }
        region.sort_unstable();
        for _ in 0..SWEEPS_PER_ROUND {
            for &v in &region {
                let ring = pattern.ring(v as usize);
                let mut average = Vec3::zeros();
                for &u in ring {
                    average += sphere[u as usize];
                }
                let norm = average.norm();
                if norm > 0.0 && norm.is_finite() {
                    sphere[v as usize] = average / norm;
                    moved[v as usize] = true;
                }
            }
        }
    }
    moved.iter().filter(|&&m| m).count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::icosphere;

    #[test]
    fn a_folded_vertex_is_unfolded_locally() {
        let (mut sphere, triangles) = icosphere(3);
        let pattern = MeshPattern::new(sphere.len(), &triangles).unwrap();
        let original = sphere.clone();
        // Push vertex 0 across its ring.
        let ring: Vec<u32> = pattern.ring(0).to_vec();
        let across = (sphere[ring[0] as usize] * 3.0 - sphere[0]).normalize();
        sphere[0] = across;
        assert!(count_flips(&sphere, &triangles) > 0);
        let moved = repair_flips(&mut sphere, &triangles, &pattern);
        assert_eq!(count_flips(&sphere, &triangles), 0);
        assert!(moved > 0 && moved < 40, "moved {moved}");
        // Far vertices are untouched.
        let untouched = sphere.iter().zip(&original).filter(|(a, b)| a == b).count();
        assert!(untouched > sphere.len() - 40);
    }
}
