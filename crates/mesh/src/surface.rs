//! [`SurfaceMesh`]: the weaker proof type, an edge-manifold triangle mesh of any
//! shape, for the work that needs no sphere.
//!
//! Why: the biharmonic envelope on the surface domain needs only a Laplacian, a
//! mass and 1-ring neighbours, and all three are well defined on any
//! edge-manifold mesh: any genus, open or closed, one or more components, with
//! pinched vertices (a Laplacian is a sum over triangles, so a vertex where two
//! fans meet is just a vertex with two fans) and with faces of either
//! orientation (cotangent weights and lumped masses do not depend on it).
//! Only the parametrisation needs a closed genus-0 surface, and
//! [`crate::SphereMesh`] proves that on top of a `SurfaceMesh`.
//!
//! What stays refused, because no operator is defined or it is defined wrongly:
//! no faces, a NaN or infinite coordinate, an index out of range, a face that
//! uses a vertex twice, an edge of three or more faces, and duplicate faces.
//! Vertices that no face uses are kept (so vertex indices match the file); they
//! have no neighbours and belong to no component.

use std::fmt;

use crate::halfedge::EdgeGroups;
use crate::soup::{TriangleSoup, Vec3};
use crate::validate::{
    MeshKind, PositionsError, Problem, TopologyReport, ValidationError, Warning,
    analyze_with_groups,
};

/// The shape of a [`SurfaceMesh`] as validation measured it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SurfaceShape {
    /// Connected components of the faces (through shared vertices).
    pub components: usize,
    /// Lengths of the boundary loops in edges, longest first; empty when closed.
    pub boundary_loops: Vec<usize>,
    /// The genus `(2c − b − χ) / 2`, when the faces form an oriented surface
    /// without pinched vertices; `None` otherwise.
    pub genus: Option<i64>,
    /// Vertices that no face uses.
    pub unreferenced_vertices: usize,
    /// Vertices where two or more fans of faces meet.
    pub pinched_vertices: usize,
}

impl SurfaceShape {
    /// The shape an analysis measured.
    pub fn of(report: &TopologyReport) -> Self {
        let count = |wanted: fn(&Problem) -> Option<usize>| {
            report.problems.iter().find_map(wanted).unwrap_or(0)
        };
        Self {
            components: report.components,
            boundary_loops: report.boundary_loops.clone(),
            genus: report.genus,
            unreferenced_vertices: count(|p| match p {
                Problem::UnreferencedVertices(e) => Some(e.count),
                _ => None,
            }),
            pinched_vertices: count(|p| match p {
                Problem::PinchedVertices(e) => Some(e.count),
                _ => None,
            }),
        }
    }

    /// Whether this is a closed, connected genus-0 surface with every vertex used.
    pub fn is_sphere(&self) -> bool {
        self.components == 1
            && self.boundary_loops.is_empty()
            && self.genus == Some(0)
            && self.unreferenced_vertices == 0
            && self.pinched_vertices == 0
    }
}

impl fmt::Display for SurfaceShape {
    /// "genus 4, closed, 1 component", "genus 0, 5 boundary loops, 1 component,
    /// 1113 unused vertices".
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.genus {
            Some(g) => write!(f, "genus {g}")?,
            None => write!(f, "genus undefined")?,
        }
        match self.boundary_loops.len() {
            0 => write!(f, ", closed")?,
            1 => write!(f, ", 1 boundary loop")?,
            b => write!(f, ", {b} boundary loops")?,
        }
        match self.components {
            1 => write!(f, ", 1 component")?,
            c => write!(f, ", {c} components")?,
        }
        if self.pinched_vertices > 0 {
            write!(f, ", {} pinched vertices", self.pinched_vertices)?;
        }
        if self.unreferenced_vertices > 0 {
            write!(f, ", {} unused vertices", self.unreferenced_vertices)?;
        }
        Ok(())
    }
}

/// An edge-manifold triangle mesh with finite coordinates: every face has three
/// distinct vertices in range, every edge has one or two faces, no face repeats
/// another. Only validation ([`SurfaceMesh::from_soup`]) builds it.
#[derive(Clone, Debug)]
pub struct SurfaceMesh {
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    adjacency_start: Vec<u32>,
    adjacency: Vec<u32>,
    edge_count: usize,
    shape: SurfaceShape,
    warnings: Vec<Warning>,
}

/// One connected piece of a [`SurfaceMesh`], as a mesh of its own.
#[derive(Clone, Debug)]
pub struct SurfaceComponent {
    /// The piece's vertices in the whole mesh, ascending: vertex `i` of `mesh`
    /// is vertex `vertices[i]` of the whole.
    pub vertices: Vec<u32>,
    /// The piece, its vertices renumbered in that order and its faces in the
    /// whole mesh's order.
    pub mesh: SurfaceMesh,
}

impl SurfaceMesh {
    /// Validates a soup as an edge-manifold surface; on success the mesh keeps
    /// its vertex and face order. The error lists the problems that stop it.
    pub fn from_soup(soup: TriangleSoup) -> Result<SurfaceMesh, ValidationError> {
        let (report, groups) = analyze_with_groups(&soup);
        if !report.is_surface() {
            return Err(ValidationError {
                report: Box::new(report),
                wanted: MeshKind::Surface,
            });
        }
        Ok(Self::from_analysis(soup, &report, &groups))
    }

