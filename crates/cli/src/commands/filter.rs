//! `empiq filter IN.emq -o MESH --imfs 1-6 --laplacian ITERS[:LAMBDA]`: the
//! paper's feature-preserving smoothing. The Laplacian smoothing runs on the
//! chosen IMFs only; everything is then summed back, so the coarse shape (the
//! other IMFs and the residual) is untouched.
//!
//! Without `--imfs` the finest IMFs that exist, up to six, are smoothed, and a
//! note says which; an explicit `--imfs` follows the rules of
//! `empiquency::selection`.

use std::path::PathBuf;

use empiq_emq::EmqFile;
use empiq_io::WriteOptions;
use empiq_mesh::smoothing::rms_laplacian;
use empiq_mesh::{SurfaceMesh, TriangleSoup, Vec3};
use empiquency::filter::{self, Smoothing};

use super::Context;
use crate::emq_view;
use crate::failure::{Failure, Outcome};
use crate::output::{print_fields, print_json};

/// Smooth chosen IMFs with a Laplacian filter and rebuild the mesh.
#[derive(clap::Args)]
#[command(
    after_help = "The smoothing step is f <- f + lambda * (mean of the 1-ring - f), ITERS times\n(the paper's (I - lambda L)^ITERS). Examples:\n  empiq filter bunny.emq -o smooth.ply --imfs 1-6 --laplacian 10\n  empiq filter bunny.emq -o smooth.ply --imfs 1-6 --laplacian 10:0.5 --compare geometry-smoothed.ply"
)]
pub struct Args {
    /// The .emq file.
    pub input: PathBuf,
    /// The filtered mesh to write (.ply, .obj or .off).
    #[arg(short, long)]
    pub output: PathBuf,
    /// The output format (obj, ply, off) instead of the extension: needed for -o - (standard output).
    #[arg(long, value_name = "obj|ply|off")]
    pub format: Option<empiq_io::MeshFormat>,
    #[command(flatten)]
    pub filter: FilterArgs,
    /// Also write the same smoothing applied to the whole geometry, and compare.
    #[arg(long, value_name = "MESH")]
    pub compare: Option<PathBuf>,
    /// Print the comparison as one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// The filter itself; shared with `render --figure filter` and `demo`.
#[derive(clap::Args, Clone, Debug)]
pub struct FilterArgs {
    /// IMFs to smooth: 1-6, 1..3, 2,4 (numbered from 1, finest) [default: the finest six, or all if fewer].
    #[arg(long, value_name = "RANGE")]
    pub imfs: Option<String>,
    /// Smoothing steps and step size, ITERS or ITERS:LAMBDA, with LAMBDA in (0, 1] (default 0.5).
    #[arg(long, value_name = "ITERS[:LAMBDA]", default_value = "10", value_parser = parse_laplacian)]
    pub laplacian: (usize, f64),
}

fn parse_laplacian(s: &str) -> Result<(usize, f64), String> {
    let (iters, lambda) = s.split_once(':').unwrap_or((s, "0.5"));
    let iters: usize = iters
        .trim()
        .parse()
        .map_err(|_| format!("{iters:?} is not a number of steps"))?;
    let lambda: f64 = lambda
        .trim()
        .parse()
        .map_err(|_| format!("{lambda:?} is not a number"))?;
    if !(lambda > 0.0 && lambda <= 1.0) {
        return Err(format!("LAMBDA must be in (0, 1], not {lambda}"));
    }
    Ok((iters, lambda))
}

pub use empiquency::filter::Filtered;

impl FilterArgs {
    /// Applies the filter to a decomposition.
    pub fn apply(&self, file: &EmqFile, mesh: &SurfaceMesh) -> Result<Filtered, Failure> {
        let (iterations, lambda) = self.laplacian;
        let smoothing = Smoothing { iterations, lambda };
        Ok(filter::apply(file, mesh, self.imfs.as_deref(), smoothing)?)
    }
}

pub use empiquency::filter::rms_distance;

/// Runs `empiq filter`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    let file = emq_view::read(&args.input)?;
    let mesh = file.to_surface_mesh()?;
    let filtered = args.filter.apply(&file, &mesh)?;
    crate::output::print_notes(&filtered.notes, context.quiet);
    let write = |path: &PathBuf, positions: &[Vec3]| -> Result<(), Failure> {
        let soup = TriangleSoup::new(positions.to_vec(), file.triangles.clone());
        let options = WriteOptions {
            format: args.format,
            ..WriteOptions::default()
        };
        Ok(empiq_io::write_mesh(path, &soup, &options)?)
    };
    write(&args.output, &filtered.imf_filtered)?;
    if let Some(path) = &args.compare {
        write(path, &filtered.geometry_filtered)?;
    }
    let smoothed: serde_json::Map<String, serde_json::Value> = filtered
        .smoothed
        .iter()
        .map(|(name, numbers)| (name.clone(), serde_json::json!(numbers)))
        .collect();
    let measures = serde_json::json!({
        "imfs_smoothed": smoothed,
        "notes": filtered.notes,
        "rms_laplacian_input": rms_laplacian(&mesh, &filtered.original),
        "rms_laplacian_imf_filtered": rms_laplacian(&mesh, &filtered.imf_filtered),
        "rms_laplacian_geometry_filtered": rms_laplacian(&mesh, &filtered.geometry_filtered),
        "rms_distance_imf_filtered": rms_distance(&filtered.original, &filtered.imf_filtered),
        "rms_distance_geometry_filtered": rms_distance(&filtered.original, &filtered.geometry_filtered),
    });
    if args.json {
        print_json(&measures);
    } else if !context.quiet && !empiq_io::is_standard_stream(&args.output) {
        let f = |key: &str| format!("{:.6e}", measures[key].as_f64().unwrap_or(f64::NAN));
        print_fields(&[
            ("IMFs smoothed", filtered.describe()),
            ("RMS Laplacian, input", f("rms_laplacian_input")),
            (
                "RMS Laplacian, IMF-filtered",
                f("rms_laplacian_imf_filtered"),
            ),
            (
                "RMS Laplacian, geometry-filtered",
                f("rms_laplacian_geometry_filtered"),
            ),
            (
                "RMS distance to input, IMF-filtered",
                f("rms_distance_imf_filtered"),
            ),
            (
                "RMS distance to input, geometry-filtered",
                f("rms_distance_geometry_filtered"),
            ),
        ]);
        crate::output::report_written(&args.output, false);
        if let Some(path) = &args.compare {
            crate::output::report_written(path, false);
        }
    }
    Ok(0)
}
