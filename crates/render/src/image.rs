//! The RGB8 image the renderer draws into, and its PNG encoding.
//!
//! Figures are compared byte for byte across machines and thread counts, so the
//! PNG is written with fixed settings (8-bit RGB, no interlacing, the png
//! crate's adaptive row filters, its `Fast` deflate) and no ancillary chunks
//! (no time stamp, no text). `Fast` encodes a 1024 x 1024 panel about 15 times
//! quicker than `Balanced` for files about 20% larger.
//! Files are written atomically so an interrupted `empiq render` never leaves a
//! truncated picture behind; this crate sits below `empiq-io`, so it keeps its
//! own small write-then-rename helper.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::font::{GLYPH_ADVANCE, GLYPH_HEIGHT, GLYPH_WIDTH, glyph_pixel};
use crate::{RenderError, Rgb};

/// Largest width or height of an image, in pixels. A 16384 x 16384 image is
/// 768 MiB of RGB8, beyond anything a figure needs.
pub const MAX_IMAGE_SIDE: u32 = 16_384;

/// An 8-bit RGB image, rows top to bottom, pixels left to right.
///
/// Its sides are always between 1 and [`MAX_IMAGE_SIDE`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    width: u32,
    height: u32,
    pixels: Vec<u8>,
}

/// An axis-aligned rectangle of pixels: `x..x + width`, `y..y + height`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Rect {
    pub x: u32,
    pub y: u32,
    pub width: u32,
    pub height: u32,
}

/// Checks that `width` x `height` is a size an [`Image`] may have.
pub(crate) fn check_image_size(width: u64, height: u64) -> Result<(), RenderError> {
    let max = u64::from(MAX_IMAGE_SIDE);
    if width == 0 || height == 0 || width > max || height > max {
        return Err(RenderError::ImageSize {
            width,
            height,
            max: MAX_IMAGE_SIDE,
        });
    }
    Ok(())
}

impl Image {
    /// A `width` x `height` image filled with `fill`.
    ///
    /// # Errors
    /// [`RenderError::ImageSize`] if a side is 0 or above [`MAX_IMAGE_SIDE`].
    pub fn new(width: u32, height: u32, fill: Rgb) -> Result<Self, RenderError> {
        check_image_size(u64::from(width), u64::from(height))?;
        let count = width as usize * height as usize;
        let mut pixels = Vec::with_capacity(count * 3);
        for _ in 0..count {
            pixels.extend_from_slice(&[fill.r, fill.g, fill.b]);
        }
        Ok(Self {
            width,
            height,
            pixels,
        })
    }

