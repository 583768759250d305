//! The sparse biharmonic envelope, after Wang, Su et al., "Empirical mode decomposition
//! on surfaces" (Graphical Models 74, 2012).
//!
//! The envelope minimises the discrete biharmonic energy E(f) = (Lf)ᵀ M⁻¹ (Lf) subject
//! to f = z at the extrema, with a cotangent Laplacian L (negative semi-definite,
//! (Lf)_i = Σ_j w_ij (f_j − f_i), w_ij = (cot α + cot β)/2) and the lumped (barycentric)
//! mass M of the parameter sphere mesh, or of the original surface with
//! [`crate::Domain::Surface`]. By default L and M are those of the mesh's intrinsic
//! Delaunay triangulation ([`crate::LaplacianKind`]; same vertices and metric, every
//! w_ij ≥ 0), optionally the mesh's own. E is invariant to scaling the mesh (L is dimensionless,
//! M scales by s², which only scales E) and to rotations.
//!
//! With Q = Lᵀ M⁻¹ L and the free vertices F, the minimiser solves
//! Q_FF f_F = −Q_FC z. To factor every sift with the *same* symbolic analysis the
//! system is kept at full size with a fixed pattern (that of Q): rows and columns of
//! constrained vertices are replaced by the identity and their right-hand side by z.
//! Q_FF is positive definite as soon as one vertex is constrained (Q's kernel is the
//! constants on a connected mesh), so a plain sparse Cholesky (faer, AMD ordering)
//! applies. A geometric nested dissection was measured as the alternative ordering
//! and dropped: 6–11% less fill on uniform icospheres, but 36–43% more and 1.6–2.4×
//! slower factorisations on the conformal spheres of lion and brain
//! (docs/decisions/016-direct-solver-ordering.md).
//! The symbolic factorisation is computed once per operator and shared by the
//! upper and lower engines and by every channel; each fit then costs one numeric
//! factorisation (skipped when the constraint set is unchanged) and one solve, into
//! buffers allocated once.
//!
//! Few constraints (k ≤ [`FEW_CONSTRAINTS`], the coarse IMFs) take a cheaper exact path
//! that never refactors: with the fixed, once-factored K = Q + ε e_0 e_0ᵀ (SPD; ε is
//! Q's largest diagonal entry), K·1 = ε e_0 gives K⁻¹e_0 = 1/ε, and the optimality
//! conditions of the constrained problem reduce to the (k+1)² saddle system
//! [G 1; 1ᵀ 0][μ; c] = [z; 0] with G_ij = (K⁻¹ e_j)_i over the constrained vertices,
//! and f = c + Σ_j μ_j K⁻¹ e_j. The columns K⁻¹ e_j are cached across fits, so a sift
//! whose extrema barely moved costs a few solves instead of a factorisation. When K
//! does not factor or G is singular in floating point (strongly graded conformal
//! spheres), the fit falls back to the constrained factorisation.

use std::sync::{Arc, OnceLock};

use empiq_mesh::Vec3;
use empiq_mesh::intrinsic::IntrinsicDelaunay;
use faer::Par;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Side};
use rayon::prelude::*;

use super::dense::par_of;
use super::{ConstraintSet, Envelope, EnvelopeFit, check_range};
use crate::error::EmdError;
use crate::numeric::CHUNK;
use crate::options::EnvelopeKind;
use crate::options::LaplacianKind;
use crate::solver::green::{self, GreenCache, column_limit};
use crate::solver::sparse::Csr;

/// Q = Lᵀ M⁻¹ L of one mesh geometry with its symbolic Cholesky analysis.
pub struct BiharmonicOperator {
    n: usize,
    /// Full symmetric Q in compressed rows (= compressed columns).
    offsets: Vec<usize>,
    cols: Vec<u32>,
    vals: Vec<f64>,
    /// Lower triangle of the fixed pattern in compressed columns, for faer.
    col_ptr: Vec<u32>,
    row_idx: Vec<u32>,
    /// For each lower entry: its column and its value in Q.
    entry_col: Vec<u32>,
    entry_q: Vec<f64>,
    symbolic: SymbolicCholesky<u32>,
    /// Index of vertex 0's diagonal in the lower pattern, and ε (Q's largest diagonal).
    pin_entry: usize,
    epsilon: f64,
    /// Numeric factor of K = Q + ε e_0 e_0ᵀ, computed on first use.
    pinned: OnceLock<Result<Vec<f64>, String>>,
}

