//! Stereographic projections and Möbius balancing.
//!
//! Why: the planar methods (FLASH, Tutte) work in the complex plane and reach
//! the sphere through inverse stereographic projection; the conformal
//! automorphisms of the sphere (Möbius maps) then move the vertices so that
//! their centroid sits at the origin without changing any angle.
//!
//! Conventions (as in Choi, Lam & Lui 2015):
//! - north projection: `z = (x + i y) / (1 - s_z)`, its inverse
//!   `S(z) = (2 Re z, 2 Im z, |z|² - 1) / (1 + |z|²)`; `z = 0` is the south pole;
//! - south projection: `w = (x + i y) / (1 + s_z)`, its inverse
//!   `(2 Re w, 2 Im w, 1 - |w|²) / (1 + |w|²)`; `w = 0` is the north pole.

use empiq_mesh::Vec3;
use rayon::prelude::*;

use empiq_mesh::sums::{chunked_sum, chunked_sum_of};

/// Inverse of the projection from the north pole: plane point -> unit sphere.
pub(crate) fn inverse_north(z: [f64; 2]) -> Vec3 {
    let r2 = z[0] * z[0] + z[1] * z[1];
    if r2.is_infinite() {
        return Vec3::new(0.0, 0.0, 1.0);
    }
    Vec3::new(2.0 * z[0], 2.0 * z[1], r2 - 1.0) / (1.0 + r2)
}

/// Projection from the south pole: unit sphere -> plane (`w = 0` at the north pole).
pub(crate) fn south_projection(p: &Vec3) -> [f64; 2] {
    let d = 1.0 + p.z;
    [p.x / d, p.y / d]
}

/// Inverse of the projection from the south pole.
pub(crate) fn inverse_south(w: [f64; 2]) -> Vec3 {
    let r2 = w[0] * w[0] + w[1] * w[1];
    if r2.is_infinite() {
        return Vec3::new(0.0, 0.0, -1.0);
    }
    Vec3::new(2.0 * w[0], 2.0 * w[1], 1.0 - r2) / (1.0 + r2)
}

/// Subtracts the vertex mean of planar points (deterministic chunked sum).
pub(crate) fn centre_plane(z: &mut [[f64; 2]]) {
    if z.is_empty() {
        return;
    }
    let n = z.len() as f64;
    let mx = chunked_sum(z, |p| p[0]) / n;
    let my = chunked_sum(z, |p| p[1]) / n;
    z.par_iter_mut().for_each(|p| {
        p[0] -= mx;
        p[1] -= my;
    });
}

/// The hyperbolic translation of the ball that maps `c` (|c| < 1) to the
/// origin, restricted to the unit sphere:
/// `f_c(x) = (1 - |c|²)(x - c) / |x - c|² - c`. It is a Möbius map of the
/// sphere (conformal, orientation preserving).
fn translate_to_origin(x: &Vec3, c: &Vec3) -> Vec3 {
    let d = x - c;
    let p = d * ((1.0 - c.norm_squared()) / d.norm_squared()) - c;
    // Rounding keeps |p| = 1 only approximately: renormalise.
    p / p.norm()
}

/// Mean of `f_c(x)` over the points.
fn transformed_centroid(points: &[Vec3], c: &Vec3) -> Vec3 {
    chunked_sum_of(points, Vec3::zeros(), |x| translate_to_origin(x, c)) / points.len() as f64
}

