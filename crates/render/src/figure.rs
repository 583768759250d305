//! Panels and figures: what `empiq render` asks for.
//!
//! A figure is a grid of equally sized panels. Each panel shows one mesh with
//! one colouring, a title above it and, for scalar fields, a colour bar below
//! it labelled with the numeric range. Every panel reserves the same title and
//! colour-bar space (flat-coloured panels leave the bar empty), so the meshes
//! of one row line up and can be compared at a glance.
//!
//! All inputs are validated before the figure's pixel buffer is allocated, and
//! a failing panel is reported by index and title.

use std::borrow::Cow;

use empiq_mesh::Vec3;

use crate::camera::{Framing, View};
use crate::font::{GLYPH_ADVANCE, text_height, text_width};
use crate::image::{Image, Rect, check_image_size};
use crate::number::format_compact;
use crate::raster::{MeshDrawing, Paint, draw_mesh};
use crate::{Colormap, RenderError, Rgb};

/// Largest supersampling factor (samples per pixel side) accepted.
pub const MAX_SUPERSAMPLE: u32 = 4;
/// Largest text scale accepted.
pub const MAX_TEXT_SCALE: u32 = 16;
/// Smallest mesh picture side (in pixels) a panel must leave after its title
/// and colour bar.
pub const MIN_VIEWPORT_SIDE: u32 = 16;

/// How a figure is drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOptions {
    /// Viewing direction for panels that do not set their own.
    pub view: View,
    /// Samples per pixel side for anti-aliasing, `1..=MAX_SUPERSAMPLE`
    /// (3 means a 3 x 3 grid of samples per pixel).
    pub supersample: u32,
    /// Colour behind the meshes and around the panels.
    pub background: Rgb,
    /// Colour of titles, labels, ticks and the colour-bar frame.
    pub ink: Rgb,
    /// Size of a font pixel in image pixels; `None` picks
    /// `max(1, (min(panel_w, panel_h) + 150) / 300)`, e.g. 1 at 128 px, 2 at 512, 3 at 1024.
    pub text_scale: Option<u32>,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            view: View::default(),
            supersample: 3,
            background: Rgb::new(250, 250, 250),
            ink: Rgb::new(34, 34, 34),
            text_scale: None,
        }
    }
}

/// How a panel's surface is coloured: one flat colour, or a per-vertex field
/// through a colour map with a fixed range. Built only by the checked
/// constructors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Colouring<'a> {
    kind: ColouringKind<'a>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum ColouringKind<'a> {
    Flat(Rgb),
    Field {
        values: &'a [f64],
        map: Colormap,
        low: f64,
        high: f64,
    },
}

impl<'a> Colouring<'a> {
    /// The same colour everywhere (shaded like any other surface).
    pub fn flat(colour: Rgb) -> Self {
        Self {
            kind: ColouringKind::Flat(colour),
        }
    }

    /// A field oscillating around zero (an IMF), through [`Colormap::RdBu`]
    /// with the symmetric range `-limit..=limit`; zero is the map's near-white
    /// middle. `limit` defaults to `max |v|`; values beyond it clamp.
    ///
    /// # Errors
    /// [`RenderError::NoValues`] for an empty slice;
    /// [`RenderError::NonFiniteValue`] naming the first NaN or infinite value;
    /// [`RenderError::ConstantField`] if all values are equal (a constant IMF
    /// has nothing to show, whatever the limit);
    /// [`RenderError::InvalidRange`] if `limit` is not finite and positive.
    pub fn diverging(values: &'a [f64], limit: Option<f64>) -> Result<Self, RenderError> {
        check_values(values)?;
        let first = values[0];
        if values.iter().all(|&v| v == first) {
            return Err(RenderError::ConstantField { value: first });
        }
        let limit = match limit {
            Some(limit) if limit.is_finite() && limit > 0.0 => limit,
            Some(limit) => {
                return Err(RenderError::InvalidRange {
                    min: -limit,
                    max: limit,
                    reason: "a diverging limit must be finite and positive",
                });
            }
            // Not constant, so some value is non-zero and the maximum is positive.
            None => values.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        };
        Ok(Self {
            kind: ColouringKind::Field {
                values,
                map: Colormap::RdBu,
                low: -limit,
                high: limit,
            },
        })
    }

