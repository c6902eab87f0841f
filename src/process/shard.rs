//! A shard process: relays between the world, the monitor and a bounded group of robots.
//! Downstream it splits the world's per-shard bits into one observation per robot on that
//! robot's own service; upstream it collects the robots' estimates and hands the monitor
//! one batch per tick. It holds the per-robot resources of its group only.

use std::collections::VecDeque;
use std::process::ExitCode;

use swarm_transport::{RobotKind, ShardPorts, ShardWake};
use swarm_wire::checks::{Rejection, check_content, check_hello, check_sender};
use swarm_wire::control::{self, Control, Status};
use swarm_wire::{
    EstimateBatchHeader, EstimateMsg, HELLO_TICK, Observation, RunSpec, ShardBitsHeader,
};

use super::{POLL, Watch, emit, load};
use crate::cli::ShardArgs;
use crate::exit::{self, fail};
use crate::repeated::RepeatedWarning;

/// How often a shard whose robots are connecting says which have not yet.
const WAITING_EVERY: std::time::Duration = std::time::Duration::from_secs(1);
use crate::signals::StopFlag;

/// `swarm shard --spec FILE --shard K`.
pub fn main(args: ShardArgs) -> ExitCode {
    let stop = StopFlag::install();
    let role = format!("shard {}", args.shard);
    let spec = match load(&args.process) {
        Ok(s) => s,
        Err(code) => return code,
    };
    if args.shard >= spec.limits().shards() {
        return exit::bad_input(format!(
            "--shard {}: the run has {} shards",
            args.shard,
            spec.limits().shards()
        ));
    }
    let kind = |robot| match spec.program_of(robot) {
        None => RobotKind::BuiltIn,
        Some(_) if spec.is_sandboxed(robot) => RobotKind::Sandboxed,
        Some(_) => RobotKind::Program,
    };
    let mut ports = match ShardPorts::create(&spec.run, args.shard, spec.limits(), kind) {
        Ok(p) => p,
        Err(e) => return fail(&role, e),
    };
    emit(&Status::Ready);
    let mut tally = Tally::default();
    let mut delivery = Delivery::default();
    let mut gone = RepeatedWarning::default();
    let result = run(
        &mut ports,
        &args,
        &spec,
        &stop,
        &mut tally,
        &mut gone,
        &mut delivery,
    );
    // Whatever ended the run, the launcher learns what was rejected.
    tally.emit();
    if gone.unnamed() > 0 {
        tracing::warn!(
            "shard {}: and {} more of its robots are gone (the first {} are named above)",
            args.shard,
            gone.unnamed(),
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
        "shard {}: {} estimates read from robots' boards",
        args.shard,
        ports.estimates_from_boards()
    );
    tracing::debug!(
        "shard {}: {} collision publishers made for its {} robots",
        args.shard,
        ports.collision_publishers(),
        spec.limits().shard_robots(args.shard).len()
    );
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(exit::INTERRUPTED),
        Err(e) => fail(&role, e),
    }
}

/// One tick's estimates of the shard's robots, as they arrive.
struct PendingTick {
    tick: u32,
    estimates: Vec<Option<EstimateMsg>>,
    received: usize,
    delivered: u32,
    /// Active time at which its observations went out: the robots' deadline counts from it.
    opened: std::time::Duration,
    /// When the world published the tick: the shard puts it in every answer, for the
    /// monitor's latency (a robot given the tick by its wake-up alone never saw it).
    published_ns: u64,
}

/// How the shard's observations went out: carried by a robot's wake-up, or in samples.
#[derive(Debug, Default)]
struct Delivery {
    carried: u64,
    sampled: u64,
}

/// A robot that missed a deadline and has not answered a tick in time since.
#[derive(Debug, Clone, Copy)]
struct LateSpell {
    from_tick: u32,
    ticks: u32,
}

