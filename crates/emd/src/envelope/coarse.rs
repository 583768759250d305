//! The coarse-domain biharmonic envelope (`--solver coarse`): the biharmonic energy
//! discretised on the spherical Delaunay triangulation of the extrema and a fixed
//! background subset of the vertices, then interpolated to every other vertex.
//!
//! Why: on a million vertices every exact solve of Q_FF costs hundreds of multigrid
//! products (docs/SOLVERS.md, "Scaling"), yet an envelope varies only on the scale of
//! the spacing of its extrema and of the mesh. Its unknowns can be the extrema and
//! a spread of vertices between them; the rest follow by interpolation. Approximate
//! by design: the envelope still equals the values at the extrema exactly (they are
//! in every subset), and elsewhere it is a coarser discretisation of the same energy
//! (relative L2 difference from the exact envelope: 3e-4 to 1e-3 for smooth
//! signals, 1–2e-2 for the noise-scale remainders of a noisy scan; docs/SOLVERS.md has
//! the measurements).
//!
//! Method:
//! - **Background** (once per operator): vertices at least d mesh edges apart,
//!   greedily in vertex order, with d set for about [`BACKGROUND`] of them. Spread
//!   over the mesh, not the sphere, so that it is dense where the parametrisation
//!   squeezes many vertices into little area (lion's relative L2 difference from
//!   the exact envelope: 1.1e-3 with 12.7k such vertices, 1.4e-2 with 22.6k spread
//!   evenly over the sphere).
//! - **Triangulation** (per fit): the Delaunay triangulation of points on a sphere
//!   is their convex hull. Stereographic projection from one of the points maps the
//!   circles through it to lines and the others to circles, so the triangulation is
//!   the planar Delaunay triangulation of the others (`spade`, exact predicates)
//!   plus a fan from the pole to their planar hull.
//! - **Solve**: Q = L M⁻¹ L of that triangulation (the options' Laplacian kind),
//!   and Q_FF f_F = −Q_FC z over its free vertices only, by sparse Cholesky: about
//!   the background's size whatever the number of extrema. Only Q's free rows are
//!   formed (each as in the full product, so the same bits).
//! - **Interpolation**: each vertex outside the subset is located by a visibility
//!   walk and takes Σ λ_i (f_i + ½ g_i·(p − p_i)), with λ its
//!   barycentric weights in the central projection onto the triangle's plane and g_i
//!   the area-weighted gradients at the corners. The half-gradient terms make it
//!   exact for quadratics (plain linear interpolation leaves a kink at every edge,
//!   which sifting turns into new extrema) and vanish at the corners. The vertices
//!   go cell by cell (a cell: the vertices nearest one background vertex on the
//!   mesh, found breadth-first once per operator), each walk starting where the
//!   previous one in its cell ended, so that it takes a step or two through
//!   triangles still in cache.
//! - **Smoothing** (optional, per fit, [`CoarseBiharmonic::with_smoothing_steps`];
//!   [`SMOOTHING_PER_SPACING`] × d steps by default, which is none): Jacobi steps of
//!   neighbour averaging on the mesh over the interpolated vertices, the subset's
//!   values fixed. The blend is only continuous across the subset's edges and its
//!   mesh-scale error ends up in the first IMF, the signal minus the mean envelopes:
//!   on a level-8 icosphere (d = 4) 12 steps raised IMF 1's correlation with a
//!   degree-60 band from 0.934 to 0.998. But averaging flattens curvature between
//!   the fixed values, which leaves a cusp at every subset vertex: on the bumpy
//!   icosphere of the tests (d = 3, 9 steps) the mesh-scale part of the difference
//!   from the exact envelope grew from 1.8e-3 to 5.8e-2. So it is off until a
//!   smoother that keeps curvature replaces it (docs/SOLVERS.md).
//!
//! Everything is a function of the data alone (vertex order, sequential Cholesky),
//! so the result is the same bits for any thread count.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use empiq_mesh::{SurfaceMesh, Vec3};
use rayon::prelude::*;
use spade::{DelaunayTriangulation, HasPosition, Point2, Triangulation};

use super::biharmonic::{checked_operators, require_constraints};
use super::{BiharmonicOperator, BiharmonicSystem, Envelope, EnvelopeFit, check_range};
use crate::error::EmdError;
use crate::numeric::CHUNK;
use crate::options::EnvelopeKind;
use crate::options::LaplacianKind;
use crate::solver::sparse::Csr;

/// Target size of the background subset. Per fit the solve costs about 0.4 s at this
/// size; at 14k vertices igea's envelopes were 7.7e-4 from the exact ones (relative
/// L2), at 36k 3.7e-4 (docs/SOLVERS.md).
pub const BACKGROUND: usize = 50_000;

/// Neighbour-averaging steps on the mesh per edge of background spacing after each
/// interpolation, by default: none (see the module doc; 3 is what the band test at
/// scale needed).
pub const SMOOTHING_PER_SPACING: usize = 0;

/// A fit with at most 1/`ORDER_REUSE_SHARE` as many extrema as background vertices
/// eliminates its free vertices in the background's own order instead of a fresh
/// AMD order. Why: its extrema change the background's system only near them, and
/// the analysis (ordering and symbolic factorisation) was a third of such a fit's
/// solve. On turbineblade ×2 with noise (37.5k background vertices) the reused order
/// saved 35–65 ms per fit up to 11k extrema, broke even near 20k (its fill grows
/// with the extrema) and lost beyond (docs/decisions/024).
const ORDER_REUSE_SHARE: usize = 3;

/// What errors call the subset's triangulation.
const DOMAIN: &str = "coarse sphere";

/// A point of the projected plane that remembers its subset index.
#[derive(Clone, Copy)]
struct Site {
    position: Point2<f64>,
    index: u32,
}

impl HasPosition for Site {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.position
    }
}

/// A triangulation of points on the sphere with its adjacency.
#[derive(Debug)]
pub(crate) struct SphericalTriangulation {
    /// Counter-clockwise seen from outside.
    pub(crate) triangles: Vec<[u32; 3]>,
    /// Per triangle, the triangle across edge k (corners k and k + 1).
    pub(crate) across: Vec<[u32; 3]>,
}

