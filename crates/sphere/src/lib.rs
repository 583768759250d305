//! empiq-sphere: bijective maps of closed genus-0 meshes onto the unit sphere.
//!
//! Every later step of empiquency measures distances and interpolates on the
//! parameter sphere, so this crate turns a validated [`SphereMesh`] into one
//! unit vector per vertex (same vertex order) and says how good the map is.
//!
//! Methods (see [`Method`]): `conformal` (FLASH after Choi, Lam & Lui 2015,
//! the default, with a Tutte fallback; a mesh that already lies on a sphere
//! is taken as it is), `relax` (the damped Laplacian
//! relaxation of the mesh-EMD paper), `tutte` (fold-free Tutte embedding
//! through stereographic projection) and `external` (a sphere mesh the user
//! supplies). All report through one [`ParamReport`]; [`evaluate`] measures
//! any candidate sphere the same way.
//!
//! Conventions: faces are counter-clockwise seen from outside; a face is
//! flipped on the sphere when `a · (b × c) <= 0`; angles are in degrees in
//! reports. The conformal and Tutte results are Möbius-balanced so that the
//! vertex centroid is at the origin (to 1e-9, or as close as 50 Newton steps
//! get). Same input and options give bit-identical output whatever the
//! number of threads.
//!
//! ```
//! use empiq_mesh::{shapes, SphereMesh};
//! use empiq_sphere::{parametrize, ParamOptions};
//! let mesh = SphereMesh::from_soup(shapes::icosphere(2)).unwrap();
//! let map = parametrize(&mesh, &ParamOptions::default()).unwrap();
//! assert_eq!(map.positions.len(), mesh.vertex_count());
//! assert_eq!(map.report.quality.flipped_triangles, 0);
//! ```

mod conformal;
mod linear;
#[cfg(test)]
mod method_tests;
mod ordering;
mod pattern;
mod planar;
mod quality;
mod relax;
mod repair;
mod stereo;
mod supernodal;
#[cfg(test)]
mod test_shapes;
mod tutte;

use std::sync::OnceLock;
use std::time::Instant;

use empiq_mesh::{SphereMesh, SpherePositions, SpherePositionsError, TriangleSoup, Vec3};

use crate::conformal::SouthStep;
use crate::linear::{PatternCholesky, SolveFailure};
use crate::pattern::MeshPattern;
use crate::planar::Problem;
pub use crate::quality::Quality;

/// Möbius balancing stops when the vertex centroid is this close to the origin.
const BALANCE_TOLERANCE: f64 = 1e-9;
/// A mesh is taken as its own sphere (see `own_sphere`) when its vertices'
/// distances from their centroid differ by at most this share of the largest
/// (six significant digits, as text formats commonly store them).
const ON_SPHERE_TOLERANCE: f64 = 1e-6;
/// At most this many Newton steps of Möbius balancing.
const BALANCE_MAX_MAPS: usize = 50;

/// Which parametrisation to compute.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Method {
    /// FLASH spherical conformal map (Choi, Lam & Lui 2015); falls back to
    /// [`Method::Tutte`] when its result is not finite or has flips. A mesh
    /// that already lies on a sphere is its own conformal map and is only
    /// scaled onto the unit sphere ([`Diagnostics::on_sphere`]).
    #[default]
    Conformal,
    /// Damped Laplacian relaxation on the sphere (the mesh-EMD paper's scheme).
    Relax,
    /// Tutte embedding (uniform symmetric weights) + inverse stereographic projection.
    Tutte,
    /// A sphere mesh supplied by the user ([`ParamOptions::External`]).
    External,
}

impl Method {
    /// The lower-case name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Method::Conformal => "conformal",
            Method::Relax => "relax",
            Method::Tutte => "tutte",
            Method::External => "external",
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Method {
    type Err = ParamError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "conformal" => Ok(Method::Conformal),
            "relax" => Ok(Method::Relax),
            "tutte" => Ok(Method::Tutte),
            "external" => Ok(Method::External),
            other => Err(ParamError::InvalidOption {
                option: "method",
                reason: format!(
                    "unknown method `{other}` (expected conformal, relax, tutte or external)"
                ),
            }),
        }
    }
}

