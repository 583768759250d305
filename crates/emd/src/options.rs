//! The choices a decomposition takes, as plain data the CLI can parse and print.
//!
//! Everything here has a textual form (`FromStr` + `Display`, round-tripping) so that
//! `--stop rms-rel:0.05` or `--envelope biharmonic` reach the library unchanged and
//! the options used can be echoed back in diagnostics. The serialisable wire form is
//! defined by the io crate, not here.

use std::fmt;
use std::str::FromStr;

use crate::error::{EmdError, ParseOptionError};

/// Gives a fieldless option enum `ALL` (every choice, in documentation order),
/// `name`, `Display` and `FromStr` from one table of names, so that parsing,
/// printing and the error's list of choices cannot drift apart.
macro_rules! option_names {
    ($kind:ident, $what:literal, { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $kind {
            /// Every choice, in documentation order.
            pub const ALL: [$kind; [$($name),+].len()] = [$(Self::$variant),+];

            /// The name accepted on the command line and written to files.
            pub fn name(self) -> &'static str {
                match self {
                    $(Self::$variant => $name),+
                }
            }
        }

        impl fmt::Display for $kind {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }

        impl FromStr for $kind {
            type Err = ParseOptionError;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                Self::ALL
                    .into_iter()
                    .find(|k| k.name() == s)
                    .ok_or_else(|| ParseOptionError {
                        what: $what,
                        input: s.to_owned(),
                        detail: expected_one_of(&[$($name),+]),
                    })
            }
        }
    };
}

/// "expected a, b or c".
fn expected_one_of(names: &[&str]) -> String {
    match names {
        [] => "expected nothing".to_owned(),
        [only] => format!("expected {only}"),
        [init @ .., last] => format!("expected {} or {last}", init.join(", ")),
    }
}

/// Which interpolator builds the upper and lower envelopes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EnvelopeKind {
    /// Ordinary Kriging, linear variogram in great-circle distance (the paper's).
    KrigingLinear,
    /// Cubic polyharmonic spline r³ in chord distance with linear drift.
    RbfCubic,
    /// Sparse biharmonic interpolation, minimising (Lf)ᵀM⁻¹(Lf).
    Biharmonic,
}

option_names!(EnvelopeKind, "envelope", {
    KrigingLinear => "kriging-linear",
    RbfCubic => "rbf-cubic",
    Biharmonic => "biharmonic",
});

/// Which mesh the biharmonic envelope takes its Laplacian and mass matrix from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Domain {
    /// The parameter sphere (same connectivity, sphere positions). The default: the
    /// envelope then depends only on the parametrisation, like the dense envelopes.
    #[default]
    Sphere,
    /// The original surface, so smoothness is measured along the shape itself.
    Surface,
}

option_names!(Domain, "domain", {
    Sphere => "sphere",
    Surface => "surface",
});

/// Which discretisation of the Laplace–Beltrami operator the biharmonic envelope's
/// energy (Lf)ᵀM⁻¹(Lf) uses, on its domain (see docs/SOLVERS.md, "The Laplacian").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum LaplacianKind {
    /// The cotangent Laplacian of the intrinsic Delaunay triangulation of the domain
    /// mesh (Bobenko & Springborn 2007): the same vertices and metric, edges flipped
    /// until every one is Delaunay, so every weight is non-negative. The default: on
    /// meshes with obtuse triangles the system is better conditioned (turbineblade's
    /// sphere: 1.5–2.4× fewer multigrid iterations) and the energy has no negative
    /// weights. On a Delaunay mesh it equals [`Self::Cotangent`].
    #[default]
    IntrinsicDelaunay,
    /// The cotangent Laplacian of the mesh as given (Pinkall & Polthier 1993), with
    /// negative weights on edges whose opposite angles sum to more than π. What
    /// empiquency used before the option existed.
    Cotangent,
}

option_names!(LaplacianKind, "laplacian", {
    IntrinsicDelaunay => "intrinsic-delaunay",
    Cotangent => "cotangent",
});

