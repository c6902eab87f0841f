//! The run directory: its files, how it is created, and the summary printed at the end.

use std::path::{Path, PathBuf};

use comfy_table::{Table, presets::UTF8_BORDERS_ONLY};
use swarm_monitor::{RemoteHost, ReportFile};

pub use swarm_monitor::{REPORT_FILE as REPORT, TRACE_FILE as TRACE};

/// The directory a run writes to, when the user named none:
/// `runs/<name>-seed<S>-<unix time>-<pid><nanoseconds>`, unique even for runs started in the
/// same second. `name` is reduced to letters, digits, `-`, `_` and `.` (never a leading dot),
/// so a scenario's name cannot lead outside `runs/`.
pub fn default_out_dir(name: &str, seed: u64) -> PathBuf {
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default();
    let safe: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    let safe = safe.trim_start_matches('.');
    let safe = if safe.is_empty() { "run" } else { safe };
    PathBuf::from("runs").join(format!(
        "{safe}-seed{seed}-{}-{}{:09}",
        now.as_secs(),
        std::process::id(),
        now.subsec_nanos()
    ))
}

/// A run's claim on its output directory: an exclusive lock on `DIR/.swarm.lock`, held for
/// as long as this value lives (the kernel releases it when the process ends, however it
/// ends), so two runs never write into one directory.
#[derive(Debug)]
pub struct OutDirClaim {
    _lock: std::fs::File,
}

/// Name of the lock file in a run's directory.
pub const LOCK_FILE: &str = ".swarm.lock";

