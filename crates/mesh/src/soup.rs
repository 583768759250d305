//! The triangle soup: what a file gives us before any topology is known.
//!
//! Readers in `empiq-io` produce a [`TriangleSoup`]; validation turns it into a
//! [`crate::SphereMesh`] or explains why it cannot. Keeping the soup separate from
//! the half-edge structure lets us describe broken input (non-manifold edges,
//! out-of-range indices) that a half-edge mesh could not even represent.

/// A 3-vector of f64, used for positions, normals and directions.
pub type Vec3 = nalgebra::Vector3<f64>;

/// Vertex positions and triangles, exactly as read. No invariant is promised:
/// indices may be out of range, coordinates may be NaN, faces may repeat.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriangleSoup {
    /// Vertex positions, in file order.
    pub positions: Vec<Vec3>,
    /// Triangles as vertex indices, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleSoup {
    /// A soup from positions and triangles.
    pub fn new(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Self {
        Self {
            positions,
            triangles,
        }
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles.
    pub fn face_count(&self) -> usize {
        self.triangles.len()
    }
}
