//! The Python module `empiquency`: the library's whole job on numpy arrays.
//!
//! Why a binding of its own: the people who study meshes work in Python
//! (trimesh, libigl, PyEMD), and shelling out to `empiq` costs a file round
//! trip per call. Every call here goes through the same library entry points
//! as the command line (`empiquency::job`, `empiquency::filter`, the `.emq`
//! codec), so the same mesh and options give the same bits in both.
//!
//! Conventions: vertices are `(n, 3)` float64, faces `(m, 3)` integers,
//! 0-based; IMFs are numbered from 1 (finest) in arguments, as on the command
//! line, and stored finest first. A result's arrays are read-only views of its
//! own memory (no copy). Long calls release the GIL and stop at the next sift
//! on Ctrl-C. Errors are `ValueError` subclasses: `MeshError` (a mesh the
//! library cannot decompose), `FormatError` (an unreadable mesh file),
//! `OptionError` (a bad option) and `EmqError` (a corrupt `.emq`).

use std::ops::ControlFlow;
use std::path::PathBuf;
use std::sync::OnceLock;

use facade::emq::{self, EmqFile};
use facade::filter::{Smoothing, smooth_imfs};
use facade::job::{self, Event, Options, Preset, SignalSource};
use facade::mesh::{SphereMesh, SurfaceMesh, TriangleSoup, Vec3};
use facade::overrides::{EmdOverrides, ParamOverrides};
use facade::selection;
use facade::{emd, io, sphere};
use numpy::ndarray::{Array2, ArrayView1, ArrayView2};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyKeyboardInterrupt, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

pyo3::create_exception!(
    empiquency,
    MeshError,
    PyValueError,
    "A mesh the library cannot decompose: not a closed genus-0 manifold, or bad coordinates or indices. The message lists the problems with their indices."
);
pyo3::create_exception!(
    empiquency,
    FormatError,
    PyValueError,
    "A mesh file that cannot be read or parsed (the message names the file and line or byte)."
);
pyo3::create_exception!(
    empiquency,
    OptionError,
    PyValueError,
    "An option that is malformed, or that cannot run on this input."
);
pyo3::create_exception!(
    empiquency,
    EmqError,
    PyValueError,
    "An .emq file that is truncated, corrupt or of an unknown version."
);

/// The Python exception for a job error.
fn job_error(e: job::Error) -> PyErr {
    use job::Error as E;
    let message = e.to_string();
    match e {
        E::Read(io::IoError::Io { .. }) => pyo3::exceptions::PyOSError::new_err(message),
        E::Read(_) => FormatError::new_err(message),
        E::Mesh { .. } => MeshError::new_err(message),
        E::Emq(emq::EmqError::Io { .. }) => pyo3::exceptions::PyOSError::new_err(message),
        E::Emq(_) => EmqError::new_err(message),
        E::Cancelled => PyKeyboardInterrupt::new_err(message),
        _ => OptionError::new_err(message),
    }
}

/// The Python exception for an `.emq` error.
fn emq_error(e: emq::EmqError) -> PyErr {
    job_error(job::Error::Emq(e))
}

fn option_error(message: impl std::fmt::Display) -> PyErr {
    OptionError::new_err(message.to_string())
}

/// `x` as a float64 numpy array (numpy's own conversion: lists, other dtypes).
fn as_float_array<'py>(py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    py.import("numpy")?
        .call_method1("ascontiguousarray", (x, "float64"))
}

/// Vertices and faces from `(V, F)` arrays, or from an object with `vertices`
/// and `faces` (a `trimesh.Trimesh`) passed as `v` with `f` left out.
fn soup_from<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
    f: Option<&Bound<'py, PyAny>>,
) -> PyResult<TriangleSoup> {
    let (v, f) = match f {
        Some(f) => (v.clone(), f.clone()),
        None if v.hasattr("vertices")? && v.hasattr("faces")? => {
            (v.getattr("vertices")?, v.getattr("faces")?)
        }
        None => {
            return Err(option_error(
                "give the vertices and the faces, V (n, 3) and F (m, 3), or a mesh object with \
                 .vertices and .faces (trimesh.Trimesh)",
            ));
        }
    };
    let positions = points_from(py, &v, "V")?;
    let faces = py.import("numpy")?.call_method1("asarray", (&f,))?;
    let kind: String = faces.getattr("dtype")?.getattr("kind")?.extract()?;
    if kind != "i" && kind != "u" {
        return Err(option_error(format!(
            "F must hold integers (vertex indices), not dtype kind {kind:?}"
        )));
    }
    let faces = py
        .import("numpy")?
        .call_method1("ascontiguousarray", (faces, "int64"))?;
    let faces: PyReadonlyArray2<i64> = faces
        .extract()
        .map_err(|_| option_error("F must be an (m, 3) array of vertex indices"))?;
    let faces = faces.as_array();
    if faces.ncols() != 3 {
        return Err(option_error(format!(
            "F must have 3 columns (triangles), not {}",
            faces.ncols()
        )));
    }
    let n = positions.len();
    let mut triangles = Vec::with_capacity(faces.nrows());
    for (face, row) in faces.rows().into_iter().enumerate() {
        let mut t = [0u32; 3];
        for (slot, &index) in t.iter_mut().zip(row.iter()) {
            if index < 0 || index as u64 >= n as u64 {
                return Err(MeshError::new_err(format!(
                    "face {face} has vertex index {index}, outside 0..{n}"
                )));
            }
            *slot = index as u32;
        }
        triangles.push(t);
    }
    Ok(TriangleSoup::new(positions, triangles))
}