fn run(
    ports: &mut ShardPorts,
    args: &ShardArgs,
    spec: &RunSpec,
    stop: &StopFlag,
    tally: &mut Tally,
    gone: &mut RepeatedWarning,
    delivery: &mut Delivery,
) -> Result<bool, swarm_transport::Error> {
    let robots = spec.limits().shard_robots(args.shard);
    let first = robots.start;
    let size = robots.len();
    let last_tick = spec.ticks();
    let mut hello: Vec<Option<EstimateMsg>> = vec![None; size];
    let mut hellos = 0;
    // When the launcher last heard which robots have not said hello.
    let mut waiting_told = std::time::Instant::now();
    let mut hello_sent = false;
    // Ticks from `next_tick` on, in order; at most `window` of them are ever open.
    let mut pending: VecDeque<PendingTick> = VecDeque::new();
    let mut next_tick = 1;
    let mut batch = Vec::with_capacity(size);

    let mut woke = ShardWake::default();
    let mut ticks: Vec<ShardBitsHeader> = Vec::new();
    let mut bits_by_tick: Vec<u8> = Vec::new();
    let mut observations: Vec<Observation> = Vec::new();
    let mut dead = vec![false; size];
    // Process id of each robot's current process, from its hello.
    let mut known_pid: Vec<Option<u32>> = vec![None; size];
    // Robots that are alive but missed a deadline: stood in for, tick by tick, until they
    // answer an open tick before the others have.
    let mut late: Vec<Option<LateSpell>> = vec![None; size];
    // Per robot, the last tick it answered (well or badly): answers must come in order.
    let mut answered: Vec<u32> = vec![0; size];
    // Per robot, the last tick its current process answered itself (0: none yet). A robot
    // that has answered the newest tick it was given gets the next one carried by its
    // wake-up, without a sample: it knows which tick that is.
    let mut in_step: Vec<u32> = vec![0; size];
    let mut carried = vec![false; size];
    let cells = spec.scenario.model.cells();
    let per_sample = spec.limits().estimates_per_sample();
    let mut watch = Watch::new(spec);
    let control = control_lines();
    while next_tick <= last_tick {
        // The launcher names robots whose process ended; what they sent before they ended
        // is read first (below, from every robot), then they are stood in for.
        let ended: Vec<Control> = control.try_iter().collect();
        for Control::RobotDead { robot, .. } in &ended {
            if robots.contains(robot) {
                // Before a restarted process can answer (it may answer with samples).
                ports.accept_samples_from(*robot)?;
            }
        }
        if stop.is_set() {
            return Ok(false);
        }
        ports.wait(POLL, &mut woke)?;
        // A timeout names no one: then look at every input (a safety net, never a path
        // the data depends on).
        let everything = woke.timed_out || !ended.is_empty();

        // Every tick the world sent since the last look, tick-major: all of them go to
        // each robot in one sample (up to the sample size), so a robot is woken once per
        // batch however far ahead the world runs.
        ticks.clear();
        bits_by_tick.clear();
        if woke.world || everything {
            let mut malformed = None;
            ports.drain_bits(|header, bits| {
                if bits.len() != size {
                    malformed.get_or_insert((header.tick, bits.len()));
                }
                ticks.push(*header);
                bits_by_tick.extend_from_slice(bits);
            })?;
            if let Some((tick, len)) = malformed {
                return Err(
                    format!("tick {tick}: bits for {len} robots, the shard has {size}").into(),
                );
            }
        }
        if let (Some(first_tick), Some(last_sent)) = (ticks.first(), ticks.last()) {
            let mut delivered = 0;
            for (i, robot) in robots.clone().enumerate() {
                carried[i] = false;
                if dead[i] {
                    continue;
                }
                // The process whose hello came first started with the run: one without a
                // collision subscriber knows its first tick is 1 (`RobotPorts`).
                let knows_tick = in_step[i] > 0
                    || (ports.starts_unsubscribed(robot)
                        && known_pid[i].is_some()
                        && known_pid[i] == hello[i].as_ref().map(|h| h.pid));
                if ticks.len() == 1 && knows_tick && in_step[i] + 1 == first_tick.tick {
                    carried[i] = true;
                    delivered += u32::from(ports.carry_observation(robot, bits_by_tick[i])?);
                    delivery.carried += 1;
                    continue;
                }
                delivery.sampled += ticks.len() as u64;
                observations.clear();
                observations.extend(ticks.iter().enumerate().map(|(t, header)| Observation {
                    tick: header.tick,
                    collided: bits_by_tick[t * size + i],
                    _reserved: [0; 3],
                    published_ns: header.published_ns,
                }));
                delivered += u32::from(ports.send_observations(robot, &observations)?);
            }
            let answering = (0..size).filter(|&i| !dead[i] && late[i].is_none()).count() as u32;
            // Robots leave first when the run is being stopped: no news then.
            if delivered < answering && !stop.is_set() {
                tracing::warn!(
                    "shard {}: ticks {}..={}: the observations reached {delivered} of {answering} robots",
                    args.shard,
                    first_tick.tick,
                    last_sent.tick
                );
            }
            let opened = watch.now();
            for header in &ticks {
                let index = (header.tick - next_tick) as usize;
                while pending.len() <= index {
                    let tick = next_tick + pending.len() as u32;
                    let estimates: Vec<Option<EstimateMsg>> = (0..size)
                        .map(|i| dead[i].then(|| EstimateMsg::missing(first + i as u32, tick)))
                        .collect();
                    pending.push_back(PendingTick {
                        tick,
                        received: estimates.iter().filter(|e| e.is_some()).count(),
                        estimates,
                        delivered: 0,
                        opened,
                        published_ns: header.published_ns,
                    });
                }
                pending[index].delivered = delivered;
            }
            for (i, robot) in robots.clone().enumerate() {
                if !dead[i] && !carried[i] {
                    ports.wake_robot(robot)?;
                }
            }
        }

        let mut revived = Vec::new();
        let newest_sent = next_tick + pending.len() as u32 - 1;
        let named = (!everything).then_some(woke.robots.as_slice());
        ports.drain_estimates(named, |local, sample| {
            let robot = first + local as u32;
            // A robot never has more than a window of ticks to answer: the rest of a
            // bigger sample is not even read.
            let (read, flood) = sample.split_at(sample.len().min(per_sample));
            if !flood.is_empty() {
                tally.add_answering_nothing(
                    robot,
                    Rejection::Flood,
                    flood.len() as u64,
                    0,
                    args.shard,
                );
            }
            for m in read {
                if m.tick == HELLO_TICK {
                    match check_hello(m, robot) {
                        Err(reason) => {
                            tally.add_answering_nothing(robot, reason, 1, 0, args.shard)
                        }
                        // A restarted robot says hello once its ports are up: from the next
                        // tick on it gets observations again (open ticks stay stood in for).
                        Ok(()) if dead[local] => {
                            dead[local] = false;
                            known_pid[local] = Some(m.pid);
                            in_step[local] = 0;
                            answered[local] = newest_sent;
                            revived.push(robot);
                        }
                        Ok(()) if hello[local].is_none() => {
                            known_pid[local] = Some(m.pid);
                            hellos += 1;
                            hello[local] = Some(*m);
                        }
                        // A restarted robot whose hello came before the notice of its old
                        // process's death: the new process answers from now on.
                        Ok(()) if known_pid[local] != Some(m.pid) => {
                            known_pid[local] = Some(m.pid);
                            in_step[local] = 0;
                            answered[local] = newest_sent;
                        }
                        Ok(()) => tally.add_answering_nothing(
                            robot,
                            Rejection::Duplicate,
                            1,
                            0,
                            args.shard,
                        ),
                    }
                    continue;
                }
                if dead[local] {
                    continue;
                }
                // Which tick: what fails here answers no tick.
                let open = if m.tick > newest_sent {
                    Err(Rejection::NeverSentTick)
                } else if m.tick <= answered[local] {
                    Err(Rejection::Duplicate)
                } else {
                    Ok(())
                };
                // Who it is from: a message on robot i's own service that names another
                // robot still answers i's open tick, with a stand-in, so that the tick is
                // not waited for until the deadline.
                let sender = check_sender(m, robot);
                if let Err(tick_reason) = open {
                    let reason = sender.err().unwrap_or(tick_reason);
                    tally.add_answering_nothing(robot, reason, 1, m.tick, args.shard);
                    continue;
                }
                answered[local] = m.tick;
                if known_pid[local] == Some(m.pid) {
                    in_step[local] = m.tick;
                }
                let slot = m
                    .tick
                    .checked_sub(next_tick)
                    .and_then(|i| pending.get_mut(i as usize))
                    .filter(|slot| slot.estimates[local].is_none());
                // A tick answered badly is answered, by a stand-in the monitor does not score.
                let mut answer = match sender.and_then(|()| check_content(m, cells)) {
                    Ok(()) => *m,
                    Err(reason) => {
                        tally.add(robot, reason, 1, m.tick, args.shard);
                        reason.stand_in(robot, m.tick)
                    }
                };
                // A late robot is waited for again once it answers an open tick, or the
                // newest tick sent even if that was already stood in for (it has caught up).
                if (slot.is_some() || m.tick == newest_sent)
                    && let Some(spell) = late[local].take()
                {
                    tracing::warn!(
                        "shard {}: robot {robot} answers in time again at tick {} after {} late ticks from tick {}",
                        args.shard,
                        m.tick,
                        spell.ticks,
                        spell.from_tick
                    );
                }
                if let Some(slot) = slot {
                    answer.observation_published_ns = slot.published_ns;
                    slot.estimates[local] = Some(answer);
                    slot.received += 1;
                }
            }
        })?;
        ports.send_held()?;

        for robot in revived {
            tracing::warn!(
                "shard {}: robot {robot} rejoined after tick {}",
                args.shard,
                next_tick + pending.len() as u32 - 1
            );
        }
        // Robots whose process ended: stop sending to them and stand in for their estimates,
        // so the run goes on and the monitor counts them as lost. One that had answered
        // every tick (it left without waiting for the end) is no news.
        for message in ended {
            let Control::RobotDead { robot, pid } = message;
            if !robots.contains(&robot) {
                continue;
            }
            let local = (robot - first) as usize;
            // A restarted process may have said hello before this notice arrived: then the
            // robot stays alive; only the ticks the dead process left open are stood in for.
            let replaced = known_pid[local].is_some_and(|known| known != pid);
            if !dead[local] {
                dead[local] = !replaced;
                if dead[local] {
                    late[local] = None;
                }
                if answered[local] < last_tick && gone.give() {
                    tracing::warn!(
                        "shard {}: robot {robot} is gone from tick {next_tick} on",
                        args.shard
                    );
                }
                if hello[local].is_none() {
                    hello[local] = Some(EstimateMsg::missing(robot, HELLO_TICK));
                    hellos += 1;
                }
                for p in pending.iter_mut() {
                    if p.estimates[local].is_none() {
                        p.estimates[local] = Some(EstimateMsg::missing(robot, p.tick));
                        p.received += 1;
                    }
                }
            }
        }
        if !hello_sent && hellos < size && waiting_told.elapsed() >= WAITING_EVERY {
            waiting_told = std::time::Instant::now();
            let silent: Vec<u32> = robots
                .clone()
                .zip(&hello)
                .filter(|(_, h)| h.is_none())
                .map(|(robot, _)| robot)
                .collect();
            let named = silent.len().min(Status::SILENT_NAMED);
            emit(&Status::Waiting {
                shard: args.shard,
                silent: silent[..named].to_vec(),
                more: (silent.len() - named) as u32,
            });
        }
        if !hello_sent && hellos == size {
            ports.connect_robots()?;
            batch.clear();
            batch.extend(hello.iter().map(|h| h.expect("every robot said hello")));
            ports.publish_batch(tally.header(HELLO_TICK, args.shard, 0), &batch)?;
            hello_sent = true;
            // Every robot is in: nothing of this shard is silent any more.
            emit(&Status::Waiting {
                shard: args.shard,
                silent: Vec::new(),
                more: 0,
            });
        }
        let deadline = watch.deadlines().robot();
        let now = watch.now();
        while let Some(front) = pending.front_mut() {
            stand_in_for_late(front, &mut late, deadline, now, first, args.shard);
            if front.received < size {
                break;
            }
            let done = pending.pop_front().expect("a complete tick");
            batch.clear();
            batch.extend(done.estimates.iter().map(|e| e.expect("complete")));
            ports.publish_batch(tally.header(done.tick, args.shard, done.delivered), &batch)?;
            next_tick = done.tick + 1;
        }
    }
    // Every tick of this shard is in. Stay until the world (or, on a robots' host, the
    // gateway standing in for it) has left, which it does once the monitor has every
    // shard's ticks, then tell the robots the run is over: their exits, a millisecond of
    // CPU each, then come after the run's last tick instead of during it.
    let until = watch.now() + watch.deadlines().role();
    let world_left = loop {
        if stop.is_set() || watch.now() >= until {
            break false;
        }
        if !ports
            .bits_sources()
            .into_iter()
            .any(swarm_transport::process_alive)
        {
            break true;
        }
        ports.wait(POLL, &mut woke)?;
    };
    // Every tick is in: a robot that cannot be told leaves on its own once this shard is
    // gone, so no failure here is the run's.
    let mut told = 0;
    for (i, robot) in robots.enumerate() {
        if dead[i] {
            continue;
        }
        match ports.end_run(robot) {
            Ok(()) => told += 1,
            Err(e) => tracing::debug!("shard {}: {e}", args.shard),
        }
    }
    tracing::debug!(
        "shard {}: {}; {told} robots told the run is over",
        args.shard,
        if world_left {
            "the world has left"
        } else {
            "stopped waiting for the world to leave"
        }
    );
    Ok(true)
}

