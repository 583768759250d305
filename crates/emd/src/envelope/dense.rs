//! Dense kernel interpolation: ordinary Kriging (linear variogram, great-circle
//! distance) and the cubic polyharmonic spline (r³ in chord distance, linear drift).
//!
//! Both solve the saddle-point system [Φ P; Pᵀ 0][w; c] = [z; 0] with Φ_ij = φ(p_i, p_j)
//! and drift basis P (constant for Kriging, 1, x, y, z for the spline), then evaluate
//! e(q) = Σ_i w_i φ(q, p_i) + Σ_k c_k P_k(q) at every vertex. They differ only in φ and
//! P, so one generic engine serves both ([`Kernel`]).
//!
//! Conventions:
//! * Points are the sphere positions normalised to unit length.
//! * The system is factored with faer's partial-pivoting LU (the zero block rules out
//!   an unpivoted LDLᵀ) with a fixed task count, so results do not depend on the pool.
//! * Kriging is singular whenever the extrema contain two antipodal pairs (a, −a),
//!   (b, −b): acos(a·q) + acos(−a·q) = π for every q, so Φ(e_a + e_−a − e_b − e_−b) is
//!   constant and annihilated together with the drift. Such pairs are detected up front;
//!   any other near-singularity shows up as a tiny pivot or a failed interpolation check
//!   after evaluation. Either way a nugget λ·scale is added to the diagonal of Φ and
//!   the fit is flagged; values stay finite (λ grows ×1000 up to three times).
//! * The spline's linear drift needs four non-coplanar extrema; with fewer, or when
//!   that system is singular, the constant drift is used instead (not flagged: the
//!   interpolation stays exact).
//! * Evaluation is V·n kernel values per fit, the cost of the paper-faithful runs.
//!   Consecutive sifts share most extrema, so the kernel column φ(·, p_j) of each
//!   centre is cached over all vertices ([`columns`]: least recently used, up to
//!   32 MiB of earlier fits' columns and 256 MiB in all per engine) and only new
//!   centres are computed; the envelope is then a weighted sum of columns in centre
//!   order (more centres than fit fall back to direct evaluation). Either way the
//!   result depends only on the data, not on the pool.
//! * Φ and the evaluation use the same φ values: Φ_ij is read from the cached column
//!   of p_j at p_i (or computed by the same code with the same argument order), so the
//!   interpolation error at the extrema is only the solve's rounding.

mod columns;

use std::sync::Arc;

use empiq_mesh::Vec3;
use faer::Par;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{MatMut, MatRef};
use pulp::{Arch, Simd, WithSimd};
use rayon::prelude::*;
use std::marker::PhantomData;

use self::columns::{ColumnCache, EVAL_CHUNK, FillColumn, PointsSoa};
use super::{Envelope, EnvelopeFit};
use crate::error::EmdError;
use crate::numeric::acos_fast;
use crate::options::EnvelopeKind;

/// A radial kernel φ and its polynomial drift, for [`DenseEnvelope`].
pub trait Kernel: Send + Sync + Copy + Default + 'static {
    /// Envelope name.
    const KIND: EnvelopeKind;
    /// Number of drift terms: 1 (constant) or 4 (1, x, y, z).
    const DRIFT: usize;
    /// Size of the largest kernel value on the unit sphere, to scale the nugget.
    const SCALE: f64;
    /// Whether antipodal pairs make the system singular (true for great-circle
    /// distance), so they are counted before factoring.
    const ANTIPODAL_SINGULAR: bool;
    /// φ(q, p) for unit vectors q and p.
    fn phi(q: [f64; 3], p: [f64; 3]) -> f64;
}

/// Linear variogram in great-circle distance: φ(q, p) = acos(q·p).
#[derive(Debug, Clone, Copy, Default)]
pub struct GreatCircleKernel;

