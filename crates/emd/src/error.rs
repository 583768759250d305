//! Errors of the decomposition, in one enum so callers can match on the cause.
//!
//! Every variant names the offending element (vertex index, triangle index, option)
//! so that the CLI can tell the user what to fix without a debugger. Non-convergence
//! of sifting is *not* an error: it is a diagnostic in [`crate::ImfDiagnostics`].

use thiserror::Error;

/// What went wrong while preparing or running a decomposition.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum EmdError {
    /// The caller raised the cancel flag ([`crate::Decomposer::set_cancel_flag`]).
    #[error("the decomposition was cancelled")]
    Cancelled,
    /// Two inputs that must describe the same vertices have different lengths.
    #[error("{what} has {found} entries but the mesh has {expected} vertices")]
    LengthMismatch {
        /// Which input (for example "signal" or "sphere positions").
        what: &'static str,
        /// The mesh's vertex count.
        expected: usize,
        /// The input's length.
        found: usize,
    },
    /// An input value is NaN or infinite.
    #[error("{what} at vertex {index} is not finite ({value})")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The vertex index.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// The Laplacian or mass matrix of a mesh is unusable (degenerate triangles).
    #[error("the {domain} operator is degenerate at vertex {index}: {detail}")]
    DegenerateOperator {
        /// "sphere" or "surface".
        domain: &'static str,
        /// The vertex where the problem was found.
        index: usize,
        /// What is wrong.
        detail: String,
    },
    /// A dense envelope would need a matrix larger than the configured limit.
    #[error(
        "the {envelope} envelope would need a dense {count}x{count} system, above the limit of \
         {limit} extrema (raise max_dense_extrema or use the biharmonic envelope)"
    )]
    TooManyExtrema {
        /// The envelope engine.
        envelope: crate::EnvelopeKind,
        /// Number of extrema to interpolate.
        count: usize,
        /// The configured limit.
        limit: usize,
    },
    /// A solver's predicted memory exceeds the configured limit (checked before any
    /// numeric work).
    #[error(
        "{what} would need about {}, over the limit of {} ({suggestion})",
        crate::solver_plan::human_bytes(*predicted),
        crate::solver_plan::human_bytes(*limit)
    )]
    OverMemoryLimit {
        /// What would need the memory.
        what: &'static str,
        /// Its predicted peak, in bytes.
        predicted: u64,
        /// The limit, in bytes.
        limit: u64,
        /// What to do instead.
        suggestion: String,
    },
    /// A linear solve failed even after regularisation.
    #[error("the {envelope} envelope solve failed: {detail}")]
    SolverFailed {
        /// The envelope engine.
        envelope: crate::EnvelopeKind,
        /// What failed.
        detail: String,
    },
    /// An option is out of range.
    #[error("invalid option {name}: {detail}")]
    InvalidOption {
        /// The option's name.
        name: &'static str,
        /// Why it is invalid.
        detail: String,
    },
    /// Positions were requested from a signal that is not geometric (arbitrary values).
    #[error("a {kind} signal does not describe positions; only radius and xyz signals do")]
    NotGeometric {
        /// The signal kind.
        kind: &'static str,
    },
    /// The number of channels given to rebuild positions does not match the signal.
    #[error("expected {expected} channels to rebuild positions, got {found}")]
    ChannelCount {
        /// Channels of the signal.
        expected: usize,
        /// Channels given.
        found: usize,
    },
}

/// A `--stop`, `--envelope` or `--domain` string that could not be parsed.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("cannot parse {what} {input:?}: {detail}")]
pub struct ParseOptionError {
    /// What was being parsed ("stopping rule", "envelope", "domain").
    pub what: &'static str,
    /// The input text.
    pub input: String,
    /// Why it was rejected, with the accepted syntax.
    pub detail: String,
}

impl EmdError {
    /// The same error with its vertex index taken through `vertex`: from the
    /// numbering an engine or a piece of the mesh works in to the caller's.
    pub(crate) fn renumbered(self, vertex: impl Fn(usize) -> usize) -> Self {
        match self {
            EmdError::NonFinite { what, index, value } => EmdError::NonFinite {
                what,
                index: vertex(index),
                value,
            },
            EmdError::DegenerateOperator {
                domain,
                index,
                detail,
            } => EmdError::DegenerateOperator {
                domain,
                index: vertex(index),
                detail,
            },
            other => other,
        }
    }
}
