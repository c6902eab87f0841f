//! The iceoryx2 transport of a swarm run: one typed set of ports per process kind (world,
//! robot, monitor), built from the contract of `swarm_wire`: its message types, service
//! names and settings.
//!
//! Everything that knows about iceoryx2 lives here; the process shells only call these
//! ports. The second transport, zenoh between hosts, is [`gateway`] (feature `zenoh`).
//!
//! Services are opened with `open_or_create` and identical settings on every side, so the
//! processes of a run may start in any order. All service limits are derived from the swarm
//! size and the pacing window, which is what guarantees that no buffer ever overflows.
#![warn(missing_docs)]

use std::time::Duration;

use iceoryx2::port::listener::{Listener, ListenerWaitError};
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use iceoryx2::service::builder::publish_subscribe::Builder as PubSubBuilder;
pub use swarm_wire::Limits;
use swarm_wire::settings::{ChannelSettings, EventSettings};
use swarm_wire::{
    EstimateBatchHeader, EstimateMsg, Observation, Progress, RobotTruth, ShardBitsHeader,
    TruthHeader, services,
};

pub mod cleanup;
#[cfg(feature = "zenoh")]
pub mod gateway;

/// The iceoryx2 service type of every port of a run.
pub type Ipc = ipc::Service;

/// What can go wrong in the transport, with what it was doing.
pub type Error = Box<dyn std::error::Error + Send + Sync>;
type Result<T> = std::result::Result<T, Error>;

fn err(context: impl std::fmt::Display, e: impl std::fmt::Debug) -> Error {
    format!("{context}: {e:?}").into()
}

/// iceoryx2 file-name prefix of a run: every shared-memory segment and file of the run
/// starts with it, which keeps concurrent runs apart and makes their leftovers findable.
pub fn run_prefix(run: &str) -> String {
    format!("swarm_{run}_")
}

/// Directory holding a run's iceoryx2 node and service files: on tmpfs, next to its
/// shared-memory segments. (iceoryx2's default, `/tmp/iceoryx2`, is on disk here, and
/// creating thousands of small files there dominated start-up.)
pub fn run_root(run: &str) -> String {
    format!("/dev/shm/{}root/", run_prefix(run))
}

/// Configuration of a run's iceoryx2 namespace: its own file prefix and root directory.
/// Dead-node clean-up on node creation and destruction is off: with thousands of robots it
/// scans every node each time, which makes start-up and shut-down grow super-linearly. The
/// launcher cleans once instead.
pub fn run_config(run: &str) -> Result<Config> {
    let mut config = Config::default();
    config.global.prefix =
        FileName::new(run_prefix(run).as_bytes()).map_err(|e| err("run id", e))?;
    config
        .global
        .set_root_path(&Path::new(run_root(run).as_bytes()).map_err(|e| err("run root", e))?);
    config.global.node.cleanup_dead_nodes_on_creation = false;
    config.global.node.cleanup_dead_nodes_on_destruction = false;
    config.global.service.cleanup_dead_nodes_on_open = false;
    Ok(config)
}

/// Silences iceoryx2's own log below warnings ("No config file was loaded" on every start).
pub fn quiet_iceoryx_log() {
    set_log_level(LogLevel::Warn);
}

fn node(run: &str, name: &str) -> Result<Node<Ipc>> {
    let config = run_config(run)?;
    NodeBuilder::new()
        .name(&NodeName::new(name).map_err(|e| err("node name", e))?)
        .config(&config)
        .signal_handling_mode(SignalHandlingMode::Disabled)
        .create::<Ipc>()
        .map_err(|e| err(format!("creating node {name}"), e))
}

fn service_name(name: &str) -> Result<ServiceName> {
    ServiceName::new(name).map_err(|e| err(format!("service name {name}"), e))
}

pub use swarm_wire::settings::{MAX_ESTIMATES_PER_SAMPLE, MAX_OBSERVATIONS_PER_SAMPLE};

/// A publish-subscribe service of the run with payload `T` and user header `H`.
type Channel<T, H = ()> =
    iceoryx2::service::port_factory::publish_subscribe::PortFactory<Ipc, T, H>;

/// A publish-subscribe builder with `settings` (from the wire contract).
fn with_settings<P: std::fmt::Debug + IceoryxSend + ?Sized, H: std::fmt::Debug + ZeroCopySend>(
    builder: PubSubBuilder<P, H, Ipc>,
    settings: ChannelSettings,
) -> PubSubBuilder<P, H, Ipc> {
    builder
        .max_publishers(settings.max_publishers)
        .max_subscribers(settings.max_subscribers)
        .max_nodes(settings.max_nodes)
        .history_size(settings.history)
        .subscriber_max_buffer_size(settings.buffer)
        .enable_safe_overflow(settings.overwrite_oldest)
}

