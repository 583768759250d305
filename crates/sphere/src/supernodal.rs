//! Tree-parallel numeric supernodal Cholesky on faer's symbolic analysis.
//!
//! Why: faer's numeric supernodal factorisation visits the supernodes one
//! after another and parallelises only the dense kernels inside each one;
//! on the 1.6M-vertex benchmark it ran about as fast on two threads as on
//! one (4.9 s vs 5.6 s idle). There, 92% of the estimated work (Σ column
//! length², 7.0e10) lies in the 477 supernodes at the top of the elimination
//! tree, each updated by many small descendants one after another. This
//! module splits the rows of each top supernode into two parts updated by
//! two tasks (the descendants' updates are independent per row), factors
//! disjoint subtrees on different threads, and uses faer's parallel dense
//! kernels for the big diagonal blocks.
//!
//! Algorithm: left-looking supernodal Cholesky (Ng & Peyton, *Block sparse
//! Cholesky algorithms on advanced uniprocessor computers*, SIAM J. Sci.
//! Comput. 14, 1993), the same as faer's: for each supernode `s`, scatter the
//! columns of `P A Pᵀ`, subtract `L_d L_dᵀ` restricted to `s` for every
//! descendant `d` whose pattern meets `s` (in ascending order of `d`), then a
//! dense Cholesky of the diagonal block and a triangular solve of the block
//! below it. The factor is written in faer's layout, so faer's
//! `LltRef` solves with it.
//!
//! Schedule: a subtree whose estimated work (`Σ` column length², see
//! [`SERIAL_WORK`]) is small is factored serially in post-order; a larger one
//! factors its children's subtrees in parallel (rayon), then its root, whose
//! rows are split at a point fixed by the structure alone
//! ([`balanced_row_split`]), never by the thread count.
//! Each subtree's blocks are contiguous in the factor (post-order), so tasks
//! get disjoint `&mut` slices by splitting, without `unsafe`.
//! Determinism: each supernode reads only finished descendants and applies
//! their updates in a fixed order, with dense kernels that faer documents as
//! independent of the thread count, so the factor is bit-identical for any
//! number of threads (tested).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{
    LltRegularization, cholesky_in_place, cholesky_in_place_scratch,
};
use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::solve_lower_triangular_in_place;
use faer::reborrow::*;
use faer::sparse::linalg::cholesky::{SymbolicCholesky, SymbolicCholeskyRaw};
use faer::{Accum, Mat, MatMut, MatRef, Par};

use crate::linear::SolveFailure;
use crate::pattern::MeshPattern;

/// Subtrees with less estimated work (multiply-adds) are factored serially.
const SERIAL_WORK: f64 = 2e7;
/// Top supernodes at least this tall update their two row halves in parallel.
const SPLIT_ROWS_HEIGHT: usize = 64;
/// Supernodes with fewer columns use serial dense kernels even at the top.
const PARALLEL_KERNEL_COLUMNS: usize = 256;

/// The supernodal structure, the permuted lower triangle and the schedule.
#[derive(Debug)]
pub(crate) struct SupernodalPlan {
    /// First column of each supernode (length `supernodes + 1`).
    begin: Vec<usize>,
    /// Offsets into `rows` of each supernode's off-diagonal row pattern.
    row_ptr: Vec<usize>,
    /// Off-diagonal rows (permuted indices, ascending) of each supernode.
    rows: Vec<usize>,
    /// Offsets into the factor values of each supernode's block.
    value_ptr: Vec<usize>,
    /// Lower triangle of `P A Pᵀ` by (permuted) column: offsets.
    lower_ptr: Vec<usize>,
    /// Row (permuted) of each lower entry.
    lower_row: Vec<usize>,
    /// Slot in the upper-triangular pattern holding each lower entry's value.
    lower_slot: Vec<usize>,
    /// Descendants updating each supernode, ascending: offsets.
    updater_ptr: Vec<usize>,
    /// Descendants updating each supernode.
    updaters: Vec<u32>,
    /// Children of each supernode in the supernodal elimination tree: offsets.
    child_ptr: Vec<usize>,
    /// Children, ascending.
    children: Vec<u32>,
    /// First supernode of each supernode's subtree (post-order: the subtree
    /// of `s` is `first[s]..=s`).
    first: Vec<usize>,
    /// Estimated work of each subtree.
    subtree_work: Vec<f64>,
    /// Roots of the forest, ascending.
    roots: Vec<u32>,
}

