//! Robots that act on what they believe: who decides each robot's moves, where `home`
//! sends each robot, when a robot stays, and how long an action takes to reach the wheels.

use std::fmt;
use std::str::FromStr;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

/// Longest actuation delay, ticks: the world keeps this many ticks of actions per robot.
pub const MAX_ACTUATION_DELAY: u32 = 1000;

/// Ticks the controlled occupancy is computed for; later ticks use the mean of its last
/// tenth (by then the controlled swarm has long settled).
pub const MAX_OCCUPANCY_TICKS: u32 = 2000;

/// Who decides whether a robot stays or moves.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Controller {
    /// Nobody: the world moves every robot by the scenario's law (the open-loop run).
    #[default]
    None,
    /// Each robot, from its own belief: it stays while it believes it is at its target
    /// cell and moves otherwise.
    Home,
    /// Reference decided by the world from the truth: a robot stays iff its true cell is
    /// its target. No robot learns anything from it; it is the best any controller can do.
    Oracle,
    /// Reference decided by the world: every robot always moves (the open-loop chain),
    /// the mark a controller must beat.
    Blind,
    /// Each robot, from its own belief, in a run whose task is a target occupancy
    /// ([`SpreadTask`]): it moves with the probability its believed cell needs for the
    /// swarm to settle at the target, weighted by its posterior.
    Spread,
}

impl Controller {
    /// Whether the robots' own actions steer the world (then the world waits for them).
    pub fn robots_act(self) -> bool {
        matches!(self, Controller::Home | Controller::Spread)
    }

    /// Whether the run has targets to measure.
    pub fn has_targets(self) -> bool {
        self != Controller::None
    }

    /// Every value, as the command line spells it.
    pub const NAMES: &'static str = "none, home, spread, oracle, blind";
}

impl fmt::Display for Controller {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Controller::None => "none",
            Controller::Home => "home",
            Controller::Oracle => "oracle",
            Controller::Blind => "blind",
            Controller::Spread => "spread",
        })
    }
}

impl FromStr for Controller {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "none" => Ok(Controller::None),
            "home" => Ok(Controller::Home),
            "oracle" => Ok(Controller::Oracle),
            "blind" => Ok(Controller::Blind),
            "spread" => Ok(Controller::Spread),
            _ => Err(format!(
                "unknown controller {s:?}; expected one of {}",
                Controller::NAMES
            )),
        }
    }
}

/// What a robot asks the world to do with it. On the wire: a code ([`Action::code`]) and,
/// for [`Action::Heading`], the heading.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub enum Action {
    /// No action: the scenario's default (Markov: move by `P`; walk: a random heading).
    #[default]
    Default,
    /// Move by the scenario's law: Markov worlds jump by this robot's column of `P`, walk
    /// worlds draw a random heading.
    Move,
    /// Stay: Markov worlds replace this robot's column of `P` by the identity for the
    /// move; walk worlds stop the robot for the next interval.
    Stay,
    /// Walk worlds: drive with this heading (radians, anticlockwise from +x) for the next
    /// interval.
    Heading(f32),
}

impl Action {
    /// The wire code of [`Action::Default`].
    pub const DEFAULT: u16 = 0;
    /// The wire code of [`Action::Move`].
    pub const MOVE: u16 = 1;
    /// The wire code of [`Action::Stay`].
    pub const STAY: u16 = 2;
    /// The wire code of [`Action::Heading`].
    pub const HEADING: u16 = 3;

    /// The wire code.
    pub fn code(self) -> u16 {
        match self {
            Action::Default => Self::DEFAULT,
            Action::Move => Self::MOVE,
            Action::Stay => Self::STAY,
            Action::Heading(_) => Self::HEADING,
        }
    }

    /// The heading the wire carries (0 unless [`Action::Heading`]).
    pub fn heading(self) -> f32 {
        match self {
            Action::Heading(h) => h,
            _ => 0.0,
        }
    }

    /// The action of a wire code and heading; `None` for an unknown code or a heading
    /// that is not a finite number.
    pub fn from_wire(code: u16, heading: f32) -> Option<Self> {
        match code {
            Self::DEFAULT => Some(Action::Default),
            Self::MOVE => Some(Action::Move),
            Self::STAY => Some(Action::Stay),
            Self::HEADING if heading.is_finite() => Some(Action::Heading(heading)),
            _ => None,
        }
    }

