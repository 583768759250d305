//! Sifting and IMF extraction: the loop that turns a signal into IMFs and a residual.
//!
//! One sift maps h to h − (upper + lower)/2, where the envelopes interpolate h at its
//! maxima and minima ([`crate::extrema`]). Sifting stops by the chosen
//! [`StopRule`], capped by `max_sifts`, or when h runs out of extrema (fewer than two
//! maxima or minima); h is then an IMF and is subtracted from the remainder. IMFs are
//! extracted until `max_imfs`, or until the remainder has fewer than two maxima or
//! fewer than two minima, or has at least as many extrema (maxima + minima) as the
//! remainder the last IMF came from, or until a sifted IMF is at the signal's
//! rounding level (max|c| ≤ 64ε·max|x|, e.g. a constant remainder, whose envelopes
//! reproduce it): that remainder is the residual.
//!
//! Why the extrema rule: each IMF takes the finest oscillation out of its remainder,
//! so the next remainder (the sum of the mean envelopes) must be coarser. One that is
//! not shows the envelopes themselves making extrema, and more IMFs would only be
//! their artefacts: surface envelopes of a few extrema on meshes with protrusions did
//! this for up to the 64-IMF cap (docs/EMD.md, "Sifting, stopping, IMFs").
//!
//! The residual is recomputed at the end as x − Σ_k c_k with a compensated
//! (Neumaier) sum of the IMFs, so that summing the IMFs in order and then the residual
//! reproduces x up to one rounding per term, ≤ (k+1)·ε·max|partial sum|, far inside
//! the 1e-12·max|x| the project promises (checked and reported as
//! `reconstruction_error`).
//!
//! Determinism: every reduction runs over fixed chunks ([`crate::numeric`]); envelopes
//! are deterministic by contract; so output bits do not depend on the rayon pool.

mod ensemble;
mod pieces;

pub use ensemble::EnsembleReport;
pub use pieces::SurfaceDecomposer;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use empiq_mesh::{SpherePositions, SurfaceMesh, Vec3};
use rayon::prelude::*;

use crate::envelope::coarse::BACKGROUND;
use crate::envelope::{
    Biharmonic, BiharmonicCg, BiharmonicOperator, BiharmonicSystem, CoarseBiharmonic, CoarseDomain,
    CubicChordKernel, DenseEnvelope, Envelope, GreatCircleKernel, IterativeOperator,
};
use crate::error::EmdError;
use crate::extrema::{Adjacency, ExtremaCount};
use crate::numeric::{CHUNK, dot, max_abs, rms, sum_squares, two_sum};
use crate::options::{
    BiharmonicOptions, BiharmonicSolver, Domain, EmdOptions, EnvelopeKind, EnvelopeOptions,
    ImfStop, StopRule,
};
use crate::signal::{Signal, check_signal};
use crate::solver_plan::{SolverChoice, modelled_bytes, resolve_solver};

/// Why sifting of one IMF stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The stopping rule was met.
    Converged,
    /// `fixed:N` performed its N sifts.
    FixedCount,
    /// `max_sifts` was reached first (a diagnostic, not an error).
    MaxSifts,
    /// The sifted h had too few extrema to sift on ([`ImfStop::too_few_extrema`]).
    TooFewExtrema,
}

impl std::fmt::Display for StopReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Converged => "converged",
            Self::FixedCount => "fixed-count",
            Self::MaxSifts => "max-sifts",
            Self::TooFewExtrema => "too-few-extrema",
        })
    }
}

/// What happened while sifting one IMF.
#[derive(Debug, Clone, PartialEq)]
pub struct ImfDiagnostics {
    /// Sifts performed.
    pub sifts: u32,
    /// Why sifting stopped.
    pub stop: StopReason,
    /// Extrema of h at the first sift (those of the remainder).
    pub first_sift: ExtremaCount,
    /// Extrema of h at the last sift.
    pub last_sift: ExtremaCount,
    /// Extrema of the IMF itself.
    pub imf_extrema: ExtremaCount,
    /// RMS of the IMF over vertices.
    pub rms: f64,
    /// Energy Σ_v c(v)² of the IMF.
    pub energy: f64,
    /// True when some envelope of this IMF needed a nugget (singular dense system).
    pub regularised: bool,
    /// Largest nugget used (0 when not regularised).
    pub max_nugget: f64,
    /// Largest |e(v) − h(v)| at the extrema over all envelope fits of this IMF.
    pub max_interpolation_error: f64,
}

/// Wall-clock seconds per phase.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PhaseTimes {
    /// Operators, symbolic analysis, engines (paid once per [`Decomposer`]).
    pub setup: f64,
    /// Extrema detection (and zero crossings).
    pub extrema: f64,
    /// Envelope fits.
    pub envelopes: f64,
    /// Mean subtraction, stop rules, bookkeeping.
    pub update: f64,
    /// Total of this decomposition, setup included.
    pub total: f64,
}

