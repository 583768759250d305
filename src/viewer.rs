//! The interactive viewer of a decomposition: one self-contained HTML page
//! (`empiq view`) that works offline from a `file://` URL.
//!
//! Why in the library: the command line, `empiq demo` and any other front end
//! write the same page from an [`EmqFile`], with the same data layout as the
//! glTF export (`crate::export`): the residual's geometry plus one morph
//! target per IMF (IMFₖ·u for the radius signal, u the unit direction from the
//! centre; the channel triple for xyz; no displacement for values and
//! property signals, whose sliders recolour the reconstructed value).
//!
//! The page is the HTML shell written here, a JSON header, one base64 blob of
//! little-endian arrays and the front-end bundle `viewer/dist/viewer.js`
//! (three.js, its OrbitControls and `viewer/src/main.js`, built by esbuild from
//! the versions pinned in `viewer/package-lock.json`), embedded at compile
//! time so that building the crate needs no npm. three.js's MIT licence is
//! kept in a comment at the top of the page.
//!
//! The arrays are float32: the input positions (the page derives the unit
//! directions and the residual's geometry from them exactly as the signal
//! does), the sphere, each channel's IMFs (k × V, row-major) and residual, and
//! the triangle indices (u16 up to 65,535 vertices, u32 above). Each value
//! keeps 24 significant bits, about 6e-8 of its magnitude; the `.emq` keeps
//! float64. The same file and options give the same bytes.

use empiq_emq::{EmqFile, SignalDescriptor};
use empiq_render::Colormap;
use serde_json::{Value, json};

use crate::job::Error;

/// The front-end bundle: three.js, OrbitControls and the viewer's own code.
const BUNDLE: &str = include_str!("../viewer/dist/viewer.js");

/// three.js's licence, kept in the page.
const THREE_LICENSE: &str = include_str!("../viewer/dist/THREE-LICENSE");

/// The most vertices a page may hold. Above it the page would be over about
/// 60 MB and the browser's first frame (software GL) over about 10 s, so
/// `view` refuses rather than write a page that freezes the browser
/// (`docs/CLI.md`, "view", has the measurements).
pub const MAX_VERTICES: usize = 500_000;

/// The precision note the page shows and its header carries.
pub const PRECISION_NOTE: &str = "The page stores float32 values: positions keep about 6e-8 of the bounding box and IMFs about 6e-8 of their own magnitude (24 significant bits); the .emq file keeps float64.";

/// Entries of each colour map's lookup table in the page.
const COLORMAP_ENTRIES: usize = 256;

/// What the page shows and how large it may be.
#[derive(Clone, Debug)]
pub struct ViewerOptions {
    /// The title (default: the input file's stem, or "empiquency").
    pub title: Option<String>,
    /// Refuse a file with more vertices than this ([`MAX_VERTICES`] by default).
    pub max_vertices: usize,
}

impl Default for ViewerOptions {
    fn default() -> Self {
        Self {
            title: None,
            max_vertices: MAX_VERTICES,
        }
    }
}

