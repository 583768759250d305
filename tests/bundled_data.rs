//! `data/` holds only what the project generates, exactly as it generates it.

use empiq_corpus::workspace_root;
use empiquency::bundled::{BUNDLED, bundled_bytes};
use empiquency::mesh::SphereMesh;

#[test]
fn committed_data_is_byte_identical_to_a_fresh_generation() {
    for mesh in &BUNDLED {
        let path = workspace_root().join("data").join(mesh.file_name);
        let committed = std::fs::read(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask data`)", path.display()));
        let fresh = bundled_bytes(mesh).unwrap();
        assert!(
            committed == fresh,
            "{} differs from a fresh generation; run `cargo xtask data`",
            path.display()
        );
    }
}

#[test]
fn bundled_meshes_are_closed_genus_zero() {
    for mesh in &BUNDLED {
        let soup = (mesh.generate)();
        SphereMesh::from_soup(soup).unwrap_or_else(|e| panic!("{}: {e}", mesh.file_name));
    }
}
