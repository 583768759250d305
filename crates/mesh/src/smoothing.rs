//! Explicit Laplacian smoothing of per-vertex fields.
//!
//! The paper's feature-preserving filter applies `(I − λL)^k` to a few IMFs
//! only (with `L` positive semi-definite in its notation); with this crate's
//! negative semi-definite uniform Laplacian `Δ`, one step is
//! `f ← f + λ Δ f`, i.e. each value moves a fraction λ of the way towards the
//! mean of its 1-ring. The same operator applied to the three coordinates is
//! the classic umbrella smoothing of the geometry, which the filter is
//! compared against. Each step reads only the previous iterate, so the result
//! does not depend on the number of threads.

use rayon::prelude::*;

use crate::soup::Vec3;
use crate::surface::SurfaceMesh;

/// Smallest number of vertices worth a parallel step.
const PARALLEL_MIN: usize = 4096;

/// `iterations` steps of `f ← f + λ Δ f` (uniform weights) on a scalar field.
///
/// `λ` in (0, 1] keeps every value inside the range of its neighbours (a
/// maximum principle), so the smoothing never overshoots. A vertex that no
/// face uses keeps its value. Panics if `values`
/// does not have one entry per vertex.
pub fn smooth_scalar(
    mesh: &SurfaceMesh,
    values: &[f64],
    iterations: usize,
    lambda: f64,
) -> Vec<f64> {
    assert_eq!(values.len(), mesh.vertex_count(), "one value per vertex");
    let mut current = values.to_vec();
    let mut next = vec![0.0; values.len()];
    for _ in 0..iterations {
        let step = |(v, out): (usize, &mut f64)| {
            let ring = mesh.neighbours(v as u32);
            *out = if ring.is_empty() {
                current[v]
            } else {
                let mean =
                    ring.iter().map(|&u| current[u as usize]).sum::<f64>() / ring.len() as f64;
                current[v] + lambda * (mean - current[v])
            };
        };
        if values.len() >= PARALLEL_MIN {
            next.par_iter_mut().enumerate().for_each(step);
        } else {
            next.iter_mut().enumerate().for_each(step);
        }
        std::mem::swap(&mut current, &mut next);
    }
    current
}

/// The same smoothing applied to vertex positions (umbrella smoothing).
pub fn smooth_positions(
    mesh: &SurfaceMesh,
    positions: &[Vec3],
    iterations: usize,
    lambda: f64,
) -> Vec<Vec3> {
    let channel = |axis: usize| {
        let values: Vec<f64> = positions.iter().map(|p| p[axis]).collect();
        smooth_scalar(mesh, &values, iterations, lambda)
    };
    let (x, y, z) = (channel(0), channel(1), channel(2));
    (0..positions.len())
        .map(|i| Vec3::new(x[i], y[i], z[i]))
        .collect()
}

/// The RMS Laplacian energy `sqrt(mean_v |Δ p_v|²)` with the uniform
/// Laplacian: how far, on average, each vertex sits from the centroid of its
/// 1-ring (0 for a vertex that no face uses). Noise and fine detail raise it;
/// smoothing lowers it.
pub fn rms_laplacian(mesh: &SurfaceMesh, positions: &[Vec3]) -> f64 {
    let n = mesh.vertex_count().max(1);
    let total: f64 = (0..mesh.vertex_count())
        .map(|v| {
            let ring = mesh.neighbours(v as u32);
            if ring.is_empty() {
                return 0.0;
            }
            let mean = ring
                .iter()
                .fold(Vec3::zeros(), |acc, &u| acc + positions[u as usize])
                / ring.len() as f64;
            (mean - positions[v]).norm_squared()
        })
        .sum();
    (total / n as f64).sqrt()
}
