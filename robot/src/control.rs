//! A robot that acts: the `home` and `spread` controllers, which turn the robot's own
//! posterior into stay or move, and the robot's memory of the actions still on their way
//! to the wheels.

use std::collections::VecDeque;

use swarm_config::{Action, Control, Controller, SpreadTask, StayRule};

/// `home`: stay while the posterior says the robot is at its target cell, move otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HomeController {
    /// The target cell.
    pub target: usize,
    /// When the robot believes it is there.
    pub stay: StayRule,
    /// Whether its last decision was to stay (a robot starts moving).
    pub staying: bool,
}

impl HomeController {
    /// Robot `robot`'s controller in a run with `control`.
    pub fn of(control: &Control, robot: usize) -> Self {
        Self {
            target: control.target(robot),
            stay: control.stay,
            staying: false,
        }
    }

    /// The action for a robot whose posterior is `posterior`, one decision per tick in
    /// tick order (the stay rule may look at the last one).
    pub fn decide(&mut self, posterior: &[f64]) -> Action {
        self.staying = self.stay.stays(posterior, self.target, self.staying);
        if self.staying {
            Action::Stay
        } else {
            Action::Move
        }
    }
}

/// `spread`: a robot moves with the probability its posterior gives (`m` of its estimated
/// cell, or `sum_j posterior_j m_j`: [`SpreadTask`]), drawn with its own coin for the tick
/// ([`swarm_config::coin`]), and stays otherwise.
#[derive(Debug, Clone, PartialEq)]
pub struct SpreadController {
    /// The task: `m_j` per cell and how the posterior picks one.
    pub task: SpreadTask,
    /// The robot's index (its coin).
    pub robot: usize,
}

impl SpreadController {
    /// The action of `tick` for a robot whose posterior is `posterior`.
    pub fn decide(&self, tick: u32, posterior: &[f64]) -> Action {
        let moves = self.task.move_probability_of(posterior);
        if SpreadTask::moves(moves, self.robot, tick) {
            Action::Move
        } else {
            Action::Stay
        }
    }
}

/// What a robot that acts decides with: the controller of its run.
#[derive(Debug, Clone, PartialEq)]
pub enum RobotController {
    /// The home task.
    Home(HomeController),
    /// The spread task.
    Spread(SpreadController),
}

impl RobotController {
    /// Robot `robot`'s controller in a run with `control` whose robots act; the coin of a
    /// spread robot is that of `coin_robot` (its own index, or a simulated robot's).
    pub fn of(control: &Control, robot: usize, coin_robot: usize) -> Self {
        match (&control.spread, control.controller) {
            (Some(task), Controller::Spread) => Self::Spread(SpreadController {
                task: task.clone(),
                robot: coin_robot,
            }),
            _ => Self::Home(HomeController::of(control, robot)),
        }
    }

    /// The action of `tick` (one decision per tick, in tick order).
    pub fn decide(&mut self, tick: u32, posterior: &[f64]) -> Action {
        match self {
            Self::Home(home) => home.decide(posterior),
            Self::Spread(spread) => spread.decide(tick, posterior),
        }
    }
}

/// The actions a robot has chosen that have not moved it yet. With actuation delay `d`,
/// the action chosen at tick `k` applies to the move after tick `k + d`; the moves after
/// ticks `1..=d` come before any action and are the default.
#[derive(Debug, Clone, PartialEq)]
pub struct PendingActions {
    delay: u32,
    /// `(tick, action)` in tick order, at most `d + 1` of them.
    chosen: VecDeque<(u32, Action)>,
}

impl PendingActions {
    /// Nothing chosen yet, delay `delay`.
    pub fn new(delay: u32) -> Self {
        Self {
            delay,
            chosen: VecDeque::with_capacity(delay as usize + 1),
        }
    }

    /// Records the action chosen at `tick` (ticks in increasing order; a tick the robot
    /// never answered is recorded as [`Action::Default`], which is what the world applies).
    pub fn record(&mut self, tick: u32, action: Action) {
        self.chosen.push_back((tick, action));
        while self.chosen.len() > self.delay as usize + 1 {
            self.chosen.pop_front();
        }
    }

    /// The action the world applies to this robot's move after `tick`: the one chosen at
    /// `tick - d`, or the default if there is none.
    pub fn applying_after(&self, tick: u32) -> Action {
        let Some(chosen_at) = tick.checked_sub(self.delay) else {
            return Action::Default;
        };
        self.chosen
            .iter()
            .find(|(t, _)| *t == chosen_at)
            .map_or(Action::Default, |(_, a)| *a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_action_applies_d_ticks_after_it_was_chosen() {
        let mut pending = PendingActions::new(2);
        pending.record(1, Action::Stay);
        pending.record(2, Action::Move);
        assert_eq!(pending.applying_after(1), Action::Default);
        assert_eq!(pending.applying_after(2), Action::Default);
        pending.record(3, Action::Move);
        assert_eq!(pending.applying_after(3), Action::Stay);
        pending.record(4, Action::Stay);
        assert_eq!(pending.applying_after(4), Action::Move);
        let mut now = PendingActions::new(0);
        now.record(1, Action::Stay);
        assert_eq!(now.applying_after(1), Action::Stay);
    }

    #[test]
    fn home_stays_where_it_believes_its_target_is() {
        let mut home = HomeController {
            target: 2,
            stay: StayRule::Argmax,
            staying: false,
        };
        assert_eq!(home.decide(&[0.1, 0.2, 0.7]), Action::Stay);
        assert_eq!(home.decide(&[0.5, 0.2, 0.3]), Action::Move);
    }

    #[test]
    fn spread_moves_when_its_coin_falls_below_the_posteriors_move_probability() {
        let spread = SpreadController {
            task: SpreadTask {
                target: vec![0.5, 0.5],
                rule: "list".into(),
                move_probability: vec![1.0, 0.2],
                belief: swarm_config::SpreadBelief::Posterior,
            },
            robot: 0,
        };
        // Robot 0's coin at tick 1 is 0.5666 (swarm_config::coin).
        assert_eq!(spread.decide(1, &[1.0, 0.0]), Action::Move, "m = 1");
        assert_eq!(
            spread.decide(1, &[0.0, 1.0]),
            Action::Stay,
            "m = 0.2 < 0.5666"
        );
        assert_eq!(
            spread.decide(1, &[0.5, 0.5]),
            Action::Move,
            "m = 0.6 > 0.5666"
        );
        assert_eq!(
            spread.decide(1, &[0.4, 0.6]),
            Action::Stay,
            "m = 0.52 < 0.5666"
        );
    }

    #[test]
    fn home_with_hysteresis_stays_on_below_the_posterior_it_needed_to_stop() {
        let mut home = HomeController {
            target: 1,
            stay: StayRule::Hysteresis {
                enter: 0.4,
                keep: 0.1,
            },
            staying: false,
        };
        assert_eq!(home.decide(&[0.7, 0.2, 0.1]), Action::Move, "0.2 < enter");
        assert_eq!(
            home.decide(&[0.5, 0.45, 0.05]),
            Action::Stay,
            "0.45 >= enter"
        );
        assert_eq!(home.decide(&[0.7, 0.2, 0.1]), Action::Stay, "0.2 >= keep");
        assert_eq!(home.decide(&[0.9, 0.05, 0.05]), Action::Move, "0.05 < keep");
        assert_eq!(
            home.decide(&[0.7, 0.2, 0.1]),
            Action::Move,
            "moving again: enter"
        );
    }
}
