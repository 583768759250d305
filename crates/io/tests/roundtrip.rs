//! Write-then-read round trips, reader equivalences across PLY encodings and
//! types, and the writers' refusals.
//!
//! Positions are compared by their bits, so "close enough" never passes.

use empiq_io::{
    IoError, MeshFormat, PlyEncoding, VertexProperty, WriteOptions, read_mesh,
    read_mesh_from_bytes, write_mesh, write_mesh_to,
};
use empiq_mesh::{TriangleSoup, Vec3};
use proptest::prelude::*;

/// Every (format, encoding) pair the writers support.
const WRITABLE: [(MeshFormat, PlyEncoding); 4] = [
    (MeshFormat::Obj, PlyEncoding::BinaryLittleEndian),
    (MeshFormat::Off, PlyEncoding::BinaryLittleEndian),
    (MeshFormat::Ply, PlyEncoding::Ascii),
    (MeshFormat::Ply, PlyEncoding::BinaryLittleEndian),
];

fn encode(soup: &TriangleSoup, options: &WriteOptions<'_>) -> Vec<u8> {
    let mut bytes = Vec::new();
    write_mesh_to(&mut bytes, soup, options).expect("the writer accepts a valid soup");
    bytes
}

fn bits(positions: &[Vec3]) -> Vec<[u64; 3]> {
    positions
        .iter()
        .map(|p| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()])
        .collect()
}

fn assert_same_soup(a: &TriangleSoup, b: &TriangleSoup, what: &str) {
    assert_eq!(
        bits(&a.positions),
        bits(&b.positions),
        "{what}: positions differ"
    );
    assert_eq!(a.triangles, b.triangles, "{what}: triangles differ");
}