/// How the biharmonic envelope solves its constrained system (both give the same
/// envelope up to the iterative tolerance; see docs/SOLVERS.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum BiharmonicSolver {
    /// Direct up to [`crate::solver_plan::DIRECT_MAX_VERTICES`] vertices; beyond,
    /// coarse on the sphere domain and iterative on the surface. The choice depends
    /// on the mesh and the options alone, never on the machine; the memory limit
    /// only refuses ([`BiharmonicOptions::max_memory`]). The direct solve is exact
    /// and fast up to there; beyond, its time grows as V^1.5 and each of its three
    /// factors as V^1.2, and the exact iterative solve takes minutes per sift, so
    /// the default gives up exactness for the coarse solver (docs/SOLVERS.md).
    #[default]
    Auto,
    /// Sparse Cholesky of the constrained system, refactored when the extrema change:
    /// exact to rounding, O(V^1.5) time and fill.
    Direct,
    /// Conjugate gradients preconditioned by multigrid, warm-started across sifts:
    /// O(V) memory and time per iteration.
    Iterative,
    /// Approximate by design: the same energy on the spherical Delaunay triangulation
    /// of the extrema and a fixed background subset of
    /// about 50,000 (`BACKGROUND`) vertices, carried to the others by a
    /// quadratic-exact blend (sphere domain only). Exact at the extrema; elsewhere within 3e-2 of the exact
    /// envelope, relative L2 (3e-4 for igea's radius, 1–2e-2 for its noise-scale
    /// remainder; docs/SOLVERS.md).
    Coarse,
}

impl BiharmonicSolver {
    /// "the direct biharmonic solver", for messages.
    pub fn describe(self) -> &'static str {
        match self {
            Self::Auto => "the automatically chosen biharmonic solver",
            Self::Direct => "the direct biharmonic solver",
            Self::Iterative => "the iterative biharmonic solver",
            Self::Coarse => "the coarse biharmonic solver",
        }
    }
}

option_names!(BiharmonicSolver, "solver", {
    Auto => "auto",
    Direct => "direct",
    Iterative => "iterative",
    Coarse => "coarse",
});

/// When IMF extraction ends, besides `max_imfs` and an IMF at the signal's rounding
/// level. Every function on a closed surface has at least one maximum and one
/// minimum (the global ones), so a remainder with only those two is the sphere's
/// analogue of a monotonic residual in 1-D EMD.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ImfStop {
    /// End when the remainder has fewer than two maxima or fewer than two minima
    /// (one of its envelopes would be flat), or when it has at least as many
    /// extrema (maxima + minima) as the remainder the last IMF was sifted from.
    /// Each IMF takes the finest oscillation out, so a remainder that is not
    /// coarser shows the envelopes making extrema of their own; further IMFs would
    /// be their artefacts. The default: without it, biharmonic surface envelopes of
    /// few extrema produced IMFs up to the cap on meshes with protrusions
    /// (docs/EMD.md, "Ending the extraction").
    #[default]
    Coarser,
    /// The classic rule of 1-D EMD and of the paper ("until there are no more
    /// extrema left"): extract until the remainder has no extrema but its global
    /// maximum and minimum (one maximum and one minimum), or `max_imfs` is reached.
    /// Kriging's cone-shaped envelopes add extrema, so under this rule its IMF count
    /// is set by `max_imfs` (the paper's 11).
    Extrema,
}

impl ImfStop {
    /// Whether a remainder (or a sifted h) with these extrema counts has too few
    /// extrema to be sifted under this rule.
    pub fn too_few_extrema(self, maxima: usize, minima: usize) -> bool {
        match self {
            Self::Coarser => maxima < 2 || minima < 2,
            Self::Extrema => maxima < 2 && minima < 2,
        }
    }
}

option_names!(ImfStop, "IMF stopping rule", {
    Coarser => "coarser",
    Extrema => "extrema",
});

