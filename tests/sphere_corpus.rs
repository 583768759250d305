//! Every `accept` mesh of the shared corpus maps onto the sphere without a
//! flipped triangle with the default (conformal) method: the parametrisation's
//! fold-free requirement, checked on real scans and models rather than procedural shapes.
//!
//! Why here, in the root package: loading needs `empiq-io`, which sits above
//! `empiq-sphere`. In debug builds only meshes under 20,000 vertices run (to
//! keep the suite short); `EMPIQ_FULL_CORPUS=1` (or a release build) runs all.
//! The corpus is `../shared/data` next to the workspace root; without it the
//! test prints a notice and passes, except under `CI=true`, where it fails.

use std::path::{Path, PathBuf};

use empiq_mesh::{SphereMesh, weld};
use empiq_sphere::{ParamOptions, parametrize};

const DEBUG_VERTEX_LIMIT: usize = 20_000;

fn workspace_root() -> PathBuf {
    let mut dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    while !dir.join("Cargo.lock").exists() {
        assert!(
            dir.pop(),
            "no Cargo.lock above {}",
            env!("CARGO_MANIFEST_DIR")
        );
    }
    dir
}

/// One manifest row we use: path, vertex count and whether it needs welding.
struct Entry {
    path: String,
    vertices: usize,
    weld: bool,
}

fn accepted_entries(manifest: &str) -> Vec<Entry> {
    manifest
        .lines()
        .skip(1)
        .filter_map(|line| {
            let cols: Vec<&str> = line.split('\t').collect();
            if cols.len() < 6 || !cols[5].starts_with("accept") {
                return None;
            }
            Some(Entry {
                path: cols[0].to_owned(),
                vertices: cols[2].parse().unwrap_or(usize::MAX),
                weld: cols[5] == "accept-after-weld",
            })
        })
        .collect()
}

fn load(path: &Path, weld_first: bool) -> SphereMesh {
    let soup = empiq_io::read_mesh(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .soup;
    let soup = if weld_first { weld(&soup, 0.0).0 } else { soup };
    SphereMesh::from_soup(soup).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn every_accepted_corpus_mesh_maps_without_flips() {
    let data = workspace_root().join("../shared/data");
    let manifest_path = data.join("MANIFEST.tsv");
    let Ok(manifest) = std::fs::read_to_string(&manifest_path) else {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "CI=true but the corpus is missing: {}",
            manifest_path.display()
        );
        eprintln!(
            "notice: {} not found, corpus test skipped",
            manifest_path.display()
        );
        return;
    };
    let everything =
        std::env::var("EMPIQ_FULL_CORPUS").as_deref() == Ok("1") || !cfg!(debug_assertions);
    let entries = accepted_entries(&manifest);
    assert!(
        entries.len() >= 20,
        "the manifest lists only {} accept meshes",
        entries.len()
    );
    let mut checked = 0;
    let mut failures = Vec::new();
    for entry in &entries {
        if !everything && entry.vertices >= DEBUG_VERTEX_LIMIT {
            continue;
        }
        let mesh = load(&data.join(&entry.path), entry.weld);
        let map = parametrize(&mesh, &ParamOptions::default())
            .unwrap_or_else(|e| panic!("{}: {e}", entry.path));
        let r = &map.report;
        eprintln!(
            "{}: {} vertices, {} ({} used), {} flips, mean angle {:.3}°, {:.2} s",
            entry.path,
            mesh.vertex_count(),
            r.requested,
            r.method,
            r.quality.flipped_triangles,
            r.quality.mean_angle_distortion_deg,
            r.seconds
        );
        assert_eq!(map.positions.len(), mesh.vertex_count());
        assert!(
            map.positions.iter().all(|p| (p.norm() - 1.0).abs() < 1e-9),
            "{}",
            entry.path
        );
        if r.quality.flipped_triangles != 0 {
            failures.push(format!(
                "{}: {} flips ({:?})",
                entry.path, r.quality.flipped_triangles, r.diagnostics
            ));
        }
        checked += 1;
    }
    assert!(checked >= 8, "only {checked} meshes checked");
    assert!(
        failures.is_empty(),
        "flipped triangles:\n{}",
        failures.join("\n")
    );
}