    /// A one-signed field (residual, error) through [`Colormap::Viridis`] over
    /// `range` (default: the values' minimum and maximum); values outside
    /// clamp. A range of zero width is allowed and shows everything in the
    /// map's first colour.
    ///
    /// # Errors
    /// [`RenderError::NoValues`], [`RenderError::NonFiniteValue`] as for
    /// [`Colouring::diverging`]; [`RenderError::InvalidRange`] if `range` is not
    /// finite or has `min > max`.
    pub fn sequential(values: &'a [f64], range: Option<(f64, f64)>) -> Result<Self, RenderError> {
        check_values(values)?;
        let (low, high) = match range {
            Some((low, high)) => {
                if !(low.is_finite() && high.is_finite()) {
                    return Err(RenderError::InvalidRange {
                        min: low,
                        max: high,
                        reason: "the ends must be finite",
                    });
                }
                if low > high {
                    return Err(RenderError::InvalidRange {
                        min: low,
                        max: high,
                        reason: "the minimum is above the maximum",
                    });
                }
                (low, high)
            }
            None => values
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                    (lo.min(v), hi.max(v))
                }),
        };
        Ok(Self {
            kind: ColouringKind::Field {
                values,
                map: Colormap::Viridis,
                low,
                high,
            },
        })
    }

    /// The per-vertex values, if this is a field colouring.
    pub fn values(&self) -> Option<&'a [f64]> {
        match self.kind {
            ColouringKind::Flat(_) => None,
            ColouringKind::Field { values, .. } => Some(values),
        }
    }

    /// The colour map, if this is a field colouring.
    pub fn colormap(&self) -> Option<Colormap> {
        match self.kind {
            ColouringKind::Flat(_) => None,
            ColouringKind::Field { map, .. } => Some(map),
        }
    }

    /// The value range mapped onto the colour map's ends, if this is a field
    /// colouring.
    pub fn range(&self) -> Option<(f64, f64)> {
        match self.kind {
            ColouringKind::Flat(_) => None,
            ColouringKind::Field { low, high, .. } => Some((low, high)),
        }
    }

    fn paint(&self) -> Paint<'a> {
        match self.kind {
            ColouringKind::Flat(colour) => Paint::Flat(colour),
            ColouringKind::Field {
                values,
                map,
                low,
                high,
            } => Paint::Field {
                values,
                map,
                low,
                high,
            },
        }
    }
}

/// Non-empty and finite, or the error naming the first bad vertex.
fn check_values(values: &[f64]) -> Result<(), RenderError> {
    if values.is_empty() {
        return Err(RenderError::NoValues);
    }
    if let Some(vertex) = values.iter().position(|v| !v.is_finite()) {
        return Err(RenderError::NonFiniteValue {
            vertex,
            value: values[vertex],
        });
    }
    Ok(())
}

/// One picture of a figure: a mesh, its colouring and a title.
///
/// Nothing is checked until it is rendered. The mesh is expected to be closed
/// and outward-oriented (as an `empiq_mesh::SphereMesh` is), but any
/// triangle list with valid indices renders, both sides being shaded alike.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel<'a> {
    /// Vertex positions.
    pub positions: &'a [Vec3],
    /// Triangles as indices into `positions`.
    pub triangles: &'a [[u32; 3]],
    /// Surface colouring; a field must have one value per position.
    pub colouring: Colouring<'a>,
    /// Text above the picture, e.g. `"IMF 3, 412 extrema, 4.1% energy"`.
    /// Printable ASCII; other characters show as `?`, and a title too long for
    /// the panel is cut short with `...`.
    pub title: String,
    /// Viewing direction for this panel, overriding [`RenderOptions::view`].
    pub view: Option<View>,
}

impl<'a> Panel<'a> {
    /// A panel using the figure's view.
    pub fn new(
        positions: &'a [Vec3],
        triangles: &'a [[u32; 3]],
        colouring: Colouring<'a>,
        title: impl Into<String>,
    ) -> Self {
        Self {
            positions,
            triangles,
            colouring,
            title: title.into(),
            view: None,
        }
    }

    /// The same panel seen from `view`.
    pub fn with_view(mut self, view: View) -> Self {
        self.view = Some(view);
        self
    }

    /// Validates the panel for `view` without allocating.
    fn prepare(&self, default_view: View) -> Result<MeshDrawing<'a>, RenderError> {
        if let Some(values) = self.colouring.values()
            && values.len() != self.positions.len()
        {
            return Err(RenderError::ValueCountMismatch {
                values: values.len(),
                vertices: self.positions.len(),
            });
        }
        let view = self.view.unwrap_or(default_view);
        let framing = Framing::new(self.positions, self.triangles, view)?;
        Ok(MeshDrawing {
            positions: self.positions,
            triangles: self.triangles,
            framing,
            paint: self.colouring.paint(),
        })
    }
}

