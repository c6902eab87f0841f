//! The iceoryx2 event floor (for `swarm bench`): the least a lockstep tick can cost when
//! every robot is woken through iceoryx2's event service. A process wakes robot `i`
//! through an event service of its own, with the tick's collision bit in the event id
//! (`1 + bit`), and robot `i` answers with its index among the robots that process wakes,
//! on one back service they share. No publish-subscribe, no filter, no monitor: only the
//! wake-ups that any design built on iceoryx2 events pays. The robots are forked before
//! their waker holds any iceoryx2 resource, so they inherit none. Every wait is the
//! runtime's own (`poll`, then iceoryx2's non-blocking drain), the cheapest this machine
//! has found.
//!
//! One process can wake only so many robots (it holds 5 to 15 files per robot), so a
//! larger floor is split into shards as the runtime is: each shard a process that forks
//! and wakes its own robots; a coordinator starts every tick on every shard through one
//! event each and waits for each shard's answer on a back service of their own.
//!
//! With [`Legs`] the same loop also carries payloads: through publish-subscribe, one
//! sample per robot and tick in either direction, which measures what a sample leg adds to
//! the wake-ups; or each robot's estimate on a blackboard of its own, the runtime's
//! lockstep path. Its robots may hold the observation subscriber the runtime's robot holds
//! but needs on few ticks.
//!
//! With [`Work`] each robot also runs a filter on the bit its wake-up carries and answers
//! with that estimate: the robots' science with nothing of the runtime around it.
//!
//! With [`Legs::batches`] (and the blackboard) the floor also carries the traffic a
//! runtime tick has besides its robots': each shard gets its robots' bits of the tick as
//! one sample from the coordinator (the world's place) before it wakes them, and hands the
//! coordinator (the monitor's place) one sample with their estimates once all have
//! answered, which the coordinator reads and checks. So a floor with the runtime's whole
//! data path and none of its logic (no spec, world model, deadlines, answer checks,
//! stand-ins or statistics).
//!
//! Each run also times its start-up ([`FloorRun`]): N forked processes bringing up their
//! iceoryx2 node, services and ports (and with [`Work`] their filters) and nothing else:
//! no spec, no deadlines, no world, no monitor.
//!
//! Measurement only; the runtime itself is `world`, `shard` and `robot`.

use std::cell::Cell;
use std::ops::Range;
use std::os::fd::{AsFd, BorrowedFd, OwnedFd};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use iceoryx2::port::listener::Listener;
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::settings::{ChannelSettings, robot_wake};
use swarm_wire::{EstimateMsg, Observation};

use swarm_transport::parts::{
    Board, BoardReader, BoardWriter, Channel, board, wait_for_events, with_settings,
};
use swarm_transport::{Ipc, Result, err, run_config, service_name};

use rustix::process::Pid;

use crate::children::{Reap, fork_each, one_exited, reap};

/// Which publish-subscribe legs a floor tick carries besides its two events.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Legs {
    /// The world sends each robot its observation as a sample before it wakes it.
    pub observation_samples: bool,
    /// Each robot sends an estimate sample before it answers.
    pub estimate_samples: bool,
    /// Each robot holds an observation subscriber (the world its publisher) even if no
    /// sample is sent on it: with `estimate_blackboard`, the four ports a runtime robot
    /// holds in lockstep (its observations mostly ride in the wake-up).
    pub observation_port: bool,
    /// Each robot writes its estimate into a blackboard entry of its own (made by its
    /// waker) before it answers, and its waker reads it when the answer comes: the
    /// runtime's lockstep path, the estimate without a sample (no loan, send, receive or
    /// release).
    pub estimate_blackboard: bool,
    /// The runtime's per-tick traffic between the world, its shards and the monitor: the
    /// coordinator sends each shard its robots' bits as one sample before it starts the
    /// tick there, and each shard answers with one sample of its robots' estimates (read
    /// from their blackboards), which the coordinator reads. Needs `estimate_blackboard`.
    /// A floor run by one process copies the estimates into a batch of its own instead
    /// (world, monitor and waker are then one process).
    pub batches: bool,
}

impl Legs {
    fn observation_ports(self) -> bool {
        self.observation_samples || self.observation_port
    }
}

/// What a floor robot computes each tick between its wake-up and its answer: `work(robot)`,
/// called once in the forked robot, gives the function from a tick and its collision bit
/// to the estimate it answers with (the runtime's filter, for a floor that differs from
/// the runtime only in what the runtime adds around its robots' science). Without it a
/// floor robot answers at once with a fixed estimate.
pub type Work<'a> = &'a dyn Fn(u32) -> Box<dyn FnMut(u32, bool) -> EstimateMsg>;

