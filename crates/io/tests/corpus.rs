//! The shared corpus (`../shared/data/MANIFEST.tsv`): every file loads with the
//! manifest's counts and reaches the manifest's verdict, plus differential
//! checks against tobj and ply-rs-bw on the same files.
//!
//! Skips with a notice when the corpus is absent; fails under CI=true.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use empiq_corpus::{Corpus, Entry, Expect, shared_data_for_tests};
use empiq_io::{LoadedMesh, read_mesh};
use empiq_mesh::{SphereMesh, TriangleSoup, weld};

/// The manifest's rows.
fn manifest(data: &Path) -> Vec<Entry> {
    Corpus::open(data).unwrap_or_else(|e| panic!("{e}")).entries
}

/// The phrases the validation error must contain for a manifest reason.
fn expected_phrases(reason: &str) -> Vec<String> {
    let words: Vec<&str> = reason
        .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
        .filter(|w| !w.is_empty())
        .collect();
    let mut phrases = Vec::new();
    for (i, w) in words.iter().enumerate() {
        let next = words.get(i + 1).copied();
        match *w {
            "genus" => phrases.extend(next.map(|n| format!("genus {n}"))),
            "non-manifold" if next == Some("edges") => {
                phrases.push("non-manifold edges".to_owned())
            }
            "boundary" if next == Some("loops") && i > 0 => {
                phrases.push(format!("{} boundary loops", words[i - 1]))
            }
            w if w.contains("pinched") => phrases.push("pinched".to_owned()),
            _ => {}
        }
    }
    phrases
}

/// The vertex count after welding, from a note such as "... -> 5457 verts ...".
fn welded_vertex_count(notes: &str) -> Option<usize> {
    let after = notes.split("-> ").nth(1)?;
    after.split_whitespace().next()?.parse().ok()
}

fn counts(soup: &TriangleSoup) -> (usize, usize) {
    (soup.vertex_count(), soup.face_count())
}

/// Checks one row; returns a description of each failure.
fn check_row(data: &Path, row: &Entry) -> Vec<String> {
    let mut failures = Vec::new();
    let path = row.path.display();
    let mesh = match read_mesh(data.join(&row.path)) {
        Ok(m) => m,
        Err(e) => return vec![format!("{path}: does not load: {e}")],
    };
    let expected = (row.vertices, row.faces);
    if counts(&mesh.soup) != expected {
        failures.push(format!(
            "{}: counts {:?}, manifest {expected:?}",
            path,
            counts(&mesh.soup)
        ));
    }
    match row.expect {
        Expect::Accept => {
            if let Err(e) = SphereMesh::from_soup(mesh.soup) {
                failures.push(format!("{}: rejected: {e}", path));
            }
        }
        Expect::Reject => {
            let phrases = expected_phrases(&row.reject_reason);
            if phrases.is_empty() {
                failures.push(format!(
                    "{}: no phrase known for reason {:?}; extend expected_phrases",
                    path, row.reject_reason
                ));
            }
            match SphereMesh::from_soup(mesh.soup) {
                Ok(_) => failures.push(format!(
                    "{}: accepted, but the manifest says {:?}",
                    path, row.reject_reason
                )),
                Err(e) => {
                    let msg = e.to_string();
                    for p in phrases.iter().filter(|p| !msg.contains(p.as_str())) {
                        failures.push(format!("{}: error lacks {p:?}: {msg}", path));
                    }
                }
            }
        }
        Expect::AcceptAfterWeld => {
            let (welded, report) = weld(&mesh.soup, 0.0);
            if SphereMesh::from_soup(mesh.soup).is_ok() {
                failures.push(format!(
                    "{}: the unwelded soup validated; the reader must not weld",
                    path
                ));
            }
            match welded_vertex_count(&row.notes) {
                Some(n) if n == welded.vertex_count() => {}
                other => failures.push(format!(
                    "{}: {} vertices after welding ({report:?}), notes say {other:?}",
                    path,
                    welded.vertex_count()
                )),
            }
            if welded.face_count() != row.faces {
                failures.push(format!(
                    "{}: welding left {} faces of {}",
                    path,
                    welded.face_count(),
                    row.faces
                ));
            }
            if let Err(e) = SphereMesh::from_soup(welded) {
                failures.push(format!("{}: rejected after weld: {e}", path));
            }
        }
    }
    failures
}