fn collision_service(
    node: &Node<Ipc>,
    run: &str,
    robot: u32,
    limits: Limits,
) -> Result<Channel<[Observation]>> {
    with_settings(
        node.service_builder(&service_name(&services::collision(run, robot))?)
            .publish_subscribe::<[Observation]>(),
        limits.downstream_channel(),
    )
    .open_or_create()
    .map_err(|e| err(format!("collision service of robot {robot}"), e))
}

fn estimate_service(
    node: &Node<Ipc>,
    run: &str,
    robot: u32,
    limits: Limits,
) -> Result<Channel<[EstimateMsg]>> {
    with_settings(
        node.service_builder(&service_name(&services::estimate(run, robot))?)
            .publish_subscribe::<[EstimateMsg]>(),
        limits.upstream_channel(),
    )
    .open_or_create()
    .map_err(|e| err(format!("estimate service of robot {robot}"), e))
}

fn event_service(
    node: &Node<Ipc>,
    name: &str,
    settings: EventSettings,
) -> Result<iceoryx2::service::port_factory::event::PortFactory<Ipc>> {
    node.service_builder(&service_name(name)?)
        .event()
        .max_notifiers(settings.max_notifiers)
        .max_listeners(settings.max_listeners)
        .max_nodes(settings.max_nodes)
        .event_id_max_value(settings.max_event_id)
        .disable_notifier_created_event()
        .disable_notifier_dropped_event()
        .disable_notifier_dead_event()
        .open_or_create()
        .map_err(|e| err(format!("event service {name}"), e))
}

/// Blocks on `listener` until notified or `timeout`; `Ok(false)` on timeout. A signal that
/// interrupts the wait (SIGTERM, or SIGCONT after a stop) is a spurious wake-up, not an
/// error: callers look at their stop flag after every wait.
fn wait_on(listener: &Listener<Ipc>, timeout: Duration) -> Result<bool> {
    match listener.timed_wait(|_| {}, timeout) {
        Ok(woken) => Ok(woken > 0),
        Err(ListenerWaitError::InterruptSignal) => Ok(false),
        Err(e) => Err(err("waiting for an event", e)),
    }
}

/// A publisher of slices of up to `max_len` items.
fn slice_publisher<T: std::fmt::Debug + ZeroCopySend>(
    factory: &Channel<[T]>,
    max_len: usize,
) -> Result<Publisher<Ipc, [T], ()>> {
    factory
        .publisher_builder()
        .initial_max_slice_len(max_len)
        .backpressure_strategy(BackpressureStrategy::DiscardData)
        .create()
        .map_err(|e| err("creating publisher", e))
}

/// Sends `items` on `publisher` in samples of at most `per_sample` items; `Ok(false)` if a
/// sample reached no subscriber.
fn send_in_slices<T: std::fmt::Debug + ZeroCopySend + Copy>(
    publisher: &Publisher<Ipc, [T], ()>,
    items: &[T],
    per_sample: usize,
    what: impl Fn() -> String,
) -> Result<bool> {
    let mut reached_all = true;
    for chunk in items.chunks(per_sample.max(1)) {
        let sample = publisher
            .loan_slice_uninit(chunk.len())
            .map_err(|e| err(format!("loaning {}", what()), e))?;
        let reached = sample
            .write_from_slice(chunk)
            .send()
            .map_err(|e| err(what(), e))?;
        reached_all &= reached > 0;
    }
    Ok(reached_all)
}

/// Calls `f` for every tick of bits waiting on `subscriber`.
fn drain_bits_on(
    subscriber: &Subscriber<Ipc, [u8], ShardBitsHeader>,
    mut f: impl FnMut(&ShardBitsHeader, &[u8]),
) -> Result<usize> {
    let mut count = 0;
    while let Some(sample) = subscriber.receive().map_err(|e| err("receiving bits", e))? {
        f(sample.user_header(), sample.payload());
        count += 1;
    }
    Ok(count)
}

/// Publishes one tick's batch of a shard to the monitor and wakes it.
fn publish_batch_on(
    publisher: &Publisher<Ipc, [EstimateMsg], EstimateBatchHeader>,
    monitor_wake: &Notifier<Ipc>,
    header: EstimateBatchHeader,
    batch: &[EstimateMsg],
) -> Result<()> {
    let mut sample = publisher
        .loan_slice_uninit(batch.len())
        .map_err(|e| err("loaning estimate batch", e))?;
    *sample.user_header_mut() = header;
    let reached = sample
        .write_from_slice(batch)
        .send()
        .map_err(|e| err("sending estimate batch", e))?;
    if reached == 0 {
        return Err(format!("batch of tick {} reached no monitor", header.tick).into());
    }
    monitor_wake
        .notify()
        .map_err(|e| err("waking monitor", e))?;
    Ok(())
}

