//! The meshes that the project generates itself and keeps in `data/`.
//!
//! `cargo xtask data` writes them; a test regenerates them in memory and checks
//! that the committed files are byte-identical, so `data/` can never drift from
//! the code that defines it. Real meshes made by others are never bundled.

use empiq_io::{MeshFormat, WriteOptions};
use empiq_mesh::{TriangleSoup, shapes};

/// The seed of the bundled planet's relief.
pub const PLANET_SEED: u64 = 20_261_213;

/// One generated mesh: its file name under `data/`, and how to make it.
pub struct BundledMesh {
    /// File name under `data/`.
    pub file_name: &'static str,
    /// What it is, for the README of `data/`.
    pub description: &'static str,
    /// The generator.
    pub generate: fn() -> TriangleSoup,
}

/// Every bundled mesh.
pub const BUNDLED: [BundledMesh; 3] = [
    BundledMesh {
        file_name: "planet.obj",
        description: "icosphere level 5 (10,242 vertices) displaced by bumps at four scales and a fine grain; the demo mesh",
        generate: || shapes::planet(5, PLANET_SEED),
    },
    BundledMesh {
        file_name: "planet-small.obj",
        description: "icosphere level 3 (642 vertices) with the same relief; for fast tests",
        generate: || shapes::planet(3, PLANET_SEED),
    },
    BundledMesh {
        file_name: "icosphere-3.obj",
        description: "icosphere level 3 (642 vertices) on the unit sphere",
        generate: || shapes::icosphere(3),
    },
];

/// The bytes of a bundled mesh file, exactly as `cargo xtask data` writes them.
pub fn bundled_bytes(mesh: &BundledMesh) -> Result<Vec<u8>, empiq_io::IoError> {
    let mut bytes = Vec::new();
    let options = WriteOptions {
        format: Some(MeshFormat::Obj),
        ..WriteOptions::default()
    };
    empiq_io::write_mesh_to(&mut bytes, &(mesh.generate)(), &options)?;
    Ok(bytes)
}
