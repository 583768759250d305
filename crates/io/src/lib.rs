//! empiq-io: mesh files in and out of empiquency.
//!
//! This crate is the only place that knows file formats: readers turn bytes into
//! an [`empiq_mesh::TriangleSoup`] (positions f64, triangles u32) with no
//! topology assumed, writers turn a soup back into bytes. Validation into a
//! closed genus-0 mesh is the caller's next step (`empiq_mesh::SphereMesh::from_soup`).
//!
//! ```
//! use empiq_io::{MeshFormat, read_mesh_from_bytes};
//!
//! let obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
//! let tetrahedron = read_mesh_from_bytes(obj, MeshFormat::Obj, "tetra.obj").unwrap();
//! assert_eq!(tetrahedron.soup.vertex_count(), 4);
//! assert!(empiq_mesh::SphereMesh::from_soup(tetrahedron.soup).is_ok());
//!
//! // Errors name the file and the line.
//! let broken = read_mesh_from_bytes(b"v 0 0 nan\n", MeshFormat::Obj, "bad.obj").unwrap_err();
//! assert!(broken.to_string().contains("bad.obj"));
//! ```
//!
//! # Formats
//!
//! | format | read | write | notes |
//! |---|---|---|---|
//! | OBJ | yes | yes | hand-written reader; vertex `i` of the file is position `i-1`, always |
//! | PLY | ASCII, binary LE, binary BE | ASCII, binary LE | named per-vertex f64 properties and RGB colours |
//! | OFF | yes | yes | `COFF`/`NOFF`/`STOFF` headers accepted, extra values ignored |
//! | STL | ASCII, binary | no | returned unwelded: 3 vertices per triangle |
//!
//! The format is told from the extension (case-insensitive) by [`read_mesh`] and
//! [`write_mesh`], or named with [`MeshFormat`].
//!
//! # Quirks handled
//!
//! - OBJ: `vt`/`vn` seams never split a vertex (`f 1/4/2` uses vertex 1 only);
//!   all objects and groups share one vertex list; negative (relative) indices;
//!   faces before the vertices they use; unreferenced vertices kept; polygons
//!   fan-triangulated; comments, `o`, `g`, `s`, `usemtl`, `mtllib`, `l`, `p` skipped.
//! - PLY: any count/index integer type, any numeric coordinate type;
//!   `vertex_indices` or `vertex_index`; a `tristrips` element decoded to
//!   triangles (strips split at -1, alternating winding); unknown elements and
//!   properties skipped; CRLF headers.
//! - OFF: comments anywhere, counts on the `OFF` line or the next, edge count
//!   ignored, face colours ignored.
//! - STL: binary is recognised by its size (84 + 50·n bytes), not by the
//!   `solid` prefix that many binary exporters also write.
//!
//! # PLY reader choice
//!
//! The PLY reader is hand-written rather than built on ply-rs-bw: it is faster
//! on the binary test meshes, it checks header counts against the bytes present
//! before allocating, and its errors carry byte offsets. The measurements are
//! in the `ply` module docs and `benches/load.rs`.
//!
//! # Error policy
//!
//! Readers never panic and never allocate beyond a constant times the file
//! size. Every failure is an [`IoError`] whose message names the file and the
//! line (text) or byte offset (binary) and, where relevant, the 0-based element
//! index: empty files, truncated data, binary garbage in a text file, NaN or
//! infinite coordinates (`vertex 17 has a non-finite coordinate (NaN)`), indices
//! out of range or negative, faces with fewer than 3 corners, header counts the
//! file cannot hold (rejected before allocating), unknown extensions, and OS
//! errors with the path. Non-finite values in *other* PLY properties are data
//! and are kept. Writers refuse what they could not store faithfully (see
//! [`write_mesh`]) and replace files atomically (see [`atomic`]).

pub mod atomic;
pub mod base64;
mod error;
mod format;
pub mod gltf;
mod obj;
mod off;
mod ply;
mod stl;
mod text;
mod write;

