//! Byte-level helpers shared by the text readers (OBJ, OFF, ASCII PLY, ASCII STL).
//!
//! The readers work on `&[u8]`, not `&str`: a file with a stray non-UTF-8 byte in
//! a comment is still readable, and binary garbage is reported at the line where
//! it starts instead of as one "invalid UTF-8" for the whole file.

/// Iterates over lines with their 1-based numbers. `\n` ends a line and a
/// trailing `\r` is dropped, so both Unix and Windows files work.
pub(crate) struct Lines<'a> {
    rest: &'a [u8],
    line: usize,
}

impl<'a> Lines<'a> {
    pub(crate) fn new(bytes: &'a [u8]) -> Self {
        Lines {
            rest: bytes,
            line: 0,
        }
    }

    /// Number of the line most recently returned (0 before the first).
    pub(crate) fn line_number(&self) -> usize {
        self.line
    }

    /// The bytes not yet returned.
    pub(crate) fn remaining(&self) -> &'a [u8] {
        self.rest
    }
}

impl<'a> Iterator for Lines<'a> {
    type Item = (usize, &'a [u8]);

    fn next(&mut self) -> Option<Self::Item> {
        if self.rest.is_empty() {
            return None;
        }
        let (line, rest) = match self.rest.iter().position(|&b| b == b'\n') {
            Some(i) => (&self.rest[..i], &self.rest[i + 1..]),
            None => (self.rest, &self.rest[self.rest.len()..]),
        };
        self.rest = rest;
        self.line += 1;
        let line = line.strip_suffix(b"\r").unwrap_or(line);
        Some((self.line, line))
    }
}

/// Whitespace between tokens: space, tab, CR, vertical tab, form feed.
#[inline]
pub(crate) fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\x0b' | b'\x0c')
}

/// Splits a line into whitespace-separated tokens.
#[inline]
pub(crate) fn tokens(line: &[u8]) -> impl Iterator<Item = &[u8]> {
    line.split(|&b| is_space(b)).filter(|t| !t.is_empty())
}

/// The part of `line` before `marker` (a comment start), or the whole line.
#[inline]
pub(crate) fn strip_comment(line: &[u8], marker: u8) -> &[u8] {
    match line.iter().position(|&b| b == marker) {
        Some(i) => &line[..i],
        None => line,
    }
}

/// Whether `bytes` holds nothing but whitespace (including newlines).
pub(crate) fn is_blank(bytes: &[u8]) -> bool {
    bytes.iter().all(|&b| is_space(b) || b == b'\n')
}

/// Parses a decimal float as Rust does (shortest round-trip exact; accepts
/// `inf`, `nan`, exponents). Non-finite values are returned, not rejected:
/// callers reject them with the vertex index.
#[inline]
pub(crate) fn parse_f64(token: &[u8]) -> Option<f64> {
    std::str::from_utf8(token).ok()?.parse().ok()
}

/// Parses a decimal float correctly rounded to f32 (for PLY `float` values).
#[inline]
pub(crate) fn parse_f32(token: &[u8]) -> Option<f32> {
    std::str::from_utf8(token).ok()?.parse().ok()
}

/// Parses a decimal integer (optional sign); `None` on anything else or overflow.
/// Hand-written because face indices are most of an OBJ file's tokens and this
/// skips the UTF-8 pass of `str::parse`.
#[inline]
pub(crate) fn parse_i64(token: &[u8]) -> Option<i64> {
    let (negative, digits) = match token.split_first()? {
        (b'-', rest) => (true, rest),
        (b'+', rest) => (false, rest),
        _ => (false, token),
    };
    if digits.is_empty() {
        return None;
    }
    // Accumulate negatively so that i64::MIN parses too.
    let mut value: i64 = 0;
    for &b in digits {
        let digit = b.wrapping_sub(b'0');
        if digit > 9 {
            return None;
        }
        value = value.checked_mul(10)?.checked_sub(i64::from(digit))?;
    }
    if negative {
        Some(value)
    } else {
        value.checked_neg()
    }
}

/// A token for an error message: lossy UTF-8, at most 40 characters, with
/// control characters escaped so binary garbage prints as readable text.
pub(crate) fn show(token: &[u8]) -> String {
    let text = String::from_utf8_lossy(&token[..token.len().min(40)]);
    let mut out: String = text.chars().flat_map(char::escape_debug).collect();
    if token.len() > 40 {
        out.push('…');
    }
    format!("\"{out}\"")
}

/// Whether a statement keyword looks like text (printable ASCII), as opposed to
/// binary data that happens to sit in a text file.
pub(crate) fn is_printable_word(word: &[u8]) -> bool {
    word.iter().all(|b| b.is_ascii_graphic())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_handle_crlf_and_missing_final_newline() {
        let v: Vec<_> = Lines::new(b"a b\r\n\nc").collect();
        assert_eq!(v, vec![(1, &b"a b"[..]), (2, &b""[..]), (3, &b"c"[..])]);
    }

    #[test]
    fn tokens_skip_runs_of_whitespace() {
        let v: Vec<_> = tokens(b"  v\t1.5  -2 \x0b3 ").collect();
        assert_eq!(v, vec![&b"v"[..], b"1.5", b"-2", b"3"]);
    }

    #[test]
    fn numbers_parse_exactly() {
        assert_eq!(parse_f64(b"0.1"), Some(0.1));
        assert_eq!(parse_f64(b"-1e-300"), Some(-1e-300));
        assert!(parse_f64(b"nan").unwrap().is_nan());
        assert_eq!(parse_f64(b"1.0.0"), None);
        assert_eq!(parse_i64(b"-12"), Some(-12));
        assert_eq!(parse_i64(b"+7"), Some(7));
        assert_eq!(parse_i64(b"1.5"), None);
        assert_eq!(parse_i64(b"-"), None);
        assert_eq!(parse_i64(b""), None);
        assert_eq!(parse_i64(b"12a"), None);
        assert_eq!(parse_i64(b"9223372036854775807"), Some(i64::MAX));
        assert_eq!(parse_i64(b"-9223372036854775808"), Some(i64::MIN));
        assert_eq!(parse_i64(b"9223372036854775808"), None);
    }

    #[test]
    fn show_escapes_binary() {
        assert_eq!(show(b"a\0b"), "\"a\\0b\"");
        assert!(show(&[b'x'; 100]).ends_with("…\""));
    }
}
