//! The whole job as one call: read a mesh file, validate it, map it onto the
//! sphere, build the signal and decompose it, with the command line's defaults.
//!
//! Why a module of its own: every front end (the `empiq` command line, the Python
//! package, a viewer) runs the same sequence with the same checks and the same
//! error messages, so the sequence lives once, here, and the front ends only
//! translate their arguments into [`Options`] and display [`Event`]s.
//!
//! ```no_run
//! use empiquency::job::{Options, decompose_file};
//!
//! let job = decompose_file("bunny.obj", &Options::default(), None)?;
//! job.save("bunny.emq")?;
//! // Exaggerate the finest IMF, keep the others and the residual.
//! let gains: Vec<f64> = (0..job.imf_count()).map(|k| if k == 0 { 2.0 } else { 1.0 }).collect();
//! let enhanced = job.reconstruct(&gains, 1.0)?;
//! empiquency::io::write_mesh("enhanced.ply", &enhanced, &Default::default())?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use empiq_emd::{
    Decomposer, Decomposition, Domain, EmdError, EmdOptions, Progress, Signal, SolverChoice,
    SurfaceDecomposer,
};
use empiq_emq::{EmqError, EmqFile, Provenance, SignalDescriptor};
use empiq_io::{IoError, LoadedMesh, MeshFormat};
use empiq_mesh::{SphereMesh, SurfaceMesh, TriangleSoup, ValidMesh, Vec3, WeldReport};
use empiq_sphere::{ParamError, ParamOptions, RelaxOptions, SphericalParametrization};

/// A named set of options, each overridable afterwards.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Preset {
    /// Every setting of the mesh-EMD paper: the damped relaxation onto the sphere
    /// (`Method::Relax`), then [`EmdOptions::paper`] (Kriging envelopes,
    /// `rms-mean:0.01`, 100 sifts, 11 IMFs, the `extrema` IMF rule).
    Paper,
}

impl Preset {
    /// Every preset, in documentation order.
    pub const ALL: [Preset; 1] = [Preset::Paper];

    /// The name written to `.emq` files and typed on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper => "paper",
        }
    }

    /// The parametrisation it takes: the paper's damped relaxation.
    pub fn param_options(self) -> ParamOptions {
        match self {
            Self::Paper => ParamOptions::Relax(RelaxOptions::default()),
        }
    }

    /// The decomposition options it starts from.
    pub fn emd_options(self) -> EmdOptions {
        match self {
            Self::Paper => EmdOptions::paper(),
        }
    }
}

impl std::fmt::Display for Preset {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Preset {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| format!("unknown preset {s:?}: expected paper"))
    }
}

/// How to read the mesh file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadOptions {
    /// Read as this format instead of guessing from the extension.
    pub format: Option<MeshFormat>,
    /// Merge vertices within this distance (0: equal coordinates) before
    /// validating; needed for STL triangle soups. `None`: no welding.
    pub weld: Option<f64>,
}

/// Which per-vertex scalar(s) to decompose.
#[derive(Clone, Debug, PartialEq)]
pub enum SignalSource {
    /// Distance from the centre ([`Options::centre`], or the area-weighted
    /// surface centroid): the paper's signal.
    Radius,
    /// The coordinates x, y and z, as three channels.
    Xyz,
    /// Given values, one per vertex in the file's vertex order.
    Values {
        /// The channel's name.
        name: String,
        /// One value per vertex.
        values: Vec<f64>,
    },
    /// Values read from a text file: one finite number per non-empty line, in
    /// vertex order (`#` starts a comment line); the channel is named after the file.
    ValuesFile(PathBuf),
    /// A named per-vertex property of the input file (PLY).
    Property(String),
}

/// `radius`, `xyz`, `values:FILE` or `prop:NAME`, as `--signal` takes it.
impl std::str::FromStr for SignalSource {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "radius" => Ok(SignalSource::Radius),
            "xyz" => Ok(SignalSource::Xyz),
            _ => {
                if let Some(file) = s.strip_prefix("values:").filter(|f| !f.is_empty()) {
                    Ok(SignalSource::ValuesFile(PathBuf::from(file)))
                } else if let Some(name) = s.strip_prefix("prop:").filter(|n| !n.is_empty()) {
                    Ok(SignalSource::Property(name.to_owned()))
                } else {
                    Err(format!(
                        "unknown signal {s:?}: expected radius, xyz, values:FILE or prop:NAME"
                    ))
                }
            }
        }
    }
}

