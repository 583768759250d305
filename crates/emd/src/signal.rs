//! The signals a mesh offers for decomposition, and the way back to positions.
//!
//! * `radius` (the paper's): r_i = |v_i − c| about a centre c, by default the
//!   area-weighted surface centroid c = Σ_f A_f (a_f + b_f + c_f)/3 / Σ_f A_f. Each
//!   vertex keeps its unit direction u_i, so v_i = c + r_i·u_i rebuilds it (to a few
//!   ulps of |v_i − c|). A vertex exactly at the centre gets the direction +z.
//! * `xyz`: the three coordinates as independent channels.
//! * arbitrary per-vertex values (read by the CLI from a file or a PLY property).
//!
//! Filtering a channel and calling [`Signal::positions`] gives the filtered mesh.

use empiq_mesh::geometry::surface_centroid;
use empiq_mesh::{SurfaceMesh, Vec3};

use crate::error::EmdError;

/// One scalar field to decompose, with the name the CLI reports.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// "radius", "x", "y", "z" or the name given to [`Signal::values`].
    pub name: String,
    /// One value per vertex, in vertex order.
    pub values: Vec<f64>,
}

/// How channel values map back to vertex positions.
#[derive(Debug, Clone, PartialEq)]
pub enum SignalGeometry {
    /// v_i = centre + r_i · u_i with u_i = `directions[i]`, one channel r.
    Radial {
        /// The centre c.
        centre: Vec3,
        /// Unit direction of each vertex from the centre.
        directions: Vec<Vec3>,
    },
    /// v_i = (x_i, y_i, z_i), three channels.
    Cartesian,
    /// Values that are not positions.
    Values,
}

/// Channels to decompose plus the recipe to rebuild positions from them.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    /// The channels, decomposed independently.
    pub channels: Vec<Channel>,
    /// How to turn channels back into positions.
    pub geometry: SignalGeometry,
}

impl Signal {
    /// The radius signal about `centre`, or about the area-weighted surface centroid.
    pub fn radius(mesh: &SurfaceMesh, centre: Option<Vec3>) -> Result<Self, EmdError> {
        let positions = mesh.positions();
        let centre = centre.unwrap_or_else(|| surface_centroid(positions, mesh.triangles()));
        if let Some(k) = centre.iter().position(|x| !x.is_finite()) {
            return Err(EmdError::InvalidOption {
                name: "centre",
                detail: format!("coordinate {k} is {}", centre[k]),
            });
        }
        let mut radius = Vec::with_capacity(positions.len());
        let mut directions = Vec::with_capacity(positions.len());
        for p in positions {
            let d = p - centre;
            let r = d.norm();
            radius.push(r);
            directions.push(if r > 0.0 { d / r } else { Vec3::z() });
        }
        Ok(Self {
            channels: vec![Channel {
                name: "radius".to_owned(),
                values: radius,
            }],
            geometry: SignalGeometry::Radial { centre, directions },
        })
    }

    /// The three coordinate channels x, y, z.
    pub fn xyz(mesh: &SurfaceMesh) -> Self {
        let channel = |name: &str, k: usize| Channel {
            name: name.to_owned(),
            values: mesh.positions().iter().map(|p| p[k]).collect(),
        };
        Self {
            channels: vec![channel("x", 0), channel("y", 1), channel("z", 2)],
            geometry: SignalGeometry::Cartesian,
        }
    }

    /// Arbitrary per-vertex values; fails on a length mismatch or a non-finite value.
    pub fn values(mesh: &SurfaceMesh, name: &str, values: Vec<f64>) -> Result<Self, EmdError> {
        check_signal(&values, mesh.vertex_count(), "signal")?;
        Ok(Self {
            channels: vec![Channel {
                name: name.to_owned(),
                values,
            }],
            geometry: SignalGeometry::Values,
        })
    }

    /// Rebuilds vertex positions from (possibly filtered) channel values, one slice per
    /// channel in the order of [`Signal::channels`].
    pub fn positions(&self, channels: &[&[f64]]) -> Result<Vec<Vec3>, EmdError> {
        if channels.len() != self.channels.len() {
            return Err(EmdError::ChannelCount {
                expected: self.channels.len(),
                found: channels.len(),
            });
        }
        let n = self.channels.first().map_or(0, |c| c.values.len());
        for c in channels {
            if c.len() != n {
                return Err(EmdError::LengthMismatch {
                    what: "channel",
                    expected: n,
                    found: c.len(),
                });
            }
        }
        match &self.geometry {
            SignalGeometry::Radial { centre, directions } => Ok(channels[0]
                .iter()
                .zip(directions)
                .map(|(r, u)| centre + *r * u)
                .collect()),
            SignalGeometry::Cartesian => Ok((0..n)
                .map(|i| Vec3::new(channels[0][i], channels[1][i], channels[2][i]))
                .collect()),
            SignalGeometry::Values => Err(EmdError::NotGeometric { kind: "values" }),
        }
    }
}

/// Checks a signal's length and finiteness.
pub(crate) fn check_signal(
    values: &[f64],
    vertex_count: usize,
    what: &'static str,
) -> Result<(), EmdError> {
    if values.len() != vertex_count {
        return Err(EmdError::LengthMismatch {
            what,
            expected: vertex_count,
            found: values.len(),
        });
    }
    if let Some(index) = values.iter().position(|x| !x.is_finite()) {
        return Err(EmdError::NonFinite {
            what,
            index,
            value: values[index],
        });
    }
    Ok(())
}
