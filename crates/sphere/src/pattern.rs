//! One sparsity pattern per mesh, shared by every linear system of this crate.
//!
//! The cotangent Laplace system, the Beltrami system of the south-pole step and
//! the Tutte system all couple exactly the vertex pairs joined by an edge. Storing
//! them on one upper-triangular CSC pattern (with Dirichlet vertices kept as
//! identity rows instead of being eliminated) means one symbolic Cholesky
//! analysis serves them all, and the neighbour lists double as the 1-rings of
//! the relaxation.

use crate::ParamError;

/// Vertex adjacency of a closed oriented mesh plus the upper-triangular CSC
/// pattern `{(i, j) : i < j, ij an edge} ∪ {(j, j)}` and, per face, the value
/// slots of its three edges.
#[derive(Clone, Debug)]
pub(crate) struct MeshPattern {
    vertex_count: usize,
    /// CSR offsets into `neighbours`, length `vertex_count + 1`.
    neighbour_offsets: Vec<usize>,
    /// 1-ring of each vertex, sorted ascending, no self.
    neighbours: Vec<u32>,
    /// CSC column offsets of the upper triangle, length `vertex_count + 1`.
    col_ptr: Vec<usize>,
    /// CSC row indices, sorted within a column; the diagonal is last.
    row_idx: Vec<usize>,
    /// Per face `[v0, v1, v2]`: slots of edges (v0,v1), (v1,v2), (v2,v0).
    face_edge_slots: Vec<[u32; 3]>,
}

impl MeshPattern {
    /// Builds the pattern. Each directed edge `a -> b` of a face puts `b` in the
    /// 1-ring of `a`; on a closed oriented manifold each directed edge occurs
    /// once, so the rings need no de-duplication. Anything else is reported.
    pub(crate) fn new(vertex_count: usize, triangles: &[[u32; 3]]) -> Result<Self, ParamError> {
        let mut degree = vec![0usize; vertex_count + 1];
        for (face, tri) in triangles.iter().enumerate() {
            for &v in tri {
                if v as usize >= vertex_count {
                    return Err(ParamError::BadConnectivity {
                        face,
                        reason: format!(
                            "vertex index {v} out of range (vertex count {vertex_count})"
                        ),
                    });
                }
            }
            for corner in 0..3 {
                degree[tri[corner] as usize + 1] += 1;
            }
        }
        let mut neighbour_offsets = degree;
        for v in 0..vertex_count {
            neighbour_offsets[v + 1] += neighbour_offsets[v];
        }
        let mut fill = neighbour_offsets.clone();
        let mut neighbours = vec![0u32; neighbour_offsets[vertex_count]];
        for tri in triangles {
            for corner in 0..3 {
                let from = tri[corner] as usize;
                neighbours[fill[from]] = tri[(corner + 1) % 3];
                fill[from] += 1;
            }
        }
        for v in 0..vertex_count {
            let ring = &mut neighbours[neighbour_offsets[v]..neighbour_offsets[v + 1]];
            ring.sort_unstable();
            if let Some(pair) = ring.windows(2).find(|w| w[0] == w[1]) {
                return Err(ParamError::BadConnectivity {
                    face: first_face_with_edge(triangles, v as u32, pair[0]),
                    reason: format!("directed edge ({v}, {}) occurs twice", pair[0]),
                });
            }
            if ring.contains(&(v as u32)) {
                return Err(ParamError::BadConnectivity {
                    face: first_face_with_edge(triangles, v as u32, v as u32),
                    reason: format!("degenerate edge ({v}, {v})"),
                });
            }
        }

        let mut col_ptr = Vec::with_capacity(vertex_count + 1);
        col_ptr.push(0usize);
        let mut row_idx = Vec::with_capacity(neighbours.len() / 2 + vertex_count);
        for j in 0..vertex_count {
            let ring = &neighbours[neighbour_offsets[j]..neighbour_offsets[j + 1]];
            row_idx.extend(ring.iter().map(|&i| i as usize).take_while(|&i| i < j));
            row_idx.push(j);
            col_ptr.push(row_idx.len());
        }
        if row_idx.len() > u32::MAX as usize {
            return Err(ParamError::TooLarge {
                what: "sparse pattern",
                count: row_idx.len(),
            });
        }

        let mut face_edge_slots = Vec::with_capacity(triangles.len());
        for (face, tri) in triangles.iter().enumerate() {
            let mut slots = [0u32; 3];
            for (k, slot) in slots.iter_mut().enumerate() {
                let (a, b) = (tri[k] as usize, tri[(k + 1) % 3] as usize);
                let (row, col) = (a.min(b), a.max(b));
                let column = &row_idx[col_ptr[col]..col_ptr[col + 1] - 1];
                match column.binary_search(&row) {
                    Ok(pos) => *slot = (col_ptr[col] + pos) as u32,
                    // Edge a->b exists but b->a does not: the mesh is open there.
                    Err(_) => {
                        return Err(ParamError::BadConnectivity {
                            face,
                            reason: format!("edge ({a}, {b}) has no opposite half-edge"),
                        });
                    }
                }
            }
            face_edge_slots.push(slots);
        }
        // A closed mesh has every directed edge matched by its opposite.
        for v in 0..vertex_count {
            for &u in &neighbours[neighbour_offsets[v]..neighbour_offsets[v + 1]] {
                let ring =
                    &neighbours[neighbour_offsets[u as usize]..neighbour_offsets[u as usize + 1]];
                if ring.binary_search(&(v as u32)).is_err() {
                    return Err(ParamError::BadConnectivity {
                        face: first_face_with_edge(triangles, v as u32, u),
                        reason: format!("edge ({v}, {u}) has no opposite half-edge"),
                    });
                }
            }
        }
        Ok(Self {
            vertex_count,
            neighbour_offsets,
            neighbours,
            col_ptr,
            row_idx,
            face_edge_slots,
        })
    }

