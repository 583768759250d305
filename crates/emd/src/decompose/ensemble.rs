//! Noise-assisted decompositions, EEMD and CEEMDAN, over one decomposer's setup.
//!
//! Why: plain EMD mixes modes when a fine detail covers only part of a shape.
//! Adding white noise gives every region fine oscillations to sift, so the
//! detail lands in one IMF everywhere; averaging many noise realisations
//! cancels the noise (Wu & Huang 2009; Colominas, Schlotthauer & Torres 2014).
//!
//! How (docs/EMD.md, "Ensembles"):
//! - **Noise.** Trial i's noise at vertex v is a standard Gaussian drawn by
//!   Box–Muller from two uniforms, each the SplitMix64 finaliser (Steele, Lea &
//!   Flood 2014) of the counter (seed, i, 2v or 2v + 1): a counter-based
//!   generator, so a trial's noise does not depend on which trials ran before
//!   it or on which thread draws it. Per-area noise multiplies vertex v's draw
//!   by √(mean area / area of v) and rescales the field to RMS 1.
//! - **Setup once.** Every trial runs on a copy of the decomposer whose engines
//!   start afresh ([`crate::Envelope::fresh`]) over the shared operator, factor
//!   pattern and 1-ring graph; nothing that depends only on the mesh is rebuilt.
//!   After a trial its engines are reset in place ([`crate::Envelope::reset`],
//!   the same bits) for the next, so their buffers are not allocated and
//!   page-faulted again.
//! - **Parallel, deterministic.** Trials run in parallel in batches; their
//!   results are summed in trial order, so the output is the same bits for any
//!   thread count.
//! - **EEMD.** IMF k is the mean over trials of each trial's IMF k (0 where a
//!   trial has fewer), and the residual the mean of their residuals. The
//!   result's `reconstruction_error` is the measured completeness error.
//! - **CEEMDAN (improved).** Each trial's noise is decomposed once; its modes
//!   Eₖ(wᵢ), divided by the standard deviation of its first, are kept for all
//!   stages (trials × IMFs × V × 8 bytes), and for every later signal of the
//!   same decomposer (the channels of an xyz signal): they do not depend on
//!   the signal. With M(y) = y − E₁(y), the local mean
//!   that one IMF's sifting leaves: r₁ = ⟨M(x + ε σ(x) Ê₁(wᵢ))⟩, and for k ≥ 2
//!   rₖ = ⟨M(rₖ₋₁ + ε σ(rₖ₋₁) Êₖ(wᵢ))⟩; IMF k = rₖ₋₁ − rₖ (r₀ = x). The stages
//!   end by the options' extraction rule applied to rₖ, or at `max_imfs`.
//! - **Spread.** For each IMF, the RMS over vertices of the standard deviation
//!   across trials of what was averaged (EEMD: the trials' IMF k; CEEMDAN: the
//!   local means of stage k).

use std::sync::Mutex;

use super::*;
use crate::options::{EnsembleMethod, EnsembleOptions};

/// What an ensemble adds to a decomposition.
#[derive(Debug, Clone, PartialEq)]
pub struct EnsembleReport {
    /// Per IMF, the RMS over vertices of the per-vertex standard deviation across
    /// trials of what was averaged (see the module doc), in signal units.
    pub spread: Vec<f64>,
}

/// The SplitMix64 finaliser.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform number in (0, 1] from the counter (seed, trial, index).
fn uniform(seed: u64, trial: u64, index: u64) -> f64 {
    let bits = mix(mix(mix(seed) ^ trial) ^ index);
    ((bits >> 11) + 1) as f64 / (1u64 << 53) as f64
}

