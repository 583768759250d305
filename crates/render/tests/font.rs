//! The embedded font draws every printable ASCII glyph inside its cell.
//!
//! Titles and labels are laid out from `text_width`/`text_height`; a glyph
//! that spilled outside its cell would overwrite neighbouring text or the
//! picture, and a glyph drawn differently from its table entry would be a typo
//! in the font data.

use empiq_render::font::{GLYPH_ADVANCE, GLYPH_HEIGHT, GLYPH_WIDTH, glyph_pixel, text_width};
use empiq_render::{Image, Rgb};

const PAPER: Rgb = Rgb::new(255, 255, 255);
const INK: Rgb = Rgb::new(0, 0, 0);

#[test]
fn every_printable_glyph_stays_in_its_cell_and_matches_its_bitmap() {
    for scale in 1..=3u32 {
        let margin = 2 * scale;
        let (w, h) = (
            GLYPH_WIDTH * scale + 2 * margin,
            GLYPH_HEIGHT * scale + 2 * margin,
        );
        for code in 32u8..=126 {
            let c = char::from(code);
            let mut image = Image::new(w, h, PAPER).unwrap();
            image.draw_text(
                i64::from(margin),
                i64::from(margin),
                &c.to_string(),
                scale,
                INK,
            );
            let mut ink = 0;
            for y in 0..h {
                for x in 0..w {
                    let inside = (margin..margin + GLYPH_WIDTH * scale).contains(&x)
                        && (margin..margin + GLYPH_HEIGHT * scale).contains(&y);
                    let expected =
                        inside && glyph_pixel(c, (x - margin) / scale, (y - margin) / scale);
                    let drawn = image.pixel(x, y) == Some(INK);
                    assert_eq!(drawn, expected, "{c:?} at scale {scale}, pixel ({x}, {y})");
                    ink += u32::from(drawn);
                }
            }
            assert_eq!(
                ink == 0,
                c == ' ',
                "{c:?} at scale {scale}: {ink} ink pixels"
            );
        }
    }
}

#[test]
fn a_line_of_text_fits_its_measured_width() {
    // 'H' inks the first and last column of its cell, so it marks both ends.
    let text: String = format!("H{}H", (32u8..=126).map(char::from).collect::<String>());
    let scale = 2;
    let width = text_width(&text, scale) as u32;
    assert_eq!(width, (97 * GLYPH_ADVANCE - 1) * scale);
    let mut image = Image::new(width + 10, GLYPH_HEIGHT * scale + 10, PAPER).unwrap();
    image.draw_text(5, 5, &text, scale, INK);
    let inked: Vec<(u32, u32)> = (0..image.height())
        .flat_map(|y| (0..image.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| image.pixel(x, y) == Some(INK))
        .collect();
    let (min_x, max_x) = (
        inked.iter().map(|p| p.0).min(),
        inked.iter().map(|p| p.0).max(),
    );
    assert_eq!(min_x, Some(5));
    assert_eq!(max_x, Some(5 + width - 1));
    assert!(
        inked
            .iter()
            .all(|&(_, y)| (5..5 + GLYPH_HEIGHT * scale).contains(&y))
    );
}

#[test]
fn text_off_the_edges_is_clipped_without_panicking() {
    let mut image = Image::new(8, 8, PAPER).unwrap();
    for (x, y) in [
        (-20, -20),
        (-3, 2),
        (6, 6),
        (i64::MAX / 2, 0),
        (i64::MIN / 2, i64::MIN / 2),
    ] {
        image.draw_text(x, y, "Wq#@", 3, INK);
    }
    image.draw_text(0, 0, "\u{1F600} non-ASCII \t", 1, INK);
    image.draw_text(0, 0, "scale zero draws nothing", 0, INK);
    // (-3, 2) at scale 3 puts part of 'W' into the image.
    assert!(image.as_rgb8().contains(&0));
}
