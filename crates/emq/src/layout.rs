//! The byte layout of an `.emq` file: header, section table, section kinds.
//!
//! One place holds every offset and constant of `docs/emq-format.md`, so the
//! writer and the reader cannot drift apart. Everything is little-endian.
//!
//! ```text
//! [0, 64)                     fixed header (CRC'd with the table)
//! [64, 64 + n·entry_size)     section table, n entries
//! [payload_offset, file end)  payload: sections at 8-aligned offsets, zero padding
//! ```

/// The first 8 bytes of every `.emq` file: `\x89EMQ\r\n\x1a\n`. The high byte
/// and the CR LF / EOF / LF sequence catch 7-bit and text-mode transfers (as PNG).
pub const MAGIC: [u8; 8] = [0x89, b'E', b'M', b'Q', b'\r', b'\n', 0x1a, b'\n'];

/// The major format version of plain decompositions, which this build writes
/// and reads.
pub const FORMAT_MAJOR: u16 = 1;
/// The highest minor format version of major 1 this build writes (it reads
/// every 1.x). It writes the lowest minor that holds a file's contents
/// (`minor_for`).
pub const FORMAT_MINOR: u16 = 4;
/// The major version of noise-assisted decompositions (2.0): their IMFs and
/// residual are ensemble means, not an exact sifting split, so a 1.x reader,
/// which would take them as lossless, refuses them by their major version.
pub const ENSEMBLE_MAJOR: u16 = 2;
/// The major version of meshes without a parameter sphere (3.0): open meshes,
/// several components, any genus, decomposed on the surface. An earlier
/// reader would take such a file for a sphere mesh, so it refuses it by its
/// major version.
pub const SURFACE_MAJOR: u16 = 3;

/// The (major, minor) version `file` is written as: 3.0 for a mesh without a
/// sphere (which holds everything of 2.0), 2.0 for an ensemble (which holds
/// everything of 1.4), else 1.[`minor_for`].
pub fn version_for(file: &crate::EmqFile) -> (u16, u16) {
    if file.param_report.is_none() {
        (SURFACE_MAJOR, 0)
    } else if file.options.ensemble.is_some() {
        (ENSEMBLE_MAJOR, 0)
    } else {
        (FORMAT_MAJOR, minor_for(file))
    }
}

/// The lowest minor version that holds `file` (`docs/emq-format.md`): 1.4 added
/// the parametrisation's `on_sphere` (a mesh that was its own sphere); 1.3 added
/// the `rms-mean` stopping rule, `imf_stop`, `preset` and the channels'
/// `fallback`; 1.2 the `coarse` solver, whose envelopes are approximate by design.
pub fn minor_for(file: &crate::EmqFile) -> u16 {
    let options = &file.options;
    if file
        .param_report
        .as_ref()
        .is_some_and(|r| r.diagnostics.on_sphere)
    {
        4
    } else if matches!(options.stop, empiq_emd::StopRule::RmsMean(_))
        || options.imf_stop != empiq_emd::ImfStop::Coarser
        || file.preset.is_some()
        || file.channels.iter().any(|c| c.fallback.is_some())
    {
        3
    } else if options
        .envelope
        .biharmonic()
        .is_some_and(|b| b.solver == empiq_emd::BiharmonicSolver::Coarse)
    {
        2
    } else {
        1
    }
}

/// Size of the fixed header.
pub const HEADER_LEN: usize = 64;
/// Bytes of the header covered by the header CRC (the CRC field follows).
pub const HEADER_CRC_COVERS: usize = 60;
/// Size of a section table entry written by this version; readers accept larger
/// entries (a newer minor may append fields) and read the first 48 bytes.
pub const ENTRY_LEN: usize = 48;
/// Alignment of every section's first byte.
pub const SECTION_ALIGN: u64 = 8;

/// Byte offsets of the header fields (see the spec's table).
pub mod field {
    /// `u16` major version.
    pub const MAJOR: usize = 8;
    /// `u16` minor version.
    pub const MINOR: usize = 10;
    /// `u32` flags.
    pub const FLAGS: usize = 12;
    /// `u64` total file length.
    pub const FILE_LENGTH: usize = 16;
    /// `u32` number of table entries.
    pub const SECTION_COUNT: usize = 24;
    /// `u32` bytes per table entry.
    pub const ENTRY_SIZE: usize = 28;
    /// `u64` offset of the table.
    pub const TABLE_OFFSET: usize = 32;
    /// `u64` offset of the payload (the end of the table).
    pub const PAYLOAD_OFFSET: usize = 40;
    /// `u32` CRC-32 of the payload.
    pub const PAYLOAD_CRC: usize = 48;
    /// `u32` CRC-32 of the header bytes `[0, 60)` followed by the table.
    pub const HEADER_CRC: usize = 60;
}