/// An `(n, 3)` array of points.
fn points_from<'py>(py: Python<'py>, x: &Bound<'py, PyAny>, what: &str) -> PyResult<Vec<Vec3>> {
    let array = as_float_array(py, x)?;
    let array: PyReadonlyArray2<f64> = array
        .extract()
        .map_err(|_| option_error(format!("{what} must be an (n, 3) array of numbers")))?;
    let array = array.as_array();
    if array.ncols() != 3 {
        return Err(option_error(format!(
            "{what} must have 3 columns (x, y, z), not {}",
            array.ncols()
        )));
    }
    Ok(array
        .rows()
        .into_iter()
        .map(|r| Vec3::new(r[0], r[1], r[2]))
        .collect())
}

/// An `(n, 3)` float64 array of points (a copy).
fn points_array<'py>(py: Python<'py>, points: &[Vec3]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = points.iter().flat_map(|p| [p.x, p.y, p.z]).collect();
    Array2::from_shape_vec((points.len(), 3), flat)
        .expect("three values per point")
        .into_pyarray(py)
}

/// A `(m, 3)` int64 array of faces.
fn faces_array<'py>(py: Python<'py>, triangles: &[[u32; 3]]) -> Bound<'py, PyArray2<i64>> {
    let flat: Vec<i64> = triangles.iter().flatten().map(|&i| i64::from(i)).collect();
    Array2::from_shape_vec((triangles.len(), 3), flat)
        .expect("three indices per face")
        .into_pyarray(py)
}

/// Runs `work` on `threads` worker threads (all cores when `None`); the
/// results do not depend on the count.
fn with_threads<T: Send>(threads: Option<usize>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    match threads {
        None => Ok(work()),
        Some(0) => Err(option_error("threads must be at least 1")),
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map(|pool| pool.install(work))
            .map_err(option_error),
    }
}

/// `(V, F)`: vertices `(n, 3)` and faces `(m, 3)`.
type MeshArrays<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<i64>>);

/// A channel's IMFs `(k, n)` and residual `(n,)`.
type ChannelArrays<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<f64>>);

/// Reads a mesh file (OBJ, PLY, OFF, STL) into `(V, F)`: float64 `(n, 3)`
/// vertices and int64 `(m, 3)` faces, in the file's order. `weld` merges
/// vertices closer than it (needed for STL); the format follows the extension.
#[pyfunction]
#[pyo3(signature = (path, *, weld=None))]
fn load_mesh<'py>(py: Python<'py>, path: PathBuf, weld: Option<f64>) -> PyResult<MeshArrays<'py>> {
    let read = job::ReadOptions { format: None, weld };
    let (loaded, _) = py
        .allow_threads(|| job::read_soup(&path, &read))
        .map_err(job_error)?;
    Ok((
        points_array(py, &loaded.soup.positions),
        faces_array(py, &loaded.soup.triangles),
    ))
}

/// What [`check`] found.
#[pyclass(frozen, get_all, module = "empiquency")]
struct CheckReport {
    /// The mesh is a closed, manifold, connected genus-0 surface.
    ok: bool,
    /// The genus, where it is defined (one closed manifold component).
    genus: Option<i64>,
    /// Every reason the mesh is not a closed genus-0 surface, with element indices.
    problems: Vec<String>,
    /// `decompose` takes the mesh: an edge-manifold surface of any shape
    /// (decomposed on the surface when `ok` is false).
    decomposable: bool,
    /// The problems that stop `decompose` (a subset of `problems`).
    surface_problems: Vec<String>,
    /// Suspect but accepted features.
    warnings: Vec<String>,
    /// Vertex count.
    vertices: usize,
    /// Face count.
    faces: usize,
    /// Connected components.
    components: usize,
}

