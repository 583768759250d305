//! A smoothed-aggregation multigrid for the constrained biharmonic system Q_FF, the
//! preconditioner of the iterative biharmonic envelope.
//!
//! Also the preconditioner of the Laplacian solves behind the iterative engine's
//! Green's functions (the operator −L).
//!
//! Why: a sparse Cholesky of the biharmonic system costs O(V^1.5) time and more than
//! 8 GB at a million vertices, and its pattern changes every sift. Multigrid costs
//! O(V) per cycle with a hierarchy that depends only on the mesh: it is built once
//! per decomposition, and each sift only updates the rows of its constraints.
//!
//! Method (Vaněk, Mandel & Brezina, "Algebraic multigrid by smoothed aggregation",
//! Computing 56, 1996), with these fixed choices:
//! - **Operators.** A = Q = L M⁻¹ L (positive semi-definite, kernel the constants;
//!   L is the cotangent Laplacian with the libigl sign). Per fit the constrained
//!   vertices C are eliminated: A′ = S A S + D_C diag(A), with S zeroing constrained
//!   entries and D_C keeping them, so A′ acts as Q_FF on free vertices and as a
//!   diagonal on constrained ones.
//! - **Strength and aggregates** come from a guide graph Laplacian (Q's 2-ring
//!   entries would blur them; the iterative engine passes −L without its negative
//!   cotangent weights). j is a strong neighbour of i when −a_ij ≥ θ·√(a_ii a_jj)
//!   (θ = [`STRENGTH`]). Aggregates are formed greedily in vertex order: a vertex
//!   whose strong neighbours are all free seeds an aggregate with them; left-over
//!   vertices join the aggregate of their first aggregated strong neighbour, or seed
//!   their own. The order is the data's, so the hierarchy is deterministic.
//! - **Prolongation.** The piecewise-constant tentative prolongator (the constants
//!   span the kernel) smoothed by k damped Jacobi steps of the guide (k =
//!   [`PROLONGATOR_SMOOTHING`] for Q; the iterative engine's −L takes one), P = (I − ω D⁻¹A_guide)^k P_tent with ω = 4/(3ρ), ρ the Gershgorin
//!   bound on ρ(D⁻¹A_guide). For Q, [`ENERGY_STEPS`] steps of conjugate gradients
//!   then lower the energy trace(Pᵀ A P) of the level's own operator over that
//!   pattern, keeping P's row sums so that P still maps constants to constants
//!   (energy-minimising prolongators: Mandel, Brezina & Vaněk 1999; Olson, Schroder &
//!   Tuminaro 2011). The guide smooths with a second-order operator, whose basis
//!   functions are too stiff for a fourth-order one; the steps bend them towards Q
//!   without adding entries. The guide is coarsened with the final P.
//! - **Coarse operators.** Galerkin, A_{ℓ+1} = Pᵀ A′_ℓ P. Level 1's unconstrained
//!   Pᵀ A P and A P are computed once; per fit the elimination changes only terms
//!   with a constrained row, O(|C|) work (see `constrained_level_one`). Deeper
//!   levels are recomputed from level 1.
//! - **Cycle.** A symmetric V-cycle with [`SWEEPS`] Chebyshev steps before and after
//!   the coarse correction (diagonal preconditioner, interval [ρ/30, ρ] with ρ an
//!   estimate of λ_max(D⁻¹A) capped by its Gershgorin bound, see
//!   [`ConstrainedCycle::constrain`]; on lion's sphere 4–20% fewer iterations than
//!   as many ℓ1-Jacobi sweeps) and a dense Cholesky on the coarsest level (at most
//!   [`COARSEST`] unknowns). Started from zero it is a fixed symmetric positive
//!   definite linear operator, so it can precondition conjugate gradients. Its
//!   right-hand side vanishes on C (the CG residual does), and its finest iterate is
//!   kept zero there, so the finest products need no per-entry constraint test.

use rayon::prelude::*;

use crate::envelope::ConstraintSet;
use crate::error::EmdError;
use crate::numeric::{CHUNK, dot};
use crate::options::EnvelopeKind;
use crate::solver::sparse::Csr;