/// Möbius balancing: finds the hyperbolic translation `f_c` (`|c| < 1`)
/// that puts the vertex centroid of `f_c(points)` at the origin, by damped
/// Newton iteration on `F(c) = mean f_c(x)` (Jacobian by forward differences,
/// step halved until `|F|` decreases and `|c| < 1`), then applies it. Every
/// orientation-preserving Möbius map is a rotation after some `f_c`, so one
/// such map suffices. Stops when `|F| <= tolerance`, after `max_iterations`
/// Newton steps, or when no step decreases `|F|`. Returns the Newton steps
/// taken. Points must be unit vectors.
pub(crate) fn mobius_balance(points: &mut [Vec3], tolerance: f64, max_iterations: usize) -> usize {
    if points.is_empty() {
        return 0;
    }
    let mut c = Vec3::zeros();
    let mut residual = transformed_centroid(points, &c);
    let mut steps = 0;
    while steps < max_iterations && residual.norm() > tolerance {
        let h = 1e-7 * (1.0 - c.norm()).max(1e-9);
        let mut jacobian = nalgebra::Matrix3::zeros();
        for k in 0..3 {
            let mut shifted = c;
            shifted[k] += h;
            jacobian.set_column(
                k,
                &((transformed_centroid(points, &shifted) - residual) / h),
            );
        }
        // Fall back to the fixed-point direction (move c towards the centroid).
        let delta = jacobian.lu().solve(&(-residual)).unwrap_or(residual);
        let mut t = 1.0;
        let mut accepted = None;
        while t > 1e-6 {
            let trial = c + delta * t;
            if trial.norm() < 1.0 - 1e-12 {
                let r = transformed_centroid(points, &trial);
                if r.norm() < residual.norm() {
                    accepted = Some((trial, r));
                    break;
                }
            }
            t *= 0.5;
        }
        let Some((next, r)) = accepted else { break };
        c = next;
        residual = r;
        steps += 1;
    }
    points
        .par_iter_mut()
        .for_each(|x| *x = translate_to_origin(x, &c));
    steps
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn projections_invert_each_other() {
        for z in [[0.0, 0.0], [0.3, -2.0], [10.0, 4.0], [-1e-3, 5e-4]] {
            let p = inverse_north(z);
            assert!((p.norm() - 1.0).abs() < 1e-14);
            let r2 = z[0] * z[0] + z[1] * z[1];
            if r2 == 0.0 {
                continue; // the south pole has no finite south chart coordinate
            }
            // w = 1 / conj(z) for the same sphere point.
            let w = south_projection(&p);
            // (relative: 1 + s_z cancels near the south pole)
            let scale = 1.0 / r2.sqrt();
            assert!(
                (w[0] - z[0] / r2).abs() < 1e-9 * scale && (w[1] - z[1] / r2).abs() < 1e-9 * scale
            );
            let back = inverse_south(w);
            assert!((back - p).norm() < 1e-12, "{z:?}");
        }
        assert_eq!(inverse_north([0.0, 0.0]), Vec3::new(0.0, 0.0, -1.0));
    }

    #[test]
    fn balancing_centres_a_crowded_cloud_and_keeps_unit_length() {
        // Points crowded around the south pole.
        let mut points: Vec<Vec3> = (0..500)
            .map(|i| {
                let t = i as f64 * 0.618_033_988_75;
                let r = 0.3 * ((i as f64 + 0.5) / 500.0).sqrt();
                inverse_north([
                    r * (t * std::f64::consts::TAU).cos(),
                    r * (t * std::f64::consts::TAU).sin(),
                ])
            })
            .collect();
        let centroid = |p: &[Vec3]| p.iter().fold(Vec3::zeros(), |a, b| a + b) / p.len() as f64;
        let before = centroid(&points).norm();
        assert!(before > 0.8);
        let steps = mobius_balance(&mut points, 1e-10, 50);
        assert!(steps > 0);
        let after = centroid(&points).norm();
        assert!(after < 1e-10, "centroid {after}");
        assert!(points.iter().all(|p| (p.norm() - 1.0).abs() < 1e-12));
    }

    #[test]
    fn mobius_map_preserves_angles() {
        let c = Vec3::new(0.2, -0.4, 0.5);
        let x = Vec3::new(0.0, 0.6, 0.8);
        let h = 1e-6;
        let t1 = Vec3::new(1.0, 0.0, 0.0);
        let t2 = Vec3::new(0.0, 0.8, -0.6);
        let y1 = (x + t1 * h).normalize();
        let y2 = (x + t2 * h).normalize();
        let fx = translate_to_origin(&x, &c);
        let d1 = translate_to_origin(&y1, &c) - fx;
        let d2 = translate_to_origin(&y2, &c) - fx;
        let angle = d1.angle(&d2);
        assert!((angle - (y1 - x).angle(&(y2 - x))).abs() < 1e-5, "{angle}");
    }
}
