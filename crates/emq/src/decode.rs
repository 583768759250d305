//! Reading `.emq`: trust nothing, check everything, allocate only what the file holds.
//!
//! The order of checks is part of the contract (see `docs/emq-format.md`):
//! magic, major version, file length, table placement against the file
//! length, header CRC; then every table entry's placement, type and shape
//! (so no array is allocated for more bytes than the file has); then the
//! sections are streamed in offset order straight into their final arrays,
//! each verified against its CRC before its values are judged (a corrupted
//! file reports the checksum, not a NaN it caused); then the payload CRC,
//! the JSON metadata and the cross-checks between counts.
//!
//! The source is any `Read` of known length: a byte slice for
//! [`crate::decode_emq`], the open file for [`crate::read_emq`] (one copy
//! from the OS into the arrays, in cache-sized chunks that are hashed and
//! checked while hot).

use std::collections::BTreeMap;
use std::io::Read;
use std::path::PathBuf;

use crc32fast::Hasher;
use empiq_mesh::Vec3;

use crate::convert::{
    channel_from_wire, options_from_wire, report_from_wire, shape_from_wire, signal_from_wire,
};
use crate::encode::{CHUNK_BYTES, first_non_finite};
use crate::layout::{
    ENSEMBLE_MAJOR, ENTRY_LEN, Entry, FORMAT_MAJOR, HEADER_CRC_COVERS, HEADER_LEN, MAGIC,
    SECTION_ALIGN, SURFACE_MAJOR, SectionKind, field, u16_at, u32_at, u64_at,
};
use crate::wire::{Meta, SignalMeta};
use crate::{EmqError, EmqFile};

/// A table entry with what the reader learnt about it.
struct Placed {
    entry: Entry,
    kind: Option<SectionKind>,
    /// Where the entry itself sits in the file.
    table_at: u64,
}

impl Placed {
    fn name(&self) -> String {
        match self.kind {
            Some(k) if k.per_channel() => {
                format!("section {} (channel {})", k.name(), self.entry.channel)
            }
            Some(k) => format!("section {}", k.name()),
            None => format!("section of unknown kind {}", self.entry.kind),
        }
    }
}

/// A value found invalid while streaming a section, reported once the
/// section's CRC has been verified.
enum Bad {
    NonFinite { index: u64, value: f64 },
    FaceIndex { index: u64, vertex: u32 },
}

/// What one section decoded to.
enum Content {
    Bytes(Vec<u8>),
    Vec3(Vec<Vec3>),
    F64(Vec<f64>),
    Triangles(Vec<[u32; 3]>),
    Skipped,
}

/// A section read from the source: its value, the CRC of its bytes, and the
/// first invalid value met (reported only once the CRC is verified).
struct Streamed<T> {
    value: T,
    crc: Hasher,
    bad: Option<Bad>,
}

/// The checked fixed header and the raw table entries with their file offsets.
struct Head {
    bytes: [u8; HEADER_LEN],
    payload_offset: u64,
    entries: Vec<(Entry, u64)>,
}

struct Reader<'a, R: Read> {
    source: &'a mut R,
    file: &'a str,
    scratch: Vec<u8>,
}

