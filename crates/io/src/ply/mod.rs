//! Stanford PLY: a hand-written reader (ASCII, binary little- and big-endian) and writer.
//!
//! # Why hand-written rather than ply-rs-bw
//!
//! Chosen by measurement and by the robustness rules of this crate:
//! - **Speed.** On `igea_triangles.ply` (134,345 vertices, 268,686 faces,
//!   binary, 5.1 MB), criterion medians, release, on a 2-vCPU machine shared
//!   with other builds: this reader 12 ms; ply-rs-bw 4.0.1 with typed
//!   `PropertyAccess` structs (its fast path) 32 ms, with `DefaultElement`
//!   (a map per element) 277 ms. `io/parse_igea_triangles_ply` and
//!   `io/reference_ply_rs_bw_*` in `benches/load.rs` reproduce this.
//! - **Bounded allocation.** This reader compares every header count with the
//!   bytes actually left *before* decoding or allocating anything, so a header
//!   claiming 10^12 vertices fails at once with [`crate::IoError::CountExceedsFile`];
//!   list lengths are checked the same way before they are reserved.
//!   (ply-rs-bw caps its preallocation at 65,536 elements, which is safe, but
//!   only notices an impossible count when the data runs out.)
//! - **Messages.** Errors name the header line, or the byte offset (binary) or
//!   line (ASCII) of the element, and the element index. ply-rs-bw's errors
//!   carry an optional line number only, and it neither decodes `tristrips`
//!   nor checks coordinates or index ranges.
//!
//! # What is read
//!
//! The `vertex` element's scalar `x`, `y`, `z` (any numeric type) become the
//! positions; every other scalar vertex property is kept as a named f64
//! column, except `uchar` `red`, `green`, `blue`, which become colours. Faces
//! come from the `face` element's `vertex_indices` (or `vertex_index`) list,
//! polygons fan-triangulated, any count and index integer types, and from a
//! `tristrips` element (strips separated by -1, alternating winding, degenerate
//! stitching triangles dropped). Other elements and properties are skipped.

mod body;
mod header;

use std::io::Write;

use empiq_mesh::{TriangleSoup, Vec3};

use self::body::{Ascii, Binary, Decoded};
use self::header::{Encoding, Header};
use crate::error::{IoError, Location, Result};
use crate::write::{ExactF64, PlyEncoding};
use crate::{LoadedMesh, MeshFormat, VertexProperty};

/// Reads a PLY file of any encoding.
pub(crate) fn read(bytes: &[u8], file: &str) -> Result<LoadedMesh> {
    let header = header::parse(bytes, file)?;
    check_counts(&header, bytes, file)?;
    if let Some(v) = header
        .elements
        .iter()
        .find(|e| e.name == "vertex" && e.count > u64::from(u32::MAX))
    {
        return Err(IoError::Header {
            file: file.to_owned(),
            at: Location::Line(v.line),
            message: format!(
                "{} vertices exceed what 32-bit indices can address",
                v.count
            ),
        });
    }
    let decoded = match header.encoding {
        Encoding::Ascii => body::decode(
            &mut Ascii::new(bytes, header.body_start, header.end_line + 1),
            &header,
            file,
        )?,
        Encoding::BinaryLittleEndian => body::decode(
            &mut Binary::<false>::new(bytes, header.body_start),
            &header,
            file,
        )?,
        Encoding::BinaryBigEndian => body::decode(
            &mut Binary::<true>::new(bytes, header.body_start),
            &header,
            file,
        )?,
    };
    if decoded.positions.is_empty() {
        return Err(IoError::Empty {
            file: file.to_owned(),
            what: "the PLY file has 0 vertices",
        });
    }
    Ok(into_loaded(decoded))
}

/// Fails if the elements the header declares cannot fit in the body, before
/// anything is allocated. Binary elements need at least their fixed-size part;
/// each ASCII value at least one character and a separator.
fn check_counts(header: &Header, bytes: &[u8], file: &str) -> Result<()> {
    let available = (bytes.len() - header.body_start) as u64;
    let mut used = 0u64;
    for e in &header.elements {
        let (per_element, slack) = match header.encoding {
            Encoding::Ascii => (2 * e.properties.len() as u64, 1),
            _ => (e.min_binary_size(), 0),
        };
        let needed = e.count.saturating_mul(per_element);
        let left = available.saturating_sub(used);
        if needed > left + slack {
            return Err(IoError::CountExceedsFile {
                file: file.to_owned(),
                at: Location::Line(e.line),
                element: e.name.clone(),
                count: e.count,
                needed,
                available: left,
            });
        }
        used = used.saturating_add(needed);
    }
    Ok(())
}