/// Constraint counts up to this use the cached-Green's-function path (no refactor).
/// Measured at 41k vertices: 64 cold columns cost 0.22 s against 0.39 s for a refactor.
pub const FEW_CONSTRAINTS: usize = 64;

impl std::fmt::Debug for BiharmonicOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BiharmonicOperator")
            .field("n", &self.n)
            .field("nnz", &self.vals.len())
            .field("factor_len", &self.symbolic.len_val())
            .finish()
    }
}

impl BiharmonicOperator {
    /// Assembles Q from the `laplacian` and lumped mass of `positions` with the given
    /// triangles, and analyses its pattern. `domain` names the geometry in errors.
    pub fn new(
        positions: &[Vec3],
        triangles: &[[u32; 3]],
        laplacian: LaplacianKind,
        domain: &'static str,
    ) -> Result<Self, EmdError> {
        Self::from_matrix(
            BiharmonicSystem::new(positions, triangles, laplacian, domain)?.q,
            domain,
        )
    }

    /// Q = Lᵀ M⁻¹ L from an assembled Laplacian and lumped mass.
    pub fn from_operators(
        n: usize,
        laplacian: &sprs::CsMat<f64>,
        mass: &[f64],
        domain: &'static str,
    ) -> Result<Self, EmdError> {
        let system = BiharmonicSystem::from_operators(n, laplacian, mass, domain)?;
        Self::from_matrix(system.q, domain)
    }

    /// Analyses an assembled Q (see [`BiharmonicSystem`]) in its AMD order.
    pub(crate) fn from_matrix(q: Csr, domain: &'static str) -> Result<Self, EmdError> {
        Self::from_matrix_in_order(q, domain, None)
    }

    /// Analyses an assembled Q, eliminating its rows in `order` (row `order[k]`
    /// k-th), or in its AMD order when `None`.
    pub(crate) fn from_matrix_in_order(
        q: Csr,
        domain: &'static str,
        order: Option<&[u32]>,
    ) -> Result<Self, EmdError> {
        let n = q.n_rows();
        let degenerate = |index: usize, detail: String| EmdError::DegenerateOperator {
            domain,
            index,
            detail,
        };
        // Lower triangle in compressed columns: column j = row j of symmetric Q, rows ≥ j.
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        let mut entry_col = Vec::new();
        let mut entry_q = Vec::new();
        col_ptr.push(0u32);
        for j in 0..n {
            let (cols, vals) = q.row(j);
            let mut has_diagonal = false;
            for (&i, &v) in cols.iter().zip(vals) {
                if i as usize >= j {
                    has_diagonal |= i as usize == j;
                    row_idx.push(i);
                    entry_col.push(j as u32);
                    entry_q.push(v);
                }
            }
            if !has_diagonal {
                return Err(degenerate(
                    j,
                    "no diagonal entry in Q (isolated vertex?)".to_owned(),
                ));
            }
            col_ptr.push(u32::try_from(row_idx.len()).map_err(|_| {
                degenerate(
                    j,
                    "more than 2^32 nonzeros in the biharmonic operator".to_owned(),
                )
            })?);
        }
        let pattern = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
        let inverse;
        let ordering = match order {
            Some(forward) => {
                let mut places = vec![0u32; n];
                for (k, &i) in forward.iter().enumerate() {
                    places[i as usize] = k as u32;
                }
                inverse = places;
                SymmetricOrdering::Custom(PermRef::new_checked(forward, &inverse, n))
            }
            None => SymmetricOrdering::Amd,
        };
        let symbolic = factorize_symbolic_cholesky(
            pattern,
            Side::Lower,
            ordering,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| EmdError::SolverFailed {
            envelope: EnvelopeKind::Biharmonic,
            detail: format!("symbolic Cholesky analysis: {e:?}"),
        })?;
        let pin_entry = col_ptr[0] as usize; // column 0 starts with its diagonal (rows ≥ 0, sorted)
        let epsilon = (0..n)
            .map(|j| entry_q[col_ptr[j] as usize])
            .fold(0.0_f64, f64::max);
        Ok(Self {
            pin_entry,
            epsilon,
            pinned: OnceLock::new(),
            n,
            offsets: q.offsets,
            cols: q.cols,
            vals: q.vals,
            col_ptr,
            row_idx,
            entry_col,
            entry_q,
            symbolic,
        })
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.n
    }