#[pymethods]
impl CheckReport {
    fn __repr__(&self) -> String {
        format!(
            "CheckReport(ok={}, genus={}, problems={:?})",
            if self.ok { "True" } else { "False" },
            self.genus
                .map_or_else(|| "None".to_owned(), |g| g.to_string()),
            self.problems
        )
    }
}

/// Checks a mesh the way `empiq check` does: `.ok` when it is a closed,
/// manifold, connected genus-0 surface, `.genus`, and `.problems` with the
/// indices of every offending vertex, edge or face. Takes `(V, F)` or a
/// trimesh object.
#[pyfunction]
#[pyo3(signature = (v, f=None))]
fn check<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
    f: Option<&Bound<'py, PyAny>>,
) -> PyResult<CheckReport> {
    let soup = soup_from(py, v, f)?;
    let report = py.allow_threads(|| facade::mesh::analyze(&soup));
    Ok(CheckReport {
        ok: report.is_sphere(),
        genus: report.genus,
        problems: report.problems.iter().map(ToString::to_string).collect(),
        decomposable: report.is_surface() && !report.is_triangle_soup(),
        surface_problems: report.surface_problems().map(ToString::to_string).collect(),
        warnings: report.warnings.iter().map(ToString::to_string).collect(),
        vertices: report.vertices,
        faces: report.faces,
        components: report.components,
    })
}

/// A closed genus-0 mesh from arrays, or a `MeshError` listing its problems.
fn sphere_mesh(soup: TriangleSoup) -> PyResult<SphereMesh> {
    SphereMesh::from_soup(soup).map_err(|e| MeshError::new_err(e.to_string()))
}

/// The parametrisation settings of the keywords, as the command line's flags
/// give them.
fn param_overrides(
    method: Option<&str>,
    relax: RelaxKeywords,
    sphere: Option<TriangleSoup>,
) -> PyResult<ParamOverrides> {
    Ok(ParamOverrides {
        method: parse_keyword(method)?,
        eta: relax.eta,
        max_iters: relax.max_iters,
        jacobi: relax.jacobi,
        relax_start: parse_keyword(relax.relax_start)?,
        sphere,
    })
}

/// The parametrisation options of the keywords, as the command line's flags
/// select them (a relaxation keyword with another method is refused).
fn param_options(
    method: Option<&str>,
    preset: Option<Preset>,
    relax: RelaxKeywords,
    sphere: Option<TriangleSoup>,
) -> PyResult<sphere::ParamOptions> {
    param_overrides(method, relax, sphere)?
        .options(preset)
        .map_err(option_error)
}

/// A keyword given as text (`"biharmonic"`), parsed as the command line parses it.
fn parse_keyword<T>(text: Option<&str>) -> PyResult<Option<T>>
where
    T: std::str::FromStr,
    T::Err: std::fmt::Display,
{
    text.map(str::parse).transpose().map_err(option_error)
}

/// The relaxation's keywords, `None` where not given.
struct RelaxKeywords<'a> {
    eta: Option<f64>,
    max_iters: Option<usize>,
    jacobi: bool,
    relax_start: Option<&'a str>,
}

/// How a sphere map was made and how good it is.
#[pyclass(frozen, get_all, module = "empiquency")]
struct ParamReport {
    /// The method whose result was returned (`conformal`, `tutte`, `relax`).
    method: String,
    /// Flipped triangles on the sphere: 0 for a bijective map.
    flips: usize,
    /// Mean angle distortion against the mesh, degrees.
    mean_angle_distortion_deg: f64,
    /// Largest angle distortion, degrees.
    max_angle_distortion_deg: f64,
    /// Mean |log| of the area ratio (sphere against mesh, each normalised).
    mean_log_area_ratio: f64,
    /// `relax`: sweeps; `conformal`/`tutte`: sparse solves.
    iterations: usize,
    /// Wall-clock seconds of the map.
    seconds: f64,
    /// Everything `empiq param --json` reports, diagnostics included.
    details: Py<PyAny>,
}

#[pymethods]
impl ParamReport {
    fn __repr__(&self) -> String {
        format!(
            "ParamReport(method={:?}, flips={}, mean_angle_distortion_deg={:.4})",
            self.method, self.flips, self.mean_angle_distortion_deg
        )
    }
}

