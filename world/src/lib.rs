//! The true world: where every robot really is, how it moves and when it collides.
//! Knows nothing of processes or IPC: it steps and returns bits.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod calibrate;
pub mod collide;
pub mod contact;
pub mod control;
pub mod markov;
pub mod sensor;
pub mod walk;

pub use markov::{MarkovWorld, TickTruth};
pub use sensor::NoisySensor;
pub use walk::WalkWorld;

use swarm_config::{Action, Motion, Scenario};

/// The world of a scenario, whichever its motion mode, with its sensor.
#[derive(Debug, Clone)]
pub struct World {
    motion: Mover,
    /// `None` for a perfect sensor: the bits are the contacts.
    sensor: Option<NoisySensor>,
}

#[derive(Debug, Clone)]
enum Mover {
    Markov(Box<MarkovWorld>),
    Walk(Box<WalkWorld>),
}

impl World {
    /// The seeded world of `scenario`: the same seed gives the same cells and bits.
    pub fn new(scenario: &Scenario, seed: u64) -> Self {
        let motion = match scenario.motion {
            Motion::Markov => Mover::Markov(Box::new(MarkovWorld::new(scenario, seed))),
            Motion::Walk(_) => Mover::Walk(Box::new(WalkWorld::new(scenario, seed))),
        };
        let sensor = (!scenario.sensor.is_perfect())
            .then(|| NoisySensor::new(scenario.sensor, seed, scenario.model.robots));
        Self { motion, sensor }
    }

    /// Every robot's position (walk worlds; Markov robots are redrawn inside their cell
    /// every tick and have none worth showing).
    pub fn positions(&self) -> Option<&[[f64; 2]]> {
        match &self.motion {
            Mover::Markov(_) => None,
            Mover::Walk(w) => Some(w.positions()),
        }
    }

    /// Advances one tick and returns its truth; `collided` holds the bits the robots
    /// receive (the contacts read through the sensor).
    pub fn step(&mut self) -> TickTruth<'_> {
        self.step_acting(&[])
    }

    /// [`Self::step`] with the robots' actions for this tick's move (one per robot, or
    /// none at all for the scenario's own law; see [`MarkovWorld::step_acting`] and
    /// [`WalkWorld::step_acting`]).
    pub fn step_acting(&mut self, actions: &[Action]) -> TickTruth<'_> {
        let truth = match &mut self.motion {
            Mover::Markov(w) => w.step_acting(actions),
            Mover::Walk(w) => w.step_acting(actions),
        };
        match &mut self.sensor {
            None => truth,
            Some(sensor) => TickTruth {
                collided: sensor.read(truth.collided),
                ..truth
            },
        }
    }
}
