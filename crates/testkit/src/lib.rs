//! Procedural fixtures shared by empiquency's tests and benchmarks: icosphere and
//! geodesic-sphere meshes, perturbed spheres, real spherical harmonics, the
//! band-separation signal and its score, and seeded pseudo-random sequences.
//!
//! Why a crate: every test and bench that scores a decomposition must use the same
//! definitions, and none of them needs files, so they live here, below the crates
//! that read files and outside the crates users depend on (`publish = false`).
//!
//! ```
//! let mesh = empiq_testkit::icosphere(3);
//! let fine = empiq_testkit::normalised_band(mesh.positions(), |p| {
//!     empiq_testkit::real_harmonic(8, 3, p)
//! });
//! assert!((empiq_testkit::rms(&fine) - 1.0).abs() < 1e-12);
//! ```

use empiq_mesh::{SphereMesh, SpherePositions, SurfaceMesh, TriangleSoup, Vec3, shapes};

/// A validated icosphere of the given level (level 5 = 10,242 vertices).
pub fn icosphere(level: u32) -> SphereMesh {
    SphereMesh::from_soup(shapes::icosphere(level)).expect("icosphere is a valid sphere mesh")
}

/// A validated geodesic sphere of the given frequency (45 = 20,252 vertices).
pub fn geodesic_sphere(frequency: u32) -> SphereMesh {
    SphereMesh::from_soup(shapes::geodesic_sphere(frequency))
        .expect("a geodesic sphere is a valid sphere mesh")
}

/// The same connectivity with new positions.
pub fn with_positions(mesh: &SphereMesh, positions: Vec<Vec3>) -> SphereMesh {
    SphereMesh::from_soup(TriangleSoup {
        positions,
        triangles: mesh.triangles().to_vec(),
    })
    .expect("same connectivity stays valid")
}

/// Points of a unit sphere moved radially to `1 + amplitude · sin 5x · sin 4y ·
/// sin 3z`: a smooth bumpy blob whose cotangent weights are graded, for tests
/// that need a shape which is not a sphere but whose signal does not matter.
pub fn radially_bumped(points: &[Vec3], amplitude: f64) -> Vec<Vec3> {
    points.iter().map(|p| p * bump(p, amplitude)).collect()
}

/// The radius [`radially_bumped`] gives the unit point `p`.
pub fn bump(p: &Vec3, amplitude: f64) -> f64 {
    1.0 + amplitude * (5.0 * p.x).sin() * (4.0 * p.y).sin() * (3.0 * p.z).sin()
}

/// An icosphere with smooth radial bumps and a small smooth tangential shear, so that
/// no two vertices are antipodal and the radius is generic (no ties). Returns the bumpy
/// mesh and its sphere (the normalised positions).
pub fn bumpy_sphere(level: u32, amplitude: f64) -> (SphereMesh, SpherePositions) {
    let base = icosphere(level);
    let positions: Vec<Vec3> = base
        .positions()
        .iter()
        .map(|p| {
            let shear = Vec3::new(
                0.05 * (3.0 * p.y).sin(),
                0.04 * (2.0 * p.z + 0.3).cos(),
                0.03 * (5.0 * p.x).sin(),
            );
            let u = (p + shear).normalize();
            let r = 1.0
                + amplitude
                    * ((7.0 * u.x).sin() * (5.0 * u.y + 0.2).cos() + 0.5 * (11.0 * u.z).sin())
                + 0.3 * amplitude * (3.0 * u.x + 2.0 * u.y).cos();
            r * u
        })
        .collect();
    let sphere = SpherePositions::from_directions(&positions).expect("finite, non-zero radii");
    (with_positions(&base, positions), sphere)
}

