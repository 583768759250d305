//! `empiq render IN -o OUT.png`: the pictures people judge a decomposition by.
//!
//! From an `.emq`: `imfs` (every IMF and the residual, on the sphere or as
//! residual + IMF on the mesh), `progressive` (from the residual alone to the
//! full mesh), `filter` (original, IMF-filtered, geometry-filtered) and `imf`
//! (one large view); a file with no IMFs draws its residual alone, and a file
//! with several channels draws IMFs 1 to the largest channel count. From a
//! mesh file: the plain mesh, or with `--error-to` its per-vertex distance to
//! another mesh with the same vertices.

use std::path::{Path, PathBuf};

use empiq_emq::{EmqFile, SignalDescriptor};
use empiq_mesh::Vec3;
use empiq_render::{Colouring, Image, Panel, RenderOptions, Rgb, View};

use super::Context;
use super::filter::{FilterArgs, rms_distance};
use crate::emq_view;
use crate::failure::{Failure, Outcome};
use crate::load::MeshInput;

/// Which figure to draw from an .emq file.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Figure {
    /// A grid of every IMF and the residual.
    Imfs,
    /// A strip from the residual alone to the full mesh.
    Progressive,
    /// Original, IMF-filtered and geometry-filtered meshes side by side.
    Filter,
    /// One IMF, large (with --index K).
    Imf,
}

/// Where IMFs are drawn.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Surface {
    /// On the parameter sphere.
    Sphere,
    /// As residual + IMF on the mesh.
    Mesh,
}

/// Render PNG pictures of a decomposition (.emq) or of a mesh.
#[derive(clap::Args)]
#[command(
    after_help = "Examples:\n  empiq render planet.emq -o imfs.png --figure imfs --on sphere\n  empiq render planet.emq -o imf2.png --figure imf --index 2 --size 1024x1024\n  empiq render planet.emq -o filter.png --figure filter --imfs 1-2 --laplacian 10\n  empiq render smooth.ply -o error.png --error-to planet.obj"
)]
pub struct Args {
    /// An .emq file, or a mesh (.obj, .ply, .off, .stl).
    pub input: PathBuf,
    /// The PNG to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The figure (for .emq input).
    #[arg(long, value_enum, default_value = "imfs")]
    pub figure: Figure,
    /// imf: which IMF, from 1.
    #[arg(long, default_value_t = 1)]
    pub index: usize,
    /// imfs and imf: draw on the sphere or on the mesh.
    #[arg(long, value_enum, default_value = "mesh")]
    pub on: Surface,
    /// Size of each panel, WxH in pixels (default 512x512, 1024x1024 for one panel).
    #[arg(long, value_parser = parse_size)]
    pub size: Option<(u32, u32)>,
    /// Viewing direction, azimuth,elevation in degrees.
    #[arg(long, value_parser = parse_view, allow_hyphen_values = true, default_value = "30,20")]
    pub view: View,
    /// Colour map of IMF fields: rdbu (diverging, default) or viridis.
    #[arg(long, default_value = "rdbu", value_parser = ["rdbu", "viridis"])]
    pub colormap: String,
    /// Mesh input: colour by the distance of each vertex to the same vertex of this mesh.
    #[arg(long, value_name = "OTHER")]
    pub error_to: Option<PathBuf>,
    #[command(flatten)]
    pub filter: FilterArgs,
    #[command(flatten)]
    pub mesh_input: MeshInput,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WxH, got {s:?}"))?;
    let side = |t: &str| {
        t.trim()
            .parse::<u32>()
            .map_err(|_| format!("{t:?} is not a size in pixels"))
    };
    Ok((side(w)?, side(h)?))
}

fn parse_view(s: &str) -> Result<View, String> {
    let (a, e) = s
        .split_once(',')
        .ok_or_else(|| format!("expected AZ,EL, got {s:?}"))?;
    let angle = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("{t:?} is not an angle"))
    };
    Ok(View {
        azimuth_deg: angle(a)?,
        elevation_deg: angle(e)?,
    })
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
) -> Result<Vec<Vec3>, Failure> {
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

/// The most IMFs any channel has: the figures draw IMFs 1 to this.
fn max_imf_count(file: &EmqFile) -> usize {
    file.channels
        .iter()
        .map(|c| c.imf_count())
        .max()
        .unwrap_or(0)
}

/// "the file has 3 IMFs (1 to 3)", or for several channels the most any has.
fn has_imfs(file: &EmqFile) -> String {
    if file.channels.len() == 1 {
        return empiquency::selection::Count::of_file(file.channels[0].imf_count()).has();
    }
    match max_imf_count(file) {
        0 => "no channel has IMFs (only residuals)".to_owned(),
        k => format!("its channels have at most {k} IMFs (1 to {k})"),
    }
}

/// The error for `--index` naming an IMF that no channel has.
fn no_such_imf(file: &EmqFile, index: usize) -> Failure {
    if index == 0 {
        Failure::invalid("--index 0: IMFs are numbered from 1")
    } else {
        Failure::invalid(format!(
            "--index {index}: there is no IMF {index}: {}",
            has_imfs(file)
        ))
    }
}

fn imf_panel(file: &EmqFile, k: usize, on: Surface) -> Result<PanelData, Failure> {
    let positions = match on {
        Surface::Sphere => file.sphere.clone(),
        Surface::Mesh => positions_with(file, |i| if i == k { 1.0 } else { 0.0 }, 1.0)?,
    };
    Ok(PanelData {
        positions,
        values: Some(imf_field(file, k)),
        diverging: file.channels.len() == 1,
        title: imf_title(file, k),
    })
}

fn residual_panel(file: &EmqFile, on: Surface) -> Result<PanelData, Failure> {
    let positions = match on {
        Surface::Sphere => file.sphere.clone(),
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
fn distances(a: &[Vec3], b: &[Vec3]) -> Vec<f64> {
    a.iter().zip(b).map(|(p, q)| (p - q).norm()).collect()
}

fn progressive_panels(file: &EmqFile) -> Result<Vec<PanelData>, Failure> {
    let k = max_imf_count(file);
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
    filter: &FilterArgs,
    notes: &mut Vec<String>,
) -> Result<Vec<PanelData>, Failure> {
    let mesh = file.to_sphere_mesh()?;
    let f = filter.apply(file, &mesh)?;
    let (iters, lambda) = filter.laplacian;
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
                rms_distance(&f.imf_filtered, &f.original)
            ),
        ),
        panel(
            f.geometry_filtered.clone(),
            format!(
                "geometry smoothed {iters}x{lambda}, rms {:.2e}",
                rms_distance(&f.geometry_filtered, &f.original)
            ),
        ),
    ])
}

