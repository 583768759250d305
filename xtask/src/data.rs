//! `cargo xtask data`: regenerate the bundled meshes in `data/`.
//!
//! The meshes are defined in code (`empiquency::bundled`), so `data/` is only a
//! cache of them; a test of the root package checks the files are byte-identical
//! to what this task writes.

use anyhow::{Context, Result};

/// Writes every bundled mesh into `data/` atomically.
pub fn run() -> Result<()> {
    let dir = empiq_corpus::workspace_root().join("data");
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
