//! The intrinsic Delaunay triangulation of a triangle mesh, and its Laplacian.
//!
//! Why: the cotangent Laplacian of a mesh with obtuse angles has negative weights
//! (an edge whose two opposite angles sum to more than π). Scanned and decimated
//! meshes have many: 20% of igea's triangles and 38% of turbineblade's are obtuse.
//! Negative weights break the maximum principle and make the biharmonic system
//! Q = L M⁻¹ L badly conditioned, which is where iterative solvers spend their
//! iterations. The intrinsic Delaunay triangulation (iDT) keeps the vertices and
//! the surface's metric, and flips edges *intrinsically* (a flipped edge is a
//! geodesic across the two triangles, measured by its length only) until every
//! edge is locally Delaunay. Its cotangent Laplacian then has non-negative
//! weights on every edge, converges to the same Laplace–Beltrami operator, and
//! minimises the Dirichlet energy among the triangulations of the vertices (Rippa
//! 1990).
//!
//! Method: Fisher, Springborn, Bobenko & Schröder, "An algorithm for the
//! construction of intrinsic Delaunay triangulations with applications to digital
//! geometry processing" (SIGGRAPH 2006 course; Computing 81, 2007), Bobenko &
//! Springborn, "A discrete Laplace–Beltrami operator for simplicial surfaces"
//! (DCG 38, 2007):
//! - edges are tested from a stack, in ascending edge order first; an edge is
//!   flipped when the cotangents of its two opposite angles sum to less than
//!   −[`DELAUNAY_TOLERANCE`], and its four neighbouring edges are pushed again;
//! - a flipped edge's length comes from laying the two triangles out in the plane;
//! - the flip count is capped (at [`MAX_FLIPS_PER_EDGE`] × the edge count) so
//!   rounding can never make it cycle: then the triangulation is valid but not
//!   fully Delaunay, and [`IntrinsicDelaunay::fully_delaunay`] says so.
//!
//! Only edges with exactly two oppositely oriented triangles are flipped, so any
//! input gives a result without panicking. The sign convention of the Laplacian,
//! and the lumped mass, are those of [`crate::laplacian`]; the mass is a third of
//! the area of each intrinsic triangle, which sums to the same total area.

use sprs::CsMat;

use crate::halfedge::EdgeGroups;
use crate::laplacian::laplacian_from_pairs;
use crate::soup::Vec3;

/// An edge is flipped when cot α + cot β < −this (α, β its opposite angles).
pub const DELAUNAY_TOLERANCE: f64 = 1e-12;
/// The flip algorithm stops after this many flips per edge (it needs far fewer:
/// on igea's and turbineblade's spheres, under one per edge).
pub const MAX_FLIPS_PER_EDGE: usize = 20;

const NONE: u32 = u32::MAX;

/// An intrinsic triangulation of a mesh's vertices: half-edges with lengths.
///
/// Half-edge `3f + k` of the input runs from corner k to corner k + 1 of triangle
/// f; flips rewire `next` and `tail` but keep twins paired.
#[derive(Clone, Debug)]
pub struct IntrinsicDelaunay {
    vertex_count: usize,
    next: Vec<u32>,
    tail: Vec<u32>,
    twin: Vec<u32>,
    length: Vec<f64>,
    flips: usize,
    fully_delaunay: bool,
}

impl IntrinsicDelaunay {
    /// Flips the triangulation of `positions` by `triangles` to intrinsic Delaunay.
    ///
    /// Panics if a triangle names a vertex beyond `positions` (as
    /// [`crate::cotangent_laplacian`] does); validated meshes never do.
    pub fn new(positions: &[Vec3], triangles: &[[u32; 3]]) -> Self {
        let edge_count = (triangles.len() * 3 / 2).max(1);
        Self::with_flip_cap(
            positions,
            triangles,
            MAX_FLIPS_PER_EDGE.saturating_mul(edge_count),
        )
    }

