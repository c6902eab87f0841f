//! The world process: steps the true world and sends each shard the bits of its robots
//! (which the shard hands to each robot alone), paced by the monitor's progress so that no
//! robot is ever more than `window` ticks behind.

use crate::error::BoxedContext as _;
use std::time::Duration;

use swarm_config::Action;
use swarm_transport::{Limits, WorldPorts};
use swarm_wire::control::{Ending, Status};
use swarm_wire::{HELLO_TICK, RobotPosition, RobotTruth, RunSpec, ShardBitsHeader, TruthHeader};
use swarm_world::World;
use swarm_world::control::Actuation;

use super::pacing::{Cadence, Hold, MonitorWatch, Window};
use super::{POLL, Watch, emit, load};
use crate::cli::ProcessArgs;
use crate::error::{Error, Result};
use crate::signals::{StopFlag, monotonic_ns};

/// `swarm world --spec FILE`.
pub fn main(args: ProcessArgs) -> Result<()> {
    let stop = StopFlag::install();
    let spec = load(&args)?;
    let ports =
        WorldPorts::create(&spec.run, spec.limits()).context("creating the world's services")?;
    emit(&Status::Ready);
    let mut world = World::new(&spec.scenario, spec.seed);
    match run(&ports, &mut world, &spec, &stop).context("stepping the world")? {
        Ending::Completed => {
            emit(&Status::Done);
            Ok(())
        }
        Ending::Interrupted => Err(Error::Stopped),
    }
}

/// Steps the world to the last tick, or until a stop signal.
fn run(
    ports: &WorldPorts,
    world: &mut World,
    spec: &RunSpec,
    stop: &StopFlag,
) -> Result<Ending, swarm_transport::Error> {
    let limits = spec.limits();
    let ticks = spec.ticks();
    let mut window = Window::new(limits.window, limits.robots);
    let mut unwoken = false;
    let mut clock = Watch::new(spec);
    let mut monitor = MonitorWatch::new(clock.now());
    let mut actuation = Actuation::new(&spec.scenario);
    let mut outbox = Outbox::new(ports, spec)?;
    let mut cadence = Cadence::new(spec.tick_rate);
    let mut hold = Hold::default();
    let mut rate_asked = 0;
    let mut hear = |window: &mut Window,
                    hold: &mut Hold,
                    cadence: &mut Cadence,
                    clock: &mut Watch|
     -> Result<(), swarm_transport::Error> {
        let progress = ports.latest_progress()?;
        let (now, deadline) = (clock.now(), clock.deadlines().role());
        if let Some(stall) = monitor.heard(progress.is_some(), window.completed(), now, deadline) {
            tracing::error!("world: the monitor has not answered in time; the run stops");
            emit(&stall);
        }
        if let Some(p) = progress {
            window.progress(p);
            hold.progress(&p);
            if p.tick_rate_millihertz != rate_asked {
                rate_asked = p.tick_rate_millihertz;
                cadence.set_rate(match rate_asked {
                    0 => spec.tick_rate,
                    millihertz => Some(f64::from(millihertz) / 1000.0),
                });
            }
        }
        Ok(())
    };

    for tick in 1..=ticks {
        loop {
            if actuation.robots_act() {
                take_actions(ports, &mut actuation)?;
            }
            hear(&mut window, &mut hold, &mut cadence, &mut clock)?;
            if window.admits(tick) && actuation.ready_for(tick) && !hold.holds() {
                window.sent();
                hold.sent();
                // Paced: the robots get what they were sent while the world waits its turn.
                if unwoken && cadence.wait_at(clock.now()) > Duration::ZERO {
                    wake_all(ports, limits)?;
                }
                if wait_turn(&mut cadence, &mut clock, stop) == Ending::Interrupted {
                    return Ok(Ending::Interrupted);
                }
                break;
            }
            window.held();
            // About to block: first wake the robots for what they have been sent.
            if unwoken {
                wake_all(ports, limits)?;
                unwoken = false;
            }
            if stop.is_set() {
                return Ok(Ending::Interrupted);
            }
            ports.wait(super::POLL)?;
        }
        let actions = actuation.actions_for(tick, &outbox.cells);
        if outbox.step(ports, spec, tick, world, actions, stop)? == Ending::Interrupted {
            return Ok(Ending::Interrupted);
        }
        unwoken = true;
    }
    if unwoken {
        wake_all(ports, limits)?;
    }
    // Stay until the monitor has everything, so the services stay up for the last reads.
    while window.completed() < ticks {
        if stop.is_set() {
            return Ok(Ending::Interrupted);
        }
        hear(&mut window, &mut hold, &mut cadence, &mut clock)?;
        ports.wait(POLL)?;
    }
    Ok(Ending::Completed)
}

