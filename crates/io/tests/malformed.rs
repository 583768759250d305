//! A hand-made corpus of malformed files across OBJ, PLY, OFF and STL.
//!
//! Each case asserts the exact error variant and that the message names the
//! file and the place (line, byte offset, element index) of the problem, so a
//! regression to a vaguer error fails here.

use empiq_io::{IoError, MeshFormat, read_mesh, read_mesh_from_bytes};

/// One malformed input and what its error must say.
struct Case {
    name: &'static str,
    format: MeshFormat,
    bytes: Vec<u8>,
    variant: fn(&IoError) -> bool,
    needles: Vec<String>,
}

macro_rules! case {
    ($name:expr, $format:ident, $bytes:expr, $pattern:pat, [$($needle:expr),* $(,)?]) => {
        Case {
            name: $name,
            format: MeshFormat::$format,
            bytes: $bytes.into(),
            variant: |e| matches!(e, $pattern),
            needles: vec![$($needle.to_string()),*],
        }
    };
}

/// `ply\n` + header lines + `end_header\n`; returns the bytes and the header length.
fn ply(header: &str, body: &[u8]) -> (Vec<u8>, usize) {
    let mut bytes = format!("ply\n{header}end_header\n").into_bytes();
    let len = bytes.len();
    bytes.extend_from_slice(body);
    (bytes, len)
}

const BINARY_TRIANGLE_HEADER: &str = "format binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                                      property float z\nelement face 1\nproperty list uchar int vertex_indices\n";

