//! A whole swarm in one process, from the libraries alone: the world moves the robots and
//! hands each its collision bit, every robot runs its own filter on its own bits, and the
//! monitor scores the estimates against the truth. No IPC anywhere.
//! `cargo run --release --example swarm_in_one_process [SCENARIO] [SEED]`

use swarm_config::{Overrides, Scenario};
use swarm_monitor::{Aggregator, EstimateRecord, RunInfo, TruthRecord};
use swarm_robot::SwarmFilters;
use swarm_world::World;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "ring10".into());
    let seed = args.next().map_or(Ok(1), |s| s.parse())?;
    let scenario = Scenario::load(&name, Overrides::default())?;
    let (model, ticks) = (&scenario.model, scenario.ticks);
    let mut world = World::new(&scenario, seed);
    let mut robots = SwarmFilters::new(model, scenario.estimator);
    let mut monitor = Aggregator::<Vec<u8>>::new(model, ticks, scenario.estimator.lag(), None)?;
    let mut estimates = Vec::new();
    for _ in 0..ticks {
        let truth = world.step();
        let (tick, bits) = (truth.tick, truth.collided.to_vec());
        let cells = truth.cells.iter().zip(&bits);
        let truth = cells.map(|(&cell, &collided)| TruthRecord { cell, collided });
        monitor.add_truth(tick, truth.collect())?;
        monitor.add_observations_sent(bits.len() as u64);
        robots.observe(tick, &bits, |robot, estimate, posterior| {
            estimates.push(EstimateRecord::in_process(robot, &estimate, posterior, 0));
        });
        for estimate in estimates.drain(..) {
            monitor.add_estimate(estimate)?;
        }
    }
    let report = monitor.report(&RunInfo::in_process(&scenario, seed, 0.0), model, ticks);
    let pct = |v: f64| format!("{:.1} %", 100.0 * v);
    println!(
        "{name}, seed {seed}: {} exact, {} within one cell (prediction alone {})",
        pct(report.accuracy.exact),
        pct(report.accuracy.within_one),
        pct(report.baselines.prediction_only_exact)
    );
    Ok(())
}
