//! The benchmark cases, each with its target (or none: a measurement).
//!
//! A case runs in its own child process (see [`super`]): it does its set-up
//! untimed, then times `runs` repetitions of its work, and
//! reports the seconds of each run, figures such as flips or sifts, and any
//! non-time target it missed. Peak memory (`VmHWM`) is read by the child at
//! the end, so it covers set-up and work, the honest process-wide figure.

use std::hint::black_box;
use std::time::Instant;

use anyhow::{Context, Result, bail, ensure};
use empiquency::emd::envelope::{
    BACKGROUND, Biharmonic, BiharmonicCg, BiharmonicOperator, CoarseBiharmonic, CoarseDomain,
    IterativeOperator, relative_l2_difference,
};
use empiquency::emd::{
    BiharmonicSolver, Decomposition, EmdOptions, Envelope, EnvelopeKind, ExtremaCount,
    ImfDiagnostics, ImfStop, Signal, StopReason, StopRule, decompose, find_extrema,
};
use empiquency::emq::{self, EmqFile, Provenance};
use empiquency::mesh::{SphereMesh, SpherePositions, Vec3};
use empiquency::render::{Colouring, Panel, RenderOptions, render_panel};
use empiquency::sphere::{
    Method, ParamOptions, ParamReport, SphericalParametrization, parametrize,
};
use serde_json::{Map, Value, json};

use super::meshes::{corpus_soup, subdivided, validated, with_noise};

const GB: u64 = 1_000_000_000;

pub(super) const IGEA: &str = "genus0/common-3d-test-models/igea_triangles.ply";
pub(super) const LION: &str = "genus0/spherical-conformal-map/lion.obj";
const BRAIN: &str = "genus0/spherical-conformal-map/brain.obj";
const DAVID: &str = "genus0/spherical-conformal-map/david.obj";
pub(super) const TURBINE: &str = "genus0/vtk-data/turbineblade.ply";
/// The stand-in for the paper's Mozart bust (25k vertices): the nearest detailed
/// bust of the corpus, Nefertiti at 35k vertices.
pub(super) const PAPER_STAND_IN: &str = "genus0/odedstein-meshes/nefertiti-lowres.obj";

/// A benchmark: what it measures and what is asked of it.
pub struct Case {
    /// Unique name; `--filter` matches a substring of it.
    pub id: &'static str,
    /// What is measured.
    pub what: &'static str,
    /// Largest median time allowed, if a target sets one.
    pub target_seconds: Option<f64>,
    /// Largest peak memory allowed, in bytes.
    pub target_peak_bytes: Option<u64>,
    /// Targets other than time and memory, as text (checked by the case).
    pub target_note: &'static str,
    /// Timed repetitions by default.
    pub runs: usize,
    /// Address-space limit of the child process, so a runaway case fails
    /// instead of exhausting the shared machine.
    pub memory_cap_bytes: u64,
    /// Wall-clock limit of the child process; a case stopped there misses its target.
    pub time_limit_seconds: u64,
    /// The work.
    pub run: fn(usize) -> Result<Sample>,
}

/// What a case measured.
#[derive(Default)]
pub struct Sample {
    /// Seconds of each timed run.
    pub seconds: Vec<f64>,
    /// Figures for the report, in order (name, value, human form).
    pub figures: Vec<(String, Value, String)>,
    /// Targets other than time and memory that were missed.
    pub misses: Vec<String>,
    /// Why the case could not run, if it could not (the step is not implemented).
    pub skipped: Option<String>,
    /// The peak memory of the process the case measured, when that is not the
    /// case's own (the `empiq` runs of [`super::cli_cases`]).
    pub process_peak_bytes: Option<u64>,
}

impl Sample {
    pub(super) fn figure(&mut self, name: &str, value: impl Into<Value>, human: impl Into<String>) {
        self.figures
            .push((name.to_owned(), value.into(), human.into()));
    }

    /// The figures as a JSON object.
    pub fn figures_json(&self) -> Map<String, Value> {
        self.figures
            .iter()
            .map(|(k, v, _)| (k.clone(), v.clone()))
            .collect()
    }
}

