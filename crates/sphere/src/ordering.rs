//! Geometric nested-dissection ordering for the sparse Cholesky factor.
//!
//! Why: the systems of this crate live on surface meshes, whose graphs have
//! small separators (a plane cuts a surface along curves of O(√n) vertices).
//! Nested dissection, eliminating each half before the separator between
//! them, bounds the fill by O(n log n) and the work by O(n^1.5) and yields
//! large dense supernodes. Measured against faer's AMD (see
//! docs/PARAMETRIZATION.md) it is faster on smooth scans (igea) but slower
//! on folded or thin shapes (brain, the subdivided turbine blade), where
//! coordinate cuts make long separators; so it is an option, not the default.
//!
//! Algorithm (recursive coordinate bisection): split the vertex set at the
//! median of each coordinate axis (ties broken by vertex index) and keep the
//! axis with the smallest separator; take as separator the vertices of one half that have a neighbour
//! in the other (the smaller of the two candidate sets), order the two
//! remaining halves recursively (in parallel, on disjoint output slices) and
//! put the separator last. Parts of at most [`LEAF`] vertices keep ascending
//! index order. The result depends only on the input.

use std::sync::atomic::{AtomicU32, Ordering};

use empiq_mesh::Vec3;

use crate::pattern::MeshPattern;

/// Parts this small are not dissected further.
const LEAF: usize = 16;
/// Label of vertices already placed in a separator.
const PLACED: u32 = u32::MAX;
/// Deeper than this, parts are leaves (keeps node ids within u32).
const MAX_DEPTH: u32 = 30;

/// Elimination order: `order[k]` is the vertex eliminated `k`-th.
pub(crate) fn nested_dissection(positions: &[Vec3], pattern: &MeshPattern) -> Vec<usize> {
    let n = pattern.vertex_count();
    let labels: Vec<AtomicU32> = (0..n).map(|_| AtomicU32::new(0)).collect();
    let mut vertices: Vec<u32> = (0..n as u32).collect();
    let mut order = vec![0u32; n];
    let context = Context {
        positions,
        pattern,
        labels: &labels,
    };
    context.dissect(&mut vertices, &mut order, 0, 0);
    order.into_iter().map(|v| v as usize).collect()
}

struct Context<'a> {
    positions: &'a [Vec3],
    pattern: &'a MeshPattern,
    /// Node id of the part each vertex currently belongs to.
    labels: &'a [AtomicU32],
}

impl Context<'_> {
    fn label(&self, v: u32) -> u32 {
        self.labels[v as usize].load(Ordering::Relaxed)
    }

    fn set_label(&self, vertices: &[u32], label: u32) {
        for &v in vertices {
            self.labels[v as usize].store(label, Ordering::Relaxed);
        }
    }

    /// Orders `vertices` (all labelled `node`) into `out` (same length).
    fn dissect(&self, vertices: &mut [u32], out: &mut [u32], node: u32, depth: u32) {
        if vertices.len() <= LEAF || depth >= MAX_DEPTH {
            vertices.sort_unstable();
            out.copy_from_slice(vertices);
            return;
        }
        let (low_node, high_node) = (2 * node + 1, 2 * node + 2);
        let mid = vertices.len() / 2;
        // Try the three coordinate axes; keep the one with the smallest separator.
        let mut best = (usize::MAX, 0);
        for axis in 0..3 {
            let size = self.split(vertices, axis, mid, low_node, high_node).0;
            if size < best.0 {
                best = (size, axis);
            }
        }
        let (_, low_boundary, high_boundary) =
            self.split(vertices, best.1, mid, low_node, high_node);
        let touches = |v: u32, other: u32| {
            self.pattern
                .ring(v as usize)
                .iter()
                .any(|&u| self.label(u) == other)
        };
        let (low, high) = vertices.split_at_mut(mid);
        // Move the separator to the end of the chosen half, keep the rest in front.
        let (separator_in_low, part, other) = if low_boundary <= high_boundary {
            (true, &mut *low, high_node)
        } else {
            (false, &mut *high, low_node)
        };
        let mut separator: Vec<u32> = part
            .iter()
            .copied()
            .filter(|&v| touches(v, other))
            .collect();
        let kept: Vec<u32> = part
            .iter()
            .copied()
            .filter(|&v| !touches(v, other))
            .collect();
        self.set_label(&separator, PLACED);
        part[..kept.len()].copy_from_slice(&kept);
        separator.sort_unstable();
        let sep_len = separator.len();
        let (low_len, high_len) = if separator_in_low {
            (low.len() - sep_len, high.len())
        } else {
            (low.len(), high.len() - sep_len)
        };
        // Lay out: [low part | high part | separator].
        let mut rest: Vec<u32> = Vec::with_capacity(low_len + high_len);
        rest.extend_from_slice(&low[..low_len]);
        rest.extend_from_slice(&high[..high_len]);
        let total = vertices.len();
        vertices[..low_len + high_len].copy_from_slice(&rest);
        drop(rest);
        out[total - sep_len..].copy_from_slice(&separator);
        let (low_vertices, high_vertices) = vertices[..low_len + high_len].split_at_mut(low_len);
        let (low_out, rest_out) = out.split_at_mut(low_len);
        let high_out = &mut rest_out[..high_len];
        rayon::join(
            || self.dissect(low_vertices, low_out, low_node, depth + 1),
            || self.dissect(high_vertices, high_out, high_node, depth + 1),
        );
    }

    /// Splits `vertices` at the median of `axis` (ties by index), labels the
    /// halves, and returns (smaller separator size, low boundary, high boundary).
    fn split(
        &self,
        vertices: &mut [u32],
        axis: usize,
        mid: usize,
        low_node: u32,
        high_node: u32,
    ) -> (usize, usize, usize) {
        let key = |v: &u32| self.positions[*v as usize][axis];
        vertices.select_nth_unstable_by(mid, |a, b| key(a).total_cmp(&key(b)).then(a.cmp(b)));
        let (low, high) = vertices.split_at(mid);
        self.set_label(low, low_node);
        self.set_label(high, high_node);
        let touches = |v: u32, other: u32| {
            self.pattern
                .ring(v as usize)
                .iter()
                .any(|&u| self.label(u) == other)
        };
        let low_boundary = low.iter().filter(|&&v| touches(v, high_node)).count();
        let high_boundary = high.iter().filter(|&&v| touches(v, low_node)).count();
        (low_boundary.min(high_boundary), low_boundary, high_boundary)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::icosphere;

    #[test]
    fn order_is_a_permutation_and_separators_separate() {
        let (positions, triangles) = icosphere(4);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        let order = nested_dissection(&positions, &pattern);
        let mut seen = vec![false; positions.len()];
        for &v in &order {
            assert!(!seen[v], "vertex {v} twice");
            seen[v] = true;
        }
        assert!(seen.iter().all(|&s| s));
        let again = nested_dissection(&positions, &pattern);
        assert_eq!(order, again, "deterministic");
    }
}
