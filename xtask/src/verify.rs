//! `cargo xtask verify [--data DIR]… [--quick] [--json REPORT]`: the whole
//! pipeline over every dataset, checking what the project promises.
//!
//! Unit tests prove each crate on small shapes; this task proves the chain on
//! real meshes made by others. Per mesh:
//! 1. **load**: the loader's verdict equals the manifest's `expect` (accept;
//!    reject for the listed reason, see [`crate::reason`]; accept only after
//!    `weld(&soup, 0.0)`), and the vertex and face counts equal the manifest;
//!    a rejected mesh must also decompose on the surface, or not, as the
//!    project's rule for its reason says ([`crate::reason::decomposable_on_surface`]),
//!    and one that does goes on through steps 3–5 on the surface;
//! 2. **param**: the default parametrisation has 0 flipped triangles (the
//!    distortions are recorded);
//! 3. **decompose** the radius signal with the default options (on the
//!    surface domain for a mesh without a sphere): no NaN, the
//!    IMFs and residual sum back to the signal within 1e-12·max|x|; the IMF
//!    count and the extrema at the start of each IMF are recorded, and a count
//!    that does not fall from one IMF to the next is noted;
//! 4. **emq**: writing the result as `.emq` and reading it back is bit-exact;
//! 5. **reconstruct**: the mesh rebuilt from the file read back equals the
//!    input within 1e-9 × its bounding-box diagonal (the maximum error is reported).
//!
//! A mesh passes when no step fails; the task exits non-zero otherwise. A
//! panic in a library is caught and reported as that mesh's failure, so one
//! bad mesh does not hide the others.

use std::panic::AssertUnwindSafe;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use empiq_corpus::{Corpus, Entry, Expect};
use empiquency::emd::{Decomposition, Domain, EmdOptions, Signal, SurfaceDecomposer, decompose};
use empiquency::emq::{self, EmqFile, Provenance};
use empiquency::mesh::{
    SphereMesh, SurfaceMesh, ValidMesh, analyze, geometry::bounding_box_diagonal, weld,
};
use empiquency::sphere::{ParamOptions, SphericalParametrization, parametrize};
use serde_json::{Value, json};

use crate::args::Args;
use crate::dataset::{Dataset, discover};
use crate::reason::{self, Judgement};
use crate::table::{Table, sig3};

const USAGE: &str = "usage: cargo xtask verify [--data DIR]... [--quick] [--json REPORT]

  --data DIR     verify the dataset in DIR (a folder with a MANIFEST.tsv); repeatable.
                 Without it: data/ and ../shared/data (when present).
  --quick        only meshes with fewer than 20,000 vertices (the CI run)
  --json REPORT  also write the full report as JSON to REPORT";

/// Meshes at or above this many vertices are left out by `--quick`.
pub const QUICK_MAX_VERTICES: usize = 20_000;
/// Σ IMFs + residual must equal the signal within this times max|x|.
const RECONSTRUCTION_TOLERANCE: f64 = 1e-12;
/// A reconstructed mesh must equal the input within this times its bounding-box diagonal.
const GEOMETRY_TOLERANCE: f64 = 1e-9;

/// What one step concluded.
#[derive(Clone, Debug)]
enum Outcome {
    Pass(String),
    Fail(String),
}

/// A step's name and outcome.
#[derive(Clone, Debug)]
struct Step {
    name: &'static str,
    outcome: Outcome,
}

/// The parametrisation figures of one mesh.
#[derive(Clone, Debug)]
struct ParamFigures {
    method: String,
    flips: usize,
    mean_angle_deg: f64,
    max_angle_deg: f64,
    mean_log_area_ratio: f64,
    seconds: f64,
}

/// The decomposition figures of one mesh.
#[derive(Clone, Debug)]
struct EmdFigures {
    imfs: usize,
    sifts: u64,
    extrema_at_start: Vec<usize>,
    reconstruction_error: f64,
    signal_max_abs: f64,
    seconds: f64,
}

