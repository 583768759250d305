//! Compressed-row sparse matrices and the few kernels the biharmonic engines need.
//!
//! Why not sprs: the engines multiply small chains (Lᵀ M⁻¹ L, Pᵀ A P) and apply them
//! millions of times, and need every product to be bit-identical whatever the rayon
//! pool size. Here each output row is computed by one task in a fixed order and rows
//! are concatenated in order, so results depend on the data only. Column indices are
//! `u32` and sorted within rows.

use rayon::prelude::*;

/// Rows per parallel task (fixed, so that work splitting never changes results).
const ROWS_PER_TASK: usize = 2048;

/// A row-compressed sparse matrix with sorted column indices.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Csr {
    pub(crate) n_cols: usize,
    pub(crate) offsets: Vec<usize>,
    pub(crate) cols: Vec<u32>,
    pub(crate) vals: Vec<f64>,
}

impl Csr {
    /// Converts an sprs matrix (either storage), sorting the columns of each row.
    pub(crate) fn from_sprs(m: &sprs::CsMat<f64>) -> Self {
        let m = if m.is_csr() { m.clone() } else { m.to_csr() };
        let mut rows = m.outer_iterator();
        Self::from_rows(m.rows(), m.cols(), m.nnz(), |_, entries| {
            let row = rows.next().expect("one sprs row per row");
            entries.extend(row.iter().map(|(c, v)| (c as u32, *v)));
        })
    }

    /// Builds a matrix row by row: `fill(i, entries)` appends row i's entries, each
    /// column once, in any order (`entries` arrives empty); they are stored sorted by
    /// column. `nnz` is the expected number of entries, for the allocations.
    pub(crate) fn from_rows(
        n_rows: usize,
        n_cols: usize,
        nnz: usize,
        mut fill: impl FnMut(usize, &mut Vec<(u32, f64)>),
    ) -> Self {
        let mut offsets = Vec::with_capacity(n_rows + 1);
        let mut cols = Vec::with_capacity(nnz);
        let mut vals = Vec::with_capacity(nnz);
        offsets.push(0);
        let mut entries: Vec<(u32, f64)> = Vec::new();
        for i in 0..n_rows {
            entries.clear();
            fill(i, &mut entries);
            entries.sort_unstable_by_key(|e| e.0);
            for &(c, v) in &entries {
                cols.push(c);
                vals.push(v);
            }
            offsets.push(cols.len());
        }
        Self {
            n_cols,
            offsets,
            cols,
            vals,
        }
    }

