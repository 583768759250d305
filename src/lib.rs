//! empiquency: empirical mode decomposition of closed genus-0 triangle meshes.
//!
//! This crate only re-exports the layers, from the bottom up.
pub use empiq_emd as emd;
pub use empiq_io as io;
pub use empiq_mesh as mesh;
pub use empiq_render as render;
pub use empiq_sphere as sphere;
