//! Reading a `.emq` for the commands that reuse a decomposition, and the IMF
//! table that `decompose` and `info` print (text and `--json`).

use std::path::Path;

use empiq_emq::{EmqFile, SignalDescriptor};

use crate::failure::Failure;
use crate::output::{print_fields, say};

impl From<empiq_emq::EmqError> for Failure {
    fn from(e: empiq_emq::EmqError) -> Self {
        match e {
            empiq_emq::EmqError::Io { .. } => Failure::other(e),
            _ => Failure::invalid(e),
        }
    }
}

/// Whether a path names an `.emq` file (by extension).
pub fn is_emq(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("emq"))
}

/// Reads and validates an `.emq` file.
pub fn read(path: &Path) -> Result<EmqFile, Failure> {
    Ok(empiq_emq::read_emq(path)?)
}

/// Prints the mesh, signal, options, provenance and the IMF table.
pub fn print_summary(file: &EmqFile) {
    let o = &file.options;
    let sphere = match (&file.param_report, &file.shape) {
        (Some(r), _) => format!(
            "{}{}, {} flipped, angle distortion mean {:.3}°",
            r.method,
            if r.diagnostics.on_sphere {
                " (the mesh lies on a sphere: its own map)"
            } else {
                ""
            },
            r.quality.flipped_triangles,
            r.quality.mean_angle_distortion_deg
        ),
        (None, Some(shape)) => format!("none: the mesh is not a closed genus-0 surface ({shape})"),
        (None, None) => "none".to_owned(),
    };
    let signal = match &file.signal {
        SignalDescriptor::Radius { centre, .. } => format!(
            "radius about ({:.6}, {:.6}, {:.6})",
            centre.x, centre.y, centre.z
        ),
        SignalDescriptor::Property { name } => format!("vertex property {name:?}"),
        other => other.kind_name().to_owned(),
    };
    print_fields(&[
        (
            "mesh",
            format!(
                "{} vertices, {} faces",
                file.vertex_count(),
                file.face_count()
            ),
        ),
        ("sphere", sphere),
        ("signal", signal),
        (
            "options",
            format!(
                "{}envelope {}{}, stop {}, max {} sifts, max {} IMFs, IMF extraction rule {}{}",
                file.preset
                    .as_deref()
                    .map_or_else(String::new, |p| format!("preset {p}: ")),
                o.envelope,
                o.envelope
                    .biharmonic()
                    .map_or_else(String::new, |b| format!(
                        " ({} domain, {} Laplacian, {} solver)",
                        b.domain, b.laplacian, b.solver
                    )),
                o.stop,
                o.max_sifts,
                o.max_imfs,
                o.imf_stop,
                o.ensemble.map_or_else(String::new, |e| format!(
                    ", ensemble {e} (seed {}, {} noise)",
                    e.seed, e.density
                ))
            ),
        ),
        (
            "provenance",
            format!(
                "{} from {} (mesh crc32 {:08x}) at {}",
                file.provenance.tool_version,
                file.provenance.input_file.as_deref().unwrap_or("?"),
                file.mesh_crc32(),
                file.provenance.created
            ),
        ),
    ]);
    for (i, c) in file.channels.iter().enumerate() {
        let (shares, residual_share) = empiq_emq::energy_shares(file, i);
        say!();
        say!(
            "channel {:?}: {} IMFs, orthogonality index {:.3e}, reconstruction error {:.2e} (max |x| {:.4e})",
            c.name,
            c.imf_count(),
            c.orthogonality_index,
            c.reconstruction_error,
            c.signal_max_abs
        );
        if let Some(fallback) = &c.fallback {
            say!("  note: {fallback}");
        }
        if let Some(e) = o.ensemble {
            say!(
                "  ensemble: {} trials of {} with noise {} of the signal's standard deviation \
                 ({} noise, seed {}); sifts are summed over the trials, extrema are of the \
                 ensemble's IMFs",
                e.trials,
                e.method,
                e.noise,
                e.density,
                e.seed
            );
        }
        say!(
            "  {:>4} {:>6} {:<16} {:>15} {:>15} {:>11} {:>11} {:>8}{}",
            "IMF",
            "sifts",
            "stop",
            "extrema first",
            "extrema last",
            "RMS",
            "energy",
            "share",
            if c.ensemble_spread.is_some() {
                "      spread"
            } else {
                ""
            }
        );
        for (k, (d, share)) in c.diagnostics.iter().zip(&shares).enumerate() {
            let stop = if d.regularised {
                format!("{} (nugget)", d.stop)
            } else {
                d.stop.to_string()
            };
            let spread = c
                .ensemble_spread
                .as_ref()
                .map_or_else(String::new, |s| format!(" {:>11.4e}", s[k]));
            say!(
                "  {:>4} {:>6} {:<16} {:>15} {:>15} {:>11.4e} {:>11.4e} {:>7.2}%{spread}",
                k + 1,
                d.sifts,
                stop,
                format!("{}/{}", d.first_sift.maxima, d.first_sift.minima),
                format!("{}/{}", d.last_sift.maxima, d.last_sift.minima),
                d.rms,
                d.energy,
                share
            );
        }
        say!(
            "  residual: {residual_share:.2}% of the signal's energy (IMF shares are of the IMFs' energy)"
        );
    }
}