    /// Nonzeros of the lower triangle of Q (the factorised pattern).
    pub fn pattern_nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// The elimination order of the analysis: row `order[k]` is eliminated k-th.
    pub(crate) fn elimination_order(&self) -> Vec<u32> {
        match self.symbolic.perm() {
            Some(perm) => perm.arrays().0.to_vec(),
            None => (0..self.n as u32).collect(),
        }
    }

    /// Nonzeros of the Cholesky factor.
    pub fn factor_nnz(&self) -> usize {
        self.symbolic.len_val()
    }

    /// Work space of one engine's factorisation and solves with `par`.
    fn engine_scratch(&self, par: Par) -> StackReq {
        StackReq::any_of(&[
            self.symbolic
                .factorize_numeric_llt_scratch::<f64>(par, Default::default()),
            self.symbolic.solve_in_place_scratch::<f64>(1, par),
        ])
    }

    /// Predicted peak bytes of a decomposition's upper and lower engines over this
    /// operator with `solver_tasks`: per engine a numeric factor, the pattern's values,
    /// a right-hand side, the factorisation's work space and a full Green's-function
    /// cache; the shared pinned factor; Q itself and its lower pattern. Noisy igea
    /// subdivided once (537k vertices): 5.0 GB predicted; its dense-regime bench, which
    /// never builds the pinned factor or the caches, peaked at 3.48 GB resident, where
    /// the sum without those two parts is 3.1 GB.
    pub fn predicted_pair_bytes(&self, solver_tasks: usize) -> u64 {
        let n = self.n as u64;
        let factor = 8 * self.symbolic.len_val() as u64;
        let pattern = self.row_idx.len() as u64;
        let green = 8 * n * self.few_limit() as u64;
        let engine = factor
            + 8 * pattern
            + 8 * n
            + self.engine_scratch(par_of(solver_tasks)).size_bytes() as u64
            + green;
        let operator = 8 * n + 12 * self.vals.len() as u64 + 4 * n + 16 * pattern;
        2 * engine + factor + operator
    }

    /// The default largest constraint count of the Green's-function path here.
    fn few_limit(&self) -> usize {
        column_limit(FEW_CONSTRAINTS, self.n)
    }

    /// The numeric factor of K = Q + ε e_0 e_0ᵀ (computed once, shared by all engines).
    fn pinned_factor(&self, par: Par) -> Result<&[f64], EmdError> {
        let result = self.pinned.get_or_init(|| {
            let mut values = self.entry_q.clone();
            values[self.pin_entry] += self.epsilon;
            self.numeric_factor(&values, par)
        });
        result.as_deref().map_err(|e| EmdError::SolverFailed {
            envelope: EnvelopeKind::Biharmonic,
            detail: format!("Cholesky of the pinned operator: {e} (is the mesh connected?)"),
        })
    }

    /// The Cholesky factor of the lower pattern with the given entry values.
    fn numeric_factor(&self, values: &[f64], par: Par) -> Result<Vec<f64>, String> {
        let mut factor = Vec::new();
        self.numeric_factor_into(values, par, &mut factor)?;
        Ok(factor)
    }

    /// The same, written into `factor` (resized; reusing its storage saves
    /// page-faulting a fresh one).
    fn numeric_factor_into(
        &self,
        values: &[f64],
        par: Par,
        factor: &mut Vec<f64>,
    ) -> Result<(), String> {
        let pattern = SymbolicSparseColMatRef::new_checked(
            self.n,
            self.n,
            &self.col_ptr,
            None,
            &self.row_idx,
        );
        factor.clear();
        factor.resize(self.symbolic.len_val(), 0.0);
        let mut mem = MemBuffer::new(
            self.symbolic
                .factorize_numeric_llt_scratch::<f64>(par, Default::default()),
        );
        self.symbolic
            .factorize_numeric_llt(
                factor,
                SparseColMatRef::new(pattern, values),
                Side::Lower,
                LltRegularization::default(),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            )
            .map_err(|e| format!("{e:?}"))?;
        Ok(())
    }

