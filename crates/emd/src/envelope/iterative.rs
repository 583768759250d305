//! The biharmonic envelope by preconditioned conjugate gradients: the engine that
//! scales to millions of vertices.
//!
//! Why: it solves the same constrained problem as [`super::Biharmonic`] — minimise
//! (Lf)ᵀ M⁻¹ (Lf) subject to f = z at the extrema — but needs no factorisation of the
//! biharmonic matrix, whose fill takes O(V^1.5) time and gigabytes at a million
//! vertices. Memory is O(V) and each iteration costs a few sparse products.
//!
//! The system: with the free vertices F and constrained C, f_F solves
//! Q_FF f_F = −Q_FC z, Q = Lᵀ M⁻¹ L. Q is assembled once (a 2-ring stencil, the
//! multigrid's finest operator) and every product is one pass over it.
//!
//! The preconditioner: one V-cycle of the smoothed-aggregation multigrid of
//! [`crate::solver::multilevel`] for Q_FF itself, with aggregates and prolongators taken from
//! the Laplacian without its negative weights ([`positive_weight_guide`]; its kernel,
//! the constants, Q shares), the prolongators' energy in Q then lowered over their
//! pattern, and the constraints eliminated in the Galerkin coarse operators. Its
//! hierarchy depends only on the mesh; per fit the constrained rows update it and
//! each smoothed level's spectrum is re-estimated. Measured against the
//! alternative B = (−L_FF)⁻¹ M_F (−L_FF)⁻¹ (two Laplacian V-cycles, exact on
//! Q_FF's first term): 10–40% fewer iterations on icospheres and on lion's
//! conformal sphere (docs/decisions/012-iterative-multigrid-alternatives.md).
//!
//! Numbering: the operator renumbers its unknowns by reverse Cuthill–McKee
//! ([`crate::solver::renumber`]) for the locality of its products and the shape of its
//! aggregates; fits map the constraints in and the envelope out.
//!
//! Iteration: conjugate gradients on Q_FF, warm-started from the sifting loop's
//! guess ([`Envelope::warm_start_hint`]: after a sift ±(U − L)/2, since the next
//! sift interpolates h − (U + L)/2 at nearly the same extrema; at a new IMF the
//! remainder itself) or else this engine's previous envelope, and from zero when
//! that start's residual is worse, stopped when
//! ‖b − Q_FF f_F‖₂ ≤ [`TOLERANCE`]·‖b‖₂ or after [`MAX_ITERATIONS`] (then the fit
//! fails rather than return an unconverged envelope). Every reduction uses fixed
//! chunks, so the result is bit-identical for any rayon pool size.
//!
//! Few constraints (k ≤ [`ITERATIVE_FEW_CONSTRAINTS`], the last IMFs) take the
//! Green's-function form of [`crate::solver::green`], as the direct engine does, because a few
//! point constraints barely pin a fourth-order operator and conjugate gradients on
//! Q_FF then take hundreds of iterations. Here nothing of fourth order is solved.
//! With A = −L (Q = A M⁻¹ A) let ŵ_v be the solution of A w = e_v − e_0 shifted to
//! M-mean zero (1ᵀMŵ_v = 0), and g_v the solution of A g = M ŵ_v with g_v(0) = 0; then
//! Q g_v = A ŵ_v = e_v − e_0, so g_v is a Green's column, and
//! g_j(v_i) = (e_{v_i} − e_0)ᵀ g_j = ŵ_{v_i}ᵀ M ŵ_j (A's symmetry). So the saddle
//! matrix is the Gram matrix of the ŵ in the mass inner product, and the envelope
//! c + Σ_j μ_j g_j is c plus the solution of A g = M Σ_j μ_j ŵ_j with g(0) = 0: one
//! Laplacian solve per new column (the ŵ are cached) and one per fit. Both systems
//! are singular but consistent and are solved with vertex 0 pinned, by the same
//! conjugate-gradient loop ([`ConstrainedPcg`]) preconditioned by a V-cycle of a
//! multigrid of −L, built on the first few-point fit; a second-order operator suits
//! its constants-only coarse space (about 20 iterations). A fit whose solves fail to
//! converge or whose saddle system is singular takes the conjugate-gradient path.

use std::sync::{Arc, Mutex, OnceLock};

use empiq_mesh::Vec3;
use rayon::prelude::*;

use super::biharmonic::{BiharmonicSystem, require_constraints};
use super::{Envelope, EnvelopeFit};
use crate::error::EmdError;
use crate::numeric::{CHUNK, chunk_partials, dot};
use crate::options::EnvelopeKind;
use crate::options::LaplacianKind;
use crate::solver::green::{self, GreenCache, column_limit};
use crate::solver::multilevel::{ConstrainedCycle, ENERGY_STEPS, Hierarchy, PROLONGATOR_SMOOTHING};
use crate::solver::renumber::Renumbering;
use crate::solver::sparse::Csr;

