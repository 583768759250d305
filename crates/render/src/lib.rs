//! empiq-render: deterministic pictures of meshes and their modes.
//!
//! People judge a decomposition by looking at it, so `empiq render` needs
//! figures that are the same on every machine and every run. This crate is a
//! small software rasteriser and figure composer with no GPU, no system fonts
//! and no floating-point reduction across threads: the same input and options
//! give byte-identical PNGs, with one thread or many.
//!
//! The building blocks are [`Colouring`] (a flat colour, or a per-vertex field
//! through a colour map), [`Panel`] (mesh + colouring + title) and
//! [`render_grid`], which lays panels out with titles and colour bars and
//! returns an [`Image`] that encodes to PNG.
//!
//! ```
//! use empiq_mesh::shapes;
//! use empiq_render::{Colouring, Panel, RenderOptions, render_panel};
//!
//! let ico = shapes::icosphere(2);
//! let height: Vec<f64> = ico.positions.iter().map(|p| p.z).collect();
//! let panel = Panel::new(
//!     &ico.positions,
//!     &ico.triangles,
//!     Colouring::diverging(&height, None).unwrap(),
//!     "z",
//! );
//! let image = render_panel(&panel, 128, 128, &RenderOptions::default()).unwrap();
//! assert_eq!((image.width(), image.height()), (128, 128));
//! assert!(image.encode_png().starts_with(b"\x89PNG"));
//! ```
//!
//! # Conventions
//!
//! **Camera.** Orthographic. A [`View`] gives azimuth and elevation in degrees
//! in the mesh's own frame, `+z` up: the camera looks from
//! `(cos el cos az, cos el sin az, sin el)` towards the mesh; `View { 0, 0 }`
//! looks from `+x` with `+y` to the right and `+z` up; the default is 30/20.
//! The picture's right-hand axis is `(-sin az, cos az, 0)` at every elevation.
//! The camera is fitted to the bounding box of the projected vertices (those
//! used by a triangle): the mesh is centred and scaled uniformly so that this
//! box fills the picture less a 5% margin on each side.
//!
//! **Visibility and sides.** A z-buffer keeps the nearest surface per sample;
//! ties keep the lower triangle index. Faces are not culled: both sides are
//! drawn and shaded alike with `|n . l|`, so meshes of either orientation, or
//! open ones, render sensibly. For a closed mesh the back faces are hidden by
//! the z-buffer.
//!
//! **Light.** One directional light fixed to the camera, pointing from
//! `(-0.35, 0.45, 1)` in (right, up, towards-viewer) coordinates, i.e. a
//! headlight moved up and to the left. Shading is Gouraud: at each vertex
//! `shade = 0.25 + 0.7 |n . l|` with `n` the area-weighted vertex normal; the
//! colour at a point is `base colour x shade`, with the shade interpolated
//! barycentrically. There is no specular term and no gamma handling: colour
//! maps, shading and averaging act on sRGB values.
//!
//! **Colour.** A field's value is normalised per vertex to
//! `t = (v - lo) / (hi - lo)` clamped to `[0, 1]`; `t` is interpolated
//! barycentrically across each triangle, and the map is looked up where the
//! pixel is shaded (1024-entry table). Interpolating the value rather than the
//! colour keeps a zero crossing white instead of a
//! muddy blend of red and blue. Maps ([`Colormap`]):
//! - [`Colormap::RdBu`]: ColorBrewer RdBu, 11 classes, reversed (blue for
//!   negative, `#f7f7f7` at zero, red for positive), used with the symmetric
//!   range `±max|v|` or a given limit by [`Colouring::diverging`];
//! - [`Colormap::Viridis`]: matplotlib's viridis, from 17 equally spaced
//!   control points of its 256-entry table, over `[min, max]` or a given range
//!   by [`Colouring::sequential`].
//!
//! Control points are equally spaced in `t` and interpolated linearly in sRGB.
//!
//! **Anti-aliasing.** Multisampling with a regular `s x s` grid of samples per
//! pixel at offsets `(i + 0.5) / s`, `s = RenderOptions::supersample` (default
//! 3, at most 4; 1 turns it off). Visibility is resolved per sample; the
//! samples of a pixel won by one triangle are shaded once at their centroid,
//! and the pixel is the equally weighted mean over its samples (background for
//! uncovered ones). Coverage uses edge functions with an inclusive test
//! evaluated in a canonical vertex order, which leaves no cracks between
//! triangles sharing an edge.
//!
//! **Text.** An embedded 5x7 bitmap font ([`font`]) for printable ASCII,
//! scaled by whole pixels; numbers on colour bars use [`format_compact`].
//!
//! **Parallelism and determinism.** Pixels are computed in fixed bands of 16
//! rows, each by one rayon task from its triangles in ascending order; nothing
//! is summed across bands, so results do not depend on the thread count.
//! PNGs are written with fixed settings and no time stamp.
//!
//! **Errors.** Bad input gives a [`RenderError`], never a panic and never an
//! empty picture: degenerate meshes, bad indices, mismatched or non-finite
//! values, constant fields under a diverging map, and unreasonable sizes.

mod camera;
mod colour;
mod error;
mod figure;
pub mod font;
mod image;
mod number;
mod raster;

pub use camera::View;
pub use colour::{Colormap, Rgb};
pub use error::RenderError;
pub use figure::{
    Colouring, MAX_SUPERSAMPLE, MAX_TEXT_SCALE, MIN_VIEWPORT_SIDE, Panel, RenderOptions,
    render_grid, render_mesh, render_panel,
};
pub use image::{Image, MAX_IMAGE_SIDE};
pub use number::format_compact;
