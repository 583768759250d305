//! Plain-text tables for the reports.
//!
//! Both verify and bench print a table on stdout and bench also writes one into
//! `docs/PERFORMANCE.md` (see `bench::record`); one small formatter keeps the
//! terminal layout consistent.

/// Rows of cells under a header.
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
    right_aligned: Vec<bool>,
}

impl Table {
    /// A table with these column titles; columns whose title starts with `>`
    /// are right-aligned in text output (the `>` is not shown).
    pub fn new(header: &[&str]) -> Self {
        Self {
            right_aligned: header.iter().map(|h| h.starts_with('>')).collect(),
            header: header
                .iter()
                .map(|h| h.trim_start_matches('>').to_owned())
                .collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row (missing cells are blank, extra cells are dropped).
    pub fn push(&mut self, cells: Vec<String>) {
        let mut cells = cells;
        cells.resize(self.header.len(), String::new());
        self.rows.push(cells);
    }

    /// Aligned columns separated by two spaces.
    pub fn to_text(&self) -> String {
        let width = |c: usize| {
            self.rows
                .iter()
                .map(|r| r[c].chars().count())
                .chain([self.header[c].chars().count()])
                .max()
                .unwrap_or(0)
        };
        let widths: Vec<usize> = (0..self.header.len()).map(width).collect();
        let line = |cells: &[String]| {
            let parts: Vec<String> = cells
                .iter()
                .enumerate()
                .map(|(c, cell)| {
                    if self.right_aligned[c] {
                        format!("{cell:>w$}", w = widths[c])
                    } else {
                        format!("{cell:<w$}", w = widths[c])
                    }
                })
                .collect();
            parts.join("  ").trim_end().to_owned()
        };
        let mut out = line(&self.header);
        out.push('\n');
        let rule: Vec<String> = widths.iter().map(|&w| "-".repeat(w)).collect();
        out.push_str(&rule.join("  "));
        out.push('\n');
        for row in &self.rows {
            out.push_str(&line(row));
            out.push('\n');
        }
        out
    }
}

/// A number with three significant digits, in plain or scientific notation.
pub fn sig3(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_owned();
    }
    let magnitude = x.abs().log10().floor() as i32;
    if (-3..3).contains(&magnitude) {
        let decimals = (2 - magnitude).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.2e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_layout_aligns_columns() {
        let mut t = Table::new(&["mesh", ">V"]);
        t.push(vec!["a|b".into(), "5".into()]);
        t.push(vec!["long name".into(), "12345".into()]);
        assert_eq!(
            t.to_text(),
            "mesh           V\n---------  -----\na|b            5\nlong name  12345\n"
        );
    }

    #[test]
    fn three_significant_digits() {
        assert_eq!(sig3(0.0), "0");
        assert_eq!(sig3(0.123456), "0.123");
        assert_eq!(sig3(12.345), "12.3");
        assert_eq!(sig3(1234.5), "1.23e3");
        assert_eq!(sig3(3.2e-14), "3.20e-14");
        assert_eq!(sig3(-0.00456), "-0.00456");
    }
}