/// Relative residual at which conjugate gradients stop. At 1e-10 the envelope of
/// igea's 249 maxima was 1.1e-6 (relative L2) from the direct solve; at 1e-12 the
/// difference stays below 1e-7 on the meshes measured (docs/SOLVERS.md).
pub const TOLERANCE: f64 = 1e-12;
/// Iteration cap of one solve.
pub const MAX_ITERATIONS: usize = 2000;
/// Constraint counts up to this take the Green's-function path (fewer on meshes too
/// large for the column cache). Cold, 23 columns cost as much as conjugate gradients
/// on Q_FF on igea (6.6 s), 26 half as much again on lion (3.4 s against 2.3 s); in
/// full decompositions the cache never hit, since a few extrema move by a vertex or
/// more every sift. Full decompositions with the iterative solver: lion 38.4 s
/// without the path, 23.1 s with a limit of 12, 18.8 s with 16, 18.9 s with 24; igea
/// 129.9 s, then 80.1, 80.0 and 80.2 s. The conjugate-gradient count for few
/// constraints grows with the mesh and the Laplacian's does not, so larger meshes
/// favour the larger limit.
pub const ITERATIVE_FEW_CONSTRAINTS: usize = 24;
/// Prolongator smoothings of the Laplacian's multigrid: one, the classical choice for
/// a second-order operator (two: 8% fewer iterations but 20% slower columns on igea).
const LAPLACE_PROLONGATOR_SMOOTHING: usize = 1;

/// The mesh-dependent part of the iterative engine: the multigrid hierarchy of Q, and
/// what the Green's-function path needs.
pub struct IterativeOperator {
    /// The internal numbering of every vector and matrix below ([`crate::solver::renumber`]).
    order: Renumbering,
    hierarchy: Hierarchy,
    /// L (libigl sign), until the Laplacian solver is built from it.
    laplacian: Mutex<Option<Csr>>,
    mass: Vec<f64>,
    laplace: OnceLock<Result<Hierarchy, EmdError>>,
}

impl std::fmt::Debug for IterativeOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("IterativeOperator")
            .field("n", &self.vertex_count())
            .field("levels", &self.hierarchy.level_sizes())
            .finish()
    }
}

impl IterativeOperator {
    /// Assembles the `laplacian` and lumped mass of `positions` with the given
    /// triangles and builds the multigrid hierarchy. `domain` names the geometry in
    /// errors.
    pub fn new(
        positions: &[Vec3],
        triangles: &[[u32; 3]],
        laplacian: LaplacianKind,
        domain: &'static str,
    ) -> Result<Self, EmdError> {
        Self::from_system(BiharmonicSystem::new(
            positions, triangles, laplacian, domain,
        )?)
    }

    /// The same from an assembled (symmetric) Laplacian and lumped mass.
    pub fn from_operators(
        n: usize,
        laplacian: &sprs::CsMat<f64>,
        mass: &[f64],
        domain: &'static str,
    ) -> Result<Self, EmdError> {
        Self::from_system(BiharmonicSystem::from_operators(
            n, laplacian, mass, domain,
        )?)
    }

    /// The multigrid hierarchy of an assembled system, renumbered.
    pub(crate) fn from_system(system: BiharmonicSystem) -> Result<Self, EmdError> {
        let order = Renumbering::reverse_cuthill_mckee(&system.laplacian);
        let BiharmonicSystem { laplacian, mass, q } = system;
        let laplacian = order.matrix(laplacian);
        let q = order.matrix(q);
        let mut internal_mass = vec![0.0; mass.len()];
        order.to_internal(&mass, &mut internal_mass);
        let guide = positive_weight_guide(&laplacian);
        let hierarchy = Hierarchy::new(q, &guide, PROLONGATOR_SMOOTHING, ENERGY_STEPS)
            .map_err(|e| in_caller_numbering(&order, e))?;
        Ok(Self {
            order,
            hierarchy,
            laplacian: Mutex::new(Some(laplacian)),
            mass: internal_mass,
            laplace: OnceLock::new(),
        })
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.hierarchy.operator().n_rows()
    }

    /// Unknowns per multigrid level, finest first.
    pub fn level_sizes(&self) -> Vec<usize> {
        self.hierarchy.level_sizes()
    }

    /// The multigrid of −L (same guide as Q's), built on the first call.
    fn laplace(&self) -> Result<&Hierarchy, EmdError> {
        self.laplace
            .get_or_init(|| {
                let laplacian = self
                    .laplacian
                    .lock()
                    .map_err(|_| EmdError::SolverFailed {
                        envelope: EnvelopeKind::Biharmonic,
                        detail: "the Laplacian was poisoned by a panic".to_owned(),
                    })?
                    .take()
                    .expect("the Laplacian is taken only here, once");
                let guide = positive_weight_guide(&laplacian);
                let mut negated = laplacian;
                negated.vals.iter_mut().for_each(|w| *w = -*w);
                Hierarchy::new(negated, &guide, LAPLACE_PROLONGATOR_SMOOTHING, 0)
                    .map_err(|e| in_caller_numbering(&self.order, e))
            })
            .as_ref()
            .map_err(Clone::clone)
    }
}

/// `error` with its vertex index (an internal id) in the caller's numbering.
fn in_caller_numbering(order: &Renumbering, error: EmdError) -> EmdError {
    error.renumbered(|index| order.external(index))
}

/// The multigrid's guide: −L with the negative cotangent weights (edges opposite
/// obtuse angles) dropped and the diagonal re-summed, a graph Laplacian with the
/// constants as kernel. Damped-Jacobi smoothing of the prolongators with the raw −L
/// spreads those negative weights into the coarse basis: on igea's sphere (a scan,
/// 20% of its triangles obtuse, angles up to 177°) the clamped guide took 241 instead
/// of 370 iterations for the radius maxima. Q itself keeps every weight: only the
/// preconditioner changes, not the solution. (The default intrinsic Delaunay
/// Laplacian has no negative weights, so there the guide is −L itself.)
pub(crate) fn positive_weight_guide(laplacian: &Csr) -> Csr {
    let n = laplacian.n_rows();
    let mut guide = Csr {
        n_cols: laplacian.n_cols,
        offsets: Vec::with_capacity(n + 1),
        cols: Vec::with_capacity(laplacian.nnz()),
        vals: Vec::with_capacity(laplacian.nnz()),
    };
    guide.offsets.push(0);
    for i in 0..n {
        let (cs, vs) = laplacian.row(i);
        let degree: f64 = cs
            .iter()
            .zip(vs)
            .filter(|(j, w)| **j as usize != i && **w > 0.0)
            .map(|(_, w)| w)
            .sum();
        for (&j, &w) in cs.iter().zip(vs) {
            if j as usize == i {
                guide.cols.push(j);
                guide.vals.push(degree);
            } else if w > 0.0 {
                guide.cols.push(j);
                guide.vals.push(-w);
            }
        }
        guide.offsets.push(guide.cols.len());
    }
    guide
}

