//! The world process: steps the true world and sends each shard the bits of its robots
//! (which the shard hands to each robot alone), paced by the monitor's progress so that no
//! robot is ever more than `window` ticks behind.

use std::process::ExitCode;

use swarm_config::wire::{RobotTruth, ShardBitsHeader, TruthHeader};
use swarm_transport::{Limits, WorldPorts};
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
    match run(&ports, &mut world, &args, limits, &stop) {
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
    limits: Limits,
    stop: &StopFlag,
) -> Result<bool, swarm_transport::Error> {
    let robots = args.robots;
    let window = args.window;
    // `None` until the monitor says every robot is connected.
    let mut completed: Option<u32> = None;
    let mut truth = vec![RobotTruth::default(); robots as usize];
    let mut bits = vec![0u8; robots as usize];
    let mut unwoken = false;
    let mut refilling = false;

    for tick in 1..=args.ticks {
        loop {
            if let Some(p) = ports.latest_progress()?
                && p.connected == robots
            {
                completed = Some(completed.unwrap_or(0).max(p.completed_tick));
            }
            // Refill the window only once it has drained: every robot then gets a whole
            // batch of `window` ticks per wake-up instead of one tick per progress step.
            let ready = match completed {
                Some(done) if refilling => done + 1 >= tick,
                Some(done) => tick <= done + window,
                None => false,
            };
            if ready {
                refilling = false;
                break;
            }
            refilling = true;
            // About to block: first wake the robots for what they have been sent.
            if unwoken {
                wake_all(ports, limits)?;
                unwoken = false;
            }
            if stop.is_set() {
                return Ok(false);
            }
            ports.wait(super::POLL)?;
        }

        let state = world.step();
        let published_ns = monotonic_ns();
        for (b, c) in bits.iter_mut().zip(state.collided) {
            *b = u8::from(*c);
        }
        for shard in 0..limits.shards() {
            let range = limits.shard_robots(shard);
            let header = ShardBitsHeader {
                tick,
                first_robot: range.start,
                published_ns,
            };
            let slice = &bits[range.start as usize..range.end as usize];
            if !ports.send_bits(shard, header, slice)? {
                return Err(
                    format!("tick {tick}: the bits reached no process of shard {shard}").into(),
                );
            }
        }
        for (i, t) in truth.iter_mut().enumerate() {
            *t = RobotTruth {
                cell: state.cells[i],
                collided: bits[i],
                _reserved: 0,
            };
        }
        unwoken = true;
        ports.publish_truth(
            TruthHeader {
                tick,
                _reserved: 0,
                published_ns,
            },
            &truth,
        )?;
    }
    if unwoken {
        wake_all(ports, limits)?;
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

fn wake_all(ports: &WorldPorts, limits: Limits) -> Result<(), swarm_transport::Error> {
    for shard in 0..limits.shards() {
        ports.wake_shard(shard)?;
    }
    Ok(())
}
