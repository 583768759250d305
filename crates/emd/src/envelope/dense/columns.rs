//! Kernel columns φ(·, p_j) over all vertices, cached across fits, and the loops that
//! fill and combine them.
//!
//! Why a cache: the paper-faithful runs (kriging-linear, fixed:10, 11 IMFs) spend most
//! of their time on kernel values, V·n per fit. Consecutive sifts share most extrema,
//! and extrema that vanish often come back a few sifts later (on david 1,064 of 3,150
//! new centres had been centres of the same engine before), so columns are kept in a
//! least-recently-used cache rather than only for the previous fit.
//!
//! Why pulp: the loops below are plain scalar Rust, but the workspace is built for
//! baseline x86-64 (two f64 lanes). `pulp::Arch::dispatch` runs them inside a function
//! compiled for AVX2 when the CPU has it, so they vectorise four lanes wide. Rust never
//! contracts a·b + c into an FMA on its own, so the vector code performs the same IEEE
//! operations per element as the scalar code: results are bit-identical on every CPU.
//!
//! Determinism: a column's values depend only on the two points, never on which slot
//! holds it or when it was computed, and the weighted sum runs over fixed 256-vertex
//! chunks in centre order; so outputs do not depend on the pool or the cache history.

use std::marker::PhantomData;

use pulp::{Arch, Simd, WithSimd};
use rayon::prelude::*;

use super::Kernel;

/// Vertices per evaluation chunk (fixed, so sums do not depend on the pool).
pub(super) const EVAL_CHUNK: usize = 1024;

/// Marks "no slot" / "no vertex".
const NONE: u32 = u32::MAX;

/// Points in structure-of-arrays form, for contiguous vector loads.
#[derive(Default)]
pub(super) struct PointsSoa {
    pub(super) x: Vec<f64>,
    pub(super) y: Vec<f64>,
    pub(super) z: Vec<f64>,
}

impl PointsSoa {
    pub(super) fn new(points: &[[f64; 3]]) -> Self {
        Self {
            x: points.iter().map(|p| p[0]).collect(),
            y: points.iter().map(|p| p[1]).collect(),
            z: points.iter().map(|p| p[2]).collect(),
        }
    }

    /// Replaces the contents by `points`, reusing the buffers.
    pub(super) fn assign(&mut self, points: &[[f64; 3]]) {
        for (coordinate, k) in [(&mut self.x, 0), (&mut self.y, 1), (&mut self.z, 2)] {
            coordinate.clear();
            coordinate.extend(points.iter().map(|p| p[k]));
        }
    }

    pub(super) fn len(&self) -> usize {
        self.x.len()
    }
}

/// Least-recently-used cache of kernel columns, one V-long column per slot.
///
/// A fit asks for the columns of its centres ([`ColumnCache::prepare`]); missing ones
/// take a free slot, or the slot least recently used by an earlier fit (ties: lowest
/// slot), and are computed in parallel. The cache holds at most
/// `max(retain_slots, n)` columns, n the most centres of any fit so far.
#[derive(Default)]
pub(super) struct ColumnCache {
    /// Slot-major columns, V values each.
    data: Vec<f64>,
    /// Vertex held by each slot.
    slot_vertex: Vec<u32>,
    /// Fit counter at each slot's last use.
    last_used: Vec<u64>,
    /// Slot of each vertex's column, or NONE (length V once used).
    slot_of_vertex: Vec<u32>,
    /// Fits served so far.
    fits: u64,
    /// Scratch: (slot, vertex) of the columns to compute in this fit.
    fill: Vec<(u32, u32)>,
    /// Scratch: the current fit's centres without a column.
    missing: Vec<u32>,
}

impl ColumnCache {
    /// Number of columns held.
    fn slots(&self) -> usize {
        self.slot_vertex.len()
    }

