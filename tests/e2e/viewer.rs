//! The `empiq view` page in a real browser: headless Chromium, driven by
//! chromedriver over the W3C WebDriver protocol, opens the page from a
//! `file://` URL with networking disabled, and the test reads screenshots.
//!
//! Why a real browser: the page's whole point is what WebGL draws and what the
//! controls do, which only a browser can show. The client is `empiq-browser`'s.
//!
//! Compiled as an integration test of `empiq-cli` (crates/cli/Cargo.toml), so
//! that Cargo builds the binary it runs. It needs Debian's `chromium` and
//! `chromium-driver` (`/usr/bin/chromium`, `/usr/bin/chromedriver`): without
//! them it prints a notice and passes, except under `CI=true`, where it fails
//! (`.ci/run` installs them). `EMPIQ_WRITE_SCREENSHOT=1` also saves the
//! README's picture of the planet's page to `docs/images/viewer.png`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use empiq_browser::{Driver, band, browser_available, file_url, key};
use serde_json::json;

/// The page's background colour (`BACKGROUND` in viewer/src/main.js).
const BACKGROUND: [u8; 3] = [0x1d, 0x21, 0x28];

/// One browser at a time: two software-GL browsers on two cores would slow
/// each other's first frame.
static BROWSER: Mutex<()> = Mutex::new(());

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("empiq-viewer-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn empiq(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_empiq"))
        .args(args)
        .output()
        .expect("the empiq binary runs");
    assert_eq!(
        out.status.code(),
        Some(0),
        "empiq {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Polls until the page's `window.__viewerReady`, or panics with its errors.
fn wait_until_ready(driver: &Driver) {
    let started = Instant::now();
    loop {
        let state = driver.execute(
            "return { ready: window.__viewerReady === true, errors: window.__viewerErrors || null };",
        );
        if state["ready"] == true {
            return;
        }
        let failed = state["errors"].as_array().is_some_and(|e| !e.is_empty());
        assert!(!failed, "the page failed: {}", state["errors"]);
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "the page did not draw a frame in 60 s"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// The page's errors: `window.__viewerErrors` and Chromium's SEVERE log.
fn page_errors(driver: &Driver) -> Vec<String> {
    let mut errors: Vec<String> = driver
        .execute("return window.__viewerErrors;")
        .as_array()
        .expect("the page keeps __viewerErrors")
        .iter()
        .map(|e| e.to_string())
        .collect();
    errors.extend(driver.severe_log_entries());
    errors
}

#[test]
fn the_demo_page_draws_the_planet_and_its_controls_work_offline() {
    if !browser_available("the_demo_page_draws_the_planet_and_its_controls_work_offline") {
        return;
    }
    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = temp_dir("planet");
    let demo = dir.join("demo");
    empiq(&["demo", "-o", demo.to_str().unwrap(), "-q"]);
    let page = demo.join("planet.html");
    let driver = Driver::start(dir.join("profile"));
    driver.navigate(&file_url(&page));
    wait_until_ready(&driver);
    // Offline: the page fetched nothing.
    let fetched =
        driver.execute("return performance.getEntriesByType('resource').map(e => e.name);");
    assert_eq!(fetched, json!([]), "the page fetched resources");

    let canvas = driver.element("#view");
    let first = driver.element_screenshot(&canvas);
    let pixels = first.width * first.height;
    let drawn = first.foreground(BACKGROUND).iter().filter(|f| **f).count();
    let colours = first.distinct_colours();
    eprintln!(
        "viewer: {}x{} canvas, {drawn} mesh pixels, {colours} colours",
        first.width, first.height
    );
    assert!(pixels > 200_000, "canvas {}x{}", first.width, first.height);
    assert!(drawn > pixels / 10, "only {drawn} of {pixels} pixels drawn");
    assert!(colours > 500, "only {colours} distinct colours");
    if std::env::var("EMPIQ_WRITE_SCREENSHOT").is_ok_and(|v| v == "1") {
        let target = root().join("docs/images/viewer.png");
        std::fs::write(&target, driver.screenshot_png()).unwrap();
        eprintln!("viewer: wrote {}", target.display());
    }

    // IMF 1's slider, driven by key events: Home (0), one step right, End (3).
    let slider = driver.element("#gain-1");
    driver.send_keys(&slider, key::HOME);
    driver.settle();
    let state = || {
        driver.execute("return [document.getElementById('gain-1').value, document.getElementById('gain-1-value').textContent];")
    };
    assert_eq!(state(), json!(["0", "0.00"]));
    let at_zero = driver.element_screenshot(&canvas);
    driver.send_keys(&slider, key::RIGHT);
    driver.settle();
    assert_eq!(state(), json!(["0.05", "0.05"]));
    driver.send_keys(&slider, key::END);
    driver.settle();
    assert_eq!(state(), json!(["3", "3.00"]));
    let at_three = driver.element_screenshot(&canvas);
    let (zero_mask, three_mask) = (
        at_zero.foreground(BACKGROUND),
        at_three.foreground(BACKGROUND),
    );
    let near = band(
        at_zero.width,
        at_zero.height,
        &at_zero.boundary(&zero_mask),
        6,
    );
    let in_band = near.iter().filter(|b| **b).count();
    let silhouette_moved = (0..zero_mask.len())
        .filter(|&i| near[i] && zero_mask[i] != three_mask[i])
        .count();
    let recoloured_mask = at_zero.changed(&at_three, 24);
    let recoloured = (0..zero_mask.len())
        .filter(|&i| near[i] && recoloured_mask[i])
        .count();
    eprintln!(
        "viewer: IMF 1 gain 0 -> 3: {silhouette_moved} silhouette pixels moved, {recoloured} of {in_band} band pixels changed"
    );
    assert!(
        silhouette_moved > 300,
        "the silhouette hardly moved: {silhouette_moved} pixels"
    );
    assert!(
        recoloured > in_band / 10,
        "{recoloured} of {in_band} pixels near the silhouette changed"
    );

    // Colour by the error against the input: with IMF 1 at gain 3 it is
    // 2·|IMF 1| (the radius signal displaces along u), so the bar's maximum
    // is twice IMF 1's largest magnitude.
    let range = driver.execute(
        "const s = document.getElementById('colour-by'); s.value = 'error'; s.dispatchEvent(new Event('change'));
         const h = JSON.parse(document.getElementById('empiq-header').textContent);
         return [Number(document.getElementById('range-min').textContent), Number(document.getElementById('range-max').textContent), h.channels[0].imf_max_abs[0]];",
    );
    let (lo, hi, imf1) = (
        range[0].as_f64().unwrap(),
        range[1].as_f64().unwrap(),
        range[2].as_f64().unwrap(),
    );
    assert_eq!(lo, 0.0);
    assert!(
        (hi - 2.0 * imf1).abs() <= 1e-3 * imf1,
        "error bar max {hi}, IMF 1 max |x| {imf1}"
    );
    let mesh_spread = at_three.roundness_spread(BACKGROUND);

    // The sphere: a round silhouette.
    driver.click(&driver.element("#sphere-toggle"));
    driver.settle();
    let sphere = driver.element_screenshot(&canvas);
    let spread = sphere.roundness_spread(BACKGROUND);
    eprintln!(
        "viewer: boundary radius spread: sphere {spread:.4}, mesh at gain 3 {mesh_spread:.4}"
    );
    assert!(spread < 0.01, "the sphere's outline is not round: {spread}");
    assert!(
        sphere.foreground(BACKGROUND).iter().filter(|f| **f).count() > pixels / 10,
        "the sphere is not drawn"
    );

    // Orbit: a drag across the canvas turns the view (the sphere looks the
    // same from everywhere, so back to the mesh first).
    driver.click(&driver.element("#sphere-toggle"));
    driver.settle();
    let unturned = driver.element_screenshot(&canvas);
    driver.drag(&canvas, 150, 40);
    driver.settle();
    let turned = driver.element_screenshot(&canvas);
    let moved = unturned.count_changed(&turned, 24);
    eprintln!("viewer: a drag changed {moved} pixels");
    assert!(moved > pixels / 20, "dragging changed only {moved} pixels");

    // Reset: gains 1, IMF 1 colours, the mesh, the first camera: the first picture.
    driver.click(&driver.element("#reset"));
    driver.settle();
    assert_eq!(state(), json!(["1", "1.00"]));
    let reset = driver.element_screenshot(&canvas);
    let differing = first.count_changed(&reset, 8);
    assert!(
        differing < pixels / 200,
        "{differing} pixels differ after reset"
    );

    // Screenshot: the button hands a PNG of the canvas to a download link
    // (whose click is recorded here instead of saving a file).
    driver.execute(
        "window.__downloads = []; HTMLAnchorElement.prototype.click = function () { window.__downloads.push([this.download, this.href]); }; return 0;",
    );
    driver.click(&driver.element("#screenshot"));
    let downloads = driver.execute("return window.__downloads;");
    assert_eq!(downloads[0][0], "planet.png", "{downloads}");
    let href = downloads[0][1].as_str().unwrap();
    let png = empiq_browser::unbase64(href.strip_prefix("data:image/png;base64,").unwrap());
    let saved = empiq_browser::Picture::from_png(&png);
    assert_eq!((saved.width, saved.height), (first.width, first.height));
    assert!(saved.foreground(BACKGROUND).iter().filter(|f| **f).count() > pixels / 10);

    let errors = page_errors(&driver);
    assert!(errors.is_empty(), "the page logged errors: {errors:?}");
    drop(driver);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_lion_page_is_under_6_mb_and_draws_its_first_frame_quickly() {
    let test = "the_lion_page_is_under_6_mb_and_draws_its_first_frame_quickly";
    let Some(corpus) = empiq_corpus::shared_data_for_tests(test) else {
        return;
    };
    if !browser_available(test) {
        return;
    }
    let lion = corpus.join("genus0/spherical-conformal-map/lion.obj");
    let dir = temp_dir("lion");
    let emq = dir.join("lion.emq");
    let page = dir.join("lion.html");
    empiq(&[
        "decompose",
        lion.to_str().unwrap(),
        "-o",
        emq.to_str().unwrap(),
        "-q",
    ]);
    empiq(&[
        "view",
        emq.to_str().unwrap(),
        "-o",
        page.to_str().unwrap(),
        "-q",
    ]);
    let bytes = std::fs::metadata(&page).unwrap().len();
    eprintln!("viewer: lion page {bytes} bytes");
    assert!(bytes <= 6_000_000, "the lion page is {bytes} bytes");

    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    let driver = Driver::start(dir.join("profile"));
    driver.navigate(&file_url(&page));
    wait_until_ready(&driver);
    let timing = driver.execute(
        "return [window.__viewerFirstFrameMs, JSON.parse(document.getElementById('empiq-header').textContent).imfs];",
    );
    let (first_frame_ms, imfs) = (timing[0].as_f64().unwrap(), timing[1].as_u64().unwrap());
    eprintln!("viewer: lion first frame {first_frame_ms:.0} ms after navigation, {imfs} IMFs");
    assert!((3..=4).contains(&imfs), "lion has {imfs} IMFs");
    // The 3 s figure is `cargo xtask bench`'s (a quiet machine); here a loaded
    // one only must not freeze.
    assert!(
        first_frame_ms < 15_000.0,
        "first frame after {first_frame_ms} ms"
    );
    let canvas = driver.element("#view");
    let shot = driver.element_screenshot(&canvas);
    let drawn = shot.foreground(BACKGROUND).iter().filter(|f| **f).count();
    assert!(
        drawn > shot.width * shot.height / 20,
        "{drawn} pixels drawn"
    );
    let errors = page_errors(&driver);
    assert!(errors.is_empty(), "the page logged errors: {errors:?}");
    drop(driver);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The xyz signal moves the geometry with the sliders (each channel's IMF k in
/// one morph target); a values signal keeps the mesh and recolours the
/// reconstructed value. Both draw without errors.
#[test]
fn xyz_and_values_pages_draw_and_their_sliders_change_the_picture() {
    if !browser_available("xyz_and_values_pages_draw_and_their_sliders_change_the_picture") {
        return;
    }
    let dir = temp_dir("signals");
    let planet = root().join("data/planet-small.obj");
    let planet = planet.to_str().unwrap();
    let heights: String = std::fs::read_to_string(planet)
        .unwrap()
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            // A field with detail at two scales, so that it has IMFs.
            let p: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            let v = p[2] + 0.2 * (17.0 * p[0]).sin() * (13.0 * p[1]).sin();
            format!("{v}\n")
        })
        .collect();
    let values = dir.join("height.txt");
    std::fs::write(&values, heights).unwrap();
    let signals = [
        ("xyz".to_owned(), "xyz"),
        (format!("values:{}", values.display()), "values"),
    ];
    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    let driver = Driver::start(dir.join("profile"));
    for (signal, kind) in &signals {
        let emq = dir.join(format!("{kind}.emq"));
        let page = dir.join(format!("{kind}.html"));
        empiq(&[
            "decompose",
            planet,
            "-o",
            emq.to_str().unwrap(),
            "--signal",
            signal,
            "-q",
        ]);
        empiq(&[
            "view",
            emq.to_str().unwrap(),
            "-o",
            page.to_str().unwrap(),
            "-q",
        ]);
        driver.navigate(&file_url(&page));
        wait_until_ready(&driver);
        let header = driver
            .execute("return JSON.parse(document.getElementById('empiq-header').textContent);");
        assert_eq!(header["signal"]["kind"], *kind);
        let canvas = driver.element("#view");
        // From 1 (the input) to 3: at 0 an xyz mesh may shrink to its
        // residual, a near-constant point.
        let slider = driver.element("#gain-1");
        let before = driver.element_screenshot(&canvas);
        driver.send_keys(&slider, key::END);
        driver.settle();
        let after = driver.element_screenshot(&canvas);
        let changed = before.count_changed(&after, 24);
        let drawn = before.foreground(BACKGROUND).iter().filter(|f| **f).count();
        eprintln!(
            "viewer: {kind}: {changed} of {drawn} drawn pixels changed with IMF 1 from 1 to 3"
        );
        assert!(
            drawn > before.width * before.height / 10,
            "{kind}: {drawn} pixels drawn"
        );
        assert!(
            changed > drawn / 50,
            "{kind}: only {changed} pixels changed"
        );
        if *kind == "values" {
            // No displacement: the silhouette stays where it was.
            let (a, b) = (before.foreground(BACKGROUND), after.foreground(BACKGROUND));
            let moved = a.iter().zip(&b).filter(|(x, y)| x != y).count();
            assert!(
                moved < drawn / 200,
                "values: {moved} silhouette pixels moved"
            );
        }
        let errors = page_errors(&driver);
        assert!(
            errors.is_empty(),
            "{kind}: the page logged errors: {errors:?}"
        );
    }
    drop(driver);
    std::fs::remove_dir_all(&dir).unwrap();
}