/// Update order of the `relax` method.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Sweep {
    /// In-place updates in vertex order (serial), as in the paper.
    #[default]
    GaussSeidel,
    /// Every vertex from the previous iterate (parallel, deterministic).
    Jacobi,
}

/// Starting point of the `relax` method (the paper leaves it open).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum RelaxStart {
    /// The [`Method::Tutte`] map with its default settings: fold-free, and
    /// the planar fixed point of the same uniform Laplacian (see
    /// docs/PARAMETRIZATION.md).
    #[default]
    Tutte,
    /// Central projection of the vertices around their centroid.
    Central,
    /// Central projection relaxed on a hierarchy of coarser graphs first,
    /// then prolonged (far fewer sweeps, but it can settle folded).
    Multilevel,
}

impl RelaxStart {
    /// The lower-case name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            RelaxStart::Multilevel => "multilevel",
            RelaxStart::Central => "central",
            RelaxStart::Tutte => "tutte",
        }
    }
}

impl std::fmt::Display for RelaxStart {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for RelaxStart {
    type Err = ParamError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "multilevel" => Ok(RelaxStart::Multilevel),
            "central" => Ok(RelaxStart::Central),
            "tutte" => Ok(RelaxStart::Tutte),
            other => Err(ParamError::InvalidOption {
                option: "relax_start",
                reason: format!("unknown start `{other}` (expected tutte, central or multilevel)"),
            }),
        }
    }
}

/// Fill-reducing ordering of the sparse Cholesky factorisations.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FillOrdering {
    /// faer's approximate minimum degree; the default (faster on brain,
    /// lion and the 1.6M-vertex benchmark, see docs/PARAMETRIZATION.md).
    #[default]
    Amd,
    /// Geometric nested dissection (recursive coordinate bisection): faster
    /// on smooth scans such as igea, slower on folded or thin shapes.
    NestedDissection,
}

/// What the linear maps share: the conformal map and Tutte's (which is also
/// the conformal map's fallback and the relaxation's default start).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LinearMapOptions {
    /// Apply Möbius balancing (default true).
    pub balance: bool,
    /// Fill-reducing ordering of the Cholesky factor (a
    /// [`SphericalParametrizer`] keeps the one of its first solve).
    pub ordering: FillOrdering,
}

impl Default for LinearMapOptions {
    fn default() -> Self {
        Self {
            balance: true,
            ordering: FillOrdering::Amd,
        }
    }
}

/// Settings of the conformal method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConformalOptions {
    /// Share of vertices (nearest the south pole) fixed in the Beltrami step,
    /// in (0, 1] (at least 3). Default 0.05: Choi et al. use 0.1; 0.05 gave
    /// lower mean angle distortion on david, brain and lion, while 0.02-0.03
    /// (better still there) failed to balance a dumbbell with a thin neck (see
    /// docs/PARAMETRIZATION.md).
    pub south_fraction: f64,
    /// Balancing and ordering, also of the Tutte fallback.
    pub linear: LinearMapOptions,
}

impl Default for ConformalOptions {
    fn default() -> Self {
        Self {
            south_fraction: 0.05,
            linear: LinearMapOptions::default(),
        }
    }
}

/// Settings of the paper's damped relaxation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelaxOptions {
    /// Damping η in [0, 1] (default 0.5).
    pub eta: f64,
    /// Maximum number of sweeps (default 2000; the corpus needs at most a few
    /// hundred from the Tutte start, see docs/PARAMETRIZATION.md).
    pub max_iters: usize,
    /// Sweep order (default Gauss-Seidel).
    pub sweep: Sweep,
    /// Starting point (default the Tutte map, with its default settings).
    pub start: RelaxStart,
    /// Stop when the largest vertex displacement of a sweep is at most this
    /// (on the unit sphere) and no face is flipped (default 3e-4, chosen on
    /// the corpus: see docs/PARAMETRIZATION.md).
    pub tolerance: f64,
}

