//! A robot's ports.

use std::cell::{Cell, RefCell};
use std::time::Duration;

use iceoryx2::port::listener::Listener;
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::settings::robot_wake;
use swarm_wire::spec::Start;
use swarm_wire::{EstimateMsg, Observation, services};

use crate::bell::BellWaiter;
use crate::channels::*;
use crate::door::DoorKnocker;
use crate::namespace::{Namespace, other_node_alive};
use crate::shard::RobotKind;
use crate::{Ipc, Limits, Result, err, process_alive};

/// A robot's ports: its own collision subscriber and wake-up listener, in lockstep its
/// bell, its own estimate publisher (in lockstep opened only if it answers with samples
/// after all: it answers in its bell's slot), and its shard's door (`crate::door`) or a
/// notifier to wake its shard. Nothing that reaches another robot.
///
/// Observations come two ways (see [`robot_wake`]): as samples, and carried by the wake-up
/// itself for the tick after the newest one the robot was given. [`RobotPorts::receive`]
/// hands out both as one stream of [`Observation`]s in tick order; a carried one has
/// `published_ns` 0 (its shard knows when the tick went out).
///
/// A built-in robot in lockstep that starts with the run opens no collision subscriber
/// until its shard asks ([`robot_wake::SUBSCRIBE`]): its shard carries it every tick it
/// keeps up with, its first one included, so most such robots never open one. It has no
/// wake-up or estimate service either, and knocks on its shard's door: most built-in
/// robots of a lockstep run never make an iceoryx2 node, and start with two segments
/// mapped and a socket connected, 60 system calls before their first wait (150 with a
/// node and the shard's wake-up service).
pub struct RobotPorts {
    /// Its iceoryx2 node, made when a port first needs it: a built-in robot in lockstep
    /// that keeps up with its shard never makes one (its bell and its shard's door are
    /// segments of iceoryx2's storage layer and a socket, which need no node).
    node: LazyNode,
    /// The namespace its ports live in: the run's, or (a sandboxed robot program) its own.
    namespace: Namespace,
    run: String,
    robot: u32,
    limits: Limits,
    /// Its collision subscriber, once it has one.
    collision: RefCell<Option<Subscriber<Ipc, [Observation], ()>>>,
    /// Its shard asked it to open its collision subscriber ([`robot_wake::SUBSCRIBE`]).
    subscribe_asked: Cell<bool>,
    /// Its wake-up event service and its listener on it, unless its bell is its only
    /// wake-up (a built-in robot in lockstep: its shard made no such service).
    wake: Option<Wake>,
    /// Its bell, if its shard made one (`crate::bell`): then it waits on the bell alone.
    bell: Option<BellWaiter>,
    /// Events raised before this process waited on its bell went to its listener only: the
    /// first wait looks there too.
    look_at_listener: Cell<bool>,
    /// Its estimate service and publisher, once opened: at once without a bell, else when
    /// it first answers with samples.
    samples: RefCell<Option<Samples>>,
    /// It answers in the answer slot of its bell (see [`RobotPorts::answers_in_slot`]).
    answers_in_slot: Cell<bool>,
    estimates_per_sample: usize,
    /// Publishes whose estimates did not all fit its shard's buffer (dropped).
    crowded: Cell<u64>,
    /// Its shard's wake-up service and its notifier there, where it has no door to knock on.
    shard_wake: Option<ShardNotifier>,
    /// Its shard's door (`crate::door`): how a built-in robot in lockstep and a sandboxed
    /// robot program wake their shard when it made one, instead of `shard_wake`.
    door: Option<DoorKnocker>,
    /// This robot's index in its shard: the event id it wakes the shard with.
    index_in_shard: usize,
    /// Collision bits carried by wake-ups and not yet received, oldest first.
    carried: RefCell<Vec<u8>>,
    /// Newest tick this robot was given, if any.
    newest_tick: Cell<Option<u32>>,
    /// Carried observations that could not be placed in tick order (dropped).
    unplaced: Cell<u64>,
    /// Whether every wait since the last receive brought only carried observations (then
    /// no sample waits to be read); `None` if there was no wait since.
    only_carried: Cell<Option<bool>>,
    /// Its shard said the run is over ([`robot_wake::RUN_OVER`]).
    run_over: Cell<bool>,
    /// Set when its shard said it is here with nothing to hand on; taken by
    /// [`RobotPorts::take_still_here`].
    still_here: Cell<bool>,
}

