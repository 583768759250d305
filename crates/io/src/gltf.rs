//! A glTF 2.0 writer for one triangle mesh with morph targets and custom
//! per-vertex attributes, as `.glb` (binary) or `.gltf` (JSON with the buffer
//! embedded as a base64 data URI).
//!
//! Why our own: the file is one mesh, one buffer and a fixed set of accessors,
//! about 200 lines to write directly; the readers of the ecosystem (Blender,
//! three.js, the `gltf` crate in the tests) check it.
//!
//! Conventions (glTF 2.0, Khronos): floats are f32, glTF's only float type, so
//! positions keep about 6e-8 of the bounding box (2⁻²⁴ relative); indices are
//! u16 for up to 65,535 vertices and u32 above, since the largest value of the
//! index type is reserved; colours are normalised u8 RGBA; every element is
//! 4-byte aligned and each accessor has its own buffer view. POSITION accessors,
//! including the morph targets' displacements, carry `min` and `max`. Custom
//! attributes start with `_`, as the specification requires.

use std::io::Write;
use std::path::Path;

use empiq_mesh::Vec3;

use crate::Result;
use crate::atomic::write_atomic;

/// What one glTF file holds.
#[derive(Clone, Debug, Default)]
pub struct GltfMesh {
    /// The mesh's and the node's name.
    pub name: String,
    /// Base positions, one per vertex.
    pub positions: Vec<Vec3>,
    /// Triangles, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
    /// Per-vertex colours (`COLOR_0`), if any.
    pub colours: Option<Vec<[u8; 3]>>,
    /// Morph targets: a name and one displacement per vertex (`POSITION`).
    pub targets: Vec<(String, Vec<Vec3>)>,
    /// The default weight of every morph target (the file's `weights`).
    pub target_weight: f32,
    /// Custom scalar attributes; each name starts with `_`.
    pub attributes: Vec<(String, Vec<f64>)>,
}

/// The binary chunk and the JSON that describes it.
struct Layout {
    json: String,
    bin: Vec<u8>,
}

/// Appends `bytes` to the buffer (4-byte aligned) and returns its view's index.
fn push_view(
    bin: &mut Vec<u8>,
    views: &mut Vec<String>,
    bytes: &[u8],
    target: Option<u32>,
) -> usize {
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let offset = bin.len();
    bin.extend_from_slice(bytes);
    let target = target.map_or_else(String::new, |t| format!(",\"target\":{t}"));
    views.push(format!(
        "{{\"buffer\":0,\"byteOffset\":{offset},\"byteLength\":{}{target}}}",
        bytes.len()
    ));
    views.len() - 1
}