impl Default for RelaxOptions {
    fn default() -> Self {
        Self {
            eta: 0.5,
            max_iters: 2000,
            sweep: Sweep::GaussSeidel,
            start: RelaxStart::Tutte,
            tolerance: 3e-4,
        }
    }
}

/// Options of [`parametrize`]: the method, with the settings only it takes.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamOptions {
    /// [`Method::Conformal`].
    Conformal(ConformalOptions),
    /// [`Method::Tutte`].
    Tutte(LinearMapOptions),
    /// [`Method::Relax`].
    Relax(RelaxOptions),
    /// [`Method::External`]: the user's sphere mesh (same vertex count and faces).
    External(TriangleSoup),
}

impl Default for ParamOptions {
    fn default() -> Self {
        Self::Conformal(ConformalOptions::default())
    }
}

impl ParamOptions {
    /// The default options of `method`; `external` has none, since it needs
    /// the user's sphere ([`ParamError::MissingExternalSphere`]).
    pub fn with_method(method: Method) -> Result<Self, ParamError> {
        Ok(match method {
            Method::Conformal => Self::Conformal(ConformalOptions::default()),
            Method::Tutte => Self::Tutte(LinearMapOptions::default()),
            Method::Relax => Self::Relax(RelaxOptions::default()),
            Method::External => return Err(ParamError::MissingExternalSphere),
        })
    }

    /// The method these options run.
    pub fn method(&self) -> Method {
        match self {
            Self::Conformal(_) => Method::Conformal,
            Self::Tutte(_) => Method::Tutte,
            Self::Relax(_) => Method::Relax,
            Self::External(_) => Method::External,
        }
    }

    fn validate(&self) -> Result<(), ParamError> {
        let bad = |option, reason: String| Err(ParamError::InvalidOption { option, reason });
        match self {
            Self::Relax(r) => {
                if !(0.0..=1.0).contains(&r.eta) {
                    return bad("eta", format!("{} is not in [0, 1]", r.eta));
                }
                if !(r.tolerance >= 0.0 && r.tolerance.is_finite()) {
                    return bad(
                        "tolerance",
                        format!("{} is not a finite non-negative number", r.tolerance),
                    );
                }
            }
            Self::Conformal(c) if !(c.south_fraction > 0.0 && c.south_fraction <= 1.0) => {
                return bad(
                    "south_fraction",
                    format!("{} is not in (0, 1]", c.south_fraction),
                );
            }
            _ => {}
        }
        Ok(())
    }
}

/// Why the conformal method handed over to Tutte.
#[derive(Clone, Debug, PartialEq)]
pub enum FallbackReason {
    /// A sparse solve failed or produced NaN/infinity.
    SolveFailed(String),
    /// The conformal map had this many flipped faces.
    Flips(usize),
}

/// Method-specific observations. Fields that do not apply stay at their defaults.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Diagnostics {
    /// `conformal`: why the plain cotangent FLASH map was not returned: it
    /// was replaced by the retry with positive weights (`method` still
    /// `Conformal`) or, if that had flips too, by Tutte (`method` `Tutte`).
    pub fallback: Option<FallbackReason>,
    /// `conformal`: the Tutte fallback was tried but kept the conformal map
    /// because Tutte had at least as many flips (or failed).
    pub fallback_rejected: bool,
    /// `conformal`: vertices fixed in the south-pole Beltrami step.
    pub south_fixed_vertices: Option<usize>,
    /// `conformal`: why the south-pole step was skipped, if it was.
    pub south_step_skipped: Option<String>,
    /// `conformal`: the mesh already lay on a sphere, so its own vertices,
    /// scaled onto the unit sphere, are the map and nothing was solved.
    pub on_sphere: bool,
    /// `conformal`/`tutte`: the face used as the big (boundary) triangle.
    pub big_face: Option<usize>,
    /// `tutte` (also as fallback): faces folded in the plane (0 by Tutte's theorem).
    pub planar_folds: usize,
    /// Newton steps of Möbius balancing.
    pub mobius_maps: usize,
    /// Stored values of the Cholesky factor (0 if nothing was factored).
    pub factor_nonzeros: usize,
    /// `relax`: the stopping rule was met (true for the direct methods).
    pub converged: bool,
    /// `relax`: largest vertex displacement in the last sweep.
    pub final_change: f64,
    /// `relax`: the spread was still shrinking at the end (see `spread`).
    pub collapse_detected: bool,
    /// Smallest eigenvalue of `Σ p pᵀ / n` over the sphere positions: 1/3 for
    /// evenly spread points, near 0 for a collapse onto a point or a circle.
    pub spread: f64,
}