    /// Writes into `slots` the slot of each of `vertices`' columns, computing missing
    /// ones; keeps up to `retain_slots` columns of earlier fits. Returns false (and
    /// leaves the cache unchanged) when the centres alone exceed `max_slots`.
    pub(super) fn prepare<K: Kernel>(
        &mut self,
        points: &PointsSoa,
        vertices: &[u32],
        retain_slots: usize,
        max_slots: usize,
        slots: &mut Vec<u32>,
    ) -> bool {
        slots.clear();
        if vertices.len() > max_slots {
            return false;
        }
        let v = points.len();
        if self.slot_of_vertex.len() != v {
            *self = Self {
                slot_of_vertex: vec![NONE; v],
                ..Self::default()
            };
        }
        self.fits += 1;
        let now = self.fits;
        self.missing.clear();
        for &vertex in vertices {
            let slot = self.slot_of_vertex[vertex as usize];
            if slot != NONE {
                self.last_used[slot as usize] = now;
            } else {
                self.missing.push(vertex);
            }
            slots.push(slot);
        }
        let capacity = retain_slots.max(vertices.len()).min(max_slots);
        // Slots that earlier fits used and this one does not, least recent first.
        let mut victims: Vec<u32> = Vec::new();
        if self.slots() + self.missing.len() > capacity {
            victims = (0..self.slots() as u32)
                .filter(|&s| self.last_used[s as usize] < now)
                .collect();
            // Popped from the back: least recent first, then lowest slot.
            victims.sort_unstable_by_key(|&s| {
                (
                    std::cmp::Reverse(self.last_used[s as usize]),
                    std::cmp::Reverse(s),
                )
            });
        }
        self.fill.clear();
        for &vertex in &self.missing {
            let slot = if self.slots() < capacity {
                self.slot_vertex.push(vertex);
                self.last_used.push(now);
                (self.slots() - 1) as u32
            } else {
                let slot = victims.pop().expect("capacity ≥ current centres");
                let old = self.slot_vertex[slot as usize];
                self.slot_of_vertex[old as usize] = NONE;
                self.slot_vertex[slot as usize] = vertex;
                self.last_used[slot as usize] = now;
                slot
            };
            self.slot_of_vertex[vertex as usize] = slot;
            self.fill.push((slot, vertex));
        }
        for (slot, &vertex) in slots.iter_mut().zip(vertices) {
            *slot = self.slot_of_vertex[vertex as usize];
        }
        if self.data.len() < self.slots() * v {
            // Room for the whole capacity at once (at least doubling, so growing by a
            // few centres per fit does not copy every time), zeroed lazily by the
            // allocator: new columns are first touched by their parallel fill.
            let slots = capacity.max(2 * self.data.len() / v).min(max_slots);
            let mut grown = vec![0.0; slots * v];
            grown[..self.data.len()].copy_from_slice(&self.data);
            self.data = grown;
        }
        if self.fill.is_empty() {
            return true;
        }
        // The columns to compute, picked in slot order, then filled in parallel.
        self.fill.sort_unstable();
        let mut pending = self.fill.iter().peekable();
        let mut targets: Vec<(&mut [f64], u32)> = Vec::with_capacity(self.fill.len());
        for (slot, column) in self.data.chunks_mut(v).enumerate() {
            if let Some(&(_, vertex)) = pending.next_if(|f| f.0 as usize == slot) {
                targets.push((column, vertex));
            }
        }
        targets.into_par_iter().for_each(|(column, vertex)| {
            let vertex = vertex as usize;
            Arch::new().dispatch(FillColumn::<K> {
                points,
                centre: [points.x[vertex], points.y[vertex], points.z[vertex]],
                out: column,
                _kernel: PhantomData,
            });
        });
        true
    }

    /// The cached value φ(p_vertex, p_j) of the column in `slot`.
    #[cfg(test)]
    pub(super) fn value(&self, slot: u32, vertex: u32, vertex_count: usize) -> f64 {
        self.data[slot as usize * vertex_count + vertex as usize]
    }

    /// Σ_j weights[j]·column(slots[j]) over the vertices `first..first + acc.len()`,
    /// accumulated into `acc` (zeroed first) in centre order.
    pub(super) fn weighted_sum(
        &self,
        vertex_count: usize,
        first: usize,
        slots: &[u32],
        weights: &[f64],
        acc: &mut [f64],
    ) {
        Arch::new().dispatch(WeightedSum {
            data: &self.data,
            vertex_count,
            first,
            slots,
            weights,
            acc,
        });
    }
}