    /// [`Self::new`] with the flips capped at `cap` instead.
    fn with_flip_cap(positions: &[Vec3], triangles: &[[u32; 3]], cap: usize) -> Self {
        let corner_count = triangles.len() * 3;
        let tail: Vec<u32> = triangles.iter().flatten().copied().collect();
        let next: Vec<u32> = (0..corner_count as u32)
            .map(|c| c - c % 3 + (c % 3 + 1) % 3)
            .collect();
        let tip = |c: usize| tail[next[c] as usize];
        let length: Vec<f64> = (0..corner_count)
            .map(|c| (positions[tip(c) as usize] - positions[tail[c] as usize]).norm())
            .collect();
        let twin = pair_twins(positions.len(), triangles);
        let mut triangulation = Self {
            vertex_count: positions.len(),
            next,
            tail,
            twin,
            length,
            flips: 0,
            fully_delaunay: true,
        };
        triangulation.flip_to_delaunay(cap);
        triangulation
    }

    /// Number of edge flips made.
    pub fn flips(&self) -> usize {
        self.flips
    }

    /// Whether every flippable edge ended locally Delaunay (false only when the flip
    /// cap was reached).
    pub fn fully_delaunay(&self) -> bool {
        self.fully_delaunay
    }

    /// The cotangent Laplacian of the intrinsic triangulation (libigl sign, see
    /// [`crate::laplacian`]). Degenerate triangles contribute zero weights.
    pub fn laplacian(&self) -> CsMat<f64> {
        let pairs: Vec<(u32, u32, f64)> = (0..self.tail.len())
            .map(|h| {
                let w = 0.5 * self.opposite_cotangent(h).unwrap_or(0.0);
                (self.tail[h], self.tip(h), w)
            })
            .collect();
        laplacian_from_pairs(self.vertex_count, &pairs)
    }

    /// The lumped mass of each vertex: a third of the area of each intrinsic
    /// triangle at each of its corners.
    pub fn lumped_mass(&self) -> Vec<f64> {
        let mut mass = vec![0.0; self.vertex_count];
        for h in 0..self.tail.len() {
            let [a, b, c] = self.face_lengths(h);
            mass[self.tail[h] as usize] += triangle_area(a, b, c) / 3.0;
        }
        mass
    }

    /// The smallest intrinsic triangle area (tests).
    #[cfg(test)]
    fn min_area(&self) -> f64 {
        (0..self.tail.len())
            .map(|h| {
                let [a, b, c] = self.face_lengths(h);
                triangle_area(a, b, c)
            })
            .fold(f64::INFINITY, f64::min)
    }

    fn tip(&self, h: usize) -> u32 {
        self.tail[self.next[h] as usize]
    }

    /// Lengths of h's triangle: h's own, then the next two half-edges'.
    fn face_lengths(&self, h: usize) -> [f64; 3] {
        let h1 = self.next[h] as usize;
        let h2 = self.next[h1] as usize;
        [self.length[h], self.length[h1], self.length[h2]]
    }

    /// Cotangent of the angle opposite h in its triangle; `None` when degenerate.
    fn opposite_cotangent(&self, h: usize) -> Option<f64> {
        let [e, p, q] = self.face_lengths(h);
        opposite_cotangent(e, p, q)
    }

    /// Whether h's edge can be flipped: it has a twin in a different triangle.
    fn flippable(&self, h: usize) -> bool {
        let t = self.twin[h];
        t != NONE && t != self.next[h] && t != self.next[self.next[h] as usize] && t as usize != h
    }

    /// cot α + cot β of h's edge, −∞ when a triangle is degenerate with an angle of π
    /// opposite the edge (it must go), +∞ when degenerate otherwise.
    fn cotangent_sum(&self, h: usize) -> f64 {
        let side = |h: usize| {
            self.opposite_cotangent(h).unwrap_or_else(|| {
                let [e, p, q] = self.face_lengths(h);
                if p * p + q * q < e * e {
                    f64::NEG_INFINITY
                } else {
                    f64::INFINITY
                }
            })
        };
        side(h) + side(self.twin[h] as usize)
    }

