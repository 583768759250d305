//! Which biharmonic solver a decomposition uses, and what it is predicted to need.
//!
//! The choice is a function of the mesh and the options alone, never of the
//! machine: `auto` takes the exact direct solver up to [`DIRECT_MAX_VERTICES`]
//! vertices and, beyond, the coarse solver on the sphere domain or the iterative
//! one on the surface. The memory limit (`BiharmonicOptions::max_memory`) only
//! refuses: when the chosen solver's predicted peak exceeds it, the decomposition
//! fails before any numeric work, naming the limit and the solvers that would fit.
//! So the same input and options give the same IMFs on a laptop and on a server,
//! or an error, never different numbers.
//!
//! Predictions: the direct solver's comes from its symbolic analysis
//! ([`crate::envelope::BiharmonicOperator::predicted_pair_bytes`]); the iterative
//! and coarse solvers' are per-vertex models ([`ITERATIVE_BYTES_PER_VERTEX`],
//! [`COARSE_BYTES_PER_VERTEX`]). docs/SOLVERS.md ("Choosing the solver") gives the
//! measurements behind each figure.

use crate::error::EmdError;
use crate::options::BiharmonicSolver;

/// Largest vertex count for which `auto` takes the direct solver. Up to here the
/// exact solve is fast and small (igea, 134k vertices: 3.6 s per noisy sift, three
/// factors of 0.26 GB); beyond, its time grows as V^1.5 and its fill as V^1.2
/// (537k vertices: 30 s per sift and 5 GB), while the coarse solver keeps every
/// vertex below about 98k and so saves nothing there. Every mesh of the shared
/// corpus (at most 134k vertices) takes the direct solver.
pub const DIRECT_MAX_VERTICES: usize = 150_000;

/// Peak memory of the iterative solver per vertex, measured (whole process) on
/// noisy igea: 2.0 KB at 537k vertices and 1.7 KB at 2.15M, plus what the
/// few-constraint path adds in the last IMFs (0.19 KB).
pub const ITERATIVE_BYTES_PER_VERTEX: u64 = 2_200;

/// Memory of the coarse solver per vertex, from its data structures: about 40
/// bytes per vertex kept (sphere positions, location hints, subset numbering),
/// and per fit about 1 KB per subset vertex (its triangulation, Q and factor),
/// the subset being up to a quarter of the mesh in the noisiest sifts.
pub const COARSE_BYTES_PER_VERTEX: u64 = 400;

/// The solver `requested` resolves to on a mesh of `vertices` vertices; `sphere`
/// says whether the envelopes live on the parameter sphere (the coarse solver
/// triangulates it, so it is available only there).
pub fn resolve_solver(
    requested: BiharmonicSolver,
    vertices: usize,
    sphere: bool,
) -> BiharmonicSolver {
    match requested {
        BiharmonicSolver::Auto if vertices <= DIRECT_MAX_VERTICES => BiharmonicSolver::Direct,
        BiharmonicSolver::Auto if sphere => BiharmonicSolver::Coarse,
        BiharmonicSolver::Auto => BiharmonicSolver::Iterative,
        other => other,
    }
}

/// The predicted peak bytes of a solver that is not direct on `vertices`.
pub fn modelled_bytes(solver: BiharmonicSolver, vertices: usize) -> u64 {
    let per_vertex = match solver {
        BiharmonicSolver::Coarse => COARSE_BYTES_PER_VERTEX,
        _ => ITERATIVE_BYTES_PER_VERTEX,
    };
    per_vertex.saturating_mul(vertices as u64)
}

/// The biharmonic solver a decomposer uses and what it is predicted to need.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SolverChoice {
    /// The solver the engines use: never `Auto`.
    pub solver: BiharmonicSolver,
    /// Its predicted peak bytes.
    pub predicted_bytes: u64,
    /// The limit the prediction was held to (`BiharmonicOptions::max_memory`).
    pub limit: u64,
}

impl SolverChoice {
    /// Checks the prediction against the limit: the choice, or an error that names
    /// the limit and the solvers whose prediction fits it on `vertices` vertices
    /// (`sphere`: whether the coarse solver is available).
    pub(crate) fn within_limit(self, vertices: usize, sphere: bool) -> Result<Self, EmdError> {
        if self.predicted_bytes <= self.limit {
            return Ok(self);
        }
        let mut fitting: Vec<String> = [BiharmonicSolver::Coarse, BiharmonicSolver::Iterative]
            .into_iter()
            .filter(|&s| s != self.solver && (sphere || s != BiharmonicSolver::Coarse))
            .filter(|&s| modelled_bytes(s, vertices) <= self.limit)
            .map(|s| {
                format!(
                    "--solver {s} (about {})",
                    human_bytes(modelled_bytes(s, vertices))
                )
            })
            .collect();
        let suggestion = if fitting.is_empty() {
            "raise the memory limit".to_owned()
        } else {
            let last = fitting.pop().expect("not empty");
            let alternatives = if fitting.is_empty() {
                last
            } else {
                format!("{} or {last}", fitting.join(", "))
            };
            format!("{alternatives} would fit; or raise the memory limit")
        };
        Err(EmdError::OverMemoryLimit {
            what: self.solver.describe(),
            predicted: self.predicted_bytes,
            limit: self.limit,
            suggestion,
        })
    }
}