/// Connection strength threshold θ of the aggregation. 0.06 since the intrinsic
/// Delaunay Laplacian (two sifts of noisy turbineblade ×1: 60.1 s against 75.1 s
/// with 0.08, and fewer iterations; igea 9.3 s against 9.9 s; lion 4.3 s against
/// 4.2 s). Lower thresholds make larger aggregates and cheaper, weaker cycles.
pub const STRENGTH: f64 = 0.06;
/// Damped-Jacobi smoothings of Q's tentative prolongators (2: quadratic-like basis
/// functions, which a fourth-order operator needs; 1 took 1.6× the iterations on
/// lion's sphere).
pub const PROLONGATOR_SMOOTHING: usize = 2;
/// Conjugate-gradient steps that lower each Q prolongator's energy (see the module
/// doc). Two sifts of noisy meshes as a decomposition does them, seconds for both
/// (0, 1, 2, 3, 5 steps): lion 4.26, 3.70, 3.09, 3.06, 3.33; igea 9.29, 8.17, 7.75,
/// 7.34, 8.32; turbineblade ×1 59.5, 49.1, 45.1, 46.0, 51.2. More steps hurt,
/// presumably because they fit the unconstrained Q ever better and the constrained
/// systems worse.
pub const ENERGY_STEPS: usize = 2;
/// Smoothing steps (products with the level's operator) before and after each
/// coarse correction. Two cost 5 fine-level products per CG iteration, three 7:
/// with two, iterations rose by 15–35% but fits were 4–14% faster on igea's and
/// lion's spheres (one: no faster than two, with 1.5–2× the iterations; four:
/// slower).
pub const SWEEPS: usize = 2;
/// The Chebyshev smoother damps the part [ρ/ratio, ρ] of D⁻¹A's spectrum.
pub const CHEBYSHEV_RATIO: f64 = 30.0;
/// Power-iteration steps that estimate the top of D⁻¹A's spectrum on each level of
/// each fit (5 steps underestimated it by 20% on igea's sphere and broke the
/// smoother; 15 were within 6% of 60 steps).
pub const SPECTRUM_STEPS: usize = 15;
/// The smoother's ρ is this multiple of the estimate, capped by the Gershgorin bound
/// (1.1, 1.25, 1.5 and 2 took 103, 107, 114 and 125 iterations on noisy igea's
/// maxima, the Gershgorin bound alone 160).
pub const SPECTRUM_SAFETY: f64 = 1.5;
/// Largest coarsest level, solved by a dense Cholesky every fit.
pub const COARSEST: usize = 400;
/// A coarsest level above this size (coarsening stalled) is refused: its dense
/// factor would cost O(n³) every fit.
const MAX_DENSE_COARSEST: usize = 3000;
/// A level that shrinks by less than this factor ends the coarsening.
const MIN_SHRINK: f64 = 0.8;

/// One coarse level: its transfer operators and its unpenalised Galerkin operator.
#[derive(Debug)]
struct Coarse {
    /// Fine → this level's prolongator P (rows: finer level, columns: this level).
    prolong: Csr,
    /// Pᵀ, for restriction.
    restrict: Csr,
    /// Pᵀ A_finer P without constraints.
    base: Csr,
}

/// The mesh-dependent part of the multigrid: built once, shared by every fit.
#[derive(Debug)]
pub struct Hierarchy {
    /// The operator on the finest level.
    fine: Csr,
    /// Its diagonal (kept on constrained rows, which become a_cc·x_c = b_c).
    fine_diagonal: Vec<f64>,
    /// A·P of the first coarsening (per fit, the constrained rows of it give the
    /// Galerkin update of level 1).
    fine_times_prolong: Option<Csr>,
    coarse: Vec<Coarse>,
}

impl Hierarchy {
    /// Builds the hierarchy of `operator` (symmetric, positive semi-definite with the
    /// constants as kernel, positive stored diagonal: −L or Q = L M⁻¹ L), whose
    /// aggregates and prolongators follow `guide` (a graph Laplacian of the same
    /// mesh, kernel the constants, which Q shares), the tentative prolongators
    /// smoothed `smoothing` times ([`PROLONGATOR_SMOOTHING`] for Q) and then given
    /// `energy_steps` steps of energy minimisation in each level's operator
    /// ([`ENERGY_STEPS`] for Q, 0 for −L).
    pub(crate) fn new(
        operator: Csr,
        guide: &Csr,
        smoothing: usize,
        energy_steps: usize,
    ) -> Result<Self, EmdError> {
        let fine_diagonal = operator.diagonal();
        if let Some(i) = fine_diagonal
            .iter()
            .position(|d| !(d.is_finite() && *d > 0.0))
        {
            return Err(EmdError::DegenerateOperator {
                domain: "multigrid",
                index: i,
                detail: format!("operator diagonal {} (isolated vertex?)", fine_diagonal[i]),
            });
        }
        let mut coarse: Vec<Coarse> = Vec::new();
        let mut fine_times_prolong = None;
        let mut guide_level = guide.clone();
        loop {
            let current = coarse.last().map_or(&operator, |c| &c.base);
            let n = current.n_rows();
            if n <= COARSEST {
                break;
            }
            let (aggregate, count) = aggregates(&guide_level);
            if count as f64 > MIN_SHRINK * n as f64 || count == 0 {
                break;
            }
            let prolong = energy_minimised(
                current,
                smoothed_prolongator(&guide_level, &aggregate, count, smoothing),
                energy_steps,
            );
            let restrict = prolong.transpose();
            guide_level =
                restrict.multiply_scaled(None, &guide_level.multiply_scaled(None, &prolong));
            let product = current.multiply_scaled(None, &prolong);
            let base = restrict.multiply_scaled(None, &product);
            if coarse.is_empty() {
                fine_times_prolong = Some(product);
            }
            coarse.push(Coarse {
                prolong,
                restrict,
                base,
            });
        }
        let coarsest = coarse.last().map_or(&operator, |c| &c.base).n_rows();
        if coarsest > MAX_DENSE_COARSEST {
            return Err(EmdError::SolverFailed {
                envelope: EnvelopeKind::Biharmonic,
                detail: format!(
                    "multigrid coarsening stalled at {coarsest} unknowns (the mesh graph has \
                     too few strong connections); use the direct solver"
                ),
            });
        }
        Ok(Self {
            fine: operator,
            fine_diagonal,
            fine_times_prolong,
            coarse,
        })
    }