/// What one floor run measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloorRun {
    /// Robot updates per second over the ticks.
    pub updates_per_s: f64,
    /// Seconds from the first fork until every robot has said it is ready: the forks, the
    /// world's services and ports, then each robot's node, services and ports.
    pub startup_s: f64,
    /// CPU seconds all of the floor's processes spent in that start-up. Over the
    /// machine's cores it bounds how short any arrangement of the same work could be.
    pub startup_cpu_s: f64,
}

/// CPU seconds process `pid` has used ([`swarm_transport::cpu_s`]); 0 if it cannot be read.
fn cpu_s(pid: i32) -> f64 {
    swarm_transport::cpu_s(pid).unwrap_or(0.0)
}

/// CPU seconds this process has used.
fn own_cpu_s() -> f64 {
    cpu_s(std::process::id() as i32)
}

fn observation_service(run: &str, robot: u32) -> String {
    format!("swarm/{run}/floor/observation/{robot}")
}

fn estimate_service(run: &str, robot: u32) -> String {
    format!("swarm/{run}/floor/estimate/{robot}")
}

fn board_service(run: &str, robot: u32) -> String {
    format!("swarm/{run}/floor/board/{robot}")
}

/// Robot `robot`'s estimate blackboard, made by its waker (one reader, one writer).
fn create_board(node: &Node<Ipc>, run: &str, robot: u32) -> Result<Board> {
    board::create(
        node,
        &service_name(&board_service(run, robot))?,
        2,
        EstimateMsg::missing(robot, 0),
    )
}

/// Opens robot `robot`'s estimate blackboard, waiting until its waker has made it.
fn open_board(node: &Node<Ipc>, run: &str, robot: u32) -> Result<Board> {
    let name = service_name(&board_service(run, robot))?;
    let started = Instant::now();
    loop {
        match board::open(node, &name, 2) {
            Ok(board) => return Ok(board),
            Err(_) if started.elapsed() < PATIENCE => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(e),
        }
    }
}

/// Every sample service of the floor: one publisher, one subscriber, two samples buffered.
const SAMPLES: ChannelSettings = ChannelSettings {
    max_publishers: 1,
    max_subscribers: 1,
    max_nodes: 2,
    history: 0,
    buffer: 2,
    overwrite_oldest: true,
};

/// A sample service of the floor ([`SAMPLES`]; its ports outlive it).
fn sample_service<T: std::fmt::Debug + ZeroCopySend>(
    node: &Node<Ipc>,
    name: &str,
) -> Result<Channel<T>> {
    with_settings(
        node.service_builder(&service_name(name)?)
            .publish_subscribe::<T>(),
        SAMPLES,
    )
    .open_or_create()
    .map_err(|e| err(name, e))
}

/// A slice service of the floor ([`SAMPLES`]).
fn slice_service<T: std::fmt::Debug + ZeroCopySend>(
    node: &Node<Ipc>,
    name: &str,
) -> Result<Channel<[T]>> {
    with_settings(
        node.service_builder(&service_name(name)?)
            .publish_subscribe::<[T]>(),
        SAMPLES,
    )
    .open_or_create()
    .map_err(|e| err(name, e))
}

/// The publisher of floor sample service `name`, if this leg is `on`.
fn sample_publisher<T: std::fmt::Debug + ZeroCopySend>(
    on: bool,
    node: &Node<Ipc>,
    name: &str,
) -> Result<Option<Publisher<Ipc, T, ()>>> {
    on.then(|| {
        sample_service::<T>(node, name)?
            .publisher_builder()
            .create()
            .map_err(|e| err(format!("publisher of {name}"), e))
    })
    .transpose()
}

/// The subscriber of floor sample service `name`, if this leg is `on`.
fn sample_subscriber<T: std::fmt::Debug + ZeroCopySend>(
    on: bool,
    node: &Node<Ipc>,
    name: &str,
) -> Result<Option<Subscriber<Ipc, T, ()>>> {
    on.then(|| {
        sample_service::<T>(node, name)?
            .subscriber_builder()
            .create()
            .map_err(|e| err(format!("subscriber of {name}"), e))
    })
    .transpose()
}

/// Event id that tells a floor shard to run one tick.
const TICK: usize = 1;
/// Event id that tells a robot or a floor shard to exit.
const STOP: usize = 3;
/// How long any side waits for the others before it gives up.
const PATIENCE: Duration = Duration::from_secs(120);
/// How a floor that was told to stop fails.
pub const STOPPED: &str = "stopped by a signal";

