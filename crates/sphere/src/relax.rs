//! Damped Laplacian relaxation on the sphere, the scheme of the mesh-EMD
//! paper (its eq. 4–6): `G' = (1 − η) G + η (L_avg G)` with `(L_avg G)_v`
//! the plain average of the 1-ring of `v` (weights `1/|adj(v)|`), every
//! vertex pushed back onto the unit sphere after its update, and the vertex
//! centroid re-centred after every sweep.
//!
//! Why it is kept beside FLASH: it is the paper's method, so results can be
//! compared with it. It is not the default because it is not guaranteed to
//! end fold-free, and, as Saba, Yavneh, Gotsman & Sheffer ("Practical
//! spherical embedding of manifold triangle meshes", SMI 2005) show, left
//! alone it collapses all vertices to a point; the re-centring counters that.
//!
//! Start ([`RelaxStart`]), which the paper leaves open:
//! - `Central`: central projection `(x − c)/|x − c|` of the vertices around
//!   their vertex centroid `c` (a vertex exactly at `c` starts at `+z`);
//! - `Multilevel` (default): the same relaxation is first run on a hierarchy
//!   of coarser graphs and its result prolonged level by level (below); the
//!   mesh's own sweeps then start from that prolongation. Plain relaxation
//!   removes a fold of extent `d` edges in about `d²` sweeps (lion: about
//!   20,000 Gauss-Seidel sweeps), a coarse level needs a quarter of the
//!   sweeps per halving of `d` at a quarter of the cost each.
//!
//! Hierarchy: a coarse level is the quotient graph of a partition of the
//! fine vertices into aggregates. Roots are a maximal independent set picked
//! greedily in vertex order; every other vertex joins the aggregate of its
//! lowest-numbered root neighbour; two aggregates are adjacent when a fine
//! edge joins them (a contraction of connected sets, so the coarse graph is
//! again planar). Coarsening stops at [`COARSEST_VERTICES`] vertices or when
//! a level shrinks by less than a quarter. The coarsest level starts from
//! the central projection of its roots' surface positions. Prolongation: a
//! root takes its aggregate's point, any other vertex the normalised sum of
//! the points of the aggregates of itself and its 1-ring. Each coarse level
//! is relaxed (same update, same sweep order) until its change is at most
//! `tolerance` or [`COARSE_MAX_SWEEPS`] sweeps; flips are not counted there
//! (a quotient graph has no faces).
//!
//! Sweeps: Gauss-Seidel (in vertex order, serial, as in the paper) or Jacobi
//! (every vertex from the previous iterate, in parallel with rayon; bit
//! identical to a serial Jacobi run because each vertex's value is computed
//! alone and the centroid uses a chunked sum).
//!
//! Stopping rule (on the mesh itself): after sweep `k`,
//! `change = max_v |G_v^k − G_v^{k−1}|` (including the re-centring). When
//! `change <= tolerance`, the flipped faces are counted (at most once every
//! [`FLIP_CHECK_EVERY`] sweeps, an O(F) pass); when there are none, stop
//! (`converged`). Otherwise continue to `max_iters` and return
//! `converged = false`. Every decision depends on the sweep count and the
//! iterate only, so the run is deterministic.
//!
//! Collapse diagnostic: the spread is the smallest eigenvalue of the second
//! moment `Σ G Gᵀ / n` (1/3 for a uniform sphere, 0 when the vertices lie on
//! a great circle or a point). It is sampled every 25 sweeps of the mesh's
//! own relaxation; collapse is reported when the final spread is below half
//! its largest sample and the last two samples still decreased.

use empiq_mesh::Vec3;
use rayon::prelude::*;

use crate::pattern::MeshPattern;
use crate::{RelaxOptions, RelaxStart, Sweep};
use empiq_mesh::sums::{chunked_sum_of, chunked_sum_vec3};

/// Sweeps between spread samples.
const SPREAD_SAMPLE_EVERY: usize = 25;
/// At least this many sweeps between two flip counts.
pub(crate) const FLIP_CHECK_EVERY: usize = 16;
/// Coarsening stops at or below this many vertices.
pub(crate) const COARSEST_VERTICES: usize = 200;
/// Sweep cap on the coarsest level.
pub(crate) const COARSEST_MAX_SWEEPS: usize = 2000;
/// Sweep cap on the other coarse levels (they start from a prolongation).
pub(crate) const COARSE_SWEEPS: usize = 50;

/// Result of the relaxation.
pub(crate) struct RelaxOutput {
    /// Unit vectors, one per vertex.
    pub sphere: Vec<Vec3>,
    /// Sweeps run on the mesh itself.
    pub iterations: usize,
    /// The stopping rule was met.
    pub converged: bool,
    /// Last sweep's max displacement.
    pub final_change: f64,
    /// Spread collapse detected (see module docs).
    pub collapse_detected: bool,
}

/// Smallest eigenvalue of `Σ p pᵀ / n`.
pub(crate) fn spread(points: &[Vec3]) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    let moment = chunked_sum_of(points, nalgebra::Matrix3::zeros(), |p| p * p.transpose())
        / points.len() as f64;
    moment.symmetric_eigenvalues().min()
}