    /// The mesh of a soup whose analysis found no surface problem.
    pub(crate) fn from_analysis(
        soup: TriangleSoup,
        report: &TopologyReport,
        groups: &EdgeGroups,
    ) -> Self {
        let (adjacency_start, adjacency) = sorted_adjacency(soup.positions.len(), groups, &soup);
        Self::assemble(soup, report, groups.len(), adjacency_start, adjacency)
    }

    /// The mesh from validated parts (the sphere mesh passes its own
    /// counter-clockwise rings).
    pub(crate) fn assemble(
        soup: TriangleSoup,
        report: &TopologyReport,
        edge_count: usize,
        adjacency_start: Vec<u32>,
        adjacency: Vec<u32>,
    ) -> Self {
        Self {
            positions: soup.positions,
            triangles: soup.triangles,
            adjacency_start,
            adjacency,
            edge_count,
            shape: SurfaceShape::of(report),
            warnings: report.warnings.clone(),
        }
    }

    /// The same connectivity with other vertex positions. Fails on a count
    /// mismatch or a non-finite coordinate, naming the vertex.
    pub fn with_positions(&self, positions: Vec<Vec3>) -> Result<SurfaceMesh, PositionsError> {
        check_positions(self.positions.len(), &positions)?;
        Ok(SurfaceMesh {
            positions,
            ..self.clone()
        })
    }

    /// Number of vertices, used by a face or not.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }
    /// Number of triangles.
    pub fn face_count(&self) -> usize {
        self.triangles.len()
    }
    /// Number of edges.
    pub fn edge_count(&self) -> usize {
        self.edge_count
    }
    /// Vertex positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }
    /// Triangles, in the input's order and orientation.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }
    /// Components, boundary loops, genus and unused vertices.
    pub fn shape(&self) -> &SurfaceShape {
        &self.shape
    }
    /// Non-fatal observations made during validation (zero-area faces).
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }
    /// Whether every face is a component of its own (see
    /// [`TopologyReport::is_triangle_soup`]).
    pub fn is_triangle_soup(&self) -> bool {
        crate::validate::faces_share_no_vertex(self.shape.components, self.triangles.len())
    }
    /// The 1-ring neighbours of `v`: counter-clockwise on a
    /// [`crate::SphereMesh`], ascending otherwise; for a boundary vertex the open
    /// ring, for an unused vertex none.
    #[inline]
    pub fn neighbours(&self, v: u32) -> &[u32] {
        let v = v as usize;
        &self.adjacency[self.adjacency_start[v] as usize..self.adjacency_start[v + 1] as usize]
    }
    /// The whole 1-ring adjacency in compressed-row form: `(starts, neighbours)`,
    /// with `starts.len() == V + 1`.
    pub fn adjacency(&self) -> (&[u32], &[u32]) {
        (&self.adjacency_start, &self.adjacency)
    }
    /// The soup this mesh was built from (a copy).
    pub fn to_soup(&self) -> TriangleSoup {
        TriangleSoup::new(self.positions.clone(), self.triangles.clone())
    }

    /// The connected pieces, each renumbered as a mesh of its own, ordered by
    /// their smallest vertex. Unused vertices belong to none.
    pub fn components(&self) -> Vec<SurfaceComponent> {
        let n = self.vertex_count();
        // Label vertices by a traversal of the 1-ring graph, in vertex order.
        let mut label = vec![u32::MAX; n];
        let mut count = 0u32;
        let mut stack = Vec::new();
        for seed in 0..n as u32 {
            if label[seed as usize] != u32::MAX || self.neighbours(seed).is_empty() {
                continue;
            }
            label[seed as usize] = count;
            stack.push(seed);
            while let Some(v) = stack.pop() {
                for &u in self.neighbours(v) {
                    if label[u as usize] == u32::MAX {
                        label[u as usize] = count;
                        stack.push(u);
                    }
                }
            }
            count += 1;
        }
        let mut pieces: Vec<(Vec<u32>, Vec<[u32; 3]>)> =
            (0..count).map(|_| (Vec::new(), Vec::new())).collect();
        let mut local = vec![u32::MAX; n];
        for v in 0..n {
            if let Some(piece) = pieces.get_mut(label[v] as usize) {
                local[v] = piece.0.len() as u32;
                piece.0.push(v as u32);
            }
        }
        for t in &self.triangles {
            pieces[label[t[0] as usize] as usize]
                .1
                .push(t.map(|v| local[v as usize]));
        }
        pieces
            .into_iter()
            .map(|(vertices, triangles)| {
                let positions = vertices
                    .iter()
                    .map(|&v| self.positions[v as usize])
                    .collect();
                let mesh = SurfaceMesh::from_soup(TriangleSoup::new(positions, triangles))
                    .expect("a component of a surface mesh is a surface mesh");
                SurfaceComponent { vertices, mesh }
            })
            .collect()
    }
}

