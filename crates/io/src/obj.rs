//! Wavefront OBJ: a hand-written reader that keeps OBJ's vertex numbering, and a writer.
//!
//! Why not tobj: tobj (4.0.5) builds one position array per object/material
//! group and renumbers vertices in first-use order, in both its single- and
//! multi-index modes. That drops unreferenced vertices (the raw Stanford bunny
//! has 1113), reorders the rest, and splits the one shared OBJ vertex list
//! across `o`/`g` groups; its errors also carry no line number. Here position
//! index = OBJ vertex index − 1, always; `vt`/`vn` indices are ignored, so UV
//! seams never split a vertex. It is also faster: lion.obj (4.5 MB, 50,002
//! vertices) parses in 33 ms against tobj's 71 ms (`io/parse_lion_obj` and
//! `io/reference_tobj_lion_obj` in `benches/load.rs`, release, criterion
//! medians). tobj stays as a differential oracle in the tests.
//!
//! Handled: `#` comments, CRLF, `v x y z [w | r g b]` (extra values ignored),
//! `f` with `i`, `i/t`, `i//n`, `i/t/n` corners, polygons fan-triangulated
//! from their first corner, negative (relative) indices, indices that refer to
//! vertices defined later in the file, and any other printable statement
//! (`vt`, `vn`, `o`, `g`, `s`, `usemtl`, `mtllib`, `l`, `p`, …) skipped.
//! Rejected: non-numeric or non-finite coordinates, index 0, indices outside
//! the vertex list, faces with fewer than 3 corners, and statements that are not
//! printable text (binary data in a text file). Line continuations (`\`) are
//! not supported and produce a syntax error at that line.

use std::io::Write;

use empiq_mesh::{TriangleSoup, Vec3};

use crate::error::{IoError, Location, Result};
use crate::text::{Lines, is_printable_word, parse_f64, parse_i64, show, strip_comment, tokens};
use crate::write::ExactF64;
use crate::{LoadedMesh, MeshFormat};

/// An absolute index that pointed past the vertices defined so far; checked
/// against the final vertex count once the whole file is read.
struct ForwardReference {
    line: usize,
    face: usize,
    index: i64,
}

/// Reads an OBJ file's vertices and faces.
pub(crate) fn read(bytes: &[u8], file: &str) -> Result<LoadedMesh> {
    let mut positions: Vec<Vec3> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut forward: Vec<ForwardReference> = Vec::new();
    let mut corners: Vec<u32> = Vec::with_capacity(8);
    let mut face_count = 0usize;

    for (line_no, raw) in Lines::new(bytes) {
        let line = strip_comment(raw, b'#');
        let mut fields = tokens(line);
        let Some(keyword) = fields.next() else {
            continue;
        };
        let at = Location::Line(line_no);
        match keyword {
            b"v" => {
                let mut xyz = [0.0; 3];
                for (axis, slot) in xyz.iter_mut().enumerate() {
                    let token = fields.next().ok_or_else(|| IoError::Syntax {
                        file: file.to_owned(),
                        at,
                        message: format!(
                            "vertex {} has {axis} coordinate(s); 3 are needed",
                            positions.len()
                        ),
                    })?;
                    *slot = parse_f64(token).ok_or_else(|| IoError::Syntax {
                        file: file.to_owned(),
                        at,
                        message: format!(
                            "expected a number for vertex {}, found {}",
                            positions.len(),
                            show(token)
                        ),
                    })?;
                }
                if let Some(&value) = xyz.iter().find(|c| !c.is_finite()) {
                    return Err(IoError::NonFiniteCoordinate {
                        file: file.to_owned(),
                        at,
                        vertex: positions.len(),
                        value,
                    });
                }
                positions.push(Vec3::new(xyz[0], xyz[1], xyz[2]));
            }
            b"f" => {
                corners.clear();
                for token in fields {
                    let index_token = token.split(|&b| b == b'/').next().unwrap_or(token);
                    let index = parse_i64(index_token).ok_or_else(|| IoError::Syntax {
                        file: file.to_owned(),
                        at,
                        message: format!(
                            "expected a vertex index in face {face_count}, found {}",
                            show(token)
                        ),
                    })?;
                    let resolved = resolve(index, positions.len(), file, at, face_count)?;
                    if resolved as usize >= positions.len() {
                        forward.push(ForwardReference {
                            line: line_no,
                            face: face_count,
                            index,
                        });
                    }
                    corners.push(resolved);
                }
                if corners.len() < 3 {
                    return Err(IoError::TooFewCorners {
                        file: file.to_owned(),
                        at,
                        face: face_count,
                        corners: corners.len(),
                    });
                }
                for i in 1..corners.len() - 1 {
                    triangles.push([corners[0], corners[i], corners[i + 1]]);
                }
                face_count += 1;
            }
            word if is_printable_word(word) => {}
            word => {
                return Err(IoError::Syntax {
                    file: file.to_owned(),
                    at,
                    message: format!(
                        "{} is not an OBJ statement (is this a binary file?)",
                        show(word)
                    ),
                });
            }
        }
    }

    if positions.is_empty() {
        return Err(IoError::Empty {
            file: file.to_owned(),
            what: "no vertex ('v') statement in the OBJ file",
        });
    }
    if let Some(bad) = forward
        .iter()
        .find(|r| r.index as u64 > positions.len() as u64)
    {
        return Err(IoError::IndexOutOfRange {
            file: file.to_owned(),
            at: Location::Line(bad.line),
            element: "face",
            element_index: bad.face,
            index: bad.index,
            vertex_count: positions.len(),
            one_based: true,
        });
    }

    Ok(LoadedMesh::plain(
        TriangleSoup::new(positions, triangles),
        MeshFormat::Obj,
    ))
}

