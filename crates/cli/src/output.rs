//! Printing results: one JSON object on stdout with `--json`, or aligned text.

use std::io::Write;

use serde::Serialize;

/// `println!` on stdout, except that a closed pipe (`empiq info x.emq | head -1`)
/// ends the process quietly with the status a SIGPIPE would give, 141, and any
/// other write error ends it with status 1 and a message; `println!` panics on both.
macro_rules! say {
    () => {
        $crate::output::say_line(format_args!(""))
    };
    ($($arg:tt)*) => {
        $crate::output::say_line(format_args!($($arg)*))
    };
}
pub(crate) use say;

/// The line behind [`say!`].
pub fn say_line(line: std::fmt::Arguments) {
    if let Err(e) = writeln!(std::io::stdout().lock(), "{line}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(141);
        }
        eprintln!("empiq: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}

/// Prints `value` as one JSON object on stdout.
pub fn print_json<T: Serialize>(value: &T) {
    match serde_json::to_string_pretty(value) {
        Ok(text) => say!("{text}"),
        Err(e) => eprintln!("empiq: cannot encode JSON: {e}"),
    }
}

/// Prints `label: value` lines with the labels aligned.
pub fn print_fields(fields: &[(&str, String)]) {
    let width = fields.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
    for (key, value) in fields {
        say!("{key:<width$}  {value}");
    }
}

/// Prints notes on stderr as `empiq: note: ...`, unless `quiet`.
pub fn print_notes(notes: &[String], quiet: bool) {
    if !quiet {
        for note in notes {
            eprintln!("empiq: note: {note}");
        }
    }
}

/// Prints `wrote PATH` unless `quiet`, or the output is standard output (`-`),
/// whose bytes must stay the file's alone.
pub fn report_written(path: &std::path::Path, quiet: bool) {
    if !quiet && !empiq_io::is_standard_stream(path) {
        say!("wrote {}", path.display());
    }
}

/// Writes a picture as PNG through the same writer as every other output
/// (atomic for a regular file, `-` is stdout, links written through,
/// `--no-clobber` honoured).
pub fn write_png(
    path: &std::path::Path,
    image: &empiq_render::Image,
) -> Result<(), crate::failure::Failure> {
    Ok(empiq_io::atomic::write_bytes(path, &image.encode_png())?)
}
