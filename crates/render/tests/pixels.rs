//! Renders with known answers: where things must appear and in what colour.
//!
//! These checks pin the conventions the crate documents (camera axes, the
//! diverging map's sign, the z-buffer, the background, the colour bar's
//! direction) with pixel probes that any regression in them would break.

mod support;

use empiq_mesh::Vec3;
use empiq_render::{Colouring, Panel, RenderOptions, Rgb, View, render_mesh, render_panel};
use support::{geodesic_sphere, mean_colour};

const FROM_PLUS_X: View = View {
    azimuth_deg: 0.0,
    elevation_deg: 0.0,
};

fn is_red(c: [f64; 3]) -> bool {
    c[0] > c[1] + 40.0 && c[0] > c[2] + 40.0
}

fn is_blue(c: [f64; 3]) -> bool {
    c[2] > c[0] + 20.0 && c[2] >= c[1]
}

fn is_grey(c: [f64; 3]) -> bool {
    (c[0] - c[1]).abs() < 8.0 && (c[1] - c[2]).abs() < 8.0
}

#[test]
fn sphere_coloured_by_height_is_red_on_top_blue_below_from_plus_x() {
    let (positions, triangles) = geodesic_sphere(8);
    let height: Vec<f64> = positions.iter().map(|p| p.z).collect();
    let panel = Panel::new(
        &positions,
        &triangles,
        Colouring::diverging(&height, None).unwrap(),
        "z",
    )
    .with_view(FROM_PLUS_X);
    let options = RenderOptions::default();
    let image = render_mesh(&panel, 200, 200, &options).unwrap();

    // The unit sphere fills the picture less a 5% margin: pixels 10..190.
    let top = mean_colour(&image, 100, 30, 5);
    let bottom = mean_colour(&image, 100, 170, 5);
    let middle = mean_colour(&image, 100, 100, 5);
    assert!(is_red(top), "top {top:?}");
    assert!(is_blue(bottom), "bottom {bottom:?}");
    assert!(is_grey(middle) && middle[0] > 150.0, "middle {middle:?}");

    // The light comes from the upper left: the lit top-left beats the bottom-right.
    let luma = |c: [f64; 3]| c[0] + c[1] + c[2];
    let (upper_left, lower_right) = (
        mean_colour(&image, 60, 100, 3),
        mean_colour(&image, 140, 100, 3),
    );
    assert!(is_grey(upper_left) && is_grey(lower_right));
    assert!(
        luma(upper_left) > luma(lower_right) + 30.0,
        "{upper_left:?} {lower_right:?}"
    );

    let background = options.background;
    for (x, y) in [
        (0, 0),
        (199, 0),
        (0, 199),
        (199, 199),
        (15, 15),
        (5, 100),
        (100, 5),
    ] {
        assert_eq!(
            image.pixel(x, y),
            Some(background),
            "({x}, {y}) should be background"
        );
    }
    for (x, y) in [(14, 100), (186, 100), (100, 14), (100, 186)] {
        assert_ne!(
            image.pixel(x, y),
            Some(background),
            "({x}, {y}) should be on the sphere"
        );
    }
}

#[test]
fn plus_y_is_on_the_right_when_looking_from_plus_x() {
    let (positions, triangles) = geodesic_sphere(8);
    let y: Vec<f64> = positions.iter().map(|p| p.y).collect();
    let panel = Panel::new(
        &positions,
        &triangles,
        Colouring::diverging(&y, None).unwrap(),
        "y",
    )
    .with_view(FROM_PLUS_X);
    let image = render_mesh(&panel, 100, 100, &RenderOptions::default()).unwrap();
    assert!(is_blue(mean_colour(&image, 25, 50, 3)));
    assert!(is_red(mean_colour(&image, 75, 50, 3)));
}

/// Two spheres along the view axis: the near one must hide the middle of the
/// far one, whichever comes first in the triangle list.
#[test]
fn z_buffer_shows_the_nearest_surface_regardless_of_order() {
    let (unit, unit_triangles) = geodesic_sphere(6);
    let near: Vec<Vec3> = unit
        .iter()
        .map(|p| p * 0.3 + Vec3::new(2.0, 0.0, 0.0))
        .collect();
    for near_first in [true, false] {
        let (first, second) = if near_first {
            (&near, &unit)
        } else {
            (&unit, &near)
        };
        let mut positions = first.clone();
        positions.extend_from_slice(second);
        let offset = first.len() as u32;
        let mut triangles = unit_triangles.clone();
        triangles.extend(unit_triangles.iter().map(|t| t.map(|i| i + offset)));
        // +1 on the near sphere, -1 on the far one.
        let values: Vec<f64> = positions
            .iter()
            .map(|p| if p.x > 1.5 { 1.0 } else { -1.0 })
            .collect();
        let panel = Panel::new(
            &positions,
            &triangles,
            Colouring::diverging(&values, None).unwrap(),
            "",
        )
        .with_view(FROM_PLUS_X);
        let image = render_mesh(&panel, 120, 120, &RenderOptions::default()).unwrap();
        assert!(
            is_red(mean_colour(&image, 60, 60, 5)),
            "near first: {near_first}"
        );
        assert!(
            is_blue(mean_colour(&image, 60, 25, 5)),
            "near first: {near_first}"
        );
    }
}