/// The Delaunay triangulation of distinct unit vectors, at least four, not all on
/// one great circle. The adjacency comes from the planar triangulation's half-edges.
pub(crate) fn spherical_delaunay(points: &[Vec3]) -> Result<SphericalTriangulation, String> {
    let n = points.len();
    if n < 4 {
        return Err(format!("{n} points cannot span a sphere"));
    }
    let pole = points[0];
    let helper = if pole.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    // A copy of the pole need not project to infinity: p·p can round below 1.
    if points[1..].contains(&pole) {
        return Err("a point coincides with the projection pole".into());
    }
    let e1 = pole.cross(&helper).normalize();
    let e2 = pole.cross(&e1);
    let sites: Vec<Site> = points[1..]
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let scale = 1.0 / (1.0 - p.dot(&pole));
            Site {
                position: Point2::new(p.dot(&e1) * scale, p.dot(&e2) * scale),
                index: i as u32 + 1,
            }
        })
        .collect();
    if sites
        .iter()
        .any(|s| !(s.position.x.is_finite() && s.position.y.is_finite()))
    {
        return Err("a point lies within rounding of the projection pole".into());
    }
    let planar: DelaunayTriangulation<Site> =
        DelaunayTriangulation::bulk_load(sites).map_err(|e| format!("{e:?}"))?;
    if planar.num_vertices() != n - 1 {
        return Err(format!(
            "{} of {} points coincide",
            n - 1 - planar.num_vertices(),
            n - 1
        ));
    }
    // A triangle reversed to face outwards keeps its edges, reversed: edge 0 of
    // (a, c, b) is edge 2 of (a, b, c), edge 1 is edge 1 and edge 2 is edge 0.
    let oriented = |t: [u32; 3], across: [u32; 3]| {
        let [a, b, c] = t.map(|i| points[i as usize]);
        if a.dot(&b.cross(&c)) >= 0.0 {
            (t, across)
        } else {
            ([t[0], t[2], t[1]], [across[2], across[1], across[0]])
        }
    };
    let inner = planar.num_inner_faces();
    // Hull edges (the outer face on their left) in order, each closing a triangle
    // of the fan from the pole; per directed edge, its place in that order.
    let hull: Vec<_> = planar.convex_hull().collect();
    let mut fan_of = vec![u32::MAX; planar.num_directed_edges()];
    for (j, e) in hull.iter().enumerate() {
        fan_of[e.fix().index()] = (inner + j) as u32;
    }
    let face_index =
        |e: spade::handles::DirectedEdgeHandle<'_, Site, (), (), ()>| match e.face().as_inner() {
            Some(f) => (f.fix().index() - 1) as u32,
            None => fan_of[e.fix().index()],
        };
    let mut triangles = Vec::with_capacity(inner + hull.len());
    let mut across = Vec::with_capacity(inner + hull.len());
    for (t, face) in planar.inner_faces().enumerate() {
        debug_assert_eq!(face.fix().index(), t + 1, "inner faces in index order");
        let edges = face.adjacent_edges();
        let (corners, neighbours) = oriented(
            edges.map(|e| e.from().data().index),
            edges.map(|e| face_index(e.rev())),
        );
        triangles.push(corners);
        across.push(neighbours);
    }
    let h = hull.len() as u32;
    for (j, e) in hull.iter().enumerate() {
        let j = j as u32;
        let inner_neighbour = (e.rev().face().as_inner())
            .map(|f| (f.fix().index() - 1) as u32)
            .ok_or("a hull edge with the outer face on both sides")?;
        let (corners, neighbours) = oriented(
            [0, e.from().data().index, e.to().data().index],
            [
                inner as u32 + (j + h - 1) % h,
                inner_neighbour,
                inner as u32 + (j + 1) % h,
            ],
        );
        triangles.push(corners);
        across.push(neighbours);
    }
    if triangles.len() != 2 * n - 4 {
        return Err(format!(
            "{} triangles for {n} points (expected {}): points on one great circle?",
            triangles.len(),
            2 * n - 4
        ));
    }
    Ok(SphericalTriangulation { triangles, across })
}

/// The per-operator part: sphere positions, background subset and location hints.
pub struct CoarseDomain {
    sphere: Vec<Vec3>,
    background: Vec<u32>,
    /// The cells: the vertices outside the background, grouped by the background
    /// vertex nearest them on the mesh (breadth-first), each group in the order the
    /// search reached it ([`Cells`]).
    cells: Cells,
    /// The spacing d of the background, in mesh edges.
    spacing: usize,
    /// The background vertices (their indices) in the elimination order of the
    /// background's own biharmonic system (`None` if that system could not be
    /// built: every fit then orders its own).
    background_order: Option<Vec<u32>>,
    /// The mesh's 1-rings in compressed rows (starts, neighbours).
    ring_starts: Vec<u32>,
    rings: Vec<u32>,
    laplacian: LaplacianKind,
}

impl std::fmt::Debug for CoarseDomain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CoarseDomain")
            .field("vertices", &self.sphere.len())
            .field("background", &self.background.len())
            .finish()
    }
}

impl CoarseDomain {
    /// The domain of `mesh` on its unit-sphere positions `sphere`, with about
    /// `background` background vertices.
    pub fn new(
        mesh: &SurfaceMesh,
        sphere: &[Vec3],
        laplacian: LaplacianKind,
        background: usize,
    ) -> Self {
        let (chosen, spacing) = spread_subset(mesh, background);
        let cells = Cells::new(mesh, sphere, &chosen);
        let (starts, rings) = mesh.adjacency();
        let background_order = background_elimination_order(sphere, &chosen, laplacian);
        Self {
            background_order,
            ring_starts: starts.to_vec(),
            rings: rings.to_vec(),
            sphere: sphere.to_vec(),
            background: chosen,
            cells,
            spacing,
            laplacian,
        }
    }

    /// The background's spacing d in mesh edges (1: every vertex).
    pub fn spacing(&self) -> usize {
        self.spacing
    }

    /// Smoothing steps after each interpolation: `SMOOTHING_PER_SPACING` × d, none
    /// when every vertex is in the background.
    pub fn smoothing_steps(&self) -> usize {
        if self.spacing > 1 {
            SMOOTHING_PER_SPACING * self.spacing
        } else {
            0
        }
    }

    /// Number of background vertices.
    pub fn background_len(&self) -> usize {
        self.background.len()
    }
}