    /// Whether the robot keeps its place (its filter then predicts with the identity).
    pub fn stays(self) -> bool {
        self == Action::Stay
    }
}

/// When a `home` robot believes it is at its target and stays.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StayRule {
    /// Its PMAP estimate (argmax of the posterior, ties to the lowest cell) is the target.
    Argmax,
    /// The posterior of the target is at least this probability.
    PosteriorAtLeast(f64),
    /// The posterior of the target is at least `enter` to start staying, and at least
    /// `keep` (no more than `enter`) to go on staying once the robot chose to stay at its
    /// last decision: a robot that parked at its target is not driven off by a short run
    /// of bits that fit another cell better.
    Hysteresis {
        /// The target's posterior a moving robot needs to stop.
        enter: f64,
        /// The target's posterior a staying robot needs to stay.
        keep: f64,
    },
}

impl StayRule {
    /// Whether a robot whose posterior is `posterior` stays at `target`; `staying` says
    /// whether its last decision was to stay (only [`StayRule::Hysteresis`] looks at it).
    pub fn stays(self, posterior: &[f64], target: usize, staying: bool) -> bool {
        match self {
            StayRule::Argmax => argmax_lowest(posterior) == target,
            StayRule::PosteriorAtLeast(p) => posterior.get(target).is_some_and(|q| *q >= p),
            StayRule::Hysteresis { enter, keep } => {
                let needed = if staying { keep } else { enter };
                posterior.get(target).is_some_and(|q| *q >= needed)
            }
        }
    }
}

impl fmt::Display for StayRule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StayRule::Argmax => f.write_str("argmax = target"),
            StayRule::PosteriorAtLeast(p) => write!(f, "posterior(target) >= {p}"),
            StayRule::Hysteresis { enter, keep } => {
                write!(f, "posterior(target) >= {enter} to stop, >= {keep} to stay")
            }
        }
    }
}

/// The spread task: the swarm should settle at a target occupancy, judged by the total
/// variation distance between the true occupancy and the target.
///
/// A robot in cell `j` that moves with probability `m_j` (by the scenario's column of `P`)
/// and stays otherwise makes the swarm a lazy chain whose stationary distribution `x`
/// satisfies `m_j x_j ∝ s_j`, `s` the stationary distribution of `P`. So
/// `m_j = c s_j / t_j` with `c = min_j t_j / s_j` (the largest `m_j` is 1) settles the
/// swarm at the target `t`, in the mean. Cells the target leaves empty get `m_j = 1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpreadTask {
    /// The target occupancy, one fraction per cell, summing to 1.
    pub target: Vec<f64>,
    /// How it was given (for reports): `"area"` or `"list"`.
    pub rule: String,
    /// `m_j`: the probability that a robot in cell `j` moves.
    pub move_probability: Vec<f64>,
    /// Which cell's `m_j` a robot uses.
    #[serde(default)]
    pub belief: SpreadBelief,
}

/// How a `spread` robot turns its posterior into a move probability.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SpreadBelief {
    /// `m` of its PMAP estimate (ties to the lowest cell).
    #[default]
    Argmax,
    /// `sum_j posterior_j m_j`.
    Posterior,
}

impl FromStr for SpreadBelief {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "argmax" => Ok(Self::Argmax),
            "posterior" => Ok(Self::Posterior),
            _ => Err(format!(
                "unknown spread rule {s:?}; expected argmax or posterior"
            )),
        }
    }
}

impl fmt::Display for SpreadBelief {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Argmax => "moves with probability m of its estimated cell",
            Self::Posterior => "moves with probability sum_j posterior_j m_j",
        })
    }
}

impl SpreadTask {
    /// The task of settling at `target` in a world whose `P` has stationary distribution
    /// `stationary` (positive wherever the target is).
    pub fn new(target: Vec<f64>, rule: String, stationary: &[f64], belief: SpreadBelief) -> Self {
        let c = target
            .iter()
            .zip(stationary)
            .filter(|(t, _)| **t > 0.0)
            .map(|(t, s)| t / s)
            .fold(f64::INFINITY, f64::min);
        let move_probability = target
            .iter()
            .zip(stationary)
            .map(|(t, s)| if *t > 0.0 { (c * s / t).min(1.0) } else { 1.0 })
            .collect();
        Self {
            target,
            rule,
            move_probability,
            belief,
        }
    }

