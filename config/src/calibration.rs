//! The calibrated model of a walk scenario, as `swarm calibrate` writes it.

use serde::{Deserialize, Serialize};

/// What many in-process runs of a walk measured at the observation interval `T`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    /// Scenario it was measured on.
    pub scenario: String,
    /// Independent runs and their base seed (disjoint from run seeds: see `calibrate`).
    pub runs: u32,
    /// Seed of the first calibration run.
    pub seed: u64,
    /// Ticks (intervals) per run.
    pub ticks_per_run: u32,
    /// Robots per run.
    pub robots: u32,
    /// Estimated `P[i][j] = Prob(cell at t_{k+1} = i | cell at t_k = j)`; columns sum to 1.
    pub transition: Vec<Vec<f64>>,
    /// Distribution of the cell at the first tick.
    pub initial: Vec<f64>,
    /// Empirical `Prob(bit = 1 | cell)` per interval.
    pub collision_rate: Vec<f64>,
    /// Robot-intervals spent in each cell.
    pub visits: Vec<u64>,
    /// Mutual information between the bit and the cell per interval, in bits.
    pub mutual_information_bits: f64,
}

impl Calibration {
    /// The calibration as the TOML model file a walk scenario names.
    pub fn to_toml(&self) -> String {
        format!(
            "# Written by `swarm calibrate --scenario {}`; do not edit by hand.\n{}",
            self.scenario,
            toml::to_string(self).expect("calibration serialises")
        )
    }
}