fn f32s(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

fn i32s(values: &[i32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// A binary triangle PLY with the given vertex coordinates and face indices.
fn binary_triangle(coords: &[f32; 9], face: &[i32]) -> (Vec<u8>, usize) {
    let mut body = f32s(coords);
    body.push(face.len() as u8);
    body.extend(i32s(face));
    ply(BINARY_TRIANGLE_HEADER, &body)
}

fn binary_stl(triangles: &[[f32; 9]], declared: u32) -> Vec<u8> {
    let mut b = vec![b' '; 80];
    b.extend(declared.to_le_bytes());
    for t in triangles {
        b.extend([0u8; 12]);
        b.extend(f32s(t));
        b.extend([0u8; 2]);
    }
    b
}

/// Eighteen `v` lines, the eighteenth (vertex 17, line 18) with a NaN.
fn obj_with_nan_at_vertex_17() -> String {
    let mut s: String = (0..17).map(|i| format!("v {i} 0 0\n")).collect();
    s.push_str("v 1 nan 0\nf 1 2 3\n");
    s
}

const UNIT: [f32; 9] = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];

fn cases() -> Vec<Case> {
    let (bin_bad_index, h) = binary_triangle(&UNIT, &[0, 1, 7]);
    let bad_index_at = h + 36 + 1 + 8;
    let (bin_negative, h2) = binary_triangle(&UNIT, &[0, -3, 2]);
    let negative_at = h2 + 36 + 1 + 4;
    let mut nan = UNIT;
    nan[7] = f32::NAN;
    let (bin_nan, h3) = binary_triangle(&nan, &[0, 1, 2]);
    let nan_at = h3 + 24;
    let (mut bin_truncated, h4) = binary_triangle(&UNIT, &[0, 1, 2]);
    bin_truncated.truncate(h4 + 36 + 1 + 8);
    let truncated_at = h4 + 36 + 1;
    // Errors after clean elements: the binary fast paths hand over to the
    // generic decoder, which must report the right element and offset.
    let four = "format binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n\
                property float z\nelement face 3\nproperty list uchar uint vertex_indices\n";
    let mut coords = f32s(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0]);
    let faces: Vec<u8> = [
        vec![3u8],
        i32s(&[0, 1, 2]),
        vec![4u8],
        i32s(&[0, 1, 3, 2]),
        vec![3u8],
        i32s(&[2, 1, 9]),
    ]
    .concat();
    let (mid_face, h5) = ply(four, &[coords.clone(), faces.clone()].concat());
    let mid_face_at = h5 + 48 + 13 + 17 + 1 + 8;
    coords[40..44].copy_from_slice(&f32::NEG_INFINITY.to_le_bytes());
    let (mid_vertex, h6) = ply(four, &[coords, faces].concat());
    let mid_vertex_at = h6 + 36;
    let mut stl_nan = [UNIT, UNIT];
    stl_nan[1][4] = f32::INFINITY;

    vec![
        // ---- OBJ ----
        case!("empty.obj", Obj, "", IoError::Empty { .. }, ["empty"]),
        case!("comments.obj", Obj, "# only\n# comments\n\n", IoError::Empty { .. }, ["no vertex"]),
        case!("two_coords.obj", Obj, "v 0 0 0\nv 1 2\n", IoError::Syntax { .. }, ["line 2", "vertex 1"]),
        case!("word_coord.obj", Obj, "v 1 abc 3\n", IoError::Syntax { .. }, ["line 1", "\"abc\""]),
        case!(
            "nan.obj",
            Obj,
            obj_with_nan_at_vertex_17(),
            IoError::NonFiniteCoordinate { vertex: 17, .. },
            ["line 18", "vertex 17 has a non-finite coordinate (NaN)"]
        ),
        case!("overflow.obj", Obj, "v 0 0 0\nv 1e400 0 0\n", IoError::NonFiniteCoordinate { vertex: 1, .. }, ["line 2", "(inf)"]),
        case!(
            "index_too_big.obj",
            Obj,
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n",
            IoError::IndexOutOfRange { index: 9, element_index: 1, .. },
            ["line 5", "face 1", "vertex 9", "1..=3"]
        ),
        case!("index_zero.obj", Obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", IoError::IndexOutOfRange { index: 0, .. }, ["line 4", "face 0"]),
        case!(
            "relative_too_far.obj",
            Obj,
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -5\n",
            IoError::IndexOutOfRange { index: -5, .. },
            ["line 4", "vertex -5"]
        ),
        case!("two_corners.obj", Obj, "v 0 0 0\nv 1 0 0\nf 1 2\n", IoError::TooFewCorners { face: 0, corners: 2, .. }, ["line 3", "face 0"]),
        case!("word_index.obj", Obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x/2 3\n", IoError::Syntax { .. }, ["line 4", "\"x/2\""]),
        case!(
            "garbage.obj",
            Obj,
            b"v 0 0 0\n\x7fELF\x02\x01\x01\0\0\0\xff\xfe\n".to_vec(),
            IoError::Syntax { .. },
            ["line 2", "binary"]
        ),
        // ---- PLY ----
        case!("empty.ply", Ply, "  \n", IoError::Empty { .. }, ["empty"]),
        case!("magic.ply", Ply, "plx\nformat ascii 1.0\n", IoError::Header { .. }, ["line 1", "\"plx\""]),
        case!(
            "huge_binary.ply",
            Ply,
            ply("format binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\n", &[0; 64]).0,
            IoError::CountExceedsFile { count: 1_000_000_000_000, .. },
            ["line 3", "1000000000000 vertex", "only 64 bytes"]
        ),
        case!(
            "huge_ascii.ply",
            Ply,
            ply("format ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1000000000000\nproperty list uchar int vertex_indices\n", b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").0,
            IoError::CountExceedsFile { count: 1_000_000_000_000, .. },
            ["line 7", "face"]
        ),
        case!("no_end_header.ply", Ply, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", IoError::Truncated { .. }, ["end_header", "line 4"]),
        case!(
            "bad_type.ply",
            Ply,
            ply("format ascii 1.0\nelement vertex 1\nproperty flot x\n", b"").0,
            IoError::Header { .. },
            ["line 4", "\"flot\""]
        ),
        case!(
            "no_vertex.ply",
            Ply,
            ply("format ascii 1.0\nelement point 1\nproperty float x\n", b"0\n").0,
            IoError::Header { .. },
            ["no \"vertex\" element", "line 5"]
        ),
        case!(
            "float_indices.ply",
            Ply,
            ply("format ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar float vertex_indices\n", b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").0,
            IoError::Header { .. },
            ["line 7", "list of integers"]
        ),
        case!(
            "empty_element.ply",
            Ply,
            ply("format binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement nothing 999999999999\n", &f32s(&UNIT)).0,
            IoError::Header { .. },
            ["line 7", "no properties"]
        ),
        case!(
            "binary_index.ply",
            Ply,
            bin_bad_index,
            IoError::IndexOutOfRange { index: 7, element_index: 0, vertex_count: 3, .. },
            [format!("byte {bad_index_at}"), "face 0", "0..=2"]
        ),
        case!(
            "binary_negative.ply",
            Ply,
            bin_negative,
            IoError::IndexOutOfRange { index: -3, .. },
            [format!("byte {negative_at}"), "vertex -3"]
        ),
        case!(
            "binary_nan.ply",
            Ply,
            bin_nan,
            IoError::NonFiniteCoordinate { vertex: 2, .. },
            [format!("byte {nan_at}"), "vertex 2 has a non-finite coordinate (NaN)"]
        ),
        case!(
            "binary_mid_face.ply",
            Ply,
            mid_face,
            IoError::IndexOutOfRange { index: 9, element_index: 2, .. },
            [format!("byte {mid_face_at}"), "face 2"]
        ),
        case!(
            "binary_mid_vertex.ply",
            Ply,
            mid_vertex,
            IoError::NonFiniteCoordinate { vertex: 3, .. },
            [format!("byte {mid_vertex_at}"), "vertex 3 has a non-finite coordinate (-inf)"]
        ),
        case!(
            "binary_truncated.ply",
            Ply,
            bin_truncated,
            IoError::Truncated { .. },
            [format!("byte {truncated_at}"), "face 0", "ends early"]
        ),
        case!(
            "ascii_word.ply",
            Ply,
            ply("format ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n", b"0 0 0\n1 zz 0\n").0,
            IoError::Syntax { .. },
            ["line 9", "\"zz\"", "property y of vertex 1"]
        ),
        case!(
            "ascii_short.ply",
            Ply,
            ply("format ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n", b"0.5 0.5 0.5\n1.5 1.5 1.5\n").0,
            IoError::Truncated { .. },
            ["vertex 2", "line 9"]
        ),
        case!(
            "ascii_negative_list.ply",
            Ply,
            ply("format ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n", b"0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n").0,
            IoError::Syntax { .. },
            ["line 13", "negative", "face 0"]
        ),
        case!(
            "strip_index.ply",
            Ply,
            ply("format ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement tristrips 1\nproperty list int int vertex_indices\n", b"0 0 0\n1 0 0\n0 1 0\n5 0 1 2 -1 3\n").0,
            IoError::IndexOutOfRange { index: 3, .. },
            ["tristrip 0", "line 13"]
        ),
        case!(
            "garbage_header.ply",
            Ply,
            b"ply\n\x00\x13\x88\xfa\xff\n".to_vec(),
            IoError::Header { .. },
            ["line 2", "unknown header keyword"]
        ),
        // ---- OFF ----
        case!("only_magic.off", Off, "OFF\n", IoError::Truncated { .. }, ["line 1", "counts"]),
        case!("not_off.off", Off, "OFX\n3 1 0\n", IoError::Header { .. }, ["line 1", "\"OFX\""]),
        case!("huge.off", Off, "OFF\n1000000000000 1 0\n0 0 0\n", IoError::CountExceedsFile { count: 1_000_000_000_000, .. }, ["line 2", "vertex"]),
        case!(
            "index.off",
            Off,
            "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
            IoError::IndexOutOfRange { index: 3, .. },
            ["line 6", "face 0", "0..=2"]
        ),
        case!("corners.off", Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", IoError::Syntax { .. }, ["line 6", "declares 4"]),
        case!("two.off", Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", IoError::TooFewCorners { corners: 2, .. }, ["line 6", "face 0"]),
        case!("nan.off", Off, "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n", IoError::NonFiniteCoordinate { vertex: 1, .. }, ["line 4", "(NaN)"]),
        case!(
            "short.off",
            Off,
            "OFF\n3 1 0\n0 0 0 # a comment long enough to pass the size check\n1 0 0\n",
            IoError::Truncated { .. },
            ["vertex 2", "line 4"]
        ),
        case!("binary.off", Off, "OFF BINARY\n", IoError::Header { .. }, ["line 1", "binary"]),
        // ---- STL ----
        case!(
            "claims_more.stl",
            Stl,
            binary_stl(&[UNIT], 1000),
            IoError::CountExceedsFile { count: 1000, .. },
            ["byte 80", "1000 triangle", "50000 bytes", "only 50 bytes"]
        ),
        case!("tiny.stl", Stl, "hello", IoError::Truncated { .. }, ["byte 5", "84-byte header"]),
        case!(
            "trailing.stl",
            Stl,
            { let mut b = binary_stl(&[UNIT], 1); b.extend([0u8; 7]); b },
            IoError::Header { .. },
            ["byte 80", "7 extra"]
        ),
        case!("binary_inf.stl", Stl, binary_stl(&stl_nan, 2), IoError::NonFiniteCoordinate { vertex: 4, .. }, ["byte 158", "(inf)"]),
        case!(
            "two_vertices.stl",
            Stl,
            "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid x\n",
            IoError::TooFewCorners { corners: 2, face: 0, .. },
            ["line 7", "face 0"]
        ),
        case!(
            "cut.stl",
            Stl,
            "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n",
            IoError::Truncated { .. },
            ["line 2", "never closed"]
        ),
        case!(
            "nan_ascii.stl",
            Stl,
            "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 -nan 0\nendloop\nendfacet\nendsolid\n",
            IoError::NonFiniteCoordinate { vertex: 2, .. },
            ["line 6", "(NaN)"]
        ),
        case!(
            "keyword.stl",
            Stl,
            "solid x\nfacet normal 0 0 1\nouter loop\nvertx 0 0 0\n",
            IoError::Syntax { .. },
            ["line 4", "\"vertx\""]
        ),
    ]
}

#[test]
fn every_malformed_input_gets_its_specific_error() {
    let cases = cases();
    assert!(
        cases.len() >= 25,
        "the corpus shrank to {} cases",
        cases.len()
    );
    let mut failures = Vec::new();
    for case in &cases {
        match read_mesh_from_bytes(&case.bytes, case.format, case.name) {
            Ok(m) => failures.push(format!(
                "{}: accepted ({} vertices)",
                case.name,
                m.soup.vertex_count()
            )),
            Err(err) => {
                let msg = err.to_string();
                if !(case.variant)(&err) {
                    failures.push(format!("{}: wrong variant: {err:?}", case.name));
                }
                for needle in std::iter::once(&case.name.to_string()).chain(&case.needles) {
                    if !msg.contains(needle.as_str()) {
                        failures.push(format!("{}: message lacks {needle:?}: {msg}", case.name));
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

#[test]
fn every_format_is_covered_by_at_least_five_cases() {
    let cases = cases();
    for format in MeshFormat::ALL {
        let n = cases.iter().filter(|c| c.format == format).count();
        assert!(n >= 5, "{format}: only {n} malformed cases");
    }
}

#[test]
fn unknown_extension_and_missing_file_name_the_path() {
    let err = read_mesh("some/dir/mesh.xyz").unwrap_err();
    assert!(
        matches!(&err, IoError::UnknownFormat { extension: Some(e), .. } if e == "xyz"),
        "{err:?}"
    );
    assert!(
        err.to_string().contains("some/dir/mesh.xyz") && err.to_string().contains(".xyz"),
        "{err}"
    );

    let err = read_mesh("no_extension").unwrap_err();
    assert!(
        matches!(
            err,
            IoError::UnknownFormat {
                extension: None,
                ..
            }
        ),
        "{err:?}"
    );

    let missing = std::env::temp_dir().join("empiq-io-definitely-missing-9f3a.obj");
    let err = read_mesh(&missing).unwrap_err();
    assert!(
        matches!(&err, IoError::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound),
        "{err:?}"
    );
    assert!(
        err.to_string()
            .contains("empiq-io-definitely-missing-9f3a.obj"),
        "{err}"
    );
}

#[test]
fn random_bytes_never_panic_in_any_format() {
    // A small deterministic generator (xorshift) so failures reproduce.
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let prefixes: [&[u8]; 6] = [
        b"",
        b"ply\nformat binary_little_endian 1.0\nelement vertex 3\n",
        b"OFF\n",
        b"solid ",
        b"v 1 2 3\nf ",
        b"ply\nformat ascii 1.0\n",
    ];
    for round in 0..600 {
        let len = (next() % 300) as usize;
        let mut bytes = prefixes[round % prefixes.len()].to_vec();
        bytes.extend((0..len).map(|_| next() as u8));
        for format in MeshFormat::ALL {
            if let Err(e) = read_mesh_from_bytes(&bytes, format, "random") {
                assert!(e.to_string().starts_with("random"), "{e}");
            }
        }
    }
}

/// Small valid files in every format and encoding the readers know.
fn valid_seeds() -> Vec<(MeshFormat, Vec<u8>)> {
    use empiq_io::{PlyEncoding, VertexProperty, WriteOptions, write_mesh_to};
    use empiq_mesh::{TriangleSoup, Vec3};
    let soup = TriangleSoup::new(
        vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(0.0, 0.0, 1.0),
        ],
        vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    );
    let props = [VertexProperty {
        name: "t".into(),
        values: vec![0.5, 1.5, 2.5, 3.5],
    }];
    let colors = [[1, 2, 3], [4, 5, 6], [7, 8, 9], [10, 11, 12]];
    let mut seeds = Vec::new();
    for (format, ply_encoding) in [
        (MeshFormat::Obj, PlyEncoding::Ascii),
        (MeshFormat::Off, PlyEncoding::Ascii),
        (MeshFormat::Ply, PlyEncoding::Ascii),
        (MeshFormat::Ply, PlyEncoding::BinaryLittleEndian),
    ] {
        let extras = format == MeshFormat::Ply;
        let options = WriteOptions {
            format: Some(format),
            ply_encoding,
            vertex_properties: if extras { &props } else { &[] },
            colors: extras.then_some(&colors[..]),
        };
        let mut bytes = Vec::new();
        write_mesh_to(&mut bytes, &soup, &options).unwrap();
        seeds.push((format, bytes));
    }
    let strips = ply(
        "format binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
         element tristrips 1\nproperty list int int vertex_indices\n",
        &[
            UNIT.iter()
                .flat_map(|v| v.to_be_bytes())
                .collect::<Vec<u8>>(),
            [4i32, 0, 1, 2, -1]
                .iter()
                .flat_map(|v| v.to_be_bytes())
                .collect(),
        ]
        .concat(),
    );
    seeds.push((MeshFormat::Ply, strips.0));
    seeds.push((MeshFormat::Stl, binary_stl(&[UNIT, UNIT], 2)));
    seeds.push((
        MeshFormat::Stl,
        b"solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n".to_vec(),
    ));
    seeds
}

#[test]
fn mutated_valid_files_never_panic() {
    let iterations: usize = std::env::var("EMPIQ_IO_FUZZ_ITERATIONS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000);
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let seeds = valid_seeds();
    for (format, seed) in &seeds {
        read_mesh_from_bytes(seed, *format, "seed")
            .unwrap_or_else(|e| panic!("seed does not load: {e}"));
    }
    let mut rejected = 0;
    for i in 0..iterations {
        let (format, seed) = &seeds[i % seeds.len()];
        let mut bytes = seed.clone();
        for _ in 0..1 + next() % 4 {
            let at = (next() as usize) % bytes.len().max(1);
            match next() % 6 {
                0 => bytes.truncate(at),
                1 => bytes.insert(
                    at.min(bytes.len()),
                    b"0123456789-. \n\xff"[(next() % 15) as usize],
                ),
                2 if !bytes.is_empty() => {
                    bytes.remove(at);
                }
                _ if !bytes.is_empty() => bytes[at] ^= 1 << (next() % 8),
                _ => {}
            }
        }
        if let Err(e) = read_mesh_from_bytes(&bytes, *format, "mutant") {
            assert!(e.to_string().starts_with("mutant"), "{e}");
            rejected += 1;
        }
    }
    assert!(
        rejected > iterations / 10,
        "mutations are too mild: only {rejected} of {iterations} rejected"
    );
}
