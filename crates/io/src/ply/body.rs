//! The PLY body: one element decoder, generic over where values come from.
//!
//! [`Binary`] reads fixed-width values at a byte offset (either endianness,
//! chosen at compile time), [`Ascii`] reads whitespace-separated tokens and
//! counts lines. The decoder is monomorphised for each, so the binary path has
//! no per-value dispatch on the encoding. Every element loop is bounded: the
//! caller has already checked `count × minimum element size` against the bytes
//! left, and every list length is checked against the bytes left before it is
//! read or reserved.

use empiq_mesh::Vec3;

use super::header::{Element, Header, Kind, Scalar, index_list};
use crate::error::{IoError, Location, Result};
use crate::text::{is_space, parse_f32, parse_f64, parse_i64, show};

/// Why a value could not be read.
pub(crate) enum Fail {
    /// The data ended.
    End,
    /// A token that is not a number of the required kind (ASCII only).
    Bad(String),
}

/// A stream of PLY values.
pub(crate) trait Source {
    /// The next value of type `ty`, as f64 (exact for every PLY type; ASCII
    /// values are rounded to their declared type first, e.g. `float` to f32).
    fn value(&mut self, ty: Scalar) -> Result<f64, Fail>;
    /// The next value of the integer type `ty`.
    fn integer(&mut self, ty: Scalar) -> Result<i64, Fail>;
    /// Skips `n` values of type `ty`.
    fn skip(&mut self, ty: Scalar, n: u64) -> Result<(), Fail>;
    /// Where the next value starts (ASCII: skips to its token's line).
    fn next_at(&mut self) -> Location;
    /// Where the last value was read.
    fn at(&self) -> Location;
    /// Whether `n` more values of `ty` could fit in the remaining bytes.
    fn can_hold(&self, n: u64, ty: Scalar) -> bool;
    /// Bytes not yet read.
    fn remaining(&self) -> u64;

    /// Byte order of a binary source (used by the fast paths).
    const BIG_ENDIAN: bool = false;

    /// The unread bytes of a binary source, for the fast paths; `None` for ASCII.
    fn rest(&self) -> Option<&[u8]> {
        None
    }

    /// Consumes `n` bytes of [`Source::rest`] that a fast path decoded.
    fn advance(&mut self, _n: usize) {}
}

/// The first `N` bytes of `b` (zero-padded if shorter, which callers rule out).
#[inline(always)]
fn array<const N: usize>(b: &[u8]) -> [u8; N] {
    let mut a = [0u8; N];
    if let Some(head) = b.get(..N) {
        a.copy_from_slice(head);
    }
    a
}

/// Decodes an integer of type `ty` at the start of `b`.
#[inline(always)]
fn integer_at(b: &[u8], ty: Scalar, big: bool) -> i64 {
    macro_rules! get {
        ($t:ty, $n:literal) => {{
            let a = array::<$n>(b);
            i64::from(if big {
                <$t>::from_be_bytes(a)
            } else {
                <$t>::from_le_bytes(a)
            })
        }};
    }
    match ty {
        Scalar::I8 => get!(i8, 1),
        Scalar::U8 => get!(u8, 1),
        Scalar::I16 => get!(i16, 2),
        Scalar::U16 => get!(u16, 2),
        Scalar::I32 => get!(i32, 4),
        Scalar::U32 => get!(u32, 4),
        Scalar::F32 | Scalar::F64 => -1,
    }
}

/// Decodes a value of type `ty` at the start of `b`, as f64.
#[inline(always)]
fn value_at(b: &[u8], ty: Scalar, big: bool) -> f64 {
    match ty {
        Scalar::F32 => {
            let a = array::<4>(b);
            f64::from(if big {
                f32::from_be_bytes(a)
            } else {
                f32::from_le_bytes(a)
            })
        }
        Scalar::F64 => {
            let a = array::<8>(b);
            if big {
                f64::from_be_bytes(a)
            } else {
                f64::from_le_bytes(a)
            }
        }
        _ => integer_at(b, ty, big) as f64,
    }
}

/// Binary values; `BIG` selects big-endian.
pub(crate) struct Binary<'a, const BIG: bool> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a, const BIG: bool> Binary<'a, BIG> {
    pub(crate) fn new(bytes: &'a [u8], pos: usize) -> Self {
        Binary { bytes, pos }
    }

    #[inline]
    fn take<const N: usize>(&mut self) -> Result<[u8; N], Fail> {
        let end = self.pos.checked_add(N).ok_or(Fail::End)?;
        let raw = self.bytes.get(self.pos..end).ok_or(Fail::End)?;
        let out = <[u8; N]>::try_from(raw).map_err(|_| Fail::End)?;
        self.pos = end;
        Ok(out)
    }
}

