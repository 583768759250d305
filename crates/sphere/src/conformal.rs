//! FLASH: fast linear spherical conformal map, after Choi, Lam & Lui,
//! "FLASH: Fast Landmark Aligned Spherical Harmonic Parameterization for
//! Genus-0 Closed Brain Surfaces", SIAM J. Imaging Sciences 8(1), 2015
//! (the landmark-free variant of their §3, as in their
//! `spherical_conformal_map`).
//!
//! Why this method is the default: two sparse SPD solves give a map whose
//! angle distortion is close to the discrete conformal optimum, in seconds
//! for a million vertices.
//!
//! Steps:
//! 1. North step. Fix the most regular face `[v0, v1, v2]` to a similar
//!    triangle `(0,0), (1,0), (x3,y3)` and solve the cotangent Laplace equation
//!    `K z = 0` on the other vertices, where `K = −L` is the cotangent stiffness
//!    matrix (`K_ij = −(cot α_ij + cot β_ij)/2`, SPD once three vertices are
//!    fixed). Centre, balance the scale, and map back with the inverse north
//!    stereographic projection. The region near the big triangle (the north
//!    pole) is now crowded and not conformal.
//! 2. South step. Project from the south pole (`w = (x+iy)/(1+s_z)`, the north
//!    pole goes to `w = 0`), compute the Beltrami coefficient μ of the map
//!    from the `w`-plane to the surface on every face, and solve the linear
//!    Beltrami equation `∇·(A_μ ∇f) = 0` (Lui et al.'s linear Beltrami solver)
//!    with the vertices nearest the south pole fixed (a share
//!    `south_fraction`: Choi et al. use 10%, our default is 5%, which measured
//!    lower distortion). The composition surface → `w` → `f` then has
//!    Beltrami coefficient ≈ 0 everywhere, so the north region is corrected.
//!    Map back with the inverse south projection.
//!
//! Note: for a piecewise-linear map, `A_μ = √det(g) g⁻¹` with `g` the
//! pulled-back metric, so the Beltrami stiffness of a face equals the
//! cotangent stiffness of the surface face (tested below): the south step is
//! a cotangent-Laplace solve in the `w` chart with another Dirichlet set, on
//! the same pattern, so it reuses the symbolic factorisation. The explicit μ
//! is kept because its clamp regularises degenerate faces.
//!
//! Robustness: cotangents of degenerate corners use `|u × v|` clamped below
//! at `1e-12 |u| |v|`; μ is clamped to `|μ| <= 0.999`. When the Beltrami
//! solve fails it is retried with 5x as many fixed vertices, then skipped (as
//! in the reference code); a failed north step is an error the caller answers
//! with the Tutte fallback.

use empiq_mesh::Vec3;
use rayon::prelude::*;

use crate::linear::SolveFailure;
use crate::planar::{Problem, centre_and_balance_scale, most_regular_face, triangle_boundary};
use crate::stereo::{inverse_north, inverse_south, south_projection};

/// Largest |μ| admitted in the Beltrami system (keeps it uniformly elliptic).
const MU_MAX: f64 = 0.999;

/// What the south-pole step did.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum SouthStep {
    /// Solved with this many vertices fixed.
    Applied(usize),
    /// Not applied; the reason.
    Skipped(String),
}

/// The map and what it took.
pub(crate) struct FlashOutput {
    /// Unit vectors, one per vertex.
    pub sphere: Vec<Vec3>,
    /// Number of sparse solves.
    pub solves: usize,
    /// The south-pole step's outcome.
    pub south: SouthStep,
    /// The face used as the big triangle.
    pub big_face: usize,
}

/// `cot` of the angle between `u` and `v`, robust to degenerate corners.
fn robust_cot(u: &Vec3, v: &Vec3) -> f64 {
    let scale = u.norm() * v.norm();
    if scale == 0.0 {
        return 0.0;
    }
    u.dot(v) / u.cross(v).norm().max(1e-12 * scale)
}

