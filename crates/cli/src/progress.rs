//! The progress bar of long runs: IMF, sift, extrema counts, sift rate and a
//! rough ETA, on stderr only when it is a terminal and `--quiet` is off.

use std::io::IsTerminal;

use empiq_emd::Progress;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A spinner-style bar fed by the EMD progress callback.
pub struct SiftProgress {
    bar: Option<ProgressBar>,
}

impl SiftProgress {
    /// A bar, or nothing when quiet or stderr is not a terminal.
    pub fn new(quiet: bool) -> Self {
        if quiet || !std::io::stderr().is_terminal() {
            return Self { bar: None };
        }
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr_with_hz(8));
        bar.set_style(
            ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        Self { bar: Some(bar) }
    }

    /// Shows one sift's state.
    ///
    /// ETA: each IMF roughly halves the extrema count, so about
    /// `log2(maxima / 2)` IMFs remain, each taking the sifts per IMF seen so far.
    pub fn update(&self, p: &Progress) {
        let Some(bar) = &self.bar else { return };
        if p.trials_done > 0 {
            let stage = if p.imf == 0 {
                "the noise's own decompositions".to_owned()
            } else {
                format!("IMF {}", p.imf)
            };
            bar.set_message(format!(
                "ensemble, {stage}: {} trials done, {:.1} s",
                p.trials_done, p.elapsed
            ));
            return;
        }
        let remaining_imfs = (p.maxima.max(2) as f64 / 2.0).log2().max(0.0);
        let sifts_per_imf = if p.imf > 1 {
            p.sifts_done as f64 / (p.imf - 1) as f64
        } else {
            p.sift as f64
        };
        let eta = if p.sift_rate > 0.0 {
            format!(
                ", ETA ~{:.0} s",
                remaining_imfs * sifts_per_imf / p.sift_rate
            )
        } else {
            String::new()
        };
        let channel = if p.channel > 0 {
            format!("channel {} ", p.channel + 1)
        } else {
            String::new()
        };
        bar.set_message(format!(
            "{channel}IMF {} sift {}: {} maxima, {} minima, {:.1} sifts/s{eta}",
            p.imf, p.sift, p.maxima, p.minima, p.sift_rate
        ));
        bar.tick();
    }

    /// Shows a phase name (parametrising, writing).
    pub fn phase(&self, message: &str) {
        if let Some(bar) = &self.bar {
            bar.set_message(message.to_owned());
            bar.tick();
        }
    }

    /// Prints a line on stderr above the bar (or plainly, without one).
    pub fn println(&self, line: &str) {
        match &self.bar {
            Some(bar) => bar.suspend(|| eprintln!("{line}")),
            None => eprintln!("{line}"),
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
