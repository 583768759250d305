//! The `.emq` format: bit-exact round trips, corruption and truncation
//! detection, version rules, the golden file, and the conversions to and
//! from the pipeline's core types.
//!
//! The files here are hand-built (no EMD numerics), so they only change when
//! the test says so. Some tests re-assemble files with a small writer written
//! from `docs/emq-format.md` alone ([`spec`]), which checks the spec against
//! the implementation and lets us make files of newer versions.

use std::path::PathBuf;

use empiq_corpus::workspace_root;
use empiq_emd::{
    BiharmonicSolver, Decomposition, Domain, EmdOptions, EnvelopeKind, ExtremaCount,
    ImfDiagnostics, LaplacianKind, PhaseTimes, RillingThresholds, Signal, StopReason, StopRule,
    SurfaceDecomposer,
};
use empiq_emq::{
    ChannelData, EmqError, EmqFile, FORMAT_MAJOR, FORMAT_MINOR, Provenance, SignalDescriptor,
    decode_emq, encode_emq, mesh_crc32, read_emq, write_emq,
};
use empiq_mesh::{SphereMesh, SurfaceMesh, SurfaceShape, TriangleSoup, Vec3, shapes};
use empiq_sphere::{Diagnostics, FallbackReason, Method, ParamReport, Quality};

// ---- hand-built files --------------------------------------------------------

/// The regular icosahedron, written out (not taken from empiq-mesh, so the
/// golden file's expected content depends on nothing but this test).
fn icosahedron() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let raw = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let faces = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    (raw.to_vec(), faces)
}

/// |p| with a fixed operation order (independent of nalgebra's implementation).
fn length(p: [f64; 3]) -> f64 {
    (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()
}

fn v3(p: [f64; 3]) -> Vec3 {
    Vec3::new(p[0], p[1], p[2])
}

fn report(method: Method) -> ParamReport {
    ParamReport {
        requested: Method::Conformal,
        method,
        iterations: 3,
        seconds: 0.015625,
        quality: Quality {
            flipped_triangles: 0,
            mean_angle_distortion_deg: 1.0 / 3.0,
            max_angle_distortion_deg: 7.25,
            mean_log_area_ratio: 0.1,
            centroid_distance: 1e-17,
            degenerate_faces: 0,
        },
        diagnostics: Diagnostics {
            fallback: Some(FallbackReason::SolveFailed(
                "the Beltrami solve produced NaN".to_owned(),
            )),
            fallback_rejected: false,
            south_fixed_vertices: Some(2),
            south_step_skipped: None,
            on_sphere: false,
            big_face: Some(7),
            planar_folds: 0,
            mobius_maps: 4,
            factor_nonzeros: 96,
            converged: true,
            final_change: 0.0,
            collapse_detected: false,
            spread: 0.3333333333333333,
        },
    }
}

fn diagnostics(sifts: u32, stop: StopReason, scale: f64) -> ImfDiagnostics {
    ImfDiagnostics {
        sifts,
        stop,
        first_sift: ExtremaCount {
            maxima: 5,
            minima: 4,
        },
        last_sift: ExtremaCount {
            maxima: 3,
            minima: 3,
        },
        imf_extrema: ExtremaCount {
            maxima: 3,
            minima: 2,
        },
        rms: 0.01 * scale,
        energy: 1.2e-3 * scale,
        regularised: scale > 1.0,
        max_nugget: if scale > 1.0 { 1e-10 } else { 0.0 },
        max_interpolation_error: 2.5e-15 * scale,
    }
}

/// The golden file's content: a bumpy icosahedron, radius signal about an
/// off-centre point, 2 IMFs given by formulas, residual = r − IMF1 − IMF2.
fn golden_content() -> EmqFile {
    let (raw, triangles) = icosahedron();
    let unit: Vec<[f64; 3]> = raw.iter().map(|p| p.map(|x| x / length(*p))).collect();
    let positions: Vec<[f64; 3]> = unit
        .iter()
        .enumerate()
        .map(|(i, p)| p.map(|x| x * (1.0 + ((i * 7) % 5) as f64 / 16.0)))
        .collect();
    let centre = [0.125, -0.25, 0.0625];
    let offsets: Vec<[f64; 3]> = positions
        .iter()
        .map(|p| [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]])
        .collect();
    let radius: Vec<f64> = offsets.iter().map(|d| length(*d)).collect();
    let directions: Vec<Vec3> = offsets
        .iter()
        .zip(&radius)
        .map(|(d, r)| v3(d.map(|x| x / r)))
        .collect();
    let v = positions.len();
    let imf1: Vec<f64> = (0..v)
        .map(|i| if i % 2 == 0 { 0.03125 } else { -0.03125 } * (1.0 + i as f64 / 64.0))
        .collect();
    let imf2: Vec<f64> = positions.iter().map(|p| 0.0625 * p[2]).collect();
    let residual: Vec<f64> = (0..v).map(|i| radius[i] - imf1[i] - imf2[i]).collect();
    EmqFile {
        positions: positions.iter().copied().map(v3).collect(),
        triangles,
        sphere: unit.iter().copied().map(v3).collect(),
        param_report: Some(report(Method::Tutte)),
        shape: None,
        signal: SignalDescriptor::Radius {
            centre: v3(centre),
            directions,
        },
        channels: vec![ChannelData {
            name: "radius".to_owned(),
            imfs: [imf1, imf2].concat(),
            residual,
            diagnostics: vec![
                diagnostics(3, StopReason::Converged, 1.0),
                diagnostics(100, StopReason::MaxSifts, 2.0),
            ],
            orthogonality_index: 0.0125,
            reconstruction_error: 2.220446049250313e-16,
            signal_max_abs: 1.3,
            timings: None,
            fallback: None,
            ensemble_spread: None,
        }],
        options: EmdOptions {
            // The golden 1.0 file also records domain "surface"; a dense envelope
            // keeps none of the biharmonic fields.
            envelope: EnvelopeKind::KrigingLinear.into(),
            stop: StopRule::Rilling(RillingThresholds {
                theta1: 0.04,
                theta2: 0.4,
                alpha: 0.01,
            }),
            max_sifts: 100,
            max_imfs: 2,
            imf_stop: empiq_emd::ImfStop::Coarser,
            solver_tasks: 1,
            ensemble: None,
        },
        preset: None,
        provenance: Provenance {
            tool_version: "empiq-io emq test".to_owned(),
            input_file: Some("icosahedron.obj".to_owned()),
            created: "2026-12-13T00:00:00Z".to_owned(),
        },
    }
}