/// Calls `f` for every batch waiting on `subscribers` (shards `first_shard..`), in order.
fn drain_batches_on(
    subscribers: &[Subscriber<Ipc, [EstimateMsg], EstimateBatchHeader>],
    first_shard: u32,
    mut f: impl FnMut(&EstimateBatchHeader, &[EstimateMsg]),
) -> Result<usize> {
    let mut count = 0;
    for (i, subscriber) in subscribers.iter().enumerate() {
        while let Some(sample) = subscriber.receive().map_err(|e| {
            err(
                format!("receiving batch of shard {}", first_shard + i as u32),
                e,
            )
        })? {
            f(sample.user_header(), sample.payload());
            count += 1;
        }
    }
    Ok(count)
}

/// The two ends of a shard's bits service.
type BitsPublisher = Publisher<Ipc, [u8], ShardBitsHeader>;
type BitsSubscriber = Subscriber<Ipc, [u8], ShardBitsHeader>;

/// What sends a shard its bits and wakes it: the bits publisher and the shard's wake-up
/// notifier (the world's side, or a gateway standing in for the world).
struct ShardOutbox {
    shard: u32,
    bits: BitsPublisher,
    wake: Notifier<Ipc>,
    /// The event id of the world on the shard's wake-up event (one past its last robot).
    world_id: usize,
}

impl ShardOutbox {
    fn create(node: &Node<Ipc>, run: &str, shard: u32, limits: Limits) -> Result<Self> {
        let robots = limits.shard_robots(shard).len();
        let bits = shard_bits_service(node, run, shard, limits)?
            .publisher_builder()
            .initial_max_slice_len(robots)
            .backpressure_strategy(BackpressureStrategy::DiscardData)
            .create()
            .map_err(|e| err(format!("bits publisher of shard {shard}"), e))?;
        let wake = shard_wake_service(node, run, shard, limits)?
            .notifier_builder()
            .create()
            .map_err(|e| err("shard wake notifier", e))?;
        Ok(Self {
            shard,
            bits,
            wake,
            world_id: limits.world_event_id(shard),
        })
    }

    /// Sends one tick of `bits` with `header`; `Ok(false)` if it reached no shard process.
    fn send(&self, header: ShardBitsHeader, bits: &[u8]) -> Result<bool> {
        let shard = self.shard;
        let mut sample = self
            .bits
            .loan_slice_uninit(bits.len())
            .map_err(|e| err(format!("loaning bits sample of shard {shard}"), e))?;
        *sample.user_header_mut() = header;
        let reached = sample
            .write_from_slice(bits)
            .send()
            .map_err(|e| err(format!("bits to shard {shard}"), e))?;
        Ok(reached > 0)
    }

    /// Wakes the shard to read what it was sent.
    fn wake(&self) -> Result<()> {
        self.wake
            .notify_with_custom_event_id(EventId::new(self.world_id))
            .map_err(|e| err(format!("waking shard {}", self.shard), e))?;
        Ok(())
    }
}

/// The item of shard `shard` in `items`, which hold shards `first..` in order.
fn of_shard<T>(items: &[T], first: u32, shard: u32) -> Option<&T> {
    shard.checked_sub(first).and_then(|i| items.get(i as usize))
}

/// The notifier every shard (or stand-in) and the world wake the monitor with.
fn monitor_notifier(node: &Node<Ipc>, run: &str, limits: Limits) -> Result<Notifier<Ipc>> {
    monitor_wake_service(node, run, limits)?
        .notifier_builder()
        .create()
        .map_err(|e| err("monitor wake notifier", e))
}

/// The monitor's wake-up listener (the monitor's, or a gateway standing in for it).
fn monitor_listener(node: &Node<Ipc>, run: &str, limits: Limits) -> Result<Listener<Ipc>> {
    monitor_wake_service(node, run, limits)?
        .listener_builder()
        .create()
        .map_err(|e| err("monitor wake listener", e))
}

/// What receives `shard`'s bits and wake-ups: the bits subscriber and the shard's wake-up
/// listener (the shard's side, or a gateway standing in for the shard).
fn shard_inbox(
    node: &Node<Ipc>,
    run: &str,
    shard: u32,
    limits: Limits,
) -> Result<(BitsSubscriber, Listener<Ipc>)> {
    let bits = shard_bits_service(node, run, shard, limits)?
        .subscriber_builder()
        .buffer_size(limits.downstream_channel().buffer)
        .create()
        .map_err(|e| err("bits subscriber", e))?;
    let wake = shard_wake_service(node, run, shard, limits)?
        .listener_builder()
        .create()
        .map_err(|e| err("shard wake listener", e))?;
    Ok((bits, wake))
}