/// Vertices at least `d` mesh edges apart, greedily in vertex order, with d chosen
/// for about `target` of them (a packing of d-balls holds about V / (0.87 d²)).
fn spread_subset(mesh: &SurfaceMesh, target: usize) -> (Vec<u32>, usize) {
    let n = mesh.vertex_count();
    let d = ((n as f64 / (0.87 * target.max(1) as f64)).sqrt().round() as usize).max(1);
    // Per vertex: the chosen vertex whose ball of radius d − 1 took it, if any.
    let mut taken_by = vec![u32::MAX; n];
    let mut chosen = Vec::new();
    let mut frontier = Vec::new();
    let mut next = Vec::new();
    for v in 0..n {
        if taken_by[v] != u32::MAX {
            continue;
        }
        chosen.push(v as u32);
        taken_by[v] = v as u32;
        frontier.clear();
        frontier.push(v as u32);
        for _ in 1..d {
            next.clear();
            for &u in &frontier {
                for &w in mesh.neighbours(u) {
                    if taken_by[w as usize] != v as u32 {
                        taken_by[w as usize] = v as u32;
                        next.push(w);
                    }
                }
            }
            std::mem::swap(&mut frontier, &mut next);
        }
    }
    (chosen, d)
}

/// The Laplacian and lumped mass of a subset's triangulation: the hull shortcut
/// when it holds, else the general assembly of the options' kind.
fn subset_operators(
    points: &[Vec3],
    mesh: &SphericalTriangulation,
    walk: &Walk,
    laplacian: LaplacianKind,
) -> Result<(Csr, Vec<f64>), EmdError> {
    let triangles = &mesh.triangles;
    match laplacian {
        LaplacianKind::IntrinsicDelaunay => walk.delaunay_operators(points, triangles),
        LaplacianKind::Cotangent => None,
    }
    .map_or_else(
        || BiharmonicSystem::checked_laplacian(points, triangles, laplacian, DOMAIN),
        |(l, mass)| Ok((checked_operators(points.len(), l, &mass, DOMAIN)?, mass)),
    )
}

/// The background vertices (their indices) in the AMD order of the biharmonic
/// system of the background alone; `None` when that system cannot be built (the
/// fits then report why).
fn background_elimination_order(
    sphere: &[Vec3],
    background: &[u32],
    laplacian: LaplacianKind,
) -> Option<Vec<u32>> {
    let points: Vec<Vec3> = background.iter().map(|&v| sphere[v as usize]).collect();
    let mesh = spherical_delaunay(&points).ok()?;
    let walk = Walk::new(&points, &mesh).ok()?;
    let (l, mass) = subset_operators(&points, &mesh, &walk, laplacian).ok()?;
    let inverse_mass: Vec<f64> = mass.iter().map(|m| 1.0 / m).collect();
    let q = l.multiply_scaled(Some(&inverse_mass), &l);
    Some(
        BiharmonicOperator::from_matrix(q, DOMAIN)
            .ok()?
            .elimination_order(),
    )
}

/// The vertices outside the background in cells (see [`CoarseDomain`]), with their
/// sphere positions in the same order.
///
/// Why: a walk that starts from the previous vertex of its cell takes a step or two
/// through triangles still in cache, where one from the background vertex's triangle
/// for each vertex in vertex order took about three, each a cache miss.
struct Cells {
    /// Per background vertex k, its cell's range in `vertices`.
    starts: Vec<u32>,
    vertices: Vec<u32>,
    positions: Vec<Vec3>,
    /// Per mesh vertex: its index in `vertices` (u32::MAX for the background).
    slot: Vec<u32>,
    /// Runs of whole cells, at least [`CHUNK`] vertices each (the last may hold
    /// fewer): the parallel tasks of an interpolation, fixed by the mesh alone.
    blocks: Vec<std::ops::Range<usize>>,
}

impl Cells {
    /// The cells of the ascending background `sources` (ties: the source reached
    /// first in breadth-first order from the sources in ascending order).
    fn new(mesh: &SurfaceMesh, sphere: &[Vec3], sources: &[u32]) -> Self {
        let n = mesh.vertex_count();
        // Per vertex: its cell (an index into `sources`).
        let mut cell = vec![u32::MAX; n];
        let mut reached = Vec::with_capacity(n);
        for (k, &s) in sources.iter().enumerate() {
            cell[s as usize] = k as u32;
        }
        let mut queue: std::collections::VecDeque<u32> = sources.iter().copied().collect();
        while let Some(v) = queue.pop_front() {
            for &w in mesh.neighbours(v) {
                if cell[w as usize] == u32::MAX {
                    cell[w as usize] = cell[v as usize];
                    reached.push(w);
                    queue.push_back(w);
                }
            }
        }
        // Unreached vertices (another component) have no cell; a fit reports them.
        let mut starts = vec![0u32; sources.len() + 1];
        for &v in &reached {
            starts[cell[v as usize] as usize + 1] += 1;
        }
        for k in 0..sources.len() {
            starts[k + 1] += starts[k];
        }
        let mut fill = starts.clone();
        let mut vertices = vec![0u32; reached.len()];
        let mut slot = vec![u32::MAX; n];
        for &v in &reached {
            let next = &mut fill[cell[v as usize] as usize];
            vertices[*next as usize] = v;
            slot[v as usize] = *next;
            *next += 1;
        }
        let positions = vertices.iter().map(|&v| sphere[v as usize]).collect();
        let mut blocks = Vec::new();
        let mut first = 0;
        for k in 0..sources.len() {
            if (starts[k + 1] - starts[first]) as usize >= CHUNK {
                blocks.push(first..k + 1);
                first = k + 1;
            }
        }
        if first < sources.len() {
            blocks.push(first..sources.len());
        }
        Self {
            starts,
            vertices,
            positions,
            slot,
            blocks,
        }
    }
}

/// The coarse-domain engine (see the module doc).
pub struct CoarseBiharmonic {
    domain: Arc<CoarseDomain>,
    /// Per vertex: its index in the current subset, or u32::MAX.
    local: Vec<u32>,
    /// The same per cell slot ([`Cells::vertices`]), so that the walks read it in
    /// their own order.
    slot_local: Vec<u32>,
    /// Neighbour-averaging steps after each interpolation.
    smoothing: usize,
    /// Buffers kept from one fit to the next.
    scratch: FitScratch,
}

/// A fit's largest buffers, kept by its engine: allocating them afresh each fit
/// page-faulted them in again (about 20 ms per fit for the 36 MB Cholesky factor
/// of a background of 37.5k vertices).
#[derive(Default)]
struct FitScratch {
    /// The Cholesky factor's values.
    factor: Vec<f64>,
    /// The interpolated values in cell order.
    ordered: Vec<f64>,
}

