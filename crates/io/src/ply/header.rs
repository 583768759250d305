//! The PLY header: encoding, elements and their properties.
//!
//! Parsed separately from the body so that every count can be compared with the
//! bytes actually present before a single element is decoded or allocated.

use crate::error::{IoError, Location, Result};
use crate::text::{Lines, show, tokens};

/// A PLY scalar type (both the classic and the sized names are accepted).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &[u8]) -> Option<Scalar> {
        Some(match name {
            b"char" | b"int8" => Scalar::I8,
            b"uchar" | b"uint8" => Scalar::U8,
            b"short" | b"int16" => Scalar::I16,
            b"ushort" | b"uint16" => Scalar::U16,
            b"int" | b"int32" => Scalar::I32,
            b"uint" | b"uint32" => Scalar::U32,
            b"float" | b"float32" => Scalar::F32,
            b"double" | b"float64" => Scalar::F64,
            _ => return None,
        })
    }

    /// Size in bytes in a binary body.
    pub(crate) fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    pub(crate) fn is_integer(self) -> bool {
        !matches!(self, Scalar::F32 | Scalar::F64)
    }
}

/// What a property holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

#[derive(Clone, Debug)]
pub(crate) struct Property {
    pub(crate) name: String,
    pub(crate) kind: Kind,
}

#[derive(Clone, Debug)]
pub(crate) struct Element {
    pub(crate) name: String,
    pub(crate) count: u64,
    pub(crate) properties: Vec<Property>,
    /// Header line declaring the element (for error messages).
    pub(crate) line: usize,
}

