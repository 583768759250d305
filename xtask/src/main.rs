//! Project automation, run as `cargo xtask <task>`.
//!
//! - `data`: regenerate the bundled meshes in `data/` ([`data`]);
//! - `verify`: the whole pipeline over the datasets, checking what must hold ([`verify`]);
//! - `bench`: the benchmarks, recorded in `docs/PERFORMANCE.md` ([`mod@bench`]);
//! - `images`: regenerate the README's figures in `docs/images/` ([`images`]);
//! - `tidy`: the house rules on docs, comments and manifests ([`tidy`]);
//! - `paper`: rerun the paper's experiment and regenerate `docs/PAPER.md`'s figures and numbers ([`paper`]).
//!
//! xtask links the project's crates directly instead of shelling out to the
//! CLI, and keeps its own dependencies to anyhow and serde_json.

mod args;
mod bench;
mod data;
mod dataset;
mod images;
mod machine;
mod paper;
mod reason;
mod table;
mod tidy;
mod verify;

use std::process::ExitCode;

use anyhow::{Result, bail};

use crate::args::Args;

const USAGE: &str = "usage: cargo xtask <task> [options]

tasks:
  data      regenerate the bundled meshes in data/
  verify    run the pipeline over the datasets and check it ([--data DIR]... [--quick] [--json REPORT])
  bench     run the benchmarks and rewrite docs/PERFORMANCE.md ([--filter NAME] [--runs N] [--no-write])
  images    regenerate the README's figures in docs/images/ (runs `empiq demo`)
  paper     rerun the paper's experiment, regenerate docs/paper/ and docs/PAPER.md's table
  tidy      check the house rules: no narrative or machine paths in docs, module docs, used dependencies

`cargo xtask <task> --help` describes a task's options.";

fn main() -> Result<ExitCode> {
    let mut args = std::env::args().skip(1);
    let task = args.next();
    let rest = Args::new(args.collect());
    match task.as_deref() {
        Some("data") => {
            rest.finish(USAGE)?;
            data::run()?;
            Ok(ExitCode::SUCCESS)
        }
        Some("images") => {
            rest.finish(USAGE)?;
            images::run(&empiq_corpus::workspace_root())?;
            Ok(ExitCode::SUCCESS)
        }
        Some("paper") => {
            rest.finish(USAGE)?;
            paper::run(&empiq_corpus::workspace_root())?;
            Ok(ExitCode::SUCCESS)
        }
        Some("tidy") => {
            rest.finish(USAGE)?;
            tidy::run(&empiq_corpus::workspace_root())?;
            Ok(ExitCode::SUCCESS)
        }
        Some("verify") => verify::run(rest),
        Some("bench") => bench::run(rest),
        Some(bench::CASE_TASK) => bench::run_case(rest),
        Some("--help" | "-h" | "help") | None => {
            println!("{USAGE}");
            Ok(ExitCode::SUCCESS)
        }
        Some(other) => bail!("unknown task {other:?}\n\n{USAGE}"),
    }
}