/// Creates the estimate-batch publisher of `shard` (the shard's side, or a stand-in).
fn batch_publisher(
    node: &Node<Ipc>,
    run: &str,
    shard: u32,
    limits: Limits,
) -> Result<Publisher<Ipc, [EstimateMsg], EstimateBatchHeader>> {
    shard_estimates_service(node, run, shard, limits)?
        .publisher_builder()
        .initial_max_slice_len(limits.shard_robots(shard).len())
        .backpressure_strategy(BackpressureStrategy::DiscardData)
        .create()
        .map_err(|e| err(format!("batch publisher of shard {shard}"), e))
}

/// Creates the estimate-batch subscriber of `shard` (the monitor's side, or a stand-in).
fn batch_subscriber(
    node: &Node<Ipc>,
    run: &str,
    shard: u32,
    limits: Limits,
) -> Result<Subscriber<Ipc, [EstimateMsg], EstimateBatchHeader>> {
    shard_estimates_service(node, run, shard, limits)?
        .subscriber_builder()
        .buffer_size(limits.upstream_channel().buffer)
        .create()
        .map_err(|e| err(format!("batch subscriber of shard {shard}"), e))
}

/// The world's ports: one bits publisher and one wake-up notifier per shard, the truth
/// publisher, and the progress subscriber with its wake-up listener. Nothing per robot.
pub struct WorldPorts {
    _node: Node<Ipc>,
    shards: Vec<ShardOutbox>,
    truth: Publisher<Ipc, [RobotTruth], TruthHeader>,
    monitor_wake: Notifier<Ipc>,
    progress: Subscriber<Ipc, Progress, ()>,
    wake: Listener<Ipc>,
}

impl WorldPorts {
    /// Creates the world's ports in run `run`.
    pub fn create(run: &str, limits: Limits) -> Result<Self> {
        let node = node(run, "world")?;
        let shards = (0..limits.shards())
            .map(|shard| ShardOutbox::create(&node, run, shard, limits))
            .collect::<Result<_>>()?;
        let truth = truth_service(&node, run, limits)?
            .publisher_builder()
            .initial_max_slice_len(limits.robots as usize)
            .backpressure_strategy(BackpressureStrategy::DiscardData)
            .create()
            .map_err(|e| err("truth publisher", e))?;
        let monitor_wake = monitor_notifier(&node, run, limits)?;
        let progress = progress_service(&node, run, limits)?
            .subscriber_builder()
            .create()
            .map_err(|e| err("progress subscriber", e))?;
        let wake = event_service(&node, &services::world_wake(run), limits.single_wake())?
            .listener_builder()
            .create()
            .map_err(|e| err("world wake listener", e))?;
        Ok(Self {
            _node: node,
            shards,
            truth,
            monitor_wake,
            progress,
            wake,
        })
    }

    /// Sends shard `shard` the bits of its robots for one tick; `Ok(false)` if it reached
    /// no shard process.
    pub fn send_bits(&self, shard: u32, header: ShardBitsHeader, bits: &[u8]) -> Result<bool> {
        self.shards[shard as usize].send(header, bits)
    }

    /// Wakes shard `shard` to read what it was sent.
    pub fn wake_shard(&self, shard: u32) -> Result<()> {
        self.shards[shard as usize].wake()
    }

    /// Publishes the truth of a tick to the monitor and wakes it.
    pub fn publish_truth(&self, header: TruthHeader, truth: &[RobotTruth]) -> Result<()> {
        let mut sample = self
            .truth
            .loan_slice_uninit(truth.len())
            .map_err(|e| err("loaning truth sample", e))?;
        *sample.user_header_mut() = header;
        let sample = sample.write_from_slice(truth);
        let reached = sample.send().map_err(|e| err("sending truth", e))?;
        if reached == 0 {
            return Err(format!("truth of tick {} reached no monitor", header.tick).into());
        }
        self.monitor_wake
            .notify()
            .map_err(|e| err("waking monitor", e))?;
        Ok(())
    }

    /// The newest progress the monitor published, if any arrived since the last call.
    pub fn latest_progress(&self) -> Result<Option<Progress>> {
        let mut latest = None;
        while let Some(sample) = self
            .progress
            .receive()
            .map_err(|e| err("receiving progress", e))?
        {
            latest = Some(*sample);
        }
        Ok(latest)
    }

    /// Blocks until the monitor signals progress or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }
}

fn shard_bits_service(
    node: &Node<Ipc>,
    run: &str,
    shard: u32,
    limits: Limits,
) -> Result<Channel<[u8], ShardBitsHeader>> {
    with_settings(
        node.service_builder(&service_name(&services::shard_bits(run, shard))?)
            .publish_subscribe::<[u8]>()
            .user_header::<ShardBitsHeader>(),
        limits.downstream_channel(),
    )
    .open_or_create()
    .map_err(|e| err(format!("bits service of shard {shard}"), e))
}