/// What the last fit did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CgReport {
    /// Conjugate-gradient iterations taken: on Q_FF, or on the Laplacian for the
    /// Green's-function path (one solve per new column and one for the envelope).
    pub iterations: usize,
    /// Final ‖b − A_FF x_F‖ / ‖b‖ (the worst column's on the Green's-function path).
    pub relative_residual: f64,
    /// True when the previous envelope was used as the starting guess.
    pub warm_started: bool,
    /// True when the estimated smoother bounds failed and the fit was redone with
    /// the Gershgorin bounds.
    pub gershgorin_fallback: bool,
    /// Green's-function columns solved (0 on the conjugate-gradient path; cached
    /// columns are not counted).
    pub green_columns: usize,
}

/// Conjugate gradients on A_FF preconditioned by one V-cycle of a multigrid of A, for
/// the constraints of its cycle: the iteration of both the envelope's Q solves and
/// the Green's columns' Laplacian solves. The vectors are zero on constrained vertices.
struct ConstrainedPcg {
    /// The multigrid cycle, which also holds the constraints.
    cycle: ConstrainedCycle,
    solution: Vec<f64>,
    residual: Vec<f64>,
    direction: Vec<f64>,
    preconditioned: Vec<f64>,
    product: Vec<f64>,
}

impl ConstrainedPcg {
    /// Work space for `hierarchy` (no constraints until the cycle is constrained).
    fn new(hierarchy: &Hierarchy) -> Self {
        let n = hierarchy.operator().n_rows();
        let zeros = || vec![0.0; n];
        Self {
            cycle: ConstrainedCycle::new(hierarchy),
            solution: zeros(),
            residual: zeros(),
            direction: zeros(),
            preconditioned: zeros(),
            product: zeros(),
        }
    }

    /// Zeroes the constrained entries of `v`.
    fn mask(constrained: &[bool], v: &mut [f64]) {
        v.par_iter_mut()
            .zip(constrained.par_iter())
            .with_min_len(CHUNK)
            .for_each(|(x, &c)| {
                if c {
                    *x = 0.0;
                }
            });
    }

    /// Zeroes the constrained entries of the residual.
    fn mask_residual(&mut self) {
        Self::mask(self.cycle.constraints().flags(), &mut self.residual);
    }

    /// product = A_FF x (x zero on C; the product zero on C).
    fn apply_free(&mut self, hierarchy: &Hierarchy, which: Vector) {
        let x = match which {
            Vector::Solution => &self.solution,
            Vector::Direction => &self.direction,
        };
        hierarchy.operator().apply(x, &mut self.product);
        Self::mask(self.cycle.constraints().flags(), &mut self.product);
    }

    /// preconditioned = one multigrid V-cycle of A_FF applied to the residual (zero
    /// on C, as the cycle returns it).
    fn precondition(&mut self, hierarchy: &Hierarchy) {
        self.cycle
            .solve(hierarchy, &self.residual, &mut self.preconditioned);
    }

    /// Preconditioned conjugate gradients from `solution` and its `residual` until
    /// ‖r‖ ≤ [`TOLERANCE`]·‖b‖. Returns (iterations, ‖r‖), or the same at the point
    /// where it stopped: the iteration cap, or a breakdown (rᵀz ≤ 0 or not finite).
    fn iterate(
        &mut self,
        hierarchy: &Hierarchy,
        b_norm: f64,
    ) -> Result<(usize, f64), (usize, f64)> {
        let mut iterations = 0;
        let mut r_norm = dot(&self.residual, &self.residual).sqrt();
        let target = TOLERANCE * b_norm;
        if r_norm <= target {
            return Ok((0, r_norm));
        }
        self.precondition(hierarchy);
        self.direction.copy_from_slice(&self.preconditioned);
        let mut rz = dot(&self.residual, &self.preconditioned);
        loop {
            if iterations == MAX_ITERATIONS || !(rz > 0.0 && rz.is_finite()) {
                return Err((iterations, r_norm));
            }
            iterations += 1;
            self.apply_free(hierarchy, Vector::Direction);
            let alpha = rz / dot(&self.direction, &self.product);
            self.solution
                .par_iter_mut()
                .zip(self.direction.par_iter())
                .with_min_len(CHUNK)
                .for_each(|(x, p)| *x += alpha * p);
            self.residual
                .par_iter_mut()
                .zip(self.product.par_iter())
                .with_min_len(CHUNK)
                .for_each(|(r, q)| *r -= alpha * q);
            r_norm = dot(&self.residual, &self.residual).sqrt();
            if r_norm <= target {
                return Ok((iterations, r_norm));
            }
            self.precondition(hierarchy);
            let rz_next = dot(&self.residual, &self.preconditioned);
            let beta = rz_next / rz;
            rz = rz_next;
            self.direction
                .par_iter_mut()
                .zip(self.preconditioned.par_iter())
                .with_min_len(CHUNK)
                .for_each(|(p, z)| *p = z + beta * *p);
        }
    }
}

