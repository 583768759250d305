//! Conversions between the core types and the `.emq` types, in one place.
//!
//! The sphere and emd crates are still evolving; every field they expose that
//! the file stores is mapped here (core → wire, wire → core, and the parts a
//! pipeline hands over → [`EmqFile`]), so a renamed field costs one edit.
//! Wire → core errors are plain strings naming the JSON path; the decoder
//! wraps them with the file name and byte offset.

use empiq_emd::{
    BiharmonicOptions, BiharmonicSolver, Channel, DEFAULT_MAX_DENSE_EXTREMA, Decomposition,
    DenseOptions, Domain, EmdOptions, EnsembleOptions, EnvelopeKind, EnvelopeOptions, ExtremaCount,
    ImfDiagnostics, ImfStop, LaplacianKind, PhaseTimes, RillingThresholds, Signal, SignalGeometry,
    StopReason, StopRule,
};
use empiq_mesh::{SphereMesh, SpherePositions, SurfaceMesh, SurfaceShape, TriangleSoup, Vec3};
use empiq_sphere::{
    Diagnostics, FallbackReason, Method, ParamReport, Quality, SphericalParametrization,
};

use crate::wire::{
    ChannelMeta, EnsembleMeta, ExtremaMeta, FallbackMeta, ImfMeta, OptionsMeta,
    ParamDiagnosticsMeta, QualityMeta, ReportMeta, SignalMeta, StopMeta, TimingsMeta, TopologyMeta,
};
use crate::{ChannelData, EmqError, EmqFile, Provenance, SignalDescriptor};

impl EmqFile {
    /// Assembles a file from what a pipeline produced: the mesh, its sphere,
    /// the signal, one decomposition per signal channel (in channel order)
    /// and the options they ran with. Fails when the parts disagree (vertex
    /// counts, channel counts, or a decomposition run with other options).
    ///
    /// `sphere` is `None` for a mesh that is not a closed genus-0 surface:
    /// the file then records the mesh's shape instead (format 3.0).
    pub fn from_parts(
        mesh: &SurfaceMesh,
        sphere: Option<&SphericalParametrization>,
        signal: &Signal,
        decompositions: &[Decomposition],
        options: &EmdOptions,
        provenance: Provenance,
    ) -> Result<EmqFile, EmqError> {
        let parts = |message: String| Err(EmqError::Parts { message });
        let v = mesh.vertex_count();
        if let Some(sphere) = sphere
            && sphere.positions.len() != v
        {
            return parts(format!(
                "the sphere has {} positions but the mesh has {v} vertices",
                sphere.positions.len()
            ));
        }
        if signal.channels.len() != decompositions.len() {
            return parts(format!(
                "the signal has {} channel(s) but {} decomposition(s) were given",
                signal.channels.len(),
                decompositions.len()
            ));
        }
        let signal_descriptor = match &signal.geometry {
            SignalGeometry::Radial { centre, directions } => {
                if directions.len() != v {
                    return parts(format!(
                        "the radius signal has {} directions but the mesh has {v} vertices",
                        directions.len()
                    ));
                }
                SignalDescriptor::Radius {
                    centre: *centre,
                    directions: directions.clone(),
                }
            }
            SignalGeometry::Cartesian => SignalDescriptor::Xyz,
            SignalGeometry::Values => SignalDescriptor::Values,
        };
        let mut channels = Vec::with_capacity(decompositions.len());
        for (c, (channel, d)) in signal.channels.iter().zip(decompositions).enumerate() {
            let k = d.diagnostics.len();
            if d.vertex_count != v || d.residual.len() != v || d.imfs.len() != k * v {
                return parts(format!(
                    "the decomposition of channel {c} ({}) has {} vertices, a residual of {} and {} IMF values for {k} IMFs; \
                     the mesh has {v} vertices",
                    channel.name,
                    d.vertex_count,
                    d.residual.len(),
                    d.imfs.len()
                ));
            }
            if d.options != *options {
                return parts(format!(
                    "the decomposition of channel {c} ({}) ran with other options than those given",
                    channel.name
                ));
            }
            channels.push(ChannelData {
                name: channel.name.clone(),
                imfs: d.imfs.clone(),
                residual: d.residual.clone(),
                diagnostics: d.diagnostics.clone(),
                orthogonality_index: d.orthogonality_index,
                reconstruction_error: d.reconstruction_error,
                signal_max_abs: d.signal_max_abs,
                timings: Some(d.timings),
                fallback: d.fallback.clone(),
                ensemble_spread: d.ensemble.as_ref().map(|e| e.spread.clone()),
            });
        }
        Ok(EmqFile {
            positions: mesh.positions().to_vec(),
            triangles: mesh.triangles().to_vec(),
            sphere: sphere.map_or_else(Vec::new, |s| s.positions.to_vec()),
            param_report: sphere.map(|s| s.report.clone()),
            shape: sphere.is_none().then(|| mesh.shape().clone()),
            signal: signal_descriptor,
            channels,
            options: options.clone(),
            preset: None,
            provenance,
        })
    }

