//! The iceoryx2 transport of a swarm run: one typed set of ports per process kind (world,
//! robot, monitor), built from the wire contract of `swarm_config::wire`.
//!
//! Everything that knows about iceoryx2 lives here; the process shells only call these
//! ports, and a second transport (zenoh, for several hosts) is a sibling of this module.
//!
//! Services are opened with `open_or_create` and identical settings on every side, so the
//! processes of a run may start in any order. All service limits are derived from the swarm
//! size and the pacing window, which is what guarantees that no buffer ever overflows.

use std::time::Duration;

use iceoryx2::port::listener::{Listener, ListenerWaitError};
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_config::wire::{EstimateMsg, Observation, Progress, RobotTruth, TruthHeader, services};

pub mod cleanup;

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

/// Configuration of a run's iceoryx2 namespace. Dead-node clean-up on node creation and
/// destruction is off: with thousands of robots it scans every node each time, which makes
/// start-up and shut-down grow super-linearly. The launcher cleans once instead.
pub fn run_config(run: &str) -> Result<Config> {
    let mut config = Config::default();
    config.global.prefix =
        FileName::new(run_prefix(run).as_bytes()).map_err(|e| err("run id", e))?;
    config.global.node.cleanup_dead_nodes_on_creation = false;
    config.global.node.cleanup_dead_nodes_on_destruction = false;
    Ok(config)
}

/// Silences iceoryx2's own log below warnings ("No config file was loaded" on every start).
pub fn quiet_iceoryx_log() {
    set_log_level(LogLevel::Warn);
}

fn node(run: &str, name: &str) -> Result<Node<ipc::Service>> {
    let config = run_config(run)?;
    NodeBuilder::new()
        .name(&NodeName::new(name).map_err(|e| err("node name", e))?)
        .config(&config)
        .signal_handling_mode(SignalHandlingMode::Disabled)
        .create::<ipc::Service>()
        .map_err(|e| err(format!("creating node {name}"), e))
}

fn service_name(name: &str) -> Result<ServiceName> {
    ServiceName::new(name).map_err(|e| err(format!("service name {name}"), e))
}

/// Sizes that every side of a run must agree on.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    pub robots: u32,
    /// Ticks the world may run ahead of the slowest robot (1 = lockstep).
    pub window: u32,
}

impl Limits {
    /// A subscriber never holds more than `window` unread samples (the world publishes tick
    /// `k` only when every robot's tick `k - window` has reached the monitor); one spare.
    fn buffer(&self) -> usize {
        self.window as usize + 1
    }
}

fn collision_service(
    node: &Node<ipc::Service>,
    run: &str,
    robot: u32,
    limits: Limits,
) -> Result<
    iceoryx2::service::port_factory::publish_subscribe::PortFactory<ipc::Service, Observation, ()>,
> {
    node.service_builder(&service_name(&services::collision(run, robot))?)
        .publish_subscribe::<Observation>()
        .max_publishers(1)
        .max_subscribers(1)
        .max_nodes(2)
        .history_size(0)
        .subscriber_max_buffer_size(limits.buffer())
        .enable_safe_overflow(false)
        .open_or_create()
        .map_err(|e| err(format!("collision service of robot {robot}"), e))
}

fn estimate_service(
    node: &Node<ipc::Service>,
    run: &str,
    robot: u32,
    limits: Limits,
) -> Result<
    iceoryx2::service::port_factory::publish_subscribe::PortFactory<ipc::Service, EstimateMsg, ()>,
> {
    node.service_builder(&service_name(&services::estimate(run, robot))?)
        .publish_subscribe::<EstimateMsg>()
        .max_publishers(1)
        .max_subscribers(1)
        .max_nodes(2)
        .history_size(0)
        .subscriber_max_buffer_size(limits.buffer() + 1)
        .enable_safe_overflow(false)
        .open_or_create()
        .map_err(|e| err(format!("estimate service of robot {robot}"), e))
}

fn event_service(
    node: &Node<ipc::Service>,
    name: &str,
    notifiers: usize,
) -> Result<iceoryx2::service::port_factory::event::PortFactory<ipc::Service>> {
    node.service_builder(&service_name(name)?)
        .event()
        .max_notifiers(notifiers)
        .max_listeners(1)
        .max_nodes(notifiers + 1)
        .disable_notifier_created_event()
        .disable_notifier_dropped_event()
        .disable_notifier_dead_event()
        .open_or_create()
        .map_err(|e| err(format!("event service {name}"), e))
}

/// Blocks on `listener` until notified or `timeout`; `Ok(false)` on timeout. A signal that
/// interrupts the wait (SIGTERM, or SIGCONT after a stop) is a spurious wake-up, not an
/// error: callers look at their stop flag after every wait.
fn wait_on(listener: &Listener<ipc::Service>, timeout: Duration) -> Result<bool> {
    match listener.timed_wait(|_| {}, timeout) {
        Ok(woken) => Ok(woken > 0),
        Err(ListenerWaitError::InterruptSignal) => Ok(false),
        Err(e) => Err(err("waiting for an event", e)),
    }
}

