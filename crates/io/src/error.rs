//! The single error type of empiq-io.
//!
//! Every reader and writer reports through [`IoError`] so that callers (the CLI,
//! the `.emq` writer) handle one type. Each variant carries the file's name and
//! a [`Location`] (a 1-based line for text, a 0-based byte offset for binary
//! data) so the message alone is enough to find the problem in the file.

use std::fmt;
use std::path::PathBuf;

use crate::MeshFormat;

/// Where in a file a problem was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// 1-based line number in a text file or a text header.
    Line(usize),
    /// 0-based byte offset from the start of the file (binary data).
    Byte(u64),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Line(n) => write!(f, "line {n}"),
            Location::Byte(n) => write!(f, "byte {n}"),
        }
    }
}

/// Everything that can go wrong while reading or writing a mesh file.
///
/// Element indices in messages (vertex, face, strip) are 0-based and count
/// elements in file order; vertex indices quoted from a file are shown as
/// written (1-based or negative for OBJ, 0-based elsewhere).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum IoError {
    /// The operating system failed to read or write the file.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file concerned.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },

    /// The format could not be told from the file name.
    #[error(
        "{}: cannot tell the mesh format from {}; expected .obj, .ply, .off or .stl \
         (or name the format with --format)",
        path.display(),
        describe_extension(path, extension.as_deref())
    )]
    UnknownFormat {
        /// The file concerned.
        path: PathBuf,
        /// Its extension, if it has one.
        extension: Option<String>,
    },

    /// The file holds nothing to read: zero bytes, only whitespace or comments,
    /// or no vertices at all.
    #[error("{file}: {what}")]
    Empty {
        /// Name of the file (or of the byte buffer) being read.
        file: String,
        /// What is missing, e.g. "the file is empty".
        what: &'static str,
    },

    /// A text statement or a value could not be understood.
    #[error("{file}: {at}: {message}")]
    Syntax {
        /// Name of the file being read.
        file: String,
        /// Where.
        at: Location,
        /// What was expected and what was found.
        message: String,
    },

    /// The header (PLY, OFF, STL) is missing, malformed or unsupported.
    #[error("{file}: {at}: invalid header: {message}")]
    Header {
        /// Name of the file being read.
        file: String,
        /// Where.
        at: Location,
        /// What is wrong.
        message: String,
    },

    /// The data stops before the header's promises are kept.
    #[error("{file}: {at}: the file ends early: {message}")]
    Truncated {
        /// Name of the file being read.
        file: String,
        /// Where the missing data should have been.
        at: Location,
        /// What was being read.
        message: String,
    },

    /// A vertex has a NaN or infinite coordinate.
    #[error("{file}: {at}: vertex {vertex} has a non-finite coordinate ({value})")]
    NonFiniteCoordinate {
        /// Name of the file being read.
        file: String,
        /// Where the vertex is stored.
        at: Location,
        /// 0-based vertex index.
        vertex: usize,
        /// The offending value (NaN, inf or -inf).
        value: f64,
    },

    /// A face refers to a vertex that does not exist (or a negative index).
    #[error(
        "{file}: {at}: {element} {element_index} refers to vertex {index}, {}",
        describe_range(*one_based, *vertex_count)
    )]
    IndexOutOfRange {
        /// Name of the file being read.
        file: String,
        /// Where the index is stored.
        at: Location,
        /// The kind of element holding the index ("face", "tristrip").
        element: &'static str,
        /// 0-based index of that element.
        element_index: usize,
        /// The index as written in the file.
        index: i64,
        /// How many vertices the file has.
        vertex_count: usize,
        /// Whether the file numbers vertices from 1 (OBJ).
        one_based: bool,
    },

    /// A face has fewer than three corners.
    #[error("{file}: {at}: face {face} has {corners} corner(s); a face needs at least 3")]
    TooFewCorners {
        /// Name of the file being read.
        file: String,
        /// Where the face is stored.
        at: Location,
        /// 0-based face index.
        face: usize,
        /// Number of corners found.
        corners: usize,
    },

    /// The header declares more elements than the rest of the file could hold.
    /// Raised before anything is allocated for them.
    #[error(
        "{file}: {at}: the header declares {count} {element} element(s), which need at least \
         {needed} bytes, but only {available} bytes follow"
    )]
    CountExceedsFile {
        /// Name of the file being read.
        file: String,
        /// Where the count is declared.
        at: Location,
        /// Element name ("vertex", "face", "triangle").
        element: String,
        /// The declared count.
        count: u64,
        /// The least number of bytes those elements need (saturating).
        needed: u64,
        /// The bytes actually left in the file.
        available: u64,
    },

    /// The data given to a writer cannot be stored faithfully.
    #[error("cannot write {file}: {message}")]
    InvalidInput {
        /// Name of the file being written.
        file: String,
        /// What is wrong with the data.
        message: String,
    },

    /// The format is read-only in empiq-io.
    #[error("cannot write {file}: writing {format} files is not supported")]
    WriteUnsupported {
        /// Name of the file being written.
        file: String,
        /// The format asked for.
        format: MeshFormat,
    },
}

fn describe_extension(path: &std::path::Path, extension: Option<&str>) -> String {
    match extension {
        Some(ext) => format!("the extension .{ext}"),
        None if crate::is_standard_stream(path) => {
            "- (standard input or output), which has no name".to_owned()
        }
        None => "a name without an extension".to_owned(),
    }
}

fn describe_range(one_based: bool, vertex_count: usize) -> String {
    match (one_based, vertex_count) {
        (_, 0) => "but no vertex is defined".to_owned(),
        (true, n) => format!("but with {n} vertices the valid indices are 1..={n} or -{n}..=-1"),
        (false, n) => format!("but with {n} vertices the valid indices are 0..={}", n - 1),
    }
}

/// Shorthand for results of this crate.
pub type Result<T, E = IoError> = std::result::Result<T, E>;