/// The result: IMFs, residual and diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct Decomposition {
    /// Vertices per IMF.
    pub vertex_count: usize,
    /// The IMFs, k × V row-major: IMF i occupies `imfs[i*V..(i+1)*V]`, finest first.
    pub imfs: Vec<f64>,
    /// x − Σ IMFs (compensated), length V.
    pub residual: Vec<f64>,
    /// One entry per IMF.
    pub diagnostics: Vec<ImfDiagnostics>,
    /// Huang's orthogonality index Σ_{j≠k} ⟨C_j, C_k⟩ / ⟨x, x⟩ over the IMFs and the
    /// residual (vertex sums, unweighted; 0 for a zero signal).
    pub orthogonality_index: f64,
    /// max_v |Σ_k c_k(v) + r(v) − x(v)|, summed in IMF order then the residual.
    pub reconstruction_error: f64,
    /// max_v |x(v)|, the scale of `reconstruction_error`.
    pub signal_max_abs: f64,
    /// The options used. For the biharmonic envelope `domain` is `Surface` when the
    /// parameter sphere's operator was numerically singular (a badly graded
    /// parametrisation) and the decomposition was redone on the surface.
    pub options: EmdOptions,
    /// Seconds per phase.
    pub timings: PhaseTimes,
    /// Why the decomposition ran on another domain than the options asked for, when
    /// it did (the parameter sphere's operator was singular); `None` otherwise.
    pub fallback: Option<String>,
    /// The spread across trials of a noise-assisted decomposition
    /// ([`EmdOptions::ensemble`]); `None` for plain EMD.
    pub ensemble: Option<EnsembleReport>,
}

impl Decomposition {
    /// Number of IMFs.
    pub fn imf_count(&self) -> usize {
        self.diagnostics.len()
    }

    /// IMF `k` (0 = finest).
    pub fn imf(&self, k: usize) -> &[f64] {
        &self.imfs[k * self.vertex_count..(k + 1) * self.vertex_count]
    }

    /// Σ IMFs + residual, in that order.
    pub fn reconstruct(&self) -> Vec<f64> {
        let mut x = vec![0.0; self.vertex_count];
        for k in 0..self.imf_count() {
            for (a, c) in x.iter_mut().zip(self.imf(k)) {
                *a += c;
            }
        }
        for (a, r) in x.iter_mut().zip(&self.residual) {
            *a += r;
        }
        x
    }

    /// Σ_k g_k · IMF_k (g = `gains`) + residual_gain · residual ([`weighted_sum`]); IMFs
    /// past the last gain are left out.
    pub fn weighted_sum(&self, gains: &[f64], residual_gain: f64) -> Vec<f64> {
        let k = gains.len().min(self.imf_count());
        weighted_sum(
            &self.imfs[..k * self.vertex_count],
            &self.residual,
            &gains[..k],
            residual_gain,
        )
    }
}

/// Σ_k g_k · IMF_k (g = `gains`) + residual_gain · residual over IMFs stored one after the
/// other in `imfs` (each as long as `residual`), summed in IMF order then the
/// residual. Gain 0 drops a term exactly and gain 1 keeps it exactly, so every
/// selection, weighting and reconstruction is this one sum.
pub fn weighted_sum(imfs: &[f64], residual: &[f64], gains: &[f64], residual_gain: f64) -> Vec<f64> {
    let n = residual.len();
    let mut sum = vec![0.0; n];
    for (imf, &gain) in imfs.chunks_exact(n.max(1)).zip(gains) {
        for (s, c) in sum.iter_mut().zip(imf) {
            *s += gain * c;
        }
    }
    for (s, r) in sum.iter_mut().zip(residual) {
        *s += residual_gain * r;
    }
    sum
}

/// What the progress callback sees once per sift.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Progress {
    /// Channel index (0 for single-channel signals).
    pub channel: usize,
    /// IMF being sifted, from 1.
    pub imf: usize,
    /// Sift about to run, from 1.
    pub sift: u32,
    /// Maxima of the current h.
    pub maxima: usize,
    /// Minima of the current h.
    pub minima: usize,
    /// Sifts completed so far in this decomposition.
    pub sifts_done: u64,
    /// Seconds since this decomposition started.
    pub elapsed: f64,
    /// Sifts per second so far (0 before the first sift completes).
    pub sift_rate: f64,
    /// For an ensemble: the trials finished of stage `imf` (0 being the
    /// noise's own decompositions), reported after each batch of trials; 0 for
    /// plain EMD.
    pub trials_done: u32,
}