    /// Number of rows.
    pub(crate) fn n_rows(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Stored entries.
    pub(crate) fn nnz(&self) -> usize {
        self.vals.len()
    }

    /// Row i: its column indices and values.
    pub(crate) fn row(&self, i: usize) -> (&[u32], &[f64]) {
        let r = self.offsets[i]..self.offsets[i + 1];
        (&self.cols[r.clone()], &self.vals[r])
    }

    /// Position of entry (i, j) in `vals`, if stored.
    pub(crate) fn find(&self, i: usize, j: u32) -> Option<usize> {
        let start = self.offsets[i];
        self.cols[start..self.offsets[i + 1]]
            .binary_search(&j)
            .ok()
            .map(|k| start + k)
    }

    /// The stored diagonal (0 where absent).
    pub(crate) fn diagonal(&self) -> Vec<f64> {
        (0..self.n_rows())
            .map(|i| self.find(i, i as u32).map_or(0.0, |k| self.vals[k]))
            .collect()
    }

    /// y = A x, rows in parallel (each row summed in column order).
    pub(crate) fn apply(&self, x: &[f64], y: &mut [f64]) {
        debug_assert_eq!(x.len(), self.n_cols);
        y.par_iter_mut()
            .enumerate()
            .with_min_len(ROWS_PER_TASK)
            .for_each(|(i, yi)| {
                let (cs, vs) = self.row(i);
                let mut s = 0.0;
                for (&c, &v) in cs.iter().zip(vs) {
                    s += v * x[c as usize];
                }
                *yi = s;
            });
    }

    /// The transpose (counting sort, sequential: its order is the data's).
    pub(crate) fn transpose(&self) -> Csr {
        let mut counts = vec![0usize; self.n_cols + 1];
        for &c in &self.cols {
            counts[c as usize + 1] += 1;
        }
        for k in 0..self.n_cols {
            counts[k + 1] += counts[k];
        }
        let offsets = counts.clone();
        let mut next = counts;
        let mut cols = vec![0u32; self.nnz()];
        let mut vals = vec![0.0; self.nnz()];
        for i in 0..self.n_rows() {
            let (cs, vs) = self.row(i);
            for (&c, &v) in cs.iter().zip(vs) {
                let slot = next[c as usize];
                next[c as usize] += 1;
                cols[slot] = i as u32;
                vals[slot] = v;
            }
        }
        Csr {
            n_cols: self.n_rows(),
            offsets,
            cols,
            vals,
        }
    }

    /// The entries of A · B on B's pattern (A square), where B has the structure of
    /// `b` and the entries `values` (`b`'s own values are not read, so one pattern
    /// serves several matrices): entry k is (A·B)_{i, cols[k]} for the row i that
    /// holds k. The rest of the product is never formed, so its cost is that of the
    /// full product without its fill.
    pub(crate) fn multiply_on_pattern(&self, b: &Csr, values: &[f64]) -> Vec<f64> {
        debug_assert_eq!(self.n_cols, b.n_rows());
        debug_assert_eq!(self.n_rows(), b.n_rows());
        debug_assert_eq!(values.len(), b.cols.len());
        let n = self.n_rows();
        let blocks: Vec<Vec<f64>> = (0..n.div_ceil(ROWS_PER_TASK))
            .into_par_iter()
            .map(|block| {
                let rows = block * ROWS_PER_TASK..((block + 1) * ROWS_PER_TASK).min(n);
                let mut out = vec![0.0; b.offsets[rows.end] - b.offsets[rows.start]];
                let base = b.offsets[rows.start];
                // slot[j]: position of column j in the current row of B, if present.
                let mut slot = vec![u32::MAX; b.n_cols];
                for i in rows {
                    let start = b.offsets[i];
                    let own = &b.cols[start..b.offsets[i + 1]];
                    for (k, &j) in own.iter().enumerate() {
                        slot[j as usize] = k as u32;
                    }
                    let (ks, aik) = self.row(i);
                    for (&k, &a) in ks.iter().zip(aik) {
                        let entries = b.offsets[k as usize]..b.offsets[k as usize + 1];
                        for (&j, &bv) in b.cols[entries.clone()].iter().zip(&values[entries]) {
                            let s = slot[j as usize];
                            if s != u32::MAX {
                                out[start - base + s as usize] += a * bv;
                            }
                        }
                    }
                    for &j in own {
                        slot[j as usize] = u32::MAX;
                    }
                }
                out
            })
            .collect();
        blocks.concat()
    }

    /// A · diag(scale) · B (scale `None` = identity), keeping every structurally
    /// touched entry (no numeric dropping, so patterns are stable across values).
    pub(crate) fn multiply_scaled(&self, scale: Option<&[f64]>, b: &Csr) -> Csr {
        debug_assert_eq!(self.n_cols, b.n_rows());
        let rows: Vec<u32> = (0..self.n_rows() as u32).collect();
        self.product_rows(scale, b, &rows, |row, _, cols, vals| {
            cols.extend_from_slice(row.columns());
            vals.extend(row.columns().iter().map(|&j| row.dense[j as usize]));
        })
        .0
    }

    /// Rows `rows` of A · diag(scale) · B with their columns renumbered by
    /// `columns`, which numbers the kept columns in increasing order; a column it
    /// maps to `u32::MAX` goes to the right-hand side instead, as −entry ×
    /// `known[j]`, summed in column order. That is the system of a quadratic form
    /// over its free values, the `known` ones fixed. Each entry is summed as in
    /// [`Csr::multiply_scaled`], so the same bits.
    pub(crate) fn reduced_product_rows(
        &self,
        scale: &[f64],
        b: &Csr,
        rows: &[u32],
        columns: &[u32],
        known: &[f64],
    ) -> (Csr, Vec<f64>) {
        let (mut matrix, rhs) = self.product_rows(Some(scale), b, rows, |row, rhs, cols, vals| {
            for &j in row.columns() {
                let v = row.dense[j as usize];
                match columns[j as usize] {
                    u32::MAX => *rhs -= v * known[j as usize],
                    f => {
                        cols.push(f);
                        vals.push(v);
                    }
                }
            }
        });
        matrix.n_cols = columns.iter().filter(|&&c| c != u32::MAX).count();
        (matrix, rhs)
    }

    /// Rows `rows` of A · diag(scale) · B, each handed to `emit` with its
    /// right-hand side entry (starting at 0) and the output columns and values to
    /// append to, in column order; the output has `b`'s width unless `emit`
    /// renumbers. Each row is summed on its own, so the blocks and the work space a
    /// task reuses across them (one per rayon split, not one per block) change no
    /// bits.
    fn product_rows(
        &self,
        scale: Option<&[f64]>,
        b: &Csr,
        rows: &[u32],
        emit: impl Fn(&RowWork, &mut f64, &mut Vec<u32>, &mut Vec<f64>) + Sync,
    ) -> (Csr, Vec<f64>) {
        let width = b.n_cols;
        type Block = (Vec<usize>, Vec<u32>, Vec<f64>, Vec<f64>);
        let blocks: Vec<Block> = (0..rows.len().div_ceil(ROWS_PER_TASK))
            .into_par_iter()
            .map_init(
                || RowWork {
                    dense: vec![0.0; width],
                    marker: vec![u32::MAX; width],
                    touched: Vec::new(),
                },
                |work, block| {
                    let chunk =
                        &rows[block * ROWS_PER_TASK..((block + 1) * ROWS_PER_TASK).min(rows.len())];
                    let (mut lens, mut cols, mut vals) = (Vec::new(), Vec::new(), Vec::new());
                    let mut rhs = vec![0.0; chunk.len()];
                    for (&i, r) in chunk.iter().zip(&mut rhs) {
                        work.sum_row(self, i, scale, b);
                        let before = cols.len();
                        emit(work, r, &mut cols, &mut vals);
                        lens.push(cols.len() - before);
                    }
                    (lens, cols, vals, rhs)
                },
            )
            .collect();
        let total: usize = blocks.iter().map(|b| b.1.len()).sum();
        let mut offsets = Vec::with_capacity(rows.len() + 1);
        offsets.push(0);
        let mut cols = Vec::with_capacity(total);
        let mut vals = Vec::with_capacity(total);
        let mut rhs = Vec::with_capacity(rows.len());
        for (lens, c, v, r) in blocks {
            for len in lens {
                offsets.push(offsets.last().unwrap() + len);
            }
            cols.extend(c);
            vals.extend(v);
            rhs.extend(r);
        }
        let matrix = Csr {
            n_cols: width,
            offsets,
            cols,
            vals,
        };
        (matrix, rhs)
    }
}

/// A dense work space for one product row at a time.
struct RowWork {
    dense: Vec<f64>,
    /// Per column, the row that last touched it.
    marker: Vec<u32>,
    /// The columns the current row touched, sorted once it is summed.
    touched: Vec<u32>,
}

impl RowWork {
    /// Sums row i of A · diag(scale) · B into `dense` over `touched`, in A's then
    /// B's column order.
    fn sum_row(&mut self, a: &Csr, i: u32, scale: Option<&[f64]>, b: &Csr) {
        self.touched.clear();
        let (ks, aik) = a.row(i as usize);
        for (&k, &v) in ks.iter().zip(aik) {
            let s = scale.map_or(v, |s| v * s[k as usize]);
            let (js, bkj) = b.row(k as usize);
            for (&j, &bv) in js.iter().zip(bkj) {
                if self.marker[j as usize] != i {
                    self.marker[j as usize] = i;
                    self.dense[j as usize] = 0.0;
                    self.touched.push(j);
                }
                self.dense[j as usize] += s * bv;
            }
        }
        self.touched.sort_unstable();
    }

