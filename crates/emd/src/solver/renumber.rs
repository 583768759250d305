//! The iterative engine's own vertex numbering: reverse Cuthill–McKee on the
//! Laplacian's graph.
//!
//! Why: every product of the multigrid gathers the values of a vertex's neighbours,
//! and its greedy aggregation visits vertices in index order. In file order the
//! neighbours of a vertex can lie anywhere in memory: midpoint subdivision, for
//! example, appends each new vertex after all the old ones, and some files are in no
//! useful order at all. Numbering by breadth-first fronts (Cuthill & McKee 1969,
//! reversed as George & Liu, "Computer solution of large sparse positive definite
//! systems", 1981, §4.3, from a pseudo-peripheral vertex) keeps neighbours close
//! and makes the aggregates grow front by front. Measured with two noisy sifts
//! (docs/SOLVERS.md, "Scaling"): igea 12% faster, igea subdivided once 19%, a randomly
//! numbered copy of it 1.6× slower without the renumbering.
//!
//! The numbering depends on the graph only (ties by degree, then index), so results
//! stay deterministic. Only the engine's inside uses it: fits take and return values
//! in the caller's numbering.

use rayon::prelude::*;

use crate::numeric::CHUNK;
use crate::solver::sparse::Csr;

/// A permutation of the vertices and its inverse.
#[derive(Debug, Clone)]
pub(crate) struct Renumbering {
    /// Internal id of each caller vertex.
    internal_of: Vec<u32>,
    /// Caller vertex of each internal id.
    external_of: Vec<u32>,
}

impl Renumbering {
    /// Reverse Cuthill–McKee order of the graph of `graph` (a square matrix with a
    /// symmetric pattern; the diagonal is ignored). Each connected component starts
    /// from a pseudo-peripheral vertex found from its lowest index; a vertex's
    /// unnumbered neighbours are taken by ascending degree, then index.
    pub(crate) fn reverse_cuthill_mckee(graph: &Csr) -> Self {
        let n = graph.n_rows();
        let degree: Vec<usize> = (0..n).map(|i| graph.row(i).0.len()).collect();
        let mut order: Vec<u32> = Vec::with_capacity(n);
        let mut numbered = vec![false; n];
        let mut level = vec![u32::MAX; n];
        let mut neighbours: Vec<u32> = Vec::new();
        for seed in 0..n {
            if numbered[seed] {
                continue;
            }
            let start = pseudo_peripheral(graph, &degree, seed, &mut level);
            let first = order.len();
            numbered[start] = true;
            order.push(start as u32);
            let mut head = first;
            while head < order.len() {
                let v = order[head] as usize;
                head += 1;
                neighbours.clear();
                neighbours.extend(
                    graph
                        .row(v)
                        .0
                        .iter()
                        .copied()
                        .filter(|&w| !numbered[w as usize]),
                );
                neighbours.sort_unstable_by_key(|&w| (degree[w as usize], w));
                for &w in &neighbours {
                    numbered[w as usize] = true;
                    order.push(w);
                }
            }
        }
        order.reverse();
        Self::from_order(order)
    }

    /// The renumbering whose internal id k is caller vertex `order[k]`.
    fn from_order(external_of: Vec<u32>) -> Self {
        let mut internal_of = vec![0u32; external_of.len()];
        for (k, &v) in external_of.iter().enumerate() {
            internal_of[v as usize] = k as u32;
        }
        Self {
            internal_of,
            external_of,
        }
    }

    /// Internal id of caller vertex `v`.
    pub(crate) fn internal(&self, v: u32) -> u32 {
        self.internal_of[v as usize]
    }

    /// Caller vertex of internal id `k`.
    pub(crate) fn external(&self, k: usize) -> usize {
        self.external_of[k] as usize
    }

    /// P A Pᵀ: `a` (square, caller numbering) in internal numbering, columns sorted.
    /// Takes `a` so that only one copy of the entries lives beside the result.
    pub(crate) fn matrix(&self, a: Csr) -> Csr {
        Csr::from_rows(a.n_rows(), a.n_cols, a.nnz(), |k, entries| {
            let (cs, vs) = a.row(self.external_of[k] as usize);
            entries.extend(
                cs.iter()
                    .zip(vs)
                    .map(|(&c, &x)| (self.internal_of[c as usize], x)),
            );
        })
    }

    /// `internal[k] = external[caller vertex of k]`.
    pub(crate) fn to_internal(&self, external: &[f64], internal: &mut [f64]) {
        gather(&self.external_of, external, internal);
    }

    /// `external[v] = internal[internal id of v]`.
    pub(crate) fn to_external(&self, internal: &[f64], external: &mut [f64]) {
        gather(&self.internal_of, internal, external);
    }