/// A reusable decomposer: holds the mesh graph, the envelope engines and their
/// factorisations, so several signals (xyz channels) share the setup cost.
pub struct Decomposer {
    /// The 1-ring graph, shared with an ensemble's trials.
    adjacency: Arc<Adjacency>,
    options: EmdOptions,
    upper: Box<dyn Envelope>,
    lower: Box<dyn Envelope>,
    setup_seconds: f64,
    /// For biharmonic on the sphere: the surface geometry to fall back to when the
    /// sphere's operator is numerically singular.
    surface_fallback: Option<(Vec<Vec3>, Vec<[u32; 3]>)>,
    /// The biharmonic envelope's domain as used (`None` for dense envelopes).
    domain_used: Option<Domain>,
    /// Set when the decomposition left the requested domain (see [`Decomposer::run`]).
    fallback: Option<String>,
    /// The biharmonic solver the engines use and how it was chosen (biharmonic
    /// envelopes built by [`Decomposer::new`]); results record its solver.
    solver_choice: Option<SolverChoice>,
    /// Raised by another thread to stop the decomposition at its next sift
    /// ([`Decomposer::set_cancel_flag`]).
    cancel: Option<Arc<AtomicBool>>,
    /// Per-vertex scales of an ensemble's noise when it is white per unit area.
    noise_scale: Option<Arc<Vec<f64>>>,
    /// CEEMDAN's noise modes once decomposed: they depend only on this setup
    /// and its (fixed) options, not on the signal, so every channel reuses them.
    noise_modes: Option<Arc<Vec<Vec<f64>>>>,
}

/// The sphere's vectors, one per vertex of the mesh. `SpherePositions` holds
/// unit vectors already, so nothing is normalised again here.
fn unit_sphere(sphere: &SpherePositions, vertex_count: usize) -> Result<&[Vec3], EmdError> {
    if sphere.len() != vertex_count {
        return Err(EmdError::LengthMismatch {
            what: "sphere positions",
            expected: vertex_count,
            found: sphere.len(),
        });
    }
    Ok(sphere.as_slice())
}

/// The upper and lower envelope engines of one decomposition.
pub type EnvelopePair = (Box<dyn Envelope>, Box<dyn Envelope>);

/// Builds the upper and lower engines of `options.envelope` for a mesh and its sphere.
pub fn envelope_pair(
    mesh: &SurfaceMesh,
    sphere: &SpherePositions,
    options: &EmdOptions,
) -> Result<EnvelopePair, EmdError> {
    Ok(planned_envelope_pair(mesh, Some(sphere), options)?.0)
}

/// Refuses an envelope setting that needs the parameter sphere on a mesh without one.
fn needs_sphere(name: &'static str, what: String) -> EmdError {
    EmdError::InvalidOption {
        name,
        detail: format!(
            "{what}, and this mesh has no parameter sphere: decompose it with the biharmonic \
             envelope on the surface domain"
        ),
    }
}

/// [`envelope_pair`] (with no sphere: the surface domain only) and, for the
/// biharmonic envelope, the solver it chose.
fn planned_envelope_pair(
    mesh: &SurfaceMesh,
    sphere: Option<&SpherePositions>,
    options: &EmdOptions,
) -> Result<(EnvelopePair, Option<SolverChoice>), EmdError> {
    let unit = sphere
        .map(|s| unit_sphere(s, mesh.vertex_count()))
        .transpose()?;
    let tasks = options.solver_tasks;
    let dense_sphere = || {
        unit.ok_or_else(|| {
            needs_sphere(
                "envelope",
                format!(
                    "the {} envelope measures distances on the parameter sphere",
                    options.envelope
                ),
            )
        })
    };
    let dense = |pair: EnvelopePair| (pair, None);
    Ok(match options.envelope {
        EnvelopeOptions::KrigingLinear(d) => {
            let unit = dense_sphere()?;
            dense((
                Box::new(DenseEnvelope::<GreatCircleKernel>::new(
                    unit,
                    d.max_extrema,
                    tasks,
                )),
                Box::new(DenseEnvelope::<GreatCircleKernel>::new(
                    unit,
                    d.max_extrema,
                    tasks,
                )),
            ))
        }
        EnvelopeOptions::RbfCubic(d) => {
            let unit = dense_sphere()?;
            dense((
                Box::new(DenseEnvelope::<CubicChordKernel>::new(
                    unit,
                    d.max_extrema,
                    tasks,
                )),
                Box::new(DenseEnvelope::<CubicChordKernel>::new(
                    unit,
                    d.max_extrema,
                    tasks,
                )),
            ))
        }
        EnvelopeOptions::Biharmonic(b) => {
            let (pair, choice) = match (b.domain, unit) {
                (Domain::Sphere, Some(unit)) => {
                    biharmonic_pair(unit, mesh.triangles(), Some(mesh), "sphere", &b, tasks)?
                }
                (Domain::Sphere, None) => {
                    return Err(needs_sphere(
                        "domain",
                        "domain sphere fits the envelopes on the parameter sphere".to_owned(),
                    ));
                }
                (Domain::Surface, _) => biharmonic_pair(
                    mesh.positions(),
                    mesh.triangles(),
                    None,
                    "surface",
                    &b,
                    tasks,
                )?,
            };
            (pair, Some(choice))
        }
    })
}

