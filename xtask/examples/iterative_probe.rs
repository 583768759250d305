//! Convergence probe of the iterative biharmonic envelope on a real mesh: conjugate
//! gradient iterations and agreement with the direct solve for the extrema of the
//! radius signal and for sparser constraint sets, and for sets of at most
//! `ITERATIVE_FEW_CONSTRAINTS` the Green's-function path as well.
//!
//! `cargo run --release -p xtask --example iterative_probe -- MESH [STRIDE...]`; with
//! `PROBE_SUBDIVIDE=N` the mesh is midpoint-subdivided N times first (as the scaling
//! benchmarks do), with `PROBE_NOISE=AMPLITUDE:SEED` radial noise is added then
//! (`shapes::with_radial_noise`; the scaling benchmarks use `0.2:0xE3B1C02026`), with
//! `PROBE_SURFACE` the envelopes use the surface, not the sphere, and with
//! `PROBE_NO_DIRECT` the direct solve (and its comparison) is skipped, and with
//! `PROBE_LAPLACIAN=cotangent` the envelopes use the mesh's own cotangent Laplacian
//! instead of the default intrinsic Delaunay one, and with `PROBE_SHUFFLE=SEED` the
//! vertices are put in a pseudo-random order first. `MESH` may also be `icosphere:N`.
//! With `PROBE_SIFTS=N` it then sifts the radius N times as a decomposition does
//! (upper and lower fits side by side, each warm-started with ±(U − L)/2 of the
//! previous sift) and prints the extrema, iterations and time of every sift. With
//! `PROBE_COARSE=N` it also fits each constraint set with the coarse solver (a
//! background of about N vertices) and compares it with the direct solve, and the
//! sifts use it instead of the iterative solver (and print no iterations). With
//! `PROBE_DECOMPOSE=SOLVER` it only runs a full default decomposition with that
//! solver and prints every sift's extrema and every IMF's diagnostics.

use std::sync::Arc;
use std::time::Instant;

