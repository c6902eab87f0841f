//! The scenario file as a user writes it in TOML, every table closed to unknown keys so a
//! typo is an error, not a default. What the values must satisfy is checked when a
//! scenario is loaded ([`crate::Scenario::load`]).

use serde::{Deserialize, Serialize};

/// The file as written. Every table rejects unknown keys, so a typo is an error, not a default.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Name of the scenario (in reports and default output directories).
    pub name: String,
    #[serde(default)]
    /// One line on what it is.
    pub description: String,
    /// Number of robots `N` in the swarm.
    pub robots: i64,
    /// Number of ticks the run lasts.
    pub ticks: i64,
    /// Seed used when the command line gives none.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// Robot disc radius `r` in metres.
    pub radius: f64,
    /// Whether the cells form a ring (cell `M-1` neighbours cell `0`); localization errors
    /// are then wrapped into `(-M/2, M/2]`.
    pub ring: bool,
    /// The cells.
    pub geometry: GeometryFile,
    /// How the true world moves.
    pub motion: MotionFile,
    /// The robots' estimator: `forward` (default), `fixed-lag:L` or `count-aware`.
    #[serde(default)]
    pub estimator: Option<String>,
    /// The contact sensor's errors; a perfect sensor when absent.
    #[serde(default)]
    pub sensor: Option<SensorFile>,
    /// Robots that act: targets and controller; an open-loop run when absent.
    #[serde(default)]
    pub control: Option<ControlFile>,
}

/// `[control]`: what robots that act aim for and how they decide.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlFile {
    /// `none`, `home` (default), `oracle` or `blind`.
    #[serde(default)]
    pub controller: Option<String>,
    /// Every robot's target cell: `"index mod M"` or one cell per robot (the home task).
    #[serde(default)]
    pub targets: Option<TargetsFile>,
    /// The spread task's target occupancy: `"area"` (in proportion to the cells' areas) or
    /// one fraction per cell.
    #[serde(default)]
    pub target_occupancy: Option<TargetOccupancyFile>,
    /// How a `spread` robot picks its move probability: `"argmax"` (default, that of its
    /// estimated cell) or `"posterior"` (averaged over its posterior).
    #[serde(default)]
    pub spread_by: Option<String>,
    /// When a `home` robot stays: `"argmax"` (default) or `{ posterior-at-least = p }`.
    #[serde(default)]
    pub stay_when: Option<StayFile>,
    /// Ticks between the estimate an action is computed from and the move it applies to
    /// (default 1).
    #[serde(default)]
    pub actuation_delay: Option<i64>,
    /// What the robots' emission assumes: `"controlled"` (default) or `"open-loop"`.
    #[serde(default)]
    pub occupancy: Option<String>,
}

/// `targets`: a rule or a list.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum TargetsFile {
    /// `"index mod M"`.
    Rule(String),
    /// Robot `i`'s target is entry `i`.
    List(Vec<i64>),
}

/// `target_occupancy`: a rule or a list.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum TargetOccupancyFile {
    /// `"area"`.
    Rule(String),
    /// The fraction of the robots cell `j` should hold.
    List(Vec<f64>),
}

/// `stay_when`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum StayFile {
    /// The PMAP estimate is the target.
    Argmax,
    /// The target's posterior is at least this.
    PosteriorAtLeast(f64),
    /// At least `enter` to stop, at least `keep` to go on staying.
    Hysteresis(HysteresisFile),
}

/// `stay_when = { hysteresis = { enter = 0.3, keep = 0.05 } }`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HysteresisFile {
    /// The target's posterior a moving robot needs to stop.
    pub enter: f64,
    /// The target's posterior a staying robot needs to stay.
    pub keep: f64,
}

/// `[sensor]`: how the one-bit contact sensor errs, and what the robots are told of it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorFile {
    /// Probability that a real contact reads as none.
    #[serde(default)]
    pub miss: f64,
    /// Probability, per tick without contact, that the bit reads as a contact.
    #[serde(default)]
    pub false_alarm: f64,
    /// Whether the robots' emission model includes the noise (default true).
    #[serde(default = "default_true")]
    pub robots_know: bool,
}

