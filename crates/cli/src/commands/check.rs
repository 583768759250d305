//! `empiq check MESH`: a verdict for scripts. Exit 0 when the mesh is a valid
//! closed genus-0 surface, 2 when it is not (every reason listed), 1 when the
//! file cannot be read at all.

use std::path::PathBuf;

use super::Context;
use super::info::{print_summary, summarise};
use crate::failure::{Failure, Outcome};
use crate::load::MeshInput;
use crate::output::{print_json, say};

/// Check that a mesh is a closed, manifold, connected genus-0 surface.
#[derive(clap::Args)]
#[command(
    after_help = "Exit codes: 0 valid, 2 not a closed genus-0 surface (or malformed), 1 unreadable.\n\nExample:\n  empiq check scan.stl --weld\n  empiq check scan.stl --weld=1e-6 --json"
)]
pub struct Args {
    /// The mesh (.obj, .ply, .off, .stl).
    pub mesh: PathBuf,
    #[command(flatten)]
    pub input: MeshInput,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs `empiq check`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    let summary = match summarise(&args.mesh, &args.input) {
        Ok(s) => s,
        Err(Failure { code: 1, message }) => return Err(Failure::other(message)),
        Err(f) => return Err(f),
    };
    if args.json {
        print_json(&summary);
    } else if summary.valid {
        if !context.quiet {
            say!(
                "{}: valid closed genus-0 surface ({} vertices, {} faces)",
                summary.file,
                summary.vertices,
                summary.faces
            );
            for w in &summary.warnings {
                say!("  warning: {w}");
            }
        }
    } else if !context.quiet {
        print_summary(&summary);
    } else {
        // Quiet: the verdict's reasons are the error, on stderr.
        for p in &summary.problems {
            eprintln!("empiq: {}: {p}", summary.file);
        }
    }
    Ok(if summary.valid { 0 } else { 2 })
}
