//! Deterministic parallel sums.
//!
//! Why: floating-point addition is not associative, so a rayon `sum()` could
//! give different bits with different thread counts. These helpers split the
//! input into fixed-size chunks, sum each chunk serially, then add the chunk
//! sums in order: the result depends only on the input.

use empiq_mesh::Vec3;
use rayon::prelude::*;

/// Elements per chunk (fixed, independent of the thread count).
const CHUNK: usize = 4096;

/// `Σ f(x)` over `items` in a thread-count-independent order.
pub(crate) fn chunked_sum<T: Sync>(items: &[T], f: impl Fn(&T) -> f64 + Sync) -> f64 {
    let partial: Vec<f64> = items
        .par_chunks(CHUNK)
        .map(|chunk| chunk.iter().map(&f).fold(0.0, |a, b| a + b))
        .collect();
    partial.into_iter().fold(0.0, |a, b| a + b)
}

/// `Σ x` over 3-vectors in a thread-count-independent order.
pub(crate) fn chunked_sum_vec3(items: &[Vec3]) -> Vec3 {
    let partial: Vec<Vec3> = items
        .par_chunks(CHUNK)
        .map(|chunk| chunk.iter().fold(Vec3::zeros(), |a, b| a + b))
        .collect();
    partial.into_iter().fold(Vec3::zeros(), |a, b| a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunked_sum_matches_serial_order_per_chunk() {
        let xs: Vec<f64> = (0..10_000).map(|i| 1.0 / (i as f64 + 1.0)).collect();
        let s = chunked_sum(&xs, |x| *x);
        let expected = xs
            .chunks(CHUNK)
            .map(|c| c.iter().sum::<f64>())
            .fold(0.0, |a, b| a + b);
        assert_eq!(s.to_bits(), expected.to_bits());
        let one_thread = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        assert_eq!(
            one_thread.install(|| chunked_sum(&xs, |x| *x)).to_bits(),
            s.to_bits()
        );
    }
}
