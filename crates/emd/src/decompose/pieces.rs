//! Decomposition of a mesh without a parameter sphere, one connected piece at a time.
//!
//! Why pieces: the biharmonic energy of a mesh of several components is a sum
//! of energies that share no vertex, so its envelopes are fitted piece by piece
//! anyway, and a piece without maxima has no envelope at all. Each piece
//! therefore sifts on its own extrema with its own stopping: a piece whose
//! remainder has too few extrema ends early, and contributes zeros to the later
//! IMFs (a piece with too few extrema from the start goes wholly to the
//! residual). Vertices that no face uses belong to no piece: their values are
//! the residual, unchanged.
//!
//! The pieces are decomposed one after another, largest first, each with its
//! own setup, so the peak memory is that of the largest piece; the largest is
//! set up by [`SurfaceDecomposer::new`], so a memory limit refuses it before
//! any sifting. Every piece's output depends only on the piece, so the order
//! does not change a bit. An ensemble's noise is keyed by the piece's own
//! vertex numbering (the mesh's, renumbered in ascending order).

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use empiq_mesh::{SurfaceComponent, SurfaceMesh};

use super::{Decomposer, Decomposition, EnsembleReport, ImfDiagnostics, PhaseTimes, Progress};
use crate::error::EmdError;
use crate::extrema::ExtremaCount;
use crate::numeric::{max_abs, rms, sum_squares};
use crate::signal::{Signal, check_signal};
use crate::solver_plan::SolverChoice;
use crate::{EmdOptions, StopReason};

/// Decomposes a [`SurfaceMesh`] of any shape on the surface domain, each
/// connected component on its own.
pub struct SurfaceDecomposer {
    vertex_count: usize,
    /// The pieces, largest first (ties: the smaller first vertex first).
    pieces: Vec<Piece>,
    options: EmdOptions,
    cancel: Option<Arc<AtomicBool>>,
}

/// One connected piece: its vertices in the whole mesh, and how it sifts.
struct Piece {
    vertices: Vec<u32>,
    setup: Setup,
}

/// The largest piece keeps its decomposer; the others keep their mesh and are
/// set up each time they sift, so one setup at a time is in memory.
enum Setup {
    Ready(Box<Decomposer>),
    Pending(SurfaceMesh),
}

impl SurfaceDecomposer {
    /// Splits the mesh into its pieces and sets up the largest. Only the
    /// biharmonic envelope on the surface domain runs without a sphere
    /// ([`Decomposer::on_surface`]).
    pub fn new(mesh: &SurfaceMesh, options: &EmdOptions) -> Result<Self, EmdError> {
        options.validate()?;
        let whole = mesh.shape().components == 1 && mesh.shape().unreferenced_vertices == 0;
        let pieces = if whole {
            let vertices: Vec<u32> = (0..mesh.vertex_count() as u32).collect();
            let decomposer = piece_decomposer(mesh, &vertices, options)?;
            vec![Piece {
                vertices,
                setup: Setup::Ready(Box::new(decomposer)),
            }]
        } else {
            let mut components = mesh.components();
            components.sort_by_key(|p| (std::cmp::Reverse(p.vertices.len()), p.vertices[0]));
            let mut pieces = Vec::with_capacity(components.len());
            for (i, SurfaceComponent { vertices, mesh }) in components.into_iter().enumerate() {
                let setup = if i == 0 {
                    Setup::Ready(Box::new(piece_decomposer(&mesh, &vertices, options)?))
                } else {
                    Setup::Pending(mesh)
                };
                pieces.push(Piece { vertices, setup });
            }
            pieces
        };
        Ok(Self {
            vertex_count: mesh.vertex_count(),
            pieces,
            options: options.clone(),
            cancel: None,
        })
    }

    /// The number of connected pieces.
    pub fn piece_count(&self) -> usize {
        self.pieces.len()
    }