    /// Solves Q x = b in place, sequentially, for a Q that is itself positive
    /// definite: a system whose constraints the caller has already eliminated. The
    /// factor is written into `factor`'s storage.
    pub(crate) fn solve_definite(
        &self,
        b: &mut [f64],
        factor: &mut Vec<f64>,
    ) -> Result<(), EmdError> {
        let par = Par::Seq;
        self.numeric_factor_into(&self.entry_q, par, factor)
            .map_err(|e| EmdError::SolverFailed {
                envelope: EnvelopeKind::Biharmonic,
                detail: format!("Cholesky of the reduced operator: {e}"),
            })?;
        let llt = faer::sparse::linalg::cholesky::LltRef::new(&self.symbolic, factor);
        let mut mem = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(1, par));
        llt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(b, self.n, 1),
            par,
            MemStack::new(&mut mem),
        );
        Ok(())
    }

    /// Row i of the full symmetric Q.
    fn row(&self, i: usize) -> (&[u32], &[f64]) {
        let r = self.offsets[i]..self.offsets[i + 1];
        (&self.cols[r.clone()], &self.vals[r])
    }
}

/// A mesh geometry's checked Laplacian L and Q = Lᵀ M⁻¹ L in compressed
/// rows: what both engines start from (the direct one factors Q, the iterative one
/// builds its multigrid on Q and L and its Green's functions on L and M), assembled
/// once when one is built after the other.
pub(crate) struct BiharmonicSystem {
    pub(crate) laplacian: Csr,
    /// The lumped mass M (positive).
    pub(crate) mass: Vec<f64>,
    pub(crate) q: Csr,
}

impl BiharmonicSystem {
    /// Assembles the chosen Laplacian L and its lumped mass M of `positions` with the
    /// given triangles: the mesh's own, or those of its intrinsic Delaunay
    /// triangulation (same vertices, so Q acts on the same per-vertex values).
    pub(crate) fn new(
        positions: &[Vec3],
        triangles: &[[u32; 3]],
        kind: LaplacianKind,
        domain: &'static str,
    ) -> Result<Self, EmdError> {
        let (laplacian, mass) = assembled_operators(positions, triangles, kind);
        Self::from_operators(positions.len(), &laplacian, &mass, domain)
    }

    /// The checked Laplacian (compressed rows) and lumped mass of `positions` with
    /// the given triangles, without forming Q: for callers that need only some of
    /// its rows.
    pub(crate) fn checked_laplacian(
        positions: &[Vec3],
        triangles: &[[u32; 3]],
        kind: LaplacianKind,
        domain: &'static str,
    ) -> Result<(Csr, Vec<f64>), EmdError> {
        let (laplacian, mass) = assembled_operators(positions, triangles, kind);
        let laplacian =
            checked_operators(positions.len(), Csr::from_sprs(&laplacian), &mass, domain)?;
        Ok((laplacian, mass))
    }

    /// Checks an assembled Laplacian and lumped mass for `n` vertices (see
    /// [`checked_operators`]) and forms Q.
    pub(crate) fn from_operators(
        n: usize,
        laplacian: &sprs::CsMat<f64>,
        mass: &[f64],
        domain: &'static str,
    ) -> Result<Self, EmdError> {
        let laplacian = checked_operators(n, Csr::from_sprs(laplacian), mass, domain)?;
        let inverse_mass: Vec<f64> = mass.iter().map(|m| 1.0 / m).collect();
        let q = laplacian
            .transpose()
            .multiply_scaled(Some(&inverse_mass), &laplacian);
        Ok(Self {
            laplacian,
            mass: mass.to_vec(),
            q,
        })
    }
}

/// The chosen Laplacian L and lumped mass M of `positions` with the given triangles:
/// the mesh's own, or those of its intrinsic Delaunay triangulation.
fn assembled_operators(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    kind: LaplacianKind,
) -> (sprs::CsMat<f64>, Vec<f64>) {
    match kind {
        LaplacianKind::Cotangent => (
            empiq_mesh::laplacian::cotangent_laplacian(positions, triangles),
            empiq_mesh::laplacian::lumped_mass(positions, triangles),
        ),
        LaplacianKind::IntrinsicDelaunay => {
            let flipped = IntrinsicDelaunay::new(positions, triangles);
            (flipped.laplacian(), flipped.lumped_mass())
        }
    }
}

