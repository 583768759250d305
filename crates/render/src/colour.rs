//! Colours and the two colour maps the figures use.
//!
//! IMFs oscillate around zero, so they get a diverging map whose middle (zero)
//! is near-white and whose ends are symmetric; the residual and error fields are
//! one-signed, so they get viridis, a perceptually uniform sequential map. Both
//! are defined by published control points, interpolated linearly in sRGB
//! (as matplotlib's `LinearSegmentedColormap` does), and sampled through a
//! fixed-size lookup table by the rasteriser.

/// An 8-bit sRGB colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rgb {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
}

impl Rgb {
    /// A colour from its three channels.
    pub const fn new(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b }
    }

    /// A colour from a `0xRRGGBB` literal.
    pub const fn from_hex(hex: u32) -> Self {
        Self::new((hex >> 16) as u8, (hex >> 8) as u8, hex as u8)
    }

    pub(crate) fn to_f32(self) -> [f32; 3] {
        [f32::from(self.r), f32::from(self.g), f32::from(self.b)]
    }
}

/// ColorBrewer's 11-class RdBu, reversed so that negative values are blue and
/// positive values red; its middle class `#f7f7f7` is where zero lands.
const RDBU_REVERSED: [Rgb; 11] = [
    Rgb::from_hex(0x053061),
    Rgb::from_hex(0x2166ac),
    Rgb::from_hex(0x4393c3),
    Rgb::from_hex(0x92c5de),
    Rgb::from_hex(0xd1e5f0),
    Rgb::from_hex(0xf7f7f7),
    Rgb::from_hex(0xfddbc7),
    Rgb::from_hex(0xf4a582),
    Rgb::from_hex(0xd6604d),
    Rgb::from_hex(0xb2182b),
    Rgb::from_hex(0x67001f),
];

/// matplotlib's viridis (van der Walt and Smith, 2015) sampled at 17 equally
/// spaced points (entries 0, 16, ..., 240, 255 of its 256-entry table).
const VIRIDIS: [Rgb; 17] = [
    Rgb::from_hex(0x440154),
    Rgb::from_hex(0x48186a),
    Rgb::from_hex(0x472d7b),
    Rgb::from_hex(0x424086),
    Rgb::from_hex(0x3b528b),
    Rgb::from_hex(0x33638d),
    Rgb::from_hex(0x2c728e),
    Rgb::from_hex(0x26828e),
    Rgb::from_hex(0x21918c),
    Rgb::from_hex(0x1fa088),
    Rgb::from_hex(0x28ae80),
    Rgb::from_hex(0x3fbc73),
    Rgb::from_hex(0x5ec962),
    Rgb::from_hex(0x84d44b),
    Rgb::from_hex(0xaddc30),
    Rgb::from_hex(0xd8e219),
    Rgb::from_hex(0xfde725),
];

/// A colour map: a function from `t` in `[0, 1]` to a colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Colormap {
    /// Diverging blue, white, red (ColorBrewer RdBu reversed): `t = 0` is dark
    /// blue, `t = 0.5` is `#f7f7f7`, `t = 1` is dark red.
    RdBu,
    /// Sequential viridis: dark purple at `t = 0`, yellow at `t = 1`.
    Viridis,
}

impl Colormap {
    /// Whether the map is diverging (its middle is the neutral colour).
    pub fn is_diverging(self) -> bool {
        matches!(self, Colormap::RdBu)
    }

    fn control_points(self) -> &'static [Rgb] {
        match self {
            Colormap::RdBu => &RDBU_REVERSED,
            Colormap::Viridis => &VIRIDIS,
        }
    }

    /// The colour at `t`, which is clamped to `[0, 1]` (NaN maps to 0).
    ///
    /// The control points are equally spaced; between two of them the colour is
    /// interpolated linearly per channel and rounded to the nearest integer.
    pub fn sample(self, t: f64) -> Rgb {
        let points = self.control_points();
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        let segments = (points.len() - 1) as f64;
        let position = t * segments;
        // `position` is in [0, segments]; the last segment includes its end.
        let index = (position.floor() as usize).min(points.len() - 2);
        let fraction = position - index as f64;
        let (a, b) = (points[index], points[index + 1]);
        let mix = |x: u8, y: u8| {
            let value = f64::from(x) + (f64::from(y) - f64::from(x)) * fraction;
            value.round().clamp(0.0, 255.0) as u8
        };
        Rgb::new(mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b))
    }

    /// The map's lookup table as floats, for the rasteriser's inner loop.
    pub(crate) fn lookup_table(self) -> Vec<[f32; 3]> {
        (0..LUT_SIZE)
            .map(|i| self.sample(i as f64 / (LUT_SIZE - 1) as f64).to_f32())
            .collect()
    }
}

/// Entries in a colour map lookup table. 1024 steps are finer than the 8-bit
/// output can show between neighbouring control points.
pub(crate) const LUT_SIZE: usize = 1024;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn end_and_middle_points_are_the_control_points() {
        assert_eq!(Colormap::RdBu.sample(0.0), Rgb::from_hex(0x053061));
        assert_eq!(Colormap::RdBu.sample(0.5), Rgb::from_hex(0xf7f7f7));
        assert_eq!(Colormap::RdBu.sample(1.0), Rgb::from_hex(0x67001f));
        assert_eq!(Colormap::Viridis.sample(0.0), Rgb::from_hex(0x440154));
        assert_eq!(Colormap::Viridis.sample(0.5), Rgb::from_hex(0x21918c));
        assert_eq!(Colormap::Viridis.sample(1.0), Rgb::from_hex(0xfde725));
    }

    #[test]
    fn values_outside_the_unit_interval_clamp() {
        assert_eq!(Colormap::RdBu.sample(-3.0), Colormap::RdBu.sample(0.0));
        assert_eq!(Colormap::Viridis.sample(7.0), Colormap::Viridis.sample(1.0));
        assert_eq!(
            Colormap::Viridis.sample(f64::NAN),
            Colormap::Viridis.sample(0.0)
        );
    }

    #[test]
    fn interpolation_lies_between_neighbouring_points() {
        // Halfway between the first two viridis points.
        let c = Colormap::Viridis.sample(0.5 / 16.0);
        assert_eq!(c, Rgb::new(0x46, 0x0d, 0x5f));
    }

    #[test]
    fn viridis_gets_brighter_and_rdbu_is_lightest_in_the_middle() {
        let luma =
            |c: Rgb| 0.2126 * f64::from(c.r) + 0.7152 * f64::from(c.g) + 0.0722 * f64::from(c.b);
        let viridis: Vec<f64> = (0..=64)
            .map(|i| luma(Colormap::Viridis.sample(i as f64 / 64.0)))
            .collect();
        assert!(viridis.windows(2).all(|w| w[1] > w[0]), "{viridis:?}");
        let rdbu: Vec<f64> = (0..=64)
            .map(|i| luma(Colormap::RdBu.sample(i as f64 / 64.0)))
            .collect();
        let brightest = rdbu
            .iter()
            .cloned()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i);
        assert_eq!(brightest, Some(32));
    }

    #[test]
    fn lookup_table_spans_the_map() {
        let lut = Colormap::RdBu.lookup_table();
        assert_eq!(lut.len(), LUT_SIZE);
        assert_eq!(lut[0], Rgb::from_hex(0x053061).to_f32());
        assert_eq!(lut[LUT_SIZE - 1], Rgb::from_hex(0x67001f).to_f32());
    }
}
