//! `report.json`: what a run measured, in a form other tools can read.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};
use swarm_config::Model;

/// A fault injected from the live page, as the launcher did it (added by the launcher).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Injected {
    /// In words: `kill robot 7`, `stop robot 3 for 2 s`.
    pub what: String,
    /// `kill`, `stop` or `cut-host`.
    pub kind: String,
    /// The robot (a kill or a stop).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot: Option<u32>,
    /// The robots' host's share (a cut link).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub share: Option<u32>,
    /// How long it was stopped, seconds (a stop only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_s: Option<f64>,
    /// The last complete tick when the launcher signalled the robot.
    pub tick: u32,
    /// Seconds since the launcher began supervising.
    pub at_s: f64,
    /// The robot's process signalled, if one was.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pid: Option<i32>,
    /// [`Injected::SIGNALLED`], or why nothing was done.
    pub outcome: String,
}

impl Injected {
    /// The `outcome` of a fault that was done.
    pub const SIGNALLED: &'static str = "signalled";

    /// Whether the launcher did it (a process signalled, a link cut).
    pub fn was_done(&self) -> bool {
        self.outcome == Self::SIGNALLED
    }
}

/// A robots' host of the run (behind the zenoh gateway), as the launcher saw it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RemoteHost {
    /// The host's name (`swarm host --name`), once it joined.
    pub host: Option<String>,
    /// The robots it runs, `A..B`.
    pub robots: String,
    /// Whether it joined the run.
    pub joined: bool,
    /// First tick its robots' estimates were missing, if it was lost.
    pub lost_from_tick: Option<u32>,
    /// What the run's gateway rejected of what it sent, by reason (never scored).
    #[serde(default)]
    pub rejected: std::collections::BTreeMap<String, u64>,
    /// Messages of its robots that its own shards rejected and that answered no tick (a
    /// duplicate, a tick never sent, another robot's index, a flood), by reason (those
    /// that answered a tick badly are in the run's `rejected`, per robot).
    #[serde(default)]
    pub robots_rejected: std::collections::BTreeMap<String, u64>,
}

/// Message counts. `lost` counts `(tick, robot)` pairs whose estimate never arrived.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counts {
    /// Observations that reached a robot.
    pub observations_sent: u64,
    /// Estimates that reached the monitor.
    pub estimates_received: u64,
    /// `(tick, robot)` pairs without an estimate because the robot's process was gone.
    pub lost: u64,
    /// `(tick, robot)` pairs without an estimate because the robot, alive, did not answer
    /// within its deadline.
    pub late: u64,
    /// `(tick, robot)` pairs whose answer the robot's shard rejected.
    pub rejected_ticks: u64,
    /// Estimates received twice.
    pub duplicates: u64,
    /// Ticks robots reported they never received (they predicted through them).
    pub gaps: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