    /// An image from raw RGB8 bytes (3 per pixel, rows top to bottom).
    ///
    /// # Errors
    /// [`RenderError::ImageSize`] for a bad size, [`RenderError::PixelBufferLength`]
    /// if `pixels` is not `3 * width * height` bytes long.
    pub fn from_rgb8(width: u32, height: u32, pixels: Vec<u8>) -> Result<Self, RenderError> {
        check_image_size(u64::from(width), u64::from(height))?;
        let expected = 3 * u64::from(width) * u64::from(height);
        if pixels.len() as u64 != expected {
            return Err(RenderError::PixelBufferLength {
                width,
                height,
                expected,
                actual: pixels.len(),
            });
        }
        Ok(Self {
            width,
            height,
            pixels,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The RGB8 bytes, 3 per pixel, rows top to bottom.
    pub fn as_rgb8(&self) -> &[u8] {
        &self.pixels
    }

    /// The colour at `(x, y)`, or `None` outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> Option<Rgb> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = self.offset(x, y);
        Some(Rgb::new(
            self.pixels[i],
            self.pixels[i + 1],
            self.pixels[i + 2],
        ))
    }

    fn offset(&self, x: u32, y: u32) -> usize {
        (y as usize * self.width as usize + x as usize) * 3
    }

    /// Mutable access to the raw bytes, for the rasteriser's parallel writers.
    pub(crate) fn rgb8_mut(&mut self) -> &mut [u8] {
        &mut self.pixels
    }

    /// Paints the part of `rect` that lies inside the image.
    pub(crate) fn fill_rect(&mut self, x: i64, y: i64, width: i64, height: i64, colour: Rgb) {
        let x0 = x.clamp(0, i64::from(self.width)) as u32;
        let y0 = y.clamp(0, i64::from(self.height)) as u32;
        let x1 = x.saturating_add(width).clamp(0, i64::from(self.width)) as u32;
        let y1 = y.saturating_add(height).clamp(0, i64::from(self.height)) as u32;
        for row in y0..y1 {
            for column in x0..x1 {
                let i = self.offset(column, row);
                self.pixels[i..i + 3].copy_from_slice(&[colour.r, colour.g, colour.b]);
            }
        }
    }

    /// Draws `text` with the embedded 5x7 font, each font pixel a
    /// `scale` x `scale` square, the top-left corner of the first glyph at
    /// `(x, y)`. Only ink is painted; parts outside the image are clipped.
    /// Characters outside printable ASCII are drawn as `?`. A scale of 0 draws
    /// nothing.
    pub fn draw_text(&mut self, x: i64, y: i64, text: &str, scale: u32, colour: Rgb) {
        let step = i64::from(scale);
        let mut origin = x;
        for c in text.chars() {
            if origin >= i64::from(self.width) {
                break;
            }
            for gy in 0..GLYPH_HEIGHT {
                for gx in 0..GLYPH_WIDTH {
                    if glyph_pixel(c, gx, gy) {
                        let px = origin + i64::from(gx) * step;
                        let py = y + i64::from(gy) * step;
                        self.fill_rect(px, py, step, step, colour);
                    }
                }
            }
            origin += i64::from(GLYPH_ADVANCE) * step;
        }
    }

    /// The image as a PNG file: 8-bit RGB, deterministic bytes for equal images.
    pub fn encode_png(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.pixels.len() / 4 + 1024);
        let mut encoder = png::Encoder::new(&mut out, self.width, self.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Fast);
        encoder.set_filter(png::Filter::Adaptive);
        // The encoder only fails on a sink error (a Vec never fails), on sizes
        // outside 1..=2^31 or a data length that disagrees with the size; the
        // `Image` invariants exclude all three.
        let result = encoder
            .write_header()
            .and_then(|mut writer| writer.write_image_data(&self.pixels).and(writer.finish()));
        if let Err(error) = result {
            unreachable!("PNG encoding of a valid image failed: {error}");
        }
        out
    }

    /// Writes [`Image::encode_png`] to `path` atomically: the bytes go to a
    /// temporary file in the same directory, which is flushed to disk and then
    /// renamed over `path`. On failure `path` is untouched and the temporary
    /// file is removed.
    ///
    /// # Errors
    /// [`RenderError::Io`] naming `path` if any step fails.
    pub fn write_png(&self, path: impl AsRef<Path>) -> Result<(), RenderError> {
        let path = path.as_ref();
        write_atomically(path, &self.encode_png()).map_err(|source| RenderError::Io {
            path: path.to_path_buf(),
            source,
        })
    }
}

/// Writes `bytes` to a fresh temporary sibling of `path`, syncs it, and renames
/// it to `path`.
fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let temporary = temporary_sibling(path)?;
    let result = (|| {
        let mut file = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temporary)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&temporary, path)
    })();
    if result.is_err() {
        // Best effort: the original error is the one worth reporting.
        let _ = std::fs::remove_file(&temporary);
    }
    result
}

/// `dir/.name.<pid>.<n>.tmp` next to `path`, unique within this process.
fn temporary_sibling(path: &Path) -> std::io::Result<PathBuf> {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = path.file_name().ok_or_else(|| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "the path has no file name",
        )
    })?;
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let mut temporary_name = std::ffi::OsString::from(".");
    temporary_name.push(name);
    temporary_name.push(format!(".{}.{n}.tmp", std::process::id()));
    Ok(path.with_file_name(temporary_name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_checked() {
        assert!(matches!(
            Image::new(0, 5, Rgb::new(0, 0, 0)),
            Err(RenderError::ImageSize { .. })
        ));
        assert!(matches!(
            Image::new(5, MAX_IMAGE_SIDE + 1, Rgb::new(0, 0, 0)),
            Err(RenderError::ImageSize { .. })
        ));
        assert!(matches!(
            Image::from_rgb8(2, 2, vec![0; 11]),
            Err(RenderError::PixelBufferLength {
                expected: 12,
                actual: 11,
                ..
            })
        ));
    }

    #[test]
    fn fill_rect_clips() {
        let mut image = Image::new(4, 3, Rgb::new(0, 0, 0)).unwrap();
        image.fill_rect(-2, 1, 4, 10, Rgb::new(9, 8, 7));
        for y in 0..3 {
            for x in 0..4 {
                let expected = if x < 2 && y >= 1 {
                    Rgb::new(9, 8, 7)
                } else {
                    Rgb::new(0, 0, 0)
                };
                assert_eq!(image.pixel(x, y), Some(expected), "({x}, {y})");
            }
        }
        assert_eq!(image.pixel(4, 0), None);
    }

    #[test]
    fn temporary_names_are_hidden_siblings() {
        let t = temporary_sibling(Path::new("/a/b/fig.png")).unwrap();
        assert_eq!(t.parent(), Some(Path::new("/a/b")));
        let name = t.file_name().unwrap().to_string_lossy().into_owned();
        assert!(
            name.starts_with(".fig.png.") && name.ends_with(".tmp"),
            "{name}"
        );
        assert!(temporary_sibling(Path::new("/")).is_err());
    }
}