/// What a shard rejected, per robot and reason; each kind is warned about once per robot.
#[derive(Default)]
pub struct Tally {
    /// Every rejection, per robot and reason.
    per_robot: std::collections::BTreeMap<(u32, Rejection), u64>,
    /// Those since the last batch that answered no tick, per reason code: the next
    /// batch's header carries them (so a robots' host's reach the run's report).
    answered_nothing: [u32; swarm_wire::messages::REJECTION_REASONS],
}

impl Tally {
    /// Counts `count` messages of `robot` rejected for `reason`, the first with a warning.
    fn add(&mut self, robot: u32, reason: Rejection, count: u64, tick: u32, shard: u32) {
        let n = self.per_robot.entry((robot, reason)).or_default();
        if *n == 0 {
            tracing::warn!(
                "shard {shard}: robot {robot} sent an estimate rejected as {reason} (tick {tick}); \
                 rejected estimates are counted in the report and never scored"
            );
        }
        *n += count;
    }

    /// Counts rejected messages that answered no tick (no stand-in carries them).
    fn add_answering_nothing(
        &mut self,
        robot: u32,
        reason: Rejection,
        count: u64,
        tick: u32,
        shard: u32,
    ) {
        self.add(robot, reason, count, tick, shard);
        let n = &mut self.answered_nothing[usize::from(reason.code())];
        *n = n.saturating_add(u32::try_from(count).unwrap_or(u32::MAX));
    }