impl CoarseBiharmonic {
    /// An engine over a shared domain.
    pub fn new(domain: Arc<CoarseDomain>) -> Self {
        let n = domain.sphere.len();
        Self {
            local: vec![u32::MAX; n],
            slot_local: vec![u32::MAX; domain.cells.vertices.len()],
            smoothing: domain.smoothing_steps(),
            scratch: FitScratch::default(),
            domain,
        }
    }

    /// Replaces the smoothing steps after each interpolation (default
    /// [`CoarseDomain::smoothing_steps`]), for measurements.
    pub fn with_smoothing_steps(mut self, steps: usize) -> Self {
        self.smoothing = steps;
        self
    }
}

/// The biharmonic minimiser on the subset's triangulation with `values` at the
/// subset indices `constraints` (ascending): Q_FF f_F = −Q_FC z, factored directly
/// (F, the free subset vertices, are about the background's size whatever the
/// number of constraints) into `factor`'s storage. With `order` (subset indices,
/// every free vertex among them) the free vertices are eliminated in that order,
/// else in Q_FF's own AMD order.
fn solve_on_subset(
    (l, mass): (&Csr, &[f64]),
    constraints: &[u32],
    values: &[f64],
    order: Option<&[u32]>,
    factor: &mut Vec<f64>,
) -> Result<Vec<f64>, EmdError> {
    let m = mass.len();
    let mut field = vec![0.0; m];
    let mut free_index = vec![0u32; m];
    for (&c, &z) in constraints.iter().zip(values) {
        field[c as usize] = z;
        free_index[c as usize] = u32::MAX;
    }
    let free: Vec<u32> = (0..m as u32)
        .filter(|&i| free_index[i as usize] != u32::MAX)
        .collect();
    if free.is_empty() {
        return Ok(field);
    }
    for (k, &i) in free.iter().enumerate() {
        free_index[i as usize] = k as u32;
    }
    // Q's free rows, each computed as in the full product. L is symmetric to the
    // bit (each weight is one sum, stored in both rows), so Lᵀ's rows are L's.
    let inverse_mass: Vec<f64> = mass.iter().map(|m| 1.0 / m).collect();
    let (reduced, mut rhs) = l.reduced_product_rows(&inverse_mass, l, &free, &free_index, &field);
    let order: Option<Vec<u32>> = order.map(|order| {
        (order.iter())
            .map(|&i| free_index[i as usize])
            .filter(|&f| f != u32::MAX)
            .collect()
    });
    BiharmonicOperator::from_matrix_in_order(reduced, DOMAIN, order.as_deref())?
        .solve_definite(&mut rhs, factor)?;
    for (&i, &f) in free.iter().zip(&rhs) {
        field[i as usize] = f;
    }
    check_range(&field, values)?;
    Ok(field)
}

/// Per vertex: the area-weighted mean of its triangles' gradients of the linear
/// interpolant of `values`, in the vertex's tangent plane.
fn vertex_gradients(points: &[Vec3], triangles: &[[u32; 3]], values: &[f64]) -> Vec<Vec3> {
    let mut sum = vec![Vec3::zeros(); points.len()];
    let mut weight = vec![0.0; points.len()];
    for tri in triangles {
        let [a, b, c] = tri.map(|i| points[i as usize]);
        let normal = (b - a).cross(&(c - a));
        let area2 = normal.norm();
        if area2 == 0.0 {
            continue;
        }
        let n = normal / area2;
        // ∇ of the linear interpolant: Σ u_i (n × e_i) / (2A), e_i the edge opposite i.
        let g = (n.cross(&(c - b)) * values[tri[0] as usize]
            + n.cross(&(a - c)) * values[tri[1] as usize]
            + n.cross(&(b - a)) * values[tri[2] as usize])
            / area2;
        for &v in tri {
            sum[v as usize] += g * area2;
            weight[v as usize] += area2;
        }
    }
    sum.iter()
        .zip(&weight)
        .zip(points)
        .map(|((g, w), p)| {
            let g = if *w > 0.0 { g / *w } else { Vec3::zeros() };
            g - p * g.dot(p)
        })
        .collect()
}

impl Envelope for CoarseBiharmonic {
    fn kind(&self) -> EnvelopeKind {
        EnvelopeKind::Biharmonic
    }

    fn fresh(&self) -> Option<Box<dyn Envelope>> {
        let engine = CoarseBiharmonic::new(self.domain.clone());
        Some(Box::new(engine.with_smoothing_steps(self.smoothing)))
    }

    fn fit(
        &mut self,
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
    ) -> Result<EnvelopeFit, EmdError> {
        require_constraints(vertices)?;
        let domain = &*self.domain;
        let subset = union_of_ascending(&domain.background, vertices);
        let slot = &domain.cells.slot;
        for (k, &v) in subset.iter().enumerate() {
            self.local[v as usize] = k as u32;
            if slot[v as usize] != u32::MAX {
                self.slot_local[slot[v as usize] as usize] = k as u32;
            }
        }
        let mut scratch = std::mem::take(&mut self.scratch);
        let result = self.fit_on(&subset, vertices, values, out, &mut scratch);
        self.scratch = scratch;
        for &v in &subset {
            self.local[v as usize] = u32::MAX;
            if slot[v as usize] != u32::MAX {
                self.slot_local[slot[v as usize] as usize] = u32::MAX;
            }
        }
        result?;
        check_range(out, values)?;
        Ok(EnvelopeFit::default())
    }
}