/// Refuses a biharmonic fit without constraints (either engine): the energy's
/// minimisers are then all the constants, so there is no envelope to return.
pub(super) fn require_constraints(vertices: &[u32]) -> Result<(), EmdError> {
    if vertices.is_empty() {
        return Err(EmdError::SolverFailed {
            envelope: EnvelopeKind::Biharmonic,
            detail: "no vertex to interpolate".to_owned(),
        });
    }
    Ok(())
}

/// Checks an assembled Laplacian and lumped mass for `n` vertices (shapes, positive
/// finite masses, finite weights) and returns it. `domain` names the geometry in
/// errors.
pub(crate) fn checked_operators(
    n: usize,
    l: Csr,
    mass: &[f64],
    domain: &'static str,
) -> Result<Csr, EmdError> {
    let degenerate = |index: usize, detail: String| EmdError::DegenerateOperator {
        domain,
        index,
        detail,
    };
    if l.n_rows() != n || l.n_cols != n || mass.len() != n {
        return Err(degenerate(
            0,
            format!(
                "operator shapes {}x{} and {} do not match {n} vertices",
                l.n_rows(),
                l.n_cols,
                mass.len()
            ),
        ));
    }
    if let Some(i) = mass.iter().position(|m| !(m.is_finite() && *m > 0.0)) {
        return Err(degenerate(
            i,
            format!("lumped mass {} (zero-area triangles around it?)", mass[i]),
        ));
    }
    if let Some(e) = l.vals.iter().position(|v| !v.is_finite()) {
        let row = l.offsets.partition_point(|&o| o <= e) - 1;
        return Err(degenerate(
            row,
            format!("Laplacian weight {} (degenerate triangle?)", l.vals[e]),
        ));
    }
    Ok(l)
}

/// Biharmonic envelope engine: shares an operator, owns its factor and scratch.
pub struct Biharmonic {
    op: Arc<BiharmonicOperator>,
    /// faer tasks per factorisation.
    tasks: usize,
    par: Par,
    values: Vec<f64>,
    factor: Vec<f64>,
    rhs: Vec<f64>,
    constraints: ConstraintSet,
    factored: bool,
    mem: MemBuffer,
    /// The columns K⁻¹ e_j of the last few-constraint fit.
    green: GreenCache,
    few_limit: usize,
}

impl Biharmonic {
    /// An engine over a shared operator, factoring with `solver_tasks` faer tasks.
    pub fn new(op: Arc<BiharmonicOperator>, solver_tasks: usize) -> Self {
        let par = par_of(solver_tasks);
        let n = op.n;
        let scratch = op.engine_scratch(par);
        Self {
            tasks: solver_tasks,
            par,
            values: vec![0.0; op.entry_q.len()],
            factor: vec![0.0; op.symbolic.len_val()],
            rhs: vec![0.0; n],
            constraints: ConstraintSet::new(n),
            factored: false,
            mem: MemBuffer::new(scratch),
            green: GreenCache::default(),
            few_limit: op.few_limit(),
            op,
        }
    }

    /// Sets the largest constraint count that takes the cached-Green's-function path
    /// (default `FEW_CONSTRAINTS`, 64, less on meshes too large for the column cache; 0
    /// always refactors). Both paths solve the same problem.
    pub fn with_few_constraints(mut self, limit: usize) -> Self {
        self.few_limit = limit;
        self
    }

    /// Numeric factorisation of the pattern with constrained rows/columns set to identity.
    fn refactor(&mut self) -> Result<(), EmdError> {
        let op = &*self.op;
        let constraints = &self.constraints;
        self.values
            .par_iter_mut()
            .with_min_len(CHUNK)
            .zip(op.row_idx.par_iter())
            .zip(op.entry_col.par_iter())
            .zip(op.entry_q.par_iter())
            .for_each(|(((v, &i), &j), &q)| {
                *v = if constraints.contains(i as usize) || constraints.contains(j as usize) {
                    if i == j { 1.0 } else { 0.0 }
                } else {
                    q
                };
            });
        let pattern =
            SymbolicSparseColMatRef::new_checked(op.n, op.n, &op.col_ptr, None, &op.row_idx);
        let matrix = SparseColMatRef::new(pattern, &self.values);
        op.symbolic
            .factorize_numeric_llt(
                &mut self.factor,
                matrix,
                Side::Lower,
                LltRegularization::default(),
                self.par,
                MemStack::new(&mut self.mem),
                Default::default(),
            )
            .map_err(|e| EmdError::SolverFailed {
                envelope: EnvelopeKind::Biharmonic,
                detail: format!("numeric Cholesky: {e:?} (is the mesh connected?)"),
            })?;
        Ok(())
    }
}

