//! empiq-mesh: the ground floor of empiquency.
//!
//! An index-based half-edge mesh of closed surfaces, its validation into a
//! [`SphereMesh`] (a type that proves "closed, manifold, oriented, one
//! component, genus 0"), welding, procedural shapes, and the geometric
//! operators the upper layers need (areas, normals, Laplacians, mass).
//!
//! Invariant: this crate knows nothing of files or serialisation. Readers live
//! in `empiq-io` and hand over a [`TriangleSoup`].
//!
//! ```
//! use empiq_mesh::{shapes, SphereMesh};
//! let mesh = SphereMesh::from_soup(shapes::icosphere(2)).unwrap();
//! assert_eq!(mesh.vertex_count(), 162);
//! assert_eq!(mesh.neighbours(0).len(), 5);
//! ```

pub mod geometry;
mod halfedge;
mod ids;
pub mod intrinsic;
pub mod laplacian;
pub mod shapes;
pub mod smoothing;
mod soup;
mod sphere_positions;
pub mod sums;
mod surface;
mod validate;
mod weld;

pub use halfedge::{HalfEdgeTopology, Outgoing};
pub use ids::{EdgeId, FaceId, HalfedgeId, VertexId};
pub use laplacian::{cotangent_laplacian, lumped_mass, uniform_laplacian};
pub use soup::{TriangleSoup, Vec3};
pub use sphere_positions::{SpherePositions, SpherePositionsError, UNIT_TOLERANCE};
pub use surface::{SurfaceComponent, SurfaceMesh, SurfaceShape};
pub use validate::{
    Examples, MAX_EXAMPLES, MeshKind, NonManifoldEdge, OrientationConflict, PositionsError,
    Problem, SphereMesh, TopologyReport, ValidMesh, ValidationError, Warning, analyze,
};
pub use weld::{WeldReport, weld};
