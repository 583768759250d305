//! Half-edge connectivity of a closed, oriented, manifold triangle mesh.
//!
//! The layout follows geometry-central: half-edges are stored in twin pairs so
//! that `twin(h) = h ^ 1` and `edge(h) = h >> 1` need no storage, and only
//! `he_next`, `he_tail`, `he_face`, `v_halfedge` and `f_halfedge` are kept.
//! Indices instead of pointers make the structure compact (five `u32` arrays),
//! trivially cloneable, and safe to share across threads.
//!
//! A [`HalfEdgeTopology`] can only be built from triangles that already passed
//! [`crate::analyze`] without problems, so every half-edge has a face and a twin.
//! Construction is O(n): corners are bucketed by their smaller vertex with a
//! counting sort, and twins are found inside each (small) bucket.

use crate::ids::{EdgeId, FaceId, HalfedgeId, VertexId};

/// Connectivity of a closed, oriented, manifold triangle mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HalfEdgeTopology {
    he_next: Vec<u32>,
    he_tail: Vec<u32>,
    he_face: Vec<u32>,
    v_halfedge: Vec<u32>,
    f_halfedge: Vec<u32>,
}

/// Undirected edges grouped by endpoint, built in O(n) by counting sort.
///
/// Every corner `3f + k` of a triangle contributes the directed edge from corner
/// `k` to corner `k + 1`. The groups list those directed edges by undirected key
/// `(min, max)`, in ascending key order, each group's members in ascending corner
/// order. Analysis and construction share this one grouping.
pub(crate) struct EdgeGroups {
    /// Directed edges (corner ids) sorted by undirected key.
    pub corners: Vec<u32>,
    /// `starts[g]..starts[g + 1]` is group `g` in `corners`.
    pub starts: Vec<u32>,
}

impl EdgeGroups {
    /// Groups the directed edges of `triangles`; every index must be below `vertex_count`.
    pub fn new(vertex_count: usize, triangles: &[[u32; 3]]) -> Self {
        let key = |c: usize| {
            let t = &triangles[c / 3];
            let (a, b) = (t[c % 3], t[(c % 3 + 1) % 3]);
            (a.min(b), a.max(b))
        };
        let corner_count = triangles.len() * 3;
        // Counting sort by the smaller endpoint.
        let mut bucket_start = vec![0u32; vertex_count + 1];
        for c in 0..corner_count {
            bucket_start[key(c).0 as usize + 1] += 1;
        }
        for v in 0..vertex_count {
            bucket_start[v + 1] += bucket_start[v];
        }
        let mut fill = bucket_start.clone();
        let mut corners = vec![0u32; corner_count];
        for c in 0..corner_count {
            let slot = &mut fill[key(c).0 as usize];
            corners[*slot as usize] = c as u32;
            *slot += 1;
        }
        // Inside each bucket, order by the larger endpoint (corner order breaks ties,
        // since the counting sort was stable and sort_by_key is stable).
        let mut starts = Vec::with_capacity(corner_count / 2 + 1);
        for v in 0..vertex_count {
            let bucket = &mut corners[bucket_start[v] as usize..bucket_start[v + 1] as usize];
            bucket.sort_by_key(|&c| key(c as usize).1);
            let mut i = 0;
            while i < bucket.len() {
                starts.push(bucket_start[v] + i as u32);
                let hi = key(bucket[i] as usize).1;
                while i < bucket.len() && key(bucket[i] as usize).1 == hi {
                    i += 1;
                }
            }
        }
        starts.push(corner_count as u32);
        Self { corners, starts }
    }

    /// Number of undirected edges.
    pub fn len(&self) -> usize {
        self.starts.len() - 1
    }

    /// The directed edges (corner ids) of group `g`.
    pub fn group(&self, g: usize) -> &[u32] {
        &self.corners[self.starts[g] as usize..self.starts[g + 1] as usize]
    }
}

