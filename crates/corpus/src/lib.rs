//! Test corpora: folders of meshes described by a `MANIFEST.tsv`. Test support,
//! not published: it depends on no other crate, so the tests of every layer can
//! use it without pointing up the stack.
//!
//! The shared corpus of real meshes lives outside the repository (at
//! `../shared/data` from the workspace root) and is never copied into it. Tests,
//! `cargo xtask verify` and the benchmarks find it here, parse its manifest, and
//! decide what to do when it is absent: skip with a notice on a user's fresh
//! clone, fail under `CI=true`.

use std::path::{Path, PathBuf};

/// What a loader must conclude about a corpus mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Expect {
    /// Loads and validates as a closed genus-0 surface.
    Accept,
    /// Validates only after welding equal vertices.
    AcceptAfterWeld,
    /// Must be refused; the manifest's reason is kept.
    Reject,
}

/// One row of a `MANIFEST.tsv`.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The file, relative to the corpus folder.
    pub path: PathBuf,
    /// A human name.
    pub name: String,
    /// Vertex count (after welding for `accept-after-weld`).
    pub vertices: usize,
    /// Face count.
    pub faces: usize,
    /// The genus column as written (`0`, `1`, `n/a (…)`).
    pub genus: String,
    /// The verdict.
    pub expect: Expect,
    /// Why a `reject` mesh is refused (`-` otherwise).
    pub reject_reason: String,
    /// The free-text notes column ("" when the manifest has none).
    pub notes: String,
}

/// A parsed manifest with the folder it describes.
#[derive(Clone, Debug)]
pub struct Corpus {
    /// The folder holding `MANIFEST.tsv`.
    pub root: PathBuf,
    /// Its rows, in file order.
    pub entries: Vec<Entry>,
}

impl Corpus {
    /// Reads `root/MANIFEST.tsv`. Columns are found by their header names.
    pub fn open(root: impl AsRef<Path>) -> Result<Corpus, String> {
        let root = root.as_ref().to_path_buf();
        let manifest = root.join("MANIFEST.tsv");
        let text = std::fs::read_to_string(&manifest)
            .map_err(|e| format!("{}: {e}", manifest.display()))?;
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or("").split('\t').collect();
        let column = |name: &str| {
            header
                .iter()
                .position(|h| *h == name)
                .ok_or_else(|| format!("{}: no column {name:?}", manifest.display()))
        };
        let (c_path, c_name, c_v, c_f, c_genus, c_expect, c_reason) = (
            column("path")?,
            column("name")?,
            column("vertices")?,
            column("faces")?,
            column("genus")?,
            column("expect")?,
            column("reject_reason")?,
        );
        let c_notes = header.iter().position(|h| *h == "notes");
        let mut entries = Vec::new();
        for (i, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
            let cells: Vec<&str> = line.split('\t').collect();
            let cell = |c: usize| {
                cells.get(c).copied().ok_or_else(|| {
                    format!("{}: line {}: too few columns", manifest.display(), i + 2)
                })
            };
            let number = |c: usize| -> Result<usize, String> {
                cell(c)?
                    .parse()
                    .map_err(|e| format!("{}: line {}: bad count: {e}", manifest.display(), i + 2))
            };
            let expect = match cell(c_expect)? {
                "accept" => Expect::Accept,
                "accept-after-weld" => Expect::AcceptAfterWeld,
                "reject" => Expect::Reject,
                other => {
                    return Err(format!(
                        "{}: line {}: unknown expect {other:?}",
                        manifest.display(),
                        i + 2
                    ));
                }
            };
            entries.push(Entry {
                path: PathBuf::from(cell(c_path)?),
                name: cell(c_name)?.to_owned(),
                vertices: number(c_v)?,
                faces: number(c_f)?,
                genus: cell(c_genus)?.to_owned(),
                expect,
                reject_reason: cell(c_reason)?.to_owned(),
                notes: c_notes
                    .and_then(|c| cells.get(c))
                    .map_or_else(String::new, |n| (*n).to_owned()),
            });
        }
        Ok(Corpus { root, entries })
    }

    /// The absolute path of an entry's file.
    pub fn file(&self, entry: &Entry) -> PathBuf {
        self.root.join(&entry.path)
    }
}

/// The workspace root: the folder above this crate's manifest that holds `Cargo.lock`.
pub fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .find(|p| p.join("Cargo.lock").exists())
        .unwrap_or(here)
        .to_path_buf()
}

/// Where the shared corpus should be: `../shared/data` from the workspace root.
pub fn shared_data_dir() -> PathBuf {
    workspace_root().join("..").join("shared").join("data")
}

/// The shared corpus folder, for tests. Absent: prints a notice and returns
/// `None`, or panics when the environment variable `CI` is `true` (CI always has it).
pub fn shared_data_for_tests(test: &str) -> Option<PathBuf> {
    let dir = shared_data_dir();
    if dir.join("MANIFEST.tsv").exists() {
        return Some(dir);
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!(
            "{test}: the shared corpus is missing at {} and CI=true",
            dir.display()
        );
    }
    // Straight to the stderr handle: the test harness captures `eprintln!`,
    // and a skip that nobody sees would look like a pass.
    use std::io::Write;
    let _ = writeln!(
        std::io::stderr(),
        "notice: {test} skipped: no shared corpus at {}",
        dir.display()
    );
    None
}

/// The shared corpus with its manifest parsed, for tests (see
/// [`shared_data_for_tests`]).
pub fn shared_corpus_for_tests(test: &str) -> Option<Corpus> {
    shared_data_for_tests(test).map(|dir| Corpus::open(&dir).unwrap_or_else(|e| panic!("{e}")))
}
