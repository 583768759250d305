//! The shared fixtures of `empiq-testkit`, plus the band score of a [`Decomposition`].
//! Included by the integration tests, the `band_table` example and the benchmark
//! (`#[path]`), so every measurement uses the same definitions.

#![allow(dead_code, unused_imports)]

use empiq_emd::Decomposition;
pub use empiq_testkit::*;

/// (correlation of IMF 1 with the fine band, RMS(IMF 1) / RMS(fine band)).
pub fn band_score(d: &Decomposition, fine: &[f64]) -> (f64, f64) {
    empiq_testkit::band_score((d.imf_count() > 0).then(|| d.imf(0)), fine)
}