/// Cotangent stiffness couplings `[K01, K12, K20]` of one face.
pub(crate) fn cotangent_couplings(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<[f64; 3]> {
    triangles
        .par_iter()
        .map(|t| {
            face_cotangent_couplings([
                &positions[t[0] as usize],
                &positions[t[1] as usize],
                &positions[t[2] as usize],
            ])
        })
        .collect()
}

/// Cotangent stiffness couplings `[K01, K12, K20]` of the triangle `p`.
fn face_cotangent_couplings(p: [&Vec3; 3]) -> [f64; 3] {
    let cot = |k: usize| robust_cot(&(p[(k + 1) % 3] - p[k]), &(p[(k + 2) % 3] - p[k]));
    // Edge (k, k+1) is opposite corner k+2.
    [-0.5 * cot(2), -0.5 * cot(0), -0.5 * cot(1)]
}

/// Beltrami system couplings of one face: `K_ij = u_iᵀ A_μ u_j / (4 |area|)`,
/// with `u_i` the opposite edge of corner `i` in the `w`-plane rotated by
/// 90°, μ the Beltrami coefficient of the linear map `w → surface` and
/// `A_μ = [[(1−2ρ+|μ|²), −2τ], [−2τ, (1+2ρ+|μ|²)]] / (1−|μ|²)`, `μ = ρ + iτ`.
/// For μ = 0 this is the cotangent stiffness.
fn beltrami_couplings(
    plane: &[[f64; 2]],
    surface: &[Vec3],
    triangles: &[[u32; 3]],
) -> Vec<[f64; 3]> {
    triangles
        .par_iter()
        .map(|t| {
            let p = [
                plane[t[0] as usize],
                plane[t[1] as usize],
                plane[t[2] as usize],
            ];
            let x = [
                &surface[t[0] as usize],
                &surface[t[1] as usize],
                &surface[t[2] as usize],
            ];
            // u_k = rot90(p[k+2] - p[k+1]).
            let u: [[f64; 2]; 3] = std::array::from_fn(|k| {
                let (a, b) = (p[(k + 1) % 3], p[(k + 2) % 3]);
                [-(b[1] - a[1]), b[0] - a[0]]
            });
            let twice_area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1])
                - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
            // Gradients of the surface coordinates in the plane (∇φ_k = u_k / 2A).
            let fu = (x[0] * u[0][0] + x[1] * u[1][0] + x[2] * u[2][0]) / twice_area;
            let fv = (x[0] * u[0][1] + x[1] * u[1][1] + x[2] * u[2][1]) / twice_area;
            let (e, f, g) = (fu.norm_squared(), fu.dot(&fv), fv.norm_squared());
            let denominator = e + g + 2.0 * (e * g - f * f).max(0.0).sqrt();
            let (mut rho, mut tau) = ((e - g) / denominator, 2.0 * f / denominator);
            if !(rho.is_finite() && tau.is_finite()) {
                (rho, tau) = (0.0, 0.0);
            }
            let modulus = rho.hypot(tau);
            if modulus > MU_MAX {
                rho *= MU_MAX / modulus;
                tau *= MU_MAX / modulus;
            }
            let m2 = rho * rho + tau * tau;
            let s = 1.0 / (1.0 - m2);
            let (a, b, c) = (
                (1.0 - 2.0 * rho + m2) * s,
                -2.0 * tau * s,
                (1.0 + 2.0 * rho + m2) * s,
            );
            let quad = |i: usize, j: usize| {
                a * u[i][0] * u[j][0]
                    + b * (u[i][0] * u[j][1] + u[i][1] * u[j][0])
                    + c * u[i][1] * u[j][1]
            };
            let w = 1.0 / (2.0 * twice_area.abs());
            let k = [quad(0, 1) * w, quad(1, 2) * w, quad(2, 0) * w];
            if k.iter().all(|x| x.is_finite()) {
                k
            } else {
                // Degenerate plane triangle (crowding below f64 resolution):
                // use the surface's cotangent element, which the Beltrami
                // element equals in exact arithmetic.
                face_cotangent_couplings([x[0], x[1], x[2]])
            }
        })
        .collect()
}