    /// Flips non-Delaunay edges until none is left or `cap` flips were made.
    fn flip_to_delaunay(&mut self, cap: usize) {
        let corner_count = self.tail.len();
        let edge_count = corner_count / 2;
        // One stack entry per edge, named by its smaller half-edge.
        let representative = |twin: &[u32], h: usize| {
            let t = twin[h];
            if t == NONE { h } else { h.min(t as usize) }
        };
        let mut queued = vec![false; corner_count];
        let mut stack: Vec<u32> = Vec::with_capacity(edge_count);
        for h in (0..corner_count).rev() {
            if self.flippable(h) && representative(&self.twin, h) == h {
                queued[h] = true;
                stack.push(h as u32);
            }
        }
        while let Some(h) = stack.pop() {
            let h = h as usize;
            queued[h] = false;
            if !self.flippable(h) || self.cotangent_sum(h) >= -DELAUNAY_TOLERANCE {
                continue;
            }
            if self.flips >= cap {
                self.fully_delaunay = false;
                break;
            }
            if !self.flip(h) {
                continue;
            }
            self.flips += 1;
            let t = self.twin[h] as usize;
            let around = [self.next[h], self.next[self.next[h] as usize], self.next[t]];
            let around = [
                around[0],
                around[1],
                around[2],
                self.next[around[2] as usize],
            ];
            for g in around {
                let g = representative(&self.twin, g as usize);
                if !queued[g] && self.flippable(g) {
                    queued[g] = true;
                    stack.push(g as u32);
                }
            }
        }
    }

    /// Flips h's edge (a → b, triangles a b c and b a d) to c – d. Returns false,
    /// changing nothing, when the layout says the quadrilateral is not convex (in
    /// exact arithmetic a non-Delaunay edge always is).
    fn flip(&mut self, h: usize) -> bool {
        let t = self.twin[h] as usize;
        let (h1, t1) = (self.next[h] as usize, self.next[t] as usize);
        let (h2, t2) = (self.next[h1] as usize, self.next[t1] as usize);
        // Lay a at the origin and b on the positive x axis; c above, d below.
        let ab = self.length[h];
        let (bc, ca) = (self.length[h1], self.length[h2]);
        let (ad, db) = (self.length[t1], self.length[t2]);
        let cx = (ab * ab + ca * ca - bc * bc) / (2.0 * ab);
        let cy = (ca * ca - cx * cx).max(0.0).sqrt();
        let dx = (ab * ab + ad * ad - db * db) / (2.0 * ab);
        let dy = -(ad * ad - dx * dx).max(0.0).sqrt();
        let cd = (cx - dx).hypot(cy - dy);
        // Where c – d crosses the line of a – b: strictly between a and b.
        let crossing = cx + (dx - cx) * cy / (cy - dy);
        if !(cd > 0.0 && cd.is_finite() && cy - dy > 0.0 && crossing > 0.0 && crossing < ab) {
            return false;
        }
        let (c, d) = (self.tail[h2], self.tail[t2]);
        // Triangles d c a (h, h2, t1) and c d b (t, t2, h1).
        self.tail[h] = d;
        self.tail[t] = c;
        self.next[h] = h2 as u32;
        self.next[h2] = t1 as u32;
        self.next[t1] = h as u32;
        self.next[t] = t2 as u32;
        self.next[t2] = h1 as u32;
        self.next[h1] = t as u32;
        self.length[h] = cd;
        self.length[t] = cd;
        true
    }
}

