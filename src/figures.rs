//! The pictures people judge a decomposition by, composed from an `.emq`:
//! `imfs` (every IMF and the residual, on the sphere or as residual + IMF on
//! the mesh), `progressive` (from the residual alone to the full mesh),
//! `filter` (original, IMF-filtered, geometry-filtered) and `imf` (one large
//! view). A file with no IMFs draws its residual alone, and a file with
//! several channels draws IMFs 1 to the largest channel count, each as the
//! length of its displacement.
//!
//! Why in the library: `empiq render`, the demo and any other front end draw
//! the same figures from the same file; `empiq-render` knows rasters, not
//! decompositions.

use empiq_emq::{EmqFile, SignalDescriptor};
use empiq_mesh::Vec3;
use empiq_render::{Colouring, Image, Panel, RenderOptions, Rgb, View};

use crate::filter::{self, Smoothing};
use crate::job::Error;

/// Which figure to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Figure {
    /// A grid of every IMF and the residual.
    Imfs,
    /// A strip from the residual alone to the full mesh.
    Progressive,
    /// Original, IMF-filtered and geometry-filtered meshes side by side.
    Filter,
    /// One IMF, large ([`FigureOptions::index`]).
    Imf,
}

/// Where IMFs are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Surface {
    /// On the parameter sphere.
    Sphere,
    /// As residual + IMF on the mesh.
    Mesh,
}

impl Figure {
    /// The names [`std::str::FromStr`] takes, in order.
    pub const NAMES: [&'static str; 4] = ["imfs", "progressive", "filter", "imf"];
}

impl Surface {
    /// The names [`std::str::FromStr`] takes, in order.
    pub const NAMES: [&'static str; 2] = ["sphere", "mesh"];
}

impl std::str::FromStr for Figure {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "imfs" => Ok(Figure::Imfs),
            "progressive" => Ok(Figure::Progressive),
            "filter" => Ok(Figure::Filter),
            "imf" => Ok(Figure::Imf),
            _ => Err(format!(
                "unknown figure {s:?}: expected {}",
                Figure::NAMES.join(", ")
            )),
        }
    }
}

impl std::str::FromStr for Surface {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "sphere" => Ok(Surface::Sphere),
            "mesh" => Ok(Surface::Mesh),
            _ => Err(format!("unknown surface {s:?}: expected sphere or mesh")),
        }
    }
}

/// What to draw and how.
#[derive(Clone, Debug)]
pub struct FigureOptions {
    /// The figure.
    pub figure: Figure,
    /// `imfs` and `imf`: on the sphere or on the mesh.
    pub on: Surface,
    /// `imf`: which IMF, from 1.
    pub index: usize,
    /// Size of each panel in pixels; `None`: 512×512, 1024×1024 for one panel.
    pub size: Option<(u32, u32)>,
    /// The viewing direction.
    pub view: View,
    /// Colour IMF fields with viridis instead of the diverging RdBu.
    pub viridis: bool,
    /// `filter`: the IMFs smoothed, in the command line's syntax (`None`: the default).
    pub filter_imfs: Option<String>,
    /// `filter`: the smoothing.
    pub smoothing: Smoothing,
}

impl Default for FigureOptions {
    /// The command line's defaults: every IMF and the residual on the mesh.
    fn default() -> Self {
        Self {
            figure: Figure::Imfs,
            on: Surface::Mesh,
            index: 1,
            size: None,
            view: View::default(),
            viridis: false,
            filter_imfs: None,
            smoothing: Smoothing::default(),
        }
    }
}

/// The file a decomposition came from, for messages.
fn input_name(file: &EmqFile) -> String {
    file.provenance.input_file.clone().unwrap_or_default()
}

/// A figure request the file cannot satisfy.
fn refused(file: &EmqFile, message: String) -> Error {
    Error::refused_by(file, message)
}

/// Light grey for meshes drawn without a field.
const PLAIN: Rgb = Rgb::new(190, 196, 204);

/// Owned geometry and values of one panel (panels borrow from these).
struct PanelData {
    positions: Vec<Vec3>,
    values: Option<Vec<f64>>,
    diverging: bool,
    title: String,
}

