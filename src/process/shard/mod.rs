//! A shard process: relays between the world, the monitor and a bounded group of robots.
//! Downstream it splits the world's per-shard bits into one observation per robot on that
//! robot's own service; upstream it collects the robots' estimates and hands the monitor
//! one batch per tick. It holds the per-robot resources of its group only.

mod state;
mod still_here;

use crate::error::BoxedContext as _;
use swarm_transport::{RobotKind, ShardPorts, ShardWake};
use swarm_wire::control::{Control, Ending, Status};
use swarm_wire::{Observation, RunSpec, ShardBitsHeader};

use super::{POLL, Watch, control_lines, emit, load};
use crate::cli::ShardArgs;
use crate::error::{Error, Result};
use state::{Route, ShardShape, ShardState};
use still_here::StillHere;

/// How often a shard whose robots are connecting says which have not yet.
const WAITING_EVERY: std::time::Duration = std::time::Duration::from_secs(1);
use crate::signals::StopFlag;

/// `swarm shard --spec FILE --shard K`.
pub fn main(args: ShardArgs) -> Result<()> {
    let stop = StopFlag::install();
    let spec = load(&args.process)?;
    if args.shard >= spec.limits().shards() {
        return Err(Error::bad_input(format!(
            "--shard {}: the run has {} shards",
            args.shard,
            spec.limits().shards()
        )));
    }
    let kind = |robot| match spec.program_of(robot) {
        None => RobotKind::BuiltIn,
        Some(_) if spec.is_sandboxed(robot) => RobotKind::Sandboxed,
        Some(_) => RobotKind::Program,
    };
    let mut ports = ShardPorts::create(&spec.run, args.shard, spec.limits(), kind)
        .context("creating the shard's services")?;
    emit(&Status::Ready);
    let robots = spec.limits().shard_robots(args.shard);
    let mut state = ShardState::new(
        ShardShape {
            shard: args.shard,
            first: robots.start,
            last_tick: spec.ticks(),
            cells: spec.scenario.model.cells(),
            per_sample: spec.limits().estimates_per_sample(),
        },
        robots.map(|robot| ports.starts_unsubscribed(robot)),
    );
    let mut delivery = Delivery::default();
    let result = run(&mut ports, &args, &spec, &stop, &mut state, &mut delivery);
    // Whatever ended the run, the launcher learns what was rejected.
    for (robot, reason, count) in state.tally().per_robot() {
        emit(&Status::Rejected {
            robot,
            reason,
            count,
        });
    }
    if state.unnamed_gone() > 0 {
        tracing::warn!(
            "shard {}: and {} more of its robots are gone (the first {} are named above)",
            args.shard,
            state.unnamed_gone(),
            crate::repeated::NAMED
        );
    }
    tracing::debug!(
        "shard {}: {} observations carried by wake-ups, {} in samples",
        args.shard,
        delivery.carried,
        delivery.sampled
    );
    tracing::debug!(
        "shard {}: {} estimates read from robots' answer slots, {} robots answering with samples",
        args.shard,
        ports.estimates_from_slots(),
        ports.estimate_subscribers()
    );
    tracing::debug!(
        "shard {}: {} collision publishers made for its {} robots",
        args.shard,
        ports.collision_publishers(),
        spec.limits().shard_robots(args.shard).len()
    );
    match result.context("relaying")? {
        Ending::Completed => Ok(()),
        Ending::Interrupted => Err(Error::Stopped),
    }
}

/// How the shard's observations went out: carried by a robot's wake-up, or in samples.
#[derive(Debug, Default)]
struct Delivery {
    carried: u64,
    sampled: u64,
}

/// The ticks the world sent since the shard last looked, tick-major: all of them go to
/// each robot in one sample (up to the sample size), so a robot is woken once per round
/// however far ahead the world runs.
#[derive(Default)]
struct Round {
    ticks: Vec<ShardBitsHeader>,
    bits: Vec<u8>,
    observations: Vec<Observation>,
}

