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
}

impl Controller {
    /// Whether the robots' own actions steer the world (then the world waits for them).
    pub fn robots_act(self) -> bool {
        self == Controller::Home
    }

    /// Whether the run has targets to measure.
    pub fn has_targets(self) -> bool {
        self != Controller::None
    }

    /// Every value, as the command line spells it.
    pub const NAMES: &'static str = "none, home, oracle, blind";
}

impl fmt::Display for Controller {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Controller::None => "none",
            Controller::Home => "home",
            Controller::Oracle => "oracle",
            Controller::Blind => "blind",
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
            StayRule::Argmax => {
                let mut best = 0;
                for (i, p) in posterior.iter().enumerate().skip(1) {
                    if *p > posterior[best] {
                        best = i;
                    }
                }
                best == target
            }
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
}

impl Control {
    /// The controlled occupancy the robots' emission uses, if it assumes one.
    pub fn assumed_occupancy(&self) -> Option<&ControlledOccupancy> {
        match self.occupancy {
            Occupancy::Controlled if self.controller.robots_act() => self.controlled.as_deref(),
            _ => None,
        }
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
    fn index_mod_targets_parse() {
        assert_eq!(parse_index_mod("index mod 10"), Some(10));
        assert_eq!(parse_index_mod(" index  mod 3 "), Some(3));
        assert_eq!(parse_index_mod("index % 3"), None);
        assert_eq!(parse_index_mod("mod 3"), None);
    }
}
