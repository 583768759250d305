//! The whole job of `decompose` and `demo`: read, validate, parametrise, sift.
//!
//! Before long runs it prints what the run will cost, and it refuses a dense
//! envelope whose matrix would not fit the memory budget, with a suggestion.

use std::path::Path;

use empiq_emd::{
    BiharmonicSolver, Decomposer, Decomposition, EmdOptions, EnvelopeKind, Signal, SolverChoice,
};
use empiq_io::LoadedMesh;
use empiq_io::emq::{EmqFile, Provenance, SignalDescriptor};
use empiq_mesh::{SphereMesh, Vec3};
use empiq_sphere::{ParamOptions, SphericalParametrization};

use crate::commands::Context;
use crate::failure::Failure;
use crate::load::MeshInput;
use crate::progress::SiftProgress;
use crate::signal_spec::SignalSpec;

/// Runs above this many vertices print their estimate first.
const LONG_RUN_VERTICES: usize = 100_000;

/// What to run.
pub struct Pipeline<'a> {
    /// The mesh file.
    pub mesh_path: &'a Path,
    /// How to read it.
    pub input: &'a MeshInput,
    /// Parametrisation options.
    pub param: ParamOptions,
    /// Which signal.
    pub signal: &'a SignalSpec,
    /// `--centre`.
    pub centre: Option<Vec3>,
    /// Decomposition options.
    pub emd: EmdOptions,
    /// Bytes a dense envelope may use.
    pub memory_budget: u64,
}

/// Everything a run produced.
pub struct PipelineResult {
    /// The validated mesh.
    pub mesh: SphereMesh,
    /// The file as read.
    pub loaded: LoadedMesh,
    /// The parameter sphere.
    pub param: SphericalParametrization,
    /// The signal and how to rebuild positions from it.
    pub signal: Signal,
    /// One decomposition per channel.
    pub decompositions: Vec<Decomposition>,
}

impl Pipeline<'_> {
    /// Runs the pipeline.
    pub fn run(&self, context: &Context) -> Result<PipelineResult, Failure> {
        let (mesh, read) = self.input.read_sphere_mesh(self.mesh_path)?;
        let signal = self.signal.build(&mesh, &read.loaded, self.centre)?;
        self.check_budget(&mesh, &signal)?;
        if mesh.vertex_count() >= LONG_RUN_VERTICES && !context.quiet {
            eprintln!("{}", self.estimate(&mesh, &signal));
        }
        let progress = SiftProgress::new(context.quiet);
        progress.phase("parametrising onto the sphere");
        let param = empiq_sphere::parametrize(&mesh, &self.param)
            .map_err(|e| Failure::invalid(format!("{}: {e}", self.mesh_path.display())))?;
        if param.report.quality.flipped_triangles > 0 && !context.quiet {
            eprintln!(
                "warning: the parameter sphere has {} flipped triangles ({} method)",
                param.report.quality.flipped_triangles, param.report.method
            );
        }
        progress.phase("preparing the envelopes");
        let mut decomposer = Decomposer::new(&mesh, &param.positions, &self.emd)
            .map_err(|e| Failure::invalid(format!("{}: {e}", self.mesh_path.display())))?;
        if let Some(choice) = decomposer.solver_choice()
            && mesh.vertex_count() >= LONG_RUN_VERTICES
            && !context.quiet
        {
            progress.println(&solver_line(&choice, mesh.vertex_count()));
        }
        let decompositions = decomposer
            .decompose_signal(&signal, &mut |p| progress.update(p))
            .map_err(|e| Failure::invalid(format!("{}: {e}", self.mesh_path.display())))?;
        progress.finish();
        Ok(PipelineResult {
            mesh,
            loaded: read.loaded,
            param,
            signal,
            decompositions,
        })
    }

    /// Refuses a dense envelope that cannot fit, before any expensive work.
    fn check_budget(&self, mesh: &SphereMesh, signal: &Signal) -> Result<(), Failure> {
        if self.emd.envelope == EnvelopeKind::Biharmonic {
            return Ok(());
        }
        for channel in &signal.channels {
            let extrema =
                empiq_emd::find_extrema(mesh, &channel.values).map_err(Failure::invalid)?;
            let n = extrema.maxima.len().max(extrema.minima.len());
            let bytes = dense_matrix_bytes(n);
            if bytes > self.memory_budget {
                return Err(Failure::invalid(format!(
                    "the {} envelope of channel {:?} needs a dense {n}×{n} matrix ({}), over the \
                     memory limit of {}; use --envelope biharmonic (sparse, scales to millions of \
                     vertices) or raise --max-memory",
                    self.emd.envelope,
                    channel.name,
                    human_bytes(bytes),
                    human_bytes(self.memory_budget)
                )));
            }
        }
        Ok(())
    }

    /// A line about what the run will cost.
    fn estimate(&self, mesh: &SphereMesh, signal: &Signal) -> String {
        let v = mesh.vertex_count();
        let (envelope, memory) = match self.emd.envelope {
            // The direct solver's need is known once its analysis ran (`solver_line`).
            EnvelopeKind::Biharmonic => (
                format!(
                    "biharmonic envelope ({} solver, direct only within {})",
                    self.emd.solver,
                    human_bytes(self.emd.max_solver_memory)
                ),
                format!(
                    "beyond it the coarse solver needs about {} on the sphere, the iterative one \
                     about {}",
                    solver_memory(BiharmonicSolver::Coarse, v),
                    solver_memory(BiharmonicSolver::Iterative, v)
                ),
            ),
            other => {
                let n = signal
                    .channels
                    .first()
                    .and_then(|c| empiq_emd::find_extrema(mesh, &c.values).ok())
                    .map_or(0, |e| e.maxima.len().max(e.minima.len()));
                (
                    format!("{other} envelope"),
                    format!(
                        "about {} of memory",
                        human_bytes(dense_matrix_bytes(n) + 64 * v as u64)
                    ),
                )
            }
        };
        format!(
            "estimate: {v} vertices, {} channel(s), {envelope}; {memory}; the progress bar \
             shows the sift rate and an ETA",
            signal.channels.len(),
        )
    }
}

