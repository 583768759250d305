//! The whole job of `decompose` and `demo`: read, validate, parametrise, sift.
//!
//! Before long runs it prints what the run will cost, and it refuses a dense
//! envelope whose matrix would not fit the memory budget, with a suggestion.

use std::path::Path;

use empiq_emd::{
    BiharmonicSolver, Decomposer, Decomposition, EmdOptions, EnvelopeKind, Signal, SolverChoice,
    resolve_solver,
};
use empiq_io::LoadedMesh;
use empiq_io::emq::{EmqFile, Provenance, SignalDescriptor};
use empiq_mesh::{SphereMesh, Vec3};
use empiq_sphere::{ParamOptions, SphericalParametrization};

use crate::commands::Context;
use crate::failure::Failure;
use crate::load::MeshInput;
use crate::preset::Preset;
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
    /// The preset the options came from, recorded in the `.emq`.
    pub preset: Option<Preset>,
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
    /// The preset the options came from.
    pub preset: Option<Preset>,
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
        let flips = param.report.quality.flipped_triangles;
        if flips > 0 && self.preset.is_some() {
            return Err(Failure::invalid(format!(
                "{}: the {} map ended with {flips} flipped triangles after {} sweeps; Kriging on \
                 a folded sphere is meaningless, so the paper preset does not sift on it: use \
                 --method conformal (fold-free) beside --preset paper",
                self.mesh_path.display(),
                param.report.method,
                param.report.iterations
            )));
        }
        if flips > 0 && !context.quiet {
            eprintln!(
                "warning: the parameter sphere has {} flipped triangles ({} method)",
                param.report.quality.flipped_triangles, param.report.method
            );
        }
        progress.phase("preparing the envelopes");
        let mut decomposer = Decomposer::new(&mesh, &param.positions, &self.emd)
            .map_err(|e| Failure::invalid(format!("{}: {e}", self.mesh_path.display())))?;
        let long_run = mesh.vertex_count() >= LONG_RUN_VERTICES && !context.quiet;
        if let Some(choice) = decomposer.solver_choice()
            && long_run
        {
            progress.println(&solver_line(&choice));
        }
        let mut first_sift_reported = false;
        let decompositions = decomposer
            .decompose_signal(&signal, &mut |p| {
                if long_run && !first_sift_reported && p.sifts_done == 1 {
                    first_sift_reported = true;
                    progress.println(&format!(
                        "the first sift took {:.1} s on this machine",
                        p.elapsed
                    ));
                }
                progress.update(p)
            })
            .map_err(|e| Failure::invalid(format!("{}: {e}", self.mesh_path.display())))?;
        progress.finish();
        if let Some(fallback) = decompositions.iter().find_map(|d| d.fallback.as_deref())
            && !context.quiet
        {
            eprintln!("note: {fallback}");
        }
        Ok(PipelineResult {
            mesh,
            loaded: read.loaded,
            param,
            signal,
            decompositions,
            preset: self.preset,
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
            EnvelopeKind::Biharmonic => {
                let sphere = self.emd.domain == empiq_emd::Domain::Sphere;
                let solver = resolve_solver(self.emd.solver, v, sphere);
                let need = match solver {
                    BiharmonicSolver::Direct | BiharmonicSolver::Auto => {
                        "its need follows from the symbolic analysis".to_owned()
                    }
                    other => format!("about {}", human_bytes(empiq_emd::modelled_bytes(other, v))),
                };
                (
                    format!(
                        "biharmonic envelope ({solver} solver{})",
                        approximate(solver)
                    ),
                    format!(
                        "{need}, within the limit of {}",
                        human_bytes(self.emd.max_solver_memory)
                    ),
                )
            }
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
            "estimate: {v} vertices, {} channel(s), {envelope}; {memory}; the time per sift is \
             reported once the first sift ends",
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
        file.preset = self.preset.map(|p| p.name().to_owned());
        if let SignalSpec::Property(name) = spec {
            file.signal = SignalDescriptor::Property { name: name.clone() };
        }
        Ok(file)
    }
}

/// What the biharmonic envelopes will use, once the solver is chosen: the
/// library's prediction, never a time (the progress line reports the measured
/// sift rate once sifting runs).
fn solver_line(choice: &SolverChoice) -> String {
    format!(
        "envelopes: {} solver{}, about {} (limit {})",
        choice.solver,
        approximate(choice.solver),
        human_bytes(choice.predicted_bytes),
        human_bytes(choice.limit)
    )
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
        let choice = |solver| SolverChoice {
            solver,
            predicted_bytes: 3 << 29,
            limit: 1 << 31,
        };
        let coarse = solver_line(&choice(BiharmonicSolver::Coarse));
        assert_eq!(
            coarse,
            "envelopes: coarse solver (approximate: within 3e-2 of the exact envelopes), about \
             1.5 GiB (limit 2.0 GiB)"
        );
        let iterative = solver_line(&choice(BiharmonicSolver::Iterative));
        assert_eq!(
            iterative,
            "envelopes: iterative solver, about 1.5 GiB (limit 2.0 GiB)"
        );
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