/// The shard's loop: bits down, estimates up, until every tick is handed on; then it
/// waits for the world to leave and tells its robots the run is over. `Ok(Ending::Interrupted)`: stopped.
fn run(
    ports: &mut ShardPorts,
    args: &ShardArgs,
    spec: &RunSpec,
    stop: &StopFlag,
    state: &mut ShardState,
    delivery: &mut Delivery,
) -> Result<Ending, swarm_transport::Error> {
    let robots = spec.limits().shard_robots(args.shard);
    // When the launcher last heard which robots have not said hello.
    let mut waiting_told = std::time::Instant::now();
    let mut batch = Vec::with_capacity(robots.len());
    let mut woke = ShardWake::default();
    let mut round = Round::default();
    let mut watch = Watch::new(spec);
    let mut still_here = StillHere::default();
    let control = control_lines();
    while !state.done() {
        // The launcher names robots whose process ended; what they sent before they ended
        // is read first (below, from every robot), then they are stood in for.
        let ended: Vec<(u32, u32)> = control
            .try_iter()
            .filter_map(|c| match c {
                Control::RobotDead { robot, pid } => Some((robot, pid)),
                _ => None,
            })
            .collect();
        for (robot, _) in &ended {
            if robots.contains(robot) {
                // Before a restarted process can answer (it may answer with samples).
                ports.ready_for_new_process(*robot);
            }
        }
        if stop.is_set() {
            return Ok(Ending::Interrupted);
        }
        ports.wait(POLL, &mut woke)?;
        // A timeout names no one: then look at every input (a safety net, never a path
        // the data depends on).
        let everything = woke.timed_out || !ended.is_empty();
        round.ticks.clear();
        round.bits.clear();
        if woke.world || everything {
            read_bits(ports, robots.len(), &mut round)?;
        }
        if !round.ticks.is_empty() {
            still_here.world_ticked(watch.now());
            deliver(ports, state, &mut round, stop, &mut watch, delivery)?;
        }
        let mut revived = Vec::new();
        let named = (!everything).then_some(woke.robots.as_slice());
        ports.drain_estimates(named, |local, sample| {
            revived.extend(state.on_sample(local, sample));
        })?;
        ports.send_held()?;
        for robot in revived {
            tracing::warn!(
                "shard {}: robot {robot} rejoined after tick {}",
                args.shard,
                state.newest_sent()
            );
        }
        for (robot, pid) in ended {
            if robots.contains(&robot) {
                state.on_dead(robot, pid);
            }
        }
        hand_on_hellos(ports, state, &mut waiting_told, &mut batch)?;
        let (now, deadline) = (watch.now(), watch.deadlines().robot());
        let running = !state.waiting_for_hellos() && state.newest_sent() > 0;
        if still_here.due(now, deadline, running) {
            // The world is quiet (held by a page, or waiting on others): say so, or the
            // robots would take the silence for a shard that hangs.
            for i in state.alive() {
                let robot = state.first() + i as u32;
                if let Err(e) = ports.still_here(robot) {
                    tracing::debug!("shard {}: robot {robot}: {e}", args.shard);
                }
            }
        }
        while let Some(header) = state.next_batch(now, deadline, &mut batch) {
            ports.publish_batch(header, &batch)?;
        }
    }
    let world_left = wait_for_the_world_to_leave(ports, stop, &mut watch, &mut woke)?;
    tell_the_robots_the_run_is_over(ports, state, world_left);
    Ok(Ending::Completed)
}

/// Tells the launcher which robots have not said hello (every [`WAITING_EVERY`] while
/// some have not), and once all have, hands their hellos on.
fn hand_on_hellos(
    ports: &mut ShardPorts,
    state: &mut ShardState,
    waiting_told: &mut std::time::Instant,
    batch: &mut Vec<swarm_wire::EstimateMsg>,
) -> Result<(), swarm_transport::Error> {
    if state.waiting_for_hellos() && waiting_told.elapsed() >= WAITING_EVERY {
        *waiting_told = std::time::Instant::now();
        let silent = state.silent();
        let named = silent.len().min(Status::SILENT_NAMED);
        emit(&Status::Waiting {
            shard: state.shard(),
            silent: silent[..named].to_vec(),
            more: (silent.len() - named) as u32,
        });
    }
    if let Some(header) = state.hello_batch(batch) {
        ports.connect_robots()?;
        ports.publish_batch(header, batch)?;
        // Every robot is in: nothing of this shard is silent any more.
        emit(&Status::Waiting {
            shard: state.shard(),
            silent: Vec::new(),
            more: 0,
        });
    }
    Ok(())
}