/// Every case, in report order.
pub fn all() -> Vec<Case> {
    let case = |id, what, target_seconds, target_peak_bytes, target_note, runs, run| Case {
        id,
        what,
        target_seconds,
        target_peak_bytes,
        target_note,
        runs,
        memory_cap_bytes: 8 * GB,
        time_limit_seconds: 300,
        run,
    };
    vec![
        case(
            "io-load-igea",
            "read + validate igea_triangles.ply (134,345 V, binary PLY)",
            Some(0.1),
            None,
            "",
            10,
            io_load_igea,
        ),
        case(
            "io-load-lion",
            "read + validate lion.obj (50,002 V, 4.5 MB OBJ)",
            Some(0.15),
            None,
            "",
            10,
            io_load_lion,
        ),
        case(
            "param-david",
            "read + validate + conformal map, david (10,671 V)",
            Some(0.8),
            None,
            "0 flips, mean angle ≤ 0.91°",
            5,
            param_david,
        ),
        case(
            "param-brain",
            "read + validate + conformal map, brain (48,487 V)",
            Some(0.8),
            None,
            "0 flips, mean angle ≤ 1.26°",
            5,
            param_brain,
        ),
        case(
            "param-lion",
            "read + validate + conformal map, lion (50,002 V)",
            Some(0.8),
            None,
            "0 flips, mean angle ≤ 1.30°",
            5,
            param_lion,
        ),
        case(
            "param-igea",
            "read + validate + conformal map, igea (134,345 V)",
            Some(2.0),
            None,
            "0 flips",
            3,
            param_igea,
        ),
        Case {
            memory_cap_bytes: 10 * GB,
            ..case(
                "param-1m",
                "conformal map of turbineblade midpoint-subdivided twice (≈1.59M V)",
                Some(15.0),
                Some(3 * GB),
                "0 flips",
                1,
                param_1m,
            )
        },
        case(
            "kriging-crosscheck-david",
            "the Kriging engine: david radius, kriging-linear, fixed:10, max-imfs 11, imf-stop extrema, on the default (conformal) sphere from param",
            Some(0.37),
            None,
            "11 IMFs, or fewer with a residual of one maximum and one minimum",
            3,
            kriging_crosscheck_david,
        ),
        case(
            "surface-fertility",
            "`empiq decompose` with default options on fertility (4,494 V, genus 4: the surface domain), beside decimated-max (5,272 V, genus 0) with --domain surface: time per vertex",
            None,
            None,
            "",
            5,
            super::cli_cases::cli_surface_fertility,
        ),
        Case {
            time_limit_seconds: 600,
            ..case(
                "preset-paper-nefertiti",
                "`empiq decompose --preset paper` on nefertiti-lowres (35,002 V), the Mozart stand-in: relaxation + Kriging sifting + write",
                None,
                None,
                "",
                1,
                super::cli_cases::cli_preset_paper,
            )
        },
        Case {
            time_limit_seconds: 1500,
            ..case(
                "ceemdan-lion",
                "CEEMDAN on lion's radius (50,002 V), 50 trials, noise 0.1, default envelope: the noise's decompositions, then every stage's local means; with the cost the setup and noise reuse save",
                Some(60.0),
                Some(2 * GB),
                "",
                1,
                ceemdan_lion,
            )
        },
        case(
            "decompose-default-lion",
            "decompose lion radius with the default options, sphere from param",
            Some(10.0),
            Some(GB),
            "",
            2,
            decompose_default_lion,
        ),
        case(
            "emq-write",
            ".emq atomic write, turbineblade ×2 (≈1.59M V), 12 IMFs",
            None,
            None,
            "near disk speed: ≤ 2 × a raw atomic write of the same bytes",
            3,
            emq_write,
        ),
        case(
            "export-glb-1.6m",
            "`.glb` export (residual, normals, colours, 12 morph targets, attributes) of the 12-IMF turbineblade ×2 file (≈1.59M V): build the glTF mesh and write it atomically",
            None,
            None,
            "≤ 2 × a raw atomic write of the same bytes",
            3,
            export_glb,
        ),
        case(
            "emq-read",
            ".emq read + validate, turbineblade ×2 (≈1.59M V), 12 IMFs",
            None,
            None,
            "near disk speed: ≤ 2 × fs::read of the same file",
            5,
            emq_read,
        ),
        case(
            "python-overhead-lion",
            "lion (50,002 V) decomposed with default options in a Python process (load_mesh, decompose, save) against `empiq decompose`, alternately",
            None,
            None,
            "≤ 5% over empiq's median; the same IMFs",
            3,
            super::python_cases::python_overhead_lion,
        ),
        case(
            "python-zero-copy-1.6m",
            "`emq.load` of the 12-IMF turbineblade ×2 `.emq` (≈1.59M V), then all of `d.imfs` read, in a Python process",
            None,
            None,
            "d.imfs is a view of the result: resident set grows < 10% of the IMFs' bytes",
            1,
            super::python_cases::python_zero_copy,
        ),
        case(
            "view-lion-size",
            "`empiq view` of lion (50,002 V): the HTML page's size",
            None,
            None,
            "page ≤ 6 MB, holding the file's IMF count",
            3,
            super::viewer_cases::view_lion_size,
        ),
        Case {
            // Chromium reserves terabytes of address space (V8's sandbox and
            // cages), so the cap is only the user address space's size.
            memory_cap_bytes: 1 << 46,
            ..case(
                "view-lion-first-frame",
                "lion's `empiq view` page (50,002 V) in headless Chromium with software GL: seconds from navigation to the first frame",
                Some(3.0),
                None,
                "no console error, holding the file's IMF count",
                3,
                super::viewer_cases::view_lion_first_frame,
            )
        },
        case(
            "render-lion",
            "render a 1024×1024 IMF panel of lion (50,002 V)",
            Some(0.3),
            None,
            "",
            5,
            render_lion,
        ),
        Case {
            memory_cap_bytes: 12 * GB,
            time_limit_seconds: 900,
            ..case(
                "scale-537k",
                "`empiq decompose` default options, igea ×1 subdivided + noise (≈537k V): load, validate, param, sift, write",
                Some(15.0),
                Some(3 * GB / 2),
                "",
                1,
                super::cli_cases::cli_scale_537k,
            )
        },
        Case {
            memory_cap_bytes: 12 * GB,
            time_limit_seconds: 900,
            ..case(
                "scale-1m",
                "`empiq decompose` default options, turbineblade ×2 subdivided + noise (≈1.59M V): load, validate, param, sift, write",
                Some(40.0),
                Some(3 * GB),
                "≤ 0.5 s per sift",
                1,
                super::cli_cases::cli_scale_1m,
            )
        },
        Case {
            memory_cap_bytes: 12 * GB,
            time_limit_seconds: 900,
            ..case(
                "band-600k",
                "`empiq decompose --signal values:` default options, the unit level-8 icosphere (655,362 V) carrying 1 + 0.02·Y60^20 + 0.2·Y7^3; then with --max-memory 2G",
                Some(8.0),
                Some(2 * GB),
                "IMF 1 against the fine band: corr ≥ 0.975; identical output under --max-memory 2G",
                1,
                super::cli_cases::cli_band_600k,
            )
        },
        case(
            "scale-sift-134k",
            "time per sift, igea + noise (134,345 V), coarse biharmonic (the default beyond the direct solver), 2 sifts of IMF 1",
            None,
            None,
            "",
            1,
            scale_sift_134k,
        ),
        case(
            "scale-sift-537k",
            "time per sift, igea ×1 subdivided + noise (≈537k V), coarse biharmonic, 2 sifts of IMF 1",
            None,
            None,
            "",
            1,
            scale_sift_537k,
        ),
        Case {
            memory_cap_bytes: 10 * GB,
            ..case(
                "scale-sift-2.1m",
                "time per sift, igea ×2 subdivided + noise (≈2.15M V), coarse biharmonic, 2 sifts of IMF 1",
                None,
                None,
                "",
                1,
                scale_sift_2m,
            )
        },
        Case {
            memory_cap_bytes: 10 * GB,
            ..case(
                "scale-sift-turbine-1.6m",
                "time per sift, turbineblade ×2 subdivided + noise (≈1.59M V, the mesh of scale-1m), coarse biharmonic, 3 sifts of IMF 1",
                None,
                None,
                "",
                1,
                scale_sift_turbine,
            )
        },
        case(
            "scale-iterative-sift-134k",
            "time per sift, igea + noise (134,345 V), iterative biharmonic (exact), 2 sifts of IMF 1",
            None,
            None,
            "no target: the exact solver's record",
            1,
            scale_iterative_sift_134k,
        ),
        Case {
            memory_cap_bytes: 10 * GB,
            time_limit_seconds: 600,
            ..case(
                "scale-iterative-sift-537k",
                "time per sift, igea ×1 subdivided + noise (≈537k V), iterative biharmonic (exact), 2 sifts of IMF 1",
                None,
                None,
                "no target: the exact solver's record",
                1,
                scale_iterative_sift_537k,
            )
        },
        Case {
            memory_cap_bytes: 12 * GB,
            time_limit_seconds: 900,
            ..case(
                "scale-iterative-sift-2.1m",
                "time per sift, igea ×2 subdivided + noise (≈2.15M V), iterative biharmonic (exact), 2 sifts of IMF 1",
                None,
                None,
                "no target: the exact solver's record",
                1,
                scale_iterative_sift_2m,
            )
        },
        case(
            "scale-accuracy-134k",
            "iterative against direct biharmonic envelopes, igea + noise (134,345 V): upper and lower of sifts 1 and 2",
            None,
            None,
            "relative L2 difference ≤ 1e-6 per envelope",
            1,
            scale_accuracy_134k,
        ),
        case(
            "scale-accuracy-coarse-134k",
            "coarse (approximate by design) against direct biharmonic envelopes, igea + noise (134,345 V): upper and lower of sifts 1 and 2",
            None,
            None,
            "relative L2 difference ≤ 3e-2 per envelope (the documented bound)",
            1,
            scale_accuracy_coarse_134k,
        ),
        Case {
            memory_cap_bytes: 10 * GB,
            time_limit_seconds: 900,
            ..case(
                "scale-accuracy-coarse-537k",
                "coarse against iterative (exact) biharmonic envelopes, igea ×1 subdivided + noise (≈537k V): upper and lower of sifts 1 and 2",
                None,
                None,
                "relative L2 difference ≤ 3e-2 per envelope (the documented bound)",
                1,
                scale_accuracy_coarse_537k,
            )
        },
        Case {
            memory_cap_bytes: 12 * GB,
            time_limit_seconds: 1200,
            ..case(
                "scale-accuracy-coarse-1.6m",
                "coarse against iterative (exact) biharmonic envelopes, turbineblade ×2 subdivided + noise (≈1.59M V): upper and lower of sift 1",
                None,
                None,
                "relative L2 difference ≤ 3e-2 per envelope (the documented bound)",
                1,
                scale_accuracy_coarse_1m,
            )
        },
    ]
}