/// The HTML page of a decomposition (see the module doc), with the notes on
/// what it shows. A file with more than `options.max_vertices` vertices is
/// refused with an error naming the limit and the count.
pub fn viewer_html(
    file: &EmqFile,
    options: &ViewerOptions,
) -> Result<(String, Vec<String>), Error> {
    let v = file.vertex_count();
    if v > options.max_vertices {
        return Err(Error::refused_by(
            file,
            format!(
                "the viewer holds at most {} vertices and this decomposition has {v}; \
                 a page that large would freeze the browser (export a .glb instead, or \
                 decompose a decimated mesh)",
                options.max_vertices
            ),
        ));
    }
    let mut notes = Vec::new();
    let title = options
        .title
        .clone()
        .unwrap_or_else(|| crate::export::mesh_name(file));
    let mut blob = Blob::default();
    let mut arrays = serde_json::Map::new();
    arrays.insert(
        "positions".into(),
        blob.f32s(file.positions.iter().flat_map(|p| [p.x, p.y, p.z])),
    );
    if file.sphere.len() == v && v > 0 {
        arrays.insert(
            "sphere".into(),
            blob.f32s(file.sphere.iter().flat_map(|p| [p.x, p.y, p.z])),
        );
    } else {
        notes.push("the file holds no parameter sphere: the sphere view is off".to_owned());
    }
    let mut channels = Vec::new();
    for (i, c) in file.channels.iter().enumerate() {
        arrays.insert(
            format!("channel{i}.imfs"),
            blob.f32s(c.imfs.iter().copied()),
        );
        arrays.insert(
            format!("channel{i}.residual"),
            blob.f32s(c.residual.iter().copied()),
        );
        let imf_max_abs: Vec<f64> = (0..c.imf_count())
            .map(|k| c.imf(k).iter().fold(0.0f64, |m, x| m.max(x.abs())))
            .collect();
        let (lo, hi) = c
            .residual
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                (lo.min(x), hi.max(x))
            });
        channels.push(json!({
            "name": c.name,
            "imf_count": c.imf_count(),
            "imf_max_abs": imf_max_abs,
            "residual_range": if lo <= hi { [lo, hi] } else { [0.0, 0.0] },
        }));
    }
    let flat = file.triangles.iter().flat_map(|t| *t);
    let indices = if v <= usize::from(u16::MAX) {
        blob.u16s(flat.map(|i| i as u16))
    } else {
        blob.u32s(flat)
    };
    arrays.insert("indices".into(), indices);

    let k = file.max_imf_count();
    let signal = match &file.signal {
        SignalDescriptor::Radius { centre, .. } => {
            json!({ "kind": "radius", "centre": [centre.x, centre.y, centre.z] })
        }
        SignalDescriptor::Property { name } => json!({ "kind": "property", "name": name }),
        other => json!({ "kind": other.kind_name() }),
    };
    let geometric = matches!(
        file.signal,
        SignalDescriptor::Radius { .. } | SignalDescriptor::Xyz
    );
    // IMF 1 of the first channel that has one (an xyz channel may have none).
    let first_with_imfs = file.channels.iter().position(|c| c.imf_count() > 0);
    let default_colour = if k == 0 {
        notes.push("the file has no IMFs: the page shows the residual alone".to_owned());
        "residual:0".to_owned()
    } else if geometric {
        format!("imf:{}:1", first_with_imfs.unwrap_or(0))
    } else {
        notes.push(format!(
            "a {} signal is not a position: the gains recolour the reconstructed value",
            file.signal.kind_name()
        ));
        "signal".to_owned()
    };
    if file.channels.iter().any(|c| c.imf_count() != k) {
        notes.push(format!(
            "the channels have different IMF counts; a channel without IMF j adds nothing to slider j (up to {k})"
        ));
    }
    let header = json!({
        "title": title,
        "vertices": v,
        "faces": file.face_count(),
        "imfs": k,
        "signal": signal,
        "channels": channels,
        "default_colour": default_colour,
        "colormaps": {
            "rdbu": colormap_table(Colormap::RdBu),
            "viridis": colormap_table(Colormap::Viridis),
        },
        "notes": notes,
        "precision": PRECISION_NOTE,
        "arrays": Value::Object(arrays),
    });
    let header = header.to_string().replace('<', "\\u003c");
    let data = empiq_io::base64::encode(&blob.bytes);

    let mut html = String::with_capacity(data.len() + BUNDLE.len() + header.len() + 4096);
    html.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    html.push_str(
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; \
         script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:\">\n",
    );
    html.push_str(&format!(
        "<title>{} · empiq view</title>\n",
        html_escape(&title)
    ));
    html.push_str("<!--\nThis page embeds three.js (https://threejs.org), under its licence:\n\n");
    html.push_str(THREE_LICENSE.trim_end());
    html.push_str("\n-->\n<style>\n");
    html.push_str(STYLE);
    html.push_str("</style>\n<script>\n");
    html.push_str(ERROR_CAPTURE);
    html.push_str("</script>\n</head>\n<body>\n<div id=\"app\"></div>\n");
    html.push_str("<script type=\"application/json\" id=\"empiq-header\">");
    html.push_str(&header);
    html.push_str("</script>\n<script type=\"application/octet-stream\" id=\"empiq-data\">");
    html.push_str(&data);
    html.push_str("</script>\n<script>\n");
    html.push_str(BUNDLE.trim_end());
    html.push_str("\n</script>\n</body>\n</html>\n");
    Ok((html, notes))
}

/// Runs before the bundle: every error the page meets is kept in
/// `window.__viewerErrors`, for the tests and for a reader of the console.
const ERROR_CAPTURE: &str = r#"window.__viewerErrors = [];
window.__viewerReady = false;
window.addEventListener("error", function (e) { window.__viewerErrors.push(String(e.message || e)); });
window.addEventListener("unhandledrejection", function (e) { window.__viewerErrors.push(String(e.reason)); });
(function () {
  var original = console.error;
  console.error = function () {
    window.__viewerErrors.push(Array.prototype.map.call(arguments, String).join(" "));
    return original.apply(console, arguments);
  };
})();
"#;

/// The page's layout: the panel on the left, the canvas filling the rest.
const STYLE: &str = r#"html, body { margin: 0; height: 100%; background: #1d2128; color: #e6e6e6;
  font: 13px/1.4 system-ui, sans-serif; }