/// The shard's wake-up event. Robots notify it with their index in the shard as event id
/// and the world with the id one past the last robot, so the shard reads only the
/// subscribers that have something.
fn shard_wake_service(
    node: &Node<Ipc>,
    run: &str,
    shard: u32,
    limits: Limits,
) -> Result<iceoryx2::service::port_factory::event::PortFactory<Ipc>> {
    event_service(
        node,
        &services::shard_wake(run, shard),
        limits.shard_wake(shard),
    )
}

/// What woke a shard: the world (new bits), or robots (by index in the shard).
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct ShardWake {
    /// The world sent bits.
    pub world: bool,
    /// Robots (by index in the shard) that sent estimates.
    pub robots: Vec<usize>,
    /// The wait timed out (or was interrupted): nothing named, look at everything.
    pub timed_out: bool,
}

fn shard_estimates_service(
    node: &Node<Ipc>,
    run: &str,
    shard: u32,
    limits: Limits,
) -> Result<Channel<[EstimateMsg], EstimateBatchHeader>> {
    // At most the hello batch and `window` tick batches are outstanding.
    with_settings(
        node.service_builder(&service_name(&services::shard_estimates(run, shard))?)
            .publish_subscribe::<[EstimateMsg]>()
            .user_header::<EstimateBatchHeader>(),
        limits.upstream_channel(),
    )
    .open_or_create()
    .map_err(|e| err(format!("estimates service of shard {shard}"), e))
}

fn truth_service(
    node: &Node<Ipc>,
    run: &str,
    limits: Limits,
) -> Result<Channel<[RobotTruth], TruthHeader>> {
    with_settings(
        node.service_builder(&service_name(&services::truth(run))?)
            .publish_subscribe::<[RobotTruth]>()
            .user_header::<TruthHeader>(),
        limits.upstream_channel(),
    )
    .open_or_create()
    .map_err(|e| err("truth service", e))
}

fn progress_service(node: &Node<Ipc>, run: &str, limits: Limits) -> Result<Channel<Progress>> {
    with_settings(
        node.service_builder(&service_name(&services::progress(run))?)
            .publish_subscribe::<Progress>(),
        limits.progress_channel(),
    )
    .open_or_create()
    .map_err(|e| err("progress service", e))
}

fn monitor_wake_service(
    node: &Node<Ipc>,
    run: &str,
    limits: Limits,
) -> Result<iceoryx2::service::port_factory::event::PortFactory<Ipc>> {
    event_service(node, &services::monitor_wake(run), limits.monitor_wake())
}

/// A robot's ports: its own collision subscriber and wake-up listener, its own estimate
/// publisher, and a notifier to wake its shard. Nothing that reaches another robot.
pub struct RobotPorts {
    _node: Node<Ipc>,
    collision: Subscriber<Ipc, [Observation], ()>,
    wake: Listener<Ipc>,
    estimate: Publisher<Ipc, [EstimateMsg], ()>,
    estimates_per_sample: usize,
    shard_wake: Notifier<Ipc>,
    /// This robot's index in its shard: the event id it wakes the shard with.
    index_in_shard: usize,
}

impl RobotPorts {
    /// Opens robot `robot`'s ports in run `run`.
    pub fn open(run: &str, robot: u32, limits: Limits) -> Result<Self> {
        let node = node(run, &format!("robot-{robot}"))?;
        let collision = collision_service(&node, run, robot, limits)?
            .subscriber_builder()
            .buffer_size(limits.downstream_channel().buffer)
            .create()
            .map_err(|e| err("collision subscriber", e))?;
        let wake = event_service(
            &node,
            &services::robot_wake(run, robot),
            limits.single_wake(),
        )?
        .listener_builder()
        .create()
        .map_err(|e| err("robot wake listener", e))?;
        let estimate = slice_publisher(
            &estimate_service(&node, run, robot, limits)?,
            limits.estimates_per_sample(),
        )?;
        let shard_wake = shard_wake_service(&node, run, limits.shard_of(robot), limits)?
            .notifier_builder()
            .create()
            .map_err(|e| err("shard wake notifier", e))?;
        Ok(Self {
            _node: node,
            collision,
            wake,
            estimate,
            estimates_per_sample: limits.estimates_per_sample(),
            shard_wake,
            index_in_shard: limits.robot_event_id(robot),
        })
    }

    /// Appends every unread observation to `into`, in tick order.
    pub fn receive(&self, into: &mut Vec<Observation>) -> Result<()> {
        while let Some(sample) = self
            .collision
            .receive()
            .map_err(|e| err("receiving observations", e))?
        {
            into.extend_from_slice(sample.payload());
        }
        Ok(())
    }

    /// Publishes estimates, a few per sample; `Ok(false)` if one reached no shard.
    pub fn publish(&self, estimates: &[EstimateMsg]) -> Result<bool> {
        send_in_slices(&self.estimate, estimates, self.estimates_per_sample, || {
            "estimates".to_string()
        })
    }

