//! The library's whole job (`empiquency::job`): the command line's defaults, one
//! error type that says what failed and whether the input is at fault, and a
//! result that saves and reconstructs.

use std::ops::ControlFlow;
use std::path::Path;

use empiquency::job::{Error, Event, Options, Preset, SignalSource, decompose_file};

fn data(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name)
}

#[test]
fn the_job_decomposes_reports_progress_and_reconstructs_the_input() {
    let mut phases = Vec::new();
    let mut sifts = 0;
    let mut ready = None;
    let job = decompose_file(
        data("planet-small.obj"),
        &Options::default(),
        Some(&mut |e: &Event| {
            match e {
                Event::Phase(p) => phases.push(*p),
                Event::Sift(_) => sifts += 1,
                Event::Ready { vertices, .. } => ready = Some(*vertices),
                _ => {}
            }
            ControlFlow::Continue(())
        }),
    )
    .unwrap();
    assert_eq!(ready, Some(job.mesh.vertex_count()));
    assert_eq!(
        phases,
        ["parametrising onto the sphere", "preparing the envelopes"]
    );
    let d = &job.decompositions[0];
    let total: u32 = d.diagnostics.iter().map(|g| g.sifts).sum();
    assert_eq!(sifts, total as usize);
    // All gains 1: the input back, to the reconstruction error.
    let same = job.reconstruct(&vec![1.0; job.imf_count()], 1.0).unwrap();
    let worst = same
        .positions
        .iter()
        .zip(job.mesh.positions())
        .map(|(a, b)| (a - b).norm())
        .fold(0.0f64, f64::max);
    assert!(worst < 1e-12, "{worst}");
    // The residual alone is another surface.
    let coarse = job.reconstruct(&[], 1.0).unwrap();
    assert_ne!(coarse.positions, same.positions);
}

#[test]
fn errors_name_the_file_and_tell_input_faults_from_system_faults() {
    let missing = decompose_file(data("no-such.obj"), &Options::default(), None).unwrap_err();
    assert!(matches!(missing, Error::Read(_)), "{missing}");
    assert!(!missing.is_invalid_input());
    assert!(missing.to_string().contains("no-such.obj"), "{missing}");

    let options = Options {
        signal: SignalSource::Property("thickness".into()),
        ..Options::default()
    };
    let e = decompose_file(data("planet-small.obj"), &options, None).unwrap_err();
    assert!(e.is_invalid_input());
    assert!(
        e.to_string().contains("planet-small.obj") && e.to_string().contains("thickness"),
        "{e}"
    );
}

#[test]
fn the_paper_preset_sets_its_method_and_sifting() {
    let o = Options::preset(Preset::Paper);
    assert_eq!(o.param.method(), empiquency::sphere::Method::Relax);
    assert_eq!(o.emd.max_imfs, 11);
    // Kriging's extrema cap follows the default memory limit.
    let default_limit = Options::default()
        .emd
        .envelope
        .biharmonic()
        .unwrap()
        .max_memory;
    assert_eq!(
        o.emd.envelope.dense().unwrap().max_extrema,
        empiquency::emd::dense_extrema_within(default_limit)
    );
    assert_eq!("paper".parse::<Preset>(), Ok(Preset::Paper));
    assert!("mozart".parse::<Preset>().is_err());
}

#[test]
fn a_mesh_in_memory_decomposes_to_the_same_bits_as_its_file() {
    let path = data("planet-small.obj");
    let from_file = decompose_file(&path, &Options::default(), None).unwrap();
    let soup = empiquency::io::read_mesh(&path).unwrap().soup;
    let in_memory =
        empiquency::job::decompose_soup(soup.clone(), "arrays", &Options::default(), None).unwrap();
    let bits = |job: &empiquency::job::Job| -> Vec<u64> {
        let d = &job.decompositions[0];
        d.imfs
            .iter()
            .chain(&d.residual)
            .map(|x| x.to_bits())
            .collect()
    };
    assert_eq!(bits(&from_file), bits(&in_memory));
    // Its errors name the stand-in for the file.
    let mut broken = soup;
    broken.positions[3].y = f64::NAN;
    let err =
        empiquency::job::decompose_soup(broken, "arrays", &Options::default(), None).unwrap_err();
    assert!(matches!(err, Error::Mesh { .. }), "{err}");
    assert!(err.to_string().starts_with("arrays: "), "{err}");
}

#[test]
fn an_observer_can_stop_the_job_before_a_sift_or_a_step() {
    // Stopped at the third sift: the decomposer ends before running it.
    let mut sifts = 0;
    let err = decompose_file(
        data("planet-small.obj"),
        &Options::default(),
        Some(&mut |e: &Event| {
            if let Event::Sift(_) = e {
                sifts += 1;
                if sifts == 3 {
                    return ControlFlow::Break(());
                }
            }
            ControlFlow::Continue(())
        }),
    )
    .unwrap_err();
    assert!(matches!(err, Error::Cancelled), "{err}");
    assert_eq!(sifts, 3);
    assert!(!err.is_invalid_input());
    // Stopped at the first phase: nothing is parametrised.
    let mut phases = 0;
    let err = decompose_file(
        data("planet-small.obj"),
        &Options::default(),
        Some(&mut |e: &Event| {
            if let Event::Phase(_) = e {
                phases += 1;
                return ControlFlow::Break(());
            }
            ControlFlow::Continue(())
        }),
    )
    .unwrap_err();
    assert!(matches!(err, Error::Cancelled), "{err}");
    assert_eq!(phases, 1);
}

#[test]
fn signals_and_centres_parse_as_the_command_line_takes_them() {
    use std::path::PathBuf;
    assert_eq!("radius".parse(), Ok(SignalSource::Radius));
    assert_eq!("xyz".parse(), Ok(SignalSource::Xyz));
    assert_eq!(
        "values:h.txt".parse(),
        Ok(SignalSource::ValuesFile(PathBuf::from("h.txt")))
    );
    assert_eq!(
        "prop:quality".parse(),
        Ok(SignalSource::Property("quality".to_owned()))
    );
    for bad in ["values:", "prop:", "curvature", ""] {
        let err = bad.parse::<SignalSource>().unwrap_err();
        assert!(err.contains("expected radius, xyz"), "{bad:?}: {err}");
    }
    let c = empiquency::job::parse_centre("1, -2.5,3e1").unwrap();
    assert_eq!((c.x, c.y, c.z), (1.0, -2.5, 30.0));
    assert!(empiquency::job::parse_centre("1,2").is_err());
    assert!(empiquency::job::parse_centre("1,nan,2").is_err());
}
