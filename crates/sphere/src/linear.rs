//! Sparse SPD solves with faer's supernodal Cholesky on the mesh pattern.
//!
//! Why a wrapper: all systems of this crate share [`MeshPattern`], so the
//! fill-reducing ordering and symbolic analysis (a large part of the cost) are
//! computed once per mesh and reused for every numeric factorisation (Laplace,
//! Beltrami, Tutte). Failures (not positive definite, out of memory) come back
//! as values, never panics, so callers can fall back to another method.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};
use rayon::prelude::*;

use crate::FillOrdering;
use crate::ordering::nested_dissection;
use crate::pattern::MeshPattern;
use crate::supernodal::SupernodalPlan;
use empiq_mesh::Vec3;
use faer::perm::PermRef;

/// Why a linear solve failed.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum SolveFailure {
    /// The numeric factorisation met a non-positive pivot.
    NotPositiveDefinite,
    /// Allocation failed or another faer error.
    Faer(String),
    /// The solution contains NaN or infinity.
    NonFinite,
}

impl std::fmt::Display for SolveFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotPositiveDefinite => write!(f, "matrix is not positive definite"),
            Self::Faer(e) => write!(f, "sparse Cholesky failed: {e}"),
            Self::NonFinite => write!(f, "solution is not finite"),
        }
    }
}

/// The symbolic Cholesky analysis (AMD ordering, supernodal structure) of a
/// [`MeshPattern`], reusable for any values on that pattern.
#[derive(Debug)]
pub(crate) struct PatternCholesky {
    symbolic: SymbolicCholesky<usize>,
    /// The tree-parallel numeric factorisation's plan (`None`: faer's own).
    plan: Option<SupernodalPlan>,
}

/// Parallelism used by faer. faer's parallel dense kernels split work over a
/// fixed block layout, so results do not depend on thread timing; the test
/// `solves_are_bit_identical_serial_and_parallel` checks this.
fn parallelism() -> Par {
    Par::rayon(rayon::current_num_threads())
}

impl PatternCholesky {
    /// Runs the symbolic analysis of `pattern` (upper triangle) with the
    /// given fill-reducing ordering (`positions` guide nested dissection).
    pub(crate) fn analyse(
        pattern: &MeshPattern,
        positions: &[Vec3],
        ordering: FillOrdering,
    ) -> Result<Self, SolveFailure> {
        let n = pattern.vertex_count();
        let structure =
            SymbolicSparseColMatRef::new_checked(n, n, pattern.col_ptr(), None, pattern.row_idx());
        let faer_error = |e| SolveFailure::Faer(format!("{e:?}"));
        let symbolic = match ordering {
            FillOrdering::Amd => factorize_symbolic_cholesky(
                structure,
                Side::Upper,
                SymmetricOrdering::Amd,
                CholeskySymbolicParams::default(),
            ),
            FillOrdering::NestedDissection => {
                let forward = nested_dissection(positions, pattern);
                let mut inverse = vec![0usize; n];
                for (k, &v) in forward.iter().enumerate() {
                    inverse[v] = k;
                }
                let perm = PermRef::new_checked(&forward, &inverse, n);
                factorize_symbolic_cholesky(
                    structure,
                    Side::Upper,
                    SymmetricOrdering::Custom(perm),
                    CholeskySymbolicParams::default(),
                )
            }
        }
        .map_err(faer_error)?;
        let plan = SupernodalPlan::new(&symbolic, pattern);
        Ok(Self { symbolic, plan })
    }

    /// Number of stored values of the Cholesky factor (a memory estimate).
    pub(crate) fn factor_len(&self) -> usize {
        self.symbolic.len_val()
    }

    /// Factors the SPD matrix with `values` on `pattern` and solves in place
    /// for the column-major right-hand sides in `rhs` (`columns` columns).
    #[cfg(test)]
    pub(crate) fn solve(
        &self,
        pattern: &MeshPattern,
        values: &[f64],
        rhs: &mut [f64],
        columns: usize,
    ) -> Result<(), SolveFailure> {
        self.factor(pattern, values, Vec::new())?
            .solve_in_place(rhs, columns)
    }

