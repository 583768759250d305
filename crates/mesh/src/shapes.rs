//! Procedural shapes: icospheres, subdivision and the bundled "planet".
//!
//! Unit tests, `data/` and the million-vertex benchmarks all need closed
//! genus-0 meshes that do not come from files. Everything here is
//! deterministic: the same call gives bit-identical output on any run, since
//! it uses only `+ − × ÷ √` and a fixed-seed integer generator.

use std::collections::HashMap;

use crate::geometry::surface_centroid;
use crate::soup::{TriangleSoup, Vec3};

/// The regular icosahedron, inscribed in the unit sphere, faces counter-clockwise outward.
pub fn icosahedron() -> TriangleSoup {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let raw = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let positions = raw.iter().map(|p| Vec3::from(*p).normalize()).collect();
    let triangles = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    TriangleSoup::new(positions, triangles)
}

/// Splits every triangle into four at its edge midpoints (not projected).
///
/// The original vertices keep their ids; each edge's midpoint is appended in the
/// order the edges are first met. Subdivision keeps a closed mesh closed and its
/// genus unchanged: `V' = V + E`, `F' = 4F`.
pub fn midpoint_subdivide(soup: &TriangleSoup) -> TriangleSoup {
    let mut positions = soup.positions.clone();
    let mut midpoint: HashMap<(u32, u32), u32> =
        HashMap::with_capacity(soup.triangles.len() * 3 / 2);
    let mut triangles = Vec::with_capacity(soup.triangles.len() * 4);
    for t in &soup.triangles {
        let mut m = [0u32; 3];
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let key = (a.min(b), a.max(b));
            m[k] = *midpoint.entry(key).or_insert_with(|| {
                let p = (soup.positions[a as usize] + soup.positions[b as usize]) * 0.5;
                positions.push(p);
                positions.len() as u32 - 1
            });
        }
        triangles.push([t[0], m[0], m[2]]);
        triangles.push([t[1], m[1], m[0]]);
        triangles.push([t[2], m[2], m[1]]);
        triangles.push(m);
    }
    TriangleSoup::new(positions, triangles)
}

/// The icosphere of the given level: the icosahedron subdivided `level` times,
/// every vertex projected onto the unit sphere. `V = 10·4^level + 2`
/// (level 5: 10,242 vertices).
pub fn icosphere(level: u32) -> TriangleSoup {
    let mut soup = icosahedron();
    for _ in 0..level {
        soup = midpoint_subdivide(&soup);
        for p in &mut soup.positions {
            *p = p.normalize();
        }
    }
    soup
}

