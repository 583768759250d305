//! The JSON metadata section of an `.emq` file, as serde structs.
//!
//! These are the wire types: the core crates (sphere, emd) are deliberately
//! not serialisable, so io defines here what goes on disk and `convert.rs`
//! maps it to and from the core types. The field names ARE the format (see
//! `docs/emq-format.md`); renaming one is a format change.
//!
//! Forward compatibility: no struct denies unknown fields, so a reader of 1.0
//! ignores the fields a newer 1.x adds. Fields added by later minors must carry
//! `#[serde(default)]`.
//!
//! Floats: finite values are JSON numbers written in the shortest form that
//! parses back to the same bits (serde_json with `float_roundtrip`). Statistics
//! that may legitimately be NaN or infinite (timings, quality measures, IMF
//! RMS...) use [`stat`]: a non-finite value is written as `null` and read back
//! as NaN. Parameters (thresholds, the centre) must be finite.

use serde::{Deserialize, Serialize};

/// The whole metadata object.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Meta {
    /// Counts of the stored mesh.
    pub mesh: MeshMeta,
    /// The parametrisation report; absent for a mesh without a sphere (3.0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sphere: Option<SphereMeta>,
    /// What was decomposed.
    pub signal: SignalMeta,
    /// One entry per channel, in section channel order.
    pub channels: Vec<ChannelMeta>,
    /// The decomposition options.
    pub options: OptionsMeta,
    /// Where the file came from.
    pub provenance: ProvenanceMeta,
}

/// Mesh counts (checked against the section table).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MeshMeta {
    /// V.
    pub vertex_count: u64,
    /// F.
    pub face_count: u64,
    /// The shape of a mesh without a sphere (3.0); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub topology: Option<TopologyMeta>,
}

/// `empiq_mesh::SurfaceShape`: the shape of a mesh that is not a closed
/// genus-0 surface.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TopologyMeta {
    /// Connected components.
    pub components: u64,
    /// Boundary loop lengths in edges, longest first.
    pub boundary_loops: Vec<u64>,
    /// The genus, `null` where undefined (mixed orientation, pinched vertices).
    pub genus: Option<i64>,
    /// Vertices no face uses.
    pub unreferenced_vertices: u64,
    /// Vertices where two or more fans of faces meet.
    pub pinched_vertices: u64,
}

/// The parameter sphere's metadata.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SphereMeta {
    /// The parametrisation report.
    pub report: ReportMeta,
}

/// `empiq_sphere::ParamReport`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ReportMeta {
    /// Method asked for ("conformal", "relax", "tutte", "external").
    pub requested: String,
    /// Method whose result was kept.
    pub method: String,
    /// Sweeps or solves.
    pub iterations: u64,
    /// Wall-clock seconds.
    #[serde(with = "stat")]
    pub seconds: f64,
    /// Quality of the map.
    pub quality: QualityMeta,
    /// Method-specific observations.
    pub diagnostics: ParamDiagnosticsMeta,
}

/// `empiq_sphere::Quality`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct QualityMeta {
    /// Faces with a · (b × c) <= 0 on the sphere.
    pub flipped_triangles: u64,
    /// Degrees.
    #[serde(with = "stat")]
    pub mean_angle_distortion_deg: f64,
    /// Degrees.
    #[serde(with = "stat")]
    pub max_angle_distortion_deg: f64,
    /// Mean |ln(area ratio)|.
    #[serde(with = "stat")]
    pub mean_log_area_ratio: f64,
    /// |vertex centroid|.
    #[serde(with = "stat")]
    pub centroid_distance: f64,
    /// Faces left out of the area measure.
    pub degenerate_faces: u64,
}

/// `empiq_sphere::FallbackReason`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum FallbackMeta {
    /// A solve failed.
    SolveFailed {
        /// The solver's message.
        message: String,
    },
    /// The conformal map had flipped faces.
    Flips {
        /// How many.
        count: u64,
    },
}

