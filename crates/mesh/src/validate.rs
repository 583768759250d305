//! Topology analysis and the validations that build a [`SphereMesh`] or a
//! [`SurfaceMesh`].
//!
//! [`analyze`] never fails: it measures a triangle soup (counts, components,
//! boundary loops, Euler characteristic, genus) and lists every [`Problem`] that
//! keeps it from being a closed genus-0 surface, with the offending indices, so
//! that `empiq check` can print all reasons at once. [`SphereMesh::from_soup`]
//! runs it and, only when there is no problem, builds the half-edge structure.
//! Holding a `SphereMesh` therefore proves "closed, manifold, consistently
//! oriented, one component, genus 0, finite coordinates"; parametrisation and EMD
//! take it as their input so they never re-check. [`SurfaceMesh::from_soup`]
//! runs the same analysis and refuses only the problems that leave no operator
//! defined ([`Problem::blocks_surface`]).

use std::fmt;

use crate::halfedge::{EdgeGroups, HalfEdgeTopology};
use crate::soup::{TriangleSoup, Vec3};
use crate::surface::SurfaceMesh;

/// How many offending indices a problem keeps as examples (the count is always exact).
pub const MAX_EXAMPLES: usize = 8;

/// An exact count with the first few offending elements.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Examples<T> {
    /// How many elements have the problem.
    pub count: usize,
    /// The first [`MAX_EXAMPLES`] of them, in index order.
    pub first: Vec<T>,
}

impl<T> Examples<T> {
    fn new() -> Self {
        Self {
            count: 0,
            first: Vec::new(),
        }
    }
    fn push(&mut self, item: T) {
        self.count += 1;
        if self.first.len() < MAX_EXAMPLES {
            self.first.push(item);
        }
    }
    fn is_empty(&self) -> bool {
        self.count == 0
    }
}

/// Two faces that share an edge and traverse it in the same direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OrientationConflict {
    /// The first face.
    pub face_a: u32,
    /// The second face.
    pub face_b: u32,
    /// The shared edge's endpoints, as both faces traverse it.
    pub edge: [u32; 2],
}

/// An edge shared by three or more faces.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NonManifoldEdge {
    /// The edge's endpoints, smaller first.
    pub edge: [u32; 2],
    /// The faces that contain it.
    pub faces: Vec<u32>,
}

/// One reason why a soup is not a closed genus-0 surface.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Problem {
    /// There are no triangles at all.
    NoFaces,
    /// Vertices with a NaN or infinite coordinate.
    NonFiniteCoordinates(Examples<u32>),
    /// A face refers to a vertex that does not exist: `(face, index)`.
    IndexOutOfRange {
        /// The offending faces and the bad index in each.
        faces: Examples<(u32, u32)>,
        /// The number of vertices.
        vertex_count: usize,
    },
    /// Faces that use one vertex twice.
    RepeatedIndex(Examples<u32>),
    /// Vertices that no face uses.
    UnreferencedVertices(Examples<u32>),
    /// Edges shared by three or more faces.
    NonManifoldEdges(Examples<NonManifoldEdge>),
    /// Faces with the same three vertices as an earlier face: `(face, earlier face)`.
    DuplicateFaces(Examples<(u32, u32)>),
    /// Pairs of faces that traverse their shared edge in the same direction.
    InconsistentOrientation(Examples<OrientationConflict>),
    /// Vertices where two or more fans of faces meet in a single point.
    PinchedVertices(Examples<u32>),
    /// The surface is open: boundary loops with their lengths in edges.
    Boundary {
        /// Length (in edges) of each boundary loop, longest first.
        loop_lengths: Vec<usize>,
        /// The total number of boundary edges.
        edges: usize,
    },
    /// The faces form several connected pieces.
    SeveralComponents {
        /// Face count of each component, largest first.
        face_counts: Vec<usize>,
    },
    /// A closed, manifold, connected surface with handles.
    Genus(i64),
}

impl Problem {
    /// Whether the problem also keeps the soup from being an edge-manifold
    /// surface ([`SurfaceMesh`]): no operator is defined on it. Boundaries,
    /// handles, several components, pinched vertices, unused vertices and
    /// mixed orientation do not.
    pub fn blocks_surface(&self) -> bool {
        matches!(
            self,
            Problem::NoFaces
                | Problem::NonFiniteCoordinates(_)
                | Problem::IndexOutOfRange { .. }
                | Problem::RepeatedIndex(_)
                | Problem::NonManifoldEdges(_)
                | Problem::DuplicateFaces(_)
        )
    }
}