type EventService = iceoryx2::service::port_factory::event::PortFactory<Ipc>;

fn robot_service(run: &str, robot: u32) -> String {
    format!("swarm/{run}/floor/robot/{robot}")
}

/// The back service of the robots from `first` on (all of them, or one shard's).
fn back_service(run: &str, first: u32) -> String {
    format!("swarm/{run}/floor/back/{first}")
}

fn shard_service(run: &str, shard: u32) -> String {
    format!("swarm/{run}/floor/shard/{shard}")
}

fn shards_back_service(run: &str) -> String {
    format!("swarm/{run}/floor/shards")
}

fn bits_service(run: &str, shard: u32) -> String {
    format!("swarm/{run}/floor/bits/{shard}")
}

fn batch_service(run: &str, shard: u32) -> String {
    format!("swarm/{run}/floor/batch/{shard}")
}

/// The publisher of floor slice service `name`, slices up to `max_len` long.
fn slice_publisher<T: std::fmt::Debug + ZeroCopySend>(
    node: &Node<Ipc>,
    name: &str,
    max_len: usize,
) -> Result<Publisher<Ipc, [T], ()>> {
    slice_service::<T>(node, name)?
        .publisher_builder()
        .initial_max_slice_len(max_len)
        .create()
        .map_err(|e| err(format!("publisher of {name}"), e))
}

/// The subscriber of floor slice service `name`.
fn slice_subscriber<T: std::fmt::Debug + ZeroCopySend>(
    node: &Node<Ipc>,
    name: &str,
) -> Result<Subscriber<Ipc, [T], ()>> {
    slice_service::<T>(node, name)?
        .subscriber_builder()
        .create()
        .map_err(|e| err(format!("subscriber of {name}"), e))
}

/// Fails unless `batch` holds the estimates of `tick` of `robots` robots.
fn check_batch(
    batch: &[EstimateMsg],
    robots: usize,
    tick: u32,
    from: &dyn std::fmt::Display,
) -> Result<()> {
    if batch.len() != robots {
        return Err(format!(
            "{from}'s batch of tick {tick} holds {} estimates of {robots}",
            batch.len()
        )
        .into());
    }
    match batch.iter().find(|m| m.tick != tick) {
        Some(m) => Err(format!(
            "{from}'s batch of tick {tick} holds robot {}'s estimate of tick {}",
            m.robot, m.tick
        )
        .into()),
        None => Ok(()),
    }
}

/// The next bit of a cheap stream (xorshift): wake-up ids must vary as real collision
/// bits do.
fn next_bit(stream: &mut u64) -> u8 {
    *stream ^= *stream << 13;
    *stream ^= *stream >> 7;
    *stream ^= *stream << 17;
    (*stream & 1) as u8
}

/// The robots of shard `shard` when `robots` are split into shards of `shard_size`.
fn shard_group(shard: u32, shard_size: u32, robots: u32) -> Range<u32> {
    shard * shard_size..((shard + 1) * shard_size).min(robots)
}

fn floor_node(run: &str) -> Result<Node<Ipc>> {
    NodeBuilder::new()
        .config(&run_config(run)?)
        .signal_handling_mode(SignalHandlingMode::Disabled)
        .create::<Ipc>()
        .map_err(|e| err("floor node", e))
}

/// Opens event service `name`, waiting until the process that makes it has.
fn open_event(node: &Node<Ipc>, name: &str) -> Result<EventService> {
    let started = Instant::now();
    loop {
        match node.service_builder(&service_name(name)?).event().open() {
            Ok(service) => return Ok(service),
            Err(_) if started.elapsed() < PATIENCE => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(err(format!("opening {name}"), e)),
        }
    }
}

/// Creates event service `name` for `notifiers` notifiers and one listener, with event
/// ids up to `max_id`.
fn create_event(
    node: &Node<Ipc>,
    name: &str,
    notifiers: usize,
    max_id: usize,
) -> Result<EventService> {
    node.service_builder(&service_name(name)?)
        .event()
        .max_notifiers(notifiers)
        .max_listeners(1)
        .max_nodes(notifiers + 1)
        .event_id_max_value(max_id)
        .create()
        .map_err(|e| err(name, e))
}