/// A 10k-class proxy of a scanned head (david: 10,671 vertices, 78 radius maxima at
/// the first sift): the bumpy sphere of `level` with a finer ripple of relative
/// amplitude `ripple`, which sets how many extrema the first IMF has.
pub fn detailed_sphere(level: u32, ripple: f64) -> (SphereMesh, SpherePositions) {
    let (mesh, sphere) = bumpy_sphere(level, 0.04);
    let positions = mesh
        .positions()
        .iter()
        .zip(sphere.iter())
        .map(|(p, u)| {
            p * (1.0
                + ripple
                    * ((13.0 * u.x + 1.0).sin() * (11.0 * u.y).sin() * (9.0 * u.z + 0.5).cos()))
        })
        .collect();
    (with_positions(&mesh, positions), sphere)
}

/// Associated Legendre function P_l^m(x) (Condon–Shortley phase) by the stable
/// three-term recurrence in l, started from P_m^m and P_{m+1}^m.
pub fn legendre(l: u32, m: u32, x: f64) -> f64 {
    assert!(m <= l && (-1.0..=1.0).contains(&x));
    let s = (1.0 - x * x).max(0.0).sqrt();
    let mut pmm = 1.0;
    for k in 1..=m {
        pmm *= -((2 * k - 1) as f64) * s;
    }
    if l == m {
        return pmm;
    }
    let mut pm1 = x * (2 * m + 1) as f64 * pmm;
    let mut pm2 = pmm;
    for ll in m + 2..=l {
        let next = ((2 * ll - 1) as f64 * x * pm1 - (ll + m - 1) as f64 * pm2) / (ll - m) as f64;
        pm2 = pm1;
        pm1 = next;
    }
    pm1
}

/// Real spherical harmonic of degree l and order m ≥ 0 (cosine type), up to a constant.
pub fn real_harmonic(l: u32, m: u32, p: &Vec3) -> f64 {
    let u = p.normalize();
    let phi = u.y.atan2(u.x);
    legendre(l, m, u.z.clamp(-1.0, 1.0)) * (m as f64 * phi).cos()
}

/// `f` on the vertices, scaled to RMS 1.
pub fn normalised_band(points: &[Vec3], f: impl Fn(&Vec3) -> f64) -> Vec<f64> {
    let v: Vec<f64> = points.iter().map(f).collect();
    let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    v.into_iter().map(|x| x / rms).collect()
}

/// The band test: x = 1 + 0.05·Y24^12 + 0.2·Y5^2 with each band at RMS 1.
pub struct BandSignal {
    /// The full signal.
    pub signal: Vec<f64>,
    /// Its fine component 0.05·Ŷ24^12.
    pub fine: Vec<f64>,
}

/// 1 + `fine` + 0.2·Ŷ5^2: a fine component over the band tests' coarse band.
fn over_the_coarse_band(points: &[Vec3], fine: &[f64]) -> Vec<f64> {
    let coarse = normalised_band(points, |p| real_harmonic(5, 2, p));
    fine.iter()
        .zip(&coarse)
        .map(|(f, c)| 1.0 + f + 0.2 * c)
        .collect()
}

/// Builds the band signal on the given sphere points.
pub fn band_signal(points: &[Vec3]) -> BandSignal {
    let fine: Vec<f64> = normalised_band(points, |p| real_harmonic(24, 12, p))
        .iter()
        .map(|x| 0.05 * x)
        .collect();
    BandSignal {
        signal: over_the_coarse_band(points, &fine),
        fine,
    }
}

/// The mode-mixing test: a fine band present on one hemisphere only, tapered
/// smoothly across the equator, over a coarse band everywhere:
/// x = 1 + 0.05·w(z)·Ŷ30^15 + 0.2·Ŷ5^2, with w rising from 0 at z = −0.25 to 1 at
/// z = 0.25 (a smoothstep) and each band at RMS 1 before scaling.
pub struct MixingSignal {
    /// The full signal.
    pub signal: Vec<f64>,
    /// Its windowed fine component 0.05·w·Ŷ30^15.
    pub fine: Vec<f64>,
    /// The window w per vertex.
    pub window: Vec<f64>,
}

