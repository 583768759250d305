//! `.emq` throughput on a million-vertex, 12-IMF file, against the disk.
//!
//! The format promises that loading runs near disk speed; this bench shows
//! how near. `emq/read_1m_12imf` (read_emq with every check and CRC) and
//! `emq/write_1m_12imf` (atomic write with fsync) are the tracked figures;
//! `emq/fs_read_1m_12imf` (a plain `std::fs::read` of the same file) is the
//! reference, and `emq/decode_1m_12imf` / `emq/encode_1m_12imf` time the
//! in-memory codec alone. Criterion reports each as bytes per second of the
//! file. The file lives in a temporary directory (usually in the page cache).

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use empiq_emd::{EmdOptions, ExtremaCount, ImfDiagnostics, StopReason};
use empiq_emq::{
    ChannelData, EmqFile, Provenance, SignalDescriptor, decode_emq, encode_emq, read_emq, write_emq,
};
use empiq_mesh::shapes::SplitMix64;
use empiq_sphere::{Diagnostics, Method, ParamReport, Quality};

const VERTICES: usize = 1_000_000;
const IMFS: usize = 12;

/// A file of the size a real 1M-vertex decomposition has (same sections and
/// counts; the values are random, the faces need not form a surface).
fn synthetic(v: usize, k: usize) -> EmqFile {
    let mut rng = SplitMix64::new(42);
    let sphere: Vec<_> = (0..v).map(|_| rng.unit_vector()).collect();
    let radius: Vec<f64> = (0..v).map(|_| 1.0 + 0.1 * rng.next_f64()).collect();
    let positions = sphere.iter().zip(&radius).map(|(u, r)| u * *r).collect();
    let f = 2 * v - 4;
    let triangles = (0..f)
        .map(|i| [i % v, (i + 1) % v, (i * 7 + 3) % v].map(|x| x as u32))
        .collect();
    let diagnostics = ImfDiagnostics {
        sifts: 2,
        stop: StopReason::FixedCount,
        first_sift: ExtremaCount {
            maxima: 100,
            minima: 100,
        },
        last_sift: ExtremaCount {
            maxima: 90,
            minima: 90,
        },
        imf_extrema: ExtremaCount {
            maxima: 90,
            minima: 90,
        },
        rms: 0.01,
        energy: 100.0,
        regularised: false,
        max_nugget: 0.0,
        max_interpolation_error: 1e-12,
    };
    EmqFile {
        positions,
        triangles,
        sphere: sphere.clone(),
        param_report: Some(ParamReport {
            requested: Method::Conformal,
            method: Method::Conformal,
            iterations: 3,
            seconds: 1.0,
            quality: Quality {
                flipped_triangles: 0,
                mean_angle_distortion_deg: 1.0,
                max_angle_distortion_deg: 10.0,
                mean_log_area_ratio: 0.1,
                centroid_distance: 0.0,
                degenerate_faces: 0,
            },
            diagnostics: Diagnostics::default(),
        }),
        shape: None,
        signal: SignalDescriptor::Radius {
            centre: Default::default(),
            directions: sphere,
        },
        channels: vec![ChannelData {
            name: "radius".to_owned(),
            imfs: (0..k * v).map(|_| rng.next_f64() - 0.5).collect(),
            residual: radius,
            diagnostics: vec![diagnostics; k],
            orthogonality_index: 0.01,
            reconstruction_error: 1e-15,
            signal_max_abs: 1.1,
            timings: None,
            fallback: None,
            ensemble_spread: None,
        }],
        options: EmdOptions::default(),
        preset: None,
        provenance: Provenance {
            tool_version: "bench".to_owned(),
            input_file: None,
            created: "2026-01-01T00:00:00Z".to_owned(),
        },
    }
}

fn emq(c: &mut Criterion) {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("empiq-io-emq-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let path = dir.join("bench-1m-12imf.emq");
    let file = synthetic(VERTICES, IMFS);
    write_emq(&path, &file).expect("the synthetic file is valid");
    let bytes = std::fs::read(&path).expect("read back");
    eprintln!(
        "emq bench file: {} bytes ({:.1} MB)",
        bytes.len(),
        bytes.len() as f64 / 1e6
    );

    let mut group = c.benchmark_group("emq");
    group.sample_size(10);
    group.throughput(Throughput::Bytes(bytes.len() as u64));
    group.bench_function("fs_read_1m_12imf", |b| {
        b.iter(|| black_box(std::fs::read(&path).expect("read")))
    });
    group.bench_function("read_1m_12imf", |b| {
        b.iter(|| black_box(read_emq(&path).expect("read_emq")))
    });
    group.bench_function("decode_1m_12imf", |b| {
        b.iter(|| black_box(decode_emq(&bytes, "bench.emq").expect("decode")))
    });
    group.bench_function("write_1m_12imf", |b| {
        b.iter(|| write_emq(&path, &file).expect("write_emq"))
    });
    group.bench_function("encode_1m_12imf", |b| {
        b.iter(|| black_box(encode_emq(&file).expect("encode")))
    });
    group.finish();
    std::fs::remove_dir_all(&dir).expect("clean up");
}

criterion_group!(benches, emq);
criterion_main!(benches);