/// Turns an OBJ index (1-based, or negative = relative to the vertices so far)
/// into a 0-based one. Absolute indices beyond the current count are allowed
/// here (checked at the end), as long as they fit in `u32`.
fn resolve(index: i64, defined: usize, file: &str, at: Location, face: usize) -> Result<u32> {
    let out_of_range = || IoError::IndexOutOfRange {
        file: file.to_owned(),
        at,
        element: "face",
        element_index: face,
        index,
        vertex_count: defined,
        one_based: true,
    };
    let zero_based = if index > 0 {
        index - 1
    } else if index < 0 {
        defined as i64 + index
    } else {
        -1
    };
    if zero_based < 0 {
        return Err(out_of_range());
    }
    u32::try_from(zero_based).map_err(|_| out_of_range())
}

/// Writes positions (shortest round-trip decimal) and 1-based triangles.
pub(crate) fn write(w: &mut dyn Write, soup: &TriangleSoup) -> std::io::Result<()> {
    writeln!(
        w,
        "# written by empiq-io: {} vertices, {} triangles",
        soup.vertex_count(),
        soup.face_count()
    )?;
    for p in &soup.positions {
        writeln!(w, "v {} {} {}", ExactF64(p.x), ExactF64(p.y), ExactF64(p.z))?;
    }
    for t in &soup.triangles {
        writeln!(
            w,
            "f {} {} {}",
            u64::from(t[0]) + 1,
            u64::from(t[1]) + 1,
            u64::from(t[2]) + 1
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_str(s: &str) -> Result<LoadedMesh> {
        read(s.as_bytes(), "t.obj")
    }

    #[test]
    fn shared_vertex_list_across_objects_groups_and_seams() {
        let m = read_str(
            "# comment\nmtllib x.mtl\no first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1 # trailing\nvt 0 0\nvt 1 0\nvt 0 1\n\
             vn 0 0 1\ng a\nusemtl m\ns 1\nf 1/1/1 2/2/1 3/3/1\no second\nf 1//1 3//1 4//1\nl 1 2\n",
        )
        .unwrap();
        assert_eq!(m.soup.vertex_count(), 4);
        assert_eq!(m.soup.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn polygons_fan_and_negative_indices_resolve() {
        let m =
            read_str("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 2 0\nf -5 -4 -3 -2 -1\n").unwrap();
        assert_eq!(m.soup.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
    }

    #[test]
    fn forward_references_are_allowed_but_checked() {
        let m = read_str("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").unwrap();
        assert_eq!(m.soup.triangles, vec![[0, 1, 2]]);
        let e = read_str("f 1 2 4\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").unwrap_err();
        assert!(
            matches!(
                e,
                IoError::IndexOutOfRange {
                    index: 4,
                    vertex_count: 3,
                    ..
                }
            ),
            "{e:?}"
        );
        assert!(e.to_string().contains("line 1"), "{e}");
    }

    #[test]
    fn unreferenced_vertices_are_kept_in_order() {
        let m = read_str("v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 2 3 4\n").unwrap();
        assert_eq!(m.soup.vertex_count(), 4);
        assert_eq!(m.soup.positions[0], Vec3::new(9.0, 9.0, 9.0));
        assert_eq!(m.soup.triangles, vec![[1, 2, 3]]);
    }

    #[test]
    fn crlf_and_extra_vertex_values() {
        let m = read_str("v 0 0 0 1\r\nv 1 0 0 0.5 0.5 0.5\r\nv 0 1 0\r\nf 1 2 3\r\n").unwrap();
        assert_eq!(m.soup.positions[1], Vec3::new(1.0, 0.0, 0.0));
    }
}