/// Everything verify found about one manifest row.
#[derive(Clone, Debug)]
struct MeshResult {
    dataset: String,
    path: String,
    label: String,
    manifest_vertices: usize,
    /// Vertices of the mesh that went down the pipeline (after welding).
    vertices: Option<usize>,
    expect: &'static str,
    verdict: String,
    steps: Vec<Step>,
    notes: Vec<String>,
    param: Option<ParamFigures>,
    emd: Option<EmdFigures>,
    geometry_error: Option<f64>,
    seconds: f64,
}

impl MeshResult {
    fn passed(&self) -> bool {
        !self
            .steps
            .iter()
            .any(|s| matches!(s.outcome, Outcome::Fail(_)))
    }

    fn pass(&mut self, name: &'static str, detail: impl Into<String>) {
        self.steps.push(Step {
            name,
            outcome: Outcome::Pass(detail.into()),
        });
    }

    fn fail(&mut self, name: &'static str, detail: impl Into<String>) {
        self.steps.push(Step {
            name,
            outcome: Outcome::Fail(detail.into()),
        });
    }

    fn failures(&self) -> Vec<String> {
        self.steps
            .iter()
            .filter_map(|s| match &s.outcome {
                Outcome::Fail(why) => Some(format!("{}: {why}", s.name)),
                _ => None,
            })
            .collect()
    }
}

/// Runs the task; the exit code is 1 when any mesh fails.
pub fn run(mut args: Args) -> Result<ExitCode> {
    let data = args.values("--data")?;
    let quick = args.flag("--quick");
    let json_path = args.value("--json")?;
    if args.flag("--help") {
        println!("{USAGE}");
        return Ok(ExitCode::SUCCESS);
    }
    args.finish(USAGE)?;

    let started = Instant::now();
    let datasets = discover(&data)?;
    let mut work: Vec<(&Dataset, &Entry)> = Vec::new();
    for dataset in &datasets {
        for entry in &dataset.corpus.entries {
            if !quick || entry.vertices < QUICK_MAX_VERTICES {
                work.push((dataset, entry));
            }
        }
    }
    let mut results = Vec::with_capacity(work.len());
    for (i, (dataset, entry)) in work.iter().enumerate() {
        eprint!(
            "[{}/{}] {} {} ... ",
            i + 1,
            work.len(),
            dataset.name,
            entry.path.display()
        );
        let result = verify_entry(&dataset.name, &dataset.corpus, entry);
        eprintln!(
            "{} ({:.2} s)",
            if result.passed() { "PASS" } else { "FAIL" },
            result.seconds
        );
        results.push(result);
    }
    let seconds = started.elapsed().as_secs_f64();

    print!("{}", table(&results).to_text());
    let failed: Vec<&MeshResult> = results.iter().filter(|r| !r.passed()).collect();
    let noted: Vec<&MeshResult> = results.iter().filter(|r| !r.notes.is_empty()).collect();
    if !noted.is_empty() {
        println!("\nnotes:");
        for r in &noted {
            for note in &r.notes {
                println!("  {}: {note}", r.label);
            }
        }
    }
    if !failed.is_empty() {
        println!("\nfailures:");
        for r in &failed {
            for f in r.failures() {
                println!("  {}: {f}", r.label);
            }
        }
    }
    println!(
        "\n{} meshes, {} passed, {} failed, in {seconds:.1} s{}",
        results.len(),
        results.len() - failed.len(),
        failed.len(),
        if quick { " (--quick)" } else { "" }
    );

    if let Some(path) = json_path {
        let report = json_report(&datasets, &results, quick, seconds);
        let text = serde_json::to_string_pretty(&report)? + "\n";
        std::fs::write(&path, text).with_context(|| format!("writing {path}"))?;
        println!("wrote {path}");
    }
    Ok(if failed.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// The short name of a corpus file: its path without the top folder
/// (`genus0/`, `negative/`), prefixed with the dataset.
fn label(dataset: &str, path: &Path) -> String {
    let mut parts = path.components();
    if path.components().count() > 2 {
        parts.next();
    }
    format!("{dataset}:{}", parts.as_path().display())
}

fn expect_name(expect: &Expect) -> &'static str {
    match expect {
        Expect::Accept => "accept",
        Expect::AcceptAfterWeld => "accept-after-weld",
        Expect::Reject => "reject",
    }
}

/// Verifies one manifest row, catching panics.
fn verify_entry(dataset: &str, corpus: &Corpus, entry: &Entry) -> MeshResult {
    let start = Instant::now();
    let mut result = MeshResult {
        dataset: dataset.to_owned(),
        path: entry.path.display().to_string(),
        label: label(dataset, &entry.path),
        manifest_vertices: entry.vertices,
        vertices: None,
        expect: expect_name(&entry.expect),
        verdict: "-".to_owned(),
        steps: Vec::new(),
        notes: Vec::new(),
        param: None,
        emd: None,
        geometry_error: None,
        seconds: 0.0,
    };
    let outcome = std::panic::catch_unwind(AssertUnwindSafe(|| {
        if let Some(mesh) = load(corpus, entry, &mut result) {
            result.vertices = Some(mesh.surface().vertex_count());
            pipeline(&mesh, &mut result);
        }
    }));
    if let Err(panic) = outcome {
        let message = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "unknown payload".to_owned());
        result.fail("panic", message);
    }
    result.seconds = start.elapsed().as_secs_f64();
    result
}