/// A JSON string literal.
fn quoted(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// f32 components of points, and their per-axis min and max.
fn vec3_bytes(points: &[Vec3]) -> (Vec<u8>, [f32; 3], [f32; 3]) {
    let mut bytes = Vec::with_capacity(points.len() * 12);
    let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    for p in points {
        for axis in 0..3 {
            let x = p[axis] as f32;
            lo[axis] = lo[axis].min(x);
            hi[axis] = hi[axis].max(x);
            bytes.extend_from_slice(&x.to_le_bytes());
        }
    }
    if points.is_empty() {
        (lo, hi) = ([0.0; 3], [0.0; 3]);
    }
    (bytes, lo, hi)
}

/// `[a,b,c]` with f32 values as JSON numbers.
fn json_triple(v: [f32; 3]) -> String {
    format!("[{},{},{}]", v[0], v[1], v[2])
}

/// Area-weighted vertex normals of the base positions (unit, or +z where a
/// vertex has no area around it).
fn vertex_normals(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<Vec3> {
    let mut normals = vec![Vec3::zeros(); positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let n = (b - a).cross(&(c - a));
        for &i in t {
            normals[i as usize] += n;
        }
    }
    normals
        .into_iter()
        .map(|n| {
            let len = n.norm();
            if len > 0.0 && len.is_finite() {
                n / len
            } else {
                Vec3::z()
            }
        })
        .collect()
}

fn layout(mesh: &GltfMesh) -> Layout {
    const ARRAY_BUFFER: u32 = 34962;
    const ELEMENT_ARRAY_BUFFER: u32 = 34963;
    const FLOAT: u32 = 5126;
    let n = mesh.positions.len();
    let mut bin = Vec::new();
    let mut views = Vec::new();
    let mut accessors = Vec::new();
    let mut vec3_accessor = |bin: &mut Vec<u8>,
                             views: &mut Vec<String>,
                             points: &[Vec3],
                             bounds: bool| {
        let (bytes, lo, hi) = vec3_bytes(points);
        let view = push_view(bin, views, &bytes, Some(ARRAY_BUFFER));
        let bounds = if bounds {
            format!(",\"min\":{},\"max\":{}", json_triple(lo), json_triple(hi))
        } else {
            String::new()
        };
        accessors.push(format!(
            "{{\"bufferView\":{view},\"componentType\":{FLOAT},\"count\":{n},\"type\":\"VEC3\"{bounds}}}"
        ));
        accessors.len() - 1
    };
    let position = vec3_accessor(&mut bin, &mut views, &mesh.positions, true);
    let normal = vec3_accessor(
        &mut bin,
        &mut views,
        &vertex_normals(&mesh.positions, &mesh.triangles),
        false,
    );
    let targets: Vec<usize> = mesh
        .targets
        .iter()
        .map(|(_, d)| vec3_accessor(&mut bin, &mut views, d, true))
        .collect();
    let mut attributes = vec![
        format!("\"POSITION\":{position}"),
        format!("\"NORMAL\":{normal}"),
    ];
    if let Some(colours) = &mesh.colours {
        let bytes: Vec<u8> = colours
            .iter()
            .flat_map(|c| [c[0], c[1], c[2], 255])
            .collect();
        let view = push_view(&mut bin, &mut views, &bytes, Some(ARRAY_BUFFER));
        accessors.push(format!(
            "{{\"bufferView\":{view},\"componentType\":5121,\"normalized\":true,\"count\":{n},\"type\":\"VEC4\"}}"
        ));
        attributes.push(format!("\"COLOR_0\":{}", accessors.len() - 1));
    }
    for (name, values) in &mesh.attributes {
        let bytes: Vec<u8> = values
            .iter()
            .flat_map(|&v| (v as f32).to_le_bytes())
            .collect();
        let view = push_view(&mut bin, &mut views, &bytes, Some(ARRAY_BUFFER));
        accessors.push(format!(
            "{{\"bufferView\":{view},\"componentType\":{FLOAT},\"count\":{n},\"type\":\"SCALAR\"}}"
        ));
        attributes.push(format!("{}:{}", quoted(name), accessors.len() - 1));
    }
    let wide = n > 65_535;
    let index_bytes: Vec<u8> = if wide {
        mesh.triangles
            .iter()
            .flatten()
            .flat_map(|i| i.to_le_bytes())
            .collect()
    } else {
        mesh.triangles
            .iter()
            .flatten()
            .flat_map(|&i| (i as u16).to_le_bytes())
            .collect()
    };
    let view = push_view(
        &mut bin,
        &mut views,
        &index_bytes,
        Some(ELEMENT_ARRAY_BUFFER),
    );
    accessors.push(format!(
        "{{\"bufferView\":{view},\"componentType\":{},\"count\":{},\"type\":\"SCALAR\"}}",
        if wide { 5125 } else { 5123 },
        mesh.triangles.len() * 3
    ));
    let indices = accessors.len() - 1;
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let targets_json = if targets.is_empty() {
        String::new()
    } else {
        let list: Vec<String> = targets
            .iter()
            .map(|a| format!("{{\"POSITION\":{a}}}"))
            .collect();
        format!(",\"targets\":[{}]", list.join(","))
    };
    let weights_json = if targets.is_empty() {
        String::new()
    } else {
        let weights: Vec<String> = targets
            .iter()
            .map(|_| mesh.target_weight.to_string())
            .collect();
        let names: Vec<String> = mesh.targets.iter().map(|(name, _)| quoted(name)).collect();
        format!(
            ",\"weights\":[{}],\"extras\":{{\"targetNames\":[{}]}}",
            weights.join(","),
            names.join(",")
        )
    };
    let name = quoted(&mesh.name);
    let json = format!(
        "{{\"asset\":{{\"version\":\"2.0\",\"generator\":\"empiquency\"}},\"scene\":0,\
         \"scenes\":[{{\"nodes\":[0]}}],\"nodes\":[{{\"mesh\":0,\"name\":{name}}}],\
         \"meshes\":[{{\"name\":{name},\"primitives\":[{{\"attributes\":{{{}}},\"indices\":{indices},\
         \"mode\":4{targets_json}}}]{weights_json}}}],\"buffers\":[{{\"byteLength\":{}BUFFER_URI}}],\
         \"bufferViews\":[{}],\"accessors\":[{}]}}",
        attributes.join(","),
        bin.len(),
        views.join(","),
        accessors.join(",")
    );
    Layout { json, bin }
}

/// The mesh as a binary glTF (`.glb`).
pub fn encode_glb(mesh: &GltfMesh) -> Vec<u8> {
    let Layout { json, bin } = layout(mesh);
    let mut json = json.replace("BUFFER_URI", "").into_bytes();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}

/// The mesh as a JSON glTF (`.gltf`) whose buffer is a base64 data URI, so the
/// one file is complete.
pub fn encode_gltf(mesh: &GltfMesh) -> String {
    let Layout { json, bin } = layout(mesh);
    let uri = format!(
        ",\"uri\":\"data:application/octet-stream;base64,{}\"",
        crate::base64::encode(&bin)
    );
    json.replace("BUFFER_URI", &uri)
}

/// The two forms of a glTF file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GltfForm {
    /// `.glb`: a JSON chunk and a binary chunk.
    Binary,
    /// `.gltf`: JSON only, the buffer as a base64 data URI.
    Json,
}

/// Writes the mesh in `form` through [`write_atomic`] (atomic for a regular
/// file; `-` is standard output).
pub fn write_gltf(path: impl AsRef<Path>, mesh: &GltfMesh, form: GltfForm) -> Result<()> {
    let bytes = match form {
        GltfForm::Json => encode_gltf(mesh).into_bytes(),
        GltfForm::Binary => encode_glb(mesh),
    };
    write_atomic(path, |w| w.write_all(&bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_escaped_as_json() {
        assert_eq!(quoted("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
    }
}
