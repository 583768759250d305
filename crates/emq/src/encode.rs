//! Writing `.emq`: validate, lay the sections out, stream them with their CRCs.
//!
//! The writer refuses any [`EmqFile`] that the reader would reject, so that a
//! written file always loads. Bulk arrays are streamed in cache-sized chunks:
//! each chunk is checksummed and written while it is hot, the header and
//! table (which hold the CRCs) are written last by seeking back to offset 0.
//! The payload CRC is assembled from the per-section CRCs with
//! `crc32fast::Hasher::combine`, so every byte is hashed once.

use std::io::{Cursor, Seek, SeekFrom, Write};
use std::path::Path;

use crc32fast::Hasher;
use empiq_mesh::Vec3;

use crate::convert::{
    channel_to_wire, options_to_wire, report_to_wire, shape_to_wire, signal_to_wire,
};
use crate::layout::{self, ENTRY_LEN, Entry, HEADER_CRC_COVERS, HEADER_LEN, SectionKind};
use crate::wire::{MeshMeta, Meta, OptionsMeta, ProvenanceMeta, SphereMeta};
use crate::{EmqError, EmqFile, SignalDescriptor, mesh_crc32};

/// Bytes per streamed chunk: small enough to stay in L2 between hashing and copying.
pub(super) const CHUNK_BYTES: usize = 1 << 17;
/// Vertices per chunk when converting `Vec3`s (24 bytes each).
const CHUNK_VERTICES: usize = CHUNK_BYTES / 24;