/// Where the parts of a panel go, relative to the panel's top-left corner.
#[derive(Clone, Copy, Debug)]
struct PanelLayout {
    text_scale: u32,
    title: Rect,
    viewport: Rect,
    bar: Rect,
    /// Top of the labels under the colour bar.
    label_y: u32,
}

impl PanelLayout {
    /// From top to bottom, in font pixels: an edge margin (3), the title line
    /// (7), padding (2), the picture, padding (2), the colour bar (5), ticks
    /// (2), a gap (1), labels (7) and an edge margin (3). The sides have a
    /// padding of 2.
    fn new(width: u32, height: u32, text_scale: u32) -> Result<Self, RenderError> {
        let ts = i64::from(text_scale);
        let (pad, edge) = (2 * ts, 3 * ts);
        let text = text_height(text_scale) as i64;
        let (w, h) = (i64::from(width), i64::from(height));
        let label_y = h - edge - text;
        let bar_bottom = label_y - ts - 2 * ts;
        let bar_y = bar_bottom - 5 * ts;
        let viewport_y = edge + text + pad;
        let viewport_height = bar_y - pad - viewport_y;
        let viewport_width = w - 2 * pad;
        let min = i64::from(MIN_VIEWPORT_SIDE);
        if viewport_width < min || viewport_height < min {
            return Err(RenderError::PanelTooSmall {
                width,
                height,
                viewport_width: viewport_width.max(0) as u32,
                viewport_height: viewport_height.max(0) as u32,
                min: MIN_VIEWPORT_SIDE,
            });
        }
        let rect = |x: i64, y: i64, w: i64, h: i64| Rect {
            x: x as u32,
            y: y as u32,
            width: w as u32,
            height: h as u32,
        };
        let bar_width = (viewport_width * 4 / 5).max(1);
        Ok(Self {
            text_scale,
            title: rect(pad, edge, viewport_width, text),
            viewport: rect(pad, viewport_y, viewport_width, viewport_height),
            bar: rect((w - bar_width) / 2, bar_y, bar_width, 5 * ts),
            label_y: label_y as u32,
        })
    }
}

/// Checks the options that do not depend on the panel size.
fn check_options(options: &RenderOptions) -> Result<(), RenderError> {
    if !(1..=MAX_SUPERSAMPLE).contains(&options.supersample) {
        return Err(RenderError::Supersample {
            value: options.supersample,
            max: MAX_SUPERSAMPLE,
        });
    }
    if let Some(scale) = options.text_scale
        && !(1..=MAX_TEXT_SCALE).contains(&scale)
    {
        return Err(RenderError::TextScale {
            value: scale,
            max: MAX_TEXT_SCALE,
        });
    }
    crate::camera::CameraFrame::new(options.view)?;
    Ok(())
}

fn text_scale_for(options: &RenderOptions, width: u32, height: u32) -> u32 {
    options
        .text_scale
        .unwrap_or_else(|| ((width.min(height) + 150) / 300).clamp(1, MAX_TEXT_SCALE))
}