    /// The finest level's operator (unconstrained).
    pub(crate) fn operator(&self) -> &Csr {
        &self.fine
    }

    /// Unknowns per level, finest first.
    pub fn level_sizes(&self) -> Vec<usize> {
        std::iter::once(self.fine.n_rows())
            .chain(self.coarse.iter().map(|c| c.base.n_rows()))
            .collect()
    }
}

/// Σ_j |a_ij| per row.
fn row_abs_sums(a: &Csr) -> Vec<f64> {
    (0..a.n_rows())
        .map(|i| a.row(i).1.iter().map(|v| v.abs()).sum())
        .collect()
}

/// Greedy aggregation of the strong-connection graph (see the module doc). Returns
/// each row's aggregate and the number of aggregates.
fn aggregates(a: &Csr) -> (Vec<u32>, usize) {
    const FREE: u32 = u32::MAX;
    let n = a.n_rows();
    let diagonal = &a.diagonal();
    let strong = |i: usize| {
        let (cs, vs) = a.row(i);
        let di = diagonal[i];
        cs.iter().zip(vs).filter_map(move |(&j, &v)| {
            let j = j as usize;
            (j != i && -v >= STRENGTH * (di * diagonal[j]).abs().sqrt()).then_some(j)
        })
    };
    let mut aggregate = vec![FREE; n];
    let mut count = 0u32;
    for i in 0..n {
        if aggregate[i] == FREE && strong(i).all(|j| aggregate[j] == FREE) {
            aggregate[i] = count;
            for j in strong(i) {
                aggregate[j] = count;
            }
            count += 1;
        }
    }
    let seeded = aggregate.clone();
    for (i, slot) in aggregate.iter_mut().enumerate() {
        if *slot == FREE
            && let Some(j) = strong(i).find(|&j| seeded[j] != FREE)
        {
            *slot = seeded[j];
        }
    }
    for i in 0..n {
        if aggregate[i] == FREE {
            aggregate[i] = count;
            for j in strong(i) {
                if aggregate[j] == FREE {
                    aggregate[j] = count;
                }
            }
            count += 1;
        }
    }
    (aggregate, count as usize)
}

/// P = (I − ω D⁻¹ A)^k P_tent for the aggregates (k = `smoothing`),
/// ω = 4/(3ρ), ρ = max_i Σ_j |a_ij| / a_ii.
fn smoothed_prolongator(a: &Csr, aggregate: &[u32], count: usize, smoothing: usize) -> Csr {
    let n = a.n_rows();
    let mut p = Csr {
        n_cols: count,
        offsets: (0..=n).collect(),
        cols: aggregate.to_vec(),
        vals: vec![1.0; n],
    };
    let diagonal = a.diagonal();
    let rho = gershgorin(&row_abs_sums(a), &diagonal);
    let omega = if rho > 0.0 { 4.0 / (3.0 * rho) } else { 0.0 };
    for _ in 0..smoothing {
        // The pattern of A·P contains P's (A has a stored diagonal).
        let mut smoothed = a.multiply_scaled(None, &p);
        for (i, &d) in diagonal.iter().enumerate() {
            // A row without a positive diagonal keeps its entries.
            let scale = if d > 0.0 { omega / d } else { 0.0 };
            for k in smoothed.offsets[i]..smoothed.offsets[i + 1] {
                let own = p.find(i, smoothed.cols[k]).map_or(0.0, |q| p.vals[q]);
                smoothed.vals[k] = own - scale * smoothed.vals[k];
            }
        }
        p = smoothed;
    }
    p
}

