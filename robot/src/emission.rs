//! The mean-field emission model a robot computes from the shared model alone.

use nalgebra::DVector;
use swarm_config::Model;

/// The robot's emission model `Prob(gamma(k) = 1 | q(k) = j)`. Tracks the swarm's expected
/// occupancy `mu(k) = P^(k-1) mu_bar` and gives the mean-field
/// `phi_j(k) = 1 - exp(-mu_j(k) N A / |D_j|)`, or the calibrated per-cell rate when the
/// scenario's model is calibrated. When robots act and the model carries a controlled
/// occupancy, `mu(k)` and `phi(k)` are read from it instead (see [`crate::mean_field`]).
#[derive(Debug, Clone)]
pub struct EmissionModel {
    model: Model,
    occupancy: DVector<f64>,
    scratch: DVector<f64>,
    /// Tick whose occupancy `occupancy` holds.
    tick: u32,
    collision: DVector<f64>,
    /// `P mu == mu` exactly, in floating point: every later tick has the same occupancy
    /// and collision probability, so neither is computed again (results stay bit for bit
    /// those of computing them).
    fixed_point: bool,
    /// The controlled occupancy the robots assume, if any.
    controlled: Option<std::sync::Arc<swarm_config::ControlledOccupancy>>,
}

impl EmissionModel {
    /// The emission of `model` at tick 1.
    pub fn new(model: &Model) -> Self {
        let controlled = model
            .control
            .as_ref()
            .and_then(|c| {
                c.assumed_occupancy()
                    .is_some()
                    .then(|| c.controlled.clone())
            })
            .flatten();
        let occupancy = model.initial_vector();
        let mut emission = Self {
            collision: model.collision_probability(&occupancy),
            scratch: occupancy.clone(),
            occupancy,
            model: model.clone().with_control(None),
            tick: 1,
            fixed_point: false,
            controlled,
        };
        emission.read_controlled();
        emission
    }

    /// `mu(k)` and `phi(k)` of the current tick from the controlled occupancy.
    fn read_controlled(&mut self) {
        if let Some(c) = &self.controlled {
            let (occupancy, collision) = c.at(self.tick);
            self.occupancy.copy_from_slice(occupancy);
            self.collision.copy_from_slice(collision);
        }
    }

    /// Moves the occupancy forward to `tick` (never backward).
    pub fn advance_to(&mut self, tick: u32) {
        if self.controlled.is_some() {
            if tick > self.tick {
                self.tick = tick;
                self.read_controlled();
            }
            return;
        }
        let mut changed = false;
        while self.tick < tick && !self.fixed_point {
            self.model
                .transition_matrix()
                .mul_to(&self.occupancy, &mut self.scratch);
            self.fixed_point = self
                .scratch
                .iter()
                .zip(self.occupancy.iter())
                .all(|(a, b)| a.to_bits() == b.to_bits());
            changed |= !self.fixed_point;
            std::mem::swap(&mut self.occupancy, &mut self.scratch);
            self.tick += 1;
        }
        self.tick = self.tick.max(tick);
        if changed {
            self.collision = self.model.collision_probability(&self.occupancy);
        }
    }

    /// `mu(k)` at the current tick.
    pub fn occupancy(&self) -> &DVector<f64> {
        &self.occupancy
    }

    /// `phi(k)` at the current tick.
    pub fn collision_probability(&self) -> &DVector<f64> {
        &self.collision
    }

    /// `G_gamma(k)`: `phi(k)` for a collision, `1 - phi(k)` otherwise.
    pub fn likelihood(&self, collided: bool, out: &mut DVector<f64>) {
        if collided {
            out.copy_from(&self.collision);
        } else {
            out.iter_mut()
                .zip(self.collision.iter())
                .for_each(|(o, phi)| *o = 1.0 - phi);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_emission_model_stops_computing_at_the_fixed_point_and_gives_the_same_bits() {
        let scenario = swarm_config::Scenario::load("ring10", Default::default()).expect("ring10");
        let model = &scenario.model;
        let mut emission = EmissionModel::new(model);
        let mut occupancy = model.initial_vector();
        let mut reached = None;
        for tick in 2..=20_000u32 {
            occupancy = model.transition_matrix() * &occupancy;
            emission.advance_to(tick);
            let expected = model.collision_probability(&occupancy);
            let same = |a: &DVector<f64>, b: &DVector<f64>| {
                a.iter()
                    .zip(b.iter())
                    .all(|(x, y)| x.to_bits() == y.to_bits())
            };
            assert!(
                same(emission.occupancy(), &occupancy),
                "occupancy at tick {tick}"
            );
            assert!(
                same(emission.collision_probability(), &expected),
                "phi at tick {tick}"
            );
            if emission.fixed_point && reached.is_none() {
                reached = Some(tick);
            }
        }
        assert!(
            reached.is_some(),
            "ring10's occupancy never became a fixed point"
        );
    }
}