macro_rules! decode {
    ($self:ident, $t:ty, $n:literal) => {{
        let b = $self.take::<$n>()?;
        if BIG {
            <$t>::from_be_bytes(b)
        } else {
            <$t>::from_le_bytes(b)
        }
    }};
}

impl<const BIG: bool> Source for Binary<'_, BIG> {
    #[inline]
    fn value(&mut self, ty: Scalar) -> Result<f64, Fail> {
        Ok(match ty {
            Scalar::F32 => f64::from(decode!(self, f32, 4)),
            Scalar::F64 => decode!(self, f64, 8),
            _ => self.integer(ty)? as f64,
        })
    }

    #[inline]
    fn integer(&mut self, ty: Scalar) -> Result<i64, Fail> {
        Ok(match ty {
            Scalar::I8 => i64::from(decode!(self, i8, 1)),
            Scalar::U8 => i64::from(decode!(self, u8, 1)),
            Scalar::I16 => i64::from(decode!(self, i16, 2)),
            Scalar::U16 => i64::from(decode!(self, u16, 2)),
            Scalar::I32 => i64::from(decode!(self, i32, 4)),
            Scalar::U32 => i64::from(decode!(self, u32, 4)),
            Scalar::F32 | Scalar::F64 => {
                return Err(Fail::Bad("a float where an integer is required".to_owned()));
            }
        })
    }

    fn skip(&mut self, ty: Scalar, n: u64) -> Result<(), Fail> {
        if !self.can_hold(n, ty) {
            return Err(Fail::End);
        }
        self.pos += n as usize * ty.size();
        Ok(())
    }

    fn next_at(&mut self) -> Location {
        self.at()
    }

    fn at(&self) -> Location {
        Location::Byte(self.pos as u64)
    }

    fn can_hold(&self, n: u64, ty: Scalar) -> bool {
        n.saturating_mul(ty.size() as u64) <= self.remaining()
    }

    fn remaining(&self) -> u64 {
        (self.bytes.len() - self.pos) as u64
    }

    const BIG_ENDIAN: bool = BIG;

    fn rest(&self) -> Option<&[u8]> {
        self.bytes.get(self.pos..)
    }

    fn advance(&mut self, n: usize) {
        self.pos = (self.pos + n).min(self.bytes.len());
    }
}

/// ASCII values: whitespace-separated tokens, lines counted for messages.
pub(crate) struct Ascii<'a> {
    bytes: &'a [u8],
    pos: usize,
    /// Line of the cursor.
    line: usize,
    /// Line of the last token returned (kept at the end of the data).
    token_line: usize,
}

impl<'a> Ascii<'a> {
    pub(crate) fn new(bytes: &'a [u8], pos: usize, line: usize) -> Self {
        Ascii {
            bytes,
            pos,
            line,
            token_line: line,
        }
    }

    fn skip_space(&mut self) {
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'\n' {
                self.line += 1;
            } else if !is_space(b) {
                break;
            }
            self.pos += 1;
        }
    }

    #[inline]
    fn token(&mut self) -> Result<&'a [u8], Fail> {
        self.skip_space();
        let start = self.pos;
        while self
            .bytes
            .get(self.pos)
            .is_some_and(|&b| b != b'\n' && !is_space(b))
        {
            self.pos += 1;
        }
        if start == self.pos {
            return Err(Fail::End);
        }
        self.token_line = self.line;
        Ok(&self.bytes[start..self.pos])
    }
}

impl Source for Ascii<'_> {
    fn value(&mut self, ty: Scalar) -> Result<f64, Fail> {
        if ty.is_integer() {
            return self.integer(ty).map(|v| v as f64);
        }
        let t = self.token()?;
        let parsed = match ty {
            // Read at the declared precision, so ASCII and binary files agree bit for bit.
            Scalar::F32 => parse_f32(t).map(f64::from),
            _ => parse_f64(t),
        };
        parsed.ok_or_else(|| Fail::Bad(show(t)))
    }

    fn integer(&mut self, _ty: Scalar) -> Result<i64, Fail> {
        let t = self.token()?;
        parse_i64(t).ok_or_else(|| Fail::Bad(show(t)))
    }

    fn skip(&mut self, _ty: Scalar, n: u64) -> Result<(), Fail> {
        if !self.can_hold(n, Scalar::U8) {
            return Err(Fail::End);
        }
        for _ in 0..n {
            self.token()?;
        }
        Ok(())
    }

    fn next_at(&mut self) -> Location {
        self.skip_space();
        Location::Line(self.line)
    }

    fn at(&self) -> Location {
        Location::Line(self.token_line)
    }

    /// Each ASCII value takes at least one character and one separator.
    fn can_hold(&self, n: u64, _ty: Scalar) -> bool {
        n.saturating_mul(2) <= self.remaining() + 1
    }

    fn remaining(&self) -> u64 {
        (self.bytes.len() - self.pos) as u64
    }
}