impl Biharmonic {
    /// The cached-Green's-function path for few constraints (see the module doc):
    /// the missing columns K⁻¹ e_v are solved together with the pinned factor.
    fn fit_few(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<(), EmdError> {
        let op = &*self.op;
        let n = op.n;
        let par = self.par;
        let factor = op.pinned_factor(par)?;
        self.green.update(n, vertices, |missing, block| {
            for (b, &v) in missing.iter().enumerate() {
                block[b * n + v as usize] = 1.0;
            }
            let llt = faer::sparse::linalg::cholesky::LltRef::new(&op.symbolic, factor);
            let mut mem = MemBuffer::new(
                op.symbolic
                    .solve_in_place_scratch::<f64>(missing.len(), par),
            );
            llt.solve_in_place_with_conj(
                Conj::No,
                MatMut::from_column_major_slice_mut(block, n, missing.len()),
                par,
                MemStack::new(&mut mem),
            );
            Ok(())
        })?;
        let k = vertices.len();
        let (mu, c) = self.green.solve_saddle(vertices, values, |columns, g| {
            for j in 0..k {
                for (i, &v) in vertices.iter().enumerate() {
                    g[j * k + i] = columns[j * n + v as usize];
                }
            }
        })?;
        green::combine(self.green.columns(), &mu, c, out);
        green::finish(out, vertices, values)
    }
}

impl Envelope for Biharmonic {
    fn kind(&self) -> EnvelopeKind {
        EnvelopeKind::Biharmonic
    }

    fn fresh(&self) -> Option<Box<dyn Envelope>> {
        let engine = Biharmonic::new(self.op.clone(), self.tasks);
        Some(Box::new(engine.with_few_constraints(self.few_limit)))
    }

    fn reset(&mut self) -> bool {
        // The factor, its values, the right-hand side and the scratch are
        // overwritten before they are read; the constraint set, the factored flag
        // and the cached columns (whose storage order is summed in) are history.
        self.constraints.replace(&[]);
        self.factored = false;
        self.green.clear();
        true
    }

    fn fit(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<EnvelopeFit, EmdError> {
        let n = self.op.n;
        debug_assert_eq!(out.len(), n);
        require_constraints(vertices)?;
        // The Green's-function path needs K = Q + ε e_0 e_0ᵀ to factor and G to be
        // well conditioned; on badly graded parametrisations (cotangent weights and
        // masses spanning many decades) either can fail numerically, and the fit then
        // takes the constrained factorisation below (the choice depends on the data
        // only, so it stays deterministic).
        if vertices.len() <= self.few_limit && self.fit_few(vertices, values, out).is_ok() {
            return Ok(EnvelopeFit::default());
        }
        if self.constraints.replace(vertices) || !self.factored {
            self.factored = false;
            self.refactor()?;
            self.factored = true;
        }
        // Right-hand side: z on constrained rows, −Σ_{j∈C} Q_ij z_j on free rows.
        self.rhs.fill(0.0);
        let op = &*self.op;
        for (&j, &z) in vertices.iter().zip(values) {
            self.rhs[j as usize] = z;
        }
        for (&j, &z) in vertices.iter().zip(values) {
            let (is, qs) = op.row(j as usize);
            for (&i, &q) in is.iter().zip(qs) {
                if !self.constraints.contains(i as usize) {
                    self.rhs[i as usize] -= q * z;
                }
            }
        }
        let factor = faer::sparse::linalg::cholesky::LltRef::new(&op.symbolic, &self.factor);
        factor.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(&mut self.rhs, n, 1),
            self.par,
            MemStack::new(&mut self.mem),
        );
        out.copy_from_slice(&self.rhs);
        for (&j, &z) in vertices.iter().zip(values) {
            out[j as usize] = z;
        }
        check_range(out, values)?;
        Ok(EnvelopeFit::default())
    }
}