fn publisher<T: std::fmt::Debug + ZeroCopySend>(
    factory: &iceoryx2::service::port_factory::publish_subscribe::PortFactory<ipc::Service, T, ()>,
) -> Result<Publisher<ipc::Service, T, ()>> {
    factory
        .publisher_builder()
        .backpressure_strategy(BackpressureStrategy::DiscardData)
        .create()
        .map_err(|e| err("creating publisher", e))
}

/// The world's ports: one collision publisher and one wake-up notifier per robot, the truth
/// publisher, and the progress subscriber with its wake-up listener.
pub struct WorldPorts {
    _node: Node<ipc::Service>,
    collision: Vec<Publisher<ipc::Service, Observation, ()>>,
    robot_wake: Vec<Notifier<ipc::Service>>,
    truth: Publisher<ipc::Service, [RobotTruth], TruthHeader>,
    monitor_wake: Notifier<ipc::Service>,
    progress: Subscriber<ipc::Service, Progress, ()>,
    wake: Listener<ipc::Service>,
}

impl WorldPorts {
    pub fn create(run: &str, limits: Limits) -> Result<Self> {
        let node = node(run, "world")?;
        let mut collision = Vec::with_capacity(limits.robots as usize);
        let mut robot_wake = Vec::with_capacity(limits.robots as usize);
        for robot in 0..limits.robots {
            collision.push(publisher(&collision_service(&node, run, robot, limits)?)?);
            robot_wake.push(
                event_service(&node, &services::robot_wake(run, robot), 1)?
                    .notifier_builder()
                    .create()
                    .map_err(|e| err("robot wake notifier", e))?,
            );
        }
        let truth = truth_service(&node, run, limits)?
            .publisher_builder()
            .initial_max_slice_len(limits.robots as usize)
            .backpressure_strategy(BackpressureStrategy::DiscardData)
            .create()
            .map_err(|e| err("truth publisher", e))?;
        let monitor_wake = monitor_wake_service(&node, run, limits)?
            .notifier_builder()
            .create()
            .map_err(|e| err("monitor wake notifier", e))?;
        let progress = progress_service(&node, run)?
            .subscriber_builder()
            .create()
            .map_err(|e| err("progress subscriber", e))?;
        let wake = event_service(&node, &services::world_wake(run), 1)?
            .listener_builder()
            .create()
            .map_err(|e| err("world wake listener", e))?;
        Ok(Self {
            _node: node,
            collision,
            robot_wake,
            truth,
            monitor_wake,
            progress,
            wake,
        })
    }

    /// Sends robot `robot` its observation; `Ok(false)` if it reached no subscriber.
    pub fn send_observation(&self, robot: u32, observation: Observation) -> Result<bool> {
        let reached = self.collision[robot as usize]
            .send_copy(observation)
            .map_err(|e| err(format!("observation to robot {robot}"), e))?;
        Ok(reached > 0)
    }