/// Builds the mode-mixing signal on the given sphere points.
pub fn mixing_signal(points: &[Vec3]) -> MixingSignal {
    let window: Vec<f64> = points
        .iter()
        .map(|p| {
            let t = ((p.normalize().z + 0.25) / 0.5).clamp(0.0, 1.0);
            t * t * (3.0 - 2.0 * t)
        })
        .collect();
    let fine: Vec<f64> = normalised_band(points, |p| real_harmonic(30, 15, p))
        .iter()
        .zip(&window)
        .map(|(f, w)| 0.05 * w * f)
        .collect();
    MixingSignal {
        signal: over_the_coarse_band(points, &fine),
        fine,
        window,
    }
}

/// How well IMF 1 holds the windowed fine band: (its correlation with the band,
/// the share of its energy on the vertices where the band is absent (w = 0),
/// its regression amplitude on the band, 1 when the band is all there).
pub fn mixing_score(imf1: Option<&[f64]>, signal: &MixingSignal) -> (f64, f64, f64) {
    let Some(imf1) = imf1 else {
        return (0.0, 0.0, 0.0);
    };
    let total: f64 = imf1.iter().map(|x| x * x).sum();
    let outside: f64 = imf1
        .iter()
        .zip(&signal.window)
        .filter(|&(_, &w)| w == 0.0)
        .map(|(x, _)| x * x)
        .sum();
    let fine_energy: f64 = signal.fine.iter().map(|x| x * x).sum();
    let along: f64 = imf1.iter().zip(&signal.fine).map(|(a, b)| a * b).sum();
    let leak = if total > 0.0 { outside / total } else { 0.0 };
    (correlation(imf1, &signal.fine), leak, along / fine_energy)
}

/// Pearson correlation of two equally long vectors.
pub fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += (x - ma) * (y - mb);
        aa += (x - ma) * (x - ma);
        bb += (y - mb) * (y - mb);
    }
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab / (aa * bb).sqrt()
    }
}

/// RMS of a vector.
pub fn rms(a: &[f64]) -> f64 {
    (a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64).sqrt()
}

/// The band score: (correlation of IMF 1 with the fine band, RMS(IMF 1) / RMS(fine
/// band)); (0, 0) when there is no IMF 1.
pub fn band_score(imf1: Option<&[f64]>, fine: &[f64]) -> (f64, f64) {
    match imf1 {
        Some(imf) => (correlation(imf, fine), rms(imf) / rms(fine)),
        None => (0.0, 0.0),
    }
}

/// A rotation about a generic axis.
pub fn rotation() -> nalgebra::Rotation3<f64> {
    nalgebra::Rotation3::from_axis_angle(
        &nalgebra::Unit::new_normalize(Vec3::new(0.3, -0.8, 0.52)),
        1.234,
    )
}