/// Trial `trial`'s noise: one standard Gaussian per vertex, times `scale` (per
/// area) and rescaled to RMS 1 when a scale is given.
pub(crate) fn trial_noise(seed: u64, trial: u64, n: usize, scale: Option<&[f64]>) -> Vec<f64> {
    let mut w: Vec<f64> = (0..n)
        .into_par_iter()
        .with_min_len(CHUNK)
        .map(|v| {
            let v = v as u64;
            let u1 = uniform(seed, trial, 2 * v);
            let u2 = uniform(seed, trial, 2 * v + 1);
            (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
        })
        .collect();
    if let Some(scale) = scale {
        for (x, s) in w.iter_mut().zip(scale) {
            *x *= s;
        }
        let r = rms(&w);
        if r > 0.0 {
            for x in &mut w {
                *x /= r;
            }
        }
    }
    w
}

/// Per-vertex noise scales of white noise per unit area: √(mean area / area of v),
/// with the lumped (barycentric) vertex areas of the surface.
pub(crate) fn area_scales(mesh: &SurfaceMesh) -> Vec<f64> {
    let areas = empiq_mesh::laplacian::lumped_mass(mesh.positions(), mesh.triangles());
    let mean = areas.iter().sum::<f64>() / areas.len().max(1) as f64;
    areas
        .iter()
        .map(|&a| if a > 0.0 { (mean / a).sqrt() } else { 1.0 })
        .collect()
}

/// The population standard deviation over vertices.
fn std_dev(x: &[f64]) -> f64 {
    let n = x.len().max(1) as f64;
    let mean = x.iter().sum::<f64>() / n;
    (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n).sqrt()
}

/// Running sums over trials of one field, in trial order.
#[derive(Default)]
struct Moments {
    sum: Vec<f64>,
    squares: Vec<f64>,
}

impl Moments {
    fn add(&mut self, field: &[f64]) {
        if self.sum.is_empty() {
            self.sum = vec![0.0; field.len()];
            self.squares = vec![0.0; field.len()];
        }
        for ((s, q), x) in self.sum.iter_mut().zip(&mut self.squares).zip(field) {
            *s += x;
            *q += x * x;
        }
    }

    /// The mean over `trials` (a missing field counts as zeros).
    fn mean(&self, trials: usize, n: usize) -> Vec<f64> {
        if self.sum.is_empty() {
            return vec![0.0; n];
        }
        self.sum.iter().map(|s| s / trials as f64).collect()
    }

    /// RMS over vertices of the standard deviation across `trials`.
    fn spread(&self, trials: usize) -> f64 {
        if self.sum.is_empty() {
            return 0.0;
        }
        let t = trials as f64;
        let total: f64 = self
            .sum
            .iter()
            .zip(&self.squares)
            .map(|(s, q)| (q / t - (s / t) * (s / t)).max(0.0))
            .sum();
        (total / self.sum.len() as f64).sqrt()
    }
}

/// Every stop reason, in declaration order: the index of a trial's tally.
const REASONS: [StopReason; 4] = [
    StopReason::Converged,
    StopReason::FixedCount,
    StopReason::MaxSifts,
    StopReason::TooFewExtrema,
];

/// What one IMF's trials did, summed.
#[derive(Default, Clone)]
struct TrialTally {
    sifts: u32,
    stops: [u32; 4],
    regularised: bool,
    max_nugget: f64,
    max_interpolation_error: f64,
}

impl TrialTally {
    fn add(&mut self, d: &ImfDiagnostics) {
        self.sifts += d.sifts;
        let index = REASONS
            .iter()
            .position(|&r| r == d.stop)
            .expect("every reason");
        self.stops[index] += 1;
        self.regularised |= d.regularised;
        self.max_nugget = self.max_nugget.max(d.max_nugget);
        self.max_interpolation_error = self.max_interpolation_error.max(d.max_interpolation_error);
    }

    /// The most frequent stop reason (ties to the first in declaration order).
    fn stop(&self) -> StopReason {
        let best = (0..4).fold(0, |b, i| if self.stops[i] > self.stops[b] { i } else { b });
        REASONS[best]
    }
}

/// What an ensemble averaged: the IMFs, the residual, what the trials of each
/// IMF did, and each IMF's spread across the trials.
type Averaged = (Vec<Vec<f64>>, Vec<f64>, Vec<TrialTally>, Vec<f64>);

/// Where an ensemble reports its progress, and since when.
struct Reporter<'a> {
    progress: &'a mut dyn FnMut(&Progress),
    started: Instant,
}

impl Reporter<'_> {
    /// `done` trials of `stage` (0: the noise's own decompositions) have finished.
    fn trials_done(&mut self, stage: usize, done: u32) {
        (self.progress)(&Progress {
            imf: stage,
            trials_done: done,
            elapsed: self.started.elapsed().as_secs_f64(),
            ..Progress::default()
        });
    }
}