/// Which noise-assisted decomposition an ensemble runs (docs/EMD.md, "Ensembles").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EnsembleMethod {
    /// Ensemble EMD (Wu & Huang 2009): each trial decomposes the signal plus its own
    /// white noise; the IMFs and the residual are the trials' means, so they sum
    /// to the signal only up to the mean noise left in them (reported, not hidden).
    Eemd,
    /// Complete EEMD with adaptive noise, improved (Colominas, Schlotthauer &
    /// Torres 2014): stage k adds every trial's own k-th noise mode to the
    /// remainder and averages the local means; exactly complete.
    Ceemdan,
}

option_names!(EnsembleMethod, "ensemble method", {
    Eemd => "eemd",
    Ceemdan => "ceemdan",
});

/// How the ensemble's white noise is spread over the mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum NoiseDensity {
    /// The same variance at every vertex (the default, as in 1-D EMD, where samples
    /// are evenly spaced).
    #[default]
    Vertex,
    /// White per unit area: each vertex's variance is inversely proportional to
    /// its area (a third of its faces' areas on the surface), so that a badly
    /// graded mesh gets no more noise where its vertices are dense.
    Area,
}

option_names!(NoiseDensity, "noise density", {
    Vertex => "vertex",
    Area => "area",
});

/// The seed of an ensemble's noise unless one is given.
pub const DEFAULT_SEED: u64 = 2009;

/// A noise-assisted decomposition: the method, its trials and their noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnsembleOptions {
    /// EEMD or CEEMDAN.
    pub method: EnsembleMethod,
    /// Noise realisations, at least 1.
    pub trials: u32,
    /// The noise's standard deviation relative to the signal's (for example 0.2).
    pub noise: f64,
    /// Keys the noise generator with the trial index (docs/EMD.md, "Ensembles").
    pub seed: u64,
    /// How the noise is spread over the mesh.
    pub density: NoiseDensity,
}

impl EnsembleOptions {
    /// Checks the trial count and the noise level.
    pub fn validate(&self) -> Result<(), EmdError> {
        let bad = |detail: String| {
            Err(EmdError::InvalidOption {
                name: "ensemble",
                detail,
            })
        };
        if self.trials == 0 {
            return bad("needs at least 1 trial".to_owned());
        }
        if !(self.noise.is_finite() && self.noise > 0.0) {
            return bad(format!("noise {} must be finite and positive", self.noise));
        }
        Ok(())
    }
}

impl fmt::Display for EnsembleOptions {
    /// `METHOD:TRIALS:NOISE`, as `--ensemble` takes it (the seed and the
    /// density are separate settings).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.method, self.trials, self.noise)
    }
}

impl FromStr for EnsembleOptions {
    type Err = ParseOptionError;
    /// `eemd:TRIALS:NOISE` or `ceemdan:TRIALS:NOISE`, with the default seed
    /// and density.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = |detail: String| ParseOptionError {
            what: "ensemble",
            input: s.to_owned(),
            detail,
        };
        let syntax = "expected eemd:TRIALS:NOISE or ceemdan:TRIALS:NOISE, e.g. ceemdan:50:0.2";
        let parts: Vec<&str> = s.split(':').collect();
        let [method, trials, noise] = parts.as_slice() else {
            return Err(err(syntax.to_owned()));
        };
        let method: EnsembleMethod = method
            .parse()
            .map_err(|e: ParseOptionError| err(e.detail))?;
        let trials: u32 = trials.trim().parse().map_err(|e| {
            err(format!(
                "trials {trials:?} is not a whole number ({e}); {syntax}"
            ))
        })?;
        let noise: f64 = noise
            .trim()
            .parse()
            .map_err(|e| err(format!("noise {noise:?} is not a number ({e}); {syntax}")))?;
        let options = Self {
            method,
            trials,
            noise,
            seed: DEFAULT_SEED,
            density: NoiseDensity::default(),
        };
        options.validate().map_err(|e| err(e.to_string()))?;
        Ok(options)
    }
}

