//! Everything that can stop a picture from being drawn.
//!
//! The renderer refuses bad input instead of drawing something misleading: an
//! empty or blank PNG would look like a valid (if boring) decomposition. Each
//! variant names the offending element (vertex, triangle, panel) so the CLI can
//! pass the message on unchanged.

use std::path::PathBuf;

/// Why a render, an image operation or a PNG write failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// `render_grid` was given no panels.
    #[error("no panels to render: a figure needs at least one panel")]
    NoPanels,

    /// `render_grid` was asked for zero columns.
    #[error("a figure needs at least one column")]
    ZeroColumns,

    /// The requested image is empty or larger than [`crate::MAX_IMAGE_SIDE`] on a side.
    #[error(
        "image size {width} x {height} is not allowed: each side must be between 1 and {max} pixels"
    )]
    ImageSize {
        /// Requested width in pixels.
        width: u64,
        /// Requested height in pixels.
        height: u64,
        /// The largest side allowed.
        max: u32,
    },

    /// A panel is too small to hold its title, colour bar and a useful picture.
    #[error(
        "panel size {width} x {height} leaves a {viewport_width} x {viewport_height} picture \
         after the title and colour bar; at least {min} x {min} is needed"
    )]
    PanelTooSmall {
        /// Panel width in pixels.
        width: u32,
        /// Panel height in pixels.
        height: u32,
        /// Width left for the mesh picture.
        viewport_width: u32,
        /// Height left for the mesh picture.
        viewport_height: u32,
        /// Smallest picture side accepted.
        min: u32,
    },

    /// The pixel buffer given to [`crate::Image::from_rgb8`] has the wrong length.
    #[error("pixel buffer has {actual} bytes but a {width} x {height} RGB8 image needs {expected}")]
    PixelBufferLength {
        /// Image width.
        width: u32,
        /// Image height.
        height: u32,
        /// Bytes needed (3 per pixel).
        expected: u64,
        /// Bytes given.
        actual: usize,
    },

    /// The supersampling factor is outside `1..=MAX_SUPERSAMPLE`.
    #[error("supersampling factor {value} is not allowed: use 1 to {max} samples per pixel side")]
    Supersample {
        /// Requested factor.
        value: u32,
        /// Largest factor allowed.
        max: u32,
    },

    /// An explicit text scale of zero or above the maximum.
    #[error("text scale {value} is not allowed: use 1 to {max}")]
    TextScale {
        /// Requested scale.
        value: u32,
        /// Largest scale allowed.
        max: u32,
    },

    /// View angles must be finite numbers of degrees.
    #[error("view azimuth {azimuth_deg} / elevation {elevation_deg} degrees is not finite")]
    InvalidView {
        /// Requested azimuth.
        azimuth_deg: f64,
        /// Requested elevation.
        elevation_deg: f64,
    },

    /// The mesh has no triangles, so there is nothing to draw.
    #[error("the mesh has no triangles")]
    EmptyTriangles,

    /// More triangles than the rasteriser's 32-bit triangle ids can name.
    #[error("the mesh has {count} triangles; at most 4294967294 can be drawn")]
    TooManyTriangles {
        /// Number of triangles given.
        count: usize,
    },

    /// A triangle refers to a vertex that does not exist.
    #[error(
        "triangle {triangle} refers to vertex {index} but the mesh has {vertex_count} vertices"
    )]
    TriangleIndexOutOfRange {
        /// Index of the triangle in the triangle list.
        triangle: usize,
        /// The bad vertex index.
        index: u32,
        /// Number of vertices.
        vertex_count: usize,
    },

    /// A vertex position has a NaN or infinite coordinate.
    #[error("vertex {vertex} has a non-finite position")]
    NonFinitePosition {
        /// Index of the vertex.
        vertex: usize,
    },

    /// The triangles cover no area (all their corners coincide or are collinear).
    #[error(
        "the mesh has zero surface area (its points coincide or are collinear): nothing to draw"
    )]
    ZeroArea,

    /// Seen from the requested view the mesh is a point or a line segment.
    #[error(
        "seen from azimuth {azimuth_deg} / elevation {elevation_deg} degrees the mesh has a \
         zero-size bounding box ({width:e} x {height:e} relative to its size): nothing would be visible"
    )]
    FlatInView {
        /// View azimuth.
        azimuth_deg: f64,
        /// View elevation.
        elevation_deg: f64,
        /// Projected width, relative to the mesh's largest half-extent.
        width: f64,
        /// Projected height, relative to the mesh's largest half-extent.
        height: f64,
    },

    /// A field has no values at all.
    #[error("the field has no values")]
    NoValues,

    /// A field's length differs from the mesh's vertex count.
    #[error("the field has {values} values but the mesh has {vertices} vertices")]
    ValueCountMismatch {
        /// Length of the values slice.
        values: usize,
        /// Number of mesh vertices.
        vertices: usize,
    },

    /// A field value is NaN or infinite.
    #[error("the field value at vertex {vertex} is {value}, not a finite number")]
    NonFiniteValue {
        /// First vertex (lowest index) with a non-finite value.
        vertex: usize,
        /// The value found there.
        value: f64,
    },

    /// A diverging colour map was asked for a field that is the same everywhere.
    #[error(
        "the field is constant ({value:e} at every vertex): a diverging colour map would show \
         nothing; a constant IMF usually means the decomposition stopped early"
    )]
    ConstantField {
        /// The value every vertex has.
        value: f64,
    },

    /// An explicit colour range is not usable.
    #[error("colour range [{min}, {max}] is not usable: {reason}")]
    InvalidRange {
        /// Lower end given.
        min: f64,
        /// Upper end given.
        max: f64,
        /// What is wrong with it.
        reason: &'static str,
    },

    /// A panel of a figure failed; `source` says why.
    #[error("panel {index} ({title:?}): {source}")]
    Panel {
        /// Index of the panel in the slice given to `render_grid`.
        index: usize,
        /// The panel's title, to help find it.
        title: String,
        /// What went wrong in that panel.
        source: Box<RenderError>,
    },

    /// Writing the PNG file failed.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file being written.
        path: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
}