/// Step 1: reads the file, checks counts and the verdict; returns the mesh
/// that goes on down the pipeline, if any.
fn load(corpus: &Corpus, entry: &Entry, result: &mut MeshResult) -> Option<ValidMesh> {
    let loaded = match empiquency::io::read_mesh(corpus.file(entry)) {
        Ok(m) => m,
        Err(e) => {
            result.verdict = "unreadable".to_owned();
            result.fail("load", e.to_string());
            return None;
        }
    };
    let soup = loaded.soup;
    let counts = (soup.vertex_count(), soup.face_count());
    if counts == (entry.vertices, entry.faces) {
        result.pass(
            "counts",
            format!("{} vertices, {} faces", counts.0, counts.1),
        );
    } else {
        result.fail(
            "counts",
            format!(
                "{} vertices and {} faces, the manifest says {} and {}",
                counts.0, counts.1, entry.vertices, entry.faces
            ),
        );
    }
    match entry.expect {
        Expect::Accept => match SphereMesh::from_soup(soup) {
            Ok(mesh) => {
                result.verdict = "accept".to_owned();
                result.pass("verdict", "accepted");
                Some(ValidMesh::Sphere(mesh))
            }
            Err(e) => {
                result.verdict = "reject".to_owned();
                result.fail("verdict", format!("rejected: {e}"));
                None
            }
        },
        Expect::Reject => {
            let report = analyze(&soup);
            if report.is_sphere() {
                result.verdict = "accept".to_owned();
                result.fail(
                    "verdict",
                    format!("accepted, but the manifest says {:?}", entry.reject_reason),
                );
                return None;
            }
            result.verdict = "reject".to_owned();
            let expectations = reason::parse(&entry.reject_reason);
            if expectations.is_empty() {
                result.notes.push(format!(
                    "warning: no recognised fact in the reason {:?}: only the verdict is checked",
                    entry.reject_reason
                ));
            }
            let mut matched = Vec::new();
            for expectation in &expectations {
                match reason::judge(expectation, &report) {
                    Judgement::Holds => matched.push(expectation.to_string()),
                    Judgement::Fails(found) => result.fail(
                        "verdict",
                        format!("the manifest says {expectation}, but {found}"),
                    ),
                    Judgement::NotJudged(why) => result.notes.push(format!(
                        "the manifest's \"{expectation}\" is not checked: {why}"
                    )),
                }
            }
            let message: Vec<String> = report.problems.iter().map(|p| p.to_string()).collect();
            result.pass(
                "verdict",
                format!(
                    "rejected for {} ({})",
                    matched.join(", "),
                    message.join("; ")
                ),
            );
            surface_verdict(soup, &expectations, result)
        }
        Expect::AcceptAfterWeld => {
            if analyze(&soup).is_sphere() {
                result.fail(
                    "verdict",
                    "the soup validated without welding; the reader must not weld",
                );
            }
            let (welded, weld_report) = weld(&soup, 0.0);
            if welded.face_count() != entry.faces {
                result.fail(
                    "verdict",
                    format!(
                        "welding left {} of {} faces",
                        welded.face_count(),
                        entry.faces
                    ),
                );
            }
            match SphereMesh::from_soup(welded) {
                Ok(mesh) => {
                    result.verdict = "weld+accept".to_owned();
                    result.pass(
                        "verdict",
                        format!(
                            "accepted after welding {} -> {} vertices",
                            weld_report.vertices_before, weld_report.vertices_after
                        ),
                    );
                    Some(ValidMesh::Sphere(mesh))
                }
                Err(e) => {
                    result.verdict = "reject".to_owned();
                    result.fail("verdict", format!("rejected after welding: {e}"));
                    None
                }
            }
        }
    }
}

