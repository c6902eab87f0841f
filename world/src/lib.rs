//! The true world: where every robot really is, how it moves and when it collides.
//! Knows nothing of processes or IPC: it steps and returns bits.

pub mod calibrate;
pub mod collide;
pub mod contact;
pub mod markov;
pub mod walk;

pub use markov::{MarkovWorld, TickTruth};
pub use walk::WalkWorld;

use swarm_config::{Motion, Scenario};

/// The world of a scenario, whichever its motion mode.
#[derive(Debug, Clone)]
pub enum World {
    Markov(Box<MarkovWorld>),
    Walk(Box<WalkWorld>),
}

impl World {
    /// The seeded world of `scenario`: the same seed gives the same cells and bits.
    pub fn new(scenario: &Scenario, seed: u64) -> Self {
        match scenario.motion {
            Motion::Markov => World::Markov(Box::new(MarkovWorld::new(scenario, seed))),
            Motion::Walk(_) => World::Walk(Box::new(WalkWorld::new(scenario, seed))),
        }
    }

    /// Advances one tick and returns its truth.
    pub fn step(&mut self) -> TickTruth<'_> {
        match self {
            World::Markov(w) => w.step(),
            World::Walk(w) => w.step(),
        }
    }
}