impl PipelineResult {
    /// The `.emq` contents of this run.
    pub fn to_emq(&self, spec: &SignalSpec) -> Result<EmqFile, Failure> {
        let provenance = Provenance {
            tool_version: format!("empiq {}", env!("CARGO_PKG_VERSION")),
            input_file: self.loaded.path.as_ref().map(|p| p.display().to_string()),
            created: empiq_io::emq::creation_time_now(),
        };
        let options = &self.decompositions[0].options;
        let mut file = EmqFile::from_parts(
            &self.mesh,
            &self.param,
            &self.signal,
            &self.decompositions,
            options,
            provenance,
        )?;
        if let SignalSpec::Property(name) = spec {
            file.signal = SignalDescriptor::Property { name: name.clone() };
        }
        Ok(file)
    }
}

/// Memory of the iterative biharmonic solver per vertex, measured (peak resident, whole
/// process) on noisy igea: 2.0 KB at 537k vertices, 1.7 KB at 2.15M in the dense
/// regime, plus what the few-constraint path adds in the last IMFs (the −L multigrid,
/// its work vectors and the columns: 0.19 KB per vertex on igea).
const ITERATIVE_BYTES_PER_VERTEX: u64 = 2_200;

/// Memory of the coarse solver per vertex, from its data structures: about 40 bytes
/// per vertex kept (sphere positions, location hints, subset numbering), and per fit
/// about 1 KB per subset vertex (its triangulation, Q and factor), the subset being
/// up to a quarter of the mesh in the noisiest sifts.
const COARSE_BYTES_PER_VERTEX: u64 = 400;

/// The expected memory of a solver that is not direct on `vertices`, for people.
fn solver_memory(solver: BiharmonicSolver, vertices: usize) -> String {
    let per_vertex = match solver {
        BiharmonicSolver::Coarse => COARSE_BYTES_PER_VERTEX,
        _ => ITERATIVE_BYTES_PER_VERTEX,
    };
    human_bytes(per_vertex * vertices as u64)
}

/// Seconds per sift of `solver` on `vertices`, from the `scale-sift` benches (noisy
/// igea, first IMF, 2 cores; docs/PERFORMANCE.md): coarse 0.38 s at 134k vertices,
/// 0.47 s at 537k and 1.26 s at 2.15M (a line through them); iterative 3.23 s at
/// 134k growing as V^1.29; direct 3.6 s at 134k growing as V^1.52. Sifts with few
/// extrema take the iterative solver several times longer.
fn seconds_per_sift(solver: BiharmonicSolver, vertices: usize) -> f64 {
    let v = vertices as f64;
    let relative = v / 134_345.0;
    match solver {
        BiharmonicSolver::Coarse => 0.326 + 0.433e-6 * v,
        BiharmonicSolver::Iterative => 3.23 * relative.powf(1.29),
        BiharmonicSolver::Direct | BiharmonicSolver::Auto => 3.6 * relative.powf(1.52),
    }
}