/// Step 1 for a rejected mesh: whether it decomposes on the surface, against
/// the project's rule for the manifest's reason ([`reason::decomposable_on_surface`]);
/// the surface mesh when it does.
fn surface_verdict(
    soup: empiquency::mesh::TriangleSoup,
    expectations: &[reason::Expectation],
    result: &mut MeshResult,
) -> Option<ValidMesh> {
    let expected = reason::decomposable_on_surface(expectations);
    match (SurfaceMesh::from_soup(soup), expected) {
        (Ok(mesh), true) => {
            result.verdict = "reject, surface".to_owned();
            result.pass(
                "surface",
                format!("decomposes on the surface ({})", mesh.shape()),
            );
            Some(ValidMesh::Surface(mesh))
        }
        (Err(e), false) => {
            result.pass("surface", format!("refused on the surface too: {e}"));
            None
        }
        (Ok(mesh), false) => {
            result.fail(
                "surface",
                format!(
                    "an edge-manifold surface ({}), but the manifest's reason names a problem \
                     that should stop it",
                    mesh.shape()
                ),
            );
            None
        }
        (Err(e), true) => {
            result.fail(
                "surface",
                format!("expected to decompose on the surface: {e}"),
            );
            None
        }
    }
}

/// Steps 2–5 on a validated mesh: a closed genus-0 one is parametrised and
/// decomposed on its sphere, another one decomposed on the surface.
fn pipeline(mesh: &ValidMesh, result: &mut MeshResult) {
    match mesh {
        ValidMesh::Sphere(mesh) => {
            let Some(map) = parametrise(mesh, result) else {
                return;
            };
            decompose_and_store(mesh, Some(&map), result);
        }
        ValidMesh::Surface(mesh) => decompose_and_store(mesh, None, result),
    }
}

/// Step 2: the default parametrisation, with no flipped triangle.
fn parametrise(mesh: &SphereMesh, result: &mut MeshResult) -> Option<SphericalParametrization> {
    let start = Instant::now();
    let map = match parametrize(mesh, &ParamOptions::default()) {
        Ok(map) => map,
        Err(e) => {
            result.fail("param", e.to_string());
            return None;
        }
    };
    let quality = &map.report.quality;
    let mut method = map.report.method.to_string();
    if map.report.method != map.report.requested {
        method = format!("{} (fell back from {})", method, map.report.requested);
    }
    result.param = Some(ParamFigures {
        method: method.clone(),
        flips: quality.flipped_triangles,
        mean_angle_deg: quality.mean_angle_distortion_deg,
        max_angle_deg: quality.max_angle_distortion_deg,
        mean_log_area_ratio: quality.mean_log_area_ratio,
        seconds: start.elapsed().as_secs_f64(),
    });
    if let Some(v) = map
        .positions
        .iter()
        .position(|p| !p.iter().all(|c| c.is_finite()))
    {
        result.fail("param", format!("sphere vertex {v} is not finite"));
        return None;
    }
    if quality.flipped_triangles == 0 {
        result.pass("param", format!("{method}: 0 flips"));
    } else {
        result.fail(
            "param",
            format!("{method}: {} flipped triangles", quality.flipped_triangles),
        );
    }
    Some(map)
}

