//! The cases that run `empiq` as a user does: a process on a mesh file, default
//! options unless the case says otherwise, timed from start to exit. Their peak
//! memory is the `empiq` process's own (`VmHWM`, sampled until it exits), so it
//! covers load, validation, parametrisation, sifting and the write.
//!
//! Each case also checks what the run produced (IMF counts, band scores,
//! identical output under another memory limit) and misses when that differs
//! from what it expects.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail, ensure};
use empiquency::emq::{self, EmqFile};
use empiquency::io::{WriteOptions, write_mesh};
use empiquency::mesh::{TriangleSoup, shapes};
use serde_json::{Value, json};

use super::cases::Sample;
use super::meshes::{corpus_soup, subdivided, with_noise};

/// The release `empiq` binary beside this (release) xtask binary.
fn empiq_binary() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("locating the xtask binary")?;
    let path = exe.with_file_name("empiq");
    ensure!(
        path.exists(),
        "{} is missing: `cargo xtask bench` builds it (cargo build --release -p empiq-cli)",
        path.display()
    );
    Ok(path)
}

/// What one `empiq` process did.
pub struct Run {
    /// Wall seconds from spawn to exit.
    pub seconds: f64,
    /// Its peak resident memory, bytes.
    pub peak_bytes: u64,
    /// Its standard output.
    pub stdout: String,
}

