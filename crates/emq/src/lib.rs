//! The `.emq` file: one decomposition stored once, reused by every later step.
//!
//! Reconstruct, filter, export and render read an `.emq` instead of
//! recomputing the parametrisation and the EMD, so the file must hold
//! everything those steps need (mesh, sphere, signal recipe, IMFs, residual,
//! diagnostics, options, provenance) and load about as fast as the disk
//! delivers it. The byte layout is specified in `docs/emq-format.md`; in short:
//!
//! - a 64-byte little-endian header (magic `\x89EMQ\r\n\x1a\n`, major.minor
//!   version, file length, section table location, payload CRC, header CRC),
//! - a table of sections (kind, channel, element type, rows × columns,
//!   offset, length, CRC-32),
//! - the sections: UTF-8 JSON metadata, then raw little-endian f64/u32
//!   arrays, each at an 8-byte aligned offset (memory-mappable, no
//!   per-value parsing).
//!
//! Why not bincode: the shared crate measurements, `CRATES.md` (655k-vertex
//! mesh: bincode encode 34–44 ms / decode 59–66 ms / 25.5 MiB, a raw
//! bytemuck + crc32fast layout 22–25 ms / 14–16 ms / 22.5 MiB) and the fact
//! that a hand layout is easy to read from Python or C++ and to version.
//!
//! Reading validates everything and never panics: magic, version, file
//! length, every CRC, section placement and shapes against the file size
//! (before allocating), counts against each other, face indices below V,
//! every stored f64 finite. Writing is atomic ([`empiq_io::atomic::write_atomic`]).
//!
//! Versions: a reader of 1.x reads any 1.y (unknown JSON fields and unknown
//! sections are ignored) and refuses 2.0 and later with a clear message.
//!
//! ```
//! use empiq_emq::{EmqFile, decode_emq, encode_emq};
//! # fn demo(file: &EmqFile) -> Result<(), empiq_emq::EmqError> {
//! let bytes = encode_emq(file)?;
//! let back = decode_emq(&bytes, "in-memory.emq")?;
//! assert_eq!(back.positions, file.positions);
//! # Ok(()) }
//! ```

mod convert;
mod decode;
mod encode;
mod error;
mod layout;
mod summary;
mod time;
mod wire;

use std::path::Path;

use empiq_emd::{EmdOptions, ImfDiagnostics, PhaseTimes};
use empiq_mesh::{SurfaceShape, Vec3};
use empiq_sphere::ParamReport;

pub use error::EmqError;
pub use layout::{ENSEMBLE_MAJOR, FORMAT_MAJOR, FORMAT_MINOR, MAGIC};
pub use summary::{energy_shares, summary_json};
pub use time::{creation_time_now, rfc3339_utc};

/// Everything an `.emq` file holds, decoded.
///
/// Invariants (checked by [`encode_emq`]/[`write_emq`] and guaranteed after
/// [`decode_emq`]/[`read_emq`]): `V = positions.len() >= 1`, `F =
/// triangles.len() >= 1`, every index `< V`; `sphere.len() == V` and
/// `param_report` is `Some` when the mesh has a parameter sphere, while a
/// mesh without one (format 3.0) has an empty `sphere`, no `param_report` and
/// its `shape`; the
/// channel count matches the signal kind (radius 1, xyz 3, values 1,
/// property 1); each channel has `residual.len() == V` and `imfs.len() ==
/// k·V` with `k = diagnostics.len()`; every array value is finite.
#[derive(Clone, Debug, PartialEq)]
pub struct EmqFile {
    /// Mesh vertex positions, in vertex order.
    pub positions: Vec<Vec3>,
    /// Mesh triangles (counter-clockwise seen from outside), 0-based.
    pub triangles: Vec<[u32; 3]>,
    /// The parameter sphere: one unit vector per vertex, same order; empty
    /// when the mesh has none (it is not a closed genus-0 surface, format 3.0).
    pub sphere: Vec<Vec3>,
    /// How the sphere was made and how good it is; `None` without a sphere.
    pub param_report: Option<ParamReport>,
    /// For a mesh without a sphere: its components, boundary loops and genus
    /// (format 3.0); `None` for a closed genus-0 mesh.
    pub shape: Option<SurfaceShape>,
    /// What was decomposed, and how channels map back to positions.
    pub signal: SignalDescriptor,
    /// One decomposition per channel, in signal channel order.
    pub channels: Vec<ChannelData>,
    /// The options of the decomposition.
    pub options: EmdOptions,
    /// The named preset the options came from (`"paper"`), if any (since 1.3).
    pub preset: Option<String>,
    /// Where the file came from.
    pub provenance: Provenance,
}