/// Awkward values everywhere: signed zeros, subnormals, extremes, thirds;
/// three channels with 2, 0 and 1 IMFs; a property-free xyz signal; timings.
fn awkward_xyz() -> EmqFile {
    let (raw, triangles) = icosahedron();
    let weird = [
        0.0,
        -0.0,
        5e-324,
        -2.2250738585072014e-308,
        1.0 / 3.0,
        -0.1,
        1e300,
        -f64::MAX,
        123456.789e-20,
        7.0,
    ];
    let v = raw.len();
    let positions: Vec<Vec3> = (0..v)
        .map(|i| Vec3::new(weird[i % 10], weird[(i + 3) % 10], weird[(i + 7) % 10]))
        .collect();
    let channel = |name: &str, k: usize, shift: usize| ChannelData {
        name: name.to_owned(),
        imfs: (0..k * v).map(|j| weird[(j + shift) % 10]).collect(),
        residual: (0..v).map(|j| weird[(j * 3 + shift) % 10]).collect(),
        diagnostics: (0..k)
            .map(|i| diagnostics(i as u32 + 1, StopReason::FixedCount, 0.5))
            .collect(),
        orthogonality_index: -0.0,
        reconstruction_error: 5e-324,
        signal_max_abs: f64::MAX,
        timings: Some(PhaseTimes {
            setup: 0.5,
            extrema: 1e-9,
            envelopes: 3.0,
            update: 0.0,
            total: 3.5,
        }),
        fallback: (shift == 1).then(|| "the sphere's solve failed; on the surface".to_owned()),
        ensemble_spread: None,
    };
    EmqFile {
        positions,
        triangles,
        sphere: raw.iter().map(|p| v3(p.map(|x| x / length(*p)))).collect(),
        param_report: Some(ParamReport {
            diagnostics: Diagnostics {
                fallback: Some(FallbackReason::Flips(3)),
                ..report(Method::Conformal).diagnostics
            },
            ..report(Method::Conformal)
        }),
        shape: None,
        signal: SignalDescriptor::Xyz,
        channels: vec![channel("x", 2, 0), channel("y", 0, 1), channel("z", 1, 2)],
        options: EmdOptions {
            stop: StopRule::RmsMean(0.01),
            imf_stop: empiq_emd::ImfStop::Extrema,
            ..EmdOptions::default()
        },
        preset: Some("paper".to_owned()),
        provenance: Provenance {
            tool_version: "ünïcødé \"quoted\" \\ tool".to_owned(),
            input_file: None,
            created: "1970-01-01T00:00:00Z".to_owned(),
        },
    }
}

fn property_file() -> EmqFile {
    let mut f = golden_content();
    f.signal = SignalDescriptor::Property {
        name: "thickness".to_owned(),
    };
    f.channels[0].name = "thickness".to_owned();
    f.options.stop = StopRule::SNumber(3);
    f.param_report.as_mut().unwrap().diagnostics.fallback = None;
    f.param_report
        .as_mut()
        .unwrap()
        .diagnostics
        .south_step_skipped = Some("too few vertices".to_owned());
    f
}

// ---- comparisons -------------------------------------------------------------

fn bits3(points: &[Vec3]) -> Vec<[u64; 3]> {
    points
        .iter()
        .map(|p| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()])
        .collect()
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

/// Every stored f64 compared by its bits; the metadata by its Debug form,
/// which prints each f64 in the shortest form that parses back to it.
fn assert_bit_identical(a: &EmqFile, b: &EmqFile) {
    assert_eq!(bits3(&a.positions), bits3(&b.positions), "positions");
    assert_eq!(a.triangles, b.triangles, "triangles");
    assert_eq!(bits3(&a.sphere), bits3(&b.sphere), "sphere");
    match (&a.signal, &b.signal) {
        (
            SignalDescriptor::Radius {
                centre: ca,
                directions: da,
            },
            SignalDescriptor::Radius {
                centre: cb,
                directions: db,
            },
        ) => {
            assert_eq!(bits3(&[*ca]), bits3(&[*cb]), "centre");
            assert_eq!(bits3(da), bits3(db), "directions");
        }
        (x, y) => assert_eq!(x, y, "signal"),
    }
    assert_eq!(a.channels.len(), b.channels.len(), "channel count");
    for (c, (x, y)) in a.channels.iter().zip(&b.channels).enumerate() {
        assert_eq!(bits(&x.imfs), bits(&y.imfs), "channel {c} imfs");
        assert_eq!(bits(&x.residual), bits(&y.residual), "channel {c} residual");
        assert_eq!(
            format!("{:?}", x.diagnostics),
            format!("{:?}", y.diagnostics),
            "channel {c} diagnostics"
        );
        assert_eq!(
            bits(&[
                x.orthogonality_index,
                x.reconstruction_error,
                x.signal_max_abs
            ]),
            bits(&[
                y.orthogonality_index,
                y.reconstruction_error,
                y.signal_max_abs
            ]),
            "channel {c} statistics"
        );
        assert_eq!(
            format!("{:?}", x.timings),
            format!("{:?}", y.timings),
            "channel {c} timings"
        );
        assert_eq!(x.name, y.name);
    }
    assert_eq!(
        format!("{:?}", a.param_report),
        format!("{:?}", b.param_report),
        "parametrisation report"
    );
    assert_eq!(
        format!("{:?}", a.options),
        format!("{:?}", b.options),
        "options"
    );
    assert_eq!(a.provenance, b.provenance, "provenance");
    assert_eq!(a, b);
}