/// A deterministic pseudo-random sequence in [−1, 1) (splitmix64), for fixtures.
pub fn noise(seed: u64, n: usize) -> Vec<f64> {
    let mut state = seed;
    (0..n)
        .map(|_| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}

/// A smooth random field: a few low-degree harmonics with seeded weights, plus a small
/// vertex noise.
pub fn smooth_random_field(points: &[Vec3], seed: u64, noise_level: f64) -> Vec<f64> {
    let w = noise(seed, 12);
    let jitter = noise(seed ^ 0xABCD, points.len());
    points
        .iter()
        .zip(jitter)
        .map(|(p, j)| {
            let u = p.normalize();
            w[0] * (3.0 * u.x + w[1]).sin()
                + w[2] * (4.0 * u.y + w[3]).cos()
                + w[4] * (5.0 * u.z + w[5]).sin()
                + w[6] * real_harmonic(6, 3, &u) * 0.1
                + w[7] * (9.0 * (u.x + u.y) + w[8]).sin() * 0.3
                + noise_level * j
        })
        .collect()
}

/// A torus of revolution (major radius 1, minor radius 0.4) from a jittered
/// `around × across` grid of its angles: each grid angle moves by up to
/// `jitter` of a cell, seeded, and the cells are split into two triangles,
/// counter-clockwise seen from outside. Returns the mesh and each vertex's
/// angles (u around the axis, v around the tube), in radians.
pub fn jittered_torus(
    around: usize,
    across: usize,
    jitter: f64,
    seed: u64,
) -> (SurfaceMesh, Vec<(f64, f64)>) {
    let mut rng = shapes::SplitMix64::new(seed);
    let tau = std::f64::consts::TAU;
    let (du, dv) = (tau / around as f64, tau / across as f64);
    let mut angles = Vec::with_capacity(around * across);
    for i in 0..around {
        for j in 0..across {
            let u = (i as f64 + jitter * (rng.next_f64() - 0.5)) * du;
            let v = (j as f64 + jitter * (rng.next_f64() - 0.5)) * dv;
            angles.push((u, v));
        }
    }
    let positions = angles
        .iter()
        .map(|&(u, v)| {
            let ring = 1.0 + 0.4 * v.cos();
            Vec3::new(ring * u.cos(), ring * u.sin(), 0.4 * v.sin())
        })
        .collect();
    let id = |i: usize, j: usize| ((i % around) * across + j % across) as u32;
    let mut triangles = Vec::with_capacity(2 * around * across);
    for i in 0..around {
        for j in 0..across {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    let mesh = SurfaceMesh::from_soup(TriangleSoup::new(positions, triangles))
        .expect("a jittered torus grid is an edge-manifold surface");
    (mesh, angles)
}

/// The faces of `mesh` whose three vertices all pass `keep`, as a mesh of
/// their own with the vertices renumbered in order (an open patch cut from
/// a closed surface); also returns each kept vertex's index in `mesh`.
pub fn cut(mesh: &SurfaceMesh, keep: impl Fn(&Vec3) -> bool) -> (SurfaceMesh, Vec<u32>) {
    let kept: Vec<bool> = mesh.positions().iter().map(&keep).collect();
    let triangles: Vec<[u32; 3]> = mesh
        .triangles()
        .iter()
        .filter(|t| t.iter().all(|&v| kept[v as usize]))
        .copied()
        .collect();
    let mut used = vec![false; mesh.vertex_count()];
    for t in &triangles {
        for &v in t {
            used[v as usize] = true;
        }
    }
    let original: Vec<u32> = (0..mesh.vertex_count() as u32)
        .filter(|&v| used[v as usize])
        .collect();
    let mut local = vec![u32::MAX; mesh.vertex_count()];
    for (i, &v) in original.iter().enumerate() {
        local[v as usize] = i as u32;
    }
    let positions = original
        .iter()
        .map(|&v| mesh.positions()[v as usize])
        .collect();
    let triangles = triangles
        .iter()
        .map(|t| t.map(|v| local[v as usize]))
        .collect();
    let patch = SurfaceMesh::from_soup(TriangleSoup::new(positions, triangles))
        .expect("faces of a surface are a surface");
    (patch, original)
}

/// Vertices at most `rings` edges from a boundary vertex (those of the open
/// edges: an edge with one face).
pub fn near_boundary(mesh: &SurfaceMesh, rings: usize) -> Vec<bool> {
    let mut count = std::collections::HashMap::new();
    for t in mesh.triangles() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_insert(0u32) += 1;
        }
    }
    let mut near = vec![false; mesh.vertex_count()];
    let mut frontier: Vec<u32> = Vec::new();
    for (&(a, b), &c) in &count {
        if c == 1 {
            for v in [a, b] {
                if !near[v as usize] {
                    near[v as usize] = true;
                    frontier.push(v);
                }
            }
        }
    }
    for _ in 0..rings {
        let mut next = Vec::new();
        for &v in &frontier {
            for &u in mesh.neighbours(v) {
                if !near[u as usize] {
                    near[u as usize] = true;
                    next.push(u);
                }
            }
        }
        frontier = next;
    }
    near
}
