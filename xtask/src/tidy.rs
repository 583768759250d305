//! `cargo xtask tidy`: the house rules that a reviewer would otherwise check by eye.
//!
//! - Docs and comments describe what is: no development narrative (the word for a
//!   working sitting, "since we", "we tried"), no numbers of the project's own
//!   tracker (a bare `#N`, "issue N"), no absolute paths of a development machine.
//!   Public references such as `trimesh#675` and device paths such as `/dev/stdout`
//!   are fine.
//! - Every workspace dependency is used by some member.
//! - Every Rust source file opens with a `//!` module doc that says why it exists.
//!
//! The checks read files only, so the test that runs them (below) is fast.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

/// Folders and files the text rules apply to, relative to the workspace root.
const CHECKED: [&str; 7] = [
    "README.md",
    "docs",
    "crates",
    "xtask",
    "src",
    "tests",
    "examples",
];

/// This file, which spells out the rules it checks, is not checked by them.
const RULE_BOOK: &str = "xtask/src/tidy.rs";

/// Phrases of development narrative, matched case-insensitively (in two halves,
/// kept for readability of the list).
const NARRATIVE: [(&str, &str); 4] = [
    ("sess", "ion"),
    ("since ", "we"),
    ("we ", "tried"),
    ("this ", "time we"),
];

/// Absolute path prefixes of development machines.
const MACHINE_PATHS: [&str; 5] = ["/work/", "/home/", "/Users/", "/tmp/", "C:\\"];

/// One broken rule: where and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Finding {
    /// File, relative to the workspace root.
    pub file: PathBuf,
    /// 1-based line, 0 for a rule about the whole file.
    pub line: usize,
    /// What is wrong.
    pub problem: String,
}

impl std::fmt::Display for Finding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.file.display(), self.line, self.problem)
    }
}

/// `cargo xtask tidy`: prints every finding; fails when there is one.
pub fn run(root: &Path) -> Result<()> {
    let findings = check(root)?;
    for f in &findings {
        eprintln!("{f}");
    }
    if !findings.is_empty() {
        bail!("{} tidy finding(s)", findings.len());
    }
    println!("tidy: no findings");
    Ok(())
}

/// Every finding in the workspace at `root`.
pub fn check(root: &Path) -> Result<Vec<Finding>> {
    let mut findings = Vec::new();
    for entry in CHECKED {
        for file in files_under(&root.join(entry))? {
            let relative = file.strip_prefix(root).unwrap_or(&file).to_path_buf();
            if relative == Path::new(RULE_BOOK) {
                continue;
            }
            let ext = file.extension().and_then(|e| e.to_str()).unwrap_or("");
            if !matches!(ext, "rs" | "md" | "toml") {
                continue;
            }
            let text = std::fs::read_to_string(&file)
                .with_context(|| format!("reading {}", file.display()))?;
            findings.extend(text_findings(&relative, &text));
            if ext == "rs" && !opens_with_module_doc(&text) {
                findings.push(Finding {
                    file: relative,
                    line: 0,
                    problem: "does not open with a `//!` module doc".into(),
                });
            }
        }
    }
    findings.extend(unused_workspace_dependencies(root)?);
    Ok(findings)
}

/// Files under `path` (or `path` itself), sorted, skipping `target` folders.
fn files_under(path: &Path) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    if path.is_file() {
        files.push(path.to_path_buf());
        return Ok(files);
    }
    if !path.is_dir() {
        return Ok(files);
    }
    let mut stack = vec![path.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in
            std::fs::read_dir(&dir).with_context(|| format!("listing {}", dir.display()))?
        {
            let p = entry?.path();
            if p.is_dir() {
                if p.file_name().is_some_and(|n| n != "target") {
                    stack.push(p);
                }
            } else {
                files.push(p);
            }
        }
    }
    files.sort();
    Ok(files)
}

/// The narrative, tracker-number and machine-path findings of one file's text.
pub fn text_findings(file: &Path, text: &str) -> Vec<Finding> {
    let mut findings = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let mut problem = |p: String| {
            findings.push(Finding {
                file: file.to_path_buf(),
                line: i + 1,
                problem: p,
            });
        };
        let lower = line.to_lowercase();
        for (a, b) in NARRATIVE {
            let phrase = format!("{a}{b}");
            if lower.contains(&phrase) {
                problem(format!(
                    "development narrative ({phrase:?}); history lives in git"
                ));
            }
        }
        if let Some(n) = tracker_number(&lower) {
            problem(format!(
                "tracker number ({n:?}); say what the rule is instead"
            ));
        }
        for prefix in MACHINE_PATHS {
            if line.contains(prefix) {
                problem(format!("absolute machine path ({prefix:?})"));
            }
        }
    }
    findings
}

