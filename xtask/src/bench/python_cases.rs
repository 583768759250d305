//! Cases of the Python package: its overhead against the command line and
//! its zero-copy views, each run as a Python process, as a user runs it.
//!
//! The interpreter is `EMPIQ_PYTHON`, or the virtual environment `.ci/run`
//! makes (`target/python-venv`), in which `import empiquency` must work
//! (`pip install ./python`).

use std::path::PathBuf;

use anyhow::{Context, Result, bail, ensure};
use empiquency::emq;
use serde_json::Value;

use super::cases::Sample;
use super::cli_cases::{run_empiq, run_program, same_arrays, scratch};

/// The interpreter that has the package.
fn python() -> Result<PathBuf> {
    let path = match std::env::var_os("EMPIQ_PYTHON") {
        Some(p) => PathBuf::from(p),
        None => empiq_corpus::workspace_root().join("target/python-venv/bin/python"),
    };
    ensure!(
        path.exists(),
        "no Python with the package at {}: set EMPIQ_PYTHON, or make the venv (python3 -m venv \
         target/python-venv; target/python-venv/bin/pip install ./python)",
        path.display()
    );
    Ok(path)
}

/// What a user runs in Python for `empiq decompose MESH -o OUT`.
const DECOMPOSE_SCRIPT: &str = "import sys, empiquency as emq\n\
     V, F = emq.load_mesh(sys.argv[1])\n\
     emq.decompose(V, F).save(sys.argv[2])\n";

/// Lion decomposed with default options by `empiq decompose` and by the same
/// job in a Python process, alternately; the Python run's time is the sample,
/// the target is ≤ 5% over the command line's median, and both must write the
/// same IMFs.
pub fn python_overhead_lion(runs: usize) -> Result<Sample> {
    let python = python()?;
    let mesh = empiq_corpus::shared_data_dir().join(super::cases::LION);
    let mesh = mesh.display().to_string();
    let dir = scratch("python-overhead")?;
    let result = (|| {
        let mut cli = Vec::new();
        let mut py = Vec::new();
        let mut peak = 0;
        for _ in 0..runs.max(1) {
            cli.push(run_empiq(&dir, &["decompose", &mesh, "-o", "cli.emq", "--quiet"])?.seconds);
            let run = run_program(
                &python,
                "python",
                &dir,
                &["-c", DECOMPOSE_SCRIPT, &mesh, "py.emq"],
            )?;
            peak = peak.max(run.peak_bytes);
            py.push(run.seconds);
        }
        let a = emq::read_emq(dir.join("cli.emq"))?;
        let b = emq::read_emq(dir.join("py.emq"))?;
        let same = same_arrays(&a, &b);
        let median = |x: &[f64]| super::median(x).unwrap_or(f64::NAN);
        let (c, p) = (median(&cli), median(&py));
        let overhead = p / c - 1.0;
        let mut s = Sample {
            seconds: py,
            process_peak_bytes: Some(peak),
            ..Sample::default()
        };
        let k = b.channels[0].imf_count();
        s.figure("imfs", k, format!("{k} IMFs"));
        s.figure("cli_seconds", c, format!("empiq {c:.3} s"));
        s.figure("python_seconds", p, format!("Python {p:.3} s"));
        s.figure(
            "overhead",
            overhead,
            format!("overhead {:+.1}%", 100.0 * overhead),
        );
        s.figure(
            "same_imfs",
            same,
            if same {
                "the same IMFs, bit for bit"
            } else {
                "OTHER IMFs than the CLI's"
            },
        );
        if !same {
            s.misses
                .push("the Python run wrote other IMFs than empiq".to_owned());
        }
        if overhead > 0.05 {
            s.misses.push(format!(
                "Python took {:.1}% longer than empiq (> 5%)",
                100.0 * overhead
            ));
        }
        Ok(s)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// Reads the 12-IMF `.emq` of the emq cases and takes `d.imfs`: the view must
/// be the result's own memory (its base is the result, and the resident set
/// grows by under a tenth of the IMFs' bytes when the whole view is read).
/// numpy is imported first, so that its own import is not counted.
const ZERO_COPY_SCRIPT: &str = "import json, sys, numpy, empiquency as emq\n\
     def rss():\n    \
         for line in open('/proc/self/status'):\n        \
             if line.startswith('VmRSS:'):\n            \
                 return int(line.split()[1]) * 1024\n\
     d = emq.load(sys.argv[1])\n\
     before = rss()\n\
     imfs = d.imfs\n\
     viewed = rss()\n\
     total = float(imfs.sum())\n\
     after = rss()\n\
     print(json.dumps({'shape': list(imfs.shape), 'base_is_result': imfs.base is d, \
     'view': viewed - before, 'growth': after - before, 'finite': bool(total == total)}))\n";

/// `d.imfs` of a 1.59M-vertex, 12-IMF file: no second copy of the IMFs.
pub fn python_zero_copy(runs: usize) -> Result<Sample> {
    let python = python()?;
    let file = super::cases::emq_file()?;
    let (k, v) = (file.channels[0].imf_count(), file.vertex_count());
    let imf_bytes = (k * v * 8) as u64;
    let dir = scratch("python-zero-copy")?;
    let result = (|| {
        let path = dir.join("big.emq");
        emq::write_emq(&path, &file)?;
        drop(file);
        let path = path.display().to_string();
        let mut s = Sample::default();
        let mut last: Option<Value> = None;
        let mut peak = 0;
        for _ in 0..runs.max(1) {
            let run = run_program(&python, "python", &dir, &["-c", ZERO_COPY_SCRIPT, &path])?;
            s.seconds.push(run.seconds);
            peak = peak.max(run.peak_bytes);
            last = Some(serde_json::from_str(run.stdout.trim()).context("the script's JSON")?);
        }
        s.process_peak_bytes = Some(peak);
        let Some(out) = last else { bail!("no run") };
        let shape = out["shape"].clone();
        let base = out["base_is_result"].as_bool() == Some(true);
        let growth = out["growth"].as_i64().unwrap_or(i64::MAX);
        let view = out["view"].as_i64().unwrap_or(i64::MAX);
        s.figure("vertices", v, format!("{v} V"));
        s.figure(
            "imfs",
            k,
            format!("{k} IMFs ({:.0} MB)", imf_bytes as f64 / 1e6),
        );
        s.figure(
            "rss_growth_bytes",
            growth,
            format!(
                "resident set +{:.1} MB taking d.imfs, +{:.1} MB after reading all of it",
                view as f64 / 1e6,
                growth as f64 / 1e6
            ),
        );
        s.figure("base_is_result", base, format!("d.imfs.base is d: {base}"));
        s.figure(
            "peak_over_imfs",
            peak as f64 / imf_bytes as f64,
            format!(
                "peak {:.2}× the IMFs' bytes",
                peak as f64 / imf_bytes as f64
            ),
        );
        if shape != serde_json::json!([k, v]) {
            s.misses
                .push(format!("d.imfs has shape {shape}, not [{k}, {v}]"));
        }
        if !base {
            s.misses
                .push("d.imfs is not a view of the result".to_owned());
        }
        if growth as f64 > 0.1 * imf_bytes as f64 {
            s.misses.push(format!(
                "reading d.imfs grew the resident set by {:.0} MB (a copy?)",
                growth as f64 / 1e6
            ));
        }
        Ok(s)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}
