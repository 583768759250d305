//! Welding: merging vertices that share a position.
//!
//! STL files and many exporters store every triangle with its own three
//! corners, so a closed surface arrives as a soup of disconnected triangles.
//! Welding merges vertices whose coordinates are equal (`eps = 0`) or within
//! `eps` of each other (Euclidean distance). It is never applied implicitly:
//! merging can create non-manifold edges (thin walls, touching parts), so the
//! caller asks for it and validation judges the result.
//!
//! Determinism: vertices are visited in index order and each joins the first
//! earlier kept vertex within reach, so the output order is the order of first
//! occurrence and does not depend on hashing.

use std::collections::HashMap;

use crate::soup::{TriangleSoup, Vec3};

/// What welding did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WeldReport {
    /// Vertices before welding.
    pub vertices_before: usize,
    /// Vertices after welding.
    pub vertices_after: usize,
    /// Triangles removed because two of their corners merged.
    pub collapsed_faces: usize,
}

/// Merges vertices within `eps` (0 = bit-equal coordinates, with -0.0 equal to 0.0).
///
/// Triangles whose corners merge are dropped and counted. Non-finite positions
/// are never merged (each stays its own vertex, for validation to report).
/// A negative or NaN `eps` is treated as 0.
pub fn weld(soup: &TriangleSoup, eps: f64) -> (TriangleSoup, WeldReport) {
    let eps = if eps.is_finite() && eps > 0.0 {
        eps
    } else {
        0.0
    };
    let mut remap = vec![0u32; soup.positions.len()];
    let mut kept: Vec<Vec3> = Vec::new();
    if eps == 0.0 {
        let mut first: HashMap<[u64; 3], u32> = HashMap::with_capacity(soup.positions.len());
        for (i, p) in soup.positions.iter().enumerate() {
            let key = p.map(|c| if c == 0.0 { 0u64 } else { c.to_bits() });
            let key = [key.x, key.y, key.z];
            let finite = p.iter().all(|c| c.is_finite());
            let id = if finite {
                *first.entry(key).or_insert_with(|| {
                    kept.push(*p);
                    kept.len() as u32 - 1
                })
            } else {
                kept.push(*p);
                kept.len() as u32 - 1
            };
            remap[i] = id;
        }
    } else {
        // Uniform grid of cell size eps; a match is within the 27 neighbouring cells.
        let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
        let cell = |p: &Vec3| p.map(|c| (c / eps).floor() as i64);
        for (i, p) in soup.positions.iter().enumerate() {
            if !p.iter().all(|c| c.is_finite()) {
                kept.push(*p);
                remap[i] = kept.len() as u32 - 1;
                continue;
            }
            let c = cell(p);
            let mut found: Option<u32> = None;
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        if let Some(ids) = grid.get(&[c.x + dx, c.y + dy, c.z + dz]) {
                            for &k in ids {
                                if (kept[k as usize] - p).norm() <= eps
                                    && found.is_none_or(|f| k < f)
                                {
                                    found = Some(k);
                                }
                            }
                        }
                    }
                }
            }
            remap[i] = match found {
                Some(k) => k,
                None => {
                    kept.push(*p);
                    let k = kept.len() as u32 - 1;
                    grid.entry([c.x, c.y, c.z]).or_default().push(k);
                    k
                }
            };
        }
    }
    let mut collapsed = 0;
    let mut triangles = Vec::with_capacity(soup.triangles.len());
    for t in &soup.triangles {
        // Out-of-range indices are passed through for validation to report.
        let m = t.map(|i| remap.get(i as usize).copied().unwrap_or(u32::MAX));
        if m.contains(&u32::MAX) {
            triangles.push(*t);
        } else if m[0] == m[1] || m[1] == m[2] || m[0] == m[2] {
            collapsed += 1;
        } else {
            triangles.push(m);
        }
    }
    let report = WeldReport {
        vertices_before: soup.positions.len(),
        vertices_after: kept.len(),
        collapsed_faces: collapsed,
    };
    (TriangleSoup::new(kept, triangles), report)
}
