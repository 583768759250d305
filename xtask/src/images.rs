//! `cargo xtask images`: regenerate the README's figures in `docs/images/`.
//!
//! The figures are the ones `empiq demo` writes, so this runs the demo (a
//! release build of the CLI) into a scratch folder and copies the PNGs. The
//! renderer is deterministic, so an unchanged pipeline gives identical files.

use std::path::Path;
use std::process::Command;

use anyhow::{Context, Result, bail};

/// The figures the README shows.
const FIGURES: [&str; 3] = ["imfs.png", "progressive.png", "filter.png"];

/// Runs the demo and copies its figures into `docs/images/`.
pub fn run(root: &Path) -> Result<()> {
    let scratch = root.join("target").join("xtask-images");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let status = Command::new(cargo)
        .current_dir(root)
        .args([
            "run",
            "--quiet",
            "--release",
            "-p",
            "empiq-cli",
            "--",
            "demo",
            "-q",
            "-o",
        ])
        .arg(&scratch)
        .status()
        .context("running `empiq demo`")?;
    if !status.success() {
        bail!("`empiq demo` failed ({status})");
    }
    let images = root.join("docs").join("images");
    std::fs::create_dir_all(&images).with_context(|| format!("creating {}", images.display()))?;
    for name in FIGURES {
        let from = scratch.join(name);
        let to = images.join(name);
        std::fs::copy(&from, &to)
            .with_context(|| format!("copying {} to {}", from.display(), to.display()))?;
        println!("wrote {}", to.display());
    }
    Ok(())
}
