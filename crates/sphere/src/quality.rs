//! Quality measures of a spherical parametrisation, shared by every method.
//!
//! Why one module: the report of each method, the `external` check and the
//! tests must measure flips and distortion the same way.
//!
//! Conventions:
//! - a face `[a, b, c]` (counter-clockwise seen from outside) is *flipped* when
//!   `det[a, b, c] = a · (b × c) <= 0` on the sphere;
//! - angles on the sphere are the corner angles of the *chord* triangle (the
//!   flat triangle through the three unit vectors), as in Choi et al.'s
//!   `angle_distortion`; the spherical angle exceeds it by O(edge²);
//! - area distortion is the mean over faces of `|ln(a_sphere / a_surface)|`
//!   with each family of chord/face areas normalised to sum 1; faces with a
//!   zero area on either side are left out and counted in `degenerate_faces`.

use empiq_mesh::Vec3;
use rayon::prelude::*;

use empiq_mesh::sums::{chunked_sum, chunked_sum_vec3};

/// How good a map onto the unit sphere is (see the module docs for conventions).
#[derive(Clone, Debug, PartialEq)]
pub struct Quality {
    /// Faces with `a · (b × c) <= 0` on the sphere.
    pub flipped_triangles: usize,
    /// Mean over all corners of |surface angle − sphere chord angle|, degrees.
    pub mean_angle_distortion_deg: f64,
    /// Maximum over all corners of the same, degrees.
    pub max_angle_distortion_deg: f64,
    /// Mean over faces of |ln(area ratio)|, total areas normalised to 1.
    pub mean_log_area_ratio: f64,
    /// |vertex centroid| of the sphere positions.
    pub centroid_distance: f64,
    /// Faces left out of the area measure because an area is zero.
    pub degenerate_faces: usize,
}

/// `det[a, b, c] = a · (b × c)`, evaluated as `a · ((b − a) × (c − a))`
/// (equal in exact arithmetic) so that its rounding error scales with the
/// triangle's size rather than with |a||b||c|: the direct form gives random
/// signs for triangles with edges below ~1e-8 on the unit sphere.
pub(crate) fn orientation(a: &Vec3, b: &Vec3, c: &Vec3) -> f64 {
    a.dot(&(b - a).cross(&(c - a)))
}

/// The three corner angles (radians) of the triangle `p`.
fn corner_angles(p: [&Vec3; 3]) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (k, angle) in out.iter_mut().enumerate() {
        let u = p[(k + 1) % 3] - p[k];
        let v = p[(k + 2) % 3] - p[k];
        *angle = u.cross(&v).norm().atan2(u.dot(&v));
    }
    out
}

/// Per-face measures: (sum of |angle errors|, max angle error, surface area,
/// chord area, flipped).
fn face_measures(surface: &[Vec3], sphere: &[Vec3], tri: &[u32; 3]) -> (f64, f64, f64, f64, bool) {
    let s = [
        &surface[tri[0] as usize],
        &surface[tri[1] as usize],
        &surface[tri[2] as usize],
    ];
    let q = [
        &sphere[tri[0] as usize],
        &sphere[tri[1] as usize],
        &sphere[tri[2] as usize],
    ];
    let (a, b) = (corner_angles(s), corner_angles(q));
    let errors = [
        (a[0] - b[0]).abs(),
        (a[1] - b[1]).abs(),
        (a[2] - b[2]).abs(),
    ];
    let surface_area = 0.5 * (s[1] - s[0]).cross(&(s[2] - s[0])).norm();
    let chord_area = 0.5 * (q[1] - q[0]).cross(&(q[2] - q[0])).norm();
    let det = orientation(q[0], q[1], q[2]);
    let flipped = det <= 0.0 || det.is_nan();
    (
        errors[0] + errors[1] + errors[2],
        errors[0].max(errors[1]).max(errors[2]),
        surface_area,
        chord_area,
        flipped,
    )
}

/// Counts faces with `det <= 0` (or NaN) on the sphere.
pub(crate) fn count_flips(sphere: &[Vec3], triangles: &[[u32; 3]]) -> usize {
    triangles
        .par_iter()
        .filter(|t| {
            let (a, b, c) = (
                &sphere[t[0] as usize],
                &sphere[t[1] as usize],
                &sphere[t[2] as usize],
            );
            let det = orientation(a, b, c);
            det <= 0.0 || det.is_nan()
        })
        .count()
}