/// Runs FLASH. `south_fraction` is the share of vertices fixed in the
/// south-pole step (Choi et al. use 0.1; at least 3 are fixed). With
/// `positive_weights`, negative cotangent weights (obtuse triangles) are
/// raised to a small positive floor in both steps, which makes the north step
/// a Floater embedding (fold-free) at some cost in conformality; the caller
/// uses it as a retry when the plain map has flips.
pub(crate) fn flash(
    problem: &Problem<'_>,
    south_fraction: f64,
    positive_weights: bool,
) -> Result<FlashOutput, SolveFailure> {
    let positions = problem.positions;
    let triangles = problem.triangles;
    let n = positions.len();
    // The symbolic analysis (ordering: serial, seconds at 1M vertices) runs
    // while the other thread sets up the north system; both are
    // deterministic, so the overlap changes no result. An analysis failure
    // is reported again by `solve_system`.
    let (_, set_up) = rayon::join(
        || problem.cholesky().is_ok(),
        || {
            let big = most_regular_face(positions, triangles);
            let face = triangles[big];
            // North step: similar copy of the big triangle as the boundary.
            let a = positions[face[1] as usize] - positions[face[0] as usize];
            let b = positions[face[2] as usize] - positions[face[0] as usize];
            let a2 = a.norm_squared();
            let third = [a.dot(&b) / a2, a.cross(&b).norm() / a2];
            let (fixed, targets) = triangle_boundary(n, face, [[0.0, 0.0], [1.0, 0.0], third]);
            let couplings = cotangent_couplings(positions, triangles);
            problem
                .dirichlet_system(&couplings, &fixed, &targets, positive_weights)
                .map(|system| (big, system))
        },
    );
    let (big, system) = set_up?;
    // One factor allocation serves both steps.
    let mut storage = Vec::new();
    let mut z = problem.solve_system(system, &mut storage)?;
    centre_and_balance_scale(&mut z, triangles, big);
    let north: Vec<Vec3> = z.par_iter().map(|&p| inverse_north(p)).collect();
    if north.iter().any(|p| !p.iter().all(|x| x.is_finite())) {
        return Err(SolveFailure::NonFinite);
    }
    drop(z);

    // South step.
    let plane: Vec<[f64; 2]> = north.par_iter().map(south_projection).collect();
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.par_sort_by(|&i, &j| {
        north[i as usize]
            .z
            .total_cmp(&north[j as usize].z)
            .then(i.cmp(&j))
    });
    let couplings = beltrami_couplings(&plane, positions, triangles);
    let base = ((n as f64 * south_fraction).round() as usize).max(3).min(n);
    let mut solves = 1;
    let mut last_failure = String::new();
    for count in [base, (base * 5).min(n)] {
        let mut fixed = vec![false; n];
        for &v in &order[..count] {
            fixed[v as usize] = true;
        }
        solves += 1;
        let solved = problem
            .dirichlet_system(&couplings, &fixed, &plane, positive_weights)
            .and_then(|system| problem.solve_system(system, &mut storage));
        match solved {
            Ok(w) => {
                let sphere: Vec<Vec3> = w.par_iter().map(|&p| inverse_south(p)).collect();
                if sphere.iter().all(|p| p.iter().all(|x| x.is_finite())) {
                    return Ok(FlashOutput {
                        sphere,
                        solves,
                        south: SouthStep::Applied(count),
                        big_face: big,
                    });
                }
                last_failure = SolveFailure::NonFinite.to_string();
            }
            Err(e) => last_failure = e.to_string(),
        }
        if count == n {
            break;
        }
    }
    Ok(FlashOutput {
        sphere: north,
        solves,
        south: SouthStep::Skipped(format!("Beltrami solve failed: {last_failure}")),
        big_face: big,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn beltrami_couplings_with_conformal_map_equal_cotangent_stiffness() {
        // The plane is the xy-projection of a flat patch: the map w -> surface
        // is a similarity, μ = 0, so the Beltrami element is the cotangent one.
        let plane = vec![[0.0, 0.0], [1.0, 0.2], [0.3, 0.9]];
        let surface: Vec<Vec3> = plane
            .iter()
            .map(|p| Vec3::new(2.0 * p[0], 2.0 * p[1], 0.0))
            .collect();
        let t = [[0u32, 1, 2]];
        let k = beltrami_couplings(&plane, &surface, &t)[0];
        let c = cotangent_couplings(&surface, &t)[0];
        for e in 0..3 {
            assert!((k[e] - c[e]).abs() < 1e-12, "{k:?} vs {c:?}");
        }
    }

    #[test]
    fn beltrami_coefficient_of_a_stretch_is_cancelled() {
        // Surface = plane stretched by 2 in x: μ = 1/3 for w -> surface.
        // The Beltrami stiffness then equals the cotangent stiffness of the
        // stretched triangle, expressed on the unstretched one.
        let plane = vec![[0.0, 0.0], [1.0, 0.1], [0.2, 0.7]];
        let surface: Vec<Vec3> = plane
            .iter()
            .map(|p| Vec3::new(2.0 * p[0], p[1], 0.0))
            .collect();
        let t = [[0u32, 1, 2]];
        let k = beltrami_couplings(&plane, &surface, &t)[0];
        let c = cotangent_couplings(&surface, &t)[0];
        // A_μ for this stretch is diag(1/2, 2) = √det(g) g⁻¹: the element is
        // exactly the cotangent stiffness of the stretched triangle.
        for e in 0..3 {
            assert!((k[e] - c[e]).abs() < 1e-12, "{k:?} vs {c:?}");
        }
    }

    #[test]
    fn cotangent_couplings_of_equilateral_triangle() {
        let s = 3f64.sqrt();
        let p = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(2.0, 0.0, 0.0),
            Vec3::new(1.0, s, 0.0),
        ];
        let k = cotangent_couplings(&p, &[[0, 1, 2]])[0];
        for e in k {
            assert!((e + 0.5 / s).abs() < 1e-12);
        }
    }
}
