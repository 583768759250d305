//! The benchmark meshes that no file holds: midpoint subdivisions of corpus
//! meshes, with small fixed-seed noise for the scaling cases.
//!
//! The largest real mesh has 134k vertices, so million-vertex figures come from
//! subdividing one (midpoint subdivision keeps a mesh closed and genus 0;
//! `V' = V + E`). Subdivided faces are flat, which leaves the radius signal with
//! few extrema; the scaling cases need noise "so that the first IMFs have many
//! extrema": every vertex moves along its direction from the surface centroid
//! by up to ±[`NOISE_AMPLITUDE`] × the mean edge length, from a fixed seed.
//! Measured on igea's radius: 0.01 leaves 554 extrema at 134k vertices and
//! 894 at 537k; 0.2 gives about 6,500 and 25,000 ("tens of thousands").

use anyhow::{Context, Result};
use empiquency::mesh::{SphereMesh, TriangleSoup, shapes};

/// Largest radial displacement, as a fraction of the mean edge length.
pub const NOISE_AMPLITUDE: f64 = 0.2;
/// The seed of the noise.
pub const NOISE_SEED: u64 = 0x00E3_B1C0_2026;

/// Reads and validates a shared-corpus mesh (a path below `../shared/data`).
pub fn corpus_soup(relative: &str) -> Result<TriangleSoup> {
    let path = empiq_corpus::shared_data_dir().join(relative);
    Ok(empiquency::io::read_mesh(&path)
        .with_context(|| format!("benchmark mesh {}", path.display()))?
        .soup)
}

/// `soup` midpoint-subdivided `times` times.
pub fn subdivided(soup: TriangleSoup, times: u32) -> TriangleSoup {
    (0..times).fold(soup, |s, _| shapes::midpoint_subdivide(&s))
}

/// `soup` with radial noise of [`NOISE_AMPLITUDE`] mean edge lengths from [`NOISE_SEED`].
pub fn with_noise(soup: TriangleSoup) -> TriangleSoup {
    shapes::with_radial_noise(soup, NOISE_AMPLITUDE, NOISE_SEED)
}

/// Validates a generated mesh.
pub fn validated(soup: TriangleSoup) -> Result<SphereMesh> {
    SphereMesh::from_soup(soup).context("a generated benchmark mesh failed validation")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subdivision_and_noise_keep_a_closed_genus_0_mesh() {
        let base = shapes::icosphere(1);
        let fine = subdivided(base.clone(), 2);
        // V' = V + E twice: 42 -> 162 -> 642.
        assert_eq!(fine.vertex_count(), 642);
        let noisy = with_noise(fine.clone());
        assert_eq!(noisy.triangles, fine.triangles);
        let moved = noisy
            .positions
            .iter()
            .zip(&fine.positions)
            .filter(|(a, b)| a != b)
            .count();
        assert!(moved > 600, "{moved} vertices moved");
        let mesh = validated(noisy.clone()).unwrap();
        assert_eq!(mesh.vertex_count(), 642);
        assert_eq!(with_noise(fine).positions, noisy.positions, "fixed seed");
    }
}
