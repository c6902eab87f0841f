//! The references a controlled run is measured against, decided by the world alone on the
//! run's seed: `blind` (every robot always moves, the open-loop chain) and `oracle` (a
//! robot stays iff its true cell is its target).

use swarm_config::{Controller, Scenario};
use swarm_monitor::control::{HomeStats, HomeTally, PredictedDistance};
use swarm_world::control::reference_run;

/// `blind` and `oracle` on `seed`, for a scenario with control (empty without).
pub fn of(scenario: &Scenario, seed: u64) -> Vec<HomeStats> {
    let Some(control) = scenario.model.control.as_ref() else {
        return Vec::new();
    };
    [Controller::Blind, Controller::Oracle]
        .into_iter()
        .map(|reference| {
            let mut tally = HomeTally::of(control);
            reference_run(scenario, seed, reference, |tick, cells| {
                tally.add_tick(tick, cells.iter().copied());
            });
            tally.stats(reference)
        })
        .collect()
}

/// The mean field's prediction of the spread task's distance (`None` without that task).
pub fn predicted_distance(scenario: &Scenario) -> Option<PredictedDistance> {
    swarm_robot::mean_field::predicted_distance(&scenario.model, scenario.ticks).map(
        |(mean_field, sampled)| PredictedDistance {
            mean_field,
            sampled,
        },
    )
}