/// Maps a closed genus-0 mesh onto the unit sphere. Returns `(S, report)`:
/// `S` is `(n, 3)` unit vectors in vertex order, `report` a `ParamReport`
/// (`.method`, `.flips`, 0 for a bijective map, the mean and max angle
/// distortion in degrees, and `.details`, the dict `empiq param --json`
/// prints). `method` is `conformal` (default), `relax` (the paper's), or
/// `tutte`.
#[pyfunction]
#[pyo3(signature = (v, f=None, *, method="conformal", eta=None, max_iters=None, jacobi=false, relax_start=None))]
// One argument per Python keyword, as the command line's flags.
#[allow(clippy::too_many_arguments)]
fn parametrize<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
    f: Option<&Bound<'py, PyAny>>,
    method: &str,
    eta: Option<f64>,
    max_iters: Option<usize>,
    jacobi: bool,
    relax_start: Option<&str>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, ParamReport)> {
    let soup = soup_from(py, v, f)?;
    let mesh = sphere_mesh(soup)?;
    if method == "external" {
        return Err(option_error(
            "method external takes a sphere you already have: pass it to decompose(sphere=S)",
        ));
    }
    let relax = RelaxKeywords {
        eta,
        max_iters,
        jacobi,
        relax_start,
    };
    let options = param_options(Some(method), None, relax, None)?;
    let map = py
        .allow_threads(|| sphere::parametrize(&mesh, &options))
        .map_err(|e| option_error(e.to_string()))?;
    let r = &map.report;
    let q = &r.quality;
    let report = ParamReport {
        method: r.method.to_string(),
        flips: q.flipped_triangles,
        mean_angle_distortion_deg: q.mean_angle_distortion_deg,
        max_angle_distortion_deg: q.max_angle_distortion_deg,
        mean_log_area_ratio: q.mean_log_area_ratio,
        iterations: r.iterations,
        seconds: r.seconds,
        details: json_to_python(py, &emq::param_report_json(r))?.unbind(),
    };
    Ok((points_array(py, &map.positions), report))
}

/// A JSON value as Python objects (dicts, lists, numbers, strings).
fn json_to_python<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?
        .call_method1("loads", (value.to_string(),))
}

/// The signal argument: a name (`radius`, `xyz`, `values:FILE`, `prop:NAME`)
/// or one value per vertex.
fn signal_source<'py>(py: Python<'py>, signal: &Bound<'py, PyAny>) -> PyResult<SignalSource> {
    if let Ok(name) = signal.extract::<String>() {
        let source: SignalSource = name.parse().map_err(option_error)?;
        if matches!(source, SignalSource::Property(_)) {
            return Err(option_error(
                "prop:NAME reads a PLY property of a mesh file; from Python, pass the values \
                 themselves as signal=array",
            ));
        }
        return Ok(source);
    }
    let values = as_float_array(py, signal)?;
    let values: PyReadonlyArray1<f64> = values.extract().map_err(|_| {
        option_error(
            "signal must be radius, xyz, values:FILE or a 1-D array of one value per vertex",
        )
    })?;
    Ok(SignalSource::Values {
        name: "values".to_owned(),
        values: values.as_array().to_vec(),
    })
}

