//! Which IMFs a command uses, and with what weight: `--imfs`, `--drop`, `--gain`.
//!
//! IMFs are numbered from 1 (finest) to k on the command line, as in the
//! paper's figures. A term is a single number `5`, or a range: `3..` (3 to
//! k), `..4`, `2..5` or `2-5` (inclusive); terms are joined by commas
//! (`1,3,5`, `1,4..`).
//!
//! A file may have fewer IMFs than a selection names (every channel has its
//! own k), so a selection is read against the k of the channel it is applied to:
//!
//! - a single number beyond k is an error that says how many IMFs there are
//!   (`--imfs 5`, `--drop 5`, `--gain 5=2` on a 3-IMF file);
//! - a range whose upper end is beyond k is clamped to k (`1-6` on a 3-IMF
//!   file is `1-3`), with a note;
//! - a range that starts beyond k selects nothing (`3..` on a 2-IMF file),
//!   with a note;
//! - 0, a word, or a range written backwards (`4..2`) is an error whatever k is.
//!
//! Notes are returned to the caller: the command line prints them on stderr
//! (not with `-q`) and puts them in its `--json` output where it has one; the
//! Python package turns them into warnings.

/// A selection that cannot be read whatever the file (0, a word, a backwards
/// range) or that names an IMF the file does not have; the message quotes the
/// option as written.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct SelectionError(pub String);

/// How many IMFs a selection is read against, and whose they are.
#[derive(Clone, Debug)]
pub struct Count {
    /// k, the number of IMFs.
    pub k: usize,
    /// "the file", or "channel x" in a file with several channels.
    pub owner: String,
}

impl Count {
    /// The IMF count of a file's only channel.
    pub fn of_file(k: usize) -> Self {
        Self {
            k,
            owner: "the file".to_owned(),
        }
    }

    /// The IMF count of channel `index` of `file`, named when there are several channels.
    pub fn of_channel(file: &empiq_emq::EmqFile, index: usize) -> Self {
        let channel = &file.channels[index];
        if file.channels.len() == 1 {
            Self::of_file(channel.imf_count())
        } else {
            Self {
                k: channel.imf_count(),
                owner: format!("channel {}", channel.name),
            }
        }
    }

    /// "the file has 3 IMFs (1 to 3)", "channel y has 1 IMF", "the file has no IMFs (only a residual)".
    pub fn has(&self) -> String {
        match self.k {
            0 => format!("{} has no IMFs (only a residual)", self.owner),
            1 => format!("{} has 1 IMF", self.owner),
            k => format!("{} has {k} IMFs (1 to {k})", self.owner),
        }
    }
}

/// A parsed selection: a mask over the k IMFs, and the notes on how it was read.
#[derive(Clone, Debug, PartialEq)]
pub struct Selection {
    /// `mask[i]`: IMF i + 1 is selected.
    pub mask: Vec<bool>,
    /// What was clamped or left empty, one sentence each.
    pub notes: Vec<String>,
}

impl Selection {
    /// The finest `up_to` IMFs that exist (all of them if there are fewer).
    pub fn finest(up_to: usize, k: usize) -> Self {
        Self {
            mask: (0..k).map(|i| i < up_to).collect(),
            notes: Vec::new(),
        }
    }

    /// Whether no IMF is selected.
    pub fn is_empty(&self) -> bool {
        !self.mask.contains(&true)
    }

    /// The selected IMFs, 1-based.
    pub fn numbers(&self) -> Vec<usize> {
        numbers(&self.mask)
    }
}

/// The 1-based numbers of the set entries of a mask.
pub fn numbers(mask: &[bool]) -> Vec<usize> {
    mask.iter()
        .enumerate()
        .filter(|(_, on)| **on)
        .map(|(i, _)| i + 1)
        .collect()
}

/// A list of 1-based IMF numbers in the command line's syntax: `1-3`, `1,4-5`, `2`, `none`.
pub fn describe(numbers: &[usize]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < numbers.len() {
        let start = numbers[i];
        let mut end = start;
        while i + 1 < numbers.len() && numbers[i + 1] == end + 1 {
            end += 1;
            i += 1;
        }
        parts.push(if end == start {
            start.to_string()
        } else {
            format!("{start}-{end}")
        });
        i += 1;
    }
    if parts.is_empty() {
        "none".to_owned()
    } else {
        parts.join(",")
    }
}