    /// Wakes the robot's shard to collect what it published.
    pub fn wake_shard(&self) -> Result<()> {
        self.shard_wake
            .notify_with_custom_event_id(EventId::new(self.index_in_shard))
            .map_err(|e| err("waking shard", e))?;
        Ok(())
    }

    /// Blocks in the OS until its shard wakes this robot or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }
}

/// A shard's ports: the bits subscriber from the world and its wake-up listener; per robot
/// of the shard, the collision publisher, the robot's wake-up notifier and the estimate
/// subscriber; and the batch publisher to the monitor with the monitor's wake-up notifier.
pub struct ShardPorts {
    _node: Node<Ipc>,
    first_robot: u32,
    bits: Subscriber<Ipc, [u8], ShardBitsHeader>,
    wake: Listener<Ipc>,
    collision: Vec<Publisher<Ipc, [Observation], ()>>,
    observations_per_sample: usize,
    robot_wake: Vec<Notifier<Ipc>>,
    estimates: Vec<Subscriber<Ipc, [EstimateMsg], ()>>,
    batch: Publisher<Ipc, [EstimateMsg], EstimateBatchHeader>,
    monitor_wake: Notifier<Ipc>,
}

impl ShardPorts {
    /// Creates shard `shard`'s ports in run `run`.
    pub fn create(run: &str, shard: u32, limits: Limits) -> Result<Self> {
        let node = node(run, &format!("shard-{shard}"))?;
        let robots = limits.shard_robots(shard);
        let mut collision = Vec::with_capacity(robots.len());
        let mut robot_wake = Vec::with_capacity(robots.len());
        let mut estimates = Vec::with_capacity(robots.len());
        for robot in robots.clone() {
            collision.push(slice_publisher(
                &collision_service(&node, run, robot, limits)?,
                limits.observations_per_sample(),
            )?);
            robot_wake.push(
                event_service(
                    &node,
                    &services::robot_wake(run, robot),
                    limits.single_wake(),
                )?
                .notifier_builder()
                .create()
                .map_err(|e| err("robot wake notifier", e))?,
            );
            estimates.push(
                estimate_service(&node, run, robot, limits)?
                    .subscriber_builder()
                    .buffer_size(limits.upstream_channel().buffer)
                    .create()
                    .map_err(|e| err(format!("estimate subscriber of robot {robot}"), e))?,
            );
        }
        let (bits, wake) = shard_inbox(&node, run, shard, limits)?;
        let batch = batch_publisher(&node, run, shard, limits)?;
        let monitor_wake = monitor_notifier(&node, run, limits)?;
        Ok(Self {
            _node: node,
            first_robot: robots.start,
            bits,
            wake,
            collision,
            observations_per_sample: limits.observations_per_sample(),
            robot_wake,
            estimates,
            batch,
            monitor_wake,
        })
    }

    /// Calls `f` for every tick of bits waiting from the world.
    pub fn drain_bits(&self, f: impl FnMut(&ShardBitsHeader, &[u8])) -> Result<usize> {
        drain_bits_on(&self.bits, f)
    }

    /// Sends robot `robot` (a global index) its observations of one or more ticks, as few
    /// samples as the sample size allows; `Ok(false)` if they reached no robot process.
    pub fn send_observations(&self, robot: u32, observations: &[Observation]) -> Result<bool> {
        send_in_slices(
            &self.collision[(robot - self.first_robot) as usize],
            observations,
            self.observations_per_sample,
            || format!("observations to robot {robot}"),
        )
    }

    /// Opens the connections to every robot's collision subscriber and wake-up listener now
    /// (iceoryx2 opens them on first use otherwise), so their cost is paid at start-up and
    /// not by the first ticks.
    pub fn connect_robots(&self) -> Result<()> {
        use iceoryx2::port::update_connections::UpdateConnections;
        for (i, (publisher, notifier)) in self.collision.iter().zip(&self.robot_wake).enumerate() {
            let robot = self.first_robot + i as u32;
            publisher
                .update_connections()
                .map_err(|e| err(format!("connecting to robot {robot}"), e))?;
            notifier
                .update_connections()
                .map_err(|e| err(format!("connecting to robot {robot}'s wake-up"), e))?;
        }
        Ok(())
    }

    /// Wakes robot `robot` (a global index) to read its observations.
    pub fn wake_robot(&self, robot: u32) -> Result<()> {
        self.robot_wake[(robot - self.first_robot) as usize]
            .notify()
            .map_err(|e| err(format!("waking robot {robot}"), e))?;
        Ok(())
    }

