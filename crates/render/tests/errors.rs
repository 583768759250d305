//! Every kind of bad input gets its own error, never a panic or an empty PNG.
//!
//! The CLI passes these messages to users, so each test also checks that the
//! message names the offending element.

mod support;

use empiq_mesh::Vec3;
use empiq_render::{
    Colouring, MAX_IMAGE_SIDE, Panel, RenderError, RenderOptions, Rgb, View, render_grid,
    render_mesh, render_panel,
};
use support::geodesic_sphere;

const GREY: Rgb = Rgb::new(180, 180, 180);

fn sphere() -> (Vec<Vec3>, Vec<[u32; 3]>) {
    geodesic_sphere(2)
}

fn render(positions: &[Vec3], triangles: &[[u32; 3]], colouring: Colouring<'_>) -> RenderError {
    let panel = Panel::new(positions, triangles, colouring, "bad");
    render_panel(&panel, 64, 64, &RenderOptions::default()).expect_err("bad input must fail")
}

#[test]
fn empty_triangle_list() {
    let (positions, _) = sphere();
    let error = render(&positions, &[], Colouring::flat(GREY));
    assert!(matches!(error, RenderError::EmptyTriangles), "{error}");
}

#[test]
fn triangle_index_out_of_range_names_the_triangle() {
    let (positions, mut triangles) = sphere();
    let n = positions.len() as u32;
    triangles[7][2] = n + 3;
    let error = render(&positions, &triangles, Colouring::flat(GREY));
    assert!(
        matches!(error, RenderError::TriangleIndexOutOfRange { triangle: 7, index, vertex_count }
            if index == n + 3 && vertex_count == n as usize),
        "{error}"
    );
    assert!(error.to_string().contains("triangle 7"), "{error}");
}

#[test]
fn non_finite_position_names_the_vertex() {
    let (mut positions, triangles) = sphere();
    positions[5].y = f64::INFINITY;
    let error = render(&positions, &triangles, Colouring::flat(GREY));
    assert!(
        matches!(error, RenderError::NonFinitePosition { vertex: 5 }),
        "{error}"
    );
}

#[test]
fn coincident_points_have_zero_area() {
    let (positions, triangles) = sphere();
    let collapsed = vec![Vec3::new(1.0, 2.0, 3.0); positions.len()];
    let error = render(&collapsed, &triangles, Colouring::flat(GREY));
    assert!(matches!(error, RenderError::ZeroArea), "{error}");
}

#[test]
fn collinear_points_have_zero_area() {
    let (positions, triangles) = sphere();
    let line: Vec<Vec3> = positions
        .iter()
        .map(|p| Vec3::new(p.x, 2.0 * p.x, -p.x))
        .collect();
    let error = render(&line, &triangles, Colouring::flat(GREY));
    assert!(matches!(error, RenderError::ZeroArea), "{error}");
}

#[test]
fn flat_mesh_seen_edge_on_is_refused_but_seen_face_on_renders() {
    let (positions, triangles) = sphere();
    // Squash the sphere into the plane x = 0 and look at it from +x and from +y.
    let disc: Vec<Vec3> = positions.iter().map(|p| Vec3::new(0.0, p.y, p.z)).collect();
    let panel = Panel::new(&disc, &triangles, Colouring::flat(GREY), "disc");
    let options = RenderOptions::default();
    let face_on = panel.clone().with_view(View {
        azimuth_deg: 0.0,
        elevation_deg: 0.0,
    });
    assert!(render_mesh(&face_on, 64, 64, &options).is_ok());
    let edge_on = panel.with_view(View {
        azimuth_deg: 90.0,
        elevation_deg: 0.0,
    });
    let error = render_mesh(&edge_on, 64, 64, &options).unwrap_err();
    assert!(
        matches!(
            error,
            RenderError::FlatInView {
                azimuth_deg: 90.0,
                ..
            }
        ),
        "{error}"
    );
}

#[test]
fn values_of_the_wrong_length() {
    let (positions, triangles) = sphere();
    let values = vec![0.5; positions.len() - 1];
    let colouring = Colouring::sequential(&values, None).unwrap();
    let error = render(&positions, &triangles, colouring);
    assert!(
        matches!(error, RenderError::ValueCountMismatch { values, vertices }
            if values + 1 == vertices && vertices == positions.len()),
        "{error}"
    );
}

#[test]
fn nan_values_name_the_first_bad_vertex() {
    let mut values = vec![0.25, -0.5, 1.0, 2.0];
    values[2] = f64::NAN;
    values[3] = f64::INFINITY;
    for error in [
        Colouring::diverging(&values, None).unwrap_err(),
        Colouring::sequential(&values, None).unwrap_err(),
    ] {
        assert!(
            matches!(error, RenderError::NonFiniteValue { vertex: 2, .. }),
            "{error}"
        );
        assert!(error.to_string().contains("vertex 2"), "{error}");
    }
    let all_nan = vec![f64::NAN; 3];
    let error = Colouring::diverging(&all_nan, None).unwrap_err();
    assert!(
        matches!(error, RenderError::NonFiniteValue { vertex: 0, .. }),
        "{error}"
    );
}

#[test]
fn empty_values() {
    assert!(matches!(
        Colouring::diverging(&[], None),
        Err(RenderError::NoValues)
    ));
    assert!(matches!(
        Colouring::sequential(&[], None),
        Err(RenderError::NoValues)
    ));
}