/// What a section holds. Unknown ids are skipped by readers (forward compatibility).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum SectionKind {
    /// UTF-8 JSON metadata.
    Meta,
    /// V×3 f64 mesh positions.
    Positions,
    /// F×3 u32 triangles.
    Triangles,
    /// V×3 f64 sphere positions.
    Sphere,
    /// V×3 f64 unit directions of the radius signal.
    Directions,
    /// k×V f64 IMFs of one channel, finest first.
    Imfs,
    /// V×1 f64 residual of one channel.
    Residual,
}

impl SectionKind {
    /// Every known kind.
    pub const ALL: [SectionKind; 7] = [
        Self::Meta,
        Self::Positions,
        Self::Triangles,
        Self::Sphere,
        Self::Directions,
        Self::Imfs,
        Self::Residual,
    ];

    /// The id stored in the table.
    pub fn id(self) -> u32 {
        match self {
            Self::Meta => 1,
            Self::Positions => 2,
            Self::Triangles => 3,
            Self::Sphere => 4,
            Self::Directions => 5,
            Self::Imfs => 6,
            Self::Residual => 7,
        }
    }

    /// The kind of a table id, `None` for ids this version does not know.
    pub fn from_id(id: u32) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.id() == id)
    }

    /// The name used in the spec and in error messages.
    pub fn name(self) -> &'static str {
        match self {
            Self::Meta => "meta",
            Self::Positions => "positions",
            Self::Triangles => "triangles",
            Self::Sphere => "sphere",
            Self::Directions => "directions",
            Self::Imfs => "imfs",
            Self::Residual => "residual",
        }
    }

    /// Whether the section exists once per channel (its `channel` field counts).
    pub fn per_channel(self) -> bool {
        matches!(self, Self::Imfs | Self::Residual)
    }

    /// The element type the section must have.
    pub fn dtype(self) -> Dtype {
        match self {
            Self::Meta => Dtype::Bytes,
            Self::Triangles => Dtype::U32,
            _ => Dtype::F64,
        }
    }

    /// The number of columns, when fixed by the kind (IMFs have V columns).
    pub fn fixed_columns(self) -> Option<u32> {
        match self {
            Self::Meta | Self::Residual => Some(1),
            Self::Positions | Self::Triangles | Self::Sphere | Self::Directions => Some(3),
            Self::Imfs => None,
        }
    }
}

/// Element type of a section.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dtype {
    /// Raw bytes (the JSON metadata).
    Bytes,
    /// IEEE 754 binary64, little-endian.
    F64,
    /// Unsigned 32-bit integer, little-endian.
    U32,
}

impl Dtype {
    /// The id stored in the table.
    pub fn id(self) -> u32 {
        match self {
            Self::Bytes => 1,
            Self::F64 => 2,
            Self::U32 => 3,
        }
    }

    /// Bytes per value.
    pub fn size(self) -> u64 {
        match self {
            Self::Bytes => 1,
            Self::F64 => 8,
            Self::U32 => 4,
        }
    }
}

/// One section table entry, as stored (48 bytes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Entry {
    /// Section id ([`SectionKind::id`], or unknown).
    pub kind: u32,
    /// Channel index for per-channel sections, else 0.
    pub channel: u32,
    /// Element type id ([`Dtype::id`]).
    pub dtype: u32,
    /// Values per row.
    pub columns: u32,
    /// Number of rows.
    pub rows: u64,
    /// Absolute offset of the first byte, a multiple of 8.
    pub offset: u64,
    /// Byte length (exact, without padding).
    pub length: u64,
    /// CRC-32 of the section's bytes.
    pub crc: u32,
}

impl Entry {
    /// The stored form, reserved bytes zero.
    pub fn to_bytes(self) -> [u8; ENTRY_LEN] {
        let mut b = [0u8; ENTRY_LEN];
        b[0..4].copy_from_slice(&self.kind.to_le_bytes());
        b[4..8].copy_from_slice(&self.channel.to_le_bytes());
        b[8..12].copy_from_slice(&self.dtype.to_le_bytes());
        b[12..16].copy_from_slice(&self.columns.to_le_bytes());
        b[16..24].copy_from_slice(&self.rows.to_le_bytes());
        b[24..32].copy_from_slice(&self.offset.to_le_bytes());
        b[32..40].copy_from_slice(&self.length.to_le_bytes());
        b[40..44].copy_from_slice(&self.crc.to_le_bytes());
        b
    }

