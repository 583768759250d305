//! README.md's "Using it" block is a test: every `empiq` line in it runs, as
//! written, against the real binary.
//!
//! The block is read from README.md when the test runs, so a line added,
//! changed or removed there is what runs. The lines run in order in an empty
//! folder that holds copies of the corpus meshes under the names the README
//! uses (`bunny.obj`, `scan.stl`, `holes.obj`); earlier lines make the files later ones
//! read. A trailing `# comment` is stripped. Each line must exit 0 (the only
//! exit codes the block documents are `check`'s, and its mesh is valid), and
//! every file a line names that did not exist before it ran must exist and be
//! non-empty afterwards.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::{root, shared, stderr, stdout, temp_dir};

/// The README's input names and the corpus meshes (under ../shared/data) they stand for.
const INPUTS: &[(&str, &str)] = &[
    ("bunny.obj", "genus0/odedstein-meshes/bunny.obj"),
    ("scan.stl", "genus0_after_merge/vtk-data/Vase.stl"),
    (
        "holes.obj",
        "negative/common-3d-test-models/stanford-bunny.obj",
    ),
];

/// Extensions of the files a command line can name.
const FILE_EXTENSIONS: &[&str] = &[
    "obj", "ply", "off", "stl", "emq", "png", "npy", "csv", "glb", "html",
];

/// The lines of the first fenced block after the `## Using it` heading,
/// continuation lines (`\` at the end) joined, comments and blank lines dropped.
fn using_it_lines(readme: &str) -> Vec<String> {
    let mut lines = readme.lines();
    lines
        .by_ref()
        .find(|l| l.trim() == "## Using it")
        .expect("README.md has a \"## Using it\" section");
    let opening = lines
        .by_ref()
        .find(|l| l.trim_start().starts_with("```") || l.starts_with("## "))
        .expect("the \"Using it\" section has a fenced block");
    assert!(
        opening.trim_start().starts_with("```"),
        "the \"Using it\" section has no fenced block before {opening:?}"
    );
    let mut commands = Vec::new();
    let mut pending = String::new();
    let mut closed = false;
    for line in lines {
        if line.trim_start().starts_with("```") {
            closed = true;
            break;
        }
        let line = strip_comment(line);
        if let Some(head) = line.trim_end().strip_suffix('\\') {
            pending.push_str(head);
            pending.push(' ');
            continue;
        }
        pending.push_str(line);
        let command = pending.trim().to_owned();
        pending.clear();
        if !command.is_empty() {
            commands.push(command);
        }
    }
    assert!(closed, "the \"Using it\" block is not closed");
    commands
}

/// The line without a trailing `# comment` (a `#` at the start of a word, outside quotes).
fn strip_comment(line: &str) -> &str {
    let mut quote = None;
    let mut previous = ' ';
    for (i, c) in line.char_indices() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == '\'' || c == '"' => quote = Some(c),
            None if c == '#' && previous.is_whitespace() => return &line[..i],
            None => {}
        }
        previous = c;
    }
    line
}

/// Splits a command line into words the way a shell does for plain words and
/// single- or double-quoted ones (no expansions, which the block does not use).
fn words(line: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut word = String::new();
    let mut in_word = false;
    let mut quote = None;
    for c in line.chars() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => word.push(c),
            None if c == '\'' || c == '"' => {
                quote = Some(c);
                in_word = true;
            }
            None if c.is_whitespace() => {
                if in_word {
                    words.push(std::mem::take(&mut word));
                    in_word = false;
                }
            }
            None => {
                word.push(c);
                in_word = true;
            }
        }
    }
    assert!(quote.is_none(), "unbalanced quote in {line:?}");
    if in_word {
        words.push(word);
    }
    words
}

/// Whether a word names a file (by its extension).
fn names_a_file(word: &str) -> bool {
    !word.starts_with('-')
        && Path::new(word)
            .extension()
            .is_some_and(|e| FILE_EXTENSIONS.iter().any(|x| e.eq_ignore_ascii_case(x)))
}

#[test]
fn the_parser_finds_the_block_strips_comments_and_joins_lines() {
    let text = "# t\n\n## Using it\n\nSome words.\n\n```sh\nempiq a x.obj  # one # two\n\n# only a comment\nempiq b 'a # b.obj' \\\n  --c d\n```\n\nempiq not-in-block\n";
    let lines = using_it_lines(text);
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert_eq!(lines[0], "empiq a x.obj");
    assert_eq!(
        words(&lines[1]),
        vec!["empiq", "b", "a # b.obj", "--c", "d"]
    );
    assert!(names_a_file("smooth.ply") && !names_a_file("--imfs") && !names_a_file("1-6"));
}

#[test]
fn every_line_of_the_readme_usage_block_runs() {
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md is readable");
    let lines = using_it_lines(&readme);
    assert!(!lines.is_empty(), "the \"Using it\" block has no command");
    let Some(corpus) = shared("") else {
        return;
    };
    let dir = temp_dir("readme");
    for (name, relative) in INPUTS {
        let from = PathBuf::from(&corpus).join(relative);
        std::fs::copy(&from, dir.join(name))
            .unwrap_or_else(|e| panic!("copy {} to {name}: {e}", from.display()));
    }
    for line in &lines {
        let words = words(line);
        assert_eq!(
            words.first().map(String::as_str),
            Some("empiq"),
            "README \"Using it\" line does not run empiq: {line:?}"
        );
        let files: Vec<&String> = words[1..].iter().filter(|w| names_a_file(w)).collect();
        let made: Vec<&String> = files
            .iter()
            .copied()
            .filter(|f| !dir.join(f).exists())
            .collect();
        let out = Command::new(env!("CARGO_BIN_EXE_empiq"))
            .args(&words[1..])
            .current_dir(&dir)
            .output()
            .expect("the empiq binary runs");
        assert_eq!(
            out.status.code(),
            Some(0),
            "README line {line:?} failed\nstdout:\n{}\nstderr:\n{}",
            stdout(&out),
            stderr(&out)
        );
        for file in made {
            let size = std::fs::metadata(dir.join(file)).map_or(0, |m| m.len());
            assert!(
                size > 0,
                "README line {line:?} exited 0 but left {file} missing or empty\nstderr:\n{}",
                stderr(&out)
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