    /// The stored mesh, validated as a closed genus-0 surface.
    pub fn to_sphere_mesh(&self) -> Result<SphereMesh, EmqError> {
        SphereMesh::from_soup(TriangleSoup::new(
            self.positions.clone(),
            self.triangles.clone(),
        ))
        .map_err(EmqError::Mesh)
    }

    /// The stored mesh, validated as an edge-manifold surface (any file's).
    pub fn to_surface_mesh(&self) -> Result<SurfaceMesh, EmqError> {
        SurfaceMesh::from_soup(TriangleSoup::new(
            self.positions.clone(),
            self.triangles.clone(),
        ))
        .map_err(EmqError::Mesh)
    }

    /// Whether the file has a parameter sphere (every file but a 3.0 one).
    pub fn has_sphere(&self) -> bool {
        self.param_report.is_some()
    }

    /// The parametrisation report, or a refusal of `what` on a file without a
    /// parameter sphere that names the mesh's shape.
    pub fn require_sphere(&self, what: &str) -> Result<&ParamReport, EmqError> {
        self.param_report
            .as_ref()
            .ok_or_else(|| EmqError::NoSphere {
                shape: self
                    .shape
                    .as_ref()
                    .map_or_else(|| "shape not recorded".to_owned(), ToString::to_string),
                what: what.to_owned(),
            })
    }

    /// The sphere as a parametrisation (positions and report); fails when the
    /// file has none, or when the stored sphere is not one finite unit vector
    /// per vertex.
    pub fn to_parametrization(&self) -> Result<SphericalParametrization, EmqError> {
        let report = self.require_sphere("a parametrisation")?.clone();
        Ok(SphericalParametrization {
            positions: SpherePositions::new(self.sphere.clone()).map_err(EmqError::Sphere)?,
            report,
        })
    }

    /// The signal as emd sees it: each channel's values are Σ IMFs + residual
    /// (the decomposed signal up to its reconstruction error); a property
    /// signal becomes [`SignalGeometry::Values`].
    pub fn to_signal(&self) -> Signal {
        let geometry = match &self.signal {
            SignalDescriptor::Radius { centre, directions } => SignalGeometry::Radial {
                centre: *centre,
                directions: directions.clone(),
            },
            SignalDescriptor::Xyz => SignalGeometry::Cartesian,
            SignalDescriptor::Values | SignalDescriptor::Property { .. } => SignalGeometry::Values,
        };
        let channels = self
            .channels
            .iter()
            .map(|c| Channel {
                name: c.name.clone(),
                values: c.reconstruct(),
            })
            .collect();
        Signal { channels, geometry }
    }

    /// Vertex positions from (possibly filtered) channel values, one slice of
    /// length V per channel in channel order: radius `v_i = c + r_i·u_i`,
    /// xyz `v_i = (x_i, y_i, z_i)`. Values and property signals are not
    /// positions and fail.
    pub fn rebuild_positions(&self, channel_values: &[&[f64]]) -> Result<Vec<Vec3>, EmqError> {
        let rebuild = |message: String| Err(EmqError::Rebuild { message });
        if channel_values.len() != self.channels.len() {
            return rebuild(format!(
                "the {} signal has {} channel(s) but {} were given",
                self.signal.kind_name(),
                self.channels.len(),
                channel_values.len()
            ));
        }
        let v = self.vertex_count();
        if let Some((c, values)) = channel_values
            .iter()
            .enumerate()
            .find(|(_, x)| x.len() != v)
        {
            return rebuild(format!(
                "channel {c} has {} values but the mesh has {v} vertices",
                values.len()
            ));
        }
        let mut positions: Vec<Vec3> = match &self.signal {
            SignalDescriptor::Radius { centre, directions } => channel_values[0]
                .iter()
                .zip(directions)
                .map(|(r, u)| centre + *r * u)
                .collect(),
            SignalDescriptor::Xyz => {
                let [x, y, z] = [channel_values[0], channel_values[1], channel_values[2]];
                (0..v).map(|i| Vec3::new(x[i], y[i], z[i])).collect()
            }
            other => {
                return rebuild(format!(
                    "a {} signal does not describe positions",
                    other.kind_name()
                ));
            }
        };
        empiq_mesh::geometry::restore_unused_vertices(
            &self.triangles,
            &self.positions,
            &mut positions,
        );
        Ok(positions)
    }