/// The biharmonic engines over one geometry with the solver `options.solver`
/// resolves to on it ([`resolve_solver`]); `domain` names the geometry in errors,
/// `tasks` is [`EmdOptions::solver_tasks`]. `sphere_of` is the mesh when
/// `positions` are its unit sphere: the coarse engine triangulates the sphere and
/// walks the mesh's 1-rings, so only then is it available. A solver whose
/// predicted peak exceeds `options.max_memory` is refused here, before any
/// numeric work.
fn biharmonic_pair(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    sphere_of: Option<&SurfaceMesh>,
    domain: &'static str,
    options: &BiharmonicOptions,
    tasks: usize,
) -> Result<(EnvelopePair, SolverChoice), EmdError> {
    let n = positions.len();
    let on_sphere = sphere_of.is_some();
    let solver = resolve_solver(options.solver, n, on_sphere);
    let limit = options.max_memory;
    let modelled = |solver| {
        SolverChoice {
            solver,
            predicted_bytes: modelled_bytes(solver, n),
            limit,
        }
        .within_limit(n, on_sphere)
    };
    match solver {
        BiharmonicSolver::Coarse => {
            let Some(mesh) = sphere_of else {
                return Err(EmdError::InvalidOption {
                    name: "solver",
                    detail: "coarse triangulates the parameter sphere: it needs domain sphere"
                        .to_owned(),
                });
            };
            let choice = modelled(solver)?;
            let domain = Arc::new(CoarseDomain::new(
                mesh,
                positions,
                options.laplacian,
                BACKGROUND,
            ));
            let pair: EnvelopePair = (
                Box::new(CoarseBiharmonic::new(domain.clone())),
                Box::new(CoarseBiharmonic::new(domain)),
            );
            Ok((pair, choice))
        }
        BiharmonicSolver::Iterative => {
            let choice = modelled(solver)?;
            let system = BiharmonicSystem::new(positions, triangles, options.laplacian, domain)?;
            let op = Arc::new(IterativeOperator::from_system(system)?);
            let pair: EnvelopePair = (
                Box::new(BiharmonicCg::new(op.clone())),
                Box::new(BiharmonicCg::new(op)),
            );
            Ok((pair, choice))
        }
        BiharmonicSolver::Direct | BiharmonicSolver::Auto => {
            let BiharmonicSystem { q, .. } =
                BiharmonicSystem::new(positions, triangles, options.laplacian, domain)?;
            let op = BiharmonicOperator::from_matrix(q, domain)?;
            let choice = SolverChoice {
                solver: BiharmonicSolver::Direct,
                predicted_bytes: op.predicted_pair_bytes(tasks),
                limit,
            }
            .within_limit(n, on_sphere)?;
            let op = Arc::new(op);
            let pair: EnvelopePair = (
                Box::new(Biharmonic::new(op.clone(), tasks)),
                Box::new(Biharmonic::new(op, tasks)),
            );
            Ok((pair, choice))
        }
    }
}

/// IMFs with max|c| ≤ ROUNDING_LEVEL · max|x| are rounding noise and end the extraction.
const ROUNDING_LEVEL: f64 = 64.0 * f64::EPSILON;

/// Per-chunk statistics of one sift's update.
#[derive(Clone, Copy, Default)]
struct SiftStats {
    mean_sq: f64,
    h_sq: f64,
    above_theta1: usize,
    above_theta2: usize,
}

impl Decomposer {
    /// Prepares a decomposer: validates the options and the sphere, builds the 1-ring
    /// graph and the envelope engines (for biharmonic: Q and its symbolic Cholesky).
    pub fn new(
        mesh: &SurfaceMesh,
        sphere: &SpherePositions,
        options: &EmdOptions,
    ) -> Result<Self, EmdError> {
        Self::build(mesh, Some(sphere), options)
    }

    /// A decomposer of a mesh without a parameter sphere: only the biharmonic
    /// envelope on [`Domain::Surface`] runs there; other options are refused
    /// with [`EmdError::InvalidOption`]. The mesh is taken as one piece (see
    /// [`SurfaceDecomposer`] for meshes of several components).
    pub fn on_surface(mesh: &SurfaceMesh, options: &EmdOptions) -> Result<Self, EmdError> {
        Self::build(mesh, None, options)
    }

