//! Short number labels for colour bars.
//!
//! IMF amplitudes span many decades (1e-6 to 10 in mesh units), and a colour bar
//! label has room for about seven characters, so numbers are written with three
//! significant digits, as plain decimals when that is short and in `e`
//! notation otherwise. The rules are fixed and locale-free so figures are
//! reproducible.

/// `value` with three significant digits, trailing zeros dropped.
///
/// Plain decimal when the decimal exponent is between -2 and 2 (`0.0123`,
/// `4.1`, `512`), otherwise `e` notation without a `+` (`1.2e-3`, `4.56e4`).
/// Zero (of either sign) is `0`; non-finite values are `NaN`, `inf`, `-inf`.
pub fn format_compact(value: f64) -> String {
    if value == 0.0 {
        return "0".to_owned();
    }
    if !value.is_finite() {
        return format!("{value}");
    }
    let sign = if value < 0.0 { "-" } else { "" };
    // Rust's `{:e}` rounds correctly, including carries such as 9.996 -> 1.00e1.
    let scientific = format!("{:.2e}", value.abs());
    let (mantissa, exponent) = scientific
        .split_once('e')
        .unwrap_or((scientific.as_str(), "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let body = if (-2..=2).contains(&exponent) {
        plain_decimal(&digits, exponent)
    } else {
        format!("{}e{exponent}", trim_fraction(mantissa))
    };
    format!("{sign}{body}")
}

/// Digits `d0 d1 d2` meaning `d0.d1d2 x 10^exponent`, written without exponent.
fn plain_decimal(digits: &str, exponent: i32) -> String {
    let text = if exponent >= 0 {
        let split = exponent as usize + 1;
        let mut integer = digits
            .get(..split.min(digits.len()))
            .unwrap_or("")
            .to_owned();
        while integer.len() < split {
            integer.push('0');
        }
        format!("{integer}.{}", digits.get(split..).unwrap_or(""))
    } else {
        let zeros = "0".repeat((-exponent - 1) as usize);
        format!("0.{zeros}{digits}")
    };
    trim_fraction(&text).to_owned()
}

/// `text` without trailing fractional zeros and without a bare trailing point.
fn trim_fraction(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::format_compact;

    #[test]
    fn formats_across_decades() {
        let cases = [
            (0.0, "0"),
            (-0.0, "0"),
            (1.0, "1"),
            (-1.0, "-1"),
            (0.5, "0.5"),
            (4.1, "4.1"),
            (12.5, "12.5"),
            (512.0, "512"),
            (999.4, "999"),
            (999.6, "1e3"),
            (1000.0, "1e3"),
            (45_600.0, "4.56e4"),
            (0.0123, "0.0123"),
            (0.01, "0.01"),
            (0.00999, "9.99e-3"),
            (0.0012, "1.2e-3"),
            (-0.001234, "-1.23e-3"),
            (9.996, "10"),
            (1e-300, "1e-300"),
            (123_456_789.0, "1.23e8"),
        ];
        for (value, expected) in cases {
            assert_eq!(format_compact(value), expected, "{value}");
        }
    }

    #[test]
    fn non_finite_values_are_named() {
        assert_eq!(format_compact(f64::NAN), "NaN");
        assert_eq!(format_compact(f64::INFINITY), "inf");
        assert_eq!(format_compact(f64::NEG_INFINITY), "-inf");
    }
}
