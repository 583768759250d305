//! Object File Format (OFF): reader and writer.
//!
//! Handled: `#` comments anywhere (also after the counts), blank lines, the
//! counts on the `OFF` line itself or on the next line, the edge count (read
//! and ignored, may be absent), the `C`/`N`/`ST` header prefixes (`COFF`,
//! `NOFF`, `STCOFF`, …: values after x y z on a vertex line are ignored),
//! face colours after the indices (ignored), and polygons, fan-triangulated from
//! their first corner. One vertex or face per line, as every OFF writer emits.
//! Rejected: `nOFF`/`4OFF` (other dimensions), `OFF BINARY`, counts the rest of
//! the file cannot hold (before allocating), faces with fewer than 3 corners,
//! and indices outside `0..vertex_count`.

use std::io::Write;

use empiq_mesh::{TriangleSoup, Vec3};

use crate::error::{IoError, Location, Result};
use crate::text::{Lines, parse_f64, parse_i64, show, strip_comment, tokens};
use crate::write::ExactF64;
use crate::{LoadedMesh, MeshFormat};

/// Fewest bytes a vertex line can take: `0 0 0\n`.
const MIN_VERTEX_BYTES: u64 = 6;
/// Fewest bytes a face line can take, counting malformed ones (`3\n`) so that
/// they are reported as such rather than as an impossible count.
const MIN_FACE_BYTES: u64 = 2;

/// The next line with something on it after comments are stripped.
fn next_content<'a>(lines: &mut Lines<'a>) -> Option<(usize, &'a [u8])> {
    lines.find_map(|(n, raw)| {
        let line = strip_comment(raw, b'#');
        tokens(line).next().is_some().then_some((n, line))
    })
}