/// Times `runs` calls of `work`, returning each run's seconds and the last output.
fn timed<T>(runs: usize, mut work: impl FnMut() -> Result<T>) -> Result<(Vec<f64>, T)> {
    ensure!(runs >= 1, "at least one run");
    let mut seconds = Vec::with_capacity(runs);
    let mut last = None;
    for _ in 0..runs {
        let start = Instant::now();
        let out = black_box(work()?);
        seconds.push(start.elapsed().as_secs_f64());
        last = Some(out);
    }
    Ok((seconds, last.expect("runs >= 1")))
}

fn load_validated(relative: &str) -> Result<SphereMesh> {
    validated(corpus_soup(relative)?)
}

fn io_load(relative: &str, runs: usize) -> Result<Sample> {
    let (seconds, mesh) = timed(runs, || load_validated(relative))?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    s.figure(
        "vertices",
        mesh.vertex_count(),
        format!("{} V", mesh.vertex_count()),
    );
    Ok(s)
}

fn io_load_igea(runs: usize) -> Result<Sample> {
    io_load(IGEA, runs)
}

fn io_load_lion(runs: usize) -> Result<Sample> {
    io_load(LION, runs)
}

/// Records the map's quality; flips and (optionally) mean angle distortion are targets.
fn param_figures(s: &mut Sample, map: &SphericalParametrization, max_mean_angle: Option<f64>) {
    let q = &map.report.quality;
    s.figure(
        "flips",
        q.flipped_triangles,
        format!("{} flips", q.flipped_triangles),
    );
    s.figure(
        "mean_angle_distortion_deg",
        q.mean_angle_distortion_deg,
        format!("mean angle {:.2}°", q.mean_angle_distortion_deg),
    );
    s.figure("method", map.report.method.name(), map.report.method.name());
    if q.flipped_triangles > 0 {
        s.misses
            .push(format!("{} flipped triangles", q.flipped_triangles));
    }
    if let Some(limit) = max_mean_angle
        && q.mean_angle_distortion_deg > limit
    {
        s.misses.push(format!(
            "mean angle distortion {:.2}° > {limit}°",
            q.mean_angle_distortion_deg
        ));
    }
}

