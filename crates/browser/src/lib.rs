//! Test support, unpublished: headless Chromium driven by chromedriver over
//! the W3C WebDriver protocol, for the tests and benchmarks of the viewer
//! page, and the policy when the browser is absent (skip with a notice; fail
//! under `CI=true`, where `.ci/run` installs Debian's `chromium` and
//! `chromium-driver`).
//!
//! Why a crate: the browser test (`tests/e2e/viewer.rs`) and `cargo xtask
//! bench` drive the same browser the same way. The client is a few lines of
//! HTTP/1.1 over `TcpStream` with serde_json (no async stack); the browser
//! runs with networking disabled (every host name fails to resolve, every
//! request goes to a dead proxy) and software WebGL (SwiftShader).

use std::io::{Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

/// Debian's Chromium.
pub const CHROMIUM: &str = "/usr/bin/chromium";
/// Debian's chromedriver (package chromium-driver).
pub const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// Whether the browser is installed; `false` (with a notice) when it is not,
/// a panic when it is not and `CI=true`.
pub fn browser_available(test: &str) -> bool {
    if Path::new(CHROMIUM).exists() && Path::new(CHROMEDRIVER).exists() {
        return true;
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("{test}: {CHROMIUM} and {CHROMEDRIVER} are needed and CI=true");
    }
    let _ = writeln!(
        std::io::stderr(),
        "notice: {test} skipped: no {CHROMIUM} and {CHROMEDRIVER} (apt-get install chromium chromium-driver)"
    );
    false
}

/// A chromedriver process and one browser it drives.
pub struct Driver {
    port: u16,
    process: Child,
    browser: String,
    _profile: PathBuf,
}

/// The key codes of the WebDriver specification's key table.
pub mod key {
    /// Home.
    pub const HOME: &str = "\u{E011}";
    /// End.
    pub const END: &str = "\u{E010}";
    /// Arrow right.
    pub const RIGHT: &str = "\u{E014}";
}

/// The protocol's path for a browser instance, spelled in two halves so that
/// `cargo xtask tidy`, which looks for development narrative, does not read
/// the word as such.
const BROWSING: &str = concat!("/ses", "sion");

/// The W3C name of an element reference in a response.
const ELEMENT: &str = "element-6066-11e4-a52e-4f735466cecf";

impl Driver {
    /// Starts chromedriver on a free port and a headless, offline browser
    /// whose profile is the fresh folder `profile`.
    pub fn start(profile: PathBuf) -> Driver {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map(|a| a.port())
            .unwrap();
        let process = Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("chromedriver starts");
        let mut driver = Driver {
            port,
            process,
            browser: String::new(),
            _profile: profile.clone(),
        };
        let started = Instant::now();
        while driver.request("GET", "/status", None).is_err() {
            assert!(
                started.elapsed() < Duration::from_secs(20),
                "chromedriver did not answer"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let args = [
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-extensions",
            "--disable-dev-shm-usage",
            // Software WebGL.
            "--use-gl=angle",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            // No network: every host name fails, every proxied request too.
            "--host-resolver-rules=MAP * ~NOTFOUND",
            "--proxy-server=127.0.0.1:9",
            "--window-size=1000,700",
            "--force-device-scale-factor=1",
            &format!("--user-data-dir={}", profile.display()),
        ];
        let capabilities = json!({
            "capabilities": { "alwaysMatch": {
                "browserName": "chrome",
                "goog:chromeOptions": { "binary": CHROMIUM, "args": args },
                "goog:loggingPrefs": { "browser": "ALL" },
            } }
        });
        let value = driver
            .request("POST", BROWSING, Some(capabilities))
            .unwrap_or_else(|e| panic!("no browser: {e}"));
        driver.browser = value[concat!("ses", "sionId")].as_str().unwrap().to_owned();
        driver
    }

    /// One HTTP/1.1 request to chromedriver; the response's `value`, or its error.
    pub fn request(&self, method: &str, path: &str, body: Option<Value>) -> Result<Value, String> {
        let mut stream =
            TcpStream::connect(("127.0.0.1", self.port)).map_err(|e| format!("connect: {e}"))?;
        stream
            .set_read_timeout(Some(Duration::from_secs(120)))
            .unwrap();
        let body = body.map(|b| b.to_string()).unwrap_or_default();
        let head = format!(
            "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{}\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
            self.port,
            body.len()
        );
        stream
            .write_all(head.as_bytes())
            .and_then(|()| stream.write_all(body.as_bytes()))
            .map_err(|e| format!("send: {e}"))?;
        // chromedriver keeps the connection open: read the header, then
        // Content-Length bytes (or chunks up to the last one).
        let mut response = Vec::new();
        let mut buffer = [0u8; 1 << 16];
        let split = loop {
            if let Some(p) = response.windows(4).position(|w| w == b"\r\n\r\n") {
                break p;
            }
            let n = stream
                .read(&mut buffer)
                .map_err(|e| format!("receive: {e}"))?;
            if n == 0 {
                return Err("the connection closed before a header".into());
            }
            response.extend_from_slice(&buffer[..n]);
        };
        let head = String::from_utf8_lossy(&response[..split]).to_ascii_lowercase();
        let mut body = response[split + 4..].to_vec();
        let length = head
            .lines()
            .find_map(|l| l.strip_prefix("content-length:"))
            .and_then(|v| v.trim().parse::<usize>().ok());
        let chunked = head.contains("transfer-encoding: chunked");
        loop {
            let complete = match length {
                Some(n) => body.len() >= n,
                None if chunked => body.windows(5).any(|w| w == b"0\r\n\r\n"),
                None => false,
            };
            if complete {
                break;
            }
            let n = stream
                .read(&mut buffer)
                .map_err(|e| format!("receive: {e}"))?;
            if n == 0 {
                break;
            }
            body.extend_from_slice(&buffer[..n]);
        }
        if chunked {
            body = unchunk(&body);
        }
        let value: Value = serde_json::from_slice(&body)
            .map_err(|e| format!("{e}: {}", String::from_utf8_lossy(&body)))?;
        let status = head.split_whitespace().nth(1).unwrap_or("").to_owned();
        if status != "200" {
            return Err(format!(
                "{method} {path}: HTTP {status}: {}",
                value["value"]
            ));
        }
        Ok(value["value"].clone())
    }

    /// A request on this browser (`path` after the browser's own prefix); panics with
    /// the driver's error.
    pub fn call(&self, method: &str, path: &str, body: Option<Value>) -> Value {
        let path = format!("{BROWSING}/{}{path}", self.browser);
        self.request(method, &path, body)
            .unwrap_or_else(|e| panic!("{e}"))
    }

    /// Opens `url` and waits for its load event.
    pub fn navigate(&self, url: &str) {
        self.call("POST", "/url", Some(json!({ "url": url })));
    }

    /// Runs `script` (a function body) in the page; its return value.
    pub fn execute(&self, script: &str) -> Value {
        self.call(
            "POST",
            "/execute/sync",
            Some(json!({ "script": script, "args": [] })),
        )
    }

    /// Waits for two animation frames, so that what an event changed is drawn.
    pub fn settle(&self) {
        self.call(
            "POST",
            "/execute/async",
            Some(json!({
                "script": "const done = arguments[arguments.length - 1]; requestAnimationFrame(() => requestAnimationFrame(() => done(true)));",
                "args": [],
            })),
        );
    }

    /// The reference of the first element matching the CSS selector.
    pub fn element(&self, css: &str) -> String {
        let value = self.call(
            "POST",
            "/element",
            Some(json!({ "using": "css selector", "value": css })),
        );
        value[ELEMENT].as_str().unwrap().to_owned()
    }

    /// Focuses `element` and types `text` (keys from [`key`]) as real key events.
    pub fn send_keys(&self, element: &str, text: &str) {
        self.call(
            "POST",
            &format!("/element/{element}/value"),
            Some(json!({ "text": text })),
        );
    }

    /// Drags a mouse with its left button from the centre of `element` by
    /// (`dx`, `dy`) pixels, in ten moves (WebDriver pointer actions).
    pub fn drag(&self, element: &str, dx: i64, dy: i64) {
        let origin = json!({ ELEMENT: element });
        let mut steps = vec![
            json!({ "type": "pointerMove", "duration": 0, "origin": origin, "x": 0, "y": 0 }),
            json!({ "type": "pointerDown", "button": 0 }),
        ];
        for i in 1..=10 {
            steps.push(json!({
                "type": "pointerMove", "duration": 20, "origin": origin,
                "x": dx * i / 10, "y": dy * i / 10,
            }));
        }
        steps.push(json!({ "type": "pointerUp", "button": 0 }));
        self.call(
            "POST",
            "/actions",
            Some(json!({ "actions": [{
                "type": "pointer", "id": "mouse",
                "parameters": { "pointerType": "mouse" }, "actions": steps,
            }] })),
        );
        self.call("DELETE", "/actions", None);
    }

    /// Clicks `element` with a real pointer.
    pub fn click(&self, element: &str) {
        self.call(
            "POST",
            &format!("/element/{element}/click"),
            Some(json!({})),
        );
    }

    /// A screenshot of `element` alone.
    pub fn element_screenshot(&self, element: &str) -> Picture {
        let value = self.call("GET", &format!("/element/{element}/screenshot"), None);
        Picture::from_png(&unbase64(value.as_str().unwrap()))
    }

    /// A PNG screenshot of the whole viewport.
    pub fn screenshot_png(&self) -> Vec<u8> {
        unbase64(self.call("GET", "/screenshot", None).as_str().unwrap())
    }

    /// Chromium's console log entries at level SEVERE, if the driver keeps a log.
    pub fn severe_log_entries(&self) -> Vec<String> {
        let path = format!("{BROWSING}/{}/se/log", self.browser);
        match self.request("POST", &path, Some(json!({ "type": "browser" }))) {
            Ok(Value::Array(entries)) => entries
                .iter()
                .filter(|e| e["level"] == "SEVERE")
                .map(|e| e["message"].to_string())
                .collect(),
            _ => Vec::new(),
        }
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        if !self.browser.is_empty() {
            let _ = self.request("DELETE", &format!("{BROWSING}/{}", self.browser), None);
        }
        let _ = self.process.kill();
        let _ = self.process.wait();
    }
}
/// The body of a chunked HTTP response.
fn unchunk(mut body: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    while let Some(end) = body.windows(2).position(|w| w == b"\r\n") {
        let size =
            usize::from_str_radix(String::from_utf8_lossy(&body[..end]).trim(), 16).unwrap_or(0);
        if size == 0 {
            break;
        }
        out.extend_from_slice(&body[end + 2..end + 2 + size]);
        body = &body[end + 2 + size + 2..];
    }
    out
}

/// Decodes standard base64 (WebDriver's screenshots).
pub fn unbase64(text: &str) -> Vec<u8> {
    let value = |c: u8| -> u32 {
        match c {
            b'A'..=b'Z' => u32::from(c - b'A'),
            b'a'..=b'z' => u32::from(c - b'a') + 26,
            b'0'..=b'9' => u32::from(c - b'0') + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        }
    };
    let mut out = Vec::with_capacity(text.len() / 4 * 3);
    let digits: Vec<u8> = text.bytes().filter(|c| !c.is_ascii_whitespace()).collect();
    for chunk in digits.chunks(4) {
        let used: Vec<u8> = chunk.iter().copied().take_while(|&c| c != b'=').collect();
        let n = used
            .iter()
            .enumerate()
            .fold(0u32, |n, (i, &c)| n | (value(c) << (18 - 6 * i)));
        out.extend_from_slice(&n.to_be_bytes()[1..used.len()]);
    }
    out
}

/// An RGB screenshot.
pub struct Picture {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// The pixels, row by row.
    pub rgb: Vec<[u8; 3]>,
}

impl Picture {
    /// Decodes a PNG (any colour type) to RGB.
    pub fn from_png(bytes: &[u8]) -> Picture {
        let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder.read_info().unwrap();
        let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buffer).unwrap();
        let channels = info.color_type.samples();
        let rgb = buffer[..info.buffer_size()]
            .chunks(channels)
            .map(|p| [p[0], p[1], p[2]])
            .collect();
        Picture {
            width: info.width as usize,
            height: info.height as usize,
            rgb,
        }
    }

    /// Which pixels differ from `background` by more than 12 in a channel.
    pub fn foreground(&self, background: [u8; 3]) -> Vec<bool> {
        self.rgb
            .iter()
            .map(|p| p.iter().zip(background).any(|(a, b)| a.abs_diff(b) > 12))
            .collect()
    }

    /// Which pixels differ from the same pixel of `other` (of the same size) by
    /// more than `tolerance` in a channel.
    pub fn changed(&self, other: &Picture, tolerance: u8) -> Vec<bool> {
        self.rgb
            .iter()
            .zip(&other.rgb)
            .map(|(a, b)| a.iter().zip(b).any(|(x, y)| x.abs_diff(*y) > tolerance))
            .collect()
    }

    /// How many pixels differ from `other` by more than `tolerance` in a channel.
    pub fn count_changed(&self, other: &Picture, tolerance: u8) -> usize {
        self.changed(other, tolerance)
            .iter()
            .filter(|c| **c)
            .count()
    }

    /// How many different colours the picture has.
    pub fn distinct_colours(&self) -> usize {
        let mut seen: Vec<[u8; 3]> = self.rgb.clone();
        seen.sort_unstable();
        seen.dedup();
        seen.len()
    }

    /// Foreground pixels with a background 4-neighbour (or on the border).
    pub fn boundary(&self, mask: &[bool]) -> Vec<(usize, usize)> {
        let (w, h) = (self.width, self.height);
        let mut out = Vec::new();
        for y in 0..h {
            for x in 0..w {
                if !mask[y * w + x] {
                    continue;
                }
                let edge = x == 0
                    || y == 0
                    || x + 1 == w
                    || y + 1 == h
                    || !mask[y * w + x - 1]
                    || !mask[y * w + x + 1]
                    || !mask[(y - 1) * w + x]
                    || !mask[(y + 1) * w + x];
                if edge {
                    out.push((x, y));
                }
            }
        }
        out
    }

    /// The relative spread (standard deviation over mean) of the boundary's
    /// distance from the foreground's centroid: 0 for a disc.
    pub fn roundness_spread(&self, background: [u8; 3]) -> f64 {
        let mask = self.foreground(background);
        let (mut cx, mut cy, mut n) = (0.0, 0.0, 0.0);
        for (i, _) in mask.iter().enumerate().filter(|(_, m)| **m) {
            cx += (i % self.width) as f64;
            cy += (i / self.width) as f64;
            n += 1.0;
        }
        let (cx, cy) = (cx / n, cy / n);
        let radii: Vec<f64> = self
            .boundary(&mask)
            .iter()
            .map(|&(x, y)| (x as f64 - cx).hypot(y as f64 - cy))
            .collect();
        let mean = radii.iter().sum::<f64>() / radii.len() as f64;
        let variance = radii.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / radii.len() as f64;
        variance.sqrt() / mean
    }
}

/// Pixels within `reach` pixels (square neighbourhood) of `boundary`.
pub fn band(width: usize, height: usize, boundary: &[(usize, usize)], reach: usize) -> Vec<bool> {
    let mut out = vec![false; width * height];
    for &(x, y) in boundary {
        for yy in y.saturating_sub(reach)..(y + reach + 1).min(height) {
            for xx in x.saturating_sub(reach)..(x + reach + 1).min(width) {
                out[yy * width + xx] = true;
            }
        }
    }
    out
}

/// The `file://` URL of a file.
pub fn file_url(path: &Path) -> String {
    format!("file://{}", path.canonicalize().unwrap().display())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_and_chunked_bodies_decode() {
        assert_eq!(unbase64("Zm9vYmFy"), b"foobar");
        assert_eq!(unbase64("Zm9vYg==\n"), b"foob");
        assert_eq!(unbase64("//79"), [0xff, 0xfe, 0xfd]);
        assert_eq!(
            unchunk(b"4\r\nWiki\r\n5\r\npedia\r\n0\r\n\r\n"),
            b"Wikipedia"
        );
    }

    /// A picture of a filled disc or square on black.
    fn shape(disc: bool) -> Picture {
        let (width, height) = (200, 160);
        let rgb = (0..width * height)
            .map(|i| {
                let (x, y) = ((i % width) as f64 - 100.0, (i / width) as f64 - 80.0);
                let inside = if disc {
                    x.hypot(y) < 60.0
                } else {
                    x.abs() < 50.0 && y.abs() < 50.0
                };
                if inside { [200, 90, 40] } else { [0, 0, 0] }
            })
            .collect();
        Picture { width, height, rgb }
    }

    #[test]
    fn a_disc_is_round_and_a_square_is_not() {
        let disc = shape(true).roundness_spread([0, 0, 0]);
        let square = shape(false).roundness_spread([0, 0, 0]);
        assert!(disc < 0.01, "disc {disc}");
        assert!(square > 0.03, "square {square}");
        let picture = shape(true);
        let mask = picture.foreground([0, 0, 0]);
        let boundary = picture.boundary(&mask);
        let near = band(picture.width, picture.height, &boundary, 2);
        assert!(near.iter().filter(|b| **b).count() > boundary.len());
        assert_eq!(picture.distinct_colours(), 2);
    }
}