/// One section's data, borrowed from the file being written.
enum Data<'a> {
    Bytes(Vec<u8>),
    Vec3(&'a [Vec3]),
    F64(&'a [f64]),
    Triangles(&'a [[u32; 3]]),
}

/// The sections in file order with their table entries (CRCs still zero).
struct Plan<'a> {
    /// The (major, minor) version the header states.
    version: (u16, u16),
    entries: Vec<Entry>,
    data: Vec<Data<'a>>,
    payload_offset: u64,
    file_length: u64,
}

pub(super) fn encode(file: &EmqFile) -> Result<Vec<u8>, EmqError> {
    let plan = plan(file, "the .emq encoding")?;
    let mut out = Cursor::new(Vec::with_capacity(
        usize::try_from(plan.file_length).unwrap_or(0),
    ));
    write_plan(&mut out, &plan).map_err(|e| EmqError::Invalid {
        target: "the .emq encoding".to_owned(),
        message: format!("writing to memory failed: {e}"),
    })?;
    Ok(out.into_inner())
}

pub(super) fn write(path: &Path, file: &EmqFile) -> Result<(), EmqError> {
    let plan = plan(file, &path.display().to_string())?;
    // A stream (`-`, a FIFO, a device) cannot seek back to the header: the file
    // is laid out in memory first and then streamed.
    let seekable = !empiq_io::is_standard_stream(path)
        && std::fs::metadata(path).map_or(true, |m| m.is_file());
    let written = if seekable {
        empiq_io::atomic::write_atomic(path, |w| write_plan(w, &plan))
    } else {
        let mut bytes = Cursor::new(Vec::new());
        write_plan(&mut bytes, &plan).map_err(|e| EmqError::Invalid {
            target: path.display().to_string(),
            message: format!("writing to memory failed: {e}"),
        })?;
        let bytes = bytes.into_inner();
        empiq_io::atomic::write_atomic(path, |w| w.write_all(&bytes))
    };
    written.map_err(|e| match e {
        empiq_io::IoError::Io { path, source } => EmqError::Io { path, source },
        other => EmqError::Invalid {
            target: path.display().to_string(),
            message: other.to_string(),
        },
    })
}

/// Checks every invariant of [`EmqFile`], naming the first violation.
fn validate(file: &EmqFile, target: &str) -> Result<(), EmqError> {
    let invalid = |message: String| {
        Err(EmqError::Invalid {
            target: target.to_owned(),
            message,
        })
    };
    let v = file.positions.len();
    if v == 0 || file.triangles.is_empty() {
        return invalid(format!(
            "the mesh has {v} vertices and {} faces; both must be at least 1",
            file.triangles.len()
        ));
    }
    if u32::try_from(v).is_err() {
        return invalid(format!(
            "the mesh has {v} vertices, more than u32 indices can address"
        ));
    }
    if let Some((i, p)) = first_non_finite_vec3(&file.positions) {
        return invalid(format!("vertex {i} has a non-finite position {p:?}"));
    }
    if let Some((f, t)) = file
        .triangles
        .iter()
        .enumerate()
        .find(|(_, t)| t.iter().any(|&i| i as usize >= v))
    {
        return invalid(format!("face {f} {t:?} refers to a vertex >= {v}"));
    }
    match (&file.param_report, &file.shape) {
        (Some(_), None) if file.sphere.len() != v => {
            return invalid(format!(
                "the sphere has {} positions but the mesh has {v} vertices",
                file.sphere.len()
            ));
        }
        (Some(_), None) => {}
        (None, Some(_)) if !file.sphere.is_empty() => {
            return invalid(format!(
                "a mesh without a parametrisation report has {} sphere positions",
                file.sphere.len()
            ));
        }
        (None, Some(_)) => {}
        (Some(_), Some(_)) | (None, None) => {
            return invalid(
                "a mesh has either a parameter sphere and its report or, without one, its shape"
                    .to_owned(),
            );
        }
    }
    if let Some((i, p)) = first_non_finite_vec3(&file.sphere) {
        return invalid(format!("sphere position {i} is not finite: {p:?}"));
    }
    if let SignalDescriptor::Radius { centre, directions } = &file.signal {
        if !centre.iter().all(|x| x.is_finite()) {
            return invalid(format!("the radius centre {centre:?} is not finite"));
        }
        if directions.len() != v {
            return invalid(format!(
                "the radius signal has {} directions but the mesh has {v} vertices",
                directions.len()
            ));
        }
        if let Some((i, p)) = first_non_finite_vec3(directions) {
            return invalid(format!("direction {i} is not finite: {p:?}"));
        }
    }
    let expected = file.signal.channel_count();
    if file.channels.len() != expected {
        return invalid(format!(
            "a {} signal has {expected} channel(s) but the file has {}",
            file.signal.kind_name(),
            file.channels.len()
        ));
    }
    for (c, ch) in file.channels.iter().enumerate() {
        let k = ch.diagnostics.len();
        if ch.residual.len() != v || Some(ch.imfs.len()) != k.checked_mul(v) {
            return invalid(format!(
                "channel {c} ({}) has {} residual values and {} IMF values for {k} IMFs; expected {v} and {k}×{v}",
                ch.name,
                ch.residual.len(),
                ch.imfs.len()
            ));
        }
        if let Some(i) = first_non_finite(&ch.imfs) {
            return invalid(format!(
                "channel {c} ({}) IMF {} at vertex {} is not finite ({})",
                ch.name,
                i / v,
                i % v,
                ch.imfs[i]
            ));
        }
        if let Some(i) = first_non_finite(&ch.residual) {
            return invalid(format!(
                "channel {c} ({}) residual at vertex {i} is not finite ({})",
                ch.name, ch.residual[i]
            ));
        }
    }
    file.options.validate().map_err(|e| EmqError::Invalid {
        target: target.to_owned(),
        message: format!("options: {e}"),
    })
}

/// Index of the first NaN or infinity, checking a whole chunk at a time so
/// that the common all-finite case vectorises.
pub(super) fn first_non_finite(values: &[f64]) -> Option<usize> {
    let mut base = 0;
    for chunk in values.chunks(1024) {
        if !chunk.iter().fold(true, |ok, x| ok & x.is_finite()) {
            return chunk.iter().position(|x| !x.is_finite()).map(|i| base + i);
        }
        base += chunk.len();
    }
    None
}

fn first_non_finite_vec3(points: &[Vec3]) -> Option<(usize, Vec3)> {
    let i = points
        .iter()
        .position(|p| !(p.x.is_finite() & p.y.is_finite() & p.z.is_finite()))?;
    Some((i, points[i]))
}

/// Validates and lays out the sections: meta, positions, triangles, sphere,
/// directions (radius only), then imfs and residual of each channel.
fn plan<'a>(file: &'a EmqFile, target: &str) -> Result<Plan<'a>, EmqError> {
    validate(file, target)?;
    let v = file.positions.len() as u64;
    let meta = Meta {
        mesh: MeshMeta {
            vertex_count: v,
            face_count: file.triangles.len() as u64,
            topology: file.shape.as_ref().map(shape_to_wire),
        },
        sphere: file.param_report.as_ref().map(|r| SphereMeta {
            report: report_to_wire(r),
        }),
        signal: signal_to_wire(&file.signal),
        channels: file.channels.iter().map(channel_to_wire).collect(),
        options: OptionsMeta {
            preset: file.preset.clone(),
            ..options_to_wire(&file.options)
        },
        provenance: ProvenanceMeta {
            tool_version: file.provenance.tool_version.clone(),
            input_file: file.provenance.input_file.clone(),
            created: file.provenance.created.clone(),
            mesh_crc32: mesh_crc32(&file.positions, &file.triangles),
        },
    };
    let json = serde_json::to_vec(&meta).map_err(|e| EmqError::Invalid {
        target: target.to_owned(),
        message: format!("the metadata cannot be serialised: {e}"),
    })?;

    let mut sections: Vec<(SectionKind, u32, u32, u64, Data<'a>)> = vec![
        (
            SectionKind::Meta,
            0,
            1,
            json.len() as u64,
            Data::Bytes(json),
        ),
        (SectionKind::Positions, 0, 3, v, Data::Vec3(&file.positions)),
        (
            SectionKind::Triangles,
            0,
            3,
            file.triangles.len() as u64,
            Data::Triangles(&file.triangles),
        ),
    ];
    if file.param_report.is_some() {
        sections.push((SectionKind::Sphere, 0, 3, v, Data::Vec3(&file.sphere)));
    }
    if let SignalDescriptor::Radius { directions, .. } = &file.signal {
        sections.push((SectionKind::Directions, 0, 3, v, Data::Vec3(directions)));
    }
    for (c, ch) in file.channels.iter().enumerate() {
        let c = c as u32;
        let k = ch.diagnostics.len() as u64;
        sections.push((SectionKind::Imfs, c, v as u32, k, Data::F64(&ch.imfs)));
        sections.push((SectionKind::Residual, c, 1, v, Data::F64(&ch.residual)));
    }

    let payload_offset = (HEADER_LEN + sections.len() * ENTRY_LEN) as u64;
    let mut end = payload_offset;
    let mut entries = Vec::with_capacity(sections.len());
    let mut data = Vec::with_capacity(sections.len());
    for (kind, channel, columns, rows, d) in sections {
        let offset = layout::align_up(end);
        let length = rows * u64::from(columns) * kind.dtype().size();
        entries.push(Entry {
            kind: kind.id(),
            channel,
            dtype: kind.dtype().id(),
            columns,
            rows,
            offset,
            length,
            crc: 0,
        });
        data.push(d);
        end = offset + length;
    }
    Ok(Plan {
        version: layout::version_for(file),
        entries,
        data,
        payload_offset,
        file_length: end,
    })
}