pub(super) fn decode<R: Read>(
    source: &mut R,
    actual_len: u64,
    file: &str,
) -> Result<EmqFile, EmqError> {
    let mut r = Reader {
        source,
        file,
        scratch: Vec::new(),
    };
    let Head {
        bytes: head,
        payload_offset,
        entries,
    } = r.header(actual_len)?;
    let placed = check_table(file, &entries, &head, payload_offset, actual_len)?;

    // Stream the payload in offset order (the table is sorted, checked above).
    let mut payload = Hasher::new();
    let mut position = payload_offset;
    let mut contents = Vec::with_capacity(placed.len());
    let mut mesh_hash = Hasher::new();
    let vertex_count = find(&placed, SectionKind::Positions).map_or(0, |p| p.entry.rows);
    for p in &placed {
        payload.combine(&r.skip(p.entry.offset - position)?);
        let Streamed {
            value: content,
            crc: hasher,
            bad,
        } = r.section(p, vertex_count)?;
        let computed = hasher.clone().finalize();
        if computed != p.entry.crc {
            return Err(EmqError::Checksum {
                file: file.to_owned(),
                region: p.name(),
                offset: p.entry.offset,
                length: p.entry.length,
                stored: p.entry.crc,
                computed,
            });
        }
        if let Some(bad) = bad {
            return Err(bad_value(file, p, bad, vertex_count));
        }
        // The mesh fingerprint is positions then triangles, whatever their
        // order in the file: keep their CRCs to combine afterwards.
        let mesh_part = matches!(
            p.kind,
            Some(SectionKind::Positions | SectionKind::Triangles)
        );
        contents.push((p, content, mesh_part.then(|| hasher.clone())));
        payload.combine(&hasher);
        position = p.entry.offset + p.entry.length;
    }
    payload.combine(&r.skip(actual_len - position)?);
    let stored = u32_at(&head, field::PAYLOAD_CRC);
    let computed = payload.finalize();
    if computed != stored {
        return Err(EmqError::Checksum {
            file: file.to_owned(),
            region: "the payload".to_owned(),
            offset: payload_offset,
            length: actual_len - payload_offset,
            stored,
            computed,
        });
    }
    for kind in [SectionKind::Positions, SectionKind::Triangles] {
        if let Some((_, _, Some(h))) = contents.iter().find(|(p, _, _)| p.kind == Some(kind)) {
            mesh_hash.combine(h);
        }
    }
    assemble(file, contents, mesh_hash.finalize())
}

/// The table entry of a required, non-channel section.
fn find(placed: &[Placed], kind: SectionKind) -> Option<&Placed> {
    placed.iter().find(|p| p.kind == Some(kind))
}

