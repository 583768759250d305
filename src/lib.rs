//! empiquency: empirical mode decomposition of closed genus-0 triangle meshes.
//!
//! This crate re-exports the layers, from the bottom up, runs the whole job as
//! one call ([`job`]), and defines the meshes bundled in `data/`. Its `tests/`
//! folder holds the end-to-end tests.

pub mod bundled;
pub mod export;
pub mod figures;
pub mod filter;
pub mod job;
pub mod overrides;
pub mod selection;
pub mod viewer;

pub use job::{Error, Job, Options, decompose_file};

pub use empiq_emd as emd;
pub use empiq_emq as emq;
pub use empiq_io as io;
pub use empiq_mesh as mesh;
pub use empiq_render as render;
pub use empiq_sphere as sphere;
