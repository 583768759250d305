//! Test helpers shared by the integration tests: finding the shared mesh corpus.
//!
//! The corpus lives outside the repository (`../shared/data` from the workspace
//! root). A fresh clone without it skips with a notice; CI (CI=true) must have it.

#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};

/// The shared data folder, or `None` (with a printed notice) when it is absent.
/// Panics when it is absent and `CI=true`, because CI always provides it.
pub fn shared_data() -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .find(|d| d.join("Cargo.lock").exists())
        .expect("the workspace root (with Cargo.lock) is above the crate");
    let data = root.join("../shared/data");
    if data.join("MANIFEST.tsv").is_file() {
        return Some(data);
    }
    if std::env::var("CI").as_deref() == Ok("true") {
        panic!(
            "CI=true but the shared corpus is missing at {}",
            data.display()
        );
    }
    // Straight to the stderr handle: the test harness captures `eprintln!`,
    // and a skip that nobody sees would look like a pass.
    let _ = writeln!(
        std::io::stderr(),
        "notice: {} is absent; skipping the tests that need the shared meshes",
        data.display()
    );
    None
}