/// A non-fatal observation.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Warning {
    /// Faces whose area is zero up to rounding (the sine of a corner angle below 4ε).
    ZeroAreaFaces(Examples<u32>),
}

fn list<T: fmt::Display>(e: &Examples<T>) -> String {
    let items: Vec<String> = e.first.iter().map(|x| x.to_string()).collect();
    let more = if e.count > e.first.len() { ", …" } else { "" };
    format!("{}{more}", items.join(", "))
}

/// The first [`MAX_EXAMPLES`] numbers of a list, with an ellipsis if there are more.
fn head(values: &[usize]) -> String {
    let shown: Vec<String> = values
        .iter()
        .take(MAX_EXAMPLES)
        .map(|x| x.to_string())
        .collect();
    let more = if values.len() > MAX_EXAMPLES {
        ", …"
    } else {
        ""
    };
    format!("{}{more}", shown.join(", "))
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::NoFaces => write!(f, "the mesh has no faces"),
            Problem::NonFiniteCoordinates(e) => write!(
                f,
                "{} a NaN or infinite coordinate (vertices {})",
                plural(e.count, "vertex has", "vertices have"),
                list(e)
            ),
            Problem::IndexOutOfRange {
                faces,
                vertex_count,
            } => {
                let shown: Vec<String> = faces
                    .first
                    .iter()
                    .map(|(face, i)| format!("face {face} uses vertex {i}"))
                    .collect();
                write!(
                    f,
                    "{} a vertex index out of range (there are {vertex_count} vertices): {}",
                    plural(faces.count, "face has", "faces have"),
                    shown.join("; ")
                )
            }
            Problem::RepeatedIndex(e) => write!(
                f,
                "{} one vertex twice (faces {})",
                plural(e.count, "face uses", "faces use"),
                list(e)
            ),
            Problem::UnreferencedVertices(e) => write!(
                f,
                "{} in no face (vertices {})",
                plural(e.count, "vertex is", "vertices are"),
                list(e)
            ),
            Problem::NonManifoldEdges(e) => {
                let shown: Vec<String> = e
                    .first
                    .iter()
                    .map(|n| {
                        let faces: Vec<String> = n.faces.iter().map(|x| x.to_string()).collect();
                        format!(
                            "edge ({}, {}) is shared by faces {}",
                            n.edge[0],
                            n.edge[1],
                            faces.join(", ")
                        )
                    })
                    .collect();
                write!(
                    f,
                    "{} (shared by 3 or more faces): {}",
                    plural(e.count, "non-manifold edge", "non-manifold edges"),
                    shown.join("; ")
                )
            }
            Problem::DuplicateFaces(e) => {
                let shown: Vec<String> = e
                    .first
                    .iter()
                    .map(|(a, b)| format!("face {a} repeats face {b}"))
                    .collect();
                write!(
                    f,
                    "{}: {}",
                    plural(e.count, "duplicate face", "duplicate faces"),
                    shown.join("; ")
                )
            }
            Problem::InconsistentOrientation(e) => {
                let shown: Vec<String> = e
                    .first
                    .iter()
                    .map(|c| {
                        format!(
                            "the triangles {} and {} both traverse the edge ({}, {}) in the same direction",
                            c.face_a, c.face_b, c.edge[0], c.edge[1]
                        )
                    })
                    .collect();
                write!(
                    f,
                    "inconsistent orientation at {}: {}",
                    plural(e.count, "edge", "edges"),
                    shown.join("; ")
                )
            }
            Problem::PinchedVertices(e) => write!(
                f,
                "{} (two or more fans of faces meet at one point): vertices {}",
                plural(
                    e.count,
                    "non-manifold (pinched) vertex",
                    "non-manifold (pinched) vertices"
                ),
                list(e)
            ),
            Problem::Boundary {
                loop_lengths,
                edges,
            } => {
                write!(
                    f,
                    "the mesh is open: {} ({} in all; lengths {})",
                    plural(loop_lengths.len(), "boundary loop", "boundary loops"),
                    plural(*edges, "boundary edge", "boundary edges"),
                    head(loop_lengths)
                )
            }
            Problem::SeveralComponents { face_counts } => {
                write!(
                    f,
                    "the mesh has {} connected components (faces per component: {})",
                    face_counts.len(),
                    head(face_counts)
                )
            }
            Problem::Genus(g) => write!(
                f,
                "the surface is closed and manifold but has genus {g} ({}), not genus 0",
                plural(*g as usize, "handle", "handles")
            ),
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Warning::ZeroAreaFaces(e) => write!(
                f,
                "{} zero area (faces {})",
                plural(e.count, "face has", "faces have"),
                list(e)
            ),
        }
    }
}