#[derive(Clone, Copy)]
enum Vector {
    Solution,
    Direction,
}

/// The Laplacian solves of the Green's-function path: the columns ŵ_v and the
/// envelope from their combination (see the module doc).
struct LaplaceGreen {
    pcg: ConstrainedPcg,
    /// 1ᵀM.
    total_mass: f64,
}

impl LaplaceGreen {
    /// Work space over the Laplacian multigrid, vertex 0 pinned.
    fn new(laplace: &Hierarchy, mass: &[f64]) -> Result<Self, EmdError> {
        let mut pcg = ConstrainedPcg::new(laplace);
        pcg.cycle.constrain(laplace, &[0])?;
        Ok(Self {
            pcg,
            total_mass: empiq_mesh::sums::chunked_sum(mass, |m| *m),
        })
    }

    /// Solves A x = (the residual vector, zero at vertex 0) from zero into `solution`;
    /// returns the iterations and the relative residual.
    fn pinned_solve(&mut self, laplace: &Hierarchy) -> Result<(usize, f64), EmdError> {
        self.pcg.mask_residual();
        let b_norm = dot(&self.pcg.residual, &self.pcg.residual).sqrt();
        self.pcg.solution.fill(0.0);
        match self.pcg.iterate(laplace, b_norm) {
            Ok((iterations, r)) => Ok((iterations, if b_norm > 0.0 { r / b_norm } else { 0.0 })),
            Err((iterations, r)) => Err(EmdError::SolverFailed {
                envelope: EnvelopeKind::Biharmonic,
                detail: format!(
                    "the Laplacian solve of a Green's function stopped at relative \
                     residual {:.3e} after {iterations} iterations",
                    r / b_norm
                ),
            }),
        }
    }

    /// ŵ_v, the M-mean-free solution of A w = e_v − e_0, into `column`; returns the
    /// iterations and the relative residual.
    fn column(
        &mut self,
        laplace: &Hierarchy,
        mass: &[f64],
        v: u32,
        column: &mut [f64],
    ) -> Result<(usize, f64), EmdError> {
        self.pcg.residual.fill(0.0);
        self.pcg.residual[v as usize] = 1.0;
        let solved = self.pinned_solve(laplace)?;
        let alpha = -dot(mass, &self.pcg.solution) / self.total_mass;
        column
            .par_iter_mut()
            .zip(self.pcg.solution.par_iter())
            .with_min_len(CHUNK)
            .for_each(|(c, w)| *c = w + alpha);
        Ok(solved)
    }

    /// out = g with A g = M Σ_j μ_j ŵ_j and g(0) = 0: the envelope less its constant.
    fn combine(
        &mut self,
        laplace: &Hierarchy,
        mass: &[f64],
        columns: &[f64],
        mu: &[f64],
        out: &mut [f64],
    ) -> Result<(usize, f64), EmdError> {
        green::combine(columns, mu, 0.0, &mut self.pcg.residual);
        self.pcg
            .residual
            .par_iter_mut()
            .zip(mass.par_iter())
            .with_min_len(CHUNK)
            .for_each(|(r, m)| *r *= m);
        let solved = self.pinned_solve(laplace)?;
        out.copy_from_slice(&self.pcg.solution);
        Ok(solved)
    }
}

/// The Gram matrix ŵ_iᵀ M ŵ_j of the k columns (column-major, V = mass.len() each),
/// k × k, summed in fixed chunks so that it does not depend on the thread count.
fn mass_gram(columns: &[f64], mass: &[f64], k: usize) -> Vec<f64> {
    let n = mass.len();
    let mut partials: Vec<Vec<f64>> = Vec::new();
    chunk_partials(n, &mut partials, |a, b| {
        let mut p = vec![0.0; k * k];
        for x in a..b {
            for j in 0..k {
                let weighted = mass[x] * columns[j * n + x];
                for i in 0..=j {
                    p[j * k + i] += columns[i * n + x] * weighted;
                }
            }
        }
        p
    });
    let mut gram = vec![0.0; k * k];
    for p in &partials {
        for j in 0..k {
            for i in 0..=j {
                gram[j * k + i] += p[j * k + i];
            }
        }
    }
    for j in 0..k {
        for i in 0..j {
            gram[i * k + j] = gram[j * k + i];
        }
    }
    gram
}

/// Iterative biharmonic envelope engine: shares an operator, owns its work space.
pub struct BiharmonicCg {
    op: Arc<IterativeOperator>,
    /// The fit's constraints and envelope in the operator's internal numbering.
    vertices: Vec<u32>,
    values: Vec<f64>,
    envelope: Vec<f64>,
    /// Conjugate gradients on Q_FF; its cycle holds the current constraints.
    pcg: ConstrainedPcg,
    /// The previous envelope (valid when `warm` is true).
    previous: Vec<f64>,
    warm: bool,
    /// z̃ (z on constrained vertices, 0 elsewhere), then the warm start's residual.
    scratch: Vec<f64>,
    /// The few-constraint path: cached columns and the Laplacian solver (made on
    /// first use).
    green: GreenCache,
    laplace_green: Option<LaplaceGreen>,
    few_limit: usize,
    last: CgReport,
}