/// Decomposes a closed genus-0 mesh into IMFs and a residual, with the
/// command line's options and defaults under the same names (`empiq decompose
/// --help`; `--envelope-laplacian` is `envelope_laplacian`). Returns a
/// `Decomposition`.
///
/// - `signal`: `"radius"` (default), `"xyz"`, `"values:FILE"` or an array of
///   one value per vertex.
/// - `envelope` (`biharmonic`), `domain` (`sphere`), `envelope_laplacian`,
///   `solver` (`auto`), `stop` (`cauchy:0.2`), `max_sifts` (100), `max_imfs`
///   (64), `imf_stop` (`coarser`), `max_memory` (bytes, or `"2G"`; default half
///   the RAM), `preset` (`"paper"`).
/// - `method`, `eta`, `max_iters`, `jacobi`, `relax_start`: the sphere map, as
///   in `parametrize`; or `sphere`, an `(n, 3)` array of your own.
/// - `threads`: worker threads (default all cores); results do not depend on it.
/// - `progress`: called as `progress(imf, sift, extrema)` before every sift.
///
/// The GIL is released while it runs; Ctrl-C stops it at the next sift with
/// `KeyboardInterrupt`.
#[pyfunction]
#[pyo3(signature = (
    v, f=None, *, signal=None, centre=None, envelope=None, domain=None, envelope_laplacian=None,
    solver=None, stop=None, max_sifts=None, max_imfs=None, imf_stop=None, max_memory=None,
    method=None, eta=None, max_iters=None, jacobi=false, relax_start=None, sphere=None,
    preset=None, ensemble=None, seed=None, ensemble_noise=None, threads=None, progress=None
))]
// One argument per Python keyword, as the command line's flags.
#[allow(clippy::too_many_arguments)]
fn decompose<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
    f: Option<&Bound<'py, PyAny>>,
    signal: Option<&Bound<'py, PyAny>>,
    centre: Option<(f64, f64, f64)>,
    envelope: Option<&str>,
    domain: Option<&str>,
    envelope_laplacian: Option<&str>,
    solver: Option<&str>,
    stop: Option<&str>,
    max_sifts: Option<u32>,
    max_imfs: Option<u32>,
    imf_stop: Option<&str>,
    max_memory: Option<&Bound<'py, PyAny>>,
    method: Option<&str>,
    eta: Option<f64>,
    max_iters: Option<usize>,
    jacobi: bool,
    relax_start: Option<&str>,
    sphere: Option<&Bound<'py, PyAny>>,
    preset: Option<&str>,
    ensemble: Option<&str>,
    seed: Option<u64>,
    ensemble_noise: Option<&str>,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Decomposition> {
    let soup = soup_from(py, v, f)?;
    let preset: Option<Preset> = preset
        .map(|p| p.parse().map_err(option_error))
        .transpose()?;
    let mut options = preset.map_or_else(Options::default, Options::preset);
    let sphere = match sphere {
        Some(s) => Some(TriangleSoup::new(
            points_from(py, s, "sphere")?,
            soup.triangles.clone(),
        )),
        None => None,
    };
    let relax = RelaxKeywords {
        eta,
        max_iters,
        jacobi,
        relax_start,
    };
    let param = param_overrides(method, relax, sphere)?;
    if let Some(signal) = signal {
        options.signal = signal_source(py, signal)?;
    }
    options.centre = centre.map(|(x, y, z)| Vec3::new(x, y, z));
    let max_memory = match max_memory {
        None => None,
        Some(limit) => Some(match limit.extract::<u64>() {
            Ok(b) => b,
            Err(_) => emd::parse_bytes(&limit.extract::<String>()?).map_err(option_error)?,
        }),
    };
    let overrides = EmdOverrides {
        envelope: parse_keyword(envelope)?,
        domain: parse_keyword(domain)?,
        laplacian: parse_keyword(envelope_laplacian)?,
        solver: parse_keyword(solver)?,
        stop: parse_keyword(stop)?,
        max_sifts,
        max_imfs,
        imf_stop: parse_keyword(imf_stop)?,
        max_memory,
        ensemble: parse_keyword(ensemble)?,
        seed,
        noise_density: parse_keyword(ensemble_noise)?,
    };
    options.sphere_settings = facade::overrides::sphere_settings(&overrides, &param);
    options.param = param.options(preset).map_err(option_error)?;
    options.emd = overrides.options(preset).map_err(option_error)?;
    let mut interrupt: Option<PyErr> = None;
    let result = py.allow_threads(|| {
        with_threads(threads, || {
            let mut observe = |event: &Event| {
                let Event::Sift(p) = event else {
                    return ControlFlow::Continue(());
                };
                Python::with_gil(|py| {
                    let outcome = py.check_signals().and_then(|()| match &progress {
                        Some(callback) => callback
                            .call1(py, (p.imf, p.sift, p.maxima + p.minima))
                            .map(drop),
                        None => Ok(()),
                    });
                    match outcome {
                        Ok(()) => ControlFlow::Continue(()),
                        Err(e) => {
                            interrupt = Some(e);
                            ControlFlow::Break(())
                        }
                    }
                })
            };
            job::decompose_soup(soup, "<arrays>", &options, Some(&mut observe))
                .and_then(|job| job.to_emq(None))
        })
    })?;
    match (result, interrupt) {
        (_, Some(e)) => Err(e),
        (Ok(file), None) => Ok(Decomposition::new(file)),
        (Err(e), None) => Err(job_error(e)),
    }
}

/// Reads an `.emq` file (written by `empiq decompose` or `Decomposition.save`).
#[pyfunction]
fn load(py: Python<'_>, path: PathBuf) -> PyResult<Decomposition> {
    let file = py
        .allow_threads(|| emq::read_emq(&path))
        .map_err(emq_error)?;
    Ok(Decomposition::new(file))
}

