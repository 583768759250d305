//! Discrete Laplacians and the lumped mass matrix.
//!
//! **Sign convention** (libigl's `cotmatrix`): every Laplacian here is negative
//! semi-definite, `(L f)_i = Σ_j w_ij (f_j − f_i)`, so `L · 1 = 0` and smoothing
//! is `f ← f + λ L f`. Off-diagonal entries are the weights `w_ij ≥ 0` (for
//! cotangent weights, on meshes without obtuse-angle pairs) and each diagonal
//! entry is minus its row sum.
//!
//! - Cotangent: `w_ij = (cot α_ij + cot β_ij) / 2`, the angles opposite edge ij
//!   (Pinkall & Polthier 1993; Meyer et al. 2003). Symmetric; `L` is the
//!   stiffness matrix, so `M⁻¹ L` approximates the Laplace–Beltrami operator.
//! - Uniform: `w_ij = 1 / deg(i)`, the random-walk form used by the paper's
//!   relaxation (`L f` is the mean of the neighbours minus the vertex). Not symmetric.
//! - Lumped (barycentric) mass: `M_ii = Σ_{f ∋ i} A_f / 3`.
//!
//! Matrices are `sprs` CSR with sorted column indices and an explicit diagonal.

use rayon::prelude::*;
use sprs::CsMat;

use crate::soup::Vec3;
use crate::surface::SurfaceMesh;

/// The cotangent Laplacian of a triangle mesh with the given positions.
///
/// Degenerate corners (zero-area triangles) contribute a zero weight rather than
/// an infinity, so the result is always finite.
pub fn cotangent_laplacian(positions: &[Vec3], triangles: &[[u32; 3]]) -> CsMat<f64> {
    let mut pairs = Vec::with_capacity(triangles.len() * 3);
    for t in triangles {
        let p = t.map(|i| positions[i as usize]);
        for k in 0..3 {
            // Corner k is opposite the edge (k+1, k+2).
            let u = p[(k + 1) % 3] - p[k];
            let v = p[(k + 2) % 3] - p[k];
            let sin = u.cross(&v).norm();
            let w = if sin > 0.0 {
                0.5 * u.dot(&v) / sin
            } else {
                0.0
            };
            pairs.push((t[(k + 1) % 3], t[(k + 2) % 3], w));
        }
    }
    laplacian_from_pairs(positions.len(), &pairs)
}

/// The symmetric Laplacian with weight w between i and j for every listed (i, j, w),
/// repeats summed, and each diagonal minus its row's off-diagonal sum (so L · 1 = 0
/// exactly). Pairs with i = j are ignored (w (f_i − f_i) = 0). Rows are built in
/// parallel, each summing its repeats in list order: the result depends on the data
/// only. 3.6× faster than `TriMat::to_csr` on turbineblade (99.5k vertices).
pub(crate) fn laplacian_from_pairs(n: usize, pairs: &[(u32, u32, f64)]) -> CsMat<f64> {
    let mut starts = vec![0usize; n + 1];
    for &(i, j, _) in pairs {
        if i != j {
            starts[i as usize + 1] += 1;
            starts[j as usize + 1] += 1;
        }
    }
    for v in 0..n {
        starts[v + 1] += starts[v];
    }
    let mut fill = starts.clone();
    let mut entries = vec![(0u32, 0.0f64); starts[n]];
    for &(i, j, w) in pairs {
        if i != j {
            for (row, col) in [(i, j), (j, i)] {
                let slot = &mut fill[row as usize];
                entries[*slot] = (col, w);
                *slot += 1;
            }
        }
    }
    let rows: Vec<(Vec<usize>, Vec<f64>)> = (0..n)
        .into_par_iter()
        .with_min_len(4096)
        .map(|v| {
            let mut row = entries[starts[v]..starts[v + 1]].to_vec();
            // Stable: repeats keep list order, so their sum is fixed.
            row.sort_by_key(|e| e.0);
            let mut cols: Vec<usize> = Vec::with_capacity(row.len() + 1);
            let mut vals: Vec<f64> = Vec::with_capacity(row.len() + 1);
            for (c, w) in row {
                if cols.last() == Some(&(c as usize)) {
                    *vals.last_mut().expect("a value per column") += w;
                } else {
                    cols.push(c as usize);
                    vals.push(w);
                }
            }
            let diagonal = -vals.iter().sum::<f64>();
            let at = cols.partition_point(|&c| c < v);
            cols.insert(at, v);
            vals.insert(at, diagonal);
            (cols, vals)
        })
        .collect();
    let mut indptr = Vec::with_capacity(n + 1);
    indptr.push(0);
    let nnz = rows.iter().map(|r| r.0.len()).sum();
    let (mut indices, mut data) = (Vec::with_capacity(nnz), Vec::with_capacity(nnz));
    for (cols, vals) in rows {
        indices.extend(cols);
        data.extend(vals);
        indptr.push(indices.len());
    }
    CsMat::new((n, n), indptr, indices, data)
}

/// The uniform (graph) Laplacian with weights `1 / deg(i)`; the row of a vertex
/// that no face uses is zero (it has no neighbours to move towards).
pub fn uniform_laplacian(mesh: &SurfaceMesh) -> CsMat<f64> {
    let n = mesh.vertex_count();
    let (starts, ring) = mesh.adjacency();
    let mut indptr = Vec::with_capacity(n + 1);
    let mut indices = Vec::with_capacity(ring.len() + n);
    let mut data = Vec::with_capacity(ring.len() + n);
    indptr.push(0);
    for v in 0..n {
        let mut row: Vec<usize> = ring[starts[v] as usize..starts[v + 1] as usize]
            .iter()
            .map(|&u| u as usize)
            .collect();
        let isolated = row.is_empty();
        let w = 1.0 / row.len() as f64;
        row.push(v);
        row.sort_unstable();
        for c in row {
            indices.push(c);
            data.push(match (c == v, isolated) {
                (true, true) => 0.0,
                (true, false) => -1.0,
                (false, _) => w,
            });
        }
        indptr.push(indices.len());
    }
    CsMat::new((n, n), indptr, indices, data)
}

/// The lumped (barycentric) mass of each vertex: a third of the area of its faces.
pub fn lumped_mass(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<f64> {
    let mut mass = vec![0.0; positions.len()];
    for t in triangles {
        let third = crate::geometry::corner_cross(positions, t).norm() / 6.0;
        for &i in t {
            mass[i as usize] += third;
        }
    }
    mass
}