impl<R: Read> Reader<'_, R> {
    fn read(&mut self, buf: &mut [u8]) -> Result<(), EmqError> {
        self.source.read_exact(buf).map_err(|source| EmqError::Io {
            path: PathBuf::from(self.file),
            source,
        })
    }

    /// Reads and checks the fixed header and the bytes up to the payload;
    /// returns the header, the payload offset and the raw table entries.
    fn header(&mut self, actual_len: u64) -> Result<Head, EmqError> {
        let file = self.file;
        let header_err = |offset: usize, message: String| EmqError::Header {
            file: file.to_owned(),
            offset: offset as u64,
            message,
        };
        let mut head = [0u8; HEADER_LEN];
        let have = actual_len.min(HEADER_LEN as u64) as usize;
        self.read(&mut head[..have])?;
        let magic_len = have.min(MAGIC.len());
        if head[..magic_len] != MAGIC[..magic_len] {
            let found: Vec<String> = head[..magic_len]
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect();
            return Err(EmqError::BadMagic {
                file: file.to_owned(),
                found: found.join(" "),
            });
        }
        // The version comes first: only bytes 0..12 keep their meaning across
        // majors (a newer major may even have a shorter header).
        if have >= field::MINOR + 2 {
            let major = u16_at(&head, field::MAJOR);
            let minor = u16_at(&head, field::MINOR);
            if ![FORMAT_MAJOR, ENSEMBLE_MAJOR, SURFACE_MAJOR].contains(&major) {
                return Err(EmqError::UnsupportedVersion {
                    file: file.to_owned(),
                    major,
                    minor,
                });
            }
        }
        if have < HEADER_LEN {
            return Err(EmqError::TooShort {
                file: file.to_owned(),
                length: actual_len,
            });
        }
        let declared = u64_at(&head, field::FILE_LENGTH);
        if declared != actual_len {
            return Err(EmqError::LengthMismatch {
                file: file.to_owned(),
                declared,
                actual: actual_len,
            });
        }
        let count = u64::from(u32_at(&head, field::SECTION_COUNT));
        let entry_size = u64::from(u32_at(&head, field::ENTRY_SIZE));
        let table_offset = u64_at(&head, field::TABLE_OFFSET);
        let payload_offset = u64_at(&head, field::PAYLOAD_OFFSET);
        if entry_size < ENTRY_LEN as u64 {
            return Err(header_err(
                field::ENTRY_SIZE,
                format!(
                    "table entries of {entry_size} bytes are shorter than the {ENTRY_LEN} bytes of format 1.0"
                ),
            ));
        }
        if table_offset < HEADER_LEN as u64 {
            return Err(header_err(
                field::TABLE_OFFSET,
                format!(
                    "the section table offset {table_offset} lies inside the {HEADER_LEN}-byte header"
                ),
            ));
        }
        if payload_offset > actual_len {
            return Err(header_err(
                field::PAYLOAD_OFFSET,
                format!(
                    "the payload offset {payload_offset} lies beyond the end of the file ({actual_len} bytes)"
                ),
            ));
        }
        let table_end = count
            .checked_mul(entry_size)
            .and_then(|n| n.checked_add(table_offset));
        if table_end.is_none_or(|end| end > payload_offset) {
            return Err(header_err(
                field::SECTION_COUNT,
                format!(
                    "{count} table entries of {entry_size} bytes at offset {table_offset} do not fit before the payload at {payload_offset}"
                ),
            ));
        }
        // Bounded by the file length, checked above.
        let mut rest = vec![0u8; (payload_offset - HEADER_LEN as u64) as usize];
        self.read(&mut rest)?;
        let mut crc = Hasher::new();
        crc.update(&head[..HEADER_CRC_COVERS]);
        crc.update(&rest);
        let computed = crc.finalize();
        let stored = u32_at(&head, field::HEADER_CRC);
        if computed != stored {
            return Err(EmqError::Checksum {
                file: file.to_owned(),
                region: "the header and section table".to_owned(),
                offset: 0,
                length: payload_offset,
                stored,
                computed,
            });
        }
        let entries = (0..count)
            .map(|i| {
                let at = table_offset + i * entry_size;
                let start = (at - HEADER_LEN as u64) as usize;
                (Entry::parse(&rest[start..start + ENTRY_LEN]), at)
            })
            .collect();
        Ok(Head {
            bytes: head,
            payload_offset,
            entries,
        })
    }

    /// Reads `n` bytes that carry no data (padding, unknown sections) into a CRC.
    fn skip(&mut self, mut n: u64) -> Result<Hasher, EmqError> {
        let mut h = Hasher::new();
        while n > 0 {
            let m = n.min(CHUNK_BYTES as u64) as usize;
            let mut buf = std::mem::take(&mut self.scratch);
            buf.resize(m.max(buf.len()), 0);
            let result = self.read(&mut buf[..m]);
            h.update(&buf[..m]);
            self.scratch = buf;
            result?;
            n -= m as u64;
        }
        Ok(h)
    }

    /// Reads one section into its final form, with its CRC and the first bad value.
    fn section(&mut self, p: &Placed, vertex_count: u64) -> Result<Streamed<Content>, EmqError> {
        let e = &p.entry;
        let values = |size: u64| {
            usize::try_from(e.length / size).map_err(|_| EmqError::Section {
                file: self.file.to_owned(),
                section: p.name(),
                offset: e.offset,
                message: format!("{} bytes do not fit in this platform's memory", e.length),
            })
        };
        Ok(match p.kind {
            None => Streamed {
                value: Content::Skipped,
                crc: self.skip(e.length)?,
                bad: None,
            },
            Some(SectionKind::Meta) => {
                let mut bytes = vec![0u8; values(1)?];
                self.read(&mut bytes)?;
                let mut crc = Hasher::new();
                crc.update(&bytes);
                Streamed {
                    value: Content::Bytes(bytes),
                    crc,
                    bad: None,
                }
            }
            Some(SectionKind::Positions | SectionKind::Sphere | SectionKind::Directions) => {
                self.vec3s(values(24)?)?.map(Content::Vec3)
            }
            Some(SectionKind::Triangles) => self
                .triangles(values(12)?, vertex_count)?
                .map(Content::Triangles),
            Some(SectionKind::Imfs | SectionKind::Residual) => {
                self.f64s(values(8)?)?.map(Content::F64)
            }
        })
    }

    /// `n` little-endian f64 read straight into the result.
    fn f64s(&mut self, n: usize) -> Result<Streamed<Vec<f64>>, EmqError> {
        let mut values = vec![0.0f64; n];
        let mut h = Hasher::new();
        let mut bad = None;
        let mut base = 0;
        for chunk in values.chunks_mut(CHUNK_BYTES / 8) {
            self.read(bytemuck::cast_slice_mut(chunk))?;
            h.update(bytemuck::cast_slice(chunk));
            if cfg!(target_endian = "big") {
                for x in chunk.iter_mut() {
                    *x = f64::from_bits(x.to_bits().swap_bytes());
                }
            }
            if bad.is_none()
                && let Some(i) = first_non_finite(chunk)
            {
                bad = Some(Bad::NonFinite {
                    index: (base + i) as u64,
                    value: chunk[i],
                });
            }
            base += chunk.len();
        }
        Ok(Streamed {
            value: values,
            crc: h,
            bad,
        })
    }

    /// `n` points of three little-endian f64, converted chunk by chunk.
    fn vec3s(&mut self, n: usize) -> Result<Streamed<Vec<Vec3>>, EmqError> {
        const CHUNK_POINTS: usize = CHUNK_BYTES / 24;
        let mut points = Vec::with_capacity(n);
        let mut h = Hasher::new();
        let mut bad = None;
        let mut buf = vec![0u8; n.min(CHUNK_POINTS) * 24];
        while points.len() < n {
            let m = (n - points.len()).min(CHUNK_POINTS);
            let bytes = &mut buf[..m * 24];
            self.read(bytes)?;
            h.update(bytes);
            let base = points.len();
            let f = |b: &[u8], at: usize| {
                f64::from_le_bytes(b[at..at + 8].try_into().expect("8 bytes"))
            };
            points.extend(
                bytes
                    .chunks_exact(24)
                    .map(|b| Vec3::new(f(b, 0), f(b, 8), f(b, 16))),
            );
            let new = &points[base..];
            if bad.is_none()
                && !new.iter().fold(true, |ok, p| {
                    ok & p.x.is_finite() & p.y.is_finite() & p.z.is_finite()
                })
                && let Some(j) = new
                    .iter()
                    .flat_map(|p| p.iter())
                    .position(|x| !x.is_finite())
            {
                bad = Some(Bad::NonFinite {
                    index: (base * 3 + j) as u64,
                    value: new[j / 3][j % 3],
                });
            }
        }
        Ok(Streamed {
            value: points,
            crc: h,
            bad,
        })
    }

    /// `n` triangles of three little-endian u32, each index checked against V.
    fn triangles(
        &mut self,
        n: usize,
        vertex_count: u64,
    ) -> Result<Streamed<Vec<[u32; 3]>>, EmqError> {
        let mut tris = vec![[0u32; 3]; n];
        let mut h = Hasher::new();
        let mut bad = None;
        let mut base = 0;
        for chunk in tris.chunks_mut(CHUNK_BYTES / 12) {
            self.read(bytemuck::cast_slice_mut(chunk))?;
            h.update(bytemuck::cast_slice(chunk));
            let flat = chunk.as_flattened_mut();
            if cfg!(target_endian = "big") {
                for i in flat.iter_mut() {
                    *i = i.swap_bytes();
                }
            }
            if bad.is_none()
                && u64::from(flat.iter().fold(0, |m, &i| m.max(i))) >= vertex_count
                && let Some(i) = flat.iter().position(|&i| u64::from(i) >= vertex_count)
            {
                bad = Some(Bad::FaceIndex {
                    index: (base + i) as u64,
                    vertex: flat[i],
                });
            }
            base += flat.len();
        }
        Ok(Streamed {
            value: tris,
            crc: h,
            bad,
        })
    }
}