/// What a forked robot does: open its service and its group's back service (waiting until
/// the parent has made them), say it is ready, then answer every wake-up with its index in
/// the group until told to stop.
fn robot_main(run: &str, robot: u32, first: u32, legs: Legs, work: Option<Work>) -> Result<()> {
    let node = floor_node(run)?;
    let mine = open_event(&node, &robot_service(run, robot))?;
    let back = open_event(&node, &back_service(run, first))?;
    let listener = mine
        .listener_builder()
        .create()
        .map_err(|e| err("robot listener", e))?;
    let answer = back
        .notifier_builder()
        .create()
        .map_err(|e| err("robot notifier", e))?;
    let observations = sample_subscriber::<Observation>(
        legs.observation_ports(),
        &node,
        &observation_service(run, robot),
    )?;
    let estimates = sample_publisher::<EstimateMsg>(
        legs.estimate_samples,
        &node,
        &estimate_service(run, robot),
    )?;
    let board = legs
        .estimate_blackboard
        .then(|| BoardWriter::new(open_board(&node, run, robot)?))
        .transpose()?;
    let me = EventId::new((robot - first) as usize);
    let mut step = work.map(|work| work(robot));
    let mut estimate = EstimateMsg::hello(robot, std::process::id());
    let mut answered = 0u32;
    answer
        .notify_with_custom_event_id(me)
        .map_err(|e| err("ready", e))?;
    let (read_from, idle) = match observations {
        Some(port) if legs.observation_samples => (Some(port), None),
        port => (None, port),
    };
    let mut last_id = 0;
    loop {
        let Some(woken) = wait_for_starts(&listener, &mut last_id)? else {
            // A sample on a port that carries none would mean this floor paid for a leg
            // it does not name.
            if let Some(port) = &idle
                && port.has_samples().map_err(|e| err("receive", e))?
            {
                return Err("an observation sample came on a port that carries none".into());
            }
            return Ok(());
        };
        if let Some(observations) = &read_from {
            while let Some(sample) = observations.receive().map_err(|e| err("receive", e))? {
                estimate.tick = sample.tick;
                estimate.estimate = u16::from(sample.collided);
            }
        }
        for _ in 0..woken {
            answered += 1;
            match &mut step {
                // The waker's ids carry the bit as the runtime's do.
                Some(step) => estimate = step(answered, robot_wake::carried(last_id) == Some(1)),
                None => estimate.tick = answered,
            }
            if let Some(board) = &board {
                board.write(estimate);
            }
            if let Some(estimates) = &estimates {
                estimates
                    .send_copy(estimate)
                    .map_err(|e| err("estimate", e))?;
            }
            answer
                .notify_with_custom_event_id(me)
                .map_err(|e| err("answer", e))?;
        }
    }
}

/// Waits up to a second on `listener`; how many notifications came (0 on timeout), or
/// `None` if one of them was [`STOP`]. The id of the last one goes into `last_id`.
fn wait_for_starts(listener: &Listener<Ipc>, last_id: &mut usize) -> Result<Option<u64>> {
    let mut stop = false;
    let mut count = 0;
    wait_for_events(listener, Duration::from_secs(1), |event| {
        stop |= event.id.as_value() == STOP;
        *last_id = event.id.as_value();
        count += event.count;
    })?;
    Ok((!stop).then_some(count))
}

/// Forks the robots `robots`; each waits until the returned pipe end is closed, which
/// [`Fanout::create`] does once their services exist.
fn fork_robots(
    run: &str,
    robots: Range<u32>,
    legs: Legs,
    work: Option<Work>,
) -> Result<(Vec<Pid>, OwnedFd)> {
    let (read, write) = rustix::pipe::pipe().map_err(|e| err("the robots' start pipe", e))?;
    // Each child drops its copy of the writing end (taken from its own copy of the cell),
    // so that its read returns once the parent closes the parent's.
    let write = Cell::new(Some(write));
    let first = robots.start;
    let children = fork_each(robots, |robot| {
        drop(write.take());
        let _ = rustix::io::read(&read, &mut [0u8; 1]);
        robot_main(run, robot, first, legs, work).map_err(|e| e.to_string())
    })?;
    Ok((children, write.take().expect("the parent's writing end")))
}