fn param_file(relative: &str, runs: usize, max_mean_angle: Option<f64>) -> Result<Sample> {
    let (seconds, map) = timed(runs, || {
        let mesh = load_validated(relative)?;
        Ok(parametrize(&mesh, &ParamOptions::default())?)
    })?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    param_figures(&mut s, &map, max_mean_angle);
    Ok(s)
}

fn param_david(runs: usize) -> Result<Sample> {
    param_file(DAVID, runs, Some(0.91))
}

fn param_brain(runs: usize) -> Result<Sample> {
    param_file(BRAIN, runs, Some(1.26))
}

fn param_lion(runs: usize) -> Result<Sample> {
    param_file(LION, runs, Some(1.30))
}

fn param_igea(runs: usize) -> Result<Sample> {
    param_file(IGEA, runs, None)
}

fn param_1m(runs: usize) -> Result<Sample> {
    let mesh = validated(subdivided(corpus_soup(TURBINE)?, 2))?;
    let (seconds, map) = timed(runs, || Ok(parametrize(&mesh, &ParamOptions::default())?))?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    s.figure(
        "vertices",
        mesh.vertex_count(),
        format!("{} V", mesh.vertex_count()),
    );
    param_figures(&mut s, &map, None);
    Ok(s)
}

/// The mesh, its default sphere and its radius signal: the set-up of the decomposition cases.
fn decomposition_input(mesh: SphereMesh) -> Result<(SphereMesh, SpherePositions, Vec<f64>)> {
    let sphere = parametrize(&mesh, &ParamOptions::default())?.positions;
    let mut signal = Signal::radius(&mesh, None)?;
    let x = signal.channels.swap_remove(0).values;
    Ok((mesh, sphere, x))
}

fn decomposition_figures(s: &mut Sample, d: &empiquency::emd::Decomposition) {
    let sifts: u64 = d.diagnostics.iter().map(|g| u64::from(g.sifts)).sum();
    s.figure("imfs", d.imf_count(), format!("{} IMFs", d.imf_count()));
    s.figure("sifts", sifts, format!("{sifts} sifts"));
    let relative = d.reconstruction_error / d.signal_max_abs.max(f64::MIN_POSITIVE);
    if relative > 1e-12 {
        s.misses
            .push(format!("reconstruction error {relative:.2e} × max|x|"));
    }
}

fn kriging_crosscheck_david(runs: usize) -> Result<Sample> {
    let (mesh, sphere, x) = decomposition_input(load_validated(DAVID)?)?;
    let options = EmdOptions {
        envelope: EnvelopeKind::KrigingLinear.into(),
        stop: StopRule::Fixed(10),
        max_imfs: 11,
        imf_stop: ImfStop::Extrema,
        ..EmdOptions::default()
    };
    let (seconds, d) = timed(runs, || {
        Ok(decompose(&mesh, &sphere, &x, &options, &mut |_| {})?)
    })?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    decomposition_figures(&mut s, &d);
    // The extraction ends at the cap of 11, or earlier only where the rule says so:
    // a residual with no extrema but its global maximum and minimum.
    let left = find_extrema(&mesh, &d.residual)?;
    let (maxima, minima) = (left.maxima.len(), left.minima.len());
    s.figure(
        "residual_extrema",
        maxima + minima,
        format!("residual {maxima} max / {minima} min"),
    );
    if d.imf_count() != 11 && !ImfStop::Extrema.too_few_extrema(maxima, minima) {
        s.misses.push(format!(
            "{} IMFs, expected 11 or an exhausted residual, which has {maxima} maxima and {minima} minima",
            d.imf_count()
        ));
    }
    Ok(s)
}

fn decompose_default_lion(runs: usize) -> Result<Sample> {
    let (mesh, sphere, x) = decomposition_input(load_validated(LION)?)?;
    let options = EmdOptions::default();
    let (seconds, d) = timed(runs, || {
        Ok(decompose(&mesh, &sphere, &x, &options, &mut |_| {})?)
    })?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    s.figure(
        "envelope",
        d.options.envelope.kind().name(),
        d.options.envelope.kind().name(),
    );
    decomposition_figures(&mut s, &d);
    Ok(s)
}

