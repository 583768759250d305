//! Options chosen setting by setting, as the command line's flags and the
//! Python keywords give them: each unset setting keeps the preset's value, or
//! the default.
//!
//! Why in the library: the options are sum types (an envelope or a method with
//! the settings only it takes), so a front end that collects settings one by
//! one must also refuse a setting the chosen variant does not take, instead of
//! ignoring it. Both front ends do that here, with the same words.

use empiq_emd::{
    BiharmonicSolver, Domain, EmdOptions, EnsembleOptions, EnvelopeKind, ImfStop, LaplacianKind,
    NoiseDensity, StopRule,
};
use empiq_mesh::TriangleSoup;
use empiq_sphere::{Method, ParamOptions, RelaxOptions, RelaxStart, Sweep};

use crate::job::{Preset, default_memory_limit};

/// A setting the chosen envelope or method does not take, or a method that
/// lacks its input. The message names the settings as the command line spells
/// them (`envelope-laplacian`; in Python `envelope_laplacian`).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct OptionError(pub String);

/// Decomposition settings; `None` keeps the preset's value or the default.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EmdOverrides {
    /// The envelope.
    pub envelope: Option<EnvelopeKind>,
    /// The biharmonic envelope's domain.
    pub domain: Option<Domain>,
    /// The biharmonic envelope's Laplacian.
    pub laplacian: Option<LaplacianKind>,
    /// The biharmonic envelope's solver.
    pub solver: Option<BiharmonicSolver>,
    /// The sifting stop rule.
    pub stop: Option<StopRule>,
    /// The cap on sifts per IMF.
    pub max_sifts: Option<u32>,
    /// The cap on IMFs.
    pub max_imfs: Option<u32>,
    /// What else ends IMF extraction.
    pub imf_stop: Option<ImfStop>,
    /// The memory limit in bytes (default [`default_memory_limit`]).
    pub max_memory: Option<u64>,
    /// A noise-assisted decomposition (method, trials and noise level).
    pub ensemble: Option<EnsembleOptions>,
    /// The ensemble's seed (default [`empiq_emd::DEFAULT_SEED`]).
    pub seed: Option<u64>,
    /// How the ensemble's noise is spread (default per vertex).
    pub noise_density: Option<NoiseDensity>,
}

impl EmdOverrides {
    /// The options of `preset` (or the defaults) with these settings, held to
    /// the memory limit. A biharmonic setting with a dense envelope is refused.
    pub fn options(&self, preset: Option<Preset>) -> Result<EmdOptions, OptionError> {
        let mut options = preset.map_or_else(EmdOptions::default, Preset::emd_options);
        if let Some(kind) = self.envelope {
            options.envelope = kind.into();
        }
        match options.envelope.biharmonic_mut() {
            Some(b) => {
                b.domain = self.domain.unwrap_or(b.domain);
                b.laplacian = self.laplacian.unwrap_or(b.laplacian);
                b.solver = self.solver.unwrap_or(b.solver);
            }
            None => {
                let given = given(&[
                    (self.domain.is_some(), "domain"),
                    (self.laplacian.is_some(), "envelope-laplacian"),
                    (self.solver.is_some(), "solver"),
                ]);
                if !given.is_empty() {
                    return Err(OptionError(format!(
                        "{given} set the biharmonic envelope, not the {} envelope",
                        options.envelope
                    )));
                }
            }
        }
        options.stop = self.stop.unwrap_or(options.stop);
        options.max_sifts = self.max_sifts.unwrap_or(options.max_sifts);
        options.max_imfs = self.max_imfs.unwrap_or(options.max_imfs);
        options.imf_stop = self.imf_stop.unwrap_or(options.imf_stop);
        options.ensemble = match self.ensemble {
            Some(ensemble) => Some(EnsembleOptions {
                seed: self.seed.unwrap_or(ensemble.seed),
                density: self.noise_density.unwrap_or(ensemble.density),
                ..ensemble
            }),
            None => {
                let given = given(&[
                    (self.seed.is_some(), "seed"),
                    (self.noise_density.is_some(), "ensemble-noise"),
                ]);
                if !given.is_empty() {
                    return Err(OptionError(format!(
                        "{given} set a noise-assisted decomposition: give ensemble too"
                    )));
                }
                None
            }
        };
        Ok(options.with_memory_limit(self.max_memory.unwrap_or_else(default_memory_limit)))
    }
}