/// Parses `x,y,z` (finite numbers), as `--centre` takes it.
pub fn parse_centre(s: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("expected x,y,z, got {s:?}"));
    }
    let mut c = [0.0; 3];
    for (slot, part) in c.iter_mut().zip(&parts) {
        *slot = part
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("{part:?} is not a finite number"))?;
    }
    Ok(Vec3::new(c[0], c[1], c[2]))
}

/// Everything the job takes. `Options::default()` is the command line's default.
#[derive(Clone, Debug)]
pub struct Options {
    /// How to read the file.
    pub read: ReadOptions,
    /// How to map the mesh onto the sphere.
    pub param: ParamOptions,
    /// Which signal.
    pub signal: SignalSource,
    /// The centre of the radius signal; `None`: the area-weighted surface centroid.
    pub centre: Option<Vec3>,
    /// How to decompose. Its envelope's memory limit
    /// ([`empiq_emd::BiharmonicOptions::max_memory`],
    /// [`empiq_emd::DenseOptions::max_extrema`]) refuses a run; it never changes it.
    pub emd: EmdOptions,
    /// The preset these options came from, recorded in the `.emq` file.
    pub preset: Option<Preset>,
    /// The settings given that need a parameter sphere, as the front end
    /// names them (`method`, `sphere`, `domain sphere`;
    /// [`crate::overrides::sphere_settings`]). A mesh without a sphere refuses
    /// them; when none is given, such a mesh is decomposed on the surface.
    pub sphere_settings: Vec<String>,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            read: ReadOptions::default(),
            param: ParamOptions::default(),
            signal: SignalSource::Radius,
            centre: None,
            emd: EmdOptions::default().with_memory_limit(default_memory_limit()),
            preset: None,
            sphere_settings: Vec::new(),
        }
    }
}

impl Options {
    /// The options of a preset, with the default memory limit.
    pub fn preset(preset: Preset) -> Self {
        let defaults = Self::default();
        Self {
            param: preset.param_options(),
            emd: preset
                .emd_options()
                .with_memory_limit(default_memory_limit()),
            preset: Some(preset),
            ..defaults
        }
    }
}

/// Half the physical memory (from `/proc/meminfo`), or 4 GiB where it is unknown:
/// the default memory limit. A limit only refuses, so the output never depends on it.
pub fn default_memory_limit() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|l| l.starts_with("MemTotal:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<u64>().ok())
        })
        .map_or(4 << 30, |kb| kb * 1024 / 2)
}

/// Receives the job's [`Event`]s; [`ControlFlow::Break`] stops the job with
/// [`Error::Cancelled`].
pub type Observer<'a> = &'a mut dyn FnMut(&Event) -> ControlFlow<()>;

