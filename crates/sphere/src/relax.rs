//! Damped Laplacian relaxation on the sphere, the scheme of the mesh-EMD
//! paper: `G' = (1 − η) G + η (L_avg G)` with `(L_avg G)_v` the plain average
//! of the 1-ring of `v` (weights `1/|adj(v)|`), every vertex pushed back onto
//! the unit sphere after its update, and the vertex centroid re-centred after
//! every sweep.
//!
//! Why it is kept beside FLASH: it is the paper's method, so results can be
//! compared with it. It is not the default because it is not guaranteed to
//! end fold-free, and, as Saba, Yavneh, Gotsman & Sheffer ("Practical
//! spherical embedding of manifold triangle meshes", SMI 2005) show, left
//! alone it collapses all vertices to a point; the re-centring counters that.
//!
//! Start: central projection `(x − c)/|x − c|` of the vertices around their
//! vertex centroid `c` (a vertex exactly at `c` starts at `+z`).
//!
//! Sweeps: Gauss-Seidel (in vertex order, serial, as in the paper) or Jacobi
//! (every vertex from the previous iterate, in parallel with rayon; bit
//! identical to a serial Jacobi run because each vertex's value is computed
//! alone and the centroid uses a chunked sum).
//!
//! Stopping rule: after sweep `k`, `change = max_v |G_v^k − G_v^{k−1}|`
//! (including the re-centring). When `change <= tolerance` and no face is
//! flipped, stop (`converged`). Otherwise continue to `max_iters`.
//!
//! Collapse diagnostic: the spread is the smallest eigenvalue of the second
//! moment `Σ G Gᵀ / n` (1/3 for a uniform sphere, 0 when the vertices lie on
//! a great circle or a point). It is sampled every 25 sweeps; collapse is
//! reported when the final spread is below half its largest sample and the
//! last two samples still decreased.

use empiq_mesh::Vec3;
use rayon::prelude::*;

use crate::Sweep;
use crate::pattern::MeshPattern;
use empiq_mesh::sums::{chunked_sum_of, chunked_sum_vec3};

/// Sweeps between spread samples.
const SPREAD_SAMPLE_EVERY: usize = 25;

/// Result of the relaxation.
pub(crate) struct RelaxOutput {
    /// Unit vectors, one per vertex.
    pub sphere: Vec<Vec3>,
    /// Sweeps run.
    pub iterations: usize,
    /// The stopping rule was met.
    pub converged: bool,
    /// Last sweep's max displacement.
    pub final_change: f64,
    /// Spread collapse detected (see module docs).
    pub collapse_detected: bool,
}

/// Smallest eigenvalue of `Σ p pᵀ / n`.
pub(crate) fn spread(points: &[Vec3]) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    let moment = chunked_sum_of(points, nalgebra::Matrix3::zeros(), |p| p * p.transpose())
        / points.len() as f64;
    moment.symmetric_eigenvalues().min()
}

/// `(1 − η) g + η · mean(ring)`, normalised (unchanged if that is zero).
fn relaxed(g: &Vec3, ring: &[u32], current: &[Vec3], eta: f64) -> Vec3 {
    let mut average = Vec3::zeros();
    for &u in ring {
        average += current[u as usize];
    }
    average /= ring.len().max(1) as f64;
    let next = g * (1.0 - eta) + average * eta;
    let norm = next.norm();
    if norm > 0.0 && norm.is_finite() {
        next / norm
    } else {
        *g
    }
}

/// The starting point: central projection around the vertex centroid.
pub(crate) fn central_projection(positions: &[Vec3]) -> Vec<Vec3> {
    let centre = chunked_sum_vec3(positions) / positions.len().max(1) as f64;
    positions
        .par_iter()
        .map(|p| {
            let d = p - centre;
            let norm = d.norm();
            if norm > 0.0 {
                d / norm
            } else {
                Vec3::new(0.0, 0.0, 1.0)
            }
        })
        .collect()
}

/// Runs the relaxation.
pub(crate) fn relax(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    pattern: &MeshPattern,
    eta: f64,
    sweep: Sweep,
    max_iters: usize,
    tolerance: f64,
) -> RelaxOutput {
    let n = positions.len();
    let mut current = central_projection(positions);
    let mut previous = current.clone();
    let mut samples: Vec<f64> = vec![spread(&current)];
    let mut iterations = 0;
    let mut converged = false;
    let mut final_change = f64::INFINITY;
    while iterations < max_iters {
        previous.copy_from_slice(&current);
        match sweep {
            Sweep::GaussSeidel => {
                for v in 0..n {
                    current[v] = relaxed(&current[v], pattern.ring(v), &current, eta);
                }
            }
            Sweep::Jacobi => {
                current
                    .par_iter_mut()
                    .enumerate()
                    .for_each(|(v, g)| *g = relaxed(&previous[v], pattern.ring(v), &previous, eta));
            }
        }
        let centroid = chunked_sum_vec3(&current) / n as f64;
        current.par_iter_mut().for_each(|g| {
            let d = *g - centroid;
            let norm = d.norm();
            if norm > 0.0 {
                *g = d / norm;
            }
        });
        iterations += 1;
        final_change = current
            .par_iter()
            .zip(previous.par_iter())
            .map(|(a, b)| (a - b).norm())
            .reduce(|| 0.0, f64::max);
        if iterations % SPREAD_SAMPLE_EVERY == 0 {
            samples.push(spread(&current));
        }
        if final_change <= tolerance && crate::quality::count_flips(&current, triangles) == 0 {
            converged = true;
            break;
        }
    }
    let last = spread(&current);
    let peak = samples.iter().copied().fold(last, f64::max);
    let decreasing = samples.len() >= 2 && {
        let k = samples.len();
        last < samples[k - 1] && samples[k - 1] < samples[k - 2]
    };
    RelaxOutput {
        sphere: current,
        iterations,
        converged,
        final_change,
        collapse_detected: last < 0.5 * peak && decreasing,
    }
}
