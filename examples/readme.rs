//! The README's library example: decompose a mesh file, save the `.emq`, and
//! rebuild the mesh with chosen gains. `tests/readme_example.rs` checks that the
//! README shows this file's code and runs it.

use empiquency::job::{Options, decompose_file};

/// Decomposes the bundled planet, saves it, and writes an enhanced copy.
pub fn main() -> Result<(), Box<dyn std::error::Error>> {
    let job = decompose_file("data/planet.obj", &Options::default(), None)?;
    job.save("planet.emq")?;
    // Twice the finest IMF, half the second, the rest and the residual as they are.
    let mut gains = vec![1.0; job.imf_count()];
    gains[0] = 2.0;
    gains[1] = 0.5;
    let enhanced = job.reconstruct(&gains, 1.0)?;
    empiquency::io::write_mesh("planet-enhanced.ply", &enhanced, &Default::default())?;
    Ok(())
}