impl Kernel for GreatCircleKernel {
    const KIND: EnvelopeKind = EnvelopeKind::KrigingLinear;
    const DRIFT: usize = 1;
    const SCALE: f64 = std::f64::consts::PI;
    const ANTIPODAL_SINGULAR: bool = true;
    #[inline(always)]
    fn phi(q: [f64; 3], p: [f64; 3]) -> f64 {
        acos_fast(q[0] * p[0] + q[1] * p[1] + q[2] * p[2])
    }
}

/// Cubic polyharmonic spline in chord distance: φ(q, p) = |q − p|³.
#[derive(Debug, Clone, Copy, Default)]
pub struct CubicChordKernel;

impl Kernel for CubicChordKernel {
    const KIND: EnvelopeKind = EnvelopeKind::RbfCubic;
    const DRIFT: usize = 4;
    const SCALE: f64 = 8.0;
    const ANTIPODAL_SINGULAR: bool = false;
    #[inline(always)]
    fn phi(q: [f64; 3], p: [f64; 3]) -> f64 {
        let (dx, dy, dz) = (q[0] - p[0], q[1] - p[1], q[2] - p[2]);
        let r = (dx * dx + dy * dy + dz * dz).sqrt();
        r * r * r
    }
}

/// The paper's envelope: ordinary Kriging, linear variogram, great-circle distance.
pub type KrigingLinear = DenseEnvelope<GreatCircleKernel>;
/// The smooth C² envelope: r³ in chord distance with linear drift.
pub type RbfCubic = DenseEnvelope<CubicChordKernel>;

/// Relative nugget: λ = NUGGET · K::SCALE on the diagonal of Φ.
const NUGGET: f64 = 1e-9;
/// Pivots smaller than this times the largest pivot mark the system singular.
const PIVOT_RATIO: f64 = 1e-13;
/// Interpolation error (relative to max|z|, at least 1) above which an unregularised
/// fit is redone with a nugget.
const INTERPOLATION_TOLERANCE: f64 = 1e-8;
/// Memory for cached kernel columns per engine (V values per centre); more centres
/// than fit are evaluated directly.
const COLUMN_CACHE_BYTES: usize = 256 << 20;
/// Of which columns of earlier fits' centres (that may come back) may keep.
const RETAINED_COLUMN_BYTES: usize = 32 << 20;
/// Dense systems smaller than this are factored sequentially.
const SEQUENTIAL_BELOW: usize = 768;
/// Tolerance on |p + q|∞ for two unit vectors to count as antipodal.
const ANTIPODAL_TOLERANCE: f64 = 1e-10;

/// Dense kernel interpolation engine, generic over the kernel.
pub struct DenseEnvelope<K: Kernel> {
    points: Arc<[[f64; 3]]>,
    points_soa: PointsSoa,
    max_extrema: usize,
    /// faer tasks per factorisation.
    tasks: usize,
    par: Par,
    matrix: Vec<f64>,
    solution: Vec<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    centres: Vec<[f64; 3]>,
    soa: PointsSoa,
    columns: ColumnCache,
    /// Cache slot of each centre's column, when they fit.
    slots: Vec<u32>,
    /// (nugget bits, drift) and centres of the system whose LU factors `matrix` holds.
    factored: Option<(u64, usize)>,
    factored_vertices: Vec<u32>,
    drift: usize,
    _kernel: K,
}

impl<K: Kernel> DenseEnvelope<K> {
    /// An engine over the given unit sphere positions (normalised again here), refusing
    /// more than `max_extrema` extrema, factoring with `solver_tasks` faer tasks.
    pub fn new(sphere: &[Vec3], max_extrema: usize, solver_tasks: usize) -> Self {
        let points: Vec<[f64; 3]> = sphere
            .iter()
            .map(|p| {
                let u = p / p.norm();
                [u.x, u.y, u.z]
            })
            .collect();
        Self::from_points(points.into(), max_extrema, solver_tasks)
    }