/// Steps 3–5: decompose the radius signal with the default options (on the
/// surface without a sphere), store it and rebuild the mesh.
fn decompose_and_store(
    mesh: &SurfaceMesh,
    map: Option<&SphericalParametrization>,
    result: &mut MeshResult,
) {
    // 3. Decompose the radius signal with the default options.
    let start = Instant::now();
    let signal = match Signal::radius(mesh, None) {
        Ok(s) => s,
        Err(e) => {
            result.fail("decompose", format!("radius signal: {e}"));
            return;
        }
    };
    let x = &signal.channels[0].values;
    let decomposed = match map {
        Some(map) => decompose(mesh, &map.positions, x, &EmdOptions::default(), &mut |_| {}),
        None => {
            let mut options = EmdOptions::default();
            if let Some(b) = options.envelope.biharmonic_mut() {
                b.domain = Domain::Surface;
            }
            SurfaceDecomposer::new(mesh, &options).and_then(|mut d| d.decompose(x, &mut |_| {}))
        }
    };
    let decomposition = match decomposed {
        Ok(d) => d,
        Err(e) => {
            result.fail("decompose", e.to_string());
            return;
        }
    };
    let seconds = start.elapsed().as_secs_f64();
    if !check_decomposition(&decomposition, x, seconds, result) {
        return;
    }

    // 4. The .emq round trip, bit-exact.
    let Some(back) = emq_round_trip(mesh, map, &signal, decomposition, result) else {
        return;
    };

    // 5. Reconstruct the mesh from what the file holds.
    let positions = match back.reconstruct_positions() {
        Ok(p) => p,
        Err(e) => {
            result.fail("reconstruct", e.to_string());
            return;
        }
    };
    let error = positions
        .iter()
        .zip(mesh.positions())
        .map(|(a, b)| (a - b).norm())
        .fold(0.0_f64, f64::max);
    let diagonal = bounding_box_diagonal(mesh.positions());
    let relative = error / diagonal;
    result.geometry_error = Some(relative);
    if positions.len() == mesh.vertex_count() && relative <= GEOMETRY_TOLERANCE {
        result.pass(
            "reconstruct",
            format!("max vertex error {} × bbox diagonal", sig3(relative)),
        );
    } else {
        result.fail(
            "reconstruct",
            format!(
                "{} positions, max vertex error {} × bbox diagonal (limit {GEOMETRY_TOLERANCE:e})",
                positions.len(),
                sig3(relative)
            ),
        );
    }
}