#[test]
fn every_manifest_row_loads_with_its_counts_and_verdict() {
    let Some(data) = shared_data_for_tests("io corpus") else {
        return;
    };
    let rows = manifest(&data);
    assert!(rows.len() >= 30, "manifest has only {} rows", rows.len());
    let failures: Vec<String> = rows.iter().flat_map(|row| check_row(&data, row)).collect();
    assert!(
        failures.is_empty(),
        "{} problem(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn reject_reasons_map_to_phrases() {
    assert_eq!(
        expected_phrases("closed manifold, genus 1"),
        vec!["genus 1"]
    );
    assert_eq!(
        expected_phrases("open: 5 boundary loops (223 boundary edges), 1113 unreferenced vertices"),
        vec!["5 boundary loops"]
    );
    assert_eq!(
        expected_phrases("no boundary, edge-manifold, but 1 non-manifold (pinched) vertex; chi=1"),
        vec!["pinched"]
    );
    assert_eq!(
        expected_phrases("decimation junk: 803 non-manifold edges, 502 duplicate faces"),
        vec!["non-manifold edges"]
    );
    assert_eq!(
        welded_vertex_count("after exact vertex merge -> 5457 verts, closed"),
        Some(5457)
    );
}

/// A triangle rotated so its smallest index comes first (orientation kept).
fn canonical(t: [u32; 3]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

fn load(data: &Path, rel: &str) -> LoadedMesh {
    read_mesh(data.join(rel)).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn igea_strips_decode_to_the_triangle_list() {
    let Some(data) = shared_data_for_tests("io corpus") else {
        return;
    };
    let strips = load(&data, "genus0/common-3d-test-models/igea.ply");
    let list = load(&data, "genus0/common-3d-test-models/igea_triangles.ply");
    assert_eq!(
        strips.soup.positions, list.soup.positions,
        "the vertex blocks are byte-identical"
    );
    assert_eq!(strips.soup.face_count(), 268_686);
    let a: BTreeSet<[u32; 3]> = strips
        .soup
        .triangles
        .iter()
        .copied()
        .map(canonical)
        .collect();
    let b: BTreeSet<[u32; 3]> = list.soup.triangles.iter().copied().map(canonical).collect();
    assert_eq!(
        a.len(),
        strips.soup.face_count(),
        "decoded strips contain repeated triangles"
    );
    assert_eq!(a, b, "same oriented triangles");
    // The decoder keeps strip order, so the lists agree exactly as well.
    assert_eq!(strips.soup.triangles, list.soup.triangles);
}

/// Number of lines of `path` starting with `prefix`.
fn count_lines(path: &Path, prefix: &str) -> usize {
    std::fs::read_to_string(path)
        .expect("readable")
        .lines()
        .filter(|l| l.starts_with(prefix))
        .count()
}

#[test]
fn uv_seams_do_not_split_vertices() {
    let Some(data) = shared_data_for_tests("io corpus") else {
        return;
    };
    for (rel, vertices) in [
        ("genus0/common-3d-test-models/spot.obj", 2930),
        ("genus0/odedstein-meshes/boat.obj", 16210),
    ] {
        let path = data.join(rel);
        assert!(
            count_lines(&path, "vt ") > vertices,
            "{rel} does not have more vt than v; the test is moot"
        );
        let m = read_mesh(&path).unwrap();
        assert_eq!(m.soup.vertex_count(), vertices, "{rel}");
        assert_eq!(m.soup.vertex_count(), count_lines(&path, "v "), "{rel}");
    }
}

/// Corner positions of every triangle, in order, as bits.
fn corners(
    positions: impl Fn(u32) -> [f64; 3],
    triangles: impl Iterator<Item = [u32; 3]>,
) -> Vec<[u64; 3]> {
    triangles
        .flat_map(|t| t.map(|i| positions(i).map(f64::to_bits)))
        .collect()
}

fn corpus_files(data: &Path, extension: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = manifest(data)
        .into_iter()
        .map(|r| data.join(&r.path))
        .filter(|p| p.extension().is_some_and(|e| e == extension))
        .collect();
    files.sort();
    files
}

#[test]
fn obj_reader_agrees_with_tobj_on_every_corpus_obj() {
    let Some(data) = shared_data_for_tests("io corpus") else {
        return;
    };
    let options = tobj::LoadOptions {
        triangulate: true,
        ..Default::default()
    };
    for path in corpus_files(&data, "obj") {
        let ours = read_mesh(&path).unwrap();
        let (models, _) = tobj::load_obj(&path, &options).unwrap();
        let theirs: Vec<[u64; 3]> = models
            .iter()
            .flat_map(|m| {
                let p = &m.mesh.positions;
                let at = |i: u32| {
                    let i = i as usize * 3;
                    [p[i], p[i + 1], p[i + 2]]
                };
                corners(
                    at,
                    m.mesh.indices.chunks_exact(3).map(|c| [c[0], c[1], c[2]]),
                )
            })
            .collect();
        let pos = &ours.soup.positions;
        let mine = corners(
            |i| [pos[i as usize].x, pos[i as usize].y, pos[i as usize].z],
            ours.soup.triangles.iter().copied(),
        );
        assert_eq!(mine.len(), theirs.len(), "{}", path.display());
        assert!(
            mine == theirs,
            "{}: corner positions differ from tobj",
            path.display()
        );
    }
}

#[test]
fn ply_reader_agrees_with_ply_rs_bw_on_every_corpus_ply() {
    use ply_rs_bw::parser::Parser;
    use ply_rs_bw::ply::{DefaultElement, Property};
    let Some(data) = shared_data_for_tests("io corpus") else {
        return;
    };
    let number = |p: &Property| match *p {
        Property::Float(v) => f64::from(v),
        Property::Double(v) => v,
        _ => f64::NAN,
    };
    for path in corpus_files(&data, "ply") {
        let ours = read_mesh(&path).unwrap();
        let mut file = std::fs::File::open(&path).unwrap();
        let ply = Parser::<DefaultElement>::new().read_ply(&mut file).unwrap();
        let vertices = &ply.payload["vertex"];
        assert_eq!(
            vertices.len(),
            ours.soup.vertex_count(),
            "{}",
            path.display()
        );
        for (v, (theirs, mine)) in vertices.iter().zip(&ours.soup.positions).enumerate() {
            let t = [
                number(&theirs["x"]),
                number(&theirs["y"]),
                number(&theirs["z"]),
            ];
            assert_eq!(t, [mine.x, mine.y, mine.z], "{} vertex {v}", path.display());
        }
        let Some(faces) = ply.payload.get("face") else {
            continue;
        };
        let mut fan = Vec::new();
        for face in faces {
            let indices: Vec<u32> = match face
                .get("vertex_indices")
                .or_else(|| face.get("vertex_index"))
            {
                Some(Property::ListInt(l)) => l.iter().map(|&i| i as u32).collect(),
                Some(Property::ListUInt(l)) => l.clone(),
                other => panic!("{}: unexpected face list {other:?}", path.display()),
            };
            fan.extend((1..indices.len() - 1).map(|i| [indices[0], indices[i], indices[i + 1]]));
        }
        assert!(
            fan == ours.soup.triangles,
            "{}: triangles differ from ply-rs-bw",
            path.display()
        );
    }
}