impl<T> Streamed<T> {
    fn map<U>(self, f: impl FnOnce(T) -> U) -> Streamed<U> {
        Streamed {
            value: f(self.value),
            crc: self.crc,
            bad: self.bad,
        }
    }
}

fn bad_value(file: &str, p: &Placed, bad: Bad, vertex_count: u64) -> EmqError {
    let e = &p.entry;
    match bad {
        Bad::NonFinite { index, value } => {
            let columns = u64::from(e.columns.max(1));
            EmqError::NonFinite {
                file: file.to_owned(),
                section: p.name(),
                offset: e.offset + index * 8,
                row: index / columns,
                column: index % columns,
                value,
            }
        }
        Bad::FaceIndex { index, vertex } => EmqError::FaceIndex {
            file: file.to_owned(),
            offset: e.offset + index * 4,
            face: index / 3,
            corner: (index % 3) as u32,
            index: vertex,
            vertex_count,
        },
    }
}

/// Checks every entry's placement, type and shape, before anything is allocated.
fn check_table(
    file: &str,
    entries: &[(Entry, u64)],
    head: &[u8],
    payload_offset: u64,
    actual_len: u64,
) -> Result<Vec<Placed>, EmqError> {
    let table_offset = u64_at(head, field::TABLE_OFFSET);
    let mut placed: Vec<Placed> = Vec::with_capacity(entries.len());
    let mut seen: BTreeMap<(SectionKind, u32), usize> = BTreeMap::new();
    let mut previous_end = payload_offset;
    for (i, &(entry, table_at)) in entries.iter().enumerate() {
        let p = Placed {
            entry,
            kind: SectionKind::from_id(entry.kind),
            table_at,
        };
        let fail = |message: String| EmqError::Section {
            file: file.to_owned(),
            section: format!("table entry {i} ({})", p.name()),
            offset: table_at,
            message,
        };
        let e = &p.entry;
        if !e.offset.is_multiple_of(SECTION_ALIGN) {
            return Err(fail(format!(
                "the section starts at byte {}, not a multiple of {SECTION_ALIGN}",
                e.offset
            )));
        }
        if e.offset < previous_end {
            return Err(fail(format!(
                "the section starts at byte {}, before byte {previous_end} where the table or the previous section ends \
                 (sections are listed in increasing offset order and do not overlap)",
                e.offset
            )));
        }
        let end = e
            .offset
            .checked_add(e.length)
            .filter(|&end| end <= actual_len);
        let Some(end) = end else {
            return Err(fail(format!(
                "{} bytes at offset {} run past the end of the file ({actual_len} bytes)",
                e.length, e.offset
            )));
        };
        previous_end = end;
        if let Some(kind) = p.kind {
            let dtype = kind.dtype();
            if e.dtype != dtype.id() {
                return Err(fail(format!(
                    "element type {} instead of {} ({dtype:?})",
                    e.dtype,
                    dtype.id()
                )));
            }
            if e.channel != 0 && !kind.per_channel() {
                return Err(fail(format!(
                    "channel {} on a section that is not per channel",
                    e.channel
                )));
            }
            if let Some(columns) = kind.fixed_columns()
                && e.columns != columns
            {
                return Err(fail(format!("{} columns instead of {columns}", e.columns)));
            }
            let expected = e
                .rows
                .checked_mul(u64::from(e.columns))
                .and_then(|n| n.checked_mul(dtype.size()));
            if expected != Some(e.length) {
                return Err(fail(format!(
                    "{} rows × {} columns of {}-byte values do not make the section's {} bytes",
                    e.rows,
                    e.columns,
                    dtype.size(),
                    e.length
                )));
            }
            if let Some(first) = seen.insert((kind, e.channel), i) {
                return Err(fail(format!(
                    "the same section is already table entry {first}"
                )));
            }
        }
        placed.push(p);
    }
    // A 3.0 file may store a mesh without a sphere; its metadata says which.
    let sphere_required = u16_at(head, field::MAJOR) < SURFACE_MAJOR;
    for kind in [
        SectionKind::Meta,
        SectionKind::Positions,
        SectionKind::Triangles,
        SectionKind::Sphere,
    ] {
        if (kind != SectionKind::Sphere || sphere_required) && !seen.contains_key(&(kind, 0)) {
            return Err(EmqError::Section {
                file: file.to_owned(),
                section: format!("section {}", kind.name()),
                offset: table_offset,
                message: "missing from the section table".to_owned(),
            });
        }
    }
    let vertex_count = find(&placed, SectionKind::Positions).map_or(0, |p| p.entry.rows);
    for p in placed.iter().filter(|p| p.kind == Some(SectionKind::Imfs)) {
        if u64::from(p.entry.columns) != vertex_count {
            return Err(EmqError::Section {
                file: file.to_owned(),
                section: p.name(),
                offset: p.table_at,
                message: format!(
                    "{} columns, but the mesh has {vertex_count} vertices",
                    p.entry.columns
                ),
            });
        }
    }
    Ok(placed)
}