    /// The positions rebuilt from every IMF and the residual of every channel:
    /// the input mesh up to the decomposition's reconstruction error.
    pub fn reconstruct_positions(&self) -> Result<Vec<Vec3>, EmqError> {
        let sums: Vec<Vec<f64>> = self.channels.iter().map(ChannelData::reconstruct).collect();
        let slices: Vec<&[f64]> = sums.iter().map(Vec::as_slice).collect();
        self.rebuild_positions(&slices)
    }
}

impl ChannelData {
    /// The channel as an emd [`Decomposition`] run with `options` (missing
    /// timings become zeros).
    pub fn to_decomposition(&self, options: &EmdOptions) -> Decomposition {
        Decomposition {
            vertex_count: self.vertex_count(),
            imfs: self.imfs.clone(),
            residual: self.residual.clone(),
            diagnostics: self.diagnostics.clone(),
            orthogonality_index: self.orthogonality_index,
            reconstruction_error: self.reconstruction_error,
            signal_max_abs: self.signal_max_abs,
            options: options.clone(),
            timings: self.timings.unwrap_or_default(),
            fallback: self.fallback.clone(),
            ensemble: self
                .ensemble_spread
                .as_ref()
                .map(|spread| empiq_emd::EnsembleReport {
                    spread: spread.clone(),
                }),
        }
    }
}

// ---- core → wire -------------------------------------------------------------

fn count(n: usize) -> u64 {
    n as u64
}

pub(super) fn shape_to_wire(s: &SurfaceShape) -> TopologyMeta {
    TopologyMeta {
        components: s.components as u64,
        boundary_loops: s.boundary_loops.iter().map(|&l| l as u64).collect(),
        genus: s.genus,
        unreferenced_vertices: s.unreferenced_vertices as u64,
        pinched_vertices: s.pinched_vertices as u64,
    }
}

pub(super) fn shape_from_wire(t: &TopologyMeta) -> SurfaceShape {
    SurfaceShape {
        components: t.components as usize,
        boundary_loops: t.boundary_loops.iter().map(|&l| l as usize).collect(),
        genus: t.genus,
        unreferenced_vertices: t.unreferenced_vertices as usize,
        pinched_vertices: t.pinched_vertices as usize,
    }
}

pub(super) fn report_to_wire(r: &ParamReport) -> ReportMeta {
    let q = &r.quality;
    let d = &r.diagnostics;
    ReportMeta {
        requested: r.requested.name().to_owned(),
        method: r.method.name().to_owned(),
        iterations: count(r.iterations),
        seconds: r.seconds,
        quality: QualityMeta {
            flipped_triangles: count(q.flipped_triangles),
            mean_angle_distortion_deg: q.mean_angle_distortion_deg,
            max_angle_distortion_deg: q.max_angle_distortion_deg,
            mean_log_area_ratio: q.mean_log_area_ratio,
            centroid_distance: q.centroid_distance,
            degenerate_faces: count(q.degenerate_faces),
        },
        diagnostics: ParamDiagnosticsMeta {
            fallback: d.fallback.as_ref().map(|f| match f {
                FallbackReason::SolveFailed(message) => FallbackMeta::SolveFailed {
                    message: message.clone(),
                },
                FallbackReason::Flips(n) => FallbackMeta::Flips { count: count(*n) },
            }),
            fallback_rejected: d.fallback_rejected,
            south_fixed_vertices: d.south_fixed_vertices.map(count),
            south_step_skipped: d.south_step_skipped.clone(),
            on_sphere: d.on_sphere,
            big_face: d.big_face.map(count),
            planar_folds: count(d.planar_folds),
            mobius_maps: count(d.mobius_maps),
            factor_nonzeros: count(d.factor_nonzeros),
            converged: d.converged,
            final_change: d.final_change,
            collapse_detected: d.collapse_detected,
            spread: d.spread,
        },
    }
}