impl RobotPorts {
    /// Opens robot `robot`'s ports in run `run`; `joins` for a robot that joins a run
    /// already going (a restarted one), whose first tick it learns from its first sample.
    /// One that does not join gets tick 1 first.
    ///
    /// `namespace` is where its shard made its services: the run's, or for a sandboxed
    /// robot program its own ([`Namespace::from_env`]), where it wakes its shard through
    /// the shard's door (`crate::door`) if it finds one. `kind` is what its shard takes it
    /// for (a built-in robot in lockstep has no estimate service, and no collision service
    /// until asked); a process that claims to be what it is not harms only itself.
    pub fn open(
        namespace: &Namespace,
        run: &str,
        robot: u32,
        limits: Limits,
        start: Start,
        kind: RobotKind,
    ) -> Result<Self> {
        let node = LazyNode::new(namespace, run, robot);
        let shard = limits.shard_of(robot);
        let index_in_shard = limits.robot_event_id(robot);
        // A built-in robot in lockstep has its bell alone and knocks on its shard's door;
        // any other robot listens before it says it waits on its bell, so that no event
        // raised after that misses it.
        let bell_alone = kind.has_bell_alone(limits);
        let door = if namespace.isolated {
            DoorKnocker::open(run, robot, index_in_shard)
        } else if bell_alone {
            DoorKnocker::open_shard(run, shard, index_in_shard)
        } else {
            None
        };
        let shard_wake = match door {
            Some(_) => None,
            None => Some(ShardNotifier::open(node.get()?, run, shard, limits)?),
        };
        let mut wake = (!bell_alone)
            .then(|| Wake::open(node.get()?, run, robot, limits))
            .transpose()?;
        // Every robot of a lockstep run has a bell, a robot program's in its own namespace,
        // and answers in its slot (`crate::answer`); without one, with samples.
        let bell = limits
            .is_lockstep()
            .then(|| BellWaiter::open(namespace, robot))
            .flatten();
        if wake.is_none() && bell.is_none() {
            // No bell where one was due: its listener is its only chance to be woken.
            wake = Some(Wake::open(node.get()?, run, robot, limits)?);
        }
        let built_in_on_bell = wake.is_none();
        let samples = match bell {
            Some(_) => None,
            None => Some(Samples::open(node.get()?, run, robot, limits)?),
        };
        let collision = if built_in_on_bell && start == Start::Fresh {
            None
        } else {
            Some(collision_subscriber(node.get()?, run, robot, limits)?)
        };
        let answers_in_slot = bell.is_some();
        Ok(Self {
            node,
            namespace: namespace.clone(),
            run: run.to_string(),
            robot,
            limits,
            collision: RefCell::new(collision),
            subscribe_asked: Cell::new(false),
            wake,
            bell,
            look_at_listener: Cell::new(true),
            answers_in_slot: Cell::new(answers_in_slot),
            samples: RefCell::new(samples),
            estimates_per_sample: limits.estimates_per_sample(),
            crowded: Cell::new(0),
            shard_wake,
            door,
            index_in_shard,
            carried: RefCell::new(Vec::new()),
            newest_tick: Cell::new((start == Start::Fresh).then_some(0)),
            unplaced: Cell::new(0),
            only_carried: Cell::new(None),
            run_over: Cell::new(false),
            still_here: Cell::new(false),
        })
    }

