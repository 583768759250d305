//! Tutte embedding composed with inverse stereographic projection.
//!
//! Why: it is the fold-free safety net. Tutte's theorem (W. T. Tutte, "How to
//! draw a graph", Proc. London Math. Soc. 1963; Floater 1997 for general
//! positive weights) says that fixing the vertices of one face on a convex
//! polygon and placing every other vertex at a positive-weight average of its
//! neighbours embeds a 3-connected planar graph (every closed genus-0
//! triangulation) without folds.
//!
//! Weights: the symmetric graph Laplacian, `w_ij = 1` for every edge, so the
//! system `K z = 0` with `K_ij = −1`, `K_ii = deg(i)` and the three boundary
//! vertices fixed is SPD and shares the Cholesky analysis with FLASH.
//! (Row-normalised weights `1/deg(i)` give the same embedding: the equations
//! `Σ_j (z_j − z_i) = 0` are the same, only scaled per row.)
//!
//! Boundary: the most regular face, on an equilateral triangle inscribed in
//! the unit circle, counter-clockwise. Then the scale is balanced as in FLASH
//! and the plane mapped to the sphere by the inverse north projection.

use empiq_mesh::Vec3;
use rayon::prelude::*;

use crate::linear::SolveFailure;
use crate::planar::{
    Problem, centre_and_balance_scale, most_regular_face, planar_folds, triangle_boundary,
};
use crate::stereo::inverse_north;

/// The map and what it took.
pub(crate) struct TutteOutput {
    /// Unit vectors, one per vertex.
    pub sphere: Vec<Vec3>,
    /// Faces folded in the plane (0 unless round-off on degenerate input).
    pub planar_folds: usize,
}

/// Runs the Tutte map.
pub(crate) fn tutte(problem: &Problem<'_>) -> Result<TutteOutput, SolveFailure> {
    let n = problem.positions.len();
    let big = most_regular_face(problem.positions, problem.triangles);
    let half_root3 = 3f64.sqrt() / 2.0;
    let corners = [[0.0, 1.0], [-half_root3, -0.5], [half_root3, -0.5]];
    let (fixed, targets) = triangle_boundary(n, problem.triangles[big], corners);
    // Each edge lies in two faces: −1/2 from each.
    let couplings = vec![[-0.5; 3]; problem.triangles.len()];
    let mut z = problem.solve_dirichlet(&couplings, &fixed, &targets, false)?;
    let folds = planar_folds(&z, problem.triangles, big);
    centre_and_balance_scale(&mut z, problem.triangles, big);
    let sphere: Vec<Vec3> = z.par_iter().map(|&p| inverse_north(p)).collect();
    if sphere.iter().any(|p| !p.iter().all(|x| x.is_finite())) {
        return Err(SolveFailure::NonFinite);
    }
    Ok(TutteOutput {
        sphere,
        planar_folds: folds,
    })
}