    /// The current row's columns, sorted.
    fn columns(&self) -> &[u32] {
        &self.touched
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dense(m: &Csr) -> Vec<Vec<f64>> {
        let mut d = vec![vec![0.0; m.n_cols]; m.n_rows()];
        for (i, row) in d.iter_mut().enumerate() {
            let (cs, vs) = m.row(i);
            for (&c, &v) in cs.iter().zip(vs) {
                row[c as usize] += v;
            }
        }
        d
    }

    fn example(rows: usize, cols: usize, seed: u64) -> Csr {
        let mut tri = sprs::TriMat::new((rows, cols));
        let mut s = seed;
        for i in 0..rows {
            for _ in 0..3 {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let j = (s >> 33) as usize % cols;
                tri.add_triplet(i, j, ((s >> 11) % 1000) as f64 / 100.0 - 5.0);
            }
        }
        Csr::from_sprs(&tri.to_csr())
    }

    #[test]
    fn products_and_transpose_match_dense_arithmetic() {
        let a = example(7, 5, 1);
        let b = example(5, 6, 2);
        let scale = [1.0, -2.0, 0.5, 3.0, 1.5];
        let product = dense(&a.multiply_scaled(Some(&scale), &b));
        let (da, db) = (dense(&a), dense(&b));
        for i in 0..7 {
            for j in 0..6 {
                let want: f64 = (0..5).map(|k| da[i][k] * scale[k] * db[k][j]).sum();
                assert!((product[i][j] - want).abs() < 1e-12, "({i},{j})");
            }
        }
        let t = dense(&a.transpose());
        for i in 0..7 {
            for j in 0..5 {
                assert_eq!(t[j][i], da[i][j]);
            }
        }
        let x: Vec<f64> = (0..5).map(|k| k as f64 - 1.5).collect();
        let mut y = vec![0.0; 7];
        a.apply(&x, &mut y);
        for i in 0..7 {
            let want: f64 = (0..5).map(|k| da[i][k] * x[k]).sum();
            assert!((y[i] - want).abs() < 1e-12);
        }
        assert_eq!(a.find(0, a.row(0).0[0]), Some(a.offsets[0]));
    }

    #[test]
    fn products_on_a_pattern_are_the_full_products_entries() {
        let a = example(6, 6, 3);
        let b = example(6, 4, 4);
        let full = dense(&a.multiply_scaled(None, &b));
        let on_pattern = a.multiply_on_pattern(&b, &b.vals);
        assert_eq!(on_pattern.len(), b.nnz());
        // Only the pattern of its second argument is read.
        let pattern_only = Csr {
            vals: Vec::new(),
            ..b.clone()
        };
        assert_eq!(a.multiply_on_pattern(&pattern_only, &b.vals), on_pattern);
        for (i, full_row) in full.iter().enumerate() {
            let entries = b.offsets[i]..b.offsets[i + 1];
            for (&j, &value) in b.cols[entries.clone()].iter().zip(&on_pattern[entries]) {
                let want = full_row[j as usize];
                assert!((value - want).abs() < 1e-12, "({i},{j})");
            }
        }
    }

    #[test]
    fn reduced_rows_are_the_full_products_free_block_and_its_right_hand_side() {
        let a = example(6, 6, 5);
        let b = example(6, 6, 6);
        let scale = [0.5, 2.0, -1.0, 1.5, 3.0, 0.25];
        let full = dense(&a.multiply_scaled(Some(&scale), &b));
        // Columns 1 and 4 are known; rows 0, 2 and 5 are asked for.
        let columns = [0, u32::MAX, 1, 2, u32::MAX, 3];
        let known = [0.0, 7.0, 0.0, 0.0, -3.0, 0.0];
        let rows = [0, 2, 5];
        let (reduced, rhs) = a.reduced_product_rows(&scale, &b, &rows, &columns, &known);
        assert_eq!((reduced.n_rows(), reduced.n_cols), (3, 4));
        let got = dense(&reduced);
        for (r, &i) in rows.iter().enumerate() {
            for (j, &c) in columns.iter().enumerate() {
                if c != u32::MAX {
                    assert_eq!(got[r][c as usize].to_bits(), full[i as usize][j].to_bits());
                }
            }
            let want = -(full[i as usize][1] * 7.0) - full[i as usize][4] * -3.0;
            assert!(
                (rhs[r] - want).abs() < 1e-12,
                "row {i}: {} against {want}",
                rhs[r]
            );
        }
    }
}