/// CEEMDAN on lion: the run, where its time goes (the noise's own
/// decompositions, then each stage's local means), and what a naïve ensemble
/// would cost that rebuilt the decomposer for every trial and decomposed the
/// noise again at every stage: trials × (stages + 1) setups more, and the noise
/// phase once per stage instead of once.
fn ceemdan_lion(runs: usize) -> Result<Sample> {
    let (mesh, sphere, x) = decomposition_input(load_validated(LION)?)?;
    let trials = 50;
    let options = EmdOptions {
        ensemble: Some("ceemdan:50:0.1".parse()?),
        ..EmdOptions::default()
    };
    let mut stage_ends: Vec<(usize, f64)> = Vec::new();
    let (seconds, d) = timed(runs, || {
        stage_ends.clear();
        Ok(decompose(&mesh, &sphere, &x, &options, &mut |p| {
            if p.trials_done == trials {
                stage_ends.push((p.imf, p.elapsed));
            }
        })?)
    })?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    decomposition_figures(&mut s, &d);
    let spread = d
        .ensemble
        .as_ref()
        .map(|e| e.spread.clone())
        .unwrap_or_default();
    ensure!(spread.len() == d.imf_count(), "a spread per IMF");
    let noise_phase = stage_ends.first().map_or(0.0, |&(_, t)| t);
    let stages = d.imf_count();
    let setup = d.timings.setup;
    let total = d.timings.total;
    let naive = total
        + setup * (trials * (stages as u32 + 1)) as f64
        + noise_phase * stages.saturating_sub(1) as f64;
    s.figure("trials", trials, format!("{trials} trials"));
    s.figure(
        "phases",
        json!({"noise": noise_phase, "stages": total - noise_phase, "setup": setup}),
        format!(
            "noise decompositions {noise_phase:.1} s, {stages} stages {:.1} s, setup {setup:.2} s",
            total - noise_phase
        ),
    );
    s.figure(
        "naive_seconds",
        naive,
        format!(
            "naïve ensemble ≈{naive:.0} s ({:.1}× the reuse)",
            naive / total.max(1e-9)
        ),
    );
    Ok(s)
}

/// IMFs in the `.emq` benchmark file.
const EMQ_IMFS: usize = 12;

/// A 12-IMF radius `.emq` of turbineblade ×2 (≈1.59M vertices). The sphere is
/// the central projection (evaluated, not parametrised: this measures IO) and
/// the IMFs are fixed-seed random values; the layout does not care.
pub(super) fn emq_file() -> Result<EmqFile> {
    let mesh = validated(subdivided(corpus_soup(TURBINE)?, 2))?;
    let signal = Signal::radius(&mesh, None)?;
    let directions = match &signal.geometry {
        empiquency::emd::SignalGeometry::Radial { directions, .. } => directions.clone(),
        _ => bail!("the radius signal has directions"),
    };
    let quality = empiquency::sphere::evaluate(&mesh, &directions)?;
    let map = SphericalParametrization {
        positions: SpherePositions::new(directions)?,
        report: ParamReport {
            requested: Method::External,
            method: Method::External,
            iterations: 0,
            seconds: 0.0,
            quality,
            diagnostics: Default::default(),
        },
    };
    let v = mesh.vertex_count();
    let mut rng = empiquency::mesh::shapes::SplitMix64::new(super::meshes::NOISE_SEED);
    let imfs: Vec<f64> = (0..EMQ_IMFS * v).map(|_| rng.next_f64() - 0.5).collect();
    let x = &signal.channels[0].values;
    let mut residual = x.clone();
    for k in 0..EMQ_IMFS {
        for (r, c) in residual.iter_mut().zip(&imfs[k * v..(k + 1) * v]) {
            *r -= c;
        }
    }
    let count = ExtremaCount {
        maxima: 1000,
        minima: 1000,
    };
    let diagnostics = ImfDiagnostics {
        sifts: 2,
        stop: StopReason::FixedCount,
        first_sift: count,
        last_sift: count,
        imf_extrema: count,
        rms: 0.29,
        energy: 0.083 * v as f64,
        regularised: false,
        max_nugget: 0.0,
        max_interpolation_error: 0.0,
    };
    let options = EmdOptions::default();
    let decomposition = Decomposition {
        vertex_count: v,
        imfs,
        residual,
        diagnostics: vec![diagnostics; EMQ_IMFS],
        orthogonality_index: 0.0,
        reconstruction_error: 0.0,
        signal_max_abs: x.iter().fold(0.0, |m: f64, a| m.max(a.abs())),
        options: options.clone(),
        timings: Default::default(),
        fallback: None,
        ensemble: None,
    };
    let provenance = Provenance {
        tool_version: "xtask bench".to_owned(),
        input_file: Some(TURBINE.to_owned()),
        created: emq::rfc3339_utc(0),
    };
    Ok(EmqFile::from_parts(
        &mesh,
        Some(&map),
        &signal,
        &[decomposition],
        &options,
        provenance,
    )?)
}

/// Where the benchmark writes its `.emq` (on the disk of the workspace, not a tmpfs).
fn emq_path() -> Result<std::path::PathBuf> {
    let dir = empiq_corpus::workspace_root().join("target").join("tmp");
    std::fs::create_dir_all(&dir)?;
    Ok(dir.join(format!("xtask-bench-{}.emq", std::process::id())))
}

/// Records size and throughput, and misses "near disk speed" when the `.emq`
/// operation takes over twice the raw file operation on the same bytes.
fn emq_figures(s: &mut Sample, v: usize, size: usize, raw: &[f64], what: &str) {
    let (Some(ours), Some(raw)) = (super::median(&s.seconds), super::median(raw)) else {
        return;
    };
    let mb = size as f64 / 1e6;
    s.figure("vertices", v, format!("{v} V, {EMQ_IMFS} IMFs"));
    s.figure("megabytes", mb, format!("{mb:.0} MB"));
    s.figure(
        "megabytes_per_second",
        mb / ours,
        format!("{:.0} MB/s", mb / ours),
    );
    s.figure(
        "raw_seconds",
        raw,
        format!("raw {what} {:.3} s ({:.0} MB/s)", raw, mb / raw),
    );
    if ours > 2.0 * raw {
        s.misses
            .push(format!("{ours:.3} s > 2 × raw {what} {raw:.3} s"));
    }
}