pub(super) fn signal_to_wire(s: &SignalDescriptor) -> SignalMeta {
    match s {
        SignalDescriptor::Radius { centre, .. } => SignalMeta::Radius {
            centre: [centre.x, centre.y, centre.z],
        },
        SignalDescriptor::Xyz => SignalMeta::Xyz,
        SignalDescriptor::Values => SignalMeta::Values,
        SignalDescriptor::Property { name } => SignalMeta::Property { name: name.clone() },
    }
}

fn extrema_to_wire(e: &ExtremaCount) -> ExtremaMeta {
    ExtremaMeta {
        maxima: count(e.maxima),
        minima: count(e.minima),
    }
}

pub(super) fn channel_to_wire(c: &ChannelData) -> ChannelMeta {
    ChannelMeta {
        name: c.name.clone(),
        imfs: c
            .diagnostics
            .iter()
            .map(|d| ImfMeta {
                sifts: d.sifts,
                stop: d.stop.to_string(),
                first_sift: extrema_to_wire(&d.first_sift),
                last_sift: extrema_to_wire(&d.last_sift),
                imf_extrema: extrema_to_wire(&d.imf_extrema),
                rms: d.rms,
                energy: d.energy,
                regularised: d.regularised,
                max_nugget: d.max_nugget,
                max_interpolation_error: d.max_interpolation_error,
            })
            .collect(),
        orthogonality_index: c.orthogonality_index,
        reconstruction_error: c.reconstruction_error,
        signal_max_abs: c.signal_max_abs,
        timings: c.timings.map(|t| TimingsMeta {
            setup: t.setup,
            extrema: t.extrema,
            envelopes: t.envelopes,
            update: t.update,
            total: t.total,
        }),
        fallback: c.fallback.clone(),
        ensemble_spread: c.ensemble_spread.clone(),
    }
}

/// The wire form of the options. The file has one flat record: a dense
/// envelope writes the biharmonic fields' defaults, which readers ignore for it.
/// Resource limits are not part of a result: `max_dense_extrema` is always
/// written as [`DEFAULT_MAX_DENSE_EXTREMA`] (earlier readers require it), so
/// the bytes never depend on the memory of the machine that wrote them.
pub(super) fn options_to_wire(o: &EmdOptions) -> OptionsMeta {
    let biharmonic = o.envelope.biharmonic().copied().unwrap_or_default();
    OptionsMeta {
        envelope: o.envelope.kind().name().to_owned(),
        domain: biharmonic.domain.to_string(),
        laplacian: Some(biharmonic.laplacian.to_string()),
        solver: Some(biharmonic.solver.to_string()),
        stop: match o.stop {
            StopRule::Rms(threshold) => StopMeta::Rms { threshold },
            StopRule::RmsRel(threshold) => StopMeta::RmsRel { threshold },
            StopRule::RmsMean(threshold) => StopMeta::RmsMean { threshold },
            StopRule::Cauchy(threshold) => StopMeta::Cauchy { threshold },
            StopRule::SNumber(count) => StopMeta::Snumber { count },
            StopRule::Rilling(r) => StopMeta::Rilling {
                theta1: r.theta1,
                theta2: r.theta2,
                alpha: r.alpha,
            },
            StopRule::Fixed(count) => StopMeta::Fixed { count },
        },
        max_sifts: o.max_sifts,
        max_imfs: o.max_imfs,
        imf_stop: (o.imf_stop != ImfStop::Coarser).then(|| o.imf_stop.to_string()),
        preset: None,
        solver_tasks: count(o.solver_tasks),
        max_dense_extrema: count(DEFAULT_MAX_DENSE_EXTREMA),
        ensemble: o.ensemble.map(|e| EnsembleMeta {
            method: e.method.to_string(),
            trials: e.trials,
            noise: e.noise,
            seed: e.seed,
            density: e.density.to_string(),
        }),
    }
}

// ---- wire → core -------------------------------------------------------------

fn size(n: u64, path: &str) -> Result<usize, String> {
    usize::try_from(n).map_err(|_| format!("{path}: {n} does not fit this platform's usize"))
}

fn method(name: &str, path: &str) -> Result<Method, String> {
    name.parse::<Method>().map_err(|_| {
        format!("{path}: unknown parametrisation method {name:?} (expected conformal, relax, tutte or external)")
    })
}