/// Everything [`analyze`] measured about a soup.
#[derive(Clone, Debug, PartialEq)]
pub struct TopologyReport {
    /// Number of vertices, referenced or not.
    pub vertices: usize,
    /// Number of triangles.
    pub faces: usize,
    /// Number of undirected edges among the well-formed faces.
    pub edges: usize,
    /// Number of vertices used by at least one face.
    pub referenced_vertices: usize,
    /// Connected components of the well-formed faces (through shared vertices).
    pub components: usize,
    /// Lengths of the boundary loops, longest first; empty when closed.
    pub boundary_loops: Vec<usize>,
    /// `referenced_vertices - edges + faces`, over the well-formed faces.
    pub euler_characteristic: i64,
    /// The genus, `(2c - b - χ) / 2`, defined only when the faces form an
    /// edge-manifold, vertex-manifold, consistently oriented surface.
    pub genus: Option<i64>,
    /// Axis-aligned bounding box of the finite vertex positions, `None` if there are none.
    pub bounding_box: Option<(Vec3, Vec3)>,
    /// Every reason the soup is not a closed genus-0 surface; empty when it is one.
    pub problems: Vec<Problem>,
    /// Non-fatal observations.
    pub warnings: Vec<Warning>,
}

impl TopologyReport {
    /// Whether the soup is a closed, manifold, oriented, connected genus-0 surface.
    pub fn is_sphere(&self) -> bool {
        self.problems.is_empty()
    }

    /// Whether the soup is an edge-manifold surface ([`SurfaceMesh`]): none of
    /// its problems is one that [`Problem::blocks_surface`].
    pub fn is_surface(&self) -> bool {
        self.surface_problems().next().is_none()
    }

    /// Whether every face is a component of its own (and there are several):
    /// a triangle soup whose faces share no vertex, as an STL file is before
    /// welding. It is a surface, but no decomposition can find detail in it.
    pub fn is_triangle_soup(&self) -> bool {
        faces_share_no_vertex(self.components, self.faces)
    }

    /// The problems that keep the soup from being a [`SurfaceMesh`].
    pub fn surface_problems(&self) -> impl Iterator<Item = &Problem> {
        self.problems.iter().filter(|p| p.blocks_surface())
    }
}

/// The rule of [`TopologyReport::is_triangle_soup`] and
/// [`SurfaceMesh::is_triangle_soup`].
pub(crate) fn faces_share_no_vertex(components: usize, faces: usize) -> bool {
    faces > 1 && components == faces
}

/// Union-find with path halving and union by index (deterministic roots).
struct DisjointSets(Vec<u32>);

impl DisjointSets {
    fn new(n: usize) -> Self {
        Self((0..n as u32).collect())
    }
    fn find(&mut self, mut x: u32) -> u32 {
        while self.0[x as usize] != x {
            let parent = self.0[x as usize];
            self.0[x as usize] = self.0[parent as usize];
            x = parent;
        }
        x
    }
    fn union(&mut self, a: u32, b: u32) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            let (lo, hi) = (ra.min(rb), ra.max(rb));
            self.0[hi as usize] = lo;
        }
    }
}

/// Measures a soup and lists every problem. Never fails and never panics.
///
/// Faces with an out-of-range or repeated index are reported and then left out
/// of the topological measurements (edges, components, genus), which are made
/// over the remaining well-formed faces.
pub fn analyze(soup: &TriangleSoup) -> TopologyReport {
    analyze_with_groups(soup).0
}