/// Times `write` (which must leave exactly `bytes` at `path`) against a raw
/// atomic write of `bytes`, `runs` times each, then removes the file:
/// (raw seconds, `write` seconds).
fn against_raw_atomic_write(
    runs: usize,
    path: &std::path::Path,
    bytes: &[u8],
    what: &str,
    mut write: impl FnMut() -> Result<()>,
) -> Result<(Vec<f64>, Vec<f64>)> {
    let measured = (|| -> Result<_> {
        let (raw, ()) = timed(runs, || {
            empiquency::io::atomic::write_atomic(path, |w| std::io::Write::write_all(w, bytes))?;
            Ok(())
        })?;
        let (seconds, ()) = timed(runs, &mut write)?;
        Ok((raw, seconds, std::fs::read(path)?))
    })();
    let _ = std::fs::remove_file(path);
    let (raw, seconds, written) = measured?;
    ensure!(written == bytes, "{what} wrote other bytes than expected");
    Ok((raw, seconds))
}

fn emq_write(runs: usize) -> Result<Sample> {
    let file = emq_file()?;
    let path = emq_path()?;
    let bytes = emq::encode_emq(&file)?;
    let (raw, seconds) = against_raw_atomic_write(runs, &path, &bytes, "write_emq", || {
        Ok(emq::write_emq(&path, &file)?)
    })?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    emq_figures(
        &mut s,
        file.vertex_count(),
        bytes.len(),
        &raw,
        "atomic write",
    );
    Ok(s)
}

fn export_glb(runs: usize) -> Result<Sample> {
    use empiquency::io::gltf::{GltfForm, encode_glb, write_gltf};
    let file = emq_file()?;
    let path = emq_path()?.with_extension("glb");
    let (mesh, _) = empiquency::export::gltf_mesh(&file, false, None)?;
    let bytes = encode_glb(&mesh);
    drop(mesh);
    let (raw, seconds) = against_raw_atomic_write(runs, &path, &bytes, "the export", || {
        let (mesh, _) = empiquency::export::gltf_mesh(&file, false, None)?;
        Ok(write_gltf(&path, &mesh, GltfForm::Binary)?)
    })?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    s.figure(
        "morph_targets",
        file.channels[0].imf_count(),
        format!("{} morph targets", file.channels[0].imf_count()),
    );
    emq_figures(
        &mut s,
        file.vertex_count(),
        bytes.len(),
        &raw,
        "atomic write",
    );
    Ok(s)
}

fn emq_read(runs: usize) -> Result<Sample> {
    let file = emq_file()?;
    let path = emq_path()?;
    emq::write_emq(&path, &file)?;
    let measured = (|| -> Result<_> {
        let (raw, size) = timed(runs, || Ok(std::fs::read(&path)?.len()))?;
        let (seconds, back) = timed(runs, || Ok(emq::read_emq(&path)?))?;
        Ok((raw, size, seconds, back))
    })();
    let _ = std::fs::remove_file(&path);
    let (raw, size, seconds, back) = measured?;
    ensure!(
        back == file,
        "the file read back differs from the one written"
    );
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    emq_figures(&mut s, file.vertex_count(), size, &raw, "fs::read");
    Ok(s)
}

fn render_lion(runs: usize) -> Result<Sample> {
    let mesh = load_validated(LION)?;
    // An IMF-like field: a smooth oscillation over the shape, zero-mean.
    let (lo, hi) =
        empiquency::mesh::geometry::bounding_box(mesh.positions()).context("lion has vertices")?;
    let size = (hi - lo).norm();
    let field: Vec<f64> = mesh
        .positions()
        .iter()
        .map(|p| (9.0 * p.x / size).sin() * (7.0 * p.z / size).cos())
        .collect();
    let colouring = Colouring::diverging(&field, None)?;
    let panel = Panel::new(
        mesh.positions(),
        mesh.triangles(),
        colouring,
        "IMF 3 of lion",
    );
    let options = RenderOptions::default();
    let (seconds, image) = timed(runs, || Ok(render_panel(&panel, 1024, 1024, &options)?))?;
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    s.figure(
        "pixels",
        u64::from(image.width()) * u64::from(image.height()),
        format!(
            "{}×{} px, supersample {}",
            image.width(),
            image.height(),
            options.supersample
        ),
    );
    Ok(s)
}

/// Seconds per sift with `solver`, set-up excluded: two sifts of the first IMF
/// (`fixed:2`, one IMF), since the cost of a sift does not depend on the stopping
/// rule and the first IMF has the most extrema.
fn sift_rate(subdivisions: u32, solver: BiharmonicSolver) -> Result<Sample> {
    sift_rate_of(IGEA, subdivisions, 2, solver)
}

