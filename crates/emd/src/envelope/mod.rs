//! Envelopes: interchangeable interpolators behind one trait.
//!
//! Sifting only needs "a field over all vertices that equals these values at these
//! vertices". Keeping that behind [`Envelope`] (as ripgrep keeps regex engines behind
//! its matcher trait) lets the exact dense engines of the paper and the sparse
//! biharmonic engine that scales be swapped by a flag, compared on the same tests,
//! and lets engines keep state between sifts (factorisations, scratch buffers).

pub(crate) mod biharmonic;
pub(crate) mod coarse;
pub(crate) mod dense;
pub(crate) mod iterative;

pub(crate) use biharmonic::BiharmonicSystem;
pub use biharmonic::{Biharmonic, BiharmonicOperator};
pub use coarse::{CoarseBiharmonic, CoarseDomain};
pub use dense::{
    CubicChordKernel, DenseEnvelope, GreatCircleKernel, Kernel, KrigingLinear, RbfCubic,
};
pub use iterative::{BiharmonicCg, CgReport, IterativeOperator};
/// Tuning constants for the project's benchmarks and probes, behind the
/// `internals` feature: not part of the stable API.
#[cfg(feature = "internals")]
#[doc(hidden)]
pub use {coarse::BACKGROUND, iterative::ITERATIVE_FEW_CONSTRAINTS};

use crate::error::EmdError;
use crate::options::EnvelopeKind;

/// ‖approximate − reference‖₂ / ‖reference‖₂ (0 when both are zero): how the
/// envelopes of two engines for the same problem are compared (the iterative
/// against the direct biharmonic solve in tests, benches and `iterative_probe`).
pub fn relative_l2_difference(approximate: &[f64], reference: &[f64]) -> f64 {
    debug_assert_eq!(approximate.len(), reference.len());
    let difference: f64 = approximate
        .iter()
        .zip(reference)
        .map(|(a, b)| (a - b) * (a - b))
        .sum();
    let norm: f64 = reference.iter().map(|b| b * b).sum();
    if difference == 0.0 {
        0.0
    } else {
        (difference / norm.max(f64::MIN_POSITIVE)).sqrt()
    }
}

/// Rejects envelopes that are not finite or exceed max|z| + 100·(max z − min z): the
/// sign of a numerically singular operator (a badly graded mesh), not of a correct
/// biharmonic interpolant.
pub(crate) fn check_range(out: &[f64], values: &[f64]) -> Result<(), EmdError> {
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &z| {
            (a.min(z), b.max(z))
        });
    // A biharmonic interpolant overshoots its data by a modest factor of their spread;
    // a numerically singular solve is off by orders of magnitude.
    let bound = lo.abs().max(hi.abs()) * (1.0 + 1e-9) + 100.0 * (hi - lo);
    match out
        .iter()
        .position(|x| !(x.is_finite() && x.abs() <= bound))
    {
        None => Ok(()),
        Some(i) => Err(EmdError::SolverFailed {
            envelope: EnvelopeKind::Biharmonic,
            detail: format!(
                "envelope value {} at vertex {i} is far outside the data range [{lo}, {hi}]: the \
                 operator is numerically singular (badly graded mesh)",
                out[i]
            ),
        }),
    }
}

/// What an envelope fit did, beyond its values.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnvelopeFit {
    /// True when the system was singular or ill-conditioned and a nugget was added to
    /// its diagonal (interpolation is then exact only up to `max_interpolation_error`).
    pub regularised: bool,
    /// The nugget that was added (0 when not regularised).
    pub nugget: f64,
    /// max_i |e(v_i) − z_i| over the interpolated vertices, as evaluated.
    pub max_interpolation_error: f64,
}

/// An interpolator of scattered per-vertex values.
///
/// `fit` receives the extrema as ascending vertex ids with their values and writes a
/// field over all vertices into `out` (length V) that equals `values[i]` at
/// `vertices[i]`. Implementations must be deterministic: the same call gives the same
/// bits whatever the rayon pool size.
pub trait Envelope: Send {
    /// Which engine this is (its name is what `--envelope` accepts).
    fn kind(&self) -> EnvelopeKind;

    /// Interpolates `values` at `vertices` into `out`.
    fn fit(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<EnvelopeFit, EmdError>;

    /// A guess of the next fit's field (length V) from the sifting loop, for engines
    /// that iterate from a starting guess; the default ignores it. It must not change
    /// what the next fit returns beyond the engine's own tolerance.
    fn warm_start_hint(&mut self, _guess: &[f64]) {}

    /// An engine of the same kind and settings over the same shared setup
    /// (operator, factor pattern, points), with no state from earlier fits:
    /// what each trial of an ensemble runs with, so that a trial's result does
    /// not depend on which fits ran before it. `None` (the default) for engines
    /// that cannot start afresh; an ensemble over them is refused.
    fn fresh(&self) -> Option<Box<dyn Envelope>> {
        None
    }

    /// Forgets every earlier fit in place, keeping the buffers, so that the
    /// next fits return the same bits as a [`Envelope::fresh`] engine's: what
    /// lets an ensemble run its trials one after another on the same engines
    /// without allocating (and page-faulting) them again. Returns false (the
    /// default) for engines that cannot; the ensemble then builds fresh ones.
    fn reset(&mut self) -> bool {
        false
    }
}

/// The constrained vertices of a fit, as an ascending list and as per-vertex flags
/// kept in step. Engines compare it with the next fit's extrema to reuse work.
#[derive(Debug, Clone)]
pub(crate) struct ConstraintSet {
    flags: Vec<bool>,
    vertices: Vec<u32>,
}

impl ConstraintSet {
    /// No vertex of `n` constrained.
    pub(crate) fn new(n: usize) -> Self {
        Self {
            flags: vec![false; n],
            vertices: Vec::new(),
        }
    }

    /// Makes `vertices` (ascending ids) the set; returns whether it changed.
    pub(crate) fn replace(&mut self, vertices: &[u32]) -> bool {
        if self.vertices == vertices {
            return false;
        }
        for &v in &self.vertices {
            self.flags[v as usize] = false;
        }
        for &v in vertices {
            self.flags[v as usize] = true;
        }
        self.vertices.clear();
        self.vertices.extend_from_slice(vertices);
        true
    }

    /// Whether vertex `v` is constrained.
    #[inline]
    pub(crate) fn contains(&self, v: usize) -> bool {
        self.flags[v]
    }

    /// One flag per vertex.
    pub(crate) fn flags(&self) -> &[bool] {
        &self.flags
    }

    /// The constrained vertices, ascending.
    pub(crate) fn vertices(&self) -> &[u32] {
        &self.vertices
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_check_rejects_blown_up_envelopes_only() {
        let values = [1.0, 1.5, 0.5];
        assert!(check_range(&[0.2, 1.7, 0.9], &values).is_ok());
        assert!(check_range(&[1.5 + 99.0, 0.0], &values).is_ok());
        assert!(check_range(&[1.5 + 101.0, 0.0], &values).is_err());
        assert!(check_range(&[f64::NAN], &values).is_err());
        // Constant data: only rounding-level deviations pass.
        assert!(check_range(&[2.0, 2.0], &[2.0, 2.0]).is_ok());
        assert!(check_range(&[2.001], &[2.0, 2.0]).is_err());
    }
}
