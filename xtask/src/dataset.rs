//! Which folders of meshes `cargo xtask verify` checks.
//!
//! A dataset is a folder with a `MANIFEST.tsv` in the shared corpus's format.
//! The repository's own `data/` holds only generated meshes and no manifest, so
//! its manifest is made in memory from the generators
//! (`empiquency::bundled::BUNDLED`): the counts then come from the code, and
//! verify checks that the files on disk still match it.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use empiq_corpus::{Corpus, Entry, Expect, shared_data_dir, workspace_root};

/// A named corpus.
pub struct Dataset {
    /// How reports name it (`bundled`, `shared`, or the folder given).
    pub name: String,
    /// Its manifest and folder.
    pub corpus: Corpus,
}

/// The datasets to verify: `data/` plus every `--data` folder, or plus
/// `../shared/data` when no folder is given and it exists. Under `CI=true` a
/// missing shared corpus is an error, since CI always has it.
pub fn discover(extra: &[String]) -> Result<Vec<Dataset>> {
    let mut out = vec![bundled()?];
    if extra.is_empty() {
        let shared = shared_data_dir();
        if shared.join("MANIFEST.tsv").exists() {
            out.push(open("shared", &shared)?);
        } else if std::env::var("CI").is_ok_and(|v| v == "true") {
            bail!(
                "the shared corpus is missing at {} and CI=true",
                shared.display()
            );
        } else {
            eprintln!(
                "notice: no shared corpus at {}; verifying data/ only",
                shared.display()
            );
        }
    }
    for dir in extra {
        out.push(open(dir, Path::new(dir))?);
    }
    Ok(out)
}

fn open(name: &str, dir: &Path) -> Result<Dataset> {
    let corpus = Corpus::open(dir).map_err(|e| anyhow!(e))?;
    Ok(Dataset {
        name: name.to_owned(),
        corpus,
    })
}

/// The repository's `data/`: its own manifest if it has one, else one made
/// from the generators of the bundled meshes.
pub fn bundled() -> Result<Dataset> {
    let root = workspace_root().join("data");
    if root.join("MANIFEST.tsv").exists() {
        return open("bundled", &root);
    }
    let entries = empiquency::bundled::BUNDLED
        .iter()
        .map(|mesh| {
            let soup = (mesh.generate)();
            Entry {
                path: PathBuf::from(mesh.file_name),
                name: mesh.description.to_owned(),
                vertices: soup.vertex_count(),
                faces: soup.face_count(),
                genus: "0".to_owned(),
                expect: Expect::Accept,
                reject_reason: "-".to_owned(),
                notes: String::new(),
            }
        })
        .collect();
    std::fs::metadata(&root).with_context(|| format!("the bundled data at {}", root.display()))?;
    Ok(Dataset {
        name: "bundled".to_owned(),
        corpus: Corpus { root, entries },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bundled_manifest_lists_every_generated_mesh_as_accept() {
        let data = bundled().unwrap();
        assert_eq!(
            data.corpus.entries.len(),
            empiquency::bundled::BUNDLED.len()
        );
        for entry in &data.corpus.entries {
            assert_eq!(entry.expect, Expect::Accept);
            assert!(data.corpus.file(entry).exists(), "{:?}", entry.path);
            // Closed genus 0: V - E + F = 2 with E = 3F/2.
            assert_eq!(2 * entry.vertices, entry.faces + 4, "{:?}", entry.path);
        }
    }

    #[test]
    fn a_missing_data_folder_is_an_error() {
        assert!(discover(&["/nonexistent".to_owned()]).is_err());
    }

    #[test]
    fn a_folder_without_a_manifest_is_an_error_naming_it() {
        let e = open("x", Path::new("/nonexistent/folder"))
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("/nonexistent/folder"), "{e}");
    }
}