impl BiharmonicCg {
    /// An engine over a shared operator.
    pub fn new(op: Arc<IterativeOperator>) -> Self {
        let n = op.vertex_count();
        Self {
            pcg: ConstrainedPcg::new(&op.hierarchy),
            vertices: Vec::new(),
            values: Vec::new(),
            envelope: vec![0.0; n],
            previous: vec![0.0; n],
            warm: false,
            scratch: vec![0.0; n],
            green: GreenCache::default(),
            laplace_green: None,
            few_limit: column_limit(ITERATIVE_FEW_CONSTRAINTS, n),
            last: CgReport::default(),
            op,
        }
    }

    /// Sets the largest constraint count that takes the Green's-function path
    /// (default `ITERATIVE_FEW_CONSTRAINTS`, 24, less on meshes too large for the column cache;
    /// 0: always conjugate gradients on Q_FF). Both paths solve the same problem.
    pub fn with_few_constraints(mut self, limit: usize) -> Self {
        self.few_limit = limit;
        self
    }

    /// What the last fit's iteration did.
    pub fn last_report(&self) -> CgReport {
        self.last
    }

    /// b = −(Q z̃)_F (z̃ = z on C, 0 on F) into the residual, and the starting guess:
    /// the previous envelope on F when its residual beats zero's. Returns ‖b‖ and
    /// whether the start is warm.
    fn start(&mut self, vertices: &[u32], values: &[f64]) -> (f64, bool) {
        let hierarchy = &self.op.hierarchy;
        let pcg = &mut self.pcg;
        self.scratch.fill(0.0);
        for (&v, &z) in vertices.iter().zip(values) {
            self.scratch[v as usize] = z;
        }
        hierarchy.operator().apply(&self.scratch, &mut pcg.residual);
        pcg.residual.par_iter_mut().for_each(|r| *r = -*r);
        pcg.mask_residual();
        let b_norm = dot(&pcg.residual, &pcg.residual).sqrt();
        let mut warm_started = false;
        pcg.solution.fill(0.0);
        if self.warm && b_norm > 0.0 {
            pcg.solution.copy_from_slice(&self.previous);
            ConstrainedPcg::mask(pcg.cycle.constraints().flags(), &mut pcg.solution);
            pcg.apply_free(hierarchy, Vector::Solution);
            let trial = &mut self.scratch;
            trial
                .par_iter_mut()
                .zip(pcg.residual.par_iter().zip(pcg.product.par_iter()))
                .with_min_len(CHUNK)
                .for_each(|(t, (b, q))| *t = b - q);
            if dot(trial, trial).sqrt() < b_norm {
                std::mem::swap(&mut pcg.residual, trial);
                warm_started = true;
            } else {
                pcg.solution.fill(0.0);
            }
        }
        (b_norm, warm_started)
    }

    /// The error of a fit that did not converge (and forgets the warm start).
    fn failed(
        &mut self,
        (iterations, r_norm): (usize, f64),
        b_norm: f64,
        vertices: &[u32],
    ) -> EmdError {
        self.warm = false;
        EmdError::SolverFailed {
            envelope: EnvelopeKind::Biharmonic,
            detail: format!(
                "conjugate gradients stopped at relative residual {:.3e} after \
                 {iterations} iterations ({} constraints)",
                r_norm / b_norm,
                vertices.len()
            ),
        }
    }