/// The geodesic sphere of the given frequency: every icosahedron face cut into
/// `frequency²` triangles by a triangular grid, every vertex projected onto the
/// unit sphere. `V = 10·frequency² + 2`, so it reaches sizes between the
/// icosphere levels (frequency 45: 20,252 vertices); frequency 2^L has level L's
/// vertex and face counts.
pub fn geodesic_sphere(frequency: u32) -> TriangleSoup {
    let f = frequency.max(1);
    let ico = icosahedron();
    let corner = |v: u32| ico.positions[v as usize];
    let mut positions = ico.positions.clone();
    // Appends the grid point p (a flat barycentric combination) projected onto the
    // sphere and returns its id.
    let project = |positions: &mut Vec<Vec3>, p: Vec3| {
        positions.push(p.normalize());
        positions.len() as u32 - 1
    };
    // Edge points by (lower id, higher id, steps from the lower), shared by the two
    // faces of the edge; computed from that canonical form, so the same bits either way.
    let mut edge_points: HashMap<(u32, u32, u32), u32> = HashMap::new();
    let mut triangles = Vec::with_capacity(20 * (f * f) as usize);
    let scale = 1.0 / f64::from(f);
    for t in &ico.triangles {
        let [a, b, c] = *t;
        let mut edge_point = |positions: &mut Vec<Vec3>, from: u32, to: u32, step: u32| {
            let (lo, hi, s) = if from < to {
                (from, to, step)
            } else {
                (to, from, f - step)
            };
            *edge_points.entry((lo, hi, s)).or_insert_with(|| {
                let p = (corner(lo) * f64::from(f - s) + corner(hi) * f64::from(s)) * scale;
                project(positions, p)
            })
        };
        // Grid point (i, j): i steps towards b, j towards c.
        let mut grid = vec![0u32; ((f + 1) * (f + 2) / 2) as usize];
        let slot = |i: u32, j: u32| (j * (f + 1) - j * (j.saturating_sub(1)) / 2 + i) as usize;
        for j in 0..=f {
            for i in 0..=f - j {
                let id = match (i, j) {
                    (0, 0) => a,
                    _ if i == f => b,
                    _ if j == f => c,
                    (_, 0) => edge_point(&mut positions, a, b, i),
                    (0, _) => edge_point(&mut positions, a, c, j),
                    _ if i + j == f => edge_point(&mut positions, b, c, j),
                    _ => {
                        let p = (corner(a) * f64::from(f - i - j)
                            + corner(b) * f64::from(i)
                            + corner(c) * f64::from(j))
                            * scale;
                        project(&mut positions, p)
                    }
                };
                grid[slot(i, j)] = id;
            }
        }
        for j in 0..f {
            for i in 0..f - j {
                triangles.push([grid[slot(i, j)], grid[slot(i + 1, j)], grid[slot(i, j + 1)]]);
                if i + j + 1 < f {
                    triangles.push([
                        grid[slot(i + 1, j)],
                        grid[slot(i + 1, j + 1)],
                        grid[slot(i, j + 1)],
                    ]);
                }
            }
        }
    }
    TriangleSoup::new(positions, triangles)
}

/// `soup` with every vertex moved along its direction from the surface centroid by
/// a uniform random distance in ±`amplitude` × the mean edge length, from `seed`.
///
/// The scaling benchmarks use it to give million-vertex subdivisions (whose faces are
/// flat) a radius signal with many extrema; the probes use it to reproduce them.
pub fn with_radial_noise(mut soup: TriangleSoup, amplitude: f64, seed: u64) -> TriangleSoup {
    let centre = surface_centroid(&soup.positions, &soup.triangles);
    let mut total = 0.0;
    for t in &soup.triangles {
        for k in 0..3 {
            total +=
                (soup.positions[t[k] as usize] - soup.positions[t[(k + 1) % 3] as usize]).norm();
        }
    }
    let mean_edge = total / (3 * soup.triangles.len().max(1)) as f64;
    let mut rng = SplitMix64::new(seed);
    for p in &mut soup.positions {
        let d = *p - centre;
        let r = d.norm();
        if r > 0.0 {
            *p += d / r * (amplitude * mean_edge * (2.0 * rng.next_f64() - 1.0));
        }
    }
    soup
}

/// SplitMix64: a tiny, fixed, well-mixed generator, so generated data never
/// changes with a dependency's version.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// A uniform f64 in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A uniformly random unit vector.
    pub fn unit_vector(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(
                2.0 * self.next_f64() - 1.0,
                2.0 * self.next_f64() - 1.0,
                2.0 * self.next_f64() - 1.0,
            );
            let n2 = v.norm_squared();
            if n2 > 1e-6 && n2 <= 1.0 {
                return v / n2.sqrt();
            }
        }
    }
}

/// One scale of the planet's relief: `count` bumps of angular radius `radius`
/// (chord length) and height up to `amplitude` (signed at random).
#[derive(Clone, Copy, Debug)]
pub struct BumpScale {
    /// Number of bumps.
    pub count: usize,
    /// Chord radius of each bump.
    pub radius: f64,
    /// Largest height of a bump, relative to the unit radius.
    pub amplitude: f64,
}

/// The scales of [`planet`]: continents, hills, rough detail and grain.
pub const PLANET_SCALES: [BumpScale; 4] = [
    BumpScale {
        count: 12,
        radius: 0.9,
        amplitude: 0.12,
    },
    BumpScale {
        count: 80,
        radius: 0.3,
        amplitude: 0.04,
    },
    BumpScale {
        count: 400,
        radius: 0.1,
        amplitude: 0.012,
    },
    BumpScale {
        count: 1500,
        radius: 0.07,
        amplitude: 0.005,
    },
];