    /// Parses the first 48 bytes of `b` (the caller guarantees the length).
    pub fn parse(b: &[u8]) -> Self {
        Entry {
            kind: u32_at(b, 0),
            channel: u32_at(b, 4),
            dtype: u32_at(b, 8),
            columns: u32_at(b, 12),
            rows: u64_at(b, 16),
            offset: u64_at(b, 24),
            length: u64_at(b, 32),
            crc: u32_at(b, 40),
        }
    }
}

/// Reads a little-endian `u16` at `at` (the caller guarantees the bounds).
pub fn u16_at(b: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([b[at], b[at + 1]])
}

/// Reads a little-endian `u32` at `at` (the caller guarantees the bounds).
pub fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}

/// Reads a little-endian `u64` at `at` (the caller guarantees the bounds).
pub fn u64_at(b: &[u8], at: usize) -> u64 {
    let mut a = [0u8; 8];
    a.copy_from_slice(&b[at..at + 8]);
    u64::from_le_bytes(a)
}

/// Rounds `x` up to the section alignment (saturating: callers bound `x` first).
pub fn align_up(x: u64) -> u64 {
    x.div_ceil(SECTION_ALIGN).saturating_mul(SECTION_ALIGN)
}

/// The fixed header of a file this version writes, CRC fields zero (the
/// writer fills them once the payload is known).
pub fn header_bytes(
    (major, minor): (u16, u16),
    file_length: u64,
    section_count: u32,
    payload_crc: u32,
) -> [u8; HEADER_LEN] {
    let mut h = [0u8; HEADER_LEN];
    h[0..8].copy_from_slice(&MAGIC);
    h[field::MAJOR..field::MAJOR + 2].copy_from_slice(&major.to_le_bytes());
    h[field::MINOR..field::MINOR + 2].copy_from_slice(&minor.to_le_bytes());
    // No flag is defined in 1.0.
    h[field::FLAGS..field::FLAGS + 4].copy_from_slice(&0u32.to_le_bytes());
    h[field::FILE_LENGTH..field::FILE_LENGTH + 8].copy_from_slice(&file_length.to_le_bytes());
    h[field::SECTION_COUNT..field::SECTION_COUNT + 4].copy_from_slice(&section_count.to_le_bytes());
    h[field::ENTRY_SIZE..field::ENTRY_SIZE + 4].copy_from_slice(&(ENTRY_LEN as u32).to_le_bytes());
    h[field::TABLE_OFFSET..field::TABLE_OFFSET + 8]
        .copy_from_slice(&(HEADER_LEN as u64).to_le_bytes());
    let payload_offset = HEADER_LEN as u64 + u64::from(section_count) * ENTRY_LEN as u64;
    h[field::PAYLOAD_OFFSET..field::PAYLOAD_OFFSET + 8]
        .copy_from_slice(&payload_offset.to_le_bytes());
    h[field::PAYLOAD_CRC..field::PAYLOAD_CRC + 4].copy_from_slice(&payload_crc.to_le_bytes());
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_round_trip_and_ids_are_unique() {
        let e = Entry {
            kind: 6,
            channel: 2,
            dtype: 2,
            columns: 12345,
            rows: 12,
            offset: 4096,
            length: 12 * 12345 * 8,
            crc: 0xdead_beef,
        };
        assert_eq!(Entry::parse(&e.to_bytes()), e);
        for k in SectionKind::ALL {
            assert_eq!(SectionKind::from_id(k.id()), Some(k));
        }
        assert_eq!(SectionKind::from_id(0), None);
        assert_eq!(SectionKind::from_id(8), None);
    }

    #[test]
    fn header_fields_sit_where_the_spec_says() {
        let h = header_bytes((FORMAT_MAJOR, FORMAT_MINOR), 1000, 3, 0x0102_0304);
        assert_eq!(&h[0..8], &MAGIC);
        assert_eq!(u16_at(&h, field::MAJOR), FORMAT_MAJOR);
        assert_eq!(u16_at(&h, field::MINOR), FORMAT_MINOR);
        assert_eq!(u64_at(&h, field::FILE_LENGTH), 1000);
        assert_eq!(u32_at(&h, field::SECTION_COUNT), 3);
        assert_eq!(u32_at(&h, field::ENTRY_SIZE), 48);
        assert_eq!(u64_at(&h, field::TABLE_OFFSET), 64);
        assert_eq!(u64_at(&h, field::PAYLOAD_OFFSET), 64 + 3 * 48);
        assert_eq!(u32_at(&h, field::PAYLOAD_CRC), 0x0102_0304);
        assert_eq!(align_up(0), 0);
        assert_eq!(align_up(1), 8);
        assert_eq!(align_up(16), 16);
    }
}
