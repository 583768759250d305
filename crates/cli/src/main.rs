//! The `empiq` command line: parse arguments, run one subcommand, map the
//! outcome to an exit code (0 success, 2 invalid input, 1 any other failure).

mod commands;
mod emq_view;
mod failure;
mod load;
mod output;
mod pipeline;
mod progress;

use clap::{CommandFactory, Parser, Subcommand};

/// Empirical mode decomposition of closed genus-0 triangle meshes.
#[derive(Parser)]
#[command(
    name = "empiq",
    version,
    about = "Empirical mode decomposition of closed genus-0 triangle meshes",
    propagate_version = true
)]
struct Cli {
    /// Worker threads for parallel steps (default: all cores). Results do not depend on it.
    #[arg(long, global = true, value_name = "N")]
    threads: Option<usize>,
    /// Print nothing but errors (and --json output); no progress bars.
    #[arg(short, long, global = true)]
    quiet: bool,
    /// Refuse to overwrite an existing output file (streams such as - and FIFOs are still written).
    #[arg(long, global = true)]
    no_clobber: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    Info(commands::info::Args),
    Check(commands::check::Args),
    Param(commands::param::Args),
    Decompose(commands::decompose::Args),
    Reconstruct(commands::reconstruct::Args),
    Filter(commands::filter::Args),
    Export(commands::export::Args),
    Render(commands::render::Args),
    View(commands::view::Args),
    Demo(commands::demo::Args),
    Completions(CompletionsArgs),
    Man(ManArgs),
}

/// Print a shell completion script on stdout (e.g. `empiq completions bash > ~/.local/share/bash-completion/completions/empiq`).
#[derive(clap::Args)]
struct CompletionsArgs {
    /// The shell.
    shell: clap_complete::Shell,
}

/// Print the manual page (roff) on stdout (e.g. `empiq man > empiq.1; man ./empiq.1`).
#[derive(clap::Args)]
struct ManArgs {}

/// Writes `bytes` to stdout, as an outcome.
fn print_bytes(bytes: &[u8]) -> failure::Outcome {
    use std::io::Write;
    std::io::stdout()
        .write_all(bytes)
        .map_err(|e| failure::Failure::other(format!("standard output: {e}")))?;
    Ok(0)
}

fn main() {
    // Known before parsing, so that an argument error is reported as JSON too.
    let json = std::env::args_os().skip(1).any(|a| a == "--json");
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(),
        Err(e) => {
            if json {
                let text = e.to_string();
                let first = text.lines().next().unwrap_or_default();
                failure::print_json_failure(2, "usage", first.trim_start_matches("error: "));
            }
            let _ = e.print();
            std::process::exit(2);
        }
    };
    if let Some(threads) = cli.threads
        && let Err(e) = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.max(1))
            .build_global()
    {
        eprintln!("empiq: cannot start {threads} threads: {e}");
        std::process::exit(1);
    }
    if cli.no_clobber {
        empiq_io::atomic::set_overwrite(empiq_io::atomic::Overwrite::Refuse);
    }
    let context = commands::Context { quiet: cli.quiet };
    let outcome = match cli.command {
        Command::Info(args) => commands::info::run(&args, &context),
        Command::Check(args) => commands::check::run(&args, &context),
        Command::Param(args) => commands::param::run(&args, &context),
        Command::Decompose(args) => commands::decompose::run(&args, &context),
        Command::Reconstruct(args) => commands::reconstruct::run(&args, &context),
        Command::Filter(args) => commands::filter::run(&args, &context),
        Command::Export(args) => commands::export::run(&args, &context),
        Command::Render(args) => commands::render::run(&args, &context),
        Command::View(args) => commands::view::run(&args, &context),
        Command::Demo(args) => commands::demo::run(&args, &context),
        Command::Completions(args) => {
            let mut script = Vec::new();
            clap_complete::generate(args.shell, &mut Cli::command(), "empiq", &mut script);
            print_bytes(&script)
        }
        Command::Man(ManArgs {}) => {
            let mut page = Vec::new();
            clap_mangen::Man::new(Cli::command())
                .render(&mut page)
                .map_err(|e| failure::Failure::other(e.to_string()))
                .and_then(|()| print_bytes(&page))
        }
    };
    std::process::exit(match outcome {
        Ok(code) => code,
        Err(failure) => {
            if json {
                let kind = if failure.code == 2 {
                    "invalid-input"
                } else {
                    "other"
                };
                failure::print_json_failure(failure.code, kind, &failure.message);
            }
            failure.report()
        }
    });
}