/// [`analyze`], also returning the edge grouping (over all faces when the soup is clean).
pub(crate) fn analyze_with_groups(soup: &TriangleSoup) -> (TopologyReport, EdgeGroups) {
    let n = soup.positions.len();
    let mut problems = Vec::new();
    let mut warnings = Vec::new();

    if soup.triangles.is_empty() {
        problems.push(Problem::NoFaces);
    }

    let mut non_finite = Examples::new();
    let mut bbox: Option<(Vec3, Vec3)> = None;
    for (i, p) in soup.positions.iter().enumerate() {
        if p.iter().all(|c| c.is_finite()) {
            bbox = Some(match bbox {
                None => (*p, *p),
                Some((lo, hi)) => (lo.inf(p), hi.sup(p)),
            });
        } else {
            non_finite.push(i as u32);
        }
    }
    if !non_finite.is_empty() {
        problems.push(Problem::NonFiniteCoordinates(non_finite));
    }

    // Well-formed faces only, keeping their original face ids.
    let mut out_of_range = Examples::new();
    let mut repeated = Examples::new();
    let mut kept_ids: Vec<u32> = Vec::with_capacity(soup.triangles.len());
    for (f, t) in soup.triangles.iter().enumerate() {
        if let Some(&bad) = t.iter().find(|&&i| i as usize >= n) {
            out_of_range.push((f as u32, bad));
        } else if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            repeated.push(f as u32);
        } else {
            kept_ids.push(f as u32);
        }
    }
    if !out_of_range.is_empty() {
        problems.push(Problem::IndexOutOfRange {
            faces: out_of_range,
            vertex_count: n,
        });
    }
    if !repeated.is_empty() {
        problems.push(Problem::RepeatedIndex(repeated));
    }
    let all_kept = kept_ids.len() == soup.triangles.len();
    let kept_storage: Vec<[u32; 3]>;
    let tris: &[[u32; 3]] = if all_kept {
        &soup.triangles
    } else {
        kept_storage = kept_ids
            .iter()
            .map(|&f| soup.triangles[f as usize])
            .collect();
        &kept_storage
    };
    let face_id = |local: usize| kept_ids[local];

    // Referenced vertices.
    let mut referenced = vec![false; n];
    for t in tris {
        for &v in t {
            referenced[v as usize] = true;
        }
    }
    let referenced_count = referenced.iter().filter(|&&r| r).count();
    let mut unreferenced = Examples::new();
    for (v, &r) in referenced.iter().enumerate() {
        if !r {
            unreferenced.push(v as u32);
        }
    }
    if !unreferenced.is_empty() {
        problems.push(Problem::UnreferencedVertices(unreferenced));
    }

    // Edges.
    let groups = EdgeGroups::new(n, tris);
    let tail = |c: u32| tris[c as usize / 3][c as usize % 3];
    let tip = |c: u32| tris[c as usize / 3][(c as usize % 3 + 1) % 3];
    let mut non_manifold = Examples::new();
    let mut conflicts = Examples::new();
    let mut boundary_corners: Vec<u32> = Vec::new();
    // Corners at a vertex are joined when consecutive around it through a manifold edge.
    let mut corner_sets = DisjointSets::new(tris.len() * 3);
    let mut face_sets = DisjointSets::new(tris.len());
    for g in 0..groups.len() {
        let group = groups.group(g);
        match group.len() {
            1 => boundary_corners.push(group[0]),
            2 => {
                let (c0, c1) = (group[0], group[1]);
                face_sets.union(c0 / 3, c1 / 3);
                if tail(c0) == tail(c1) {
                    conflicts.push(OrientationConflict {
                        face_a: face_id(c0 as usize / 3),
                        face_b: face_id(c1 as usize / 3),
                        edge: [tail(c0), tip(c0)],
                    });
                }
                // The corner of each face at each endpoint of the edge.
                let corner_at = |c: u32, v: u32| {
                    let f = c / 3;
                    (0..3)
                        .map(|k| 3 * f + k)
                        .find(|&k| tail(k) == v)
                        .unwrap_or(c)
                };
                for v in [tail(c0), tip(c0)] {
                    corner_sets.union(corner_at(c0, v), corner_at(c1, v));
                }
            }
            _ => {
                let mut faces: Vec<u32> = group.iter().map(|&c| face_id(c as usize / 3)).collect();
                faces.sort_unstable();
                let (a, b) = (tail(group[0]), tip(group[0]));
                non_manifold.push(NonManifoldEdge {
                    edge: [a.min(b), a.max(b)],
                    faces,
                });
                for w in group.windows(2) {
                    face_sets.union(w[0] / 3, w[1] / 3);
                }
            }
        }
    }
    let edge_manifold = non_manifold.is_empty();
    if !non_manifold.is_empty() {
        problems.push(Problem::NonManifoldEdges(non_manifold));
        if let Some(dups) = duplicate_faces(tris, &kept_ids) {
            problems.push(Problem::DuplicateFaces(dups));
        }
    }
    let oriented = conflicts.is_empty();
    if !conflicts.is_empty() {
        problems.push(Problem::InconsistentOrientation(conflicts));
    }

    // Pinched vertices: more than one fan of corners around a referenced vertex.
    // (Corners around an edge-manifold vertex are joined through its interior edges;
    // a non-manifold edge leaves its corners unjoined, so only judge edge-manifold meshes.)
    let mut pinched = Examples::new();
    if edge_manifold {
        let mut fan_root = vec![u32::MAX; n];
        let mut is_pinched = vec![false; n];
        for c in 0..tris.len() as u32 * 3 {
            let v = tail(c) as usize;
            let root = corner_sets.find(c);
            if fan_root[v] == u32::MAX {
                fan_root[v] = root;
            } else if fan_root[v] != root {
                is_pinched[v] = true;
            }
        }
        for (v, &p) in is_pinched.iter().enumerate() {
            if p {
                pinched.push(v as u32);
            }
        }
    }
    let vertex_manifold = pinched.is_empty();
    if !pinched.is_empty() {
        problems.push(Problem::PinchedVertices(pinched));
    }

    let boundary_loops = boundary_loop_lengths(n, &boundary_corners, tail, tip);
    if !boundary_loops.is_empty() {
        problems.push(Problem::Boundary {
            loop_lengths: boundary_loops.clone(),
            edges: boundary_corners.len(),
        });
    }

    // Components over faces, sized by face count.
    let mut component_faces: Vec<usize> = Vec::new();
    let mut root_slot = vec![u32::MAX; tris.len()];
    // Faces sharing only a vertex (pinched) still belong to one component.
    let mut first_face_at = vec![u32::MAX; n];
    for (f, t) in tris.iter().enumerate() {
        for &v in t {
            if first_face_at[v as usize] == u32::MAX {
                first_face_at[v as usize] = f as u32;
            } else {
                face_sets.union(first_face_at[v as usize], f as u32);
            }
        }
    }
    for f in 0..tris.len() as u32 {
        let r = face_sets.find(f) as usize;
        if root_slot[r] == u32::MAX {
            root_slot[r] = component_faces.len() as u32;
            component_faces.push(0);
        }
        component_faces[root_slot[r] as usize] += 1;
    }
    component_faces.sort_unstable_by(|a, b| b.cmp(a));
    let components = component_faces.len();
    if components > 1 {
        problems.push(Problem::SeveralComponents {
            face_counts: component_faces,
        });
    }

    let euler = referenced_count as i64 - groups.len() as i64 + tris.len() as i64;
    let genus = (edge_manifold && vertex_manifold && oriented && components > 0)
        .then(|| (2 * components as i64 - boundary_loops.len() as i64 - euler) / 2);
    if let Some(g) = genus.filter(|&g| g != 0) {
        problems.push(Problem::Genus(g));
    }

    let zero_area = zero_area_faces(&soup.positions, tris, &kept_ids);
    if !zero_area.is_empty() {
        warnings.push(Warning::ZeroAreaFaces(zero_area));
    }

    let report = TopologyReport {
        vertices: n,
        faces: soup.triangles.len(),
        edges: groups.len(),
        referenced_vertices: referenced_count,
        components,
        boundary_loops,
        euler_characteristic: euler,
        genus,
        bounding_box: bbox,
        problems,
        warnings,
    };
    (report, groups)
}

