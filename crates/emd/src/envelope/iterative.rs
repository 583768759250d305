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
//! [`super::multilevel`] for Q_FF itself, with aggregates and prolongators taken from
//! the Laplacian (whose kernel, the constants, Q shares) and the constraints
//! eliminated in the Galerkin coarse operators. Its hierarchy depends only on the
//! mesh; per fit only the constrained rows update it. Measured against the
//! alternative B = (−L_FF)⁻¹ M_F (−L_FF)⁻¹ (two Laplacian V-cycles, exact on
//! Q_FF's first term): 10–40% fewer iterations on icospheres and on lion's
//! conformal sphere (docs/EMD.md).
//!
//! Iteration: conjugate gradients on Q_FF, warm-started from this engine's previous
//! envelope (consecutive sifts have nearly the same envelope; a new IMF falls back to
//! zero when the warm start's residual is worse), stopped when
//! ‖b − Q_FF f_F‖₂ ≤ [`TOLERANCE`]·‖b‖₂ or after [`MAX_ITERATIONS`] (then the fit
//! fails rather than return an unconverged envelope). Every reduction uses fixed
//! chunks, so the result is bit-identical for any rayon pool size.

use std::sync::Arc;

use empiq_mesh::Vec3;
use rayon::prelude::*;

use super::biharmonic::{biharmonic_matrix, checked_operators};
use super::multilevel::{ConstrainedCycle, Hierarchy};
use super::{Envelope, EnvelopeFit};
use crate::error::EmdError;
use crate::numeric::{CHUNK, dot};

/// Relative residual at which conjugate gradients stop. At 1e-10 the envelope of
/// igea's 249 maxima was 1.1e-6 (relative L2) from the direct solve; at 1e-12 the
/// difference stays below 1e-7 on the meshes measured (docs/EMD.md).
pub const TOLERANCE: f64 = 1e-12;
/// Iteration cap of one fit.
pub const MAX_ITERATIONS: usize = 2000;

/// The mesh-dependent part of the iterative engine: L, M and the multigrid hierarchy.
pub struct IterativeOperator {
    hierarchy: Hierarchy,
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
    /// Assembles the cotangent Laplacian and lumped mass of `positions` with the given
    /// triangles and builds the multigrid hierarchy. `domain` names the geometry in
    /// errors.
    pub fn new(
        positions: &[Vec3],
        triangles: &[[u32; 3]],
        domain: &'static str,
    ) -> Result<Self, EmdError> {
        let laplacian = empiq_mesh::laplacian::cotangent_laplacian(positions, triangles);
        let mass = empiq_mesh::laplacian::lumped_mass(positions, triangles);
        Self::from_operators(positions.len(), &laplacian, &mass, domain)
    }

    /// The same from an assembled (symmetric) Laplacian and lumped mass.
    pub fn from_operators(
        n: usize,
        laplacian: &sprs::CsMat<f64>,
        mass: &[f64],
        domain: &'static str,
    ) -> Result<Self, EmdError> {
        let laplacian = checked_operators(n, laplacian, mass, domain)?;
        let inverse_mass: Vec<f64> = mass.iter().map(|m| 1.0 / m).collect();
        let q = biharmonic_matrix(&laplacian, &inverse_mass);
        let mut negated = laplacian;
        negated.vals.iter_mut().for_each(|v| *v = -*v);
        let hierarchy = Hierarchy::new(q, &negated)?;
        Ok(Self { hierarchy })
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.hierarchy.operator().n_rows()
    }

    /// Unknowns per multigrid level, finest first.
    pub fn level_sizes(&self) -> Vec<usize> {
        self.hierarchy.level_sizes()
    }

    /// y = Q x.
    fn apply_q(&self, x: &[f64], y: &mut [f64]) {
        self.hierarchy.operator().apply(x, y);
    }
}

/// What the last fit's conjugate gradients did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CgReport {
    /// Iterations taken.
    pub iterations: usize,
    /// Final ‖b − Q_FF f_F‖ / ‖b‖.
    pub relative_residual: f64,
    /// True when the previous envelope was used as the starting guess.
    pub warm_started: bool,
}

/// Iterative biharmonic envelope engine: shares an operator, owns its work space.
pub struct BiharmonicCg {
    op: Arc<IterativeOperator>,
    /// The multigrid cycle, which also holds the current constraints.
    cycle: ConstrainedCycle,
    /// The previous envelope (valid when `warm` is true).
    previous: Vec<f64>,
    warm: bool,
    // Conjugate-gradient vectors (length V, zero on constrained vertices).
    solution: Vec<f64>,
    residual: Vec<f64>,
    direction: Vec<f64>,
    preconditioned: Vec<f64>,
    product: Vec<f64>,
    /// z̃ (z on constrained vertices, 0 elsewhere), then the warm start's residual.
    scratch: Vec<f64>,
    last: CgReport,
}

impl BiharmonicCg {
    /// An engine over a shared operator.
    pub fn new(op: Arc<IterativeOperator>) -> Self {
        let n = op.vertex_count();
        let zeros = || vec![0.0; n];
        Self {
            cycle: ConstrainedCycle::new(&op.hierarchy),
            previous: zeros(),
            warm: false,
            solution: zeros(),
            residual: zeros(),
            direction: zeros(),
            preconditioned: zeros(),
            product: zeros(),
            scratch: zeros(),
            last: CgReport::default(),
            op,
        }
    }