/// Blocks until `expected` events have come on `listener`, handing each event id to
/// `each`; fails after [`PATIENCE`] or if one of `children` exits meanwhile. `what` names
/// the wait in errors only, so it is formatted only then.
fn gather(
    listener: &Listener<Ipc>,
    expected: u32,
    children: &[Pid],
    what: std::fmt::Arguments,
    stop: &AtomicBool,
    mut each: impl FnMut(usize) -> Result<()>,
) -> Result<()> {
    let mut heard = 0u32;
    let mut ids = Vec::new();
    let started = Instant::now();
    while heard < expected {
        if stop.load(Ordering::SeqCst) {
            return Err(format!("{what}: {STOPPED}").into());
        }
        ids.clear();
        let woken = wait_for_events(listener, Duration::from_secs(1), |event| {
            heard += event.count as u32;
            ids.push(event.id.as_value());
        })
        .map_err(|e| -> swarm_transport::Error { format!("waiting for {what}: {e}").into() })?;
        for &id in &ids {
            each(id)?;
        }
        if woken == 0 && one_exited(children) {
            return Err(
                format!("{what}: {heard} of {expected} answered, and one has exited").into(),
            );
        }
        if woken == 0 && started.elapsed() > PATIENCE {
            let secs = PATIENCE.as_secs();
            return Err(format!("{what}: {heard} of {expected} answered within {secs} s").into());
        }
    }
    Ok(())
}

/// The ports of one robot, on the side that wakes it.
struct RobotLink {
    notifier: Notifier<Ipc>,
    observations: Option<Publisher<Ipc, Observation, ()>>,
    estimates: Option<Subscriber<Ipc, EstimateMsg, ()>>,
    board: Option<BoardReader>,
    _service: EventService,
}

/// What wakes a group of robots (all of them, or one shard's) and gathers their answers.
struct Fanout<'a> {
    answers: Listener<Ipc>,
    robots: Vec<RobotLink>,
    children: Vec<Pid>,
    /// The stream its robots' bits come from without a coordinator's ([`next_bit`]).
    bits: u64,
    /// Whether a tick sends each robot its observation as a sample (the publisher may
    /// exist with nothing sent on it: [`Legs::observation_port`]).
    send_observations: bool,
    /// Set when this process is to stop (its signal handler): every wait checks it.
    stop: &'a AtomicBool,
    _back: EventService,
    /// Last, so that it outlives the ports above when dropped.
    node: Node<Ipc>,
}

impl<'a> Fanout<'a> {
    /// Makes the services of `robots` (forked as `children`) and their ports, then closes
    /// `go` so that the robots open theirs.
    fn create(
        run: &str,
        robots: Range<u32>,
        children: Vec<Pid>,
        legs: Legs,
        stop: &'a AtomicBool,
        go: OwnedFd,
    ) -> Result<Self> {
        let node = floor_node(run)?;
        let count = robots.len();
        let back = create_event(&node, &back_service(run, robots.start), count, count)?;
        let answers = back
            .listener_builder()
            .create()
            .map_err(|e| err("back listener", e))?;
        let mut links = Vec::with_capacity(count);
        for robot in robots.clone() {
            let service = create_event(&node, &robot_service(run, robot), 1, STOP)?;
            let notifier = service
                .notifier_builder()
                .create()
                .map_err(|e| err("world notifier", e))?;
            links.push(RobotLink {
                notifier,
                observations: sample_publisher(
                    legs.observation_ports(),
                    &node,
                    &observation_service(run, robot),
                )?,
                estimates: sample_subscriber(
                    legs.estimate_samples,
                    &node,
                    &estimate_service(run, robot),
                )?,
                board: legs
                    .estimate_blackboard
                    .then(|| BoardReader::new(create_board(&node, run, robot)?))
                    .transpose()?,
                _service: service,
            });
        }
        // Every robot's read returns.
        drop(go);
        Ok(Self {
            node,
            answers,
            robots: links,
            children,
            bits: 0x9E37_79B9_7F4A_7C15u64 ^ u64::from(robots.start),
            send_observations: legs.observation_samples,
            stop,
            _back: back,
        })
    }

    /// Blocks until every robot has answered `tick` (0: said it is ready); reads the
    /// estimates that came.
    fn gather(&self, tick: u32, what: std::fmt::Arguments) -> Result<()> {
        gather(
            &self.answers,
            self.robots.len() as u32,
            &self.children,
            what,
            self.stop,
            |robot| {
                let Some(link) = self.robots.get(robot) else {
                    return Ok(());
                };
                if let Some(subscriber) = &link.estimates {
                    while subscriber
                        .receive()
                        .map_err(|e| err("receiving an estimate", e))?
                        .is_some()
                    {}
                }
                if let Some(board) = &link.board {
                    let written = board.peek().tick;
                    if written != tick {
                        return Err(format!(
                            "robot {robot}'s blackboard holds tick {written} when it answered {tick}"
                        )
                        .into());
                    }
                }
                Ok(())
            },
        )
    }

