//! empiq-mesh: the ground floor of empiquency.
//!
//! An index-based half-edge mesh of closed surfaces, its validation into a
//! [`SphereMesh`] (a type that proves "closed, manifold, one component, genus 0"),
//! welding, and the geometric operators the upper layers need (areas, normals,
//! Laplacians, mass). This crate knows nothing of files or serialisation.

mod soup;

pub use soup::{TriangleSoup, Vec3};
