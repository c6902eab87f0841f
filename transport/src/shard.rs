//! A shard's ports.

use std::cell::{Cell, RefCell};
use std::time::Duration;

use iceoryx2::port::listener::Listener;
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::settings::robot_wake;
use swarm_wire::{EstimateBatchHeader, EstimateMsg, Observation, ShardBitsHeader, services};

use crate::answer::LastTaken;
use crate::bell::BellRinger;
use crate::channels::*;
use crate::door::{DOOR_ROBOTS, Door};
use crate::namespace::{Namespace, route_robot};
use crate::{Ipc, Limits, Result, err, node};

/// What runs as a robot, as its shard sees it: what decides where the robot's services live
/// and how it answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RobotKind {
    /// `swarm robot`, this project's own code: in the run's namespace; in lockstep it is
    /// woken through its bell and answers in the bell's answer slot alone, so its shard
    /// makes it no wake-up event and no estimate service, and its collision service only
    /// once it has samples for it.
    BuiltIn,
    /// A robot program run with `--no-sandbox`: in the run's namespace, answering with
    /// samples, or in lockstep in its bell's answer slot if it opens its bell (a Python
    /// robot does not).
    Program,
    /// A sandboxed robot program: its services and its bell in a namespace of its own
    /// ([`crate::namespace`]), answering as a program run without one, and waking the shard through the
    /// shard's door ([`crate::door`]) or a wake service of its own.
    Sandboxed,
}