impl CoarseBiharmonic {
    /// The fit on `subset` (ascending, containing `vertices`), whose vertices
    /// `self.local` numbers.
    fn fit_on(
        &self,
        subset: &[u32],
        vertices: &[u32],
        values: &[f64],
        out: &mut [f64],
        scratch: &mut FitScratch,
    ) -> Result<(), EmdError> {
        let domain = &*self.domain;
        let (local, slot_local) = (&self.local, &self.slot_local);
        let failed = |detail: String| EmdError::SolverFailed {
            envelope: EnvelopeKind::Biharmonic,
            detail: format!("coarse domain: {detail}"),
        };
        let points: Vec<Vec3> = subset.iter().map(|&v| domain.sphere[v as usize]).collect();
        let mesh = spherical_delaunay(&points).map_err(failed)?;
        let triangles = &mesh.triangles;
        let reached = domain.background.len() + domain.cells.vertices.len();
        if reached < out.len() {
            return Err(failed(format!(
                "{} of {} vertices are not connected to the background on the mesh",
                out.len() - reached,
                out.len()
            )));
        }
        let walk = Walk::new(&points, &mesh).map_err(failed)?;
        let (l, mass) = subset_operators(&points, &mesh, &walk, domain.laplacian)?;
        let constraints: Vec<u32> = vertices.iter().map(|&v| local[v as usize]).collect();
        let order: Option<Vec<u32>> = (domain.background_order.as_ref())
            .filter(|_| constraints.len() * ORDER_REUSE_SHARE <= domain.background.len())
            .map(|order| {
                (order.iter())
                    .map(|&k| local[domain.background[k as usize] as usize])
                    .collect()
            });
        let coarse = solve_on_subset(
            (&l, &mass),
            &constraints,
            values,
            order.as_deref(),
            &mut scratch.factor,
        )?;
        let gradient = vertex_gradients(&points, triangles, &coarse);
        // Per subset point, what the blend reads of each corner, in one record.
        let corner: Vec<(Vec3, f64, Vec3)> = (points.iter().zip(&coarse).zip(&gradient))
            .map(|((&p, &f), &g)| (p, f, g))
            .collect();
        // Each cell's vertices in turn, each walk starting where the last one ended
        // (a subset vertex restarts it from its own triangle): the result depends
        // on the cells only, not on the thread count.
        let cells = &domain.cells;
        let ordered = &mut scratch.ordered;
        ordered.clear();
        ordered.resize(cells.vertices.len(), 0.0);
        let mut slices = Vec::with_capacity(cells.blocks.len());
        let mut rest = &mut ordered[..];
        for block in &cells.blocks {
            let len = (cells.starts[block.end] - cells.starts[block.start]) as usize;
            let (slice, tail) = rest.split_at_mut(len);
            slices.push((block.clone(), slice));
            rest = tail;
        }
        let lost = AtomicUsize::new(usize::MAX);
        slices.into_par_iter().for_each(|(block, slice)| {
            let offset = cells.starts[block.start] as usize;
            for k in block {
                let mut at = walk.incident[local[domain.background[k] as usize] as usize];
                let range = cells.starts[k] as usize..cells.starts[k + 1] as usize;
                for i in range {
                    let own = slot_local[i];
                    if own != u32::MAX {
                        slice[i - offset] = coarse[own as usize];
                        at = walk.incident[own as usize];
                        continue;
                    }
                    let p = cells.positions[i];
                    let Some((t, weights)) = walk.locate(p, at) else {
                        lost.fetch_min(cells.vertices[i] as usize, Ordering::Relaxed);
                        return;
                    };
                    at = t;
                    let corners = walk.faces[t as usize].corners;
                    slice[i - offset] =
                        hermite_blend(p, weights, corners.map(|c| corner[c as usize]));
                }
            }
        });
        out.par_iter_mut()
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(v, out)| {
                *out = match local[v] {
                    u32::MAX => ordered[cells.slot[v] as usize],
                    own => coarse[own as usize],
                };
            });
        if lost.load(Ordering::Relaxed) == usize::MAX {
            smooth_outside(domain, local, self.smoothing, out);
        }
        match lost.into_inner() {
            usize::MAX => Ok(()),
            v => Err(failed(format!(
                "vertex {v} was not located in the triangulation of {} points",
                points.len()
            ))),
        }
    }
}

/// `steps` Jacobi steps of neighbour averaging on the mesh over the vertices outside
/// the subset (`local[v] == u32::MAX`), the subset's values fixed. Each step writes
/// every vertex from the previous step's values only, so the result does not depend
/// on the thread count.
fn smooth_outside(domain: &CoarseDomain, local: &[u32], steps: usize, out: &mut [f64]) {
    if steps == 0 {
        return;
    }
    let step = |src: &[f64], dst: &mut [f64]| {
        dst.par_iter_mut()
            .enumerate()
            .with_min_len(CHUNK)
            .for_each(|(v, d)| {
                *d = if local[v] != u32::MAX {
                    src[v]
                } else {
                    let ring = &domain.rings
                        [domain.ring_starts[v] as usize..domain.ring_starts[v + 1] as usize];
                    ring.iter().map(|&w| src[w as usize]).sum::<f64>() / ring.len() as f64
                };
            });
    };
    let mut scratch = vec![0.0; out.len()];
    for k in 0..steps {
        if k % 2 == 0 {
            step(out, &mut scratch);
        } else {
            step(&scratch, out);
        }
    }
    if steps % 2 == 1 {
        out.copy_from_slice(&scratch);
    }
}

/// Σ λ_i (f_i + ½ g_i·(p − p_i)) over a triangle's corners (p_i, f_i, g_i): linear
/// interpolation plus half of each corner's first-order term, which is exact for
/// quadratics on a plane (with exact gradients) and equals f_i at corner i.
fn hermite_blend(p: Vec3, weights: [f64; 3], corners: [(Vec3, f64, Vec3); 3]) -> f64 {
    corners
        .iter()
        .zip(weights)
        .map(|((q, f, g), w)| w * (f + 0.5 * g.dot(&(p - q))))
        .sum()
}

/// The sorted union of two ascending id lists.
fn union_of_ascending(a: &[u32], b: &[u32]) -> Vec<u32> {
    let mut union = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        let (x, y) = (a[i], b[j]);
        union.push(x.min(y));
        i += usize::from(x <= y);
        j += usize::from(y <= x);
    }
    union.extend_from_slice(&a[i..]);
    union.extend_from_slice(&b[j..]);
    union
}

/// Point location in a spherical triangulation by visibility walks.
struct Walk {
    /// Per triangle, what a step of the walk reads (one record, so one or two cache
    /// lines per step).
    faces: Vec<WalkFace>,
    /// Each edge's two half-edges (3t + k: corner k to k + 1 of triangle t), the
    /// lower first.
    twins: Vec<[u32; 2]>,
    /// Per point, a triangle that has it as a corner.
    incident: Vec<u32>,
}

/// A triangle (a, b, c) of a walk.
struct WalkFace {
    /// b × c, c × a and a × b, whose products with p are p's unnormalised
    /// barycentric weights in the central projection.
    normals: [Vec3; 3],
    /// The neighbour across edge k (corners k and k + 1).
    across: [u32; 3],
    corners: [u32; 3],
}