/// How often the estimates were right.
pub struct Accuracy {
    /// Fraction of `(tick, robot)` estimates equal to the true cell.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub exact: f64,
    /// Fraction at most one cell off (wrapped on a ring).
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub within_one: f64,
    /// Number of estimates scored.
    pub scored: u64,
    /// Count of each error `estimate - truth` (wrapped into `(-M/2, M/2]` on a ring).
    pub error_histogram: BTreeMap<String, u64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
/// What the estimates are measured against.
pub struct Baselines {
    /// Accuracy of guessing `argmax P^(k-1) mu_bar`, i.e. ignoring every bit.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub prediction_only_exact: f64,
    /// Accuracy of a uniform guess, `1/M`.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub uniform_exact: f64,
    /// Accuracy of the offline forward-backward smoother over each robot's whole bit
    /// sequence: the best a robot's own bits allow with this model, an upper bound.
    /// Scored on the same ticks as the estimator (all but the last `L` for `fixed-lag:L`).
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub smoother_exact: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// The smoother's fraction at most one cell off.
    pub smoother_within_one: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
/// Posterior entropy over the run.
pub struct EntropyStats {
    /// Mean posterior entropy (nats) over robots at the first and last tick.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub first_tick: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Mean entropy at the last tick.
    pub last_tick: f64,
    /// `ln M`, the entropy of knowing nothing.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub maximum: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null_each")]
    /// Mean entropy per tick.
    pub mean_per_tick: Vec<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
/// Latency percentiles.
pub struct Latency {
    /// Microseconds from the world publishing a tick to the monitor receiving an estimate.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub p50: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// 99th percentile, µs.
    pub p99: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Largest, µs.
    pub max: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
/// How fast the run went.
pub struct Timing {
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Seconds from "all connected" to the last tick.
    pub wall_s: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Ticks per second.
    pub ticks_per_s: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Robot estimates per second.
    pub robot_updates_per_s: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Median latency, µs.
    pub latency_us_p50: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// 99th-percentile latency, µs.
    pub latency_us_p99: f64,
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    /// Largest latency, µs.
    pub latency_us_max: f64,
}

impl Timing {
    /// Rates of `ticks` ticks and `updates` estimates in `wall_s` seconds.
    pub fn new(wall_s: f64, ticks: u32, updates: u64, latency: Latency) -> Self {
        let wall = wall_s.max(1e-9);
        Self {
            wall_s,
            ticks_per_s: f64::from(ticks) / wall,
            robot_updates_per_s: updates as f64 / wall,
            latency_us_p50: latency.p50,
            latency_us_p99: latency.p99,
            latency_us_max: latency.max,
        }
    }
}

/// A robot whose estimates stopped arriving.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MissingRobot {
    /// The robot.
    pub robot: u32,
    /// Its first tick without an estimate.
    pub first_missing_tick: u32,
}

/// Estimates of one robot a shard rejected for one reason.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RejectedEstimates {
    /// The robot.
    pub robot: u32,
    /// Why (`swarm_wire::checks::Rejection`, kebab-case).
    pub reason: String,
    /// How many.
    pub count: u64,
}

/// How the robots that ran one program did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProgramStats {
    /// The program: its command line, or `swarm robot (<estimator>)` for the built-in one.
    pub program: String,
    /// The robots that ran it, as inclusive ranges (`"0..9, 23..44"`).
    pub robots: String,
    /// Their accuracy.
    pub accuracy: Accuracy,
    /// Their `(tick, robot)` pairs lost (process gone).
    pub lost: u64,
    /// Their `(tick, robot)` pairs late (alive, not answering in time).
    pub late: u64,
}

/// Indices as inclusive ranges: `[0, 1, 2, 5, 7, 8]` → `"0..2, 5, 7..8"`.
pub fn index_ranges(indices: &[u32]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut i = 0;
    while i < indices.len() {
        let mut j = i;
        while j + 1 < indices.len() && indices[j + 1] == indices[j] + 1 {
            j += 1;
        }
        parts.push(if i == j {
            indices[i].to_string()
        } else {
            format!("{}..{}", indices[i], indices[j])
        });
        i = j + 1;
    }
    parts.join(", ")
}

/// A robot that was alive but did not answer some ticks within its deadline (stopped,
/// starved or stuck); its shard stood in for it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LateRobot {
    /// The robot.
    pub robot: u32,
    /// Its first tick without an answer in time.
    pub first_late_tick: u32,
    /// Ticks it was late for.
    pub late_ticks: u64,
}

/// A robot whose estimates stopped and later resumed (a restarted robot process).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rejoin {
    /// The robot.
    pub robot: u32,
    /// Its first tick without an estimate.
    pub first_missing_tick: u32,
    /// First tick with an estimate again.
    pub rejoined_at_tick: u32,
    /// Ticks from rejoining until the robot's posterior entropy first fell to the swarm's
    /// mean entropy at that tick; `None` if it never did before the run ended.
    pub reconverged_after_ticks: Option<u32>,
}

