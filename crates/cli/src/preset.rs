//! `--preset`: a named set of defaults for `decompose`, each overridable by its
//! own flag. `paper` is every setting of the mesh-EMD paper at once, so that its
//! recipe is one flag: the damped relaxation onto the sphere, then the sifting
//! settings of [`empiq_emd::EmdOptions::paper`]. The preset is recorded in the
//! `.emq` file and shown by `empiq info`.

use empiq_emd::EmdOptions;
use empiq_sphere::Method;

/// A named set of defaults.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Preset {
    /// The paper: `--method relax --envelope kriging-linear --stop rms-mean:0.01
    /// --max-sifts 100 --max-imfs 11 --imf-stop extrema`.
    Paper,
}

impl Preset {
    /// The name written to `.emq` files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper => "paper",
        }
    }

    /// The parametrisation method it takes unless `--method` is given.
    pub fn method(self) -> Method {
        match self {
            Self::Paper => Method::Relax,
        }
    }

    /// The decomposition options it starts from, before the flags given beside it.
    pub fn emd_options(self) -> EmdOptions {
        match self {
            Self::Paper => EmdOptions::paper(),
        }
    }
}