/// `empiq_sphere::Diagnostics`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ParamDiagnosticsMeta {
    /// Why Tutte was tried.
    pub fallback: Option<FallbackMeta>,
    /// The fallback was tried and rejected.
    pub fallback_rejected: bool,
    /// Vertices fixed in the south-pole step.
    pub south_fixed_vertices: Option<u64>,
    /// Why the south-pole step was skipped.
    pub south_step_skipped: Option<String>,
    /// The mesh already lay on a sphere and was its own map (1.4).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub on_sphere: bool,
    /// The face used as the boundary triangle.
    pub big_face: Option<u64>,
    /// Faces folded in the plane.
    pub planar_folds: u64,
    /// Möbius maps applied.
    pub mobius_maps: u64,
    /// Stored values of the Cholesky factor.
    pub factor_nonzeros: u64,
    /// The stopping rule was met.
    pub converged: bool,
    /// Largest displacement of the last sweep.
    #[serde(with = "stat")]
    pub final_change: f64,
    /// Collapse detected.
    pub collapse_detected: bool,
    /// Smallest eigenvalue of Σ p pᵀ / n.
    #[serde(with = "stat")]
    pub spread: f64,
}

/// The signal descriptor.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum SignalMeta {
    /// r = |v − c|; the directions are the `directions` section.
    Radius {
        /// The centre c, in mesh units.
        centre: [f64; 3],
    },
    /// The three coordinates.
    Xyz,
    /// Values supplied by the user.
    Values,
    /// A per-vertex property of the input file.
    Property {
        /// The property's name.
        name: String,
    },
}

/// One channel's decomposition (the arrays are sections).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ChannelMeta {
    /// "radius", "x", "y", "z" or the value name.
    pub name: String,
    /// Per-IMF diagnostics, finest first; its length is the IMF count k.
    pub imfs: Vec<ImfMeta>,
    /// Huang's orthogonality index.
    #[serde(with = "stat")]
    pub orthogonality_index: f64,
    /// max |Σ IMFs + residual − signal| at decomposition time.
    #[serde(with = "stat")]
    pub reconstruction_error: f64,
    /// max |signal|.
    #[serde(with = "stat")]
    pub signal_max_abs: f64,
    /// Seconds per phase, or null when not recorded.
    pub timings: Option<TimingsMeta>,
    /// Why the channel left the requested domain, if it did (since 1.3; absent
    /// otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fallback: Option<String>,
    /// Per IMF, the ensemble's spread across trials (2.0, ensemble files only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ensemble_spread: Option<Vec<f64>>,
}

/// `empiq_emd::ExtremaCount`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct ExtremaMeta {
    /// Number of maxima.
    pub maxima: u64,
    /// Number of minima.
    pub minima: u64,
}

/// `empiq_emd::ImfDiagnostics`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ImfMeta {
    /// Sifts performed.
    pub sifts: u32,
    /// "converged", "fixed-count", "max-sifts" or "too-few-extrema".
    pub stop: String,
    /// Extrema at the first sift.
    pub first_sift: ExtremaMeta,
    /// Extrema at the last sift.
    pub last_sift: ExtremaMeta,
    /// Extrema of the IMF.
    pub imf_extrema: ExtremaMeta,
    /// RMS over vertices.
    #[serde(with = "stat")]
    pub rms: f64,
    /// Σ c(v)².
    #[serde(with = "stat")]
    pub energy: f64,
    /// Some envelope needed a nugget.
    pub regularised: bool,
    /// Largest nugget.
    #[serde(with = "stat")]
    pub max_nugget: f64,
    /// Largest interpolation error at the extrema.
    #[serde(with = "stat")]
    pub max_interpolation_error: f64,
}

