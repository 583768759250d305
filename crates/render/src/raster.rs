//! The z-buffer rasteriser: triangles in, anti-aliased shaded pixels out.
//!
//! Pictures must be identical whatever the thread count, so the work is split
//! into fixed horizontal bands of output rows; each band is rasterised by one
//! thread from the triangles that touch it, in ascending triangle order, and
//! writes only its own pixels. No value is ever combined across bands.
//!
//! Per band the algorithm is a visibility buffer:
//! 1. every sample (a `s x s` grid of sample points per pixel) keeps the depth
//!    and id of the nearest triangle covering it (a strictly nearer triangle
//!    replaces it; ties keep the lower id); depth is the triangle's plane;
//! 2. per pixel, the samples won by the same triangle are shaded once, at
//!    their centroid, from the per-vertex colour parameter and shading
//!    interpolated barycentrically, and weighted by their number; samples no
//!    triangle covers count as background; the sum over the `s x s` samples is
//!    averaged (a box filter on sRGB values). This is multisample
//!    anti-aliasing: edges get `s x s` coverage levels, interiors cost one
//!    shading per pixel.
//!
//! Coverage uses edge functions evaluated in a canonical vertex order (lower
//! vertex id first) so that two triangles sharing an edge compute exactly
//! opposite values on it: with the inclusive test `>= 0` no sample on a shared
//! edge can fall between them, so closed meshes show no cracks.
//! Both orientations are drawn (two-sided), so an inside-out mesh still renders.

use empiq_mesh::Vec3;
use rayon::prelude::*;

use crate::camera::{Framing, shade};
use crate::colour::LUT_SIZE;
use crate::image::{Image, Rect};
use crate::{Colormap, Rgb};

/// Triangle id meaning "no triangle covers this sample".
pub(crate) const NO_TRIANGLE: u32 = u32::MAX;

/// Output pixel rows per parallel band.
const BAND_ROWS: usize = 16;

/// Fraction of the picture left empty on each side around the mesh.
pub(crate) const MARGIN: f64 = 0.05;

/// How the surface is coloured before shading.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Paint<'a> {
    /// One colour everywhere.
    Flat(Rgb),
    /// A scalar per vertex, mapped linearly from `low..high` to `0..1` (values
    /// outside clamp; `low == high` maps everything to 0), interpolated across
    /// each triangle, then looked up in `map`.
    Field {
        values: &'a [f64],
        map: Colormap,
        low: f64,
        high: f64,
    },
}

/// Everything the bands need: vertices in sample coordinates, shading and
/// colour parameters per vertex.
struct ScreenMesh<'a> {
    triangles: &'a [[u32; 3]],
    /// Sample-space x (right) and y (down) of each vertex.
    xy: Vec<[f64; 2]>,
    /// Towards-the-viewer depth of each vertex (larger is nearer).
    depth: Vec<f64>,
    /// `AMBIENT + DIFFUSE |n . l|` at each vertex.
    shade: Vec<f32>,
    /// Colour-map parameter in `[0, 1]` of each vertex (empty for flat paint).
    t: Vec<f32>,
    /// Colour-map lookup table, or the flat colour as a single entry.
    lut: Vec<[f32; 3]>,
    /// Samples per row of the viewport.
    sample_width: usize,
    /// Sample rows of the viewport.
    sample_height: usize,
    /// Samples per pixel side.
    supersample: usize,
}

/// A validated mesh with its colouring, ready to draw.
#[derive(Clone, Copy, Debug)]
pub(crate) struct MeshDrawing<'a> {
    pub positions: &'a [Vec3],
    pub triangles: &'a [[u32; 3]],
    /// Must come from `positions` and `triangles`; it proves they are valid.
    pub framing: Framing,
    /// `Paint::Field` values have one entry per position.
    pub paint: Paint<'a>,
}

