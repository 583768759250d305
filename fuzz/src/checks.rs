//! The invariants the fuzz targets check, beyond "no panic": shared by the
//! libFuzzer targets (`fuzz_targets/`) and by the main workspace's replay test
//! (`tests/fuzz_replay.rs`), which runs every file of `fuzz/corpus/` through
//! them as an ordinary test.
//!
//! - A mesh that reads, in a format with a writer, writes back and reads again
//!   to the same soup (positions bit for bit, the same triangles).
//! - Any soup: `analyze` never fails, `SphereMesh::from_soup` accepts
//!   exactly the soups `analyze` calls a sphere, and `SurfaceMesh::from_soup`
//!   exactly those it calls a surface; a surface's components hold each used
//!   vertex once and every face.
//! - An `.emq` that decodes re-encodes and decodes again to the same value.
//! - A `--stop` rule that parses prints as text that parses to the same rule;
//!   an `--imfs` / `--gain` selection reads to one flag or gain per IMF.
//! - No input allocates more than a multiple of its own size (the targets'
//!   counting allocator, `counting.rs`).

use empiq_io::{MeshFormat, WriteOptions, read_mesh_from_bytes, write_mesh_to};
use empiq_mesh::{SphereMesh, SurfaceMesh, TriangleSoup, Vec3, analyze};

/// Inputs larger than this are skipped: the readers' cost is linear, and
/// small inputs explore the same branches faster.
pub const MAX_INPUT: usize = 1 << 20;

/// Reads `bytes` as `format`; a mesh that reads writes back (OBJ, PLY, OFF)
/// and reads again to the same soup.
pub fn mesh_roundtrip(bytes: &[u8], format: MeshFormat) {
    if bytes.len() > MAX_INPUT {
        return;
    }
    let Ok(loaded) = read_mesh_from_bytes(bytes, format, "fuzz") else {
        return;
    };
    check_soup(&loaded.soup);
    if format == MeshFormat::Stl {
        return;
    }
    let options = WriteOptions {
        format: Some(format),
        ..WriteOptions::default()
    };
    let mut written = Vec::new();
    if write_mesh_to(&mut written, &loaded.soup, &options).is_err() {
        // The writers refuse what they cannot represent (non-finite values).
        return;
    }
    let back = read_mesh_from_bytes(&written, format, "fuzz rewritten")
        .expect("a mesh the writer wrote reads back");
    assert_same_soup(&loaded.soup, &back.soup);
}

fn assert_same_soup(a: &TriangleSoup, b: &TriangleSoup) {
    assert_eq!(a.triangles, b.triangles, "the triangles changed");
    assert_eq!(
        a.positions.len(),
        b.positions.len(),
        "the vertex count changed"
    );
    for (p, q) in a.positions.iter().zip(&b.positions) {
        for axis in 0..3 {
            assert_eq!(p[axis].to_bits(), q[axis].to_bits(), "a coordinate changed");
        }
    }
}

/// `analyze` and `SphereMesh::from_soup` agree on any soup.
pub fn check_soup(soup: &TriangleSoup) {
    let report = analyze(soup);
    let accepted = SphereMesh::from_soup(soup.clone()).is_ok();
    assert_eq!(
        accepted,
        report.is_sphere(),
        "from_soup and analyze disagree"
    );
    let surface = SurfaceMesh::from_soup(soup.clone());
    assert_eq!(
        surface.is_ok(),
        report.is_surface(),
        "SurfaceMesh::from_soup and analyze disagree"
    );
    if let Ok(mesh) = surface {
        let pieces = mesh.components();
        let faces: usize = pieces.iter().map(|p| p.mesh.face_count()).sum();
        assert_eq!(faces, mesh.face_count(), "the components lost a face");
        let vertices: usize = pieces.iter().map(|p| p.vertices.len()).sum();
        assert_eq!(
            vertices + mesh.shape().unreferenced_vertices,
            mesh.vertex_count(),
            "the components do not partition the used vertices"
        );
    }
}

/// A soup from raw bytes: a vertex count, then coordinates (f64) and
/// triangles (u32 indices, possibly out of range).
pub fn soup_from_bytes(bytes: &[u8]) {
    if bytes.len() < 2 || bytes.len() > MAX_INPUT {
        return;
    }
    let n = usize::from(bytes[0]) + 1;
    let rest = &bytes[1..];
    let coordinates = (rest.len() / 8).min(3 * n);
    let positions: Vec<Vec3> = rest[..coordinates * 8]
        .chunks_exact(24)
        .map(|c| {
            let f = |i: usize| f64::from_le_bytes(c[8 * i..8 * i + 8].try_into().unwrap());
            Vec3::new(f(0), f(1), f(2))
        })
        .collect();
    let triangles: Vec<[u32; 3]> = rest[coordinates * 8..]
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]].map(|i| u32::from(i) % (positions.len() as u32 + 2)))
        .collect();
    check_soup(&TriangleSoup::new(positions, triangles));
}

/// An `.emq` that decodes re-encodes and decodes again to the same value.
pub fn emq_roundtrip(bytes: &[u8]) {
    if bytes.len() > MAX_INPUT {
        return;
    }
    let Ok(file) = empiq_emq::decode_emq(bytes, "fuzz") else {
        return;
    };
    let again = empiq_emq::encode_emq(&file).expect("a decoded file encodes");
    let back = empiq_emq::decode_emq(&again, "fuzz re-encoded").expect("and decodes again");
    assert!(back == file, "the re-encoded file decodes to another value");
}

/// The option parsers on text: `--stop` (which must print back to the same
/// rule), and `--imfs` and `--gain` against a count from the first byte.
pub fn parsers(bytes: &[u8]) {
    if bytes.is_empty() || bytes.len() > 4096 {
        return;
    }
    let k = usize::from(bytes[0] % 16);
    let Ok(text) = std::str::from_utf8(&bytes[1..]) else {
        return;
    };
    if let Ok(rule) = text.parse::<empiq_emd::StopRule>() {
        let printed = rule.to_string();
        let again: empiq_emd::StopRule = printed.parse().unwrap_or_else(|e| {
            panic!("{rule:?} prints as {printed:?}, which does not parse: {e:?}")
        });
        assert_eq!(again, rule, "{printed:?} parses to another rule");
    }
    let count = empiquency::selection::Count::of_file(k);
    if let Ok(s) = empiquency::selection::parse_selection("--imfs", text, &count) {
        assert_eq!(s.mask.len(), k);
    }
    if let Ok((gains, _)) = empiquency::selection::parse_gains(text, &count) {
        assert_eq!(gains.len(), k);
        assert!(gains.iter().all(|g| g.is_finite()));
    }
}
