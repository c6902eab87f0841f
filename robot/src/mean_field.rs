//! The occupancy of a swarm whose robots act, as every robot can compute it from the shared
//! model alone.
//!
//! Once robots stay where they believe their target is, the swarm no longer spreads as
//! `mu(k) = P^(k-1) mu_bar`: cells that are many robots' targets fill up. The paper's
//! emission, `phi_j(k) = 1 - exp(-mu_j(k) N A / |D_j|)`, then assumes the wrong density.
//! The controlled occupancy replaces `mu(k)` by the mean field of a swarm running the
//! same controller: a population of simulated robots, each with its target, its own
//! forward filter and the same stay rule and actuation delay, whose bits are drawn from the
//! emission model at the population's own occupancy of that tick,
//!
//! `mu(k) = (1/S) #{simulated robots in cell j at tick k}`,
//! `Prob(bit = 1 | cell j) = phi_j(k)` computed from that `mu(k)`,
//!
//! and whose filters use the very same `phi(k)`, so the occupancy and the emission agree
//! with each other (a self-consistent mean field, in one pass). Tick 1 is `mu_bar` exactly.
//! It needs no message and no truth: only `P`, `mu_bar`, the areas, `N`, `r`, the targets
//! and the controller, and a seed of its own that no run's seed enters, so it is the same
//! for every run of a scenario.

use std::sync::Arc;

use nalgebra::DVector;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use swarm_config::control::MAX_OCCUPANCY_TICKS;
use swarm_config::{Action, ControlledOccupancy, Model};

use crate::control::{PendingActions, RobotController};
use crate::filter::{SparseTransition, forward_update, predict};

/// Fewest robots simulated: the swarm is repeated until there are at least this many, so
/// the mean is smooth (a cell's fraction then has a standard error below 0.005).
pub const SIMULATED_ROBOTS: usize = 10_000;

/// The seed of the simulation: a constant, so that no run's seed (and nothing of any run's
/// truth) enters the robots' model.
const SEED: u64 = 0x6d65_616e_6669_656c; // "meanfiel"

/// The controlled occupancy of `model` (which must have a `home` control) over `ticks`
/// ticks (at most [`MAX_OCCUPANCY_TICKS`] are simulated; later ticks use the mean of the
/// last tenth).
///
/// # Panics
/// If `model` has no control.
pub fn controlled_occupancy(model: &Model, ticks: u32) -> ControlledOccupancy {
    let control = model.control.as_ref().expect("a model with control");
    let plain = model.clone().with_control(None);
    let n = model.robots;
    let m = model.cells();
    let copies = SIMULATED_ROBOTS.div_ceil(n).max(1);
    let s = n * copies;
    let mut rng = ChaCha8Rng::seed_from_u64(SEED);
    let transition = SparseTransition::new(model.transition_matrix());
    let columns: Vec<Vec<(usize, f64)>> = (0..m)
        .map(|j| {
            transition
                .entries()
                .iter()
                .filter(|e| e.1 == j)
                .map(|&(i, _, p)| (i, p))
                .collect()
        })
        .collect();
    // A simulated robot's coin is its own (index r), so no run's robot shares it.
    let mut controllers: Vec<RobotController> = (0..s)
        .map(|r| RobotController::of(control, r % n, n + r))
        .collect();
    let mut cells: Vec<usize> = (0..s).map(|_| draw(&mut rng, &model.initial)).collect();
    let mut predictions: Vec<f64> = model.initial.repeat(s);
    let mut posteriors = predictions.clone();
    let mut pending = vec![PendingActions::new(control.actuation_delay); s];
    let mut given = [DVector::zeros(m), DVector::zeros(m)];

    let simulated = ticks.clamp(1, MAX_OCCUPANCY_TICKS);
    let mut occupancy = Vec::with_capacity(simulated as usize);
    let mut collision = Vec::with_capacity(simulated as usize);
    for tick in 1..=simulated {
        let mu = if tick == 1 {
            model.initial_vector()
        } else {
            let mut counts = DVector::zeros(m);
            cells.iter().for_each(|&c| counts[c] += 1.0);
            counts / s as f64
        };
        let phi = plain.collision_probability(&mu);
        given[1].copy_from(&phi);
        given[0].copy_from(&phi.map(|p| 1.0 - p));
        for r in 0..s {
            let bit = rng.random::<f64>() < phi[cells[r]];
            let (post, pred) = (
                &mut posteriors[r * m..(r + 1) * m],
                &mut predictions[r * m..(r + 1) * m],
            );
            forward_update(pred, post, given[usize::from(bit)].as_slice());
            pending[r].record(tick, controllers[r].decide(tick, post));
            let action = pending[r].applying_after(tick);
            predict(&transition, post, pred, action.stays());
            if action != Action::Stay {
                cells[r] = draw_column(&mut rng, &columns[cells[r]]);
            }
        }
        occupancy.push(mu.as_slice().to_vec());
        collision.push(phi.as_slice().to_vec());
    }
    let tenth = (occupancy.len() / 10).max(1);
    let mut tail = DVector::zeros(m);
    for o in &occupancy[occupancy.len() - tenth..] {
        tail += DVector::from_column_slice(o);
    }
    tail /= tenth as f64;
    ControlledOccupancy {
        tail_collision: plain.collision_probability(&tail).as_slice().to_vec(),
        tail_occupancy: tail.as_slice().to_vec(),
        occupancy,
        collision,
        simulated_robots: s,
    }
}