/// Draws the mesh into `rect` of `target`, filling the rest of `rect` with
/// `background`.
pub(crate) fn draw_mesh(
    target: &mut Image,
    rect: Rect,
    drawing: &MeshDrawing<'_>,
    supersample: u32,
    background: Rgb,
) {
    let mesh = ScreenMesh::new(drawing, rect, supersample);
    let bins = bin_triangles(&mesh);
    let image_width = target.width() as usize;
    let row_bytes = image_width * 3;
    let first = rect.y as usize * row_bytes;
    let last = (rect.y + rect.height) as usize * row_bytes;
    let background = background.to_f32();
    target.rgb8_mut()[first..last]
        .par_chunks_mut(BAND_ROWS * row_bytes)
        .enumerate()
        .for_each_init(BandScratch::default, |scratch, (band, rows)| {
            let triangles = &bins.ids[bins.starts[band]..bins.starts[band + 1]];
            scratch.rasterise(&mesh, band, triangles);
            scratch.resolve(&mesh, band, background, rows, row_bytes, rect.x as usize);
        });
}

impl<'a> ScreenMesh<'a> {
    fn new(drawing: &MeshDrawing<'a>, rect: Rect, supersample: u32) -> Self {
        let MeshDrawing {
            positions,
            triangles,
            framing,
            paint,
        } = *drawing;
        let s = supersample as usize;
        let (sample_width, sample_height) = (rect.width as usize * s, rect.height as usize * s);
        let frame = framing.frame;
        let (r0, r1) = framing.right_range;
        let (u0, u1) = framing.up_range;
        let usable = 1.0 - 2.0 * MARGIN;
        let scale = (sample_width as f64 * usable / (r1 - r0))
            .min(sample_height as f64 * usable / (u1 - u0));
        let (mid_right, mid_up) = ((r0 + r1) * 0.5, (u0 + u1) * 0.5);
        let (centre_x, centre_y) = (sample_width as f64 * 0.5, sample_height as f64 * 0.5);

        let normalised: Vec<Vec3> = positions
            .par_iter()
            .map(|&p| framing.normalised(p))
            .collect();
        let xy = normalised
            .par_iter()
            .map(|q| {
                [
                    centre_x + scale * (q.dot(&frame.right) - mid_right),
                    centre_y - scale * (q.dot(&frame.up) - mid_up),
                ]
            })
            .collect();
        let depth = normalised
            .par_iter()
            .map(|q| q.dot(&frame.towards_viewer))
            .collect();

        // Area-weighted vertex normals, accumulated in triangle order.
        let mut normals = vec![Vec3::zeros(); positions.len()];
        for corners in triangles {
            let [a, b, c] = corners.map(|i| normalised[i as usize]);
            let n = (b - a).cross(&(c - a));
            for &i in corners {
                normals[i as usize] += n;
            }
        }
        let shade = normals
            .par_iter()
            .map(|n| {
                let length = n.norm();
                let unit = if length > 0.0 {
                    n / length
                } else {
                    Vec3::zeros()
                };
                shade(unit, frame.light) as f32
            })
            .collect();

        let (t, lut) = match paint {
            Paint::Flat(colour) => (Vec::new(), vec![colour.to_f32()]),
            Paint::Field {
                values,
                map,
                low,
                high,
            } => {
                let span = high - low;
                let t = values
                    .par_iter()
                    .map(|&v| {
                        if span > 0.0 {
                            ((v - low) / span).clamp(0.0, 1.0) as f32
                        } else {
                            0.0
                        }
                    })
                    .collect();
                (t, map.lookup_table())
            }
        };
        Self {
            triangles,
            xy,
            depth,
            shade,
            t,
            lut,
            sample_width,
            sample_height,
            supersample: s,
        }
    }

    fn band_sample_rows(&self) -> usize {
        BAND_ROWS * self.supersample
    }

    fn band_count(&self) -> usize {
        self.sample_height.div_ceil(self.band_sample_rows())
    }

    /// Inclusive sample index range whose centres `i + 0.5` lie in `[low, high]`,
    /// clipped to `0..limit`; `None` if empty.
    fn sample_span(low: f64, high: f64, limit: usize) -> Option<(usize, usize)> {
        let first = (low - 0.5).ceil().max(0.0);
        let last = (high - 0.5).floor().min(limit as f64 - 1.0);
        (first <= last).then_some((first as usize, last as usize))
    }