/// A scalar vertex property other than x, y, z, with its declared type.
pub(crate) struct Column {
    pub(crate) name: String,
    pub(crate) ty: Scalar,
    pub(crate) values: Vec<f64>,
}

/// What the body yields.
#[derive(Default)]
pub(crate) struct Decoded {
    pub(crate) positions: Vec<Vec3>,
    pub(crate) triangles: Vec<[u32; 3]>,
    pub(crate) columns: Vec<Column>,
}

/// Decodes every element of the body in header order.
pub(crate) fn decode<S: Source>(src: &mut S, header: &Header, file: &str) -> Result<Decoded> {
    let vertex_count = header
        .elements
        .iter()
        .find(|e| e.name == "vertex")
        .map_or(0, |e| e.count as usize);
    let mut out = Decoded::default();
    for element in &header.elements {
        let mut cx = Context {
            file,
            element,
            vertex_count,
        };
        match element.name.as_str() {
            "vertex" => cx.vertices(src, &mut out)?,
            "face" | "tristrips" => cx.faces(src, &mut out.triangles)?,
            _ => cx.skip_all(src)?,
        }
    }
    Ok(out)
}

/// Where a vertex property goes.
#[derive(Clone, Copy)]
enum Slot {
    Coord(usize),
    Column(usize),
    Skip,
}

/// One element being decoded, for error messages.
struct Context<'a> {
    file: &'a str,
    element: &'a Element,
    vertex_count: usize,
}

