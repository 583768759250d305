//! [`SpherePositions`]: one unit vector per vertex, the parameter sphere that
//! envelopes interpolate over.
//!
//! Why a type: a decomposition needs directions, one per vertex, all finite and on
//! the unit sphere. A bare `&[Vec3]` could be the mesh's own positions by mistake;
//! this type can only come from the spherical parametrisation or from one of the
//! checked constructors below, so every holder may assume it.

use std::fmt;

use crate::Vec3;

/// How far from 1 a stored length may be (the maps write normalised vectors,
/// within a few ulps of 1).
pub const UNIT_TOLERANCE: f64 = 1e-9;

/// Unit vectors, `positions[v]` for vertex `v`.
#[derive(Clone, Debug, PartialEq)]
pub struct SpherePositions(Vec<Vec3>);

/// Why positions are not a parameter sphere; vertex indices are 0-based.
#[derive(Clone, Debug, PartialEq)]
pub enum SpherePositionsError {
    /// A coordinate is NaN or infinite.
    NonFinite {
        /// The vertex.
        vertex: usize,
    },
    /// A vector's length is not 1 (within [`UNIT_TOLERANCE`]).
    NotUnit {
        /// The vertex.
        vertex: usize,
        /// Its length.
        length: f64,
    },
    /// A direction has length 0, so it names no point of the sphere.
    Zero {
        /// The vertex.
        vertex: usize,
    },
}

impl fmt::Display for SpherePositionsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { vertex } => {
                write!(f, "sphere vertex {vertex} has a non-finite coordinate")
            }
            Self::NotUnit { vertex, length } => write!(
                f,
                "sphere vertex {vertex} has length {length}, not 1 (normalise the directions first)"
            ),
            Self::Zero { vertex } => {
                write!(f, "sphere vertex {vertex} is at the origin: no direction")
            }
        }
    }
}

impl std::error::Error for SpherePositionsError {}

impl SpherePositions {
    /// Unit vectors as given, unchanged: each must be finite with length 1 within
    /// [`UNIT_TOLERANCE`]. What a file stored reads back bit for bit.
    pub fn new(positions: Vec<Vec3>) -> Result<Self, SpherePositionsError> {
        for (vertex, p) in positions.iter().enumerate() {
            Self::check_unit(vertex, p)?;
        }
        Ok(Self(positions))
    }

    /// Unit vectors, checked as [`SpherePositions::new`] checks them and then
    /// divided by their length, so that every holder gets vectors of length 1
    /// to rounding and none normalises again. What a map's result is stored as.
    pub fn normalised(mut positions: Vec<Vec3>) -> Result<Self, SpherePositionsError> {
        for (vertex, p) in positions.iter_mut().enumerate() {
            *p /= Self::check_unit(vertex, p)?;
        }
        Ok(Self(positions))
    }

    /// The length of `p`, which must be finite and 1 within [`UNIT_TOLERANCE`].
    fn check_unit(vertex: usize, p: &Vec3) -> Result<f64, SpherePositionsError> {
        if !p.iter().all(|x| x.is_finite()) {
            return Err(SpherePositionsError::NonFinite { vertex });
        }
        let length = p.norm();
        if (length - 1.0).abs() > UNIT_TOLERANCE {
            return Err(SpherePositionsError::NotUnit { vertex, length });
        }
        Ok(length)
    }

    /// The unit vectors of finite, non-zero directions (each divided by its
    /// length), for example a star-shaped mesh's positions about its centre.
    pub fn from_directions(directions: &[Vec3]) -> Result<Self, SpherePositionsError> {
        directions
            .iter()
            .enumerate()
            .map(|(vertex, p)| {
                if !p.iter().all(|x| x.is_finite()) {
                    return Err(SpherePositionsError::NonFinite { vertex });
                }
                let length = p.norm();
                if length > 0.0 && length.is_finite() {
                    Ok(p / length)
                } else {
                    Err(SpherePositionsError::Zero { vertex })
                }
            })
            .collect::<Result<Vec<_>, _>>()
            .map(Self)
    }

    /// The vectors.
    pub fn as_slice(&self) -> &[Vec3] {
        &self.0
    }

    /// The vectors, owned.
    pub fn into_vec(self) -> Vec<Vec3> {
        self.0
    }
}

impl std::ops::Deref for SpherePositions {
    type Target = [Vec3];
    fn deref(&self) -> &[Vec3] {
        &self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalised_divides_by_the_length_and_new_keeps_the_bits() {
        let nearly = Vec3::new(0.0, 0.6, 0.8) * (1.0 + 3e-10);
        let kept = SpherePositions::new(vec![nearly]).unwrap();
        assert_eq!(kept[0], nearly);
        let unit = SpherePositions::normalised(vec![nearly]).unwrap();
        assert!((unit[0].norm() - 1.0).abs() < 1e-15 && unit[0] != nearly);
        assert_eq!(SpherePositions::new(unit.to_vec()).unwrap(), unit);
        assert!(SpherePositions::normalised(vec![Vec3::new(2.0, 0.0, 0.0)]).is_err());
    }

    #[test]
    fn only_finite_unit_vectors_make_a_sphere() {
        let ok = SpherePositions::new(vec![Vec3::x(), Vec3::new(0.0, 0.6, 0.8)]).unwrap();
        assert_eq!(ok.len(), 2);
        assert_eq!(
            SpherePositions::new(vec![Vec3::x(), Vec3::new(2.0, 0.0, 0.0)]).unwrap_err(),
            SpherePositionsError::NotUnit {
                vertex: 1,
                length: 2.0
            }
        );
        assert_eq!(
            SpherePositions::new(vec![Vec3::new(f64::NAN, 0.0, 0.0)]).unwrap_err(),
            SpherePositionsError::NonFinite { vertex: 0 }
        );
        let scaled = SpherePositions::from_directions(&[Vec3::new(0.0, 3.0, 4.0)]).unwrap();
        assert!((scaled[0] - Vec3::new(0.0, 0.6, 0.8)).norm() < 1e-15);
        assert_eq!(
            SpherePositions::from_directions(&[Vec3::x(), Vec3::zeros()]).unwrap_err(),
            SpherePositionsError::Zero { vertex: 1 }
        );
    }
}
