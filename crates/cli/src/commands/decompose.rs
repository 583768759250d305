//! `empiq decompose MESH -o OUT.emq`: parametrise, sift, and store everything
//! in a `.emq` file that later commands read without recomputing.

use std::path::PathBuf;

use empiq_emd::{
    BiharmonicSolver, Domain, EmdOptions, EnsembleOptions, EnvelopeKind, ImfStop, LaplacianKind,
    NoiseDensity, StopRule,
};
use empiq_mesh::Vec3;
use empiquency::job::{self, Options, Preset, SignalSource};
use empiquency::overrides::{EmdOverrides, sphere_settings};

use super::Context;
use super::param::ParamArgs;
use crate::emq_view;
use crate::failure::{Failure, Outcome};
use crate::load::MeshInput;
use crate::output::print_json;
use crate::pipeline;

/// Decompose a mesh's radius (or another per-vertex signal) into IMFs and a residual.
#[derive(clap::Args)]
#[command(
    after_help = "Examples:\n  empiq decompose bunny.obj -o bunny.emq\n  empiq decompose david.obj -o david.emq --preset paper\n  empiq decompose david.obj -o david.emq --envelope kriging-linear --stop fixed:10 --max-imfs 11 --imf-stop extrema\n  empiq decompose brain.ply -o brain.emq --signal prop:thickness --json"
)]
pub struct Args {
    /// The mesh (.obj, .ply, .off, .stl).
    pub mesh: PathBuf,
    /// The .emq file to write.
    #[arg(short, long)]
    pub output: PathBuf,
    #[command(flatten)]
    pub input: MeshInput,
    #[command(flatten)]
    pub param: ParamArgs,
    #[command(flatten)]
    pub emd: EmdArgs,
    /// Print the diagnostics as one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// Decomposition options, shared with `demo`.
#[derive(clap::Args, Clone, Debug)]
pub struct EmdArgs {
    /// paper: every setting of the mesh-EMD paper (--method relax --envelope kriging-linear --stop rms-mean:0.01 --max-sifts 100 --max-imfs 11 --imf-stop extrema); a flag given beside it overrides that one setting.
    #[arg(long)]
    pub preset: Option<Preset>,
    /// radius (distance from the centre), xyz, values:FILE (one number per line) or prop:NAME (PLY vertex property).
    #[arg(long, default_value = "radius")]
    pub signal: SignalSource,
    /// The centre for the radius signal, x,y,z (default: the area-weighted surface centroid).
    #[arg(long, value_parser = job::parse_centre, allow_hyphen_values = true)]
    pub centre: Option<Vec3>,
    /// biharmonic (default, sparse, scales), kriging-linear (the paper's), rbf-cubic.
    #[arg(long)]
    pub envelope: Option<EnvelopeKind>,
    /// biharmonic: measure smoothness on the parameter sphere (default) or the surface.
    #[arg(long)]
    pub domain: Option<Domain>,
    /// biharmonic: the Laplacian of the energy, intrinsic-delaunay (default: the domain mesh's intrinsic Delaunay triangulation, no negative weights) or cotangent (the mesh's own, with negative weights at obtuse angles).
    #[arg(long = "envelope-laplacian")]
    pub laplacian: Option<LaplacianKind>,
    /// biharmonic: auto (default: direct up to 150,000 vertices, beyond it coarse on the sphere and iterative on the surface; never depends on the machine), direct (sparse Cholesky, exact), iterative (multigrid-preconditioned conjugate gradients, exact, O(V) memory) or coarse (approximate: solved on the extrema and a spread of about 50k vertices, interpolated to the rest; sphere domain only).
    #[arg(long)]
    pub solver: Option<BiharmonicSolver>,
    /// Stopping rule: cauchy:T (default cauchy:0.2), rms:T, rms-rel:T, rms-mean:T, snumber:S, rilling or rilling:t1,t2,a, fixed:N.
    #[arg(long)]
    pub stop: Option<StopRule>,
    /// Cap on sifts per IMF (reaching it is reported, not an error).
    #[arg(long)]
    pub max_sifts: Option<u32>,
    /// Cap on the number of IMFs.
    #[arg(long)]
    pub max_imfs: Option<u32>,
    /// What else ends IMF extraction: coarser (default: a remainder with no fewer extrema than the last one ends it) or extrema (the paper's and 1-D EMD's: extract until the remainder has only its global maximum and minimum, or --max-imfs).
    #[arg(long)]
    pub imf_stop: Option<ImfStop>,
    /// Memory limit in bytes (suffixes K, M, G; default: half the RAM). A limit, never a choice:
    /// a run whose biharmonic solver or dense envelope is predicted to need more is refused
    /// before it starts, with the options that would fit; a run that fits gives the same
    /// output whatever the limit.
    #[arg(long, value_parser = empiq_emd::parse_bytes)]
    pub max_memory: Option<u64>,
    /// A noise-assisted decomposition: eemd:TRIALS:NOISE (ensemble EMD) or ceemdan:TRIALS:NOISE (complete, exactly lossless), NOISE being the noise's standard deviation relative to the signal's, e.g. ceemdan:50:0.1.
    #[arg(long)]
    pub ensemble: Option<EnsembleOptions>,
    /// The ensemble's noise seed (default 2009); the same seed gives the same bits on any number of threads.
    #[arg(long)]
    pub seed: Option<u64>,
    /// The ensemble's noise: vertex (default: the same variance at every vertex) or area (white per unit area, for badly graded meshes).
    #[arg(long = "ensemble-noise")]
    pub noise_density: Option<NoiseDensity>,
}

impl EmdArgs {
    /// The library options these flags select (a biharmonic flag with another
    /// envelope is refused).
    pub fn options(&self) -> Result<EmdOptions, Failure> {
        self.overrides()
            .options(self.preset)
            .map_err(Failure::invalid)
    }

    /// The settings these flags give, over the preset's.
    fn overrides(&self) -> EmdOverrides {
        EmdOverrides {
            envelope: self.envelope,
            domain: self.domain,
            laplacian: self.laplacian,
            solver: self.solver,
            stop: self.stop,
            max_sifts: self.max_sifts,
            max_imfs: self.max_imfs,
            imf_stop: self.imf_stop,
            max_memory: self.max_memory,
            ensemble: self.ensemble,
            seed: self.seed,
            noise_density: self.noise_density,
        }
    }

    /// The library's job options these flags, with the reading and
    /// parametrisation flags, select.
    pub fn job_options(&self, input: &MeshInput, param: &ParamArgs) -> Result<Options, Failure> {
        let param_overrides = param.overrides()?;
        Ok(Options {
            read: input.options(),
            sphere_settings: sphere_settings(&self.overrides(), &param_overrides),
            param: param_overrides
                .options(self.preset)
                .map_err(Failure::invalid)?,
            signal: self.signal.clone(),
            centre: self.centre,
            emd: self.options()?,
            preset: self.preset,
        })
    }
}

/// Runs `empiq decompose`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    let options = args.emd.job_options(&args.input, &args.param)?;
    let (_, file) = pipeline::run(&args.mesh, &options, &args.emd.signal, context)?;
    empiq_emq::write_emq(&args.output, &file)?;
    if args.json {
        print_json(&empiq_emq::summary_json(&file));
    } else if !context.quiet && !empiq_io::is_standard_stream(&args.output) {
        emq_view::print_summary(&file);
        crate::output::report_written(&args.output, false);
    }
    Ok(0)
}
