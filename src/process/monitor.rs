//! The monitor process: gathers every robot's estimates and the world's truth, tells the
//! world how far the swarm has got, and writes the trace and the report.

use std::fs::File;
use std::io::BufWriter;
use std::process::ExitCode;
use std::time::Instant;

use swarm_monitor::{Aggregator, EstimateRecord, RunInfo, TruthRecord};
use swarm_transport::MonitorPorts;
use swarm_wire::control::Status;
use swarm_wire::{HELLO_TICK, Progress};

use super::{POLL, emit, load};
use crate::cli::ProcessArgs;
use crate::exit::{self, fail};
use crate::output;
use crate::signals::{StopFlag, monotonic_ns};

/// `swarm monitor --spec FILE`.
pub fn main(args: ProcessArgs) -> ExitCode {
    let stop = StopFlag::install();
    let spec = match load(&args) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let Some(out) = spec.out.clone() else {
        return exit::bad_input("the run spec names no output directory for the monitor");
    };
    let scenario = &spec.scenario;
    let ticks = spec.ticks();
    let ports = match MonitorPorts::create(&spec.run, spec.limits()) {
        Ok(p) => p,
        Err(e) => return fail("monitor", e),
    };
    let trace = if !spec.trace {
        None
    } else {
        match File::create(out.join(output::TRACE)) {
            Ok(f) => Some(BufWriter::new(f)),
            Err(e) => return fail("monitor", format!("creating trace: {e}")),
        }
    };
    let mut agg = match Aggregator::new(&scenario.model, ticks, scenario.estimator.lag(), trace) {
        Ok(a) => a,
        Err(e) => return fail("monitor", e),
    };
    emit(&Status::Ready);

    let result = run(&ports, &mut agg, spec.robots(), &stop);
    let wall_s = result.as_ref().map(|(_, t)| *t).unwrap_or(0.0);
    let info = RunInfo {
        run: Some(spec.run.clone()),
        scenario: scenario.name.clone(),
        seed: spec.seed,
        mode: "multi-process".into(),
        window: spec.window,
        wall_s,
        estimator: scenario.estimator,
        sensor: scenario.sensor,
    };
    let interrupted = !matches!(result, Ok((true, _)));
    if interrupted {
        let _ = agg.flush(agg.completed_tick());
    }
    let mut report = agg.report(&info, &scenario.model, ticks);
    report.complete &= !interrupted;
    if let Err(e) = agg.finish(&out, &report) {
        return fail("monitor", e);
    }
    match result {
        Ok((true, _)) => {
            emit(&Status::Done);
            ExitCode::SUCCESS
        }
        Ok((false, _)) => ExitCode::from(exit::INTERRUPTED),
        Err(e) => fail("monitor", e),
    }
}

/// Returns whether the run completed and the wall time from "go" to the last tick.
fn run(
    ports: &MonitorPorts,
    agg: &mut Aggregator<BufWriter<File>>,
    robots: u32,
    stop: &StopFlag,
) -> Result<(bool, f64), swarm_transport::Error> {
    let mut connected = 0u32;
    let mut early = 0usize;
    while connected < robots {
        if stop.is_set() {
            return Ok((false, 0.0));
        }
        ports.wait(POLL)?;
        ports.drain_batches(|header, batch| {
            if header.tick == HELLO_TICK {
                connected += batch.len() as u32;
                for m in batch.iter().filter(|m| !m.is_missing()) {
                    agg.add_robot_process(m.pid);
                }
            } else {
                early += batch.len();
            }
        })?;
    }
    if early > 0 {
        return Err(format!("{early} estimates arrived before the run started").into());
    }
    emit(&Status::Connected { robots });
    let start = Instant::now();
    ports.publish_progress(Progress {
        completed_tick: 0,
        connected: robots,
    })?;

    let mut reported = 0;
    let mut io_error = None;
    while !agg.is_complete() {
        if stop.is_set() {
            return Ok((false, start.elapsed().as_secs_f64()));
        }
        ports.wait(POLL)?;
        ports.drain_truth(|header, truth| {
            let records = truth
                .iter()
                .map(|t| TruthRecord {
                    cell: t.cell,
                    collided: t.collided != 0,
                })
                .collect();
            if let Err(e) = agg.add_truth(header.tick, records) {
                io_error = Some(e);
            }
        })?;
        let now = monotonic_ns();
        ports.drain_batches(|header, batch| {
            agg.add_observations_sent(u64::from(header.delivered));
            for m in batch {
                if m.is_missing() {
                    if let Err(e) = agg.add_missing(m.robot, m.tick) {
                        io_error = Some(e);
                    }
                    continue;
                }
                let record = EstimateRecord {
                    robot: m.robot,
                    tick: m.tick,
                    about: m.about,
                    cell: m.estimate,
                    entropy: m.entropy,
                    pid: m.pid,
                    gap: m.gap,
                    latency_ns: now.saturating_sub(m.observation_published_ns),
                    posterior: m.posterior,
                };
                if let Err(e) = agg.add_estimate(record) {
                    io_error = Some(e);
                }
            }
        })?;
        if let Some(e) = io_error.take() {
            return Err(format!("writing trace: {e}").into());
        }
        let completed = agg.completed_tick();
        if completed > reported {
            ports.publish_progress(Progress {
                completed_tick: completed,
                connected: robots,
            })?;
            emit(&Status::Progress { tick: completed });
            reported = completed;
        }
    }
    Ok((true, start.elapsed().as_secs_f64()))
}