/// What a parametrisation run did and how good its result is.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamReport {
    /// The method asked for.
    pub requested: Method,
    /// The method whose result was returned (differs after a fallback).
    pub method: Method,
    /// `relax`: sweeps; `conformal`/`tutte`: sparse solves; `external`: 0.
    pub iterations: usize,
    /// Wall-clock seconds of the map (not of the evaluation).
    pub seconds: f64,
    /// Flips, distortion and centroid of the result.
    pub quality: Quality,
    /// Method-specific observations.
    pub diagnostics: Diagnostics,
}

/// The parameter sphere: one unit vector per vertex, in the mesh's vertex order.
#[derive(Clone, Debug, PartialEq)]
pub struct SphericalParametrization {
    /// Unit vectors, `positions[v]` for vertex `v`.
    pub positions: SpherePositions,
    /// How the map was made and how good it is.
    pub report: ParamReport,
}

/// Errors of this crate. Messages name the offending option, vertex or face.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// An option is out of range.
    #[error("invalid option `{option}`: {reason}")]
    InvalidOption {
        /// The option's name.
        option: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// A map produced something that is not a unit vector per vertex (a numerical
    /// failure; the maps normalise every vertex).
    #[error("the map is not a unit sphere: {0}")]
    NotASphere(SpherePositionsError),
    /// `Method::External` without `ParamOptions::external_sphere`.
    #[error("method `external` needs a sphere mesh (ParamOptions::external_sphere)")]
    MissingExternalSphere,
    /// A sphere (external or evaluated) has another number of vertices.
    #[error("the sphere has {found} vertices but the mesh has {expected}")]
    VertexCountMismatch {
        /// The mesh's vertex count.
        expected: usize,
        /// The sphere's vertex count.
        found: usize,
    },
    /// The external sphere has another number of faces.
    #[error("the sphere has {found} faces but the mesh has {expected}")]
    FaceCountMismatch {
        /// The mesh's face count.
        expected: usize,
        /// The sphere's face count.
        found: usize,
    },
    /// The external sphere's faces differ from the mesh's.
    #[error("face {face} of the sphere is {found:?} but the mesh's face {face} is {expected:?}")]
    FaceMismatch {
        /// First differing face.
        face: usize,
        /// The mesh's face.
        expected: [u32; 3],
        /// The sphere's face.
        found: [u32; 3],
    },
    /// A sphere vertex cannot be normalised.
    #[error("sphere vertex {vertex} {reason}")]
    BadSphereVertex {
        /// The vertex.
        vertex: usize,
        /// "is not finite" or "is at the origin".
        reason: &'static str,
    },
    /// The connectivity is not that of a closed oriented manifold (only
    /// reachable if a [`SphereMesh`] invariant was broken).
    #[error("face {face}: {reason}")]
    BadConnectivity {
        /// A face involved.
        face: usize,
        /// What is wrong.
        reason: String,
    },
    /// A [`SphericalParametrizer`] was used with a mesh of other connectivity.
    #[error("the mesh's face {face} differs from the one the parametrizer was built for")]
    ConnectivityChanged {
        /// First differing face (or the face count if the counts differ).
        face: usize,
    },
    /// The mesh is too large for 32-bit slot indices.
    #[error("{what} has {count} entries, more than this crate supports")]
    TooLarge {
        /// Which structure.
        what: &'static str,
        /// Its size.
        count: usize,
    },
    /// The method could not produce a map (both the conformal map and its
    /// Tutte fallback failed, or Tutte alone failed).
    #[error("{method} parametrisation failed: {reason}")]
    SolveFailed {
        /// The method that failed.
        method: Method,
        /// The solver's reason.
        reason: String,
    },
}