impl Element {
    /// Fewest bytes one element takes in a binary body (lists empty).
    pub(crate) fn min_binary_size(&self) -> u64 {
        self.properties
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => s.size() as u64,
                Kind::List { count, .. } => count.size() as u64,
            })
            .sum()
    }

    /// Position of the property called `name`.
    pub(crate) fn property(&self, name: &str) -> Option<usize> {
        self.properties.iter().position(|p| p.name == name)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Encoding {
    Ascii,
    BinaryLittleEndian,
    BinaryBigEndian,
}

#[derive(Clone, Debug)]
pub(crate) struct Header {
    pub(crate) encoding: Encoding,
    pub(crate) elements: Vec<Element>,
    /// Byte offset of the first body byte (just after `end_header`'s newline).
    pub(crate) body_start: usize,
    /// Line number of `end_header`.
    pub(crate) end_line: usize,
}

/// Parses the header; the body is not looked at.
pub(crate) fn parse(bytes: &[u8], file: &str) -> Result<Header> {
    let err = |line: usize, message: String| IoError::Header {
        file: file.to_owned(),
        at: Location::Line(line),
        message,
    };
    let mut lines = Lines::new(bytes);
    match lines.next() {
        Some((_, b"ply")) => {}
        Some((_, first)) => {
            return Err(err(
                1,
                format!(
                    "not a PLY file: the first line must be \"ply\", found {}",
                    show(first)
                ),
            ));
        }
        None => {
            return Err(IoError::Empty {
                file: file.to_owned(),
                what: "the file is empty",
            });
        }
    }

    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    for (n, line) in lines.by_ref() {
        let mut fields = tokens(line);
        let Some(keyword) = fields.next() else {
            continue;
        };
        match keyword {
            b"comment" | b"obj_info" => {}
            b"format" => {
                if encoding.is_some() {
                    return Err(err(n, "a second format line".to_owned()));
                }
                let name = fields.next().unwrap_or_default();
                encoding = Some(match name {
                    b"ascii" => Encoding::Ascii,
                    b"binary_little_endian" => Encoding::BinaryLittleEndian,
                    b"binary_big_endian" => Encoding::BinaryBigEndian,
                    other => return Err(err(n, format!("unknown format {}", show(other)))),
                });
                let version = fields.next().unwrap_or_default();
                if version != b"1.0" && version != b"1" {
                    return Err(err(
                        n,
                        format!("unsupported PLY version {} (only 1.0)", show(version)),
                    ));
                }
            }
            b"element" => {
                let (Some(name), Some(count)) = (fields.next(), fields.next()) else {
                    return Err(err(
                        n,
                        "an element line needs a name and a count".to_owned(),
                    ));
                };
                let count = std::str::from_utf8(count)
                    .ok()
                    .and_then(|c| c.parse::<u64>().ok())
                    .ok_or_else(|| {
                        err(
                            n,
                            format!(
                                "element count must be a non-negative integer, found {}",
                                show(count)
                            ),
                        )
                    })?;
                let name = String::from_utf8_lossy(name).into_owned();
                if elements.iter().any(|e| e.name == name) {
                    return Err(err(n, format!("element {name:?} is declared twice")));
                }
                elements.push(Element {
                    name,
                    count,
                    properties: Vec::new(),
                    line: n,
                });
            }
            b"property" => {
                let Some(element) = elements.last_mut() else {
                    return Err(err(n, "a property before any element".to_owned()));
                };
                let words: Vec<&[u8]> = fields.collect();
                let type_of = |w: &[u8]| {
                    Scalar::parse(w)
                        .ok_or_else(|| err(n, format!("unknown property type {}", show(w))))
                };
                let (kind, name) =
                    match words.as_slice() {
                        [b"list", count, item, name] => {
                            let count = type_of(count)?;
                            if !count.is_integer() {
                                return Err(err(
                                    n,
                                    "a list's count type must be an integer type".to_owned(),
                                ));
                            }
                            (
                                Kind::List {
                                    count,
                                    item: type_of(item)?,
                                },
                                name,
                            )
                        }
                        [ty, name] => (Kind::Scalar(type_of(ty)?), name),
                        _ => return Err(err(
                            n,
                            "expected \"property TYPE NAME\" or \"property list COUNT ITEM NAME\""
                                .to_owned(),
                        )),
                    };
                let name = String::from_utf8_lossy(name).into_owned();
                if element.property(&name).is_some() {
                    return Err(err(
                        n,
                        format!(
                            "property {name:?} is declared twice in element {:?}",
                            element.name
                        ),
                    ));
                }
                element.properties.push(Property { name, kind });
            }
            b"end_header" => {
                let encoding = encoding
                    .ok_or_else(|| err(n, "no format line before end_header".to_owned()))?;
                let header = Header {
                    encoding,
                    elements,
                    body_start: bytes.len() - lines.remaining().len(),
                    end_line: n,
                };
                check_elements(&header, file)?;
                return Ok(header);
            }
            other => return Err(err(n, format!("unknown header keyword {}", show(other)))),
        }
    }
    Err(IoError::Truncated {
        file: file.to_owned(),
        at: Location::Line(lines.line_number()),
        message: "the header has no end_header line".to_owned(),
    })
}

/// The name of the face list property: `vertex_indices`, or `vertex_index`.
pub(crate) fn index_list(element: &Element) -> Option<usize> {
    element
        .property("vertex_indices")
        .or_else(|| element.property("vertex_index"))
}

/// Checks what the body reader relies on: vertices with scalar x, y, z; face
/// and strip index lists of integers; no empty element kinds.
fn check_elements(header: &Header, file: &str) -> Result<()> {
    let err = |line: usize, message: String| IoError::Header {
        file: file.to_owned(),
        at: Location::Line(line),
        message,
    };
    for e in &header.elements {
        if e.properties.is_empty() && e.count > 0 {
            return Err(err(
                e.line,
                format!("element {:?} has no properties", e.name),
            ));
        }
    }
    let vertex = header
        .elements
        .iter()
        .find(|e| e.name == "vertex")
        .ok_or_else(|| err(header.end_line, "no \"vertex\" element".to_owned()))?;
    for axis in ["x", "y", "z"] {
        match vertex.property(axis).map(|i| vertex.properties[i].kind) {
            Some(Kind::Scalar(_)) => {}
            Some(Kind::List { .. }) => {
                return Err(err(
                    vertex.line,
                    format!("vertex property {axis} is a list"),
                ));
            }
            None => {
                return Err(err(
                    vertex.line,
                    format!("the vertex element has no {axis} property"),
                ));
            }
        }
    }
    for e in header
        .elements
        .iter()
        .filter(|e| e.name == "face" || e.name == "tristrips")
    {
        match index_list(e).map(|i| e.properties[i].kind) {
            Some(Kind::List { item, .. }) if item.is_integer() => {}
            Some(_) => {
                return Err(err(
                    e.line,
                    format!("{}'s vertex_indices must be a list of integers", e.name),
                ));
            }
            None => {
                return Err(err(
                    e.line,
                    format!("element {:?} has no vertex_indices list", e.name),
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_a_typical_header() {
        let h = parse(
            b"ply\r\nformat binary_big_endian 1.0\r\ncomment hi\r\nobj_info x\r\nelement vertex 3\r\nproperty float32 x\r\n\
              property float y\r\nproperty double z\r\nproperty uchar red\r\nelement face 1\r\n\
              property list uint8 int32 vertex_index\r\nend_header\r\nBODY",
            "h.ply",
        )
        .unwrap();
        assert_eq!(h.encoding, Encoding::BinaryBigEndian);
        assert_eq!(h.elements.len(), 2);
        assert_eq!(h.elements[0].min_binary_size(), 4 + 4 + 8 + 1);
        assert_eq!(
            h.elements[1].properties[0].kind,
            Kind::List {
                count: Scalar::U8,
                item: Scalar::I32
            }
        );
        assert_eq!(index_list(&h.elements[1]), Some(0));
        assert_eq!(h.end_line, 12);
        assert_eq!(h.body_start, b"ply\r\nformat binary_big_endian 1.0\r\ncomment hi\r\nobj_info x\r\nelement vertex 3\r\nproperty float32 x\r\nproperty float y\r\nproperty double z\r\nproperty uchar red\r\nelement face 1\r\nproperty list uint8 int32 vertex_index\r\nend_header\r\n".len());
    }
}