/// Faces whose vertex set repeats an earlier face; `None` when there are none.
fn duplicate_faces(tris: &[[u32; 3]], ids: &[u32]) -> Option<Examples<(u32, u32)>> {
    let mut keyed: Vec<([u32; 3], u32)> = tris
        .iter()
        .enumerate()
        .map(|(f, t)| {
            let mut k = *t;
            k.sort_unstable();
            (k, ids[f])
        })
        .collect();
    keyed.sort_unstable();
    let mut dups = Examples::new();
    let mut pairs: Vec<(u32, u32)> = Vec::new();
    for w in keyed.windows(2) {
        if w[0].0 == w[1].0 {
            pairs.push((w[1].1, w[0].1));
        }
    }
    pairs.sort_unstable();
    for p in pairs {
        dups.push(p);
    }
    (!dups.is_empty()).then_some(dups)
}

/// Lengths of the boundary loops, longest first. Each boundary directed edge
/// `a → b` is followed by a boundary edge leaving `b`.
fn boundary_loop_lengths(
    vertex_count: usize,
    boundary: &[u32],
    tail: impl Fn(u32) -> u32,
    tip: impl Fn(u32) -> u32,
) -> Vec<usize> {
    if boundary.is_empty() {
        return Vec::new();
    }
    // Boundary edges bucketed by tail vertex (counting sort).
    let mut start = vec![0u32; vertex_count + 1];
    for &c in boundary {
        start[tail(c) as usize + 1] += 1;
    }
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut by_tail = vec![0u32; boundary.len()];
    for (i, &c) in boundary.iter().enumerate() {
        let slot = &mut fill[tail(c) as usize];
        by_tail[*slot as usize] = i as u32;
        *slot += 1;
    }
    let mut used = vec![false; boundary.len()];
    let mut lengths = Vec::new();
    for first in 0..boundary.len() {
        if used[first] {
            continue;
        }
        let mut length = 0;
        let mut current = first;
        loop {
            used[current] = true;
            length += 1;
            let v = tip(boundary[current]) as usize;
            let candidates = &by_tail[start[v] as usize..start[v + 1] as usize];
            match candidates.iter().find(|&&i| !used[i as usize]) {
                Some(&i) => current = i as usize,
                None => break,
            }
        }
        lengths.push(length);
    }
    lengths.sort_unstable_by(|a, b| b.cmp(a));
    lengths
}