/// A parametriser bound to one connectivity. It keeps the sparsity pattern
/// and the symbolic Cholesky analysis, so that parametrising several
/// geometries of the same mesh (e.g. after `SphereMesh::with_positions`)
/// skips the ordering and analysis.
#[derive(Debug)]
pub struct SphericalParametrizer {
    triangles: Vec<[u32; 3]>,
    pattern: MeshPattern,
    cholesky: OnceLock<Result<PatternCholesky, SolveFailure>>,
}

impl SphericalParametrizer {
    /// Prepares the pattern for `mesh`'s connectivity (the symbolic analysis
    /// runs on the first solve).
    pub fn new(mesh: &SphereMesh) -> Result<Self, ParamError> {
        Ok(Self {
            triangles: mesh.triangles().to_vec(),
            pattern: MeshPattern::new(mesh.vertex_count(), mesh.triangles())?,
            cholesky: OnceLock::new(),
        })
    }

    /// Parametrises `mesh`, which must have the connectivity this
    /// parametriser was built for.
    pub fn parametrize(
        &self,
        mesh: &SphereMesh,
        options: &ParamOptions,
    ) -> Result<SphericalParametrization, ParamError> {
        if mesh.vertex_count() != self.pattern.vertex_count()
            || mesh.face_count() != self.triangles.len()
        {
            return Err(ParamError::ConnectivityChanged {
                face: mesh.face_count().min(self.triangles.len()),
            });
        }
        if let Some(face) = mesh
            .triangles()
            .iter()
            .zip(&self.triangles)
            .position(|(a, b)| a != b)
        {
            return Err(ParamError::ConnectivityChanged { face });
        }
        self.run(mesh.positions(), options, OwnSphere::Take)
    }

    fn problem<'a>(&'a self, positions: &'a [Vec3], linear: &LinearMapOptions) -> Problem<'a> {
        Problem {
            positions,
            ordering: linear.ordering,
            triangles: &self.triangles,
            pattern: &self.pattern,
            cholesky: &self.cholesky,
        }
    }

    fn factor_nonzeros(&self) -> usize {
        match self.cholesky.get() {
            Some(Ok(c)) => c.factor_len(),
            _ => 0,
        }
    }