    /// Same as [`DenseEnvelope::new`] from already normalised points shared with other engines.
    pub(crate) fn from_points(
        points: Arc<[[f64; 3]]>,
        max_extrema: usize,
        solver_tasks: usize,
    ) -> Self {
        Self {
            points_soa: PointsSoa::new(&points),
            points,
            max_extrema,
            tasks: solver_tasks,
            par: par_of(solver_tasks),
            matrix: Vec::new(),
            solution: Vec::new(),
            perm: Vec::new(),
            perm_inv: Vec::new(),
            centres: Vec::new(),
            soa: PointsSoa::default(),
            columns: ColumnCache::default(),
            slots: Vec::new(),
            factored: None,
            factored_vertices: Vec::new(),
            drift: K::DRIFT,
            _kernel: K::default(),
        }
    }

    /// Fills the (n + d)² column-major saddle-point matrix with `nugget` on Φ's diagonal.
    fn assemble(&mut self, nugget: f64) {
        let n = self.centres.len();
        let m = n + self.drift;
        self.matrix.clear();
        self.matrix.resize(m * m, 0.0);
        let (centres, soa) = (&self.centres, &self.soa);
        self.matrix
            .par_chunks_mut(m)
            .enumerate()
            .for_each(|(j, col)| {
                if j < n {
                    let pj = centres[j];
                    Arch::new().dispatch(FillColumn::<K> {
                        points: soa,
                        centre: pj,
                        out: &mut col[..n],
                        _kernel: PhantomData,
                    });
                    col[j] += nugget;
                    drift_into(&pj, &mut col[n..]);
                } else {
                    let k = j - n;
                    for (i, pi) in centres.iter().enumerate() {
                        col[i] = drift_term(pi, k);
                    }
                }
            });
    }

    /// Solves for `values` at `vertices` with the given nugget, reusing the LU factors
    /// of the previous fit when its system was the same (same centres, nugget and
    /// drift: later sifts often keep every extremum); returns false when a pivot is
    /// (relatively) tiny or the solution is not finite.
    fn factor_and_solve(&mut self, vertices: &[u32], values: &[f64], nugget: f64) -> bool {
        let key = (nugget.to_bits(), self.drift);
        if self.factored != Some(key) || self.factored_vertices != vertices {
            self.factored = None;
            self.assemble(nugget);
            if !lu_factor(
                &mut self.matrix,
                &mut self.perm,
                &mut self.perm_inv,
                self.par,
            ) {
                return false;
            }
            self.factored = Some(key);
            self.factored_vertices.clear();
            self.factored_vertices.extend_from_slice(vertices);
        }
        let m = values.len() + self.drift;
        self.solution.clear();
        self.solution.extend_from_slice(values);
        self.solution.resize(m, 0.0);
        lu_solve_factored(
            &self.matrix,
            &mut self.solution,
            &self.perm,
            &self.perm_inv,
            self.par,
        )
    }

    /// e(q) = Σ w_i φ(q, p_i) + drift at every vertex: from cached kernel columns
    /// when `cached`, else directly.
    fn evaluate(&self, out: &mut [f64], cached: bool) {
        let n = self.centres.len();
        let (weights, drift) = self.solution.split_at(n);
        let points = &self.points;
        if cached {
            let (columns, slots, v) = (&self.columns, &self.slots, points.len());
            out.par_chunks_mut(EVAL_CHUNK)
                .enumerate()
                .for_each(|(c, chunk)| {
                    let first = c * EVAL_CHUNK;
                    let mut acc = [0.0_f64; EVAL_CHUNK];
                    let acc = &mut acc[..chunk.len()];
                    columns.weighted_sum(v, first, slots, weights, acc);
                    for (k, (o, a)) in chunk.iter_mut().zip(acc.iter()).enumerate() {
                        *o = a + drift_value(&points[first + k], drift);
                    }
                });
            return;
        }
        let centres = &self.soa;
        out.par_chunks_mut(EVAL_CHUNK)
            .enumerate()
            .for_each(|(c, chunk)| {
                Arch::new().dispatch(DirectChunk::<K> {
                    points: &points[c * EVAL_CHUNK..][..chunk.len()],
                    centres,
                    weights,
                    drift,
                    out: chunk,
                    _kernel: PhantomData,
                });
            });
    }
}

