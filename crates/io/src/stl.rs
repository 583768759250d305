//! STL reader (ASCII and binary), returning the unwelded soup.
//!
//! STL stores three corners per triangle and no shared vertices, so the soup
//! has `3n` vertices and triangle `i` is `[3i, 3i+1, 3i+2]`. Welding equal
//! corners is the caller's explicit choice (`empiq_mesh::weld`), never done here.
//!
//! Binary or ASCII is decided by size, not by the `solid` prefix (many binary
//! exporters start their 80-byte header with "solid"): a file is binary exactly
//! when its length is `84 + 50·n` with `n` the triangle count at byte 80.
//! Otherwise it must be ASCII and start with `solid`. Facet normals and the
//! binary attribute word are ignored.

use empiq_mesh::{TriangleSoup, Vec3};

use crate::error::{IoError, Location, Result};
use crate::text::{Lines, is_printable_word, parse_f64, show, tokens};
use crate::{LoadedMesh, MeshFormat};

/// Size of the binary header: 80 free bytes and a u32 triangle count.
const HEADER_BYTES: usize = 84;
/// Size of one binary triangle record: normal, three corners (f32), attribute u16.
const RECORD_BYTES: usize = 50;

/// Reads an STL file of either encoding.
pub(crate) fn read(bytes: &[u8], file: &str) -> Result<LoadedMesh> {
    let declared = (bytes.len() >= HEADER_BYTES)
        .then(|| u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]));
    let binary_size = declared.map(|n| HEADER_BYTES as u64 + RECORD_BYTES as u64 * u64::from(n));
    if binary_size == Some(bytes.len() as u64) {
        return read_binary(bytes, declared.unwrap_or(0) as usize, file);
    }
    let start = bytes
        .iter()
        .position(|b| !b.is_ascii_whitespace())
        .unwrap_or(bytes.len());
    if bytes[start..].starts_with(b"solid") {
        return read_ascii(bytes, file);
    }
    match (declared, binary_size) {
        (Some(n), Some(size)) if size > bytes.len() as u64 => Err(IoError::CountExceedsFile {
            file: file.to_owned(),
            at: Location::Byte(80),
            element: "triangle".to_owned(),
            count: u64::from(n),
            needed: u64::from(n) * RECORD_BYTES as u64,
            available: (bytes.len() - HEADER_BYTES) as u64,
        }),
        (Some(n), Some(size)) => Err(IoError::Header {
            file: file.to_owned(),
            at: Location::Byte(80),
            message: format!(
                "not ASCII STL (no \"solid\" at the start) and not binary STL: {n} triangles need {size} bytes, \
                 but the file has {} ({} extra)",
                bytes.len(),
                bytes.len() as u64 - size
            ),
        }),
        _ => Err(IoError::Truncated {
            file: file.to_owned(),
            at: Location::Byte(bytes.len() as u64),
            message: format!(
                "not ASCII STL (no \"solid\" at the start), and {} bytes are too few for a binary STL's {HEADER_BYTES}-byte header",
                bytes.len()
            ),
        }),
    }
}

fn read_binary(bytes: &[u8], triangle_count: usize, file: &str) -> Result<LoadedMesh> {
    if triangle_count == 0 {
        return Err(IoError::Empty {
            file: file.to_owned(),
            what: "the binary STL holds 0 triangles",
        });
    }
    let mut positions = Vec::with_capacity(3 * triangle_count);
    let records = bytes[HEADER_BYTES..].chunks_exact(RECORD_BYTES);
    for (t, record) in records.enumerate() {
        for corner in 0..3 {
            let offset = 12 + 12 * corner;
            let coord = |k: usize| {
                let b = &record[offset + 4 * k..offset + 4 * k + 4];
                f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            };
            let p = Vec3::new(coord(0), coord(1), coord(2));
            if let Some(&value) = p.iter().find(|c| !c.is_finite()) {
                return Err(IoError::NonFiniteCoordinate {
                    file: file.to_owned(),
                    at: Location::Byte((HEADER_BYTES + t * RECORD_BYTES + offset) as u64),
                    vertex: 3 * t + corner,
                    value,
                });
            }
            positions.push(p);
        }
    }
    Ok(soup_of_corners(positions))
}