    fn run(
        &self,
        positions: &[Vec3],
        options: &ParamOptions,
        own: OwnSphere,
    ) -> Result<SphericalParametrization, ParamError> {
        options.validate()?;
        let start = Instant::now();
        let (sphere, iterations, mut diagnostics, method) = match options {
            ParamOptions::Conformal(conformal) => self.conformal(positions, conformal, own)?,
            ParamOptions::Tutte(linear) => {
                let mut diagnostics = Diagnostics::default();
                let sphere = self
                    .tutte(positions, linear, &mut diagnostics)
                    .map_err(|e| ParamError::SolveFailed {
                        method: Method::Tutte,
                        reason: e.to_string(),
                    })?;
                (sphere, 1, diagnostics, Method::Tutte)
            }
            ParamOptions::Relax(params) => {
                let mut diagnostics = Diagnostics::default();
                let initial = match params.start {
                    RelaxStart::Tutte => Some(
                        self.tutte(positions, &LinearMapOptions::default(), &mut diagnostics)
                            .map_err(|e| ParamError::SolveFailed {
                                method: Method::Relax,
                                reason: format!("Tutte start: {e}"),
                            })?,
                    ),
                    _ => None,
                };
                let out = relax::relax(positions, &self.triangles, &self.pattern, params, initial);
                let diagnostics = Diagnostics {
                    converged: out.converged,
                    final_change: out.final_change,
                    collapse_detected: out.collapse_detected,
                    ..diagnostics
                };
                (out.sphere, out.iterations, diagnostics, Method::Relax)
            }
            ParamOptions::External(soup) => {
                let sphere = external_positions(positions.len(), &self.triangles, soup)?;
                let diagnostics = Diagnostics {
                    converged: true,
                    ..Diagnostics::default()
                };
                (sphere, 0, diagnostics, Method::External)
            }
        };
        let seconds = start.elapsed().as_secs_f64();
        diagnostics.factor_nonzeros = self.factor_nonzeros();
        let run = Run {
            requested: options.method(),
            method,
            iterations,
            seconds,
        };
        run.finish(positions, &self.triangles, sphere, diagnostics)
    }

    fn balance(
        &self,
        sphere: &mut [Vec3],
        linear: &LinearMapOptions,
        diagnostics: &mut Diagnostics,
    ) {
        if linear.balance {
            diagnostics.mobius_maps +=
                stereo::mobius_balance(sphere, BALANCE_TOLERANCE, BALANCE_MAX_MAPS);
        }
    }

    fn tutte(
        &self,
        positions: &[Vec3],
        linear: &LinearMapOptions,
        diagnostics: &mut Diagnostics,
    ) -> Result<Vec<Vec3>, SolveFailure> {
        let out = tutte::tutte(&self.problem(positions, linear))?;
        diagnostics.planar_folds = out.planar_folds;
        diagnostics.big_face = Some(planar::most_regular_face(positions, &self.triangles));
        let mut sphere = out.sphere;
        self.balance(&mut sphere, linear, diagnostics);
        let _moved = repair::repair_flips(&mut sphere, &self.triangles, &self.pattern);
        Ok(sphere)
    }