    /// Constraints in internal numbering, ascending, with their values.
    pub(crate) fn constraints(
        &self,
        vertices: &[u32],
        values: &[f64],
        internal_vertices: &mut Vec<u32>,
        internal_values: &mut Vec<f64>,
    ) {
        let mut pairs: Vec<(u32, f64)> = vertices
            .iter()
            .zip(values)
            .map(|(&v, &z)| (self.internal(v), z))
            .collect();
        pairs.sort_unstable_by_key(|p| p.0);
        internal_vertices.clear();
        internal_values.clear();
        for (v, z) in pairs {
            internal_vertices.push(v);
            internal_values.push(z);
        }
    }
}

/// `to[i] = from[index[i]]`, in parallel.
fn gather(index: &[u32], from: &[f64], to: &mut [f64]) {
    to.par_iter_mut()
        .zip(index.par_iter())
        .with_min_len(CHUNK)
        .for_each(|(x, &i)| *x = from[i as usize]);
}

/// A vertex of (nearly) largest eccentricity in `seed`'s component: breadth-first
/// search from the seed, then again from the lowest-degree vertex of the last level,
/// while the number of levels grows (George & Liu's algorithm). `level` is scratch
/// (left as `u32::MAX` outside the component).
fn pseudo_peripheral(graph: &Csr, degree: &[usize], seed: usize, level: &mut [u32]) -> usize {
    let mut queue: Vec<u32> = Vec::new();
    let mut start = seed;
    let mut depth = 0;
    loop {
        queue.clear();
        queue.push(start as u32);
        level[start] = 0;
        let mut head = 0;
        while head < queue.len() {
            let v = queue[head] as usize;
            head += 1;
            for &w in graph.row(v).0 {
                if level[w as usize] == u32::MAX {
                    level[w as usize] = level[v] + 1;
                    queue.push(w);
                }
            }
        }
        let last = level[*queue.last().expect("holds the start") as usize];
        let candidate = queue
            .iter()
            .rev()
            .take_while(|&&v| level[v as usize] == last)
            .min_by_key(|&&v| (degree[v as usize], v))
            .map(|&v| v as usize)
            .expect("the last level is not empty");
        for &v in &queue {
            level[v as usize] = u32::MAX;
        }
        if last <= depth {
            return start;
        }
        depth = last;
        start = candidate;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A path 0 – 1 – … – (n−1) numbered in a scrambled order.
    fn scrambled_path(n: usize) -> Csr {
        let label = |i: usize| ((i * 7) % n) as u32;
        let mut rows: Vec<Vec<(u32, f64)>> = vec![Vec::new(); n];
        for i in 0..n {
            rows[label(i) as usize].push((label(i), 2.0));
            if i + 1 < n {
                rows[label(i) as usize].push((label(i + 1), -1.0));
                rows[label(i + 1) as usize].push((label(i), -1.0));
            }
        }
        Csr::from_rows(n, n, 3 * n, |i, entries| {
            entries.extend_from_slice(&rows[i])
        })
    }

    #[test]
    fn a_scrambled_path_is_numbered_along_the_path() {
        let n = 50;
        let a = scrambled_path(n);
        let order = Renumbering::reverse_cuthill_mckee(&a);
        let b = order.matrix(a.clone());
        // Bandwidth 1: every entry is on the diagonal or next to it.
        for i in 0..n {
            for &j in b.row(i).0 {
                assert!((j as usize).abs_diff(i) <= 1, "entry ({i}, {j})");
            }
        }
        // It is a permutation, and the matrix keeps its entries.
        let mut seen = vec![false; n];
        for k in 0..n {
            let v = order.external(k);
            assert!(!seen[v]);
            seen[v] = true;
            assert_eq!(order.internal(v as u32) as usize, k);
        }
        assert_eq!(b.nnz(), a.nnz());
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let (mut ax, mut xi, mut bxi, mut bx) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        a.apply(&x, &mut ax);
        order.to_internal(&x, &mut xi);
        b.apply(&xi, &mut bxi);
        order.to_external(&bxi, &mut bx);
        for (p, q) in ax.iter().zip(&bx) {
            assert!((p - q).abs() <= 1e-15, "{p} against {q}");
        }
    }

    #[test]
    fn constraints_are_mapped_and_sorted_with_their_values() {
        let a = scrambled_path(20);
        let order = Renumbering::reverse_cuthill_mckee(&a);
        let (vertices, values) = ([1u32, 4, 9, 13], [10.0, 40.0, 90.0, 130.0]);
        let (mut iv, mut iz) = (Vec::new(), Vec::new());
        order.constraints(&vertices, &values, &mut iv, &mut iz);
        assert!(iv.windows(2).all(|w| w[0] < w[1]));
        for (&k, &z) in iv.iter().zip(&iz) {
            let v = order.external(k as usize);
            assert_eq!(z, 10.0 * v as f64);
        }
    }
}