    /// One lockstep tick: wakes every robot with its bit (from `bits`, one per robot, or
    /// its own stream), then waits for every answer.
    fn tick(&mut self, tick: u32, bits: Option<&[u8]>) -> Result<()> {
        if bits.is_some_and(|bits| bits.len() != self.robots.len()) {
            return Err(format!("tick {tick}'s bits are not one per robot").into());
        }
        for (i, link) in self.robots.iter().enumerate() {
            let collided = match bits {
                Some(bits) => bits[i],
                None => next_bit(&mut self.bits),
            };
            if let Some(publisher) = link
                .observations
                .as_ref()
                .filter(|_| self.send_observations)
            {
                publisher
                    .send_copy(Observation {
                        tick,
                        collided,
                        ..Observation::default()
                    })
                    .map_err(|e| err("sending an observation", e))?;
            }
            link.notifier
                .notify_with_custom_event_id(EventId::new(robot_wake::next_tick(collided)))
                .map_err(|e| err("waking a robot", e))?;
        }
        self.gather(tick, format_args!("tick {tick}"))
    }

    /// Every robot's estimate on its blackboard, in robot order (none without boards).
    fn estimates(&self) -> impl Iterator<Item = EstimateMsg> + '_ {
        self.robots
            .iter()
            .filter_map(|link| link.board.as_ref().map(BoardReader::peek))
    }

    /// CPU seconds of this process and its robots so far.
    fn cpu_s(&self) -> f64 {
        own_cpu_s()
            + self
                .children
                .iter()
                .map(|&pid| cpu_s(pid.as_raw_nonzero().get()))
                .sum::<f64>()
    }

    /// Tells every robot to exit and reaps them; fails if one of them failed.
    fn stop(&self) -> Result<()> {
        for link in &self.robots {
            let _ = link
                .notifier
                .notify_with_custom_event_id(EventId::new(STOP));
        }
        match reap(&self.children, Reap::Wait) {
            0 => Ok(()),
            failed => Err(format!("{failed} of {} robots failed", self.children.len()).into()),
        }
    }
}

/// Runs `ticks` lockstep ticks of `robots` forked robots over iceoryx2 events only, in run
/// namespace `run`. Up to `shard_size` robots (or any number, if it is 0) are woken by
/// this process itself; more are split into shards of `shard_size`, each a process of its
/// own that forks and wakes its robots when this one tells it a tick has begun, as the
/// runtime's shards do. Call it from a process that holds no iceoryx2 resource and runs
/// one thread (it forks).
///
/// `stop` is what this process's signal handlers set (its forked processes inherit the
/// handlers, each setting its own copy): once it is set, every wait for answers fails
/// with [`STOPPED`], and each waker kills and reaps what it forked, so that the caller can
/// remove the run's files.
pub fn events_only_lockstep(
    run: &str,
    robots: u32,
    ticks: u32,
    legs: Legs,
    work: Option<Work>,
    shard_size: u32,
    stop: &AtomicBool,
) -> Result<FloorRun> {
    if legs.batches && !legs.estimate_blackboard {
        return Err(
            "batches carry the robots' blackboards: they need the estimate blackboard".into(),
        );
    }
    let started = Instant::now();
    let cpu_before = own_cpu_s();
    if shard_size == 0 || robots <= shard_size {
        let (children, go) = fork_robots(run, 0..robots, legs, work)?;
        let mut fanout = match Fanout::create(run, 0..robots, children.clone(), legs, stop, go) {
            Ok(fanout) => fanout,
            Err(e) => {
                reap(&children, Reap::Kill);
                return Err(e);
            }
        };
        // With batches, world, monitor and waker are this one process: each tick's
        // estimates are copied into a batch of its own.
        let mut batch = Vec::new();
        let result = (|| {
            fanout.gather(0, format_args!("every robot's ready"))?;
            let startup_s = started.elapsed().as_secs_f64();
            let startup_cpu_s = fanout.cpu_s() - cpu_before;
            let ticking = Instant::now();
            for tick in 1..=ticks {
                fanout.tick(tick, None)?;
                if legs.batches {
                    batch.clear();
                    batch.extend(fanout.estimates());
                    check_batch(&batch, robots as usize, tick, &"the waker")?;
                }
            }
            Ok(FloorRun {
                updates_per_s: f64::from(robots) * f64::from(ticks)
                    / ticking.elapsed().as_secs_f64(),
                startup_s,
                startup_cpu_s,
            })
        })();
        return match result {
            Ok(run) => fanout.stop().map(|()| run),
            Err(e) => {
                reap(&children, Reap::Kill);
                Err(e)
            }
        };
    }
    let shards = robots.div_ceil(shard_size);
    // Each shard writes the CPU seconds of its start-up here, as 8 bytes (atomic in a pipe).
    let (read, write) = rustix::pipe::pipe().map_err(|e| err("the shards' report pipe", e))?;
    let read = Cell::new(Some(read));
    let children = fork_each(0..shards, |shard| {
        drop(read.take());
        let group = shard_group(shard, shard_size, robots);
        shard_main(run, shard, group, legs, work, write.as_fd(), stop).map_err(|e| e.to_string())
    })?;
    drop(write);
    let read = read.take().expect("the parent's reading end");
    let result = coordinate(
        run,
        Plan {
            robots,
            shard_size,
            ticks,
            batches: legs.batches,
        },
        &children,
        read.as_fd(),
        (started, cpu_before),
        stop,
    );
    let failed = reap(
        &children,
        if result.is_err() {
            Reap::Kill
        } else {
            Reap::Wait
        },
    );
    drop(read);
    match result {
        Ok(_) if failed > 0 => Err(format!("{failed} of {shards} shards failed").into()),
        result => result,
    }
}