    fn conformal(
        &self,
        positions: &[Vec3],
        options: &ConformalOptions,
        own: OwnSphere,
    ) -> Result<(Vec<Vec3>, usize, Diagnostics, Method), ParamError> {
        let linear = &options.linear;
        let mut diagnostics = Diagnostics {
            converged: true,
            ..Diagnostics::default()
        };
        if let OwnSphere::Take = own
            && let Some(mut sphere) = own_sphere(positions, &self.triangles)
        {
            diagnostics.on_sphere = true;
            self.balance(&mut sphere, linear, &mut diagnostics);
            return Ok((sphere, 0, diagnostics, Method::Conformal));
        }
        let mut solves = 0;
        // First the plain cotangent map; if it has flips, again with negative
        // weights raised to a positive floor (fold-free north step).
        let mut candidate: Option<(Vec<Vec3>, usize)> = None;
        let mut reason = None;
        for positive_weights in [false, true] {
            let problem = self.problem(positions, linear);
            match conformal::flash(&problem, options.south_fraction, positive_weights) {
                Ok(out) => {
                    solves += out.solves;
                    let mut attempt = Diagnostics {
                        converged: true,
                        big_face: Some(out.big_face),
                        ..Diagnostics::default()
                    };
                    match out.south {
                        SouthStep::Applied(count) => attempt.south_fixed_vertices = Some(count),
                        SouthStep::Skipped(why) => attempt.south_step_skipped = Some(why),
                    }
                    let mut sphere = out.sphere;
                    self.balance(&mut sphere, linear, &mut attempt);
                    repair::repair_flips(&mut sphere, &self.triangles, &self.pattern);
                    let flips = quality::count_flips(&sphere, &self.triangles);
                    if candidate.as_ref().is_none_or(|(_, best)| flips < *best) {
                        attempt.fallback = reason.clone();
                        diagnostics = attempt;
                        candidate = Some((sphere, flips));
                    }
                    if flips == 0 {
                        let (sphere, _) = candidate.take().expect("just stored");
                        return Ok((sphere, solves, diagnostics, Method::Conformal));
                    }
                    reason.get_or_insert(FallbackReason::Flips(flips));
                }
                Err(e) => {
                    solves += 1;
                    reason.get_or_insert(FallbackReason::SolveFailed(e.to_string()));
                }
            }
        }
        let reason = reason.expect("a failed attempt records its reason");
        diagnostics.fallback = Some(reason.clone());
        let mut tutte_diagnostics = Diagnostics::default();
        let tutte = self.tutte(positions, linear, &mut tutte_diagnostics);
        solves += 1;
        match (tutte, candidate) {
            (Ok(sphere), candidate) => {
                let flips = quality::count_flips(&sphere, &self.triangles);
                if let Some((conformal_sphere, conformal_flips)) = candidate
                    && conformal_flips <= flips
                {
                    diagnostics.fallback_rejected = true;
                    return Ok((conformal_sphere, solves, diagnostics, Method::Conformal));
                }
                diagnostics.planar_folds = tutte_diagnostics.planar_folds;
                diagnostics.mobius_maps += tutte_diagnostics.mobius_maps;
                Ok((sphere, solves, diagnostics, Method::Tutte))
            }
            (Err(_), Some((conformal_sphere, _))) => {
                diagnostics.fallback_rejected = true;
                Ok((conformal_sphere, solves, diagnostics, Method::Conformal))
            }
            (Err(e), None) => Err(ParamError::SolveFailed {
                method: Method::Conformal,
                reason: format!(
                    "{}; Tutte fallback: {e}",
                    match reason {
                        FallbackReason::SolveFailed(s) => s,
                        FallbackReason::Flips(f) => format!("{f} flips"),
                    }
                ),
            }),
        }
    }
}

/// A mesh whose vertices lie on a sphere about their centroid, to
/// [`ON_SPHERE_TOLERANCE`] of its radius, with no face flipped by the radial
/// projection, is its own conformal map: its vertices scaled onto the unit
/// sphere keep every angle of the mesh (zero angle distortion), where FLASH
/// would solve two systems to come within rounding of the same points. Such
/// meshes are common inputs for a values signal (a geodesic grid, a
/// registration sphere). `None` for every other mesh.
fn own_sphere(positions: &[Vec3], triangles: &[[u32; 3]]) -> Option<Vec<Vec3>> {
    let n = positions.len();
    if n < 4 {
        return None;
    }
    let centre = positions.iter().fold(Vec3::zeros(), |sum, p| sum + p) / n as f64;
    let radii: Vec<f64> = positions.iter().map(|p| (p - centre).norm()).collect();
    let (low, high) = radii.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &r| {
        (lo.min(r), hi.max(r))
    });
    if !(low > 0.0 && high.is_finite() && high - low <= ON_SPHERE_TOLERANCE * high) {
        return None;
    }
    let sphere: Vec<Vec3> = positions
        .iter()
        .zip(&radii)
        .map(|(p, r)| (p - centre) / *r)
        .collect();
    (quality::count_flips(&sphere, triangles) == 0).then_some(sphere)
}

/// Normalises and checks a user-supplied sphere against the mesh.
fn external_positions(
    vertex_count: usize,
    triangles: &[[u32; 3]],
    soup: &TriangleSoup,
) -> Result<Vec<Vec3>, ParamError> {
    if soup.positions.len() != vertex_count {
        return Err(ParamError::VertexCountMismatch {
            expected: vertex_count,
            found: soup.positions.len(),
        });
    }
    if soup.triangles.len() != triangles.len() {
        return Err(ParamError::FaceCountMismatch {
            expected: triangles.len(),
            found: soup.triangles.len(),
        });
    }
    if let Some(face) = triangles
        .iter()
        .zip(&soup.triangles)
        .position(|(a, b)| a != b)
    {
        return Err(ParamError::FaceMismatch {
            face,
            expected: triangles[face],
            found: soup.triangles[face],
        });
    }
    soup.positions
        .iter()
        .enumerate()
        .map(|(vertex, p)| {
            if !p.iter().all(|x| x.is_finite()) {
                return Err(ParamError::BadSphereVertex {
                    vertex,
                    reason: "is not finite",
                });
            }
            let norm = p.norm();
            if norm == 0.0 || !norm.is_finite() {
                return Err(ParamError::BadSphereVertex {
                    vertex,
                    reason: "is at the origin",
                });
            }
            Ok(p / norm)
        })
        .collect()
}

