//! The `--signal` option: which per-vertex scalar(s) to decompose.
//!
//! `radius` (default, the paper's): distance from the centre (`--centre`, or the
//! area-weighted surface centroid); `xyz`: the three coordinates separately;
//! `values:FILE`: one f64 per line in vertex order; `prop:NAME`: a per-vertex
//! PLY property of the input file.

use std::path::PathBuf;
use std::str::FromStr;

use empiq_mesh::Vec3;
use empiquency::job::SignalSource;

/// A parsed `--signal` value.
#[derive(Clone, Debug, PartialEq)]
pub enum SignalSpec {
    /// Distance from the centre.
    Radius,
    /// The coordinates x, y and z.
    Xyz,
    /// Values read from a text file.
    Values(PathBuf),
    /// A named PLY vertex property.
    Property(String),
}

impl FromStr for SignalSpec {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "radius" => Ok(SignalSpec::Radius),
            "xyz" => Ok(SignalSpec::Xyz),
            _ => {
                if let Some(file) = s.strip_prefix("values:").filter(|f| !f.is_empty()) {
                    Ok(SignalSpec::Values(PathBuf::from(file)))
                } else if let Some(name) = s.strip_prefix("prop:").filter(|n| !n.is_empty()) {
                    Ok(SignalSpec::Property(name.to_owned()))
                } else {
                    Err(format!(
                        "unknown signal {s:?}: expected radius, xyz, values:FILE or prop:NAME"
                    ))
                }
            }
        }
    }
}

/// Parses `x,y,z` for `--centre`.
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

impl SignalSpec {
    /// The library's signal source this value names.
    pub fn source(&self) -> SignalSource {
        match self {
            SignalSpec::Radius => SignalSource::Radius,
            SignalSpec::Xyz => SignalSource::Xyz,
            SignalSpec::Values(path) => SignalSource::ValuesFile(path.clone()),
            SignalSpec::Property(name) => SignalSource::Property(name.clone()),
        }
    }
}