/// [`sift_rate`] on the corpus mesh `relative`, over `sifts` sifts of IMF 1; for the
/// coarse solver also the size of its background subset.
fn sift_rate_of(
    relative: &str,
    subdivisions: u32,
    sifts: u32,
    solver: BiharmonicSolver,
) -> Result<Sample> {
    let mesh = validated(with_noise(subdivided(corpus_soup(relative)?, subdivisions)))?;
    let (mesh, sphere, x) = decomposition_input(mesh)?;
    let background = (solver == BiharmonicSolver::Coarse).then(|| {
        CoarseDomain::new(
            &mesh,
            &sphere,
            empiq_emd::LaplacianKind::default(),
            BACKGROUND,
        )
        .background_len()
    });
    let options = EmdOptions {
        envelope: empiq_emd::BiharmonicOptions {
            solver,
            ..Default::default()
        }
        .into(),
        stop: StopRule::Fixed(sifts),
        max_imfs: 1,
        ..EmdOptions::default()
    };
    let (seconds, d) = timed(1, || {
        Ok(decompose(&mesh, &sphere, &x, &options, &mut |_| {})?)
    })?;
    let sifts: u64 = d.diagnostics.iter().map(|g| u64::from(g.sifts)).sum();
    if sifts == 0 {
        bail!("no sift was performed");
    }
    let per_sift = (d.timings.total - d.timings.setup) / sifts as f64;
    let v = mesh.vertex_count();
    let extrema = d
        .diagnostics
        .first()
        .map_or(0, |g| g.first_sift.maxima + g.first_sift.minima);
    let mut s = Sample {
        seconds,
        ..Sample::default()
    };
    s.figure("vertices", v, format!("{v} V"));
    s.figure(
        "seconds_per_sift",
        per_sift,
        format!("{per_sift:.3} s/sift"),
    );
    s.figure(
        "setup_seconds",
        d.timings.setup,
        format!("setup {:.2} s", d.timings.setup),
    );
    s.figure("sifts", sifts, format!("{sifts} sifts"));
    s.figure(
        "extrema_imf1",
        extrema,
        format!("{extrema} extrema at IMF 1"),
    );
    if let Some(b) = background {
        s.figure("background", b, format!("{b} background vertices"));
    }
    Ok(s)
}

fn scale_sift_turbine(_runs: usize) -> Result<Sample> {
    sift_rate_of(TURBINE, 2, 3, BiharmonicSolver::Coarse)
}

fn scale_sift_134k(_runs: usize) -> Result<Sample> {
    sift_rate(0, BiharmonicSolver::Coarse)
}

fn scale_sift_537k(_runs: usize) -> Result<Sample> {
    sift_rate(1, BiharmonicSolver::Coarse)
}

fn scale_sift_2m(_runs: usize) -> Result<Sample> {
    sift_rate(2, BiharmonicSolver::Coarse)
}

fn scale_iterative_sift_134k(_runs: usize) -> Result<Sample> {
    sift_rate(0, BiharmonicSolver::Iterative)
}

fn scale_iterative_sift_537k(_runs: usize) -> Result<Sample> {
    sift_rate(1, BiharmonicSolver::Iterative)
}

fn scale_iterative_sift_2m(_runs: usize) -> Result<Sample> {
    sift_rate(2, BiharmonicSolver::Iterative)
}

/// A fast engine's envelopes against the exact (direct) solution of the same
/// problem: upper and lower envelopes of the first sift of IMF 1, and of the second
/// sift (whose h is computed from the exact envelopes, so both see the same extrema;
/// the fast engines are warm-started as in a decomposition). `after_fit` reads
/// what the engine reports of a fit.
fn accuracy_against_direct<E: Envelope>(
    mesh: &SphereMesh,
    sphere: &[Vec3],
    x: &[f64],
    fast: [E; 2],
    after_fit: impl FnMut(&E),
) -> Result<Accuracy> {
    let exact_op = std::sync::Arc::new(BiharmonicOperator::new(
        sphere,
        mesh.triangles(),
        empiq_emd::LaplacianKind::default(),
        "sphere",
    )?);
    let exact = [0, 1].map(|_| Biharmonic::new(exact_op.clone(), 2));
    accuracy_against(mesh, x, exact, fast, 2, after_fit)
}

/// [`accuracy_against_direct`] with any exact engines, over `sifts` sifts.
fn accuracy_against<X: Envelope, E: Envelope>(
    mesh: &SphereMesh,
    x: &[f64],
    mut exact: [X; 2],
    mut fast: [E; 2],
    sifts: usize,
    mut after_fit: impl FnMut(&E),
) -> Result<Accuracy> {
    let n = mesh.vertex_count();
    let mut h = x.to_vec();
    let mut accuracy = Accuracy {
        vertices: n,
        ..Accuracy::default()
    };
    // Timed from here: both solvers' operators are set up.
    let start = Instant::now();
    for _sift in 0..sifts {
        let extrema = find_extrema(mesh, &h)?;
        let mut exact_envelopes = Vec::new();
        for (side, vertices) in [&extrema.maxima, &extrema.minima].into_iter().enumerate() {
            let values: Vec<f64> = vertices.iter().map(|&v| h[v as usize]).collect();
            let (mut e, mut f) = (vec![0.0; n], vec![0.0; n]);
            let t = Instant::now();
            exact[side].fit(vertices, &values, &mut e)?;
            accuracy.exact_seconds += t.elapsed().as_secs_f64();
            let t = Instant::now();
            fast[side].fit(vertices, &values, &mut f)?;
            accuracy.fast_seconds += t.elapsed().as_secs_f64();
            after_fit(&fast[side]);
            accuracy.relative_l2.push(relative_l2_difference(&f, &e));
            exact_envelopes.push(e);
        }
        for (i, v) in h.iter_mut().enumerate() {
            *v -= 0.5 * (exact_envelopes[0][i] + exact_envelopes[1][i]);
        }
    }
    accuracy.seconds = start.elapsed().as_secs_f64();
    Ok(accuracy)
}

/// What `accuracy_against_direct` measured.
#[derive(Default)]
struct Accuracy {
    vertices: usize,
    /// The two sifts' wall time, operators' set-up excluded.
    seconds: f64,
    /// Per envelope (upper and lower of sift 1, then of sift 2).
    relative_l2: Vec<f64>,
    fast_seconds: f64,
    exact_seconds: f64,
}