impl Context<'_> {
    fn fail(&self, f: Fail, at: Location, what: impl FnOnce() -> String) -> IoError {
        match f {
            Fail::End => IoError::Truncated {
                file: self.file.to_owned(),
                at,
                message: format!("expected {}", what()),
            },
            Fail::Bad(found) => IoError::Syntax {
                file: self.file.to_owned(),
                at,
                message: format!("expected {}, found {found}", what()),
            },
        }
    }

    /// Reads a list length, checking it is non-negative and fits in the data.
    fn list_len<S: Source>(
        &self,
        src: &mut S,
        count: Scalar,
        item: Scalar,
        index: u64,
        prop: &str,
    ) -> Result<u64> {
        let what = || format!("the length of list {prop} of {} {index}", self.element.name);
        let n = src
            .integer(count)
            .map_err(|f| self.fail(f, src.at(), what))?;
        let n = u64::try_from(n).map_err(|_| IoError::Syntax {
            file: self.file.to_owned(),
            at: src.at(),
            message: format!("{} is negative ({n})", what()),
        })?;
        if !src.can_hold(n, item) {
            return Err(IoError::Truncated {
                file: self.file.to_owned(),
                at: src.at(),
                message: format!(
                    "{} is {n}, more than the remaining {} bytes can hold",
                    what(),
                    src.remaining()
                ),
            });
        }
        Ok(n)
    }

    fn skip_property<S: Source>(
        &self,
        src: &mut S,
        kind: Kind,
        index: u64,
        prop: &str,
    ) -> Result<()> {
        let what = || format!("property {prop} of {} {index}", self.element.name);
        match kind {
            Kind::Scalar(ty) => src.skip(ty, 1).map_err(|f| self.fail(f, src.at(), what)),
            Kind::List { count, item } => {
                let n = self.list_len(src, count, item, index, prop)?;
                src.skip(item, n).map_err(|f| self.fail(f, src.at(), what))
            }
        }
    }

    fn skip_all<S: Source>(&mut self, src: &mut S) -> Result<()> {
        for i in 0..self.element.count {
            for p in &self.element.properties {
                self.skip_property(src, p.kind, i, &p.name)?;
            }
        }
        Ok(())
    }

    fn vertices<S: Source>(&mut self, src: &mut S, out: &mut Decoded) -> Result<()> {
        let count = self.element.count as usize; // bounded by the file size (checked by the caller)
        let slots: Vec<Slot> = self
            .element
            .properties
            .iter()
            .map(|p| match (p.name.as_str(), p.kind) {
                ("x", _) => Slot::Coord(0),
                ("y", _) => Slot::Coord(1),
                ("z", _) => Slot::Coord(2),
                (name, Kind::Scalar(ty)) => {
                    out.columns.push(Column {
                        name: name.to_owned(),
                        ty,
                        values: Vec::with_capacity(count),
                    });
                    Slot::Column(out.columns.len() - 1)
                }
                (_, Kind::List { .. }) => Slot::Skip,
            })
            .collect();
        out.positions.reserve_exact(count);
        let first = self.fast_vertices(src, &slots, out);
        for v in first..count {
            let at = src.next_at();
            let mut xyz = [0.0f64; 3];
            for (p, &slot) in self.element.properties.iter().zip(&slots) {
                let what = || format!("property {} of vertex {v}", p.name);
                match (p.kind, slot) {
                    (Kind::Scalar(ty), Slot::Coord(k)) => {
                        xyz[k] = src.value(ty).map_err(|f| self.fail(f, src.at(), what))?
                    }
                    (Kind::Scalar(ty), Slot::Column(k)) => {
                        let value = src.value(ty).map_err(|f| self.fail(f, src.at(), what))?;
                        out.columns[k].values.push(value);
                    }
                    (kind, _) => self.skip_property(src, kind, v as u64, &p.name)?,
                }
            }
            if let Some(&value) = xyz.iter().find(|c| !c.is_finite()) {
                return Err(IoError::NonFiniteCoordinate {
                    file: self.file.to_owned(),
                    at,
                    vertex: v,
                    value,
                });
            }
            out.positions.push(Vec3::new(xyz[0], xyz[1], xyz[2]));
        }
        Ok(())
    }

    /// Binary fast path for vertex rows without lists: decodes rows at fixed
    /// offsets while their coordinates are finite. Returns the number of rows
    /// consumed; the generic loop takes over from there (and reports the error
    /// at the first bad row).
    fn fast_vertices<S: Source>(&self, src: &mut S, slots: &[Slot], out: &mut Decoded) -> usize {
        let mut layout = Vec::with_capacity(slots.len());
        let mut offset = 0;
        for (p, &slot) in self.element.properties.iter().zip(slots) {
            let Kind::Scalar(ty) = p.kind else { return 0 };
            layout.push((offset, ty, slot));
            offset += ty.size();
        }
        let stride = offset;
        let count = self.element.count as usize;
        let Some(block) = src.rest().and_then(|r| r.get(..stride * count)) else {
            return 0;
        };
        let big = S::BIG_ENDIAN;
        let mut done = 0;
        for row in block.chunks_exact(stride) {
            let mut xyz = [0.0f64; 3];
            for &(off, ty, slot) in &layout {
                if let Slot::Coord(k) = slot {
                    xyz[k] = value_at(&row[off..], ty, big);
                }
            }
            if !xyz.iter().all(|c| c.is_finite()) {
                break;
            }
            for &(off, ty, slot) in &layout {
                if let Slot::Column(k) = slot {
                    out.columns[k].values.push(value_at(&row[off..], ty, big));
                }
            }
            out.positions.push(Vec3::new(xyz[0], xyz[1], xyz[2]));
            done += 1;
        }
        src.advance(done * stride);
        done
    }

    /// Binary fast path for faces whose only property is the index list:
    /// decodes faces while they are complete, have at least 3 corners and
    /// in-range indices. Returns the number consumed; the generic loop takes
    /// over from there (and reports the error at the first bad face).
    fn fast_faces<S: Source>(
        &self,
        src: &mut S,
        count_ty: Scalar,
        item: Scalar,
        triangles: &mut Vec<[u32; 3]>,
    ) -> u64 {
        let Some(rest) = src.rest() else { return 0 };
        let (big, cs, is) = (S::BIG_ENDIAN, count_ty.size(), item.size());
        let vertex_count = self.vertex_count as i64;
        let index = |b: &[u8]| {
            Some(integer_at(b, item, big))
                .filter(|i| (0..vertex_count).contains(i))
                .map(|i| i as u32)
        };
        let mut pos = 0usize;
        let mut done = 0u64;
        let mut corners: Vec<u32> = Vec::new();
        'faces: while done < self.element.count {
            let Some(head) = rest.get(pos..pos + cs) else {
                break;
            };
            let n = integer_at(head, count_ty, big);
            if n < 3 {
                break;
            }
            let n = n as usize;
            let Some(end) = n.checked_mul(is).and_then(|len| len.checked_add(pos + cs)) else {
                break;
            };
            let Some(body) = rest.get(pos + cs..end) else {
                break;
            };
            if n == 3 {
                let (Some(a), Some(b), Some(c)) =
                    (index(body), index(&body[is..]), index(&body[2 * is..]))
                else {
                    break;
                };
                triangles.push([a, b, c]);
            } else {
                corners.clear();
                for k in 0..n {
                    let Some(i) = index(&body[k * is..]) else {
                        break 'faces;
                    };
                    corners.push(i);
                }
                for i in 1..n - 1 {
                    triangles.push([corners[0], corners[i], corners[i + 1]]);
                }
            }
            pos = end;
            done += 1;
        }
        src.advance(pos);
        done
    }

    /// Faces (fan-triangulated polygons) or triangle strips.
    fn faces<S: Source>(&mut self, src: &mut S, triangles: &mut Vec<[u32; 3]>) -> Result<()> {
        let strips = self.element.name == "tristrips";
        let element_word: &'static str = if strips { "tristrip" } else { "face" };
        let list = index_list(self.element).unwrap_or(usize::MAX); // the header check guarantees it
        // A capacity hint bounded by the bytes left (a triangle takes >= 4 bytes).
        triangles.reserve(self.element.count.min(src.remaining() / 4) as usize);
        let mut corners: Vec<u32> = Vec::new();
        let first = match (strips, self.element.properties.as_slice()) {
            (false, [only]) => match only.kind {
                Kind::List { count, item } => self.fast_faces(src, count, item, triangles),
                Kind::Scalar(_) => 0,
            },
            _ => 0,
        };
        for f in first..self.element.count {
            let at = src.next_at();
            for (pi, p) in self.element.properties.iter().enumerate() {
                let Kind::List { count, item } = p.kind else {
                    self.skip_property(src, p.kind, f, &p.name)?;
                    continue;
                };
                if pi != list {
                    self.skip_property(src, p.kind, f, &p.name)?;
                    continue;
                }
                let n = self.list_len(src, count, item, f, &p.name)?;
                corners.clear();
                corners.reserve(n as usize);
                for k in 0..n {
                    let what = || format!("entry {k} of {element_word} {f}");
                    let index_at = src.next_at();
                    let index = src
                        .integer(item)
                        .map_err(|e| self.fail(e, src.at(), what))?;
                    let separator = strips
                        && (index == -1 || (item == Scalar::U32 && index == i64::from(u32::MAX)));
                    if separator {
                        corners.push(u32::MAX);
                    } else if index < 0 || index >= self.vertex_count as i64 {
                        return Err(IoError::IndexOutOfRange {
                            file: self.file.to_owned(),
                            at: index_at,
                            element: element_word,
                            element_index: f as usize,
                            index,
                            vertex_count: self.vertex_count,
                            one_based: false,
                        });
                    } else {
                        corners.push(index as u32);
                    }
                }
            }
            if strips {
                decode_strips(&corners, triangles);
            } else {
                if corners.len() < 3 {
                    return Err(IoError::TooFewCorners {
                        file: self.file.to_owned(),
                        at,
                        face: f as usize,
                        corners: corners.len(),
                    });
                }
                for i in 1..corners.len() - 1 {
                    triangles.push([corners[0], corners[i], corners[i + 1]]);
                }
            }
        }
        Ok(())
    }
}