/// The kind of signal decomposed, with what is needed to rebuild positions.
#[derive(Clone, Debug, PartialEq)]
pub enum SignalDescriptor {
    /// One channel r_i = |v_i − c|; positions are `v_i = centre + r_i · directions[i]`.
    Radius {
        /// The centre c, in mesh units.
        centre: Vec3,
        /// Unit direction of each vertex from the centre (+z for a vertex at c).
        directions: Vec<Vec3>,
    },
    /// Three channels x, y, z: positions are the channels themselves.
    Xyz,
    /// One channel of values supplied by the user (not positions).
    Values,
    /// One channel read from a per-vertex property of the input (CLI `prop:NAME`).
    Property {
        /// The property's name.
        name: String,
    },
}

impl SignalDescriptor {
    /// The number of channels this kind has.
    pub fn channel_count(&self) -> usize {
        match self {
            Self::Xyz => 3,
            Self::Radius { .. } | Self::Values | Self::Property { .. } => 1,
        }
    }

    /// The kind's name as in the metadata: "radius", "xyz", "values", "property".
    pub fn kind_name(&self) -> &'static str {
        match self {
            Self::Radius { .. } => "radius",
            Self::Xyz => "xyz",
            Self::Values => "values",
            Self::Property { .. } => "property",
        }
    }
}

/// The decomposition of one channel.
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelData {
    /// "radius", "x", "y", "z" or the value name.
    pub name: String,
    /// The IMFs, k × V row-major: IMF `i` is `imfs[i*V..(i+1)*V]`, finest first.
    pub imfs: Vec<f64>,
    /// The residual, length V.
    pub residual: Vec<f64>,
    /// One entry per IMF.
    pub diagnostics: Vec<ImfDiagnostics>,
    /// Huang's orthogonality index of the decomposition.
    pub orthogonality_index: f64,
    /// max |Σ IMFs + residual − signal|, measured when decomposing.
    pub reconstruction_error: f64,
    /// max |signal|, the scale of `reconstruction_error`.
    pub signal_max_abs: f64,
    /// Seconds per phase, if recorded (`None` makes files reproducible).
    pub timings: Option<PhaseTimes>,
    /// Why this channel was decomposed on another domain than the options asked
    /// for, when it was (since 1.3).
    pub fallback: Option<String>,
    /// Per IMF, the spread across an ensemble's trials (2.0; `None` for plain EMD).
    pub ensemble_spread: Option<Vec<f64>>,
}

impl ChannelData {
    /// V, the number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.residual.len()
    }

    /// k, the number of IMFs.
    pub fn imf_count(&self) -> usize {
        self.diagnostics.len()
    }

    /// IMF `i` (0 = finest). Panics if `i >= imf_count()`.
    pub fn imf(&self, i: usize) -> &[f64] {
        let v = self.vertex_count();
        &self.imfs[i * v..(i + 1) * v]
    }

    /// Σ IMFs + residual, summed in IMF order then the residual: the same
    /// bits as `empiq_emd::Decomposition::reconstruct`.
    pub fn reconstruct(&self) -> Vec<f64> {
        let ones = vec![1.0; self.imf_count()];
        self.weighted_sum(&ones, 1.0)
            .expect("one gain per IMF by construction")
    }

    /// Σ_i gain_i · IMF_i + residual_gain · residual, summed in IMF order then
    /// the residual. Gain 0 drops a term exactly, gain 1 keeps it exactly, so
    /// `--imfs`, `--drop`, `--gain` and `--residual` are all this call.
    /// Fails unless there is one gain per IMF.
    pub fn weighted_sum(
        &self,
        imf_gains: &[f64],
        residual_gain: f64,
    ) -> Result<Vec<f64>, EmqError> {
        if imf_gains.len() != self.imf_count() {
            return Err(EmqError::Rebuild {
                message: format!(
                    "channel {} has {} IMFs but {} gains were given",
                    self.name,
                    self.imf_count(),
                    imf_gains.len()
                ),
            });
        }
        Ok(empiq_emd::weighted_sum(
            &self.imfs,
            &self.residual,
            imf_gains,
            residual_gain,
        ))
    }
}