/// The accuracy sample of `accuracy_against_direct`, missed above `bound`.
/// `exact_name` names the reference engine.
fn accuracy_sample(accuracy: Accuracy, fast_name: &str, exact_name: &str, bound: f64) -> Sample {
    let Accuracy {
        vertices: n,
        seconds,
        relative_l2,
        fast_seconds,
        exact_seconds,
    } = accuracy;
    let worst = relative_l2.iter().copied().fold(0.0, f64::max);
    let mut s = Sample {
        seconds: vec![seconds],
        ..Sample::default()
    };
    s.figure("vertices", n, format!("{n} V"));
    let each: Vec<String> = relative_l2.iter().map(|d| format!("{d:.1e}")).collect();
    s.figure(
        "worst_relative_l2",
        worst,
        format!("worst relative L2 {worst:.1e} (each: {})", each.join(", ")),
    );
    s.figure(
        "fit_seconds",
        json!({fast_name: fast_seconds, exact_name: exact_seconds}),
        format!("fits: {fast_name} {fast_seconds:.2} s, {exact_name} {exact_seconds:.1} s"),
    );
    if worst > bound {
        s.misses
            .push(format!("relative L2 difference {worst:.2e} > {bound:e}"));
    }
    s
}

fn scale_accuracy_134k(_runs: usize) -> Result<Sample> {
    let mesh = validated(with_noise(corpus_soup(IGEA)?))?;
    let (mesh, sphere, x) = decomposition_input(mesh)?;
    let fast_op = std::sync::Arc::new(IterativeOperator::new(
        &sphere,
        mesh.triangles(),
        empiq_emd::LaplacianKind::default(),
        "sphere",
    )?);
    let engines = [0, 1].map(|_| BiharmonicCg::new(fast_op.clone()));
    let mut iterations = Vec::new();
    let result = accuracy_against_direct(&mesh, &sphere, &x, engines, |e| {
        iterations.push(e.last_report().iterations)
    })?;
    let mut s = accuracy_sample(result, "iterative", "direct", 1e-6);
    s.figure(
        "iterations",
        json!(iterations),
        format!("CG iterations {iterations:?}"),
    );
    Ok(s)
}

/// The documented bound of the coarse solver's envelopes (docs/SOLVERS.md): measured
/// 3.4e-4 for the radius's envelopes (sift 1) and 1.3e-2 to 1.7e-2 for those of the
/// noise-scale remainder (sift 2), relative to each envelope's own norm.
const COARSE_BOUND: f64 = 3e-2;

fn scale_accuracy_coarse_134k(_runs: usize) -> Result<Sample> {
    let mesh = validated(with_noise(corpus_soup(IGEA)?))?;
    let (mesh, sphere, x) = decomposition_input(mesh)?;
    let domain = std::sync::Arc::new(CoarseDomain::new(
        &mesh,
        &sphere,
        empiq_emd::LaplacianKind::default(),
        BACKGROUND,
    ));
    let engines = [0, 1].map(|_| CoarseBiharmonic::new(domain.clone()));
    let result = accuracy_against_direct(&mesh, &sphere, &x, engines, |_| {})?;
    Ok(accuracy_sample(result, "coarse", "direct", COARSE_BOUND))
}

/// The coarse solver against the iterative one (exact, to a relative residual of
/// 1e-12) on `relative` subdivided and with noise, over `sifts` sifts.
fn coarse_accuracy_at_scale(relative: &str, subdivisions: u32, sifts: usize) -> Result<Sample> {
    let mesh = validated(with_noise(subdivided(corpus_soup(relative)?, subdivisions)))?;
    let (mesh, sphere, x) = decomposition_input(mesh)?;
    let laplacian = empiq_emd::LaplacianKind::default();
    let exact_op = std::sync::Arc::new(IterativeOperator::new(
        &sphere,
        mesh.triangles(),
        laplacian,
        "sphere",
    )?);
    let exact = [0, 1].map(|_| BiharmonicCg::new(exact_op.clone()));
    let domain = std::sync::Arc::new(CoarseDomain::new(&mesh, &sphere, laplacian, BACKGROUND));
    let background = domain.background_len();
    let engines = [0, 1].map(|_| CoarseBiharmonic::new(domain.clone()));
    let result = accuracy_against(&mesh, &x, exact, engines, sifts, |_| {})?;
    let mut s = accuracy_sample(result, "coarse", "iterative", COARSE_BOUND);
    s.figure(
        "background",
        background,
        format!("{background} background vertices"),
    );
    Ok(s)
}

fn scale_accuracy_coarse_537k(_runs: usize) -> Result<Sample> {
    coarse_accuracy_at_scale(IGEA, 1, 2)
}

fn scale_accuracy_coarse_1m(_runs: usize) -> Result<Sample> {
    coarse_accuracy_at_scale(TURBINE, 2, 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn case_ids_are_unique_and_every_case_has_a_target_or_is_a_named_measurement() {
        let cases = all();
        let mut ids: Vec<&str> = cases.iter().map(|c| c.id).collect();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), cases.len());
        for c in &cases {
            assert!(
                c.target_seconds.is_some()
                    || !c.target_note.is_empty()
                    || c.id.starts_with("scale-sift")
                    || ["preset-paper-nefertiti", "surface-fertility"].contains(&c.id),
                "{} has no target",
                c.id
            );
            assert!(c.runs >= 1 && c.memory_cap_bytes >= GB && c.time_limit_seconds >= 60);
        }
    }

    #[test]
    fn timed_runs_the_work_the_requested_number_of_times() {
        let mut calls = 0;
        let (seconds, last) = timed(3, || {
            calls += 1;
            Ok(calls)
        })
        .unwrap();
        assert_eq!((seconds.len(), last, calls), (3, 3, 3));
        assert!(timed(0, || Ok(())).is_err());
    }
}
