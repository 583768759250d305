//! Same input and options give byte-identical pictures, whatever the threads.
//!
//! Figures are compared across runs and machines (and goldens across commits),
//! so the rasteriser must not depend on rayon's scheduling.

mod support;

use empiq_render::{Colouring, Image, Panel, RenderOptions, Rgb, View, render_grid};
use support::geodesic_sphere;

/// A figure exercising every code path: both maps, flat colour, a per-panel
/// view, several bands per panel, and triangles spanning band boundaries.
fn figure() -> Image {
    let (unit, triangles) = geodesic_sphere(12);
    let positions = empiq_testkit::radially_bumped(&unit, 0.2);
    let imf: Vec<f64> = positions
        .iter()
        .map(|p| (7.0 * p.x).sin() * (3.0 * p.y).cos())
        .collect();
    let radius: Vec<f64> = positions.iter().map(|p| p.norm()).collect();
    let panels = [
        Panel::new(
            &positions,
            &triangles,
            Colouring::diverging(&imf, None).unwrap(),
            "IMF 1",
        ),
        Panel::new(
            &positions,
            &triangles,
            Colouring::sequential(&radius, None).unwrap(),
            "residual",
        )
        .with_view(View {
            azimuth_deg: 200.0,
            elevation_deg: -35.0,
        }),
        Panel::new(
            &positions,
            &triangles,
            Colouring::flat(Rgb::new(190, 190, 200)),
            "mesh",
        ),
    ];
    let options = RenderOptions {
        supersample: 2,
        ..RenderOptions::default()
    };
    render_grid(&panels, 2, 160, 144, &options).unwrap()
}

fn in_pool(threads: usize) -> Image {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(figure)
}

#[test]
fn repeated_renders_are_byte_identical() {
    let (a, b) = (figure(), figure());
    assert_eq!(a.as_rgb8(), b.as_rgb8());
    assert_eq!(a.encode_png(), b.encode_png());
}

#[test]
fn thread_count_does_not_change_a_single_byte() {
    let reference = in_pool(1);
    let default_pool = figure();
    assert_eq!(
        reference.as_rgb8(),
        default_pool.as_rgb8(),
        "1 thread vs default pool"
    );
    for threads in [2, 3, 5] {
        assert_eq!(
            reference.as_rgb8(),
            in_pool(threads).as_rgb8(),
            "1 vs {threads} threads"
        );
    }
    assert_eq!(reference.encode_png(), default_pool.encode_png());
}

#[test]
fn png_round_trips_and_written_files_match_the_encoding() {
    let image = figure();
    let bytes = image.encode_png();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(support::decode_png(&bytes), image);
    let dir = std::env::temp_dir().join(format!("empiq-render-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("figure.png");
    image.write_png(&path).unwrap();
    // Overwriting an existing file works and leaves no temporary behind.
    image.write_png(&path).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), bytes);
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("figure.png")]);
    std::fs::remove_dir_all(&dir).unwrap();
}