/// The settings given that need a parameter sphere, for
/// [`crate::job::Options::sphere_settings`]: every parametrisation setting, and
/// the sphere domain asked for by name. A mesh without a sphere refuses them.
pub fn sphere_settings(emd: &EmdOverrides, param: &ParamOverrides) -> Vec<String> {
    [
        (param.method.is_some(), "method"),
        (param.sphere.is_some(), "sphere"),
        (param.eta.is_some(), "eta"),
        (param.max_iters.is_some(), "max-iters"),
        (param.jacobi, "jacobi"),
        (param.relax_start.is_some(), "relax-start"),
        (emd.domain == Some(Domain::Sphere), "domain sphere"),
    ]
    .into_iter()
    .filter(|(set, _)| *set)
    .map(|(_, name)| name.to_owned())
    .collect()
}

/// Parametrisation settings; `None` keeps the preset's value or the default.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ParamOverrides {
    /// The method (default: the preset's, else `conformal`; `external` when
    /// `sphere` is given).
    pub method: Option<Method>,
    /// The relaxation's damping.
    pub eta: Option<f64>,
    /// The relaxation's sweep cap.
    pub max_iters: Option<usize>,
    /// Parallel Jacobi sweeps for the relaxation.
    pub jacobi: bool,
    /// The relaxation's start.
    pub relax_start: Option<RelaxStart>,
    /// The external method's sphere (same vertex count and faces as the mesh).
    pub sphere: Option<TriangleSoup>,
}

impl ParamOverrides {
    /// The parametrisation options these settings select. A relaxation
    /// setting with another method, a sphere with a method other than
    /// `external`, and `external` without a sphere are refused.
    pub fn options(self, preset: Option<Preset>) -> Result<ParamOptions, OptionError> {
        let method = match (&self.sphere, self.method) {
            (Some(_), None | Some(Method::External)) => Method::External,
            (Some(_), Some(other)) => {
                return Err(OptionError(format!(
                    "sphere gives the external method's sphere, not the {other} method's"
                )));
            }
            (None, Some(Method::External)) => {
                return Err(OptionError(
                    "method external needs the sphere to use (sphere)".to_owned(),
                ));
            }
            (None, Some(method)) => method,
            (None, None) => preset.map_or(Method::Conformal, |p| p.param_options().method()),
        };
        let relax_settings = given(&[
            (self.eta.is_some(), "eta"),
            (self.max_iters.is_some(), "max-iters"),
            (self.jacobi, "jacobi"),
            (self.relax_start.is_some(), "relax-start"),
        ]);
        if method != Method::Relax && !relax_settings.is_empty() {
            return Err(OptionError(format!(
                "{relax_settings} set the relax method, not the {method} method"
            )));
        }
        Ok(match (method, self.sphere) {
            (Method::External, Some(sphere)) => ParamOptions::External(sphere),
            (Method::Relax, _) => {
                let defaults = RelaxOptions::default();
                ParamOptions::Relax(RelaxOptions {
                    eta: self.eta.unwrap_or(defaults.eta),
                    max_iters: self.max_iters.unwrap_or(defaults.max_iters),
                    sweep: if self.jacobi {
                        Sweep::Jacobi
                    } else {
                        defaults.sweep
                    },
                    start: self.relax_start.unwrap_or(defaults.start),
                    ..defaults
                })
            }
            (method, _) => ParamOptions::with_method(method)
                .map_err(|e| OptionError(format!("method {method}: {e}")))?,
        })
    }
}