#[test]
fn constant_field_under_a_diverging_map() {
    for constant in [0.0, 3.5, -1e-12] {
        let values = vec![constant; 10];
        for limit in [None, Some(1.0)] {
            let error = Colouring::diverging(&values, limit).unwrap_err();
            assert!(
                matches!(error, RenderError::ConstantField { value } if value == constant),
                "{error}"
            );
        }
    }
    // A constant residual is legitimate under the sequential map.
    let (positions, triangles) = sphere();
    let constant = vec![2.0; positions.len()];
    let colouring = Colouring::sequential(&constant, None).unwrap();
    assert_eq!(colouring.range(), Some((2.0, 2.0)));
    let panel = Panel::new(&positions, &triangles, colouring, "constant residual");
    assert!(render_panel(&panel, 64, 64, &RenderOptions::default()).is_ok());
}

#[test]
fn unusable_ranges() {
    let values = [-1.0, 1.0];
    for limit in [0.0, -2.0, f64::NAN, f64::INFINITY] {
        let error = Colouring::diverging(&values, Some(limit)).unwrap_err();
        assert!(
            matches!(error, RenderError::InvalidRange { .. }),
            "{limit}: {error}"
        );
    }
    for range in [(1.0, 0.0), (f64::NAN, 1.0), (0.0, f64::INFINITY)] {
        let error = Colouring::sequential(&values, Some(range)).unwrap_err();
        assert!(
            matches!(error, RenderError::InvalidRange { .. }),
            "{range:?}: {error}"
        );
    }
}

#[test]
fn zero_and_absurd_image_sizes() {
    let (positions, triangles) = sphere();
    let panel = Panel::new(&positions, &triangles, Colouring::flat(GREY), "size");
    let options = RenderOptions::default();
    for (w, h) in [
        (0, 64),
        (64, 0),
        (MAX_IMAGE_SIDE + 1, 64),
        (u32::MAX, u32::MAX),
    ] {
        let error = render_mesh(&panel, w, h, &options).unwrap_err();
        assert!(
            matches!(error, RenderError::ImageSize { .. }),
            "{w} x {h}: {error}"
        );
        let error = render_panel(&panel, w, h, &options).unwrap_err();
        assert!(
            matches!(error, RenderError::ImageSize { .. }),
            "{w} x {h}: {error}"
        );
    }
    // Each panel is fine but the figure would be too wide.
    let panels = vec![panel.clone(); 3];
    let error = render_grid(&panels, 3, 6000, 64, &options).unwrap_err();
    assert!(
        matches!(error, RenderError::ImageSize { width: 18000, .. }),
        "{error}"
    );
    let error = render_panel(&panel, 40, 40, &options).unwrap_err();
    assert!(
        matches!(error, RenderError::PanelTooSmall { .. }),
        "{error}"
    );
}

#[test]
fn bad_options() {
    let (positions, triangles) = sphere();
    let panel = Panel::new(&positions, &triangles, Colouring::flat(GREY), "options");
    for supersample in [0, 5] {
        let options = RenderOptions {
            supersample,
            ..RenderOptions::default()
        };
        let error = render_panel(&panel, 64, 64, &options).unwrap_err();
        assert!(matches!(error, RenderError::Supersample { .. }), "{error}");
    }
    for text_scale in [0, 17] {
        let options = RenderOptions {
            text_scale: Some(text_scale),
            ..RenderOptions::default()
        };
        let error = render_panel(&panel, 64, 64, &options).unwrap_err();
        assert!(matches!(error, RenderError::TextScale { .. }), "{error}");
    }
    let view = View {
        azimuth_deg: 0.0,
        elevation_deg: f64::INFINITY,
    };
    let options = RenderOptions {
        view,
        ..RenderOptions::default()
    };
    let error = render_panel(&panel, 64, 64, &options).unwrap_err();
    assert!(matches!(error, RenderError::InvalidView { .. }), "{error}");
    let error =
        render_panel(&panel.with_view(view), 64, 64, &RenderOptions::default()).unwrap_err();
    assert!(matches!(error, RenderError::InvalidView { .. }), "{error}");
}

#[test]
fn figure_errors_name_the_failing_panel() {
    let (positions, triangles) = sphere();
    let short = vec![1.0, 2.0];
    let good = Panel::new(&positions, &triangles, Colouring::flat(GREY), "good");
    let bad = Panel::new(
        &positions,
        &triangles,
        Colouring::sequential(&short, None).unwrap(),
        "IMF 2",
    );
    let options = RenderOptions::default();
    let error = render_grid(&[good.clone(), bad], 2, 64, 64, &options).unwrap_err();
    match &error {
        RenderError::Panel {
            index: 1,
            title,
            source,
        } => {
            assert_eq!(title, "IMF 2");
            assert!(matches!(
                **source,
                RenderError::ValueCountMismatch { values: 2, .. }
            ));
        }
        other => panic!("unexpected error {other}"),
    }
    assert!(
        error
            .to_string()
            .starts_with("panel 1 (\"IMF 2\"): the field has 2 values"),
        "{error}"
    );
    assert!(matches!(
        render_grid(&[], 2, 64, 64, &options),
        Err(RenderError::NoPanels)
    ));
    assert!(matches!(
        render_grid(&[good], 0, 64, 64, &options),
        Err(RenderError::ZeroColumns)
    ));
}

#[test]
fn write_png_reports_the_path() {
    let (positions, triangles) = sphere();
    let panel = Panel::new(&positions, &triangles, Colouring::flat(GREY), "io");
    let image = render_mesh(&panel, 16, 16, &RenderOptions::default()).unwrap();
    let path = std::env::temp_dir()
        .join("empiq-render-no-such-dir")
        .join("x.png");
    let error = image.write_png(&path).unwrap_err();
    assert!(
        matches!(&error, RenderError::Io { path: p, .. } if *p == path),
        "{error}"
    );
    assert!(
        error.to_string().contains("empiq-render-no-such-dir"),
        "{error}"
    );
}