impl HalfEdgeTopology {
    /// Builds the connectivity. Precondition (checked by the caller, [`crate::SphereMesh`]):
    /// every edge group holds exactly two opposite directed edges.
    pub(crate) fn from_groups(
        vertex_count: usize,
        triangles: &[[u32; 3]],
        groups: &EdgeGroups,
    ) -> Self {
        let corner_count = triangles.len() * 3;
        let tail = |c: u32| triangles[c as usize / 3][c as usize % 3];
        // Map each corner (directed edge) to its half-edge id: group g gets 2g and 2g + 1.
        let mut corner_to_he = vec![0u32; corner_count];
        let mut he_tail = vec![0u32; corner_count];
        for g in 0..groups.len() {
            let group = groups.group(g);
            debug_assert_eq!(group.len(), 2, "precondition: manifold closed edge");
            // Half-edge 2g runs from the smaller to the larger endpoint.
            let (lo, hi) = if tail(group[0]) < tail(group[1]) {
                (group[0], group[1])
            } else {
                (group[1], group[0])
            };
            corner_to_he[lo as usize] = 2 * g as u32;
            corner_to_he[hi as usize] = 2 * g as u32 + 1;
            he_tail[2 * g] = tail(lo);
            he_tail[2 * g + 1] = tail(hi);
        }
        let mut he_next = vec![0u32; corner_count];
        let mut he_face = vec![0u32; corner_count];
        let mut f_halfedge = vec![0u32; triangles.len()];
        let mut v_halfedge = vec![u32::MAX; vertex_count];
        for f in 0..triangles.len() {
            for k in 0..3 {
                let h = corner_to_he[3 * f + k];
                he_next[h as usize] = corner_to_he[3 * f + (k + 1) % 3];
                he_face[h as usize] = f as u32;
                let v = &mut v_halfedge[he_tail[h as usize] as usize];
                if *v == u32::MAX {
                    *v = h;
                }
            }
            f_halfedge[f] = corner_to_he[3 * f];
        }
        Self {
            he_next,
            he_tail,
            he_face,
            v_halfedge,
            f_halfedge,
        }
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.v_halfedge.len()
    }
    /// Number of faces.
    pub fn face_count(&self) -> usize {
        self.f_halfedge.len()
    }
    /// Number of undirected edges.
    pub fn edge_count(&self) -> usize {
        self.he_next.len() / 2
    }
    /// Number of half-edges (twice the edges).
    pub fn halfedge_count(&self) -> usize {
        self.he_next.len()
    }

    /// The opposite half-edge.
    #[inline]
    pub fn twin(&self, h: HalfedgeId) -> HalfedgeId {
        HalfedgeId(h.0 ^ 1)
    }
    /// The next half-edge around the same face (counter-clockwise).
    #[inline]
    pub fn next(&self, h: HalfedgeId) -> HalfedgeId {
        HalfedgeId(self.he_next[h.index()])
    }
    /// The previous half-edge around the same face (triangles: next of next).
    #[inline]
    pub fn prev(&self, h: HalfedgeId) -> HalfedgeId {
        self.next(self.next(h))
    }
    /// The undirected edge of a half-edge.
    #[inline]
    pub fn edge(&self, h: HalfedgeId) -> EdgeId {
        EdgeId(h.0 >> 1)
    }
    /// The vertex a half-edge starts from.
    #[inline]
    pub fn tail(&self, h: HalfedgeId) -> VertexId {
        VertexId(self.he_tail[h.index()])
    }
    /// The vertex a half-edge points to.
    #[inline]
    pub fn tip(&self, h: HalfedgeId) -> VertexId {
        self.tail(self.twin(h))
    }
    /// The face on the left of a half-edge.
    #[inline]
    pub fn face(&self, h: HalfedgeId) -> FaceId {
        FaceId(self.he_face[h.index()])
    }
    /// One half-edge leaving a vertex.
    #[inline]
    pub fn vertex_halfedge(&self, v: VertexId) -> HalfedgeId {
        HalfedgeId(self.v_halfedge[v.index()])
    }
    /// One half-edge of a face (the one leaving its first corner).
    #[inline]
    pub fn face_halfedge(&self, f: FaceId) -> HalfedgeId {
        HalfedgeId(self.f_halfedge[f.index()])
    }
    /// The two endpoints of an edge, smaller id first.
    #[inline]
    pub fn edge_vertices(&self, e: EdgeId) -> [VertexId; 2] {
        let h = HalfedgeId(2 * e.0);
        [self.tail(h), self.tip(h)]
    }