/// Thresholds of Rilling, Flandrin & Gonçalvès (2003) on σ = |mean| / amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RillingThresholds {
    /// σ must stay below θ1 on all but a fraction α of the vertices (0.05).
    pub theta1: f64,
    /// σ must stay below θ2 everywhere (0.5).
    pub theta2: f64,
    /// The tolerated fraction of vertices above θ1 (0.05).
    pub alpha: f64,
}

impl Default for RillingThresholds {
    fn default() -> Self {
        Self {
            theta1: 0.05,
            theta2: 0.5,
            alpha: 0.05,
        }
    }
}

/// When to stop sifting one IMF. Every rule is additionally capped by
/// [`EmdOptions::max_sifts`].
///
/// Notation: one sift maps h to h' = h − m with the mean envelope m = (upper + lower)/2;
/// sums and RMS run over vertices (unweighted).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StopRule {
    /// `rms:T` (the paper's, T = 0.01): stop when RMS(h − h') = RMS(m) < T, in signal units.
    Rms(f64),
    /// `rms-rel:T`: stop when RMS(m) < T · RMS(h).
    RmsRel(f64),
    /// `rms-mean:T`: the paper's rule made scale-free: stop when
    /// RMS(m) < T · mean_v |x_v|, with x the signal being decomposed (for the
    /// radius, its mean radius). A mesh in millimetres and the same mesh in metres
    /// then take the same sifts, so their IMFs differ only by the scale.
    RmsMean(f64),
    /// `cauchy:T`: Huang's standard deviation Σ(h − h')² / Σh² < T (MATLAB's default 0.2).
    Cauchy(f64),
    /// `snumber:S`: the counts of maxima, minima and zero-crossing edges each change by
    /// at most one for S consecutive sifts.
    SNumber(u32),
    /// `rilling` (or `rilling:θ1,θ2,α`): Rilling's two-threshold rule on |m| / a with
    /// amplitude a = |upper − lower| / 2.
    Rilling(RillingThresholds),
    /// `fixed:N`: exactly N sifts.
    Fixed(u32),
}

impl StopRule {
    /// Checks thresholds are finite and positive and counts at least one.
    pub fn validate(&self) -> Result<(), EmdError> {
        let bad = |detail: String| {
            Err(EmdError::InvalidOption {
                name: "stop",
                detail,
            })
        };
        match *self {
            Self::Rms(t) | Self::RmsRel(t) | Self::RmsMean(t) | Self::Cauchy(t)
                if !(t.is_finite() && t > 0.0) =>
            {
                bad(format!("threshold {t} must be finite and positive"))
            }
            Self::SNumber(0) | Self::Fixed(0) => bad("count must be at least 1".to_owned()),
            Self::Rilling(r)
                if !(r.theta1.is_finite()
                    && r.theta2.is_finite()
                    && r.theta1 > 0.0
                    && r.theta2 >= r.theta1
                    && (0.0..1.0).contains(&r.alpha)) =>
            {
                bad(format!(
                    "rilling thresholds need 0 < θ1 ≤ θ2 and 0 ≤ α < 1, got {},{},{}",
                    r.theta1, r.theta2, r.alpha
                ))
            }
            _ => Ok(()),
        }
    }
}

impl fmt::Display for StopRule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Rms(t) => write!(f, "rms:{t}"),
            Self::RmsRel(t) => write!(f, "rms-rel:{t}"),
            Self::RmsMean(t) => write!(f, "rms-mean:{t}"),
            Self::Cauchy(t) => write!(f, "cauchy:{t}"),
            Self::SNumber(s) => write!(f, "snumber:{s}"),
            Self::Rilling(r) if *r == RillingThresholds::default() => f.write_str("rilling"),
            Self::Rilling(r) => write!(f, "rilling:{},{},{}", r.theta1, r.theta2, r.alpha),
            Self::Fixed(n) => write!(f, "fixed:{n}"),
        }
    }
}

const STOP_SYNTAX: &str = "expected rms:T, rms-rel:T, rms-mean:T, cauchy:T, snumber:S, rilling, \
                           rilling:θ1,θ2,α or fixed:N";

