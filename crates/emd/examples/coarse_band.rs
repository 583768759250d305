//! Band separation at scale for the coarse biharmonic solver: on an icosphere of
//! `LEVEL` (8 = 655,362 vertices), x = 1 + 0.05·Ŷ60^30 + 0.2·Ŷ7^3 (each band at RMS 1
//! on the vertices), decomposed with default options and the given solver. Prints the
//! time, the process's peak memory, IMF 1's band score and, per IMF, its correlation
//! with each band. With `BAND_SAVE=FILE` IMF 1 is written there (little-endian f64);
//! with `BAND_COMPARE=FILE` IMF 1 is compared with such a file (another solver's),
//! by RMS difference overall and in bins of |fine band|. `BAND_FINE=L,M,A` and
//! `BAND_COARSE=L,M,A` replace the bands' degrees, orders and amplitudes.
//!
//! Run: `cargo run --release -p empiq-emd --example coarse_band -- [LEVEL] [SOLVER]`.

#[path = "../tests/support/mod.rs"]
mod support;

use std::time::Instant;

use empiq_emd::{BiharmonicSolver, EmdOptions, decompose};
use support::*;

fn peak_bytes() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
        })
        .map_or(0, |kb| kb * 1024)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let level: u32 = args.first().map_or(Ok(8), |s| s.parse())?;
    let solver: BiharmonicSolver = args.get(1).map_or(Ok(BiharmonicSolver::Coarse), |s| {
        s.parse().map_err(|e| format!("{e:?}"))
    })?;
    let mesh = icosphere(level);
    let sphere = empiq_mesh::SpherePositions::new(mesh.positions().to_vec()).unwrap();
    let band = |name: &str, default: (u32, u32, f64)| -> Result<Vec<f64>, String> {
        let (l, m, a) = match std::env::var(name) {
            Ok(s) => {
                let parts: Vec<&str> = s.split(',').collect();
                let bad = || format!("{name} is L,M,AMPLITUDE");
                match parts[..] {
                    [l, m, a] => (
                        l.parse().map_err(|_| bad())?,
                        m.parse().map_err(|_| bad())?,
                        a.parse().map_err(|_| bad())?,
                    ),
                    _ => return Err(bad()),
                }
            }
            Err(_) => default,
        };
        println!("{name}: {a}·Ŷ{l}^{m}");
        Ok(normalised_band(&sphere, |p| real_harmonic(l, m, p))
            .iter()
            .map(|x| a * x)
            .collect())
    };
    let fine = band("BAND_FINE", (60, 30, 0.05))?;
    let coarse = band("BAND_COARSE", (7, 3, 0.2))?;
    let signal: Vec<f64> = fine.iter().zip(&coarse).map(|(f, c)| 1.0 + f + c).collect();
    let options = EmdOptions {
        envelope: empiq_emd::BiharmonicOptions {
            solver,
            // The direct solver needs about 7.6 GB here, over the default limit.
            max_memory: 16 << 30,
            ..Default::default()
        }
        .into(),
        ..EmdOptions::default()
    };
    let t = Instant::now();
    let d = decompose(&mesh, &sphere, &signal, &options, &mut |p| {
        eprintln!(
            "IMF {} sift {}: {} maxima, {} minima at {:.1} s",
            p.imf, p.sift, p.maxima, p.minima, p.elapsed
        )
    })?;
    let seconds = t.elapsed().as_secs_f64();
    let (corr, amp) = band_score(&d, &fine);
    println!(
        "level {level} ({} V), solver {:?}: {seconds:.1} s (set-up {:.1} s), peak {:.2} GiB; \
         IMF 1: corr {corr:.4}, amp {amp:.3}; {} IMFs",
        mesh.vertex_count(),
        d.options.envelope.biharmonic().map(|b| b.solver),
        d.timings.setup,
        peak_bytes() as f64 / (1u64 << 30) as f64,
        d.imf_count()
    );
    for (k, g) in d.diagnostics.iter().enumerate() {
        let imf = d.imf(k);
        println!(
            "  IMF {}: {} sifts ({:?}), first sift {}/{} extrema, corr fine {:.4}, corr coarse {:.4}, rms {:.4}",
            k + 1,
            g.sifts,
            g.stop,
            g.first_sift.maxima,
            g.first_sift.minima,
            correlation(imf, &fine),
            correlation(imf, &coarse),
            g.rms
        );
    }
    let imf1 = d.imf(0);
    if let Ok(path) = std::env::var("BAND_SAVE") {
        let bytes: Vec<u8> = imf1.iter().flat_map(|x| x.to_le_bytes()).collect();
        std::fs::write(path, bytes)?;
    }
    if let Ok(path) = std::env::var("BAND_COMPARE") {
        let other: Vec<f64> = std::fs::read(path)?
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect();
        let diff: Vec<f64> = imf1.iter().zip(&other).map(|(a, b)| a - b).collect();
        println!(
            "IMF 1 against the other: RMS difference {:.2e} (fine band RMS {:.2e}); \
             the other's corr {:.4}; corr of the difference with the coarse band {:.3}",
            rms(&diff),
            rms(&fine),
            correlation(&other, &fine),
            correlation(&diff, &coarse)
        );
        // By |fine| / max|fine|: near the fine band's extrema or its zeros.
        let peak = fine.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut bins = [(0.0, 0usize); 5];
        for (f, e) in fine.iter().zip(&diff) {
            let b = ((f.abs() / peak * 5.0) as usize).min(4);
            bins[b].0 += e * e;
            bins[b].1 += 1;
        }
        for (b, (sum, count)) in bins.iter().enumerate() {
            println!(
                "  |fine| in [{:.1}, {:.1}) of its max: {count} V, RMS difference {:.2e}",
                b as f64 / 5.0,
                (b + 1) as f64 / 5.0,
                (sum / (*count).max(1) as f64).sqrt()
            );
        }
    }
    Ok(())
}
