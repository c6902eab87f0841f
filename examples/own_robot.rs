//! A robot of your own, with an estimator of its own: it ignores motion and weighs each
//! cell by how likely the collisions among its last `WINDOW` bits are there (binomial in
//! the cell's collision probability) times the cell's mean share of the swarm.
//! `swarm run --robot-cmd '0..9=target/release/examples/own_robot'` runs it as robots 0-9.

use std::collections::VecDeque;
use swarm_robot::{Action, EmissionModel, Estimate, Estimator, argmax_lowest, entropy};

const WINDOW: usize = 30;
struct RecentCollisions {
    phi: Vec<f64>,
    prior: Vec<f64>,
    bits: VecDeque<bool>,
    posterior: Vec<f64>,
    last_tick: u32,
}

impl Estimator for RecentCollisions {
    fn observe(&mut self, tick: u32, collided: bool) -> Option<Estimate> {
        let gap = tick.checked_sub(self.last_tick + 1)?;
        self.last_tick = tick;
        self.bits.push_back(collided);
        if self.bits.len() > WINDOW {
            self.bits.pop_front();
        }
        let hits = self.bits.iter().filter(|b| **b).count() as f64;
        let misses = self.bits.len() as f64 - hits;
        for ((p, phi), prior) in self.posterior.iter_mut().zip(&self.phi).zip(&self.prior) {
            *p = prior * phi.powf(hits) * (1.0 - phi).powf(misses);
        }
        let total: f64 = self.posterior.iter().sum();
        self.posterior.iter_mut().for_each(|p| *p /= total);
        let (cell, entropy) = (argmax_lowest(&self.posterior), entropy(&self.posterior));
        Some(Estimate {
            tick,
            about: tick,
            cell,
            entropy,
            gap,
            action: Action::Default,
        })
    }

    fn posterior(&self) -> &[f64] {
        &self.posterior
    }
}

fn main() -> std::process::ExitCode {
    swarm_robot::process::main(|model, first_tick| {
        let emission = EmissionModel::new(model);
        RecentCollisions {
            phi: emission.collision_probability().iter().copied().collect(),
            prior: emission.occupancy().iter().copied().collect(),
            bits: VecDeque::new(),
            posterior: vec![0.0; model.cells()],
            last_tick: first_tick - 1,
        }
    })
}