/// What the job reports as it goes, for a progress display.
#[derive(Debug)]
pub enum Event<'a> {
    /// The mesh is read and validated and the signal built: what the run will
    /// work on, for an estimate of its cost.
    Ready {
        /// Vertices of the validated mesh.
        vertices: usize,
        /// Channels of the signal.
        channels: usize,
        /// For a dense envelope (Kriging, RBF): the most extrema of any channel's
        /// signal, which sets its first matrix; `None` for the biharmonic one.
        dense_extrema: Option<usize>,
    },
    /// A phase begins: "parametrising onto the sphere", "preparing the envelopes".
    Phase(&'static str),
    /// The biharmonic solver was chosen, with its predicted memory.
    Solver(SolverChoice),
    /// A sift is about to run.
    Sift(&'a Progress),
    /// Something suspect that does not stop the job (a folded sphere).
    Warning(String),
    /// A choice the job made that the user should know of (decomposing a mesh
    /// without a sphere on the surface, a fallback to another domain), also
    /// recorded in the result.
    Note(String),
}

/// Why the job failed. Every variant names the file and, where the layer gives
/// one, the element (vertex, face, line, byte).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The mesh file could not be read or parsed.
    #[error(transparent)]
    Read(#[from] IoError),
    /// The mesh is not an edge-manifold surface, or has bad coordinates or
    /// faces (or, for the commands that need a sphere, is not closed genus 0).
    #[error("{}: {source}{hint}", path.display())]
    Mesh {
        /// The mesh file.
        path: PathBuf,
        /// What validation found.
        #[source]
        source: empiq_mesh::ValidationError,
        /// A suggestion, or "".
        hint: &'static str,
    },
    /// The spherical parametrisation failed.
    #[error("{}: {source}", path.display())]
    Param {
        /// The mesh file.
        path: PathBuf,
        /// What failed.
        #[source]
        source: ParamError,
    },
    /// The signal or the decomposition failed, or was refused by a limit.
    #[error("{}: {source}", path.display())]
    Decompose {
        /// The mesh file.
        path: PathBuf,
        /// What failed.
        #[source]
        source: EmdError,
    },
    /// The options cannot run on this input (a missing property, a folded sphere
    /// under the paper preset, a dense envelope over the memory limit).
    #[error("{}: {message}", path.display())]
    Refused {
        /// The mesh file.
        path: PathBuf,
        /// What is wrong and what would work.
        message: String,
    },
    /// Assembling, writing or reading the `.emq` file failed.
    #[error(transparent)]
    Emq(#[from] EmqError),
    /// The observer asked the job to stop (an interrupt).
    #[error("cancelled")]
    Cancelled,
    /// An IMF selection that cannot be read, or that names a missing IMF.
    #[error(transparent)]
    Selection(#[from] crate::selection::SelectionError),
    /// A setting the chosen envelope or method does not take.
    #[error(transparent)]
    Option(#[from] crate::overrides::OptionError),
}

impl Error {
    /// A request that the decomposition in `file` cannot satisfy, named by the
    /// file it came from.
    pub(crate) fn refused_by(file: &EmqFile, message: String) -> Self {
        Error::Refused {
            path: file
                .provenance
                .input_file
                .clone()
                .unwrap_or_default()
                .into(),
            message,
        }
    }

    /// Whether the input or the options are at fault (the command line exits
    /// with 2), rather than the operating system (exit 1).
    pub fn is_invalid_input(&self) -> bool {
        !matches!(
            self,
            Error::Read(IoError::Io { .. }) | Error::Emq(EmqError::Io { .. }) | Error::Cancelled
        )
    }
}

/// A mesh file read and validated, with what was read beside the mesh.
pub struct ReadMesh {
    /// The validated mesh.
    pub mesh: SphereMesh,
    /// What the reader returned (the soup is the welded one when welding was asked for).
    pub loaded: LoadedMesh,
    /// What welding did, when asked for.
    pub weld: Option<WeldReport>,
}

/// Reads (and welds, when asked) without validating.
pub fn read_soup(
    path: &Path,
    read: &ReadOptions,
) -> Result<(LoadedMesh, Option<WeldReport>), Error> {
    let mut loaded = match read.format {
        Some(format) => empiq_io::read_mesh_as(path, format)?,
        None => empiq_io::read_mesh(path)?,
    };
    let weld = match read.weld {
        None => None,
        Some(eps) if eps >= 0.0 && eps.is_finite() => {
            let (soup, report) = empiq_mesh::weld(&loaded.soup, eps);
            loaded.soup = soup;
            Some(report)
        }
        Some(eps) => {
            return Err(Error::Refused {
                path: path.to_path_buf(),
                message: format!("welding needs a finite epsilon of at least 0, not {eps}"),
            });
        }
    };
    Ok((loaded, weld))
}

/// Reads, welds when asked, and validates into a closed genus-0 mesh.
pub fn read_mesh(path: &Path, read: &ReadOptions) -> Result<ReadMesh, Error> {
    let (loaded, weld) = read_soup(path, read)?;
    let mesh = SphereMesh::from_soup(loaded.soup.clone()).map_err(|source| Error::Mesh {
        path: path.to_path_buf(),
        source,
        hint: stl_hint(&loaded, read),
    })?;
    Ok(ReadMesh { mesh, loaded, weld })
}

/// The hint after a validation error of an STL file read without welding.
fn stl_hint(loaded: &LoadedMesh, read: &ReadOptions) -> &'static str {
    if loaded.format == MeshFormat::Stl && read.weld.is_none() {
        " (an STL file is a triangle soup: weld it)"
    } else {
        ""
    }
}

/// Validates a soup for the job, once: as a closed genus-0 surface if it is
/// one, else as an edge-manifold surface ([`ValidMesh::from_soup`]). The
/// error names `path` and lists only the problems that leave no operator
/// defined; `hint` follows it.
fn validated(path: &Path, soup: TriangleSoup, hint: &'static str) -> Result<ValidMesh, Error> {
    ValidMesh::from_soup(soup).map_err(|source| Error::Mesh {
        path: path.to_path_buf(),
        source,
        hint,
    })
}

/// Builds the signal of a validated mesh read from `loaded`.
pub fn build_signal(
    path: &Path,
    mesh: &SurfaceMesh,
    loaded: &LoadedMesh,
    source: &SignalSource,
    centre: Option<Vec3>,
) -> Result<Signal, Error> {
    let failed = |source| Error::Decompose {
        path: path.to_path_buf(),
        source,
    };
    match source {
        SignalSource::Radius => Signal::radius(mesh, centre).map_err(failed),
        SignalSource::Xyz => Ok(Signal::xyz(mesh)),
        SignalSource::Values { name, values } => {
            Signal::values(mesh, name, values.clone()).map_err(failed)
        }
        SignalSource::ValuesFile(file) => {
            let values = read_values(file, mesh.vertex_count())?;
            let name = file
                .file_stem()
                .map_or("values".into(), |s| s.to_string_lossy());
            Signal::values(mesh, &name, values).map_err(failed)
        }
        SignalSource::Property(name) => {
            let values = loaded.vertex_property(name).ok_or_else(|| {
                let known: Vec<&str> = loaded
                    .vertex_properties
                    .iter()
                    .map(|p| p.name.as_str())
                    .collect();
                Error::Refused {
                    path: path.to_path_buf(),
                    message: format!(
                        "the mesh has no vertex property {name:?} (it has: {})",
                        if known.is_empty() {
                            "none".to_owned()
                        } else {
                            known.join(", ")
                        }
                    ),
                }
            })?;
            Signal::values(mesh, name, values.to_vec()).map_err(failed)
        }
    }
}

/// Reads one finite f64 per non-empty line (`#` lines are comments); the count
/// must equal the vertex count. Errors name the file and the line.
pub fn read_values(path: &Path, vertex_count: usize) -> Result<Vec<f64>, Error> {
    let text = std::fs::read_to_string(path).map_err(|source| IoError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let refused = |message: String| Error::Refused {
        path: path.to_path_buf(),
        message,
    };
    let mut values = Vec::with_capacity(vertex_count.min(text.len() / 2 + 1));
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let v: f64 = line
            .parse()
            .map_err(|_| refused(format!("line {}: {line:?} is not a number", i + 1)))?;
        if !v.is_finite() {
            return Err(refused(format!("line {}: the value is not finite", i + 1)));
        }
        values.push(v);
    }
    if values.len() != vertex_count {
        return Err(refused(format!(
            "{} values for a mesh of {vertex_count} vertices",
            values.len()
        )));
    }
    Ok(values)
}

/// Everything a job produced: the mesh, its sphere, the signal and one
/// decomposition per channel.
pub struct Job {
    /// The validated mesh.
    pub mesh: SurfaceMesh,
    /// The file as read.
    pub loaded: LoadedMesh,
    /// The parameter sphere; `None` for a mesh that is not a closed genus-0
    /// surface, which was decomposed on the surface.
    pub param: Option<SphericalParametrization>,
    /// The signal and how to rebuild positions from it.
    pub signal: Signal,
    /// One decomposition per channel.
    pub decompositions: Vec<Decomposition>,
    /// The preset the options came from.
    pub preset: Option<Preset>,
}

/// Runs the whole job on a mesh file: read, validate, parametrise, build the
/// signal, decompose (a mesh that is not closed genus 0 skips the
/// parametrisation and is decomposed on the surface, see [`ValidMesh`]). `observer` receives [`Event`]s as it goes; returning
/// [`ControlFlow::Break`] stops the job with [`Error::Cancelled`] (before the
/// next step, or before the next sift).
pub fn decompose_file(
    path: impl AsRef<Path>,
    options: &Options,
    observer: Option<Observer<'_>>,
) -> Result<Job, Error> {
    let path = path.as_ref();
    let (loaded, _) = read_soup(path, &options.read)?;
    let mesh = validated(path, loaded.soup.clone(), stl_hint(&loaded, &options.read))?;
    decompose_loaded(path, mesh, loaded, options, observer)
}

/// Runs the job on a mesh in memory (a front end's arrays): validate,
/// parametrise, build the signal, decompose, as [`decompose_file`] does after
/// reading. `name` stands for the file in error messages and is not recorded as
/// an input file. The soup carries no vertex properties, so `prop:` signals are
/// refused; [`Options::read`] does not apply.
pub fn decompose_soup(
    soup: TriangleSoup,
    name: &str,
    options: &Options,
    observer: Option<Observer<'_>>,
) -> Result<Job, Error> {
    let path = Path::new(name);
    let mesh = validated(path, soup.clone(), "")?;
    let loaded = LoadedMesh {
        soup,
        vertex_properties: Vec::new(),
        colors: None,
        format: MeshFormat::Ply,
        path: None,
    };
    decompose_loaded(path, mesh, loaded, options, observer)
}

/// The job after reading: `path` names the input in errors.
fn decompose_loaded(
    path: &Path,
    mesh: ValidMesh,
    loaded: LoadedMesh,
    options: &Options,
    observer: Option<Observer<'_>>,
) -> Result<Job, Error> {
    let mut quiet = |_: &Event| ControlFlow::Continue(());
    let observer: Observer<'_> = match observer {
        Some(o) => o,
        None => &mut quiet,
    };
    // Events between the steps stop the job at once; a sift's sets the flag the
    // decomposer reads before it runs.
    let cancel = Arc::new(AtomicBool::new(false));
    let mut observe = |event: &Event| -> Result<(), Error> {
        match observer(event) {
            ControlFlow::Continue(()) => Ok(()),
            ControlFlow::Break(()) => {
                cancel.store(true, Ordering::Relaxed);
                Err(Error::Cancelled)
            }
        }
    };
    let refused = |message: String| Error::Refused {
        path: path.to_path_buf(),
        message,
    };
    let decompose_failed = |source| match source {
        EmdError::Cancelled => Error::Cancelled,
        source => Error::Decompose {
            path: path.to_path_buf(),
            source,
        },
    };
    let signal = build_signal(
        path,
        mesh.surface(),
        &loaded,
        &options.signal,
        options.centre,
    )?;

    let (mesh, param, decompositions) = match mesh {
        ValidMesh::Sphere(mesh) => {
            let dense_extrema =
                refuse_oversized_dense_envelopes(path, &mesh, &signal, &options.emd)?;
            observe(&Event::Ready {
                vertices: mesh.vertex_count(),
                channels: signal.channels.len(),
                dense_extrema,
            })?;
            observe(&Event::Phase("parametrising onto the sphere"))?;
            let param = empiq_sphere::parametrize(&mesh, &options.param).map_err(|source| {
                Error::Param {
                    path: path.to_path_buf(),
                    source,
                }
            })?;
            let flips = param.report.quality.flipped_triangles;
            if flips > 0 && options.preset.is_some() {
                return Err(refused(format!(
                    "the {} map ended with {flips} flipped triangles after {} sweeps; Kriging on \
                     a folded sphere is meaningless, so the paper preset does not sift on it: \
                     use --method conformal (fold-free) beside --preset paper",
                    param.report.method, param.report.iterations
                )));
            }
            if flips > 0 {
                observe(&Event::Warning(format!(
                    "the parameter sphere has {flips} flipped triangles ({} method)",
                    param.report.method
                )))?;
            }
            observe(&Event::Phase("preparing the envelopes"))?;
            let mut decomposer =
                Decomposer::new(&mesh, &param.positions, &options.emd).map_err(decompose_failed)?;
            decomposer.set_cancel_flag(cancel.clone());
            let decompositions =
                sift_channels(&mut observe, decomposer.solver_choice(), |progress| {
                    decomposer.decompose_signal(&signal, progress)
                })?
                .map_err(decompose_failed)?;
            if let Some(fallback) = decompositions.iter().find_map(|d| d.fallback.as_deref()) {
                observe(&Event::Note(fallback.to_owned()))?;
            }
            (mesh.into_surface(), Some(param), decompositions)
        }
        ValidMesh::Surface(mesh) => {
            let emd = surface_options(&mesh, options).map_err(refused)?;
            observe(&Event::Ready {
                vertices: mesh.vertex_count(),
                channels: signal.channels.len(),
                dense_extrema: None,
            })?;
            observe(&Event::Note(format!(
                "the mesh is not a closed genus-0 surface ({}): it has no parameter sphere, so \
                 it is decomposed on the surface, each component on its own",
                mesh.shape()
            )))?;
            observe(&Event::Phase("preparing the envelopes"))?;
            let mut decomposer = SurfaceDecomposer::new(&mesh, &emd).map_err(decompose_failed)?;
            decomposer.set_cancel_flag(cancel.clone());
            let decompositions =
                sift_channels(&mut observe, decomposer.solver_choice(), |progress| {
                    decomposer.decompose_signal(&signal, progress)
                })?
                .map_err(decompose_failed)?;
            (mesh, None, decompositions)
        }
    };
    Ok(Job {
        mesh,
        loaded,
        param,
        signal,
        decompositions,
        preset: options.preset,
    })
}

/// The sifting either decomposer shares: the solver it chose, then every
/// channel with an event before each sift. A refusal of a sift event raises
/// the cancel flag (in `observe`), and the decomposer stops before the sift;
/// the outer error is a refused solver event.
fn sift_channels(
    observe: &mut dyn FnMut(&Event) -> Result<(), Error>,
    solver: Option<SolverChoice>,
    decompose: impl FnOnce(&mut dyn FnMut(&Progress)) -> Result<Vec<Decomposition>, EmdError>,
) -> Result<Result<Vec<Decomposition>, EmdError>, Error> {
    if let Some(choice) = solver {
        observe(&Event::Solver(choice))?;
    }
    Ok(decompose(&mut |p| {
        let _ = observe(&Event::Sift(p));
    }))
}

/// The decomposition options of a mesh without a sphere: the biharmonic
/// envelope moved to the surface domain. Settings that need the sphere (the
/// dense envelopes, which measure great-circle distances on it, and those in
/// [`Options::sphere_settings`]) are refused, naming the mesh's shape, and so
/// is a triangle soup whose faces share no vertex (every face a component, a
/// file to weld).
fn surface_options(mesh: &SurfaceMesh, options: &Options) -> Result<EmdOptions, String> {
    if mesh.is_triangle_soup() {
        return Err(format!(
            "each of the {} faces is a component of its own: the file is a triangle soup (as \
             STL files are), whose faces share no vertex; weld it (--weld) to join them",
            mesh.face_count()
        ));
    }
    let no_sphere = format!(
        "the mesh is not a closed genus-0 surface ({}), so it has no parameter sphere",
        mesh.shape()
    );
    if !options.sphere_settings.is_empty() {
        return Err(format!(
            "{no_sphere}, which the sphere settings given ({}) need: leave them out to \
             decompose on the surface",
            options.sphere_settings.join(", ")
        ));
    }
    let mut emd = options.emd.clone();
    match emd.envelope.biharmonic_mut() {
        Some(b) => b.domain = Domain::Surface,
        None => {
            return Err(format!(
                "{no_sphere}; the {} envelope measures great-circle distances on the sphere: use \
                 --envelope biharmonic, which decomposes on the surface",
                emd.envelope
            ));
        }
    }
    Ok(emd)
}

/// Refuses a dense envelope whose matrix would not fit the memory limit, before
/// any expensive work (the biharmonic solver's limit is checked when it is set
/// up). Returns the most extrema of any channel for a dense envelope.
fn refuse_oversized_dense_envelopes(
    path: &Path,
    mesh: &SphereMesh,
    signal: &Signal,
    emd: &EmdOptions,
) -> Result<Option<usize>, Error> {
    let Some(dense) = emd.envelope.dense() else {
        return Ok(None);
    };
    let mut most = 0;
    for channel in &signal.channels {
        let extrema =
            empiq_emd::find_extrema(mesh, &channel.values).map_err(|source| Error::Decompose {
                path: path.to_path_buf(),
                source,
            })?;
        let n = extrema.maxima.len().max(extrema.minima.len());
        most = most.max(n);
        if n > dense.max_extrema {
            return Err(Error::Refused {
                path: path.to_path_buf(),
                message: format!(
                    "the {} envelope of channel {:?} needs a dense {n}×{n} matrix ({}), over the \
                     memory limit of {}; use --envelope biharmonic (sparse, scales to millions of \
                     vertices) or raise --max-memory",
                    emd.envelope,
                    channel.name,
                    empiq_emd::human_bytes(empiq_emd::dense_envelope_bytes(n)),
                    empiq_emd::human_bytes(empiq_emd::dense_envelope_bytes(dense.max_extrema))
                ),
            });
        }
    }
    Ok(Some(most))
}

impl std::fmt::Debug for Job {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Job")
            .field("vertices", &self.mesh.vertex_count())
            .field(
                "imfs_per_channel",
                &self
                    .decompositions
                    .iter()
                    .map(Decomposition::imf_count)
                    .collect::<Vec<_>>(),
            )
            .field("preset", &self.preset)
            .finish_non_exhaustive()
    }
}

impl Job {
    /// IMFs of the first channel.
    pub fn imf_count(&self) -> usize {
        self.decompositions
            .first()
            .map_or(0, Decomposition::imf_count)
    }

    /// The `.emq` contents of this job; `signal` overrides how the signal is
    /// described (a property's name), `None` keeps what the signal says.
    pub fn to_emq(&self, signal: Option<SignalDescriptor>) -> Result<EmqFile, Error> {
        let provenance = Provenance {
            tool_version: format!("empiq {}", env!("CARGO_PKG_VERSION")),
            input_file: self.loaded.path.as_ref().map(|p| p.display().to_string()),
            created: empiq_emq::creation_time_now(),
        };
        let options = &self.decompositions[0].options;
        let mut file = EmqFile::from_parts(
            &self.mesh,
            self.param.as_ref(),
            &self.signal,
            &self.decompositions,
            options,
            provenance,
        )?;
        file.preset = self.preset.map(|p| p.name().to_owned());
        if let Some(descriptor) = signal {
            file.signal = descriptor;
        }
        Ok(file)
    }

    /// Writes the job as an `.emq` file (atomically).
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), Error> {
        Ok(empiq_emq::write_emq(path, &self.to_emq(None)?)?)
    }

    /// The mesh rebuilt from every channel's Σ_k g_k·IMF_k + residual·r (g = `gains`), summed
    /// in IMF order then the residual (gain 1 everywhere gives the input back to
    /// the reconstruction error). Gains past a channel's last IMF are ignored;
    /// missing gains are 0. Fails for signals that are not positions (values,
    /// properties).
    pub fn reconstruct(&self, gains: &[f64], residual: f64) -> Result<TriangleSoup, Error> {
        let sums: Vec<Vec<f64>> = self
            .decompositions
            .iter()
            .map(|d| d.weighted_sum(gains, residual))
            .collect();
        let slices: Vec<&[f64]> = sums.iter().map(Vec::as_slice).collect();
        let mut positions = self
            .signal
            .positions(&slices)
            .map_err(|source| Error::Decompose {
                path: self.loaded.path.clone().unwrap_or_default(),
                source,
            })?;
        empiq_mesh::geometry::restore_unused_vertices(
            self.mesh.triangles(),
            self.mesh.positions(),
            &mut positions,
        );
        Ok(TriangleSoup::new(positions, self.mesh.triangles().to_vec()))
    }
}
