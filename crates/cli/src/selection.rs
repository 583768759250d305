//! Which IMFs a command uses, and with what weight: `--imfs`, `--drop`, `--gain`.
//!
//! IMFs are numbered from 1 (finest) to k on the command line, as in the
//! paper's figures. A range is `3..` (3 to k), `..4`, `2..5` or `2-5`
//! (inclusive), or a list `1,3,5`; ranges and numbers may be mixed (`1,4..`).

use crate::failure::Failure;

/// Parses an IMF selection into a mask over `k` IMFs (1-based on the command line).
pub fn parse_selection(text: &str, k: usize) -> Result<Vec<bool>, Failure> {
    let mut mask = vec![false; k];
    let bad = |why: String| Failure::invalid(format!("IMF selection {text:?}: {why}"));
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (lo, hi) = if let Some((a, b)) = part.split_once("..") {
            (a, b)
        } else if let Some((a, b)) = part.split_once('-') {
            (a, b)
        } else {
            (part, part)
        };
        let number = |s: &str, default: usize| -> Result<usize, Failure> {
            if s.trim().is_empty() {
                return Ok(default);
            }
            s.trim()
                .parse::<usize>()
                .map_err(|_| bad(format!("{s:?} is not an IMF number")))
        };
        let (lo, hi) = (number(lo, 1)?, number(hi, k)?);
        if lo == 0 || hi == 0 {
            return Err(bad("IMFs are numbered from 1".into()));
        }
        if lo > hi {
            return Err(bad(format!("the range {lo}..{hi} is empty")));
        }
        if hi > k {
            return Err(bad(format!("there are only {k} IMFs")));
        }
        for slot in &mut mask[lo - 1..hi] {
            *slot = true;
        }
    }
    Ok(mask)
}

/// Parses `K=G,K=G` into per-IMF gains (default 1).
pub fn parse_gains(text: &str, k: usize) -> Result<Vec<f64>, Failure> {
    let mut gains = vec![1.0; k];
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (index, gain) = part.split_once('=').ok_or_else(|| {
            Failure::invalid(format!("--gain {part:?}: expected IMF=GAIN, e.g. 2=1.5"))
        })?;
        let mask = parse_selection(index, k)?;
        let gain: f64 = gain
            .trim()
            .parse()
            .ok()
            .filter(|g: &f64| g.is_finite())
            .ok_or_else(|| {
                Failure::invalid(format!("--gain {part:?}: {gain:?} is not a finite number"))
            })?;
        for (g, on) in gains.iter_mut().zip(mask) {
            if on {
                *g = gain;
            }
        }
    }
    Ok(gains)
}

/// Per-IMF weights from `--imfs` (default all), `--drop` and `--gain`.
pub fn weights(
    imfs: Option<&str>,
    drop: Option<&str>,
    gain: Option<&str>,
    k: usize,
) -> Result<Vec<f64>, Failure> {
    let keep = match imfs {
        Some(text) => parse_selection(text, k)?,
        None => vec![true; k],
    };
    let dropped = match drop {
        Some(text) => parse_selection(text, k)?,
        None => vec![false; k],
    };
    let gains = match gain {
        Some(text) => parse_gains(text, k)?,
        None => vec![1.0; k],
    };
    Ok((0..k)
        .map(|i| {
            if keep[i] && !dropped[i] {
                gains[i]
            } else {
                0.0
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sel(text: &str, k: usize) -> Vec<usize> {
        let mask = parse_selection(text, k).unwrap_or_else(|f| panic!("{}", f.message));
        mask.iter()
            .enumerate()
            .filter(|(_, m)| **m)
            .map(|(i, _)| i + 1)
            .collect()
    }

    #[test]
    fn ranges_lists_and_open_ends() {
        assert_eq!(sel("3..", 5), vec![3, 4, 5]);
        assert_eq!(sel("..2", 5), vec![1, 2]);
        assert_eq!(sel("1-6", 8), vec![1, 2, 3, 4, 5, 6]);
        assert_eq!(sel("1,3,5", 5), vec![1, 3, 5]);
        assert_eq!(sel("1,4..", 5), vec![1, 4, 5]);
    }

    #[test]
    fn bad_selections_say_why() {
        for (text, why) in [
            ("0", "from 1"),
            ("7", "only 5"),
            ("4..2", "empty"),
            ("x", "not an IMF"),
        ] {
            let err = parse_selection(text, 5).expect_err(text);
            assert!(err.message.contains(why), "{text}: {}", err.message);
            assert_eq!(err.code, 2);
        }
    }

    #[test]
    fn weights_combine_selection_drop_and_gain() {
        let w = weights(Some("1..4"), Some("2"), Some("3=2.5,1=0.5"), 5).unwrap();
        assert_eq!(w, vec![0.5, 0.0, 2.5, 1.0, 0.0]);
        assert!(parse_gains("2", 3).is_err());
        assert!(parse_gains("2=nan", 3).is_err());
    }
}