    /// The header of the shard's next batch, which carries (and clears) what answered
    /// nothing since the last one.
    fn header(&mut self, tick: u32, shard: u32, delivered: u32) -> EstimateBatchHeader {
        EstimateBatchHeader {
            answered_nothing: std::mem::take(&mut self.answered_nothing),
            ..EstimateBatchHeader::new(tick, shard, delivered)
        }
    }

    /// Tells the launcher, one status line per robot and reason.
    pub fn emit(&self) {
        for (&(robot, reason), &count) in &self.per_robot {
            emit(&Status::Rejected {
                robot,
                reason,
                count,
            });
        }
    }
}

/// Closes what tick `front` waits for from robots that cannot answer it in time: every
/// robot already late once the others have answered, and every robot that has not answered
/// within `deadline` of the tick going out (which then becomes late, with a warning naming
/// it).
fn stand_in_for_late(
    front: &mut PendingTick,
    late: &mut [Option<LateSpell>],
    deadline: std::time::Duration,
    now: std::time::Duration,
    first: u32,
    shard: u32,
) {
    let size = front.estimates.len();
    if front.received == size {
        return;
    }
    let expired = now.saturating_sub(front.opened) > deadline;
    let only_late_left = (0..size).all(|i| front.estimates[i].is_some() || late[i].is_some());
    if !expired && !only_late_left {
        return;
    }
    for (i, slot) in front.estimates.iter_mut().enumerate() {
        if slot.is_some() {
            continue;
        }
        let robot = first + i as u32;
        let spell = late[i].get_or_insert_with(|| {
            tracing::warn!(
                "shard {shard}: robot {robot} has not answered tick {} within {:.1} s; \
                 standing in for it (counted late) until it answers in time",
                front.tick,
                deadline.as_secs_f64()
            );
            LateSpell {
                from_tick: front.tick,
                ticks: 0,
            }
        });
        spell.ticks += 1;
        *slot = Some(EstimateMsg::late(robot, front.tick));
        front.received += 1;
    }
}

/// What the launcher writes to the shard's stdin, read on a thread of their own; lines that
/// are no [`Control`] are ignored.
fn control_lines() -> std::sync::mpsc::Receiver<Control> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        use std::io::BufRead;
        for line in std::io::stdin().lock().lines().map_while(Result::ok) {
            if let Some(message) = control::parse::<Control>(&line)
                && tx.send(message).is_err()
            {
                break;
            }
        }
    });
    rx
}