    /// The probability that a robot whose posterior is `posterior` moves: `m` of its
    /// argmax, or `sum_j posterior_j m_j` ([`SpreadBelief`]).
    pub fn move_probability_of(&self, posterior: &[f64]) -> f64 {
        match self.belief {
            SpreadBelief::Argmax => self
                .move_probability
                .get(argmax_lowest(posterior))
                .copied()
                .unwrap_or(1.0),
            SpreadBelief::Posterior => posterior
                .iter()
                .zip(&self.move_probability)
                .map(|(p, m)| p * m)
                .sum(),
        }
    }

    /// Total variation distance between the occupancy of `cells` (one true cell per
    /// robot) and the target: `1/2 sum_j |n_j / N - t_j|`.
    pub fn distance(&self, cells: &[u16]) -> f64 {
        let mut counts = vec![0u32; self.target.len()];
        for c in cells {
            if let Some(n) = counts.get_mut(usize::from(*c)) {
                *n += 1;
            }
        }
        self.distance_of_counts(&counts, cells.len())
    }

    /// Total variation distance between the occupancy of `robots` robots of which
    /// `counts[j]` are in cell `j`, and the target.
    pub fn distance_of_counts(&self, counts: &[u32], robots: usize) -> f64 {
        let robots = robots.max(1) as f64;
        self.distance_of(counts.iter().map(|n| f64::from(*n) / robots))
    }

    /// Total variation distance between an occupancy (a fraction per cell, in cell order)
    /// and the target: `1/2 sum_j |occupancy_j - t_j|`.
    pub fn distance_of(&self, occupancy: impl IntoIterator<Item = f64>) -> f64 {
        0.5 * occupancy
            .into_iter()
            .zip(&self.target)
            .map(|(o, t)| (o - t).abs())
            .sum::<f64>()
    }

    /// Whether robot `robot` moves at `tick` when its move probability is `moves`: the
    /// robot's [`coin`] for that tick falls below it.
    pub fn moves(moves: f64, robot: usize, tick: u32) -> bool {
        coin(robot, tick) < moves
    }
}

/// Index of the largest value; ties go to the lowest index (the robots' estimate of
/// their cell, and the cell the stay and spread rules read).
pub fn argmax_lowest(values: &[f64]) -> usize {
    let mut best = 0;
    for (i, v) in values.iter().enumerate().skip(1) {
        if *v > values[best] {
            best = i;
        }
    }
    best
}

/// A robot's own random number in `[0, 1)` for `tick`: the splitmix64 finaliser of
/// `robot * 2^32 + tick`, its top 53 bits over `2^53`. A fixed function of the robot and
/// the tick, so a decision drawn from it is the same in any process, window or language
/// (the Python SDK computes the same numbers), and the oracle of the world draws the same.
pub fn coin(robot: usize, tick: u32) -> f64 {
    let mut z = ((robot as u64) << 32 | u64::from(tick)).wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// Which occupancy a robot's emission model assumes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Occupancy {
    /// The paper's `mu(k) = P^(k-1) mu_bar`: right for a swarm nobody steers.
    OpenLoop,
    /// The mean field of a swarm in which every robot runs this run's controller
    /// ([`ControlledOccupancy`]), computed from the shared model alone.
    #[default]
    Controlled,
}

impl fmt::Display for Occupancy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Occupancy::OpenLoop => "open-loop",
            Occupancy::Controlled => "controlled",
        })
    }
}

impl FromStr for Occupancy {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "open-loop" => Ok(Occupancy::OpenLoop),
            "controlled" => Ok(Occupancy::Controlled),
            _ => Err(format!(
                "unknown occupancy {s:?}; expected open-loop or controlled"
            )),
        }
    }
}

/// The expected occupancy of a controlled swarm, tick by tick, and the collision
/// probability the robots' emission model gives for it. Tick `k` (from 1) is entry
/// `k - 1`; ticks past the end use [`ControlledOccupancy::tail`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlledOccupancy {
    /// Expected fraction of the swarm per cell, per tick.
    pub occupancy: Vec<Vec<f64>>,
    /// `Prob(bit = 1 | cell)` per cell, per tick, from `occupancy` by the scenario's
    /// emission model.
    pub collision: Vec<Vec<f64>>,
    /// Occupancy after the last computed tick (the mean of the last tenth).
    pub tail_occupancy: Vec<f64>,
    /// Collision probability after the last computed tick.
    pub tail_collision: Vec<f64>,
    /// Robots simulated (the swarm repeated until there are enough for a smooth mean).
    pub simulated_robots: usize,
}

