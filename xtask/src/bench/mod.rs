//! `cargo xtask bench [--filter NAME]… [--runs N] [--no-write] [--list]`: the
//! benchmarks with their targets, and the performance record.
//!
//! Why xtask's own harness rather than the crates' criterion benches: the
//! targets are end-to-end figures on real corpus meshes (load included where
//! the target says so), several through the `empiq` binary as a user runs it
//! ([`cli_cases`]), with peak-memory limits, several need million-vertex
//! meshes generated in set-up, and a bounded number of runs keeps a full run
//! within minutes on the shared 2-core machine. The criterion benches in
//! `crates/*/benches` stay the tool for studying one function.
//!
//! How it measures:
//! - `cargo xtask` runs in the dev profile, so the task first builds xtask in
//!   release and runs that binary;
//! - every case runs in a fresh child process (this binary with the hidden
//!   task [`CASE_TASK`]) under an address-space limit (`ulimit -v`), so peak
//!   memory (`VmHWM`, read by the child at its end) belongs to that case alone
//!   and a runaway case fails instead of exhausting the machine;
//! - set-up is untimed; each case times `runs` repetitions and reports the
//!   median, min and max;
//! - million-vertex meshes are midpoint subdivisions of corpus meshes, with
//!   small fixed-seed radial noise for the scaling cases ([`meshes`]).
//!
//! It prints a table and rewrites the generated region of `docs/PERFORMANCE.md`
//! ([`record`]) with each target beside the measurement. A case with no target
//! is a measurement: its result says "measured", never PASS.

mod cases;
mod cli_cases;
mod meshes;
mod python_cases;
mod record;
mod viewer_cases;

use std::collections::BTreeMap;
use std::io::BufRead;
use std::os::unix::process::ExitStatusExt;
use std::path::PathBuf;
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
use empiq_corpus::workspace_root;
use serde_json::{Value, json};

use crate::args::Args;
use crate::machine;
use crate::table::{Table, sig3};
use cases::Case;

/// The hidden task that runs one case in a child process.
pub const CASE_TASK: &str = "__bench-case";
/// Marks the child's result line on its stdout.
const RESULT_PREFIX: &str = "BENCH-RESULT ";
/// Marks a progress line of a long case on its stdout; the last one is quoted when
/// the case is stopped at its time limit, to record how far it got.
const PROGRESS_PREFIX: &str = "BENCH-PROGRESS ";

/// Reports how far a long case has got (from the child; see [`PROGRESS_PREFIX`]).
pub(crate) fn report_progress(text: &str) {
    println!("{PROGRESS_PREFIX}{text}");
}
/// The id of the derived row: growth of the time per sift.
const GROWTH_ID: &str = "scale-growth";

const USAGE: &str = "usage: cargo xtask bench [--filter NAME]... [--runs N] [--no-write] [--list]

  --filter NAME  only cases whose id contains NAME (repeatable; e.g. io, param, scale)
  --runs N       timed repetitions per case instead of each case's default
  --no-write     do not rewrite docs/PERFORMANCE.md
  --list         list the cases and their targets";

/// How a case ended.
#[derive(Clone, Debug, PartialEq)]
enum Verdict {
    Pass,
    /// A case with no target: a measurement, never a pass.
    Measured,
    Miss(Vec<String>),
    Skipped(String),
    Error(String),
}

/// One case's outcome as the parent sees it.
struct Measured<'a> {
    case: &'a Case,
    verdict: Verdict,
    seconds: Vec<f64>,
    peak_bytes: Option<u64>,
    threads: Option<u64>,
    figures: serde_json::Map<String, Value>,
    details: Vec<String>,
}