/// What the biharmonic envelopes will use, once the solver is chosen.
fn solver_line(choice: &SolverChoice, vertices: usize) -> String {
    format!(
        "{}; a sift takes about {:.1} s on 2 cores",
        memory_part(choice, vertices),
        seconds_per_sift(choice.solver, vertices)
    )
}

/// The solver and its expected memory.
fn memory_part(choice: &SolverChoice, vertices: usize) -> String {
    let limit = human_bytes(choice.limit);
    let direct = choice.direct_bytes.map(human_bytes);
    let solver = choice.solver;
    if let (BiharmonicSolver::Direct, Some(bytes)) = (solver, &direct) {
        return format!("envelopes: direct solver, about {bytes} (limit {limit})");
    }
    let line = format!(
        "envelopes: {solver} solver{}, about {}",
        approximate(solver),
        solver_memory(solver, vertices)
    );
    match direct {
        Some(bytes) => format!(
            "{line} (the direct solver would need {bytes}, over the limit of {limit}; raise \
             --max-memory to use it)"
        ),
        None => line,
    }
}

/// Says so when the solver is approximate by design.
fn approximate(solver: BiharmonicSolver) -> &'static str {
    match solver {
        BiharmonicSolver::Coarse => " (approximate: within 3e-2 of the exact envelopes)",
        _ => "",
    }
}

/// Bytes of a dense envelope system for `n` extrema: `8 (n + 4)²`.
pub fn dense_matrix_bytes(n: usize) -> u64 {
    let m = n as u64 + 4;
    8 * m * m
}

/// The largest extrema count whose dense system fits in `budget` bytes.
pub fn dense_extrema_within(budget: u64) -> usize {
    (((budget / 8) as f64).sqrt() as usize)
        .saturating_sub(4)
        .max(1)
}

/// Half the physical memory (from /proc/meminfo), or 4 GiB when unknown.
pub fn default_memory_budget() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|l| l.starts_with("MemTotal:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<u64>().ok())
        })
        .map_or(4 << 30, |kb| kb * 1024 / 2)
}

/// Parses a byte count with an optional K, M, G or T suffix (powers of 1024).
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

/// `1.5 GiB`-style text.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_solver_line_says_which_solver_is_approximate() {
        let choice = |solver, direct_bytes| SolverChoice {
            solver,
            direct_bytes,
            limit: 1 << 30,
        };
        let coarse = solver_line(&choice(BiharmonicSolver::Coarse, Some(3 << 30)), 1_000_000);
        assert!(
            coarse.starts_with("envelopes: coarse solver (approximate")
                && coarse.contains("over the limit"),
            "{coarse}"
        );
        let iterative = solver_line(&choice(BiharmonicSolver::Iterative, None), 1_000_000);
        assert!(
            iterative.starts_with("envelopes: iterative solver, about")
                && !iterative.contains("approximate"),
            "{iterative}"
        );
        // The time per sift follows the benches: the coarse solver at 2.15M vertices
        // within 10% of its measured 1.26 s, the iterative one at 537k of its 18.1 s.
        let coarse_2m = seconds_per_sift(BiharmonicSolver::Coarse, 2_149_490);
        assert!((coarse_2m / 1.26 - 1.0).abs() < 0.1, "{coarse_2m}");
        let iterative_537k = seconds_per_sift(BiharmonicSolver::Iterative, 537_374);
        assert!(
            (iterative_537k / 18.1 - 1.0).abs() < 0.1,
            "{iterative_537k}"
        );
        assert!(coarse.ends_with("s on 2 cores"), "{coarse}");
    }

    #[test]
    fn sizes_parse_with_suffixes() {
        assert_eq!(parse_bytes("512"), Ok(512));
        assert_eq!(parse_bytes("2K"), Ok(2048));
        assert_eq!(parse_bytes("1.5g"), Ok(3 << 29));
        assert!(parse_bytes("12Q").is_err());
        assert!(parse_bytes("-3M").is_err());
    }

    #[test]
    fn dense_budget_inverts_the_matrix_size() {
        for n in [2usize, 100, 4000, 150_000] {
            let budget = dense_matrix_bytes(n);
            assert_eq!(dense_extrema_within(budget), n);
            assert!(dense_matrix_bytes(dense_extrema_within(budget - 1)) < budget);
        }
    }
}