/// Sleeps until `cadence` lets the next tick out (looking at `stop` every 50 ms), then
/// books the one after.
fn wait_turn(cadence: &mut Cadence, clock: &mut Watch, stop: &StopFlag) -> Ending {
    loop {
        let wait = cadence.wait_at(clock.now());
        if wait == Duration::ZERO {
            break;
        }
        if stop.is_set() {
            return Ending::Interrupted;
        }
        std::thread::sleep(wait.min(Duration::from_millis(50)));
    }
    cadence.went_out(clock.now());
    Ending::Completed
}

/// The robots' actions the monitor passed on since the last look, into `actuation`.
fn take_actions(
    ports: &WorldPorts,
    actuation: &mut Actuation,
) -> Result<(), swarm_transport::Error> {
    ports.drain_actions(|header, batch| {
        if header.tick == HELLO_TICK {
            return;
        }
        for m in batch {
            // A stand-in (lost, late, rejected) carries no action: the default.
            let action = if m.is_missing() {
                Action::Default
            } else {
                m.action().unwrap_or_default()
            };
            actuation.take_in(header.tick, m.robot as usize, action);
        }
    })?;
    Ok(())
}

/// What the world sends each tick, with its buffers kept from tick to tick.
struct Outbox {
    limits: Limits,
    /// Each robot's cell at the last tick (the actions' input).
    cells: Vec<u16>,
    bits: Vec<u8>,
    truth: Vec<RobotTruth>,
    positions_out: Option<swarm_transport::PositionsOut>,
    positions: Vec<RobotPosition>,
}

impl Outbox {
    fn new(ports: &WorldPorts, spec: &RunSpec) -> Result<Self, swarm_transport::Error> {
        let limits = spec.limits();
        let robots = limits.robots as usize;
        Ok(Self {
            limits,
            cells: vec![0; robots],
            bits: vec![0; robots],
            truth: vec![RobotTruth::default(); robots],
            positions_out: match spec.positions_every {
                0 => None,
                _ => Some(ports.positions_out(&spec.run, robots)?),
            },
            positions: Vec::new(),
        })
    }

    /// Steps the world to tick `tick` under the robots' `actions` and sends it: each shard
    /// its robots' bits, the monitor the truth, the view the positions when due.
    /// `Interrupted`: the run is being stopped.
    fn step(
        &mut self,
        ports: &WorldPorts,
        spec: &RunSpec,
        tick: u32,
        world: &mut World,
        actions: &[Action],
        stop: &StopFlag,
    ) -> Result<Ending, swarm_transport::Error> {
        let limits = self.limits;
        let state = world.step_acting(actions);
        self.cells.copy_from_slice(state.cells);
        let published_ns = monotonic_ns();
        for (b, c) in self.bits.iter_mut().zip(state.collided) {
            *b = u8::from(*c);
        }
        for shard in 0..limits.shards() {
            let range = limits.shard_robots(shard);
            let header = ShardBitsHeader {
                tick,
                first_robot: range.start,
                published_ns,
            };
            let slice = &self.bits[range.start as usize..range.end as usize];
            if !ports.send_bits(shard, header, slice)? {
                // A run being stopped ends its shards too, often before the world stops.
                if stop.is_set() {
                    return Ok(Ending::Interrupted);
                }
                return Err(
                    format!("tick {tick}: the bits reached no process of shard {shard}").into(),
                );
            }
        }
        for (i, t) in self.truth.iter_mut().enumerate() {
            *t = RobotTruth {
                cell: state.cells[i],
                collided: self.bits[i],
                _reserved: 0,
            };
        }
        if let Some(out) = &self.positions_out
            && tick.is_multiple_of(spec.positions_every)
            && let Some(p) = world.positions()
        {
            self.positions.clear();
            self.positions.extend(p.iter().map(|[x, y]| RobotPosition {
                x: *x as f32,
                y: *y as f32,
            }));
            out.send(tick, &self.positions)?;
        }
        ports.publish_truth(
            TruthHeader {
                tick,
                _reserved: 0,
                published_ns,
            },
            &self.truth,
        )?;
        Ok(Ending::Completed)
    }
}

fn wake_all(ports: &WorldPorts, limits: Limits) -> Result<(), swarm_transport::Error> {
    for shard in 0..limits.shards() {
        ports.wake_shard(shard)?;
    }
    Ok(())
}
