//! The cases of `empiq view`: the lion's page size, and the seconds from
//! navigation to the page's first frame in headless Chromium with software GL
//! (`empiq-browser`), each on the page the release `empiq` writes.
//!
//! Both check what the page holds (its header's IMF count against the
//! `.emq`'s) and miss when it differs. The size case's peak memory is the
//! `empiq view` process's; the first-frame case's is the harness's own (the
//! browser's processes are not counted).

use std::path::Path;

use anyhow::{Context, Result, ensure};
use empiquency::emq;
use serde_json::Value;

use super::cases::{LION, Sample};
use super::cli_cases::{run_empiq, scratch};

/// The largest page the lion may make.
const LION_PAGE_LIMIT: u64 = 6_000_000;

/// The page's JSON header.
fn page_header(html: &str) -> Result<Value> {
    let start = html
        .find("id=\"empiq-header\">")
        .context("the page has no header")?
        + "id=\"empiq-header\">".len();
    let end = start
        + html[start..]
            .find("</script>")
            .context("the header is not closed")?;
    Ok(serde_json::from_str(&html[start..end])?)
}

/// Decomposes lion into `dir/lion.emq` (untimed) and returns its IMF count.
fn lion_emq(dir: &Path) -> Result<usize> {
    let mesh = empiq_corpus::shared_data_dir().join(LION);
    run_empiq(
        dir,
        &[
            "decompose",
            &mesh.display().to_string(),
            "-o",
            "lion.emq",
            "-q",
        ],
    )?;
    let file = emq::read_emq(dir.join("lion.emq"))?;
    Ok(file.channels[0].imf_count())
}

/// `empiq view lion.emq -o lion.html`, `runs` times: the seconds of each, and
/// the page's size against 6 MB and its IMF count against the file's.
pub fn view_lion_size(runs: usize) -> Result<Sample> {
    let dir = scratch("view-lion-size")?;
    let result = (|| {
        let imfs = lion_emq(&dir)?;
        let mut s = Sample::default();
        let mut peak = 0;
        for _ in 0..runs.max(1) {
            let run = run_empiq(&dir, &["view", "lion.emq", "-o", "lion.html", "-q"])?;
            s.seconds.push(run.seconds);
            peak = peak.max(run.peak_bytes);
        }
        s.process_peak_bytes = Some(peak);
        let html = std::fs::read_to_string(dir.join("lion.html"))?;
        let bytes = html.len() as u64;
        let header = page_header(&html)?;
        s.figure("bytes", bytes, format!("{:.2} MB page", bytes as f64 / 1e6));
        s.figure("imfs", imfs, format!("{imfs} IMFs"));
        if bytes > LION_PAGE_LIMIT {
            s.misses.push(format!("the page is {bytes} bytes > 6 MB"));
        }
        if header["imfs"].as_u64() != Some(imfs as u64) {
            s.misses.push(format!(
                "the page holds {} IMFs, the file {imfs}",
                header["imfs"]
            ));
        }
        Ok(s)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// The lion's page opened `runs` times, each in a fresh headless Chromium
/// (software GL, no network): the seconds from navigation to the page's first
/// frame (`window.__viewerFirstFrameMs`), and no error logged.
pub fn view_lion_first_frame(runs: usize) -> Result<Sample> {
    let browser = Path::new(empiq_browser::CHROMIUM).exists()
        && Path::new(empiq_browser::CHROMEDRIVER).exists();
    if !browser {
        return Ok(Sample {
            skipped: Some(
                "skipped: no chromium and chromedriver (apt-get install chromium chromium-driver)"
                    .into(),
            ),
            ..Sample::default()
        });
    }
    let dir = scratch("view-lion-first-frame")?;
    let result = (|| {
        let imfs = lion_emq(&dir)?;
        run_empiq(&dir, &["view", "lion.emq", "-o", "lion.html", "-q"])?;
        let url = empiq_browser::file_url(&dir.join("lion.html"));
        let mut s = Sample::default();
        for run in 0..runs.max(1) {
            let driver = empiq_browser::Driver::start(dir.join(format!("profile-{run}")));
            driver.navigate(&url);
            let started = std::time::Instant::now();
            let state = loop {
                let state = driver.execute(
                    "return [window.__viewerReady === true, window.__viewerFirstFrameMs || null, window.__viewerErrors, JSON.parse(document.getElementById('empiq-header').textContent).imfs];",
                );
                let failed = state[2].as_array().is_some_and(|e| !e.is_empty());
                if state[0] == true || failed {
                    break state;
                }
                ensure!(started.elapsed().as_secs() < 60, "no first frame in 60 s");
                std::thread::sleep(std::time::Duration::from_millis(50));
            };
            let errors: Vec<String> = state[2]
                .as_array()
                .into_iter()
                .flatten()
                .map(|e| e.to_string())
                .chain(driver.severe_log_entries())
                .collect();
            if !errors.is_empty() {
                s.misses.push(format!("the page logged errors: {errors:?}"));
                break;
            }
            s.seconds
                .push(state[1].as_f64().context("no first-frame time")? / 1000.0);
            if state[3].as_u64() != Some(imfs as u64) {
                s.misses
                    .push(format!("the page holds {} IMFs, the file {imfs}", state[3]));
            }
        }
        s.figure("imfs", imfs, format!("{imfs} IMFs"));
        s.figure(
            "browser",
            "headless chromium, swiftshader",
            "headless Chromium, software GL (SwiftShader)",
        );
        Ok(s)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}