/// One evaluation chunk computed directly: e(q) = Σ w_i φ(q, p_i) + drift.
struct DirectChunk<'a, K> {
    points: &'a [[f64; 3]],
    centres: &'a PointsSoa,
    weights: &'a [f64],
    drift: &'a [f64],
    out: &'a mut [f64],
    _kernel: PhantomData<K>,
}

impl<K: Kernel> WithSimd for DirectChunk<'_, K> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) {
        for (o, q) in self.out.iter_mut().zip(self.points) {
            *o = kernel_sum::<K>(*q, self.centres, self.weights) + drift_value(q, self.drift);
        }
    }
}

/// Σ_i w_i φ(q, p_i) with eight independent accumulators (so the loop vectorises) added
/// in a fixed order.
#[inline(always)]
fn kernel_sum<K: Kernel>(q: [f64; 3], c: &PointsSoa, weights: &[f64]) -> f64 {
    const LANES: usize = 8;
    let mut acc = [0.0_f64; LANES];
    let n = weights.len();
    let split = n / LANES * LANES;
    let (xs, ys, zs) = (&c.x[..n], &c.y[..n], &c.z[..n]);
    for base in (0..split).step_by(LANES) {
        let (x8, y8, z8, w8) = (
            &xs[base..base + LANES],
            &ys[base..base + LANES],
            &zs[base..base + LANES],
            &weights[base..base + LANES],
        );
        for l in 0..LANES {
            acc[l] += w8[l] * K::phi(q, [x8[l], y8[l], z8[l]]);
        }
    }
    let mut tail = 0.0;
    for j in split..n {
        tail += weights[j] * K::phi(q, [xs[j], ys[j], zs[j]]);
    }
    ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7])) + tail
}

/// Drift basis: k = 0 → 1, k = 1..3 → x, y, z.
#[inline(always)]
fn drift_term(p: &[f64; 3], k: usize) -> f64 {
    if k == 0 { 1.0 } else { p[k - 1] }
}

fn drift_into(p: &[f64; 3], out: &mut [f64]) {
    for (k, o) in out.iter_mut().enumerate() {
        *o = drift_term(p, k);
    }
}

#[inline(always)]
fn drift_value(q: &[f64; 3], coefficients: &[f64]) -> f64 {
    coefficients
        .iter()
        .enumerate()
        .map(|(k, c)| c * drift_term(q, k))
        .sum()
}

/// Solves the m × m column-major system in `matrix` (overwritten by its LU factors)
/// for `rhs` (length m, overwritten by the solution) with partial pivoting. Returns
/// false when a pivot is below `PIVOT_RATIO` times the largest one or the solution is
/// not finite.
pub(crate) fn lu_solve(
    matrix: &mut [f64],
    rhs: &mut [f64],
    perm: &mut Vec<usize>,
    perm_inv: &mut Vec<usize>,
    par: Par,
) -> bool {
    debug_assert_eq!(matrix.len(), rhs.len() * rhs.len());
    lu_factor(matrix, perm, perm_inv, par) && lu_solve_factored(matrix, rhs, perm, perm_inv, par)
}

/// Splitting small factorisations across tasks costs more than it saves; the choice
/// depends only on m, so results stay independent of the pool size.
fn par_for(m: usize, par: Par) -> Par {
    if m < SEQUENTIAL_BELOW { Par::Seq } else { par }
}