/// Streams the plan: placeholder header and table, sections with padding,
/// then the real header and table (with all CRCs) over the placeholder.
fn write_plan<W: Write + Seek>(w: &mut W, plan: &Plan<'_>) -> std::io::Result<()> {
    w.write_all(&vec![0u8; plan.payload_offset as usize])?;
    let mut entries = plan.entries.clone();
    let mut payload = Hasher::new();
    let mut position = plan.payload_offset;
    let mut scratch = Vec::new();
    for (entry, data) in entries.iter_mut().zip(&plan.data) {
        let padding = [0u8; 8];
        let pad = &padding[..(entry.offset - position) as usize];
        w.write_all(pad)?;
        payload.update(pad);
        let mut section = Hasher::new();
        match data {
            Data::Bytes(b) => {
                section.update(b);
                w.write_all(b)?;
            }
            Data::Vec3(points) => {
                for chunk in points.chunks(CHUNK_VERTICES) {
                    let bytes = vec3_le_bytes(chunk, &mut scratch);
                    section.update(bytes);
                    w.write_all(bytes)?;
                }
            }
            Data::F64(values) => {
                for chunk in values.chunks(CHUNK_BYTES / 8) {
                    let bytes = f64_le_bytes(chunk, &mut scratch);
                    section.update(bytes);
                    w.write_all(bytes)?;
                }
            }
            Data::Triangles(tris) => {
                for chunk in tris.chunks(CHUNK_BYTES / 12) {
                    let bytes = triangles_le_bytes(chunk, &mut scratch);
                    section.update(bytes);
                    w.write_all(bytes)?;
                }
            }
        }
        entry.crc = section.clone().finalize();
        payload.combine(&section);
        position = entry.offset + entry.length;
    }
    debug_assert_eq!(position, plan.file_length);

    let mut head = Vec::with_capacity(plan.payload_offset as usize);
    head.extend_from_slice(&layout::header_bytes(
        plan.version,
        plan.file_length,
        entries.len() as u32,
        payload.finalize(),
    ));
    for e in &entries {
        head.extend_from_slice(&e.to_bytes());
    }
    let mut crc = Hasher::new();
    crc.update(&head[..HEADER_CRC_COVERS]);
    crc.update(&head[HEADER_LEN..]);
    head[layout::field::HEADER_CRC..HEADER_LEN].copy_from_slice(&crc.finalize().to_le_bytes());
    w.seek(SeekFrom::Start(0))?;
    w.write_all(&head)?;
    w.seek(SeekFrom::End(0))?;
    Ok(())
}