/// Amplitude of the per-vertex grain added on top of the bumps, like scanner noise.
pub const PLANET_GRAIN: f64 = 0.0015;

/// The bundled demo mesh: an icosphere whose radius is displaced by bumps at the
/// [`PLANET_SCALES`], placed from a fixed seed, plus a per-vertex grain of up
/// to [`PLANET_GRAIN`]. Its radius signal has a known multi-scale structure,
/// which is what EMD should separate.
///
/// Each bump is the compactly supported `(1 − (d/r)²)³`, so every vertex
/// moves along its own direction and the mesh stays star-shaped (fold-free).
pub fn planet(level: u32, seed: u64) -> TriangleSoup {
    let mut soup = icosphere(level);
    let mut rng = SplitMix64::new(seed);
    let mut bumps: Vec<(Vec3, f64, f64)> = Vec::new();
    for scale in PLANET_SCALES {
        for _ in 0..scale.count {
            let centre = rng.unit_vector();
            let height = scale.amplitude * (2.0 * rng.next_f64() - 1.0);
            bumps.push((centre, scale.radius, height));
        }
    }
    for p in &mut soup.positions {
        let mut r = 1.0;
        for (centre, radius, height) in &bumps {
            let d2 = (*p - centre).norm_squared() / (radius * radius);
            if d2 < 1.0 {
                let s = 1.0 - d2;
                r += height * s * s * s;
            }
        }
        r += PLANET_GRAIN * (2.0 * rng.next_f64() - 1.0);
        *p *= r;
    }
    soup
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radial_noise_moves_each_vertex_radially_within_its_bound() {
        let soup = icosphere(3);
        let mean_edge = {
            let t = &soup.triangles[0];
            (soup.positions[t[0] as usize] - soup.positions[t[1] as usize]).norm()
        };
        let noisy = with_radial_noise(soup.clone(), 0.2, 7);
        assert_eq!(noisy.triangles, soup.triangles);
        let mut moved = 0;
        for (p, q) in soup.positions.iter().zip(&noisy.positions) {
            // The icosphere's centroid is the origin: displacements are radial.
            let d = q - p;
            assert!(d.cross(p).norm() <= 1e-12, "not radial: {d:?}");
            // Edges of a subdivided icosahedron differ by under 30% from the first.
            assert!(d.norm() <= 0.2 * 1.3 * mean_edge);
            moved += usize::from(d.norm() > 0.0);
        }
        assert!(moved > soup.positions.len() * 9 / 10);
        let again = with_radial_noise(soup.clone(), 0.2, 7);
        assert_eq!(again.positions, noisy.positions, "fixed seed");
        assert_ne!(with_radial_noise(soup, 0.2, 8).positions, noisy.positions);
    }

    #[test]
    fn geodesic_spheres_are_closed_genus_0_with_outward_faces_at_any_frequency() {
        for f in [1, 2, 3, 7, 45] {
            let soup = geodesic_sphere(f);
            let (v, t) = (10 * f * f + 2, 20 * f * f);
            assert_eq!(
                (soup.positions.len(), soup.triangles.len()),
                (v as usize, t as usize)
            );
            let mesh = crate::SphereMesh::from_soup(soup.clone())
                .unwrap_or_else(|e| panic!("frequency {f}: {e}"));
            assert_eq!(mesh.positions().len(), v as usize);
            for p in &soup.positions {
                assert!((p.norm() - 1.0).abs() < 1e-12);
            }
            for tri in &soup.triangles {
                let [a, b, c] = tri.map(|i| soup.positions[i as usize]);
                assert!(
                    (b - a).cross(&(c - a)).dot(&(a + b + c)) > 0.0,
                    "inward face"
                );
            }
        }
        // Frequency 2^L has level L's vertex and face counts.
        let (geodesic, ico) = (geodesic_sphere(4), icosphere(2));
        assert_eq!(
            (geodesic.positions.len(), geodesic.triangles.len()),
            (ico.positions.len(), ico.triangles.len())
        );
    }
}
