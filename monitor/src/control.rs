//! How a controlled run did: the robots at their target tick by tick, when each first got
//! there, the distance of the occupancy to a spread task's target, and which actions the
//! world had to fill in.

use serde::{Deserialize, Serialize};
use swarm_config::{Action, Control, Controller, SpreadTask};

/// Robots at their target, tick by tick, and each robot's first arrival.
#[derive(Debug, Clone)]
pub struct HomeTally {
    targets: Vec<u16>,
    at_target: Vec<u32>,
    first_arrival: Vec<Option<u32>>,
    spread: Option<SpreadTask>,
    distance: Vec<f64>,
    /// Robots per cell this tick (the spread task only).
    counts: Vec<u32>,
}

impl HomeTally {
    /// A tally for robots aiming at `targets`, and for the distance to `spread`'s target
    /// occupancy if the run has that task.
    pub fn new(targets: &[u16], spread: Option<&SpreadTask>) -> Self {
        Self {
            targets: targets.to_vec(),
            at_target: Vec::new(),
            first_arrival: vec![None; targets.len()],
            spread: spread.cloned(),
            distance: Vec::new(),
            counts: vec![0; spread.map_or(0, |task| task.target.len())],
        }
    }

    /// A tally for the run of `control`.
    pub fn of(control: &Control) -> Self {
        Self::new(&control.targets, control.spread.as_ref())
    }

    /// Takes in the true cells of `tick` (ticks in order from 1).
    pub fn add_tick(&mut self, tick: u32, cells: impl IntoIterator<Item = u16>) {
        let (mut at, mut robots) = (0, 0);
        self.counts.fill(0);
        for ((cell, target), first) in cells
            .into_iter()
            .zip(&self.targets)
            .zip(&mut self.first_arrival)
        {
            robots += 1;
            if let Some(n) = self.counts.get_mut(usize::from(cell)) {
                *n += 1;
            }
            if cell == *target {
                at += 1;
                first.get_or_insert(tick);
            }
        }
        self.at_target.push(at);
        if let Some(task) = &self.spread {
            self.distance
                .push(task.distance_of_counts(&self.counts, robots));
        }
    }

    /// The statistics of what was taken in, labelled `controller`.
    pub fn stats(&self, controller: Controller) -> HomeStats {
        let robots = self.targets.len().max(1) as f64;
        let at_target: Vec<f64> = self
            .at_target
            .iter()
            .map(|&n| f64::from(n) / robots)
            .collect();
        let half = at_target.len() / 2;
        let second_half = &at_target[half..];
        let mut arrivals: Vec<u32> = self.first_arrival.iter().flatten().copied().collect();
        arrivals.sort_unstable();
        let median = match arrivals.len() {
            0 => None,
            n if n % 2 == 1 => Some(f64::from(arrivals[n / 2])),
            n => Some((f64::from(arrivals[n / 2 - 1]) + f64::from(arrivals[n / 2])) / 2.0),
        };
        HomeStats {
            controller,
            mean_at_target_second_half: if second_half.is_empty() {
                f64::NAN
            } else {
                second_half.iter().sum::<f64>() / second_half.len() as f64
            },
            second_half_from_tick: half as u32 + 1,
            arrived: arrivals.len() as u32,
            first_arrival_mean: (!arrivals.is_empty()).then(|| {
                arrivals.iter().map(|&t| f64::from(t)).sum::<f64>() / arrivals.len() as f64
            }),
            first_arrival_median: median,
            mean_distance_second_half: self
                .spread
                .as_ref()
                .map(|_| mean(&self.distance[self.distance.len() / 2..])),
            distance: self.distance.clone(),
            at_target,
        }
    }
}

fn mean(values: &[f64]) -> f64 {
    if values.is_empty() {
        f64::NAN
    } else {
        values.iter().sum::<f64>() / values.len() as f64
    }
}

/// What one controller achieved on a run's seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HomeStats {
    /// `home`, `oracle`, `blind` (or `none`: the open-loop run).
    pub controller: Controller,
    /// Mean over ticks `second_half_from_tick..=ticks` of the fraction at target.
    #[serde(deserialize_with = "crate::nan::nan_if_null")]
    pub mean_at_target_second_half: f64,
    /// First tick of the second half (`ticks / 2 + 1`).
    pub second_half_from_tick: u32,
    /// Robots that were at their target at least once.
    pub arrived: u32,
    /// Mean first tick at the target, over the robots that arrived.
    pub first_arrival_mean: Option<f64>,
    /// Median first tick at the target, over the robots that arrived.
    pub first_arrival_median: Option<f64>,
    /// Fraction of the robots at their target, per tick from tick 1.
    pub at_target: Vec<f64>,
    /// The spread task: mean over the second half of the distance to the target.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mean_distance_second_half: Option<f64>,
    /// The spread task: total variation distance between the true occupancy and the
    /// target, per tick from tick 1.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub distance: Vec<f64>,
}

/// What the mean field predicts of the spread task's distance over the second half.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PredictedDistance {
    /// The distance of the mean-field occupancy itself (a swarm of infinitely many robots).
    pub mean_field: f64,
    /// The expected distance of `N` robots drawn independently from the mean-field
    /// occupancy of each tick (what a swarm of this size would see around that mean).
    pub sampled: f64,
}