/// Per cell: how often robots in it collided, against what their model predicted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellFidelity {
    /// The cell.
    pub cell: usize,
    /// Robot-ticks spent in the cell.
    pub visits: u64,
    /// Fraction of those with a collision, as the world produced them.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub observed_collision_rate: f64,
    /// Mean over those robot-ticks of the robots' `Prob(bit = 1 | cell)` (mean-field
    /// `phi_j(k)`, or the calibrated rate).
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub predicted_collision_rate: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
/// What a run measured.
pub struct Report {
    /// Run id: every service name and shared-memory file of the run carries it.
    pub run: Option<String>,
    /// Scenario name.
    pub scenario: String,
    /// Robots in the swarm.
    pub robots: usize,
    /// Ticks the run was to have.
    pub ticks: u32,
    /// Seed of the world.
    pub seed: u64,
    /// False when the run ended before its last tick (a fault or an interrupt).
    pub complete: bool,
    /// `"multi-process"` or `"in-process"`.
    pub mode: String,
    /// Ticks the world could run ahead of the slowest robot.
    pub window: u32,
    /// The robots' estimator (`forward`, `fixed-lag:L`, `count-aware`).
    pub estimator: swarm_config::Estimator,
    /// The sensor noise the world applied; what the robots assumed is `model.sensor`.
    pub sensor: swarm_config::SensorNoise,
    /// Distinct robot process ids the monitor saw.
    pub robot_processes: usize,
    /// How the run's robot programs were contained: `"isolated"` (each in a sandbox of
    /// its own), `"none"` (`--no-sandbox`), or null when every robot is built-in.
    #[serde(default)]
    pub sandbox: Option<String>,
    /// The last tick every estimate of which arrived.
    pub ticks_completed: u32,
    /// Observations that reached a robot.
    pub observations_sent: u64,
    /// Estimates that reached the monitor.
    pub estimates_received: u64,
    /// `(tick, robot)` pairs without an estimate because the robot's process was gone.
    pub lost: u64,
    /// `(tick, robot)` pairs without an estimate because the robot was late: alive, but
    /// not answering within its deadline.
    #[serde(default)]
    pub late: u64,
    /// `(tick, robot)` pairs whose answer the robot's shard rejected: not scored, and not
    /// counted as lost or late.
    #[serde(default)]
    pub rejected_ticks: u64,
    /// Every estimate the shards rejected, per robot and reason (added by the launcher;
    /// includes answers to no open tick, such as duplicates and floods).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rejected: Vec<RejectedEstimates>,
    /// Estimates received twice.
    pub duplicates: u64,
    /// Ticks robots never received (they predicted through them).
    pub gaps: u64,
    /// Robots whose estimates stopped, and from when.
    pub missing_robots: Vec<MissingRobot>,
    /// Robots that were late, from when and for how many ticks.
    #[serde(default)]
    pub late_robots: Vec<LateRobot>,
    /// Robots that came back (`--restart-robots`), one entry per return.
    pub rejoins: Vec<Rejoin>,
    /// Accuracy per robot program, when robots ran different ones (`--robot-cmd`); every
    /// robot is in exactly one entry.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub programs: Vec<ProgramStats>,
    /// How often the estimates were right.
    pub accuracy: Accuracy,
    /// Reliability of the posteriors: does "probability p" mean "right a fraction p"?
    pub calibration: crate::calibration::CalibrationStats,
    /// The robots' collision model against the world, cell by cell.
    pub model_fidelity: Vec<CellFidelity>,
    /// What the estimates are measured against.
    pub baselines: Baselines,
    /// Posterior entropy over the run.
    pub entropy: EntropyStats,
    /// How fast it went.
    pub timing: Timing,
    /// Robots that act: at target per tick, first arrivals, default actions, and the
    /// blind and oracle references on the same seed. Absent in an open-loop run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control: Option<crate::control::ControlReport>,
    /// Everything the robots knew.
    pub model: Model,
    /// Why the run ended early, when it did (added by the launcher).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    /// The robots' hosts, when some robots ran on another host (added by the launcher).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub remote_hosts: Vec<RemoteHost>,
    /// Faults injected from the live page, the first first (added by the launcher).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub injected: Vec<Injected>,
}