    /// The solver the largest piece uses and its memory prediction.
    pub fn solver_choice(&self) -> Option<SolverChoice> {
        match &self.pieces.first()?.setup {
            Setup::Ready(d) => d.solver_choice(),
            Setup::Pending(_) => None,
        }
    }

    /// A flag that stops the decomposition at its next sift (see
    /// [`Decomposer::set_cancel_flag`]).
    pub fn set_cancel_flag(&mut self, flag: Arc<AtomicBool>) {
        for piece in &mut self.pieces {
            if let Setup::Ready(d) = &mut piece.setup {
                d.set_cancel_flag(flag.clone());
            }
        }
        self.cancel = Some(flag);
    }

    /// Decomposes one per-vertex signal.
    pub fn decompose(
        &mut self,
        x: &[f64],
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Decomposition, EmdError> {
        let mut channels = self.decompose_channels(&[x], progress)?;
        Ok(channels.remove(0))
    }

    /// Decomposes every channel of a signal, in order.
    pub fn decompose_signal(
        &mut self,
        signal: &Signal,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Vec<Decomposition>, EmdError> {
        let channels: Vec<&[f64]> = signal
            .channels
            .iter()
            .map(|c| c.values.as_slice())
            .collect();
        self.decompose_channels(&channels, progress)
    }

    fn decompose_channels(
        &mut self,
        channels: &[&[f64]],
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Vec<Decomposition>, EmdError> {
        for x in channels {
            check_signal(x, self.vertex_count, "signal")?;
        }
        // results[piece][channel]
        let mut results: Vec<Vec<Decomposition>> = Vec::with_capacity(self.pieces.len());
        for piece in &mut self.pieces {
            let mut built;
            let decomposer = match &mut piece.setup {
                Setup::Ready(d) => d.as_mut(),
                Setup::Pending(mesh) => {
                    built = piece_decomposer(mesh, &piece.vertices, &self.options)?;
                    if let Some(flag) = &self.cancel {
                        built.set_cancel_flag(flag.clone());
                    }
                    &mut built
                }
            };
            let mut per_channel = Vec::with_capacity(channels.len());
            for (c, x) in channels.iter().enumerate() {
                let local: Vec<f64> = piece.vertices.iter().map(|&v| x[v as usize]).collect();
                let d = decomposer
                    .decompose(&local, &mut |s: &Progress| {
                        progress(&Progress { channel: c, ..*s })
                    })
                    .map_err(|e| in_whole(e, &piece.vertices))?;
                per_channel.push(d);
            }
            results.push(per_channel);
        }
        Ok(channels
            .iter()
            .enumerate()
            .map(|(c, x)| {
                let parts: Vec<(&[u32], &Decomposition)> = self
                    .pieces
                    .iter()
                    .zip(&results)
                    .map(|(piece, r)| (piece.vertices.as_slice(), &r[c]))
                    .collect();
                merge(x, &parts, &self.options)
            })
            .collect())
    }
}

/// One piece's decomposer; errors name the whole mesh's vertices.
fn piece_decomposer(
    mesh: &SurfaceMesh,
    vertices: &[u32],
    options: &EmdOptions,
) -> Result<Decomposer, EmdError> {
    Decomposer::on_surface(mesh, options).map_err(|e| in_whole(e, vertices))
}

/// An error of a piece, with its vertex indices in the whole mesh.
fn in_whole(error: EmdError, vertices: &[u32]) -> EmdError {
    error.renumbered(|index| vertices.get(index).map_or(index, |&v| v as usize))
}

/// The whole mesh's decomposition from its pieces': IMF k is each piece's IMF k
/// (zero on pieces with fewer IMFs), the residual each piece's residual (the
/// signal itself on unused vertices). Per-IMF diagnostics add the pieces'
/// extrema and take the most sifts and the worst fits; the orthogonality index
/// and the reconstruction error are measured again over the whole.
fn merge(x: &[f64], parts: &[(&[u32], &Decomposition)], requested: &EmdOptions) -> Decomposition {
    let n = x.len();
    let k = parts.iter().map(|(_, d)| d.imf_count()).max().unwrap_or(0);
    let mut imfs = vec![0.0; k * n];
    let mut residual = x.to_vec();
    for (vertices, d) in parts {
        for (i, &v) in vertices.iter().enumerate() {
            residual[v as usize] = d.residual[i];
            for j in 0..d.imf_count() {
                imfs[j * n + v as usize] = d.imf(j)[i];
            }
        }
    }
    let diagnostics = (0..k)
        .map(|j| merged_diagnostics(&imfs[j * n..(j + 1) * n], parts, j))
        .collect();
    let mut timings = PhaseTimes::default();
    for (_, d) in parts {
        let t = d.timings;
        timings.setup += t.setup;
        timings.extrema += t.extrema;
        timings.envelopes += t.envelopes;
        timings.update += t.update;
        timings.total += t.total;
    }
    let ensemble = requested.ensemble.map(|_| EnsembleReport {
        spread: (0..k)
            .map(|j| {
                // The RMS over all vertices of the per-vertex spread.
                let sum: f64 = parts
                    .iter()
                    .filter_map(|(vertices, d)| {
                        let s = d.ensemble.as_ref()?.spread.get(j)?;
                        Some(s * s * vertices.len() as f64)
                    })
                    .sum();
                (sum / n.max(1) as f64).sqrt()
            })
            .collect(),
    });
    let mut merged = Decomposition {
        vertex_count: n,
        orthogonality_index: super::orthogonality_index(x, &imfs, &residual, k),
        imfs,
        residual,
        diagnostics,
        reconstruction_error: 0.0,
        signal_max_abs: max_abs(x),
        options: merged_options(parts, requested),
        timings,
        fallback: None,
        ensemble,
    };
    merged.reconstruction_error = merged
        .reconstruct()
        .iter()
        .zip(x)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    merged
}

/// The pieces' options when they agree (the solver each chose); the requested
/// ones when the pieces' sizes led `auto` to different solvers.
fn merged_options(parts: &[(&[u32], &Decomposition)], requested: &EmdOptions) -> EmdOptions {
    match parts.split_first() {
        Some(((_, first), rest)) if rest.iter().all(|(_, d)| d.options == first.options) => {
            first.options.clone()
        }
        _ => requested.clone(),
    }
}

/// IMF `j`'s diagnostics over the pieces that have it.
fn merged_diagnostics(imf: &[f64], parts: &[(&[u32], &Decomposition)], j: usize) -> ImfDiagnostics {
    let having: Vec<&ImfDiagnostics> = parts
        .iter()
        .filter_map(|(_, d)| d.diagnostics.get(j))
        .collect();
    let add = |count: fn(&ImfDiagnostics) -> ExtremaCount| {
        having.iter().fold(ExtremaCount::default(), |a, d| {
            let b = count(d);
            ExtremaCount {
                maxima: a.maxima + b.maxima,
                minima: a.minima + b.minima,
            }
        })
    };
    // The stop of the piece that sifted longest (the first such, largest first).
    let longest = having
        .iter()
        .copied()
        .reduce(|a, b| if b.sifts > a.sifts { b } else { a });
    ImfDiagnostics {
        sifts: longest.map_or(0, |d| d.sifts),
        stop: longest.map_or(StopReason::TooFewExtrema, |d| d.stop),
        first_sift: add(|d| d.first_sift),
        last_sift: add(|d| d.last_sift),
        imf_extrema: add(|d| d.imf_extrema),
        rms: rms(imf),
        energy: sum_squares(imf),
        regularised: having.iter().any(|d| d.regularised),
        max_nugget: having.iter().map(|d| d.max_nugget).fold(0.0, f64::max),
        max_interpolation_error: having
            .iter()
            .map(|d| d.max_interpolation_error)
            .fold(0.0, f64::max),
    }
}