/// `VmHWM` of a running process, bytes.
fn peak_of(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Runs `empiq ARGS` in `dir`, sampling its peak memory every 20 ms; fails with
/// its stderr when it exits non-zero.
pub fn run_empiq(dir: &Path, args: &[&str]) -> Result<Run> {
    run_program(&empiq_binary()?, "empiq", dir, args)
}

/// Runs `program ARGS` in `dir` as [`run_empiq`] does; `name` names it in
/// messages.
pub fn run_program(program: &Path, name: &str, dir: &Path, args: &[&str]) -> Result<Run> {
    let out_path = dir.join("stdout.txt");
    let err_path = dir.join("stderr.txt");
    let start = Instant::now();
    let mut child = Command::new(program)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out_path)?)
        .stderr(std::fs::File::create(&err_path)?)
        .spawn()
        .with_context(|| format!("starting {name}"))?;
    let mut peak = 0;
    let status = loop {
        if let Some(p) = peak_of(child.id()) {
            peak = peak.max(p);
        }
        if let Some(status) = child.try_wait()? {
            break status;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let seconds = start.elapsed().as_secs_f64();
    super::report_progress(&format!(
        "{name} {} ended after {seconds:.1} s ({status})",
        args.first().copied().unwrap_or("")
    ));
    if !status.success() {
        bail!(
            "{name} {} failed ({status}): {}",
            args.join(" "),
            std::fs::read_to_string(&err_path)
                .unwrap_or_default()
                .trim()
        );
    }
    Ok(Run {
        seconds,
        peak_bytes: peak,
        stdout: std::fs::read_to_string(&out_path)?,
    })
}

/// A fresh scratch folder for one case.
pub(super) fn scratch(case: &str) -> Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!("empiq-bench-{case}-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}

/// Writes a soup as binary PLY in `dir`.
fn write_ply(dir: &Path, name: &str, soup: &TriangleSoup) -> Result<PathBuf> {
    let path = dir.join(name);
    write_mesh(&path, soup, &WriteOptions::default())?;
    Ok(path)
}

/// Whether two decompositions hold the same IMFs and residuals, bit for bit.
pub(super) fn same_arrays(a: &EmqFile, b: &EmqFile) -> bool {
    a.channels.len() == b.channels.len()
        && a.channels.iter().zip(&b.channels).all(|(x, y)| {
            x.imfs.len() == y.imfs.len()
                && x.imfs
                    .iter()
                    .chain(&x.residual)
                    .zip(y.imfs.iter().chain(&y.residual))
                    .all(|(p, q)| p.to_bits() == q.to_bits())
        })
}

/// The time per sift a file records: its sifting phases over its sifts.
fn seconds_per_sift(file: &EmqFile) -> Option<f64> {
    let channel = &file.channels[0];
    let sifts: u64 = channel.diagnostics.iter().map(|d| u64::from(d.sifts)).sum();
    let t = channel.timings?;
    (sifts > 0).then(|| (t.extrema + t.envelopes + t.update) / sifts as f64)
}

/// Figures every CLI case reports from the `.emq` it wrote: IMFs, sifts, the
/// time per sift (the median of `per_sift`, each run's) and the solver.
fn emq_figures(s: &mut Sample, file: &EmqFile, per_sift: &[f64]) {
    let v = file.vertex_count();
    s.figure("vertices", v, format!("{v} V"));
    let channel = &file.channels[0];
    let k = channel.imf_count();
    let sifts: u64 = channel.diagnostics.iter().map(|d| u64::from(d.sifts)).sum();
    s.figure("imfs", k, format!("{k} IMFs"));
    s.figure("sifts", sifts, format!("{sifts} sifts"));
    let solver = file
        .options
        .envelope
        .biharmonic()
        .map_or("none", |b| b.solver.name());
    s.figure("solver", solver, format!("{solver} solver"));
    if let Some(t) = super::median(per_sift) {
        let of_runs = if per_sift.len() > 1 {
            format!(" (median of {} runs)", per_sift.len())
        } else {
            String::new()
        };
        s.figure("seconds_per_sift", t, format!("{t:.3} s/sift{of_runs}"));
    }
    let relative = channel.reconstruction_error / channel.signal_max_abs.max(f64::MIN_POSITIVE);
    if relative > 1e-12 {
        s.misses
            .push(format!("reconstruction error {relative:.2e} × max|x|"));
    }
}

/// Runs `empiq ARGS`, a decomposition writing `output` in `dir`, `runs` times
/// (at least once): a sample with each run's seconds, the largest peak and the
/// figures of the last file (its time per sift the median of every run's), the
/// last run and its file.
fn repeat_decompose(
    dir: &Path,
    args: &[&str],
    output: &str,
    runs: usize,
) -> Result<(Sample, Run, EmqFile)> {
    let mut s = Sample::default();
    let mut peak = 0;
    let mut per_sift = Vec::new();
    let mut last = None;
    for _ in 0..runs.max(1) {
        let run = run_empiq(dir, args)?;
        let file = emq::read_emq(dir.join(output))?;
        s.seconds.push(run.seconds);
        peak = peak.max(run.peak_bytes);
        per_sift.extend(seconds_per_sift(&file));
        last = Some((run, file));
    }
    s.process_peak_bytes = Some(peak);
    let (run, file) = last.expect("at least one run");
    emq_figures(&mut s, &file, &per_sift);
    Ok((s, run, file))
}

/// `empiq decompose MESH -o out.emq` with default options on a generated mesh,
/// `runs` times; the sample's peak is the process's.
fn decompose_generated(case: &str, soup: TriangleSoup, runs: usize) -> Result<(Sample, EmqFile)> {
    let dir = scratch(case)?;
    let result = (|| {
        let mesh = write_ply(&dir, "mesh.ply", &soup)?;
        drop(soup);
        let mesh = mesh.display().to_string();
        let (s, _, file) = repeat_decompose(
            &dir,
            &["decompose", &mesh, "-o", "out.emq", "--quiet"],
            "out.emq",
            runs,
        )?;
        Ok((s, file))
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// igea midpoint-subdivided once with radial noise (537k vertices).
pub fn cli_scale_537k(runs: usize) -> Result<Sample> {
    let soup = with_noise(subdivided(corpus_soup(super::cases::IGEA)?, 1));
    Ok(decompose_generated("scale-537k", soup, runs)?.0)
}

/// turbineblade midpoint-subdivided twice with radial noise (1.59M vertices).
pub fn cli_scale_1m(runs: usize) -> Result<Sample> {
    let soup = with_noise(subdivided(corpus_soup(super::cases::TURBINE)?, 2));
    let (mut s, _) = decompose_generated("scale-1m", soup, runs)?;
    let per_sift = s
        .figures
        .iter()
        .find(|(name, _, _)| name == "seconds_per_sift")
        .and_then(|(_, v, _)| v.as_f64());
    match per_sift {
        Some(t) if t <= 0.5 => {}
        Some(t) => s
            .misses
            .push(format!("{t:.3} s per sift > 0.5 s at 1.59M vertices")),
        None => s.misses.push("no sift timings recorded".to_owned()),
    }
    Ok(s)
}

/// The band sphere of the scaling cases: the unit icosphere of level 8 (655,362
/// vertices) and the signal x = 1 + 0.02·Ŷ60^20 + 0.2·Ŷ7^3 on it (each band at RMS
/// 1 on the vertices), and its fine band. The mesh is the sphere, so the default
/// conformal map is the identity up to rounding and the score measures the
/// decomposition, not the parametrisation. Ŷ60^20 rather than Ŷ60^30, which is
/// evanescent in polar caps of 13% of the sphere, where every solver leaks the
/// coarse band into IMF 1 (docs/decisions/010).
fn band_sphere() -> (TriangleSoup, Vec<f64>, Vec<f64>) {
    let mut soup = shapes::icosphere(8);
    for p in &mut soup.positions {
        *p = p.normalize();
    }
    let points = &soup.positions;
    let fine: Vec<f64> =
        empiq_testkit::normalised_band(points, |p| empiq_testkit::real_harmonic(60, 20, p))
            .into_iter()
            .map(|x| 0.02 * x)
            .collect();
    let coarse = empiq_testkit::normalised_band(points, |p| empiq_testkit::real_harmonic(7, 3, p));
    let signal = fine
        .iter()
        .zip(&coarse)
        .map(|(f, c)| 1.0 + f + 0.2 * c)
        .collect();
    (soup, signal, fine)
}

/// The band sphere decomposed with default options (`--signal values:`): IMF 1
/// against the fine band (correlation ≥ 0.975, RMS within 25%); then again under
/// `--max-memory 2G`, which must succeed with bit-identical IMFs and residual.
pub fn cli_band_600k(runs: usize) -> Result<Sample> {
    let (soup, signal, fine) = band_sphere();
    let dir = scratch("band-600k")?;
    let result = (|| {
        let mesh = write_ply(&dir, "band.ply", &soup)?;
        drop(soup);
        let values = dir.join("band.txt");
        let text: String = signal.iter().map(|x| format!("{x:e}\n")).collect();
        std::fs::write(&values, text)?;
        let mesh = mesh.display().to_string();
        let signal = format!("values:{}", values.display());
        let (mut s, _, file) = repeat_decompose(
            &dir,
            &[
                "decompose",
                &mesh,
                "--signal",
                &signal,
                "-o",
                "default.emq",
                "--quiet",
            ],
            "default.emq",
            runs,
        )?;
        let channel = &file.channels[0];
        let imf1 = (channel.imf_count() > 0).then(|| channel.imf(0));
        let (corr, amplitude) = empiq_testkit::band_score(imf1, &fine);
        s.figure(
            "band_correlation",
            corr,
            format!("IMF 1 against Y60: corr {corr:.4}, RMS ratio {amplitude:.3}"),
        );
        if corr < 0.975 {
            s.misses.push(format!("band correlation {corr:.4} < 0.975"));
        }
        if !(0.75..=1.25).contains(&amplitude) {
            s.misses
                .push(format!("IMF 1 holds {amplitude:.3} of the band's RMS"));
        }
        let limited = run_empiq(
            &dir,
            &[
                "decompose",
                &mesh,
                "--signal",
                &signal,
                "-o",
                "limited.emq",
                "--quiet",
                "--max-memory",
                "2G",
            ],
        )?;
        s.figure(
            "limited_run",
            json!({"seconds": limited.seconds, "peak_bytes": limited.peak_bytes}),
            format!(
                "--max-memory 2G: {:.1} s, {:.2} GB",
                limited.seconds,
                limited.peak_bytes as f64 / 1e9
            ),
        );
        let other = emq::read_emq(dir.join("limited.emq"))?;
        let same = same_arrays(&other, &file);
        s.figure(
            "identical_under_2g",
            same,
            if same {
                "identical under --max-memory 2G"
            } else {
                "DIFFERENT under --max-memory 2G"
            },
        );
        if !same {
            s.misses
                .push("the --max-memory 2G run gave other IMFs".to_owned());
        }
        Ok(s)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// `empiq decompose` with default options on fertility (genus 4, so on the
/// surface domain) and, for the time per vertex, on a genus-0 mesh of about
/// its size with `--domain surface`: a measurement (the issue aims for the
/// same time per vertex), which also asserts at least one IMF and the
/// reconstruction error.
pub fn cli_surface_fertility(runs: usize) -> Result<Sample> {
    let corpus = empiq_corpus::shared_data_dir();
    let dir = scratch("surface-fertility")?;
    let result = (|| {
        let run = |relative: &str, extra: &[&str]| -> Result<(Sample, EmqFile)> {
            let mesh = corpus.join(relative).display().to_string();
            let mut args = vec!["decompose", mesh.as_str(), "-o", "out.emq", "--quiet"];
            args.extend(extra);
            let (s, _, file) = repeat_decompose(&dir, &args, "out.emq", runs)?;
            Ok((s, file))
        };
        let (mut s, file) = run("negative/libigl-tutorial-data/fertility.off", &[])?;
        if file.has_sphere() || file.channels[0].imf_count() == 0 {
            s.misses
                .push("fertility must decompose on the surface into at least one IMF".to_owned());
        }
        let (genus0, reference) = run(
            "genus0/libigl-tutorial-data/decimated-max.obj",
            &["--domain", "surface"],
        )?;
        let per_vertex = |s: &Sample, file: &EmqFile| {
            super::median(&s.seconds).unwrap_or(f64::NAN) / file.vertex_count() as f64 * 1e6
        };
        let (ours, theirs) = (per_vertex(&s, &file), per_vertex(&genus0, &reference));
        s.figure(
            "microseconds_per_vertex",
            json!({"fertility": ours, "decimated_max_surface": theirs}),
            format!(
                "{ours:.1} µs/vertex against {theirs:.1} µs/vertex for genus-0 decimated-max on \
                 the surface ({:.2}×)",
                ours / theirs
            ),
        );
        Ok(s)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// `empiq decompose --preset paper` on the stand-in for the paper's Mozart bust:
/// a measurement (time, IMF count, extrema per IMF), and the refusal when the
/// relaxation leaves folds is an error of the case.
pub fn cli_preset_paper(runs: usize) -> Result<Sample> {
    let mesh = empiq_corpus::shared_data_dir().join(super::cases::PAPER_STAND_IN);
    let dir = scratch("preset-paper")?;
    let result = (|| {
        let mesh = mesh.display().to_string();
        let (mut s, last, file) = repeat_decompose(
            &dir,
            &[
                "decompose",
                &mesh,
                "-o",
                "paper.emq",
                "--preset",
                "paper",
                "--json",
            ],
            "paper.emq",
            runs,
        )?;
        let summary: Value = serde_json::from_str(&last.stdout)?;
        let param_seconds = summary["parametrization"]["seconds"]
            .as_f64()
            .unwrap_or(0.0);
        let sift_seconds = file.channels[0].timings.map_or(0.0, |t| t.total);
        s.figure(
            "phases",
            json!({"param": param_seconds, "decompose": sift_seconds}),
            format!("relaxation {param_seconds:.1} s, sifting {sift_seconds:.1} s"),
        );
        let extrema: Vec<usize> = file.channels[0]
            .diagnostics
            .iter()
            .map(|d| d.first_sift.maxima + d.first_sift.minima)
            .collect();
        s.figure(
            "extrema_per_imf",
            json!(extrema),
            format!("extrema at each IMF's first sift {extrema:?}"),
        );
        Ok(s)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}
