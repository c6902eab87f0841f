//! What a robot runs: anything that turns its own collision bits, tick by tick, into a
//! belief over the cells. The built-in estimators implement it through [`Localizer`];
//! a robot of your own implements it and hands it to `swarm_robot::process::run`
//! (feature `process`).

use crate::localizer::{Estimate, Localizer};

/// A robot's estimator: bits in, an estimate and a posterior out.
pub trait Estimator {
    /// Takes in the bit of tick `tick` (`collided`: the sensor read a contact). Ticks come
    /// in increasing order; a tick skipped was never delivered and is to be predicted
    /// through. Returns the estimate after it, or `None` for a tick already seen.
    fn observe(&mut self, tick: u32, collided: bool) -> Option<Estimate>;

    /// The posterior behind the last estimate, one probability per cell, summing to 1.
    fn posterior(&self) -> &[f64];
}

impl Estimator for Localizer {
    fn observe(&mut self, tick: u32, collided: bool) -> Option<Estimate> {
        Localizer::observe(self, tick, collided)
    }

    fn posterior(&self) -> &[f64] {
        Localizer::posterior(self).as_slice()
    }
}