use empiquency::emd::envelope::{
    Biharmonic, BiharmonicCg, BiharmonicOperator, CoarseBiharmonic, CoarseDomain,
    ITERATIVE_FEW_CONSTRAINTS, IterativeOperator, relative_l2_difference,
};
use empiquency::emd::{Envelope, LaplacianKind, Signal, find_extrema};
use empiquency::mesh::SphereMesh;
use empiquency::sphere::{ParamOptions, parametrize};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args
        .first()
        .ok_or("usage: iterative_probe MESH [STRIDE...]")?;
    let strides: Vec<usize> = args[1..]
        .iter()
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    let loaded_soup = match path.strip_prefix("icosphere:") {
        Some(level) => empiquency::mesh::shapes::icosphere(level.parse()?),
        None => empiquency::io::read_mesh(path)?.soup,
    };
    let subdivisions: u32 = match std::env::var("PROBE_SUBDIVIDE") {
        Ok(n) => n.parse()?,
        Err(_) => 0,
    };
    let mut soup = (0..subdivisions).fold(loaded_soup, |s, _| {
        empiquency::mesh::shapes::midpoint_subdivide(&s)
    });
    if let Ok(noise) = std::env::var("PROBE_NOISE") {
        let (amplitude, seed) = noise
            .split_once(':')
            .ok_or("PROBE_NOISE is AMPLITUDE:SEED, e.g. 0.2:0xE3B1C02026")?;
        let seed = match seed.strip_prefix("0x") {
            Some(hex) => u64::from_str_radix(hex, 16)?,
            None => seed.parse()?,
        };
        soup = empiquency::mesh::shapes::with_radial_noise(soup, amplitude.parse()?, seed);
    }
    if let Ok(seed) = std::env::var("PROBE_SHUFFLE") {
        soup = shuffled(soup, seed.parse()?);
    }
    let mesh = SphereMesh::from_soup(soup)?;
    let sphere = if std::env::var_os("PROBE_SURFACE").is_some() {
        mesh.positions().to_vec()
    } else {
        parametrize(&mesh, &ParamOptions::default())?
            .positions
            .into_vec()
    };
    let x = Signal::radius(&mesh, None)?.channels.swap_remove(0).values;
    let laplacian: LaplacianKind = match std::env::var("PROBE_LAPLACIAN") {
        Ok(name) => name.parse()?,
        Err(_) => LaplacianKind::default(),
    };
    let n = mesh.vertex_count();
    if let Ok(solver) = std::env::var("PROBE_DECOMPOSE") {
        let options = empiquency::emd::EmdOptions {
            envelope: empiquency::emd::BiharmonicOptions {
                solver: solver.parse()?,
                laplacian,
                ..Default::default()
            }
            .into(),
            ..Default::default()
        };
        let unit = empiquency::mesh::SpherePositions::from_directions(&sphere)?;
        let t = Instant::now();
        let d = empiquency::emd::decompose(&mesh, &unit, &x, &options, &mut |p| {
            println!("  IMF {} sift {}: {}/{}", p.imf, p.sift, p.maxima, p.minima);
        })?;
        println!(
            "{solver}: {:.2} s, {} IMFs",
            t.elapsed().as_secs_f64(),
            d.imf_count()
        );
        for (k, g) in d.diagnostics.iter().enumerate() {
            println!(
                "  IMF {}: {} sifts {:?}, first {:?}, last {:?}, rms {:.4e}",
                k + 1,
                g.sifts,
                g.stop,
                g.first_sift,
                g.last_sift,
                g.rms
            );
        }
        return Ok(());
    }
    if laplacian == LaplacianKind::IntrinsicDelaunay {
        let start = Instant::now();
        let flipped =
            empiquency::mesh::intrinsic::IntrinsicDelaunay::new(&sphere, mesh.triangles());
        let flipping = start.elapsed().as_secs_f64();
        let (l, mass) = (flipped.laplacian(), flipped.lumped_mass());
        println!(
            "intrinsic Delaunay: {} flips of {} edges in {flipping:.2} s, L and M {:.2} s more ({} entries, total mass {:.6})",
            flipped.flips(),
            mesh.edge_count(),
            start.elapsed().as_secs_f64() - flipping,
            l.nnz(),
            mass.iter().sum::<f64>()
        );
    }
    let start = Instant::now();
    let fast_op = Arc::new(IterativeOperator::new(
        &sphere,
        mesh.triangles(),
        laplacian,
        "sphere",
    )?);
    println!(
        "{n} vertices, levels {:?}, set-up {:.2} s",
        fast_op.level_sizes(),
        start.elapsed().as_secs_f64()
    );
    let exact_op = match std::env::var_os("PROBE_NO_DIRECT") {
        Some(_) => None,
        None => Some(Arc::new(BiharmonicOperator::new(
            &sphere,
            mesh.triangles(),
            laplacian,
            "sphere",
        )?)),
    };
    let coarse: Option<usize> = std::env::var("PROBE_COARSE")
        .ok()
        .map(|s| s.parse())
        .transpose()?;
    let coarse_domain = coarse.map(|b| {
        let t = Instant::now();
        let d = Arc::new(CoarseDomain::new(&mesh, &sphere, laplacian, b));
        println!(
            "coarse domain: {} background vertices in {:.2} s",
            d.background_len(),
            t.elapsed().as_secs_f64()
        );
        d
    });
    let extrema = find_extrema(&mesh, &x)?;
    let mut sets = vec![("maxima".to_owned(), extrema.maxima.clone())];
    for &stride in &strides {
        sets.push((
            format!("stride {stride}"),
            (0..n as u32).step_by(stride).collect(),
        ));
    }
    for (name, vertices) in sets {
        let values: Vec<f64> = vertices.iter().map(|&v| x[v as usize]).collect();
        let (mut e, mut f) = (vec![0.0; n], vec![0.0; n]);
        if let Some(exact_op) = &exact_op {
            Biharmonic::new(exact_op.clone(), 2)
                .with_few_constraints(0)
                .fit(&vertices, &values, &mut e)?;
        }
        // "-" when the direct solve was skipped.
        let difference = |f: &[f64]| match exact_op {
            Some(_) => format!("{:.1e}", relative_l2_difference(f, &e)),
            None => "-".to_owned(),
        };
        let t = Instant::now();
        let mut engine = BiharmonicCg::new(fast_op.clone()).with_few_constraints(0);
        engine.fit(&vertices, &values, &mut f)?;
        let seconds = t.elapsed().as_secs_f64();
        println!(
            "{name}: {} constraints, {} iterations, {seconds:.2} s, relative L2 {}",
            vertices.len(),
            engine.last_report().iterations,
            difference(&f)
        );
        if let Some(d) = &coarse_domain {
            let t = Instant::now();
            CoarseBiharmonic::new(d.clone()).fit(&vertices, &values, &mut f)?;
            println!(
                "  coarse: {:.2} s, relative L2 {}",
                t.elapsed().as_secs_f64(),
                difference(&f)
            );
        }
        if vertices.len() <= ITERATIVE_FEW_CONSTRAINTS {
            let t = Instant::now();
            let mut engine = BiharmonicCg::new(fast_op.clone());
            engine.fit(&vertices, &values, &mut f)?;
            let report = engine.last_report();
            println!(
                "  Green's functions: {} columns, {} Laplacian iterations, {:.2} s, relative L2 {}",
                report.green_columns,
                report.iterations,
                t.elapsed().as_secs_f64(),
                difference(&f)
            );
        }
    }
    let sifts: usize = match std::env::var("PROBE_SIFTS") {
        Ok(count) => count.parse()?,
        Err(_) => 0,
    };
    let mut h = x;
    let mut engines = [0, 1].map(|_| match &coarse_domain {
        Some(d) => SiftEngine::Coarse(CoarseBiharmonic::new(d.clone())),
        None => SiftEngine::Iterative(Box::new(BiharmonicCg::new(fast_op.clone()))),
    });
    let (mut upper, mut lower) = (vec![0.0; n], vec![0.0; n]);
    for sift in 1..=sifts {
        let extrema = find_extrema(&mesh, &h)?;
        let values =
            |vertices: &[u32]| -> Vec<f64> { vertices.iter().map(|&v| h[v as usize]).collect() };
        let (max_values, min_values) = (values(&extrema.maxima), values(&extrema.minima));
        let t = Instant::now();
        let [up, lo] = &mut engines;
        let (a, b) = std::thread::scope(|scope| {
            let a = scope.spawn(|| up.envelope().fit(&extrema.maxima, &max_values, &mut upper));
            let b = lo.envelope().fit(&extrema.minima, &min_values, &mut lower);
            (a.join().expect("the upper fit does not panic"), b)
        });
        a?;
        b?;
        let iterations = match &engines {
            [SiftEngine::Iterative(up), SiftEngine::Iterative(lo)] => format!(
                ", {} + {} iterations",
                up.last_report().iterations,
                lo.last_report().iterations
            ),
            _ => String::new(),
        };
        println!(
            "sift {sift}: {} maxima, {} minima{iterations}, {:.2} s",
            extrema.maxima.len(),
            extrema.minima.len(),
            t.elapsed().as_secs_f64()
        );
        for ((h, u), l) in h.iter_mut().zip(&mut upper).zip(&mut lower) {
            let half_range = (*u - *l) / 2.0;
            *h -= (*u + *l) / 2.0;
            (*u, *l) = (half_range, -half_range);
        }
        engines[0].envelope().warm_start_hint(&upper);
        engines[1].envelope().warm_start_hint(&lower);
    }
    Ok(())
}

/// The engines the sift loop runs: the iterative one reports its iterations.
enum SiftEngine {
    Iterative(Box<BiharmonicCg>),
    Coarse(CoarseBiharmonic),
}

impl SiftEngine {
    fn envelope(&mut self) -> &mut dyn Envelope {
        match self {
            Self::Iterative(e) => e.as_mut(),
            Self::Coarse(e) => e,
        }
    }
}

/// The soup with its vertices in a pseudo-random order (Fisher–Yates driven by a
/// 64-bit linear congruential generator from `seed`), for timing the engines on a
/// file in no useful order.
fn shuffled(mut soup: empiquency::mesh::TriangleSoup, seed: u64) -> empiquency::mesh::TriangleSoup {
    let n = soup.positions.len();
    let mut state = seed;
    let mut order: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        order.swap(i, (state >> 33) as usize % (i + 1));
    }
    let mut new_id = vec![0u32; n];
    for (k, &v) in order.iter().enumerate() {
        new_id[v] = k as u32;
    }
    soup.positions = order.iter().map(|&v| soup.positions[v]).collect();
    for corner in soup.triangles.iter_mut().flatten() {
        *corner = new_id[*corner as usize];
    }
    soup
}