fn default_true() -> bool {
    true
}

fn default_seed() -> u64 {
    1
}

/// How the domain is cut into cells.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum GeometryFile {
    /// Independent rectangular cells `widths[j] x length` (metres). In markov mode a robot
    /// only ever meets robots of its own cell, so the cells need no placement in the plane.
    Rectangles {
        /// Cell widths, m.
        widths: Vec<f64>,
        /// Depth of every cell, m.
        length: f64,
    },
    /// A rectangular loop track: the arena `[width, height]` (m) minus a central block,
    /// leaving four corridors whose widths are given anticlockwise from the bottom side:
    /// `[bottom, right, top, left]`. Each side is a cell; each corner square is split
    /// between its two sides along its diagonal.
    LoopTrack {
        /// Arena `[width, height]`, m.
        arena: [f64; 2],
        /// Corridor widths `[bottom, right, top, left]`, m.
        widths: Vec<f64>,
    },
}

#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "mode", rename_all = "kebab-case", deny_unknown_fields)]
/// `[motion]`: how the true world moves.
pub enum MotionFile {
    /// The paper's section III world: every tick each robot jumps by `P`, then is dropped
    /// uniformly inside its new cell.
    Markov {
        /// The transition matrix.
        transition: TransitionFile,
        /// The initial distribution.
        initial: InitialFile,
        /// What the robots use as `Prob(contact | cell)`: `mean-field` (default) or
        /// `mean-field-corrected`.
        #[serde(default)]
        emission: Option<EmissionFile>,
    },
    /// The paper's section IV world: continuous motion at `speed` (m/s), a new heading
    /// every `interval` seconds (which is also one tick: one bit per interval), integrated
    /// in sub-steps of `substep` seconds; walls reflect, robots in contact back off.
    Walk {
        /// Speed, m/s.
        speed: f64,
        /// Seconds between heading changes.
        interval: f64,
        /// Integration sub-step, s.
        substep: f64,
        /// How headings are drawn.
        heading: HeadingFile,
        /// Model file written by `swarm calibrate`, relative to the scenario file.
        calibration: String,
        /// What the robots use as `Prob(bit = 1 | cell)`.
        emission: EmissionFile,
    },
}

/// How a walking robot picks a heading.
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum HeadingFile {
    /// Any direction, uniformly: a pure random walk.
    Uniform,
    /// The anticlockwise direction of the track at the robot's cell, plus a uniform
    /// deviation in `[-spread_deg, +spread_deg]`: robots traverse the loop.
    AlongTrack {
        /// Largest deviation from the track's direction, degrees.
        spread_deg: f64,
    },
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
/// The robots' emission model, as a scenario or the command line names it.
pub enum EmissionFile {
    /// The paper's Poisson model from `mu(k)`, `N`, `r` and the cell areas.
    MeanField,
    /// The Poisson model with `N - 1` others and the contact disc clipped by the walls
    /// (rectangle cells only).
    MeanFieldCorrected,
    /// The calibrated per-cell collision rate (walk scenarios).
    Calibrated,
}

/// The transition matrix `P[i][j] = Prob(next = i | now = j)` (columns sum to one).
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum TransitionFile {
    /// Written out, one row per line: `P[i]` is row `i`.
    Matrix(Vec<Vec<f64>>),
    /// `P = I`: robots never leave their cell (the paper's static case).
    Identity,
    /// The paper's congestion ring: `P(i,i) = epsilon / w_i`, `P(i+1,i) = 1 - P(i,i)`,
    /// cyclic; narrow cells hold robots longer.
    RingCongestion {
        /// `epsilon`: `P(i,i) = epsilon / w_i`.
        epsilon: f64,
    },
}

/// The initial cell distribution `mu_bar`.
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum InitialFile {
    /// Every cell alike.
    Uniform,
    /// The stationary distribution of `P` (needs a unique one), so the mean-field
    /// occupancy stays constant over the run.
    Stationary,
    /// Weights per cell, summing to one.
    Weights(Vec<f64>),
}
