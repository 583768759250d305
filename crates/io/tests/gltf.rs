//! The glTF writer, read back by the `gltf` crate: the layout, the index type
//! by vertex count, and the values of every accessor.

use empiq_io::gltf::{GltfMesh, encode_glb, encode_gltf};
use empiq_mesh::{Vec3, shapes};

fn mesh(level: u32) -> GltfMesh {
    let soup = shapes::icosphere(level);
    let n = soup.positions.len();
    GltfMesh {
        name: "ico \"sphere\"".to_owned(),
        targets: vec![(
            "IMF 1".to_owned(),
            soup.positions.iter().map(|p| p * 0.1).collect(),
        )],
        target_weight: 1.0,
        colours: Some((0..n).map(|i| [(i % 256) as u8, 7, 200]).collect()),
        attributes: vec![("_IMF1".to_owned(), (0..n).map(|i| i as f64 * 0.5).collect())],
        positions: soup.positions,
        triangles: soup.triangles,
    }
}

#[test]
fn a_glb_reads_back_with_every_accessor_and_index_type() {
    // Level 6: 40,962 vertices (16-bit indices); level 7: 163,842 (32-bit).
    for (level, wide) in [(6, false), (7, true)] {
        let source = mesh(level);
        let bytes = encode_glb(&source);
        assert!(bytes.len().is_multiple_of(4));
        let file = gltf::Gltf::from_slice(&bytes).expect("valid glb");
        let blob = file.blob.clone().unwrap();
        let m = file.meshes().next().unwrap();
        assert_eq!(m.name(), Some("ico \"sphere\""));
        assert_eq!(m.weights(), Some(&[1.0][..]));
        let p = m.primitives().next().unwrap();
        let reader = p.reader(|_| Some(&blob));
        let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
        assert_eq!(positions.len(), source.positions.len());
        for (a, b) in positions.iter().zip(&source.positions) {
            assert!((Vec3::new(a[0].into(), a[1].into(), a[2].into()) - b).norm() < 1e-7);
        }
        let normals: Vec<[f32; 3]> = reader.read_normals().unwrap().collect();
        for (n, q) in normals.iter().zip(&source.positions) {
            let dot = f64::from(n[0]) * q.x + f64::from(n[1]) * q.y + f64::from(n[2]) * q.z;
            assert!(dot > 0.99, "an icosphere's normals point outwards");
        }
        let colours: Vec<[u8; 4]> = reader.read_colors(0).unwrap().into_rgba_u8().collect();
        assert_eq!(colours[300], [(300 % 256) as u8, 7, 200, 255]);
        let indices: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
        let expected: Vec<u32> = source.triangles.iter().flatten().copied().collect();
        assert_eq!(indices, expected);
        let index_type = p.indices().unwrap().data_type();
        assert_eq!(
            index_type,
            if wide {
                gltf::accessor::DataType::U32
            } else {
                gltf::accessor::DataType::U16
            }
        );
        let (moved, _, _) = reader.read_morph_targets().next().unwrap();
        let moved: Vec<[f32; 3]> = moved.unwrap().collect();
        assert!((f64::from(moved[5][0]) - 0.1 * source.positions[5].x).abs() < 1e-7);
        let target = p.morph_targets().next().unwrap();
        let bounds = target.positions().unwrap();
        assert!(bounds.min().is_some() && bounds.max().is_some());
        let custom = p
            .attributes()
            .find(|(s, _)| s.to_string() == "_IMF1")
            .expect("the custom attribute");
        assert_eq!(custom.1.count(), source.positions.len());
    }
}

#[test]
fn the_json_form_embeds_the_same_buffer() {
    let source = mesh(2);
    let text = encode_gltf(&source);
    let file = gltf::Gltf::from_slice(text.as_bytes()).expect("valid gltf");
    let buffer = file.buffers().next().unwrap();
    assert!(
        matches!(buffer.source(), gltf::buffer::Source::Uri(u) if u.starts_with("data:application/octet-stream;base64,"))
    );
    let glb = encode_glb(&source);
    let blob = gltf::Gltf::from_slice(&glb).unwrap().blob.unwrap();
    assert_eq!(buffer.length(), blob.len());
}