/// The parent task.
pub fn run(mut args: Args) -> Result<ExitCode> {
    let raw = args.remaining();
    let filters = args.values("--filter")?;
    let runs = match args.value("--runs")? {
        Some(n) => Some(
            n.parse::<usize>()
                .ok()
                .filter(|&n| n >= 1)
                .ok_or_else(|| anyhow!("--runs takes a positive count, not {n:?}"))?,
        ),
        None => None,
    };
    let no_write = args.flag("--no-write");
    let list = args.flag("--list");
    if args.flag("--help") {
        println!("{USAGE}");
        return Ok(ExitCode::SUCCESS);
    }
    args.finish(USAGE)?;

    let all = cases::all();
    let selected: Vec<&Case> = all
        .iter()
        .filter(|c| filters.is_empty() || filters.iter().any(|f| c.id.contains(f.as_str())))
        .collect();
    if list {
        let mut t = Table::new(&["case", "target", ">runs", "measures"]);
        for c in &selected {
            t.push(vec![
                c.id.into(),
                target(c),
                c.runs.to_string(),
                c.what.into(),
            ]);
        }
        print!("{}", t.to_text());
        return Ok(ExitCode::SUCCESS);
    }
    if selected.is_empty() {
        bail!("no case matches {filters:?}; see `cargo xtask bench --list`");
    }
    if cfg!(debug_assertions) {
        return rerun_in_release(&raw);
    }

    let machine_line = machine::description();
    let load = machine::load_average().unwrap_or_else(|| "unknown".into());
    println!("machine: {machine_line}; load average at start {load}");
    let mut measured = Vec::new();
    for case in &selected {
        eprintln!("== {} ({})", case.id, case.what);
        let m = measure(case, runs.unwrap_or(case.runs));
        eprintln!("   {}", summary(&m));
        measured.push(m);
    }
    let record_path = workspace_root().join("docs").join("PERFORMANCE.md");
    let recorded = std::fs::read_to_string(&record_path)
        .map(|d| record::existing_rows(&d))
        .unwrap_or_default();
    let growth = growth_row(&measured, &recorded);

    let mut t = Table::new(&[
        "case",
        "target",
        ">median",
        ">min–max",
        ">runs",
        ">peak RSS",
        "result",
        "details",
    ]);
    for m in &measured {
        t.push(vec![
            m.case.id.into(),
            target(m.case),
            median_cell(m),
            spread_cell(m),
            m.seconds.len().to_string(),
            m.peak_bytes.map_or_else(|| "-".into(), bytes),
            verdict_cell(&m.verdict),
            m.details.join(", "),
        ]);
    }
    if let Some(g) = &growth {
        t.push(vec![
            GROWTH_ID.into(),
            g.target.clone(),
            g.measured.clone(),
            "-".into(),
            "-".into(),
            "-".into(),
            verdict_cell(&g.verdict),
            g.details.clone(),
        ]);
    }
    print!("\n{}", t.to_text());
    let threads = measured
        .iter()
        .find_map(|m| m.threads)
        .unwrap_or(machine::threads() as u64);
    println!("threads per case: {threads} (rayon default: one per core)");

    if !no_write {
        let path = write_record(
            &all,
            &measured,
            growth.as_ref(),
            &machine_line,
            &load,
            threads,
        )?;
        println!("rewrote {}", path.display());
    }
    let bad = measured
        .iter()
        .any(|m| matches!(m.verdict, Verdict::Miss(_) | Verdict::Error(_)))
        || growth.as_ref().is_some_and(|g| g.verdict != Verdict::Pass);
    Ok(if bad {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

/// `cargo xtask` is a dev build: build xtask in release and run that binary.
fn rerun_in_release(raw: &[String]) -> Result<ExitCode> {
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    eprintln!("building xtask and empiq in release (cargo build --release -p xtask -p empiq-cli)");
    let status = Command::new(&cargo)
        .args(["build", "--release", "-p", "xtask", "-p", "empiq-cli"])
        .current_dir(&root)
        .status()
        .with_context(|| format!("running {cargo}"))?;
    if !status.success() {
        bail!("the release build of xtask failed ({status})");
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let exe = target.join("release").join("xtask");
    let status = Command::new(&exe)
        .arg("bench")
        .args(raw)
        .current_dir(&root)
        .status()
        .with_context(|| format!("running {}", exe.display()))?;
    Ok(match status.code() {
        Some(0) => ExitCode::SUCCESS,
        _ => ExitCode::FAILURE,
    })
}

/// Runs one case in a child process under its memory cap.
fn measure(case: &Case, runs: usize) -> Measured<'_> {
    let mut m = Measured {
        case,
        verdict: Verdict::Error("no result".into()),
        seconds: Vec::new(),
        peak_bytes: None,
        threads: None,
        figures: serde_json::Map::new(),
        details: Vec::new(),
    };
    match spawn_case(case, runs) {
        Ok(result) => absorb(&mut m, &result),
        Err(e)
            if e.to_string().contains("time limit")
                || e.to_string().starts_with("out of memory") =>
        {
            m.verdict = Verdict::Miss(vec![format!("{e:#}")]);
        }
        Err(e) => m.verdict = Verdict::Error(format!("{e:#}")),
    }
    m
}

fn spawn_case(case: &Case, runs: usize) -> Result<Value> {
    let exe = std::env::current_exe().context("locating the xtask binary")?;
    let cap_kib = case.memory_cap_bytes / 1024;
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(r#"ulimit -v "$1" && shift && exec "$@""#)
        .arg("sh")
        .arg(cap_kib.to_string())
        .arg(&exe)
        .arg(CASE_TASK)
        .arg(case.id)
        .arg("--runs")
        .arg(runs.to_string())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .context("starting the case's process")?;
    // Pass the child's stderr through, remembering whether an allocation failed.
    let stderr = child.stderr.take().context("the child's stderr")?;
    let allocation_failure = std::thread::spawn(move || {
        let mut failure = None;
        for line in std::io::BufReader::new(stderr)
            .lines()
            .map_while(Result::ok)
        {
            eprintln!("   {line}");
            if line.starts_with("memory allocation of") {
                failure = Some(line);
            }
        }
        failure
    });
    let stdout = child.stdout.take().context("the child's stdout")?;
    // Read the child's output on a thread, so that this one can enforce the time limit.
    // The reader also keeps the last progress line, shared so that a stopped case
    // can quote it.
    let progress = std::sync::Arc::new(std::sync::Mutex::new(None::<String>));
    let last_progress = progress.clone();
    let reader = std::thread::spawn(move || -> Result<Option<Value>> {
        let mut result = None;
        for line in std::io::BufReader::new(stdout).lines() {
            let line = line.context("reading the child's output")?;
            if let Some(json) = line.strip_prefix(RESULT_PREFIX) {
                result = Some(serde_json::from_str::<Value>(json)?);
                continue;
            }
            if let Some(text) = line.strip_prefix(PROGRESS_PREFIX)
                && let Ok(mut last) = last_progress.lock()
            {
                *last = Some(text.to_owned());
            }
            println!("   {line}");
        }
        Ok(result)
    });
    let started = Instant::now();
    let limit = Duration::from_secs(case.time_limit_seconds);
    // The child's peak resident memory as last seen, for a child that dies
    // before it can report its own.
    let mut peak_seen = None;
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break status;
        }
        peak_seen = machine::peak_rss_bytes_of(child.id()).or(peak_seen);
        if started.elapsed() > limit {
            // The child is this process's own: `sh` exec'd into xtask, same pid.
            child
                .kill()
                .context("stopping the case at its time limit")?;
            child.wait()?;
            let _ = reader.join();
            let _ = allocation_failure.join();
            let reached = progress
                .lock()
                .ok()
                .and_then(|p| p.clone())
                .map_or_else(String::new, |p| format!("; reached {p}"));
            bail!(
                "stopped after {} s, the case's time limit{}{reached}",
                case.time_limit_seconds,
                peak_note(peak_seen)
            );
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let result = reader
        .join()
        .map_err(|_| anyhow!("the output reader panicked"))??;
    let allocation_failure = allocation_failure.join().ok().flatten();
    if let Some(result) = result {
        return Ok(result);
    }
    let cap = format!("{:.0} GB", case.memory_cap_bytes as f64 / 1e9);
    if let Some(line) = allocation_failure {
        bail!(
            "out of memory: needs more than the {cap} address-space cap ({line}{})",
            peak_note(peak_seen)
        );
    }
    match status.signal() {
        Some(signal) => bail!("the case's process died of signal {signal}"),
        None => bail!("the case's process exited with {status} without a result"),
    }
}

/// ", peak RSS … so far" for a stopped child, if its memory was seen.
fn peak_note(peak: Option<u64>) -> String {
    peak.map_or_else(String::new, |b| format!("; peak RSS {} so far", bytes(b)))
}

/// Fills a [`Measured`] from the child's JSON.
fn absorb(m: &mut Measured<'_>, result: &Value) {
    m.peak_bytes = result["peak_rss_bytes"].as_u64();
    m.threads = result["threads"].as_u64();
    m.seconds = result["seconds"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_f64).collect())
        .unwrap_or_default();
    if let Some(f) = result["figures"].as_object() {
        m.figures = f.clone();
    }
    m.details = result["details"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|v| v.as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default();
    if let Some(e) = result["error"].as_str() {
        m.verdict = Verdict::Error(e.to_owned());
        return;
    }
    if let Some(s) = result["skipped"].as_str() {
        m.verdict = Verdict::Skipped(s.to_owned());
        return;
    }
    let mut misses: Vec<String> = result["misses"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|v| v.as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default();
    if let (Some(limit), Some(median)) = (m.case.target_seconds, median(&m.seconds))
        && median > limit
    {
        misses.push(format!("median {} s > {limit} s", sig3(median)));
    }
    if let Some(limit) = m.case.target_peak_bytes {
        match m.peak_bytes {
            Some(peak) if peak > limit => {
                misses.push(format!("peak {} > {}", bytes(peak), bytes(limit)))
            }
            Some(_) => {}
            None => misses.push("peak memory unknown".into()),
        }
    }
    let has_target = m.case.target_seconds.is_some()
        || m.case.target_peak_bytes.is_some()
        || !m.case.target_note.is_empty();
    m.verdict = if !misses.is_empty() {
        Verdict::Miss(misses)
    } else if has_target {
        Verdict::Pass
    } else {
        Verdict::Measured
    };
}

/// The child task: runs one case and prints its result line.
pub fn run_case(mut args: Args) -> Result<ExitCode> {
    let runs = args
        .value("--runs")?
        .and_then(|n| n.parse::<usize>().ok())
        .unwrap_or(1);
    let id = args.positional().context("the case id")?;
    args.finish(USAGE)?;
    let all = cases::all();
    let case = all
        .iter()
        .find(|c| c.id == id)
        .ok_or_else(|| anyhow!("no case {id:?}"))?;
    let mut process_peak = None;
    let result = match (case.run)(runs) {
        Ok(sample) => {
            process_peak = sample.process_peak_bytes;
            json!({
            "id": id,
            "seconds": sample.seconds,
            "figures": sample.figures_json(),
            "details": sample.figures.iter().map(|(_, _, h)| h.clone()).collect::<Vec<_>>(),
            "misses": sample.misses,
            "skipped": sample.skipped,
            })
        }
        Err(e) => json!({"id": id, "error": format!("{e:#}")}),
    };
    let mut result = result;
    result["peak_rss_bytes"] = json!(process_peak.or_else(machine::peak_rss_bytes));
    result["threads"] = json!(machine::threads());
    println!("{RESULT_PREFIX}{result}");
    Ok(ExitCode::SUCCESS)
}

/// The median of `seconds`, `None` when there are none.
pub(super) fn median(seconds: &[f64]) -> Option<f64> {
    if seconds.is_empty() {
        return None;
    }
    let mut s = seconds.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    Some(if n % 2 == 1 {
        s[n / 2]
    } else {
        (s[n / 2 - 1] + s[n / 2]) / 2.0
    })
}

fn bytes(b: u64) -> String {
    if b >= 1_000_000_000 {
        format!("{:.2} GB", b as f64 / 1e9)
    } else {
        format!("{:.0} MB", b as f64 / 1e6)
    }
}

fn target(case: &Case) -> String {
    let mut parts = Vec::new();
    if let Some(s) = case.target_seconds {
        parts.push(format!("≤ {s} s"));
    }
    if let Some(b) = case.target_peak_bytes {
        parts.push(format!("< {}", bytes(b)));
    }
    if !case.target_note.is_empty() {
        parts.push(case.target_note.to_owned());
    }
    if parts.is_empty() {
        "none (a measurement)".into()
    } else {
        parts.join(", ")
    }
}

fn median_cell(m: &Measured<'_>) -> String {
    median(&m.seconds).map_or_else(|| "-".into(), |s| format!("{} s", sig3(s)))
}

fn spread_cell(m: &Measured<'_>) -> String {
    let min = m.seconds.iter().copied().fold(f64::INFINITY, f64::min);
    let max = m.seconds.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if m.seconds.is_empty() {
        "-".into()
    } else {
        format!("{}–{}", sig3(min), sig3(max))
    }
}

fn verdict_cell(v: &Verdict) -> String {
    match v {
        Verdict::Pass => "PASS".into(),
        Verdict::Measured => "measured".into(),
        Verdict::Miss(why) => format!("MISS ({})", why.join("; ")),
        Verdict::Skipped(why) => why.clone(),
        Verdict::Error(why) => format!("ERROR: {why}"),
    }
}

fn summary(m: &Measured<'_>) -> String {
    format!(
        "{} median {} [{}] peak {} {}",
        verdict_cell(&m.verdict),
        median_cell(m),
        spread_cell(m),
        m.peak_bytes.map_or_else(|| "-".into(), bytes),
        m.details.join(", ")
    )
}

/// The derived scaling row.
struct Growth {
    target: String,
    measured: String,
    verdict: Verdict,
    details: String,
}

/// Least-squares slope of `ln y` against `ln x`.
fn log_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x.ln(), b + y.ln()));
    let (mx, my) = (sx / n, sy / n);
    let (num, den) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        let dx = x.ln() - mx;
        (a + dx * (y.ln() - my), b + dx * dx)
    });
    num / den
}