impl FromStr for StopRule {
    type Err = ParseOptionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = |detail: String| ParseOptionError {
            what: "stopping rule",
            input: s.to_owned(),
            detail,
        };
        let (name, arg) = match s.split_once(':') {
            Some((n, a)) => (n, Some(a)),
            None => (s, None),
        };
        let real = |a: Option<&str>| -> Result<f64, ParseOptionError> {
            let a = a.ok_or_else(|| err(format!("{name} needs a threshold; {STOP_SYNTAX}")))?;
            a.trim()
                .parse::<f64>()
                .map_err(|e| err(format!("threshold {a:?} is not a number ({e})")))
        };
        let count = |a: Option<&str>| -> Result<u32, ParseOptionError> {
            let a = a.ok_or_else(|| err(format!("{name} needs a count; {STOP_SYNTAX}")))?;
            a.trim()
                .parse::<u32>()
                .map_err(|e| err(format!("count {a:?} is not a whole number ({e})")))
        };
        let rule = match name {
            "rms" => Self::Rms(real(arg)?),
            "rms-rel" => Self::RmsRel(real(arg)?),
            "rms-mean" => Self::RmsMean(real(arg)?),
            "cauchy" => Self::Cauchy(real(arg)?),
            "snumber" => Self::SNumber(count(arg)?),
            "fixed" => Self::Fixed(count(arg)?),
            "rilling" => match arg {
                None => Self::Rilling(RillingThresholds::default()),
                Some(a) => {
                    let parts: Vec<&str> = a.split(',').collect();
                    if parts.len() != 3 {
                        return Err(err("rilling takes three numbers θ1,θ2,α".to_owned()));
                    }
                    let v: Vec<f64> = parts
                        .iter()
                        .map(|p| real(Some(p)))
                        .collect::<Result<_, _>>()?;
                    Self::Rilling(RillingThresholds {
                        theta1: v[0],
                        theta2: v[1],
                        alpha: v[2],
                    })
                }
            },
            _ => return Err(err(format!("unknown rule {name:?}; {STOP_SYNTAX}"))),
        };
        rule.validate().map_err(|e| err(e.to_string()))?;
        Ok(rule)
    }
}

/// Settings of a dense envelope (Kriging, RBF): one linear system over all the
/// extrema, so its only setting is how large that system may grow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DenseOptions {
    /// Largest number of extrema the envelope accepts; its matrix needs
    /// 8·(n+4)² bytes. Above it the decomposition fails with
    /// [`EmdError::TooManyExtrema`] instead of exhausting memory. A resource
    /// limit: it refuses a run, it never changes one.
    pub max_extrema: usize,
}

/// The default [`DenseOptions::max_extrema`]: a 1.1 GiB system.
pub const DEFAULT_MAX_DENSE_EXTREMA: usize = 12_000;

impl Default for DenseOptions {
    fn default() -> Self {
        Self {
            max_extrema: DEFAULT_MAX_DENSE_EXTREMA,
        }
    }
}

/// Settings of the sparse biharmonic envelope.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BiharmonicOptions {
    /// Where smoothness is measured.
    pub domain: Domain,
    /// Which Laplacian the energy uses.
    pub laplacian: LaplacianKind,
    /// How the system is solved. A finished decomposition records the solver
    /// `Auto` resolved to.
    pub solver: BiharmonicSolver,
    /// Bytes the solver may use. A resource limit, never part of the method: a
    /// decomposition whose solver is predicted to need more is refused before
    /// any numeric work ([`crate::SolverChoice`]), and one that fits gives the
    /// same bits whatever the limit.
    pub max_memory: u64,
}

impl Default for BiharmonicOptions {
    fn default() -> Self {
        Self {
            domain: Domain::Sphere,
            laplacian: LaplacianKind::IntrinsicDelaunay,
            solver: BiharmonicSolver::Auto,
            max_memory: DEFAULT_MAX_SOLVER_MEMORY,
        }
    }
}

