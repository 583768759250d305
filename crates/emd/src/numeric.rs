//! Small numeric kernels shared by the envelopes and the sifting loop.
//!
//! Two concerns live here because every hot loop needs them: a branch-free `acos`
//! that vectorises (Kriging evaluates it V × n times per envelope), and reductions
//! over vertices whose summation order is fixed by the data size, never by the
//! number of rayon threads, so results are bit-identical serial or parallel (on
//! the chunking of `empiq_mesh::sums`, shared with the parametrisation).

pub(crate) use empiq_mesh::sums::{CHUNK, chunk_partials};

/// Coefficients of the rational minimax approximation in fdlibm's e_asin.c / e_acos.c
/// (Sun Microsystems, 1993): asin(x) = x + x·R(x²), R(z) = z·P(z)/Q(z) on |x| ≤ 0.5.
/// Kept with the published digits.
#[allow(clippy::excessive_precision)]
mod fdlibm {
    pub(super) const P_S0: f64 = 1.666_666_666_666_666_574_15e-01;
    pub(super) const P_S1: f64 = -3.255_658_186_224_009_154_05e-01;
    pub(super) const P_S2: f64 = 2.012_125_321_348_629_258_81e-01;
    pub(super) const P_S3: f64 = -4.005_553_450_067_941_140_27e-02;
    pub(super) const P_S4: f64 = 7.915_349_942_898_145_321_76e-04;
    pub(super) const P_S5: f64 = 3.479_331_075_960_211_675_70e-05;
    pub(super) const Q_S1: f64 = -2.403_394_911_734_414_218_78e+00;
    pub(super) const Q_S2: f64 = 2.020_945_760_233_505_694_71e+00;
    pub(super) const Q_S3: f64 = -6.882_839_716_054_532_930_30e-01;
    pub(super) const Q_S4: f64 = 7.703_815_055_590_193_527_91e-02;
    pub(super) const PIO2_HI: f64 = std::f64::consts::FRAC_PI_2;
    pub(super) const PIO2_LO: f64 = 6.123_233_995_736_766_035_87e-17;
}
use fdlibm::*;

/// `acos` of `x` clamped to [−1, 1], without branches so loops over it vectorise.
///
/// Same reduction as fdlibm: for |x| < 0.5, acos x = π/2 − asin x with the rational
/// R(x²); otherwise acos|x| = 2·asin√((1−|x|)/2) with the same R, reflected for x < 0.
/// Both halves are computed and one is selected. The maximal error against
/// `f64::acos` is a few units in the last place (tested below on a dense grid).
#[inline(always)]
pub fn acos_fast(x: f64) -> f64 {
    let x = x.clamp(-1.0, 1.0);
    let a = x.abs();
    let small = a < 0.5;
    let z = select(small, x * x, (1.0 - a) * 0.5);
    let p = z * (P_S0 + z * (P_S1 + z * (P_S2 + z * (P_S3 + z * (P_S4 + z * P_S5)))));
    let q = 1.0 + z * (Q_S1 + z * (Q_S2 + z * (Q_S3 + z * Q_S4)));
    let r = p / q;
    let near_zero = PIO2_HI - (x - (PIO2_LO - x * r));
    let s = z.sqrt();
    let w = s * r;
    let positive = 2.0 * (s + w);
    let negative = 2.0 * PIO2_HI - 2.0 * (s + (w - PIO2_LO));
    select(small, near_zero, select(x < 0.0, negative, positive))
}

/// `if c { a } else { b }` as bit operations, so that loops stay branch-free and
/// vectorise (a data-dependent branch here mispredicts about half the time).
#[inline(always)]
fn select(c: bool, a: f64, b: f64) -> f64 {
    let mask = (c as u64).wrapping_neg();
    f64::from_bits((a.to_bits() & mask) | (b.to_bits() & !mask))
}

/// Sum of squares, deterministic whatever the thread count.
pub(crate) fn sum_squares(x: &[f64]) -> f64 {
    let mut partials = Vec::new();
    chunk_partials(x.len(), &mut partials, |a, b| {
        x[a..b].iter().map(|v| v * v).sum::<f64>()
    });
    partials.iter().sum()
}

/// Sum of absolute values, deterministic whatever the thread count.
pub(crate) fn sum_abs(x: &[f64]) -> f64 {
    let mut partials = Vec::new();
    chunk_partials(x.len(), &mut partials, |a, b| {
        x[a..b].iter().map(|v| v.abs()).sum::<f64>()
    });
    partials.iter().sum()
}

/// Dot product, deterministic whatever the thread count.
pub(crate) fn dot(x: &[f64], y: &[f64]) -> f64 {
    debug_assert_eq!(x.len(), y.len());
    let mut partials = Vec::new();
    chunk_partials(x.len(), &mut partials, |a, b| {
        x[a..b]
            .iter()
            .zip(&y[a..b])
            .map(|(p, q)| p * q)
            .sum::<f64>()
    });
    partials.iter().sum()
}

/// Root mean square (0 for an empty slice).
pub(crate) fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        0.0
    } else {
        (sum_squares(x) / x.len() as f64).sqrt()
    }
}

/// Largest absolute value (0 for an empty slice).
pub(crate) fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Error-free sum of two floats (Knuth's TwoSum): returns (s, e) with s + e == a + b exactly.
#[inline]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn acos_fast_matches_std_to_a_few_ulps() {
        let n = 2_000_001;
        let mut worst = 0.0_f64;
        for i in 0..=n {
            let x = -1.0 + 2.0 * i as f64 / n as f64;
            let err = (acos_fast(x) - x.acos()).abs();
            worst = worst.max(err / x.acos().max(1e-300).max(f64::EPSILON));
        }
        // Endpoints and the branch point exactly.
        for x in [
            -1.0,
            -0.5,
            -0.0,
            0.0,
            0.5,
            1.0,
            0.4999999999999999,
            -0.5000000000000001,
        ] {
            assert!(
                (acos_fast(x) - f64::acos(x)).abs() <= 4.0 * f64::EPSILON,
                "x = {x}"
            );
        }
        assert!(worst < 8.0 * f64::EPSILON, "relative error {worst}");
        assert_eq!(acos_fast(1.5), 0.0);
        assert_eq!(acos_fast(-1.5), acos_fast(-1.0));
    }

    #[test]
    fn two_sum_is_exact() {
        let (s, e) = two_sum(1.0, 1e-20);
        assert_eq!(s, 1.0);
        assert_eq!(e, 1e-20);
    }

    #[test]
    fn chunked_sums_do_not_depend_on_threads() {
        let x: Vec<f64> = (0..20_000)
            .map(|i| ((i * 7919) % 1000) as f64 * 1e-3 - 0.3)
            .collect();
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let two = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let a = one.install(|| {
            (
                sum_squares(&x),
                dot(&x, &x[..].iter().rev().copied().collect::<Vec<_>>()),
            )
        });
        let b = two.install(|| {
            (
                sum_squares(&x),
                dot(&x, &x[..].iter().rev().copied().collect::<Vec<_>>()),
            )
        });
        assert_eq!(a.0.to_bits(), b.0.to_bits());
        assert_eq!(a.1.to_bits(), b.1.to_bits());
        let naive: f64 = x.iter().map(|v| v * v).sum();
        assert!((a.0 - naive).abs() < 1e-9 * naive);
    }
}