    /// Sample-space bounding spans (columns, rows) of triangle `t`.
    fn triangle_spans(&self, corners: [u32; 3]) -> Option<((usize, usize), (usize, usize))> {
        let [a, b, c] = corners.map(|i| self.xy[i as usize]);
        let columns = Self::sample_span(
            a[0].min(b[0]).min(c[0]),
            a[0].max(b[0]).max(c[0]),
            self.sample_width,
        )?;
        let rows = Self::sample_span(
            a[1].min(b[1]).min(c[1]),
            a[1].max(b[1]).max(c[1]),
            self.sample_height,
        )?;
        Some((columns, rows))
    }

    /// The shaded colour of triangle `id` at sample-space point `(x, y)`,
    /// which should lie in the triangle.
    fn colour_at(&self, id: u32, x: f64, y: f64) -> [f32; 3] {
        let [a, b, c] = self.triangles[id as usize].map(|i| i as usize);
        let ([ax, ay], [bx, by], [cx, cy]) = (self.xy[a], self.xy[b], self.xy[c]);
        let area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
        // Barycentric weights of b and c; the caller never passes a zero-area triangle.
        let l1 = (((cx - x) * (ay - y) - (cy - y) * (ax - x)) / area) as f32;
        let l2 = (((ax - x) * (by - y) - (ay - y) * (bx - x)) / area) as f32;
        let l0 = 1.0 - l1 - l2;
        let light = l0 * self.shade[a] + l1 * self.shade[b] + l2 * self.shade[c];
        let base = if self.t.is_empty() {
            self.lut[0]
        } else {
            let t = l0 * self.t[a] + l1 * self.t[b] + l2 * self.t[c];
            let index = (t * (LUT_SIZE - 1) as f32 + 0.5).clamp(0.0, (LUT_SIZE - 1) as f32);
            self.lut[index as usize]
        };
        base.map(|channel| channel * light)
    }
}

/// Triangle ids grouped by band, in ascending order within each band.
struct Bins {
    /// `ids[starts[b]..starts[b + 1]]` are the triangles touching band `b`.
    starts: Vec<usize>,
    ids: Vec<u32>,
}

/// Counting sort of triangles into the bands their sample rows touch.
fn bin_triangles(mesh: &ScreenMesh<'_>) -> Bins {
    let band_rows = mesh.band_sample_rows();
    let bands: Vec<Option<(usize, usize)>> = mesh
        .triangles
        .par_iter()
        .map(|&corners| {
            mesh.triangle_spans(corners)
                .map(|(_, (r0, r1))| (r0 / band_rows, r1 / band_rows))
        })
        .collect();
    let mut starts = vec![0usize; mesh.band_count() + 1];
    for &(first, last) in bands.iter().flatten() {
        for band in first..=last {
            starts[band + 1] += 1;
        }
    }
    for band in 0..mesh.band_count() {
        starts[band + 1] += starts[band];
    }
    let mut fill = starts.clone();
    let mut ids = vec![0u32; starts[mesh.band_count()]];
    for (id, span) in bands.iter().enumerate() {
        if let Some((first, last)) = *span {
            for band in first..=last {
                ids[fill[band]] = id as u32;
                fill[band] += 1;
            }
        }
    }
    Bins { starts, ids }
}

/// An edge function `E(x, y) = a x + b y + c`, positive on the inner side.
#[derive(Clone, Copy)]
struct Edge {
    a: f64,
    b: f64,
    c: f64,
}

impl Edge {
    /// The edge from vertex `i` to vertex `j`, computed from the lower id to the
    /// higher so that `edge(i, j)` is exactly `-edge(j, i)`.
    fn new(xy: &[[f64; 2]], i: u32, j: u32) -> Self {
        let (from, to, sign) = if i < j { (i, j, 1.0) } else { (j, i, -1.0) };
        let ([ux, uy], [vx, vy]) = (xy[from as usize], xy[to as usize]);
        let a = uy - vy;
        let b = vx - ux;
        let c = -(a * ux + b * uy);
        Self {
            a: a * sign,
            b: b * sign,
            c: c * sign,
        }
    }

