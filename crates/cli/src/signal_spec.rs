//! The `--signal` option: which per-vertex scalar(s) to decompose.
//!
//! `radius` (default, the paper's): distance from the centre (`--centre`, or the
//! area-weighted surface centroid); `xyz`: the three coordinates separately;
//! `values:FILE`: one f64 per line in vertex order; `prop:NAME`: a per-vertex
//! PLY property of the input file.

use std::path::{Path, PathBuf};
use std::str::FromStr;

use empiq_emd::Signal;
use empiq_io::LoadedMesh;
use empiq_mesh::{SphereMesh, Vec3};

use crate::failure::Failure;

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
    /// Builds the signal for a validated mesh read from `loaded`.
    pub fn build(
        &self,
        mesh: &SphereMesh,
        loaded: &LoadedMesh,
        centre: Option<Vec3>,
    ) -> Result<Signal, Failure> {
        let invalid = |e: empiq_emd::EmdError| Failure::invalid(e);
        match self {
            SignalSpec::Radius => Signal::radius(mesh, centre).map_err(invalid),
            SignalSpec::Xyz => Ok(Signal::xyz(mesh)),
            SignalSpec::Values(path) => {
                let values = read_values(path, mesh.vertex_count())?;
                let name = path
                    .file_stem()
                    .map_or("values".into(), |s| s.to_string_lossy());
                Signal::values(mesh, &name, values).map_err(invalid)
            }
            SignalSpec::Property(name) => {
                let values = loaded.vertex_property(name).ok_or_else(|| {
                    let known: Vec<&str> = loaded
                        .vertex_properties
                        .iter()
                        .map(|p| p.name.as_str())
                        .collect();
                    Failure::invalid(format!(
                        "the mesh has no vertex property {name:?} (it has: {})",
                        if known.is_empty() {
                            "none".to_owned()
                        } else {
                            known.join(", ")
                        }
                    ))
                })?;
                Signal::values(mesh, name, values.to_vec()).map_err(invalid)
            }
        }
    }
}

/// Reads one finite f64 per non-empty line; the count must equal the vertex count.
pub fn read_values(path: &Path, vertex_count: usize) -> Result<Vec<f64>, Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::other(format!("{}: {e}", path.display())))?;
    let mut values = Vec::with_capacity(vertex_count.min(text.len() / 2 + 1));
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let v: f64 = line.parse().map_err(|_| {
            Failure::invalid(format!(
                "{}: line {}: {line:?} is not a number",
                path.display(),
                i + 1
            ))
        })?;
        if !v.is_finite() {
            return Err(Failure::invalid(format!(
                "{}: line {}: the value is not finite",
                path.display(),
                i + 1
            )));
        }
        values.push(v);
    }
    if values.len() != vertex_count {
        return Err(Failure::invalid(format!(
            "{}: {} values for a mesh of {vertex_count} vertices",
            path.display(),
            values.len()
        )));
    }
    Ok(values)
}