    /// Appends every unread observation to `into`, in tick order: those carried by
    /// wake-ups first, then the samples.
    pub fn receive(&self, into: &mut Vec<Observation>) -> Result<()> {
        let mut newest = self.newest_tick.get();
        for collided in self.carried.borrow_mut().drain(..) {
            match newest {
                Some(tick) => {
                    into.push(Observation {
                        tick: tick + 1,
                        collided,
                        ..Observation::default()
                    });
                    newest = Some(tick + 1);
                }
                // Its shard never carries the first observation of a robot that joins.
                None => self.unplaced.set(self.unplaced.get() + 1),
            }
        }
        if self.subscribe_asked.take() && self.collision.borrow().is_none() {
            let subscriber =
                collision_subscriber(self.node.get()?, &self.run, self.robot, self.limits)?;
            *self.collision.borrow_mut() = Some(subscriber);
            self.wake_shard()?;
        }
        // A shard wakes with `READ_SAMPLES` whenever it sent samples; waits that brought
        // only carried observations (none a timeout) leave nothing to read.
        let samples = self.only_carried.take() != Some(true);
        let collision = self.collision.borrow();
        while samples
            && let Some(subscriber) = collision.as_ref()
            && let Some(sample) = subscriber
                .receive()
                .map_err(|e| err("receiving observations", e))?
        {
            let payload = sample.payload();
            if let Some(last) = payload.iter().map(|o| o.tick).max() {
                newest = Some(newest.map_or(last, |n| n.max(last)));
            }
            into.extend_from_slice(payload);
        }
        self.newest_tick.set(newest);
        Ok(())
    }

    /// Observations carried by wake-ups that could not be placed in tick order and were
    /// dropped (its shard never sends such; a robot that sees them predicts through).
    pub fn unplaced_observations(&self) -> u64 {
        self.unplaced.get()
    }

    /// Publishes estimates, a few per sample; `Ok(false)` if no shard subscribes to them.
    ///
    /// A sample its shard has no room for is dropped, and the publish counted
    /// ([`RobotPorts::crowded_publishes`]): the shard has not yet read this robot's earlier
    /// answers, as when a robot that was stopped catches up faster than a busy shard reads.
    /// Its shard stands in for the ticks those estimates were for, as for any late robot.
    ///
    /// In its bell's answer slot (lockstep, [`RobotPorts::answers_in_slot`]) only the
    /// newest of `estimates` is written (its shard has stood in for the older ones
    /// already), and always: the shard that made the bell reads it, and one that has gone
    /// away is found by [`RobotPorts::shard_alive`].
    pub fn publish(&self, estimates: &[EstimateMsg]) -> Result<bool> {
        use iceoryx2::service::port_factory::PortFactory;
        if let Some(bell) = self.bell.as_ref().filter(|_| self.answers_in_slot.get()) {
            if let Some(newest) = estimates.last() {
                bell.answer(newest);
            }
            return Ok(true);
        }
        let mut samples = self.samples.borrow_mut();
        let samples = match samples.as_mut() {
            Some(samples) => samples,
            None => samples.insert(Samples::open(
                self.node.get()?,
                &self.run,
                self.robot,
                self.limits,
            )?),
        };
        if send_in_slices(
            &samples.publisher,
            estimates,
            self.estimates_per_sample,
            || "estimates".to_string(),
        )? {
            return Ok(true);
        }
        if samples.service.dynamic_config().number_of_subscribers() == 0 {
            return Ok(false);
        }
        self.crowded.set(self.crowded.get() + 1);
        Ok(true)
    }

    /// Whether this robot is woken through its bell (`crate::bell`: lockstep, and a shard
    /// that made one for it) rather than on its listener alone.
    pub fn has_bell(&self) -> bool {
        self.bell.is_some()
    }

    /// Whether this robot answers in the answer slot of its bell (`crate::answer`:
    /// lockstep, a bell, and no board) rather than with samples.
    pub fn answers_in_slot(&self) -> bool {
        self.answers_in_slot.get()
    }

    /// Answers with samples from now on, even where it could answer in its bell's slot:
    /// for a robot program that sends more than one message for a tick (a slot holds the
    /// newest only), whose shard reads both. A built-in robot's shard reads its slot alone
    /// in lockstep: its samples would reach no one.
    pub fn answer_with_samples(&self) {
        self.answers_in_slot.set(false);
    }