/// What the launcher writes when the monitor left no report (it died before writing one):
/// what the run was and why it ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LauncherReport {
    /// Run id.
    pub run: String,
    /// Scenario name.
    pub scenario: String,
    /// Robots in the swarm.
    pub robots: u32,
    /// Ticks the run was to have.
    pub ticks: u32,
    /// Seed of the world.
    pub seed: u64,
    /// Always false.
    pub complete: bool,
    /// Why the run ended.
    pub failure: String,
    /// Who wrote it and why.
    pub written_by: String,
    /// The last tick the launcher saw completed.
    pub ticks_completed: u32,
    /// The robots' hosts, when some robots ran on another host.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub remote_hosts: Vec<RemoteHost>,
    /// Estimates the shards rejected, per robot and reason.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rejected: Vec<RejectedEstimates>,
    /// Faults injected from the live page.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub injected: Vec<Injected>,
}

/// `report.json` as it may be found: the monitor's report, or the launcher's stand-in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ReportFile {
    /// The monitor's report (possibly partial, `complete: false`).
    Monitor(Box<Report>),
    /// The launcher's, when the monitor wrote none.
    Launcher(LauncherReport),
}

impl ReportFile {
    /// Reads `report.json` from `dir`.
    pub fn read(dir: &std::path::Path) -> Option<Self> {
        let text = std::fs::read_to_string(dir.join(crate::REPORT_FILE)).ok()?;
        serde_json::from_str(&text).ok()
    }

    /// Writes it atomically as `report.json` in `dir`.
    pub fn write(&self, dir: &std::path::Path) -> std::io::Result<()> {
        let text = serde_json::to_string_pretty(self).expect("a report serialises") + "\n";
        crate::write_atomic(&dir.join(crate::REPORT_FILE), text.as_bytes())
    }

    /// Marks the run as failed with `failure`.
    pub fn set_failure(&mut self, failure: &str) {
        match self {
            ReportFile::Monitor(r) => {
                r.complete = false;
                // The monitor's own reason (a file it could not write) stays, after ours.
                r.failure = Some(match r.failure.take() {
                    Some(own) => format!("{failure} ({own})"),
                    None => failure.to_string(),
                });
            }
            ReportFile::Launcher(r) => r.failure = failure.to_string(),
        }
    }

    /// Sets the estimates the shards rejected.
    pub fn set_rejected(&mut self, rejected: Vec<RejectedEstimates>) {
        match self {
            ReportFile::Monitor(r) => r.rejected = rejected,
            ReportFile::Launcher(r) => r.rejected = rejected,
        }
    }

    /// Records the faults injected from the live page.
    pub fn set_injected(&mut self, injected: Vec<Injected>) {
        match self {
            ReportFile::Monitor(r) => r.injected = injected,
            ReportFile::Launcher(r) => r.injected = injected,
        }
    }

    /// Records the run's robots' hosts.
    pub fn set_remote_hosts(&mut self, hosts: Vec<RemoteHost>) {
        match self {
            ReportFile::Monitor(r) => r.remote_hosts = hosts,
            ReportFile::Launcher(r) => r.remote_hosts = hosts,
        }
    }
}

impl Report {
    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        // NaN (an empty run) is not JSON; serde_json writes it as null.
        serde_json::to_string_pretty(self).expect("report serialises")
    }
}

#[cfg(test)]
mod index_range_tests {
    use super::index_ranges;

    #[test]
    fn indices_are_written_as_inclusive_ranges() {
        assert_eq!(index_ranges(&[0, 1, 2, 5, 7, 8]), "0..2, 5, 7..8");
        assert_eq!(index_ranges(&[3]), "3");
        assert_eq!(index_ranges(&[]), "");
    }
}
