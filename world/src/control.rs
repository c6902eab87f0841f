//! Which action the world applies to each robot's move: the robots' own (delayed by the
//! actuation delay), or a reference the world decides from the truth (`oracle`, `blind`).
//! The oracle of the home task keeps a robot at its target; that of the spread task moves
//! a robot with its true cell's move probability, drawn with the robot's own coin.

use std::collections::VecDeque;

use swarm_config::{Action, Controller, Scenario, SpreadTask};

/// The actions of one tick, as they come in.
#[derive(Debug, Clone)]
struct Chosen {
    tick: u32,
    actions: Vec<Action>,
    /// Robots taken in.
    count: usize,
}

/// The world's side of control. Tick `t`'s step moves every robot after tick `t - 1`; with
/// actuation delay `d`, robots that act move by the actions they chose at tick `t - 1 - d`
/// (the default before any exists).
#[derive(Debug, Clone)]
pub struct Actuation {
    controller: Controller,
    targets: Vec<u16>,
    spread: Option<SpreadTask>,
    delay: u32,
    robots: usize,
    /// Robot actions by the tick they were chosen at, oldest first.
    chosen: VecDeque<Chosen>,
    applied: Vec<Action>,
}

impl Actuation {
    /// The actuation of `scenario` (open loop without control).
    pub fn new(scenario: &Scenario) -> Self {
        let control = scenario.model.control.as_ref();
        let robots = scenario.model.robots;
        Self {
            controller: control.map_or(Controller::None, |c| c.controller),
            targets: control.map(|c| c.targets.clone()).unwrap_or_default(),
            spread: control.and_then(|c| c.spread.clone()),
            delay: control.map_or(0, |c| c.actuation_delay),
            robots,
            chosen: VecDeque::new(),
            applied: vec![Action::Default; robots],
        }
    }

    /// Whether the world waits for the robots' actions.
    pub fn robots_act(&self) -> bool {
        self.controller.robots_act()
    }

    /// The tick whose robot actions step `tick` needs, if it needs any.
    pub fn needs(&self, tick: u32) -> Option<u32> {
        if !self.robots_act() {
            return None;
        }
        tick.checked_sub(1 + self.delay).filter(|k| *k >= 1)
    }

    /// Takes in robot `robot`'s action chosen at `tick` ([`Action::Default`] for a tick it
    /// did not answer).
    pub fn take_in(&mut self, tick: u32, robot: usize, action: Action) {
        let index = match self.chosen.iter().position(|c| c.tick == tick) {
            Some(i) => i,
            None => {
                self.chosen.push_back(Chosen {
                    tick,
                    actions: vec![Action::Default; self.robots],
                    count: 0,
                });
                self.chosen.len() - 1
            }
        };
        let chosen = &mut self.chosen[index];
        if let Some(slot) = chosen.actions.get_mut(robot) {
            *slot = action;
            chosen.count += 1;
        }
    }

    /// Whether step `tick` has what it needs: no robot actions, or every robot's of the
    /// tick it needs.
    pub fn ready_for(&self, tick: u32) -> bool {
        self.needs(tick).is_none_or(|k| {
            self.chosen
                .iter()
                .any(|c| c.tick == k && c.count >= self.robots)
        })
    }

    /// The actions of step `tick`'s move, one per robot (empty: the scenario's own law),
    /// given every robot's true cell before the move. Forgets robot actions no later step
    /// needs.
    pub fn actions_for(&mut self, tick: u32, cells: &[u16]) -> &[Action] {
        match (self.controller, &self.spread) {
            (Controller::None | Controller::Blind, _) => &[],
            (Controller::Oracle, Some(task)) => {
                for (robot, (a, cell)) in self.applied.iter_mut().zip(cells).enumerate() {
                    let moves = task.move_probability[usize::from(*cell)];
                    // The coin of the tick a robot would have decided at (`tick - 1`).
                    *a = if SpreadTask::moves(moves, robot, tick.saturating_sub(1)) {
                        Action::Move
                    } else {
                        Action::Stay
                    };
                }
                &self.applied
            }
            (Controller::Oracle, None) => {
                for ((a, cell), target) in self.applied.iter_mut().zip(cells).zip(&self.targets) {
                    *a = if cell == target {
                        Action::Stay
                    } else {
                        Action::Move
                    };
                }
                &self.applied
            }
            (Controller::Home | Controller::Spread, _) => {
                let Some(k) = self.needs(tick) else {
                    return &[];
                };
                while self.chosen.front().is_some_and(|c| c.tick < k) {
                    self.chosen.pop_front();
                }
                match self.chosen.front() {
                    Some(c) if c.tick == k => &c.actions,
                    _ => &[],
                }
            }
        }
    }
}