    /// What the last fit's iteration did.
    pub fn last_report(&self) -> CgReport {
        self.last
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

    /// out = Q_FF x (x zero on C; out zero on C).
    fn apply_free(&mut self, which: Vector) {
        let x = match which {
            Vector::Solution => &self.solution,
            Vector::Direction => &self.direction,
        };
        self.op.apply_q(x, &mut self.product);
        Self::mask(self.cycle.constraints().flags(), &mut self.product);
    }

    /// preconditioned = one multigrid V-cycle of Q_FF applied to the residual.
    fn precondition(&mut self) {
        let op = &*self.op;
        self.cycle
            .solve(&op.hierarchy, &self.residual, &mut self.preconditioned);
        Self::mask(self.cycle.constraints().flags(), &mut self.preconditioned);
    }
}

#[derive(Clone, Copy)]
enum Vector {
    Solution,
    Direction,
}

impl Envelope for BiharmonicCg {
    fn name(&self) -> &'static str {
        "biharmonic"
    }

    fn fit(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<EnvelopeFit, EmdError> {
        let n = self.op.vertex_count();
        debug_assert_eq!(out.len(), n);
        if vertices.is_empty() {
            return Err(EmdError::SolverFailed {
                envelope: "biharmonic",
                detail: "no vertex to interpolate".to_owned(),
            });
        }
        if self.cycle.constraints().vertices() != vertices {
            self.cycle.constrain(&self.op.hierarchy, vertices)?;
        }
        // b = −(Q z̃)_F with z̃ = z on C, 0 on F (kept in `residual` for now).
        self.scratch.fill(0.0);
        for (&v, &z) in vertices.iter().zip(values) {
            self.scratch[v as usize] = z;
        }
        self.op.apply_q(&self.scratch, &mut self.residual);
        self.residual.par_iter_mut().for_each(|r| *r = -*r);
        Self::mask(self.cycle.constraints().flags(), &mut self.residual);
        let b_norm = dot(&self.residual, &self.residual).sqrt();
        // Start: the previous envelope on F when it is closer than zero.
        let mut warm_started = false;
        self.solution.fill(0.0);
        if self.warm && b_norm > 0.0 {
            self.solution.copy_from_slice(&self.previous);
            Self::mask(self.cycle.constraints().flags(), &mut self.solution);
            self.apply_free(Vector::Solution);
            let mut trial = std::mem::take(&mut self.scratch);
            trial
                .par_iter_mut()
                .zip(self.residual.par_iter().zip(self.product.par_iter()))
                .with_min_len(CHUNK)
                .for_each(|(t, (b, q))| *t = b - q);
            if dot(&trial, &trial).sqrt() < b_norm {
                std::mem::swap(&mut self.residual, &mut trial);
                warm_started = true;
            } else {
                self.solution.fill(0.0);
            }
            self.scratch = trial;
        }
        let mut iterations = 0;
        let mut r_norm = dot(&self.residual, &self.residual).sqrt();
        let target = TOLERANCE * b_norm;
        if r_norm > target {
            self.precondition();
            self.direction.copy_from_slice(&self.preconditioned);
            let mut rz = dot(&self.residual, &self.preconditioned);
            while r_norm > target {
                if iterations == MAX_ITERATIONS || !(rz > 0.0 && rz.is_finite()) {
                    self.warm = false;
                    return Err(EmdError::SolverFailed {
                        envelope: "biharmonic",
                        detail: format!(
                            "conjugate gradients stopped at relative residual {:.3e} after \
                             {iterations} iterations ({} constraints)",
                            r_norm / b_norm,
                            vertices.len()
                        ),
                    });
                }
                iterations += 1;
                self.apply_free(Vector::Direction);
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
                    break;
                }
                self.precondition();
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
        out.copy_from_slice(&self.solution);
        for (&v, &z) in vertices.iter().zip(values) {
            out[v as usize] = z;
        }
        if let Some(i) = out.iter().position(|x| !x.is_finite()) {
            self.warm = false;
            return Err(EmdError::SolverFailed {
                envelope: "biharmonic",
                detail: format!("conjugate gradients produced a non-finite value at vertex {i}"),
            });
        }
        self.previous.copy_from_slice(out);
        self.warm = true;
        self.last = CgReport {
            iterations,
            relative_residual: if b_norm > 0.0 { r_norm / b_norm } else { 0.0 },
            warm_started,
        };
        Ok(EnvelopeFit::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::envelope::{Biharmonic, BiharmonicOperator};
    use empiq_mesh::shapes;

    /// A bumpy sphere (graded cotangent weights) with a deterministic signal.
    fn bumpy(level: u32) -> (Vec<Vec3>, Vec<[u32; 3]>, Vec<f64>) {
        let soup = shapes::icosphere(level);
        let positions: Vec<Vec3> = soup
            .positions
            .iter()
            .map(|p| p * (1.0 + 0.2 * (3.0 * p.x).sin() * (2.0 * p.y).cos()))
            .collect();
        let signal = soup
            .positions
            .iter()
            .map(|p| (7.0 * p.x).sin() + (5.0 * p.z + 1.0).cos() + 0.3 * (11.0 * p.y).sin())
            .collect();
        (positions, soup.triangles, signal)
    }

    fn relative_difference(a: &[f64], b: &[f64]) -> f64 {
        let diff: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
        let norm: f64 = b.iter().map(|y| y * y).sum();
        (diff / norm).sqrt()
    }

    #[test]
    fn matches_the_direct_solve_of_the_same_problem() {
        let (positions, triangles, signal) = bumpy(6);
        let n = positions.len();
        let direct_op = Arc::new(BiharmonicOperator::new(&positions, &triangles, "test").unwrap());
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
            let difference = relative_difference(&fast, &exact);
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
    fn warm_starts_and_is_deterministic_across_pool_sizes() {
        let (positions, triangles, signal) = bumpy(4);
        let n = positions.len();
        let op = Arc::new(IterativeOperator::new(&positions, &triangles, "test").unwrap());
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