    /// Publishes some of whose estimates found no room at the shard (see
    /// [`RobotPorts::publish`]).
    pub fn crowded_publishes(&self) -> u64 {
        self.crowded.get()
    }

    /// Wakes the robot's shard to collect what it published.
    pub fn wake_shard(&self) -> Result<()> {
        match (&self.door, &self.shard_wake) {
            (Some(door), _) => door.knock(),
            (None, Some(shard_wake)) => {
                shard_wake
                    .notifier
                    .notify_with_custom_event_id(EventId::new(self.index_in_shard))
                    .map_err(|e| err("waking shard", e))?;
                Ok(())
            }
            (None, None) => unreachable!("a robot without a door has a notifier (`open`)"),
        }
    }

    /// Process ids of what sends this robot its observations: its shard's process, which
    /// wakes it. Empty once that process has removed its notifier; a process that died
    /// keeps its entry until its resources are cleaned up, so the caller checks whether
    /// the process is alive.
    pub fn observation_sources(&self) -> Vec<u32> {
        match (&self.wake, &self.shard_wake, &self.bell) {
            (Some(wake), _, _) => event_port_pids(&wake.service, EventPorts::Notifiers),
            // A robot with its bell alone: the shard's process is the one listener of the
            // shard's wake-up, or, knocking on its door, the one that made its bell.
            (None, Some(shard_wake), _) => {
                event_port_pids(&shard_wake.service, EventPorts::Listeners)
            }
            (None, None, Some(bell)) => vec![bell.shard()],
            (None, None, None) => unreachable!("a robot without a listener has a bell (`open`)"),
        }
    }

    /// Whether its shard is still there: a live process that wakes it, or, for a robot in
    /// a namespace of its own (whose sandbox shows it no other process), a live node in
    /// that namespace besides its own, by iceoryx2's liveness token.
    pub fn shard_alive(&self) -> bool {
        if self.namespace.isolated {
            // A sandboxed robot program listens, so it made its node when it opened.
            self.node
                .made()
                .is_none_or(|node| other_node_alive(&self.namespace, &self.run, node.id()))
        } else {
            self.observation_sources().into_iter().any(process_alive)
        }
    }

    /// Whether the robot has its collision subscriber (it opens it when its shard asks).
    pub fn subscribed(&self) -> bool {
        self.collision.borrow().is_some()
    }

    /// Whether its shard said the run is over: every tick is in and nothing more will come.
    pub fn run_over(&self) -> bool {
        self.run_over.get()
    }

    /// Whether its shard said it is here (with nothing to hand on) since the last call.
    pub fn take_still_here(&self) -> bool {
        self.still_here.take()
    }

    /// Blocks in the OS until its shard wakes this robot or `timeout` passes; `Ok(true)` if
    /// it was woken. Observations the wake-up carries wait for [`RobotPorts::receive`].
    pub fn wait(&self, timeout: Duration) -> Result<bool> {
        let mut carried = [0u64; 2];
        let mut other = false;
        let mut on_event = |id: usize, count: u64| match robot_wake::carried(id) {
            Some(collided) => carried[collided as usize] += count,
            None if id == robot_wake::RUN_OVER => self.run_over.set(true),
            None if id == robot_wake::STILL_HERE => self.still_here.set(true),
            None if id == robot_wake::SUBSCRIBE => {
                self.subscribe_asked.set(true);
                other = true;
            }
            None => other = true,
        };
        let woken = match (&self.bell, &self.wake) {
            (Some(bell), wake) => {
                let rung = bell.wait(timeout);
                for (collided, &count) in rung.carried.iter().enumerate() {
                    if count > 0 {
                        on_event(robot_wake::next_tick(collided as u8), count);
                    }
                }
                let events = match wake {
                    // A timeout looks at the listener too, as `wait_for_events` drains after one.
                    Some(wake)
                        if rung.events != 0 || !rung.rung || self.look_at_listener.take() =>
                    {
                        drain_events(&wake.listener, |e| on_event(e.id.as_value(), e.count))?
                    }
                    Some(_) => 0,
                    // Its bell alone: the events are the bits of the ring.
                    None => {
                        let raised =
                            (0..=robot_wake::LARGEST).filter(|id| rung.events & (1 << id) != 0);
                        raised.map(|id| on_event(id, 1)).count() as u64
                    }
                };
                rung.rung || events > 0
            }
            (None, Some(wake)) => {
                wait_for_events(&wake.listener, timeout, |e| {
                    on_event(e.id.as_value(), e.count)
                })? > 0
            }
            (None, None) => {
                unreachable!("a robot without a bell has a listener (`RobotPorts::open`)")
            }
        };
        match carried {
            [0, 0] => {}
            [1, 0] => self.carried.borrow_mut().push(0),
            [0, 1] => self.carried.borrow_mut().push(1),
            // Two or more in one wait cannot be put in order.
            [a, b] => self.unplaced.set(self.unplaced.get() + a + b),
        }
        let only = self.only_carried.get().unwrap_or(true) && woken && !other;
        self.only_carried.set(Some(only));
        Ok(woken)
    }
}