/// "a, b and c" of the names whose flag is set.
fn given(settings: &[(bool, &str)]) -> String {
    let names: Vec<&str> = settings
        .iter()
        .filter_map(|&(set, name)| set.then_some(name))
        .collect();
    match names.as_slice() {
        [] => String::new(),
        [only] => (*only).to_owned(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_biharmonic_setting_with_a_dense_envelope_is_refused() {
        let overrides = EmdOverrides {
            envelope: Some(EnvelopeKind::KrigingLinear),
            domain: Some(Domain::Surface),
            solver: Some(BiharmonicSolver::Direct),
            ..EmdOverrides::default()
        };
        let e = overrides.options(None).unwrap_err();
        assert_eq!(
            e.0,
            "domain and solver set the biharmonic envelope, not the kriging-linear envelope"
        );
        // The paper preset's Kriging keeps biharmonic settings out too, and
        // another envelope takes them.
        let only_domain = EmdOverrides {
            domain: Some(Domain::Surface),
            ..EmdOverrides::default()
        };
        assert!(only_domain.options(Some(Preset::Paper)).is_err());
        let b = only_domain.options(None).unwrap();
        assert_eq!(b.envelope.biharmonic().unwrap().domain, Domain::Surface);
    }

    #[test]
    fn settings_override_the_preset_and_the_limit_applies_to_the_envelope() {
        let o = EmdOverrides {
            max_imfs: Some(3),
            max_memory: Some(1 << 20),
            ..EmdOverrides::default()
        }
        .options(Some(Preset::Paper))
        .unwrap();
        assert_eq!(o.max_imfs, 3);
        assert_eq!(o.stop, EmdOptions::paper().stop);
        assert_eq!(
            o.envelope.dense().unwrap().max_extrema,
            empiq_emd::dense_extrema_within(1 << 20)
        );
    }

    #[test]
    fn the_seed_and_the_noise_density_go_with_an_ensemble() {
        let e = EmdOverrides {
            seed: Some(7),
            ..EmdOverrides::default()
        }
        .options(None)
        .unwrap_err();
        assert_eq!(
            e.0,
            "seed set a noise-assisted decomposition: give ensemble too"
        );
        let o = EmdOverrides {
            ensemble: Some("ceemdan:20:0.1".parse().unwrap()),
            seed: Some(7),
            noise_density: Some(NoiseDensity::Area),
            ..EmdOverrides::default()
        }
        .options(None)
        .unwrap();
        let ensemble = o.ensemble.unwrap();
        assert_eq!(
            (ensemble.trials, ensemble.seed, ensemble.density),
            (20, 7, NoiseDensity::Area)
        );
    }

    #[test]
    fn relaxation_settings_need_the_relax_method() {
        let e = ParamOverrides {
            eta: Some(0.3),
            jacobi: true,
            ..ParamOverrides::default()
        }
        .options(None)
        .unwrap_err();
        assert_eq!(
            e.0,
            "eta and jacobi set the relax method, not the conformal method"
        );
        let relax = ParamOverrides {
            eta: Some(0.3),
            jacobi: true,
            ..ParamOverrides::default()
        }
        .options(Some(Preset::Paper))
        .unwrap();
        let ParamOptions::Relax(r) = relax else {
            panic!("{relax:?}")
        };
        assert_eq!((r.eta, r.sweep), (0.3, Sweep::Jacobi));
        assert_eq!(r.max_iters, RelaxOptions::default().max_iters);
    }

    #[test]
    fn the_external_method_and_its_sphere_come_together() {
        let sphere = empiq_mesh::shapes::icosphere(1);
        let external = ParamOverrides {
            sphere: Some(sphere.clone()),
            ..ParamOverrides::default()
        };
        assert_eq!(
            external.options(None),
            Ok(ParamOptions::External(sphere.clone()))
        );
        let clash = ParamOverrides {
            method: Some(Method::Tutte),
            sphere: Some(sphere),
            ..ParamOverrides::default()
        };
        assert!(clash.options(None).unwrap_err().0.contains("tutte"));
        let missing = ParamOverrides {
            method: Some(Method::External),
            ..ParamOverrides::default()
        };
        assert!(missing.options(None).unwrap_err().0.contains("sphere"));
    }
}