/// Steps after which a walk gives up (it takes a handful from a nearby start).
const WALK_STEPS: usize = 10_000;

impl Walk {
    /// The walk over a closed triangulation: every edge in exactly two triangles,
    /// each naming the other across it.
    fn new(points: &[Vec3], mesh: &SphericalTriangulation) -> Result<Self, String> {
        let (triangles, across) = (&mesh.triangles, &mesh.across);
        let faces: Vec<WalkFace> = (triangles.par_iter().zip(across))
            .with_min_len(CHUNK)
            .map(|(&corners, &across)| {
                let [a, b, c] = corners.map(|i| points[i as usize]);
                WalkFace {
                    normals: [b.cross(&c), c.cross(&a), a.cross(&b)],
                    across,
                    corners,
                }
            })
            .collect();
        // Each edge's half-edges from the lower one's side, in half-edge order.
        let mut twins = Vec::with_capacity(3 * triangles.len() / 2);
        for (t, face) in faces.iter().enumerate() {
            for k in 0..3 {
                let (from, to) = (face.corners[k], face.corners[(k + 1) % 3]);
                let u = face.across[k] as usize;
                let twin = faces.get(u).and_then(|other| {
                    (0..3).find(|&m| {
                        other.across[m] as usize == t
                            && other.corners[m] == to
                            && other.corners[(m + 1) % 3] == from
                    })
                });
                let Some(m) = twin else {
                    return Err(format!(
                        "edge ({from}, {to}) of triangle {t} is not shared by two triangles"
                    ));
                };
                let (x, y) = ((3 * t + k) as u32, (3 * u + m) as u32);
                if x < y {
                    twins.push([x, y]);
                }
            }
        }
        let mut incident = vec![u32::MAX; points.len()];
        for (t, tri) in triangles.iter().enumerate() {
            for &v in tri {
                incident[v as usize] = t as u32;
            }
        }
        Ok(Self {
            faces,
            twins,
            incident,
        })
    }