    /// Calls `f` for every estimate waiting from the shard's robots `robots` (indices in
    /// the shard), or from all of them if `None`.
    pub fn drain_estimates(
        &self,
        robots: Option<&[usize]>,
        mut f: impl FnMut(&EstimateMsg),
    ) -> Result<usize> {
        let mut count = 0;
        let mut drain = |i: usize| -> Result<()> {
            while let Some(sample) = self.estimates[i].receive().map_err(|e| {
                err(
                    format!(
                        "receiving estimate of robot {}",
                        self.first_robot + i as u32
                    ),
                    e,
                )
            })? {
                for estimate in sample.payload() {
                    f(estimate);
                    count += 1;
                }
            }
            Ok(())
        };
        match robots {
            Some(list) => list.iter().try_for_each(|&i| drain(i))?,
            None => (0..self.estimates.len()).try_for_each(&mut drain)?,
        }
        Ok(count)
    }

    /// Publishes one tick's batch of estimates to the monitor and wakes it.
    pub fn publish_batch(&self, header: EstimateBatchHeader, batch: &[EstimateMsg]) -> Result<()> {
        publish_batch_on(&self.batch, &self.monitor_wake, header, batch)
    }

    /// Blocks until the world or a robot wakes the shard, or `timeout` passes, and says who.
    pub fn wait(&self, timeout: Duration, woke: &mut ShardWake) -> Result<()> {
        woke.world = false;
        woke.robots.clear();
        let robots = self.estimates.len();
        let result = self.wake.timed_wait(
            |activation| {
                let id = activation.id.as_value();
                if id >= robots {
                    woke.world = true;
                } else {
                    woke.robots.push(id);
                }
            },
            timeout,
        );
        match result {
            Ok(n) => woke.timed_out = n == 0,
            Err(ListenerWaitError::InterruptSignal) => woke.timed_out = true,
            Err(e) => return Err(err("waiting for an event", e)),
        }
        Ok(())
    }
}

/// The monitor's ports: one estimate-batch subscriber per shard, the truth subscriber,
/// its wake-up listener, and the progress publisher with the notifier that wakes the world.
pub struct MonitorPorts {
    _node: Node<Ipc>,
    batches: Vec<Subscriber<Ipc, [EstimateMsg], EstimateBatchHeader>>,
    truth: Subscriber<Ipc, [RobotTruth], TruthHeader>,
    wake: Listener<Ipc>,
    progress: Publisher<Ipc, Progress, ()>,
    world_wake: Notifier<Ipc>,
}

impl MonitorPorts {
    /// Creates the monitor's ports in run `run`.
    pub fn create(run: &str, limits: Limits) -> Result<Self> {
        let node = node(run, "monitor")?;
        let mut batches = Vec::new();
        for shard in 0..limits.shards() {
            batches.push(batch_subscriber(&node, run, shard, limits)?);
        }
        let truth = truth_service(&node, run, limits)?
            .subscriber_builder()
            .buffer_size(limits.upstream_channel().buffer)
            .create()
            .map_err(|e| err("truth subscriber", e))?;
        let wake = monitor_listener(&node, run, limits)?;
        let progress = progress_service(&node, run, limits)?
            .publisher_builder()
            .create()
            .map_err(|e| err("progress publisher", e))?;
        let world_wake = event_service(&node, &services::world_wake(run), limits.single_wake())?
            .notifier_builder()
            .create()
            .map_err(|e| err("world wake notifier", e))?;
        Ok(Self {
            _node: node,
            batches,
            truth,
            wake,
            progress,
            world_wake,
        })
    }

    /// Calls `f` for every batch of estimates waiting from any shard.
    pub fn drain_batches(
        &self,
        f: impl FnMut(&EstimateBatchHeader, &[EstimateMsg]),
    ) -> Result<usize> {
        drain_batches_on(&self.batches, 0, f)
    }

    /// Calls `f` for every truth sample waiting.
    pub fn drain_truth(&self, mut f: impl FnMut(&TruthHeader, &[RobotTruth])) -> Result<usize> {
        let mut count = 0;
        while let Some(sample) = self
            .truth
            .receive()
            .map_err(|e| err("receiving truth", e))?
        {
            f(sample.user_header(), sample.payload());
            count += 1;
        }
        Ok(count)
    }

    /// Publishes progress to the world and wakes it.
    pub fn publish_progress(&self, progress: Progress) -> Result<()> {
        self.progress
            .send_copy(progress)
            .map_err(|e| err("sending progress", e))?;
        self.world_wake
            .notify()
            .map_err(|e| err("waking world", e))?;
        Ok(())
    }

    /// Blocks until a shard or the world signals new input, or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }
}

/// What a gateway on the run's own host holds for shard `k` whose robots live on another
/// host, facing the world: shard `k`'s bits subscriber and wake-up listener. With
/// [`StandInBatches`] the gateway takes shard `k`'s place, so world and monitor need not
/// know the shard is remote.
pub struct StandInBits {
    _node: Node<Ipc>,
    shard: u32,
    bits: Subscriber<Ipc, [u8], ShardBitsHeader>,
    wake: Listener<Ipc>,
}

