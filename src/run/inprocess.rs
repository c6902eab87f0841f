//! `swarm run --in-process`: the same world, filters and monitor as the multi-process run,
//! in one process and one loop, without IPC. Produces the same trace for the same seed.

use std::io::Write;
use std::time::Instant;

use anyhow::Context as _;
use swarm_config::Scenario;
use swarm_monitor::stats::TraceOut;
use swarm_monitor::{Aggregator, EstimateRecord, Report, RunInfo, TruthRecord};
use swarm_robot::SwarmFilters;
use swarm_world::World;
use swarm_world::control::Actuation;

use crate::error::{Error, Result};
use crate::output;
use crate::run::plan::Plan;
use crate::signals::{StopFlag, monotonic_ns};

/// `swarm run --in-process`: the planned run in this process; prints the summary unless
/// `quiet`. Ctrl-C (SIGINT, SIGTERM, SIGHUP) ends it after the tick at hand, with a partial
/// report as a multi-process run leaves.
pub fn run(plan: &Plan, quiet: bool) -> Result<()> {
    let stop = StopFlag::install();
    run_inner(plan, plan.spec.trace, &stop)?;
    if let Some(sig) = stop.signal() {
        return Err(Error::Interrupted(sig));
    }
    output::print_summary(&plan.out, quiet);
    Ok(())
}

fn run_inner(plan: &Plan, keep_trace: bool, stop: &StopFlag) -> anyhow::Result<()> {
    // What ran, as for a multi-process run: `swarm view` reads the scenario from it.
    let spec_path = plan.out.join(swarm_wire::spec::SPEC_FILE);
    output::write_atomic(&spec_path, plan.spec.to_json().as_bytes())
        .with_context(|| format!("writing {}", spec_path.display()))?;
    let trace = keep_trace
        .then(|| TraceOut::create(plan.spec.trace_format, &plan.out))
        .transpose()
        .map_err(anyhow::Error::msg)?;
    let (mut report, agg) = simulate_into(&plan.spec.scenario, plan.spec.seed, trace, &|| {
        stop.is_set()
    })
    .context("writing the trace")?;
    if let (Some(sig), Some(failure)) = (stop.signal(), report.failure.as_mut()) {
        *failure = format!("{failure}: interrupted by signal {sig}");
    }
    agg.finish(&plan.out, &report).map_err(anyhow::Error::msg)
}

/// Runs `scenario` with `seed` in this process to the end, or until `stop` says so after a
/// tick (then the report is partial: `complete` false, the failure named), and returns
/// its report and the aggregator (whose trace, if any, went to `trace`).
pub fn simulate<W: Write + Send>(
    scenario: &Scenario,
    seed: u64,
    trace: Option<W>,
    stop: &dyn Fn() -> bool,
) -> std::io::Result<(Report, Aggregator<W>)> {
    let trace = trace
        .map(|w| TraceOut::new(swarm_config::TraceFormat::Csv, w))
        .transpose()?;
    simulate_into(scenario, seed, trace, stop)
}

/// [`simulate`] with the trace written by `trace` (in its format).
pub fn simulate_into<W: Write + Send>(
    scenario: &Scenario,
    seed: u64,
    trace: Option<TraceOut<W>>,
    stop: &dyn Fn() -> bool,
) -> std::io::Result<(Report, Aggregator<W>)> {
    let model = &scenario.model;
    let mut agg = Aggregator::with_trace(model, scenario.ticks, scenario.estimator.lag(), trace);
    let mut world = World::new(scenario, seed);
    let mut filters = SwarmFilters::new(model, scenario.estimator);
    let mut bits = Vec::with_capacity(model.robots);
    let mut estimates: Vec<swarm_robot::Estimate> = Vec::with_capacity(model.robots);
    let mut actuation = Actuation::new(scenario);
    let mut cells = vec![0u16; model.robots];

    let start = Instant::now();
    let mut stopped_after = None;
    for tick in 1..=scenario.ticks {
        if stop() {
            stopped_after = Some(tick - 1);
            break;
        }
        let state = world.step_acting(actuation.actions_for(tick, &cells));
        cells.copy_from_slice(state.cells);
        let tick = state.tick;
        let published = monotonic_ns();
        let truth = state
            .cells
            .iter()
            .zip(state.collided)
            .map(|(&cell, &collided)| TruthRecord { cell, collided })
            .collect();
        bits.clear();
        bits.extend_from_slice(state.collided);
        estimates.clear();
        filters.observe(tick, &bits, |_, estimate, _| estimates.push(estimate));
        let latency_ns = monotonic_ns() - published;
        agg.add_truth(tick, truth)?;
        agg.add_observations_sent(model.robots as u64);
        for (robot, estimate) in estimates.iter().enumerate() {
            if actuation.robots_act() {
                actuation.take_in(tick, robot, estimate.action);
            }
            let posterior = filters.posterior(robot);
            agg.add_estimate(EstimateRecord::in_process(
                robot, estimate, posterior, latency_ns,
            ))?;
        }
    }
    let info = RunInfo::in_process(scenario, seed, start.elapsed().as_secs_f64());
    if stopped_after.is_some() {
        agg.flush(agg.completed_tick())?;
    }
    let mut report = agg.report(&info, model, scenario.ticks);
    report.robot_processes = 0;
    if let Some(tick) = stopped_after {
        report.complete = false;
        report.failure = Some(format!("stopped after tick {tick} of {}", scenario.ticks));
    }
    if let Some(control) = report.control.as_mut() {
        control.references = crate::run::references::of(scenario, seed);
        control.predicted_distance = crate::run::references::predicted_distance(scenario);
    }
    Ok((report, agg))
}
