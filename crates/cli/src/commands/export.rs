//! `empiq export IN.emq -o FILE`: the IMFs and residual for other tools.
//!
//! - `.ply`: the mesh (or its sphere, `--on sphere`) with per-vertex `double`
//!   properties `imf1..imfk` and `residual` (prefixed `x_`, `y_`, `z_` for an
//!   xyz signal) and RGB colours of one IMF through the diverging map.
//! - `.npy`: a float64 matrix of shape (k+1, V), rows imf1..imfk then the
//!   residual (shape (C, k+1, V) for C channels), in NumPy's format 1.0.
//! - `.csv`: one row per vertex, columns imf1..imfk,residual.
//! - `.glb` / `.gltf`: glTF 2.0, the residual mesh with one morph target per
//!   IMF (`empiquency::export`), colours of one IMF and the values as custom
//!   attributes; float32, so positions keep about 6e-8 of the bounding box.
//!
//! A file with no IMFs (k = 0, e.g. a constant radius) exports its residual
//! alone: a `(1, V)` array, a `residual` column, and PLY colours of the
//! residual (viridis over its range) unless `--color-imf` names an IMF, which
//! must then exist.

use std::io::Write;
use std::path::{Path, PathBuf};

use empiq_emq::EmqFile;
use empiq_io::{PlyEncoding, VertexProperty, WriteOptions};
use empiq_mesh::TriangleSoup;

use super::Context;
use crate::emq_view;
use crate::failure::{Failure, Outcome};

/// Export the IMFs and residual as a coloured PLY, a glTF with one morph target per IMF, a NumPy .npy or a CSV.
#[derive(clap::Args)]
#[command(
    after_help = "Examples:\n  empiq export bunny.emq -o bunny-imfs.ply --color-imf 2\n  empiq export bunny.emq -o sphere.ply --on sphere\n  empiq export bunny.emq -o bunny.glb\n  empiq export bunny.emq -o imfs.npy\n  empiq export bunny.emq -o imfs.csv"
)]
pub struct Args {
    /// The .emq file.
    pub input: PathBuf,
    /// The file to write: .ply, .glb, .gltf, .npy or .csv.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The format instead of the extension: needed for -o - (standard output).
    #[arg(long, value_parser = ["ply", "glb", "gltf", "npy", "csv"])]
    pub format: Option<String>,
    /// PLY and glTF: the geometry to write, the mesh or its parameter sphere (no morph targets).
    #[arg(long, default_value = "mesh", value_parser = ["mesh", "sphere"])]
    pub on: String,
    /// PLY and glTF: which IMF (from 1) the vertex colours show [default: 1, or the residual if there are no IMFs].
    #[arg(long, value_name = "K")]
    pub color_imf: Option<usize>,
    /// PLY: write ASCII instead of binary.
    #[arg(long)]
    pub ascii: bool,
}

/// Column names: imf1..imfk, residual, prefixed by channel for several channels.
fn columns(file: &EmqFile) -> Vec<(String, Vec<f64>)> {
    let prefix = |name: &str| {
        if file.channels.len() > 1 {
            format!("{name}_")
        } else {
            String::new()
        }
    };
    let mut out = Vec::new();
    for c in &file.channels {
        let p = prefix(&c.name);
        for k in 0..c.imf_count() {
            out.push((format!("{p}imf{}", k + 1), c.imf(k).to_vec()));
        }
        out.push((format!("{p}residual"), c.residual.clone()));
    }
    out
}

fn write_ply(file: &EmqFile, args: &Args) -> Result<Vec<String>, Failure> {
    let (colors, notes) = empiquency::export::vertex_colours(file, args.color_imf)?;
    let properties: Vec<VertexProperty> = columns(file)
        .into_iter()
        .map(|(name, values)| VertexProperty { name, values })
        .collect();
    let positions = if args.on == "sphere" {
        file.require_sphere("exporting the sphere (--on sphere)")?;
        &file.sphere
    } else {
        &file.positions
    };
    let soup = TriangleSoup::new(positions.clone(), file.triangles.clone());
    let options = WriteOptions {
        format: Some(empiq_io::MeshFormat::Ply),
        ply_encoding: if args.ascii {
            PlyEncoding::Ascii
        } else {
            PlyEncoding::BinaryLittleEndian
        },
        vertex_properties: &properties,
        colors: Some(&colors),
    };
    empiq_io::write_mesh(&args.output, &soup, &options)?;
    Ok(notes)
}