    /// Wakes robot `robot` to read what it was sent.
    pub fn wake_robot(&self, robot: u32) -> Result<()> {
        self.robot_wake[robot as usize]
            .notify()
            .map_err(|e| err(format!("waking robot {robot}"), e))?;
        Ok(())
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

fn truth_service(
    node: &Node<ipc::Service>,
    run: &str,
    limits: Limits,
) -> Result<
    iceoryx2::service::port_factory::publish_subscribe::PortFactory<
        ipc::Service,
        [RobotTruth],
        TruthHeader,
    >,
> {
    node.service_builder(&service_name(&services::truth(run))?)
        .publish_subscribe::<[RobotTruth]>()
        .user_header::<TruthHeader>()
        .max_publishers(1)
        .max_subscribers(1)
        .max_nodes(2)
        .history_size(0)
        .subscriber_max_buffer_size(limits.buffer() + 1)
        .enable_safe_overflow(false)
        .open_or_create()
        .map_err(|e| err("truth service", e))
}

fn progress_service(
    node: &Node<ipc::Service>,
    run: &str,
) -> Result<
    iceoryx2::service::port_factory::publish_subscribe::PortFactory<ipc::Service, Progress, ()>,
> {
    // Only the newest progress matters, so an overflowing buffer may drop old ones.
    node.service_builder(&service_name(&services::progress(run))?)
        .publish_subscribe::<Progress>()
        .max_publishers(1)
        .max_subscribers(1)
        .max_nodes(2)
        .history_size(1)
        .subscriber_max_buffer_size(4)
        .enable_safe_overflow(true)
        .open_or_create()
        .map_err(|e| err("progress service", e))
}

fn monitor_wake_service(
    node: &Node<ipc::Service>,
    run: &str,
    limits: Limits,
) -> Result<iceoryx2::service::port_factory::event::PortFactory<ipc::Service>> {
    // Every robot and the world notify it.
    event_service(
        node,
        &services::monitor_wake(run),
        limits.robots as usize + 1,
    )
}

/// A robot's ports: its own collision subscriber and wake-up listener, its own estimate
/// publisher, and a notifier to wake the monitor. Nothing that reaches another robot.
pub struct RobotPorts {
    _node: Node<ipc::Service>,
    collision: Subscriber<ipc::Service, Observation, ()>,
    wake: Listener<ipc::Service>,
    estimate: Publisher<ipc::Service, EstimateMsg, ()>,
    monitor_wake: Notifier<ipc::Service>,
}

impl RobotPorts {
    pub fn open(run: &str, robot: u32, limits: Limits) -> Result<Self> {
        let node = node(run, &format!("robot-{robot}"))?;
        let collision = collision_service(&node, run, robot, limits)?
            .subscriber_builder()
            .buffer_size(limits.buffer())
            .create()
            .map_err(|e| err("collision subscriber", e))?;
        let wake = event_service(&node, &services::robot_wake(run, robot), 1)?
            .listener_builder()
            .create()
            .map_err(|e| err("robot wake listener", e))?;
        let estimate = publisher(&estimate_service(&node, run, robot, limits)?)?;
        let monitor_wake = monitor_wake_service(&node, run, limits)?
            .notifier_builder()
            .create()
            .map_err(|e| err("monitor wake notifier", e))?;
        Ok(Self {
            _node: node,
            collision,
            wake,
            estimate,
            monitor_wake,
        })
    }

    /// The next unread observation, if any.
    pub fn receive(&self) -> Result<Option<Observation>> {
        Ok(self
            .collision
            .receive()
            .map_err(|e| err("receiving observation", e))?
            .map(|s| *s))
    }

    /// Publishes an estimate; `Ok(false)` if it reached no monitor.
    pub fn publish(&self, estimate: &EstimateMsg) -> Result<bool> {
        let reached = self
            .estimate
            .send_copy(*estimate)
            .map_err(|e| err("sending estimate", e))?;
        Ok(reached > 0)
    }

    pub fn wake_monitor(&self) -> Result<()> {
        self.monitor_wake
            .notify()
            .map_err(|e| err("waking monitor", e))?;
        Ok(())
    }

    /// Blocks in the OS until the world wakes this robot or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }
}

/// The monitor's ports: one estimate subscriber per robot, the truth subscriber, its wake-up
/// listener, and the progress publisher with the notifier that wakes the world.
pub struct MonitorPorts {
    _node: Node<ipc::Service>,
    estimates: Vec<Subscriber<ipc::Service, EstimateMsg, ()>>,
    truth: Subscriber<ipc::Service, [RobotTruth], TruthHeader>,
    wake: Listener<ipc::Service>,
    progress: Publisher<ipc::Service, Progress, ()>,
    world_wake: Notifier<ipc::Service>,
}

impl MonitorPorts {
    pub fn create(run: &str, limits: Limits) -> Result<Self> {
        let node = node(run, "monitor")?;
        let mut estimates = Vec::with_capacity(limits.robots as usize);
        for robot in 0..limits.robots {
            estimates.push(
                estimate_service(&node, run, robot, limits)?
                    .subscriber_builder()
                    .buffer_size(limits.buffer() + 1)
                    .create()
                    .map_err(|e| err(format!("estimate subscriber of robot {robot}"), e))?,
            );
        }
        let truth = truth_service(&node, run, limits)?
            .subscriber_builder()
            .buffer_size(limits.buffer() + 1)
            .create()
            .map_err(|e| err("truth subscriber", e))?;
        let wake = monitor_wake_service(&node, run, limits)?
            .listener_builder()
            .create()
            .map_err(|e| err("monitor wake listener", e))?;
        let progress = progress_service(&node, run)?
            .publisher_builder()
            .create()
            .map_err(|e| err("progress publisher", e))?;
        let world_wake = event_service(&node, &services::world_wake(run), 1)?
            .notifier_builder()
            .create()
            .map_err(|e| err("world wake notifier", e))?;
        Ok(Self {
            _node: node,
            estimates,
            truth,
            wake,
            progress,
            world_wake,
        })
    }

    /// Calls `f` for every estimate waiting from any robot, robot by robot.
    pub fn drain_estimates(&self, mut f: impl FnMut(&EstimateMsg)) -> Result<usize> {
        let mut count = 0;
        for (robot, subscriber) in self.estimates.iter().enumerate() {
            while let Some(sample) = subscriber
                .receive()
                .map_err(|e| err(format!("receiving estimate of robot {robot}"), e))?
            {
                f(&sample);
                count += 1;
            }
        }
        Ok(count)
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

    /// Blocks until a robot or the world signals new input, or `timeout` passes.
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        wait_on(&self.wake, timeout)
    }
}
