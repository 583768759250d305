//! Procedural test meshes (unit tests only): icospheres and deformations of
//! them that stress a parametrisation (stretch, bumps, a dumbbell neck).

use empiq_mesh::{SphereMesh, Vec3, shapes};

/// Positions and triangles of the unit icosphere of `level`.
pub(crate) fn icosphere(level: u32) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let soup = shapes::icosphere(level);
    (soup.positions, soup.triangles)
}

/// The icosphere of `level` with every vertex moved by `f`.
pub(crate) fn deformed(level: u32, f: impl Fn(&Vec3) -> Vec3) -> SphereMesh {
    let mut soup = shapes::icosphere(level);
    for p in &mut soup.positions {
        *p = f(p);
    }
    SphereMesh::from_soup(soup).expect("deformed icosphere is a sphere")
}

/// Ellipsoid with semi-axes 3, 1, 0.5.
pub(crate) fn ellipsoid(level: u32) -> SphereMesh {
    deformed(level, |p| Vec3::new(3.0 * p.x, p.y, 0.5 * p.z))
}

/// Icosphere with the shared radial bumps, stretched 2x along x.
pub(crate) fn bumpy(level: u32) -> SphereMesh {
    deformed(level, |p| {
        let q = p * empiq_testkit::bump(p, 0.25);
        Vec3::new(2.0 * q.x, q.y, q.z)
    })
}

/// Two lobes joined by a neck of radius 0.25 (a dumbbell).
pub(crate) fn dumbbell(level: u32) -> SphereMesh {
    deformed(level, |p| {
        let neck = 0.25 + 0.75 * (p.x * p.x).powf(0.5);
        Vec3::new(2.5 * p.x, p.y * neck, p.z * neck)
    })
}

/// A tube bent into a horseshoe: not star-shaped around its centroid, so
/// the central projection folds it.
pub(crate) fn horseshoe(level: u32) -> SphereMesh {
    deformed(level, |p| {
        let angle = 2.6 * p.x;
        let radius = 1.5 + 0.4 * p.y;
        Vec3::new(radius * angle.sin(), -radius * angle.cos(), 0.4 * p.z)
    })
}
