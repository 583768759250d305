//! `empiq param MESH -o SPHERE`: map a mesh onto the unit sphere and report the
//! map's quality. The sphere mesh keeps the input's vertex order and faces.

use std::path::PathBuf;

use empiq_io::WriteOptions;
use empiq_sphere::{Method, ParamOptions, ParamReport, RelaxStart};
use empiquency::overrides::ParamOverrides;

use super::Context;
use crate::failure::{Failure, Outcome};
use crate::load::MeshInput;
use crate::output::{print_fields, print_json};
use empiquency::job::Preset;

/// Map a closed genus-0 mesh onto the unit sphere without flipped triangles.
#[derive(clap::Args)]
#[command(
    after_help = "Example:\n  empiq param bunny.obj -o bunny-sphere.ply\n  empiq param bunny.obj -o s.ply --method relax --eta 0.5 --max-iters 5000 --json"
)]
pub struct Args {
    /// The mesh (.obj, .ply, .off, .stl).
    pub mesh: PathBuf,
    /// Where to write the sphere mesh (.ply, .obj or .off), same vertex order and faces.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The output format (obj, ply, off) instead of the extension: needed for -o - (standard output).
    #[arg(long, value_name = "obj|ply|off")]
    pub output_format: Option<empiq_io::MeshFormat>,
    #[command(flatten)]
    pub input: MeshInput,
    #[command(flatten)]
    pub param: ParamArgs,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// Parametrisation options, shared with `decompose`.
#[derive(clap::Args, Clone, Debug)]
pub struct ParamArgs {
    /// conformal (default: fast FLASH map, Tutte fallback; relax under --preset paper), relax (the paper's), tutte, external.
    #[arg(long)]
    pub method: Option<Method>,
    /// relax: damping eta in [0, 1] (default 0.5).
    #[arg(long)]
    pub eta: Option<f64>,
    /// relax: maximum number of sweeps (default 2000); a run that reaches it
    /// with flipped triangles left is reported as not converged.
    #[arg(long)]
    pub max_iters: Option<usize>,
    /// relax: parallel Jacobi sweeps instead of the paper's Gauss-Seidel.
    #[arg(long)]
    pub jacobi: bool,
    /// relax: starting point: tutte (default, fold-free), central (projection
    /// around the centroid) or multilevel (central, relaxed on coarser graphs first).
    #[arg(long, value_name = "START")]
    pub relax_start: Option<RelaxStart>,
    /// external: the sphere mesh to use (same vertex count and faces).
    #[arg(long, value_name = "SPHERE")]
    pub sphere: Option<PathBuf>,
}

impl ParamArgs {
    /// Validated parametrisation options.
    pub fn options(&self) -> Result<ParamOptions, Failure> {
        self.options_with(None)
    }

    /// Validated parametrisation options, with the method of `preset` unless
    /// `--method` or `--sphere` is given (a relaxation flag with another
    /// method is refused).
    pub fn options_with(&self, preset: Option<Preset>) -> Result<ParamOptions, Failure> {
        self.overrides()?.options(preset).map_err(Failure::invalid)
    }

    /// The settings these flags give (reading `--sphere`'s mesh).
    pub fn overrides(&self) -> Result<ParamOverrides, Failure> {
        let sphere = match &self.sphere {
            Some(path) => Some(empiq_io::read_mesh(path)?.soup),
            None => None,
        };
        Ok(ParamOverrides {
            method: self.method,
            eta: self.eta,
            max_iters: self.max_iters,
            jacobi: self.jacobi,
            relax_start: self.relax_start,
            sphere,
        })
    }
}

/// The report as text lines.
pub fn report_fields(report: &ParamReport) -> Vec<(&'static str, String)> {
    let q = &report.quality;
    let mut fields = vec![
        ("method", report.method.to_string()),
        ("iterations", report.iterations.to_string()),
        ("seconds", format!("{:.3}", report.seconds)),
        ("flipped triangles", q.flipped_triangles.to_string()),
        (
            "angle distortion",
            format!(
                "mean {:.3}°, max {:.3}°",
                q.mean_angle_distortion_deg, q.max_angle_distortion_deg
            ),
        ),
        (
            "mean |log area ratio|",
            format!("{:.4}", q.mean_log_area_ratio),
        ),
        ("centroid distance", format!("{:.2e}", q.centroid_distance)),
    ];
    if report.method != report.requested {
        fields.push((
            "fallback",
            format!(
                "{} was asked for; {} was used ({:?})",
                report.requested, report.method, report.diagnostics.fallback
            ),
        ));
    }
    if report.diagnostics.collapse_detected {
        fields.push((
            "warning",
            format!(
                "the relaxation is collapsing (spread {:.3e}; 1/3 is even)",
                report.diagnostics.spread
            ),
        ));
    }
    fields
}

/// Runs `empiq param`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    let options = args.param.options()?;
    let (mesh, _) = args.input.read_sphere_mesh(&args.mesh)?;
    let param = empiq_sphere::parametrize(&mesh, &options)
        .map_err(|e| Failure::invalid(format!("{}: {e}", args.mesh.display())))?;
    let soup = empiq_mesh::TriangleSoup::new(param.positions.to_vec(), mesh.triangles().to_vec());
    let options = WriteOptions {
        format: args.output_format,
        ..WriteOptions::default()
    };
    empiq_io::write_mesh(&args.output, &soup, &options)?;
    if args.json {
        print_json(&empiq_emq::param_report_json(&param.report));
    } else if !context.quiet && !empiq_io::is_standard_stream(&args.output) {
        print_fields(&report_fields(&param.report));
        crate::output::report_written(&args.output, false);
    }
    Ok(0)
}