/// Renders `panels` in a grid, left to right then top to bottom, with
/// `min(columns, panels.len())` columns of `panel_w` x `panel_h` pixel cells.
/// Each cell has the panel's title, its shaded mesh, and (for fields) a colour
/// bar labelled with the range: `min, 0, max` for diverging maps, `min, max`
/// for sequential ones. Unused cells of the last row are background.
///
/// # Errors
/// [`RenderError::NoPanels`], [`RenderError::ZeroColumns`],
/// [`RenderError::Supersample`], [`RenderError::TextScale`],
/// [`RenderError::InvalidView`], [`RenderError::ImageSize`] (a zero panel side
/// or a figure side above [`crate::MAX_IMAGE_SIDE`]),
/// [`RenderError::PanelTooSmall`], and [`RenderError::Panel`] wrapping the
/// first failing panel's reason (see [`render_panel`]).
pub fn render_grid(
    panels: &[Panel<'_>],
    columns: usize,
    panel_w: u32,
    panel_h: u32,
    options: &RenderOptions,
) -> Result<Image, RenderError> {
    check_options(options)?;
    if panels.is_empty() {
        return Err(RenderError::NoPanels);
    }
    if columns == 0 {
        return Err(RenderError::ZeroColumns);
    }
    let columns = columns.min(panels.len());
    let rows = panels.len().div_ceil(columns);
    let width = (columns as u64).saturating_mul(u64::from(panel_w));
    let height = (rows as u64).saturating_mul(u64::from(panel_h));
    check_image_size(width, height)?;
    let layout = PanelLayout::new(panel_w, panel_h, text_scale_for(options, panel_w, panel_h))?;

    let drawings = panels
        .iter()
        .enumerate()
        .map(|(index, panel)| {
            panel
                .prepare(options.view)
                .map_err(|source| RenderError::Panel {
                    index,
                    title: panel.title.clone(),
                    source: Box::new(source),
                })
        })
        .collect::<Result<Vec<_>, _>>()?;

    let mut image = Image::new(width as u32, height as u32, options.background)?;
    for (index, (panel, drawing)) in panels.iter().zip(&drawings).enumerate() {
        let x = (index % columns) as u32 * panel_w;
        let y = (index / columns) as u32 * panel_h;
        draw_panel(&mut image, x, y, &layout, panel, drawing, options);
    }
    Ok(image)
}

/// Renders one panel (title, mesh, colour bar) as a `width` x `height` image.
///
/// # Errors
/// As [`render_grid`], but a panel's own failure is returned directly:
/// [`RenderError::ValueCountMismatch`], [`RenderError::EmptyTriangles`],
/// [`RenderError::TooManyTriangles`], [`RenderError::TriangleIndexOutOfRange`],
/// [`RenderError::NonFinitePosition`], [`RenderError::ZeroArea`],
/// [`RenderError::FlatInView`], [`RenderError::InvalidView`].
pub fn render_panel(
    panel: &Panel<'_>,
    width: u32,
    height: u32,
    options: &RenderOptions,
) -> Result<Image, RenderError> {
    render_grid(std::slice::from_ref(panel), 1, width, height, options).map_err(|error| match error
    {
        RenderError::Panel { source, .. } => *source,
        other => other,
    })
}

/// Renders only the shaded mesh of `panel` (no title, no colour bar), filling
/// a `width` x `height` image except for a 5% margin on each side.
///
/// # Errors
/// As [`render_panel`], except that there is no minimum size beyond 1 x 1.
pub fn render_mesh(
    panel: &Panel<'_>,
    width: u32,
    height: u32,
    options: &RenderOptions,
) -> Result<Image, RenderError> {
    check_options(options)?;
    check_image_size(u64::from(width), u64::from(height))?;
    let drawing = panel.prepare(options.view)?;
    let mut image = Image::new(width, height, options.background)?;
    let rect = Rect {
        x: 0,
        y: 0,
        width,
        height,
    };
    draw_mesh(
        &mut image,
        rect,
        &drawing,
        options.supersample,
        options.background,
    );
    Ok(image)
}

/// Draws one validated panel with its top-left corner at `(x, y)`.
fn draw_panel(
    image: &mut Image,
    x: u32,
    y: u32,
    layout: &PanelLayout,
    panel: &Panel<'_>,
    drawing: &MeshDrawing<'_>,
    options: &RenderOptions,
) {
    let offset = |r: Rect| Rect {
        x: r.x + x,
        y: r.y + y,
        ..r
    };
    draw_title(
        image,
        offset(layout.title),
        layout.text_scale,
        &panel.title,
        options.ink,
    );
    draw_mesh(
        image,
        offset(layout.viewport),
        drawing,
        options.supersample,
        options.background,
    );
    if let (Some(map), Some(range)) = (panel.colouring.colormap(), panel.colouring.range()) {
        let bar = offset(layout.bar);
        draw_colour_bar(
            image,
            bar,
            layout.label_y + y,
            layout.text_scale,
            map,
            range,
            options.ink,
        );
    }
}

/// `title` centred in `rect`, cut short with `...` if it does not fit.
fn draw_title(image: &mut Image, rect: Rect, scale: u32, title: &str, ink: Rgb) {
    let fitting = fit_text(title, u64::from(rect.width), scale);
    let width = text_width(&fitting, scale) as i64;
    let x = i64::from(rect.x) + (i64::from(rect.width) - width) / 2;
    image.draw_text(x, i64::from(rect.y), &fitting, scale, ink);
}

/// The longest form of `text` (itself, or a prefix followed by `...`) that is
/// at most `width` pixels wide at `scale`.
fn fit_text(text: &str, width: u64, scale: u32) -> Cow<'_, str> {
    if text_width(text, scale) <= width {
        return Cow::Borrowed(text);
    }
    let capacity = ((width + u64::from(scale)) / u64::from(GLYPH_ADVANCE * scale)) as usize;
    if capacity <= 3 {
        return Cow::Owned(text.chars().take(capacity).collect());
    }
    let mut cut: String = text.chars().take(capacity - 3).collect();
    cut.push_str("...");
    Cow::Owned(cut)
}