/// Lowers trace(Pᵀ A P) over P's pattern with P's row sums kept, by `steps` steps of
/// conjugate gradients in the Frobenius inner product, preconditioned by A's
/// diagonal (row scaling, which keeps zero row sums). The search space, matrices of
/// P's pattern with zero row sums, is reached by subtracting each row's mean.
fn energy_minimised(a: &Csr, mut p: Csr, steps: usize) -> Csr {
    if steps == 0 {
        return p;
    }
    let inverse_diagonal: Vec<f64> = a
        .diagonal()
        .iter()
        .map(|&d| if d > 0.0 { 1.0 / d } else { 0.0 })
        .collect();
    // P's values change below; its pattern, shared by every iterate, does not.
    let mut values = std::mem::take(&mut p.vals);
    let offsets = &p.offsets;
    let zero_row_sums = |x: &mut [f64]| {
        for row in offsets.windows(2) {
            let row = &mut x[row[0]..row[1]];
            let mean = row.iter().sum::<f64>() / row.len().max(1) as f64;
            row.iter_mut().for_each(|v| *v -= mean);
        }
    };
    let precondition = |r: &[f64]| -> Vec<f64> {
        let mut z = r.to_vec();
        for (i, &s) in inverse_diagonal.iter().enumerate() {
            z[offsets[i]..offsets[i + 1]]
                .iter_mut()
                .for_each(|v| *v *= s);
        }
        z
    };
    // r = −(A P) projected: the descent direction of ½ trace(Pᵀ A P).
    let mut r: Vec<f64> = a
        .multiply_on_pattern(&p, &values)
        .iter()
        .map(|v| -v)
        .collect();
    zero_row_sums(&mut r);
    let mut z = precondition(&r);
    let mut rz = dot(&r, &z);
    let mut direction = z.clone();
    for _ in 0..steps {
        let mut w = a.multiply_on_pattern(&p, &direction);
        zero_row_sums(&mut w);
        let curvature = dot(&direction, &w);
        if !(curvature > 0.0 && rz > 0.0) {
            break;
        }
        let alpha = rz / curvature;
        for (pv, dv) in values.iter_mut().zip(&direction) {
            *pv += alpha * dv;
        }
        for (rv, wv) in r.iter_mut().zip(&w) {
            *rv -= alpha * wv;
        }
        z = precondition(&r);
        let rz_next = dot(&r, &z);
        let beta = rz_next / rz;
        rz = rz_next;
        for (dv, zv) in direction.iter_mut().zip(&z) {
            *dv = zv + beta * *dv;
        }
    }
    p.vals = values;
    p
}

/// The per-fit part: penalised operators, smoother diagonals, the coarsest factor and
/// the cycle's work vectors. One per envelope engine.
pub struct ConstrainedCycle {
    /// The constrained fine vertices.
    constraints: ConstraintSet,
    /// Constrained Galerkin operators of levels 1.. (pattern of the base operators).
    ops: Vec<Csr>,
    /// Per level: the operator's diagonal (the smoother's preconditioner), the
    /// Gershgorin bound max_i Σ_j |a_ij| / a_ii on the spectrum of D⁻¹A, and the
    /// top of the interval the smoother damps (see [`Self::constrain`]).
    diagonal: Vec<Vec<f64>>,
    gershgorin: Vec<f64>,
    bound: Vec<f64>,
    /// Lower Cholesky factor of the coarsest operator (dense, row-major), with its size.
    coarsest: Vec<f64>,
    coarsest_n: usize,
    /// Per level: right-hand side, iterate, residual.
    b: Vec<Vec<f64>>,
    x: Vec<Vec<f64>>,
    r: Vec<Vec<f64>>,
    /// Per level: the smoother's search direction.
    d: Vec<Vec<f64>>,
}

impl ConstrainedCycle {
    /// Work space for `hierarchy` (no constraints yet: call [`Self::constrain`]).
    pub fn new(hierarchy: &Hierarchy) -> Self {
        let sizes = hierarchy.level_sizes();
        let zeros = |_: &usize| Vec::new();
        Self {
            constraints: ConstraintSet::new(sizes[0]),
            ops: Vec::new(),
            diagonal: sizes.iter().map(zeros).collect(),
            gershgorin: vec![0.0; sizes.len()],
            bound: vec![0.0; sizes.len()],
            d: sizes.iter().map(|&n| vec![0.0; n]).collect(),
            coarsest: Vec::new(),
            coarsest_n: 0,
            b: sizes.iter().map(|&n| vec![0.0; n]).collect(),
            x: sizes.iter().map(|&n| vec![0.0; n]).collect(),
            r: sizes.iter().map(|&n| vec![0.0; n]).collect(),
        }
    }

