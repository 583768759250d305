//! `decompose` and `demo` over the library's whole job ([`empiquency::job`]):
//! this module only displays what the job reports.
//!
//! Before long runs it prints what the run will cost, from the library's
//! predictions, and then the measured time of the first sift.

use std::ops::ControlFlow;
use std::path::Path;

use empiq_emd::{BiharmonicSolver, EnvelopeOptions, SolverChoice, human_bytes, resolve_solver};
use empiq_emq::{EmqFile, SignalDescriptor};
use empiquency::job::{self, Event, Job, Options, SignalSource};

use crate::commands::Context;
use crate::failure::Failure;
use crate::progress::SiftProgress;

/// Runs above this many vertices print their estimate first.
const LONG_RUN_VERTICES: usize = 100_000;

/// Runs the library's job on `mesh_path` with a progress display, and returns
/// its `.emq` contents (`spec` names the signal as the user gave it).
pub fn run(
    mesh_path: &Path,
    options: &Options,
    spec: &SignalSource,
    context: &Context,
) -> Result<(Job, EmqFile), Failure> {
    let progress = SiftProgress::new(context.quiet);
    let mut long_run = false;
    let mut first_sift_reported = false;
    let mut show = |event: &Event| match event {
        Event::Ready {
            vertices,
            channels,
            dense_extrema,
        } => {
            long_run = *vertices >= LONG_RUN_VERTICES && !context.quiet;
            if long_run {
                eprintln!(
                    "{}",
                    estimate(*vertices, *channels, *dense_extrema, options)
                );
            }
        }
        Event::Phase(name) => progress.phase(name),
        Event::Solver(choice) => {
            if long_run {
                progress.println(&solver_line(choice));
            }
        }
        Event::Sift(p) => {
            if long_run && !first_sift_reported && p.sifts_done == 1 {
                first_sift_reported = true;
                progress.println(&format!(
                    "the first sift took {:.1} s on this machine",
                    p.elapsed
                ));
            }
            progress.update(p)
        }
        Event::Warning(text) => {
            if !context.quiet {
                progress.println(&format!("warning: {text}"));
            }
        }
        Event::Note(text) => {
            if !context.quiet {
                progress.println(&format!("note: {text}"));
            }
        }
    };
    // The command line never stops a job early (Ctrl-C ends the process).
    let mut observe = |event: &Event| {
        show(event);
        ControlFlow::Continue(())
    };
    let result = job::decompose_file(mesh_path, options, Some(&mut observe));
    progress.finish();
    let job = result?;
    let descriptor = match spec {
        SignalSource::Property(name) => Some(SignalDescriptor::Property { name: name.clone() }),
        _ => None,
    };
    let file = job.to_emq(descriptor)?;
    Ok((job, file))
}

/// A line about what the run will cost, from the library's models.
fn estimate(v: usize, channels: usize, dense_extrema: Option<usize>, options: &Options) -> String {
    let emd = &options.emd;
    let (envelope, memory) = match emd.envelope {
        // The direct solver's need is known once its analysis ran (`solver_line`).
        EnvelopeOptions::Biharmonic(b) => {
            let sphere = b.domain == empiq_emd::Domain::Sphere;
            let solver = resolve_solver(b.solver, v, sphere);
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
                format!("{need}, within the limit of {}", human_bytes(b.max_memory)),
            )
        }
        other => (
            format!("{other} envelope"),
            format!(
                "about {} of memory",
                human_bytes(empiq_emd::dense_run_bytes(dense_extrema.unwrap_or(0), v))
            ),
        ),
    };
    format!(
        "estimate: {v} vertices, {channels} channel(s), {envelope}; {memory}; the time per sift \
         is reported once the first sift ends"
    )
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
}