/// A horizontal colour bar in `bar`, framed, with ticks and value labels
/// starting at row `label_y`.
fn draw_colour_bar(
    image: &mut Image,
    bar: Rect,
    label_y: u32,
    scale: u32,
    map: Colormap,
    (low, high): (f64, f64),
    ink: Rgb,
) {
    let (bx, by, bw, bh) = (
        i64::from(bar.x),
        i64::from(bar.y),
        i64::from(bar.width),
        i64::from(bar.height),
    );
    let line = i64::from((scale / 2).max(1));
    // Frame just outside the bar, then the gradient inside it.
    image.fill_rect(bx - line, by - line, bw + 2 * line, bh + 2 * line, ink);
    for column in 0..bw {
        let t = (column as f64 + 0.5) / bw as f64;
        image.fill_rect(bx + column, by, 1, bh, map.sample(t));
    }

    let tick_height = 2 * i64::from(scale);
    let mut ticks = vec![(bx, format_compact(low), Align::Left)];
    ticks.push((bx + bw - 1, format_compact(high), Align::Right));
    if map.is_diverging() {
        ticks.push((bx + bw / 2, format_compact(0.0), Align::Centre));
    }
    let mut placed: Vec<(i64, i64)> = Vec::new();
    let gap = i64::from(GLYPH_ADVANCE * scale);
    for (tick_x, label, align) in ticks {
        image.fill_rect(tick_x - line / 2, by + bh, line, tick_height + line, ink);
        let width = text_width(&label, scale) as i64;
        let x = match align {
            Align::Left => tick_x,
            Align::Right => tick_x + 1 - width,
            Align::Centre => tick_x - width / 2,
        }
        .max(0);
        let overlaps = placed
            .iter()
            .any(|&(a, b)| x < b + gap && a < x + width + gap);
        if !overlaps {
            image.draw_text(x, i64::from(label_y), &label, scale, ink);
            placed.push((x, x + width));
        }
    }
}

/// How a label sits relative to its tick.
#[derive(Clone, Copy)]
enum Align {
    Left,
    Right,
    Centre,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_stacks_title_picture_and_bar() {
        let layout = PanelLayout::new(1024, 1024, 3).unwrap();
        assert_eq!(
            layout.title,
            Rect {
                x: 6,
                y: 9,
                width: 1012,
                height: 21
            }
        );
        assert_eq!(layout.viewport.y, 36);
        assert!(layout.viewport.y + layout.viewport.height + 6 <= layout.bar.y);
        assert!(layout.bar.y + layout.bar.height < layout.label_y);
        assert_eq!(layout.label_y + 21 + 9, 1024);
        assert!((i64::from(layout.bar.x + layout.bar.width / 2) - 512).abs() <= 1);
    }

    #[test]
    fn tiny_panels_are_refused() {
        assert!(matches!(
            PanelLayout::new(18, 200, 1),
            Err(RenderError::PanelTooSmall {
                viewport_width: 14,
                ..
            })
        ));
        assert!(matches!(
            PanelLayout::new(200, 40, 1),
            Err(RenderError::PanelTooSmall { .. })
        ));
        assert!(PanelLayout::new(64, 64, 1).is_ok());
    }

    #[test]
    fn long_titles_are_cut_to_fit() {
        assert_eq!(fit_text("IMF 3", 29, 1), "IMF 3");
        // 29 px holds 5 glyphs at scale 1: two letters and the ellipsis.
        assert_eq!(fit_text("IMF 3, 412 extrema", 29, 1), "IM...");
        assert_eq!(text_width(&fit_text("IMF 3, 412 extrema", 29, 1), 1), 29);
        assert_eq!(fit_text("abcdef", 11, 1), "ab");
        assert_eq!(fit_text("abcdef", 3, 1), "");
    }

    #[test]
    fn colouring_ranges() {
        let values = [-1.0, 0.5, 2.0];
        let diverging = Colouring::diverging(&values, None).unwrap();
        assert_eq!(diverging.range(), Some((-2.0, 2.0)));
        assert_eq!(diverging.colormap(), Some(Colormap::RdBu));
        assert_eq!(
            Colouring::diverging(&values, Some(0.5)).unwrap().range(),
            Some((-0.5, 0.5))
        );
        let sequential = Colouring::sequential(&values, None).unwrap();
        assert_eq!(sequential.range(), Some((-1.0, 2.0)));
        assert_eq!(sequential.colormap(), Some(Colormap::Viridis));
        assert_eq!(Colouring::flat(Rgb::new(1, 2, 3)).range(), None);
    }
}
