//! Which mesh format a file is in, told from its extension or named explicitly.
//!
//! Kept apart from the readers so the CLI can parse `--format` strings and list
//! the formats without touching any parser.

use std::fmt;
use std::path::Path;
use std::str::FromStr;

/// A mesh file format known to empiq-io.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MeshFormat {
    /// Wavefront OBJ (text). Read and written.
    Obj,
    /// Stanford PLY (ASCII, binary little- or big-endian). Read; written as
    /// ASCII or binary little-endian.
    Ply,
    /// Object File Format (text). Read and written.
    Off,
    /// STL (ASCII or binary). Read only: STL stores f32 and no shared vertices.
    Stl,
}

impl MeshFormat {
    /// All formats, in a stable order.
    pub const ALL: [MeshFormat; 4] = [
        MeshFormat::Obj,
        MeshFormat::Ply,
        MeshFormat::Off,
        MeshFormat::Stl,
    ];

    /// The format named by `path`'s extension (case-insensitive), if known.
    pub fn from_path(path: &Path) -> Option<MeshFormat> {
        path.extension()?.to_str()?.parse().ok()
    }

    /// The usual lower-case extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            MeshFormat::Obj => "obj",
            MeshFormat::Ply => "ply",
            MeshFormat::Off => "off",
            MeshFormat::Stl => "stl",
        }
    }

    /// Whether [`crate::write_mesh`] can write this format.
    pub fn is_writable(self) -> bool {
        !matches!(self, MeshFormat::Stl)
    }
}

impl fmt::Display for MeshFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            MeshFormat::Obj => "OBJ",
            MeshFormat::Ply => "PLY",
            MeshFormat::Off => "OFF",
            MeshFormat::Stl => "STL",
        })
    }
}

/// The error of parsing a [`MeshFormat`] name.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown mesh format {0:?}; expected obj, ply, off or stl")]
pub struct UnknownFormatName(pub String);

impl FromStr for MeshFormat {
    type Err = UnknownFormatName;

    /// Parses an extension or format name such as `"obj"`, `".PLY"` (case-insensitive).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let name = s.strip_prefix('.').unwrap_or(s);
        MeshFormat::ALL
            .into_iter()
            .find(|f| f.extension().eq_ignore_ascii_case(name))
            .ok_or_else(|| UnknownFormatName(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extension_is_case_insensitive() {
        assert_eq!(
            MeshFormat::from_path(Path::new("a/b.OBJ")),
            Some(MeshFormat::Obj)
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("x.Ply")),
            Some(MeshFormat::Ply)
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("x.off")),
            Some(MeshFormat::Off)
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("x.sTl")),
            Some(MeshFormat::Stl)
        );
        assert_eq!(MeshFormat::from_path(Path::new("x.obj.gz")), None);
        assert_eq!(MeshFormat::from_path(Path::new("noext")), None);
    }

    #[test]
    fn names_parse_and_print() {
        for f in MeshFormat::ALL {
            assert_eq!(f.extension().parse::<MeshFormat>(), Ok(f));
            assert_eq!(f.to_string().parse::<MeshFormat>(), Ok(f));
        }
        assert!(".ply".parse::<MeshFormat>().is_ok());
        assert_eq!(
            "xyz".parse::<MeshFormat>(),
            Err(UnknownFormatName("xyz".into()))
        );
    }
}