fn zero_area_faces(positions: &[Vec3], tris: &[[u32; 3]], ids: &[u32]) -> Examples<u32> {
    let mut zero = Examples::new();
    for (f, t) in tris.iter().enumerate() {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let (u, v) = (b - a, c - a);
        // Zero up to rounding: the sine of the corner angle is below 4ε.
        if u.cross(&v).norm() <= 4.0 * f64::EPSILON * u.norm() * v.norm() {
            zero.push(ids[f]);
        }
    }
    zero
}

/// Which proof a validation was asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshKind {
    /// A closed genus-0 surface ([`SphereMesh`]).
    Sphere,
    /// An edge-manifold surface of any shape ([`SurfaceMesh`]).
    Surface,
}

/// Why a soup could not become a [`SphereMesh`] or a [`SurfaceMesh`]: the full
/// analysis, whose `problems` list every reason.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidationError {
    /// The analysis; its `problems` are not empty. (Boxed: errors stay small.)
    pub report: Box<TopologyReport>,
    /// What the soup was validated as: the message lists only the problems
    /// that stop that kind.
    pub wanted: MeshKind,
}

impl fmt::Display for ValidationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (what, reasons): (&str, Vec<String>) = match self.wanted {
            MeshKind::Sphere => (
                "a closed genus-0 surface",
                self.report.problems.iter().map(|p| p.to_string()).collect(),
            ),
            MeshKind::Surface => (
                "an edge-manifold surface",
                self.report
                    .surface_problems()
                    .map(|p| p.to_string())
                    .collect(),
            ),
        };
        write!(f, "not {what}: {}", reasons.join("; "))
    }
}

impl std::error::Error for ValidationError {}

/// A closed, manifold, consistently oriented, connected genus-0 triangle mesh
/// with finite coordinates. Only validation ([`SphereMesh::from_soup`]) builds it.
///
/// It is a [`SurfaceMesh`] with a proof of its shape and the half-edge
/// structure that the parametrisation walks; it dereferences to the surface, so
/// every operation that needs no sphere takes either.
#[derive(Clone, Debug)]
pub struct SphereMesh {
    surface: SurfaceMesh,
    topology: HalfEdgeTopology,
}

impl std::ops::Deref for SphereMesh {
    type Target = SurfaceMesh;
    fn deref(&self) -> &SurfaceMesh {
        &self.surface
    }
}

impl SphereMesh {
    /// Validates a soup; on success the mesh keeps its vertex and face order.
    pub fn from_soup(soup: TriangleSoup) -> Result<SphereMesh, ValidationError> {
        let (report, groups) = analyze_with_groups(&soup);
        if !report.is_sphere() {
            return Err(ValidationError {
                report: Box::new(report),
                wanted: MeshKind::Sphere,
            });
        }
        Ok(Self::from_analysis(soup, &report, &groups))
    }

