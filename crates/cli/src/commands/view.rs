//! `empiq view IN.emq -o OUT.html`: the interactive viewer, one self-contained
//! page that works offline (`empiquency::viewer` builds it; this module reads
//! the file, writes the page through empiq-io's atomic writer and reports).

use std::path::{Path, PathBuf};

use empiq_emq::EmqFile;
use empiquency::viewer::{ViewerOptions, viewer_html};

use super::Context;
use crate::emq_view;
use crate::failure::{Failure, Outcome};
use crate::output::print_json;

/// Write an interactive HTML viewer: IMF gain sliders, colour maps, the parameter sphere; offline.
#[derive(clap::Args)]
#[command(
    after_help = "The page embeds three.js and the decomposition (float32, about 6e-8 of the\nbounding box) and fetches nothing. Open it in a browser with WebGL.\n\nExamples:\n  empiq view bunny.emq -o bunny.html\n  empiq view bunny.emq -o - > bunny.html"
)]
pub struct Args {
    /// The .emq file.
    pub input: PathBuf,
    /// The page to write (.html), or - for standard output.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The page's title [default: the input mesh's file name].
    #[arg(long)]
    pub title: Option<String>,
    /// Print a summary (output, bytes, vertices, IMFs, notes) as one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// Writes the viewer page of `file` to `path`: its size in bytes and the notes.
pub fn write_page(
    file: &EmqFile,
    path: &Path,
    options: &ViewerOptions,
) -> Result<(usize, Vec<String>), Failure> {
    let (html, notes) = viewer_html(file, options)?;
    empiq_io::atomic::write_bytes(path, html.as_bytes())?;
    Ok((html.len(), notes))
}

/// Runs `empiq view`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    if args.json && empiq_io::is_standard_stream(&args.output) {
        return Err(Failure::invalid(
            "--json and -o - both want standard output; write the page to a file",
        ));
    }
    let file = emq_view::read(&args.input)?;
    let options = ViewerOptions {
        title: args.title.clone(),
        ..ViewerOptions::default()
    };
    let (bytes, notes) = write_page(&file, &args.output, &options)?;
    crate::output::print_notes(&notes, context.quiet);
    if args.json {
        print_json(&serde_json::json!({
            "output": args.output.display().to_string(),
            "bytes": bytes,
            "vertices": file.vertex_count(),
            "faces": file.face_count(),
            "imfs": file.max_imf_count(),
            "notes": notes,
        }));
    } else {
        crate::output::report_written(&args.output, context.quiet);
    }
    Ok(0)
}