impl Decomposer {
    /// A decomposer over this one's setup (1-ring graph, operators) with engines
    /// that start afresh, running `options`.
    fn fresh_with(&self, options: EmdOptions) -> Result<Decomposer, EmdError> {
        let (Some(upper), Some(lower)) = (self.upper.fresh(), self.lower.fresh()) else {
            return Err(EmdError::InvalidOption {
                name: "ensemble",
                detail: "these envelope engines cannot start afresh for each trial".to_owned(),
            });
        };
        Ok(Decomposer {
            adjacency: self.adjacency.clone(),
            options,
            upper,
            lower,
            setup_seconds: 0.0,
            surface_fallback: None,
            domain_used: self.domain_used,
            fallback: None,
            solver_choice: self.solver_choice,
            cancel: self.cancel.clone(),
            noise_scale: None,
            noise_modes: None,
        })
    }

    /// Runs `work(trial, decomposer)` for every trial in parallel batches, each
    /// on a decomposer with `options` whose engines are fresh or reset (the same
    /// bits, [`crate::Envelope::reset`]), and hands the results to `take` in
    /// trial order. Progress is reported after each batch.
    fn for_each_trial<T: Send>(
        &self,
        trials: u32,
        options: &EmdOptions,
        stage: usize,
        reporter: &mut Reporter<'_>,
        work: &(dyn Fn(u64, &mut Decomposer) -> Result<T, EmdError> + Sync),
        take: &mut dyn FnMut(T),
    ) -> Result<(), EmdError> {
        let batch = (2 * rayon::current_num_threads()).max(1) as u32;
        // Decomposers whose engines were reset after a trial, for the next one.
        let mut idle: Vec<Decomposer> = Vec::new();
        let mut done = 0;
        while done < trials {
            if self
                .cancel
                .as_ref()
                .is_some_and(|c| c.load(Ordering::Relaxed))
            {
                return Err(EmdError::Cancelled);
            }
            let end = (done + batch).min(trials);
            // Engines are built here, since they are not shared between threads,
            // one per trial of the batch; each trial takes one, and gives it back
            // reset for the next. Engines that cannot reset are rebuilt.
            while idle.len() < (end - done) as usize {
                idle.push(self.fresh_with(options.clone())?);
            }
            let pool = Mutex::new(std::mem::take(&mut idle));
            let results: Vec<Result<T, EmdError>> = (done..end)
                .into_par_iter()
                .map(|trial| {
                    let taken = pool.lock().unwrap_or_else(|e| e.into_inner()).pop();
                    let mut decomposer = taken.expect("one decomposer per trial of the batch");
                    let result = work(u64::from(trial), &mut decomposer);
                    if decomposer.upper.reset() && decomposer.lower.reset() {
                        pool.lock()
                            .unwrap_or_else(|e| e.into_inner())
                            .push(decomposer);
                    }
                    result
                })
                .collect();
            idle = pool.into_inner().unwrap_or_else(|e| e.into_inner());
            for r in results {
                take(r?);
            }
            done = end;
            reporter.trials_done(stage, done);
        }
        Ok(())
    }