/// Creates `dir` if needed and claims it for this run: refused if another live run holds
/// it, or if it already holds a finished run (checked under the lock, so two runs started
/// together cannot both pass).
pub fn claim_out_dir(dir: &Path) -> Result<OutDirClaim, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("--out {}: {e}", dir.display()))?;
    let path = dir.join(LOCK_FILE);
    let lock = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(&path)
        .map_err(|e| format!("--out {}: {e}", dir.display()))?;
    use rustix::fs::{FlockOperation, flock};
    if flock(&lock, FlockOperation::NonBlockingLockExclusive).is_err() {
        return Err(format!(
            "--out {}: another run is writing into this directory; choose another one",
            dir.display()
        ));
    }
    check_out_dir(dir)?;
    Ok(OutDirClaim { _lock: lock })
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
        if dir.join(REPORT).exists() || swarm_config::TraceFormat::found_in(dir).is_some() {
            return Err(format!(
                "--out {}: holds an earlier run ({REPORT}, {TRACE} or trace.parquet); choose \
                 another directory",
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
    use rustix::fs::{Access, access};
    if access(probe, Access::WRITE_OK | Access::EXEC_OK).is_err() {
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

/// Prints the summary of the run in `dir` unless `quiet`.
pub fn print_summary(dir: &Path, quiet: bool) {
    if !quiet && let Some(report) = ReportFile::read(dir) {
        say!("{}", summary(&report, dir).trim_end());
    }
}

fn pct(v: f64) -> String {
    format!("{:.1} %", 100.0 * v)
}

fn yes_no(complete: bool) -> String {
    if complete { "yes" } else { "NO" }.to_string()
}

/// The short table printed at the end of a run.
pub fn summary(report: &ReportFile, dir: &Path) -> String {
    let mut table = Table::new();
    table.load_style(UTF8_BORDERS_ONLY);
    let (rows, hosts): (Vec<(&str, String)>, &[RemoteHost]) = match report {
        ReportFile::Monitor(r) => (monitor_rows(r), &r.remote_hosts[..]),
        ReportFile::Launcher(r) => (
            vec![
                ("scenario", format!("{} (seed {})", r.scenario, r.seed)),
                ("robots", r.robots.to_string()),
                ("ticks", format!("{} of {}", r.ticks_completed, r.ticks)),
                ("complete", yes_no(r.complete)),
                ("failure", r.failure.clone()),
            ],
            &r.remote_hosts,
        ),
    };
    for (k, v) in rows {
        table.add_row(vec![k.to_string(), v]);
    }
    for host in hosts {
        let name = host.host.as_deref().unwrap_or("(never joined)");
        let state = match host.lost_from_tick {
            Some(k) => format!("LOST from tick {k}"),
            None if host.joined => "stayed to the end".to_string(),
            None => "never joined".to_string(),
        };
        table.add_row(vec![
            "robots' host".to_string(),
            format!("{name} (robots {}): {state}", host.robots),
        ]);
    }
    let programs = match report {
        ReportFile::Monitor(r) if r.programs.len() > 1 => programs_table(&r.programs),
        _ => String::new(),
    };
    let control = match report {
        ReportFile::Monitor(r) => r.control.as_ref().map_or(String::new(), control_table),
        ReportFile::Launcher(_) => String::new(),
    };
    // An output directory never holds an earlier run, so a trace there is this run's.
    let trace = dir.join(TRACE);
    let trace = if trace.is_file() {
        format!("trace:  {}\n", trace.display())
    } else {
        String::new()
    };
    format!(
        "{table}\n{programs}{control}report: {}\n{trace}",
        dir.join(REPORT).display()
    )
}

/// The summary's rows of a finished monitor's report.
fn monitor_rows(r: &swarm_monitor::Report) -> Vec<(&'static str, String)> {
    vec![
        (
            "scenario",
            format!("{} (seed {}, {})", r.scenario, r.seed, r.mode),
        ),
        (
            "robots / robot processes",
            format!("{} / {}", r.robots, r.robot_processes),
        ),
        ("ticks", format!("{} of {}", r.ticks_completed, r.ticks)),
        ("complete", yes_no(r.complete)),
        (
            "observations sent / estimates received / lost / late",
            format!(
                "{} / {} / {} / {}",
                r.observations_sent, r.estimates_received, r.lost, r.late
            ),
        ),
        ("exact", pct(r.accuracy.exact)),
        ("within one cell", pct(r.accuracy.within_one)),
        (
            "prediction only / chance",
            format!(
                "{} / {}",
                pct(r.baselines.prediction_only_exact),
                pct(r.baselines.uniform_exact)
            ),
        ),
        (
            "entropy first / last tick (max)",
            format!(
                "{:.3} / {:.3} nats ({:.3})",
                r.entropy.first_tick, r.entropy.last_tick, r.entropy.maximum
            ),
        ),
        (
            "wall time / robot updates per s",
            format!(
                "{:.2} s / {:.0}",
                r.timing.wall_s, r.timing.robot_updates_per_s
            ),
        ),
        (
            "latency p50 / p99",
            format!(
                "{:.0} / {:.0} µs",
                r.timing.latency_us_p50, r.timing.latency_us_p99
            ),
        ),
    ]
}

/// Accuracy, lost and late per robot program, in a run with more than one.
fn programs_table(programs: &[swarm_monitor::ProgramStats]) -> String {
    let mut t = Table::new();
    t.load_style(UTF8_BORDERS_ONLY).set_header(vec![
        "program",
        "robots",
        "exact",
        "within one",
        "lost",
        "late",
    ]);
    for p in programs {
        t.add_row(vec![
            p.program.clone(),
            p.robots.clone(),
            pct(p.accuracy.exact),
            pct(p.accuracy.within_one),
            p.lost.to_string(),
            p.late.to_string(),
        ]);
    }
    format!("{t}\n")
}

/// The robots at their target under this run's controller and under the references on
/// the same seed.
fn control_table(control: &swarm_monitor::control::ControlReport) -> String {
    if control.target_occupancy.is_some() {
        return spread_table(control);
    }
    let mut t = Table::new();
    t.load_style(UTF8_BORDERS_ONLY).set_header(vec![
        "controller".to_string(),
        format!("at target, ticks {}..", control.run.second_half_from_tick),
        "at target at the end".to_string(),
        "arrived / first arrival (median)".to_string(),
    ]);
    each_controller(control, |s, what| {
        t.add_row(vec![
            what,
            pct(s.mean_at_target_second_half),
            s.at_target.last().map_or("-".into(), |v| pct(*v)),
            format!(
                "{} / {}",
                s.arrived,
                s.first_arrival_median
                    .map_or("-".into(), |m| format!("tick {m}"))
            ),
        ]);
    });
    format!("{t}\n{}", actions_line(control))
}

/// `row` for this run's controller and then each reference, with the label of its row.
fn each_controller(
    control: &swarm_monitor::control::ControlReport,
    mut row: impl FnMut(&swarm_monitor::control::HomeStats, String),
) {
    row(
        &control.run,
        format!(
            "{} (this run; {} occupancy, delay {})",
            control.run.controller, control.occupancy, control.actuation_delay
        ),
    );
    for r in &control.references {
        row(r, format!("{} (reference, same seed)", r.controller));
    }
}

/// How many actions were stays and how many the world filled in, when robots act (an
/// empty line otherwise).
fn actions_line(control: &swarm_monitor::control::ControlReport) -> String {
    if control.run.controller.robots_act() {
        format!(
            "actions: {} stay, {} filled in by the default (missing or none)\n",
            control.stay_actions, control.default_actions
        )
    } else {
        String::new()
    }
}

/// The spread task: the distance of the true occupancy to the target under this run's
/// controller, the references on the same seed and the mean field's prediction.
fn spread_table(control: &swarm_monitor::control::ControlReport) -> String {
    let mut t = Table::new();
    t.load_style(UTF8_BORDERS_ONLY).set_header(vec![
        "controller".to_string(),
        format!(
            "distance to the target, ticks {}..",
            control.run.second_half_from_tick
        ),
        "at the end".to_string(),
    ]);
    let three = |v: f64| format!("{v:.3}");
    each_controller(control, |s, what| {
        t.add_row(vec![
            what,
            s.mean_distance_second_half.map_or("-".into(), three),
            s.distance.last().map_or("-".into(), |v| three(*v)),
        ]);
    });
    if let Some(p) = &control.predicted_distance {
        t.add_row(vec![
            "mean field's prediction (N robots around it / its own occupancy)".to_string(),
            format!("{} / {}", three(p.sampled), three(p.mean_field)),
            String::new(),
        ]);
    }
    format!("{t}\n{}", actions_line(control))
}

/// A markdown table (comfy-table's markdown preset) with `header` and `rows`.
pub fn markdown_table(header: &[&str], rows: impl IntoIterator<Item = Vec<String>>) -> String {
    let mut table = Table::new();
    table
        .load_style(comfy_table::presets::ASCII_MARKDOWN)
        .set_content_arrangement(comfy_table::ContentArrangement::Disabled)
        .set_header(header.to_vec());
    for row in rows {
        table.add_row(row);
    }
    format!("{table}\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_directories_are_unique_within_a_second_and_stay_under_runs() {
        let a = default_out_dir("ring10", 1);
        let b = default_out_dir("ring10", 1);
        assert_ne!(a, b);
        for name in ["../../etc", "/abs/path", "..", "a/b", ""] {
            let dir = default_out_dir(name, 1);
            assert_eq!(dir.components().count(), 2, "{name:?} gave {dir:?}");
            assert!(dir.starts_with("runs"), "{dir:?}");
            let last = dir.file_name().unwrap().to_string_lossy().into_owned();
            assert!(!last.starts_with('.') && !last.contains('/'), "{last}");
        }
    }

    #[test]
    fn a_claimed_directory_is_refused_to_a_second_claim_until_released() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("out");
        let first = claim_out_dir(&dir).unwrap();
        assert!(claim_out_dir(&dir).unwrap_err().contains("another run"));
        drop(first);
        // Another test of this binary may fork while the lock is open (the spawner's do),
        // and its child holds the lock until it exits, a moment later: wait for that.
        let until = std::time::Instant::now() + std::time::Duration::from_secs(10);
        while claim_out_dir(&dir).is_err() {
            assert!(
                std::time::Instant::now() < until,
                "the released claim was never free again"
            );
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
    }
}