    /// The constrained fine vertices of the current levels.
    pub(crate) fn constraints(&self) -> &ConstraintSet {
        &self.constraints
    }

    /// Sets the constrained vertices (ascending ids) and rebuilds the coarse levels.
    ///
    /// Each level's smoother damps [ρ/[`CHEBYSHEV_RATIO`], ρ] with ρ = min(Gershgorin
    /// bound, [`SPECTRUM_SAFETY`] × a [`SPECTRUM_STEPS`]-step power estimate of
    /// λ_max(D⁻¹A)). Obtuse triangles make the Gershgorin bound loose (4.2× the
    /// estimate on igea's sphere), and a smoother tuned to a spectrum four times too
    /// wide barely touches the middle of the real one. An estimate can still fall
    /// short; `use_gershgorin_bounds` is the fallback that cannot.
    pub fn constrain(&mut self, hierarchy: &Hierarchy, vertices: &[u32]) -> Result<(), EmdError> {
        self.constraints.replace(vertices);
        let fine = &hierarchy.fine;
        let constrained = self.constraints.flags();
        let row_sums: Vec<f64> = (0..fine.n_rows())
            .into_par_iter()
            .with_min_len(CHUNK)
            .map(|i| {
                if constrained[i] {
                    return hierarchy.fine_diagonal[i];
                }
                let (cs, vs) = fine.row(i);
                cs.iter()
                    .zip(vs)
                    .filter(|(j, _)| !constrained[**j as usize])
                    .map(|(_, v)| v.abs())
                    .sum()
            })
            .collect();
        self.diagonal[0].clone_from(&hierarchy.fine_diagonal);
        self.gershgorin[0] = gershgorin(&row_sums, &self.diagonal[0]);
        self.ops.clear();
        for (level, coarse) in hierarchy.coarse.iter().enumerate() {
            let op = if level == 0 {
                self.constrained_level_one(hierarchy, coarse)
            } else {
                let finer = &self.ops[level - 1];
                coarse
                    .restrict
                    .multiply_scaled(None, &finer.multiply_scaled(None, &coarse.prolong))
            };
            self.diagonal[level + 1] = op.diagonal();
            self.gershgorin[level + 1] = gershgorin(&row_abs_sums(&op), &self.diagonal[level + 1]);
            self.ops.push(op);
        }
        self.bound.clone_from(&self.gershgorin);
        // The coarsest level is solved by its Cholesky factor, never smoothed.
        for level in 0..hierarchy.coarse.len() {
            let estimate = self.estimate_spectral_radius(hierarchy, level);
            if estimate > 0.0 {
                self.bound[level] = self.bound[level].min(SPECTRUM_SAFETY * estimate);
            }
        }
        self.factor_coarsest(hierarchy)
    }

    /// Makes every smoother use the Gershgorin bound: slower, but a fixed
    /// convergent smoother whatever the spectrum (the fallback when conjugate
    /// gradients break down with the estimated bounds).
    pub(crate) fn use_gershgorin_bounds(&mut self) -> bool {
        let changed = self.bound != self.gershgorin;
        self.bound.clone_from(&self.gershgorin);
        changed
    }

    /// Scales every smoother bound (tests: a bound that is too small).
    #[cfg(test)]
    pub(crate) fn scale_bounds(&mut self, factor: f64) {
        self.bound.iter_mut().for_each(|b| *b *= factor);
    }

