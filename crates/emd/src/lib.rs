//! empiq-emd: empirical mode decomposition of per-vertex signals on meshes
//! parametrised over the unit sphere, without resampling.
//!
//! The pipeline (see `docs/EMD.md` for conventions, references and measured defaults):
//! a [`Signal`] gives channels (radius, xyz or arbitrary values); each channel is
//! sifted: local [`Extrema`] on the 1-ring graph with an exact (value, index)
//! tie-break, upper and lower [`Envelope`]s interpolating them, h ← h − mean, until a
//! [`StopRule`] holds; IMFs are extracted until the remainder has too few extrema, or no
//! fewer than the remainder before it.
//! The result, a [`Decomposition`], is lossless (Σ IMFs + residual = signal to
//! ≤ 1e-12·max|x|), deterministic (bit-identical for any rayon pool size) and
//! invariant under rotations of mesh and sphere.
//!
//! ```
//! use empiq_emd::{EmdOptions, Signal, decompose};
//! use empiq_mesh::{SphereMesh, SpherePositions, shapes};
//!
//! // A bumpy sphere: the planet's vertices, mapped radially onto the unit sphere
//! // (a star-shaped mesh needs no parametrisation; `empiq-sphere` maps any other).
//! let mesh = SphereMesh::from_soup(shapes::planet(3, 7)).unwrap();
//! let sphere = SpherePositions::from_directions(mesh.positions()).unwrap();
//! let radius = Signal::radius(&mesh, None).unwrap();
//! let x = &radius.channels[0].values;
//! let d = decompose(&mesh, &sphere, x, &EmdOptions::default(), &mut |_| {}).unwrap();
//! assert!(d.imf_count() >= 1);
//! assert!(d.reconstruction_error <= 1e-12 * x.iter().fold(0.0f64, |m, v| m.max(v.abs())));
//! ```
//!
//! This crate does no IO and defines no wire format; the io crate converts.

mod decompose;
pub mod envelope;
mod error;
mod extrema;
mod numeric;
mod options;
mod signal;
mod solver;
mod solver_plan;

pub use decompose::{
    Decomposer, Decomposition, EnsembleReport, EnvelopePair, ImfDiagnostics, PhaseTimes, Progress,
    StopReason, SurfaceDecomposer, decompose, decompose_signal, envelope_pair, find_extrema,
    weighted_sum,
};
pub use envelope::{Envelope, EnvelopeFit};
pub use error::{EmdError, ParseOptionError};
pub use extrema::{Extrema, ExtremaCount};
pub use numeric::acos_fast;
pub use options::{
    BiharmonicOptions, BiharmonicSolver, DEFAULT_MAX_DENSE_EXTREMA, DEFAULT_MAX_SOLVER_MEMORY,
    DEFAULT_SEED, DEFAULT_STOP, DenseOptions, Domain, EmdOptions, EnsembleMethod, EnsembleOptions,
    EnvelopeKind, EnvelopeOptions, ImfStop, LaplacianKind, NoiseDensity, RillingThresholds,
    StopRule,
};
pub use signal::{Channel, Signal, SignalGeometry};
pub use solver_plan::{
    DIRECT_MAX_VERTICES, SolverChoice, dense_envelope_bytes, dense_extrema_within, dense_run_bytes,
    human_bytes, modelled_bytes, parse_bytes, resolve_solver,
};
