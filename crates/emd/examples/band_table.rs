//! Generates the band-separation score table of docs/EMD.md: every envelope × stopping
//! rule on the band test of `crates/emd/tests/band.rs` (level-5 icosphere, x = 1 + 0.05·Y24^12 + 0.2·Y5^2),
//! plus sifts per IMF and time, and a second block on a bumpy, sheared sphere of the
//! same size (a proxy for scanned shapes, whose parametrisations have no antipodes).
//!
//! Run: `cargo run --release -p empiq-emd --example band_table [-- --quick]`.

#[path = "../tests/support/mod.rs"]
mod support;

use std::time::Instant;

use empiq_emd::{EmdOptions, EnvelopeKind, StopReason, StopRule, decompose};
use support::*;

const RULES: &[&str] = &[
    "rms:0.01",
    "rms-rel:0.05",
    "rms-rel:0.01",
    "cauchy:0.2",
    "cauchy:0.05",
    "snumber:3",
    "rilling",
    "fixed:1",
    "fixed:2",
    "fixed:3",
    "fixed:10",
];

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let mesh = icosphere(5);
    let sphere = empiq_mesh::SpherePositions::new(mesh.positions().to_vec()).unwrap();
    let band = band_signal(&sphere);
    println!(
        "Band test: level-5 icosphere ({} vertices), x = 1 + 0.05·Y24^12 + 0.2·Y5^2.",
        mesh.vertex_count()
    );
    println!("corr / amp: IMF 1 against the Y24 band (pass: corr ≥ 0.95, amp in [0.75, 1.25]).");
    println!(
        "IMF 1 sifts; IMFs; mean sifts per IMF; IMFs that hit max-sifts; any regularised; seconds (release, 2 threads).\n"
    );
    println!(
        "| envelope | stop | corr | amp | pass | IMF 1 sifts | IMFs | sifts/IMF | capped | regularised | seconds |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for envelope in EnvelopeKind::ALL {
        for rule in RULES {
            if quick && !rule.starts_with("fixed") {
                continue;
            }
            let stop: StopRule = rule.parse().unwrap();
            let options = EmdOptions {
                envelope: envelope.into(),
                stop,
                ..Default::default()
            };
            let t = Instant::now();
            match decompose(&mesh, &sphere, &band.signal, &options, &mut |_| {}) {
                Ok(d) => {
                    let seconds = t.elapsed().as_secs_f64();
                    let (corr, amp) = band_score(&d, &band.fine);
                    let pass = corr >= 0.95 && (0.75..=1.25).contains(&amp);
                    let total: u32 = d.diagnostics.iter().map(|g| g.sifts).sum();
                    let capped = d
                        .diagnostics
                        .iter()
                        .filter(|g| g.stop == StopReason::MaxSifts)
                        .count();
                    println!(
                        "| {envelope} | {rule} | {corr:.3} | {amp:.3} | {} | {} | {} | {:.1} | {capped} | {} | {seconds:.2} |",
                        if pass { "yes" } else { "no" },
                        d.diagnostics.first().map_or(0, |g| g.sifts),
                        d.imf_count(),
                        total as f64 / d.imf_count().max(1) as f64,
                        if d.diagnostics.iter().any(|g| g.regularised) {
                            "yes"
                        } else {
                            "no"
                        },
                    );
                }
                Err(e) => println!(
                    "| {envelope} | {rule} | – | – | no | – | – | – | – | – | failed: {e} |"
                ),
            }
        }
    }
}