/// One channel of a decomposition: its IMFs `(k, n)`, finest first, and its
/// residual `(n,)`, read-only views of the result's memory.
#[pyclass(frozen, get_all, module = "empiquency")]
struct Channel {
    /// The channel's name (`radius`, `x`, `y`, `z`, `values`).
    name: String,
    /// IMFs, `(k, n)`, IMF 1 first.
    imfs: Py<PyArray2<f64>>,
    /// The residual, `(n,)`.
    residual: Py<PyArray1<f64>>,
}

#[pymethods]
impl Channel {
    fn __repr__(&self, py: Python<'_>) -> String {
        let k = self.imfs.bind(py).shape()[0];
        format!("Channel(name={:?}, imfs=({k}, n))", self.name)
    }
}

/// A decomposition: the IMFs and residual of every channel, the parameter
/// sphere, the options and the per-IMF table. Its arrays are read-only views
/// of its own memory. Save it with `save`, read it back with `load`.
#[pyclass(frozen, module = "empiquency")]
struct Decomposition {
    file: EmqFile,
    /// The mesh, validated once for `filter`.
    mesh: OnceLock<Result<SurfaceMesh, String>>,
}

impl Decomposition {
    fn new(file: EmqFile) -> Self {
        Self {
            file,
            mesh: OnceLock::new(),
        }
    }
}

/// Makes a numpy view read-only.
fn read_only<T: numpy::Element, D: numpy::ndarray::Dimension>(
    array: &Bound<'_, numpy::PyArray<T, D>>,
) -> PyResult<()> {
    let keywords = PyDict::new(array.py());
    keywords.set_item("write", false)?;
    array.call_method("setflags", (), Some(&keywords))?;
    Ok(())
}

/// Channel `c`'s IMFs and residual as read-only views owned by `owner`.
fn channel_views<'py>(owner: &Bound<'py, Decomposition>, c: usize) -> PyResult<ChannelArrays<'py>> {
    let channel = &owner.get().file.channels[c];
    let (k, n) = (channel.imf_count(), channel.vertex_count());
    let imfs = ArrayView2::from_shape((k, n), &channel.imfs).map_err(option_error)?;
    let residual = ArrayView1::from(&channel.residual[..]);
    // SAFETY: the arrays live in `owner`, a frozen pyclass (no method can
    // mutate or move them), and numpy keeps `owner` alive as the views' base
    // for as long as any view exists; the views are made read-only below.
    let (imfs, residual) = unsafe {
        (
            PyArray2::borrow_from_array(&imfs, owner.clone().into_any()),
            PyArray1::borrow_from_array(&residual, owner.clone().into_any()),
        )
    };
    read_only(&imfs)?;
    read_only(&residual)?;
    Ok((imfs, residual))
}

/// The `imfs` argument: IMF numbers from 1, or a selection in the command
/// line's syntax (`"2.."`, `"1-3,5"`).
enum ImfsArg {
    Numbers(Vec<usize>),
    Text(String),
}

fn imfs_arg(imfs: Option<&Bound<'_, PyAny>>) -> PyResult<Option<ImfsArg>> {
    let Some(x) = imfs else { return Ok(None) };
    if let Ok(text) = x.extract::<String>() {
        return Ok(Some(ImfsArg::Text(text)));
    }
    x.extract::<Vec<usize>>()
        .map(|v| Some(ImfsArg::Numbers(v)))
        .map_err(|_| {
            option_error("imfs must be IMF numbers from 1 (a list) or a selection such as \"2..\"")
        })
}

/// `gains`: a dict {imf: gain}, one gain per IMF, or the command line's
/// `"1=2,2=1.5"`.
enum GainsArg {
    Map(Vec<(usize, f64)>),
    List(Vec<f64>),
    Text(String),
}

fn gains_arg(gains: Option<&Bound<'_, PyAny>>) -> PyResult<Option<GainsArg>> {
    let Some(g) = gains else { return Ok(None) };
    if let Ok(text) = g.extract::<String>() {
        return Ok(Some(GainsArg::Text(text)));
    }
    if let Ok(dict) = g.downcast::<PyDict>() {
        let mut pairs = Vec::new();
        for (key, value) in dict.iter() {
            pairs.push((key.extract::<usize>()?, value.extract::<f64>()?));
        }
        pairs.sort_by_key(|p| p.0);
        return Ok(Some(GainsArg::Map(pairs)));
    }
    g.extract::<Vec<f64>>()
        .map(|v| Some(GainsArg::List(v)))
        .map_err(|_| {
            option_error("gains must be a dict {imf: gain}, one gain per IMF, or \"1=2,2=1.5\"")
        })
}