impl RobotKind {
    /// Whether a robot of this kind has its bell alone in a run of `limits`: it is woken
    /// through its bell only and answers in the bell's answer slot only, with no wake-up
    /// event service and no estimate service. This project's own robots in lockstep; the
    /// robot's ports (`crate::robot`) and its shard's both ask this.
    ///
    /// An iceoryx2 service is files and segments to make for each robot at start-up, and a
    /// port on it more; the bell is one segment. A sample costs each tick a loan, a send, a
    /// receive and a release; a slot is one copy each way (`crate::answer`). The slot holds the
    /// newest answer only, which loses nothing in lockstep: a robot is given a tick only once
    /// its shard has read or stood in for the one before, so a robot answering several ticks
    /// at once was late for all but the newest. A robot program answers in its slot and waits
    /// on its bell too if it opens one, but keeps both services: a Python robot, which does
    /// not open its bell, is woken on its listener and answers with samples, and so is every
    /// robot in a windowed run (no bell), where every answer counts.
    pub fn has_bell_alone(self, limits: Limits) -> bool {
        limits.is_lockstep() && self == RobotKind::BuiltIn
    }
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

/// A shard's ports: the bits subscriber from the world and its wake-up listener; per robot
/// of the shard, the collision publisher, in lockstep its bell, and the robot's wake-up
/// notifier and estimate subscriber unless the robot has its bell alone (see
/// [`RobotKind::has_bell_alone`]); and the batch publisher to the monitor with the
/// monitor's wake-up notifier.
///
/// A built-in robot in lockstep starts without a collision subscriber (see `RobotPorts`), and its
/// shard makes that robot's collision service and publisher only when it first has samples
/// for it. It holds them until the robot has subscribed, asking it to
/// ([`robot_wake::SUBSCRIBE`]), and sends them then ([`ShardPorts::send_held`]).
pub struct ShardPorts {
    _node: Node<Ipc>,
    /// Per robot, the node in its own namespace, for a sandboxed robot program.
    own_nodes: Vec<Option<Node<Ipc>>>,
    /// Per robot, the listener of its own copy of the shard's wake-up (a sandboxed robot
    /// cannot reach the shard's shared one).
    own_wakes: Vec<Option<Listener<Ipc>>>,
    /// With sandboxed robots or built-in robots in lockstep: the door they knock on when
    /// they have answered ([`crate::door`]); a sandboxed robot that cannot open it wakes
    /// the shard on its own listener, a built-in one on the shard's.
    door: Option<Door>,
    /// With a door or sandboxed robots: one epoll set over the shard's wake-up listener,
    /// the door and the sandboxed robots' own listeners.
    epoll: Option<std::os::fd::OwnedFd>,
    /// When the shard last looked at every robot: with a door, at least every
    /// [`LOOK_AT_EVERYONE`], however often it is woken (a robot that clears other robots'
    /// knocks must not make their answers wait for their deadline).
    looked_at_everyone: Cell<std::time::Instant>,
    first_robot: u32,
    bits_service: BitsService,
    bits: Subscriber<Ipc, [u8], ShardBitsHeader>,
    wake: Listener<Ipc>,
    /// Per robot, its collision service and publisher, once made.
    collision: Vec<RefCell<Option<Downstream>>>,
    /// Per robot, whether its collision service could not be made when it was needed.
    unserved: Vec<Cell<bool>>,
    /// Per robot, observations held until it has subscribed, oldest first: at most
    /// `hold_at_most`, the newest.
    held: Vec<RefCell<Vec<Observation>>>,
    /// What a robot's subscriber buffer takes: a robot that stays behind longer would lose
    /// the rest in its channel anyway, and its shard holds no more than that for it.
    hold_at_most: usize,
    /// How many robots have observations held.
    holding: Cell<usize>,
    observations_per_sample: usize,
    /// Per robot, the notifier of its wake-up event, unless its bell is its only wake-up (a
    /// built-in robot in lockstep: see [`RobotKind::has_bell_alone`]).
    robot_wake: Vec<Option<Notifier<Ipc>>>,
    /// Per robot in lockstep, its bell (`crate::bell`): how it is woken once its process
    /// waits on it.
    bells: Vec<Option<BellRinger>>,
    /// Per robot, the subscriber to its estimate samples, if it may answer with samples.
    samples: Vec<Option<Subscriber<Ipc, [EstimateMsg], ()>>>,
    /// Per robot, the answer read last from its answer slot (`crate::answer`).
    slot_last: Vec<LastTaken>,
    /// Estimates read from answer slots so far.
    slot_reads: Cell<u64>,
    /// Per robot, whether its process said hello in its answer slot: then it answers
    /// there, and its samples are not looked at (an empty receive is most of what reading
    /// a robot costs) until its process is replaced ([`ShardPorts::ready_for_new_process`]).
    hello_in_slot: Vec<Cell<bool>>,
    run: String,
    limits: Limits,
    batch: Publisher<Ipc, [EstimateMsg], EstimateBatchHeader>,
    monitor_wake: Notifier<Ipc>,
}

/// The ports of one robot of a shard, made in turn by [`ShardPorts::create`].
struct OneRobot {
    collision: Option<Downstream>,
    robot_wake: Option<Notifier<Ipc>>,
    bell: Option<BellRinger>,
    samples: Option<Subscriber<Ipc, [EstimateMsg], ()>>,
    own_wake: Option<Listener<Ipc>>,
    own_node: Option<Node<Ipc>>,
}

impl OneRobot {
    /// Robot `robot`'s ports, on the shard's `node` or, sandboxed, on a node in the
    /// robot's own namespace (admitted to the shard's `door` if it has one).
    fn create(
        node: &Node<Ipc>,
        run: &str,
        shard: u32,
        robot: u32,
        kind: RobotKind,
        limits: Limits,
        door: &Option<Door>,
    ) -> Result<Self> {
        let own = match kind {
            RobotKind::Sandboxed => {
                route_robot(run, robot)?;
                if let Some(door) = door
                    && let Err(e) = door.admit(robot)
                {
                    tracing::debug!("robot {robot} wakes its shard on its own listener: {e}");
                }
                Some(
                    Namespace::of_robot(run, robot)
                        .node(run, &format!("shard-{shard}-for-robot-{robot}"))?,
                )
            }
            RobotKind::BuiltIn | RobotKind::Program => None,
        };
        let at = own.as_ref().unwrap_or(node);
        let bell_alone = kind.has_bell_alone(limits);
        // Any other robot subscribes before its hello, and nothing is sent to it before.
        let collision = if bell_alone {
            None
        } else {
            Some(Downstream::new(at, run, robot, limits, true)?)
        };
        let robot_wake = if bell_alone {
            None
        } else {
            Some(
                event_service(at, &services::robot_wake(run, robot), limits.robot_wake())?
                    .notifier_builder()
                    .create()
                    .map_err(|e| err("robot wake notifier", e))?,
            )
        };
        // In lockstep every robot may wait on a bell, a robot program too: a bell is the
        // robot's own segment (in its own directory when sandboxed), whose content only says
        // how to wake that robot, so what a program writes there reaches no one else.
        let namespace = match kind {
            RobotKind::Sandboxed => Namespace::of_robot(run, robot),
            RobotKind::BuiltIn | RobotKind::Program => Namespace::of_run(run),
        };
        let bell = limits
            .is_lockstep()
            .then(|| BellRinger::create(&namespace, robot))
            .transpose()?;
        let samples = (!bell_alone)
            .then(|| estimate_subscriber(at, run, robot, limits))
            .transpose()?;
        let own_wake = match &own {
            Some(own) => Some(
                shard_wake_service(own, run, shard, limits)?
                    .listener_builder()
                    .create()
                    .map_err(|e| err(format!("wake listener of robot {robot}"), e))?,
            ),
            None => None,
        };
        Ok(Self {
            collision,
            robot_wake,
            bell,
            samples,
            own_wake,
            own_node: own,
        })
    }
}

impl ShardPorts {
    /// Creates shard `shard`'s ports in run `run`, for robots of the `kind` it gives each.
    pub fn create(
        run: &str,
        shard: u32,
        limits: Limits,
        kind: impl Fn(u32) -> RobotKind,
    ) -> Result<Self> {
        let node = node(run, &format!("shard-{shard}"))?;
        let robots = limits.shard_robots(shard);
        let mut collision = Vec::with_capacity(robots.len());
        let mut robot_wake = Vec::with_capacity(robots.len());
        let mut samples = Vec::with_capacity(robots.len());
        let mut bells = Vec::with_capacity(robots.len());
        let mut own_nodes = Vec::with_capacity(robots.len());
        let mut own_wakes = Vec::with_capacity(robots.len());
        // The door is a fast path: without one (a socket path too long for a long run id,
        // say) sandboxed robots wake the shard on listeners of their own, and built-in
        // robots on the shard's listener.
        let door = (robots.len() <= DOOR_ROBOTS
            && robots
                .clone()
                .any(|r| kind(r) == RobotKind::Sandboxed || kind(r).has_bell_alone(limits)))
        .then(|| Door::create(run, shard))
        .and_then(|door| {
            door.map_err(|e| tracing::debug!("shard {shard}: no door: {e}"))
                .ok()
        });
        for robot in robots.clone() {
            let one = OneRobot::create(&node, run, shard, robot, kind(robot), limits, &door)?;
            collision.push(RefCell::new(one.collision));
            robot_wake.push(one.robot_wake);
            bells.push(one.bell);
            samples.push(one.samples);
            own_wakes.push(one.own_wake);
            own_nodes.push(one.own_node);
        }
        let (bits_service, bits, wake) = shard_inbox(&node, run, shard, limits)?;
        let batch = batch_publisher(&node, run, shard, limits)?;
        let monitor_wake = monitor_notifier(&node, run, limits)?;
        let epoll = wake_set(&wake, door.as_ref(), &own_wakes)?;
        Ok(Self {
            _node: node,
            own_nodes,
            own_wakes,
            door,
            epoll,
            looked_at_everyone: Cell::new(std::time::Instant::now()),
            first_robot: robots.start,
            bits_service,
            bits,
            wake,
            held: (0..collision.len()).map(|_| RefCell::default()).collect(),
            unserved: (0..collision.len()).map(|_| Cell::new(false)).collect(),
            holding: Cell::new(0),
            hold_at_most: limits.downstream_channel().buffer * limits.observations_per_sample(),
            collision,
            observations_per_sample: limits.observations_per_sample(),
            robot_wake,
            slot_last: (0..bells.len()).map(|_| LastTaken::default()).collect(),
            bells,
            slot_reads: Cell::new(0),
            hello_in_slot: (0..robots.len()).map(|_| Cell::new(false)).collect(),
            samples,
            run: run.to_string(),
            limits,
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
    ///
    /// To a robot that has not subscribed yet they are held (the newest that its
    /// subscriber's buffer would take), and the robot is asked to subscribe; `Ok(false)`
    /// then if no robot process heard that.
    pub fn send_observations(&self, robot: u32, observations: &[Observation]) -> Result<bool> {
        let i = (robot - self.first_robot) as usize;
        let mut collision = self.collision[i].borrow_mut();
        let down = match collision.as_mut() {
            Some(down) => down,
            None => match shm_has_room().and_then(|()| {
                Downstream::new(self.node_of(i), &self.run, robot, self.limits, false)
            }) {
                Ok(down) => {
                    if self.unserved[i].take() {
                        tracing::warn!("robot {robot} has its collision service after all");
                    }
                    collision.insert(down)
                }
                // Made when first needed (a built-in robot in lockstep gets its bits with
                // its wake-up): one that cannot be made now (a full /dev/shm) leaves this
                // robot without observations, counted late by its shard, not the run
                // failed; it is tried again with the next ticks.
                Err(e) => {
                    if !self.unserved[i].replace(true) {
                        tracing::warn!(
                            "robot {robot} gets no observations while its collision service \
                             cannot be made ({e}: is /dev/shm full?); it counts as late until \
                             it can"
                        );
                    }
                    return Ok(false);
                }
            },
        };
        let mut held = self.held[i].borrow_mut();
        if held.is_empty() && down.subscribed() {
            return self.send_on(down, robot, observations);
        }
        if held.is_empty() {
            self.holding.set(self.holding.get() + 1);
        }
        held.extend_from_slice(observations);
        let dropped = held.len().saturating_sub(self.hold_at_most);
        held.drain(..dropped);
        if down.subscribed() {
            let sent = self.send_on(down, robot, &held)?;
            held.clear();
            self.holding.set(self.holding.get() - 1);
            return Ok(sent);
        }
        Ok(self.notify_robot(robot, robot_wake::SUBSCRIBE)? > 0)
    }

    /// Sends the observations held for robots that have subscribed since, and wakes them
    /// to read them; how many robots it sent to.
    pub fn send_held(&self) -> Result<usize> {
        if self.holding.get() == 0 {
            return Ok(0);
        }
        let mut sent = 0;
        for (i, held) in self.held.iter().enumerate() {
            let mut held = held.borrow_mut();
            if held.is_empty() {
                continue;
            }
            let mut collision = self.collision[i].borrow_mut();
            let Some(down) = collision.as_mut() else {
                continue;
            };
            if !down.subscribed() {
                continue;
            }
            let robot = self.first_robot + i as u32;
            self.send_on(down, robot, &held)?;
            held.clear();
            self.holding.set(self.holding.get() - 1);
            self.notify_robot(robot, robot_wake::READ_SAMPLES)?;
            sent += 1;
        }
        Ok(sent)
    }

    fn send_on(&self, down: &Downstream, robot: u32, observations: &[Observation]) -> Result<bool> {
        send_in_slices(
            &down.publisher,
            observations,
            self.observations_per_sample,
            || format!("observations to robot {robot}"),
        )
    }

    /// How many of the shard's robots it has made a collision publisher for.
    pub fn collision_publishers(&self) -> usize {
        self.collision
            .iter()
            .filter(|c| c.borrow().is_some())
            .count()
    }

    /// Whether robot `robot` (a global index) starts without a collision subscriber, so
    /// that its first process gets tick 1 carried by its wake-up.
    pub fn starts_unsubscribed(&self, robot: u32) -> bool {
        // Exactly the robots that answer in their slot alone have no estimate subscriber.
        self.samples[(robot - self.first_robot) as usize].is_none()
    }

    /// Opens the connections to every robot's collision subscriber and wake-up listener now
    /// (iceoryx2 opens them on first use otherwise), so their cost is paid at start-up and
    /// not by the first ticks.
    pub fn connect_robots(&self) -> Result<()> {
        use iceoryx2::port::update_connections::UpdateConnections;
        for (i, (collision, notifier)) in self.collision.iter().zip(&self.robot_wake).enumerate() {
            let robot = self.first_robot + i as u32;
            if let Some(down) = collision.borrow().as_ref() {
                down.publisher
                    .update_connections()
                    .map_err(|e| err(format!("connecting to robot {robot}"), e))?;
            }
            if let Some(notifier) = notifier {
                notifier
                    .update_connections()
                    .map_err(|e| err(format!("connecting to robot {robot}'s wake-up"), e))?;
            }
        }
        Ok(())
    }

    /// Readies robot `robot` (a global index) for a new process of it: call it when its
    /// process died, before a new one can start. The shard reads the robot's samples again
    /// (if it may answer with samples) until the new process says hello in its slot.
    ///
    /// Observations held for the dead process are dropped: its successor starts at the
    /// ticks sent after it said hello.
    pub fn ready_for_new_process(&mut self, robot: u32) {
        let held = self.held[(robot - self.first_robot) as usize].get_mut();
        if !held.is_empty() {
            held.clear();
            self.holding.set(self.holding.get() - 1);
        }
        let i = (robot - self.first_robot) as usize;
        // Its next process says again where it answers.
        self.hello_in_slot[i].set(false);
    }

    /// The node robot `i` (its index in the shard) is served from: its own namespace's for
    /// a sandboxed robot, else the shard's.
    fn node_of(&self, i: usize) -> &Node<Ipc> {
        self.own_nodes[i].as_ref().unwrap_or(&self._node)
    }

    /// How many of its robots may answer with samples (it has their estimate subscriber).
    pub fn estimate_subscribers(&self) -> usize {
        self.samples.iter().filter(|s| s.is_some()).count()
    }

    /// Estimates read from the robots' answer slots so far (`crate::answer`).
    pub fn estimates_from_slots(&self) -> u64 {
        self.slot_reads.get()
    }

    /// Robot `i`'s answer in its slot if it is whole and was not read before.
    fn new_answer_in_slot(&self, i: usize) -> Option<EstimateMsg> {
        let answer = self.slot_last[i].take_if_new(self.bells[i].as_ref()?.answer()?)?;
        if answer.tick == swarm_wire::HELLO_TICK {
            self.hello_in_slot[i].set(true);
        }
        Some(answer)
    }

    /// Wakes robot `robot` (a global index) to read its observation samples (unless they
    /// are held until it subscribes: it has been asked to, then).
    pub fn wake_robot(&self, robot: u32) -> Result<()> {
        if self.held[(robot - self.first_robot) as usize]
            .borrow()
            .is_empty()
        {
            self.notify_robot(robot, robot_wake::READ_SAMPLES)?;
        }
        Ok(())
    }

    /// Wakes robot `robot` (a global index) with the observation `collided` of the tick
    /// after the newest one it was given, carried by the wake-up itself (no sample); only
    /// for a robot that has answered every tick it was given. `Ok(false)` if it reached no
    /// robot process.
    pub fn carry_observation(&self, robot: u32, collided: u8) -> Result<bool> {
        Ok(self.notify_robot(robot, robot_wake::next_tick(collided))? > 0)
    }

    /// Tells robot `robot` (a global index) that the run is over: nothing more will come.
    pub fn end_run(&self, robot: u32) -> Result<()> {
        self.notify_robot(robot, robot_wake::RUN_OVER)?;
        Ok(())
    }

    /// Tells robot `robot` that its shard is here though it has nothing to hand on
    /// ([`robot_wake::STILL_HERE`]).
    pub fn still_here(&self, robot: u32) -> Result<()> {
        self.notify_robot(robot, robot_wake::STILL_HERE)?;
        Ok(())
    }

    /// Process ids of what publishes this shard's bits: the world (or, on a robots' host,
    /// the gateway standing in for it). Empty once it has removed its publisher; a process
    /// that died keeps its entry until its resources are cleaned up (see
    /// [`crate::process_alive`]).
    pub fn bits_sources(&self) -> Vec<u32> {
        publisher_pids(&self.bits_service)
    }

    /// Raises event `id` on robot `robot`'s wake-up; how many robot processes it reached. A
    /// robot that waits on its bell gets an observation on the bell alone, and any other
    /// event on its listener with a ring of the bell that says so; a robot whose bell is its
    /// only wake-up gets everything on the bell, where it waits for a process that has not
    /// opened the bell yet (reached none then).
    fn notify_robot(&self, robot: u32, id: usize) -> Result<usize> {
        let local = (robot - self.first_robot) as usize;
        let Some(notifier) = &self.robot_wake[local] else {
            let Some(bell) = &self.bells[local] else {
                return Ok(0);
            };
            match robot_wake::carried(id) {
                Some(collided) => bell.carry(collided),
                None => bell.raise(id),
            }
            return Ok(usize::from(bell.has_waiter()));
        };
        let bell = self.bells[local].as_ref().filter(|b| b.has_waiter());
        if let (Some(bell), Some(collided)) = (bell, robot_wake::carried(id)) {
            bell.carry(collided);
            return Ok(1);
        }
        let reached = notifier
            .notify_with_custom_event_id(EventId::new(id))
            .map_err(|e| err(format!("waking robot {robot}"), e))?;
        if let Some(bell) = bell {
            bell.raise(id);
        }
        Ok(reached)
    }

    /// Calls `f(i, sample)` for every sample waiting from the shard's robots `robots`
    /// (indices `i` in the shard), or from all of them if `None`; for a robot with a bell,
    /// the answer in its slot if it is new, as a sample of one. A sample is whatever the
    /// robot sent: the caller checks it.
    pub fn drain_estimates(
        &self,
        robots: Option<&[usize]>,
        mut f: impl FnMut(usize, &[EstimateMsg]),
    ) -> Result<usize> {
        let mut count = 0;
        let mut drain = |i: usize| -> Result<()> {
            let samples = self.samples[i].as_ref();
            if let Some(subscriber) = samples.filter(|_| !self.hello_in_slot[i].get()) {
                while let Some(sample) = subscriber.receive().map_err(|e| {
                    err(
                        format!(
                            "receiving estimate of robot {}",
                            self.first_robot + i as u32
                        ),
                        e,
                    )
                })? {
                    f(i, sample.payload());
                    count += 1;
                }
            }
            if let Some(estimate) = self.new_answer_in_slot(i) {
                self.slot_reads.set(self.slot_reads.get() + 1);
                f(i, std::slice::from_ref(&estimate));
                count += 1;
            }
            Ok(())
        };
        match robots {
            Some(list) => list.iter().try_for_each(|&i| drain(i))?,
            None => (0..self.samples.len()).try_for_each(&mut drain)?,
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
        let robots = self.samples.len();
        let mut on_shared = |activation: EventActivation| {
            let id = activation.id.as_value();
            if id >= robots {
                woke.world = true;
            } else {
                woke.robots.push(id);
            }
        };
        let Some(epoll) = &self.epoll else {
            let woken = wait_for_events(&self.wake, timeout, on_shared)?;
            woke.timed_out = woken == 0;
            return Ok(());
        };
        // Sandboxed robots knock on the door, or wake the shard on listeners of their own:
        // wait on all at once, with room for every one of them to be ready (a smaller
        // buffer costs a wait for each bufferful of robots that answered). A knock may wait
        // on the door with no datagram on its way (see `Door::look`): then look first.
        let (timeout, shortened) = match &self.door {
            Some(door) if door.pending() => (timeout.min(door.wait_while_pending()), true),
            _ => (timeout, false),
        };
        let mut ready = Vec::with_capacity(robots + 2);
        let timeout = rustix::time::Timespec::try_from(timeout).unwrap_or(rustix::time::Timespec {
            tv_sec: 1,
            tv_nsec: 0,
        });
        match rustix::event::epoll::wait(
            epoll,
            rustix::buffer::spare_capacity(&mut ready),
            Some(&timeout),
        ) {
            Ok(_) | Err(rustix::io::Errno::INTR) => {}
            Err(e) => return Err(err("waiting for wake-ups", e)),
        }
        let mut own_woken = Vec::new();
        // A timeout drains everything, as `wait_for_events` does (see there), and so does
        // the safety net: every robot at least every `LOOK_AT_EVERYONE`.
        let now = std::time::Instant::now();
        let all = (ready.is_empty() && !shortened)
            || now.duration_since(self.looked_at_everyone.get()) >= LOOK_AT_EVERYONE;
        if all {
            self.looked_at_everyone.set(now);
        }
        let shared = all || ready.iter().any(|e| e.data.u64() == SHARED_WAKE);
        let mut woken = if shared {
            drain_events(&self.wake, &mut on_shared)?
        } else {
            0
        };
        if let Some(door) = &self.door {
            let readable = ready.iter().any(|e| e.data.u64() == DOOR);
            if readable || door.pending() || all {
                door.look(readable || all, |i| {
                    if i < robots {
                        own_woken.push(i);
                    }
                });
            }
        }
        let mut drain_own = |i: usize| -> Result<()> {
            if let Some(listener) = &self.own_wakes[i]
                && drain_events(listener, |_| {})? > 0
            {
                own_woken.push(i);
            }
            Ok(())
        };
        // Only the listeners epoll names: one with a datagram waiting always is (level
        // triggered), and a look at everything reads every robot's estimates anyway (the
        // caller, on `timed_out`); a listener drained with nothing in it costs a `recvfrom`.
        for event in &ready {
            let data = event.data.u64();
            if data != SHARED_WAKE && data != DOOR {
                drain_own(data as usize)?;
            }
        }
        woken += own_woken.len() as u64;
        woke.robots.extend(own_woken);
        woke.timed_out = all || woken == 0;
        Ok(())
    }
}

/// How often a shard with sandboxed robots looks at every robot's estimates whatever woke
/// it (a safety net; see [`crate::door`]).
const LOOK_AT_EVERYONE: Duration = Duration::from_millis(100);

/// The epoll key of a shard's door.
const DOOR: u64 = u64::MAX - 1;

/// The epoll key of the shard's shared wake-up listener; a sandboxed robot's listener is
/// keyed by the robot's index in the shard.
const SHARED_WAKE: u64 = u64::MAX;

/// One epoll set over the shard's wake-up listener, its door and the listeners of its
/// sandboxed robots, if it has any (else it waits on its one listener alone).
fn wake_set(
    shared: &Listener<Ipc>,
    door: Option<&Door>,
    own: &[Option<Listener<Ipc>>],
) -> Result<Option<std::os::fd::OwnedFd>> {
    use rustix::event::epoll;
    if door.is_none() && own.iter().all(Option::is_none) {
        return Ok(None);
    }
    let set = epoll::create(epoll::CreateFlags::CLOEXEC).map_err(|e| err("epoll", e))?;
    let add = |listener: &Listener<Ipc>, key: u64| {
        // SAFETY: the listener keeps its socket open for as long as the shard holds it,
        // and the set is dropped with the shard's ports.
        let fd = unsafe {
            std::os::fd::BorrowedFd::borrow_raw(listener.file_descriptor().native_handle())
        };
        epoll::add(
            &set,
            fd,
            epoll::EventData::new_u64(key),
            epoll::EventFlags::IN,
        )
        .map_err(|e| err("epoll", e))
    };
    add(shared, SHARED_WAKE)?;
    if let Some(door) = door {
        epoll::add(
            &set,
            door.socket(),
            epoll::EventData::new_u64(DOOR),
            epoll::EventFlags::IN,
        )
        .map_err(|e| err("epoll", e))?;
    }
    for (i, listener) in own.iter().enumerate() {
        if let Some(listener) = listener {
            add(listener, i as u64)?;
        }
    }
    Ok(Some(set))
}

/// Free space `/dev/shm` must have before a shard makes a segment while the run goes on.
const ROOM_FOR_A_SEGMENT: u64 = 1 << 20;

/// Whether `/dev/shm` has room for another of a robot's segments. iceoryx2 sizes its
/// segments with `ftruncate`, and the pages come when first touched: on a full tmpfs that
/// touch is a SIGBUS, not an error, so a shard looks before it makes one mid-run.
fn shm_has_room() -> Result<()> {
    match rustix::fs::statvfs("/dev/shm") {
        Ok(fs) if fs.f_bavail.saturating_mul(fs.f_frsize) < ROOM_FOR_A_SEGMENT => Err(format!(
            "/dev/shm is full ({} KiB free)",
            fs.f_bavail.saturating_mul(fs.f_frsize) / 1024
        )
        .into()),
        _ => Ok(()),
    }
}

/// A robot's collision service and the shard's publisher on it.
struct Downstream {
    service: Channel<[Observation]>,
    publisher: Publisher<Ipc, [Observation], ()>,
    /// The robot has subscribed: a process of it that replaces this one subscribes before
    /// its hello (`RobotPorts`), so this stays true.
    subscribed: bool,
}

impl Downstream {
    fn new(
        node: &Node<Ipc>,
        run: &str,
        robot: u32,
        limits: Limits,
        subscribed: bool,
    ) -> Result<Self> {
        let service = collision_service(node, run, robot, limits)?;
        let publisher = slice_publisher(&service, limits.observations_per_sample())?;
        Ok(Self {
            service,
            publisher,
            subscribed,
        })
    }

    /// Whether the robot's subscriber is there (looked up in shared memory until it is).
    fn subscribed(&mut self) -> bool {
        use iceoryx2::service::port_factory::PortFactory;
        self.subscribed =
            self.subscribed || self.service.dynamic_config().number_of_subscribers() > 0;
        self.subscribed
    }
}

/// The shard's subscriber to robot `robot`'s estimate samples.
fn estimate_subscriber(
    node: &Node<Ipc>,
    run: &str,
    robot: u32,
    limits: Limits,
) -> Result<Subscriber<Ipc, [EstimateMsg], ()>> {
    estimate_service(node, run, robot, limits)?
        .subscriber_builder()
        .buffer_size(limits.upstream_channel().buffer)
        .create()
        .map_err(|e| err(format!("estimate subscriber of robot {robot}"), e))
}