/// Parses the selection `text`, given to `option` (for messages), over the IMFs of `count`.
pub fn parse_selection(
    option: &str,
    text: &str,
    count: &Count,
) -> Result<Selection, SelectionError> {
    parse_labelled(&format!("{option} {text}"), text, count)
}

/// [`parse_selection`] with the messages prefixed by `label` (the option as written).
fn parse_labelled(label: &str, text: &str, count: &Count) -> Result<Selection, SelectionError> {
    let k = count.k;
    let mut mask = vec![false; k];
    let mut notes = Vec::new();
    let bad = |why: String| SelectionError(format!("{label}: {why}"));
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let range = part
            .split_once("..")
            .or_else(|| part.split_once('-'))
            .map(|(a, b)| (a.trim(), b.trim()));
        let number = |s: &str| -> Result<usize, SelectionError> {
            match s.parse::<usize>() {
                Ok(0) => Err(bad("IMFs are numbered from 1".into())),
                Ok(n) => Ok(n),
                Err(_) => Err(bad(format!("{s:?} is not an IMF number"))),
            }
        };
        let (lo, hi) = match range {
            None => {
                let n = number(part)?;
                if n > k {
                    return Err(bad(format!("there is no IMF {n}: {}", count.has())));
                }
                (n, n)
            }
            Some((a, b)) => {
                let lo = if a.is_empty() { 1 } else { number(a)? };
                let hi = if b.is_empty() { None } else { Some(number(b)?) };
                if let Some(hi) = hi
                    && lo > hi
                {
                    return Err(bad(format!(
                        "the range {part} is empty (its start is after its end)"
                    )));
                }
                // A note quotes its own term, not the whole text, so that a
                // long list of clamped ranges cannot cost memory quadratic in
                // its length (a finding of the `parsers` fuzz target).
                let option = label.split(' ').next().unwrap_or(label);
                if lo > k {
                    notes.push(format!(
                        "{option} {part}: {}, so {part} selects none",
                        count.has()
                    ));
                    continue;
                }
                let hi = match hi {
                    Some(hi) if hi > k => {
                        let kept: Vec<usize> = (lo..=k).collect();
                        notes.push(format!(
                            "{option} {part}: {}, so {part} means {}",
                            count.has(),
                            describe(&kept)
                        ));
                        k
                    }
                    Some(hi) => hi,
                    None => k,
                };
                (lo, hi)
            }
        };
        for slot in &mut mask[lo - 1..hi] {
            *slot = true;
        }
    }
    Ok(Selection { mask, notes })
}

/// Parses `K=G,K=G` into per-IMF gains (default 1), with the notes of its selections.
pub fn parse_gains(text: &str, count: &Count) -> Result<(Vec<f64>, Vec<String>), SelectionError> {
    let mut gains = vec![1.0; count.k];
    let mut notes = Vec::new();
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (index, gain) = part.split_once('=').ok_or_else(|| {
            SelectionError(format!("--gain {part}: expected IMF=GAIN, e.g. 2=1.5"))
        })?;
        let selection = parse_labelled(&format!("--gain {part}"), index, count)?;
        let gain: f64 = gain
            .trim()
            .parse()
            .ok()
            .filter(|g: &f64| g.is_finite())
            .ok_or_else(|| {
                SelectionError(format!("--gain {part}: {gain:?} is not a finite number"))
            })?;
        for (g, on) in gains.iter_mut().zip(selection.mask) {
            if on {
                *g = gain;
            }
        }
        notes.extend(selection.notes);
    }
    Ok((gains, notes))
}

/// Per-IMF weights from `--imfs`, `--drop` and `--gain`, and the notes on reading them.
#[derive(Clone, Debug, PartialEq)]
pub struct Weights {
    /// One gain per IMF; 0 for an IMF left out.
    pub gains: Vec<f64>,
    /// Clamped or empty ranges, and a note when `--imfs`/`--drop` leave no IMF.
    pub notes: Vec<String>,
}