/// The interpolator of the envelopes, with the settings only it takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnvelopeOptions {
    /// Ordinary Kriging, linear variogram in great-circle distance (the paper's).
    KrigingLinear(DenseOptions),
    /// Cubic polyharmonic spline r³ in chord distance with linear drift.
    RbfCubic(DenseOptions),
    /// Sparse biharmonic interpolation, minimising (Lf)ᵀM⁻¹(Lf).
    Biharmonic(BiharmonicOptions),
}

impl Default for EnvelopeOptions {
    fn default() -> Self {
        Self::Biharmonic(BiharmonicOptions::default())
    }
}

impl From<EnvelopeKind> for EnvelopeOptions {
    /// The envelope of that kind with its default settings.
    fn from(kind: EnvelopeKind) -> Self {
        match kind {
            EnvelopeKind::KrigingLinear => Self::KrigingLinear(DenseOptions::default()),
            EnvelopeKind::RbfCubic => Self::RbfCubic(DenseOptions::default()),
            EnvelopeKind::Biharmonic => Self::Biharmonic(BiharmonicOptions::default()),
        }
    }
}

impl fmt::Display for EnvelopeOptions {
    /// The kind's name (`biharmonic`); the settings print through their fields.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.kind().name())
    }
}

impl From<BiharmonicOptions> for EnvelopeOptions {
    fn from(options: BiharmonicOptions) -> Self {
        Self::Biharmonic(options)
    }
}

impl EnvelopeOptions {
    /// Which interpolator this is.
    pub fn kind(&self) -> EnvelopeKind {
        match self {
            Self::KrigingLinear(_) => EnvelopeKind::KrigingLinear,
            Self::RbfCubic(_) => EnvelopeKind::RbfCubic,
            Self::Biharmonic(_) => EnvelopeKind::Biharmonic,
        }
    }

    /// The biharmonic settings, for the biharmonic envelope.
    pub fn biharmonic(&self) -> Option<&BiharmonicOptions> {
        match self {
            Self::Biharmonic(b) => Some(b),
            _ => None,
        }
    }

    /// The biharmonic settings to change, for the biharmonic envelope.
    pub fn biharmonic_mut(&mut self) -> Option<&mut BiharmonicOptions> {
        match self {
            Self::Biharmonic(b) => Some(b),
            _ => None,
        }
    }

    /// The dense settings, for Kriging and RBF.
    pub fn dense(&self) -> Option<&DenseOptions> {
        match self {
            Self::KrigingLinear(d) | Self::RbfCubic(d) => Some(d),
            Self::Biharmonic(_) => None,
        }
    }

    /// This envelope held to one memory limit: the biharmonic solver's
    /// [`BiharmonicOptions::max_memory`], or the extrema count whose dense
    /// matrix fits it ([`crate::dense_extrema_within`]).
    pub fn with_memory_limit(self, bytes: u64) -> Self {
        match self {
            Self::Biharmonic(b) => Self::Biharmonic(BiharmonicOptions {
                max_memory: bytes,
                ..b
            }),
            Self::KrigingLinear(_) => Self::KrigingLinear(DenseOptions {
                max_extrema: crate::dense_extrema_within(bytes),
            }),
            Self::RbfCubic(_) => Self::RbfCubic(DenseOptions {
                max_extrema: crate::dense_extrema_within(bytes),
            }),
        }
    }
}

