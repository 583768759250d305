//! Deterministic parallel sums, shared by every layer that reduces over vertices.
//!
//! Why: floating-point addition is not associative, so a rayon `sum()` could give
//! different bits with different thread counts. These helpers split the input into
//! fixed-size chunks, reduce each chunk serially, then combine the chunk results in
//! order: the result depends only on the input, never on the pool size.

use std::ops::Add;

use rayon::prelude::*;

use crate::Vec3;

/// Elements per chunk (fixed, independent of the thread count).
pub const CHUNK: usize = 4096;

/// Maps each chunk `[start, end)` of `0..n` to a partial result, in parallel, and
/// writes the partials to `out` in chunk order (so folding them is deterministic).
pub fn chunk_partials<T, F>(n: usize, out: &mut Vec<T>, f: F)
where
    T: Send,
    F: Fn(usize, usize) -> T + Sync + Send,
{
    (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| f(c * CHUNK, ((c + 1) * CHUNK).min(n)))
        .collect_into_vec(out);
}

/// `Σ f(x)` over `items` for any summable value (f64, Vec3, 3×3 matrices) in a
/// thread-count-independent order: each chunk is folded from `zero` in item
/// order, then the chunk sums are folded in chunk order.
pub fn chunked_sum_of<T: Sync, S>(items: &[T], zero: S, f: impl Fn(&T) -> S + Sync) -> S
where
    S: Copy + Send + Sync + Add<Output = S>,
{
    let partial: Vec<S> = items
        .par_chunks(CHUNK)
        .map(|chunk| chunk.iter().fold(zero, |a, x| a + f(x)))
        .collect();
    partial.into_iter().fold(zero, |a, b| a + b)
}

/// `Σ f(x)` over `items` in a thread-count-independent order.
pub fn chunked_sum<T: Sync>(items: &[T], f: impl Fn(&T) -> f64 + Sync) -> f64 {
    chunked_sum_of(items, 0.0, f)
}

/// `Σ x` over 3-vectors in a thread-count-independent order.
pub fn chunked_sum_vec3(items: &[Vec3]) -> Vec3 {
    chunked_sum_of(items, Vec3::zeros(), |p| *p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_follow_the_chunk_order_whatever_the_pool_size() {
        let xs: Vec<f64> = (0..10_000).map(|i| 1.0 / (i as f64 + 1.0)).collect();
        let s = chunked_sum(&xs, |x| *x);
        let expected = xs
            .chunks(CHUNK)
            .map(|c| c.iter().fold(0.0, |a, b| a + b))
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
        let mut partials = Vec::new();
        chunk_partials(xs.len(), &mut partials, |a, b| b - a);
        assert_eq!(partials.len(), xs.len().div_ceil(CHUNK));
        assert_eq!(partials.iter().sum::<usize>(), xs.len());
        let points: Vec<Vec3> = (0..9000).map(|i| Vec3::new(i as f64, 1.0, -0.5)).collect();
        let total = chunked_sum_vec3(&points);
        assert_eq!(total, Vec3::new(9000.0 * 8999.0 / 2.0, 9000.0, -4500.0));
    }
}