/// `empiq_emd::PhaseTimes`, seconds.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct TimingsMeta {
    /// Setup.
    #[serde(with = "stat")]
    pub setup: f64,
    /// Extrema detection.
    #[serde(with = "stat")]
    pub extrema: f64,
    /// Envelope fits.
    #[serde(with = "stat")]
    pub envelopes: f64,
    /// Updates and bookkeeping.
    #[serde(with = "stat")]
    pub update: f64,
    /// Total.
    #[serde(with = "stat")]
    pub total: f64,
}

/// `empiq_emd::EnsembleOptions` (2.0).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EnsembleMeta {
    /// "eemd" or "ceemdan".
    pub method: String,
    /// Noise realisations.
    pub trials: u32,
    /// The noise's standard deviation relative to the signal's.
    pub noise: f64,
    /// The noise generator's seed.
    pub seed: u64,
    /// "vertex" or "area".
    pub density: String,
}

/// `empiq_emd::EmdOptions`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct OptionsMeta {
    /// "kriging-linear", "rbf-cubic" or "biharmonic".
    pub envelope: String,
    /// "sphere" or "surface".
    pub domain: String,
    /// "intrinsic-delaunay" or "cotangent" (since 1.1); absent in files written
    /// before the option existed, which used the cotangent Laplacian.
    #[serde(default)]
    pub laplacian: Option<String>,
    /// "auto", "direct" or "iterative" (since 1.1); absent in files written before
    /// the option existed (read as "auto").
    #[serde(default)]
    pub solver: Option<String>,
    /// The stopping rule.
    pub stop: StopMeta,
    /// Cap on sifts per IMF.
    pub max_sifts: u32,
    /// Cap on IMFs.
    pub max_imfs: u32,
    /// "extrema" (since 1.3); absent for the default "coarser", which every
    /// earlier file used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub imf_stop: Option<String>,
    /// The preset the options came from, "paper" (since 1.3); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// Tasks per factorisation.
    pub solver_tasks: u64,
    /// Largest dense envelope.
    pub max_dense_extrema: u64,
    /// The noise-assisted decomposition (2.0; absent for plain EMD).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ensemble: Option<EnsembleMeta>,
}

/// `empiq_emd::StopRule`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(tag = "rule", rename_all = "kebab-case")]
pub enum StopMeta {
    /// RMS(mean) < threshold, signal units.
    Rms {
        /// T.
        threshold: f64,
    },
    /// RMS(mean) < threshold · RMS(h).
    RmsRel {
        /// T.
        threshold: f64,
    },
    /// RMS(mean) < threshold · mean |signal| (since 1.3).
    RmsMean {
        /// T.
        threshold: f64,
    },
    /// Σ(h − h')² / Σh² < threshold.
    Cauchy {
        /// T.
        threshold: f64,
    },
    /// Extrema counts stable for `count` sifts.
    Snumber {
        /// S.
        count: u32,
    },
    /// Rilling's thresholds.
    Rilling {
        /// θ1.
        theta1: f64,
        /// θ2.
        theta2: f64,
        /// α.
        alpha: f64,
    },
    /// Exactly `count` sifts.
    Fixed {
        /// N.
        count: u32,
    },
}

/// Provenance.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ProvenanceMeta {
    /// The program that wrote the file, e.g. "empiq 0.1.0".
    pub tool_version: String,
    /// The input mesh's file name, if any.
    pub input_file: Option<String>,
    /// Creation time, RFC 3339 UTC (caller-supplied).
    pub created: String,
    /// CRC-32 of the positions section bytes followed by the triangles section bytes.
    pub mesh_crc32: u32,
}

/// Serde adapter for statistics: finite → number, otherwise `null`; `null` → NaN.
pub mod stat {
    use serde::{Deserialize, Deserializer, Serializer};

    /// Writes a finite value as a number and anything else as `null`.
    pub fn serialize<S: Serializer>(value: &f64, s: S) -> Result<S::Ok, S::Error> {
        if value.is_finite() {
            s.serialize_f64(*value)
        } else {
            s.serialize_none()
        }
    }

    /// Reads a number, or `null` as NaN.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
    }
}
