//! Profiles the paper-faithful dense run (kriging-linear, fixed:10, ≤ 11 IMFs) on a
//! real mesh and its sphere, so that changes to the dense engines can be measured
//! phase by phase and checked bit for bit against a previous build (the printed
//! checksum hashes every output bit). The crate does no IO, hence the tiny OBJ
//! reader for `v` and triangular `f` lines; write the sphere with `empiq param`.
//!
//! Run: `cargo run --release -p empiq-emd --example dense_profile -- MESH.obj
//! SPHERE.obj [RUNS] [kriging-linear|rbf-cubic]`, e.g. with david and
//! `empiq param david.obj -o david-sphere.obj`.

use std::time::Instant;

use empiq_emd::{EmdOptions, EnvelopeKind, Signal, StopRule, decompose};
use empiq_mesh::{SphereMesh, TriangleSoup, Vec3};

/// Vertices and triangles of an OBJ with triangular faces (1-based, `a/b/c` allowed).
fn read_obj(path: &str) -> TriangleSoup {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut soup = TriangleSoup {
        positions: Vec::new(),
        triangles: Vec::new(),
    };
    for (line_no, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let bad = || -> String { format!("{path}:{}: cannot parse {line:?}", line_no + 1) };
        match words.next() {
            Some("v") => {
                let c: Vec<f64> = words
                    .take(3)
                    .map(|w| w.parse().unwrap_or_else(|_| panic!("{}", bad())))
                    .collect();
                assert_eq!(c.len(), 3, "{}", bad());
                soup.positions.push(Vec3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let ids: Vec<u32> = words
                    .map(|w| {
                        let first = w.split('/').next().unwrap_or(w);
                        first.parse::<u32>().unwrap_or_else(|_| panic!("{}", bad())) - 1
                    })
                    .collect();
                assert_eq!(ids.len(), 3, "{}", bad());
                soup.triangles.push([ids[0], ids[1], ids[2]]);
            }
            _ => {}
        }
    }
    soup
}

/// FNV-1a over the bits of every value, so two builds can be compared exactly.
fn checksum(values: impl IntoIterator<Item = f64>) -> u64 {
    values.into_iter().fold(0xcbf2_9ce4_8422_2325, |h, v| {
        (h ^ v.to_bits()).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        eprintln!("usage: dense_profile MESH.obj SPHERE.obj [RUNS] [ENVELOPE]");
        std::process::exit(2);
    }
    let mesh = SphereMesh::from_soup(read_obj(&args[1])).expect("a genus-0 mesh");
    let sphere = empiq_mesh::SpherePositions::from_directions(&read_obj(&args[2]).positions)
        .expect("a sphere of finite, non-zero directions");
    let runs: usize = args.get(3).map_or(3, |r| r.parse().expect("RUNS"));
    let envelope: EnvelopeKind = args.get(4).map_or(EnvelopeKind::KrigingLinear, |e| {
        e.parse().expect("ENVELOPE")
    });
    let x = Signal::radius(&mesh, None)
        .expect("radius")
        .channels
        .remove(0)
        .values;
    let options = EmdOptions {
        envelope: envelope.into(),
        stop: StopRule::Fixed(10),
        max_imfs: 11,
        ..Default::default()
    };
    println!(
        "run | wall s | setup | extrema | envelopes | update | IMFs | sifts | regularised | checksum"
    );
    for run in 0..runs {
        let t = Instant::now();
        let d = decompose(&mesh, &sphere, &x, &options, &mut |_| {}).expect("decomposes");
        let wall = t.elapsed().as_secs_f64();
        let p = d.timings;
        let sifts: u32 = d.diagnostics.iter().map(|g| g.sifts).sum();
        let regularised = d.diagnostics.iter().filter(|g| g.regularised).count();
        let sum = checksum(d.imfs.iter().chain(&d.residual).copied());
        println!(
            "{run} | {wall:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {} | {sifts} | {regularised} | {sum:016x}",
            p.setup,
            p.extrema,
            p.envelopes,
            p.update,
            d.imf_count()
        );
    }
}
