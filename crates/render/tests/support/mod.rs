//! Test and bench helpers: procedural meshes, PNG decoding and PSNR.
//!
//! The render tests must not depend on files or on the mesh crate's shape
//! generators (which land separately), so they build their own geodesic
//! spheres here. Each test binary uses a different subset of these helpers.
#![allow(dead_code)]

use std::collections::HashMap;

use empiq_mesh::Vec3;
use empiq_render::Image;

/// A unit geodesic sphere: each icosahedron face split into `frequency^2`
/// triangles, vertices projected to the sphere. `10 f^2 + 2` vertices and
/// `20 f^2` triangles, counter-clockwise seen from outside. Frequency `2^k`
/// gives the same vertex count as an icosphere of level `k`.
pub fn geodesic_sphere(frequency: u32) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    assert!(frequency >= 1);
    let (corners, faces) = icosahedron();
    let n = frequency;
    let mut positions = Vec::new();
    // A grid point is identified by its integer barycentric weights on the
    // icosahedron corners, so points on shared edges and corners are shared.
    let mut ids: HashMap<Vec<(u32, u32)>, u32> = HashMap::new();
    let mut point = |weights: [(u32, u32); 3], positions: &mut Vec<Vec3>| -> u32 {
        let mut key: Vec<(u32, u32)> = weights.into_iter().filter(|&(_, w)| w > 0).collect();
        key.sort_unstable();
        *ids.entry(key).or_insert_with(|| {
            let p = weights.iter().fold(Vec3::zeros(), |sum, &(corner, w)| {
                sum + corners[corner as usize] * f64::from(w)
            });
            positions.push(p.normalize());
            (positions.len() - 1) as u32
        })
    };
    let mut triangles = Vec::new();
    for [a, b, c] in faces {
        let mut grid = |i: u32, j: u32, positions: &mut Vec<Vec3>| {
            point([(a, n - i - j), (b, i), (c, j)], positions)
        };
        for i in 0..n {
            for j in 0..n - i {
                let p00 = grid(i, j, &mut positions);
                let p10 = grid(i + 1, j, &mut positions);
                let p01 = grid(i, j + 1, &mut positions);
                triangles.push([p00, p10, p01]);
                if i + j + 1 < n {
                    let p11 = grid(i + 1, j + 1, &mut positions);
                    triangles.push([p10, p11, p01]);
                }
            }
        }
    }
    (positions, triangles)
}

/// The 12 corners of an icosahedron and its 20 faces, oriented outward. The
/// faces are found as the vertex triples at mutual distance 2.
fn icosahedron() -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let phi = (1.0 + 5.0f64.sqrt()) / 2.0;
    let mut corners = Vec::new();
    for s1 in [-1.0, 1.0] {
        for s2 in [-1.0, 1.0] {
            corners.push(Vec3::new(0.0, s1, s2 * phi));
            corners.push(Vec3::new(s1, s2 * phi, 0.0));
            corners.push(Vec3::new(s2 * phi, 0.0, s1));
        }
    }
    let adjacent = |i: usize, j: usize| ((corners[i] - corners[j]).norm() - 2.0).abs() < 1e-9;
    let mut faces = Vec::new();
    for i in 0..12 {
        for j in i + 1..12 {
            for k in j + 1..12 {
                if adjacent(i, j) && adjacent(j, k) && adjacent(i, k) {
                    let (a, b, c) = (corners[i], corners[j], corners[k]);
                    let outward = (b - a).cross(&(c - a)).dot(&(a + b + c)) > 0.0;
                    let (i, j, k) = (i as u32, j as u32, k as u32);
                    faces.push(if outward { [i, j, k] } else { [i, k, j] });
                }
            }
        }
    }
    assert_eq!(faces.len(), 20);
    (corners, faces)
}

/// Decodes an 8-bit RGB PNG.
pub fn decode_png(bytes: &[u8]) -> Image {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("PNG header");
    let mut pixels = vec![0; reader.output_buffer_size().expect("buffer size")];
    let info = reader.next_frame(&mut pixels).expect("PNG data");
    assert_eq!(info.color_type, png::ColorType::Rgb, "golden PNGs are RGB");
    assert_eq!(
        info.bit_depth,
        png::BitDepth::Eight,
        "golden PNGs are 8-bit"
    );
    pixels.truncate(info.buffer_size());
    Image::from_rgb8(info.width, info.height, pixels).expect("valid image")
}

/// Peak signal-to-noise ratio in dB over all channels (infinite if equal).
pub fn psnr(a: &Image, b: &Image) -> f64 {
    assert_eq!(
        (a.width(), a.height()),
        (b.width(), b.height()),
        "image sizes differ"
    );
    let squared: f64 = a
        .as_rgb8()
        .iter()
        .zip(b.as_rgb8())
        .map(|(&x, &y)| (f64::from(x) - f64::from(y)).powi(2))
        .sum();
    let mse = squared / a.as_rgb8().len() as f64;
    if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    }
}

/// Mean colour of a `size` x `size` square centred at `(x, y)`.
pub fn mean_colour(image: &Image, x: u32, y: u32, size: u32) -> [f64; 3] {
    let mut sum = [0.0; 3];
    let mut count = 0.0;
    for py in y - size / 2..y - size / 2 + size {
        for px in x - size / 2..x - size / 2 + size {
            let c = image.pixel(px, py).expect("inside the image");
            sum[0] += f64::from(c.r);
            sum[1] += f64::from(c.g);
            sum[2] += f64::from(c.b);
            count += 1.0;
        }
    }
    sum.map(|s| s / count)
}
