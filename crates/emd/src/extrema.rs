//! Local extrema of a per-vertex signal on the 1-ring graph, with an exact tie-break.
//!
//! Definition (exact, so that results are reproducible): v is a maximum when
//! (h[v], v) > (h[u], u) lexicographically for every 1-ring neighbour u, a minimum
//! with <. Ties are thus broken by vertex index as if the signal were h + ε·index:
//! a plateau never vanishes (its highest-index vertex beats all its plateau
//! neighbours), two adjacent vertices are never both maxima (the order is total), and
//! every signal has at least one maximum (the global (value, index) maximum) and one
//! minimum. A plateau may still hold several maxima where the index itself has local
//! maxima on it; that is deterministic and documented in docs/EMD.md.
//!
//! The graph is the mesh's compressed 1-ring adjacency, copied once; the scans
//! run in parallel over vertices and collect indices in ascending order.

use empiq_mesh::SurfaceMesh;
use rayon::prelude::*;

/// The vertex 1-ring graph in compressed-row form.
#[derive(Debug, Clone)]
pub(crate) struct Adjacency {
    offsets: Vec<u32>,
    neighbours: Vec<u32>,
}

/// Maxima and minima of a signal, as ascending vertex indices.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Extrema {
    /// Vertices that beat every neighbour in (value, index) order.
    pub maxima: Vec<u32>,
    /// Vertices that are beaten by every neighbour in (value, index) order.
    pub minima: Vec<u32>,
}

/// Counts that the S-number stopping rule compares between sifts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ExtremaCount {
    /// Number of maxima.
    pub maxima: usize,
    /// Number of minima.
    pub minima: usize,
}

const IS_MAX: u8 = 1;
const IS_MIN: u8 = 2;

impl Adjacency {
    /// Copies the 1-ring graph of a validated mesh.
    pub(crate) fn from_mesh(mesh: &SurfaceMesh) -> Self {
        let (starts, ring) = mesh.adjacency();
        Self {
            offsets: starts.to_vec(),
            neighbours: ring.to_vec(),
        }
    }

    /// Number of vertices.
    pub(crate) fn vertex_count(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The 1-ring of `v`, ascending.
    #[inline]
    pub(crate) fn ring(&self, v: usize) -> &[u32] {
        &self.neighbours[self.offsets[v] as usize..self.offsets[v + 1] as usize]
    }

    /// Classifies every vertex and writes the maxima and minima in ascending order.
    /// `flags` is scratch space; nothing is allocated once the buffers are large enough.
    pub(crate) fn find_extrema_into(
        &self,
        h: &[f64],
        flags: &mut Vec<u8>,
        maxima: &mut Vec<u32>,
        minima: &mut Vec<u32>,
    ) {
        let n = self.vertex_count();
        debug_assert_eq!(h.len(), n);
        flags.resize(n, 0);
        flags
            .par_iter_mut()
            .enumerate()
            .with_min_len(1024)
            .for_each(|(v, flag)| {
                let hv = h[v];
                let (mut is_max, mut is_min) = (true, true);
                for &u in self.ring(v) {
                    let hu = h[u as usize];
                    // (hv, v) > (hu, u) lexicographically, and the reverse; `|` and
                    // `&` instead of `||` and `&&` keep the comparison branch-free.
                    let above = (hv > hu) | ((hv == hu) & (v > u as usize));
                    is_max &= above;
                    is_min &= !above;
                    // Most vertices are neither after two or three neighbours.
                    if !(is_max | is_min) {
                        break;
                    }
                }
                *flag = (u8::from(is_max) * IS_MAX) | (u8::from(is_min) * IS_MIN);
            });
        maxima.clear();
        minima.clear();
        for (v, &f) in flags.iter().enumerate() {
            if f & IS_MAX != 0 {
                maxima.push(v as u32);
            }
            if f & IS_MIN != 0 {
                minima.push(v as u32);
            }
        }
    }

    /// Number of edges {u, v} whose endpoints lie on different sides of zero, with
    /// "positive" meaning h > 0 (so an exact zero counts with the negatives).
    pub(crate) fn zero_crossings(&self, h: &[f64]) -> usize {
        (0..self.vertex_count())
            .into_par_iter()
            .with_min_len(1024)
            .map(|v| {
                let pv = h[v] > 0.0;
                self.ring(v)
                    .iter()
                    .filter(|&&u| (u as usize) > v && (h[u as usize] > 0.0) != pv)
                    .count()
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An octahedron: 6 vertices, each adjacent to all but its antipode.
    fn octahedron() -> Adjacency {
        let p = [
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
        let t = vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ];
        let soup = empiq_mesh::TriangleSoup::new(
            p.iter()
                .map(|c| empiq_mesh::Vec3::new(c[0], c[1], c[2]))
                .collect(),
            t,
        );
        Adjacency::from_mesh(
            &empiq_mesh::SphereMesh::from_soup(soup).expect("octahedron is a sphere"),
        )
    }

    fn sorted(ring: &[u32]) -> Vec<u32> {
        let mut r = ring.to_vec();
        r.sort_unstable();
        r
    }

    fn extrema(adj: &Adjacency, h: &[f64]) -> (Vec<u32>, Vec<u32>) {
        let (mut f, mut a, mut b) = (Vec::new(), Vec::new(), Vec::new());
        adj.find_extrema_into(h, &mut f, &mut a, &mut b);
        (a, b)
    }

    #[test]
    fn rings_of_the_octahedron() {
        let adj = octahedron();
        assert_eq!(sorted(adj.ring(4)), [0, 1, 2, 3]);
        assert_eq!(sorted(adj.ring(0)), [2, 3, 4, 5]);
        for v in 0..6 {
            assert_eq!(adj.ring(v).len(), 4);
        }
    }

    #[test]
    fn a_constant_signal_keeps_its_extrema_by_index() {
        let adj = octahedron();
        let (max, min) = extrema(&adj, &[2.0; 6]);
        // The highest index beats its neighbours 0..3 (5 is not adjacent to 4, so 4 also
        // beats all of its own neighbours 0..3): ties break by index within each 1-ring.
        assert_eq!(max, vec![4, 5]);
        assert_eq!(min, vec![0, 1]);
    }

    #[test]
    fn plateau_tie_break_follows_the_index() {
        let adj = octahedron();
        // 0, 2 and 4 share the top value; 4 > 2 > 0 by index, and 0-2, 0-4, 2-4 are edges.
        let h = [1.0, -1.0, 1.0, 0.0, 1.0, 0.5];
        let (max, min) = extrema(&adj, &h);
        assert_eq!(max, vec![4]);
        assert_eq!(min, vec![1]);
        // Lowering the index winner hands the maximum to the next index on the plateau.
        let h = [1.0, -1.0, 1.0, 0.0, 0.9, 0.5];
        assert_eq!(extrema(&adj, &h).0, vec![2]);
    }

    #[test]
    fn zero_crossings_count_edges_once() {
        let adj = octahedron();
        // Only vertex 4 positive: its 4 edges cross.
        assert_eq!(adj.zero_crossings(&[-1.0, -1.0, -1.0, -1.0, 1.0, 0.0]), 4);
        assert_eq!(adj.zero_crossings(&[1.0; 6]), 0);
    }
}
