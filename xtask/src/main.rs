//! Project automation, run as `cargo xtask <task>`.
//!
//! - `data`: regenerate the bundled meshes in `data/`.
//!
//! xtask links the project's crates directly instead of shelling out to the
//! CLI, and keeps its own dependencies to a minimum.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("data") => data(),
        Some(other) => bail!("unknown task {other:?}\n\n{USAGE}"),
        None => {
            println!("{USAGE}");
            Ok(())
        }
    }
}

const USAGE: &str = "usage: cargo xtask <task>

tasks:
  data      regenerate the bundled meshes in data/";

/// The workspace root (the folder holding `Cargo.lock`).
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives one level below the workspace root")
        .to_path_buf()
}

fn data() -> Result<()> {
    let dir = workspace_root().join("data");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    for mesh in &empiquency::bundled::BUNDLED {
        let bytes = empiquency::bundled::bundled_bytes(mesh)?;
        let path = dir.join(mesh.file_name);
        empiquency::io::atomic::write_atomic(&path, |w| std::io::Write::write_all(w, &bytes))
            .with_context(|| format!("writing {}", path.display()))?;
        println!(
            "wrote {} ({} bytes): {}",
            path.display(),
            bytes.len(),
            mesh.description
        );
    }
    Ok(())
}