/// Awkward but finite values: signed zeros, subnormals, extremes, thirds.
fn awkward_soup() -> TriangleSoup {
    let values = [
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
    let positions = (0..values.len())
        .map(|i| Vec3::new(values[i], values[(i + 3) % 10], values[(i + 7) % 10]))
        .collect();
    let triangles = vec![[0, 1, 2], [2, 3, 4], [9, 8, 7], [5, 0, 6]];
    TriangleSoup::new(positions, triangles)
}

#[test]
fn every_writable_format_round_trips_bit_exactly() {
    let soup = awkward_soup();
    for (format, ply_encoding) in WRITABLE {
        let options = WriteOptions {
            format: Some(format),
            ply_encoding,
            ..Default::default()
        };
        let bytes = encode(&soup, &options);
        let back = read_mesh_from_bytes(&bytes, format, "mem")
            .unwrap_or_else(|e| panic!("{format} {ply_encoding:?}: {e}"));
        assert_same_soup(&soup, &back.soup, &format!("{format} {ply_encoding:?}"));
        assert_eq!(back.format, format);
    }
}

#[test]
fn ply_properties_and_colours_round_trip_in_both_encodings() {
    let soup = awkward_soup();
    let n = soup.vertex_count();
    let properties = vec![
        VertexProperty {
            name: "thickness".into(),
            values: (0..n).map(|i| 0.1 * i as f64 - 1e-310).collect(),
        },
        VertexProperty {
            name: "imf_1".into(),
            values: (0..n).map(|i| (i as f64).sqrt() * -3.0).collect(),
        },
    ];
    let colors: Vec<[u8; 3]> = (0..n).map(|i| [i as u8 * 25, 255 - i as u8, 7]).collect();
    for encoding in [PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian] {
        let options = WriteOptions {
            format: Some(MeshFormat::Ply),
            ply_encoding: encoding,
            vertex_properties: &properties,
            colors: Some(&colors),
        };
        let back = read_mesh_from_bytes(&encode(&soup, &options), MeshFormat::Ply, "mem").unwrap();
        assert_same_soup(&soup, &back.soup, &format!("{encoding:?}"));
        assert_eq!(back.vertex_properties.len(), 2, "{encoding:?}");
        for (written, read) in properties.iter().zip(&back.vertex_properties) {
            assert_eq!(written.name, read.name);
            let wb: Vec<u64> = written.values.iter().map(|v| v.to_bits()).collect();
            let rb: Vec<u64> = read.values.iter().map(|v| v.to_bits()).collect();
            assert_eq!(wb, rb, "{encoding:?} property {}", written.name);
        }
        assert_eq!(back.vertex_property("thickness").map(<[f64]>::len), Some(n));
        assert_eq!(
            back.colors.as_deref(),
            Some(colors.as_slice()),
            "{encoding:?}"
        );
    }
}

#[test]
fn files_are_written_atomically_and_read_back_by_extension() {
    let dir = std::env::temp_dir().join(format!("empiq-io-roundtrip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let soup = awkward_soup();
    for ext in ["obj", "OFF", "ply"] {
        let path = dir.join(format!("mesh.{ext}"));
        write_mesh(&path, &soup, &WriteOptions::default()).unwrap();
        let back = read_mesh(&path).unwrap();
        assert_same_soup(&soup, &back.soup, ext);
        assert_eq!(back.path.as_deref(), Some(path.as_path()));
    }
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 3, "temporary files left behind: {names:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn writers_refuse_what_they_cannot_store() {
    let soup = awkward_soup();
    let n = soup.vertex_count();
    let ply = |props: &[VertexProperty]| -> IoError {
        let options = WriteOptions {
            format: Some(MeshFormat::Ply),
            vertex_properties: props,
            ..Default::default()
        };
        write_mesh_to(&mut Vec::new(), &soup, &options).unwrap_err()
    };
    let short = [VertexProperty {
        name: "t".into(),
        values: vec![1.0; n - 1],
    }];
    assert!(matches!(ply(&short), IoError::InvalidInput { .. }));
    assert!(ply(&short).to_string().contains("9 values for 10 vertices"));
    let clash = [VertexProperty {
        name: "x".into(),
        values: vec![1.0; n],
    }];
    assert!(ply(&clash).to_string().contains("\"x\""));
    let spaced = [VertexProperty {
        name: "a b".into(),
        values: vec![1.0; n],
    }];
    assert!(matches!(ply(&spaced), IoError::InvalidInput { .. }));

    let props = [VertexProperty {
        name: "t".into(),
        values: vec![1.0; n],
    }];
    for format in [MeshFormat::Obj, MeshFormat::Off] {
        let options = WriteOptions {
            format: Some(format),
            vertex_properties: &props,
            ..Default::default()
        };
        let err = write_mesh_to(&mut Vec::new(), &soup, &options).unwrap_err();
        assert!(
            matches!(err, IoError::InvalidInput { .. }) && err.to_string().contains("PLY"),
            "{err}"
        );
    }

    let stl = WriteOptions {
        format: Some(MeshFormat::Stl),
        ..Default::default()
    };
    assert!(matches!(
        write_mesh_to(&mut Vec::new(), &soup, &stl),
        Err(IoError::WriteUnsupported {
            format: MeshFormat::Stl,
            ..
        })
    ));
    assert!(matches!(
        write_mesh_to(&mut Vec::new(), &soup, &WriteOptions::default()),
        Err(IoError::InvalidInput { .. })
    ));

    let mut bad = soup.clone();
    bad.positions[4].y = f64::NAN;
    let obj = WriteOptions {
        format: Some(MeshFormat::Obj),
        ..Default::default()
    };
    let err = write_mesh_to(&mut Vec::new(), &bad, &obj).unwrap_err();
    assert!(err.to_string().contains("vertex 4"), "{err}");
    let mut bad = soup.clone();
    bad.triangles[2][1] = 10;
    let err = write_mesh_to(&mut Vec::new(), &bad, &obj).unwrap_err();
    assert!(err.to_string().contains("triangle 2"), "{err}");

    let err = write_mesh("out.unknown", &soup, &WriteOptions::default()).unwrap_err();
    assert!(matches!(err, IoError::UnknownFormat { .. }), "{err:?}");
}

/// Builds one PLY file with the given coordinate/index types and endianness.
/// With `face_extra`, faces carry a `float quality` after the list (which
/// sends binary files down the generic path instead of the fast one).
fn typed_ply(
    encoding: &str,
    coord: &str,
    count: &str,
    index: &str,
    face_extra: bool,
    positions: &[[f64; 3]],
    faces: &[Vec<i64>],
) -> Vec<u8> {
    let quality = if face_extra {
        "property float quality\n"
    } else {
        ""
    };
    let mut out = format!(
        "ply\nformat {encoding} 1.0\ncomment typed\nelement vertex {}\nproperty {coord} x\nproperty {coord} y\nproperty {coord} z\n\
         property uchar flags\nelement face {}\nproperty list {count} {index} vertex_index\n{quality}end_header\n",
        positions.len(),
        faces.len()
    )
    .into_bytes();
    let big = encoding == "binary_big_endian";
    let put = |out: &mut Vec<u8>, ty: &str, v: f64| {
        macro_rules! push {
            ($t:ty) => {{
                let x = v as $t;
                out.extend(if big {
                    x.to_be_bytes()
                } else {
                    x.to_le_bytes()
                })
            }};
        }
        match ty {
            "char" | "int8" => push!(i8),
            "uchar" | "uint8" => push!(u8),
            "short" | "int16" => push!(i16),
            "ushort" | "uint16" => push!(u16),
            "int" | "int32" => push!(i32),
            "uint" | "uint32" => push!(u32),
            "float" | "float32" => push!(f32),
            _ => push!(f64),
        }
    };
    if encoding == "ascii" {
        for p in positions {
            out.extend(format!("{} {} {} 1\n", p[0], p[1], p[2]).bytes());
        }
        for f in faces {
            let idx: Vec<String> = f.iter().map(i64::to_string).collect();
            let extra = if face_extra { " 0.5" } else { "" };
            out.extend(format!("{} {}{extra}\n", f.len(), idx.join(" ")).bytes());
        }
    } else {
        for p in positions {
            for &c in p {
                put(&mut out, coord, c);
            }
            out.push(1);
        }
        for f in faces {
            put(&mut out, count, f.len() as f64);
            for &i in f {
                put(&mut out, index, i as f64);
            }
            if face_extra {
                put(&mut out, "float", 0.5);
            }
        }
    }
    out
}

#[test]
fn ply_reads_every_encoding_and_type_combination_alike() {
    let positions = [
        [0.0, 0.0, 0.0],
        [2.0, 0.0, 0.0],
        [2.0, 2.0, 0.0],
        [0.0, 2.0, 3.0],
        [1.0, 1.0, 5.0],
    ];
    let faces = vec![vec![0, 1, 2, 3], vec![0, 1, 4], vec![1, 2, 4]];
    let expected = vec![[0, 1, 2], [0, 2, 3], [0, 1, 4], [1, 2, 4]];
    let mut combos = 0;
    for encoding in ["ascii", "binary_little_endian", "binary_big_endian"] {
        for coord in ["float", "double", "int", "short", "uchar", "float64"] {
            for (count, index) in [
                ("uchar", "int"),
                ("uint8", "uint32"),
                ("ushort", "short"),
                ("int", "uchar"),
                ("char", "int8"),
                ("uint", "ushort"),
            ] {
                for face_extra in [false, true] {
                    let what = format!("{encoding} {coord} {count} {index} extra={face_extra}");
                    let bytes = typed_ply(
                        encoding, coord, count, index, face_extra, &positions, &faces,
                    );
                    let m = read_mesh_from_bytes(&bytes, MeshFormat::Ply, "typed")
                        .unwrap_or_else(|e| panic!("{what}: {e}"));
                    let got: Vec<[f64; 3]> =
                        m.soup.positions.iter().map(|p| [p.x, p.y, p.z]).collect();
                    assert_eq!(got, positions, "{what}");
                    assert_eq!(m.soup.triangles, expected, "{what}");
                    assert_eq!(m.vertex_property("flags"), Some(&[1.0; 5][..]), "{what}");
                    combos += 1;
                }
            }
        }
    }
    assert_eq!(combos, 3 * 6 * 6 * 2);
}

#[test]
fn ply_tristrips_and_unknown_elements_and_big_endian() {
    // A square pyramid as one strip plus a second strip after -1, between two
    // unknown elements with lists, in big-endian.
    let mut bytes = b"ply\nformat binary_big_endian 1.0\nelement junk 2\nproperty list uchar float stuff\nelement vertex 4\n\
property double x\nproperty double y\nproperty double z\nelement tristrips 1\nproperty list int int vertex_indices\n\
element tail 1\nproperty short s\nend_header\n"
        .to_vec();
    bytes.extend([2u8]);
    bytes.extend(1.5f32.to_be_bytes());
    bytes.extend(2.5f32.to_be_bytes());
    bytes.extend([0u8]);
    for p in [
        [0.0f64, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [1.0, 1.0, 0.0],
    ] {
        for c in p {
            bytes.extend(c.to_be_bytes());
        }
    }
    let strip: [i32; 8] = [0, 1, 2, 3, -1, 3, 3, 0];
    bytes.extend((strip.len() as i32).to_be_bytes());
    for i in strip {
        bytes.extend(i.to_be_bytes());
    }
    bytes.extend(7i16.to_be_bytes());
    let m = read_mesh_from_bytes(&bytes, MeshFormat::Ply, "strip").unwrap();
    assert_eq!(m.soup.positions[3], Vec3::new(1.0, 1.0, 0.0));
    assert_eq!(m.soup.triangles, vec![[0, 1, 2], [2, 1, 3]]);
}

fn finite_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<u64>()
            .prop_map(f64::from_bits)
            .prop_filter("finite", |x| x.is_finite()),
        (-1000i32..1000).prop_map(|i| f64::from(i) / 7.0),
        Just(0.0),
        Just(-0.0),
    ]
}

fn soup_strategy() -> impl Strategy<Value = TriangleSoup> {
    (1usize..40).prop_flat_map(|n| {
        let positions = prop::collection::vec((finite_f64(), finite_f64(), finite_f64()), n);
        let triangles = prop::collection::vec(prop::array::uniform3(0..n as u32), 0..60);
        (positions, triangles).prop_map(|(p, t)| {
            TriangleSoup::new(
                p.into_iter().map(|(x, y, z)| Vec3::new(x, y, z)).collect(),
                t,
            )
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn random_soups_round_trip_bit_exactly(soup in soup_strategy()) {
        for (format, ply_encoding) in WRITABLE {
            let options = WriteOptions { format: Some(format), ply_encoding, ..Default::default() };
            let back = read_mesh_from_bytes(&encode(&soup, &options), format, "prop").unwrap();
            prop_assert_eq!(bits(&soup.positions), bits(&back.soup.positions), "{} {:?}", format, ply_encoding);
            prop_assert_eq!(&soup.triangles, &back.soup.triangles);
        }
    }
}