    /// Numeric Cholesky factorisation of the SPD matrix with `values` on
    /// `pattern` (upper triangle). The factor is written into `storage`
    /// (e.g. [`NumericCholesky::into_storage`] of an earlier factor on this
    /// analysis), which saves allocating and page-faulting it again.
    ///
    /// Supernodal analyses use the tree-parallel factorisation of
    /// [`SupernodalPlan`]; simplicial ones (small matrices) faer's.
    pub(crate) fn factor(
        &self,
        pattern: &MeshPattern,
        values: &[f64],
        storage: Vec<f64>,
    ) -> Result<NumericCholesky<'_>, SolveFailure> {
        match &self.plan {
            Some(plan) => {
                let mut storage = self.factor_storage(storage)?;
                plan.factor(values, &mut storage)?;
                Ok(NumericCholesky {
                    symbolic: &self.symbolic,
                    values: storage,
                })
            }
            None => self.factor_with_faer(pattern, values, storage, parallelism()),
        }
    }

    /// `storage` resized to the factor's length (its contents are overwritten).
    fn factor_storage(&self, mut storage: Vec<f64>) -> Result<Vec<f64>, SolveFailure> {
        let len = self.symbolic.len_val();
        storage.truncate(len);
        storage
            .try_reserve_exact(len - storage.len())
            .map_err(|_| SolveFailure::Faer("out of memory for the Cholesky factor".into()))?;
        // Both factorisations zero-fill the factor; this only sets the length.
        storage.resize(len, 0.0f64);
        Ok(storage)
    }

    /// faer's own numeric factorisation (supernodes in sequence, `par` inside each).
    fn factor_with_faer(
        &self,
        pattern: &MeshPattern,
        values: &[f64],
        storage: Vec<f64>,
        par: Par,
    ) -> Result<NumericCholesky<'_>, SolveFailure> {
        let mut storage = self.factor_storage(storage)?;
        let n = pattern.vertex_count();
        let structure =
            SymbolicSparseColMatRef::new_checked(n, n, pattern.col_ptr(), None, pattern.row_idx());
        let matrix = SparseColMatRef::new(structure, values);
        let scratch = self
            .symbolic
            .factorize_numeric_llt_scratch::<f64>(par, Default::default());
        let mut buffer = MemBuffer::try_new(scratch)
            .map_err(|_| SolveFailure::Faer("out of memory for scratch".into()))?;
        self.symbolic
            .factorize_numeric_llt::<f64>(
                &mut storage,
                matrix,
                Side::Upper,
                LltRegularization::default(),
                par,
                MemStack::new(&mut buffer),
                Default::default(),
            )
            .map_err(|_| SolveFailure::NotPositiveDefinite)?;
        Ok(NumericCholesky {
            symbolic: &self.symbolic,
            values: storage,
        })
    }
}

/// A numeric Cholesky factor `P A Pᵀ = L Lᵀ` on a [`PatternCholesky`].
pub(crate) struct NumericCholesky<'a> {
    symbolic: &'a SymbolicCholesky<usize>,
    values: Vec<f64>,
}

