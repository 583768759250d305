//! The README's Rust example cannot go stale: its code block must be the text of
//! `examples/readme.rs` (after the module doc), and that example must run and
//! write what it says, run in a scratch folder beside a copy of `data/planet.obj`.

use std::path::Path;

/// `examples/readme.rs` itself, compiled into this test.
#[path = "../examples/readme.rs"]
mod example;

/// The first ```rust block of the README.
fn readme_rust_block(readme: &str) -> String {
    let start = readme
        .find("```rust\n")
        .expect("README.md has a ```rust block")
        + 8;
    let len = readme[start..].find("```").expect("the block is closed");
    readme[start..start + len].to_owned()
}

#[test]
fn the_readme_shows_the_example_file() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let example = std::fs::read_to_string(root.join("examples/readme.rs")).unwrap();
    let code: String = example
        .lines()
        .skip_while(|l| l.starts_with("//!") || l.is_empty())
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(readme_rust_block(&readme), code);
}

#[test]
fn the_readme_example_runs_and_writes_its_files() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("empiq-readme-example-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("data")).unwrap();
    std::fs::copy(root.join("data/planet.obj"), dir.join("data/planet.obj")).unwrap();
    // The example's relative paths resolve in the scratch folder. Only this test
    // depends on the working directory; the other reads by absolute paths.
    std::env::set_current_dir(&dir).unwrap();
    example::main().unwrap();
    let emq = empiquency::emq::read_emq(dir.join("planet.emq")).unwrap();
    let k = emq.channels[0].imf_count();
    assert!(
        k >= 2,
        "the planet has {k} IMFs; the example sets two gains"
    );
    let enhanced = empiquency::io::read_mesh(dir.join("planet-enhanced.ply")).unwrap();
    assert_eq!(enhanced.soup.positions.len(), emq.vertex_count());
    // The gains moved the surface: not the input mesh.
    let moved = enhanced
        .soup
        .positions
        .iter()
        .zip(&emq.positions)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0f64, f64::max);
    assert!(moved > 1e-6, "the enhanced mesh equals the input");
    std::fs::remove_dir_all(&dir).unwrap();
}