    /// λ_max(D⁻¹A_ℓ) by [`SPECTRUM_STEPS`] power-iteration steps from a fixed
    /// quasi-random start (deterministic: the reductions use fixed chunks).
    fn estimate_spectral_radius(&mut self, hierarchy: &Hierarchy, level: usize) -> f64 {
        let mut x = std::mem::take(&mut self.x[level]);
        let mut y = std::mem::take(&mut self.r[level]);
        // The golden-ratio sequence: every eigenvector gets a share.
        x.par_iter_mut()
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(i, v)| *v = (i as f64 * 0.618_033_988_749_895).fract() - 0.5);
        let mut x_norm = dot(&x, &x).sqrt();
        let mut estimate = 0.0;
        for _ in 0..SPECTRUM_STEPS {
            self.apply(hierarchy, level, &x, &mut y);
            y.par_iter_mut()
                .zip(self.diagonal[level].par_iter())
                .with_min_len(CHUNK)
                .for_each(|(v, d)| *v /= d);
            let y_norm = dot(&y, &y).sqrt();
            if !(y_norm > 0.0 && y_norm.is_finite() && x_norm > 0.0) {
                break;
            }
            estimate = y_norm / x_norm;
            std::mem::swap(&mut x, &mut y);
            x_norm = y_norm;
        }
        self.x[level] = x;
        self.r[level] = y;
        estimate
    }

    /// Pᵀ A′ P for A′ = S A S + D_C diag(A) (S zeroes constrained entries, D_C keeps
    /// them): the base Pᵀ A P minus X + Xᵀ with X = Pᵀ D_C (A P), plus
    /// Σ_{c,c′ ∈ C} a_cc′ p_c p_c′ᵀ and Σ_c a_cc p_c p_cᵀ. Every term involves a
    /// constrained row, so the update costs O(|C|), and stays inside the base pattern.
    fn constrained_level_one(&self, hierarchy: &Hierarchy, coarse: &Coarse) -> Csr {
        let fine = &hierarchy.fine;
        let product = hierarchy
            .fine_times_prolong
            .as_ref()
            .expect("a coarse level implies its product");
        let mut op = coarse.base.clone();
        let mut add = |i: u32, j: u32, v: f64| {
            let k = op
                .find(i as usize, j)
                .expect("constrained updates lie inside the pattern of Pᵀ A P");
            op.vals[k] += v;
        };
        for &c in self.constraints.vertices() {
            let (p_cols, p_vals) = coarse.prolong.row(c as usize);
            let (ap_cols, ap_vals) = product.row(c as usize);
            for (&i, &p) in p_cols.iter().zip(p_vals) {
                for (&j, &q) in ap_cols.iter().zip(ap_vals) {
                    add(i, j, -p * q);
                    add(j, i, -p * q);
                }
            }
            let (a_cols, a_vals) = fine.row(c as usize);
            for (&d, &a) in a_cols.iter().zip(a_vals) {
                let a = if d == c {
                    a + hierarchy.fine_diagonal[c as usize]
                } else {
                    a
                };
                if !self.constraints.contains(d as usize) {
                    continue;
                }
                let (d_cols, d_vals) = coarse.prolong.row(d as usize);
                for (&i, &p) in p_cols.iter().zip(p_vals) {
                    for (&j, &q) in d_cols.iter().zip(d_vals) {
                        add(i, j, a * p * q);
                    }
                }
            }
        }
        op
    }

    /// Dense Cholesky of the coarsest operator (symmetrised from its lower triangle).
    fn factor_coarsest(&mut self, hierarchy: &Hierarchy) -> Result<(), EmdError> {
        let fine_only = self.ops.is_empty();
        let op = self.ops.last().unwrap_or(&hierarchy.fine);
        let n = op.n_rows();
        // Lower triangle of the level's operator (A′ itself when there is one level),
        // with `shift` added to the diagonal.
        let assemble = |shift: f64| {
            let mut a = vec![0.0; n * n];
            for i in 0..n {
                let (cs, vs) = op.row(i);
                for (&j, &v) in cs.iter().zip(vs) {
                    let j = j as usize;
                    let eliminated =
                        fine_only && (self.constraints.contains(i) || self.constraints.contains(j));
                    if j <= i && !eliminated {
                        a[i * n + j] += v;
                    }
                }
                if fine_only && self.constraints.contains(i) {
                    a[i * n + i] = hierarchy.fine_diagonal[i];
                }
                a[i * n + i] += shift;
            }
            a
        };
        let mut a = assemble(0.0);
        if !dense_cholesky(&mut a, n) {
            // Semi-definite in rounding (no constraint reached this level): shift.
            let scale = (0..n).map(|i| a[i * n + i].abs()).fold(0.0_f64, f64::max);
            let scale = op.diagonal().iter().fold(scale, |m, d| m.max(d.abs()));
            a = assemble(1e-10 * scale);
            if !dense_cholesky(&mut a, n) {
                return Err(EmdError::SolverFailed {
                    envelope: EnvelopeKind::Biharmonic,
                    detail: format!(
                        "the coarsest multigrid level ({n} unknowns) is not positive definite"
                    ),
                });
            }
        }
        self.coarsest = a;
        self.coarsest_n = n;
        Ok(())
    }

    /// y = A_ℓ x for level ℓ (level 0: A′ = S A S + D_C diag(A)).
    fn apply(&self, hierarchy: &Hierarchy, level: usize, x: &[f64], y: &mut [f64]) {
        self.apply_to(hierarchy, level, x, y, false);
    }

    /// [`Self::apply`], told whether x vanishes on the constrained vertices. Then
    /// S x = x, and the finest level's rows need no test of each column: the same
    /// sums (up to the sign of zero terms) at about three quarters of the time,
    /// since the test is a random access per entry. The V-cycle keeps its finest
    /// iterate zero there (see [`Self::cycle`]).
    fn apply_to(
        &self,
        hierarchy: &Hierarchy,
        level: usize,
        x: &[f64],
        y: &mut [f64],
        zero_on_constraints: bool,
    ) {
        if level == 0 {
            let fine = &hierarchy.fine;
            let constrained = self.constraints.flags();
            y.par_iter_mut()
                .enumerate()
                .with_min_len(CHUNK)
                .for_each(|(i, y)| {
                    if constrained[i] {
                        *y = hierarchy.fine_diagonal[i] * x[i];
                        return;
                    }
                    let (cs, vs) = fine.row(i);
                    let mut s = 0.0;
                    for (&j, &v) in cs.iter().zip(vs) {
                        if zero_on_constraints || !constrained[j as usize] {
                            s += v * x[j as usize];
                        }
                    }
                    *y = s;
                });
        } else {
            self.ops[level - 1].apply(x, y);
        }
    }

    /// One V-cycle from a zero guess on `level`: x[ℓ] ≈ A_ℓ⁻¹ b[ℓ], a fixed symmetric
    /// linear map of b. (A W-cycle, visiting each coarse level twice, saved 15% of
    /// the iterations on lion and cost as much time.)
    fn cycle(&mut self, hierarchy: &Hierarchy, level: usize) {
        let last = hierarchy.coarse.len();
        if level == last {
            self.x[last].copy_from_slice(&self.b[last]);
            dense_cholesky_solve(&self.coarsest, self.coarsest_n, &mut self.x[last]);
            return;
        }
        self.smooth(hierarchy, level, true);
        self.residual(hierarchy, level);
        let coarse = level + 1;
        hierarchy.coarse[level]
            .restrict
            .apply(&self.r[level], &mut self.b[coarse]);
        self.cycle(hierarchy, coarse);
        let (finer, coarser) = self.x.split_at_mut(coarse);
        hierarchy.coarse[level]
            .prolong
            .apply(&coarser[0], &mut self.r[level]);
        // On the finest level the correction's constrained entries are dropped: the
        // finest rows of constrained vertices are decoupled (A′ is diagonal there) and
        // the result is masked, so only the free entries matter, and keeping the
        // iterate zero on C lets every finest residual skip the column test.
        let constrained = (level == 0).then(|| self.constraints.flags());
        finer[level]
            .par_iter_mut()
            .zip(self.r[level].par_iter())
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(i, (x, c))| {
                *x = if constrained.is_some_and(|flags| flags[i]) {
                    0.0
                } else {
                    *x + c
                };
            });
        self.smooth(hierarchy, level, false);
    }

    /// r[ℓ] = b[ℓ] − A_ℓ x[ℓ].
    fn residual(&mut self, hierarchy: &Hierarchy, level: usize) {
        let mut r = std::mem::take(&mut self.r[level]);
        self.apply_to(hierarchy, level, &self.x[level], &mut r, true);
        r.par_iter_mut()
            .zip(self.b[level].par_iter())
            .with_min_len(CHUNK)
            .for_each(|(r, b)| *r = b - *r);
        self.r[level] = r;
    }

    /// [`SWEEPS`] steps of Chebyshev iteration with the diagonal preconditioner on
    /// level ℓ, on the interval [ρ/[`CHEBYSHEV_RATIO`], ρ] of D⁻¹A's spectrum (ρ the
    /// level's bound, see [`Self::constrain`]), starting from x = 0 when `from_zero` (Saad, "Iterative
    /// methods for sparse linear systems", 2nd ed., Algorithm 12.1). A fixed
    /// polynomial in D⁻¹A, so the cycle stays symmetric.
    fn smooth(&mut self, hierarchy: &Hierarchy, level: usize, from_zero: bool) {
        let upper = self.bound[level];
        let lower = upper / CHEBYSHEV_RATIO;
        let (theta, delta) = ((upper + lower) / 2.0, (upper - lower) / 2.0);
        let sigma = theta / delta;
        let mut rho = 1.0 / sigma;
        if from_zero {
            self.x[level].fill(0.0);
            self.r[level].copy_from_slice(&self.b[level]);
        } else {
            self.residual(hierarchy, level);
        }
        // d = keep·d + add·D⁻¹r; the first step is d = D⁻¹r/θ.
        let (mut keep, mut add) = (0.0, 1.0 / theta);
        for step in 0..SWEEPS {
            if step > 0 {
                self.residual(hierarchy, level);
                let next = 1.0 / (2.0 * sigma - rho);
                (keep, add) = (next * rho, 2.0 * next / delta);
                rho = next;
            }
            self.d[level]
                .par_iter_mut()
                .zip(
                    self.r[level]
                        .par_iter()
                        .zip(self.diagonal[level].par_iter()),
                )
                .with_min_len(CHUNK)
                .for_each(|(d, (r, a))| {
                    // The first step overwrites whatever d held.
                    *d = if step == 0 {
                        add * r / a
                    } else {
                        keep * *d + add * r / a
                    };
                });
            self.x[level]
                .par_iter_mut()
                .zip(self.d[level].par_iter())
                .with_min_len(CHUNK)
                .for_each(|(x, d)| *x += d);
        }
    }

    /// x_F ≈ (Q_FF)⁻¹ b_F by one V-cycle (a fixed SPD linear map of b_F); the
    /// constrained entries of b are ignored and those of x are zero.
    pub fn solve(&mut self, hierarchy: &Hierarchy, b: &[f64], x: &mut [f64]) {
        let constrained = self.constraints.flags();
        self.b[0]
            .par_iter_mut()
            .zip(b.par_iter().zip(constrained.par_iter()))
            .with_min_len(CHUNK)
            .for_each(|(own, (&b, &c))| *own = if c { 0.0 } else { b });
        self.cycle(hierarchy, 0);
        x.copy_from_slice(&self.x[0]);
    }
}

