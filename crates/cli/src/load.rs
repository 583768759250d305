//! Reading a mesh file into a validated [`SphereMesh`], shared by every
//! subcommand that takes a mesh, so they all accept the same `--format` and
//! `--weld` options and fail with the same messages.

use std::path::Path;

use clap::Args;
use empiq_io::{LoadedMesh, MeshFormat};
use empiq_mesh::{SphereMesh, WeldReport};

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
    /// Reads (and welds, when asked) without validating.
    pub fn read(&self, path: &Path) -> Result<ReadMesh, Failure> {
        let mut loaded = match self.format {
            Some(format) => empiq_io::read_mesh_as(path, format)?,
            None => empiq_io::read_mesh(path)?,
        };
        let weld = self.weld.map(|eps| {
            if !(eps >= 0.0 && eps.is_finite()) {
                return Err(Failure::invalid(format!(
                    "--weld needs a finite epsilon of at least 0, not {eps}"
                )));
            }
            let (soup, report) = empiq_mesh::weld(&loaded.soup, eps);
            loaded.soup = soup;
            Ok(report)
        });
        let weld = weld.transpose()?;
        Ok(ReadMesh { loaded, weld })
    }

    /// Reads and validates into a closed genus-0 mesh.
    pub fn read_sphere_mesh(&self, path: &Path) -> Result<(SphereMesh, ReadMesh), Failure> {
        let read = self.read(path)?;
        let mesh = SphereMesh::from_soup(read.loaded.soup.clone()).map_err(|e| {
            let hint = if read.loaded.format == MeshFormat::Stl && self.weld.is_none() {
                " (an STL file is a triangle soup: try --weld)"
            } else {
                ""
            };
            Failure::invalid(format!("{}: {e}{hint}", path.display()))
        })?;
        Ok((mesh, read))
    }
}