    /// The mesh of a soup whose analysis found no problem at all.
    fn from_analysis(soup: TriangleSoup, report: &TopologyReport, groups: &EdgeGroups) -> Self {
        let topology = HalfEdgeTopology::from_groups(soup.positions.len(), &soup.triangles, groups);
        let (adjacency_start, adjacency) = ring_adjacency(&topology);
        let surface = SurfaceMesh::assemble(soup, report, groups.len(), adjacency_start, adjacency);
        SphereMesh { surface, topology }
    }

    /// The same connectivity with other vertex positions (for example the
    /// parameter sphere, or a reconstruction). Fails on a count mismatch or a
    /// non-finite coordinate, naming the vertex.
    pub fn with_positions(&self, positions: Vec<Vec3>) -> Result<SphereMesh, PositionsError> {
        Ok(SphereMesh {
            surface: self.surface.with_positions(positions)?,
            topology: self.topology.clone(),
        })
    }

    /// The half-edge connectivity.
    pub fn topology(&self) -> &HalfEdgeTopology {
        &self.topology
    }
    /// Edges as vertex pairs, smaller id first, in edge id order.
    pub fn edges(&self) -> impl Iterator<Item = [u32; 2]> + '_ {
        self.topology
            .edges()
            .map(|e| self.topology.edge_vertices(e).map(|v| v.0))
    }
    /// The surface, without the proof of its shape.
    pub fn surface(&self) -> &SurfaceMesh {
        &self.surface
    }
    /// The surface, without the proof of its shape.
    pub fn into_surface(self) -> SurfaceMesh {
        self.surface
    }
}

/// A soup validated once as the strongest proof it meets: a closed genus-0
/// mesh, which has a parameter sphere, or else any edge-manifold surface,
/// which is decomposed on the surface.
#[derive(Clone, Debug)]
pub enum ValidMesh {
    /// A closed genus-0 surface.
    Sphere(SphereMesh),
    /// An edge-manifold surface of another shape (open, several components,
    /// any genus).
    Surface(SurfaceMesh),
}

impl ValidMesh {
    /// Analyses the soup once and builds the proof it meets. The error lists
    /// only the problems that keep it from being a surface.
    pub fn from_soup(soup: TriangleSoup) -> Result<ValidMesh, ValidationError> {
        let (report, groups) = analyze_with_groups(&soup);
        if report.is_sphere() {
            Ok(Self::Sphere(SphereMesh::from_analysis(
                soup, &report, &groups,
            )))
        } else if report.is_surface() {
            Ok(Self::Surface(SurfaceMesh::from_analysis(
                soup, &report, &groups,
            )))
        } else {
            Err(ValidationError {
                report: Box::new(report),
                wanted: MeshKind::Surface,
            })
        }
    }

    /// The surface, with or without its sphere proof.
    pub fn surface(&self) -> &SurfaceMesh {
        match self {
            Self::Sphere(mesh) => mesh,
            Self::Surface(mesh) => mesh,
        }
    }
}

/// Why [`SphereMesh::with_positions`] refused new positions.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PositionsError {
    /// The number of positions differs from the vertex count.
    CountMismatch {
        /// The mesh's vertex count.
        expected: usize,
        /// The positions given.
        found: usize,
    },
    /// A position has a NaN or infinite coordinate.
    NonFinite {
        /// The offending vertex.
        vertex: usize,
    },
}

impl fmt::Display for PositionsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PositionsError::CountMismatch { expected, found } => write!(
                f,
                "{found} positions given for a mesh of {expected} vertices"
            ),
            PositionsError::NonFinite { vertex } => {
                write!(f, "vertex {vertex} has a non-finite coordinate")
            }
        }
    }
}

impl std::error::Error for PositionsError {}

fn ring_adjacency(topology: &HalfEdgeTopology) -> (Vec<u32>, Vec<u32>) {
    let n = topology.vertex_count();
    let mut starts = Vec::with_capacity(n + 1);
    let mut ring = Vec::with_capacity(topology.halfedge_count());
    starts.push(0);
    for v in 0..n as u32 {
        ring.extend(topology.vertex_ring(crate::VertexId(v)).map(|u| u.0));
        starts.push(ring.len() as u32);
    }
    (starts, ring)
}