/// Twins of the half-edges (corner c = 3f + k runs from corner k to corner k + 1 of
/// triangle f): each undirected edge with exactly two half-edges of opposite
/// direction gets them paired; every other half-edge has none.
fn pair_twins(vertex_count: usize, triangles: &[[u32; 3]]) -> Vec<u32> {
    let groups = EdgeGroups::new(vertex_count, triangles);
    let tail = |c: u32| triangles[c as usize / 3][c as usize % 3];
    let mut twin = vec![NONE; triangles.len() * 3];
    for g in 0..groups.len() {
        if let &[a, b] = groups.group(g)
            && tail(a) != tail(b)
        {
            twin[a as usize] = b;
            twin[b as usize] = a;
        }
    }
    twin
}

/// Cotangent of the angle opposite the side of length `e` in a triangle with the
/// other sides `p` and `q`; `None` when the triangle is degenerate. The weight of
/// h's edge in [`IntrinsicDelaunay::laplacian`] is half of it.
pub fn opposite_cotangent(e: f64, p: f64, q: f64) -> Option<f64> {
    let area = triangle_area(e, p, q);
    (area > 0.0).then(|| (p * p + q * q - e * e) / (4.0 * area))
}

/// Area of a triangle with side lengths a, b, c (Kahan's stable form of Heron's
/// formula); zero when the lengths violate the triangle inequality by rounding.
/// A third of it is each corner's share of [`IntrinsicDelaunay::lumped_mass`].
pub fn triangle_area(a: f64, b: f64, c: f64) -> f64 {
    let mut s = [a, b, c];
    s.sort_by(|x, y| y.total_cmp(x));
    let [a, b, c] = s;
    let product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    if product > 0.0 {
        0.25 * product.sqrt()
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::TriangleSoup;
    use crate::laplacian::{cotangent_laplacian, lumped_mass};
    use crate::shapes;

    fn off_diagonal_min(l: &CsMat<f64>) -> f64 {
        let mut min = f64::INFINITY;
        for (i, row) in l.outer_iterator().enumerate() {
            for (j, &v) in row.iter() {
                if i != j {
                    min = min.min(v);
                }
            }
        }
        min
    }

    /// What a fully Delaunay triangulation must keep: no negative weight, L · 1 = 0,
    /// and the area of the mesh.
    fn assert_sound_after_flips(soup: &TriangleSoup, idt: &IntrinsicDelaunay, l: &CsMat<f64>) {
        assert!(off_diagonal_min(l) >= -1e-12, "{}", off_diagonal_min(l));
        assert_consistent(soup, idt, l);
    }

    /// What any flipped triangulation keeps, Delaunay or not: L · 1 = 0 and the area.
    fn assert_consistent(soup: &TriangleSoup, idt: &IntrinsicDelaunay, l: &CsMat<f64>) {
        for row in l.outer_iterator() {
            let sum: f64 = row.iter().map(|(_, v)| v).sum();
            assert!(sum.abs() < 1e-9, "{sum}");
        }
        let area: f64 = lumped_mass(&soup.positions, &soup.triangles).iter().sum();
        let flipped: f64 = idt.lumped_mass().iter().sum();
        assert!((area - flipped).abs() < 1e-10 * area, "{area} {flipped}");
    }

    /// A Delaunay mesh is left alone: same Laplacian and mass as the cotangent ones.
    #[test]
    fn a_delaunay_mesh_is_unchanged() {
        let soup = shapes::icosphere(3);
        let idt = IntrinsicDelaunay::new(&soup.positions, &soup.triangles);
        assert_eq!(idt.flips(), 0);
        let (a, b) = (
            idt.laplacian(),
            cotangent_laplacian(&soup.positions, &soup.triangles),
        );
        let diff = (&a - &b).data().iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(diff < 1e-12, "{diff}");
        let mass = lumped_mass(&soup.positions, &soup.triangles);
        for (x, y) in idt.lumped_mass().iter().zip(&mass) {
            assert!((x - y).abs() < 1e-12 * y);
        }
    }

    /// Stretching a sphere makes obtuse triangles with negative cotangent weights;
    /// the flips remove every one, keep the area, and keep L · 1 = 0.
    #[test]
    fn flips_remove_the_negative_weights() {
        let mut soup = shapes::icosphere(3);
        for p in &mut soup.positions {
            p.x *= 6.0;
        }
        let cot = cotangent_laplacian(&soup.positions, &soup.triangles);
        assert!(
            off_diagonal_min(&cot) < -0.1,
            "the test needs negative weights"
        );
        let idt = IntrinsicDelaunay::new(&soup.positions, &soup.triangles);
        assert!(idt.flips() > 0 && idt.fully_delaunay());
        let l = idt.laplacian();
        assert_sound_after_flips(&soup, &idt, &l);
        // The Dirichlet energy of any function can only fall (Rippa): check one.
        let f: Vec<f64> = soup.positions.iter().map(|p| p.y * p.z + p.x).collect();
        let energy = |l: &CsMat<f64>| -> f64 {
            let mut e = 0.0;
            for (i, row) in l.outer_iterator().enumerate() {
                for (j, &v) in row.iter() {
                    e -= f[i] * v * f[j];
                }
            }
            e
        };
        assert!(energy(&l) <= energy(&cot) * (1.0 + 1e-12));
    }

    /// A flip count at the cap stops the flips: the triangulation is reported as not
    /// fully Delaunay, keeps the area and L · 1 = 0, and is finite.
    #[test]
    fn the_flip_cap_stops_the_flips_and_leaves_a_sound_triangulation() {
        let mut soup = shapes::icosphere(3);
        for p in &mut soup.positions {
            p.x *= 6.0;
        }
        let full = IntrinsicDelaunay::new(&soup.positions, &soup.triangles);
        assert!(full.flips() >= 4 && full.fully_delaunay());
        let cap = full.flips() / 2;
        let capped = IntrinsicDelaunay::with_flip_cap(&soup.positions, &soup.triangles, cap);
        assert_eq!(capped.flips(), cap);
        assert!(!capped.fully_delaunay());
        let l = capped.laplacian();
        assert!(l.data().iter().all(|v| v.is_finite()));
        assert_consistent(&soup, &capped, &l);
        // Negative weights are left, which the full flips remove.
        assert!(off_diagonal_min(&l) < -1e-12);
    }

    /// A triangle flattened to a segment (a vertex moved onto its opposite edge) has
    /// an angle of π opposite that edge: the edge is flipped away, and the result
    /// stays finite with L · 1 = 0 and the same area.
    #[test]
    fn flat_triangles_are_flipped_away() {
        let mut soup = shapes::icosphere(2);
        let [a, b, c] = soup.triangles[7];
        let (pb, pc) = (soup.positions[b as usize], soup.positions[c as usize]);
        soup.positions[a as usize] = (pb + pc) * 0.5;
        let idt = IntrinsicDelaunay::new(&soup.positions, &soup.triangles);
        assert!(idt.flips() > 0 && idt.fully_delaunay());
        assert!(idt.min_area() > 0.0, "a flat triangle is left");
        let l = idt.laplacian();
        assert!(l.data().iter().all(|v| v.is_finite()));
        assert_sound_after_flips(&soup, &idt, &l);
    }

    /// Open and non-manifold edges are never flipped, and nothing panics.
    #[test]
    fn edges_without_a_proper_twin_stay() {
        let positions = vec![
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.5, 0.05, 0.0),
            Vec3::new(0.5, -0.05, 0.0),
        ];
        // Two thin triangles sharing edge 0–1, plus a third on the same edge.
        let triangles = [[0, 1, 2], [1, 0, 3], [0, 1, 3]];
        let idt = IntrinsicDelaunay::new(&positions, &triangles);
        assert_eq!(idt.flips(), 0);
        let open = IntrinsicDelaunay::new(&positions, &triangles[..1]);
        assert_eq!(open.flips(), 0);
        assert!(open.laplacian().data().iter().all(|v| v.is_finite()));
    }
}