/// A tracker reference in a lower-cased line: "issue 12", "issues 3", or a `#12`
/// that is not part of a name (`trimesh#675`) or a colour (`#1f77b4`).
fn tracker_number(lower: &str) -> Option<String> {
    let bytes = lower.as_bytes();
    for word in ["issue ", "issues ", "issue #", "task "] {
        let mut from = 0;
        while let Some(at) = lower[from..].find(word) {
            let start = from + at;
            let end = start + word.len();
            let before_ok = start == 0 || !bytes[start - 1].is_ascii_alphanumeric();
            if before_ok && bytes.get(end).is_some_and(u8::is_ascii_digit) {
                let digits = lower[end..].bytes().take_while(u8::is_ascii_digit).count();
                return Some(lower[start..end + digits].to_owned());
            }
            from = end;
        }
    }
    for (i, _) in lower.match_indices('#') {
        let before = i.checked_sub(1).map(|j| bytes[j]);
        let after: String = lower[i + 1..]
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric())
            .collect();
        let named = before.is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
        let colour = after.len() >= 3 && after.chars().any(|c| c.is_ascii_alphabetic());
        if !named && !colour && !after.is_empty() && after.chars().all(|c| c.is_ascii_digit()) {
            return Some(format!("#{after}"));
        }
    }
    None
}

/// Whether the first non-blank line of a Rust file is a `//!` doc.
fn opens_with_module_doc(text: &str) -> bool {
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .is_some_and(|l| l.starts_with("//!"))
}

/// `[workspace.dependencies]` entries that no member's manifest uses.
fn unused_workspace_dependencies(root: &Path) -> Result<Vec<Finding>> {
    let manifest = std::fs::read_to_string(root.join("Cargo.toml"))?;
    let declared = workspace_dependency_names(&manifest);
    let mut members = vec![manifest.clone()];
    for folder in ["crates", "xtask"] {
        for file in files_under(&root.join(folder))? {
            if file.file_name().is_some_and(|n| n == "Cargo.toml") {
                members.push(std::fs::read_to_string(&file)?);
            }
        }
    }
    // The root manifest's own [package] dependencies count; its declarations do not.
    let root_package = manifest
        .split("[workspace.dependencies]")
        .next()
        .unwrap_or("")
        .to_owned()
        + manifest.split("[package]").nth(1).unwrap_or("");
    members[0] = root_package;
    Ok(declared
        .into_iter()
        .filter(|name| !members.iter().any(|m| uses_workspace_dependency(m, name)))
        .map(|name| Finding {
            file: PathBuf::from("Cargo.toml"),
            line: 0,
            problem: format!("workspace dependency {name:?} is used by no member"),
        })
        .collect())
}

/// The names declared in a manifest's `[workspace.dependencies]` table.
fn workspace_dependency_names(manifest: &str) -> Vec<String> {
    let Some(table) = manifest.split("[workspace.dependencies]").nth(1) else {
        return Vec::new();
    };
    table
        .lines()
        .take_while(|l| !l.trim_start().starts_with('['))
        .filter_map(|l| {
            let l = l.trim();
            if l.is_empty() || l.starts_with('#') {
                return None;
            }
            l.split(['=', '.']).next().map(|n| n.trim().to_owned())
        })
        .filter(|n| !n.is_empty())
        .collect()
}

/// Whether a member manifest takes `name` from the workspace.
fn uses_workspace_dependency(manifest: &str, name: &str) -> bool {
    manifest.lines().any(|l| {
        let l = l.trim();
        l.strip_prefix(name).is_some_and(|rest| {
            let rest = rest.trim_start();
            rest.starts_with(".workspace") || (rest.starts_with('=') && rest.contains("workspace"))
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_workspace_is_tidy() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let findings = check(root).unwrap();
        let listed: Vec<String> = findings.iter().map(ToString::to_string).collect();
        assert!(findings.is_empty(), "tidy findings:\n{}", listed.join("\n"));
    }

    #[test]
    fn narrative_tracker_numbers_and_machine_paths_are_found() {
        let file = Path::new("docs/X.md");
        let bad = [
            format!("Measured this {}{}.", NARRATIVE[0].0, NARRATIVE[0].1),
            "See issue 21 for the figures.".to_owned(),
            "Done in #21.".to_owned(),
            format!("The data is in {}shared/data.", MACHINE_PATHS[0]),
        ];
        for line in &bad {
            assert_eq!(text_findings(file, line).len(), 1, "{line}");
        }
        let fine = [
            "trimesh#675 describes the bug.",
            "The colour #1f77b4 is blue.",
            "Write to /dev/stdout.",
            "#[derive(Debug)]",
            "## Heading 2",
            "the tissue 3 layers",
        ];
        for line in fine {
            assert!(text_findings(file, line).is_empty(), "{line}");
        }
    }

    #[test]
    fn module_docs_and_unused_dependencies_are_found() {
        assert!(opens_with_module_doc("\n//! Why.\nfn f() {}"));
        assert!(!opens_with_module_doc("use std::io;\n"));
        let manifest = "[workspace.dependencies]\nrayon = \"1\"\nserde = { version = \"1\" }\n\n[package]\nname = \"x\"\n";
        assert_eq!(workspace_dependency_names(manifest), ["rayon", "serde"]);
        assert!(uses_workspace_dependency("rayon.workspace = true", "rayon"));
        assert!(uses_workspace_dependency(
            "serde = { workspace = true, features = [\"derive\"] }",
            "serde"
        ));
        assert!(!uses_workspace_dependency(
            "serde_json.workspace = true",
            "serde"
        ));
    }
}