impl ControlledOccupancy {
    /// Occupancy and collision probability at `tick` (from 1).
    pub fn at(&self, tick: u32) -> (&[f64], &[f64]) {
        let i = tick.max(1) as usize - 1;
        match (self.occupancy.get(i), self.collision.get(i)) {
            (Some(o), Some(c)) => (o, c),
            _ => self.tail(),
        }
    }

    /// Occupancy and collision probability after the computed ticks.
    pub fn tail(&self) -> (&[f64], &[f64]) {
        (&self.tail_occupancy, &self.tail_collision)
    }
}

/// A run's control, validated: every robot's target and how robots decide.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Control {
    /// Who decides.
    pub controller: Controller,
    /// Robot `i`'s target cell (0-based), one per robot.
    pub targets: Vec<u16>,
    /// How the targets were given (for reports): `"index mod 10"` or `"list"`.
    pub targets_rule: String,
    /// When a `home` robot stays.
    pub stay: StayRule,
    /// `d`: the action computed from tick `k`'s estimate applies to the move after tick
    /// `k + d`.
    pub actuation_delay: u32,
    /// What the robots' emission assumes about the occupancy.
    pub occupancy: Occupancy,
    /// The controlled occupancy, once computed for the run (by the launcher, from this
    /// model alone; `None` until then or with `occupancy = "open-loop"`).
    #[serde(default)]
    pub controlled: Option<Arc<ControlledOccupancy>>,
    /// The spread task (`target_occupancy`): then the run is judged by the distance to
    /// the target occupancy, its robots run `spread`, and `oracle` moves a robot with its
    /// true cell's probability. `None`: the home task (`targets`).
    #[serde(default)]
    pub spread: Option<SpreadTask>,
}

impl Control {
    /// The controlled occupancy the robots' emission uses, if it assumes one.
    pub fn assumed_occupancy(&self) -> Option<&ControlledOccupancy> {
        match self.occupancy {
            Occupancy::Controlled if self.controller.robots_act() => self.controlled.as_deref(),
            _ => None,
        }
    }

    /// Every robot's target cell in the home task; `None` in the spread task (whose
    /// robots have no cell of their own to reach).
    pub fn home_targets(&self) -> Option<&[u16]> {
        self.spread.is_none().then_some(self.targets.as_slice())
    }

    /// Robot `robot`'s target cell.
    pub fn target(&self, robot: usize) -> usize {
        usize::from(self.targets[robot])
    }

    /// Whether the world applies robot actions of tick `k` (those of ticks after which a
    /// move still comes: `k + d < ticks`).
    pub fn action_counts(&self, tick: u32, ticks: u32) -> bool {
        tick + self.actuation_delay < ticks
    }
}