use std::path::{Path, PathBuf};

use empiq_mesh::TriangleSoup;

pub use error::{IoError, Location, Result};
pub use format::{MeshFormat, UnknownFormatName};
pub use write::{PlyEncoding, WriteOptions, write_mesh, write_mesh_to};

/// A named per-vertex value, e.g. a PLY `thickness` property.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexProperty {
    /// The property name as in the file.
    pub name: String,
    /// One value per vertex, in vertex order.
    pub values: Vec<f64>,
}

/// A mesh as read from a file, with what the file carried besides geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadedMesh {
    /// Positions and triangles, unvalidated.
    pub soup: TriangleSoup,
    /// PLY scalar vertex properties other than x, y, z (and `uchar` colours),
    /// in header order; empty for other formats.
    pub vertex_properties: Vec<VertexProperty>,
    /// Per-vertex RGB from PLY `uchar` `red`, `green`, `blue`, if all three exist.
    pub colors: Option<Vec<[u8; 3]>>,
    /// The format the data was read as.
    pub format: MeshFormat,
    /// The file read, or `None` for [`read_mesh_from_bytes`].
    pub path: Option<PathBuf>,
}

impl LoadedMesh {
    /// A mesh with geometry only.
    pub(crate) fn plain(soup: TriangleSoup, format: MeshFormat) -> Self {
        LoadedMesh {
            soup,
            vertex_properties: Vec::new(),
            colors: None,
            format,
            path: None,
        }
    }

    /// The values of the vertex property called `name`, if the file had it.
    pub fn vertex_property(&self, name: &str) -> Option<&[f64]> {
        self.vertex_properties
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.values.as_slice())
    }
}

/// Reads a mesh, choosing the format from the extension (case-insensitive).
pub fn read_mesh(path: impl AsRef<Path>) -> Result<LoadedMesh> {
    let path = path.as_ref();
    let format = MeshFormat::from_path(path).ok_or_else(|| IoError::UnknownFormat {
        path: path.to_path_buf(),
        extension: path.extension().map(|e| e.to_string_lossy().into_owned()),
    })?;
    read_mesh_as(path, format)
}

/// Reads a mesh in the given format, whatever the extension says.
///
/// The path `-` is standard input, read to its end (`path` is then `None`).
pub fn read_mesh_as(path: impl AsRef<Path>, format: MeshFormat) -> Result<LoadedMesh> {
    let path = path.as_ref();
    let io_error = |source| IoError::Io {
        path: path.to_path_buf(),
        source,
    };
    if is_standard_stream(path) {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut std::io::stdin().lock(), &mut bytes).map_err(io_error)?;
        return read_mesh_from_bytes(&bytes, format, "standard input");
    }
    let bytes = std::fs::read(path).map_err(io_error)?;
    let mut mesh = read_mesh_from_bytes(&bytes, format, &path.display().to_string())?;
    mesh.path = Some(path.to_path_buf());
    Ok(mesh)
}

/// Whether `path` is `-`, which the readers take as standard input and
/// [`atomic::write_atomic`] as standard output.
pub fn is_standard_stream(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// Reads a mesh from memory; `name_for_errors` stands for the file in messages.
pub fn read_mesh_from_bytes(
    bytes: &[u8],
    format: MeshFormat,
    name_for_errors: &str,
) -> Result<LoadedMesh> {
    if text::is_blank(bytes) {
        return Err(IoError::Empty {
            file: name_for_errors.to_owned(),
            what: "the file is empty",
        });
    }
    match format {
        MeshFormat::Obj => obj::read(bytes, name_for_errors),
        MeshFormat::Ply => ply::read(bytes, name_for_errors),
        MeshFormat::Off => off::read(bytes, name_for_errors),
        MeshFormat::Stl => stl::read(bytes, name_for_errors),
    }
}