/// `1.5 GiB`, `12.3 MiB` or `640 B` (powers of 1024), for messages.
pub fn human_bytes(bytes: u64) -> String {
    const UNITS: [&str; 5] = ["B", "KiB", "MiB", "GiB", "TiB"];
    let mut value = bytes as f64;
    let mut unit = 0;
    while value >= 1024.0 && unit + 1 < UNITS.len() {
        value /= 1024.0;
        unit += 1;
    }
    if unit == 0 {
        format!("{bytes} B")
    } else {
        format!("{value:.1} {}", UNITS[unit])
    }
}

/// Parses a byte count with an optional K, M, G or T suffix (powers of 1024),
/// as `--max-memory` takes it: `512`, `2K`, `1.5g`, `8G`.
pub fn parse_bytes(s: &str) -> Result<u64, String> {
    let s = s.trim();
    let (digits, shift) = match s.char_indices().last() {
        Some((i, c)) if c.is_ascii_alphabetic() => {
            let shift = match c.to_ascii_uppercase() {
                'K' => 10,
                'M' => 20,
                'G' => 30,
                'T' => 40,
                _ => return Err(format!("unknown size suffix in {s:?} (use K, M, G or T)")),
            };
            (&s[..i], shift)
        }
        _ => (s, 0),
    };
    let value: f64 = digits
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a size like 512M or 8G"))?;
    if !(value.is_finite() && value > 0.0) {
        return Err(format!("{s:?} is not a positive size"));
    }
    Ok((value * (1u64 << shift) as f64) as u64)
}

/// Bytes a decomposition with a dense envelope (Kriging, RBF) needs for `n`
/// extrema on `vertices` vertices: its system ([`dense_envelope_bytes`]) plus
/// about 64 bytes per vertex of signals, envelopes and adjacency.
pub fn dense_run_bytes(n: usize, vertices: usize) -> u64 {
    dense_envelope_bytes(n) + 64 * vertices as u64
}

/// Bytes of a dense envelope system (Kriging, RBF) for `n` extrema: `8 (n + 4)²`.
pub fn dense_envelope_bytes(n: usize) -> u64 {
    let m = n as u64 + 4;
    8 * m * m
}

/// The largest extrema count whose dense envelope system fits in `budget` bytes
/// (the inverse of [`dense_envelope_bytes`]), at least 1.
pub fn dense_extrema_within(budget: u64) -> usize {
    (((budget / 8) as f64).sqrt() as usize)
        .saturating_sub(4)
        .max(1)
}

#[cfg(test)]
mod tests {
    #[test]
    fn sizes_parse_with_suffixes() {
        assert_eq!(super::parse_bytes("512"), Ok(512));
        assert_eq!(super::parse_bytes("2K"), Ok(2048));
        assert_eq!(super::parse_bytes("1.5g"), Ok(3 << 29));
        assert!(super::parse_bytes("12Q").is_err());
        assert!(super::parse_bytes("-3M").is_err());
    }

    use super::*;

    #[test]
    fn sizes_print_in_binary_units_and_the_dense_budget_inverts_its_size() {
        assert_eq!(human_bytes(512), "512 B");
        assert_eq!(human_bytes(3 << 29), "1.5 GiB");
        for n in [2usize, 100, 4000, 150_000] {
            let budget = dense_envelope_bytes(n);
            assert_eq!(dense_extrema_within(budget), n);
            assert!(dense_envelope_bytes(dense_extrema_within(budget - 1)) < budget);
        }
    }

    #[test]
    fn auto_depends_on_the_vertex_count_and_the_domain_alone() {
        use BiharmonicSolver::*;
        assert_eq!(resolve_solver(Auto, DIRECT_MAX_VERTICES, true), Direct);
        assert_eq!(resolve_solver(Auto, DIRECT_MAX_VERTICES, false), Direct);
        assert_eq!(resolve_solver(Auto, DIRECT_MAX_VERTICES + 1, true), Coarse);
        assert_eq!(
            resolve_solver(Auto, DIRECT_MAX_VERTICES + 1, false),
            Iterative
        );
        for explicit in [Direct, Iterative, Coarse] {
            assert_eq!(resolve_solver(explicit, 10, true), explicit);
            assert_eq!(resolve_solver(explicit, 10_000_000, false), explicit);
        }
    }

    #[test]
    fn an_over_limit_prediction_names_the_solvers_that_fit() {
        let vertices = 1_000_000;
        let choice = SolverChoice {
            solver: BiharmonicSolver::Direct,
            predicted_bytes: 20 << 30,
            limit: 1 << 30,
        };
        // Coarse (0.4 GB) fits 1 GiB, iterative (2.2 GB) does not.
        let e = choice.within_limit(vertices, true).unwrap_err().to_string();
        assert!(
            e.contains("--solver coarse (about 381.5 MiB) would fit"),
            "{e}"
        );
        assert!(
            e.contains("would need about 20.0 GiB, over the limit of 1.0 GiB"),
            "{e}"
        );
        assert!(!e.contains("--solver iterative"), "{e}");
        // On the surface the coarse solver is no option.
        let e = choice
            .within_limit(vertices, false)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("raise the memory limit") && !e.contains("coarse"),
            "{e}"
        );
        let roomy = SolverChoice {
            limit: 20 << 30,
            ..choice
        };
        assert_eq!(roomy.within_limit(vertices, true).unwrap(), roomy);
    }
}