/// Per channel (`count`), the gains of its IMFs: 1 for the chosen ones (all
/// when `imfs` is `None`), 0 for the others, then `gains` on top. A selection
/// in text is read as the command line reads it, and its notes (a clamped
/// range) become Python warnings.
fn channel_gains(
    py: Python<'_>,
    count: &selection::Count,
    imfs: Option<&ImfsArg>,
    gains: Option<&GainsArg>,
) -> PyResult<Vec<f64>> {
    let k = count.k;
    let beyond = |i: usize| {
        option_error(format!(
            "IMF {i} does not exist: {} (numbered from 1)",
            count.has()
        ))
    };
    let mut notes = Vec::new();
    let mut out = match imfs {
        None => vec![1.0; k],
        Some(ImfsArg::Numbers(list)) => {
            let mut g = vec![0.0; k];
            for &i in list {
                if i == 0 || i > k {
                    return Err(beyond(i));
                }
                g[i - 1] = 1.0;
            }
            g
        }
        Some(ImfsArg::Text(text)) => {
            let chosen = selection::parse_selection("imfs", text, count).map_err(option_error)?;
            notes.extend(chosen.notes);
            chosen
                .mask
                .iter()
                .map(|&on| f64::from(u8::from(on)))
                .collect()
        }
    };
    match gains {
        None => {}
        Some(GainsArg::Map(map)) => {
            for &(i, gain) in map {
                if i == 0 || i > k {
                    return Err(beyond(i));
                }
                out[i - 1] *= gain;
            }
        }
        Some(GainsArg::List(list)) => {
            if list.len() != k {
                return Err(option_error(format!(
                    "{} gains, but {}: give one per IMF, or a dict {{imf: gain}}",
                    list.len(),
                    count.has()
                )));
            }
            for (o, g) in out.iter_mut().zip(list) {
                *o *= g;
            }
        }
        Some(GainsArg::Text(text)) => {
            let (g, n) = selection::parse_gains(text, count).map_err(option_error)?;
            notes.extend(n);
            for (o, g) in out.iter_mut().zip(g) {
                *o *= g;
            }
        }
    }
    let warn = py.import("warnings")?;
    for note in notes {
        warn.call_method1("warn", (note,))?;
    }
    Ok(out)
}

#[pymethods]
impl Decomposition {
    /// IMFs `(k, n)`, IMF 1 (finest) first: a read-only view, no copy. For
    /// the three channels of `xyz`, whose IMF counts differ, use `channels`.
    #[getter]
    fn imfs<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let file = &slf.get().file;
        if file.channels.len() != 1 {
            return Err(OptionError::new_err(format!(
                "this decomposition has {} channels ({}), each with its own IMFs: use \
                 .channels[name].imfs",
                file.channels.len(),
                file.channels
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
        Ok(channel_views(slf, 0)?.0)
    }

    /// The residual `(n,)` (single-channel signals; see `imfs`).
    #[getter]
    fn residual<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Self::imfs(slf)?;
        Ok(channel_views(slf, 0)?.1)
    }

    /// `{name: Channel}`, in channel order.
    #[getter]
    fn channels<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let out = PyDict::new(slf.py());
        for (c, channel) in slf.get().file.channels.iter().enumerate() {
            let (imfs, residual) = channel_views(slf, c)?;
            out.set_item(
                &channel.name,
                Channel {
                    name: channel.name.clone(),
                    imfs: imfs.unbind(),
                    residual: residual.unbind(),
                },
            )?;
        }
        Ok(out)
    }

    /// The parameter sphere, `(n, 3)` unit vectors (a copy); `None` for a
    /// mesh that is not a closed genus-0 surface, decomposed on the surface.
    #[getter]
    fn sphere<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        self.file
            .has_sphere()
            .then(|| points_array(py, &self.file.sphere))
    }