/// A floor shard: forks and wakes its robots `group`, one tick each time the coordinator
/// says so, and reports the CPU seconds of its start-up on `report`.
fn shard_main(
    run: &str,
    shard: u32,
    group: Range<u32>,
    legs: Legs,
    work: Option<Work>,
    report: BorrowedFd,
    stop: &AtomicBool,
) -> Result<()> {
    let (children, go) = fork_robots(run, group.clone(), legs, work)?;
    let result = (|| {
        let mut fanout = Fanout::create(run, group, children.clone(), legs, stop, go)?;
        fanout.gather(0, format_args!("every robot's ready"))?;
        let cpu = fanout.cpu_s().to_ne_bytes();
        if rustix::io::write(report, &cpu) != Ok(cpu.len()) {
            return Err("reporting the start-up".into());
        }
        let ticks = open_event(&fanout.node, &shard_service(run, shard))?
            .listener_builder()
            .create()
            .map_err(|e| err("shard listener", e))?;
        let done = open_event(&fanout.node, &shards_back_service(run))?
            .notifier_builder()
            .create()
            .map_err(|e| err("shard notifier", e))?;
        let batches = legs
            .batches
            .then(|| -> Result<_> {
                Ok((
                    slice_subscriber::<u8>(&fanout.node, &bits_service(run, shard))?,
                    slice_publisher::<EstimateMsg>(
                        &fanout.node,
                        &batch_service(run, shard),
                        fanout.robots.len(),
                    )?,
                ))
            })
            .transpose()?;
        let me = EventId::new(shard as usize);
        done.notify_with_custom_event_id(me)
            .map_err(|e| err("ready", e))?;
        let mut tick = 0;
        let mut heard = Instant::now();
        let mut last_id = 0;
        loop {
            if stop.load(Ordering::SeqCst) {
                return Err(STOPPED.into());
            }
            let Some(begun) = wait_for_starts(&ticks, &mut last_id)? else {
                return fanout.stop();
            };
            if begun == 0 && heard.elapsed() > PATIENCE {
                return Err("the coordinator fell silent".into());
            }
            for _ in 0..begun {
                heard = Instant::now();
                tick += 1;
                match &batches {
                    Some((bits, batch)) => {
                        let Some(sample) = bits.receive().map_err(|e| err("receiving bits", e))?
                        else {
                            return Err(format!("tick {tick} began without its bits").into());
                        };
                        fanout.tick(tick, Some(sample.payload()))?;
                        drop(sample);
                        let estimates = batch
                            .loan_slice_uninit(fanout.robots.len())
                            .map_err(|e| err("loaning a batch", e))?;
                        let mut from_boards = fanout.estimates();
                        estimates
                            .write_from_fn(|_| {
                                from_boards
                                    .next()
                                    .unwrap_or_else(|| EstimateMsg::missing(u32::MAX, 0))
                            })
                            .send()
                            .map_err(|e| err("sending a batch", e))?;
                    }
                    None => fanout.tick(tick, None)?,
                }
                done.notify_with_custom_event_id(me)
                    .map_err(|e| err("tick done", e))?;
            }
        }
    })();
    if result.is_err() {
        reap(&children, Reap::Kill);
    }
    result
}

/// What a sharded floor's coordinator runs.
#[derive(Debug, Clone, Copy)]
struct Plan {
    robots: u32,
    shard_size: u32,
    ticks: u32,
    /// [`Legs::batches`].
    batches: bool,
}

