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

use crate::sums::{chunked_sum, chunked_sum_vec3};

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

/// Möbius balancing: repeatedly applies the Möbius map that sends the current
/// vertex centroid `c` to the origin (damped by halving when the centroid does
/// not shrink) until `|c| <= tolerance` or `max_iterations`. Returns the
/// number of maps applied. Points must be unit vectors.
pub(crate) fn mobius_balance(points: &mut [Vec3], tolerance: f64, max_iterations: usize) -> usize {
    if points.is_empty() {
        return 0;
    }
    let n = points.len() as f64;
    let mut centroid = chunked_sum_vec3(points) / n;
    let mut applied = 0;
    let mut trial = vec![Vec3::zeros(); points.len()];
    while applied < max_iterations && centroid.norm() > tolerance {
        let mut step = 1.0;
        let mut accepted = false;
        for _ in 0..30 {
            let c = centroid * step;
            trial
                .par_iter_mut()
                .zip(points.par_iter())
                .for_each(|(t, x)| *t = translate_to_origin(x, &c));
            let next = chunked_sum_vec3(&trial) / n;
            if next.norm().is_finite() && next.norm() < centroid.norm() {
                points.copy_from_slice(&trial);
                centroid = next;
                accepted = true;
                break;
            }
            step *= 0.5;
        }
        if !accepted {
            break;
        }
        applied += 1;
    }
    applied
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
        let before = (chunked_sum_vec3(&points) / 500.0).norm();
        assert!(before > 0.8);
        let steps = mobius_balance(&mut points, 1e-10, 200);
        assert!(steps > 0);
        let after = (chunked_sum_vec3(&points) / 500.0).norm();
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
