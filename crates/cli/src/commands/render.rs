//! `empiq render IN -o OUT.png`: the pictures people judge a decomposition by.
//!
//! From an `.emq`: the figures of `empiquency::figures` (`imfs`,
//! `progressive`, `filter`, `imf`). From a mesh file: the plain mesh, or with
//! `--error-to` its per-vertex distance to another mesh with the same vertices.

use std::path::{Path, PathBuf};

use clap::builder::{PossibleValuesParser, TypedValueParser};
use empiq_render::{Image, View};
use empiquency::figures::{self, Figure, FigureOptions, Surface};
use empiquency::filter::Smoothing;

use super::Context;
use super::filter::FilterArgs;
use crate::emq_view;
use crate::failure::{Failure, Outcome};
use crate::load::MeshInput;
use crate::output::say;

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
    #[arg(long, default_value = "imfs", value_parser = PossibleValuesParser::new(Figure::NAMES).map(|s| s.parse::<Figure>().expect("a listed name")))]
    pub figure: Figure,
    /// imf: which IMF, from 1.
    #[arg(long, default_value_t = 1)]
    pub index: usize,
    /// imfs and imf: draw on the sphere or on the mesh.
    #[arg(long, default_value = "mesh", value_parser = PossibleValuesParser::new(Surface::NAMES).map(|s| s.parse::<Surface>().expect("a listed name")))]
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

impl Args {
    /// The library's figure options these flags select.
    pub fn figure_options(&self) -> FigureOptions {
        let (iterations, lambda) = self.filter.laplacian;
        FigureOptions {
            figure: self.figure,
            on: self.on,
            index: self.index,
            size: self.size,
            view: self.view,
            viridis: self.colormap == "viridis",
            filter_imfs: self.filter.imfs.clone(),
            smoothing: Smoothing { iterations, lambda },
        }
    }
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
            let d = figures::distances(&soup.positions, &other_soup.positions);
            let max = d.iter().fold(0.0f64, |m, v| m.max(*v));
            (
                Some(d),
                format!("distance to {}, max {max:.3e}", file_name(other)),
            )
        }
        None => (None, file_name(&args.input)),
    };
    Ok(figures::render_mesh(
        &args.input.display().to_string(),
        soup.positions,
        &soup.triangles,
        values,
        title,
        args.size.unwrap_or((1024, 1024)),
        args.view,
    )?)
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
        let file = emq_view::read(&args.input)?;
        let (image, notes) = figures::render_figure(&file, &args.figure_options())?;
        crate::output::print_notes(&notes, context.quiet);
        image
    } else {
        render_mesh_file(args)?
    };
    crate::output::write_png(&args.output, &image)?;
    if !context.quiet && !empiq_io::is_standard_stream(&args.output) {
        say!(
            "wrote {} ({}x{})",
            args.output.display(),
            image.width(),
            image.height()
        );
    }
    Ok(0)
}