/// A reference of a controlled run, by the world alone on the run's seed: the world of
/// `scenario` under `oracle` or `blind` control, every tick's true cells handed to
/// `tick_cells(tick, cells)`. No robot is involved: a reference needs only the truth.
pub fn reference_run(
    scenario: &Scenario,
    seed: u64,
    controller: Controller,
    mut tick_cells: impl FnMut(u32, &[u16]),
) {
    let mut scenario = scenario.clone();
    let Some(control) = scenario.model.control.as_mut() else {
        return;
    };
    control.controller = controller;
    control.controlled = None;
    let mut world = crate::World::new(&scenario, seed);
    let mut actuation = Actuation::new(&scenario);
    let mut cells = vec![0u16; scenario.model.robots];
    for tick in 1..=scenario.ticks {
        let t = world.step_acting(actuation.actions_for(tick, &cells));
        cells.copy_from_slice(t.cells);
        tick_cells(tick, &cells);
    }
}

/// Per tick, the robots at their target in [`reference_run`].
pub fn reference_at_target(scenario: &Scenario, seed: u64, controller: Controller) -> Vec<u32> {
    let targets = scenario
        .model
        .control
        .as_ref()
        .map(|c| c.targets.clone())
        .unwrap_or_default();
    let mut counts = Vec::new();
    reference_run(scenario, seed, controller, |_, cells| {
        counts.push(at_target(cells, &targets));
    });
    counts
}

/// Robots whose cell is their target.
pub fn at_target(cells: &[u16], targets: &[u16]) -> u32 {
    cells.iter().zip(targets).filter(|(c, t)| c == t).count() as u32
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarm_config::Overrides;

    fn ring10_home(controller: Controller) -> Scenario {
        Scenario::load(
            "ring10-home",
            Overrides {
                controller: Some(controller),
                ..Overrides::default()
            },
        )
        .unwrap()
    }

    #[test]
    fn blind_is_the_open_loop_world_on_the_same_seed() {
        let open = Scenario::load("ring10", Overrides::default()).unwrap();
        let mut world = crate::World::new(&open, 4);
        let targets: Vec<u16> = (0..45).map(|i| (i % 10) as u16).collect();
        let expected: Vec<u32> = (0..300)
            .map(|_| at_target(world.step().cells, &targets))
            .collect();
        assert_eq!(
            reference_at_target(&ring10_home(Controller::Blind), 4, Controller::Blind),
            expected
        );
    }

    #[test]
    fn under_the_oracle_a_robot_that_reached_its_target_never_leaves_it() {
        let scenario = ring10_home(Controller::Oracle);
        let counts = reference_at_target(&scenario, 2, Controller::Oracle);
        assert!(counts.windows(2).all(|w| w[1] >= w[0]), "{counts:?}");
        assert_eq!(*counts.last().unwrap(), 45, "all home after 300 ticks");
    }

    #[test]
    fn robot_actions_apply_after_the_actuation_delay() {
        let scenario = ring10_home(Controller::Home);
        let mut a = Actuation::new(&scenario);
        assert_eq!(a.needs(2), None, "d = 1: steps 1 and 2 move by default");
        assert_eq!(a.needs(3), Some(1));
        assert!(a.ready_for(2) && !a.ready_for(3));
        a.take_in(1, 7, Action::Stay);
        assert!(!a.ready_for(3), "one robot of 45");
        for r in (0..45).filter(|r| *r != 7) {
            a.take_in(1, r, Action::Default);
        }
        assert!(a.ready_for(3));
        let actions = a.actions_for(3, &[0; 45]).to_vec();
        assert_eq!(actions[7], Action::Stay);
        assert_eq!(actions[6], Action::Default);
        assert!(a.actions_for(4, &[0; 45]).is_empty(), "tick 2 never came");
    }
}
