//! The orthographic camera, the light, and the checks that a mesh can be seen.
//!
//! A decomposition is judged by comparing panels, so every panel of the same
//! mesh must be framed the same way: the camera is orthographic (no
//! perspective distortion of amplitudes), its direction is given by two angles,
//! and it is fitted tightly to the mesh's projected extent. The light moves with
//! the camera so that the lit side is always the one in view.
//!
//! This module also does the geometric validation of a panel's mesh, without
//! allocating, so a figure can refuse bad input before any pixel buffer exists.

use empiq_mesh::Vec3;

use crate::RenderError;
use crate::raster::NO_TRIANGLE;

/// A viewing direction, in degrees, in the mesh's own coordinates with `+z` up.
///
/// The camera sits in the direction
/// `(cos(el) cos(az), cos(el) sin(az), sin(el))` from the mesh and looks back at
/// it. `View { azimuth_deg: 0, elevation_deg: 0 }` looks from `+x`, with `+y` to
/// the right of the picture and `+z` up; increasing the azimuth turns the camera
/// anticlockwise seen from above, increasing the elevation raises it. The
/// picture's right-hand direction is always `(-sin(az), cos(az), 0)`, so looking
/// straight down (`elevation_deg = 90`) is well defined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Angle around `+z` from `+x` towards `+y`.
    pub azimuth_deg: f64,
    /// Angle above the `xy` plane.
    pub elevation_deg: f64,
}

impl Default for View {
    /// Three-quarter view from slightly above: azimuth 30, elevation 20.
    fn default() -> Self {
        Self {
            azimuth_deg: 30.0,
            elevation_deg: 20.0,
        }
    }
}

/// Weight of the light that reaches every surface regardless of orientation.
pub(crate) const AMBIENT: f64 = 0.25;
/// Weight of the Lambertian term `|n . l|`.
pub(crate) const DIFFUSE: f64 = 0.7;

/// Direction of the light, towards the light source, in camera coordinates
/// (right, up, towards the viewer): a headlight raised and moved left a little,
/// so that relief casts gentle shading instead of a flat disc.
const LIGHT_IN_CAMERA: [f64; 3] = [-0.35, 0.45, 1.0];

/// Projected widths below this fraction of the mesh's half-extent count as zero.
const FLAT_TOLERANCE: f64 = 1e-9;
/// Total area of the normalised mesh (largest half-extent 0.5) below which the
/// mesh counts as having no area.
const AREA_TOLERANCE: f64 = 1e-12;

/// An orthonormal camera frame for a [`View`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct CameraFrame {
    /// Picture right.
    pub right: Vec3,
    /// Picture up.
    pub up: Vec3,
    /// From the mesh towards the camera; larger `p . towards_viewer` is nearer.
    pub towards_viewer: Vec3,
    /// Unit vector towards the light.
    pub light: Vec3,
}

impl CameraFrame {
    /// The frame of `view`.
    ///
    /// # Errors
    /// [`RenderError::InvalidView`] if an angle is not finite.
    pub fn new(view: View) -> Result<Self, RenderError> {
        if !view.azimuth_deg.is_finite() || !view.elevation_deg.is_finite() {
            return Err(RenderError::InvalidView {
                azimuth_deg: view.azimuth_deg,
                elevation_deg: view.elevation_deg,
            });
        }
        let (az, el) = (
            view.azimuth_deg.to_radians(),
            view.elevation_deg.to_radians(),
        );
        let towards_viewer = Vec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
        let right = Vec3::new(-az.sin(), az.cos(), 0.0);
        let up = towards_viewer.cross(&right);
        let [lr, lu, lv] = LIGHT_IN_CAMERA;
        let light = (right * lr + up * lu + towards_viewer * lv).normalize();
        Ok(Self {
            right,
            up,
            towards_viewer,
            light,
        })
    }
}

/// A mesh checked to be drawable from a view, with the numbers needed to place
/// it in a picture.
///
/// Positions are used in normalised form `q = (p - centre) / (2 H)`, where `H`
/// is the largest half-extent of the referenced vertices' bounding box, so that
/// products of coordinates can neither overflow nor lose all precision.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Framing {
    pub frame: CameraFrame,
    /// Bounding-box centre, pre-halved: `centre / 2`.
    half_centre: Vec3,
    /// Largest half-extent of the bounding box, halved again: `H / 2`.
    quarter_extent: f64,
    /// Bounds of `q . right` over the referenced vertices.
    pub right_range: (f64, f64),
    /// Bounds of `q . up` over the referenced vertices.
    pub up_range: (f64, f64),
}

impl Framing {
    /// Validates `positions`/`triangles` and frames them for `view`.
    ///
    /// Checks, in this order: at least one triangle; every index in range;
    /// every position finite; a non-zero total area; a projected bounding box
    /// that is not flat in either picture direction.
    pub fn new(
        positions: &[Vec3],
        triangles: &[[u32; 3]],
        view: View,
    ) -> Result<Self, RenderError> {
        let frame = CameraFrame::new(view)?;
        if triangles.is_empty() {
            return Err(RenderError::EmptyTriangles);
        }
        if triangles.len() >= NO_TRIANGLE as usize {
            return Err(RenderError::TooManyTriangles {
                count: triangles.len(),
            });
        }
        for (triangle, corners) in triangles.iter().enumerate() {
            if let Some(&index) = corners.iter().find(|&&i| i as usize >= positions.len()) {
                return Err(RenderError::TriangleIndexOutOfRange {
                    triangle,
                    index,
                    vertex_count: positions.len(),
                });
            }
        }
        if let Some(vertex) = positions
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            return Err(RenderError::NonFinitePosition { vertex });
        }