    /// Number of vertices (rows of every system).
    pub(crate) fn vertex_count(&self) -> usize {
        self.vertex_count
    }

    /// The sorted 1-ring of vertex `v`.
    pub(crate) fn ring(&self, v: usize) -> &[u32] {
        &self.neighbours[self.neighbour_offsets[v]..self.neighbour_offsets[v + 1]]
    }

    /// CSC column offsets of the upper triangle.
    pub(crate) fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// CSC row indices of the upper triangle.
    pub(crate) fn row_idx(&self) -> &[usize] {
        &self.row_idx
    }

    /// Number of stored entries.
    pub(crate) fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Value slot of the diagonal entry of vertex `v`.
    fn diag_slot(&self, v: usize) -> usize {
        self.col_ptr[v + 1] - 1
    }

    /// Assembles a symmetric stiffness matrix whose rows sum to zero from
    /// per-face off-diagonal couplings `[k01, k12, k20]` (the element matrix
    /// entries between corners 0-1, 1-2, 2-0). The diagonal is minus the sum of
    /// the off-diagonals, so constants lie in the kernel. Faces are added in
    /// index order, so the result is deterministic.
    pub(crate) fn assemble(&self, triangles: &[[u32; 3]], couplings: &[[f64; 3]]) -> Vec<f64> {
        let mut values = vec![0.0; self.nnz()];
        for ((tri, slots), k) in triangles.iter().zip(&self.face_edge_slots).zip(couplings) {
            for e in 0..3 {
                values[slots[e] as usize] += k[e];
            }
            values[self.diag_slot(tri[0] as usize)] -= k[0] + k[2];
            values[self.diag_slot(tri[1] as usize)] -= k[0] + k[1];
            values[self.diag_slot(tri[2] as usize)] -= k[1] + k[2];
        }
        values
    }

    /// Raises every edge weight `w_ij = −K_ij` to at least `fraction` times
    /// the mean |w_ij|, adjusting the diagonals so rows still sum to zero.
    /// Positive weights make a Dirichlet solve with a convex boundary a
    /// Tutte/Floater embedding, fold-free in exact arithmetic.
    #[allow(clippy::needless_range_loop)] // slot indexes both row_idx and values
    pub(crate) fn clamp_to_positive_weights(&self, values: &mut [f64], fraction: f64) {
        let n = self.vertex_count;
        let (mut sum, mut count) = (0.0, 0usize);
        for j in 0..n {
            for slot in self.col_ptr[j]..self.col_ptr[j + 1] - 1 {
                sum += values[slot].abs();
                count += 1;
            }
        }
        let floor = fraction * sum / count.max(1) as f64;
        for j in 0..n {
            for slot in self.col_ptr[j]..self.col_ptr[j + 1] - 1 {
                let weight = -values[slot];
                if weight < floor {
                    let raise = floor - weight;
                    values[slot] = -floor;
                    let i = self.row_idx[slot];
                    values[self.diag_slot(i)] += raise;
                    values[self.diag_slot(j)] += raise;
                }
            }
        }
    }