    /// The ensemble decomposition of `x` (see the module doc).
    pub(super) fn run_ensemble(
        &mut self,
        x: &[f64],
        ensemble: EnsembleOptions,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Decomposition, EmdError> {
        let start = Instant::now();
        let n = self.adjacency.vertex_count();
        check_signal(x, n, "signal")?;
        let trial_options = EmdOptions {
            ensemble: None,
            ..self.options.clone()
        };
        let scale = self.noise_scale.clone();
        let noise = move |trial: u64| {
            trial_noise(
                ensemble.seed,
                trial,
                n,
                scale.as_deref().map(|s| s.as_slice()),
            )
        };
        let mut reporter = Reporter {
            progress,
            started: start,
        };
        let (imfs, residual, tallies, spread) = match ensemble.method {
            EnsembleMethod::Eemd => {
                self.eemd(x, &ensemble, &trial_options, &noise, &mut reporter)?
            }
            EnsembleMethod::Ceemdan => {
                self.ceemdan(x, &ensemble, &trial_options, &noise, &mut reporter)?
            }
        };
        // The options used hold `ensemble` already (only the trials run without).
        let options = self.options_used();
        Ok(self.assemble(x, imfs, residual, tallies, spread, options, start))
    }

    fn eemd(
        &self,
        x: &[f64],
        ensemble: &EnsembleOptions,
        options: &EmdOptions,
        noise: &(dyn Fn(u64) -> Vec<f64> + Sync),
        reporter: &mut Reporter<'_>,
    ) -> Result<Averaged, EmdError> {
        let n = x.len();
        let amplitude = ensemble.noise * std_dev(x);
        let mut moments: Vec<Moments> = Vec::new();
        let mut tallies: Vec<TrialTally> = Vec::new();
        let mut residual = Moments::default();
        let work = |trial: u64, d: &mut Decomposer| {
            let w = noise(trial);
            let noisy: Vec<f64> = x.iter().zip(&w).map(|(a, b)| a + amplitude * b).collect();
            d.run_once(&noisy, &mut |_| {})
        };
        self.for_each_trial(
            ensemble.trials,
            options,
            0,
            reporter,
            &work,
            &mut |d: Decomposition| {
                for k in 0..d.imf_count() {
                    if moments.len() <= k {
                        moments.push(Moments::default());
                        tallies.push(TrialTally::default());
                    }
                    moments[k].add(d.imf(k));
                    tallies[k].add(&d.diagnostics[k]);
                }
                residual.add(&d.residual);
            },
        )?;
        let trials = ensemble.trials as usize;
        let imfs = moments.iter().map(|m| m.mean(trials, n)).collect();
        let spread = moments.iter().map(|m| m.spread(trials)).collect();
        Ok((imfs, residual.mean(trials, n), tallies, spread))
    }

    /// Every trial's noise modes, divided by the standard deviation of the
    /// first: decomposed for the first channel, then kept for the others.
    fn noise_modes(
        &mut self,
        ensemble: &EnsembleOptions,
        options: &EmdOptions,
        noise: &(dyn Fn(u64) -> Vec<f64> + Sync),
        reporter: &mut Reporter<'_>,
    ) -> Result<Arc<Vec<Vec<f64>>>, EmdError> {
        if let Some(modes) = &self.noise_modes {
            return Ok(modes.clone());
        }
        let mut modes: Vec<Vec<f64>> = Vec::with_capacity(ensemble.trials as usize);
        let mode_work = |trial: u64, d: &mut Decomposer| {
            let mut m = d.run_once(&noise(trial), &mut |_| {})?;
            let first = if m.imf_count() > 0 {
                std_dev(m.imf(0))
            } else {
                0.0
            };
            if first > 0.0 {
                for v in &mut m.imfs {
                    *v /= first;
                }
            }
            Ok(m.imfs)
        };
        self.for_each_trial(
            ensemble.trials,
            options,
            0,
            reporter,
            &mode_work,
            &mut |m| modes.push(m),
        )?;
        let modes = Arc::new(modes);
        self.noise_modes = Some(modes.clone());
        Ok(modes)
    }

    fn ceemdan(
        &mut self,
        x: &[f64],
        ensemble: &EnsembleOptions,
        options: &EmdOptions,
        noise: &(dyn Fn(u64) -> Vec<f64> + Sync),
        reporter: &mut Reporter<'_>,
    ) -> Result<Averaged, EmdError> {
        let n = x.len();
        let modes = self.noise_modes(ensemble, options, noise, reporter)?;
        // One IMF's sifting: M(y) = y − E₁(y).
        let local_mean_options = EmdOptions {
            max_imfs: 1,
            ..options.clone()
        };
        let mut imfs = Vec::new();
        let mut tallies = Vec::new();
        let mut spread = Vec::new();
        let mut remainder = x.to_vec();
        let mut previous_extrema = usize::MAX;
        let (mut flags, mut maxima, mut minima) = (Vec::new(), Vec::new(), Vec::new());
        for stage in 0..options.max_imfs as usize {
            self.adjacency
                .find_extrema_into(&remainder, &mut flags, &mut maxima, &mut minima);
            let extrema = maxima.len() + minima.len();
            let not_coarser = options.imf_stop == ImfStop::Coarser && extrema >= previous_extrema;
            if options.imf_stop.too_few_extrema(maxima.len(), minima.len()) || not_coarser {
                break;
            }
            previous_extrema = extrema;
            let amplitude = ensemble.noise * std_dev(&remainder);
            let base = &remainder;
            let modes = &*modes;
            let work = |trial: u64, d: &mut Decomposer| {
                let mode = modes[trial as usize].get(stage * n..(stage + 1) * n);
                let y: Vec<f64> = match mode {
                    Some(e) => base.iter().zip(e).map(|(r, w)| r + amplitude * w).collect(),
                    None => base.clone(),
                };
                let d = d.run_once(&y, &mut |_| {})?;
                Ok((d.residual, d.diagnostics.into_iter().next()))
            };
            let mut means = Moments::default();
            let mut tally = TrialTally::default();
            self.for_each_trial(
                ensemble.trials,
                &local_mean_options,
                stage + 1,
                reporter,
                &work,
                &mut |(local_mean, diagnostics): (Vec<f64>, Option<ImfDiagnostics>)| {
                    means.add(&local_mean);
                    if let Some(d) = diagnostics {
                        tally.add(&d);
                    }
                },
            )?;
            let next = means.mean(ensemble.trials as usize, n);
            let imf: Vec<f64> = remainder.iter().zip(&next).map(|(r, m)| r - m).collect();
            if max_abs(&imf) <= ROUNDING_LEVEL * max_abs(x) {
                break;
            }
            spread.push(means.spread(ensemble.trials as usize));
            imfs.push(imf);
            tallies.push(tally);
            remainder = next;
        }
        Ok((imfs, remainder, tallies, spread))
    }

    /// The decomposition of an ensemble's IMFs and residual, with its diagnostics
    /// and its measured completeness error.
    #[allow(clippy::too_many_arguments)]
    fn assemble(
        &self,
        x: &[f64],
        imfs: Vec<Vec<f64>>,
        residual: Vec<f64>,
        tallies: Vec<TrialTally>,
        spread: Vec<f64>,
        options: EmdOptions,
        start: Instant,
    ) -> Decomposition {
        let n = x.len();
        let (mut flags, mut maxima, mut minima) = (Vec::new(), Vec::new(), Vec::new());
        let mut count = |field: &[f64]| {
            self.adjacency
                .find_extrema_into(field, &mut flags, &mut maxima, &mut minima);
            ExtremaCount {
                maxima: maxima.len(),
                minima: minima.len(),
            }
        };
        let mut remainder = x.to_vec();
        let mut diagnostics = Vec::with_capacity(imfs.len());
        for (imf, tally) in imfs.iter().zip(&tallies) {
            let first_sift = count(&remainder);
            let imf_extrema = count(imf);
            for (r, c) in remainder.iter_mut().zip(imf) {
                *r -= c;
            }
            diagnostics.push(ImfDiagnostics {
                sifts: tally.sifts,
                stop: tally.stop(),
                first_sift,
                last_sift: imf_extrema,
                imf_extrema,
                rms: rms(imf),
                energy: sum_squares(imf),
                regularised: tally.regularised,
                max_nugget: tally.max_nugget,
                max_interpolation_error: tally.max_interpolation_error,
            });
        }
        let k = imfs.len();
        let imfs: Vec<f64> = imfs.concat();
        let orthogonality_index = orthogonality_index(x, &imfs, &residual, k);
        let mut d = Decomposition {
            vertex_count: n,
            imfs,
            residual,
            diagnostics,
            orthogonality_index,
            reconstruction_error: 0.0,
            signal_max_abs: max_abs(x),
            options,
            timings: PhaseTimes {
                setup: self.setup_seconds,
                total: start.elapsed().as_secs_f64() + self.setup_seconds,
                ..PhaseTimes::default()
            },
            fallback: self.fallback.clone(),
            ensemble: Some(EnsembleReport { spread }),
        };
        // Measured, never forced: EEMD's mean noise stays in its IMFs.
        d.reconstruction_error = d
            .reconstruct()
            .iter()
            .zip(x)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        d
    }
}