/// Robot `robot`'s subscriber to its observation samples.
fn collision_subscriber(
    node: &Node<Ipc>,
    run: &str,
    robot: u32,
    limits: Limits,
) -> Result<Subscriber<Ipc, [Observation], ()>> {
    collision_service(node, run, robot, limits)?
        .subscriber_builder()
        .buffer_size(limits.downstream_channel().buffer)
        .create()
        .map_err(|e| err("collision subscriber", e))
}

/// A robot's iceoryx2 node, made the first time a port needs it.
struct LazyNode {
    cell: std::cell::OnceCell<Node<Ipc>>,
    namespace: Namespace,
    run: String,
    robot: u32,
}

impl LazyNode {
    fn new(namespace: &Namespace, run: &str, robot: u32) -> Self {
        Self {
            cell: std::cell::OnceCell::new(),
            namespace: namespace.clone(),
            run: run.to_string(),
            robot,
        }
    }

    /// The node, made now if it was not yet.
    fn get(&self) -> Result<&Node<Ipc>> {
        if let Some(node) = self.cell.get() {
            return Ok(node);
        }
        let node = self
            .namespace
            .node(&self.run, &format!("robot-{}", self.robot))?;
        Ok(self.cell.get_or_init(|| node))
    }

    /// The node if it was made.
    fn made(&self) -> Option<&Node<Ipc>> {
        self.cell.get()
    }
}

/// Its shard's wake-up event service and a notifier on it.
struct ShardNotifier {
    service: iceoryx2::service::port_factory::event::PortFactory<Ipc>,
    notifier: Notifier<Ipc>,
}

impl ShardNotifier {
    fn open(node: &Node<Ipc>, run: &str, shard: u32, limits: Limits) -> Result<Self> {
        let service = shard_wake_service(node, run, shard, limits)?;
        let notifier = service
            .notifier_builder()
            .create()
            .map_err(|e| err("shard wake notifier", e))?;
        Ok(Self { service, notifier })
    }
}

/// A robot's wake-up event service and its listener on it.
struct Wake {
    service: iceoryx2::service::port_factory::event::PortFactory<Ipc>,
    listener: Listener<Ipc>,
}

impl Wake {
    fn open(node: &Node<Ipc>, run: &str, robot: u32, limits: Limits) -> Result<Self> {
        let service = event_service(node, &services::robot_wake(run, robot), limits.robot_wake())?;
        let listener = service
            .listener_builder()
            .create()
            .map_err(|e| err("robot wake listener", e))?;
        Ok(Self { service, listener })
    }
}

/// A robot's estimate service and its publisher on it.
struct Samples {
    service: Channel<[EstimateMsg]>,
    publisher: Publisher<Ipc, [EstimateMsg], ()>,
}

impl Samples {
    fn open(node: &Node<Ipc>, run: &str, robot: u32, limits: Limits) -> Result<Self> {
        let service = estimate_service(node, run, robot, limits)?;
        let publisher = slice_publisher(&service, limits.estimates_per_sample())?;
        Ok(Self { service, publisher })
    }
}
