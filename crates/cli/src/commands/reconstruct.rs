//! `empiq reconstruct IN.emq -o MESH`: rebuild the mesh from all, chosen or
//! weighted IMFs. With no options it returns the input mesh.

use std::path::PathBuf;

use empiq_io::WriteOptions;
use empiq_mesh::TriangleSoup;

use super::Context;
use crate::emq_view;
use crate::failure::{Failure, Outcome};
use empiquency::selection;

/// Rebuild a mesh from chosen or weighted IMFs of a decomposition.
#[derive(clap::Args)]
#[command(
    after_help = "IMFs are numbered from 1 (finest). Examples:\n  empiq reconstruct bunny.emq -o same.ply\n  empiq reconstruct bunny.emq -o coarse.ply --imfs 3..\n  empiq reconstruct bunny.emq -o enhanced.ply --gain 1=2.5,2=1.5\n  empiq reconstruct bunny.emq -o details.ply --imfs 1-2 --residual off"
)]
pub struct Args {
    /// The .emq file.
    pub input: PathBuf,
    /// The mesh to write (.ply, .obj or .off).
    #[arg(short, long)]
    pub output: PathBuf,
    /// The output format (obj, ply, off) instead of the extension: needed for -o - (standard output).
    #[arg(long, value_name = "obj|ply|off")]
    pub format: Option<empiq_io::MeshFormat>,
    #[command(flatten)]
    pub weights: WeightArgs,
}

/// `--imfs`, `--drop`, `--gain`, `--residual`: shared with `render --figure progressive`.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct WeightArgs {
    /// IMFs to keep: 3.., ..4, 2-5, 1,3,5 (default: all).
    #[arg(long, value_name = "RANGE")]
    pub imfs: Option<String>,
    /// IMFs to leave out, same syntax.
    #[arg(long, value_name = "LIST")]
    pub drop: Option<String>,
    /// Gains for chosen IMFs, K=G,... (exaggerate with G > 1, damp with G < 1).
    #[arg(long, value_name = "K=G,...")]
    pub gain: Option<String>,
    /// Whether to add the residual.
    #[arg(long, value_name = "on|off", default_value = "on", value_parser = ["on", "off"])]
    pub residual: String,
}

impl WeightArgs {
    /// Per-IMF gains over `count`'s IMFs, the residual gain, and the notes on
    /// how the selection was read (see [`selection`]).
    pub fn gains(&self, count: &selection::Count) -> Result<(Vec<f64>, f64, Vec<String>), Failure> {
        let residual = self.residual == "on";
        let w = selection::weights(
            self.imfs.as_deref(),
            self.drop.as_deref(),
            self.gain.as_deref(),
            residual,
            count,
        )?;
        Ok((w.gains, if residual { 1.0 } else { 0.0 }, w.notes))
    }
}

/// Positions rebuilt from each channel's weighted sum, and the notes on the
/// selection. Each channel reads the selection against its own IMF count.
pub fn weighted_positions(
    file: &empiq_emq::EmqFile,
    weights: &WeightArgs,
) -> Result<(Vec<empiq_mesh::Vec3>, Vec<String>), Failure> {
    let mut sums = Vec::with_capacity(file.channels.len());
    let mut notes = Vec::new();
    for (i, channel) in file.channels.iter().enumerate() {
        let (gains, residual, n) = weights.gains(&selection::Count::of_channel(file, i))?;
        notes.extend(n);
        sums.push(channel.weighted_sum(&gains, residual)?);
    }
    let slices: Vec<&[f64]> = sums.iter().map(Vec::as_slice).collect();
    Ok((file.rebuild_positions(&slices)?, notes))
}

/// Runs `empiq reconstruct`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    let file = emq_view::read(&args.input)?;
    let (positions, notes) = weighted_positions(&file, &args.weights)?;
    crate::output::print_notes(&notes, context.quiet);
    let soup = TriangleSoup::new(positions, file.triangles.clone());
    let options = WriteOptions {
        format: args.format,
        ..WriteOptions::default()
    };
    empiq_io::write_mesh(&args.output, &soup, &options)?;
    crate::output::report_written(&args.output, context.quiet);
    Ok(0)
}
