//! Feature-preserving smoothing, the paper's filter: Laplacian smoothing of chosen
//! IMFs only, everything then summed back, so that the coarse shape (the other
//! IMFs and the residual) is untouched.
//!
//! Why in the library: the command line's `filter` and `render --figure filter`,
//! and any other front end, must smooth the same way; the command line only reads
//! which IMFs the user chose.

use empiq_emq::EmqFile;
use empiq_mesh::smoothing::{smooth_positions, smooth_scalar};
use empiq_mesh::{SurfaceMesh, Vec3};

use crate::job::Error;
use crate::selection::{self, Count, Selection};

/// How many of the finest IMFs are smoothed when no selection is given (the
/// paper's feature-preserving filter smooths the first six).
pub const DEFAULT_FINEST: usize = 6;

/// `iterations` steps of f ← f + λ·(mean of the 1-ring − f), the paper's
/// (I − λL)^iterations with the uniform Laplacian; λ in (0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Smoothing {
    /// Number of steps.
    pub iterations: usize,
    /// Step size λ.
    pub lambda: f64,
}

impl Default for Smoothing {
    /// Ten steps of λ = 0.5, the command line's default.
    fn default() -> Self {
        Self {
            iterations: 10,
            lambda: 0.5,
        }
    }
}

/// The positions rebuilt from every channel of `file` with the IMFs marked in
/// `chosen` (one mask per channel, one flag per IMF) smoothed on `mesh` and the
/// others and the residual as they are.
pub fn smooth_imfs(
    file: &EmqFile,
    mesh: &SurfaceMesh,
    chosen: &[Vec<bool>],
    smoothing: Smoothing,
) -> Result<Vec<Vec3>, Error> {
    let refused = |message: String| Error::refused_by(file, message);
    if !(smoothing.lambda > 0.0 && smoothing.lambda <= 1.0) {
        return Err(refused(format!(
            "the smoothing step must be in (0, 1], not {}",
            smoothing.lambda
        )));
    }
    if chosen.len() != file.channels.len() {
        return Err(refused(format!(
            "{} IMF selections for {} channels",
            chosen.len(),
            file.channels.len()
        )));
    }
    let mut sums = Vec::with_capacity(file.channels.len());
    for (channel, mask) in file.channels.iter().zip(chosen) {
        if mask.len() != channel.imf_count() {
            return Err(refused(format!(
                "channel {} has {} IMFs but the selection has {} flags",
                channel.name,
                channel.imf_count(),
                mask.len()
            )));
        }
        let mut sum = vec![0.0; channel.vertex_count()];
        for (k, &smooth) in mask.iter().enumerate() {
            let imf = channel.imf(k);
            let part = if smooth {
                smooth_scalar(mesh, imf, smoothing.iterations, smoothing.lambda)
            } else {
                imf.to_vec()
            };
            for (s, p) in sum.iter_mut().zip(&part) {
                *s += p;
            }
        }
        for (s, r) in sum.iter_mut().zip(&channel.residual) {
            *s += r;
        }
        sums.push(sum);
    }
    let slices: Vec<&[f64]> = sums.iter().map(Vec::as_slice).collect();
    Ok(file.rebuild_positions(&slices)?)
}

/// The whole geometry smoothed the same way, for comparison with [`smooth_imfs`].
pub fn smooth_geometry(mesh: &SurfaceMesh, smoothing: Smoothing) -> Vec<Vec3> {
    smooth_positions(
        mesh,
        mesh.positions(),
        smoothing.iterations,
        smoothing.lambda,
    )
}

/// √(mean over vertices of |a_v − b_v|²): how far a filter moved the surface.
pub fn rms_distance(a: &[Vec3], b: &[Vec3]) -> f64 {
    let n = a.len().max(1) as f64;
    (a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm_squared())
        .sum::<f64>()
        / n)
        .sqrt()
}

/// The filter applied to a decomposition: the chosen IMFs smoothed and summed
/// back, the whole geometry smoothed the same way for comparison, and how the
/// selection was read.
pub struct Filtered {
    /// The mesh as stored in the file.
    pub original: Vec<Vec3>,
    /// Chosen IMFs smoothed, summed back.
    pub imf_filtered: Vec<Vec3>,
    /// The same operator on the whole geometry.
    pub geometry_filtered: Vec<Vec3>,
    /// Per channel, its name and the IMFs smoothed (1-based).
    pub smoothed: Vec<(String, Vec<usize>)>,
    /// How the selection was read: the default taken, ranges clamped, nothing selected.
    pub notes: Vec<String>,
}

impl Filtered {
    /// The smoothed IMFs in the command line's syntax: `1-3`, or `x 1-3, y 1-2` for several channels.
    pub fn describe(&self) -> String {
        match self.smoothed.as_slice() {
            [(_, numbers)] => selection::describe(numbers),
            all => all
                .iter()
                .map(|(name, numbers)| format!("{name} {}", selection::describe(numbers)))
                .collect::<Vec<_>>()
                .join(", "),
        }
    }
}

/// Smooths the IMFs `imfs` selects in every channel (the command line's
/// syntax, `--imfs`; `None`: the finest [`DEFAULT_FINEST`] that exist, with a
/// note saying which) of `file`, whose validated mesh is `mesh`.
pub fn apply(
    file: &EmqFile,
    mesh: &SurfaceMesh,
    imfs: Option<&str>,
    smoothing: Smoothing,
) -> Result<Filtered, Error> {
    let mut masks = Vec::with_capacity(file.channels.len());
    let mut smoothed = Vec::with_capacity(file.channels.len());
    let mut notes = Vec::new();
    for (index, channel) in file.channels.iter().enumerate() {
        let count = Count::of_channel(file, index);
        let chosen = match imfs {
            Some(text) => {
                let chosen = selection::parse_selection("--imfs", text, &count)?;
                notes.extend(chosen.notes.iter().cloned());
                if chosen.is_empty() {
                    notes.push(format!(
                        "no IMF of {} is selected: it is not smoothed",
                        count.owner
                    ));
                }
                chosen
            }
            None => Selection::finest(DEFAULT_FINEST, count.k),
        };
        smoothed.push((channel.name.clone(), chosen.numbers()));
        masks.push(chosen.mask);
    }
    let imf_filtered = smooth_imfs(file, mesh, &masks, smoothing)?;
    let geometry_filtered = smooth_geometry(mesh, smoothing);
    let mut filtered = Filtered {
        original: mesh.positions().to_vec(),
        imf_filtered,
        geometry_filtered,
        smoothed,
        notes,
    };
    if imfs.is_none() {
        filtered.notes.insert(0, default_note(file, &filtered));
    }
    Ok(filtered)
}

/// The note on the IMFs the default took.
fn default_note(file: &EmqFile, filtered: &Filtered) -> String {
    let counts: Vec<usize> = file.channels.iter().map(|c| c.imf_count()).collect();
    let taken = filtered.describe();
    if counts.iter().all(|&k| k == 0) {
        let has = if counts.len() == 1 {
            "the file has no IMFs (only a residual)"
        } else {
            "no channel has IMFs (only residuals)"
        };
        return format!("--imfs not given: {has}, so nothing is smoothed");
    }
    let why = if counts.len() > 1 {
        format!("the finest up to {DEFAULT_FINEST} in each channel")
    } else if counts[0] >= DEFAULT_FINEST {
        format!("the default, the finest {DEFAULT_FINEST}")
    } else {
        format!("all the file has; the default is the finest {DEFAULT_FINEST}")
    };
    format!("--imfs not given: smoothing IMFs {taken} ({why})")
}