/// The coordinator of a sharded floor: starts each tick on every shard (with
/// [`Legs::batches`], sending it its robots' bits first) and waits until every shard is
/// done (with batches, reading its estimates). `report` carries the
/// shards' start-up CPU seconds; `start` is when the start-up began and this process's CPU
/// seconds then.
fn coordinate(
    run: &str,
    Plan {
        robots,
        shard_size,
        ticks,
        batches,
    }: Plan,
    shards: &[Pid],
    report: BorrowedFd,
    (started, cpu_before): (Instant, f64),
    stop: &AtomicBool,
) -> Result<FloorRun> {
    let node = floor_node(run)?;
    let count = shards.len();
    let back = create_event(&node, &shards_back_service(run), count, count)?;
    let answers = back
        .listener_builder()
        .create()
        .map_err(|e| err("shards' listener", e))?;
    let mut starts = Vec::with_capacity(count);
    for shard in 0..count as u32 {
        let service = create_event(&node, &shard_service(run, shard), 1, STOP)?;
        let notifier = service
            .notifier_builder()
            .create()
            .map_err(|e| err("coordinator notifier", e))?;
        starts.push((notifier, service));
    }
    let group = |shard: usize| shard_group(shard as u32, shard_size, robots).len();
    let mut links = Vec::new();
    if batches {
        for shard in 0..count {
            links.push((
                slice_publisher::<u8>(&node, &bits_service(run, shard as u32), group(shard))?,
                slice_subscriber::<EstimateMsg>(&node, &batch_service(run, shard as u32))?,
            ));
        }
    }
    // The world's bits ([`next_bit`]).
    let mut stream = 0x2545_F491_4F6C_DD1Du64;
    gather(
        &answers,
        count as u32,
        shards,
        format_args!("every shard's ready"),
        stop,
        |_| Ok(()),
    )?;
    let startup_s = started.elapsed().as_secs_f64();
    let mut startup_cpu_s = own_cpu_s() - cpu_before;
    for _ in 0..count {
        let mut bytes = [0u8; 8];
        if rustix::io::read(report, &mut bytes) != Ok(8) {
            return Err("a shard did not report its start-up".into());
        }
        startup_cpu_s += f64::from_ne_bytes(bytes);
    }
    let ticking = Instant::now();
    for tick in 1..=ticks {
        for (shard, (notifier, _)) in starts.iter().enumerate() {
            if let Some((publisher, _)) = links.get(shard) {
                publisher
                    .loan_slice_uninit(group(shard))
                    .map_err(|e| err("loaning bits", e))?
                    .write_from_fn(|_| next_bit(&mut stream))
                    .send()
                    .map_err(|e| err("sending bits", e))?;
            }
            notifier
                .notify_with_custom_event_id(EventId::new(TICK))
                .map_err(|e| err("starting a tick", e))?;
        }
        gather(
            &answers,
            count as u32,
            shards,
            format_args!("tick {tick}"),
            stop,
            |_| Ok(()),
        )?;
        for (shard, (_, subscriber)) in links.iter().enumerate() {
            let Some(batch) = subscriber
                .receive()
                .map_err(|e| err("receiving a batch", e))?
            else {
                return Err(format!("shard {shard} answered tick {tick} without its batch").into());
            };
            check_batch(
                batch.payload(),
                group(shard),
                tick,
                &format_args!("shard {shard}"),
            )?;
        }
    }
    let elapsed = ticking.elapsed().as_secs_f64();
    for (notifier, _) in &starts {
        let _ = notifier.notify_with_custom_event_id(EventId::new(STOP));
    }
    Ok(FloorRun {
        updates_per_s: f64::from(robots) * f64::from(ticks) / elapsed,
        startup_s,
        startup_cpu_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_batch_is_accepted_only_with_every_robots_estimate_of_its_tick() {
        let batch: Vec<_> = (0..4).map(|r| EstimateMsg::missing(r, 7)).collect();
        assert!(check_batch(&batch, 4, 7, &"shard 0").is_ok());
        let short = check_batch(&batch[..3], 4, 7, &"shard 0").unwrap_err();
        assert_eq!(
            short.to_string(),
            "shard 0's batch of tick 7 holds 3 estimates of 4"
        );
        let mut stale = batch.clone();
        stale[2].tick = 6;
        let stale = check_batch(&stale, 4, 7, &"shard 1").unwrap_err();
        assert_eq!(
            stale.to_string(),
            "shard 1's batch of tick 7 holds robot 2's estimate of tick 6"
        );
    }
}