/// out[k] = φ(p_k, centre) for the first out.len() points k.
pub(super) struct FillColumn<'a, K> {
    pub(super) points: &'a PointsSoa,
    pub(super) centre: [f64; 3],
    pub(super) out: &'a mut [f64],
    pub(super) _kernel: PhantomData<K>,
}

impl<K: Kernel> WithSimd for FillColumn<'_, K> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) {
        let p = self.centre;
        let pts = self.points;
        for (((o, &x), &y), &z) in self.out.iter_mut().zip(&pts.x).zip(&pts.y).zip(&pts.z) {
            *o = K::phi([x, y, z], p);
        }
    }
}

/// acc = Σ_j w_j·column_j over one chunk of vertices, in centre order.
struct WeightedSum<'a> {
    data: &'a [f64],
    vertex_count: usize,
    first: usize,
    slots: &'a [u32],
    weights: &'a [f64],
    acc: &'a mut [f64],
}

impl WithSimd for WeightedSum<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) {
        let len = self.acc.len();
        let column = |slot: u32| {
            let start = slot as usize * self.vertex_count + self.first;
            &self.data[start..start + len]
        };
        self.acc.fill(0.0);
        // Four columns per pass over `acc` (fewer loads and stores of it), added one
        // after the other: the same order, hence the same bits, as one at a time.
        let mut slots = self.slots.chunks_exact(4);
        let mut weights = self.weights.chunks_exact(4);
        for (s, w) in (&mut slots).zip(&mut weights) {
            let four = self
                .acc
                .iter_mut()
                .zip(column(s[0]))
                .zip(column(s[1]))
                .zip(column(s[2]))
                .zip(column(s[3]));
            for ((((a, k0), k1), k2), k3) in four {
                *a = (((*a + w[0] * k0) + w[1] * k1) + w[2] * k2) + w[3] * k3;
            }
        }
        for (&slot, &w) in slots.remainder().iter().zip(weights.remainder()) {
            for (a, k) in self.acc.iter_mut().zip(column(slot)) {
                *a += w * k;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::GreatCircleKernel;
    use super::*;

    fn ring(n: usize) -> Vec<[f64; 3]> {
        (0..n)
            .map(|i| {
                let t = i as f64 * 0.7;
                let z = (i as f64 / n as f64) * 1.8 - 0.9;
                let r = (1.0 - z * z).sqrt();
                [r * t.cos(), r * t.sin(), z]
            })
            .collect()
    }

    /// Every slot handed out holds exactly φ(·, p_vertex), after hits, misses and
    /// evictions, and the cache never exceeds max(retain, n) columns.
    #[test]
    fn cached_columns_are_the_kernel_after_evictions() {
        let pts = ring(50);
        let soa = PointsSoa::new(&pts);
        let mut cache = ColumnCache::default();
        let mut slots = Vec::new();
        let fits: [&[u32]; 5] = [
            &[0, 3, 7, 9],
            &[3, 7, 11, 12, 20],
            &[0, 1, 2],
            &[20, 40, 41, 42, 43, 44],
            &[0, 9],
        ];
        for (f, vertices) in fits.iter().enumerate() {
            assert!(cache.prepare::<GreatCircleKernel>(&soa, vertices, 6, 100, &mut slots));
            assert!(cache.slots() <= 6, "fit {f}: {} slots", cache.slots());
            for (&slot, &c) in slots.iter().zip(vertices.iter()) {
                for q in 0..pts.len() as u32 {
                    let expected = GreatCircleKernel::phi(pts[q as usize], pts[c as usize]);
                    assert_eq!(
                        cache.value(slot, q, pts.len()).to_bits(),
                        expected.to_bits()
                    );
                }
            }
            let mut distinct = slots.clone();
            distinct.sort_unstable();
            distinct.dedup();
            assert_eq!(distinct.len(), vertices.len());
        }
        // More centres than the retention allows still get a column each.
        let many: Vec<u32> = (0..30).collect();
        assert!(cache.prepare::<GreatCircleKernel>(&soa, &many, 6, 100, &mut slots));
        assert_eq!(cache.slots(), 30);
        // More than the hard cap: refused.
        assert!(!cache.prepare::<GreatCircleKernel>(&soa, &many, 6, 20, &mut slots));
    }
}
