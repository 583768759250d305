//! Few-constraint biharmonic envelopes from cached Green's functions, shared by the
//! direct and the iterative engine.
//!
//! Why: the coarse IMFs interpolate a handful of extrema, and there a constrained
//! solve is at its slowest (the direct engine refactors; conjugate gradients need
//! hundreds of iterations, since few point constraints barely pin a fourth-order
//! operator). The interpolant of k values is a combination of k functions that
//! depend on the constrained vertices only, not on the values or on each other, so
//! a sift whose extrema barely moved reuses almost all of them.
//!
//! The method: the minimiser of fᵀQf subject to f = z at v_1..v_k satisfies
//! Q f = Σ_j μ_j e_{v_j} with Σ_j μ_j = 0 (Q's kernel is the constants). Let g_j be any
//! solution of Q g_j = e_{v_j} − e_0 (vertex 0 as the fixed counterweight; g_j is
//! defined up to a constant). Then f = c + Σ_j μ_j g_j, and interpolation gives the
//! (k+1)² saddle system [G 1; 1ᵀ 0][μ; c] = [z; 0] with G_ij = g_j(v_i), solved by
//! a dense LU. Each engine supplies the columns g_j its own way.

use faer::Par;
use rayon::prelude::*;

use super::check_range;
use super::dense::lu_solve;
use crate::error::EmdError;
use crate::numeric::CHUNK;

/// Memory the column cache of one engine may use (k·V·8 bytes); lowers the limit on
/// very large meshes (32 columns at a million vertices).
const GREEN_CACHE_BYTES: usize = 256 << 20;

/// The largest constraint count (at most `wanted`) whose columns fit the cache on
/// `n` vertices.
pub(crate) fn column_limit(wanted: usize, n: usize) -> usize {
    wanted.min((GREEN_CACHE_BYTES / (8 * n.max(1))).max(1))
}

/// The columns of the previous fit and the saddle system's work space.
#[derive(Debug, Default)]
pub(crate) struct GreenCache {
    /// The vertex of each cached column, in storage order (the data's history: kept
    /// columns first, in their previous order, then the new ones in vertex order).
    ids: Vec<u32>,
    /// The cached g_j, column-major, V values each.
    columns: Vec<f64>,
    saddle: Vec<f64>,
    saddle_rhs: Vec<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
}

impl GreenCache {
    /// Interpolates `values` at `vertices` (ascending) into `out` (length V), reusing
    /// cached columns. `solve_missing(vertices, block)`, called only when a column is
    /// missing, must write g_v for each vertex v of its list into the matching V-long column of `block` (column-major,
    /// zero on entry). Afterwards the cache holds exactly this fit's columns; they are
    /// rearranged in place, so a fit never holds more than the larger of the old and
    /// the new column sets.
    ///
    /// Fails, and leaves `out` unspecified, when a column cannot be solved, the
    /// saddle system is singular or the envelope fails [`check_range`] (a badly
    /// graded mesh): the engine then takes its constrained solve. Returns the number
    /// of columns solved.
    pub(crate) fn fit(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
        solve_missing: impl FnOnce(&[u32], &mut [f64]) -> Result<(), EmdError>,
    ) -> Result<usize, EmdError> {
        let n = out.len();
        let k = vertices.len();
        // Keep the cached columns still constrained, compacted to the front.
        let mut kept = 0;
        for c in 0..self.ids.len() {
            if vertices.binary_search(&self.ids[c]).is_ok() {
                self.columns.copy_within(c * n..(c + 1) * n, kept * n);
                self.ids[kept] = self.ids[c];
                kept += 1;
            }
        }
        self.ids.truncate(kept);
        let missing: Vec<u32> = vertices
            .iter()
            .copied()
            .filter(|v| !self.ids[..kept].contains(v))
            .collect();
        self.columns.truncate(kept * n);
        self.columns.resize(k * n, 0.0);
        if !missing.is_empty()
            && let Err(e) = solve_missing(&missing, &mut self.columns[kept * n..])
        {
            self.columns.truncate(kept * n);
            return Err(e);
        }
        self.ids.extend_from_slice(&missing);
        // Saddle system [G 1; 1ᵀ 0][μ; c] = [z; 0]: row i is constraint v_i, column j
        // is the stored column g_j.
        let m = k + 1;
        self.saddle.clear();
        self.saddle.resize(m * m, 0.0);
        for j in 0..k {
            for (i, &vi) in vertices.iter().enumerate() {
                self.saddle[j * m + i] = self.columns[j * n + vi as usize];
            }
            self.saddle[j * m + k] = 1.0;
            self.saddle[k * m + j] = 1.0;
        }
        self.saddle_rhs.clear();
        self.saddle_rhs.extend_from_slice(values);
        self.saddle_rhs.push(0.0);
        if !lu_solve(
            &mut self.saddle,
            &mut self.saddle_rhs,
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
        ) {
            return Err(EmdError::SolverFailed {
                envelope: "biharmonic",
                detail: format!("singular {m}x{m} Green's-function system"),
            });
        }
        let (mu, c) = (&self.saddle_rhs[..k], self.saddle_rhs[k]);
        let cols = &self.columns;
        out.par_iter_mut()
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(i, o)| {
                let mut s = c;
                for (j, &w) in mu.iter().enumerate() {
                    s += w * cols[j * n + i];
                }
                *o = s;
            });
        check_range(out, values)?;
        for (&j, &z) in vertices.iter().zip(values) {
            out[j as usize] = z;
        }
        Ok(missing.len())
    }
}
