//! Every `accept` mesh of the shared corpus maps onto the sphere without a
//! flipped triangle with the default (conformal) method: the parametrisation's
//! fold-free requirement, checked on real scans and models rather than procedural shapes.
//!
//! Why here, in the root package: loading needs `empiq-io`, which sits above
//! `empiq-sphere`. In debug builds only meshes under 20,000 vertices run (to
//! keep the suite short); `EMPIQ_FULL_CORPUS=1` (or a release build) runs all.
//! The corpus is `../shared/data` next to the workspace root; without it the
//! test prints a notice and passes, except under `CI=true`, where it fails.

use std::path::Path;

use empiq_corpus::{Expect, shared_corpus_for_tests};
use empiq_mesh::{SphereMesh, weld};
use empiq_sphere::{ParamOptions, parametrize};

const DEBUG_VERTEX_LIMIT: usize = 20_000;

fn load(path: &Path, weld_first: bool) -> SphereMesh {
    let soup = empiq_io::read_mesh(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .soup;
    let soup = if weld_first { weld(&soup, 0.0).0 } else { soup };
    SphereMesh::from_soup(soup).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn every_accepted_corpus_mesh_maps_without_flips() {
    let Some(corpus) = shared_corpus_for_tests("every_accepted_corpus_mesh_maps_without_flips")
    else {
        return;
    };
    let everything =
        std::env::var("EMPIQ_FULL_CORPUS").as_deref() == Ok("1") || !cfg!(debug_assertions);
    let entries: Vec<_> = corpus
        .entries
        .iter()
        .filter(|e| e.expect != Expect::Reject)
        .collect();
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
        let mesh = load(&corpus.file(entry), entry.expect == Expect::AcceptAfterWeld);
        let map = parametrize(&mesh, &ParamOptions::default())
            .unwrap_or_else(|e| panic!("{}: {e}", entry.path.display()));
        let r = &map.report;
        eprintln!(
            "{}: {} vertices, {} ({} used), {} flips, mean angle {:.3}°, {:.2} s",
            entry.path.display(),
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
            entry.path.display()
        );
        if r.quality.flipped_triangles != 0 {
            failures.push(format!(
                "{}: {} flips ({:?})",
                entry.path.display(),
                r.quality.flipped_triangles,
                r.diagnostics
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
