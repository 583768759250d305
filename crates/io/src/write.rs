//! Writing meshes: options, input checks shared by all writers, exact float text.
//!
//! Every writer refuses data it could not store faithfully (out-of-range
//! indices, non-finite coordinates, properties a format cannot carry) instead of
//! silently dropping or mangling it, so that "write then read" always gives back
//! bit-identical positions and triangles.

use std::fmt;
use std::io::Write;
use std::path::{Path, PathBuf};

use empiq_mesh::TriangleSoup;

use crate::atomic::write_atomic;
use crate::error::{IoError, Result};
use crate::{MeshFormat, VertexProperty, obj, off, ply};

/// How a PLY file is encoded when written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PlyEncoding {
    /// `format ascii 1.0`; values as shortest round-trip decimals.
    Ascii,
    /// `format binary_little_endian 1.0`; the compact default.
    #[default]
    BinaryLittleEndian,
}

/// What to write besides positions and triangles, and in which format.
#[derive(Clone, Copy, Debug, Default)]
pub struct WriteOptions<'a> {
    /// The format; `None` takes it from the file extension.
    pub format: Option<MeshFormat>,
    /// PLY encoding (ignored by other formats).
    pub ply_encoding: PlyEncoding,
    /// Named per-vertex values, written as PLY `double` properties in this
    /// order. Only PLY can carry them; other formats refuse a non-empty list.
    pub vertex_properties: &'a [VertexProperty],
    /// Per-vertex RGB colours, written as PLY `uchar red, green, blue`.
    /// Only PLY can carry them.
    pub colors: Option<&'a [[u8; 3]]>,
}

/// Writes `soup` to `path` atomically (see [`crate::atomic`]).
///
/// The format is `options.format`, or else told from the extension.
pub fn write_mesh(
    path: impl AsRef<Path>,
    soup: &TriangleSoup,
    options: &WriteOptions<'_>,
) -> Result<()> {
    let path = path.as_ref();
    let format = match options.format {
        Some(f) => f,
        None => MeshFormat::from_path(path).ok_or_else(|| IoError::UnknownFormat {
            path: path.to_path_buf(),
            extension: path.extension().map(|e| e.to_string_lossy().into_owned()),
        })?,
    };
    let name = path.display().to_string();
    check(soup, format, options, &name)?;
    write_atomic(path, |w| encode(w, soup, format, options))
}

/// Writes `soup` to any writer; `options.format` must be given.
///
/// I/O errors are reported against the name `"<stream>"`.
pub fn write_mesh_to(
    writer: &mut dyn Write,
    soup: &TriangleSoup,
    options: &WriteOptions<'_>,
) -> Result<()> {
    const NAME: &str = "<stream>";
    let format = options.format.ok_or_else(|| IoError::InvalidInput {
        file: NAME.to_owned(),
        message: "no format given (WriteOptions::format is None)".to_owned(),
    })?;
    check(soup, format, options, NAME)?;
    encode(writer, soup, format, options)
        .and_then(|()| writer.flush())
        .map_err(|source| IoError::Io {
            path: PathBuf::from(NAME),
            source,
        })
}

fn encode(
    w: &mut dyn Write,
    soup: &TriangleSoup,
    format: MeshFormat,
    options: &WriteOptions<'_>,
) -> std::io::Result<()> {
    match format {
        MeshFormat::Obj => obj::write(w, soup),
        MeshFormat::Off => off::write(w, soup),
        MeshFormat::Ply => ply::write(
            w,
            soup,
            options.vertex_properties,
            options.colors,
            options.ply_encoding,
        ),
        MeshFormat::Stl => unreachable!("check() refuses STL"),
    }
}

/// Refuses input that the format could not store or that would not read back.
fn check(
    soup: &TriangleSoup,
    format: MeshFormat,
    options: &WriteOptions<'_>,
    file: &str,
) -> Result<()> {
    let invalid = |message: String| IoError::InvalidInput {
        file: file.to_owned(),
        message,
    };
    if !format.is_writable() {
        return Err(IoError::WriteUnsupported {
            file: file.to_owned(),
            format,
        });
    }
    let n = soup.vertex_count();
    if n > u32::MAX as usize {
        return Err(invalid(format!(
            "{n} vertices exceed what 32-bit indices can address"
        )));
    }
    if let Some((v, p)) = soup
        .positions
        .iter()
        .enumerate()
        .find(|(_, p)| !p.iter().all(|c| c.is_finite()))
    {
        return Err(invalid(format!(
            "vertex {v} has a non-finite coordinate ({}, {}, {})",
            p.x, p.y, p.z
        )));
    }
    if let Some((t, tri)) = soup
        .triangles
        .iter()
        .enumerate()
        .find(|(_, t)| t.iter().any(|&i| i as usize >= n))
    {
        return Err(invalid(format!(
            "triangle {t} {tri:?} refers to a vertex beyond the {n} vertices"
        )));
    }
    let carries_extras = !options.vertex_properties.is_empty() || options.colors.is_some();
    if carries_extras && format != MeshFormat::Ply {
        return Err(invalid(format!(
            "{format} cannot carry per-vertex properties or colours; write PLY instead"
        )));
    }
    if let Some(colors) = options.colors.filter(|c| c.len() != n) {
        return Err(invalid(format!(
            "{} colours given for {n} vertices",
            colors.len()
        )));
    }
    let mut seen: Vec<&str> = vec!["x", "y", "z"];
    if options.colors.is_some() {
        seen.extend(["red", "green", "blue"]);
    }
    for prop in options.vertex_properties {
        let name = prop.name.as_str();
        if name.is_empty() || !name.bytes().all(|b| b.is_ascii_graphic()) {
            return Err(invalid(format!(
                "vertex property name {name:?} must be non-empty printable ASCII without spaces"
            )));
        }
        if seen.contains(&name) {
            return Err(invalid(format!(
                "vertex property {name:?} is given twice or clashes with a coordinate/colour"
            )));
        }
        seen.push(name);
        if prop.values.len() != n {
            return Err(invalid(format!(
                "vertex property {name:?} has {} values for {n} vertices",
                prop.values.len()
            )));
        }
    }
    Ok(())
}

/// Formats an f64 as the shortest decimal that parses back to the same bits.
///
/// Plain notation for magnitudes in [1e-5, 1e16) (and zero), scientific
/// notation otherwise so that 1e-300 does not print 300 zeros. `-0` keeps its
/// sign. Both forms are read by every OBJ/PLY/OFF parser we know of.
pub(crate) struct ExactF64(pub f64);

impl fmt::Display for ExactF64 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || (1e-5..1e16).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_f64_round_trips_extremes() {
        let values = [
            0.0,
            -0.0,
            0.1,
            1.0 / 3.0,
            -2.5e-7,
            1e-300,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -f64::MAX,
            123_456_789.123_456_79,
            1e16,
            std::f64::consts::PI,
        ];
        for v in values {
            let s = ExactF64(v).to_string();
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{v:e} printed as {s}");
            assert!(s.len() < 30, "{s}");
        }
    }
}