    fn at(self, x: f64, y: f64) -> f64 {
        self.a * x + self.b * y + self.c
    }

    fn flipped(self) -> Self {
        Self {
            a: -self.a,
            b: -self.b,
            c: -self.c,
        }
    }
}

/// Per-thread sample buffers, reused from band to band.
#[derive(Default)]
struct BandScratch {
    depth: Vec<f64>,
    id: Vec<u32>,
}

impl BandScratch {
    /// Fills the visibility buffer of `band` from `triangles` (ascending ids).
    ///
    /// Per sample row, the edge functions are split as `a x + (b y + c)`; the
    /// row term is computed once, and as it is the exact negation of the
    /// neighbouring triangle's, shared edges stay watertight. The covered span
    /// of a row is estimated from the edges' crossings, widened by one sample
    /// on each side, and every sample in it is tested exactly.
    // Kept out of line, like `resolve`, so that profiles show the two phases.
    #[inline(never)]
    fn rasterise(&mut self, mesh: &ScreenMesh<'_>, band: usize, triangles: &[u32]) {
        let band_rows = mesh.band_sample_rows();
        let first_row = band * band_rows;
        let rows = band_rows.min(mesh.sample_height - first_row);
        let width = mesh.sample_width;
        let count = rows * width;
        self.depth.clear();
        self.depth.resize(count, f64::NEG_INFINITY);
        self.id.clear();
        self.id.resize(count, NO_TRIANGLE);

        for &id in triangles {
            let corners = mesh.triangles[id as usize];
            let Some(((x0, x1), (y0, y1))) = mesh.triangle_spans(corners) else {
                continue;
            };
            let (y0, y1) = (y0.max(first_row), y1.min(first_row + rows - 1));
            let [a, b, c] = corners;
            let mut edges = [
                Edge::new(&mesh.xy, b, c),
                Edge::new(&mesh.xy, c, a),
                Edge::new(&mesh.xy, a, b),
            ];
            let [cx, cy] = mesh.xy[c as usize];
            let mut area = edges[2].at(cx, cy);
            if area == 0.0 || !area.is_finite() {
                continue;
            }
            if area < 0.0 {
                // Seen from behind: flip so the inside is positive.
                edges = edges.map(Edge::flipped);
                area = -area;
            }
            // Depth is the plane through the corners: z = za + l1 (zb - za) + l2 (zc - za)
            // with l1 = E1 / area, l2 = E2 / area.
            let za = mesh.depth[a as usize];
            let (kb, kc) = (
                (mesh.depth[b as usize] - za) / area,
                (mesh.depth[c as usize] - za) / area,
            );
            let depth_plane = Edge {
                a: kb * edges[1].a + kc * edges[2].a,
                b: kb * edges[1].b + kc * edges[2].b,
                c: za + kb * edges[1].c + kc * edges[2].c,
            };
            let (left_limit, right_limit) = (x0 as f64, x1 as f64);
            for y in y0..=y1 {
                let py = y as f64 + 0.5;
                let row_terms = edges.map(|e| e.b * py + e.c);
                // Sample centres x + 0.5 inside all three half-planes, estimated.
                let (mut low, mut high) = (left_limit - 1.0, right_limit + 1.0);
                let mut empty = false;
                for (edge, &row_term) in edges.iter().zip(&row_terms) {
                    if edge.a > 0.0 {
                        low = low.max(-row_term / edge.a - 0.5);
                    } else if edge.a < 0.0 {
                        high = high.min(-row_term / edge.a - 0.5);
                    } else {
                        empty |= row_term < 0.0;
                    }
                }
                if empty {
                    continue;
                }
                // Truncation instead of floor/ceil (which are library calls on
                // baseline x86-64) only widens the span, and the widening is
                // tested exactly below.
                let first = (low.max(left_limit) as usize).saturating_sub(1).max(x0);
                let last = ((high.min(right_limit) as i64 + 1).max(-1)).min(x1 as i64);
                if (first as i64) > last {
                    continue;
                }
                let row = (y - first_row) * width;
                let depth_row = depth_plane.b * py + depth_plane.c;
                for x in first..=last as usize {
                    let px = x as f64 + 0.5;
                    let inside = edges[0].a * px + row_terms[0] >= 0.0
                        && edges[1].a * px + row_terms[1] >= 0.0
                        && edges[2].a * px + row_terms[2] >= 0.0;
                    if !inside {
                        continue;
                    }
                    let depth = depth_plane.a * px + depth_row;
                    let sample = row + x;
                    if depth > self.depth[sample] {
                        self.depth[sample] = depth;
                        self.id[sample] = id;
                    }
                }
            }
        }
    }

