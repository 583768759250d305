//! Per-face and whole-mesh geometric quantities.
//!
//! These take plain position and triangle slices rather than a mesh so that the
//! same code measures the surface and its parameter sphere. Units are those of
//! the positions (lengths, and lengths squared for areas).

use crate::soup::Vec3;

/// Area of each triangle.
pub fn face_areas(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<f64> {
    triangles
        .iter()
        .map(|t| 0.5 * corner_cross(positions, t).norm())
        .collect()
}

/// Unit normal of each triangle (counter-clockwise orientation); zero for a
/// degenerate triangle.
pub fn face_normals(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<Vec3> {
    triangles
        .iter()
        .map(|t| {
            let n = corner_cross(positions, t);
            let len = n.norm();
            if len > 0.0 { n / len } else { Vec3::zeros() }
        })
        .collect()
}

/// `(b - a) × (c - a)` for triangle `[a, b, c]`: twice the area times the normal.
#[inline]
pub fn corner_cross(positions: &[Vec3], t: &[u32; 3]) -> Vec3 {
    let [a, b, c] = t.map(|i| positions[i as usize]);
    (b - a).cross(&(c - a))
}

/// The area-weighted centroid of the surface: Σ A_f c_f / Σ A_f, where c_f is the
/// centroid of face f. Unlike the vertex mean it does not depend on how densely
/// a region is sampled. Falls back to the vertex mean when the total area is 0.
pub fn surface_centroid(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec3 {
    let mut weighted = Vec3::zeros();
    let mut total = 0.0;
    for t in triangles {
        let area = 0.5 * corner_cross(positions, t).norm();
        let c =
            (positions[t[0] as usize] + positions[t[1] as usize] + positions[t[2] as usize]) / 3.0;
        weighted += c * area;
        total += area;
    }
    if total > 0.0 {
        weighted / total
    } else {
        vertex_mean(positions)
    }
}

/// The mean of the vertex positions (zero for no vertices).
pub fn vertex_mean(positions: &[Vec3]) -> Vec3 {
    if positions.is_empty() {
        return Vec3::zeros();
    }
    positions.iter().fold(Vec3::zeros(), |acc, p| acc + p) / positions.len() as f64
}

/// Axis-aligned bounding box `(min, max)`; `None` for no vertices.
pub fn bounding_box(positions: &[Vec3]) -> Option<(Vec3, Vec3)> {
    let first = *positions.first()?;
    Some(
        positions
            .iter()
            .fold((first, first), |(lo, hi), p| (lo.inf(p), hi.sup(p))),
    )
}

/// Length of the bounding box diagonal (0 for no vertices).
pub fn bounding_box_diagonal(positions: &[Vec3]) -> f64 {
    bounding_box(positions).map_or(0.0, |(lo, hi)| (hi - lo).norm())
}

/// Puts back the `original` position of every vertex that no triangle uses:
/// such a vertex belongs to no surface, so a decomposition passes it through
/// and a rebuild must write it as it was read, bit for bit.
pub fn restore_unused_vertices(triangles: &[[u32; 3]], original: &[Vec3], positions: &mut [Vec3]) {
    let mut used = vec![false; positions.len()];
    for t in triangles {
        for &v in t {
            if let Some(u) = used.get_mut(v as usize) {
                *u = true;
            }
        }
    }
    for ((p, o), u) in positions.iter_mut().zip(original).zip(used) {
        if !u {
            *p = *o;
        }
    }
}
