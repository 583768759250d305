//! `empiq demo [-o DIR]`: the whole workflow on the bundled planet, so a new
//! user sees every step and its output in one command.

use std::path::{Path, PathBuf};

use empiq_io::WriteOptions;
use empiq_mesh::{TriangleSoup, Vec3};
use empiquency::job::{Options, SignalSource};

use super::Context;
use super::filter::{FilterArgs, rms_distance};
use super::reconstruct::{WeightArgs, weighted_positions};
use crate::emq_view;
use crate::failure::{Failure, Outcome};
use crate::output::{print_fields, say};
use crate::pipeline;
use empiquency::figures::{self, Figure, FigureOptions};

/// Run the whole workflow on the bundled planet mesh and write every output.
#[derive(clap::Args)]
#[command(
    after_help = "Writes DIR/planet.obj (the input), planet.emq, planet-reconstructed.obj,\nplanet-filtered.ply, planet-geometry-smoothed.ply, planet.glb (glTF, one morph\ntarget per IMF), planet.html (the interactive viewer), imfs.png, progressive.png\nand filter.png.\n\nExample:\n  empiq demo -o demo-output"
)]
pub struct Args {
    /// The folder to write into (created if missing).
    #[arg(short, long, default_value = "empiq-demo")]
    pub output: PathBuf,
}

fn write_mesh(path: &Path, positions: Vec<Vec3>, triangles: &[[u32; 3]]) -> Result<(), Failure> {
    let soup = TriangleSoup::new(positions, triangles.to_vec());
    Ok(empiq_io::write_mesh(path, &soup, &WriteOptions::default())?)
}

/// Runs `empiq demo`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    let dir = &args.output;
    std::fs::create_dir_all(dir).map_err(|e| Failure::other(format!("{}: {e}", dir.display())))?;
    let planet = &empiquency::bundled::BUNDLED[0];
    let input = dir.join(planet.file_name);
    let soup = (planet.generate)();
    empiq_io::write_mesh(&input, &soup, &WriteOptions::default())?;

    let started = std::time::Instant::now();
    let (_, file) = pipeline::run(&input, &Options::default(), &SignalSource::Radius, context)?;
    let seconds = started.elapsed().as_secs_f64();
    let emq = dir.join("planet.emq");
    empiq_emq::write_emq(&emq, &file)?;

    let (reconstructed, _) = weighted_positions(
        &file,
        &WeightArgs {
            residual: "on".into(),
            ..WeightArgs::default()
        },
    )?;
    let diagonal = empiq_mesh::geometry::bounding_box_diagonal(&file.positions);
    let max_error = reconstructed
        .iter()
        .zip(&file.positions)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0f64, f64::max);
    write_mesh(
        &dir.join("planet-reconstructed.obj"),
        reconstructed,
        &file.triangles,
    )?;

    // Smooth the finest IMFs (at most two, never all of them).
    let k = file.channels[0].imf_count();
    let finest = k.saturating_sub(1).clamp(1, 2);
    let filter = FilterArgs {
        imfs: Some(format!("1-{finest}")),
        laplacian: (10, 0.5),
    };
    let mesh = file.to_surface_mesh()?;
    let filtered = filter.apply(&file, &mesh)?;
    let rms_imf = rms_distance(&filtered.imf_filtered, &filtered.original);
    let rms_geometry = rms_distance(&filtered.geometry_filtered, &filtered.original);
    let smoothed = filtered.describe();
    write_mesh(
        &dir.join("planet-filtered.ply"),
        filtered.imf_filtered,
        &file.triangles,
    )?;
    write_mesh(
        &dir.join("planet-geometry-smoothed.ply"),
        filtered.geometry_filtered,
        &file.triangles,
    )?;

    let (mesh, _) = empiquency::export::gltf_mesh(&file, false, None)?;
    empiq_io::gltf::write_gltf(
        dir.join("planet.glb"),
        &mesh,
        empiq_io::gltf::GltfForm::Binary,
    )?;
    super::view::write_page(
        &file,
        &dir.join("planet.html"),
        &empiquency::viewer::ViewerOptions::default(),
    )?;

    let mut written = Vec::new();
    for (name, figure) in [
        ("imfs.png", Figure::Imfs),
        ("progressive.png", Figure::Progressive),
        ("filter.png", Figure::Filter),
    ] {
        let output = dir.join(name);
        let options = FigureOptions {
            figure,
            size: Some(if figure == Figure::Imfs {
                (400, 400)
            } else {
                (320, 320)
            }),
            filter_imfs: filter.imfs.clone(),
            ..FigureOptions::default()
        };
        let (image, _) = figures::render_figure(&file, &options)?;
        crate::output::write_png(&output, &image)?;
        written.push(output);
    }

    if !context.quiet {
        emq_view::print_summary(&file);
        say!();
        print_fields(&[
            (
                "decomposition",
                format!("{seconds:.2} s (read, validate, parametrise, sift)"),
            ),
            (
                "reconstruction",
                format!(
                    "max vertex error {max_error:.2e} ({:.2e} of the bounding-box diagonal)",
                    max_error / diagonal
                ),
            ),
            (
                "filter",
                format!(
                    "IMFs {} smoothed 10x0.5 moves the mesh {rms_imf:.2e} (rms); the same smoothing of the geometry {rms_geometry:.2e}",
                    smoothed
                ),
            ),
            ("wrote", dir.display().to_string()),
        ]);
        for name in [
            "planet.obj",
            "planet.emq",
            "planet-reconstructed.obj",
            "planet-filtered.ply",
            "planet-geometry-smoothed.ply",
            "planet.glb",
            "planet.html",
        ] {
            say!("  {}", dir.join(name).display());
        }
        for f in &written {
            say!("  {}", f.display());
        }
    }
    Ok(0)
}