    /// The mesh's vertices `(n, 3)` (a copy).
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        points_array(py, &self.file.positions)
    }

    /// The mesh's faces `(m, 3)` (a copy).
    #[getter]
    fn faces<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<i64>> {
        faces_array(py, &self.file.triangles)
    }

    /// The per-IMF table, the options, the sphere's quality and the
    /// provenance: the dict that `empiq info --json` prints.
    #[getter]
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_to_python(py, &emq::summary_json(&self.file))
    }

    /// The mesh rebuilt from chosen or weighted IMFs, `(n, 3)` vertices:
    /// Σ g_k·IMF_k + residual·r per channel, as `empiq reconstruct`. `imfs`
    /// lists the IMFs to keep (numbered from 1; default all), `gains` weights
    /// them ({imf: gain} or one per IMF), `residual` weights the residual.
    /// With every gain 1 it returns the input mesh to rounding. Signals that
    /// are not positions (values) raise `OptionError`.
    #[pyo3(signature = (imfs=None, gains=None, residual=1.0))]
    fn reconstruct<'py>(
        &self,
        py: Python<'py>,
        imfs: Option<&Bound<'py, PyAny>>,
        gains: Option<&Bound<'py, PyAny>>,
        residual: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let imfs = imfs_arg(imfs)?;
        let gains = gains_arg(gains)?;
        let file = &self.file;
        let mut sums = Vec::with_capacity(file.channels.len());
        for (c, channel) in file.channels.iter().enumerate() {
            let count = selection::Count::of_channel(file, c);
            let g = channel_gains(py, &count, imfs.as_ref(), gains.as_ref())?;
            sums.push(channel.weighted_sum(&g, residual).map_err(emq_error)?);
        }
        let slices: Vec<&[f64]> = sums.iter().map(Vec::as_slice).collect();
        let positions = file
            .rebuild_positions(&slices)
            .map_err(|e| option_error(e.to_string()))?;
        Ok(points_array(py, &positions))
    }

    /// Feature-preserving smoothing, as `empiq filter`: the chosen IMFs
    /// (numbered from 1; default the finest six that exist) smoothed by
    /// `laplacian` steps of f ← f + lam·(mean of the 1-ring − f), the others
    /// and the residual kept. Returns `(n, 3)` vertices.
    #[pyo3(signature = (imfs=None, laplacian=10, lam=0.5))]
    fn filter<'py>(
        &self,
        py: Python<'py>,
        imfs: Option<&Bound<'py, PyAny>>,
        laplacian: usize,
        lam: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let imfs = imfs_arg(imfs)?;
        let file = &self.file;
        let mesh = self
            .mesh
            .get_or_init(|| file.to_surface_mesh().map_err(|e| e.to_string()))
            .as_ref()
            .map_err(|e| EmqError::new_err(e.clone()))?;
        let mut chosen = Vec::with_capacity(file.channels.len());
        for c in 0..file.channels.len() {
            let count = selection::Count::of_channel(file, c);
            let mask = match &imfs {
                None => selection::Selection::finest(facade::filter::DEFAULT_FINEST, count.k).mask,
                Some(arg) => channel_gains(py, &count, Some(arg), None)?
                    .iter()
                    .map(|&g| g == 1.0)
                    .collect(),
            };
            chosen.push(mask);
        }
        let smoothing = Smoothing {
            iterations: laplacian,
            lambda: lam,
        };
        let positions = py
            .allow_threads(|| smooth_imfs(file, mesh, &chosen, smoothing))
            .map_err(job_error)?;
        Ok(points_array(py, &positions))
    }

    /// Writes the decomposition as an `.emq` file (atomically), the format the
    /// command line reads.
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        py.allow_threads(|| emq::write_emq(&path, &self.file))
            .map_err(emq_error)
    }

    /// Number of IMFs of each channel, in channel order.
    #[getter]
    fn imf_counts(&self) -> Vec<usize> {
        self.file.channels.iter().map(|c| c.imf_count()).collect()
    }

    fn __repr__(&self) -> String {
        let channels: Vec<String> = self
            .file
            .channels
            .iter()
            .map(|c| format!("{}: {} IMFs", c.name, c.imf_count()))
            .collect();
        format!(
            "Decomposition({} vertices; {})",
            self.file.vertex_count(),
            channels.join(", ")
        )
    }
}

/// Empirical mode decomposition of triangle meshes: detail layers (IMFs) and a
/// residual that sum back to the shape, with numpy arrays in and out and the
/// same `.emq` files as the `empiq` command line.
#[pymodule]
fn empiquency(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("MeshError", py.get_type::<MeshError>())?;
    m.add("FormatError", py.get_type::<FormatError>())?;
    m.add("OptionError", py.get_type::<OptionError>())?;
    m.add("EmqError", py.get_type::<EmqError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(load_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(parametrize, m)?)?;
    m.add_function(wrap_pyfunction!(decompose, m)?)?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_class::<Decomposition>()?;
    m.add_class::<Channel>()?;
    m.add_class::<CheckReport>()?;
    m.add_class::<ParamReport>()?;
    Ok(())
}
