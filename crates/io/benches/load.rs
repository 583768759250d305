//! Load-and-validate benchmarks on the shared corpus, with reference readers.
//!
//! `io/load_*` are the figures the project tracks (read + `SphereMesh::from_soup`;
//! targets: igea_triangles.ply <= 0.1 s, lion.obj <= 0.15 s, release).
//! `io/parse_*` time our readers alone; `io/reference_*` time tobj and
//! ply-rs-bw on the same files, the measurement behind hand-writing the readers.
//! Skips with a notice when `../shared/data` is absent.
//!
//! Medians measured on the 2-vCPU development machine (load ~3 from other
//! builds), release: load_igea_triangles_ply 75 ms, load_lion_obj 63 ms,
//! parse_igea_triangles_ply 12 ms, parse_lion_obj 33 ms, reference_tobj_lion_obj
//! 71 ms, reference_ply_rs_bw_structs 32 ms, reference_ply_rs_bw_default 277 ms.
//! Validation (`SphereMesh::from_soup`) is most of each load figure.

use std::hint::black_box;
use std::path::{Path, PathBuf};

use criterion::{Criterion, criterion_group, criterion_main};
use empiq_io::read_mesh;
use empiq_mesh::SphereMesh;

fn shared_data() -> Option<PathBuf> {
    let data = empiq_corpus::shared_data_dir();
    data.is_dir().then_some(data)
}

fn load_and_validate(path: &Path) -> SphereMesh {
    let mesh = read_mesh(path).expect("corpus mesh loads");
    SphereMesh::from_soup(mesh.soup).expect("corpus mesh validates")
}

/// ply-rs-bw with its map-per-element `DefaultElement`: vertex and face counts.
fn ply_rs_bw_default(path: &Path) -> (usize, usize) {
    use ply_rs_bw::{parser::Parser, ply::DefaultElement};
    let mut file = std::fs::File::open(path).expect("open");
    let ply = Parser::<DefaultElement>::new()
        .read_ply(&mut file)
        .expect("ply-rs-bw reads");
    (ply.payload["vertex"].len(), ply.payload["face"].len())
}

/// ply-rs-bw with typed structs (its documented fast path).
fn ply_rs_bw_structs(path: &Path) -> (Vec<[f32; 3]>, Vec<Vec<i32>>) {
    use ply_rs_bw::parser::{Parser, Reader};
    use ply_rs_bw::ply::{PropertyAccess, PropertyAccessResult};
    #[derive(Default)]
    struct V([f32; 3]);
    impl PropertyAccess for V {
        fn new() -> Self {
            V::default()
        }
        fn set_float(&mut self, name: &str, value: f32) -> PropertyAccessResult {
            match name {
                "x" => self.0[0] = value,
                "y" => self.0[1] = value,
                "z" => self.0[2] = value,
                _ => return PropertyAccessResult::Ignored,
            }
            PropertyAccessResult::Set
        }
    }
    #[derive(Default)]
    struct F(Vec<i32>);
    impl PropertyAccess for F {
        fn new() -> Self {
            F::default()
        }
        fn set_list_int(&mut self, _name: &str, value: Vec<i32>) -> PropertyAccessResult {
            self.0 = value;
            PropertyAccessResult::Set
        }
    }
    let file = std::fs::File::open(path).expect("open");
    let mut reader = Reader::new(std::io::BufReader::new(file));
    let vertex_parser = Parser::<V>::new();
    let face_parser = Parser::<F>::new();
    let header = vertex_parser.read_header(&mut reader).expect("header");
    let (mut vertices, mut faces) = (Vec::new(), Vec::new());
    for element in header.elements.values() {
        match element.name.as_str() {
            "vertex" => {
                vertices = vertex_parser
                    .read_payload_for_element(&mut reader, element, &header)
                    .expect("vertices")
            }
            "face" => {
                faces = face_parser
                    .read_payload_for_element(&mut reader, element, &header)
                    .expect("faces")
            }
            _ => {}
        }
    }
    (
        vertices.into_iter().map(|v| v.0).collect(),
        faces.into_iter().map(|f| f.0).collect(),
    )
}

fn io(c: &mut Criterion) {
    let Some(data) = shared_data() else {
        eprintln!("notice: ../shared/data is absent; the io benchmarks are skipped");
        return;
    };
    let igea = data.join("genus0/common-3d-test-models/igea_triangles.ply");
    let lion = data.join("genus0/spherical-conformal-map/lion.obj");

    let mut group = c.benchmark_group("io");
    group.sample_size(20);
    group.bench_function("load_igea_triangles_ply", |b| {
        b.iter(|| black_box(load_and_validate(&igea)))
    });
    group.bench_function("load_lion_obj", |b| {
        b.iter(|| black_box(load_and_validate(&lion)))
    });
    group.bench_function("parse_igea_triangles_ply", |b| {
        b.iter(|| black_box(read_mesh(&igea).expect("loads")))
    });
    group.bench_function("parse_lion_obj", |b| {
        b.iter(|| black_box(read_mesh(&lion).expect("loads")))
    });
    group.bench_function("reference_tobj_lion_obj", |b| {
        let options = tobj::LoadOptions {
            triangulate: true,
            ..Default::default()
        };
        b.iter(|| black_box(tobj::load_obj(&lion, &options).expect("tobj reads")))
    });
    group.bench_function("reference_ply_rs_bw_default_igea_triangles_ply", |b| {
        b.iter(|| black_box(ply_rs_bw_default(&igea)))
    });
    group.bench_function("reference_ply_rs_bw_structs_igea_triangles_ply", |b| {
        b.iter(|| black_box(ply_rs_bw_structs(&igea)))
    });
    group.finish();
}

criterion_group!(benches, io);
criterion_main!(benches);