#[test]
fn flat_colour_is_shaded_but_keeps_its_hue() {
    let (positions, triangles) = geodesic_sphere(8);
    let panel = Panel::new(
        &positions,
        &triangles,
        Colouring::flat(Rgb::new(40, 200, 40)),
        "flat",
    );
    let image = render_mesh(&panel, 100, 100, &RenderOptions::default()).unwrap();
    let c = mean_colour(&image, 50, 50, 3);
    assert!(
        c[1] > 2.0 * c[0] && c[1] > 2.0 * c[2] && c[1] <= 200.0,
        "{c:?}"
    );
}

#[test]
fn values_beyond_the_given_limit_clamp_to_the_end_colours() {
    let (positions, triangles) = geodesic_sphere(8);
    let height: Vec<f64> = positions.iter().map(|p| p.z).collect();
    let full = Colouring::diverging(&height, None).unwrap();
    let clamped = Colouring::diverging(&height, Some(0.05)).unwrap();
    let render = |colouring| {
        let panel = Panel::new(&positions, &triangles, colouring, "").with_view(FROM_PLUS_X);
        render_mesh(&panel, 200, 200, &RenderOptions::default()).unwrap()
    };
    let (full, clamped) = (render(full), render(clamped));
    // At z = 0.5 the full range gives a pale red, the clamped one the darkest red.
    let (pale, dark) = (
        mean_colour(&full, 100, 55, 3),
        mean_colour(&clamped, 100, 55, 3),
    );
    assert!(is_red(pale) && is_red(dark));
    assert!(dark[1] + 40.0 < pale[1], "{dark:?} vs {pale:?}");
}

#[test]
fn panel_has_a_title_and_a_colour_bar_from_blue_to_red() {
    let (positions, triangles) = geodesic_sphere(8);
    let height: Vec<f64> = positions.iter().map(|p| p.z).collect();
    let panel = Panel::new(
        &positions,
        &triangles,
        Colouring::diverging(&height, None).unwrap(),
        "IMF 1",
    );
    let options = RenderOptions::default();
    let image = render_panel(&panel, 128, 128, &options).unwrap();
    // Text scale 1 at 128 px: title in rows 3..10, colour bar rows 110..115,
    // columns 14..113.
    let ink_in_title = (3..10)
        .flat_map(|y| (0..128).map(move |x| (x, y)))
        .filter(|&(x, y)| image.pixel(x, y) == Some(options.ink))
        .count();
    assert!(ink_in_title > 20, "title ink pixels: {ink_in_title}");
    let left = mean_colour(&image, 20, 112, 3);
    let right = mean_colour(&image, 107, 112, 3);
    let centre = mean_colour(&image, 64, 112, 1);
    assert!(is_blue(left), "{left:?}");
    assert!(is_red(right), "{right:?}");
    assert!(centre.iter().all(|&c| c > 230.0), "{centre:?}");
}

/// Shared edges are rasterised without cracks: with one sample per pixel, no
/// background pixel may appear inside the silhouette of a closed mesh, at any
/// picture size or view.
#[test]
fn closed_mesh_has_no_cracks() {
    let (positions, triangles) = geodesic_sphere(24);
    let panel = Panel::new(
        &positions,
        &triangles,
        Colouring::flat(Rgb::new(120, 120, 120)),
        "",
    );
    for (size, azimuth, elevation) in [(97, 0.0, 0.0), (160, 33.3, 21.7), (211, 301.0, -64.0)] {
        let view = View {
            azimuth_deg: azimuth,
            elevation_deg: elevation,
        };
        let options = RenderOptions {
            supersample: 1,
            view,
            ..RenderOptions::default()
        };
        let image = render_mesh(&panel, size, size, &options).unwrap();
        let centre = f64::from(size) / 2.0;
        // The unit sphere's silhouette has radius 0.45 size; stay well inside it.
        let radius = 0.43 * f64::from(size);
        for y in 0..size {
            for x in 0..size {
                let (dx, dy) = (f64::from(x) + 0.5 - centre, f64::from(y) + 0.5 - centre);
                if dx.hypot(dy) < radius {
                    assert_ne!(
                        image.pixel(x, y),
                        Some(options.background),
                        "crack at ({x}, {y}), size {size}, view {azimuth}/{elevation}"
                    );
                }
            }
        }
    }
}

/// The CLI renders validated meshes from the mesh crate: their accessors plug
/// straight into a panel.
#[test]
fn renders_a_sphere_mesh_from_the_mesh_crate() {
    let mesh = empiq_mesh::SphereMesh::from_soup(empiq_mesh::shapes::icosphere(3)).unwrap();
    let height: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
    let colouring = Colouring::diverging(&height, None).unwrap();
    let panel = Panel::new(mesh.positions(), mesh.triangles(), colouring, "icosphere 3")
        .with_view(FROM_PLUS_X);
    let image = render_mesh(&panel, 100, 100, &RenderOptions::default()).unwrap();
    assert!(is_red(mean_colour(&image, 50, 15, 3)));
    assert!(is_blue(mean_colour(&image, 50, 85, 3)));
}