    /// The Laplacian and lumped mass of the triangulation's flat triangles when it is
    /// intrinsically Delaunay, bit for bit those of [`IntrinsicDelaunay`] (which then
    /// flips nothing: weights from edge lengths, each edge's two half-weights summed
    /// in half-edge order, the diagonal minus the row's sum in column order); `None`
    /// when an edge is not locally Delaunay or a triangle is degenerate.
    ///
    /// Why: the hull of points on a sphere was Delaunay in every fit measured (its
    /// triangles' circumcircles are empty on the sphere), and building the general
    /// intrinsic triangulation to find no flip cost more than the rest of the
    /// assembly. The rows are built here from the edges rather than by
    /// `empiq_mesh::laplacian::laplacian_from_pairs` from every half-edge (the same
    /// sums): that one, with its conversion from sprs, made the envelopes of
    /// turbineblade ×2 about 10% slower.
    ///
    /// [`IntrinsicDelaunay`]: empiq_mesh::intrinsic::IntrinsicDelaunay
    fn delaunay_operators(
        &self,
        points: &[Vec3],
        triangles: &[[u32; 3]],
    ) -> Option<(Csr, Vec<f64>)> {
        use empiq_mesh::intrinsic::{DELAUNAY_TOLERANCE, opposite_cotangent, triangle_area};
        // Per triangle: the lengths of its half-edges, corner k to corner k + 1.
        let lengths: Vec<[f64; 3]> = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| points[i as usize]);
                [(b - a).norm(), (c - b).norm(), (a - c).norm()]
            })
            .collect();
        let cotangent = |h: u32| {
            let (l, k) = (lengths[(h / 3) as usize], (h % 3) as usize);
            opposite_cotangent(l[k], l[(k + 1) % 3], l[(k + 2) % 3])
        };
        let n = points.len();
        let mut degree = vec![0usize; n + 1];
        let mut edges = Vec::with_capacity(self.twins.len());
        for &[x, y] in &self.twins {
            let (cx, cy) = (cotangent(x)?, cotangent(y)?);
            if cx + cy < -DELAUNAY_TOLERANCE {
                return None;
            }
            let t = triangles[(x / 3) as usize];
            let (i, j) = (t[(x % 3) as usize], t[(x % 3 + 1) as usize % 3]);
            degree[i as usize + 1] += 1;
            degree[j as usize + 1] += 1;
            edges.push((i, j, 0.5 * cx + 0.5 * cy));
        }
        for v in 0..n {
            degree[v + 1] += degree[v];
        }
        let mut fill = degree.clone();
        let mut neighbours = vec![(0u32, 0.0f64); degree[n]];
        for &(i, j, w) in &edges {
            for (row, col) in [(i, j), (j, i)] {
                neighbours[fill[row as usize]] = (col, w);
                fill[row as usize] += 1;
            }
        }
        let laplacian = Csr::from_rows(n, n, degree[n] + n, |v, entries| {
            entries.extend_from_slice(&neighbours[degree[v]..degree[v + 1]]);
            entries.sort_unstable_by_key(|e| e.0);
            let diagonal = -entries.iter().map(|e| e.1).sum::<f64>();
            entries.push((v as u32, diagonal));
        });
        let mut mass = vec![0.0; n];
        for (t, l) in triangles.iter().zip(&lengths) {
            let third = triangle_area(l[0], l[1], l[2]) / 3.0;
            for &v in t {
                mass[v as usize] += third;
            }
        }
        Some((laplacian, mass))
    }

    /// The triangle whose cone from the centre holds the unit vector `p`, and p's
    /// barycentric weights in the central projection onto its plane (they sum to 1;
    /// each ≥ −1e-12 of their scale, so a point on an edge does not walk in circles).
    fn locate(&self, p: Vec3, start: u32) -> Option<(u32, [f64; 3])> {
        let mut t = start;
        for _ in 0..WALK_STEPS {
            let face = &self.faces[t as usize];
            let l = face.normals.map(|n| p.dot(&n));
            let (worst, min) = (0..3).fold((0, f64::INFINITY), |(k, m), i| {
                if l[i] < m { (i, l[i]) } else { (k, m) }
            });
            let scale = l[0].abs() + l[1].abs() + l[2].abs();
            if min >= -1e-12 * scale {
                let sum = l[0] + l[1] + l[2];
                return Some((t, l.map(|x| x / sum)));
            }
            // Corner `worst` is on the far side of p: cross the edge opposite it.
            t = face.across[(worst + 1) % 3];
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::envelope::Biharmonic;
    use crate::envelope::iterative::tests::bumpy;
    use crate::envelope::relative_l2_difference;
    use empiq_mesh::{SphereMesh, shapes};

    /// Deterministic pseudo-random unit vectors.
    fn scattered(count: usize, seed: u64) -> Vec<Vec3> {
        let mut random = shapes::SplitMix64::new(seed);
        (0..count).map(|_| random.unit_vector()).collect()
    }

    fn assert_convex_hull(points: &[Vec3], mesh: &SphericalTriangulation) {
        let triangles = &mesh.triangles;
        assert_eq!(triangles.len(), 2 * points.len() - 4);
        // Every edge in exactly two triangles, each naming the other across it (the
        // walk checks it), and every triangle a neighbour of its neighbours.
        Walk::new(points, mesh).unwrap();
        for (t, across) in mesh.across.iter().enumerate() {
            for &u in across {
                assert!(mesh.across[u as usize].contains(&(t as u32)));
            }
        }
        for t in triangles {
            let [a, b, c] = t.map(|i| points[i as usize]);
            let normal = (b - a).cross(&(c - a));
            assert!(normal.dot(&a) > 0.0, "{t:?} faces inwards");
            // Empty circumcircle on the sphere: no point beyond the triangle's plane.
            let beyond = points
                .iter()
                .map(|p| (p - a).dot(&normal) / normal.norm())
                .fold(f64::NEG_INFINITY, f64::max);
            assert!(
                beyond <= 1e-12,
                "{t:?}: a point {beyond:e} beyond its plane"
            );
        }
    }

    #[test]
    fn the_spherical_delaunay_triangulation_is_the_convex_hull() {
        let points = scattered(400, 7);
        assert_convex_hull(&points, &spherical_delaunay(&points).unwrap());
        // An icosphere's own vertices: the pole fan and the cocircular layout.
        let ico = shapes::icosphere(2).positions;
        assert_convex_hull(&ico, &spherical_delaunay(&ico).unwrap());
    }

    #[test]
    fn the_hull_operators_are_the_intrinsic_delaunay_ones_to_the_bit() {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let mut refused = 0;
        for (points, spikes) in [
            (scattered(3_000, 11), 0.0),
            (shapes::icosphere(3).positions, 0.0),
            // The same hulls with the points moved off the sphere: some edges stop
            // being Delaunay, and the shortcut must then say so.
            (scattered(300, 12), 0.3),
            (scattered(300, 13), 0.6),
        ] {
            let mesh = spherical_delaunay(&points).unwrap();
            let walk = Walk::new(&points, &mesh).unwrap();
            let mut random = shapes::SplitMix64::new(99);
            let moved: Vec<Vec3> = (points.iter())
                .map(|p| p * (1.0 + spikes * (2.0 * random.next_f64() - 1.0)))
                .collect();
            let intrinsic = empiq_mesh::intrinsic::IntrinsicDelaunay::new(&moved, &mesh.triangles);
            let Some((l, mass)) = walk.delaunay_operators(&moved, &mesh.triangles) else {
                assert!(intrinsic.flips() > 0, "refused a Delaunay triangulation");
                refused += 1;
                continue;
            };
            assert_eq!(intrinsic.flips(), 0);
            let (expected, expected_mass) = BiharmonicSystem::checked_laplacian(
                &moved,
                &mesh.triangles,
                LaplacianKind::IntrinsicDelaunay,
                DOMAIN,
            )
            .unwrap();
            assert_eq!(l.offsets, expected.offsets);
            assert_eq!(l.cols, expected.cols);
            assert_eq!(bits(&l.vals), bits(&expected.vals));
            assert_eq!(bits(&mass), bits(&expected_mass));
        }
        assert!(refused > 0, "no case left the Delaunay triangulations");
    }

    #[test]
    fn too_few_or_coincident_points_are_errors() {
        let points = scattered(10, 3);
        assert!(
            spherical_delaunay(&points[..3])
                .unwrap_err()
                .contains("3 points")
        );
        let mut twice = points.clone();
        twice.push(points[4]);
        assert!(spherical_delaunay(&twice).unwrap_err().contains("coincide"));
        twice[10] = points[0];
        assert!(spherical_delaunay(&twice).unwrap_err().contains("pole"));
    }

    #[test]
    fn the_blend_is_exact_for_quadratics_on_a_plane() {
        let f =
            |p: Vec3| 1.0 + 2.0 * p.x - p.y + 0.7 * p.x * p.x - 1.3 * p.x * p.y + 0.4 * p.y * p.y;
        let grad = |p: Vec3| {
            Vec3::new(
                2.0 + 1.4 * p.x - 1.3 * p.y,
                -1.0 - 1.3 * p.x + 0.8 * p.y,
                0.0,
            )
        };
        let corners = [
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.2, 0.0),
            Vec3::new(0.3, 0.9, 0.0),
        ];
        let data = corners.map(|q| (q, f(q), grad(q)));
        for weights in [[0.2, 0.3, 0.5], [1.0, 0.0, 0.0], [0.0, 0.5, 0.5]] {
            let p = corners[0] * weights[0] + corners[1] * weights[1] + corners[2] * weights[2];
            let blended = hermite_blend(p, weights, data);
            assert!(
                (blended - f(p)).abs() <= 1e-14,
                "{blended} against {}",
                f(p)
            );
            let linear: f64 = data.iter().zip(weights).map(|((_, v, _), w)| w * v).sum();
            if weights[0] != 1.0 {
                assert!((linear - f(p)).abs() > 1e-3, "the test needs curvature");
            }
        }
    }

    /// The bumpy icosphere's mesh (on the unit sphere) and its signal's maxima with
    /// their values.
    fn problem(level: u32) -> (SphereMesh, Vec<u32>, Vec<f64>) {
        let (positions, triangles, signal) = bumpy(level);
        let mesh = SphereMesh::from_soup(empiq_mesh::TriangleSoup {
            positions: positions.iter().map(|p| p.normalize()).collect(),
            triangles,
        })
        .unwrap();
        let maxima = crate::find_extrema(&mesh, &signal).unwrap().maxima;
        let values = maxima.iter().map(|&v| signal[v as usize]).collect();
        (mesh, maxima, values)
    }

    fn exact(mesh: &SphereMesh, vertices: &[u32], values: &[f64]) -> Vec<f64> {
        let (sphere, triangles) = (mesh.positions(), mesh.triangles());
        let op =
            BiharmonicOperator::new(sphere, triangles, LaplacianKind::default(), "sphere").unwrap();
        let mut e = vec![0.0; sphere.len()];
        Biharmonic::new(Arc::new(op), 1)
            .fit(vertices, values, &mut e)
            .unwrap();
        e
    }

    fn coarse_fit(
        mesh: &SphereMesh,
        background: usize,
        vertices: &[u32],
        values: &[f64],
    ) -> (Vec<f64>, usize) {
        let domain = Arc::new(CoarseDomain::new(
            mesh,
            mesh.positions(),
            LaplacianKind::default(),
            background,
        ));
        let kept = domain.background_len();
        let mut f = vec![0.0; mesh.vertex_count()];
        CoarseBiharmonic::new(domain)
            .fit(vertices, values, &mut f)
            .unwrap();
        (f, kept)
    }

    #[test]
    fn with_every_vertex_in_the_subset_it_is_the_exact_solve() {
        // An icosphere is Delaunay on the sphere: its hull is its own triangulation.
        let (mesh, maxima, values) = problem(3);
        let n = mesh.vertex_count();
        let (f, kept) = coarse_fit(&mesh, n, &maxima, &values);
        assert_eq!(kept, n);
        let difference = relative_l2_difference(&f, &exact(&mesh, &maxima, &values));
        assert!(difference <= 1e-10, "{difference:e}");
    }

    #[test]
    fn interpolates_the_extrema_exactly_and_stays_near_the_exact_envelope() {
        let (mesh, maxima, values) = problem(5);
        let (f, kept) = coarse_fit(&mesh, 1_000, &maxima, &values);
        assert!((500..2_000).contains(&kept), "{kept} background vertices");
        for (&v, &z) in maxima.iter().zip(&values) {
            assert_eq!(f[v as usize].to_bits(), z.to_bits());
        }
        let e = exact(&mesh, &maxima, &values);
        let difference = relative_l2_difference(&f, &e);
        assert!(difference <= BOUND_IN_TEST, "{difference:e}");
        assert!(difference > 0.0, "a subset this small cannot be exact");
    }

    #[test]
    fn a_fit_with_few_extrema_solves_in_the_backgrounds_order_with_about_its_own_fill() {
        // Level 5: 14 maxima against 2,562 background vertices (a factor of 0.32 M
        // non-zeros either way, 4.3 M in vertex order).
        let (mesh, maxima, values) = problem(5);
        let domain = CoarseDomain::new(&mesh, mesh.positions(), LaplacianKind::default(), 2500);
        let background = &domain.background;
        assert!(maxima.len() * ORDER_REUSE_SHARE <= background.len());
        let order = domain.background_order.as_ref().unwrap();
        let subset = union_of_ascending(background, &maxima);
        let at = |v: u32| subset.binary_search(&v).unwrap();
        let points: Vec<Vec3> = subset
            .iter()
            .map(|&v| mesh.positions()[v as usize])
            .collect();
        let hull = spherical_delaunay(&points).unwrap();
        let walk = Walk::new(&points, &hull).unwrap();
        let operators = subset_operators(&points, &hull, &walk, LaplacianKind::default()).unwrap();
        let constraints: Vec<u32> = maxima.iter().map(|&v| at(v) as u32).collect();
        // Background vertices (their indices) in an order, as subset indices.
        let in_subset = |order: &[u32]| -> Vec<u32> {
            (order.iter())
                .map(|&k| at(background[k as usize]) as u32)
                .collect()
        };
        let solve = |order: Option<&[u32]>| {
            let mut factor = Vec::new();
            let field = solve_on_subset(
                (&operators.0, &operators.1),
                &constraints,
                &values,
                order,
                &mut factor,
            )
            .unwrap();
            (field, factor.len())
        };
        let (own, own_fill) = solve(None);
        let vertex_order: Vec<u32> = (0..background.len() as u32).collect();
        let (reused, reused_fill) = solve(Some(&in_subset(order)));
        let (_, natural_fill) = solve(Some(&in_subset(&vertex_order)));
        assert!(relative_l2_difference(&reused, &own) < 1e-12);
        assert!(
            (reused_fill as f64) < 1.2 * own_fill as f64 && reused_fill < natural_fill,
            "factor non-zeros: {reused_fill} in the background's order, {own_fill} in \
             the fit's own, {natural_fill} in vertex order"
        );
    }

    #[test]
    fn smoothing_keeps_the_extrema_and_the_bits_for_any_thread_count() {
        let (mesh, maxima, values) = problem(4);
        let domain = Arc::new(CoarseDomain::new(
            &mesh,
            mesh.positions(),
            LaplacianKind::default(),
            600,
        ));
        assert_eq!(domain.spacing(), 2);
        let fit = |steps, threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| {
                    let mut f = vec![0.0; mesh.vertex_count()];
                    CoarseBiharmonic::new(domain.clone())
                        .with_smoothing_steps(steps)
                        .fit(&maxima, &values, &mut f)
                        .unwrap();
                    f
                })
        };
        let (plain, one, two) = (fit(0, 2), fit(5, 1), fit(5, 2));
        assert!(
            one.iter()
                .zip(&two)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
        assert!(plain.iter().zip(&one).any(|(a, b)| a != b), "smoothing ran");
        for (&v, &z) in maxima.iter().zip(&values) {
            assert_eq!(one[v as usize].to_bits(), z.to_bits());
        }
    }

    /// What `interpolates_the_extrema_exactly_and_stays_near_the_exact_envelope`
    /// allows: it measured 3.9e-3 (14 maxima, 642 of 10,242 vertices in the
    /// background), where igea's radius envelopes (134k vertices, default
    /// background) are 3e-4 to 8e-4 away.
    const BOUND_IN_TEST: f64 = 1e-2;

    #[test]
    fn the_same_bits_for_any_thread_count() {
        let (mesh, maxima, values) = problem(4);
        let fit = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| coarse_fit(&mesh, 600, &maxima, &values).0)
        };
        let (one, two) = (fit(1), fit(2));
        assert!(
            one.iter()
                .zip(&two)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
    }
}