    /// Averages each pixel's samples into `rows` (whole image rows of this
    /// band), starting at byte column `3 * x_offset`.
    ///
    /// The samples of a pixel covered by the same triangle are shaded once, at
    /// their centroid, and weighted by their count (as multisample
    /// anti-aliasing does); uncovered samples count as background.
    #[inline(never)]
    fn resolve(
        &self,
        mesh: &ScreenMesh<'_>,
        band: usize,
        background: [f32; 3],
        rows: &mut [u8],
        row_bytes: usize,
        x_offset: usize,
    ) {
        let s = mesh.supersample;
        let width = mesh.sample_width;
        let pixels_wide = width / s;
        let band_rows = mesh.band_sample_rows();
        let first_row = band * band_rows;
        let sample_rows = band_rows.min(mesh.sample_height - first_row);
        let weight = 1.0 / (s * s) as f32;
        // (triangle id, samples, sum of sample columns, sum of sample rows).
        let mut groups: Vec<(u32, usize, usize, usize)> = Vec::with_capacity(s * s);
        for (pixel_row, out) in rows.chunks_mut(row_bytes).take(sample_rows / s).enumerate() {
            for pixel in 0..pixels_wide {
                groups.clear();
                let first_id = self.id[pixel_row * s * width + pixel * s];
                let uniform = (0..s).all(|sy| {
                    let start = (pixel_row * s + sy) * width + pixel * s;
                    self.id[start..start + s].iter().all(|&id| id == first_id)
                });
                if uniform {
                    // The common interior case, with the same sums as the loop below.
                    let (n, base) = (s * s, pixel_row * s);
                    groups.push((
                        first_id,
                        n,
                        s * (pixel * s * s + s * (s - 1) / 2),
                        s * (base * s + s * (s - 1) / 2),
                    ));
                }
                for sy in (0..s).filter(|_| !uniform) {
                    let row = pixel_row * s + sy;
                    for sx in 0..s {
                        let column = pixel * s + sx;
                        let id = self.id[row * width + column];
                        match groups.iter_mut().find(|g| g.0 == id) {
                            Some(group) => {
                                group.1 += 1;
                                group.2 += column;
                                group.3 += row;
                            }
                            None => groups.push((id, 1, column, row)),
                        }
                    }
                }
                let mut sum = [0.0f32; 3];
                // Groups are in order of first appearance, so the sum's order is fixed.
                for &(id, count, column_sum, row_sum) in &groups {
                    let colour = if id == NO_TRIANGLE {
                        background
                    } else {
                        let n = count as f64;
                        let x = column_sum as f64 / n + 0.5;
                        let y = first_row as f64 + row_sum as f64 / n + 0.5;
                        mesh.colour_at(id, x, y)
                    };
                    for k in 0..3 {
                        sum[k] += colour[k] * count as f32;
                    }
                }
                let at = (x_offset + pixel) * 3;
                for k in 0..3 {
                    // Round half up; the sum is never negative.
                    out[at + k] = (sum[k] * weight + 0.5).min(255.0) as u8;
                }
            }
        }
    }
}