/// Measures `sphere` (one unit vector per surface vertex) against the surface.
/// Lengths must match (checked by the public wrappers).
pub(crate) fn measure(surface: &[Vec3], triangles: &[[u32; 3]], sphere: &[Vec3]) -> Quality {
    let per_face: Vec<(f64, f64, f64, f64, bool)> = triangles
        .par_iter()
        .map(|t| face_measures(surface, sphere, t))
        .collect();
    let corners = 3.0 * triangles.len().max(1) as f64;
    let angle_sum = chunked_sum(&per_face, |m| m.0);
    let angle_max = per_face.iter().map(|m| m.1).fold(0.0, f64::max);
    let surface_total = chunked_sum(&per_face, |m| m.2);
    let chord_total = chunked_sum(&per_face, |m| m.3);
    let usable = |m: &(f64, f64, f64, f64, bool)| m.2 > 0.0 && m.3 > 0.0;
    let log_sum = chunked_sum(&per_face, |m| {
        if usable(m) {
            ((m.3 / chord_total) / (m.2 / surface_total)).ln().abs()
        } else {
            0.0
        }
    });
    let usable_count = per_face.iter().filter(|m| usable(m)).count();
    let centroid = chunked_sum_vec3(sphere) / sphere.len().max(1) as f64;
    Quality {
        flipped_triangles: per_face.iter().filter(|m| m.4).count(),
        mean_angle_distortion_deg: (angle_sum / corners).to_degrees(),
        max_angle_distortion_deg: angle_max.to_degrees(),
        mean_log_area_ratio: if usable_count > 0 {
            log_sum / usable_count as f64
        } else {
            0.0
        },
        centroid_distance: centroid.norm(),
        degenerate_faces: triangles.len() - usable_count,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::icosphere;

    #[test]
    fn identity_map_of_unit_sphere_is_perfect() {
        let (positions, triangles) = icosphere(2);
        let q = measure(&positions, &triangles, &positions);
        assert_eq!(q.flipped_triangles, 0);
        assert!(q.mean_angle_distortion_deg < 1e-12 && q.max_angle_distortion_deg < 1e-12);
        assert!(q.mean_log_area_ratio < 1e-12);
        assert!(q.centroid_distance < 1e-12);
        assert_eq!(q.degenerate_faces, 0);
    }

    #[test]
    fn orientation_of_tiny_triangles_is_exact_enough() {
        let a = Vec3::new(0.3, -0.2, 0.9).normalize();
        let (u, v) = (Vec3::new(0.9, 0.3, -0.23), Vec3::new(-0.2, 0.95, -0.0));
        for scale in [1e-3, 1e-6, 1e-9, 1e-11] {
            let b = (a + u * scale).normalize();
            let c = (a + v * scale).normalize();
            let expected = a.dot(&u.cross(&v)).signum();
            assert_eq!(orientation(&a, &b, &c).signum(), expected, "scale {scale}");
            assert_eq!(orientation(&a, &c, &b).signum(), -expected, "scale {scale}");
        }
    }

    #[test]
    fn mirrored_sphere_flips_every_face() {
        let (positions, triangles) = icosphere(1);
        let mirrored: Vec<Vec3> = positions
            .iter()
            .map(|p| Vec3::new(-p.x, p.y, p.z))
            .collect();
        let q = measure(&positions, &triangles, &mirrored);
        assert_eq!(q.flipped_triangles, triangles.len());
        assert_eq!(count_flips(&mirrored, &triangles), triangles.len());
    }

    #[test]
    fn scaling_the_surface_changes_nothing_but_stretching_does() {
        let (positions, triangles) = icosphere(2);
        let scaled: Vec<Vec3> = positions.iter().map(|p| p * 7.0).collect();
        let q = measure(&scaled, &triangles, &positions);
        assert!(q.mean_angle_distortion_deg < 1e-10 && q.mean_log_area_ratio < 1e-10);
        let stretched: Vec<Vec3> = positions
            .iter()
            .map(|p| Vec3::new(3.0 * p.x, p.y, p.z))
            .collect();
        let q = measure(&stretched, &triangles, &positions);
        assert!(q.mean_angle_distortion_deg > 1.0, "{q:?}");
        assert!(q.mean_log_area_ratio > 0.05, "{q:?}");
    }
}
