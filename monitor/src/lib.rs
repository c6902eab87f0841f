//! The monitor: joins the world's truth with the robots' estimates, keeps the error
//! statistics and writes the trace and the report. Knows nothing of processes or IPC.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod aggregate;
pub mod calibration;
pub mod control;
mod nan;
pub mod parquet_trace;
pub mod plots;
pub mod records;
pub mod report;
pub mod stats;

pub use aggregate::{Aggregator, FinishedTick};
pub use records::{EstimateRecord, TruthRecord};
pub use report::{
    CellFidelity, Counts, Injected, LateRobot, LauncherReport, MissingRobot, ProgramStats,
    RejectedEstimates, Rejoin, RemoteHost, Report, ReportFile, Timing,
};

use std::io::Write;

/// Meta data of a run that the aggregator does not know.
#[derive(Debug, Clone)]
pub struct RunInfo {
    /// Run id (`None` in process): the namespace of the run's services and shared memory.
    pub run: Option<String>,
    /// Scenario name.
    pub scenario: String,
    /// Seed of the world.
    pub seed: u64,
    /// `multi-process` or `in-process`.
    pub mode: String,
    /// Ticks the world could run ahead.
    pub window: u32,
    /// Wall time of the ticks, s.
    pub wall_s: f64,
    /// The robots' estimator.
    pub estimator: swarm_config::Estimator,
    /// The sensor noise the world applied (what the robots assumed is `model.sensor`).
    pub sensor: swarm_config::SensorNoise,
}

impl RunInfo {
    /// A run of `scenario` with `seed` in one process, whose ticks took `wall_s` seconds.
    pub fn in_process(scenario: &swarm_config::Scenario, seed: u64, wall_s: f64) -> Self {
        Self {
            run: None,
            scenario: scenario.name.clone(),
            seed,
            mode: "in-process".into(),
            window: 1,
            wall_s,
            estimator: scenario.estimator,
            sensor: scenario.sensor,
        }
    }
}

impl<W: Write + Send> Aggregator<W> {
    /// The report of what has been aggregated so far.
    pub fn report(&self, info: &RunInfo, model: &swarm_config::Model, ticks: u32) -> Report {
        let counts = self.counts();
        let latency = self.latency();
        Report {
            run: info.run.clone(),
            scenario: info.scenario.clone(),
            robots: model.robots,
            ticks,
            seed: info.seed,
            complete: self.is_complete(),
            mode: info.mode.clone(),
            window: info.window,
            estimator: info.estimator,
            sensor: info.sensor,
            robot_processes: self.robot_processes(),
            sandbox: None,
            ticks_completed: self.completed_tick(),
            observations_sent: counts.observations_sent,
            estimates_received: counts.estimates_received,
            lost: counts.lost,
            late: counts.late,
            rejected_ticks: counts.rejected_ticks,
            rejected: Vec::new(),
            duplicates: counts.duplicates,
            gaps: counts.gaps,
            late_robots: self
                .late_robots()
                .iter()
                .map(|(robot, (tick, ticks))| LateRobot {
                    robot: *robot,
                    first_late_tick: *tick,
                    late_ticks: *ticks,
                })
                .collect(),
            missing_robots: self
                .missing_from()
                .iter()
                .map(|(robot, tick)| MissingRobot {
                    robot: *robot,
                    first_missing_tick: *tick,
                })
                .collect(),
            rejoins: self.rejoins().to_vec(),
            programs: self.programs(),
            accuracy: self.accuracy(),
            calibration: self.calibration(),
            model_fidelity: self.model_fidelity(),
            baselines: self.baselines(),
            entropy: self.entropy(),
            timing: Timing::new(
                info.wall_s,
                self.completed_tick(),
                counts.estimates_received,
                latency,
            ),
            control: self.control(),
            model: model.clone(),
            failure: None,
            remote_hosts: Vec::new(),
            injected: Vec::new(),
        }
    }
}

/// Files a finished (or stopped) run leaves in its directory: the trace as CSV (the
/// default; `trace.parquet` with [`swarm_config::TraceFormat::Parquet`]).
pub const TRACE_FILE: &str = swarm_config::TraceFormat::Csv.file_name();
/// Name of the report file in a run's directory.
pub const REPORT_FILE: &str = "report.json";

