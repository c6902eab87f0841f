//! The run directory: its files, how it is created, and the summary printed at the end.

use std::path::{Path, PathBuf};

use comfy_table::{Table, presets::UTF8_BORDERS_ONLY};

pub use swarm_monitor::{REPORT_FILE as REPORT, TRACE_FILE as TRACE};

/// The directory a run writes to, when the user named none: `runs/<scenario>-seed<S>-<unix time>`.
pub fn default_out_dir(scenario: &str, seed: u64) -> PathBuf {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    PathBuf::from("runs").join(format!("{scenario}-seed{seed}-{secs}"))
}

/// Checks that `dir` can receive a run without touching the filesystem: it must not hold an
/// earlier run, and it or its nearest existing parent must be a writable directory.
pub fn check_out_dir(dir: &Path) -> Result<(), String> {
    if dir.exists() {
        if !dir.is_dir() {
            return Err(format!(
                "--out {}: exists and is not a directory",
                dir.display()
            ));
        }
        if dir.join(REPORT).exists() || dir.join(TRACE).exists() {
            return Err(format!(
                "--out {}: holds an earlier run ({REPORT} or {TRACE}); choose another directory",
                dir.display()
            ));
        }
    }
    let mut probe = dir;
    while !probe.exists() {
        match probe.parent() {
            Some(p) if !p.as_os_str().is_empty() => probe = p,
            _ => {
                probe = Path::new(".");
                break;
            }
        }
    }
    if !probe.is_dir() {
        return Err(format!(
            "--out {}: {} is not a directory",
            dir.display(),
            probe.display()
        ));
    }
    let c_path = std::ffi::CString::new(probe.as_os_str().as_encoded_bytes())
        .map_err(|_| format!("--out {}: invalid path", dir.display()))?;
    // SAFETY: a valid NUL-terminated path.
    if unsafe { libc::access(c_path.as_ptr(), libc::W_OK | libc::X_OK) } != 0 {
        return Err(format!(
            "--out {}: {} is not writable",
            dir.display(),
            probe.display()
        ));
    }
    Ok(())
}

/// Writes `bytes` to `path` through a temporary file in the same directory, synced and
/// renamed into place: a reader sees the old file or the whole new one, never half of one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    swarm_monitor::write_atomic(path, bytes)
}

/// Writes `report` as the run's `report.json` in `dir`, atomically.
pub fn write_report(dir: &Path, report: &serde_json::Value) -> std::io::Result<()> {
    let text = serde_json::to_string_pretty(report).expect("json") + "\n";
    write_atomic(&dir.join(REPORT), text.as_bytes())
}

pub fn read_report(dir: &Path) -> Option<serde_json::Value> {
    let text = std::fs::read_to_string(dir.join(REPORT)).ok()?;
    serde_json::from_str(&text).ok()
}

/// Prints the summary of the run in `dir` unless `quiet`.
pub fn print_summary(dir: &Path, quiet: bool) {
    if !quiet && let Some(report) = read_report(dir) {
        print!("{}", summary(&report, dir));
    }
}

/// The short table printed at the end of a run.
pub fn summary(report: &serde_json::Value, dir: &Path) -> String {
    let get = |path: &str| {
        path.split('.')
            .try_fold(report, |v, k| v.get(k))
            .cloned()
            .unwrap_or(serde_json::Value::Null)
    };
    let num = |path: &str| get(path).as_f64().unwrap_or(f64::NAN);
    let int = |path: &str| {
        get(path)
            .as_u64()
            .map_or("?".to_string(), |v| v.to_string())
    };
    let pct = |path: &str| format!("{:.1} %", 100.0 * num(path));

    let mut table = Table::new();
    table.load_style(UTF8_BORDERS_ONLY);
    let rows: Vec<(&str, String)> = vec![
        (
            "scenario",
            format!(
                "{} (seed {}, {})",
                get("scenario").as_str().unwrap_or("?"),
                int("seed"),
                get("mode").as_str().unwrap_or("?")
            ),
        ),
        (
            "robots / robot processes",
            format!("{} / {}", int("robots"), int("robot_processes")),
        ),
        (
            "ticks",
            format!("{} of {}", int("ticks_completed"), int("ticks")),
        ),
        (
            "complete",
            get("complete")
                .as_bool()
                .map_or("?", |c| if c { "yes" } else { "NO" })
                .to_string(),
        ),
        (
            "observations sent / estimates received / lost",
            format!(
                "{} / {} / {}",
                int("observations_sent"),
                int("estimates_received"),
                int("lost")
            ),
        ),
        ("exact", pct("accuracy.exact")),
        ("within one cell", pct("accuracy.within_one")),
        (
            "prediction only / chance",
            format!(
                "{} / {}",
                pct("baselines.prediction_only_exact"),
                pct("baselines.uniform_exact")
            ),
        ),
        (
            "entropy first / last tick (max)",
            format!(
                "{:.3} / {:.3} nats ({:.3})",
                num("entropy.first_tick"),
                num("entropy.last_tick"),
                num("entropy.maximum")
            ),
        ),
        (
            "wall time / robot updates per s",
            format!(
                "{:.2} s / {:.0}",
                num("timing.wall_s"),
                num("timing.robot_updates_per_s")
            ),
        ),
        (
            "latency p50 / p99",
            format!(
                "{:.0} / {:.0} µs",
                num("timing.latency_us_p50"),
                num("timing.latency_us_p99")
            ),
        ),
    ];
    for (k, v) in rows {
        table.add_row(vec![k.to_string(), v]);
    }
    for host in get("remote_hosts").as_array().into_iter().flatten() {
        let name = host["host"].as_str().unwrap_or("(never joined)");
        let robots = host["robots"].as_str().unwrap_or("?");
        let state = match host["lost_from_tick"].as_u64() {
            Some(k) => format!("LOST from tick {k}"),
            None if host["joined"] == true => "stayed to the end".to_string(),
            None => "never joined".to_string(),
        };
        table.add_row(vec![
            "robots' host".to_string(),
            format!("{name} (robots {robots}): {state}"),
        ]);
    }
    format!(
        "{table}\nreport: {}\ntrace:  {}\n",
        dir.join(REPORT).display(),
        dir.join(TRACE).display()
    )
}
