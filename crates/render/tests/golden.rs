//! Golden renders: small figures compared with committed PNGs by PSNR.
//!
//! Any change to the rasteriser, shading, colour maps, font or layout shows up
//! here. Small numeric differences (another platform's libm) stay far above the
//! 40 dB threshold; a real change falls below it. After an intended change,
//! regenerate with `EMPIQ_BLESS=1 cargo test -p empiq-render --test golden`
//! and look at the new PNGs in `tests/golden/` before committing them.

mod support;

use std::path::PathBuf;

use empiq_mesh::Vec3;
use empiq_render::{Colouring, Image, Panel, RenderOptions, Rgb, View, render_grid, render_panel};
use support::{decode_png, geodesic_sphere, psnr};

const MIN_PSNR_DB: f64 = 40.0;

fn golden_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("golden")
        .join(name)
}

fn check_golden(name: &str, image: &Image) {
    let path = golden_path(name);
    if std::env::var("EMPIQ_BLESS").is_ok_and(|v| v == "1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        image.write_png(&path).unwrap();
        eprintln!("blessed {}", path.display());
        return;
    }
    let bytes = std::fs::read(&path).unwrap_or_else(|e| {
        panic!(
            "cannot read golden {}: {e}; create it with EMPIQ_BLESS=1",
            path.display()
        )
    });
    let golden = decode_png(&bytes);
    let db = psnr(&golden, image);
    if db < MIN_PSNR_DB {
        let actual = std::env::temp_dir().join(format!("empiq-render-actual-{name}"));
        image.write_png(&actual).unwrap();
        panic!(
            "{name}: PSNR {db:.1} dB < {MIN_PSNR_DB} dB against {}; this render is at {}",
            path.display(),
            actual.display()
        );
    }
}

struct Blob {
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    imf: Vec<f64>,
    residual: Vec<f64>,
}

fn blob() -> Blob {
    let (unit, triangles) = geodesic_sphere(10);
    let positions = empiq_testkit::radially_bumped(&unit, 0.15);
    let imf = positions
        .iter()
        .map(|p| 3e-3 * (4.0 * p.x).sin() * (5.0 * p.z).cos())
        .collect();
    let residual = positions.iter().map(|p| p.norm()).collect();
    Blob {
        positions,
        triangles,
        imf,
        residual,
    }
}

#[test]
fn golden_imf_panel() {
    let b = blob();
    let colouring = Colouring::diverging(&b.imf, None).unwrap();
    let panel = Panel::new(&b.positions, &b.triangles, colouring, "IMF 1, 12 extrema");
    let image = render_panel(&panel, 128, 128, &RenderOptions::default()).unwrap();
    check_golden("imf_panel.png", &image);
}

#[test]
fn golden_residual_panel_from_another_view() {
    let b = blob();
    let colouring = Colouring::sequential(&b.residual, None).unwrap();
    let panel = Panel::new(&b.positions, &b.triangles, colouring, "residual").with_view(View {
        azimuth_deg: 120.0,
        elevation_deg: 40.0,
    });
    let image = render_panel(&panel, 128, 128, &RenderOptions::default()).unwrap();
    check_golden("residual_panel.png", &image);
}

#[test]
fn golden_grid() {
    let b = blob();
    let panels = [
        Panel::new(
            &b.positions,
            &b.triangles,
            Colouring::diverging(&b.imf, Some(1e-3)).unwrap(),
            "IMF 1 clipped",
        ),
        Panel::new(
            &b.positions,
            &b.triangles,
            Colouring::flat(Rgb::new(200, 190, 170)),
            "input",
        ),
        Panel::new(
            &b.positions,
            &b.triangles,
            Colouring::sequential(&b.residual, Some((0.9, 1.0))).unwrap(),
            "residual",
        )
        .with_view(View {
            azimuth_deg: -60.0,
            elevation_deg: -10.0,
        }),
    ];
    let options = RenderOptions {
        supersample: 2,
        ..RenderOptions::default()
    };
    let image = render_grid(&panels, 2, 96, 96, &options).unwrap();
    assert_eq!((image.width(), image.height()), (192, 192));
    check_golden("grid.png", &image);
}