/// A scaling point `(V, seconds per sift)` from a recorded row's details
/// ("537374 V, 38.086 s/sift, …"), if the row passed.
fn recorded_point(line: &str) -> Option<(f64, f64)> {
    let cells = record::cells(line);
    let result = cells.get(7)?;
    if result != "PASS" && result != "measured" {
        return None;
    }
    let details = cells.get(8)?;
    let number_before = |unit: &str| -> Option<f64> {
        details
            .split(", ")
            .find_map(|part| part.strip_suffix(unit))
            .and_then(|n| n.trim().parse().ok())
    };
    Some((number_before(" V")?, number_before(" s/sift")?))
}

/// The growth exponent of the time per sift over the scale-sift cases (those
/// of this run, and the passed rows of earlier runs still in the record for
/// sizes not run now), against that of V log V over the same sizes.
fn growth_row(measured: &[Measured<'_>], recorded: &BTreeMap<String, String>) -> Option<Growth> {
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut dates = Vec::new();
    for m in measured
        .iter()
        .filter(|m| m.case.id.starts_with("scale-sift"))
    {
        if matches!(m.verdict, Verdict::Pass | Verdict::Measured)
            && let (Some(v), Some(t)) = (
                m.figures.get("vertices").and_then(Value::as_f64),
                m.figures.get("seconds_per_sift").and_then(Value::as_f64),
            )
        {
            points.push((v, t));
        }
    }
    let run_now: Vec<&str> = measured.iter().map(|m| m.case.id).collect();
    for (id, line) in recorded {
        if id.starts_with("scale-sift")
            && !run_now.contains(&id.as_str())
            && let Some(point) = recorded_point(line)
        {
            points.push(point);
            dates.extend(
                record::cells(line)
                    .get(10)
                    .map(|d| d.split(',').next().unwrap_or("").to_owned()),
            );
        }
    }
    if points.len() < 2
        || measured
            .iter()
            .all(|m| !m.case.id.starts_with("scale-sift"))
    {
        return None;
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let exponent = log_slope(&points);
    let reference: Vec<(f64, f64)> = points.iter().map(|&(v, _)| (v, v * v.ln())).collect();
    let limit = log_slope(&reference);
    let sizes: Vec<String> = points
        .iter()
        .map(|(v, t)| format!("{:.0}k V: {} s", v / 1000.0, sig3(*t)))
        .collect();
    dates.sort();
    dates.dedup();
    let earlier = if dates.is_empty() {
        String::new()
    } else {
        format!(" (with recorded points of {})", dates.join(", "))
    };
    Some(Growth {
        target: format!("exponent ≤ V log V's ({limit:.3})"),
        measured: format!("exponent {exponent:.3}"),
        verdict: if exponent <= limit {
            Verdict::Pass
        } else {
            Verdict::Miss(vec![format!("{exponent:.3} > {limit:.3}")])
        },
        details: format!("time per sift, {}{earlier}", sizes.join("; ")),
    })
}

/// Rewrites the generated region of `docs/PERFORMANCE.md`.
fn write_record(
    all: &[Case],
    measured: &[Measured<'_>],
    growth: Option<&Growth>,
    machine_line: &str,
    load: &str,
    threads: u64,
) -> Result<PathBuf> {
    let path = workspace_root().join("docs").join("PERFORMANCE.md");
    let old = std::fs::read_to_string(&path).ok();
    let date = machine::today();
    let stamp = format!("{date}, load {}", load.split(' ').next().unwrap_or("?"));
    let mut rows = BTreeMap::new();
    for m in measured {
        let c = m.case;
        rows.insert(
            c.id.to_owned(),
            record::row(&[
                format!("`{}`", c.id),
                c.what.to_owned(),
                target(c),
                median_cell(m),
                spread_cell(m),
                m.seconds.len().to_string(),
                m.peak_bytes.map_or_else(|| "-".into(), bytes),
                verdict_cell(&m.verdict),
                m.details.join(", "),
                stamp.clone(),
            ]),
        );
    }
    if let Some(g) = growth {
        rows.insert(
            GROWTH_ID.to_owned(),
            record::row(&[
                format!("`{GROWTH_ID}`"),
                "growth of the time per sift with V (least-squares slope of ln t against ln V)"
                    .into(),
                g.target.clone(),
                g.measured.clone(),
                "-".into(),
                "-".into(),
                "-".into(),
                verdict_cell(&g.verdict),
                g.details.clone(),
                stamp.clone(),
            ]),
        );
    }
    let mut order: Vec<String> = all.iter().map(|c| c.id.to_owned()).collect();
    order.push(GROWTH_ID.to_owned());
    let preamble = format!(
        "Last run {date} on {machine_line} (load average {load} at the start: other \
         builds share the machine); {threads} threads per case; release build, \
         one process per case, set-up untimed; peak RSS is the process's VmHWM. \
         Million-vertex meshes are midpoint subdivisions of corpus meshes \
         (the scaling cases add radial noise of ±{} mean edge lengths, seed {:#x}).",
        meshes::NOISE_AMPLITUDE,
        meshes::NOISE_SEED
    );
    let text = record::rewrite(old.as_deref(), &preamble, &rows, &order);
    empiquency::io::atomic::write_atomic(&path, |w| std::io::Write::write_all(w, text.as_bytes()))
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn medians_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn log_slopes_recover_power_laws() {
        let cube: Vec<(f64, f64)> = [1e3, 1e4, 1e5]
            .iter()
            .map(|&v| (v, 2.0 * v * v * v))
            .collect();
        assert!((log_slope(&cube) - 3.0).abs() < 1e-12);
        // V log V from 134k to 2.1M grows a little faster than V.
        let vlogv: Vec<(f64, f64)> = [134e3, 537e3, 2.1e6]
            .iter()
            .map(|&v| (v, v * f64::ln(v)))
            .collect();
        let e = log_slope(&vlogv);
        assert!(e > 1.0 && e < 1.1, "{e}");
    }

    #[test]
    fn a_case_without_a_target_is_a_measurement_never_a_pass() {
        let all = cases::all();
        let case = all
            .iter()
            .find(|c| c.id == "preset-paper-nefertiti")
            .unwrap();
        let m = measure_from(case, json!({"seconds": [40.0], "peak_rss_bytes": 1u64}));
        assert_eq!(m.verdict, Verdict::Measured);
        assert_eq!(verdict_cell(&m.verdict), "measured");
        let m = measure_from(case, json!({"seconds": [1.0], "misses": ["x"]}));
        assert!(matches!(m.verdict, Verdict::Miss(_)));
    }

    #[test]
    fn a_case_over_its_time_or_memory_target_is_a_miss() {
        let all = cases::all();
        let case = all.iter().find(|c| c.id == "param-1m").unwrap();
        let mut m = measure_from(
            case,
            json!({"seconds": [1.0], "peak_rss_bytes": 1_000_000u64}),
        );
        assert_eq!(m.verdict, Verdict::Pass);
        m = measure_from(
            case,
            json!({"seconds": [20.0, 30.0, 16.0], "peak_rss_bytes": 4_000_000_000u64}),
        );
        let Verdict::Miss(why) = &m.verdict else {
            panic!("{:?}", m.verdict)
        };
        assert_eq!(why.len(), 2, "{why:?}");
        m = measure_from(case, json!({"skipped": "SKIPPED (not implemented): x"}));
        assert!(matches!(m.verdict, Verdict::Skipped(_)));
        m = measure_from(
            case,
            json!({"seconds": [1.0], "peak_rss_bytes": 1u64, "misses": ["3 flipped triangles"]}),
        );
        assert!(matches!(m.verdict, Verdict::Miss(_)));
    }

    #[test]
    fn scaling_points_are_read_back_from_passed_rows() {
        let mut cells: Vec<String> = record::COLUMNS.iter().map(|_| "-".to_owned()).collect();
        cells[0] = "`scale-sift-537k`".into();
        cells[7] = "PASS".into();
        cells[8] = "537374 V, 38.086 s/sift, setup 4.59 s, 2 sifts".into();
        let line = record::row(&cells);
        assert_eq!(recorded_point(&line), Some((537374.0, 38.086)));
        cells[7] = "MISS (x)".into();
        assert_eq!(recorded_point(&record::row(&cells)), None);
    }

    fn measure_from(case: &Case, result: Value) -> Measured<'_> {
        let mut m = Measured {
            case,
            verdict: Verdict::Error(String::new()),
            seconds: Vec::new(),
            peak_bytes: None,
            threads: None,
            figures: serde_json::Map::new(),
            details: Vec::new(),
        };
        absorb(&mut m, &result);
        m
    }
}