/// `model` with its controlled occupancy computed, when its robots act and assume one;
/// otherwise `model` unchanged.
pub fn with_controlled_occupancy(mut model: Model, ticks: u32) -> Model {
    let wanted = model.control.as_ref().is_some_and(|c| {
        c.controller.robots_act()
            && c.occupancy == swarm_config::Occupancy::Controlled
            && c.controlled.is_none()
    });
    if wanted {
        let occupancy = Arc::new(controlled_occupancy(&model, ticks));
        if let Some(c) = model.control.as_mut() {
            c.controlled = Some(occupancy);
        }
    }
    model
}

/// Draws per tick in [`predicted_distance`]'s sampled figure.
const SAMPLED_SWARMS: usize = 200;

/// The spread task's distance over the second half as the mean field predicts it:
/// `(mean_field, sampled)`, the distance of the controlled occupancy `mu(k)` itself, and the
/// expected distance of `N` robots drawn independently from `mu(k)` (the fluctuation a
/// swarm of the run's size shows around that mean), both averaged over ticks
/// `ticks / 2 + 1..=ticks`. `None` without a spread task. From the model alone, with a
/// seed of its own, like the controlled occupancy (a spread run whose robots assume it
/// already carries it; any other run with the task, blind or oracle, simulates it here).
pub fn predicted_distance(model: &Model, ticks: u32) -> Option<(f64, f64)> {
    let control = model.control.as_ref()?;
    let task = control.spread.as_ref()?;
    let carried = control
        .controlled
        .as_ref()
        .filter(|_| control.controller == swarm_config::Controller::Spread);
    let occupancy = match carried {
        Some(occupancy) => Arc::clone(occupancy),
        None => {
            let mut acting = model.clone();
            if let Some(c) = acting.control.as_mut() {
                c.controller = swarm_config::Controller::Spread;
            }
            Arc::new(controlled_occupancy(&acting, ticks))
        }
    };
    let mut rng = ChaCha8Rng::seed_from_u64(SEED ^ 0x7370_7265_6164); // "spread"
    let (mut exact, mut sampled) = (0.0, 0.0);
    let second_half: Vec<u32> = (ticks / 2 + 1..=ticks).collect();
    let mut cells = vec![0u16; model.robots];
    for &tick in &second_half {
        let (mu, _) = occupancy.at(tick);
        exact += task.distance_of(mu.iter().copied());
        let mut total = 0.0;
        for _ in 0..SAMPLED_SWARMS {
            cells
                .iter_mut()
                .for_each(|c| *c = draw(&mut rng, mu) as u16);
            total += task.distance(&cells);
        }
        sampled += total / SAMPLED_SWARMS as f64;
    }
    let n = second_half.len().max(1) as f64;
    Some((exact / n, sampled / n))
}

/// A cell drawn from `weights` (summing to one).
fn draw(rng: &mut ChaCha8Rng, weights: &[f64]) -> usize {
    let u = rng.random::<f64>();
    let mut total = 0.0;
    for (j, w) in weights.iter().enumerate() {
        total += w;
        if u < total {
            return j;
        }
    }
    weights.len() - 1
}

/// A cell drawn from a column of `P` given as `(row, probability)`.
fn draw_column(rng: &mut ChaCha8Rng, column: &[(usize, f64)]) -> usize {
    let u = rng.random::<f64>();
    let mut total = 0.0;
    for &(i, p) in column {
        total += p;
        if u < total {
            return i;
        }
    }
    column.last().map_or(0, |&(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarm_config::{Overrides, Scenario};

    fn ring10_home() -> Model {
        Scenario::load("ring10-home", Overrides::default())
            .expect("ring10-home")
            .model
    }

    #[test]
    fn the_controlled_occupancy_is_a_distribution_that_starts_at_mu_bar_and_is_deterministic() {
        let model = ring10_home();
        let a = controlled_occupancy(&model, 60);
        assert_eq!(a, controlled_occupancy(&model, 60));
        assert_eq!(a.occupancy.len(), 60);
        assert_eq!(a.occupancy[0], model.initial);
        for mu in a.occupancy.iter().chain([&a.tail_occupancy]) {
            assert!((mu.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        }
        assert_eq!(a.at(61).0, a.tail_occupancy.as_slice());
    }

    #[test]
    fn robots_that_stay_at_their_targets_change_the_occupancy_the_emission_assumes() {
        // Once robots stay, the swarm is no longer the open-loop chain's mu_bar everywhere.
        let model = ring10_home();
        let c = controlled_occupancy(&model, 300);
        let moved: f64 = c
            .tail_occupancy
            .iter()
            .zip(&model.initial)
            .map(|(a, b)| (a - b).abs())
            .sum();
        assert!(
            moved > 0.05,
            "{:?} vs {:?}",
            c.tail_occupancy,
            model.initial
        );
        assert!(c.simulated_robots >= SIMULATED_ROBOTS);
    }
}
