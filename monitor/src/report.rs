//! `report.json`: what a run measured, in a form other tools can read.

use std::collections::BTreeMap;

use serde::Serialize;
use swarm_config::Model;

/// Message counts. `lost` counts `(tick, robot)` pairs whose estimate never arrived.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Counts {
    pub observations_sent: u64,
    pub estimates_received: u64,
    pub lost: u64,
    pub duplicates: u64,
    /// Ticks robots reported they never received (they predicted through them).
    pub gaps: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Accuracy {
    /// Fraction of `(tick, robot)` estimates equal to the true cell.
    pub exact: f64,
    /// Fraction at most one cell off (wrapped on a ring).
    pub within_one: f64,
    /// Number of estimates scored.
    pub scored: u64,
    /// Count of each error `estimate - truth` (wrapped into `(-M/2, M/2]` on a ring).
    pub error_histogram: BTreeMap<String, u64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Baselines {
    /// Accuracy of guessing `argmax P^(k-1) mu_bar`, i.e. ignoring every bit.
    pub prediction_only_exact: f64,
    /// Accuracy of a uniform guess, `1/M`.
    pub uniform_exact: f64,
    /// Accuracy of the offline forward-backward smoother over each robot's whole bit
    /// sequence: the best a robot's own bits allow with this model, an upper bound.
    /// Scored on the same ticks as the estimator (all but the last `L` for `fixed-lag:L`).
    pub smoother_exact: f64,
    pub smoother_within_one: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EntropyStats {
    /// Mean posterior entropy (nats) over robots at the first and last tick.
    pub first_tick: f64,
    pub last_tick: f64,
    /// `ln M`, the entropy of knowing nothing.
    pub maximum: f64,
    pub mean_per_tick: Vec<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Latency {
    /// Microseconds from the world publishing a tick to the monitor receiving an estimate.
    pub p50: f64,
    pub p99: f64,
    pub max: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Timing {
    pub wall_s: f64,
    pub ticks_per_s: f64,
    pub robot_updates_per_s: f64,
    pub latency_us_p50: f64,
    pub latency_us_p99: f64,
    pub latency_us_max: f64,
}

impl Timing {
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
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MissingRobot {
    pub robot: u32,
    pub first_missing_tick: u32,
}

/// A robot whose estimates stopped and later resumed (a restarted robot process).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Rejoin {
    pub robot: u32,
    pub first_missing_tick: u32,
    /// First tick with an estimate again.
    pub rejoined_at_tick: u32,
    /// Ticks from rejoining until the robot's posterior entropy first fell to the swarm's
    /// mean entropy at that tick; `None` if it never did before the run ended.
    pub reconverged_after_ticks: Option<u32>,
}

/// Per cell: how often robots in it collided, against what their model predicted.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CellFidelity {
    pub cell: usize,
    /// Robot-ticks spent in the cell.
    pub visits: u64,
    /// Fraction of those with a collision, as the world produced them.
    pub observed_collision_rate: f64,
    /// Mean over those robot-ticks of the robots' `Prob(bit = 1 | cell)` (mean-field
    /// `phi_j(k)`, or the calibrated rate).
    pub predicted_collision_rate: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// Run id: every service name and shared-memory file of the run carries it.
    pub run: Option<String>,
    pub scenario: String,
    pub robots: usize,
    pub ticks: u32,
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
    pub ticks_completed: u32,
    pub observations_sent: u64,
    pub estimates_received: u64,
    pub lost: u64,
    pub duplicates: u64,
    pub gaps: u64,
    pub missing_robots: Vec<MissingRobot>,
    /// Robots that came back (`--restart-robots`), one entry per return.
    pub rejoins: Vec<Rejoin>,
    pub accuracy: Accuracy,
    /// Reliability of the posteriors: does "probability p" mean "right a fraction p"?
    pub calibration: crate::calibration::CalibrationStats,
    /// The robots' collision model against the world, cell by cell.
    pub model_fidelity: Vec<CellFidelity>,
    pub baselines: Baselines,
    pub entropy: EntropyStats,
    pub timing: Timing,
    pub model: Model,
}

impl Report {
    pub fn to_json(&self) -> String {
        // NaN (an empty run) is not JSON; serde_json writes it as null.
        serde_json::to_string_pretty(self).expect("report serialises")
    }
}