pub(super) fn report_from_wire(r: &ReportMeta) -> Result<ParamReport, String> {
    let q = &r.quality;
    let d = &r.diagnostics;
    let opt = |v: Option<u64>, path: &str| v.map(|n| size(n, path)).transpose();
    Ok(ParamReport {
        requested: method(&r.requested, "sphere.report.requested")?,
        method: method(&r.method, "sphere.report.method")?,
        iterations: size(r.iterations, "sphere.report.iterations")?,
        seconds: r.seconds,
        quality: Quality {
            flipped_triangles: size(
                q.flipped_triangles,
                "sphere.report.quality.flipped_triangles",
            )?,
            mean_angle_distortion_deg: q.mean_angle_distortion_deg,
            max_angle_distortion_deg: q.max_angle_distortion_deg,
            mean_log_area_ratio: q.mean_log_area_ratio,
            centroid_distance: q.centroid_distance,
            degenerate_faces: size(q.degenerate_faces, "sphere.report.quality.degenerate_faces")?,
        },
        diagnostics: Diagnostics {
            fallback: match &d.fallback {
                None => None,
                Some(FallbackMeta::SolveFailed { message }) => {
                    Some(FallbackReason::SolveFailed(message.clone()))
                }
                Some(FallbackMeta::Flips { count }) => Some(FallbackReason::Flips(size(
                    *count,
                    "sphere.report.diagnostics.fallback.count",
                )?)),
            },
            fallback_rejected: d.fallback_rejected,
            south_fixed_vertices: opt(
                d.south_fixed_vertices,
                "sphere.report.diagnostics.south_fixed_vertices",
            )?,
            south_step_skipped: d.south_step_skipped.clone(),
            on_sphere: d.on_sphere,
            big_face: opt(d.big_face, "sphere.report.diagnostics.big_face")?,
            planar_folds: size(d.planar_folds, "sphere.report.diagnostics.planar_folds")?,
            mobius_maps: size(d.mobius_maps, "sphere.report.diagnostics.mobius_maps")?,
            factor_nonzeros: size(
                d.factor_nonzeros,
                "sphere.report.diagnostics.factor_nonzeros",
            )?,
            converged: d.converged,
            final_change: d.final_change,
            collapse_detected: d.collapse_detected,
            spread: d.spread,
        },
    })
}

/// The descriptor, given the directions read from their section (radius only).
pub(super) fn signal_from_wire(
    s: &SignalMeta,
    directions: Option<Vec<Vec3>>,
) -> Result<SignalDescriptor, String> {
    Ok(match s {
        SignalMeta::Radius { centre } => {
            if let Some(k) = centre.iter().position(|x| !x.is_finite()) {
                return Err(format!("signal.centre[{k}] is not finite"));
            }
            let directions =
                directions.ok_or("signal: a radius signal needs a directions section")?;
            SignalDescriptor::Radius {
                centre: Vec3::new(centre[0], centre[1], centre[2]),
                directions,
            }
        }
        SignalMeta::Xyz => SignalDescriptor::Xyz,
        SignalMeta::Values => SignalDescriptor::Values,
        SignalMeta::Property { name } => SignalDescriptor::Property { name: name.clone() },
    })
}

fn stop_reason(name: &str, path: &str) -> Result<StopReason, String> {
    [StopReason::Converged, StopReason::FixedCount, StopReason::MaxSifts, StopReason::TooFewExtrema]
        .into_iter()
        .find(|r| r.to_string() == name)
        .ok_or_else(|| {
            format!("{path}: unknown stop reason {name:?} (expected converged, fixed-count, max-sifts or too-few-extrema)")
        })
}

fn extrema_from_wire(e: &ExtremaMeta, path: &str) -> Result<ExtremaCount, String> {
    Ok(ExtremaCount {
        maxima: size(e.maxima, path)?,
        minima: size(e.minima, path)?,
    })
}

