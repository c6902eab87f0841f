//! The services of a run as iceoryx2 builders with the wire contract's settings, and the
//! send, receive and wait helpers every kind of port shares.

use std::time::Duration;

use iceoryx2::port::listener::{Listener, ListenerWaitError};
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use iceoryx2::service::builder::publish_subscribe::Builder as PubSubBuilder;
use swarm_wire::settings::{ChannelSettings, EventSettings};
use swarm_wire::{
    EstimateBatchHeader, EstimateMsg, Observation, Progress, RobotTruth, ShardBitsHeader,
    TruthHeader, services,
};

use crate::{Ipc, Limits, Result, err, service_name};

/// A publish-subscribe service of the run with payload `T` and user header `H`.
pub type Channel<T, H = ()> =
    iceoryx2::service::port_factory::publish_subscribe::PortFactory<Ipc, T, H>;

/// A publish-subscribe builder with `settings` (from the wire contract).
pub fn with_settings<
    P: std::fmt::Debug + IceoryxSend + ?Sized,
    H: std::fmt::Debug + ZeroCopySend,
>(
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

pub(crate) fn collision_service(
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

pub(crate) fn estimate_service(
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

pub(crate) fn event_service(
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
pub(crate) fn wait_on(listener: &Listener<Ipc>, timeout: Duration) -> Result<bool> {
    Ok(wait_for_events(listener, timeout, |_| {})? > 0)
}

/// Blocks on `listener` until notified or `timeout`, then hands `f` every event id raised
/// since the last wait (with how often); how many ids there were, 0 on timeout or signal.
///
/// The wait is `poll` on the listener's socket followed by iceoryx2's non-blocking drain,
/// not iceoryx2's `timed_wait`: that one switches the socket to blocking, sets its receive
/// timeout and switches it back to drain on every call, five system calls per wake-up more
/// than this (measured: 7.6 % more robot updates per second at N = 1,000 in lockstep).
/// `poll` consumes nothing, so a notification that arrives between the two is drained, or
/// found by the next wait.
///
/// A timeout drains too. iceoryx2 marks a listener "notified" and sends no datagram to a
/// listener so marked, and its drain can take a notifier's datagram a moment before that
/// notifier marks it: then the listener is marked with no datagram to wake a `poll`, and
/// every later notification to it is swallowed. iceoryx2's own waits look at the mark
/// first; here the drain after a timeout clears it, so such a race costs one timeout, not
/// the rest of the run (a robot stopped between its send and its mark, as Ctrl-Z does,
/// left a shard woken by timeouts alone, 100 ms a tick).
pub fn wait_for_events(
    listener: &Listener<Ipc>,
    timeout: Duration,
    f: impl FnMut(EventActivation),
) -> Result<u64> {
    let ms = (timeout.as_secs().saturating_mul(1000))
        .saturating_add(u64::from(timeout.subsec_nanos().div_ceil(1_000_000)))
        .min(i32::MAX as u64) as i32;
    // SAFETY: the listener owns the socket for as long as we borrow it, and `poll` gets one
    // valid pollfd; nothing here closes or changes the descriptor.
    let ready = unsafe {
        let mut fd = libc::pollfd {
            fd: listener.file_descriptor().native_handle(),
            events: libc::POLLIN,
            revents: 0,
        };
        libc::poll(&mut fd, 1, ms)
    };
    if ready < 0 {
        return Ok(0);
    }
    drain_events(listener, f)
}

/// Calls `f` for every event waiting on `listener`, without blocking; how many there were.
pub(crate) fn drain_events(
    listener: &Listener<Ipc>,
    f: impl FnMut(EventActivation),
) -> Result<u64> {
    match listener.try_wait(f) {
        Ok(n) => Ok(n),
        Err(ListenerWaitError::InterruptSignal) => Ok(0),
        Err(e) => Err(err("waiting for an event", e)),
    }
}

/// Process ids of the nodes with a publisher on `service`. A process that died keeps its
/// entry until its resources are cleaned up, so callers check [`crate::process_alive`].
pub(crate) fn publisher_pids<
    T: std::fmt::Debug + IceoryxSend + ?Sized,
    H: std::fmt::Debug + ZeroCopySend,
>(
    service: &iceoryx2::service::port_factory::publish_subscribe::PortFactory<Ipc, T, H>,
) -> Vec<u32> {
    use iceoryx2::service::port_factory::PortFactory;
    let mut pids = Vec::new();
    service.dynamic_config().list_publishers(|details| {
        if let Ok(pid) = details.node_id.pid::<Ipc>() {
            pids.push(pid.value() as u32);
        }
        CallbackProgression::Continue
    });
    pids
}

/// The ports of an event service whose processes [`event_port_pids`] lists.
#[derive(Debug, Clone, Copy)]
pub(crate) enum EventPorts {
    Notifiers,
    Listeners,
}

/// Process ids of the nodes with a port of `ports` on event service `service`; as for
/// [`publisher_pids`], a dead process keeps its entry until it is cleaned up.
pub(crate) fn event_port_pids(
    service: &iceoryx2::service::port_factory::event::PortFactory<Ipc>,
    ports: EventPorts,
) -> Vec<u32> {
    use iceoryx2::service::port_factory::PortFactory;
    let mut pids = Vec::new();
    let mut add = |node_id: &iceoryx2::identifiers::UniqueNodeId| {
        if let Ok(pid) = node_id.pid::<Ipc>() {
            pids.push(pid.value() as u32);
        }
        CallbackProgression::Continue
    };
    let config = service.dynamic_config();
    match ports {
        EventPorts::Notifiers => config.list_notifiers(|details| add(&details.node_id)),
        EventPorts::Listeners => config.list_listeners(|details| add(&details.node_id)),
    }
    pids
}

/// A publisher of slices of up to `max_len` items.
pub(crate) fn slice_publisher<T: std::fmt::Debug + ZeroCopySend>(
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
pub(crate) fn send_in_slices<T: std::fmt::Debug + ZeroCopySend + Copy>(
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
pub(crate) fn drain_bits_on(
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
pub(crate) fn publish_batch_on(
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
pub(crate) fn drain_batches_on(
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
pub(crate) type BitsPublisher = Publisher<Ipc, [u8], ShardBitsHeader>;
pub(crate) type BitsSubscriber = Subscriber<Ipc, [u8], ShardBitsHeader>;
/// A shard's bits service, which says who publishes into it.
pub(crate) type BitsService = Channel<[u8], ShardBitsHeader>;

/// What sends a shard its bits and wakes it: the bits publisher and the shard's wake-up
/// notifier (the world's side, or a gateway standing in for the world).
pub(crate) struct ShardOutbox {
    shard: u32,
    bits: BitsPublisher,
    wake: Notifier<Ipc>,
    /// The event id of the world on the shard's wake-up event (one past its last robot).
    world_id: usize,
}

impl ShardOutbox {
    pub(crate) fn create(node: &Node<Ipc>, run: &str, shard: u32, limits: Limits) -> Result<Self> {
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
    pub(crate) fn send(&self, header: ShardBitsHeader, bits: &[u8]) -> Result<bool> {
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
    pub(crate) fn wake(&self) -> Result<()> {
        self.wake
            .notify_with_custom_event_id(EventId::new(self.world_id))
            .map_err(|e| err(format!("waking shard {}", self.shard), e))?;
        Ok(())
    }
}

/// The item of shard `shard` in `items`, which hold shards `first..` in order.
pub(crate) fn of_shard<T>(items: &[T], first: u32, shard: u32) -> Option<&T> {
    shard.checked_sub(first).and_then(|i| items.get(i as usize))
}

/// The notifier every shard (or stand-in) and the world wake the monitor with.
pub(crate) fn monitor_notifier(
    node: &Node<Ipc>,
    run: &str,
    limits: Limits,
) -> Result<Notifier<Ipc>> {
    monitor_wake_service(node, run, limits)?
        .notifier_builder()
        .create()
        .map_err(|e| err("monitor wake notifier", e))
}

/// The monitor's wake-up listener (the monitor's, or a gateway standing in for it).
pub(crate) fn monitor_listener(
    node: &Node<Ipc>,
    run: &str,
    limits: Limits,
) -> Result<Listener<Ipc>> {
    monitor_wake_service(node, run, limits)?
        .listener_builder()
        .create()
        .map_err(|e| err("monitor wake listener", e))
}

/// What receives `shard`'s bits and wake-ups: the bits subscriber and the shard's wake-up
/// listener (the shard's side, or a gateway standing in for the shard).
pub(crate) fn shard_inbox(
    node: &Node<Ipc>,
    run: &str,
    shard: u32,
    limits: Limits,
) -> Result<(BitsService, BitsSubscriber, Listener<Ipc>)> {
    let service = shard_bits_service(node, run, shard, limits)?;
    let bits = service
        .subscriber_builder()
        .buffer_size(limits.downstream_channel().buffer)
        .create()
        .map_err(|e| err("bits subscriber", e))?;
    let wake = shard_wake_service(node, run, shard, limits)?
        .listener_builder()
        .create()
        .map_err(|e| err("shard wake listener", e))?;
    Ok((service, bits, wake))
}

/// Creates the estimate-batch publisher of `shard` (the shard's side, or a stand-in).
pub(crate) fn batch_publisher(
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
pub(crate) fn batch_subscriber(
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

pub(crate) fn shard_bits_service(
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
pub(crate) fn shard_wake_service(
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

pub(crate) fn shard_estimates_service(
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
        limits.shard_estimates_channel(),
    )
    .open_or_create()
    .map_err(|e| err(format!("estimates service of shard {shard}"), e))
}

pub(crate) fn truth_service(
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

pub(crate) fn progress_service(
    node: &Node<Ipc>,
    run: &str,
    limits: Limits,
) -> Result<Channel<Progress>> {
    with_settings(
        node.service_builder(&service_name(&services::progress(run))?)
            .publish_subscribe::<Progress>(),
        limits.progress_channel(),
    )
    .open_or_create()
    .map_err(|e| err("progress service", e))
}

pub(crate) fn monitor_wake_service(
    node: &Node<Ipc>,
    run: &str,
    limits: Limits,
) -> Result<iceoryx2::service::port_factory::event::PortFactory<Ipc>> {
    event_service(node, &services::monitor_wake(run), limits.monitor_wake())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_listener_marked_notified_without_a_datagram_is_drained_on_the_next_timeout() {
        crate::quiet_iceoryx_log();
        let run = format!("t{}marked", std::process::id());
        let node = crate::node(&run, "test").unwrap();
        let service = event_service(
            &node,
            &format!("swarm/{run}/wake"),
            EventSettings::to_one_listener(2, 8),
        )
        .unwrap();
        let listener = service.listener_builder().create().unwrap();
        let first = service.notifier_builder().create().unwrap();
        let second = service.notifier_builder().create().unwrap();
        first.notify_with_custom_event_id(EventId::new(1)).unwrap();
        // What a drain does when it takes a notifier's datagram just before that notifier
        // marks the listener: the datagram is gone, the mark stays.
        let mut byte = [0u8; 32];
        // SAFETY: reads into a buffer of the length given, from the listener's own socket,
        // which it keeps open while borrowed.
        let taken = unsafe {
            let fd = listener.file_descriptor().native_handle();
            libc::recv(fd, byte.as_mut_ptr().cast(), 32, libc::MSG_DONTWAIT)
        };
        assert_eq!(taken, 1);
        // Marked, so iceoryx2 sends no datagram for this one.
        second.notify_with_custom_event_id(EventId::new(2)).unwrap();
        let mut ids = Vec::new();
        let woken = wait_for_events(&listener, Duration::from_millis(20), |event| {
            ids.push(event.id.as_value())
        })
        .unwrap();
        ids.sort_unstable();
        assert_eq!((woken, ids), (2, vec![1, 2]));
        // And the mark is cleared: the next notification wakes a poll again.
        first.notify_with_custom_event_id(EventId::new(3)).unwrap();
        let mut next = Vec::new();
        wait_for_events(&listener, Duration::from_secs(5), |event| {
            next.push(event.id.as_value())
        })
        .unwrap();
        assert_eq!(next, vec![3]);
        drop((first, second, listener, service, node));
        let _ = crate::cleanup::remove_run(&run);
    }
}