    /// Turns the rows and columns of the `fixed` vertices into identity rows
    /// (keeping their slots as explicit zeros, so the pattern does not change)
    /// and returns the right-hand side `[x | y]` (column-major, 2 columns) of
    /// the Dirichlet problem with `targets` at the fixed vertices.
    #[allow(clippy::needless_range_loop)] // slot indexes both row_idx and values
    pub(crate) fn apply_dirichlet(
        &self,
        values: &mut [f64],
        fixed: &[bool],
        targets: &[[f64; 2]],
    ) -> Vec<f64> {
        let n = self.vertex_count;
        let mut rhs = vec![0.0; 2 * n];
        for j in 0..n {
            let (start, end) = (self.col_ptr[j], self.col_ptr[j + 1] - 1);
            for slot in start..end {
                let i = self.row_idx[slot];
                let k = values[slot];
                match (fixed[i], fixed[j]) {
                    (false, true) => {
                        rhs[i] -= k * targets[j][0];
                        rhs[n + i] -= k * targets[j][1];
                    }
                    (true, false) => {
                        rhs[j] -= k * targets[i][0];
                        rhs[n + j] -= k * targets[i][1];
                    }
                    _ => {}
                }
                if fixed[i] || fixed[j] {
                    values[slot] = 0.0;
                }
            }
            if fixed[j] {
                values[end] = 1.0;
                rhs[j] = targets[j][0];
                rhs[n + j] = targets[j][1];
            }
        }
        rhs
    }
}

/// The first face containing the directed edge `a -> b` (for error messages).
fn first_face_with_edge(triangles: &[[u32; 3]], a: u32, b: u32) -> usize {
    triangles
        .iter()
        .position(|t| (0..3).any(|k| t[k] == a && t[(k + 1) % 3] == b))
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::icosphere;

    #[test]
    fn pattern_of_icosphere_has_one_slot_per_edge() {
        let (positions, triangles) = icosphere(2);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        let edges = triangles.len() * 3 / 2;
        assert_eq!(pattern.nnz(), edges + positions.len());
        for v in 0..positions.len() {
            let ring = pattern.ring(v);
            assert!(ring.len() == 5 || ring.len() == 6, "valence {}", ring.len());
        }
    }

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn assembled_rows_sum_to_zero() {
        let (positions, triangles) = icosphere(1);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        let couplings: Vec<[f64; 3]> = (0..triangles.len())
            .map(|f| [-(f as f64), -1.0, -2.5])
            .collect();
        let values = pattern.assemble(&triangles, &couplings);
        let mut row_sums = vec![0.0; positions.len()];
        for j in 0..positions.len() {
            for slot in pattern.col_ptr()[j]..pattern.col_ptr()[j + 1] {
                let i = pattern.row_idx()[slot];
                row_sums[i] += values[slot];
                if i != j {
                    row_sums[j] += values[slot];
                }
            }
        }
        for s in row_sums {
            assert!(s.abs() < 1e-9, "row sum {s}");
        }
    }

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn clamping_makes_weights_positive_and_keeps_rows_summing_to_zero() {
        let (positions, triangles) = icosphere(1);
        let pattern = MeshPattern::new(positions.len(), &triangles).unwrap();
        // Mixed signs: some edges get negative weights (K_ij > 0).
        let couplings: Vec<[f64; 3]> = (0..triangles.len())
            .map(|f| {
                if f % 3 == 0 {
                    [3.0, -1.0, -1.0]
                } else {
                    [-1.0, -1.0, -1.0]
                }
            })
            .collect();
        let mut values = pattern.assemble(&triangles, &couplings);
        assert!(
            values.iter().any(|&v| v > 0.0 && v < 10.0),
            "test needs a negative weight"
        );
        pattern.clamp_to_positive_weights(&mut values, 0.01);
        let mut row_sums = vec![0.0; positions.len()];
        for j in 0..positions.len() {
            for slot in pattern.col_ptr()[j]..pattern.col_ptr()[j + 1] {
                let i = pattern.row_idx()[slot];
                row_sums[i] += values[slot];
                if i != j {
                    assert!(
                        values[slot] < 0.0,
                        "edge ({i}, {j}) still has weight {}",
                        -values[slot]
                    );
                    row_sums[j] += values[slot];
                }
            }
        }
        assert!(row_sums.iter().all(|s| s.abs() < 1e-9), "{row_sums:?}");
    }

    #[test]
    fn open_mesh_is_rejected_with_face() {
        // A single triangle: no edge has an opposite.
        let err = MeshPattern::new(3, &[[0, 1, 2]]).unwrap_err();
        assert!(
            matches!(err, ParamError::BadConnectivity { face: 0, .. }),
            "{err}"
        );
        let err = MeshPattern::new(3, &[[0, 1, 5]]).unwrap_err();
        assert!(err.to_string().contains("out of range"), "{err}");
    }
}
