//! Printing results: one JSON object on stdout with `--json`, or aligned text.

use serde::Serialize;

/// Prints `value` as one JSON object on stdout.
pub fn print_json<T: Serialize>(value: &T) {
    match serde_json::to_string_pretty(value) {
        Ok(text) => println!("{text}"),
        Err(e) => eprintln!("empiq: cannot encode JSON: {e}"),
    }
}

/// Prints `label: value` lines with the labels aligned.
pub fn print_fields(fields: &[(&str, String)]) {
    let width = fields.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
    for (key, value) in fields {
        println!("{key:<width$}  {value}");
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
        println!("wrote {}", path.display());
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