/// The report's `control` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlReport {
    /// How the targets were given (`"index mod 10"`, `"list"`).
    pub targets: String,
    /// When a `home` robot stays.
    pub stay_when: String,
    /// Ticks between an estimate and the move its action applies to.
    pub actuation_delay: u32,
    /// The occupancy the robots' emission assumed (`open-loop` or `controlled`).
    pub occupancy: String,
    /// This run.
    pub run: HomeStats,
    /// Robot actions the world filled in with the default (move): ticks whose action
    /// counted but whose estimate was missing (lost, late, rejected) or carried none.
    pub default_actions: u64,
    /// Stay actions the robots sent, over the ticks whose action counted.
    pub stay_actions: u64,
    /// The world-decided references on the same seed (`blind`, `oracle`), added by the
    /// process that has the world (the monitor process, or the in-process run).
    pub references: Vec<HomeStats>,
    /// The spread task's target occupancy.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target_occupancy: Option<Vec<f64>>,
    /// The spread task: the mean field's prediction of the distance (added with the
    /// references).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub predicted_distance: Option<PredictedDistance>,
}

/// The monitor's view of control: the tally of this run and the actions it saw.
#[derive(Debug, Clone)]
pub struct ControlTally {
    control: Control,
    ticks: u32,
    home: HomeTally,
    default_actions: u64,
    stay_actions: u64,
}

impl ControlTally {
    /// The tally of a run of `ticks` ticks with `control`.
    pub fn new(control: &Control, ticks: u32) -> Self {
        Self {
            home: HomeTally::of(control),
            control: Control {
                controlled: None,
                ..control.clone()
            },
            ticks,
            default_actions: 0,
            stay_actions: 0,
        }
    }

    /// Takes in the truth of `tick`.
    pub fn add_truth(&mut self, tick: u32, cells: impl IntoIterator<Item = u16>) {
        self.home.add_tick(tick, cells);
    }

    /// Takes in robot actions of `tick`: `None` for a robot whose estimate is missing.
    pub fn add_action(&mut self, tick: u32, action: Option<Action>) {
        if !self.control.controller.robots_act() || !self.control.action_counts(tick, self.ticks) {
            return;
        }
        match action {
            None | Some(Action::Default) => self.default_actions += 1,
            Some(Action::Stay) => self.stay_actions += 1,
            Some(_) => {}
        }
    }

    /// The report section (references empty).
    pub fn report(&self) -> ControlReport {
        let occupancy = if self.control.controller.robots_act() {
            self.control.occupancy.to_string()
        } else {
            swarm_config::Occupancy::OpenLoop.to_string()
        };
        ControlReport {
            targets: match &self.control.spread {
                Some(task) => format!("occupancy {}", task.rule),
                None => self.control.targets_rule.clone(),
            },
            stay_when: match &self.control.spread {
                Some(task) => task.belief.to_string(),
                None => self.control.stay.to_string(),
            },
            actuation_delay: self.control.actuation_delay,
            occupancy,
            run: self.home.stats(self.control.controller),
            default_actions: self.default_actions,
            stay_actions: self.stay_actions,
            references: Vec::new(),
            target_occupancy: self.control.spread.as_ref().map(|t| t.target.clone()),
            predicted_distance: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tally_counts_robots_at_target_and_first_arrivals() {
        let mut tally = HomeTally::new(&[0, 1, 2], None);
        tally.add_tick(1, [0, 0, 0]);
        tally.add_tick(2, [1, 1, 0]);
        tally.add_tick(3, [0, 1, 1]);
        tally.add_tick(4, [0, 1, 2]);
        let s = tally.stats(Controller::Home);
        assert_eq!(s.at_target, vec![1.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0, 1.0]);
        assert_eq!(s.second_half_from_tick, 3);
        assert!((s.mean_at_target_second_half - 5.0 / 6.0).abs() < 1e-12);
        assert_eq!(s.arrived, 3);
        // First arrivals 1, 2, 4: mean 7/3, median 2.
        assert!((s.first_arrival_mean.unwrap() - 7.0 / 3.0).abs() < 1e-12);
        assert_eq!(s.first_arrival_median, Some(2.0));
        assert!(s.distance.is_empty() && s.mean_distance_second_half.is_none());
    }

    #[test]
    fn a_spread_tally_gives_the_distance_to_the_target_per_tick_and_over_the_second_half() {
        let task = SpreadTask {
            target: vec![0.5, 0.5],
            rule: "list".into(),
            move_probability: vec![1.0, 1.0],
            belief: swarm_config::SpreadBelief::Argmax,
        };
        let mut tally = HomeTally::new(&[0, 0], Some(&task));
        tally.add_tick(1, [0, 0]);
        tally.add_tick(2, [1, 1]);
        tally.add_tick(3, [0, 1]);
        tally.add_tick(4, [1, 1]);
        let s = tally.stats(Controller::Spread);
        assert_eq!(s.distance, vec![0.5, 0.5, 0.0, 0.5]);
        assert_eq!(s.mean_distance_second_half, Some(0.25));
    }
}