    /// The half-edges leaving `v`, rotating counter-clockwise around it.
    pub fn outgoing(&self, v: VertexId) -> Outgoing<'_> {
        let start = self.vertex_halfedge(v);
        Outgoing {
            topology: self,
            start,
            current: Some(start),
        }
    }

    /// The 1-ring neighbours of `v`, counter-clockwise.
    pub fn vertex_ring(&self, v: VertexId) -> impl Iterator<Item = VertexId> + '_ {
        self.outgoing(v).map(|h| self.tip(h))
    }

    /// The three corners of a face, in its orientation.
    pub fn face_vertices(&self, f: FaceId) -> [VertexId; 3] {
        let h = self.face_halfedge(f);
        let n = self.next(h);
        [self.tail(h), self.tail(n), self.tail(self.next(n))]
    }

    /// All edges, in id order.
    pub fn edges(&self) -> impl Iterator<Item = EdgeId> + '_ {
        (0..self.edge_count() as u32).map(EdgeId)
    }

    /// All faces, in id order.
    pub fn faces(&self) -> impl Iterator<Item = FaceId> + '_ {
        (0..self.face_count() as u32).map(FaceId)
    }

    /// Checks every half-edge invariant; returns a description of the first violation.
    ///
    /// Used by tests (after geometry-central's `validateConnectivity`): twins are
    /// mutual and opposite, `next` cycles in threes within one face, every vertex's
    /// outgoing fan closes and visits each of its half-edges once.
    pub fn check_invariants(&self) -> Result<(), String> {
        let hn = self.halfedge_count();
        if !hn.is_multiple_of(2) || self.face_count() * 3 != hn {
            return Err(format!("{hn} half-edges for {} faces", self.face_count()));
        }
        for i in 0..hn as u32 {
            let h = HalfedgeId(i);
            let t = self.twin(h);
            if self.twin(t) != h || self.tail(t) != self.tip(h) || self.tip(t) != self.tail(h) {
                return Err(format!("half-edge {i}: twin is not opposite"));
            }
            if self.tail(h) == self.tip(h) {
                return Err(format!("half-edge {i} is a loop"));
            }
            let n = self.next(h);
            if self.next(self.next(n)) != h {
                return Err(format!("half-edge {i}: next does not cycle in three"));
            }
            if self.face(n) != self.face(h) || self.tail(n) != self.tip(h) {
                return Err(format!("half-edge {i}: next leaves the face or the path"));
            }
        }
        for f in self.faces() {
            if self.face(self.face_halfedge(f)) != f {
                return Err(format!("face {f}: its half-edge belongs elsewhere"));
            }
        }
        let mut seen = vec![false; hn];
        for v in 0..self.vertex_count() as u32 {
            let v = VertexId(v);
            let h0 = self.vertex_halfedge(v);
            if h0.index() >= hn || self.tail(h0) != v {
                return Err(format!("vertex {v}: its half-edge does not leave it"));
            }
            for h in self.outgoing(v) {
                if std::mem::replace(&mut seen[h.index()], true) {
                    return Err(format!("vertex {v}: fan visits half-edge {h} twice"));
                }
            }
        }
        if let Some(h) = seen.iter().position(|s| !s) {
            return Err(format!(
                "half-edge {h} is in no vertex fan (pinched vertex)"
            ));
        }
        Ok(())
    }
}

/// Iterator over the half-edges leaving one vertex; see [`HalfEdgeTopology::outgoing`].
pub struct Outgoing<'a> {
    topology: &'a HalfEdgeTopology,
    start: HalfedgeId,
    current: Option<HalfedgeId>,
}

impl Iterator for Outgoing<'_> {
    type Item = HalfedgeId;

    fn next(&mut self) -> Option<HalfedgeId> {
        let h = self.current?;
        // Counter-clockwise around the tail: the previous half-edge of h's face
        // points into the tail; its twin leaves it.
        let t = self.topology;
        let n = t.twin(t.prev(h));
        self.current = (n != self.start).then_some(n);
        Some(h)
    }
}
