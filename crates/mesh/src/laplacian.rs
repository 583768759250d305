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

use sprs::{CsMat, TriMat};

use crate::soup::Vec3;
use crate::validate::SphereMesh;

/// The cotangent Laplacian of a triangle mesh with the given positions.
///
/// Degenerate corners (zero-area triangles) contribute a zero weight rather than
/// an infinity, so the result is always finite.
pub fn cotangent_laplacian(positions: &[Vec3], triangles: &[[u32; 3]]) -> CsMat<f64> {
    let n = positions.len();
    let mut tri = TriMat::with_capacity((n, n), triangles.len() * 9);
    for t in triangles {
        let p = t.map(|i| positions[i as usize]);
        for k in 0..3 {
            // Corner k is opposite the edge (k+1, k+2).
            let (i, j) = (t[(k + 1) % 3] as usize, t[(k + 2) % 3] as usize);
            let u = p[(k + 1) % 3] - p[k];
            let v = p[(k + 2) % 3] - p[k];
            let sin = u.cross(&v).norm();
            let w = if sin > 0.0 {
                0.5 * u.dot(&v) / sin
            } else {
                0.0
            };
            tri.add_triplet(i, j, w);
            tri.add_triplet(j, i, w);
            tri.add_triplet(i, i, -w);
            tri.add_triplet(j, j, -w);
        }
    }
    tri.to_csr()
}

/// The uniform (graph) Laplacian with weights `1 / deg(i)`.
pub fn uniform_laplacian(mesh: &SphereMesh) -> CsMat<f64> {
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
        let w = 1.0 / row.len() as f64;
        row.push(v);
        row.sort_unstable();
        for c in row {
            indices.push(c);
            data.push(if c == v { -1.0 } else { w });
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