/// Moves `uchar` red/green/blue columns into colours, keeps the rest as properties.
fn into_loaded(decoded: Decoded) -> LoadedMesh {
    let Decoded {
        positions,
        triangles,
        mut columns,
    } = decoded;
    let is_color = |c: &body::Column, name: &str| c.name == name && c.ty == header::Scalar::U8;
    let find = |cols: &[body::Column], name: &str| cols.iter().position(|c| is_color(c, name));
    let mut colors = None;
    if ["red", "green", "blue"]
        .iter()
        .all(|n| find(&columns, n).is_some())
    {
        let mut take = |name: &str| {
            find(&columns, name)
                .map(|i| columns.remove(i).values)
                .unwrap_or_default()
        };
        let (r, g, b) = (take("red"), take("green"), take("blue"));
        colors = Some(
            r.iter()
                .zip(&g)
                .zip(&b)
                .map(|((&r, &g), &b)| [r as u8, g as u8, b as u8])
                .collect(),
        );
    }
    let vertex_properties = columns
        .into_iter()
        .map(|c| VertexProperty {
            name: c.name,
            values: c.values,
        })
        .collect();
    LoadedMesh {
        soup: TriangleSoup::new(positions, triangles),
        vertex_properties,
        colors,
        format: MeshFormat::Ply,
        path: None,
    }
}

/// Writes a PLY file: `double` x, y, z, then the named properties as `double`,
/// then `uchar` red, green, blue; faces as `list uchar uint vertex_indices`.
/// The caller has checked lengths and names.
pub(crate) fn write(
    w: &mut dyn Write,
    soup: &TriangleSoup,
    properties: &[VertexProperty],
    colors: Option<&[[u8; 3]]>,
    encoding: PlyEncoding,
) -> std::io::Result<()> {
    let format = match encoding {
        PlyEncoding::Ascii => "ascii",
        PlyEncoding::BinaryLittleEndian => "binary_little_endian",
    };
    writeln!(w, "ply\nformat {format} 1.0\ncomment written by empiq-io")?;
    writeln!(w, "element vertex {}", soup.vertex_count())?;
    for name in ["x", "y", "z"]
        .into_iter()
        .chain(properties.iter().map(|p| p.name.as_str()))
    {
        writeln!(w, "property double {name}")?;
    }
    if colors.is_some() {
        writeln!(
            w,
            "property uchar red\nproperty uchar green\nproperty uchar blue"
        )?;
    }
    writeln!(
        w,
        "element face {}\nproperty list uchar uint vertex_indices\nend_header",
        soup.face_count()
    )?;

    let color_of = |v: usize| colors.map(|c| c[v]);
    match encoding {
        PlyEncoding::Ascii => {
            for (v, p) in soup.positions.iter().enumerate() {
                write!(w, "{} {} {}", ExactF64(p.x), ExactF64(p.y), ExactF64(p.z))?;
                for prop in properties {
                    write!(w, " {}", ExactF64(prop.values[v]))?;
                }
                if let Some([r, g, b]) = color_of(v) {
                    write!(w, " {r} {g} {b}")?;
                }
                writeln!(w)?;
            }
            for t in &soup.triangles {
                writeln!(w, "3 {} {} {}", t[0], t[1], t[2])?;
            }
        }
        PlyEncoding::BinaryLittleEndian => {
            let mut row = Vec::with_capacity(8 * (3 + properties.len()) + 3);
            for (v, p) in soup.positions.iter().enumerate() {
                row.clear();
                let values: [f64; 3] = (*p as Vec3).into();
                for x in values
                    .into_iter()
                    .chain(properties.iter().map(|prop| prop.values[v]))
                {
                    row.extend_from_slice(&x.to_le_bytes());
                }
                if let Some(rgb) = color_of(v) {
                    row.extend_from_slice(&rgb);
                }
                w.write_all(&row)?;
            }
            for t in &soup.triangles {
                let mut face = [3u8; 13];
                for (k, &i) in t.iter().enumerate() {
                    face[1 + 4 * k..5 + 4 * k].copy_from_slice(&i.to_le_bytes());
                }
                w.write_all(&face)?;
            }
        }
    }
    Ok(())
}