/// Reads an OFF file.
pub(crate) fn read(bytes: &[u8], file: &str) -> Result<LoadedMesh> {
    let header_err = |line: usize, message: String| IoError::Header {
        file: file.to_owned(),
        at: Location::Line(line),
        message,
    };
    let mut lines = Lines::new(bytes);

    let (first_line, first) = next_content(&mut lines).ok_or(IoError::Empty {
        file: file.to_owned(),
        what: "the file is empty",
    })?;
    let mut head = tokens(first);
    let keyword = head.next().unwrap_or_default();
    let prefix = keyword.strip_suffix(b"OFF").ok_or_else(|| {
        header_err(
            first_line,
            format!(
                "not an OFF file: the first word must be \"OFF\", found {}",
                show(keyword)
            ),
        )
    })?;
    if !prefix
        .iter()
        .all(|b| matches!(b, b'C' | b'N' | b'S' | b'T'))
    {
        return Err(header_err(
            first_line,
            format!(
                "unsupported OFF variant {} (only 3-D OFF is read)",
                show(keyword)
            ),
        ));
    }
    let mut counts: Vec<&[u8]> = head.collect();
    if counts
        .first()
        .is_some_and(|t| t.eq_ignore_ascii_case(b"BINARY"))
    {
        return Err(header_err(
            first_line,
            "binary OFF is not supported".to_owned(),
        ));
    }
    let mut counts_line = first_line;
    if counts.is_empty() {
        let (n, line) = next_content(&mut lines).ok_or_else(|| IoError::Truncated {
            file: file.to_owned(),
            at: Location::Line(first_line),
            message: "no counts line after OFF".to_owned(),
        })?;
        counts_line = n;
        counts = tokens(line).collect();
    }
    if counts.len() < 2 {
        return Err(header_err(
            counts_line,
            "the counts line needs the vertex and face counts".to_owned(),
        ));
    }
    let count = |t: &[u8], what: &str| -> Result<u64> {
        parse_i64(t)
            .and_then(|v| u64::try_from(v).ok())
            .ok_or_else(|| {
                header_err(
                    counts_line,
                    format!(
                        "{what} count must be a non-negative integer, found {}",
                        show(t)
                    ),
                )
            })
    };
    let vertex_count = count(counts[0], "vertex")?;
    let face_count = count(counts[1], "face")?;

    let available = lines.remaining().len() as u64;
    let vertex_bytes = vertex_count.saturating_mul(MIN_VERTEX_BYTES);
    if vertex_bytes > available + 1 || vertex_count > u64::from(u32::MAX) {
        return Err(IoError::CountExceedsFile {
            file: file.to_owned(),
            at: Location::Line(counts_line),
            element: "vertex".to_owned(),
            count: vertex_count,
            needed: vertex_bytes,
            available,
        });
    }
    let face_bytes = face_count.saturating_mul(MIN_FACE_BYTES);
    if vertex_bytes.saturating_add(face_bytes) > available + 1 {
        return Err(IoError::CountExceedsFile {
            file: file.to_owned(),
            at: Location::Line(counts_line),
            element: "face".to_owned(),
            count: face_count,
            needed: face_bytes,
            available: available.saturating_sub(vertex_bytes),
        });
    }
    if vertex_count == 0 {
        return Err(IoError::Empty {
            file: file.to_owned(),
            what: "the OFF header declares 0 vertices",
        });
    }
    let vertex_count = vertex_count as usize;
    let face_count = face_count as usize;

    let mut positions = Vec::with_capacity(vertex_count);
    for vertex in 0..vertex_count {
        let (n, line) = next_content(&mut lines).ok_or_else(|| IoError::Truncated {
            file: file.to_owned(),
            at: Location::Line(lines.line_number()),
            message: format!("expected vertex {vertex} of {vertex_count}"),
        })?;
        let at = Location::Line(n);
        let mut xyz = [0.0; 3];
        let mut fields = tokens(line);
        for slot in &mut xyz {
            let t = fields.next().ok_or_else(|| IoError::Syntax {
                file: file.to_owned(),
                at,
                message: format!("vertex {vertex} needs 3 coordinates"),
            })?;
            *slot = parse_f64(t).ok_or_else(|| IoError::Syntax {
                file: file.to_owned(),
                at,
                message: format!("expected a number for vertex {vertex}, found {}", show(t)),
            })?;
        }
        if let Some(&value) = xyz.iter().find(|c| !c.is_finite()) {
            return Err(IoError::NonFiniteCoordinate {
                file: file.to_owned(),
                at,
                vertex,
                value,
            });
        }
        positions.push(Vec3::new(xyz[0], xyz[1], xyz[2]));
    }

    let mut triangles = Vec::with_capacity(face_count);
    let mut corners: Vec<u32> = Vec::with_capacity(8);
    for face in 0..face_count {
        let (n, line) = next_content(&mut lines).ok_or_else(|| IoError::Truncated {
            file: file.to_owned(),
            at: Location::Line(lines.line_number()),
            message: format!("expected face {face} of {face_count}"),
        })?;
        let at = Location::Line(n);
        let mut fields = tokens(line);
        let first = fields.next().unwrap_or_default();
        let corner_count = parse_i64(first)
            .and_then(|c| usize::try_from(c).ok())
            .ok_or_else(|| IoError::Syntax {
                file: file.to_owned(),
                at,
                message: format!(
                    "face {face} must start with its corner count, found {}",
                    show(first)
                ),
            })?;
        if corner_count < 3 {
            return Err(IoError::TooFewCorners {
                file: file.to_owned(),
                at,
                face,
                corners: corner_count,
            });
        }
        corners.clear();
        for _ in 0..corner_count {
            let t = fields.next().ok_or_else(|| IoError::Syntax {
                file: file.to_owned(),
                at,
                message: format!(
                    "face {face} declares {corner_count} corners but lists {}",
                    corners.len()
                ),
            })?;
            let index = parse_i64(t).ok_or_else(|| IoError::Syntax {
                file: file.to_owned(),
                at,
                message: format!("expected a vertex index in face {face}, found {}", show(t)),
            })?;
            if index < 0 || index >= vertex_count as i64 {
                return Err(IoError::IndexOutOfRange {
                    file: file.to_owned(),
                    at,
                    element: "face",
                    element_index: face,
                    index,
                    vertex_count,
                    one_based: false,
                });
            }
            corners.push(index as u32);
        }
        for i in 1..corner_count - 1 {
            triangles.push([corners[0], corners[i], corners[i + 1]]);
        }
    }

    Ok(LoadedMesh::plain(
        TriangleSoup::new(positions, triangles),
        MeshFormat::Off,
    ))
}

/// Writes `OFF`, the counts (edge count 0), positions and triangles.
pub(crate) fn write(w: &mut dyn Write, soup: &TriangleSoup) -> std::io::Result<()> {
    writeln!(
        w,
        "OFF\n# written by empiq-io\n{} {} 0",
        soup.vertex_count(),
        soup.face_count()
    )?;
    for p in &soup.positions {
        writeln!(w, "{} {} {}", ExactF64(p.x), ExactF64(p.y), ExactF64(p.z))?;
    }
    for t in &soup.triangles {
        writeln!(w, "3 {} {} {}", t[0], t[1], t[2])?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_counts_on_header_line_and_polygons() {
        let m = read(
            b"# leading comment\nOFF 3 1 0 # counts here\n0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n",
            "t.off",
        )
        .unwrap();
        assert_eq!(m.soup.triangles, vec![[2, 1, 0]]);
        let m = read(
            b"# c\nOFF\n\n5 2 99 # counts, bogus edge count\n0 0 0\n1 0 0\n1 1 0 # v2\n0 1 0\n0 0 1\n4 0 1 2 3 255 0 0\n3 0 1 4\n",
            "t.off",
        )
        .unwrap();
        assert_eq!(m.soup.vertex_count(), 5);
        assert_eq!(m.soup.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 1, 4]]);
    }

    #[test]
    fn coff_extra_vertex_values_are_ignored() {
        let m = read(
            b"COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n",
            "c.off",
        )
        .unwrap();
        assert_eq!(m.soup.positions[2], Vec3::new(0.0, 1.0, 0.0));
    }
}