/// Step 4: writes the decomposition as `.emq`, reads it back and checks that
/// nothing changed: every array bit for bit, the decoded file equal to the
/// written one, and re-encoding it gives the bytes on disk. Returns the file
/// read back.
fn emq_round_trip(
    mesh: &SurfaceMesh,
    map: Option<&SphericalParametrization>,
    signal: &Signal,
    decomposition: Decomposition,
    result: &mut MeshResult,
) -> Option<EmqFile> {
    let provenance = Provenance {
        tool_version: format!("xtask verify {}", env!("CARGO_PKG_VERSION")),
        input_file: Some(result.path.clone()),
        created: emq::creation_time_now(),
    };
    let options = decomposition.options.clone();
    let file = match EmqFile::from_parts(mesh, map, signal, &[decomposition], &options, provenance)
    {
        Ok(f) => f,
        Err(e) => {
            result.fail("emq", format!("assembling the file: {e}"));
            return None;
        }
    };
    let path = std::env::temp_dir().join(format!(
        "empiq-verify-{}-{}.emq",
        std::process::id(),
        result.label.replace(['/', ':'], "_")
    ));
    let outcome = (|| -> Result<(EmqFile, Vec<u8>), String> {
        emq::write_emq(&path, &file).map_err(|e| format!("writing: {e}"))?;
        let on_disk = std::fs::read(&path).map_err(|e| format!("reading back the bytes: {e}"))?;
        let back = emq::read_emq(&path).map_err(|e| format!("reading: {e}"))?;
        Ok((back, on_disk))
    })();
    let _ = std::fs::remove_file(&path);
    let (back, on_disk) = match outcome {
        Ok(x) => x,
        Err(e) => {
            result.fail("emq", e);
            return None;
        }
    };
    let mut differences = Vec::new();
    let bits = |a: &[f64], b: &[f64]| {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    };
    let flat = |v: &[empiquency::mesh::Vec3]| -> Vec<f64> {
        v.iter().flat_map(|p| [p.x, p.y, p.z]).collect()
    };
    if !bits(&flat(&back.positions), &flat(&file.positions)) {
        differences.push("positions".to_owned());
    }
    if back.triangles != file.triangles {
        differences.push("triangles".to_owned());
    }
    if !bits(&flat(&back.sphere), &flat(&file.sphere)) {
        differences.push("sphere".to_owned());
    }
    for (c, (a, b)) in back.channels.iter().zip(&file.channels).enumerate() {
        if !bits(&a.imfs, &b.imfs) {
            differences.push(format!("channel {c} IMFs"));
        }
        if !bits(&a.residual, &b.residual) {
            differences.push(format!("channel {c} residual"));
        }
    }
    if back != file {
        differences.push("the decoded file differs from the written one".to_owned());
    }
    match emq::encode_emq(&back) {
        Ok(bytes) if bytes == on_disk => {}
        Ok(_) => differences.push("re-encoding the file read back gives other bytes".to_owned()),
        Err(e) => differences.push(format!("re-encoding failed: {e}")),
    }
    if differences.is_empty() {
        result.pass(
            "emq",
            format!("{} bytes, bit-exact round trip", on_disk.len()),
        );
        Some(back)
    } else {
        result.fail(
            "emq",
            format!("round trip changed: {}", differences.join(", ")),
        );
        None
    }
}

/// Step 3's checks; true when the decomposition is usable.
fn check_decomposition(
    d: &Decomposition,
    x: &[f64],
    seconds: f64,
    result: &mut MeshResult,
) -> bool {
    let v = x.len();
    let k = d.imf_count();
    if d.vertex_count != v || d.imfs.len() != k * v || d.residual.len() != v {
        result.fail(
            "decompose",
            format!(
                "inconsistent sizes: {} IMFs, {} IMF values, {} residual values for {v} vertices",
                k,
                d.imfs.len(),
                d.residual.len()
            ),
        );
        return false;
    }
    if let Some(i) = d.imfs.iter().position(|c| !c.is_finite()) {
        result.fail(
            "decompose",
            format!("IMF {} vertex {} is {}", i / v + 1, i % v, d.imfs[i]),
        );
        return false;
    }
    if let Some(i) = d.residual.iter().position(|c| !c.is_finite()) {
        result.fail(
            "decompose",
            format!("the residual at vertex {i} is {}", d.residual[i]),
        );
        return false;
    }
    let reconstruction = d.reconstruct();
    let error = reconstruction
        .iter()
        .zip(x)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0_f64, f64::max);
    let scale = x.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
    let extrema_at_start: Vec<usize> = d
        .diagnostics
        .iter()
        .map(|g| g.first_sift.maxima + g.first_sift.minima)
        .collect();
    let sifts = d.diagnostics.iter().map(|g| u64::from(g.sifts)).sum();
    result.emd = Some(EmdFigures {
        imfs: k,
        sifts,
        extrema_at_start: extrema_at_start.clone(),
        reconstruction_error: error,
        signal_max_abs: scale,
        seconds,
    });
    let rising: Vec<String> = extrema_at_start
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[1] >= w[0])
        .map(|(i, w)| format!("IMF {} -> {}: {} -> {}", i + 1, i + 2, w[0], w[1]))
        .collect();
    if !rising.is_empty() {
        result.notes.push(format!(
            "extrema at the start of an IMF do not fall: {}",
            rising.join(", ")
        ));
    }
    if k == 0 {
        result
            .notes
            .push("no IMF: the signal is all residual".to_owned());
    }
    if error <= RECONSTRUCTION_TOLERANCE * scale {
        result.pass(
            "decompose",
            format!(
                "{k} IMFs, {sifts} sifts, Σ IMFs + residual within {} × max|x|",
                sig3(error / scale)
            ),
        );
        true
    } else {
        result.fail(
            "decompose",
            format!(
                "Σ IMFs + residual differs from the signal by {} × max|x| (limit {RECONSTRUCTION_TOLERANCE:e})",
                sig3(error / scale)
            ),
        );
        false
    }
}

