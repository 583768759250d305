//! What a decomposition looks like to other tools: per-vertex colours of one
//! IMF, and the glTF mesh whose morph targets are the IMFs.
//!
//! Why in the library: `empiq export`, a viewer and the Python package colour
//! and lay out the same data the same way; the formats' bytes are written by
//! `empiq-io`.
//!
//! The glTF mesh (`docs/CLI.md`, "export"): `POSITION` is the residual's
//! geometry and morph target k is IMF k's displacement of every vertex
//! (IMFₖ·u for the radius signal, with u the unit direction from the centre;
//! the three channels' IMF k for xyz, 0 where a channel has fewer IMFs). With
//! every weight 1, the default, a viewer shows the input mesh; weight 0 on all
//! of them shows the residual; the weights are the IMF gains. Values and
//! property signals are not positions: they get the stored mesh and no morph
//! targets, only the attributes and the colours. `_IMF1`…`_IMFk` and
//! `_RESIDUAL` hold the scalar values (`_X_IMF1`… per channel for xyz).

use empiq_emq::{EmqFile, SignalDescriptor};
use empiq_io::gltf::GltfMesh;
use empiq_mesh::Vec3;
use empiq_render::Colormap;

use crate::job::Error;
use crate::selection::Count;

/// Per-vertex colours: IMF `color_imf` (from 1; default 1) of the first
/// channel through the diverging RdBu map, symmetric about 0, as the figures
/// draw IMFs; with no IMFs, the residual through viridis over its range. Also
/// the notes on what was coloured.
pub fn vertex_colours(
    file: &EmqFile,
    color_imf: Option<usize>,
) -> Result<(Vec<[u8; 3]>, Vec<String>), Error> {
    let channel = &file.channels[0];
    let count = Count::of_channel(file, 0);
    let rgb = |c: empiq_render::Rgb| [c.r, c.g, c.b];
    let refused = |message: String| Error::refused_by(file, message);
    let imf = match color_imf {
        Some(0) => return Err(refused("--color-imf 0: IMFs are numbered from 1".into())),
        Some(k) if k > count.k => {
            return Err(refused(format!(
                "--color-imf {k}: there is no IMF {k}: {}",
                count.has()
            )));
        }
        Some(k) => k,
        None if count.k == 0 => {
            let values = &channel.residual;
            let (lo, hi) = values
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                    (lo.min(v), hi.max(v))
                });
            let colours = values
                .iter()
                .map(|v| {
                    let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                    rgb(Colormap::Viridis.sample(t))
                })
                .collect();
            let note = format!("{}: the colours show the residual", count.has());
            return Ok((colours, vec![note]));
        }
        None => 1,
    };
    let values = channel.imf(imf - 1);
    let limit = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let colours = values
        .iter()
        .map(|v| {
            let t = if limit > 0.0 {
                0.5 + 0.5 * v / limit
            } else {
                0.5
            };
            rgb(Colormap::RdBu.sample(t))
        })
        .collect();
    Ok((colours, Vec::new()))
}

/// The glTF mesh of a decomposition (see the module doc): on the mesh, or on
/// the parameter sphere (`on_sphere`: the sphere's positions, no morph
/// targets), coloured by IMF `color_imf`; with the notes on the colours.
pub fn gltf_mesh(
    file: &EmqFile,
    on_sphere: bool,
    color_imf: Option<usize>,
) -> Result<(GltfMesh, Vec<String>), Error> {
    if on_sphere {
        file.require_sphere("a glTF of the sphere (--on sphere)")?;
    }
    let (colours, notes) = vertex_colours(file, color_imf)?;
    let several = file.channels.len() > 1;
    let mut attributes = Vec::new();
    for c in &file.channels {
        let prefix = if several {
            format!("_{}_", c.name.to_ascii_uppercase())
        } else {
            "_".to_owned()
        };
        for k in 0..c.imf_count() {
            attributes.push((format!("{prefix}IMF{}", k + 1), c.imf(k).to_vec()));
        }
        attributes.push((format!("{prefix}RESIDUAL"), c.residual.clone()));
    }
    let v = file.vertex_count();
    let k = file.max_imf_count();
    let (positions, targets) = match (&file.signal, on_sphere) {
        (_, true) | (SignalDescriptor::Values | SignalDescriptor::Property { .. }, _) => (
            if on_sphere {
                file.sphere.clone()
            } else {
                file.positions.clone()
            },
            Vec::new(),
        ),
        (SignalDescriptor::Radius { centre, directions }, false) => {
            let residual = &file.channels[0].residual;
            let base = directions
                .iter()
                .zip(residual)
                .map(|(u, r)| centre + u * *r)
                .collect();
            let targets = (0..k)
                .map(|i| {
                    let imf = file.channels[0].imf(i);
                    let moved = directions.iter().zip(imf).map(|(u, a)| u * *a).collect();
                    (format!("IMF {}", i + 1), moved)
                })
                .collect();
            (base, targets)
        }
        (SignalDescriptor::Xyz, false) => {
            let [x, y, z] = [0, 1, 2].map(|c| &file.channels[c]);
            let base = (0..v)
                .map(|i| Vec3::new(x.residual[i], y.residual[i], z.residual[i]))
                .collect();
            let component = |c: &empiq_emq::ChannelData, imf: usize, i: usize| {
                if imf < c.imf_count() {
                    c.imf(imf)[i]
                } else {
                    0.0
                }
            };
            let targets = (0..k)
                .map(|imf| {
                    let moved = (0..v)
                        .map(|i| {
                            Vec3::new(
                                component(x, imf, i),
                                component(y, imf, i),
                                component(z, imf, i),
                            )
                        })
                        .collect();
                    (format!("IMF {}", imf + 1), moved)
                })
                .collect();
            (base, targets)
        }
    };
    Ok((
        GltfMesh {
            name: mesh_name(file),
            positions,
            triangles: file.triangles.clone(),
            colours: Some(colours),
            targets,
            target_weight: 1.0,
            attributes,
        },
        notes,
    ))
}

/// The name a decomposition goes by in other tools: the input mesh's file
/// stem, or "empiquency" when the file does not record it.
pub(crate) fn mesh_name(file: &EmqFile) -> String {
    file.provenance
        .input_file
        .as_deref()
        .and_then(|p| std::path::Path::new(p).file_stem())
        .map_or_else(
            || "empiquency".to_owned(),
            |s| s.to_string_lossy().into_owned(),
        )
}