impl SupernodalPlan {
    /// Builds the plan for a supernodal `symbolic` of `pattern`; `None` if
    /// the analysis is simplicial or its supernodes are not in post-order.
    pub(crate) fn new(symbolic: &SymbolicCholesky<usize>, pattern: &MeshPattern) -> Option<Self> {
        let SymbolicCholeskyRaw::Supernodal(sn) = symbolic.raw() else {
            return None;
        };
        let n = pattern.vertex_count();
        let count = sn.n_supernodes();
        let begin: Vec<usize> = sn
            .supernode_begin()
            .iter()
            .copied()
            .chain(std::iter::once(n))
            .collect();
        if begin.len() != count + 1 || sn.supernode_end()[..count] != begin[1..] {
            return None;
        }
        let row_ptr = sn.col_ptr_for_row_idx().to_vec();
        let rows = sn.row_idx().to_vec();
        let value_ptr = sn.col_ptr_for_val().to_vec();
        let mut supernode_of = vec![0u32; n];
        for s in 0..count {
            supernode_of[begin[s]..begin[s + 1]].fill(s as u32);
        }
        // Elimination tree: the parent is the supernode of the first row below.
        let mut parent = vec![u32::MAX; count];
        for s in 0..count {
            if let Some(&row) = rows[row_ptr[s]..row_ptr[s + 1]].first() {
                let p = supernode_of[row];
                if p as usize <= s {
                    return None;
                }
                parent[s] = p;
            }
        }
        // Post-order check: the subtree of s is first[s]..=s.
        let mut first: Vec<usize> = (0..count).collect();
        for s in 0..count {
            if parent[s] != u32::MAX {
                let p = parent[s] as usize;
                first[p] = first[p].min(first[s]);
            }
        }
        let mut size = vec![1usize; count];
        for s in 0..count {
            if parent[s] != u32::MAX {
                size[parent[s] as usize] += size[s];
            }
        }
        if (0..count).any(|s| s + 1 - first[s] != size[s]) {
            return None;
        }
        let mut child_ptr = vec![0usize; count + 1];
        for &p in &parent {
            if p != u32::MAX {
                child_ptr[p as usize + 1] += 1;
            }
        }
        for s in 0..count {
            child_ptr[s + 1] += child_ptr[s];
        }
        let mut children = vec![0u32; child_ptr[count]];
        let mut fill = child_ptr.clone();
        let mut roots = Vec::new();
        for (s, &p) in parent.iter().enumerate() {
            match p {
                u32::MAX => roots.push(s as u32),
                p => {
                    children[fill[p as usize]] = s as u32;
                    fill[p as usize] += 1;
                }
            }
        }
        // Work estimate and the descendants that update each supernode.
        let mut subtree_work = vec![0.0f64; count];
        let mut targets: Vec<Vec<u32>> = vec![Vec::new(); count];
        for s in 0..count {
            let columns = begin[s + 1] - begin[s];
            let below = row_ptr[s + 1] - row_ptr[s];
            subtree_work[s] += (0..columns)
                .map(|k| {
                    let len = (columns - k + below) as f64;
                    len * len
                })
                .sum::<f64>();
            if parent[s] != u32::MAX {
                let w = subtree_work[s];
                subtree_work[parent[s] as usize] += w;
            }
            let mut last = u32::MAX;
            for &row in &rows[row_ptr[s]..row_ptr[s + 1]] {
                let t = supernode_of[row];
                if t != last {
                    targets[t as usize].push(s as u32);
                    last = t;
                }
            }
        }
        let mut updater_ptr = Vec::with_capacity(count + 1);
        updater_ptr.push(0);
        let mut updaters = Vec::new();
        for list in targets {
            updaters.extend_from_slice(&list);
            updater_ptr.push(updaters.len());
        }
        // Lower triangle of P A Pᵀ.
        let inverse = symbolic.perm()?.arrays().1.to_vec();
        let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
        let mut lower_ptr = vec![0usize; n + 1];
        for j in 0..n {
            for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
                lower_ptr[inverse[i].min(inverse[j]) + 1] += 1;
            }
        }
        for j in 0..n {
            lower_ptr[j + 1] += lower_ptr[j];
        }
        let mut lower_row = vec![0usize; pattern.nnz()];
        let mut lower_slot = vec![0usize; pattern.nnz()];
        let mut next = lower_ptr.clone();
        for j in 0..n {
            for slot in col_ptr[j]..col_ptr[j + 1] {
                let (a, b) = (inverse[row_idx[slot]], inverse[j]);
                let column = a.min(b);
                lower_row[next[column]] = a.max(b);
                lower_slot[next[column]] = slot;
                next[column] += 1;
            }
        }
        Some(Self {
            begin,
            row_ptr,
            rows,
            value_ptr,
            lower_ptr,
            lower_row,
            lower_slot,
            updater_ptr,
            updaters,
            child_ptr,
            children,
            first,
            subtree_work,
            roots,
        })
    }

    /// Factors the matrix with `values` (upper triangle on the plan's
    /// pattern) into `factor` (faer's supernodal layout, `len_val` long).
    pub(crate) fn factor(&self, values: &[f64], factor: &mut [f64]) -> Result<(), SolveFailure> {
        self.factor_subtrees(&self.roots, values, factor)
            .map_err(|()| SolveFailure::NotPositiveDefinite)
    }

    /// Factors the subtrees of `roots` (consecutive in post-order) in parallel;
    /// `blocks` starts with the first one's blocks.
    fn factor_subtrees(&self, roots: &[u32], values: &[f64], blocks: &mut [f64]) -> Result<(), ()> {
        use rayon::prelude::*;
        let mut parts = Vec::with_capacity(roots.len());
        let mut rest = blocks;
        for &root in roots {
            let root = root as usize;
            let len = self.value_ptr[root + 1] - self.value_ptr[self.first[root]];
            let (part, tail) = rest.split_at_mut(len);
            parts.push((root, part));
            rest = tail;
        }
        parts
            .into_par_iter()
            .try_for_each(|(root, part)| self.factor_subtree(root, values, part))
    }

    /// Factors the subtree of `root`; `part` holds its blocks (post-order
    /// keeps a subtree's blocks contiguous, its root's block last).
    fn factor_subtree(&self, root: usize, values: &[f64], part: &mut [f64]) -> Result<(), ()> {
        let base = self.value_ptr[self.first[root]];
        if self.subtree_work[root] < SERIAL_WORK {
            let mut workspace = Workspace::default();
            for s in self.first[root]..=root {
                self.factor_supernode(s, values, part, base, &mut workspace, false)?;
            }
            return Ok(());
        }
        let children = &self.children[self.child_ptr[root]..self.child_ptr[root + 1]];
        let (descendants, _) = part.split_at_mut(self.value_ptr[root] - base);
        self.factor_subtrees(children, values, descendants)?;
        self.factor_supernode(root, values, part, base, &mut Workspace::default(), true)
    }

    /// Rows of supernode `s` (columns first, then its off-diagonal pattern).
    fn pattern(&self, s: usize) -> &[usize] {
        &self.rows[self.row_ptr[s]..self.row_ptr[s + 1]]
    }

    /// Factors supernode `s`; `part` holds the blocks of a subtree
    /// containing `s` from value offset `base` on (so every descendant of
    /// `s` is in it, finished). A `top` supernode (one above the serial
    /// subtrees) splits its update rows in two tasks when it is at least
    /// [`SPLIT_ROWS_HEIGHT`] tall and uses faer's parallel dense kernels when
    /// it has at least [`PARALLEL_KERNEL_COLUMNS`] columns.
    fn factor_supernode(
        &self,
        s: usize,
        values: &[f64],
        part: &mut [f64],
        base: usize,
        workspace: &mut Workspace,
        top: bool,
    ) -> Result<(), ()> {
        let (start, end) = (self.begin[s], self.begin[s + 1]);
        let columns = end - start;
        let below = self.pattern(s);
        let height = columns + below.len();
        let par = if top && columns >= PARALLEL_KERNEL_COLUMNS {
            Par::rayon(rayon::current_num_threads())
        } else {
            Par::Seq
        };
        let split_rows = top && height >= SPLIT_ROWS_HEIGHT;
        let (head, tail) = part.split_at_mut(self.value_ptr[s] - base);
        let head = &*head;
        let block = &mut tail[..self.value_ptr[s + 1] - self.value_ptr[s]];
        block.fill(0.0);
        let mut ls = MatMut::from_column_major_slice_mut(block, height, columns);
        let local_row = |row: usize| -> usize {
            if row < end {
                row - start
            } else {
                columns + below.partition_point(|&r| r < row)
            }
        };
        for j in start..end {
            for k in self.lower_ptr[j]..self.lower_ptr[j + 1] {
                let i = self.lower_row[k];
                ls[(local_row(i), j - start)] += values[self.lower_slot[k]];
            }
        }
        if split_rows {
            // Rows split in two parts with equal numbers of stored entries
            // (the block is a trapezoid: row i < columns holds i + 1), fixed
            // by the structure alone, each updated by its own task.
            let half = balanced_row_split(columns, height);
            let (upper, lower) = ls.rb_mut().split_at_row_mut(half);
            let mut other = Workspace::default();
            let (a, b) = rayon::join(
                || self.apply_updates(s, head, base, upper, 0, workspace),
                || self.apply_updates(s, head, base, lower, half, &mut other),
            );
            a?;
            b?;
        } else {
            self.apply_updates(s, head, base, ls.rb_mut(), 0, workspace)?;
        }
        let (mut top, mut bottom) = ls.split_at_row_mut(columns);
        let scratch = cholesky_in_place_scratch::<f64>(columns, par, Default::default());
        let mut buffer = MemBuffer::try_new(scratch).map_err(|_| ())?;
        cholesky_in_place(
            top.rb_mut(),
            LltRegularization::default(),
            par,
            MemStack::new(&mut buffer),
            Default::default(),
        )
        .map_err(|_| ())?;
        solve_lower_triangular_in_place(top.rb().conjugate(), bottom.rb_mut().transpose_mut(), par);
        Ok(())
    }

    /// Subtracts the updates of every descendant of `s` from the rows
    /// `first_row..first_row + target.nrows()` of its block (`target`).
    fn apply_updates(
        &self,
        s: usize,
        head: &[f64],
        base: usize,
        mut target: MatMut<'_, f64>,
        first_row: usize,
        workspace: &mut Workspace,
    ) -> Result<(), ()> {
        let (start, end) = (self.begin[s], self.begin[s + 1]);
        let columns = end - start;
        let below = self.pattern(s);
        let last_row = first_row + target.nrows();
        for &d in &self.updaters[self.updater_ptr[s]..self.updater_ptr[s + 1]] {
            let d = d as usize;
            let d_columns = self.begin[d + 1] - self.begin[d];
            let d_pattern = self.pattern(d);
            let d_height = d_columns + d_pattern.len();
            let d_block = &head[self.value_ptr[d] - base..self.value_ptr[d + 1] - base];
            let ld = MatRef::from_column_major_slice(d_block, d_height, d_columns);
            let offset = d_pattern.partition_point(|&r| r < start);
            let mid = d_pattern[offset..].partition_point(|&r| r < end);
            let rest = &d_pattern[offset..];
            workspace.local.clear();
            // Merge walk: rest is sorted and contained in s's columns ∪ pattern.
            let mut cursor = 0;
            for &row in rest {
                workspace.local.push(if row < end {
                    row - start
                } else {
                    while below[cursor] < row {
                        cursor += 1;
                    }
                    columns + cursor
                });
            }
            // Local rows increase along rest: the ones this task owns.
            let k0 = workspace.local.partition_point(|&r| r < first_row);
            let k1 = workspace.local.partition_point(|&r| r < last_row);
            if k0 >= k1 {
                continue;
            }
            let bottom = ld.subrows(d_columns + offset + k0, k1 - k0);
            let middle = ld.subrows(d_columns + offset, mid);
            let Workspace { local, matrix } = workspace;
            let product = Workspace::product(matrix, k1 - k0, mid);
            matmul(
                product,
                Accum::Replace,
                bottom,
                middle.transpose(),
                1.0,
                Par::Seq,
            );
            for jj in 0..mid {
                let column = local[jj];
                for ii in k0.max(jj)..k1 {
                    target[(local[ii] - first_row, column)] -= matrix[(ii - k0, jj)];
                }
            }
        }
        Ok(())
    }
}