fn table(results: &[MeshResult]) -> Table {
    let mut t = Table::new(&[
        "mesh",
        ">V",
        "verdict",
        ">flips",
        ">angle° mean/max",
        ">IMFs",
        ">sifts",
        ">recon err",
        ">geom err",
        ">s",
        "result",
    ]);
    let dash = || "-".to_owned();
    for r in results {
        t.push(vec![
            r.label.clone(),
            r.vertices.unwrap_or(r.manifest_vertices).to_string(),
            r.verdict.clone(),
            r.param.as_ref().map_or_else(dash, |p| p.flips.to_string()),
            r.param.as_ref().map_or_else(dash, |p| {
                format!("{:.2}/{:.1}", p.mean_angle_deg, p.max_angle_deg)
            }),
            r.emd.as_ref().map_or_else(dash, |e| e.imfs.to_string()),
            r.emd.as_ref().map_or_else(dash, |e| e.sifts.to_string()),
            r.emd
                .as_ref()
                .map_or_else(dash, |e| sig3(e.reconstruction_error / e.signal_max_abs)),
            r.geometry_error.map_or_else(dash, sig3),
            format!("{:.2}", r.seconds),
            if r.passed() { "PASS" } else { "FAIL" }.to_owned(),
        ]);
    }
    t
}