#app { display: flex; height: 100%; }
#panel { width: 260px; flex: none; box-sizing: border-box; padding: 10px 12px; overflow-y: auto;
  background: #262b33; border-right: 1px solid #3a414c; }
#stage { flex: 1; position: relative; min-width: 0; }
#view { display: block; }
h1 { font-size: 16px; margin: 0 0 4px; word-break: break-all; }
h2 { font-size: 12px; text-transform: uppercase; letter-spacing: 0.05em; color: #9aa5b4; margin: 14px 0 6px; }
p { margin: 4px 0; }
.facts, .help, .precision { color: #9aa5b4; font-size: 12px; }
.note { color: #f0c674; font-size: 12px; }
label.gain { display: flex; align-items: center; gap: 6px; margin: 3px 0; }
label.gain .name { width: 44px; }
label.gain input { flex: 1; min-width: 0; }
label.gain .value { width: 34px; text-align: right; font-variant-numeric: tabular-nums; }
select { width: 100%; }
#colour-bar { width: 100%; height: 14px; margin-top: 8px; image-rendering: pixelated; display: block; }
.range { display: flex; justify-content: space-between; font-variant-numeric: tabular-nums; }
.buttons { display: flex; gap: 6px; flex-wrap: wrap; }
button { background: #3a414c; color: #e6e6e6; border: 1px solid #56606e; border-radius: 3px; padding: 4px 8px; }
button:hover { background: rgb(70, 80, 97); }
"#;

/// A colour map as `COLORMAP_ENTRIES` sRGB triples, sampled from empiq-render's.
fn colormap_table(map: Colormap) -> Vec<[u8; 3]> {
    (0..COLORMAP_ENTRIES)
        .map(|i| {
            let c = map.sample(i as f64 / (COLORMAP_ENTRIES - 1) as f64);
            [c.r, c.g, c.b]
        })
        .collect()
}

/// The arrays of the page, little-endian, each starting at a multiple of 4
/// bytes so that the page can view them without copying.
#[derive(Default)]
struct Blob {
    bytes: Vec<u8>,
}

impl Blob {
    /// Appends `values` as `kind` ("f32", "u32", "u16"), each little-endian by
    /// `bytes`, pads to the next multiple of 4, and returns the array's entry.
    fn array<T, const N: usize>(
        &mut self,
        kind: &str,
        values: impl Iterator<Item = T>,
        bytes: fn(T) -> [u8; N],
    ) -> Value {
        let start = self.bytes.len();
        let mut count = 0;
        for x in values {
            self.bytes.extend_from_slice(&bytes(x));
            count += 1;
        }
        while !self.bytes.len().is_multiple_of(4) {
            self.bytes.push(0);
        }
        json!({ "type": kind, "offset": start, "count": count })
    }

    /// Values as float32 (the page's precision, see the module doc).
    fn f32s(&mut self, values: impl Iterator<Item = f64>) -> Value {
        self.array("f32", values.map(|x| x as f32), f32::to_le_bytes)
    }

    fn u32s(&mut self, values: impl Iterator<Item = u32>) -> Value {
        self.array("u32", values, u32::to_le_bytes)
    }

    fn u16s(&mut self, values: impl Iterator<Item = u16>) -> Value {
        self.array("u16", values, u16::to_le_bytes)
    }
}

/// Text safe inside an HTML element.
fn html_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_texts_cannot_end_their_element_early() {
        let lower = BUNDLE.to_ascii_lowercase();
        assert!(!lower.contains("</script"), "the bundle closes its script");
        assert!(!lower.contains("<!--"), "the bundle opens an HTML comment");
        assert!(
            !THREE_LICENSE.contains("--"),
            "the licence ends its comment"
        );
        assert!(THREE_LICENSE.contains("MIT License"));
        assert_eq!(html_escape("a<b>&\"c"), "a&lt;b&gt;&amp;&quot;c");
    }

    #[test]
    fn the_colour_tables_are_the_figures_maps() {
        let rdbu = colormap_table(Colormap::RdBu);
        assert_eq!(rdbu.len(), COLORMAP_ENTRIES);
        assert_eq!(rdbu[0], [0x05, 0x30, 0x61]);
        assert_eq!(rdbu[COLORMAP_ENTRIES - 1], [0x67, 0x00, 0x1f]);
        let viridis = colormap_table(Colormap::Viridis);
        assert_eq!(viridis[0], [0x44, 0x01, 0x54]);
        assert_eq!(viridis[COLORMAP_ENTRIES - 1], [0xfd, 0xe7, 0x25]);
    }
}
