//! Reading a mesh file into a validated [`SphereMesh`], shared by every
//! subcommand that takes a mesh, so they all accept the same `--format` and
//! `--weld` options and fail with the same messages.

use std::path::Path;

use clap::Args;
use empiq_io::{LoadedMesh, MeshFormat};
use empiq_mesh::{SphereMesh, WeldReport};
use empiquency::job::{self, ReadOptions};

use crate::failure::Failure;

/// Options for reading a mesh.
#[derive(Args, Clone, Debug, Default)]
pub struct MeshInput {
    /// Read the file as this format instead of guessing from the extension.
    #[arg(long, value_name = "obj|ply|off|stl")]
    pub format: Option<MeshFormat>,
    /// Merge vertices with equal coordinates (`--weld`), or within EPS (`--weld=EPS`), before validating.
    /// Needed for STL triangle soups. Merging can create non-manifold edges.
    #[arg(long, value_name = "EPS", num_args = 0..=1, require_equals = true, default_missing_value = "0")]
    pub weld: Option<f64>,
}

/// A file read, possibly welded, not yet validated.
pub struct ReadMesh {
    /// What the reader returned (the soup is the welded one when welding was asked for).
    pub loaded: LoadedMesh,
    /// What welding did, when asked for.
    pub weld: Option<WeldReport>,
}

impl MeshInput {
    /// The library's read options these flags select.
    pub fn options(&self) -> ReadOptions {
        ReadOptions {
            format: self.format,
            weld: self.weld,
        }
    }

    /// Reads (and welds, when asked) without validating.
    pub fn read(&self, path: &Path) -> Result<ReadMesh, Failure> {
        let (loaded, weld) = job::read_soup(path, &self.options())?;
        Ok(ReadMesh { loaded, weld })
    }

    /// Reads and validates into a closed genus-0 mesh.
    pub fn read_sphere_mesh(&self, path: &Path) -> Result<(SphereMesh, ReadMesh), Failure> {
        let job::ReadMesh { mesh, loaded, weld } = job::read_mesh(path, &self.options())?;
        Ok((mesh, ReadMesh { loaded, weld }))
    }
}