    /// The Green's-function path (see the module doc); returns its report.
    fn fit_few(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<CgReport, EmdError> {
        let op = &*self.op;
        let laplace = op.laplace()?;
        if self.laplace_green.is_none() {
            self.laplace_green = Some(LaplaceGreen::new(laplace, &op.mass)?);
        }
        let solver = self.laplace_green.as_mut().expect("made above");
        let n = out.len();
        let mut report = CgReport::default();
        let mut record = |(iterations, residual): (usize, f64)| {
            report.iterations += iterations;
            report.relative_residual = report.relative_residual.max(residual);
        };
        let new_columns = self.green.update(n, vertices, |missing, block| {
            for (b, &v) in missing.iter().enumerate() {
                record(solver.column(laplace, &op.mass, v, &mut block[b * n..(b + 1) * n])?);
            }
            Ok(())
        })?;
        // G_ij = g_j(v_i) = ŵ_{v_i}ᵀ M ŵ_j: the Gram matrix, rows in constraint order.
        let k = vertices.len();
        let ids = self.green.ids();
        let slots: Vec<usize> = vertices
            .iter()
            .map(|v| {
                ids.iter()
                    .position(|id| id == v)
                    .expect("the cache holds every constrained vertex")
            })
            .collect();
        let (mu, c) = self.green.solve_saddle(vertices, values, |columns, g| {
            let gram = mass_gram(columns, &op.mass, k);
            for j in 0..k {
                for (i, &slot) in slots.iter().enumerate() {
                    g[j * k + i] = gram[slot * k + j];
                }
            }
        })?;
        record(solver.combine(laplace, &op.mass, self.green.columns(), &mu, out)?);
        out.par_iter_mut().with_min_len(CHUNK).for_each(|o| *o += c);
        green::finish(out, vertices, values)?;
        report.green_columns = new_columns;
        Ok(report)
    }

    /// The conjugate-gradient path on Q_FF; returns its report.
    fn fit_constrained(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<CgReport, EmdError> {
        if self.pcg.cycle.constraints().vertices() != vertices {
            self.pcg.cycle.constrain(&self.op.hierarchy, vertices)?;
        }
        let (b_norm, warm_started) = self.start(vertices, values);
        let mut gershgorin_fallback = false;
        let (iterations, r_norm) = match self.pcg.iterate(&self.op.hierarchy, b_norm) {
            Ok(done) => done,
            // The estimated smoother bounds fell short: retry with the guaranteed ones.
            Err(_) if self.pcg.cycle.use_gershgorin_bounds() => {
                gershgorin_fallback = true;
                self.start(vertices, values);
                self.pcg
                    .iterate(&self.op.hierarchy, b_norm)
                    .map_err(|e| self.failed(e, b_norm, vertices))?
            }
            Err(e) => return Err(self.failed(e, b_norm, vertices)),
        };
        out.copy_from_slice(&self.pcg.solution);
        for (&v, &z) in vertices.iter().zip(values) {
            out[v as usize] = z;
        }
        if let Some(i) = out.iter().position(|x| !x.is_finite()) {
            self.warm = false;
            return Err(EmdError::SolverFailed {
                envelope: EnvelopeKind::Biharmonic,
                detail: format!(
                    "conjugate gradients produced a non-finite value at vertex {}",
                    self.op.order.external(i)
                ),
            });
        }
        Ok(CgReport {
            iterations,
            relative_residual: if b_norm > 0.0 { r_norm / b_norm } else { 0.0 },
            warm_started,
            gershgorin_fallback,
            green_columns: 0,
        })
    }
}

impl Envelope for BiharmonicCg {
    fn kind(&self) -> EnvelopeKind {
        EnvelopeKind::Biharmonic
    }

    fn fresh(&self) -> Option<Box<dyn Envelope>> {
        let mut engine = BiharmonicCg::new(self.op.clone());
        engine.few_limit = self.few_limit;
        Some(Box::new(engine))
    }

    fn fit(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<EnvelopeFit, EmdError> {
        debug_assert_eq!(out.len(), self.op.vertex_count());
        require_constraints(vertices)?;
        let (mut ids, mut zs, mut envelope) = (
            std::mem::take(&mut self.vertices),
            std::mem::take(&mut self.values),
            std::mem::take(&mut self.envelope),
        );
        self.op
            .order
            .constraints(vertices, values, &mut ids, &mut zs);
        // The choice depends on the data only, so it stays deterministic.
        let few = if ids.len() <= self.few_limit {
            self.fit_few(&ids, &zs, &mut envelope).ok()
        } else {
            None
        };
        let report = match few {
            Some(report) => Ok(report),
            None => self.fit_constrained(&ids, &zs, &mut envelope),
        };
        if report.is_ok() {
            self.op.order.to_external(&envelope, out);
            std::mem::swap(&mut self.previous, &mut envelope);
            self.warm = true;
        }
        (self.vertices, self.values, self.envelope) = (ids, zs, envelope);
        self.last = report?;
        Ok(EnvelopeFit::default())
    }

    /// The guess replaces the previous envelope as the next start (still only taken
    /// when its residual beats a zero start's).
    fn warm_start_hint(&mut self, guess: &[f64]) {
        self.op.order.to_internal(guess, &mut self.previous);
        self.warm = true;
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::envelope::{Biharmonic, BiharmonicOperator, relative_l2_difference};
    use empiq_mesh::shapes;

    /// A bumpy sphere (graded cotangent weights) with a deterministic signal; the
    /// multigrid's tests use it too.
    pub(crate) fn bumpy(level: u32) -> (Vec<Vec3>, Vec<[u32; 3]>, Vec<f64>) {
        let soup = shapes::icosphere(level);
        let positions = empiq_testkit::radially_bumped(&soup.positions, 0.2);
        let signal = soup
            .positions
            .iter()
            .map(|p| (7.0 * p.x).sin() + (5.0 * p.z + 1.0).cos() + 0.3 * (11.0 * p.y).sin())
            .collect();
        (positions, soup.triangles, signal)
    }

    #[test]
    fn matches_the_direct_solve_of_the_same_problem() {
        let (positions, triangles, signal) = bumpy(6);
        let n = positions.len();
        let direct_op = Arc::new(
            BiharmonicOperator::new(&positions, &triangles, LaplacianKind::Cotangent, "test")
                .unwrap(),
        );
        let laplacian = empiq_mesh::laplacian::cotangent_laplacian(&positions, &triangles);
        let mass = empiq_mesh::laplacian::lumped_mass(&positions, &triangles);
        let mut direct = Biharmonic::new(direct_op, 1).with_few_constraints(0);
        let iterative_op =
            Arc::new(IterativeOperator::from_operators(n, &laplacian, &mass, "test").unwrap());
        assert!(
            iterative_op.level_sizes().len() >= 3,
            "{:?}",
            iterative_op.level_sizes()
        );
        let mut iterative = BiharmonicCg::new(iterative_op);
        for stride in [3usize, 17, 211, 1500] {
            let vertices: Vec<u32> = (0..n as u32).step_by(stride).collect();
            let values: Vec<f64> = vertices.iter().map(|&v| signal[v as usize]).collect();
            let (mut exact, mut fast) = (vec![0.0; n], vec![0.0; n]);
            direct.fit(&vertices, &values, &mut exact).unwrap();
            iterative.fit(&vertices, &values, &mut fast).unwrap();
            let report = iterative.last_report();
            let difference = relative_l2_difference(&fast, &exact);
            assert!(
                difference < 1e-7,
                "stride {stride}: {difference:e} after {report:?}"
            );
            for (&v, &z) in vertices.iter().zip(&values) {
                assert_eq!(fast[v as usize], z);
            }
        }
    }

    #[test]
    fn the_v_cycle_is_a_symmetric_positive_map_of_the_free_entries() {
        let (positions, triangles, _) = bumpy(4);
        let n = positions.len();
        let op = IterativeOperator::new(&positions, &triangles, LaplacianKind::default(), "test")
            .unwrap();
        let mut cycle = ConstrainedCycle::new(&op.hierarchy);
        let constrained: Vec<u32> = (0..n as u32).step_by(7).collect();
        cycle.constrain(&op.hierarchy, &constrained).unwrap();
        let free = |v: &[f64]| -> Vec<f64> {
            let mut v = v.to_vec();
            for &c in &constrained {
                v[c as usize] = 0.0;
            }
            v
        };
        let vector = |seed: f64| -> Vec<f64> {
            (0..n)
                .map(|i| ((i as f64 + seed) * 0.618_033_988_7).fract() - 0.5)
                .collect()
        };
        let (x, y) = (vector(0.0), vector(0.3));
        let (mut mx, mut my, mut m_free) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        cycle.solve(&op.hierarchy, &x, &mut mx);
        cycle.solve(&op.hierarchy, &y, &mut my);
        cycle.solve(&op.hierarchy, &free(&x), &mut m_free);
        // b's constrained entries are ignored and x's are zero.
        assert!(
            mx.iter()
                .zip(&m_free)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
        assert!(constrained.iter().all(|&c| mx[c as usize] == 0.0));
        let (x, y) = (free(&x), free(&y));
        let (xmy, ymx) = (dot(&x, &my), dot(&y, &mx));
        assert!(
            (xmy - ymx).abs() <= 1e-10 * xmy.abs().max(ymx.abs()),
            "{xmy} {ymx}"
        );
        assert!(dot(&x, &mx) > 0.0 && dot(&y, &my) > 0.0);
    }

    #[test]
    fn few_constraints_take_cached_greens_functions_that_match_the_direct_solve() {
        let (positions, triangles, signal) = bumpy(5);
        let n = positions.len();
        let direct_op = Arc::new(
            BiharmonicOperator::new(&positions, &triangles, LaplacianKind::default(), "test")
                .unwrap(),
        );
        let mut direct = Biharmonic::new(direct_op, 1).with_few_constraints(0);
        let op = Arc::new(
            IterativeOperator::new(&positions, &triangles, LaplacianKind::default(), "test")
                .unwrap(),
        );
        // Vertex 0, the counterweight of every column, is among the constraints.
        let mut vertices: Vec<u32> = (0..n as u32).step_by(n / 9).collect();
        assert!(vertices.len() <= ITERATIVE_FEW_CONSTRAINTS && vertices[0] == 0);
        let run = |threads: usize, vertices: &[Vec<u32>]| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let mut engine = BiharmonicCg::new(op.clone());
                vertices
                    .iter()
                    .map(|vs| {
                        let values: Vec<f64> = vs.iter().map(|&v| signal[v as usize]).collect();
                        let mut out = vec![0.0; n];
                        engine.fit(vs, &values, &mut out).unwrap();
                        (out, engine.last_report())
                    })
                    .collect::<Vec<_>>()
            })
        };
        // The next fit moves one constraint to a neighbouring id: one new column.
        let first = vertices.clone();
        vertices[3] += 1;
        let fits = run(1, &[first.clone(), vertices.clone()]);
        for ((out, report), vs) in fits.iter().zip([&first, &vertices]) {
            let values: Vec<f64> = vs.iter().map(|&v| signal[v as usize]).collect();
            let mut exact = vec![0.0; n];
            direct.fit(vs, &values, &mut exact).unwrap();
            let difference = relative_l2_difference(out, &exact);
            assert!(difference < 1e-8, "{difference:e} after {report:?}");
            for (&v, &z) in vs.iter().zip(&values) {
                assert_eq!(out[v as usize], z);
            }
        }
        assert_eq!(fits[0].1.green_columns, first.len());
        assert_eq!(fits[1].1.green_columns, 1);
        assert!(fits[1].1.iterations < fits[0].1.iterations);
        let parallel = run(2, &[first, vertices]);
        for ((a, _), (b, _)) in fits.iter().zip(&parallel) {
            assert!(a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
    }

    #[test]
    fn the_guide_keeps_only_positive_weights_and_sums_to_zero() {
        // A flattened icosphere has obtuse angles, hence negative cotangent weights.
        let soup = shapes::icosphere(2);
        let positions: Vec<Vec3> = soup
            .positions
            .iter()
            .map(|p| Vec3::new(p.x, p.y, 0.2 * p.z))
            .collect();
        let laplacian = Csr::from_sprs(&empiq_mesh::laplacian::cotangent_laplacian(
            &positions,
            &soup.triangles,
        ));
        assert!(
            (0..laplacian.n_rows()).any(|i| {
                let (cs, vs) = laplacian.row(i);
                cs.iter().zip(vs).any(|(&j, &w)| j as usize != i && w < 0.0)
            }),
            "the test mesh needs a negative weight"
        );
        let guide = positive_weight_guide(&laplacian);
        for i in 0..guide.n_rows() {
            let (cs, vs) = guide.row(i);
            let mut sum = 0.0;
            for (&j, &v) in cs.iter().zip(vs) {
                if j as usize == i {
                    assert!(v > 0.0, "row {i}: diagonal {v}");
                } else {
                    assert!(v < 0.0, "row {i}: off-diagonal {v}");
                }
                sum += v;
            }
            assert!(sum.abs() < 1e-12, "row {i} sums to {sum}");
        }
    }

    #[test]
    fn falls_back_to_the_gershgorin_bounds_when_the_estimate_fails() {
        let (positions, triangles, signal) = bumpy(4);
        let n = positions.len();
        let vertices: Vec<u32> = (0..n as u32).step_by(5).collect();
        let values: Vec<f64> = vertices.iter().map(|&v| signal[v as usize]).collect();
        let direct_op = Arc::new(
            BiharmonicOperator::new(&positions, &triangles, LaplacianKind::default(), "test")
                .unwrap(),
        );
        let mut exact = vec![0.0; n];
        Biharmonic::new(direct_op, 1)
            .with_few_constraints(0)
            .fit(&vertices, &values, &mut exact)
            .unwrap();
        let op = Arc::new(
            IterativeOperator::new(&positions, &triangles, LaplacianKind::default(), "test")
                .unwrap(),
        );
        let mut engine = BiharmonicCg::new(op.clone());
        let (mut internal, mut internal_values) = (Vec::new(), Vec::new());
        op.order
            .constraints(&vertices, &values, &mut internal, &mut internal_values);
        engine
            .pcg
            .cycle
            .constrain(&op.hierarchy, &internal)
            .unwrap();
        // Smoothers tuned to a spectrum 50 times too narrow amplify its top.
        engine.pcg.cycle.scale_bounds(0.02);
        let mut fast = vec![0.0; n];
        engine.fit(&vertices, &values, &mut fast).unwrap();
        assert!(engine.last_report().gershgorin_fallback);
        assert!(relative_l2_difference(&fast, &exact) < 1e-7);
        // The next fit with new constraints estimates again.
        let fewer: Vec<u32> = vertices.iter().copied().step_by(2).collect();
        let fewer_values: Vec<f64> = fewer.iter().map(|&v| signal[v as usize]).collect();
        engine.fit(&fewer, &fewer_values, &mut fast).unwrap();
        assert!(!engine.last_report().gershgorin_fallback);
    }

    #[test]
    fn the_sifting_hint_saves_iterations_and_changes_nothing_else() {
        // One real sift: envelopes at the signal's extrema, h' = h − m, then the
        // upper envelope of h' with and without the hint ±(U − L)/2.
        let (positions, triangles, signal) = bumpy(5);
        let n = positions.len();
        let mesh = empiq_mesh::SphereMesh::from_soup(empiq_mesh::TriangleSoup {
            positions: positions.clone(),
            triangles: triangles.clone(),
        })
        .unwrap();
        let op = Arc::new(
            IterativeOperator::new(&positions, &triangles, LaplacianKind::default(), "test")
                .unwrap(),
        );
        let at = |h: &[f64], vs: &[u32]| vs.iter().map(|&v| h[v as usize]).collect::<Vec<_>>();
        let extrema = crate::find_extrema(&mesh, &signal).unwrap();
        // The conjugate-gradient path only: the hint is what it starts from.
        let cg =
            |op: &Arc<IterativeOperator>| BiharmonicCg::new(op.clone()).with_few_constraints(0);
        let (mut hinted, mut plain, mut lower) = (cg(&op), cg(&op), cg(&op));
        let (mut u, mut u_plain, mut l) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let max_values = at(&signal, &extrema.maxima);
        hinted.fit(&extrema.maxima, &max_values, &mut u).unwrap();
        plain
            .fit(&extrema.maxima, &max_values, &mut u_plain)
            .unwrap();
        lower
            .fit(&extrema.minima, &at(&signal, &extrema.minima), &mut l)
            .unwrap();
        let sifted: Vec<f64> = (0..n).map(|i| signal[i] - 0.5 * (u[i] + l[i])).collect();
        let next = crate::find_extrema(&mesh, &sifted).unwrap().maxima;
        let values = at(&sifted, &next);
        let half_amplitude: Vec<f64> = u.iter().zip(&l).map(|(u, l)| 0.5 * (u - l)).collect();
        hinted.warm_start_hint(&half_amplitude);
        let (mut with_hint, mut without) = (vec![0.0; n], vec![0.0; n]);
        hinted.fit(&next, &values, &mut with_hint).unwrap();
        plain.fit(&next, &values, &mut without).unwrap();
        let (a, b) = (hinted.last_report(), plain.last_report());
        // Without the hint the engine starts from its previous envelope or from
        // zero, whichever is closer.
        assert!(a.warm_started, "{a:?}");
        assert!(a.iterations < b.iterations, "{a:?} {b:?}");
        assert!(relative_l2_difference(&with_hint, &without) < 1e-8);
    }

    #[test]
    fn warm_starts_and_is_deterministic_across_pool_sizes() {
        let (positions, triangles, signal) = bumpy(4);
        let n = positions.len();
        let op = Arc::new(
            IterativeOperator::new(&positions, &triangles, LaplacianKind::default(), "test")
                .unwrap(),
        );
        let vertices: Vec<u32> = (0..n as u32).step_by(7).collect();
        let values: Vec<f64> = vertices.iter().map(|&v| signal[v as usize]).collect();
        let nudged: Vec<f64> = values.iter().map(|z| z * 1.001).collect();
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let mut engine = BiharmonicCg::new(op.clone());
                let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
                engine.fit(&vertices, &values, &mut a).unwrap();
                let cold = engine.last_report();
                engine.fit(&vertices, &nudged, &mut b).unwrap();
                (a, b, cold, engine.last_report())
            })
        };
        let (a1, b1, cold, warm) = run(1);
        let (a2, b2, _, _) = run(2);
        assert!(a1.iter().zip(&a2).all(|(x, y)| x.to_bits() == y.to_bits()));
        assert!(b1.iter().zip(&b2).all(|(x, y)| x.to_bits() == y.to_bits()));
        assert!(!cold.warm_started && warm.warm_started);
        assert!(warm.iterations < cold.iterations, "{cold:?} {warm:?}");
    }
}