/// The NumPy `.npy` (format 1.0) bytes of a little-endian float64 array.
pub fn npy_bytes(shape: &[usize], values: &[f64]) -> Vec<u8> {
    let dims: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
    let shape_text = if dims.len() == 1 {
        format!("({},)", dims[0])
    } else {
        format!("({})", dims.join(", "))
    };
    let mut header = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': {shape_text}, }}");
    // Magic (6) + version (2) + header length (2) + header, padded to 64 bytes with a final newline.
    let unpadded = 10 + header.len() + 1;
    header.push_str(&" ".repeat(unpadded.next_multiple_of(64) - unpadded));
    header.push('\n');
    let mut bytes = Vec::with_capacity(10 + header.len() + 8 * values.len());
    bytes.extend_from_slice(b"\x93NUMPY\x01\x00");
    bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
    bytes.extend_from_slice(header.as_bytes());
    for v in values {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    bytes
}

fn write_npy(file: &EmqFile, path: &Path) -> Result<(), Failure> {
    let k = file.channels[0].imf_count();
    if file.channels.iter().any(|c| c.imf_count() != k) {
        return Err(Failure::invalid(
            "the channels have different IMF counts; export them to .csv or .ply instead",
        ));
    }
    let v = file.vertex_count();
    let mut values = Vec::with_capacity(file.channels.len() * (k + 1) * v);
    for c in &file.channels {
        values.extend_from_slice(&c.imfs);
        values.extend_from_slice(&c.residual);
    }
    let shape: Vec<usize> = if file.channels.len() == 1 {
        vec![k + 1, v]
    } else {
        vec![file.channels.len(), k + 1, v]
    };
    Ok(empiq_io::atomic::write_bytes(
        path,
        &npy_bytes(&shape, &values),
    )?)
}

fn write_csv(file: &EmqFile, path: &Path) -> Result<(), Failure> {
    let columns = columns(file);
    Ok(empiq_io::atomic::write_atomic(path, |w| {
        let names: Vec<&str> = columns.iter().map(|(n, _)| n.as_str()).collect();
        writeln!(w, "{}", names.join(","))?;
        for v in 0..file.vertex_count() {
            let row: Vec<String> = columns
                .iter()
                .map(|(_, values)| format!("{:e}", values[v]))
                .collect();
            writeln!(w, "{}", row.join(","))?;
        }
        Ok(())
    })?)
}

/// Runs `empiq export`.
pub fn run(args: &Args, context: &Context) -> Outcome {
    let file = emq_view::read(&args.input)?;
    let extension = args.format.clone().unwrap_or_else(|| {
        args.output
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default()
    });
    let notes = match extension.as_str() {
        "ply" => write_ply(&file, args)?,
        "npy" => {
            write_npy(&file, &args.output)?;
            Vec::new()
        }
        "csv" => {
            write_csv(&file, &args.output)?;
            Vec::new()
        }
        "glb" | "gltf" => {
            let (mesh, notes) =
                empiquency::export::gltf_mesh(&file, args.on == "sphere", args.color_imf)?;
            let form = if extension == "gltf" {
                empiq_io::gltf::GltfForm::Json
            } else {
                empiq_io::gltf::GltfForm::Binary
            };
            empiq_io::gltf::write_gltf(&args.output, &mesh, form)?;
            notes
        }
        _ => {
            return Err(Failure::invalid(format!(
                "{}: export writes .ply, .glb, .gltf, .npy or .csv (or name one with --format)",
                args.output.display()
            )));
        }
    };
    crate::output::print_notes(&notes, context.quiet);
    crate::output::report_written(&args.output, context.quiet);
    Ok(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn npy_header_is_aligned_and_describes_the_shape() {
        let bytes = npy_bytes(&[2, 3], &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let header_len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
        assert_eq!((10 + header_len) % 64, 0);
        let header = std::str::from_utf8(&bytes[10..10 + header_len]).unwrap();
        assert!(header.contains("'shape': (2, 3)"), "{header}");
        assert!(header.ends_with('\n'));
        assert_eq!(bytes.len(), 10 + header_len + 48);
        assert_eq!(
            &bytes[10 + header_len..10 + header_len + 8],
            &1.0f64.to_le_bytes()
        );
    }
}
