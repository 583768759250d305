//! The error type of the `.emq` reader, writer and conversions.
//!
//! Kept apart from the mesh readers' [`empiq_io::IoError`] because an `.emq` has
//! its own vocabulary (sections, checksums, channels) and the messages must
//! name it: every decoding variant carries the file name and, where a place in
//! the file is involved, its 0-based byte offset and the section concerned.

use std::path::PathBuf;

use empiq_mesh::ValidationError;

/// Everything that can go wrong with an `.emq` file or its conversions.
///
/// Byte offsets are 0-based from the start of the file; element indices
/// (vertex, face, IMF, channel) are 0-based.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum EmqError {
    /// The operating system failed to read or write the file.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file concerned.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },

    /// The file is shorter than the fixed 64-byte header.
    #[error("{file}: not an .emq file: it has {length} bytes, fewer than the 64-byte header")]
    TooShort {
        /// Name of the file being read.
        file: String,
        /// Its length in bytes.
        length: u64,
    },

    /// The first 8 bytes are not the `.emq` magic number.
    #[error(
        "{file}: byte 0: not an .emq file (the first bytes are {found}, expected 89 45 4d 51 0d 0a 1a 0a)"
    )]
    BadMagic {
        /// Name of the file being read.
        file: String,
        /// The first bytes found, in hex.
        found: String,
    },

    /// The format version is not one this build reads.
    #[error(
        "{file}: byte 8: .emq format {major}.{minor} is not supported: {}",
        describe_version(*major)
    )]
    UnsupportedVersion {
        /// Name of the file being read.
        file: String,
        /// The file's major version.
        major: u16,
        /// The file's minor version.
        minor: u16,
    },

    /// The header's file length disagrees with the data present.
    #[error(
        "{file}: byte 16: the header says the file has {declared} bytes but {actual} are present \
         ({})",
        if actual < declared { "the file is truncated" } else { "extra bytes follow the data" }
    )]
    LengthMismatch {
        /// Name of the file being read.
        file: String,
        /// The length the header declares.
        declared: u64,
        /// The bytes actually present.
        actual: u64,
    },

    /// The fixed header or the section table is malformed.
    #[error("{file}: byte {offset}: invalid header: {message}")]
    Header {
        /// Name of the file being read.
        file: String,
        /// Where the offending field is.
        offset: u64,
        /// What is wrong.
        message: String,
    },

    /// A CRC-32 does not match the bytes it covers (the file is corrupted).
    #[error(
        "{file}: byte {offset}: checksum mismatch in {region} ({length} bytes): stored {stored:#010x}, \
         computed {computed:#010x}; the file is corrupted"
    )]
    Checksum {
        /// Name of the file being read.
        file: String,
        /// What the checksum covers, e.g. "the header and section table",
        /// "the payload" or "section imfs (channel 0)".
        region: String,
        /// First byte of the covered region.
        offset: u64,
        /// Length of the covered region.
        length: u64,
        /// The checksum recorded in the file.
        stored: u32,
        /// The checksum of the bytes present.
        computed: u32,
    },

    /// A section is misplaced, has the wrong shape or type, is missing or repeated.
    #[error("{file}: byte {offset}: {section}: {message}")]
    Section {
        /// Name of the file being read.
        file: String,
        /// The section, e.g. "section positions" or "section table entry 3".
        section: String,
        /// Where the section (or its table entry) is.
        offset: u64,
        /// What is wrong.
        message: String,
    },

    /// The JSON metadata cannot be parsed or holds an invalid value.
    #[error("{file}: byte {offset}: metadata: {message}")]
    Metadata {
        /// Name of the file being read.
        file: String,
        /// Where the problem is (the metadata section's start if unknown).
        offset: u64,
        /// What is wrong, with the JSON path of the field.
        message: String,
    },

    /// Counts recorded in different places disagree.
    #[error("{file}: inconsistent file: {message}")]
    Inconsistent {
        /// Name of the file being read.
        file: String,
        /// Which counts disagree.
        message: String,
    },

    /// A face refers to a vertex that does not exist.
    #[error(
        "{file}: byte {offset}: face {face} corner {corner} refers to vertex {index}, but the mesh \
         has {vertex_count} vertices"
    )]
    FaceIndex {
        /// Name of the file being read.
        file: String,
        /// Where the index is stored.
        offset: u64,
        /// 0-based face index.
        face: u64,
        /// 0, 1 or 2.
        corner: u32,
        /// The index found.
        index: u32,
        /// The mesh's vertex count.
        vertex_count: u64,
    },

    /// A stored value is NaN or infinite.
    #[error("{file}: byte {offset}: {section} row {row} column {column} is not finite ({value})")]
    NonFinite {
        /// Name of the file being read.
        file: String,
        /// The section, e.g. "section residual (channel 2)".
        section: String,
        /// Where the value is stored.
        offset: u64,
        /// 0-based row (vertex for positions, IMF for IMFs).
        row: u64,
        /// 0-based column (coordinate for positions, vertex for IMFs).
        column: u64,
        /// The value found.
        value: f64,
    },

    /// The writer was given data that it cannot store faithfully or that
    /// would not load back.
    #[error("cannot write {target}: {message}")]
    Invalid {
        /// The file (or "the .emq encoding" for [`crate::encode_emq`]).
        target: String,
        /// What is wrong with the data.
        message: String,
    },

    /// [`crate::EmqFile::from_parts`] was given parts that do not fit together.
    #[error("cannot assemble an .emq file: {message}")]
    Parts {
        /// Which parts disagree.
        message: String,
    },

    /// The stored mesh is not a closed genus-0 surface.
    #[error("the mesh stored in the .emq file is not usable: {0}")]
    Mesh(#[source] ValidationError),

    /// The file stores a mesh without a parameter sphere (format 3.0), and the
    /// operation needs one.
    #[error("the .emq file stores a mesh without a parameter sphere ({shape}); {what} needs one")]
    NoSphere {
        /// The stored mesh's shape.
        shape: String,
        /// The operation that needs the sphere.
        what: String,
    },

    /// The stored sphere is not one finite unit vector per vertex.
    #[error("the sphere stored in the .emq file is not usable: {0}")]
    Sphere(#[source] empiq_mesh::SpherePositionsError),

    /// Positions were asked for with unsuitable channel values.
    #[error("cannot rebuild positions: {message}")]
    Rebuild {
        /// What is wrong.
        message: String,
    },
}

fn describe_version(major: u16) -> &'static str {
    if major == 0 {
        "version 0 does not exist; the header is damaged"
    } else {
        "the file was written by a newer empiquency; this build reads formats 1.x, 2.x and 3.x (upgrade to read it)"
    }
}