/// Where a file came from. The creation time is the caller's, so that a
/// file can be made byte-reproducible (see [`creation_time_now`], which
/// honours `SOURCE_DATE_EPOCH`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Provenance {
    /// The program that wrote the file, e.g. "empiq 0.1.0".
    pub tool_version: String,
    /// The input mesh's file name (as given by the user), if any.
    pub input_file: Option<String>,
    /// Creation time, RFC 3339 in UTC, e.g. "2026-12-13T04:16:27Z".
    pub created: String,
}

impl EmqFile {
    /// V.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// F.
    pub fn face_count(&self) -> usize {
        self.triangles.len()
    }

    /// The most IMFs any channel has (channels of xyz may differ).
    pub fn max_imf_count(&self) -> usize {
        self.channels
            .iter()
            .map(ChannelData::imf_count)
            .max()
            .unwrap_or(0)
    }

    /// The mesh fingerprint stored in the provenance: see [`mesh_crc32`].
    pub fn mesh_crc32(&self) -> u32 {
        mesh_crc32(&self.positions, &self.triangles)
    }

    /// Forgets every wall-clock measurement (parametrisation seconds, phase
    /// timings), so that the same inputs give byte-identical files.
    pub fn clear_timings(&mut self) {
        if let Some(report) = &mut self.param_report {
            report.seconds = 0.0;
        }
        for c in &mut self.channels {
            c.timings = None;
        }
    }
}

/// The mesh fingerprint of the provenance: CRC-32 (the zlib/PNG CRC, as
/// `crc32fast`) of the positions as stored (V×3 f64 little-endian, vertex
/// after vertex, x y z) followed by the triangles as stored (F×3 u32
/// little-endian). The same mesh in OBJ, PLY or `.emq` gives the same value.
pub fn mesh_crc32(positions: &[Vec3], triangles: &[[u32; 3]]) -> u32 {
    let mut h = crc32fast::Hasher::new();
    encode::hash_vec3(&mut h, positions);
    encode::hash_triangles(&mut h, triangles);
    h.finalize()
}

/// The parametrisation report as the JSON object the `.emq` metadata stores
/// (`param_report` in `docs/emq-format.md`), for tools that print it.
pub fn param_report_json(report: &ParamReport) -> serde_json::Value {
    serde_json::to_value(convert::report_to_wire(report)).unwrap_or(serde_json::Value::Null)
}

/// Encodes `file` as `.emq` bytes. Fails (naming the problem) on data that
/// would not load back: see the invariants of [`EmqFile`].
pub fn encode_emq(file: &EmqFile) -> Result<Vec<u8>, EmqError> {
    encode::encode(file)
}

/// Writes `file` to `path` atomically: a temporary file in the same
/// directory, fsync, rename. On any failure the target is left untouched.
pub fn write_emq(path: impl AsRef<Path>, file: &EmqFile) -> Result<(), EmqError> {
    encode::write(path.as_ref(), file)
}

/// Decodes `.emq` bytes (a file read into memory, or memory-mapped);
/// `name_for_errors` stands for the file in messages.
pub fn decode_emq(bytes: &[u8], name_for_errors: &str) -> Result<EmqFile, EmqError> {
    let mut reader = bytes;
    decode::decode(&mut reader, bytes.len() as u64, name_for_errors)
}

/// Reads and validates an `.emq` file. The sections are read straight into
/// their final arrays (one copy from the OS, checksums and checks on the
/// way), so loading runs near the speed of `std::fs::read`.
pub fn read_emq(path: impl AsRef<Path>) -> Result<EmqFile, EmqError> {
    let path = path.as_ref();
    let io_err = |source| EmqError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut file = std::fs::File::open(path).map_err(io_err)?;
    let length = file.metadata().map_err(io_err)?.len();
    decode::decode(&mut file, length, &path.display().to_string())
}