/// One IMF as a scalar field: its values for one channel, the length of its
/// displacement for an xyz signal (channels with fewer IMFs contribute 0).
fn imf_field(file: &EmqFile, k: usize) -> Vec<f64> {
    if file.channels.len() == 1 {
        return file.channels[0].imf(k).to_vec();
    }
    (0..file.vertex_count())
        .map(|v| {
            file.channels
                .iter()
                .filter(|c| k < c.imf_count())
                .map(|c| c.imf(k)[v].powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect()
}

/// Positions from weights over IMFs and the residual; the stored mesh when
/// the signal does not describe positions.
fn positions_with(
    file: &EmqFile,
    gains: impl Fn(usize) -> f64,
    residual: f64,
) -> Result<Vec<Vec3>, Error> {
    if matches!(
        file.signal,
        SignalDescriptor::Values | SignalDescriptor::Property { .. }
    ) {
        return Ok(file.positions.clone());
    }
    let mut sums = Vec::with_capacity(file.channels.len());
    for c in &file.channels {
        let g: Vec<f64> = (0..c.imf_count()).map(&gains).collect();
        sums.push(c.weighted_sum(&g, residual)?);
    }
    let slices: Vec<&[f64]> = sums.iter().map(Vec::as_slice).collect();
    Ok(file.rebuild_positions(&slices)?)
}

/// The title of IMF `k` (0-based), from the first channel that has it
/// (named when there are several channels).
fn imf_title(file: &EmqFile, k: usize) -> String {
    let Some(c) = file.channels.iter().find(|c| k < c.imf_count()) else {
        return format!("IMF {}", k + 1);
    };
    let d = &c.diagnostics[k];
    let total: f64 = c.diagnostics.iter().map(|d| d.energy).sum();
    let share = if total > 0.0 {
        100.0 * d.energy / total
    } else {
        0.0
    };
    let channel = if file.channels.len() > 1 {
        format!(" ({})", c.name)
    } else {
        String::new()
    };
    format!(
        "IMF {}{channel}, {} extrema, {:.1}% energy",
        k + 1,
        d.imf_extrema.maxima + d.imf_extrema.minima,
        share
    )
}

/// "the file has 3 IMFs (1 to 3)", or for several channels the most any has.
fn has_imfs(file: &EmqFile) -> String {
    if file.channels.len() == 1 {
        return crate::selection::Count::of_file(file.channels[0].imf_count()).has();
    }
    match file.max_imf_count() {
        0 => "no channel has IMFs (only residuals)".to_owned(),
        k => format!("its channels have at most {k} IMFs (1 to {k})"),
    }
}

/// The error for `--index` naming an IMF that no channel has.
fn no_such_imf(file: &EmqFile, index: usize) -> Error {
    if index == 0 {
        refused(file, "--index 0: IMFs are numbered from 1".to_owned())
    } else {
        refused(
            file,
            format!(
                "--index {index}: there is no IMF {index}: {}",
                has_imfs(file)
            ),
        )
    }
}

/// The parameter sphere's positions, or a refusal for a file without one.
fn sphere_positions(file: &EmqFile) -> Result<Vec<Vec3>, Error> {
    file.require_sphere("drawing on the sphere (--on sphere)")?;
    Ok(file.sphere.clone())
}

fn imf_panel(file: &EmqFile, k: usize, on: Surface) -> Result<PanelData, Error> {
    let positions = match on {
        Surface::Sphere => sphere_positions(file)?,
        Surface::Mesh => positions_with(file, |i| if i == k { 1.0 } else { 0.0 }, 1.0)?,
    };
    Ok(PanelData {
        positions,
        values: Some(imf_field(file, k)),
        diverging: file.channels.len() == 1,
        title: imf_title(file, k),
    })
}

fn residual_panel(file: &EmqFile, on: Surface) -> Result<PanelData, Error> {
    let positions = match on {
        Surface::Sphere => sphere_positions(file)?,
        Surface::Mesh => positions_with(file, |_| 0.0, 1.0)?,
    };
    let values = if file.channels.len() == 1 {
        file.channels[0].residual.clone()
    } else {
        positions.iter().map(|p| p.norm()).collect()
    };
    Ok(PanelData {
        positions,
        values: Some(values),
        diverging: false,
        title: "residual".to_owned(),
    })
}

/// Per-vertex distances between two position lists.
pub fn distances(a: &[Vec3], b: &[Vec3]) -> Vec<f64> {
    a.iter().zip(b).map(|(p, q)| (p - q).norm()).collect()
}

fn progressive_panels(file: &EmqFile) -> Result<Vec<PanelData>, Error> {
    let k = file.max_imf_count();
    let full = positions_with(file, |_| 1.0, 1.0)?;
    let mut panels = Vec::with_capacity(k + 1);
    // Panel j adds IMFs j+1..=k (1-based) to the residual: j = k is the residual alone.
    for j in (0..=k).rev() {
        let positions = positions_with(file, |i| if i >= j { 1.0 } else { 0.0 }, 1.0)?;
        let title = match j {
            _ if j == k => "residual".to_owned(),
            0 => "all IMFs + residual".to_owned(),
            _ if j + 1 == k => format!("residual + IMF {k}"),
            _ => format!("residual + IMFs {}..{k}", j + 1),
        };
        panels.push(PanelData {
            values: Some(distances(&positions, &full)),
            positions,
            diverging: false,
            title,
        });
    }
    Ok(panels)
}

fn filter_panels(
    file: &EmqFile,
    imfs: Option<&str>,
    smoothing: Smoothing,
    notes: &mut Vec<String>,
) -> Result<Vec<PanelData>, Error> {
    let mesh = file.to_surface_mesh()?;
    let f = filter::apply(file, &mesh, imfs, smoothing)?;
    let (iters, lambda) = (smoothing.iterations, smoothing.lambda);
    notes.extend(f.notes.iter().cloned());
    let panel = |positions: Vec<Vec3>, title: String| PanelData {
        values: Some(distances(&positions, &f.original)),
        positions,
        diverging: false,
        title,
    };
    Ok(vec![
        PanelData {
            positions: f.original.clone(),
            values: None,
            diverging: false,
            title: "original".to_owned(),
        },
        panel(
            f.imf_filtered.clone(),
            format!(
                "IMFs {} smoothed, rms {:.2e}",
                f.describe(),
                filter::rms_distance(&f.imf_filtered, &f.original)
            ),
        ),
        panel(
            f.geometry_filtered.clone(),
            format!(
                "geometry smoothed {iters}x{lambda}, rms {:.2e}",
                filter::rms_distance(&f.geometry_filtered, &f.original)
            ),
        ),
    ])
}

/// How panels are laid out and coloured.
#[derive(Clone, Copy)]
struct Grid {
    /// Panels per row.
    columns: usize,
    /// Pixels per panel.
    size: (u32, u32),
    /// One sequential range over every panel (the error-style figures).
    shared_range: bool,
    /// Viridis instead of RdBu for IMF fields.
    viridis_fields: bool,
}

/// Draws owned panels; `path` names the input in errors.
fn draw(
    path: &str,
    data: &[PanelData],
    triangles: &[[u32; 3]],
    grid: &Grid,
    options: &RenderOptions,
) -> Result<Image, Error> {
    let Grid {
        columns,
        size,
        shared_range,
        viridis_fields,
    } = *grid;
    let invalid = |message: String| Error::Refused {
        path: path.into(),
        message,
    };
    let range = shared_range.then(|| {
        data.iter()
            .filter_map(|d| d.values.as_ref())
            .flatten()
            .fold((f64::MAX, f64::MIN), |(lo, hi), &v| (lo.min(v), hi.max(v)))
    });
    let mut panels = Vec::with_capacity(data.len());
    for d in data {
        let colouring = match &d.values {
            None => Colouring::flat(PLAIN),
            Some(values) if d.diverging && !viridis_fields => Colouring::diverging(values, None)
                .map_err(|e| invalid(format!("{}: {e}", d.title)))?,
            Some(values) => {
                // A range of zero width (e.g. the full mesh against itself) is still drawable.
                let r = range.map(|(lo, hi)| if hi > lo { (lo, hi) } else { (lo, lo + 1.0) });
                Colouring::sequential(values, r)
                    .map_err(|e| invalid(format!("{}: {e}", d.title)))?
            }
        };
        panels.push(Panel::new(
            &d.positions,
            triangles,
            colouring,
            d.title.clone(),
        ));
    }
    empiq_render::render_grid(&panels, columns, size.0, size.1, options)
        .map_err(|e| invalid(e.to_string()))
}

/// Renders one figure of a decomposition, with the notes on what it drew
/// (the IMFs a default or a clamped range took, a residual drawn alone).
pub fn render_figure(
    file: &EmqFile,
    figure: &FigureOptions,
) -> Result<(Image, Vec<String>), Error> {
    let options = RenderOptions {
        view: figure.view,
        ..RenderOptions::default()
    };
    let k = file.max_imf_count();
    let mut notes = Vec::new();
    let (data, columns, shared) = match figure.figure {
        Figure::Imfs => {
            let mut data = (0..k)
                .map(|i| imf_panel(file, i, figure.on))
                .collect::<Result<Vec<_>, _>>()?;
            data.push(residual_panel(file, figure.on)?);
            if k == 0 {
                notes.push(format!("{}: drawing the residual alone", has_imfs(file)));
            }
            let columns = (data.len() as f64).sqrt().ceil() as usize;
            (data, columns, false)
        }
        Figure::Imf => {
            if figure.index == 0 || figure.index > k {
                return Err(no_such_imf(file, figure.index));
            }
            (
                vec![imf_panel(file, figure.index - 1, figure.on)?],
                1,
                false,
            )
        }
        Figure::Progressive => {
            let data = progressive_panels(file)?;
            let n = data.len();
            (data, n, true)
        }
        Figure::Filter => (
            filter_panels(
                file,
                figure.filter_imfs.as_deref(),
                figure.smoothing,
                &mut notes,
            )?,
            3,
            true,
        ),
    };
    let default_side = if data.len() == 1 { 1024 } else { 512 };
    let size = figure.size.unwrap_or((default_side, default_side));
    let grid = Grid {
        columns,
        size,
        shared_range: shared,
        viridis_fields: figure.viridis,
    };
    let image = draw(&input_name(file), &data, &file.triangles, &grid, &options)?;
    Ok((image, notes))
}

/// One mesh, plain or coloured by `values` (sequential), as one panel;
/// `path` names the input in errors.
pub fn render_mesh(
    path: &str,
    positions: Vec<Vec3>,
    triangles: &[[u32; 3]],
    values: Option<Vec<f64>>,
    title: String,
    size: (u32, u32),
    view: View,
) -> Result<Image, Error> {
    let data = [PanelData {
        positions,
        values,
        diverging: false,
        title,
    }];
    let options = RenderOptions {
        view,
        ..RenderOptions::default()
    };
    let grid = Grid {
        columns: 1,
        size,
        shared_range: false,
        viridis_fields: false,
    };
    draw(path, &data, triangles, &grid, &options)
}
