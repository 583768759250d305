//! The library's feature-preserving filter (`empiquency::filter`): smoothing no IMF
//! gives the input back, smoothing the finest moves the surface less than smoothing
//! the whole geometry, and a selection that does not fit the file is refused.

use std::path::Path;

use empiquency::filter::{Smoothing, rms_distance, smooth_geometry, smooth_imfs};
use empiquency::job::{Options, decompose_file};

#[test]
fn the_filter_smooths_only_the_chosen_imfs() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/planet-small.obj");
    let job = decompose_file(&path, &Options::default(), None).unwrap();
    let file = job.to_emq(None).unwrap();
    let k = job.imf_count();
    assert!(k >= 1, "the planet has no IMF");
    let original = job.mesh.positions();

    let none = smooth_imfs(&file, &job.mesh, &[vec![false; k]], Smoothing::default()).unwrap();
    assert!(rms_distance(original, &none) < 1e-12);

    let finest = smooth_imfs(&file, &job.mesh, &[vec![true; k]], Smoothing::default()).unwrap();
    let geometry = smooth_geometry(&job.mesh, Smoothing::default());
    let (moved, moved_all) = (
        rms_distance(original, &finest),
        rms_distance(original, &geometry),
    );
    assert!(moved > 0.0 && moved < moved_all, "{moved} vs {moved_all}");

    let wrong = smooth_imfs(&file, &job.mesh, &[vec![true; k + 1]], Smoothing::default());
    assert!(wrong.unwrap_err().to_string().contains("flags"));
    let bad_step = Smoothing {
        iterations: 3,
        lambda: 1.5,
    };
    assert!(smooth_imfs(&file, &job.mesh, &[vec![true; k]], bad_step).is_err());
}