/// Maps `mesh` onto the unit sphere with `options.method`.
pub fn parametrize(
    mesh: &SphereMesh,
    options: &ParamOptions,
) -> Result<SphericalParametrization, ParamError> {
    SphericalParametrizer::new(mesh)?.run(mesh.positions(), options, OwnSphere::Take)
}

/// Whether the conformal method may take a mesh that lies on a sphere as its
/// own map (always, outside the tests of FLASH itself).
#[derive(Clone, Copy)]
enum OwnSphere {
    Take,
    #[cfg(test)]
    Solve,
}

/// The conformal method with FLASH solved even on a mesh that lies on a
/// sphere, for the tests of the solver itself.
#[cfg(test)]
pub(crate) fn parametrize_solving(
    mesh: &SphereMesh,
    options: &ParamOptions,
) -> Result<SphericalParametrization, ParamError> {
    SphericalParametrizer::new(mesh)?.run(mesh.positions(), options, OwnSphere::Solve)
}

/// Uses a sphere mesh the user made (e.g. FreeSurfer's `?h.sphere`): same
/// vertex count and identical faces; positions are normalised, flips counted.
pub fn parametrize_external(
    mesh: &SphereMesh,
    sphere: &TriangleSoup,
) -> Result<SphericalParametrization, ParamError> {
    let start = Instant::now();
    let positions = external_positions(mesh.vertex_count(), mesh.triangles(), sphere)?;
    let run = Run {
        requested: Method::External,
        method: Method::External,
        iterations: 0,
        seconds: start.elapsed().as_secs_f64(),
    };
    let diagnostics = Diagnostics {
        converged: true,
        ..Diagnostics::default()
    };
    run.finish(mesh.positions(), mesh.triangles(), positions, diagnostics)
}

/// The method-independent part of a report.
struct Run {
    requested: Method,
    method: Method,
    iterations: usize,
    seconds: f64,
}

impl Run {
    /// Measures `sphere` and wraps everything into the result.
    fn finish(
        self,
        surface: &[Vec3],
        triangles: &[[u32; 3]],
        sphere: Vec<Vec3>,
        mut diagnostics: Diagnostics,
    ) -> Result<SphericalParametrization, ParamError> {
        diagnostics.spread = relax::spread(&sphere);
        let quality = quality::measure(surface, triangles, &sphere);
        let positions = SpherePositions::normalised(sphere).map_err(ParamError::NotASphere)?;
        Ok(SphericalParametrization {
            positions,
            report: ParamReport {
                requested: self.requested,
                method: self.method,
                iterations: self.iterations,
                seconds: self.seconds,
                quality,
                diagnostics,
            },
        })
    }
}

/// Measures a candidate sphere (one point per vertex; they are used as
/// given, not normalised) against the mesh: flips, angle and area
/// distortion, centroid (conventions in [`Quality`]'s module docs).
pub fn evaluate(mesh: &SphereMesh, sphere: &[Vec3]) -> Result<Quality, ParamError> {
    if sphere.len() != mesh.vertex_count() {
        return Err(ParamError::VertexCountMismatch {
            expected: mesh.vertex_count(),
            found: sphere.len(),
        });
    }
    Ok(quality::measure(mesh.positions(), mesh.triangles(), sphere))
}