/// Everything that controls a decomposition. Build with `EmdOptions::default()` and
/// override fields; [`EmdOptions::validate`] is called by the decomposition itself.
#[derive(Debug, Clone, PartialEq)]
pub struct EmdOptions {
    /// Interpolator of the envelopes, with its own settings.
    pub envelope: EnvelopeOptions,
    /// When one IMF's sifting stops.
    pub stop: StopRule,
    /// Cap on sifts per IMF (the paper's 100). Reaching it is a diagnostic, not an error.
    pub max_sifts: u32,
    /// Cap on the number of IMFs; extraction also stops when the remainder has fewer
    /// than two maxima or fewer than two minima.
    pub max_imfs: u32,
    /// What else ends IMF extraction.
    pub imf_stop: ImfStop,
    /// How many tasks faer splits each dense or sparse factorisation into. Part of the
    /// determinism contract: for a fixed value the output is bit-identical whatever the
    /// size of the rayon pool; 1 means sequential factorisations.
    pub solver_tasks: usize,
    /// A noise-assisted decomposition instead of plain EMD (`None`, the default).
    pub ensemble: Option<EnsembleOptions>,
}

/// The library's default [`BiharmonicOptions::max_memory`]: 4 GiB. The command line
/// passes its `--max-memory` instead; the limit refuses, it never changes the
/// result.
pub const DEFAULT_MAX_SOLVER_MEMORY: u64 = 4 << 30;

/// The default stopping rule, chosen by measurement (see docs/EMD.md).
pub const DEFAULT_STOP: StopRule = StopRule::Cauchy(0.2);

impl Default for EmdOptions {
    fn default() -> Self {
        Self {
            envelope: EnvelopeOptions::default(),
            stop: DEFAULT_STOP,
            max_sifts: 100,
            max_imfs: 64,
            imf_stop: ImfStop::Coarser,
            solver_tasks: 2,
            ensemble: None,
        }
    }
}

impl EmdOptions {
    /// These options with one memory limit ([`EnvelopeOptions::with_memory_limit`]).
    pub fn with_memory_limit(self, bytes: u64) -> Self {
        Self {
            envelope: self.envelope.with_memory_limit(bytes),
            ..self
        }
    }

    /// The paper's sifting settings (section V of "Empiquency representation of mesh
    /// surface based on empirical mode decomposition"): ordinary Kriging with a
    /// linear variogram in great-circle distance, at most 100 sifts per IMF, the
    /// first 11 IMFs, extraction until the remainder runs out of extrema, and its
    /// RMS threshold of 0.01 made scale-free as `rms-mean:0.01` (the paper's
    /// meshes are not in stated units). The paper also maps with the damped
    /// relaxation, which is a parametrisation option, not one of these.
    pub fn paper() -> Self {
        Self {
            envelope: EnvelopeOptions::KrigingLinear(DenseOptions::default()),
            stop: StopRule::RmsMean(0.01),
            max_sifts: 100,
            max_imfs: 11,
            imf_stop: ImfStop::Extrema,
            ..Self::default()
        }
    }