impl NumericCholesky<'_> {
    /// Solves `A x = b` in place for the column-major right-hand sides in
    /// `rhs` (`columns` columns).
    ///
    /// Each column is solved serially (`Par::Seq`), the columns in parallel
    /// (rayon): faer's supernodal solve walks the supernodes in order and
    /// only parallelises inside each one, and with the many small supernodes
    /// of a mesh Laplacian the rayon dispatch cost dominated (1.6M vertices,
    /// 2 columns: 2.7 s with `Par::rayon(2)`, 0.55 s serial). A column's
    /// result does not depend on the thread that computes it.
    pub(crate) fn solve_in_place(
        &self,
        rhs: &mut [f64],
        columns: usize,
    ) -> Result<(), SolveFailure> {
        let n = self.symbolic.nrows();
        debug_assert_eq!(rhs.len(), n * columns);
        if n == 0 {
            return Ok(());
        }
        let failures: Vec<Option<SolveFailure>> = rhs
            .par_chunks_mut(n)
            .map(|column| self.solve_column(column).err())
            .collect();
        match failures.into_iter().flatten().next() {
            Some(failure) => Err(failure),
            None if rhs.iter().all(|x| x.is_finite()) => Ok(()),
            None => Err(SolveFailure::NonFinite),
        }
    }

    fn solve_column(&self, column: &mut [f64]) -> Result<(), SolveFailure> {
        let scratch = self.symbolic.solve_in_place_scratch::<f64>(1, Par::Seq);
        let mut buffer = MemBuffer::try_new(scratch)
            .map_err(|_| SolveFailure::Faer("out of memory for scratch".into()))?;
        let llt = LltRef::new(self.symbolic, &self.values);
        let view = MatMut::from_column_major_slice_mut(column, column.len(), 1);
        llt.solve_in_place_with_conj(Conj::No, view, Par::Seq, MemStack::new(&mut buffer));
        Ok(())
    }

    /// The factor's storage, for reuse by [`PatternCholesky::factor`].
    pub(crate) fn into_storage(self) -> Vec<f64> {
        self.values
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::icosphere;

    /// Graph Laplacian + identity, a well-conditioned SPD system.
    fn shifted_graph_laplacian(pattern: &MeshPattern, triangles: &[[u32; 3]]) -> Vec<f64> {
        let couplings = vec![[-0.5; 3]; triangles.len()];
        let mut values = pattern.assemble(triangles, &couplings);
        for j in 0..pattern.vertex_count() {
            values[pattern.col_ptr()[j + 1] - 1] += 1.0;
        }
        values
    }

    #[allow(clippy::needless_range_loop)]
    fn multiply(pattern: &MeshPattern, values: &[f64], x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; x.len()];
        for j in 0..pattern.vertex_count() {
            for slot in pattern.col_ptr()[j]..pattern.col_ptr()[j + 1] {
                let i = pattern.row_idx()[slot];
                y[i] += values[slot] * x[j];
                if i != j {
                    y[j] += values[slot] * x[i];
                }
            }
        }
        y
    }

    #[test]
    fn solve_reproduces_known_solution() {
        let (positions, triangles) = icosphere(3);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        let values = shifted_graph_laplacian(&pattern, &triangles);
        let exact: Vec<f64> = positions.iter().map(|p| p.x + 2.0 * p.y * p.z).collect();
        let mut rhs = multiply(&pattern, &values, &exact);
        let solver =
            PatternCholesky::analyse(&pattern, &positions, FillOrdering::NestedDissection).unwrap();
        solver.solve(&pattern, &values, &mut rhs, 1).unwrap();
        let err = rhs
            .iter()
            .zip(&exact)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-10, "max error {err}");
    }

    #[test]
    fn both_orderings_solve_and_nested_dissection_fills_less() {
        let (positions, triangles) = icosphere(5);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        let values = shifted_graph_laplacian(&pattern, &triangles);
        let exact: Vec<f64> = positions.iter().map(|p| p.y - p.z * p.z).collect();
        let rhs = multiply(&pattern, &values, &exact);
        let mut fill = Vec::new();
        for ordering in [FillOrdering::Amd, FillOrdering::NestedDissection] {
            let solver = PatternCholesky::analyse(&pattern, &positions, ordering).unwrap();
            let mut x = rhs.clone();
            solver.solve(&pattern, &values, &mut x, 1).unwrap();
            let err = x
                .iter()
                .zip(&exact)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(err < 1e-10, "{ordering:?}: max error {err}");
            fill.push(solver.factor_len());
        }
        assert!(
            fill[1] < fill[0],
            "nested dissection {} vs AMD {}",
            fill[1],
            fill[0]
        );
    }

    #[test]
    fn indefinite_matrix_is_reported() {
        let (positions, triangles) = icosphere(1);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        // The bare graph Laplacian is singular; its negative is negative semi-definite.
        let values: Vec<f64> = shifted_graph_laplacian(&pattern, &triangles)
            .iter()
            .map(|v| -v)
            .collect();
        let solver =
            PatternCholesky::analyse(&pattern, &positions, FillOrdering::NestedDissection).unwrap();
        let mut rhs = vec![1.0; positions.len()];
        assert_eq!(
            solver.solve(&pattern, &values, &mut rhs, 1),
            Err(SolveFailure::NotPositiveDefinite)
        );
    }

    #[test]
    fn tree_parallel_factor_matches_faer_and_is_bit_identical_across_threads() {
        let (positions, triangles) = icosphere(5);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        let values = shifted_graph_laplacian(&pattern, &triangles);
        let solver = PatternCholesky::analyse(&pattern, &positions, FillOrdering::Amd).unwrap();
        assert!(solver.plan.is_some(), "expected a supernodal analysis");
        let rhs: Vec<f64> = positions.iter().flat_map(|p| [p.x * p.y, p.z]).collect();
        let mut reference = rhs.clone();
        solver
            .factor_with_faer(&pattern, &values, Vec::new(), Par::Seq)
            .unwrap()
            .solve_in_place(&mut reference, 2)
            .unwrap();
        let mut results = Vec::new();
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let (factor, x) = pool.install(|| {
                let factor = solver.factor(&pattern, &values, Vec::new()).unwrap();
                let mut x = rhs.clone();
                factor.solve_in_place(&mut x, 2).unwrap();
                (factor.into_storage(), x)
            });
            let err = x
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(err < 1e-12, "{threads} threads: differs from faer by {err}");
            results.push((factor, x));
        }
        for (factor, x) in &results[1..] {
            let same =
                |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(u, v)| u.to_bits() == v.to_bits());
            assert!(same(factor, &results[0].0) && same(x, &results[0].1));
        }
    }

    #[test]
    fn reused_factor_storage_gives_the_same_solution() {
        let (positions, triangles) = icosphere(3);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        let solver = PatternCholesky::analyse(&pattern, &positions, FillOrdering::Amd).unwrap();
        let first = shifted_graph_laplacian(&pattern, &triangles);
        // A second matrix on the same pattern: heavier diagonal.
        let second: Vec<f64> = first.iter().map(|v| v * 1.5).collect();
        let rhs: Vec<f64> = positions.iter().flat_map(|p| [p.x, p.z]).collect();
        let mut fresh = rhs.clone();
        solver
            .factor(&pattern, &second, Vec::new())
            .unwrap()
            .solve_in_place(&mut fresh, 2)
            .unwrap();
        let storage = solver
            .factor(&pattern, &first, Vec::new())
            .unwrap()
            .into_storage();
        let mut reused = rhs.clone();
        solver
            .factor(&pattern, &second, storage)
            .unwrap()
            .solve_in_place(&mut reused, 2)
            .unwrap();
        assert!(
            fresh
                .iter()
                .zip(&reused)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
        // And it is the solution of the second system, not the first.
        let residual = multiply(&pattern, &second, &reused[..positions.len()]);
        let err = residual
            .iter()
            .zip(&rhs[..positions.len()])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-10, "residual {err}");
    }

    #[test]
    fn solves_are_bit_identical_serial_and_parallel() {
        let (positions, triangles) = icosphere(4);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        let values = shifted_graph_laplacian(&pattern, &triangles);
        let rhs: Vec<f64> = positions.iter().flat_map(|p| [p.x, p.y]).collect();
        let solver =
            PatternCholesky::analyse(&pattern, &positions, FillOrdering::NestedDissection).unwrap();
        let mut serial = rhs.clone();
        solver
            .factor_with_faer(&pattern, &values, Vec::new(), Par::Seq)
            .unwrap()
            .solve_in_place(&mut serial, 2)
            .unwrap();
        let mut parallel = rhs.clone();
        solver
            .factor_with_faer(&pattern, &values, Vec::new(), Par::rayon(2))
            .unwrap()
            .solve_in_place(&mut parallel, 2)
            .unwrap();
        assert!(
            serial
                .iter()
                .zip(&parallel)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
    }
}
