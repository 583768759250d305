//! The planar half of the FLASH and Tutte maps: pick the big triangle, solve a
//! Dirichlet problem on the mesh minus that triangle, balance the scale.
//!
//! Why shared: FLASH and Tutte differ only in the edge weights (cotangent vs
//! uniform) and the shape of the boundary triangle; everything else (the
//! Dirichlet set-up on the shared pattern, the centring and the north/south
//! rescale of Choi et al. §3.3) is the same code.
//!
//! Orientation: the big face `[v0, v1, v2]` is placed counter-clockwise in
//! the plane; the rest of the mesh then lies inside it clockwise, and the
//! inverse north stereographic projection (orientation reversing for the
//! outward normal) makes every face counter-clockwise on the sphere again.

use std::sync::OnceLock;

use empiq_mesh::Vec3;
use rayon::prelude::*;

use crate::FillOrdering;
use crate::linear::{PatternCholesky, SolveFailure};
use crate::pattern::MeshPattern;
use crate::stereo::centre_plane;

/// Smallest edge weight, relative to the mean, when positive weights are asked for.
pub(crate) const POSITIVE_WEIGHT_FLOOR: f64 = 1e-3;

/// The mesh and its reusable solver state, as seen by the methods.
pub(crate) struct Problem<'a> {
    /// Surface positions.
    pub positions: &'a [Vec3],
    /// Faces, counter-clockwise seen from outside.
    pub triangles: &'a [[u32; 3]],
    /// Fill-reducing ordering for the first analysis.
    pub ordering: FillOrdering,
    /// Shared sparsity pattern.
    pub pattern: &'a MeshPattern,
    /// Lazily computed symbolic Cholesky of the pattern.
    pub cholesky: &'a OnceLock<Result<PatternCholesky, SolveFailure>>,
}

impl Problem<'_> {
    /// The symbolic analysis, computed on first use.
    pub(crate) fn cholesky(&self) -> Result<&PatternCholesky, SolveFailure> {
        self.cholesky
            .get_or_init(|| PatternCholesky::analyse(self.pattern, self.positions, self.ordering))
            .as_ref()
            .map_err(Clone::clone)
    }

    /// Assembles the SPD Dirichlet system with per-face `couplings` (see
    /// [`MeshPattern::assemble`]) and values `targets` at the vertices where
    /// `fixed` is true: the matrix values (identity rows at the fixed
    /// vertices) and the right-hand side `[x | y]`. With `positive_weights`,
    /// edge weights are first raised to at least [`POSITIVE_WEIGHT_FLOOR`]
    /// times their mean (see [`MeshPattern::clamp_to_positive_weights`]).
    pub(crate) fn dirichlet_system(
        &self,
        couplings: &[[f64; 3]],
        fixed: &[bool],
        targets: &[[f64; 2]],
        positive_weights: bool,
    ) -> Result<DirichletSystem, SolveFailure> {
        let mut values = self.pattern.assemble(self.triangles, couplings);
        if values.iter().any(|v| !v.is_finite()) {
            return Err(SolveFailure::NonFinite);
        }
        if positive_weights {
            self.pattern
                .clamp_to_positive_weights(&mut values, POSITIVE_WEIGHT_FLOOR);
        }
        let rhs = self.pattern.apply_dirichlet(&mut values, fixed, targets);
        Ok(DirichletSystem { values, rhs })
    }

    /// Factors and solves `system`; returns the planar position of every
    /// vertex. The factor is written into `storage` and left there for the
    /// next solve on this pattern (see [`PatternCholesky::factor`]).
    pub(crate) fn solve_system(
        &self,
        system: DirichletSystem,
        storage: &mut Vec<f64>,
    ) -> Result<Vec<[f64; 2]>, SolveFailure> {
        let DirichletSystem { values, mut rhs } = system;
        let factor = self
            .cholesky()?
            .factor(self.pattern, &values, std::mem::take(storage))?;
        drop(values);
        let solved = factor.solve_in_place(&mut rhs, 2);
        *storage = factor.into_storage();
        solved?;
        let n = self.pattern.vertex_count();
        Ok((0..n).map(|i| [rhs[i], rhs[n + i]]).collect())
    }

    /// [`Self::dirichlet_system`] then [`Self::solve_system`] with fresh storage.
    pub(crate) fn solve_dirichlet(
        &self,
        couplings: &[[f64; 3]],
        fixed: &[bool],
        targets: &[[f64; 2]],
        positive_weights: bool,
    ) -> Result<Vec<[f64; 2]>, SolveFailure> {
        let system = self.dirichlet_system(couplings, fixed, targets, positive_weights)?;
        self.solve_system(system, &mut Vec::new())
    }
}

