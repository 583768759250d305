//! The viewer page (`empiquency::viewer`): its header describes the arrays it
//! embeds, the arrays decode to the decomposition in float32, the same file
//! gives the same bytes, and a file over the vertex limit is refused by name.

use std::path::Path;

use empiquency::emq::EmqFile;
use empiquency::job::{Options, decompose_file};
use empiquency::viewer::{MAX_VERTICES, ViewerOptions, viewer_html};

fn planet() -> EmqFile {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/planet-small.obj");
    let job = decompose_file(path, &Options::default(), None).unwrap();
    job.to_emq(None).unwrap()
}

/// The text between `<script ... id="ID">` and `</script>`.
fn script<'a>(html: &'a str, id: &str) -> &'a str {
    let open = html
        .find(&format!("id=\"{id}\">"))
        .unwrap_or_else(|| panic!("no script {id}"));
    let rest = &html[open + id.len() + 6..];
    &rest[..rest.find("</script>").unwrap()]
}

fn unbase64(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let mut out = Vec::new();
    for chunk in text.trim().as_bytes().chunks(4) {
        let n = chunk
            .iter()
            .take_while(|&&c| c != b'=')
            .fold((0u32, 0), |(n, k), &c| {
                (n | u32::from(value(c)) << (18 - 6 * k), k + 1)
            });
        let bytes = n.0.to_be_bytes();
        out.extend_from_slice(&bytes[1..n.1]);
    }
    out
}

#[test]
fn the_page_embeds_the_decomposition_in_float32_and_is_deterministic() {
    let file = planet();
    let (html, notes) = viewer_html(&file, &ViewerOptions::default()).unwrap();
    assert!(notes.is_empty(), "{notes:?}");
    let (again, _) = viewer_html(&file, &ViewerOptions::default()).unwrap();
    assert!(html == again, "the same file gave two different pages");
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains("MIT License"), "three.js's licence is kept");
    // The shell (all but the bundle, the last script) names no remote
    // resource: only the licence comment's link to the project.
    let shell = &html[..html.rfind("<script>").unwrap()];
    let remote: Vec<&str> = shell
        .lines()
        .filter(|l| l.contains("http:") || l.contains("https:"))
        .collect();
    assert_eq!(remote.len(), 1, "{remote:?}");
    assert!(remote[0].contains("(https://threejs.org)"), "{remote:?}");
    assert!(!shell.contains(" src=") && !shell.contains("<link"));
    let header: serde_json::Value = serde_json::from_str(script(&html, "empiq-header")).unwrap();
    let v = file.vertex_count();
    let k = file.channels[0].imf_count();
    assert!(k >= 2, "planet-small has {k} IMFs");
    assert_eq!(header["vertices"], v);
    assert_eq!(header["faces"], file.face_count());
    assert_eq!(header["imfs"], k);
    assert_eq!(header["signal"]["kind"], "radius");
    assert_eq!(header["default_colour"], "imf:0:1");
    let blob = unbase64(script(&html, "empiq-data"));
    let floats = |name: &str| -> Vec<f32> {
        let entry = &header["arrays"][name];
        assert_eq!(entry["type"], "f32", "{name}");
        let offset = entry["offset"].as_u64().unwrap() as usize;
        let count = entry["count"].as_u64().unwrap() as usize;
        assert_eq!(offset % 4, 0, "{name}");
        blob[offset..offset + 4 * count]
            .chunks(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect()
    };
    let positions = floats("positions");
    assert_eq!(positions.len(), 3 * v);
    let diagonal = empiquency::mesh::geometry::bounding_box_diagonal(&file.positions);
    for (i, p) in file.positions.iter().enumerate() {
        for (c, x) in [p.x, p.y, p.z].into_iter().enumerate() {
            assert!((f64::from(positions[3 * i + c]) - x).abs() <= 1e-7 * diagonal);
        }
    }
    let imfs = floats("channel0.imfs");
    assert_eq!(imfs.len(), k * v);
    for (a, b) in imfs.iter().zip(&file.channels[0].imfs) {
        assert_eq!(*a, *b as f32);
    }
    assert_eq!(floats("channel0.residual").len(), v);
    assert_eq!(floats("sphere").len(), 3 * v);
    let indices = &header["arrays"]["indices"];
    assert_eq!(indices["type"], "u16", "642 vertices fit 16-bit indices");
    assert_eq!(indices["count"], 3 * file.face_count());
    let limit = header["channels"][0]["imf_max_abs"][0].as_f64().unwrap();
    let expected = file.channels[0]
        .imf(0)
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    assert_eq!(limit, expected);
}

#[test]
fn a_file_over_the_vertex_limit_is_refused_with_the_limit_and_the_count() {
    let file = planet();
    let options = ViewerOptions {
        max_vertices: 600,
        ..ViewerOptions::default()
    };
    let error = viewer_html(&file, &options).unwrap_err();
    let text = error.to_string();
    assert!(text.contains("600") && text.contains("642"), "{text}");
    assert!(error.is_invalid_input());
    const { assert!(MAX_VERTICES >= 100_000, "the lion (50k) and more fit") };
}

#[test]
fn a_values_signal_has_no_displacement_and_colours_the_reconstruction() {
    let mut file = planet();
    file.signal = empiquency::emq::SignalDescriptor::Values;
    let (html, notes) = viewer_html(&file, &ViewerOptions::default()).unwrap();
    let header: serde_json::Value = serde_json::from_str(script(&html, "empiq-header")).unwrap();
    assert_eq!(header["signal"]["kind"], "values");
    assert_eq!(header["default_colour"], "signal");
    assert!(notes.iter().any(|n| n.contains("recolour")), "{notes:?}");
}

/// An xyz channel may have no IMFs: the page's first colouring is IMF 1 of the
/// first channel that has one (colouring by a missing IMF broke the page).
#[test]
fn an_xyz_page_colours_by_the_first_channel_that_has_an_imf() {
    let mut file = planet();
    let with_imfs = file.channels[0].clone();
    let mut without = with_imfs.clone();
    without.imfs.clear();
    without.diagnostics.clear();
    file.signal = empiquency::emq::SignalDescriptor::Xyz;
    file.channels = ["x", "y", "z"]
        .iter()
        .map(|name| {
            let mut c = if *name == "y" {
                with_imfs.clone()
            } else {
                without.clone()
            };
            c.name = (*name).to_owned();
            c
        })
        .collect();
    let (html, notes) = viewer_html(&file, &ViewerOptions::default()).unwrap();
    let header: serde_json::Value = serde_json::from_str(script(&html, "empiq-header")).unwrap();
    assert_eq!(header["default_colour"], "imf:1:1");
    assert_eq!(header["channels"][0]["imf_count"], 0);
    assert_eq!(header["arrays"]["channel0.imfs"]["count"], 0);
    assert!(
        notes.iter().any(|n| n.contains("different IMF counts")),
        "{notes:?}"
    );
}