    fn build(
        mesh: &SurfaceMesh,
        sphere: Option<&SpherePositions>,
        options: &EmdOptions,
    ) -> Result<Self, EmdError> {
        let start = Instant::now();
        options.validate()?;
        let ((upper, lower), choice) = planned_envelope_pair(mesh, sphere, options)?;
        let mut this = Self::with_envelopes(mesh, options, upper, lower)?;
        if let Some(choice) = choice {
            this.solver_choice = Some(choice);
            if this.domain_used == Some(Domain::Sphere) {
                this.surface_fallback =
                    Some((mesh.positions().to_vec(), mesh.triangles().to_vec()));
            }
        }
        this.setup_seconds = start.elapsed().as_secs_f64();
        Ok(this)
    }

    /// A decomposer with caller-provided engines (for example a custom [`Envelope`]);
    /// `options.envelope` is then only recorded.
    pub fn with_envelopes(
        mesh: &SurfaceMesh,
        options: &EmdOptions,
        upper: Box<dyn Envelope>,
        lower: Box<dyn Envelope>,
    ) -> Result<Self, EmdError> {
        let start = Instant::now();
        options.validate()?;
        let adjacency = Arc::new(Adjacency::from_mesh(mesh));
        let noise_scale = options
            .ensemble
            .filter(|e| e.density == crate::options::NoiseDensity::Area)
            .map(|_| Arc::new(ensemble::area_scales(mesh)));
        Ok(Self {
            adjacency,
            options: options.clone(),
            upper,
            lower,
            setup_seconds: start.elapsed().as_secs_f64(),
            surface_fallback: None,
            domain_used: options.envelope.biharmonic().map(|b| b.domain),
            fallback: None,
            solver_choice: None,
            cancel: None,
            noise_scale,
            noise_modes: None,
        })
    }

    /// The options this decomposer runs with.
    pub fn options(&self) -> &EmdOptions {
        &self.options
    }

    /// The biharmonic solver [`Decomposer::new`] chose and its memory prediction
    /// (`None` for dense envelopes and caller-provided engines).
    pub fn solver_choice(&self) -> Option<SolverChoice> {
        self.solver_choice
    }

    /// The options results record: the requested ones with the biharmonic
    /// envelope's domain and solver as used (the chosen solver, or the options'
    /// for engines built elsewhere).
    fn options_used(&self) -> EmdOptions {
        let mut used = self.options.clone();
        if let Some(b) = used.envelope.biharmonic_mut() {
            if let Some(domain) = self.domain_used {
                b.domain = domain;
            }
            if let Some(choice) = self.solver_choice {
                b.solver = choice.solver;
            }
        }
        used
    }

    /// The biharmonic settings, for a biharmonic decomposer.
    fn biharmonic_options(&self) -> Option<BiharmonicOptions> {
        self.options.envelope.biharmonic().copied()
    }

    /// A flag that stops the decomposition when raised: it is read before every
    /// sift, which then ends with [`EmdError::Cancelled`] (an interrupt from a
    /// front end, such as Ctrl-C in Python). Raising it never changes a result
    /// that is returned.
    pub fn set_cancel_flag(&mut self, flag: Arc<AtomicBool>) {
        self.cancel = Some(flag);
    }