/// An assembled Dirichlet system on the shared pattern.
pub(crate) struct DirichletSystem {
    /// Matrix values (upper triangle, identity rows at fixed vertices).
    values: Vec<f64>,
    /// Right-hand side, two column-major columns.
    rhs: Vec<f64>,
}

/// The face whose edge lengths are closest to equal (Choi et al.'s "most
/// regular triangle"): minimises `Σ_k |l_k / (l_0 + l_1 + l_2) − 1/3|`. Ties go
/// to the lowest face index.
pub(crate) fn most_regular_face(positions: &[Vec3], triangles: &[[u32; 3]]) -> usize {
    let scores: Vec<f64> = triangles
        .par_iter()
        .map(|t| {
            let p = [
                &positions[t[0] as usize],
                &positions[t[1] as usize],
                &positions[t[2] as usize],
            ];
            let l = [
                (p[1] - p[2]).norm(),
                (p[2] - p[0]).norm(),
                (p[0] - p[1]).norm(),
            ];
            let sum = l[0] + l[1] + l[2];
            let score = l.iter().map(|x| (x / sum - 1.0 / 3.0).abs()).sum::<f64>();
            if score.is_finite() {
                score
            } else {
                f64::INFINITY
            }
        })
        .collect();
    let mut best = 0;
    for (f, &s) in scores.iter().enumerate() {
        if s < scores[best] {
            best = f;
        }
    }
    best
}

/// Fixed-vertex mask and targets for the three corners of `face`.
pub(crate) fn triangle_boundary(
    n: usize,
    face: [u32; 3],
    corners: [[f64; 2]; 3],
) -> (Vec<bool>, Vec<[f64; 2]>) {
    let mut fixed = vec![false; n];
    let mut targets = vec![[0.0; 2]; n];
    for k in 0..3 {
        fixed[face[k] as usize] = true;
        targets[face[k] as usize] = corners[k];
    }
    (fixed, targets)
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Centres the planar map and rescales it so that the big triangle (near the
/// north pole) and the innermost triangle (near the south pole) have the same
/// mean edge length in their own stereographic charts (Choi et al., "optimal
/// big triangle size"). The innermost face minimises `Σ |z|` over its corners,
/// the big face excluded; ties go to the lowest face index.
pub(crate) fn centre_and_balance_scale(z: &mut [[f64; 2]], triangles: &[[u32; 3]], big: usize) {
    centre_plane(z);
    let modulus = |p: [f64; 2]| p[0].hypot(p[1]);
    let mut inner = None;
    let mut best = f64::INFINITY;
    for (f, t) in triangles.iter().enumerate() {
        if f == big {
            continue;
        }
        let s = modulus(z[t[0] as usize]) + modulus(z[t[1] as usize]) + modulus(z[t[2] as usize]);
        if s < best {
            best = s;
            inner = Some(f);
        }
    }
    let Some(inner) = inner else { return };
    let mean_side = |p: [[f64; 2]; 3]| {
        (distance(p[0], p[1]) + distance(p[1], p[2]) + distance(p[2], p[0])) / 3.0
    };
    let b = triangles[big];
    let north = mean_side([z[b[0] as usize], z[b[1] as usize], z[b[2] as usize]]);
    // The south chart coordinate of z is w = 1 / conj(z) = z / |z|².
    let w = |p: [f64; 2]| {
        let r2 = p[0] * p[0] + p[1] * p[1];
        [p[0] / r2, p[1] / r2]
    };
    let t = triangles[inner];
    let south = mean_side([
        w(z[t[0] as usize]),
        w(z[t[1] as usize]),
        w(z[t[2] as usize]),
    ]);
    let scale = (south / north).sqrt();
    if scale.is_finite() && scale > 0.0 {
        z.par_iter_mut().for_each(|p| {
            p[0] *= scale;
            p[1] *= scale;
        });
    }
}

/// Number of faces other than `big` that are not clockwise in the plane
/// (see the module docs for why clockwise is right).
pub(crate) fn planar_folds(z: &[[f64; 2]], triangles: &[[u32; 3]], big: usize) -> usize {
    triangles
        .par_iter()
        .enumerate()
        .filter(|(f, t)| {
            if *f == big {
                return false;
            }
            let (a, b, c) = (z[t[0] as usize], z[t[1] as usize], z[t[2] as usize]);
            let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            cross >= 0.0 || cross.is_nan()
        })
        .count()
}
