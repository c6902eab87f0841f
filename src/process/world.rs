//! The world process: steps the true world and sends each shard the bits of its robots
//! (which the shard hands to each robot alone), paced by the monitor's progress so that no
//! robot is ever more than `window` ticks behind.

use std::process::ExitCode;

use swarm_config::Action;
use swarm_transport::{Limits, WorldPorts};
use swarm_wire::control::Status;
use swarm_wire::{HELLO_TICK, RobotPosition, RobotTruth, RunSpec, ShardBitsHeader, TruthHeader};
use swarm_world::World;
use swarm_world::control::Actuation;

use super::{POLL, Watch, emit, load};
use crate::cli::ProcessArgs;
use crate::exit::{self, fail};
use crate::signals::{StopFlag, monotonic_ns};

/// `swarm world --spec FILE`.
pub fn main(args: ProcessArgs) -> ExitCode {
    let stop = StopFlag::install();
    let spec = match load(&args) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let ports = match WorldPorts::create(&spec.run, spec.limits()) {
        Ok(p) => p,
        Err(e) => return fail("world", e),
    };
    emit(&Status::Ready);
    let mut world = World::new(&spec.scenario, spec.seed);
    match run(&ports, &mut world, &spec, &stop) {
        Ok(true) => {
            emit(&Status::Done);
            ExitCode::SUCCESS
        }
        Ok(false) => ExitCode::from(exit::INTERRUPTED),
        Err(e) => fail("world", e),
    }
}

/// Returns `Ok(false)` when stopped by a signal.
fn run(
    ports: &WorldPorts,
    world: &mut World,
    spec: &RunSpec,
    stop: &StopFlag,
) -> Result<bool, swarm_transport::Error> {
    let limits = spec.limits();
    let robots = limits.robots;
    let window = limits.window;
    let ticks = spec.ticks();
    // `None` until the monitor says every robot is connected.
    let mut completed: Option<u32> = None;
    let mut unwoken = false;
    let mut refilling = false;
    let mut monitor = MonitorWatch::new(spec);
    let mut actuation = Actuation::new(&spec.scenario);
    let mut outbox = Outbox::new(ports, spec)?;
    let mut pace = Pace::new(spec.tick_rate);

    for tick in 1..=ticks {
        loop {
            if actuation.robots_act() {
                take_actions(ports, &mut actuation)?;
            }
            let progress = ports.latest_progress()?;
            monitor.heard(progress.is_some(), completed.unwrap_or(0));
            if let Some(p) = progress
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
            } && actuation.ready_for(tick);
            if ready {
                refilling = false;
                // Paced: the robots get what they were sent while the world waits its turn.
                if pace.waits() && unwoken {
                    wake_all(ports, limits)?;
                }
                if !pace.wait_turn(stop) {
                    return Ok(false);
                }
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
        let actions = actuation.actions_for(tick, &outbox.cells);
        if !outbox.step(ports, spec, tick, world, actions, stop)? {
            return Ok(false);
        }
        unwoken = true;
    }
    if unwoken {
        wake_all(ports, limits)?;
    }
    // Stay until the monitor has everything, so the services stay up for the last reads.
    while completed.unwrap_or(0) < ticks {
        if stop.is_set() {
            return Ok(false);
        }
        let progress = ports.latest_progress()?;
        monitor.heard(progress.is_some(), completed.unwrap_or(0));
        if let Some(p) = progress {
            completed = Some(completed.unwrap_or(0).max(p.completed_tick));
        }
        ports.wait(POLL)?;
    }
    Ok(true)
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
    /// `Ok(false)`: the run is being stopped.
    fn step(
        &mut self,
        ports: &WorldPorts,
        spec: &RunSpec,
        tick: u32,
        world: &mut World,
        actions: &[Action],
        stop: &StopFlag,
    ) -> Result<bool, swarm_transport::Error> {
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
                    return Ok(false);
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
        Ok(true)
    }
}

/// The monitor's heartbeat as the world hears it: progress at least every poll while the
/// monitor runs. Silence for the role deadline names the monitor, once.
struct MonitorWatch {
    watch: Watch,
    last_heard: std::time::Duration,
    named: bool,
}

impl MonitorWatch {
    fn new(spec: &RunSpec) -> Self {
        let mut watch = Watch::new(spec);
        let last_heard = watch.now();
        Self {
            watch,
            last_heard,
            named: false,
        }
    }

    /// Takes in whether progress arrived since the last look (`completed`: the last
    /// complete tick known).
    fn heard(&mut self, arrived: bool, completed: u32) {
        let now = self.watch.now();
        if arrived {
            self.last_heard = now;
            return;
        }
        let deadline = self.watch.deadlines().role();
        let silent = now.saturating_sub(self.last_heard);
        if !self.named && silent > deadline {
            self.named = true;
            tracing::error!(
                "world: the monitor has not answered for {:.1} s; the run stops",
                silent.as_secs_f64()
            );
            emit(&Status::Stalled {
                role: "monitor".into(),
                tick: completed + 1,
                waited_ms: silent.as_millis() as u64,
            });
        }
    }
}

fn wake_all(ports: &WorldPorts, limits: Limits) -> Result<(), swarm_transport::Error> {
    for shard in 0..limits.shards() {
        ports.wake_shard(shard)?;
    }
    Ok(())
}

/// `--tick-rate`: the world publishes a tick at most every `1 / rate` seconds. A world
/// that fell behind (slow robots, a suspended run) starts the cadence again from now
/// instead of catching up in a burst.
struct Pace {
    interval: Option<std::time::Duration>,
    next: Option<std::time::Instant>,
}

impl Pace {
    fn new(rate: Option<f64>) -> Self {
        Self {
            interval: rate.map(|r| std::time::Duration::from_secs_f64(1.0 / r)),
            next: None,
        }
    }

    /// Whether the next tick is not due yet.
    fn waits(&self) -> bool {
        self.next.is_some_and(|n| std::time::Instant::now() < n)
    }

    /// Sleeps until the next tick is due (looking at `stop` every 50 ms) and books the one
    /// after; `false` if stopped.
    fn wait_turn(&mut self, stop: &StopFlag) -> bool {
        let Some(interval) = self.interval else {
            return true;
        };
        if let Some(next) = self.next {
            loop {
                let now = std::time::Instant::now();
                if now >= next {
                    break;
                }
                if stop.is_set() {
                    return false;
                }
                std::thread::sleep((next - now).min(std::time::Duration::from_millis(50)));
            }
        }
        let now = std::time::Instant::now();
        self.next = Some(match self.next {
            Some(next) if next + interval > now => next + interval,
            _ => now + interval,
        });
        true
    }
}