/// Every tick is in: tells each robot whose process is alive that the run is over. A robot
/// that cannot be told leaves on its own once this shard is gone, so no failure here is
/// the run's.
fn tell_the_robots_the_run_is_over(ports: &ShardPorts, state: &ShardState, world_left: bool) {
    let mut told = 0;
    for i in state.alive() {
        match ports.end_run(state.first() + i as u32) {
            Ok(()) => told += 1,
            Err(e) => tracing::debug!("shard {}: {e}", state.shard()),
        }
    }
    tracing::debug!(
        "shard {}: {}; {told} robots told the run is over",
        state.shard(),
        if world_left {
            "the world has left"
        } else {
            "stopped waiting for the world to leave"
        }
    );
}

/// Every tick the world sent since the last look, into `round`.
fn read_bits(
    ports: &mut ShardPorts,
    size: usize,
    round: &mut Round,
) -> Result<(), swarm_transport::Error> {
    let mut malformed = None;
    ports.drain_bits(|header, bits| {
        if bits.len() != size {
            malformed.get_or_insert((header.tick, bits.len()));
        }
        round.ticks.push(*header);
        round.bits.extend_from_slice(bits);
    })?;
    match malformed {
        Some((tick, len)) => {
            Err(format!("tick {tick}: bits for {len} robots, the shard has {size}").into())
        }
        None => Ok(()),
    }
}

/// Sends this round's ticks to every robot that is alive (carried by its wake-up, or in a
/// sample and then a wake-up), and opens them.
fn deliver(
    ports: &mut ShardPorts,
    state: &mut ShardState,
    round: &mut Round,
    stop: &StopFlag,
    watch: &mut Watch,
    delivery: &mut Delivery,
) -> Result<(), swarm_transport::Error> {
    let (size, first) = (state.size(), state.first());
    let mut delivered = 0;
    for i in 0..size {
        let robot = first + i as u32;
        match state.route(i, &round.ticks) {
            Route::Skip => {}
            Route::Carry => {
                delivered += u32::from(ports.carry_observation(robot, round.bits[i])?);
                delivery.carried += 1;
            }
            Route::Sample => {
                delivery.sampled += round.ticks.len() as u64;
                round.observations.clear();
                round
                    .observations
                    .extend(
                        round
                            .ticks
                            .iter()
                            .enumerate()
                            .map(|(t, header)| Observation {
                                tick: header.tick,
                                collided: round.bits[t * size + i],
                                _reserved: [0; 3],
                                published_ns: header.published_ns,
                            }),
                    );
                delivered += u32::from(ports.send_observations(robot, &round.observations)?);
            }
        }
    }
    let answering = state.answering();
    // Robots leave first when the run is being stopped: no news then.
    if delivered < answering && !stop.is_set() {
        tracing::warn!(
            "shard {}: ticks {}..={}: the observations reached {delivered} of {answering} robots",
            state.shard(),
            round.ticks[0].tick,
            round.ticks[round.ticks.len() - 1].tick
        );
    }
    state.on_bits(&round.ticks, delivered, watch.now());
    for i in 0..size {
        if state.needs_wake(i) {
            ports.wake_robot(first + i as u32)?;
        }
    }
    Ok(())
}

/// Every tick of this shard is in. Stays until the world (or, on a robots' host, the
/// gateway standing in for it) has left, which it does once the monitor has every shard's
/// ticks, so that the robots are told the run is over after its last tick (their exits, a
/// millisecond of CPU each, come then instead of during it). Whether the world left.
fn wait_for_the_world_to_leave(
    ports: &mut ShardPorts,
    stop: &StopFlag,
    watch: &mut Watch,
    woke: &mut ShardWake,
) -> Result<bool, swarm_transport::Error> {
    let until = watch.now() + watch.deadlines().role();
    loop {
        if stop.is_set() || watch.now() >= until {
            return Ok(false);
        }
        if !ports
            .bits_sources()
            .into_iter()
            .any(swarm_transport::process_alive)
        {
            return Ok(true);
        }
        ports.wait(POLL, woke)?;
    }
}
