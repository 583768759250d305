//! The fuzz corpora as ordinary tests: every file of `fuzz/corpus/TARGET/` goes
//! through the same invariant as the libFuzzer target of that name
//! (`fuzz/src/checks.rs`), so a regression fails here without a fuzzer.

#[path = "../fuzz/src/checks.rs"]
mod checks;

use std::path::Path;

use empiquency::io::MeshFormat;

/// Runs `check` on every file of the corpus of `target`; returns how many.
fn replay(target: &str, check: impl Fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut count = 0;
    let mut entries: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        let bytes = std::fs::read(&path).unwrap();
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| check(&bytes)));
        assert!(outcome.is_ok(), "{} fails its invariant", path.display());
        count += 1;
    }
    count
}

#[test]
fn the_mesh_reader_corpora_keep_their_invariants() {
    for (target, format) in [
        ("read_obj", MeshFormat::Obj),
        ("read_ply", MeshFormat::Ply),
        ("read_off", MeshFormat::Off),
        ("read_stl", MeshFormat::Stl),
    ] {
        let n = replay(target, |b| checks::mesh_roundtrip(b, format));
        assert!(n >= 1, "{target}: an empty corpus");
    }
}

#[test]
fn the_soup_corpus_keeps_its_invariant() {
    assert!(replay("soup", checks::soup_from_bytes) >= 1);
}

#[test]
fn the_emq_corpus_keeps_its_invariant() {
    assert!(replay("decode_emq", checks::emq_roundtrip) >= 1);
}

#[test]
fn the_parser_corpus_keeps_its_invariants() {
    assert!(replay("parsers", checks::parsers) >= 1);
}