/// Per-IMF weights from `--imfs` (default all), `--drop` and `--gain`;
/// `residual` (whether it is added) only words the note on an empty selection.
pub fn weights(
    imfs: Option<&str>,
    drop: Option<&str>,
    gain: Option<&str>,
    residual: bool,
    count: &Count,
) -> Result<Weights, SelectionError> {
    let k = count.k;
    let mut notes = Vec::new();
    let keep = match imfs {
        Some(text) => {
            let s = parse_selection("--imfs", text, count)?;
            notes.extend(s.notes);
            s.mask
        }
        None => vec![true; k],
    };
    let dropped = match drop {
        Some(text) => {
            let s = parse_selection("--drop", text, count)?;
            notes.extend(s.notes);
            s.mask
        }
        None => vec![false; k],
    };
    let gains = match gain {
        Some(text) => {
            let (g, n) = parse_gains(text, count)?;
            notes.extend(n);
            g
        }
        None => vec![1.0; k],
    };
    let kept: Vec<bool> = (0..k).map(|i| keep[i] && !dropped[i]).collect();
    if (imfs.is_some() || drop.is_some()) && !kept.contains(&true) {
        notes.push(if residual {
            format!("no IMF of {} is selected: the residual alone", count.owner)
        } else {
            format!(
                "no IMF of {} is selected and the residual is off: every value is 0",
                count.owner
            )
        });
    }
    Ok(Weights {
        gains: (0..k)
            .map(|i| if kept[i] { gains[i] } else { 0.0 })
            .collect(),
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sel(text: &str, k: usize) -> Vec<usize> {
        parse_selection("--imfs", text, &Count::of_file(k))
            .unwrap_or_else(|f| panic!("{}", f.0))
            .numbers()
    }

    fn notes(text: &str, k: usize) -> Vec<String> {
        parse_selection("--imfs", text, &Count::of_file(k))
            .unwrap_or_else(|f| panic!("{}", f.0))
            .notes
    }

    #[test]
    fn ranges_lists_and_open_ends() {
        assert_eq!(sel("3..", 5), vec![3, 4, 5]);
        assert_eq!(sel("..2", 5), vec![1, 2]);
        assert_eq!(sel("1-6", 8), vec![1, 2, 3, 4, 5, 6]);
        assert_eq!(sel("1,3,5", 5), vec![1, 3, 5]);
        assert_eq!(sel("1,4..", 5), vec![1, 4, 5]);
        assert_eq!(sel("2..5", 5), vec![2, 3, 4, 5]);
        for text in ["3..", "..2", "1-6", "1,3,5", "2..5"] {
            assert!(notes(text, 8).is_empty(), "{text}");
        }
    }

    #[test]
    fn a_range_past_the_last_imf_is_clamped_with_a_note() {
        assert_eq!(sel("1-6", 3), vec![1, 2, 3]);
        assert_eq!(sel("..4", 2), vec![1, 2]);
        assert_eq!(sel("2..9,1", 3), vec![1, 2, 3]);
        let n = notes("1-6", 3);
        assert_eq!(n.len(), 1, "{n:?}");
        assert!(
            n[0].contains("has 3 IMFs") && n[0].contains("1-6 means 1-3"),
            "{n:?}"
        );
        // An open upper end is k itself: nothing to clamp, nothing to say.
        assert!(notes("2..", 3).is_empty());
    }

    #[test]
    fn a_range_starting_past_the_last_imf_selects_none_with_a_note() {
        assert_eq!(sel("3..", 2), Vec::<usize>::new());
        assert_eq!(sel("4-6", 3), Vec::<usize>::new());
        assert_eq!(sel("1..", 0), Vec::<usize>::new());
        assert_eq!(sel("1,5..", 3), vec![1]);
        let n = notes("3..", 2);
        assert!(
            n[0].contains("has 2 IMFs") && n[0].contains("selects none"),
            "{n:?}"
        );
        assert!(notes("1-6", 0)[0].contains("no IMFs"));
    }

    #[test]
    fn a_single_number_past_the_last_imf_is_an_error_naming_the_count() {
        for (text, k, why) in [
            ("5", 3, "there is no IMF 5: the file has 3 IMFs (1 to 3)"),
            ("1,4", 3, "there is no IMF 4"),
            ("1", 0, "no IMFs (only a residual)"),
            ("2", 1, "has 1 IMF"),
        ] {
            let err = parse_selection("--imfs", text, &Count::of_file(k)).expect_err(text);
            assert!(err.0.contains(why), "{text}: {}", err.0);
            assert!(err.0.starts_with(&format!("--imfs {text}:")), "{}", err.0);
        }
        assert_eq!(sel("3", 3), vec![3]);
    }

    #[test]
    fn bad_selections_say_why_whatever_the_count() {
        for k in [0, 5, 10] {
            for (text, why) in [
                ("0", "from 1"),
                ("0..3", "from 1"),
                ("4..2", "empty"),
                ("7-6", "empty"),
                ("x", "not an IMF"),
                ("2..y", "not an IMF"),
            ] {
                let err = parse_selection("--imfs", text, &Count::of_file(k)).expect_err(text);
                assert!(err.0.contains(why), "{text}: {}", err.0);
            }
        }
    }

    #[test]
    fn a_channel_is_named_in_notes_and_errors() {
        let count = Count {
            k: 2,
            owner: "channel y".into(),
        };
        let s = parse_selection("--imfs", "1-6", &count).unwrap();
        assert!(s.notes[0].contains("channel y has 2 IMFs"), "{:?}", s.notes);
        let err = parse_selection("--drop", "3", &count).unwrap_err();
        assert!(err.0.contains("channel y has 2 IMFs"), "{}", err.0);
    }

    #[test]
    fn weights_combine_selection_drop_and_gain() {
        let five = Count::of_file(5);
        let w = weights(Some("1..4"), Some("2"), Some("3=2.5,1=0.5"), true, &five).unwrap();
        assert_eq!(w.gains, vec![0.5, 0.0, 2.5, 1.0, 0.0]);
        assert!(w.notes.is_empty());
        assert!(parse_gains("2", &five).is_err());
        assert!(parse_gains("2=nan", &five).is_err());
        let w = weights(None, None, Some("2..=3"), true, &Count::of_file(3)).unwrap();
        assert_eq!(w.gains, vec![1.0, 3.0, 3.0]);
    }

    #[test]
    fn a_gain_for_a_missing_imf_is_an_error_and_a_long_range_is_clamped() {
        let three = Count::of_file(3);
        let err = weights(None, None, Some("5=2"), true, &three).unwrap_err();
        assert!(
            err.0.contains("--gain 5=2") && err.0.contains("has 3 IMFs"),
            "{}",
            err.0
        );
        let w = weights(None, None, Some("2-9=2"), true, &three).unwrap();
        assert_eq!(w.gains, vec![1.0, 2.0, 2.0]);
        assert_eq!(w.notes.len(), 1, "{:?}", w.notes);
    }

    #[test]
    fn an_empty_selection_leaves_the_residual_with_a_note() {
        let two = Count::of_file(2);
        let w = weights(Some("3.."), None, None, true, &two).unwrap();
        assert_eq!(w.gains, vec![0.0, 0.0]);
        assert_eq!(w.notes.len(), 2, "{:?}", w.notes);
        assert!(w.notes[1].contains("residual alone"), "{:?}", w.notes);
        let w = weights(None, Some("1-2"), None, true, &two).unwrap();
        assert!(w.notes[0].contains("residual alone"), "{:?}", w.notes);
        let w = weights(None, Some("1-2"), None, false, &two).unwrap();
        assert!(w.notes[0].contains("every value is 0"), "{:?}", w.notes);
        // No options on a file with no IMFs: the residual is the whole signal, nothing to say.
        let w = weights(None, None, None, true, &Count::of_file(0)).unwrap();
        assert!(w.gains.is_empty() && w.notes.is_empty());
    }

    #[test]
    fn descriptions_use_the_command_line_syntax() {
        assert_eq!(describe(&[1, 2, 3]), "1-3");
        assert_eq!(describe(&[1, 3, 4, 5, 7]), "1,3-5,7");
        assert_eq!(describe(&[2]), "2");
        assert_eq!(describe(&[]), "none");
        assert_eq!(Selection::finest(6, 3).numbers(), vec![1, 2, 3]);
        assert_eq!(Selection::finest(6, 8).numbers(), vec![1, 2, 3, 4, 5, 6]);
        assert!(Selection::finest(6, 0).is_empty());
    }

    /// Found by the `parsers` fuzz target: 2 KB of clamped ranges made 1.2 MB
    /// of notes, each quoting the whole text. Each note now quotes its term.
    #[test]
    fn a_long_list_of_clamped_ranges_keeps_its_notes_short() {
        let text = "1-531,".repeat(400);
        let s = parse_selection("--imfs", &text, &Count::of_file(13)).unwrap();
        assert_eq!(s.notes.len(), 400);
        let total: usize = s.notes.iter().map(String::len).sum();
        assert!(
            total < 40 * text.len(),
            "{total} bytes of notes for {} of text",
            text.len()
        );
        assert!(s.notes[0].starts_with("--imfs 1-531: "), "{}", s.notes[0]);
    }
}