fn json_report(datasets: &[Dataset], results: &[MeshResult], quick: bool, seconds: f64) -> Value {
    let meshes: Vec<Value> = results
        .iter()
        .map(|r| {
            let steps: Vec<Value> = r
                .steps
                .iter()
                .map(|s| {
                    let (status, detail) = match &s.outcome {
                        Outcome::Pass(d) => ("pass", d),
                        Outcome::Fail(d) => ("fail", d),
                    };
                    json!({"step": s.name, "status": status, "detail": detail})
                })
                .collect();
            json!({
                "dataset": r.dataset,
                "path": r.path,
                "manifest_vertices": r.manifest_vertices,
                "vertices": r.vertices,
                "expect": r.expect,
                "verdict": r.verdict,
                "passed": r.passed(),
                "steps": steps,
                "notes": r.notes,
                "param": r.param.as_ref().map(|p| json!({
                    "method": p.method,
                    "flipped_triangles": p.flips,
                    "mean_angle_distortion_deg": p.mean_angle_deg,
                    "max_angle_distortion_deg": p.max_angle_deg,
                    "mean_log_area_ratio": p.mean_log_area_ratio,
                    "seconds": p.seconds,
                })),
                "decomposition": r.emd.as_ref().map(|e| json!({
                    "imfs": e.imfs,
                    "sifts": e.sifts,
                    "extrema_at_start": e.extrema_at_start,
                    "reconstruction_error": e.reconstruction_error,
                    "signal_max_abs": e.signal_max_abs,
                    "seconds": e.seconds,
                })),
                "geometry_error_over_diagonal": r.geometry_error,
                "seconds": r.seconds,
            })
        })
        .collect();
    let failed = results.iter().filter(|r| !r.passed()).count();
    json!({
        "task": "cargo xtask verify",
        "date": crate::machine::today(),
        "machine": crate::machine::description(),
        "quick": quick,
        "datasets": datasets.iter().map(|d| json!({
            "name": d.name,
            "root": d.corpus.root.display().to_string(),
            "entries": d.corpus.entries.len(),
        })).collect::<Vec<_>>(),
        "emd_options": format!("{:?}", EmdOptions::default()),
        "param_options": format!("{:?}", ParamOptions::default()),
        "meshes": meshes,
        "passed": results.len() - failed,
        "failed": failed,
        "seconds": seconds,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_drop_the_top_folder_and_name_the_dataset() {
        assert_eq!(
            label("shared", Path::new("genus0/odedstein-meshes/spot.obj")),
            "shared:odedstein-meshes/spot.obj"
        );
        assert_eq!(
            label("bundled", Path::new("planet.obj")),
            "bundled:planet.obj"
        );
    }

    /// The bundled small planet goes through every step and passes; this is
    /// the whole pipeline on a 642-vertex mesh, so it stays fast in dev.
    #[test]
    fn the_small_bundled_planet_passes_every_step() {
        let bundled = crate::dataset::bundled().unwrap();
        let entry = bundled
            .corpus
            .entries
            .iter()
            .find(|e| e.path == Path::new("planet-small.obj"))
            .unwrap();
        let result = verify_entry("bundled", &bundled.corpus, entry);
        assert!(result.passed(), "{:?}", result.failures());
        assert_eq!(result.verdict, "accept");
        assert_eq!(result.param.as_ref().unwrap().flips, 0);
        assert!(result.emd.as_ref().unwrap().imfs >= 1);
        assert!(result.geometry_error.unwrap() <= GEOMETRY_TOLERANCE);
    }

    #[test]
    fn a_wrong_manifest_count_fails_the_mesh() {
        let bundled = crate::dataset::bundled().unwrap();
        let mut entry = bundled.corpus.entries[0].clone();
        entry.vertices += 1;
        entry.expect = Expect::Reject;
        let result = verify_entry("bundled", &bundled.corpus, &entry);
        assert!(!result.passed());
        let failures = result.failures().join("\n");
        assert!(failures.contains("counts"), "{failures}");
        assert!(failures.contains("accepted, but"), "{failures}");
    }

    /// A dataset of someone else's, its reasons written as a person writes
    /// them: kinds without counts pass when validation finds that kind, and a
    /// reason with nothing recognisable checks the verdict alone, with a
    /// warning.
    #[test]
    fn a_foreign_manifest_with_plain_reasons_is_verified() {
        let dir = std::env::temp_dir().join(format!("empiq-foreign-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        // An octahedron with one face missing (a hole), and with an extra face
        // on one of its edges (three faces there).
        let octahedron = "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n\
                          f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\n";
        std::fs::write(dir.join("holed.obj"), octahedron).unwrap();
        std::fs::write(
            dir.join("fin.obj"),
            format!("{octahedron}f 1 4 6\nv 2 2 2\nf 1 3 7\n"),
        )
        .unwrap();
        let manifest = "path\tname\tvertices\tfaces\tgenus\texpect\treject_reason\n\
                        holed.obj\tholed\t6\t7\t-\treject\thas holes\n\
                        fin.obj\tfin\t7\t9\t-\treject\tnon-manifold edges\n\
                        holed.obj\tscan\t6\t7\t-\treject\tscanner artefacts\n\
                        fin.obj\twrong\t7\t9\t-\treject\tduplicate faces\n";
        std::fs::write(dir.join("MANIFEST.tsv"), manifest).unwrap();
        let corpus = Corpus::open(&dir).unwrap();
        let results: Vec<MeshResult> = corpus
            .entries
            .iter()
            .map(|e| verify_entry("foreign", &corpus, e))
            .collect();
        std::fs::remove_dir_all(&dir).unwrap();
        for r in &results[..3] {
            assert!(r.passed(), "{}: {:?}", r.label, r.failures());
        }
        assert!(
            results[2]
                .notes
                .iter()
                .any(|n| n.contains("only the verdict")),
            "{:?}",
            results[2].notes
        );
        // A kind the mesh does not have still fails.
        assert!(!results[3].passed());
        assert!(results[3].failures().join(" ").contains("duplicate faces"));
    }
}