fn read_ascii(bytes: &[u8], file: &str) -> Result<LoadedMesh> {
    let syntax = |line: usize, message: String| IoError::Syntax {
        file: file.to_owned(),
        at: Location::Line(line),
        message,
    };
    let mut positions: Vec<Vec3> = Vec::new();
    // Line where the open facet started and how many corners it has so far.
    let mut open_facet: Option<(usize, usize)> = None;
    let mut facets = 0usize;

    for (n, line) in Lines::new(bytes) {
        let mut fields = tokens(line);
        let Some(keyword) = fields.next() else {
            continue;
        };
        match keyword {
            b"solid" | b"endsolid" => {
                if let Some((start, _)) = open_facet {
                    return Err(syntax(
                        n,
                        format!("{} inside the facet opened at line {start}", show(keyword)),
                    ));
                }
            }
            b"facet" => {
                if let Some((start, _)) = open_facet {
                    return Err(syntax(
                        n,
                        format!("facet {facets} opens before the facet of line {start} ends"),
                    ));
                }
                open_facet = Some((n, 0));
            }
            b"outer" | b"endloop" => {}
            b"vertex" => {
                let Some((_, corners)) = open_facet.as_mut() else {
                    return Err(syntax(n, "vertex outside a facet".to_owned()));
                };
                if *corners == 3 {
                    return Err(syntax(
                        n,
                        format!("facet {facets} has more than 3 vertices"),
                    ));
                }
                let vertex = positions.len();
                let mut xyz = [0.0; 3];
                for slot in &mut xyz {
                    let t = fields
                        .next()
                        .ok_or_else(|| syntax(n, format!("vertex {vertex} needs 3 coordinates")))?;
                    *slot = parse_f64(t).ok_or_else(|| {
                        syntax(
                            n,
                            format!("expected a number for vertex {vertex}, found {}", show(t)),
                        )
                    })?;
                }
                if let Some(&value) = xyz.iter().find(|c| !c.is_finite()) {
                    return Err(IoError::NonFiniteCoordinate {
                        file: file.to_owned(),
                        at: Location::Line(n),
                        vertex,
                        value,
                    });
                }
                positions.push(Vec3::new(xyz[0], xyz[1], xyz[2]));
                *corners += 1;
            }
            b"endfacet" => match open_facet.take() {
                Some((_, 3)) => facets += 1,
                Some((_, corners)) => {
                    return Err(IoError::TooFewCorners {
                        file: file.to_owned(),
                        at: Location::Line(n),
                        face: facets,
                        corners,
                    });
                }
                None => return Err(syntax(n, "endfacet without facet".to_owned())),
            },
            word if is_printable_word(word) => {
                return Err(syntax(
                    n,
                    format!("unknown ASCII STL keyword {}", show(word)),
                ));
            }
            word => {
                return Err(syntax(
                    n,
                    format!("{} is not ASCII STL (is this a binary file?)", show(word)),
                ));
            }
        }
    }
    if let Some((start, _)) = open_facet {
        return Err(IoError::Truncated {
            file: file.to_owned(),
            at: Location::Line(start),
            message: format!("facet {facets} opened here is never closed"),
        });
    }
    if facets == 0 {
        return Err(IoError::Empty {
            file: file.to_owned(),
            what: "the ASCII STL holds no facet",
        });
    }
    Ok(soup_of_corners(positions))
}

/// Triangle `i` is corners `3i, 3i+1, 3i+2`.
fn soup_of_corners(positions: Vec<Vec3>) -> LoadedMesh {
    let triangles = (0..positions.len() as u32 / 3)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    LoadedMesh::plain(TriangleSoup::new(positions, triangles), MeshFormat::Stl)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binary(triangles: &[[[f32; 3]; 3]], header: &[u8]) -> Vec<u8> {
        let mut b = vec![0u8; 80];
        b[..header.len()].copy_from_slice(header);
        b.extend((triangles.len() as u32).to_le_bytes());
        for t in triangles {
            b.extend([0u8; 12]);
            for c in t {
                for x in c {
                    b.extend(x.to_le_bytes());
                }
            }
            b.extend([0u8; 2]);
        }
        b
    }

    #[test]
    fn binary_with_solid_header_is_read_as_binary() {
        let tri = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.5, 0.0]];
        let bytes = binary(&[tri, tri], b"solid but binary");
        let m = read(&bytes, "b.stl").unwrap();
        assert_eq!(m.soup.vertex_count(), 6);
        assert_eq!(m.soup.triangles, vec![[0, 1, 2], [3, 4, 5]]);
        assert_eq!(m.soup.positions[5], Vec3::new(0.0, 1.5, 0.0));
    }

    #[test]
    fn ascii_is_unwelded() {
        let text = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\n\
                    facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
        let m = read(text.as_bytes(), "a.stl").unwrap();
        assert_eq!(m.soup.vertex_count(), 6);
        assert_eq!(m.soup.positions[3], Vec3::new(1.0, 0.0, 0.0));
        assert_eq!(m.soup.triangles[1], [3, 4, 5]);
    }
}
