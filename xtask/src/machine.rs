//! Facts about the machine and the process that the reports record.
//!
//! Benchmarks are only comparable on the same hardware, so every performance
//! record names the CPU, the cores and the memory; peak memory is read from the
//! kernel (`VmHWM` in `/proc/self/status`) rather than estimated.

use std::time::{SystemTime, UNIX_EPOCH};

/// The CPU model, logical cores and total memory, as one line.
pub fn description() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".to_owned());
    let memory = proc_kib("/proc/meminfo", "MemTotal:")
        .map(|kib| format!(", {:.1} GiB RAM", kib as f64 / (1024.0 * 1024.0)))
        .unwrap_or_default();
    format!("{cpu}, {} logical cores{memory}", cores())
}

/// The 1-, 5- and 15-minute load averages, as `/proc/loadavg` gives them.
pub fn load_average() -> Option<String> {
    let text = std::fs::read_to_string("/proc/loadavg").ok()?;
    let parts: Vec<&str> = text.split_whitespace().take(3).collect();
    (parts.len() == 3).then(|| parts.join(" "))
}

/// Logical cores available to this process.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The worker threads the libraries' rayon pool uses: `RAYON_NUM_THREADS` if
/// set to a positive number, else one per logical core (rayon's default).
pub fn threads() -> usize {
    std::env::var("RAYON_NUM_THREADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n: &usize| n > 0)
        .unwrap_or_else(cores)
}

/// Peak resident memory of this process so far, in bytes (`VmHWM`).
pub fn peak_rss_bytes() -> Option<u64> {
    proc_kib("/proc/self/status", "VmHWM:").map(|kib| kib * 1024)
}

/// Peak resident memory of another (running) process so far, in bytes.
pub fn peak_rss_bytes_of(pid: u32) -> Option<u64> {
    proc_kib(&format!("/proc/{pid}/status"), "VmHWM:").map(|kib| kib * 1024)
}

/// A `kB` field of a `/proc` file.
fn proc_kib(file: &str, field: &str) -> Option<u64> {
    let text = std::fs::read_to_string(file).ok()?;
    let line = text.lines().find(|l| l.starts_with(field))?;
    line[field.len()..].split_whitespace().next()?.parse().ok()
}

/// Today's date in UTC, `YYYY-MM-DD`: the date part of the `.emq` provenance timestamp.
pub fn today() -> String {
    let seconds = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as i64;
    let mut stamp = empiquency::emq::rfc3339_utc(seconds);
    stamp.truncate("YYYY-MM-DD".len());
    stamp
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn today_is_a_calendar_date() {
        let today = today();
        let parts: Vec<&str> = today.split('-').collect();
        assert_eq!(parts.len(), 3, "{today}");
        assert!(parts[0].parse::<u32>().unwrap() >= 2026, "{today}");
        assert!(
            (1..=12).contains(&parts[1].parse::<u32>().unwrap()),
            "{today}"
        );
        assert!(
            (1..=31).contains(&parts[2].parse::<u32>().unwrap()),
            "{today}"
        );
    }

    #[test]
    fn this_process_has_a_peak_resident_size() {
        let peak = peak_rss_bytes().expect("Linux reports VmHWM");
        assert!(peak > 100_000, "{peak}");
        assert_eq!(peak_rss_bytes_of(u32::MAX), None, "no such process");
    }
}