/// Checks replacement positions: one finite position per vertex.
pub(crate) fn check_positions(expected: usize, positions: &[Vec3]) -> Result<(), PositionsError> {
    if positions.len() != expected {
        return Err(PositionsError::CountMismatch {
            expected,
            found: positions.len(),
        });
    }
    if let Some(v) = positions
        .iter()
        .position(|p| !p.iter().all(|c| c.is_finite()))
    {
        return Err(PositionsError::NonFinite { vertex: v });
    }
    Ok(())
}

/// The 1-ring of every vertex from the edge grouping, each ring ascending.
fn sorted_adjacency(n: usize, groups: &EdgeGroups, soup: &TriangleSoup) -> (Vec<u32>, Vec<u32>) {
    let endpoints = |g: usize| {
        let c = groups.group(g)[0] as usize;
        let t = &soup.triangles[c / 3];
        (t[c % 3], t[(c % 3 + 1) % 3])
    };
    let mut starts = vec![0u32; n + 1];
    for g in 0..groups.len() {
        let (a, b) = endpoints(g);
        starts[a as usize + 1] += 1;
        starts[b as usize + 1] += 1;
    }
    for v in 0..n {
        starts[v + 1] += starts[v];
    }
    let mut fill = starts.clone();
    let mut ring = vec![0u32; starts[n] as usize];
    for g in 0..groups.len() {
        let (a, b) = endpoints(g);
        for (from, to) in [(a, b), (b, a)] {
            let slot = &mut fill[from as usize];
            ring[*slot as usize] = to;
            *slot += 1;
        }
    }
    for v in 0..n {
        ring[starts[v] as usize..starts[v + 1] as usize].sort_unstable();
    }
    (starts, ring)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    /// Two pieces: an icosahedron and a lone triangle, with an unused vertex
    /// between them.
    fn two_pieces() -> TriangleSoup {
        let mut soup = shapes::icosahedron();
        let base = soup.positions.len() as u32;
        soup.positions.push(Vec3::new(9.0, 9.0, 9.0)); // unused
        soup.positions.extend([
            Vec3::new(3.0, 0.0, 0.0),
            Vec3::new(4.0, 0.0, 0.0),
            Vec3::new(3.0, 1.0, 0.0),
        ]);
        soup.triangles.push([base + 1, base + 2, base + 3]);
        soup
    }

    #[test]
    fn open_pieces_and_unused_vertices_are_a_surface() {
        let mesh = SurfaceMesh::from_soup(two_pieces()).unwrap();
        let shape = mesh.shape();
        assert_eq!(shape.components, 2);
        assert_eq!(shape.boundary_loops, vec![3]);
        assert_eq!(shape.unreferenced_vertices, 1);
        assert!(!shape.is_sphere());
        assert_eq!(
            shape.to_string(),
            "genus 0, 1 boundary loop, 2 components, 1 unused vertices"
        );
        assert!(mesh.neighbours(12).is_empty());
        assert_eq!(mesh.neighbours(13), &[14, 15]);
        assert_eq!(mesh.edge_count(), 30 + 3);
    }

    #[test]
    fn components_renumber_and_keep_face_order() {
        let mesh = SurfaceMesh::from_soup(two_pieces()).unwrap();
        let pieces = mesh.components();
        assert_eq!(pieces.len(), 2);
        assert_eq!(pieces[0].vertices, (0..12).collect::<Vec<u32>>());
        assert_eq!(pieces[1].vertices, vec![13, 14, 15]);
        assert_eq!(pieces[1].mesh.triangles(), &[[0, 1, 2]]);
        assert_eq!(pieces[0].mesh.face_count(), 20);
        assert!(pieces[0].mesh.shape().is_sphere());
    }

    #[test]
    fn a_valid_mesh_holds_the_strongest_proof_the_soup_meets() {
        use crate::ValidMesh;
        let sphere = ValidMesh::from_soup(shapes::icosahedron()).unwrap();
        assert!(matches!(sphere, ValidMesh::Sphere(_)));
        assert_eq!(sphere.surface().vertex_count(), 12);
        let pieces = ValidMesh::from_soup(two_pieces()).unwrap();
        assert!(matches!(pieces, ValidMesh::Surface(_)));
        assert_eq!(pieces.surface().shape().components, 2);
    }

    #[test]
    fn a_non_manifold_edge_is_still_refused_with_its_faces() {
        let mut soup = shapes::icosahedron();
        soup.positions.push(Vec3::new(0.0, 0.0, 5.0));
        let [a, b, _] = soup.triangles[0];
        soup.triangles.push([a, b, 12]);
        let error = SurfaceMesh::from_soup(soup.clone()).unwrap_err();
        assert_eq!(
            crate::ValidMesh::from_soup(soup).unwrap_err().to_string(),
            error.to_string()
        );
        let text = error.to_string();
        assert!(text.starts_with("not an edge-manifold surface"), "{text}");
        assert!(text.contains("non-manifold edge"), "{text}");
        assert!(!text.contains("open"), "only blocking problems: {text}");
    }
}