impl StandInBits {
    /// Stands in for shard `shard` toward the world of run `run`.
    pub fn create(run: &str, shard: u32, limits: Limits) -> Result<Self> {
        let node = node(run, &format!("gateway-bits-{shard}"))?;
        let (bits, wake) = shard_inbox(&node, run, shard, limits)?;
        Ok(Self {
            _node: node,
            shard,
            bits,
            wake,
        })
    }

    /// The shard it stands in for.
    pub fn shard(&self) -> u32 {
        self.shard
    }

    /// Blocks until the world sends, or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }

    /// Calls `f` for every tick of bits waiting from the world.
    pub fn drain_bits(&self, f: impl FnMut(&ShardBitsHeader, &[u8])) -> Result<usize> {
        drain_bits_on(&self.bits, f)
    }
}

/// The estimate side of the stand-in for remote shards: their batch publishers toward the
/// monitor, and the monitor's wake-up notifier.
pub struct StandInBatches {
    _node: Node<Ipc>,
    first_shard: u32,
    batches: Vec<Publisher<Ipc, [EstimateMsg], EstimateBatchHeader>>,
    monitor_wake: Notifier<Ipc>,
}

impl StandInBatches {
    /// Stands in for `shards` toward the monitor of run `run`.
    pub fn create(run: &str, shards: std::ops::Range<u32>, limits: Limits) -> Result<Self> {
        let node = node(run, "gateway-batches")?;
        let mut batches = Vec::new();
        for shard in shards.clone() {
            batches.push(batch_publisher(&node, run, shard, limits)?);
        }
        let monitor_wake = monitor_notifier(&node, run, limits)?;
        Ok(Self {
            _node: node,
            first_shard: shards.start,
            batches,
            monitor_wake,
        })
    }

    /// Publishes shard `header.shard`'s batch to the monitor and wakes it.
    pub fn publish(&self, header: EstimateBatchHeader, batch: &[EstimateMsg]) -> Result<()> {
        let publisher = of_shard(&self.batches, self.first_shard, header.shard)
            .ok_or_else(|| format!("a batch of shard {}, which is not remote", header.shard))?;
        publish_batch_on(publisher, &self.monitor_wake, header, batch)
    }
}

/// What a gateway on a robots' host holds facing its local shards, in the host's own
/// namespace: it stands in for the world, with each shard's bits publisher and wake-up
/// notifier.
pub struct HostBits {
    _node: Node<Ipc>,
    first_shard: u32,
    shards: Vec<ShardOutbox>,
}

impl HostBits {
    /// Stands in for the world toward the local `shards` of this host's namespace `run`.
    pub fn create(run: &str, shards: std::ops::Range<u32>, limits: Limits) -> Result<Self> {
        let node = node(run, "gateway-world")?;
        let outboxes = shards
            .clone()
            .map(|shard| ShardOutbox::create(&node, run, shard, limits))
            .collect::<Result<_>>()?;
        Ok(Self {
            _node: node,
            first_shard: shards.start,
            shards: outboxes,
        })
    }

    /// Hands local shard `header`'s shard the bits of one tick and wakes it; `Ok(false)`
    /// if no shard process received them.
    pub fn send(&self, shard: u32, header: ShardBitsHeader, bits: &[u8]) -> Result<bool> {
        let outbox = of_shard(&self.shards, self.first_shard, shard)
            .ok_or_else(|| format!("bits of shard {shard}, which is not on this host"))?;
        let reached = outbox.send(header, bits)?;
        outbox.wake()?;
        Ok(reached)
    }
}

/// The estimate side on a robots' host: the local shards' batch subscribers and the
/// wake-up listener they notify (the gateway stands in for the monitor).
pub struct HostBatches {
    _node: Node<Ipc>,
    first_shard: u32,
    batches: Vec<Subscriber<Ipc, [EstimateMsg], EstimateBatchHeader>>,
    wake: Listener<Ipc>,
}

impl HostBatches {
    /// Stands in for the monitor toward the local `shards` of this host's namespace `run`.
    pub fn create(run: &str, shards: std::ops::Range<u32>, limits: Limits) -> Result<Self> {
        let node = node(run, "gateway-monitor")?;
        let mut batches = Vec::new();
        for shard in shards.clone() {
            batches.push(batch_subscriber(&node, run, shard, limits)?);
        }
        let wake = monitor_listener(&node, run, limits)?;
        Ok(Self {
            _node: node,
            first_shard: shards.start,
            batches,
            wake,
        })
    }

    /// Blocks until a local shard publishes, or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }

    /// Calls `f` for every batch waiting from any local shard, shard by shard in order.
    pub fn drain(&self, f: impl FnMut(&EstimateBatchHeader, &[EstimateMsg])) -> Result<usize> {
        drain_batches_on(&self.batches, self.first_shard, f)
    }
}
