//! Runs the `relax` method on meshes and prints sweeps, seconds and flips,
//! for choosing and checking its defaults.
//!
//! ```text
//! cargo run --release -p xtask --example relax_probe -- [--central] [--jacobi] [--max-iters N] [--tolerance T] [--eta E] MESH...
//! ```

use std::time::Instant;

use empiq_mesh::{SphereMesh, weld};
use empiq_sphere::{ParamOptions, RelaxOptions, RelaxStart, Sweep, parametrize};

fn main() {
    let mut options = RelaxOptions::default();
    let mut meshes = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().expect("a value after the flag");
        match arg.as_str() {
            "--central" => options.start = RelaxStart::Central,
            "--tutte" => options.start = RelaxStart::Tutte,
            "--jacobi" => options.sweep = Sweep::Jacobi,
            "--max-iters" => options.max_iters = value().parse().expect("a sweep count"),
            "--tolerance" => options.tolerance = value().parse().expect("a number"),
            "--eta" => options.eta = value().parse().expect("a number"),
            _ => meshes.push(arg),
        }
    }
    for path in meshes {
        let started = Instant::now();
        let soup = match empiq_io::read_mesh(std::path::Path::new(&path)) {
            Ok(m) => m.soup,
            Err(e) => {
                eprintln!("{path}: {e}");
                continue;
            }
        };
        // Meshes that only validate after welding exact duplicates (the
        // manifest's `accept-after-weld`) are welded.
        let mesh = match SphereMesh::from_soup(soup.clone())
            .or_else(|_| SphereMesh::from_soup(weld(&soup, 0.0).0))
        {
            Ok(m) => m,
            Err(e) => {
                eprintln!("{path}: {e}");
                continue;
            }
        };
        let load = started.elapsed().as_secs_f64();
        let map = parametrize(&mesh, &ParamOptions::Relax(options)).expect("relax does not fail");
        let r = &map.report;
        println!(
            "{path}\tvertices {}\tload {load:.2} s\tsweeps {}\tmap {:.2} s\tflips {}\tconverged {}\tchange {:.1e}\tmean angle {:.3}\tspread {:.4}\tcollapse {}",
            mesh.vertex_count(),
            r.iterations,
            r.seconds,
            r.quality.flipped_triangles,
            r.diagnostics.converged,
            r.diagnostics.final_change,
            r.quality.mean_angle_distortion_deg,
            r.diagnostics.spread,
            r.diagnostics.collapse_detected,
        );
    }
}