/// Decodes triangle strips separated by `u32::MAX` (the file's -1).
///
/// Triangle `k` of a strip `s` is `(s[k], s[k+1], s[k+2])` for even `k` and
/// `(s[k+1], s[k], s[k+2])` for odd `k`, so all triangles share the first
/// one's orientation; parity restarts with each strip. Triangles with a repeated
/// vertex (the stitching between strips) are dropped but still count for parity.
pub(crate) fn decode_strips(entries: &[u32], triangles: &mut Vec<[u32; 3]>) {
    for strip in entries.split(|&e| e == u32::MAX) {
        for (k, w) in strip.windows(3).enumerate() {
            let t = if k % 2 == 0 {
                [w[0], w[1], w[2]]
            } else {
                [w[1], w[0], w[2]]
            };
            if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
                triangles.push(t);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_alternate_winding_drop_degenerates_and_restart_at_separators() {
        let mut t = Vec::new();
        // 0 1 2 3 4: (0,1,2) (2,1,3) (2,3,4); then a stitch 4 4 5 6 7 with degenerates.
        decode_strips(&[0, 1, 2, 3, 4, u32::MAX, 5, 6, 7, 7, 8], &mut t);
        assert_eq!(t, vec![[0, 1, 2], [2, 1, 3], [2, 3, 4], [5, 6, 7]]);
        let mut t = Vec::new();
        decode_strips(&[0, 1, 2, 2, 3, 4], &mut t);
        // k=0 (0,1,2); k=1 (2,1,2) degenerate; k=2 (2,2,3) degenerate; k=3 (3,2,4).
        assert_eq!(t, vec![[0, 1, 2], [3, 2, 4]]);
    }
}