/// The row `h` that splits a lower-trapezoidal block of `columns` columns and
/// `height` rows into two parts with about equal numbers of entries.
fn balanced_row_split(columns: usize, height: usize) -> usize {
    let triangle = columns * (columns + 1) / 2;
    let half = (triangle + (height - columns) * columns) / 2;
    let h = if triangle >= half {
        // (h² + h) / 2 = half
        ((2 * half) as f64).sqrt() as usize
    } else {
        columns + (half - triangle) / columns.max(1)
    };
    h.clamp(1, height - 1)
}

/// Scratch of one task.
struct Workspace {
    /// Local row in the target supernode of each row of the update.
    local: Vec<usize>,
    /// The dense update `L_bottom L_middleᵀ`.
    matrix: Mat<f64>,
}

impl Default for Workspace {
    fn default() -> Self {
        Self {
            local: Vec::new(),
            matrix: Mat::zeros(0, 0),
        }
    }
}

impl Workspace {
    /// A `rows × columns` view of `matrix`, grown if needed.
    fn product(matrix: &mut Mat<f64>, rows: usize, columns: usize) -> MatMut<'_, f64> {
        if matrix.nrows() < rows || matrix.ncols() < columns {
            *matrix = Mat::zeros(rows.max(matrix.nrows()), columns.max(matrix.ncols()));
        }
        matrix.as_mut().submatrix_mut(0, 0, rows, columns)
    }
}