        let mut low = Vec3::repeat(f64::INFINITY);
        let mut high = Vec3::repeat(f64::NEG_INFINITY);
        for &index in triangles.iter().flatten() {
            let p = positions[index as usize];
            low = low.inf(&p);
            high = high.sup(&p);
        }
        // Halving before subtracting keeps every intermediate finite even for
        // coordinates near f64::MAX.
        let half_centre = (low * 0.5 + high * 0.5) * 0.5;
        let quarter_extent = ((high * 0.5 - low * 0.5) * 0.5).max();
        if quarter_extent <= 0.0 {
            return Err(RenderError::ZeroArea);
        }
        let mut framing = Self {
            frame,
            half_centre,
            quarter_extent,
            right_range: (f64::INFINITY, f64::NEG_INFINITY),
            up_range: (f64::INFINITY, f64::NEG_INFINITY),
        };

        let mut twice_area = 0.0;
        for corners in triangles {
            let [a, b, c] = corners.map(|i| framing.normalised(positions[i as usize]));
            twice_area += (b - a).cross(&(c - a)).norm();
        }
        let has_area = twice_area * 0.5 > AREA_TOLERANCE;
        if !has_area {
            return Err(RenderError::ZeroArea);
        }

        let (mut right_range, mut up_range) = (framing.right_range, framing.up_range);
        for &index in triangles.iter().flatten() {
            let q = framing.normalised(positions[index as usize]);
            let (x, y) = (q.dot(&frame.right), q.dot(&frame.up));
            right_range = (right_range.0.min(x), right_range.1.max(x));
            up_range = (up_range.0.min(y), up_range.1.max(y));
        }
        framing.right_range = right_range;
        framing.up_range = up_range;
        // Extents relative to the largest half-extent H (q is in units of 2H).
        let width = 2.0 * (right_range.1 - right_range.0);
        let height = 2.0 * (up_range.1 - up_range.0);
        let visible = width > FLAT_TOLERANCE && height > FLAT_TOLERANCE;
        if !visible {
            return Err(RenderError::FlatInView {
                azimuth_deg: view.azimuth_deg,
                elevation_deg: view.elevation_deg,
                width,
                height,
            });
        }
        Ok(framing)
    }

    /// `(p - centre) / (2 H)`, computed without overflow.
    pub fn normalised(&self, p: Vec3) -> Vec3 {
        (p * 0.25 - self.half_centre * 0.5) / self.quarter_extent
    }
}

/// `AMBIENT + DIFFUSE |n . l|` for a unit (or zero) normal `n`.
pub(crate) fn shade(normal: Vec3, light: Vec3) -> f64 {
    AMBIENT + DIFFUSE * normal.dot(&light).abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).norm() < 1e-12
    }

    #[test]
    fn frame_from_plus_x_has_y_right_and_z_up() {
        let f = CameraFrame::new(View {
            azimuth_deg: 0.0,
            elevation_deg: 0.0,
        })
        .unwrap();
        assert!(close(f.towards_viewer, Vec3::x()));
        assert!(close(f.right, Vec3::y()));
        assert!(close(f.up, Vec3::z()));
    }

    #[test]
    fn frame_is_orthonormal_and_right_handed_even_looking_down() {
        for (az, el) in [(30.0, 20.0), (200.0, -45.0), (0.0, 90.0), (77.0, -90.0)] {
            let f = CameraFrame::new(View {
                azimuth_deg: az,
                elevation_deg: el,
            })
            .unwrap();
            for v in [f.right, f.up, f.towards_viewer, f.light] {
                assert!((v.norm() - 1.0).abs() < 1e-12);
            }
            assert!(f.right.dot(&f.up).abs() < 1e-12);
            assert!(f.right.dot(&f.towards_viewer).abs() < 1e-12);
            assert!(close(f.right.cross(&f.up), f.towards_viewer), "{az} {el}");
        }
    }

    #[test]
    fn non_finite_angles_are_refused() {
        let view = View {
            azimuth_deg: f64::NAN,
            elevation_deg: 0.0,
        };
        assert!(matches!(
            CameraFrame::new(view),
            Err(RenderError::InvalidView { .. })
        ));
    }

    #[test]
    fn normalisation_survives_huge_coordinates() {
        let big = f64::MAX / 2.0;
        let positions = [
            Vec3::new(-big, -big, 0.0),
            Vec3::new(big, -big, 0.0),
            Vec3::new(0.0, big, big),
        ];
        let framing = Framing::new(&positions, &[[0, 1, 2]], View::default()).unwrap();
        for p in positions {
            let q = framing.normalised(p);
            assert!(
                q.iter().all(|c| c.is_finite() && c.abs() <= 0.5 + 1e-12),
                "{q:?}"
            );
        }
    }

    #[test]
    fn shade_is_two_sided() {
        let light = Vec3::z();
        assert_eq!(shade(Vec3::z(), light), shade(-Vec3::z(), light));
        assert!((shade(Vec3::z(), light) - (AMBIENT + DIFFUSE)).abs() < 1e-15);
        assert_eq!(shade(Vec3::zeros(), light), AMBIENT);
    }
}