/// The little-endian bytes of `values`: the values themselves on a
/// little-endian machine, a converted copy in `scratch` otherwise.
fn f64_le_bytes<'a>(values: &'a [f64], scratch: &'a mut Vec<u8>) -> &'a [u8] {
    if cfg!(target_endian = "little") {
        bytemuck::cast_slice(values)
    } else {
        scratch.clear();
        scratch.extend(values.iter().flat_map(|x| x.to_le_bytes()));
        scratch
    }
}

/// The little-endian bytes of triangles (see [`f64_le_bytes`]).
fn triangles_le_bytes<'a>(tris: &'a [[u32; 3]], scratch: &'a mut Vec<u8>) -> &'a [u8] {
    if cfg!(target_endian = "little") {
        bytemuck::cast_slice(tris)
    } else {
        scratch.clear();
        scratch.extend(tris.iter().flatten().flat_map(|i| i.to_le_bytes()));
        scratch
    }
}

/// The little-endian bytes of points, x y z per point, converted into `scratch`
/// (nalgebra's vectors are not `bytemuck::Pod` without a feature we avoid).
fn vec3_le_bytes<'a>(points: &[Vec3], scratch: &'a mut Vec<u8>) -> &'a [u8] {
    scratch.resize(points.len() * 24, 0);
    for (dst, p) in scratch.chunks_exact_mut(24).zip(points) {
        dst[0..8].copy_from_slice(&p.x.to_le_bytes());
        dst[8..16].copy_from_slice(&p.y.to_le_bytes());
        dst[16..24].copy_from_slice(&p.z.to_le_bytes());
    }
    scratch
}

/// Feeds the stored bytes of `points` to a CRC.
pub(super) fn hash_vec3(h: &mut Hasher, points: &[Vec3]) {
    let mut scratch = Vec::new();
    for chunk in points.chunks(CHUNK_VERTICES) {
        h.update(vec3_le_bytes(chunk, &mut scratch));
    }
}

/// Feeds the stored bytes of `tris` to a CRC.
pub(super) fn hash_triangles(h: &mut Hasher, tris: &[[u32; 3]]) {
    let mut scratch = Vec::new();
    for chunk in tris.chunks(CHUNK_BYTES / 12) {
        h.update(triangles_le_bytes(chunk, &mut scratch));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_non_finite_finds_the_first_across_chunks() {
        let mut v = vec![1.0; 5000];
        assert_eq!(first_non_finite(&v), None);
        v[3001] = f64::NAN;
        v[4000] = f64::INFINITY;
        assert_eq!(first_non_finite(&v), Some(3001));
        v[17] = f64::NEG_INFINITY;
        assert_eq!(first_non_finite(&v), Some(17));
    }

    #[test]
    fn stored_bytes_are_little_endian_xyz() {
        let mut scratch = Vec::new();
        let b = vec3_le_bytes(&[Vec3::new(1.0, -2.0, 0.5)], &mut scratch).to_vec();
        assert_eq!(&b[0..8], &1.0f64.to_le_bytes());
        assert_eq!(&b[8..16], &(-2.0f64).to_le_bytes());
        assert_eq!(&b[16..24], &0.5f64.to_le_bytes());
        let t = triangles_le_bytes(&[[1, 2, 0x0304_0506]], &mut scratch).to_vec();
        assert_eq!(t, [1, 0, 0, 0, 2, 0, 0, 0, 6, 5, 4, 3]);
    }
}
