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
//! a dense LU. Each engine supplies its cached columns, G and the combination its
//! own way: the direct one caches g_j itself and reads G off it; the iterative one
//! caches a half-way vector from which G is a Gram matrix and the combination one
//! more solve (`crate::envelope::iterative`).

use faer::Par;
use rayon::prelude::*;

use crate::envelope::check_range;
use crate::envelope::dense::lu_solve;
use crate::error::EmdError;
use crate::numeric::CHUNK;
use crate::options::EnvelopeKind;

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
    /// The cached columns, column-major, V values each.
    columns: Vec<f64>,
    saddle: Vec<f64>,
    saddle_rhs: Vec<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
}

impl GreenCache {
    /// Makes the cache hold exactly the columns of `vertices` (ascending) on `n`
    /// vertices, in place: kept columns move to the front, so a fit never holds more
    /// than the larger of the old and the new column sets. `solve_missing(vertices,
    /// block)`, called only when a column is missing, must write the column of each
    /// vertex of its list into the matching V-long column of `block` (column-major,
    /// zero on entry). Returns the number of columns solved.
    pub(crate) fn update(
        &mut self,
        n: usize,
        vertices: &[u32],
        solve_missing: impl FnOnce(&[u32], &mut [f64]) -> Result<(), EmdError>,
    ) -> Result<usize, EmdError> {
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
            .filter(|v| !self.ids.contains(v))
            .collect();
        self.columns.truncate(kept * n);
        self.columns.resize(vertices.len() * n, 0.0);
        if !missing.is_empty()
            && let Err(e) = solve_missing(&missing, &mut self.columns[kept * n..])
        {
            self.columns.truncate(kept * n);
            return Err(e);
        }
        self.ids.extend_from_slice(&missing);
        Ok(missing.len())
    }

    /// Forgets every column, keeping the storage: the next update solves all of
    /// its columns, as in a new cache.
    pub(crate) fn clear(&mut self) {
        self.ids.clear();
        self.columns.clear();
    }

    /// The cached columns (column-major, in storage order).
    pub(crate) fn columns(&self) -> &[f64] {
        &self.columns
    }

    /// The vertex of each cached column, in storage order.
    pub(crate) fn ids(&self) -> &[u32] {
        &self.ids
    }

    /// Solves [G 1; 1ᵀ 0][μ; c] = [z; 0] for the current columns, where
    /// `fill(columns, g)` writes G column-major into g (k × k, zero on entry):
    /// g[j·k + i] = G_ij = g_j(v_i), row i the constraint `vertices[i]`, column j the
    /// stored column j. Returns μ (in storage order) and c.
    pub(crate) fn solve_saddle(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        fill: impl FnOnce(&[f64], &mut [f64]),
    ) -> Result<(Vec<f64>, f64), EmdError> {
        let k = vertices.len();
        let mut g = vec![0.0; k * k];
        fill(&self.columns, &mut g);
        let m = k + 1;
        self.saddle.clear();
        self.saddle.resize(m * m, 0.0);
        for j in 0..k {
            self.saddle[j * m..j * m + k].copy_from_slice(&g[j * k..(j + 1) * k]);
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
                envelope: EnvelopeKind::Biharmonic,
                detail: format!("singular {m}x{m} Green's-function system"),
            });
        }
        Ok((self.saddle_rhs[..k].to_vec(), self.saddle_rhs[k]))
    }
}

/// out = c + Σ_j μ_j column_j (columns column-major, V = out.len() each).
pub(crate) fn combine(columns: &[f64], mu: &[f64], c: f64, out: &mut [f64]) {
    let n = out.len();
    out.par_iter_mut()
        .enumerate()
        .with_min_len(CHUNK)
        .for_each(|(i, o)| {
            let mut s = c;
            for (j, &w) in mu.iter().enumerate() {
                s += w * columns[j * n + i];
            }
            *o = s;
        });
}

/// The last step of both engines' Green's-function paths: rejects an envelope that
/// fails [`check_range`] (a badly graded mesh; the engine then takes its constrained
/// solve) and sets the constrained values exactly.
pub(crate) fn finish(out: &mut [f64], vertices: &[u32], values: &[f64]) -> Result<(), EmdError> {
    check_range(out, values)?;
    for (&j, &z) in vertices.iter().zip(values) {
        out[j as usize] = z;
    }
    Ok(())
}