/// Parses the metadata and checks it against the sections; builds the file.
fn assemble(
    file: &str,
    contents: Vec<(&Placed, Content, Option<Hasher>)>,
    mesh_crc: u32,
) -> Result<EmqFile, EmqError> {
    let inconsistent = |message: String| {
        Err(EmqError::Inconsistent {
            file: file.to_owned(),
            message,
        })
    };
    let mut meta_at = 0;
    let mut meta_bytes = Vec::new();
    let (mut positions, mut triangles, mut sphere, mut directions) = (None, None, None, None);
    let mut imfs: BTreeMap<u32, (Vec<f64>, u64)> = BTreeMap::new();
    let mut residuals: BTreeMap<u32, Vec<f64>> = BTreeMap::new();
    for (p, content, _) in contents {
        match (p.kind, content) {
            (Some(SectionKind::Meta), Content::Bytes(b)) => {
                meta_at = p.entry.offset;
                meta_bytes = b;
            }
            (Some(SectionKind::Positions), Content::Vec3(v)) => positions = Some(v),
            (Some(SectionKind::Sphere), Content::Vec3(v)) => sphere = Some(v),
            (Some(SectionKind::Directions), Content::Vec3(v)) => directions = Some(v),
            (Some(SectionKind::Triangles), Content::Triangles(t)) => triangles = Some(t),
            (Some(SectionKind::Imfs), Content::F64(v)) => {
                imfs.insert(p.entry.channel, (v, p.entry.rows));
            }
            (Some(SectionKind::Residual), Content::F64(v)) => {
                residuals.insert(p.entry.channel, v);
            }
            _ => {}
        }
    }
    let metadata = |offset: u64, message: String| EmqError::Metadata {
        file: file.to_owned(),
        offset,
        message,
    };
    let meta: Meta = serde_json::from_slice(&meta_bytes).map_err(|e| {
        let offset = if e.line() == 1 {
            meta_at + e.column().saturating_sub(1) as u64
        } else {
            meta_at
        };
        metadata(offset, format!("invalid JSON: {e}"))
    })?;
    let at_meta = |message: String| metadata(meta_at, message);

    let (Some(positions), Some(triangles)) = (positions, triangles) else {
        return inconsistent("the positions or triangles section is missing".to_owned());
    };
    // A sphere and its report, or (3.0) neither and the mesh's shape.
    let sphere = match (sphere, &meta.sphere, &meta.mesh.topology) {
        (Some(sphere), Some(_), None) => sphere,
        (None, None, Some(_)) => Vec::new(),
        (None, Some(_), _) => return inconsistent("the sphere section is missing".to_owned()),
        (Some(_), None, _) => {
            return inconsistent(
                "the file has a sphere section but no parametrisation report".to_owned(),
            );
        }
        (_, Some(_), Some(_)) => {
            return inconsistent(
                "the metadata has both a parametrisation report and a surface topology".to_owned(),
            );
        }
        (None, None, None) => {
            return inconsistent(
                "the metadata has neither a parametrisation report nor a surface topology"
                    .to_owned(),
            );
        }
    };
    let (v, f) = (positions.len() as u64, triangles.len() as u64);
    if meta.mesh.vertex_count != v || meta.mesh.face_count != f {
        return inconsistent(format!(
            "the metadata describes {} vertices and {} faces, the sections hold {v} and {f}",
            meta.mesh.vertex_count, meta.mesh.face_count
        ));
    }
    if v == 0 || f == 0 {
        return inconsistent(format!(
            "the mesh has {v} vertices and {f} faces; both must be at least 1"
        ));
    }
    if meta.sphere.is_some() && sphere.len() as u64 != v {
        return inconsistent(format!(
            "the sphere section has {} points for {v} vertices",
            sphere.len()
        ));
    }
    match (&meta.signal, &directions) {
        (SignalMeta::Radius { .. }, None) => {
            return inconsistent("the radius signal has no directions section".to_owned());
        }
        (SignalMeta::Radius { .. }, Some(d)) if d.len() as u64 != v => {
            return inconsistent(format!(
                "the directions section has {} points for {v} vertices",
                d.len()
            ));
        }
        (SignalMeta::Xyz | SignalMeta::Values | SignalMeta::Property { .. }, Some(_)) => {
            return inconsistent(
                "a directions section is present but the signal is not radius".to_owned(),
            );
        }
        _ => {}
    }
    let expected_channels = match meta.signal {
        SignalMeta::Xyz => 3,
        _ => 1,
    };
    let channel_count = meta.channels.len();
    if channel_count != expected_channels {
        return inconsistent(format!(
            "the signal needs {expected_channels} channel(s) but the metadata lists {channel_count}"
        ));
    }
    if let Some(c) = imfs
        .keys()
        .chain(residuals.keys())
        .find(|&&c| c as usize >= channel_count)
    {
        return inconsistent(format!(
            "channel {c} has sections but the metadata lists {channel_count} channel(s)"
        ));
    }
    if meta.provenance.mesh_crc32 != mesh_crc {
        return inconsistent(format!(
            "the provenance's mesh_crc32 {:#010x} does not match the stored mesh ({mesh_crc:#010x})",
            meta.provenance.mesh_crc32
        ));
    }

    let mut channels = Vec::with_capacity(channel_count);
    for (c, channel) in meta.channels.iter().enumerate() {
        let key = c as u32;
        let Some((values, rows)) = imfs.remove(&key) else {
            return inconsistent(format!(
                "channel {c} ({}) has no imfs section",
                channel.name
            ));
        };
        let Some(residual) = residuals.remove(&key) else {
            return inconsistent(format!(
                "channel {c} ({}) has no residual section",
                channel.name
            ));
        };
        if rows != channel.imfs.len() as u64 {
            return inconsistent(format!(
                "channel {c} ({}): the metadata lists {} IMFs but the imfs section has {rows} rows",
                channel.name,
                channel.imfs.len()
            ));
        }
        if residual.len() as u64 != v {
            return inconsistent(format!(
                "channel {c} ({}): the residual has {} values for {v} vertices",
                channel.name,
                residual.len()
            ));
        }
        channels.push(channel_from_wire(channel, c, values, residual).map_err(at_meta)?);
    }
    Ok(EmqFile {
        signal: signal_from_wire(&meta.signal, directions).map_err(at_meta)?,
        param_report: meta
            .sphere
            .as_ref()
            .map(|s| report_from_wire(&s.report))
            .transpose()
            .map_err(at_meta)?,
        shape: meta.mesh.topology.as_ref().map(shape_from_wire),
        options: options_from_wire(&meta.options).map_err(at_meta)?,
        preset: meta.options.preset.clone(),
        provenance: crate::Provenance {
            tool_version: meta.provenance.tool_version,
            input_file: meta.provenance.input_file,
            created: meta.provenance.created,
        },
        positions,
        triangles,
        sphere,
        channels,
    })
}