/// `targets = "index mod M"`: robot `i`'s target is `i mod M`.
pub fn parse_index_mod(s: &str) -> Option<u32> {
    let rest = s.trim().strip_prefix("index")?.trim_start();
    rest.strip_prefix("mod")?.trim().parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actions_survive_the_wire_and_bad_codes_do_not() {
        for a in [
            Action::Default,
            Action::Move,
            Action::Stay,
            Action::Heading(1.5),
        ] {
            assert_eq!(Action::from_wire(a.code(), a.heading()), Some(a));
        }
        assert_eq!(Action::from_wire(4, 0.0), None);
        assert_eq!(Action::from_wire(Action::HEADING, f32::NAN), None);
    }

    #[test]
    fn stay_rules_decide_from_the_posterior() {
        let p = [0.2, 0.5, 0.3];
        assert!(StayRule::Argmax.stays(&p, 1, false));
        assert!(!StayRule::Argmax.stays(&p, 2, true));
        assert!(
            StayRule::Argmax.stays(&[0.5, 0.5], 0, false),
            "ties go to the lowest"
        );
        assert!(StayRule::PosteriorAtLeast(0.3).stays(&p, 2, false));
        assert!(!StayRule::PosteriorAtLeast(0.31).stays(&p, 2, true));
    }

    #[test]
    fn a_hysteresis_rule_needs_more_to_stop_than_to_stay() {
        let rule = StayRule::Hysteresis {
            enter: 0.4,
            keep: 0.1,
        };
        let p = [0.2, 0.5, 0.3];
        assert!(rule.stays(&p, 1, false), "0.5 >= enter");
        assert!(
            !rule.stays(&p, 2, false),
            "a moving robot at 0.3 < enter moves on"
        );
        assert!(
            rule.stays(&p, 2, true),
            "a staying robot at 0.3 >= keep stays"
        );
        assert!(rule.stays(&p, 0, true), "0.2 >= keep");
        assert!(
            !rule.stays(&[0.95, 0.05], 1, true),
            "0.05 < keep: it leaves"
        );
    }

    #[test]
    fn spread_move_probabilities_make_the_target_the_lazy_chains_stationary_distribution() {
        // A 3-cell ring: P(j -> j) = 0.5, 0.2, 0.8, else on to the next cell.
        let stay = [0.5, 0.2, 0.8];
        let mut p = [[0.0; 3]; 3];
        for j in 0..3 {
            p[j][j] = stay[j];
            p[(j + 1) % 3][j] = 1.0 - stay[j];
        }
        // Its stationary distribution is proportional to 1 / (1 - stay).
        let raw: Vec<f64> = stay.iter().map(|s| 1.0 / (1.0 - s)).collect();
        let total: f64 = raw.iter().sum();
        let stationary: Vec<f64> = raw.iter().map(|r| r / total).collect();
        let target = vec![0.5, 0.3, 0.2];
        let task = SpreadTask::new(
            target.clone(),
            "list".into(),
            &stationary,
            SpreadBelief::Posterior,
        );
        assert!(
            task.move_probability
                .iter()
                .all(|m| (0.0..=1.0).contains(m))
        );
        assert!(
            task.move_probability
                .iter()
                .any(|m| (m - 1.0).abs() < 1e-12)
        );
        // One step of the lazy chain from the target gives the target back.
        let mut next = [0.0; 3];
        for j in 0..3 {
            let m = task.move_probability[j];
            next[j] += (1.0 - m) * target[j];
            for (i, row) in p.iter().enumerate() {
                next[i] += m * row[j] * target[j];
            }
        }
        for (n, t) in next.iter().zip(&target) {
            assert!((n - t).abs() < 1e-12, "{next:?} against {target:?}");
        }
        // Hand-computed: m_j = c s_j / t_j with c = min t_j / s_j.
        let c = (0..3)
            .map(|j| target[j] / stationary[j])
            .fold(f64::INFINITY, f64::min);
        assert!((task.move_probability[1] - c * stationary[1] / 0.3).abs() < 1e-12);
        assert!(
            (task.move_probability_of(&[0.0, 1.0, 0.0]) - task.move_probability[1]).abs() < 1e-15
        );
    }

    #[test]
    fn the_distance_to_the_target_is_the_total_variation_of_the_occupancy() {
        let task = SpreadTask {
            target: vec![0.5, 0.5, 0.0],
            rule: "list".into(),
            move_probability: vec![1.0; 3],
            belief: SpreadBelief::Argmax,
        };
        assert_eq!(task.distance(&[0, 1, 0, 1]), 0.0);
        assert!((task.distance(&[0, 0, 0, 2]) - 0.5).abs() < 1e-15);
        assert!((task.distance(&[2, 2]) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn a_robots_coin_is_a_fixed_uniform_number_of_its_index_and_the_tick() {
        assert_eq!(coin(3, 17), coin(3, 17));
        assert_ne!(coin(3, 17), coin(4, 17));
        assert_ne!(coin(3, 17), coin(3, 18));
        // The values the Python SDK must give too (python/swarm_robot/filters.py).
        assert_eq!(coin(0, 1), 0.5665615751722809);
        let draws: Vec<f64> = (0..10_000).map(|t| coin(7, t)).collect();
        assert!(draws.iter().all(|u| (0.0..1.0).contains(u)));
        let mean = draws.iter().sum::<f64>() / draws.len() as f64;
        assert!((mean - 0.5).abs() < 0.01, "{mean}");
        let below = draws.iter().filter(|u| **u < 0.3).count();
        assert!((2800..3200).contains(&below), "{below}");
    }

    #[test]
    fn index_mod_targets_parse() {
        assert_eq!(parse_index_mod("index mod 10"), Some(10));
        assert_eq!(parse_index_mod(" index  mod 3 "), Some(3));
        assert_eq!(parse_index_mod("index % 3"), None);
        assert_eq!(parse_index_mod("mod 3"), None);
    }
}
