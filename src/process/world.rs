//! The world process: steps the true world and sends each robot its own bit, paced by the
//! monitor's progress so that no robot is ever more than `window` ticks behind.

use std::process::ExitCode;

use swarm_config::wire::{Observation, RobotTruth, TruthHeader};
use swarm_transport::WorldPorts;
use swarm_world::World;

use super::{POLL, Status, fail, load};
use crate::cli::ProcessArgs;
use crate::signals::{StopFlag, monotonic_ns};

pub fn main(args: ProcessArgs) -> ExitCode {
    let stop = StopFlag::install();
    let (scenario, limits) = match load(&args) {
        Ok(v) => v,
        Err(code) => return code,
    };
    let ports = match WorldPorts::create(&args.run, limits) {
        Ok(p) => p,
        Err(e) => return fail("world", e),
    };
    Status::Ready.emit();
    let mut world = World::new(&scenario, args.seed);
    match run(&ports, &mut world, &args, &stop) {
        Ok(true) => {
            Status::Done.emit();
            ExitCode::SUCCESS
        }
        Ok(false) => ExitCode::from(crate::launcher::EXIT_INTERRUPTED),
        Err(e) => fail("world", e),
    }
}

/// Returns `Ok(false)` when stopped by a signal.
fn run(
    ports: &WorldPorts,
    world: &mut World,
    args: &ProcessArgs,
    stop: &StopFlag,
) -> Result<bool, swarm_transport::Error> {
    let robots = args.robots;
    let window = args.window;
    // `None` until the monitor says every robot is connected.
    let mut completed: Option<u32> = None;
    let mut truth = vec![RobotTruth::default(); robots as usize];
    let mut unwoken = false;

    for tick in 1..=args.ticks {
        loop {
            if let Some(p) = ports.latest_progress()?
                && p.connected == robots
            {
                completed = Some(completed.unwrap_or(0).max(p.completed_tick));
            }
            if completed.is_some_and(|done| tick <= done + window) {
                break;
            }
            // About to block: first wake the robots for what they have been sent.
            if unwoken {
                wake_all(ports, robots)?;
                unwoken = false;
            }
            if stop.is_set() {
                return Ok(false);
            }
            ports.wait(super::POLL)?;
        }

        let state = world.step();
        let published_ns = monotonic_ns();
        let mut delivered = 0;
        for robot in 0..robots {
            let i = robot as usize;
            let collided = state.collided[i];
            let reached = ports.send_observation(
                robot,
                Observation {
                    tick,
                    collided: u8::from(collided),
                    _reserved: [0; 3],
                    published_ns,
                },
            )?;
            delivered += u32::from(reached);
            truth[i] = RobotTruth {
                cell: state.cells[i],
                collided: u8::from(collided),
                delivered: u8::from(reached),
            };
        }
        if delivered < robots {
            tracing::warn!(
                "tick {tick}: the observation reached {delivered} of {robots} robots \
                 (the monitor counts the rest as lost)"
            );
        }
        unwoken = true;
        ports.publish_truth(
            TruthHeader {
                tick,
                delivered,
                published_ns,
            },
            &truth,
        )?;
    }
    if unwoken {
        wake_all(ports, robots)?;
    }
    // Stay until the monitor has everything, so the services stay up for the last reads.
    while completed.unwrap_or(0) < args.ticks {
        if stop.is_set() {
            return Ok(false);
        }
        if let Some(p) = ports.latest_progress()? {
            completed = Some(completed.unwrap_or(0).max(p.completed_tick));
        }
        ports.wait(POLL)?;
    }
    Ok(true)
}

fn wake_all(ports: &WorldPorts, robots: u32) -> Result<(), swarm_transport::Error> {
    for robot in 0..robots {
        ports.wake_robot(robot)?;
    }
    Ok(())
}