    /// Decomposes every channel of a signal, in order.
    pub fn decompose_signal(
        &mut self,
        signal: &Signal,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Vec<Decomposition>, EmdError> {
        signal
            .channels
            .iter()
            .enumerate()
            .map(|(c, ch)| {
                self.run(&ch.values, &mut |p: &Progress| {
                    progress(&Progress { channel: c, ..*p })
                })
            })
            .collect()
    }

    /// Decomposes one per-vertex signal.
    pub fn decompose(
        &mut self,
        signal: &[f64],
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Decomposition, EmdError> {
        self.run(signal, progress)
    }

    /// Runs the decomposition; a biharmonic fit that fails on the parameter sphere
    /// (numerically singular operator of a badly graded parametrisation) restarts the
    /// whole decomposition once with the surface operator, which the result's
    /// `options.domain` and `fallback` then record. The solver is chosen again for
    /// the surface from the requested one; an explicit `coarse`, which cannot run on
    /// the surface, is an error instead.
    fn run(
        &mut self,
        x: &[f64],
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Decomposition, EmdError> {
        if let Some(ensemble) = self.options.ensemble {
            return self.run_ensemble(x, ensemble, progress);
        }
        match self.run_once(x, progress) {
            Err(EmdError::SolverFailed {
                envelope: EnvelopeKind::Biharmonic,
                detail,
            }) if self.surface_fallback.is_some() => {
                let options = self
                    .biharmonic_options()
                    .expect("a biharmonic solve failed");
                if options.solver == BiharmonicSolver::Coarse {
                    return Err(EmdError::SolverFailed {
                        envelope: EnvelopeKind::Biharmonic,
                        detail: format!(
                            "{detail}; the coarse solver needs the parameter sphere, so there is \
                             no surface fallback: use --solver auto, or --domain surface with \
                             --solver iterative or direct"
                        ),
                    });
                }
                let start = Instant::now();
                let (positions, triangles) = self.surface_fallback.take().expect("checked above");
                let choice;
                ((self.upper, self.lower), choice) = biharmonic_pair(
                    &positions,
                    &triangles,
                    None,
                    "surface",
                    &options,
                    self.options.solver_tasks,
                )?;
                self.fallback = Some(format!(
                    "the biharmonic solve on the parameter sphere failed ({detail}); decomposed \
                     on the surface with the {} solver",
                    choice.solver
                ));
                self.solver_choice = Some(choice);
                self.domain_used = Some(Domain::Surface);
                self.setup_seconds += start.elapsed().as_secs_f64();
                self.run_once(x, progress)
            }
            other => other,
        }
    }

    /// What the decomposer fell back to, if it did (see [`Decomposition::fallback`]).
    pub fn fallback(&self) -> Option<&str> {
        self.fallback.as_deref()
    }

    fn run_once(
        &mut self,
        x: &[f64],
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Decomposition, EmdError> {
        let start = Instant::now();
        let n = self.adjacency.vertex_count();
        check_signal(x, n, "signal")?;
        let opts = self.options_used();
        let mut times = PhaseTimes {
            setup: self.setup_seconds,
            ..Default::default()
        };

        let signal_scale = max_abs(x);
        let mean_abs = if matches!(opts.stop, StopRule::RmsMean(_)) {
            crate::numeric::sum_abs(x) / n as f64
        } else {
            0.0
        };
        let mut remainder = x.to_vec();
        let mut imfs: Vec<f64> = Vec::new();
        let mut diagnostics = Vec::new();
        let mut h = vec![0.0; n];
        let mut upper = vec![0.0; n];
        let mut lower = vec![0.0; n];
        let (mut flags, mut maxima, mut minima) = (Vec::new(), Vec::new(), Vec::new());
        let (mut max_values, mut min_values) = (Vec::new(), Vec::new());
        let mut partials: Vec<SiftStats> = Vec::new();
        let mut sifts_done = 0u64;
        // Extrema of the remainder the last IMF was sifted from (see the module doc).
        let mut previous_extrema = usize::MAX;

        'imfs: for imf_index in 0..opts.max_imfs as usize {
            h.copy_from_slice(&remainder);
            if imf_index > 0 {
                // The remainder is the sum of the last IMF's mean envelopes: smooth,
                // and equal to both new envelopes at their extrema.
                self.upper.warm_start_hint(&h);
                self.lower.warm_start_hint(&h);
            }
            let t = Instant::now();
            self.adjacency
                .find_extrema_into(&h, &mut flags, &mut maxima, &mut minima);
            times.extrema += t.elapsed().as_secs_f64();
            let extrema = maxima.len() + minima.len();
            let not_coarser = opts.imf_stop == ImfStop::Coarser && extrema >= previous_extrema;
            if opts.imf_stop.too_few_extrema(maxima.len(), minima.len()) || not_coarser {
                break 'imfs;
            }
            previous_extrema = extrema;
            let first = ExtremaCount {
                maxima: maxima.len(),
                minima: minima.len(),
            };
            let mut counts = (maxima.len(), minima.len(), 0usize);
            if matches!(opts.stop, StopRule::SNumber(_)) {
                counts.2 = self.adjacency.zero_crossings(&h);
            }
            let mut diag = ImfDiagnostics {
                sifts: 0,
                stop: StopReason::MaxSifts,
                first_sift: first,
                last_sift: first,
                imf_extrema: first,
                rms: 0.0,
                energy: 0.0,
                regularised: false,
                max_nugget: 0.0,
                max_interpolation_error: 0.0,
            };
            let mut streak = 0u32;
            loop {
                diag.sifts += 1;
                diag.last_sift = ExtremaCount {
                    maxima: maxima.len(),
                    minima: minima.len(),
                };
                let elapsed = start.elapsed().as_secs_f64();
                progress(&Progress {
                    channel: 0,
                    imf: imf_index + 1,
                    sift: diag.sifts,
                    maxima: maxima.len(),
                    minima: minima.len(),
                    sifts_done,
                    elapsed,
                    sift_rate: if elapsed > 0.0 {
                        sifts_done as f64 / elapsed
                    } else {
                        0.0
                    },
                    trials_done: 0,
                });

                if self
                    .cancel
                    .as_ref()
                    .is_some_and(|flag| flag.load(Ordering::Relaxed))
                {
                    return Err(EmdError::Cancelled);
                }

                let t = Instant::now();
                max_values.clear();
                max_values.extend(maxima.iter().map(|&v| h[v as usize]));
                min_values.clear();
                min_values.extend(minima.iter().map(|&v| h[v as usize]));
                let (up, lo) = (&mut *self.upper, &mut *self.lower);
                let (fit_u, fit_l) = rayon::join(
                    || up.fit(&maxima, &max_values, &mut upper),
                    || lo.fit(&minima, &min_values, &mut lower),
                );
                for fit in [fit_u?, fit_l?] {
                    diag.regularised |= fit.regularised;
                    diag.max_nugget = diag.max_nugget.max(fit.nugget);
                    diag.max_interpolation_error = diag
                        .max_interpolation_error
                        .max(fit.max_interpolation_error);
                }
                times.envelopes += t.elapsed().as_secs_f64();

                let t = Instant::now();
                let stats = sift_update(&mut h, &upper, &lower, &opts.stop, &mut partials);
                hint_sifted_envelopes(&mut upper, &mut lower);
                self.upper.warm_start_hint(&upper);
                self.lower.warm_start_hint(&lower);
                times.update += t.elapsed().as_secs_f64();
                sifts_done += 1;

                let t = Instant::now();
                self.adjacency
                    .find_extrema_into(&h, &mut flags, &mut maxima, &mut minima);
                let mut new_counts = (maxima.len(), minima.len(), 0usize);
                if matches!(opts.stop, StopRule::SNumber(_)) {
                    new_counts.2 = self.adjacency.zero_crossings(&h);
                }
                times.extrema += t.elapsed().as_secs_f64();

                let close = |a: usize, b: usize| a.abs_diff(b) <= 1;
                streak = if close(counts.0, new_counts.0)
                    && close(counts.1, new_counts.1)
                    && close(counts.2, new_counts.2)
                {
                    streak + 1
                } else {
                    0
                };
                counts = new_counts;
                let mean_rms = (stats.mean_sq / n as f64).sqrt();
                let met = match opts.stop {
                    StopRule::Rms(t) => mean_rms < t,
                    StopRule::RmsRel(t) => mean_rms < t * (stats.h_sq / n as f64).sqrt(),
                    StopRule::RmsMean(t) => mean_rms < t * mean_abs,
                    StopRule::Cauchy(t) => stats.h_sq == 0.0 || stats.mean_sq / stats.h_sq < t,
                    StopRule::SNumber(s) => streak >= s,
                    StopRule::Rilling(r) => {
                        stats.above_theta2 == 0 && (stats.above_theta1 as f64) < r.alpha * n as f64
                    }
                    StopRule::Fixed(k) => diag.sifts >= k,
                };
                let stop = if met {
                    Some(if matches!(opts.stop, StopRule::Fixed(_)) {
                        StopReason::FixedCount
                    } else {
                        StopReason::Converged
                    })
                } else if opts.imf_stop.too_few_extrema(maxima.len(), minima.len()) {
                    Some(StopReason::TooFewExtrema)
                } else if diag.sifts >= opts.max_sifts {
                    Some(StopReason::MaxSifts)
                } else {
                    None
                };
                if let Some(reason) = stop {
                    diag.stop = reason;
                    break;
                }
            }
            // An IMF at the rounding level of the signal (a constant or linear-like
            // remainder whose envelopes reproduce it) carries nothing: stop, and the
            // remainder is the residual.
            if max_abs(&h) <= ROUNDING_LEVEL * signal_scale {
                break 'imfs;
            }
            let t = Instant::now();
            diag.imf_extrema = ExtremaCount {
                maxima: maxima.len(),
                minima: minima.len(),
            };
            diag.energy = sum_squares(&h);
            diag.rms = rms(&h);
            remainder
                .par_iter_mut()
                .zip(h.par_iter())
                .with_min_len(CHUNK)
                .for_each(|(r, c)| *r -= c);
            imfs.extend_from_slice(&h);
            diagnostics.push(diag);
            times.update += t.elapsed().as_secs_f64();
        }

        let t = Instant::now();
        let k = diagnostics.len();
        let residual = compensated_residual(x, &imfs, k);
        let reconstruction_error = {
            let mut worst = 0.0_f64;
            for v in 0..n {
                let mut s = 0.0;
                for i in 0..k {
                    s += imfs[i * n + v];
                }
                s += residual[v];
                worst = worst.max((s - x[v]).abs());
            }
            worst
        };
        let orthogonality_index = orthogonality_index(x, &imfs, &residual, k);
        times.update += t.elapsed().as_secs_f64();
        times.total = start.elapsed().as_secs_f64() + self.setup_seconds;
        Ok(Decomposition {
            vertex_count: n,
            imfs,
            residual,
            diagnostics,
            orthogonality_index,
            reconstruction_error,
            signal_max_abs: max_abs(x),
            options: opts,
            timings: times,
            fallback: self.fallback.clone(),
            ensemble: None,
        })
    }
}

/// h ← h − (upper + lower)/2 in one parallel pass, returning the statistics the stop
/// rules need (summed over fixed chunks, in chunk order).
fn sift_update(
    h: &mut [f64],
    upper: &[f64],
    lower: &[f64],
    rule: &StopRule,
    partials: &mut Vec<SiftStats>,
) -> SiftStats {
    let (theta1, theta2) = match rule {
        StopRule::Rilling(r) => (r.theta1, r.theta2),
        _ => (f64::INFINITY, f64::INFINITY),
    };
    h.par_chunks_mut(CHUNK)
        .zip(upper.par_chunks(CHUNK))
        .zip(lower.par_chunks(CHUNK))
        .map(|((hc, uc), lc)| {
            let mut s = SiftStats::default();
            for ((hv, &u), &l) in hc.iter_mut().zip(uc).zip(lc) {
                let mean = 0.5 * (u + l);
                s.mean_sq += mean * mean;
                s.h_sq += *hv * *hv;
                *hv -= mean;
                if theta1.is_finite() {
                    let amplitude = 0.5 * (u - l).abs();
                    let sigma = if mean == 0.0 {
                        0.0
                    } else {
                        mean.abs() / amplitude
                    };
                    s.above_theta1 += usize::from(sigma > theta1);
                    s.above_theta2 += usize::from(sigma > theta2);
                }
            }
            s
        })
        .collect_into_vec(partials);
    partials
        .iter()
        .fold(SiftStats::default(), |a, b| SiftStats {
            mean_sq: a.mean_sq + b.mean_sq,
            h_sq: a.h_sq + b.h_sq,
            above_theta1: a.above_theta1 + b.above_theta1,
            above_theta2: a.above_theta2 + b.above_theta2,
        })
}

/// Turns the envelopes U, L of a sift into guesses of the next sift's: that sift
/// interpolates h − m (m = (U + L)/2) at nearly the same extrema, so U − m = (U − L)/2
/// and L − m = −(U − L)/2, in place.
fn hint_sifted_envelopes(upper: &mut [f64], lower: &mut [f64]) {
    upper
        .par_iter_mut()
        .zip(lower.par_iter_mut())
        .with_min_len(CHUNK)
        .for_each(|(u, l)| {
            let half = 0.5 * (*u - *l);
            (*u, *l) = (half, -half);
        });
}

/// r = x − Σ_k c_k per vertex with Neumaier's compensated sum of the IMFs.
fn compensated_residual(x: &[f64], imfs: &[f64], k: usize) -> Vec<f64> {
    let n = x.len();
    let mut residual = vec![0.0; n];
    residual
        .par_iter_mut()
        .enumerate()
        .with_min_len(CHUNK)
        .for_each(|(v, r)| {
            let (mut s, mut e) = (0.0, 0.0);
            for i in 0..k {
                let (s2, e2) = two_sum(s, imfs[i * n + v]);
                s = s2;
                e += e2;
            }
            let (d, de) = two_sum(x[v], -s);
            *r = d + (de - e);
        });
    residual
}

/// Huang (1998): IO = Σ_{j≠k} ⟨C_j, C_k⟩ / ⟨x, x⟩ over IMFs and residual.
fn orthogonality_index(x: &[f64], imfs: &[f64], residual: &[f64], k: usize) -> f64 {
    let n = x.len();
    let denom = sum_squares(x);
    if denom == 0.0 {
        return 0.0;
    }
    let component = |i: usize| {
        if i < k {
            &imfs[i * n..(i + 1) * n]
        } else {
            residual
        }
    };
    let mut cross = 0.0;
    for i in 0..=k {
        for j in i + 1..=k {
            cross += 2.0 * dot(component(i), component(j));
        }
    }
    cross / denom
}

/// One-shot decomposition of a per-vertex signal; see [`Decomposer`] to reuse the setup.
pub fn decompose(
    mesh: &SurfaceMesh,
    sphere: &SpherePositions,
    signal: &[f64],
    options: &EmdOptions,
    progress: &mut dyn FnMut(&Progress),
) -> Result<Decomposition, EmdError> {
    Decomposer::new(mesh, sphere, options)?.decompose(signal, progress)
}

/// Finds the maxima and minima of a per-vertex signal on the mesh (tie-break by
/// vertex index, see docs/EMD.md).
pub fn find_extrema(mesh: &SurfaceMesh, h: &[f64]) -> Result<crate::Extrema, EmdError> {
    check_signal(h, mesh.vertex_count(), "signal")?;
    let adjacency = Adjacency::from_mesh(mesh);
    let mut e = crate::Extrema::default();
    adjacency.find_extrema_into(h, &mut Vec::new(), &mut e.maxima, &mut e.minima);
    Ok(e)
}

/// Decomposes a signal's channels with one shared setup.
pub fn decompose_signal(
    mesh: &SurfaceMesh,
    sphere: &SpherePositions,
    signal: &Signal,
    options: &EmdOptions,
    progress: &mut dyn FnMut(&Progress),
) -> Result<Vec<Decomposition>, EmdError> {
    Decomposer::new(mesh, sphere, options)?.decompose_signal(signal, progress)
}