/// Draws owned panels with a shared sequential range for the error-style figures.
fn draw(
    data: &[PanelData],
    triangles: &[[u32; 3]],
    columns: usize,
    size: (u32, u32),
    options: &RenderOptions,
    shared_range: bool,
    viridis_fields: bool,
) -> Result<Image, Failure> {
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
                .map_err(|e| Failure::invalid(format!("{}: {e}", d.title)))?,
            Some(values) => {
                // A range of zero width (e.g. the full mesh against itself) is still drawable.
                let r = range.map(|(lo, hi)| if hi > lo { (lo, hi) } else { (lo, lo + 1.0) });
                Colouring::sequential(values, r)
                    .map_err(|e| Failure::invalid(format!("{}: {e}", d.title)))?
            }
        };
        panels.push(Panel::new(
            &d.positions,
            triangles,
            colouring,
            d.title.clone(),
        ));
    }
    empiq_render::render_grid(&panels, columns, size.0, size.1, options).map_err(Failure::invalid)
}

/// Renders one figure of a decomposition, with the notes on what it drew
/// (the IMFs a default or a clamped range took, a residual drawn alone).
pub fn render_emq(file: &EmqFile, args: &Args) -> Result<(Image, Vec<String>), Failure> {
    let options = RenderOptions {
        view: args.view,
        ..RenderOptions::default()
    };
    let k = max_imf_count(file);
    let viridis = args.colormap == "viridis";
    let mut notes = Vec::new();
    let (data, columns, shared) = match args.figure {
        Figure::Imfs => {
            let mut data = (0..k)
                .map(|i| imf_panel(file, i, args.on))
                .collect::<Result<Vec<_>, _>>()?;
            data.push(residual_panel(file, args.on)?);
            if k == 0 {
                notes.push(format!("{}: drawing the residual alone", has_imfs(file)));
            }
            let columns = (data.len() as f64).sqrt().ceil() as usize;
            (data, columns, false)
        }
        Figure::Imf => {
            if args.index == 0 || args.index > k {
                return Err(no_such_imf(file, args.index));
            }
            (vec![imf_panel(file, args.index - 1, args.on)?], 1, false)
        }
        Figure::Progressive => {
            let data = progressive_panels(file)?;
            let n = data.len();
            (data, n, true)
        }
        Figure::Filter => (filter_panels(file, &args.filter, &mut notes)?, 3, true),
    };
    let default_side = if data.len() == 1 { 1024 } else { 512 };
    let size = args.size.unwrap_or((default_side, default_side));
    let image = draw(
        &data,
        &file.triangles,
        columns,
        size,
        &options,
        shared,
        viridis,
    )?;
    Ok((image, notes))
}

fn render_mesh_file(args: &Args) -> Result<Image, Failure> {
    let read = args.mesh_input.read(&args.input)?;
    let soup = read.loaded.soup;
    let (values, title) = match &args.error_to {
        Some(other) => {
            let other_soup = args.mesh_input.read(other)?.loaded.soup;
            if other_soup.positions.len() != soup.positions.len() {
                return Err(Failure::invalid(format!(
                    "{} has {} vertices but {} has {}: --error-to needs the same vertices",
                    other.display(),
                    other_soup.positions.len(),
                    args.input.display(),
                    soup.positions.len()
                )));
            }
            let d = distances(&soup.positions, &other_soup.positions);
            let max = d.iter().fold(0.0f64, |m, v| m.max(*v));
            (
                Some(d),
                format!("distance to {}, max {max:.3e}", file_name(other)),
            )
        }
        None => (None, file_name(&args.input)),
    };
    let data = [PanelData {
        positions: soup.positions,
        values,
        diverging: false,
        title,
    }];
    let options = RenderOptions {
        view: args.view,
        ..RenderOptions::default()
    };
    draw(
        &data,
        &soup.triangles,
        1,
        args.size.unwrap_or((1024, 1024)),
        &options,
        false,
        false,
    )
}

fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Runs `empiq render`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    let image = if emq_view::is_emq(&args.input) {
        let (image, notes) = render_emq(&emq_view::read(&args.input)?, args)?;
        crate::output::print_notes(&notes, context.quiet);
        image
    } else {
        render_mesh_file(args)?
    };
    image
        .write_png(&args.output)
        .map_err(|e| Failure::other(format!("{}: {e}", args.output.display())))?;
    if !context.quiet {
        println!(
            "wrote {} ({}x{})",
            args.output.display(),
            image.width(),
            image.height()
        );
    }
    Ok(0)
}