fn scratch_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("empiq-io-emq-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

// ---- a second writer, from the spec alone ------------------------------------

/// Splits and re-assembles files following `docs/emq-format.md`.
mod spec {
    /// One section as the table and payload describe it.
    #[derive(Clone, Debug)]
    pub struct Section {
        pub kind: u32,
        pub channel: u32,
        pub dtype: u32,
        pub columns: u32,
        pub rows: u64,
        pub data: Vec<u8>,
    }

    fn u32_at(b: &[u8], at: usize) -> u32 {
        u32::from_le_bytes(b[at..at + 4].try_into().unwrap())
    }
    fn u64_at(b: &[u8], at: usize) -> u64 {
        u64::from_le_bytes(b[at..at + 8].try_into().unwrap())
    }

    /// (major, minor, sections in table order) of a valid file.
    pub fn split(b: &[u8]) -> (u16, u16, Vec<Section>) {
        assert_eq!(&b[..8], b"\x89EMQ\r\n\x1a\n");
        let major = u16::from_le_bytes([b[8], b[9]]);
        let minor = u16::from_le_bytes([b[10], b[11]]);
        let count = u32_at(b, 24) as usize;
        let entry_size = u32_at(b, 28) as usize;
        let table = u64_at(b, 32) as usize;
        let sections = (0..count)
            .map(|i| {
                let e = &b[table + i * entry_size..];
                let (offset, length) = (u64_at(e, 24) as usize, u64_at(e, 32) as usize);
                let data = b[offset..offset + length].to_vec();
                assert_eq!(crc32fast::hash(&data), u32_at(e, 40), "section {i} CRC");
                Section {
                    kind: u32_at(e, 0),
                    channel: u32_at(e, 4),
                    dtype: u32_at(e, 8),
                    columns: u32_at(e, 12),
                    rows: u64_at(e, 16),
                    data,
                }
            })
            .collect();
        (major, minor, sections)
    }

    /// A file with the given version and table entry size (>= 48; extra entry
    /// bytes are filled with 0xEE, as a newer minor's unknown fields would be).
    pub fn assemble(major: u16, minor: u16, entry_size: usize, sections: &[Section]) -> Vec<u8> {
        let payload_offset = 64 + sections.len() * entry_size;
        let mut out = vec![0u8; payload_offset];
        let mut entries = Vec::new();
        for s in sections {
            while !out.len().is_multiple_of(8) {
                out.push(0);
            }
            entries.push((out.len() as u64, crc32fast::hash(&s.data)));
            out.extend_from_slice(&s.data);
        }
        let file_length = out.len() as u64;
        out[0..8].copy_from_slice(b"\x89EMQ\r\n\x1a\n");
        out[8..10].copy_from_slice(&major.to_le_bytes());
        out[10..12].copy_from_slice(&minor.to_le_bytes());
        out[16..24].copy_from_slice(&file_length.to_le_bytes());
        out[24..28].copy_from_slice(&(sections.len() as u32).to_le_bytes());
        out[28..32].copy_from_slice(&(entry_size as u32).to_le_bytes());
        out[32..40].copy_from_slice(&64u64.to_le_bytes());
        out[40..48].copy_from_slice(&(payload_offset as u64).to_le_bytes());
        for (i, (s, (offset, crc))) in sections.iter().zip(&entries).enumerate() {
            let e = &mut out[64 + i * entry_size..64 + (i + 1) * entry_size];
            e[0..4].copy_from_slice(&s.kind.to_le_bytes());
            e[4..8].copy_from_slice(&s.channel.to_le_bytes());
            e[8..12].copy_from_slice(&s.dtype.to_le_bytes());
            e[12..16].copy_from_slice(&s.columns.to_le_bytes());
            e[16..24].copy_from_slice(&s.rows.to_le_bytes());
            e[24..32].copy_from_slice(&offset.to_le_bytes());
            e[32..40].copy_from_slice(&(s.data.len() as u64).to_le_bytes());
            e[40..44].copy_from_slice(&crc.to_le_bytes());
            e[48..].fill(0xEE);
        }
        let payload_crc = crc32fast::hash(&out[payload_offset..]);
        out[48..52].copy_from_slice(&payload_crc.to_le_bytes());
        let mut h = crc32fast::Hasher::new();
        h.update(&out[..60]);
        h.update(&out[64..payload_offset]);
        out[60..64].copy_from_slice(&h.finalize().to_le_bytes());
        out
    }

    /// Patches bytes of a valid file, then repairs every CRC so that only the
    /// patched meaning remains wrong (header fields, table entries, data).
    pub fn patch_and_reseal(b: &[u8], patch: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
        let mut out = b.to_vec();
        patch(&mut out);
        reseal(&mut out);
        out
    }

    /// Recomputes the section, payload and header CRCs from the (possibly
    /// lying) table, where the table still lies within the file.
    pub fn reseal(out: &mut [u8]) {
        let count = u32_at(out, 24) as usize;
        let entry_size = u32_at(out, 28) as usize;
        let table = u64_at(out, 32) as usize;
        let payload_offset = u64_at(out, 40) as usize;
        for i in 0..count {
            // Entries that do not lie within the file are left alone.
            let Some(at) = i
                .checked_mul(entry_size)
                .and_then(|x| x.checked_add(table))
                .filter(|at| at.checked_add(48).is_some_and(|end| end <= out.len()))
            else {
                break;
            };
            let (offset, length) = (u64_at(out, at + 24) as usize, u64_at(out, at + 32) as usize);
            if let Some(data) = offset
                .checked_add(length)
                .and_then(|end| out.get(offset..end))
            {
                let crc = crc32fast::hash(data);
                out[at + 40..at + 44].copy_from_slice(&crc.to_le_bytes());
            }
        }
        if let Some(payload) = out.get(payload_offset..) {
            let crc = crc32fast::hash(payload);
            out[48..52].copy_from_slice(&crc.to_le_bytes());
        }
        let mut h = crc32fast::Hasher::new();
        h.update(&out[..60]);
        h.update(&out[64..payload_offset.clamp(64, out.len())]);
        let crc = h.finalize();
        out[60..64].copy_from_slice(&crc.to_le_bytes());
    }

    /// Byte offset of table entry `i`'s field at `field` (default layout).
    pub fn entry_field(i: usize, field: usize) -> usize {
        64 + i * 48 + field
    }
}

/// Index of the first table entry of `kind` (and channel).
fn entry_index(bytes: &[u8], kind: u32, channel: u32) -> usize {
    let (_, _, sections) = spec::split(bytes);
    sections
        .iter()
        .position(|s| s.kind == kind && s.channel == channel)
        .expect("the section exists")
}

// ---- round trips -------------------------------------------------------------

#[test]
fn round_trips_are_bit_exact_in_memory_and_on_disk() {
    let dir = scratch_dir("roundtrip");
    for (name, file) in [
        ("golden", golden_content()),
        ("awkward", awkward_xyz()),
        ("property", property_file()),
    ] {
        let bytes = encode_emq(&file).unwrap();
        let back = decode_emq(&bytes, name).unwrap();
        assert_bit_identical(&file, &back);
        let path = dir.join(format!("{name}.emq"));
        write_emq(&path, &file).unwrap();
        assert_eq!(
            std::fs::read(&path).unwrap(),
            bytes,
            "{name}: file and memory encodings differ"
        );
        assert_bit_identical(&file, &read_emq(&path).unwrap());
        assert_eq!(
            encode_emq(&back).unwrap(),
            bytes,
            "{name}: re-encoding changes the bytes"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_layout_matches_the_spec() {
    let bytes = encode_emq(&golden_content()).unwrap();
    let (major, minor, sections) = spec::split(&bytes);
    // The lowest minor that holds the contents: 1.1 unless the coarse solver ran.
    assert_eq!((major, minor), (FORMAT_MAJOR, 1));
    assert_eq!(FORMAT_MINOR, 4);
    let kinds: Vec<(u32, u32, u32, u32, u64)> = sections
        .iter()
        .map(|s| (s.kind, s.channel, s.dtype, s.columns, s.rows))
        .collect();
    assert_eq!(
        kinds,
        vec![
            (1, 0, 1, 1, sections[0].data.len() as u64),
            (2, 0, 2, 3, 12),
            (3, 0, 3, 3, 20),
            (4, 0, 2, 3, 12),
            (5, 0, 2, 3, 12),
            (6, 0, 2, 12, 2),
            (7, 0, 2, 1, 12)
        ]
    );
    // Re-assembling the sections with the spec's rules gives the same bytes.
    assert_eq!(spec::assemble(1, 1, 48, &sections), bytes);
    // Arrays are plain little-endian values.
    let file = golden_content();
    let x0 = f64::from_le_bytes(sections[1].data[0..8].try_into().unwrap());
    assert_eq!(x0.to_bits(), file.positions[0].x.to_bits());
    let t5 = u32::from_le_bytes(
        sections[2].data[5 * 12 + 8..5 * 12 + 12]
            .try_into()
            .unwrap(),
    );
    assert_eq!(t5, file.triangles[5][2]);
    let imf2_v3 = f64::from_le_bytes(
        sections[5].data[(12 + 3) * 8..(12 + 4) * 8]
            .try_into()
            .unwrap(),
    );
    assert_eq!(imf2_v3.to_bits(), file.channels[0].imf(1)[3].to_bits());
    // The metadata is JSON with the documented fields.
    let meta: serde_json::Value = serde_json::from_slice(&sections[0].data).unwrap();
    assert_eq!(meta["mesh"]["vertex_count"], 12);
    assert_eq!(meta["signal"]["kind"], "radius");
    assert_eq!(meta["options"]["stop"]["rule"], "rilling");
    // Fields of 1.1, written as the biharmonic defaults for a dense envelope;
    // the dense limit is not part of the result, so it is always the default.
    assert_eq!(meta["options"]["laplacian"], "intrinsic-delaunay");
    assert_eq!(meta["options"]["solver"], "auto");
    assert_eq!(
        meta["options"]["max_dense_extrema"],
        empiq_emd::DEFAULT_MAX_DENSE_EXTREMA
    );
    assert_eq!(meta["channels"][0]["imfs"][1]["stop"], "max-sifts");
    assert_eq!(
        meta["provenance"]["mesh_crc32"],
        mesh_crc32(&file.positions, &file.triangles)
    );
    let mut joined = sections[1].data.clone();
    joined.extend_from_slice(&sections[2].data);
    assert_eq!(
        crc32fast::hash(&joined),
        file.mesh_crc32(),
        "mesh_crc32 is the CRC of positions then triangles"
    );
}

#[test]
fn non_finite_statistics_are_stored_as_null_and_read_as_nan() {
    let mut f = golden_content();
    f.param_report.as_mut().unwrap().seconds = f64::INFINITY;
    f.param_report.as_mut().unwrap().quality.mean_log_area_ratio = f64::NAN;
    f.channels[0].diagnostics[1].rms = f64::NEG_INFINITY;
    let bytes = encode_emq(&f).unwrap();
    let (_, _, sections) = spec::split(&bytes);
    let meta: serde_json::Value = serde_json::from_slice(&sections[0].data).unwrap();
    assert!(meta["sphere"]["report"]["seconds"].is_null());
    assert!(meta["channels"][0]["imfs"][1]["rms"].is_null());
    let back = decode_emq(&bytes, "stats.emq").unwrap();
    assert!(back.param_report.as_ref().unwrap().seconds.is_nan());
    assert!(
        back.param_report
            .as_ref()
            .unwrap()
            .quality
            .mean_log_area_ratio
            .is_nan()
    );
    assert!(back.channels[0].diagnostics[1].rms.is_nan());
    assert_eq!(
        back.channels[0].diagnostics[0].rms,
        f.channels[0].diagnostics[0].rms
    );
}

#[test]
fn clearing_timings_makes_files_reproducible() {
    let mut a = awkward_xyz();
    let mut b = awkward_xyz();
    b.param_report.as_mut().unwrap().seconds = 99.0;
    b.channels[1].timings = Some(PhaseTimes {
        total: 42.0,
        ..PhaseTimes::default()
    });
    assert_ne!(encode_emq(&a).unwrap(), encode_emq(&b).unwrap());
    a.clear_timings();
    b.clear_timings();
    assert_eq!(encode_emq(&a).unwrap(), encode_emq(&b).unwrap());
}

// ---- corruption --------------------------------------------------------------

#[test]
fn every_single_byte_corruption_is_detected() {
    for file in [golden_content(), awkward_xyz()] {
        let bytes = encode_emq(&file).unwrap();
        assert!(
            bytes.len() < 8192,
            "keep the test file small: {} bytes",
            bytes.len()
        );
        let mut copy = bytes.clone();
        for i in 0..bytes.len() {
            for mask in [0x01u8, 0x80, 0xff] {
                copy[i] = bytes[i] ^ mask;
                let result = std::panic::catch_unwind(|| decode_emq(&copy, "flipped.emq"));
                match result {
                    Err(_) => panic!("decoding panicked with byte {i} xor {mask:#04x}"),
                    Ok(Ok(_)) => panic!("byte {i} xor {mask:#04x} went undetected"),
                    Ok(Err(e)) => assert!(e.to_string().starts_with("flipped.emq"), "{e}"),
                }
            }
            copy[i] = bytes[i];
        }
    }
}

/// Corruptions that keep every CRC valid (the CRCs are recomputed after the
/// change) reach the structural checks: for every byte of the header and the
/// section table, decoding never panics, and it only succeeds where the byte
/// has no meaning in 1.0 (reserved bytes, flags, the minor) or is a CRC that
/// the resealing rewrote, and then with the same content.
#[test]
fn resealed_header_and_table_corruptions_never_panic() {
    let file = golden_content();
    let bytes = encode_emq(&file).unwrap();
    let payload_offset = u64::from_le_bytes(bytes[40..48].try_into().unwrap()) as usize;
    let mut accepted = Vec::new();
    for i in 0..payload_offset {
        for mask in [0x01u8, 0x10, 0x80, 0xff] {
            let mutated = spec::patch_and_reseal(&bytes, |b| b[i] ^= mask);
            match std::panic::catch_unwind(|| decode_emq(&mutated, "resealed.emq")) {
                Err(_) => panic!("decoding panicked with byte {i} xor {mask:#04x} (CRCs resealed)"),
                Ok(Ok(back)) => {
                    assert_bit_identical(&file, &back);
                    accepted.push(i);
                }
                Ok(Err(_)) => {}
            }
        }
    }
    accepted.dedup();
    let entry_crc_or_reserved = |i: usize| i >= 64 && (i - 64) % 48 >= 40;
    for &i in &accepted {
        assert!(
            (10..16).contains(&i) || (48..64).contains(&i) || entry_crc_or_reserved(i),
            "byte {i} was changed and the file still decoded: it should mean something"
        );
    }
    // The minor, the flags and the reserved bytes really are ignored.
    assert!(accepted.contains(&10) && accepted.contains(&12) && accepted.contains(&52));
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(400))]

    /// Several bytes anywhere changed, CRCs resealed: decoding may succeed
    /// (the payload then simply holds other valid data) but never panics.
    #[test]
    fn resealed_random_corruptions_never_panic(
        edits in proptest::collection::vec((proptest::prelude::any::<proptest::sample::Index>(), 1u8..=255), 1..6),
        xyz in proptest::prelude::any::<bool>(),
    ) {
        let file = if xyz { awkward_xyz() } else { golden_content() };
        let bytes = encode_emq(&file).unwrap();
        let mutated = spec::patch_and_reseal(&bytes, |b| {
            for (at, mask) in &edits {
                b[at.index(bytes.len())] ^= mask;
            }
        });
        let outcome = std::panic::catch_unwind(|| decode_emq(&mutated, "fuzzed.emq").map(|_| ()));
        proptest::prop_assert!(outcome.is_ok(), "decoding panicked after edits {:?}", edits);
    }
}

#[test]
fn errors_can_cross_threads() {
    fn assert_send_sync<T: Send + Sync + 'static>() {}
    assert_send_sync::<EmqError>();
}

#[test]
fn every_truncation_and_extension_is_rejected() {
    let bytes = encode_emq(&golden_content()).unwrap();
    for n in 0..bytes.len() {
        match decode_emq(&bytes[..n], "short.emq") {
            Ok(_) => panic!("a file truncated to {n} bytes was accepted"),
            Err(e) => {
                let msg = e.to_string();
                if n >= 64 {
                    assert!(matches!(e, EmqError::LengthMismatch { .. }), "{n}: {msg}");
                    assert!(msg.contains("truncated"), "{msg}");
                } else {
                    assert!(matches!(e, EmqError::TooShort { .. }), "{n}: {msg}");
                }
            }
        }
    }
    let mut longer = bytes.clone();
    longer.push(0);
    let e = decode_emq(&longer, "long.emq").unwrap_err();
    assert!(e.to_string().contains("extra bytes"), "{e}");
    // A truncated file on disk too.
    let dir = scratch_dir("truncated");
    let path = dir.join("cut.emq");
    std::fs::write(&path, &bytes[..bytes.len() - 100]).unwrap();
    assert!(matches!(
        read_emq(&path),
        Err(EmqError::LengthMismatch { .. })
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn other_files_and_missing_files_get_clear_errors() {
    let e = decode_emq(b"ply\nformat binary_little_endian 1.0\n", "mesh.ply").unwrap_err();
    assert!(matches!(e, EmqError::BadMagic { .. }));
    assert!(
        e.to_string().contains("mesh.ply: byte 0: not an .emq file"),
        "{e}"
    );
    let e = decode_emq(b"", "empty.emq").unwrap_err();
    assert!(e.to_string().contains("0 bytes"), "{e}");
    let e = read_emq("/nonexistent/dir/x.emq").unwrap_err();
    assert!(matches!(e, EmqError::Io { .. }));
    assert!(e.to_string().contains("/nonexistent/dir/x.emq"), "{e}");
}

#[test]
fn headers_that_lie_are_rejected_before_allocating() {
    let bytes = encode_emq(&golden_content()).unwrap();
    let imfs = entry_index(&bytes, 6, 0);
    // 2^40 IMF rows, with a length that agrees: rejected as past the end of the file.
    let lie = spec::patch_and_reseal(&bytes, |b| {
        let rows: u64 = 1 << 40;
        b[spec::entry_field(imfs, 16)..][..8].copy_from_slice(&rows.to_le_bytes());
        b[spec::entry_field(imfs, 32)..][..8].copy_from_slice(&(rows * 12 * 8).to_le_bytes());
    });
    let e = decode_emq(&lie, "lying.emq").unwrap_err();
    assert!(matches!(e, EmqError::Section { .. }), "{e}");
    assert!(
        e.to_string().contains("run past the end of the file"),
        "{e}"
    );
    // A row count that disagrees with the length.
    let lie = spec::patch_and_reseal(&bytes, |b| {
        b[spec::entry_field(imfs, 16)..][..8].copy_from_slice(&3u64.to_le_bytes());
    });
    let e = decode_emq(&lie, "lying.emq").unwrap_err();
    assert!(e.to_string().contains("3 rows × 12 columns"), "{e}");
    // A section count far beyond the file: the header CRC is not even computed.
    let mut lie = bytes.clone();
    lie[24..28].copy_from_slice(&u32::MAX.to_le_bytes());
    let e = decode_emq(&lie, "lying.emq").unwrap_err();
    assert!(matches!(e, EmqError::Header { offset: 24, .. }), "{e}");
    // Overflowing offset + length.
    let lie = spec::patch_and_reseal(&bytes, |b| {
        b[spec::entry_field(imfs, 24)..][..8].copy_from_slice(&(u64::MAX - 7).to_le_bytes());
    });
    assert!(
        decode_emq(&lie, "lying.emq")
            .unwrap_err()
            .to_string()
            .contains("past the end")
    );
    // Misaligned section.
    let lie = spec::patch_and_reseal(&bytes, |b| {
        let at = spec::entry_field(imfs, 24);
        let offset = u64::from_le_bytes(b[at..at + 8].try_into().unwrap());
        b[at..at + 8].copy_from_slice(&(offset + 4).to_le_bytes());
    });
    assert!(
        decode_emq(&lie, "lying.emq")
            .unwrap_err()
            .to_string()
            .contains("not a multiple of 8")
    );
}

#[test]
fn bad_values_with_valid_checksums_are_named_precisely() {
    let file = golden_content();
    let bytes = encode_emq(&file).unwrap();
    let (_, _, sections) = spec::split(&bytes);
    let offset_of = |i: usize| {
        let at = spec::entry_field(i, 24);
        u64::from_le_bytes(bytes[at..at + 8].try_into().unwrap()) as usize
    };

    // Face 7, corner 2 points at vertex 12 of 12.
    let tri = entry_index(&bytes, 3, 0);
    let at = offset_of(tri) + (7 * 3 + 2) * 4;
    let bad = spec::patch_and_reseal(&bytes, |b| {
        b[at..at + 4].copy_from_slice(&12u32.to_le_bytes())
    });
    let e = decode_emq(&bad, "faces.emq").unwrap_err();
    assert!(
        matches!(e, EmqError::FaceIndex { face: 7, corner: 2, index: 12, vertex_count: 12, offset, .. } if offset == at as u64),
        "{e}"
    );
    assert!(
        e.to_string()
            .contains(&format!("byte {at}: face 7 corner 2 refers to vertex 12")),
        "{e}"
    );

    // IMF 1 at vertex 5 is NaN.
    let imfs = entry_index(&bytes, 6, 0);
    let at = offset_of(imfs) + (12 + 5) * 8;
    let bad = spec::patch_and_reseal(&bytes, |b| {
        b[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes())
    });
    let e = decode_emq(&bad, "nan.emq").unwrap_err();
    assert!(
        matches!(
            e,
            EmqError::NonFinite {
                row: 1,
                column: 5,
                ..
            }
        ),
        "{e}"
    );
    assert!(
        e.to_string().contains(&format!(
            "byte {at}: section imfs (channel 0) row 1 column 5 is not finite (NaN)"
        )),
        "{e}"
    );

    // Sphere vertex 3, z is infinite.
    let sphere = entry_index(&bytes, 4, 0);
    let at = offset_of(sphere) + (3 * 3 + 2) * 8;
    let bad = spec::patch_and_reseal(&bytes, |b| {
        b[at..at + 8].copy_from_slice(&f64::INFINITY.to_le_bytes())
    });
    let e = decode_emq(&bad, "inf.emq").unwrap_err();
    assert!(
        matches!(
            e,
            EmqError::NonFinite {
                row: 3,
                column: 2,
                ..
            }
        ),
        "{e}"
    );

    // A corrupted section reports its checksum, not the NaN the corruption made.
    let mut corrupt = bytes.clone();
    let at = offset_of(imfs) + 8;
    corrupt[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    let e = decode_emq(&corrupt, "corrupt.emq").unwrap_err();
    assert!(
        e.to_string()
            .contains("checksum mismatch in section imfs (channel 0)"),
        "{e}"
    );

    // Metadata that disagrees with the sections.
    let mut meta: serde_json::Value = serde_json::from_slice(&sections[0].data).unwrap();
    meta["mesh"]["vertex_count"] = 13.into();
    let mut s = sections.clone();
    s[0].data = serde_json::to_vec(&meta).unwrap();
    s[0].rows = s[0].data.len() as u64;
    let e = decode_emq(&spec::assemble(1, 0, 48, &s), "meta.emq").unwrap_err();
    assert!(matches!(e, EmqError::Inconsistent { .. }), "{e}");
    assert!(e.to_string().contains("13 vertices"), "{e}");

    // An unknown envelope name in the options.
    let mut meta: serde_json::Value = serde_json::from_slice(&sections[0].data).unwrap();
    meta["options"]["envelope"] = "spline".into();
    let mut s = sections.clone();
    s[0].data = serde_json::to_vec(&meta).unwrap();
    s[0].rows = s[0].data.len() as u64;
    let e = decode_emq(&spec::assemble(1, 0, 48, &s), "meta.emq").unwrap_err();
    assert!(
        e.to_string().contains("options.envelope") && e.to_string().contains("spline"),
        "{e}"
    );

    // A missing residual section.
    let s: Vec<_> = sections.iter().filter(|s| s.kind != 7).cloned().collect();
    let e = decode_emq(&spec::assemble(1, 0, 48, &s), "missing.emq").unwrap_err();
    assert!(
        e.to_string()
            .contains("channel 0 (radius) has no residual section"),
        "{e}"
    );

    // Invalid JSON names its byte.
    let mut s = sections.clone();
    s[0].data[0] = b'[';
    let e = decode_emq(&spec::assemble(1, 0, 48, &s), "json.emq").unwrap_err();
    assert!(matches!(e, EmqError::Metadata { .. }), "{e}");
}

// ---- versions ----------------------------------------------------------------

#[test]
fn a_newer_minor_with_unknown_fields_and_sections_is_readable() {
    let file = golden_content();
    let bytes = encode_emq(&file).unwrap();
    let (_, _, mut sections) = spec::split(&bytes);
    let mut meta: serde_json::Value = serde_json::from_slice(&sections[0].data).unwrap();
    meta["colour_map"] = serde_json::json!({"name": "viridis", "range": [0, 1]});
    meta["signal"]["smoothing"] = 0.5.into();
    meta["channels"][0]["imfs"][0]["frequency"] = 12.into();
    meta["options"]["future_option"] = true.into();
    meta["provenance"]["host"] = "lab-3".into();
    sections[0].data = serde_json::to_vec_pretty(&meta).unwrap();
    sections[0].rows = sections[0].data.len() as u64;
    // An unknown section (kind 99, a made-up element type) between known ones,
    // and one at the end with an odd length.
    let unknown = spec::Section {
        kind: 99,
        channel: 5,
        dtype: 77,
        columns: 2,
        rows: 3,
        data: vec![0xAB; 40],
    };
    sections.insert(3, unknown.clone());
    sections.push(spec::Section {
        data: vec![1, 2, 3],
        ..unknown
    });
    // Newer minors may also lengthen table entries.
    let newer = spec::assemble(1, 7, 56, &sections);
    let back = decode_emq(&newer, "newer-minor.emq").unwrap();
    assert_bit_identical(&file, &back);
}

/// The golden content as a noise-assisted decomposition (format 2.0).
fn golden_ensemble_content() -> EmqFile {
    let mut file = golden_content();
    file.options.ensemble = Some(empiq_emd::EnsembleOptions {
        method: empiq_emd::EnsembleMethod::Ceemdan,
        trials: 50,
        noise: 0.1,
        seed: u64::MAX,
        density: empiq_emd::NoiseDensity::Area,
    });
    for c in &mut file.channels {
        c.ensemble_spread = Some((0..c.imf_count()).map(|k| 0.25 / (k + 1) as f64).collect());
    }
    file
}

#[test]
fn an_ensemble_is_written_as_2_0_and_reads_back_with_its_spread() {
    let mut file = golden_ensemble_content();
    let bytes = encode_emq(&file).unwrap();
    let (major, minor, _) = spec::split(&bytes);
    assert_eq!((major, minor), (empiq_emq::ENSEMBLE_MAJOR, 0));
    let back = decode_emq(&bytes, "ensemble.emq").unwrap();
    assert_eq!(back.options, file.options);
    assert_eq!(
        back.channels[0].ensemble_spread,
        file.channels[0].ensemble_spread
    );
    assert_bit_identical(&file, &back);
    // Plain decompositions stay 1.x, so every 1.x reader reads them.
    assert_eq!(spec::split(&encode_emq(&golden_content()).unwrap()).0, 1);
    // A spread that does not match the IMF count is refused, naming the channel.
    file.channels[0].ensemble_spread = Some(vec![0.1]);
    let e = decode_emq(&encode_emq(&file).unwrap(), "bad.emq").unwrap_err();
    assert!(e.to_string().contains("channels[0].ensemble_spread"), "{e}");
}

#[test]
fn a_coarse_decomposition_is_written_as_1_2_and_reads_back() {
    let mut file = golden_content();
    file.options.envelope = empiq_emd::BiharmonicOptions {
        solver: empiq_emd::BiharmonicSolver::Coarse,
        laplacian: LaplacianKind::Cotangent,
        ..Default::default()
    }
    .into();
    let bytes = encode_emq(&file).unwrap();
    let (major, minor, _) = spec::split(&bytes);
    assert_eq!((major, minor), (1, 2));
    let back = decode_emq(&bytes, "coarse.emq").unwrap();
    assert_eq!(back.options, file.options);
    assert_bit_identical(&file, &back);
}

/// Each 1.3 addition alone makes the file 1.3 and reads back; a 1.2 reader, which
/// knows no `rms-mean` rule, refuses such a file by that rule's name rather than
/// misread its stopping rule.
#[test]
fn the_1_3_additions_are_written_as_1_3_and_read_back() {
    type Change = fn(&mut EmqFile);
    let variants: [(&str, Change); 4] = [
        ("rms-mean", |f| f.options.stop = StopRule::RmsMean(0.01)),
        ("imf-stop", |f| {
            f.options.imf_stop = empiq_emd::ImfStop::Extrema
        }),
        ("preset", |f| f.preset = Some("paper".to_owned())),
        ("fallback", |f| {
            f.channels[0].fallback = Some("the sphere's solve failed".to_owned())
        }),
    ];
    for (name, change) in variants {
        let mut file = golden_content();
        change(&mut file);
        let bytes = encode_emq(&file).unwrap();
        let (major, minor, _) = spec::split(&bytes);
        assert_eq!((major, minor), (1, 3), "{name}");
        let back = decode_emq(&bytes, "new.emq").unwrap();
        assert_bit_identical(&file, &back);
        assert_eq!(back.preset, file.preset, "{name}");
        assert_eq!(
            back.channels[0].fallback, file.channels[0].fallback,
            "{name}"
        );
        assert_eq!(back.options, file.options, "{name}");
    }
}

/// A sphere that was the mesh's own map is recorded (1.4) and reads back; files
/// without it keep their lower minor and do not carry the field.
#[test]
fn a_mesh_that_was_its_own_sphere_is_written_as_1_4_and_reads_back() {
    let mut file = golden_content();
    file.param_report.as_mut().unwrap().diagnostics.on_sphere = true;
    let bytes = encode_emq(&file).unwrap();
    let (major, minor, _) = spec::split(&bytes);
    assert_eq!((major, minor), (1, 4));
    let back = decode_emq(&bytes, "own-sphere.emq").unwrap();
    assert!(back.param_report.as_ref().unwrap().diagnostics.on_sphere);
    assert_bit_identical(&file, &back);
    let plain = encode_emq(&golden_content()).unwrap();
    assert!(!String::from_utf8_lossy(&plain).contains("on_sphere"));
}

#[test]
fn a_newer_major_is_refused_with_a_clear_message() {
    let bytes = encode_emq(&golden_content()).unwrap();
    let (_, _, sections) = spec::split(&bytes);
    let newer = spec::assemble(4, 0, 48, &sections);
    let e = decode_emq(&newer, "future.emq").unwrap_err();
    assert!(
        matches!(
            e,
            EmqError::UnsupportedVersion {
                major: 4,
                minor: 0,
                ..
            }
        ),
        "{e}"
    );
    let msg = e.to_string();
    assert!(
        msg.contains("format 4.0") && msg.contains("newer") && msg.contains("1.x, 2.x and 3.x"),
        "{msg}"
    );
    // Only the magic and the version are read: the rest may be anything.
    let mut garbage = b"\x89EMQ\r\n\x1a\n\x04\x00\x01\x00".to_vec();
    garbage.extend_from_slice(&[0xFF; 10]);
    assert!(matches!(
        decode_emq(&garbage, "g.emq"),
        Err(EmqError::UnsupportedVersion {
            major: 4,
            minor: 1,
            ..
        })
    ));
}

// ---- golden file -------------------------------------------------------------

const GOLDEN: &str = "tests/golden/emq-v1.0-radius.emq";
const GOLDEN_ENSEMBLE: &str = "tests/golden/emq-v2.0-ceemdan.emq";
const GOLDEN_SURFACE: &str = "tests/golden/emq-v3.0-open.emq";

/// Reads a golden file (writing it first under `EMPIQ_BLESS=1`), checks its
/// version bytes and that it decodes to `expected` bit for bit, and that the
/// radius recipe rebuilds the mesh to rounding; returns what was read.
fn read_golden(relative: &str, expected: &EmqFile, version: [u8; 4]) -> EmqFile {
    let path = workspace_root().join(relative);
    if std::env::var("EMPIQ_BLESS").is_ok_and(|v| v == "1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        write_emq(&path, expected).unwrap();
        eprintln!("blessed {}", path.display());
    }
    let bytes = std::fs::read(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; generate it once with EMPIQ_BLESS=1 cargo test -p empiq-emq --test emq golden",
            path.display()
        )
    });
    assert_eq!(&bytes[8..12], &version, "{relative}: the format version");
    let back = read_emq(&path).unwrap();
    assert_bit_identical(expected, &back);
    // What reconstruct needs: the radius recipe rebuilds the mesh to rounding.
    let rebuilt = back.reconstruct_positions().unwrap();
    for (i, (p, q)) in rebuilt.iter().zip(&back.positions).enumerate() {
        assert!(
            (p - q).norm() <= 4.0 * f64::EPSILON,
            "vertex {i}: {p:?} vs {q:?}"
        );
    }
    back
}

#[test]
fn the_golden_file_stays_readable() {
    let back = read_golden(GOLDEN, &golden_content(), [1, 0, 0, 0]);
    back.to_sphere_mesh()
        .expect("the golden mesh is a closed genus-0 surface");
}

/// The golden content cut open (its last face removed) and stored without a
/// sphere, as format 3.0 does for a mesh decomposed on the surface.
fn golden_open_content() -> EmqFile {
    let mut file = golden_content();
    file.triangles.pop();
    file.sphere.clear();
    file.param_report = None;
    file.shape = Some(SurfaceShape {
        components: 1,
        boundary_loops: vec![3],
        genus: Some(0),
        unreferenced_vertices: 0,
        pinched_vertices: 0,
    });
    file.options.envelope = EnvelopeKind::Biharmonic.into();
    if let Some(b) = file.options.envelope.biharmonic_mut() {
        b.domain = Domain::Surface;
    }
    file
}

#[test]
fn the_golden_2_0_file_stays_readable() {
    let expected = golden_ensemble_content();
    let back = read_golden(GOLDEN_ENSEMBLE, &expected, [2, 0, 0, 0]);
    assert_eq!(back.options.ensemble, expected.options.ensemble);
    back.to_sphere_mesh()
        .expect("the golden mesh is a closed genus-0 surface");
}

#[test]
fn the_golden_3_0_file_stays_readable() {
    let back = read_golden(GOLDEN_SURFACE, &golden_open_content(), [3, 0, 0, 0]);
    let mesh = back.to_surface_mesh().unwrap();
    assert_eq!(Some(mesh.shape()), back.shape.as_ref());
    assert!(back.to_sphere_mesh().is_err() && !back.has_sphere());
}

/// The spec's Python sketch, run on the golden file when python3 is present.
#[test]
fn the_python_reader_in_the_spec_reads_the_golden_file() {
    let root = workspace_root();
    let spec = std::fs::read_to_string(root.join("docs/emq-format.md")).unwrap();
    let start = spec
        .find("```python\n")
        .expect("the spec has a python block")
        + "```python\n".len();
    let end = start + spec[start..].find("```").unwrap();
    let dir = scratch_dir("python");
    let script = dir.join("read_emq.py");
    std::fs::write(&script, &spec[start..end]).unwrap();
    let output = match std::process::Command::new("python3")
        .arg(&script)
        .arg(root.join(GOLDEN))
        .output()
    {
        Ok(o) => o,
        Err(e) => {
            eprintln!(
                "notice: python3 is not available ({e}); the spec's reader sketch was not run"
            );
            return;
        }
    };
    std::fs::remove_dir_all(&dir).unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "python failed: {stdout}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let expected = golden_content();
    let rebuilt = expected.reconstruct_positions().unwrap();
    let worst = rebuilt
        .iter()
        .zip(&expected.positions)
        .map(|(p, q)| (p - q).amax())
        .fold(0.0, f64::max);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines[0], "format 1.0, 12 vertices, 20 faces, signal radius");
    assert_eq!(
        lines[1],
        "channel radius: 2 IMFs, stops converged,max-sifts"
    );
    let py_worst: f64 = lines[2]
        .strip_prefix("max |c + r*u - v| = ")
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        py_worst <= 4.0 * f64::EPSILON && (py_worst - worst).abs() <= f64::EPSILON,
        "{py_worst} vs {worst}"
    );
}

// ---- writer refusals and atomicity -------------------------------------------

#[test]
fn the_writer_refuses_what_would_not_load() {
    type Breaker = Box<dyn Fn(&mut EmqFile)>;
    let cases: Vec<(&str, Breaker)> = vec![
        (
            "vertex 3 has a non-finite position",
            Box::new(|f| f.positions[3].y = f64::NAN),
        ),
        (
            "face 2 [0, 1, 12]",
            Box::new(|f| f.triangles[2] = [0, 1, 12]),
        ),
        (
            "the sphere has 11 positions",
            Box::new(|f| {
                f.sphere.pop();
            }),
        ),
        (
            "residual at vertex 4 is not finite",
            Box::new(|f| f.channels[0].residual[4] = f64::INFINITY),
        ),
        (
            "IMF 1 at vertex 2 is not finite",
            Box::new(|f| f.channels[0].imfs[14] = f64::NAN),
        ),
        (
            "expected 12 and 2×12",
            Box::new(|f| {
                f.channels[0].imfs.pop();
            }),
        ),
        (
            "a xyz signal has 3 channel(s) but the file has 1",
            Box::new(|f| f.signal = SignalDescriptor::Xyz),
        ),
        (
            "options: invalid option max_sifts",
            Box::new(|f| f.options.max_sifts = 0),
        ),
        (
            "the radius centre",
            Box::new(|f| {
                if let SignalDescriptor::Radius { centre, .. } = &mut f.signal {
                    centre.x = f64::INFINITY;
                }
            }),
        ),
        (
            "0 vertices",
            Box::new(|f| {
                f.positions.clear();
                f.sphere.clear();
            }),
        ),
    ];
    let dir = scratch_dir("refusals");
    let target = dir.join("keep.emq");
    let good = golden_content();
    write_emq(&target, &good).unwrap();
    let before = std::fs::read(&target).unwrap();
    for (needle, break_it) in cases {
        let mut f = golden_content();
        break_it(&mut f);
        let e = encode_emq(&f).unwrap_err();
        assert!(matches!(e, EmqError::Invalid { .. }), "{e}");
        assert!(
            e.to_string().contains(needle),
            "expected {needle:?} in: {e}"
        );
        let e = write_emq(&target, &f).unwrap_err();
        assert!(e.to_string().contains("keep.emq"), "{e}");
    }
    assert_eq!(
        std::fs::read(&target).unwrap(),
        before,
        "a refused write changed the target"
    );
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        names,
        vec![std::ffi::OsString::from("keep.emq")],
        "temporary files left behind"
    );
    let e = write_emq(dir.join("no/such/dir/x.emq"), &good).unwrap_err();
    assert!(
        matches!(e, EmqError::Io { .. }) && e.to_string().contains("no/such/dir"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

// ---- conversions -------------------------------------------------------------

#[test]
fn the_pipeline_result_survives_the_file() {
    let mesh = SphereMesh::from_soup(shapes::planet(2, 7)).unwrap();
    let sphere = empiq_sphere::parametrize(&mesh, &empiq_sphere::ParamOptions::default()).unwrap();
    let signal = Signal::radius(&mesh, None).unwrap();
    let options = EmdOptions {
        max_imfs: 3,
        ..EmdOptions::default()
    };
    let decompositions =
        empiq_emd::decompose_signal(&mesh, &sphere.positions, &signal, &options, &mut |_| {})
            .unwrap();
    let provenance = Provenance {
        tool_version: "test".to_owned(),
        input_file: Some("planet.obj".to_owned()),
        created: empiq_emq::rfc3339_utc(1_798_761_600),
    };
    // A decomposition records the options it ran with (the solver `Auto` resolved
    // to), and the file stores those.
    let solver_of = |o: &EmdOptions| o.envelope.biharmonic().map(|b| b.solver);
    assert_eq!(
        solver_of(&decompositions[0].options),
        Some(BiharmonicSolver::Direct)
    );
    let file = EmqFile::from_parts(
        &mesh,
        Some(&sphere),
        &signal,
        &decompositions,
        &decompositions[0].options,
        provenance,
    )
    .unwrap();
    assert_eq!(solver_of(&file.options), Some(BiharmonicSolver::Direct));
    let back = decode_emq(&encode_emq(&file).unwrap(), "planet.emq").unwrap();
    assert_bit_identical(&file, &back);

    assert_eq!(back.to_sphere_mesh().unwrap().triangles(), mesh.triangles());
    assert_eq!(back.to_parametrization().unwrap(), sphere);
    assert_eq!(back.to_signal().geometry, signal.geometry);
    for (c, d) in decompositions.iter().enumerate() {
        let again: Decomposition = back.channels[c].to_decomposition(&back.options);
        assert_eq!(&again, d);
        assert_eq!(
            bits(&back.channels[c].reconstruct()),
            bits(&d.reconstruct()),
            "same summation order"
        );
    }
    // The emd crate's own recipe and ours agree bit for bit.
    let sums: Vec<Vec<f64>> = back.channels.iter().map(ChannelData::reconstruct).collect();
    let slices: Vec<&[f64]> = sums.iter().map(Vec::as_slice).collect();
    assert_eq!(
        bits3(&back.rebuild_positions(&slices).unwrap()),
        bits3(&signal.positions(&slices).unwrap())
    );
    // And rebuild the input mesh to the promised tolerance (1e-9 × bbox diagonal).
    let rebuilt = back.reconstruct_positions().unwrap();
    let worst = rebuilt
        .iter()
        .zip(mesh.positions())
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max);
    assert!(worst <= 1e-9 * 2.0, "max vertex error {worst}");

    // Parts that disagree are refused.
    let e = EmqFile::from_parts(
        &mesh,
        Some(&sphere),
        &signal,
        &[],
        &options,
        back.provenance.clone(),
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("1 channel(s) but 0 decomposition(s)"),
        "{e}"
    );
    let other = EmdOptions {
        max_sifts: 7,
        ..options.clone()
    };
    let e = EmqFile::from_parts(
        &mesh,
        Some(&sphere),
        &signal,
        &decompositions,
        &other,
        back.provenance.clone(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("other options"), "{e}");
}

#[test]
fn gains_drop_and_scale_imfs_exactly() {
    let f = golden_content();
    let ch = &f.channels[0];
    let (imf1, imf2) = (ch.imf(0), ch.imf(1));
    let only_second = ch.weighted_sum(&[0.0, 1.0], 1.0).unwrap();
    for v in 0..ch.vertex_count() {
        assert_eq!(
            only_second[v].to_bits(),
            (imf2[v] + ch.residual[v]).to_bits(),
            "vertex {v}"
        );
    }
    let boosted = ch.weighted_sum(&[2.0, 1.0], 0.0).unwrap();
    for v in 0..ch.vertex_count() {
        assert_eq!(
            boosted[v].to_bits(),
            (2.0 * imf1[v] + imf2[v]).to_bits(),
            "vertex {v}"
        );
    }
    assert!(ch.weighted_sum(&[1.0], 1.0).is_err());

    // xyz rebuilds positions from the channels as given; values do not.
    let xyz = awkward_xyz();
    let cols: Vec<Vec<f64>> = (0..3)
        .map(|k| xyz.positions.iter().map(|p| p[k]).collect())
        .collect();
    let slices: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    assert_eq!(
        bits3(&xyz.rebuild_positions(&slices).unwrap()),
        bits3(&xyz.positions)
    );
    assert!(
        xyz.rebuild_positions(&slices[..2])
            .unwrap_err()
            .to_string()
            .contains("3 channel(s) but 2")
    );
    let prop = property_file();
    let e = prop
        .rebuild_positions(&[ch.residual.as_slice()])
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("a property signal does not describe positions"),
        "{e}"
    );
}

// ---- meshes without a sphere (3.0) -------------------------------------------

/// A decomposition of an open patch (a cap of the planet, cut open), as a file.
fn open_patch_file() -> EmqFile {
    let planet = SphereMesh::from_soup(shapes::planet(2, 7)).unwrap();
    let soup = planet.to_soup();
    let kept: Vec<[u32; 3]> = soup
        .triangles
        .iter()
        .filter(|t| t.iter().all(|&v| soup.positions[v as usize].z > -0.3))
        .copied()
        .collect();
    // Vertices below the cut stay in the file, used by no face.
    let mesh = SurfaceMesh::from_soup(TriangleSoup::new(soup.positions.clone(), kept)).unwrap();
    assert!(mesh.shape().unreferenced_vertices > 0);
    let signal = Signal::radius(&mesh, None).unwrap();
    let mut options = EmdOptions::default();
    options.envelope.biharmonic_mut().unwrap().domain = Domain::Surface;
    let d = SurfaceDecomposer::new(&mesh, &options)
        .unwrap()
        .decompose_signal(&signal, &mut |_| {})
        .unwrap();
    let provenance = Provenance {
        tool_version: "test".to_owned(),
        input_file: Some("cap.obj".to_owned()),
        created: empiq_emq::rfc3339_utc(1_798_761_600),
    };
    EmqFile::from_parts(&mesh, None, &signal, &d, &d[0].options, provenance).unwrap()
}

#[test]
fn a_mesh_without_a_sphere_is_a_3_0_file_with_its_topology() {
    let file = open_patch_file();
    let bytes = encode_emq(&file).unwrap();
    assert_eq!(u16::from_le_bytes([bytes[8], bytes[9]]), 3, "major");
    assert_eq!(u16::from_le_bytes([bytes[10], bytes[11]]), 0, "minor");
    let back = decode_emq(&bytes, "cap.emq").unwrap();
    assert_bit_identical(&file, &back);
    assert_eq!(back, file);
    assert!(!back.has_sphere() && back.sphere.is_empty());
    let shape = back.shape.clone().unwrap();
    assert_eq!(shape.boundary_loops.len(), 1);
    assert_eq!(
        back.options.envelope.biharmonic().unwrap().domain,
        Domain::Surface
    );
    // What needs the sphere says so and names the mesh's shape.
    let e = back.to_parametrization().unwrap_err().to_string();
    assert!(
        e.contains("without a parameter sphere") && e.contains("1 boundary loop"),
        "{e}"
    );
    assert!(back.to_sphere_mesh().is_err());
    assert_eq!(back.to_surface_mesh().unwrap().shape(), &shape);
    // The rebuilt mesh is the input, and the vertices no face uses are as read.
    let positions = back.reconstruct_positions().unwrap();
    let used: Vec<bool> = {
        let mut u = vec![false; file.positions.len()];
        file.triangles
            .iter()
            .flatten()
            .for_each(|&v| u[v as usize] = true);
        u
    };
    for ((p, q), used) in positions.iter().zip(&file.positions).zip(used) {
        if used {
            assert!((p - q).norm() <= 1e-12, "{p} {q}");
        } else {
            assert_eq!(p, q);
        }
    }
}

#[test]
fn a_3_0_file_must_have_a_sphere_and_its_report_or_neither() {
    let file = open_patch_file();
    // A sphere without a report (or a report without a sphere) is refused
    // when writing.
    let mut sphere_only = file.clone();
    sphere_only.sphere = file.positions.clone();
    assert!(encode_emq(&sphere_only).is_err());
    let mut report_too = file.clone();
    report_too.param_report = Some(report(Method::Tutte));
    assert!(encode_emq(&report_too).is_err());
    // A 1.x header on a file without the sphere section is refused when reading.
    let bytes = encode_emq(&file).unwrap();
    let (_, _, sections) = spec::split(&bytes);
    let older = spec::assemble(1, 4, 48, &sections);
    let e = decode_emq(&older, "cap.emq").unwrap_err().to_string();
    assert!(e.contains("section sphere: missing"), "{e}");
}