impl Aggregator<std::io::BufWriter<std::fs::File>> {
    /// Ends a run: flushes and syncs the trace, writes the report atomically, then draws the
    /// figures, in that order: what a run measured comes first, so a full disk costs figures
    /// before the report. A trace that could not be written whole is named in the report's
    /// `failure`; the first error (naming its file) is returned once everything that could
    /// be written is.
    pub fn finish(self, dir: &std::path::Path, report: &Report) -> Result<(), String> {
        let series = self.series(&report.scenario);
        let format = self.trace_format();
        let trace_path = dir.join(format.file_name());
        let trace = self
            .into_trace()
            .and_then(|w| match w {
                Some(w) => w
                    .into_inner()
                    .map_err(|e| e.into_error())
                    .and_then(|f| f.sync_all()),
                None => Ok(()),
            })
            .map_err(|e| format!("writing {}: {e}", trace_path.display()));
        let mut report = report.clone();
        // A CSV trace keeps its whole rows; a Parquet trace without its footer is unreadable.
        let csv = format == swarm_config::TraceFormat::Csv;
        if let Err(e) = &trace {
            if csv {
                let _ = truncate_to_last_row(&trace_path);
            }
            report.complete = false;
            report.failure = Some(format!("{e}; the trace is incomplete"));
        }
        let path = dir.join(REPORT_FILE);
        let text = report.to_json() + "\n";
        let mut written = write_atomic(&path, text.as_bytes());
        if written.is_err() && trace.is_err() && csv {
            // The disk the trace filled: the report matters more than the trace's last rows.
            let room = text.len() as u64 + 4096;
            if shorten_by_rows(&trace_path, room).is_ok() {
                written = write_atomic(&path, text.as_bytes());
            }
        }
        let written = written.map_err(|e| format!("writing {}: {e}", path.display()));
        trace?;
        written?;
        if !series.ticks.is_empty() {
            plots::write_run_plots(dir, &series)?;
            plots::write_reliability_plot(dir, &report.scenario, &report.calibration)?;
            if let Some(control) = &report.control {
                plots::write_at_target_plot(dir, &report.scenario, control)?;
            }
        }
        Ok(())
    }
}

/// Cuts a CSV file after its last complete row (a writer that stopped mid-row, killed or out
/// of disk, leaves a torn one that would still parse). Returns the bytes cut.
pub fn truncate_to_last_row(path: &std::path::Path) -> std::io::Result<u64> {
    use std::io::{Read, Seek, SeekFrom};
    let mut file = std::fs::OpenOptions::new()
        .read(true)
        .write(true)
        .open(path)?;
    let len = file.metadata()?.len();
    let tail = len.min(1 << 16);
    file.seek(SeekFrom::Start(len - tail))?;
    let mut buf = Vec::with_capacity(tail as usize);
    file.read_to_end(&mut buf)?;
    let keep = match buf.iter().rposition(|b| *b == b'\n') {
        Some(i) => len - tail + i as u64 + 1,
        None if len > tail => return Ok(0),
        None => 0,
    };
    file.set_len(keep)?;
    Ok(len - keep)
}

/// Cuts at least `bytes` off the end of a CSV file, at a row boundary.
fn shorten_by_rows(path: &std::path::Path, bytes: u64) -> std::io::Result<()> {
    let len = std::fs::metadata(path)?.len();
    std::fs::OpenOptions::new()
        .write(true)
        .open(path)?
        .set_len(len.saturating_sub(bytes))?;
    truncate_to_last_row(path).map(|_| ())
}

/// Writes `bytes` to `path` through a temporary file in the same directory, synced and
/// renamed into place: a reader sees the old file or the whole new one, never half of one,
/// and a failed write leaves no temporary file behind.
pub fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let name = path
        .file_name()
        .map_or("file".into(), |n| n.to_string_lossy());
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    let result = std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(bytes).and_then(|_| f.sync_all()))
        .and_then(|_| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