/// Overwrites the m × m column-major `matrix` by its partial-pivoting LU factors and
/// the row permutation; false when a pivot is below `PIVOT_RATIO` times the largest.
fn lu_factor(
    matrix: &mut [f64],
    perm: &mut Vec<usize>,
    perm_inv: &mut Vec<usize>,
    par: Par,
) -> bool {
    let m = matrix.len().isqrt();
    debug_assert_eq!(matrix.len(), m * m);
    let par = par_for(m, par);
    perm.resize(m, 0);
    perm_inv.resize(m, 0);
    let mut a = MatMut::from_column_major_slice_mut(matrix, m, m);
    let mut mem = MemBuffer::new(factor::lu_in_place_scratch::<usize, f64>(
        m,
        m,
        par,
        Default::default(),
    ));
    factor::lu_in_place(
        a.as_mut(),
        perm,
        perm_inv,
        par,
        MemStack::new(&mut mem),
        Default::default(),
    );
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for k in 0..m {
        let d = a[(k, k)].abs();
        lo = lo.min(d);
        hi = hi.max(d);
    }
    !(lo.is_nan() || lo <= PIVOT_RATIO * hi)
}

/// Solves with the factors of [`lu_factor`] in place of `rhs`; false when the solution
/// is not finite.
fn lu_solve_factored(
    lu: &[f64],
    rhs: &mut [f64],
    perm: &[usize],
    perm_inv: &[usize],
    par: Par,
) -> bool {
    let m = rhs.len();
    let par = par_for(m, par);
    let lu = MatRef::from_column_major_slice(lu, m, m);
    let p = PermRef::new_checked(perm, perm_inv, m);
    let mut mem = MemBuffer::new(solve::solve_in_place_scratch::<usize, f64>(m, 1, par));
    let x = MatMut::from_column_major_slice_mut(rhs, m, 1);
    solve::solve_in_place(lu, lu, p, x, par, MemStack::new(&mut mem));
    rhs.iter().all(|x| x.is_finite())
}

/// faer parallelism for a task count (1 = sequential).
pub(crate) fn par_of(tasks: usize) -> Par {
    if tasks <= 1 {
        Par::Seq
    } else {
        Par::rayon(tasks)
    }
}

/// Number of pairs (i < j) with |p_i + p_j|∞ ≤ tolerance, in O(n log n): points sorted
/// by x, each looks for partners with x within the tolerance of −x.
pub(crate) fn antipodal_pairs(points: &[[f64; 3]]) -> usize {
    let mut order: Vec<u32> = (0..points.len() as u32).collect();
    order.sort_by(|&a, &b| points[a as usize][0].total_cmp(&points[b as usize][0]));
    let xs: Vec<f64> = order.iter().map(|&i| points[i as usize][0]).collect();
    let mut pairs = 0;
    for (rank, &i) in order.iter().enumerate() {
        let p = points[i as usize];
        let lo = xs.partition_point(|&x| x < -p[0] - ANTIPODAL_TOLERANCE);
        for (r, &j) in order.iter().enumerate().skip(lo) {
            if xs[r] > -p[0] + ANTIPODAL_TOLERANCE {
                break;
            }
            let q = points[j as usize];
            if r > rank && (0..3).all(|k| (p[k] + q[k]).abs() <= ANTIPODAL_TOLERANCE) {
                pairs += 1;
            }
        }
    }
    pairs
}

impl<K: Kernel> Envelope for DenseEnvelope<K> {
    fn kind(&self) -> EnvelopeKind {
        K::KIND
    }

    fn fresh(&self) -> Option<Box<dyn Envelope>> {
        Some(Box::new(Self::from_points(
            self.points.clone(),
            self.max_extrema,
            self.tasks,
        )))
    }