/// A channel's metadata, given its arrays read from their sections.
pub(super) fn channel_from_wire(
    c: &ChannelMeta,
    index: usize,
    imfs: Vec<f64>,
    residual: Vec<f64>,
) -> Result<ChannelData, String> {
    let diagnostics = c
        .imfs
        .iter()
        .enumerate()
        .map(|(i, d)| {
            let path = format!("channels[{index}].imfs[{i}]");
            Ok(ImfDiagnostics {
                sifts: d.sifts,
                stop: stop_reason(&d.stop, &format!("{path}.stop"))?,
                first_sift: extrema_from_wire(&d.first_sift, &format!("{path}.first_sift"))?,
                last_sift: extrema_from_wire(&d.last_sift, &format!("{path}.last_sift"))?,
                imf_extrema: extrema_from_wire(&d.imf_extrema, &format!("{path}.imf_extrema"))?,
                rms: d.rms,
                energy: d.energy,
                regularised: d.regularised,
                max_nugget: d.max_nugget,
                max_interpolation_error: d.max_interpolation_error,
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    Ok(ChannelData {
        name: c.name.clone(),
        imfs,
        residual,
        diagnostics,
        orthogonality_index: c.orthogonality_index,
        reconstruction_error: c.reconstruction_error,
        signal_max_abs: c.signal_max_abs,
        timings: c.timings.map(|t| PhaseTimes {
            setup: t.setup,
            extrema: t.extrema,
            envelopes: t.envelopes,
            update: t.update,
            total: t.total,
        }),
        fallback: c.fallback.clone(),
        ensemble_spread: match &c.ensemble_spread {
            Some(spread) if spread.len() != c.imfs.len() => {
                return Err(format!(
                    "channels[{index}].ensemble_spread has {} values for {} IMFs",
                    spread.len(),
                    c.imfs.len()
                ));
            }
            other => other.clone(),
        },
    })
}

/// The options of a file's wire record. The biharmonic fields are parsed for
/// every envelope (an unknown name is an error) and kept for the biharmonic one;
/// the limits, which a file does not record, take the library's defaults.
pub(super) fn options_from_wire(o: &OptionsMeta) -> Result<EmdOptions, String> {
    let biharmonic = BiharmonicOptions {
        domain: o
            .domain
            .parse::<Domain>()
            .map_err(|e| format!("options.domain: {e}"))?,
        // Files written before the option existed used the mesh's own Laplacian.
        laplacian: match &o.laplacian {
            None => LaplacianKind::Cotangent,
            Some(name) => name
                .parse::<LaplacianKind>()
                .map_err(|e| format!("options.laplacian: {e}"))?,
        },
        solver: match &o.solver {
            None => BiharmonicSolver::Auto,
            Some(name) => name
                .parse::<BiharmonicSolver>()
                .map_err(|e| format!("options.solver: {e}"))?,
        },
        ..BiharmonicOptions::default()
    };
    size(o.max_dense_extrema, "options.max_dense_extrema")?;
    let options = EmdOptions {
        envelope: match o
            .envelope
            .parse::<EnvelopeKind>()
            .map_err(|e| format!("options.envelope: {e}"))?
        {
            EnvelopeKind::Biharmonic => EnvelopeOptions::Biharmonic(biharmonic),
            EnvelopeKind::KrigingLinear => EnvelopeOptions::KrigingLinear(DenseOptions::default()),
            EnvelopeKind::RbfCubic => EnvelopeOptions::RbfCubic(DenseOptions::default()),
        },
        stop: match o.stop {
            StopMeta::Rms { threshold } => StopRule::Rms(threshold),
            StopMeta::RmsRel { threshold } => StopRule::RmsRel(threshold),
            StopMeta::RmsMean { threshold } => StopRule::RmsMean(threshold),
            StopMeta::Cauchy { threshold } => StopRule::Cauchy(threshold),
            StopMeta::Snumber { count } => StopRule::SNumber(count),
            StopMeta::Rilling {
                theta1,
                theta2,
                alpha,
            } => StopRule::Rilling(RillingThresholds {
                theta1,
                theta2,
                alpha,
            }),
            StopMeta::Fixed { count } => StopRule::Fixed(count),
        },
        max_sifts: o.max_sifts,
        max_imfs: o.max_imfs,
        // Files without the field ended extraction by the coarser-remainder rule.
        imf_stop: match &o.imf_stop {
            None => ImfStop::Coarser,
            Some(name) => name
                .parse::<ImfStop>()
                .map_err(|e| format!("options.imf_stop: {e}"))?,
        },
        solver_tasks: size(o.solver_tasks, "options.solver_tasks")?,
        ensemble: match &o.ensemble {
            None => None,
            Some(e) => Some(EnsembleOptions {
                method: e
                    .method
                    .parse()
                    .map_err(|e| format!("options.ensemble.method: {e}"))?,
                trials: e.trials,
                noise: e.noise,
                seed: e.seed,
                density: e
                    .density
                    .parse()
                    .map_err(|e| format!("options.ensemble.density: {e}"))?,
            }),
        },
    };
    options.validate().map_err(|e| format!("options: {e}"))?;
    Ok(options)
}