/// A graph in compressed rows: the 1-ring of `v` is
/// `neighbours[offsets[v]..offsets[v + 1]]`, sorted ascending.
struct Rings {
    offsets: Vec<usize>,
    neighbours: Vec<u32>,
}

impl Rings {
    fn of_pattern(pattern: &MeshPattern) -> Self {
        let n = pattern.vertex_count();
        let mut offsets = Vec::with_capacity(n + 1);
        let mut neighbours = Vec::new();
        offsets.push(0);
        for v in 0..n {
            neighbours.extend_from_slice(pattern.ring(v));
            offsets.push(neighbours.len());
        }
        Self {
            offsets,
            neighbours,
        }
    }

    fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    fn ring(&self, v: usize) -> &[u32] {
        &self.neighbours[self.offsets[v]..self.offsets[v + 1]]
    }
}

/// One coarsening step: the coarse graph, the aggregate of every fine
/// vertex, and which fine vertices are roots.
struct Coarsening {
    coarse: Rings,
    aggregate: Vec<u32>,
    is_root: Vec<bool>,
    /// A fine vertex of the mesh standing for each coarse vertex.
    representative: Vec<u32>,
}

fn coarsen(fine: &Rings, fine_representative: &[u32]) -> Coarsening {
    let n = fine.len();
    let mut is_root = vec![false; n];
    let mut covered = vec![false; n];
    let mut aggregate = vec![u32::MAX; n];
    let mut representative = Vec::new();
    for v in 0..n {
        if !covered[v] {
            is_root[v] = true;
            covered[v] = true;
            aggregate[v] = representative.len() as u32;
            representative.push(fine_representative[v]);
            for &u in fine.ring(v) {
                covered[u as usize] = true;
            }
        }
    }
    for v in 0..n {
        if !is_root[v] {
            // Maximality: some neighbour is a root (rings are sorted, so this
            // is the lowest-numbered one).
            let root = fine
                .ring(v)
                .iter()
                .find(|&&u| is_root[u as usize])
                .expect("a maximal independent set covers every vertex");
            aggregate[v] = aggregate[*root as usize];
        }
    }
    let m = representative.len();
    let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(fine.neighbours.len());
    for v in 0..n {
        let a = aggregate[v];
        for &u in fine.ring(v) {
            let b = aggregate[u as usize];
            if a != b {
                pairs.push((a, b));
            }
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    let mut offsets = vec![0usize; m + 1];
    for &(a, _) in &pairs {
        offsets[a as usize + 1] += 1;
    }
    for c in 0..m {
        offsets[c + 1] += offsets[c];
    }
    let neighbours = pairs.into_iter().map(|(_, b)| b).collect();
    Coarsening {
        coarse: Rings {
            offsets,
            neighbours,
        },
        aggregate,
        is_root,
        representative,
    }
}

/// `(1 − η) g + η · mean(ring)`, normalised (unchanged if that is zero).
#[inline]
fn relaxed(g: &Vec3, ring: &[u32], current: &[Vec3], eta: f64) -> Vec3 {
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    for &u in ring {
        let p = &current[u as usize];
        x += p.x;
        y += p.y;
        z += p.z;
    }
    let w = eta / ring.len().max(1) as f64;
    let keep = 1.0 - eta;
    let next = Vec3::new(keep * g.x + w * x, keep * g.y + w * y, keep * g.z + w * z);
    let norm = next.norm();
    if norm > 0.0 && norm.is_finite() {
        next / norm
    } else {
        *g
    }
}

/// The starting point: central projection around the vertex centroid.
pub(crate) fn central_projection(positions: &[Vec3]) -> Vec<Vec3> {
    let centre = chunked_sum_vec3(positions) / positions.len().max(1) as f64;
    project_around(positions, &centre)
}

fn project_around(points: &[Vec3], centre: &Vec3) -> Vec<Vec3> {
    points
        .par_iter()
        .map(|p| {
            let d = p - centre;
            let norm = d.norm();
            if norm > 0.0 {
                d / norm
            } else {
                Vec3::new(0.0, 0.0, 1.0)
            }
        })
        .collect()
}

/// One sweep of the update over `rings`. `previous` holds the last iterate
/// (read by Jacobi; Gauss-Seidel updates `current` in place).
fn sweep_once(current: &mut [Vec3], previous: &[Vec3], rings: &Rings, eta: f64, sweep: Sweep) {
    match sweep {
        Sweep::GaussSeidel => {
            for v in 0..current.len() {
                let next = relaxed(&current[v], rings.ring(v), current, eta);
                current[v] = next;
            }
        }
        Sweep::Jacobi => {
            current
                .par_iter_mut()
                .enumerate()
                .for_each(|(v, g)| *g = relaxed(&previous[v], rings.ring(v), previous, eta));
        }
    }
}

/// Re-centres `current` on the sphere, returns `max_v |current_v − previous_v|`
/// and copies `current` into `previous`.
fn recentre(current: &mut [Vec3], previous: &mut [Vec3]) -> f64 {
    let centroid = chunked_sum_vec3(current) / current.len().max(1) as f64;
    current
        .par_iter_mut()
        .zip(previous.par_iter_mut())
        .map(|(g, old)| {
            let d = *g - centroid;
            let norm = d.norm();
            if norm > 0.0 {
                *g = d / norm;
            }
            let change = (*g - *old).norm();
            *old = *g;
            change
        })
        .reduce(|| 0.0, f64::max)
}

/// Relaxes a coarse level until its change is at most `tolerance` or its cap.
fn relax_level(current: &mut [Vec3], rings: &Rings, params: &RelaxOptions, coarsest: bool) {
    let mut previous = current.to_vec();
    let cap = if coarsest {
        COARSEST_MAX_SWEEPS
    } else {
        COARSE_SWEEPS
    };
    for _ in 0..cap {
        sweep_once(current, &previous, rings, params.eta, params.sweep);
        if recentre(current, &mut previous) <= params.tolerance {
            break;
        }
    }
}

/// Prolongs the coarse points onto the fine level (see module docs).
fn prolong(fine: &Rings, step: &Coarsening, coarse_points: &[Vec3]) -> Vec<Vec3> {
    (0..fine.len())
        .into_par_iter()
        .map(|v| {
            let own = coarse_points[step.aggregate[v] as usize];
            if step.is_root[v] {
                return own;
            }
            let mut sum = own;
            for &u in fine.ring(v) {
                sum += coarse_points[step.aggregate[u as usize] as usize];
            }
            let norm = sum.norm();
            if norm > 0.0 && norm.is_finite() {
                sum / norm
            } else {
                own
            }
        })
        .collect()
}

/// The multilevel start: relax the hierarchy from the coarsest level down
/// and return the prolongation onto the mesh's own vertices.
fn multilevel_start(positions: &[Vec3], fine: &Rings, params: &RelaxOptions) -> Vec<Vec3> {
    let mut steps: Vec<Coarsening> = Vec::new();
    let identity: Vec<u32> = (0..fine.len() as u32).collect();
    loop {
        let (graph, representative) = match steps.last() {
            Some(s) => (&s.coarse, &s.representative),
            None => (fine, &identity),
        };
        if graph.len() <= COARSEST_VERTICES {
            break;
        }
        let step = coarsen(graph, representative);
        if step.coarse.len() * 4 > graph.len() * 3 {
            break;
        }
        steps.push(step);
    }
    let Some(coarsest) = steps.last() else {
        return central_projection(positions);
    };
    let centre = chunked_sum_vec3(positions) / positions.len().max(1) as f64;
    let seeds: Vec<Vec3> = coarsest
        .representative
        .iter()
        .map(|&r| positions[r as usize])
        .collect();
    let mut points = project_around(&seeds, &centre);
    relax_level(&mut points, &coarsest.coarse, params, true);
    for k in (0..steps.len()).rev() {
        let fine_graph = if k == 0 { fine } else { &steps[k - 1].coarse };
        points = prolong(fine_graph, &steps[k], &points);
        if k > 0 {
            relax_level(&mut points, fine_graph, params, false);
        }
    }
    points
}

/// Runs the relaxation.
pub(crate) fn relax(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    pattern: &MeshPattern,
    params: &RelaxOptions,
    initial: Option<Vec<Vec3>>,
) -> RelaxOutput {
    let rings = Rings::of_pattern(pattern);
    let mut current = match (initial, params.start) {
        (Some(start), _) => start,
        (None, RelaxStart::Multilevel) => multilevel_start(positions, &rings, params),
        (None, _) => central_projection(positions),
    };
    let mut previous = current.clone();
    let mut samples: Vec<f64> = vec![spread(&current)];
    let mut iterations = 0;
    let mut converged = false;
    let mut final_change = f64::INFINITY;
    let mut last_flip_count: Option<usize> = None;
    while iterations < params.max_iters {
        sweep_once(&mut current, &previous, &rings, params.eta, params.sweep);
        final_change = recentre(&mut current, &mut previous);
        iterations += 1;
        if iterations % SPREAD_SAMPLE_EVERY == 0 {
            samples.push(spread(&current));
        }
        let due = last_flip_count.is_none_or(|k| iterations - k >= FLIP_CHECK_EVERY);
        if final_change <= params.tolerance && due {
            last_flip_count = Some(iterations);
            if crate::quality::count_flips(&current, triangles) == 0 {
                converged = true;
                break;
            }
        }
    }
    let last = spread(&current);
    let peak = samples.iter().copied().fold(last, f64::max);
    let decreasing = samples.len() >= 2 && {
        let k = samples.len();
        last < samples[k - 1] && samples[k - 1] < samples[k - 2]
    };
    RelaxOutput {
        sphere: current,
        iterations,
        converged,
        final_change,
        collapse_detected: last < 0.5 * peak && decreasing,
    }
}