    fn fit(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<EnvelopeFit, EmdError> {
        debug_assert_eq!(vertices.len(), values.len());
        debug_assert_eq!(out.len(), self.points.len());
        if vertices.len() > self.max_extrema {
            return Err(EmdError::TooManyExtrema {
                envelope: K::KIND,
                count: vertices.len(),
                limit: self.max_extrema,
            });
        }
        self.centres.clear();
        self.centres
            .extend(vertices.iter().map(|&v| self.points[v as usize]));
        self.soa.assign(&self.centres);
        let scale = values.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        let mut nugget = 0.0;
        if K::ANTIPODAL_SINGULAR && antipodal_pairs(&self.centres) >= 2 {
            nugget = NUGGET * K::SCALE;
        }
        // Linear drift needs four non-coplanar points; fewer (or coplanar) extrema fall
        // back to a constant drift before any nugget is tried.
        self.drift = if vertices.len() >= 4 { K::DRIFT } else { 1 };
        let v = self.points.len();
        let cached = self.columns.prepare::<K>(
            &self.points_soa,
            vertices,
            RETAINED_COLUMN_BYTES / (8 * v.max(1)),
            COLUMN_CACHE_BYTES / (8 * v.max(1)),
            &mut self.slots,
        );
        for _attempt in 0..6 {
            if self.factor_and_solve(vertices, values, nugget) {
                self.evaluate(out, cached);
                let error = vertices
                    .iter()
                    .zip(values)
                    .fold(0.0_f64, |m, (&v, z)| m.max((out[v as usize] - z).abs()));
                if error.is_finite() && (nugget > 0.0 || error <= INTERPOLATION_TOLERANCE * scale) {
                    return Ok(EnvelopeFit {
                        regularised: nugget > 0.0,
                        nugget,
                        max_interpolation_error: error,
                    });
                }
            }
            if self.drift > 1 {
                self.drift = 1;
            } else {
                nugget = if nugget == 0.0 {
                    NUGGET * K::SCALE
                } else {
                    nugget * 1e3
                };
            }
        }
        Err(EmdError::SolverFailed {
            envelope: K::KIND,
            detail: format!(
                "{} extrema: the system stayed singular with a nugget of {nugget:e}",
                vertices.len()
            ),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn antipodal_pairs_are_counted_once() {
        let pts = [
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        assert_eq!(antipodal_pairs(&pts), 2);
        assert_eq!(antipodal_pairs(&pts[..3]), 1);
        assert_eq!(antipodal_pairs(&[[0.6, 0.8, 0.0], [-0.6, -0.8, 1e-9]]), 0);
    }

    /// An engine that reuses its LU factors and cached columns (same centres, new
    /// values; then a partly new centre set) gives the same bits as fresh engines.
    #[test]
    fn refits_match_fresh_engines_bit_for_bit() {
        let sphere: Vec<Vec3> = (0..400)
            .map(|i| {
                let t = i as f64 * 2.399_963;
                let z = 1.0 - 2.0 * (i as f64 + 0.5) / 400.0;
                let r = (1.0 - z * z).sqrt();
                Vec3::new(r * t.cos(), r * t.sin(), z)
            })
            .collect();
        let first: Vec<u32> = (0..400).step_by(9).collect();
        // Half of the first centres and some new ones.
        let mut second: Vec<u32> = (0..200).step_by(9).chain((4..400).step_by(18)).collect();
        second.sort_unstable();
        let values =
            |vs: &[u32], k: f64| -> Vec<f64> { vs.iter().map(|&v| (v as f64 * k).sin()).collect() };
        let mut reused = KrigingLinear::new(&sphere, 1000, 1);
        let mut out = vec![0.0; sphere.len()];
        for (vertices, k) in [
            (&first, 0.1),
            (&first, 0.37),
            (&second, 0.37),
            (&first, 0.5),
        ] {
            let z = values(vertices, k);
            let fit = reused.fit(vertices, &z, &mut out).unwrap();
            let mut fresh_out = vec![0.0; sphere.len()];
            let fresh = KrigingLinear::new(&sphere, 1000, 1)
                .fit(vertices, &z, &mut fresh_out)
                .unwrap();
            assert_eq!(fit, fresh);
            assert!(fit.max_interpolation_error < 1e-9);
            assert!(
                out.iter()
                    .zip(&fresh_out)
                    .all(|(a, b)| a.to_bits() == b.to_bits())
            );
        }
    }
}