/// max_i Σ_j |a_ij| / a_ii over rows with a positive diagonal: a bound on the
/// spectrum of D⁻¹A (Gershgorin).
fn gershgorin(row_sums: &[f64], diagonal: &[f64]) -> f64 {
    row_sums
        .iter()
        .zip(diagonal)
        .filter(|(_, d)| **d > 0.0)
        .map(|(s, d)| s / d)
        .fold(0.0_f64, f64::max)
}

/// In-place lower Cholesky of a dense row-major n×n matrix (lower triangle read).
/// Returns false when a pivot is not positive.
fn dense_cholesky(a: &mut [f64], n: usize) -> bool {
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= a[j * n + k] * a[j * n + k];
        }
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        let d = d.sqrt();
        a[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= a[i * n + k] * a[j * n + k];
            }
            a[i * n + j] = s / d;
        }
    }
    true
}

/// Solves (G Gᵀ) x = b in place with the factor of [`dense_cholesky`].
fn dense_cholesky_solve(g: &[f64], n: usize, x: &mut [f64]) {
    for i in 0..n {
        let mut s = x[i];
        for k in 0..i {
            s -= g[i * n + k] * x[k];
        }
        x[i] = s / g[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = x[i];
        for k in i + 1..n {
            s -= g[k * n + i] * x[k];
        }
        x[i] = s / g[i * n + i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::envelope::biharmonic::BiharmonicSystem;
    use crate::envelope::iterative::positive_weight_guide;
    use crate::envelope::iterative::tests::bumpy;
    use crate::options::LaplacianKind;

    /// trace(Pᵀ A P): P vanishes off its pattern, so the pattern's entries suffice.
    fn energy(a: &Csr, p: &Csr) -> f64 {
        dot(&p.vals, &a.multiply_on_pattern(p, &p.vals))
    }

    fn row_sums(p: &Csr) -> Vec<f64> {
        (0..p.n_rows()).map(|i| p.row(i).1.iter().sum()).collect()
    }

    #[test]
    fn energy_minimisation_lowers_q_energy_and_keeps_pattern_and_constants() {
        let (positions, triangles, _) = bumpy(4);
        let system =
            BiharmonicSystem::new(&positions, &triangles, LaplacianKind::Cotangent, "test")
                .unwrap();
        let guide = positive_weight_guide(&system.laplacian);
        let (aggregate, count) = aggregates(&guide);
        let smoothed = smoothed_prolongator(&guide, &aggregate, count, PROLONGATOR_SMOOTHING);
        let minimised = energy_minimised(&system.q, smoothed.clone(), ENERGY_STEPS);

        assert_eq!(
            (&minimised.offsets, &minimised.cols),
            (&smoothed.offsets, &smoothed.cols)
        );
        let (before, after) = (energy(&system.q, &smoothed), energy(&system.q, &minimised));
        assert!(after < 0.9 * before, "energy {before} -> {after}");
        for (i, (s, m)) in row_sums(&smoothed)
            .iter()
            .zip(row_sums(&minimised))
            .enumerate()
        {
            assert!(
                (s - 1.0).abs() < 1e-12 && (m - 1.0).abs() < 1e-12,
                "row {i}: {s}, {m}"
            );
        }
        assert_eq!(energy_minimised(&system.q, smoothed.clone(), 0), smoothed);
    }
}