    /// Checks every field; the error names the field.
    pub fn validate(&self) -> Result<(), EmdError> {
        self.stop.validate()?;
        let positive = |name: &'static str, v: u64| {
            if v == 0 {
                Err(EmdError::InvalidOption {
                    name,
                    detail: "must be at least 1".to_owned(),
                })
            } else {
                Ok(())
            }
        };
        positive("max_sifts", u64::from(self.max_sifts))?;
        positive("max_imfs", u64::from(self.max_imfs))?;
        positive("solver_tasks", self.solver_tasks as u64)?;
        if let Some(ensemble) = &self.ensemble {
            ensemble.validate()?;
        }
        match self.envelope {
            EnvelopeOptions::KrigingLinear(d) | EnvelopeOptions::RbfCubic(d) => {
                positive("max_dense_extrema", d.max_extrema as u64)?;
            }
            EnvelopeOptions::Biharmonic(b) => {
                positive("max_solver_memory", b.max_memory)?;
                if b.solver == BiharmonicSolver::Coarse && b.domain != Domain::Sphere {
                    return Err(EmdError::InvalidOption {
                        name: "solver",
                        detail: "coarse triangulates the parameter sphere: it needs domain sphere"
                            .to_owned(),
                    });
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stop_rules_round_trip_through_text() {
        for text in [
            "rms:0.01",
            "rms-rel:0.05",
            "rms-mean:0.01",
            "cauchy:0.2",
            "snumber:3",
            "rilling",
            "rilling:0.1,0.6,0.02",
            "fixed:10",
        ] {
            let rule: StopRule = text.parse().unwrap();
            assert_eq!(rule.to_string(), text);
            assert_eq!(rule.to_string().parse::<StopRule>().unwrap(), rule);
        }
        assert_eq!(
            "rilling".parse::<StopRule>().unwrap(),
            StopRule::Rilling(Default::default())
        );
    }

    #[test]
    fn bad_stop_rules_are_rejected_with_the_syntax() {
        for text in [
            "",
            "rms",
            "rms:",
            "rms:-1",
            "rms:nan",
            "fixed:0",
            "fixed:2.5",
            "snumber:x",
            "bogus:1",
            "rilling:1,2",
            "rilling:0.5,0.1,0.05",
        ] {
            let e = text.parse::<StopRule>().unwrap_err();
            assert_eq!(e.input, text);
            assert!(!e.detail.is_empty());
        }
    }

    #[test]
    fn the_extrema_rule_sifts_until_only_the_global_extrema_remain() {
        // One maximum and several minima: one envelope is flat, the other is not.
        assert!(ImfStop::Coarser.too_few_extrema(1, 5));
        assert!(!ImfStop::Extrema.too_few_extrema(1, 5));
        assert!(!ImfStop::Extrema.too_few_extrema(4, 1));
        for rule in ImfStop::ALL {
            assert!(rule.too_few_extrema(1, 1), "{rule}");
            assert!(!rule.too_few_extrema(2, 2), "{rule}");
        }
    }

    #[test]
    fn envelope_and_domain_names_round_trip() {
        for k in EnvelopeKind::ALL {
            assert_eq!(k.to_string().parse::<EnvelopeKind>().unwrap(), k);
        }
        assert!("kriging".parse::<EnvelopeKind>().is_err());
        for d in Domain::ALL {
            assert_eq!(d.to_string().parse::<Domain>().unwrap(), d);
        }
        for s in BiharmonicSolver::ALL {
            assert_eq!(s.to_string().parse::<BiharmonicSolver>().unwrap(), s);
        }
        assert!("cg".parse::<BiharmonicSolver>().is_err());
        assert!("plane".parse::<Domain>().is_err());
        for l in LaplacianKind::ALL {
            assert_eq!(l.to_string().parse::<LaplacianKind>().unwrap(), l);
        }
        assert!("cot".parse::<LaplacianKind>().is_err());
        for r in ImfStop::ALL {
            assert_eq!(r.to_string().parse::<ImfStop>().unwrap(), r);
        }
        assert_eq!(
            "paper".parse::<ImfStop>().unwrap_err().detail,
            "expected coarser or extrema"
        );
    }

    #[test]
    fn a_wrong_name_lists_every_choice() {
        let e = "cg".parse::<BiharmonicSolver>().unwrap_err();
        assert_eq!((e.what, e.input.as_str()), ("solver", "cg"));
        assert_eq!(e.detail, "expected auto, direct, iterative or coarse");
        let e = "plane".parse::<Domain>().unwrap_err();
        assert_eq!(
            (e.what, e.detail.as_str()),
            ("domain", "expected sphere or surface")
        );
        assert_eq!(
            "x".parse::<EnvelopeKind>().unwrap_err().detail,
            "expected kriging-linear, rbf-cubic or biharmonic"
        );
        assert_eq!(
            "x".parse::<LaplacianKind>().unwrap_err().detail,
            "expected intrinsic-delaunay or cotangent"
        );
    }

    #[test]
    fn options_validation_names_the_field() {
        let mut o = EmdOptions {
            max_sifts: 0,
            ..Default::default()
        };
        assert!(matches!(
            o.validate(),
            Err(EmdError::InvalidOption {
                name: "max_sifts",
                ..
            })
        ));
        o.max_sifts = 5;
        assert!(o.validate().is_ok());
        o.stop = StopRule::Cauchy(f64::INFINITY);
        assert!(o.validate().is_err());
    }
}
