//! A robot's wake-ups (`swarm_wire::settings::robot_wake`), between a real shard's ports and
//! a real robot's ports in one process: a carried observation is the tick after the newest
//! one the robot was given, comes before the samples of the same wake-up, and is dropped
//! (never misplaced) when it cannot be put in order; the end of the run is a wake-up of its
//! own, and a shard can tell whether the world that feeds it is still there. And the other
//! way: a robot whose shard has no room yet for its estimates loses those, not its run.

use std::time::Duration;
use swarm_wire::spec::Start;

use swarm_transport::{
    Limits, Namespace, RobotKind, RobotPorts, ShardPorts, ShardWake, WorldPorts,
};
use swarm_wire::{EstimateMsg, Observation};

const WAIT: Duration = Duration::from_secs(5);

/// A one-robot run of its own.
const LIMITS: Limits = Limits {
    robots: 1,
    window: 4,
    shard_size: 1,
    robots_act: false,
};

fn observation(tick: u32, collided: u8) -> Observation {
    Observation {
        tick,
        collided,
        published_ns: 1_000 + u64::from(tick),
        ..Observation::default()
    }
}

/// A shard and a robot of a one-robot run of its own; the run's files go with the guard.
struct Pair {
    run: String,
    shard: Option<ShardPorts>,
    robot: Option<RobotPorts>,
}

impl Pair {
    /// A windowed run's pair, whose robot joins (it learns its first tick from a sample).
    fn new(name: &str) -> Self {
        Self::joining(name, LIMITS, true, true)
    }

    /// A pair of a run with `limits`, whose shard trusts its robot or not.
    fn with(name: &str, limits: Limits, trusted: bool) -> Self {
        Self::joining(name, limits, trusted, true)
    }

    /// A pair whose robot `joins` the run late or starts with it (then its first tick is 1).
    fn joining(name: &str, limits: Limits, trusted: bool, joins: bool) -> Self {
        let kind = if trusted {
            RobotKind::BuiltIn
        } else {
            RobotKind::Program
        };
        Self::of_kind(name, limits, kind, joins)
    }

    /// A pair whose robot is of `kind`: a sandboxed one in its own namespace (reached here,
    /// in one process, through the route its shard made).
    fn of_kind(name: &str, limits: Limits, kind: RobotKind, joins: bool) -> Self {
        swarm_transport::quiet_iceoryx_log();
        let run = format!("t{}{name}", std::process::id());
        let shard = ShardPorts::create(&run, 0, limits, |_| kind).expect("shard ports");
        let namespace = match kind {
            RobotKind::Sandboxed => Namespace::of_robot_inside(&run, 0),
            RobotKind::BuiltIn | RobotKind::Program => Namespace::of_run(&run),
        };
        let robot = RobotPorts::open(&namespace, &run, 0, limits, Start::from_flag(joins), kind)
            .expect("robot ports");
        Self {
            run,
            shard: Some(shard),
            robot: Some(robot),
        }
    }

    fn shard(&self) -> &ShardPorts {
        self.shard.as_ref().unwrap()
    }

    /// The shard sends tick `tick` as a sample and wakes the robot to read it.
    fn send_sample(&self, tick: u32, collided: u8) {
        let shard = self.shard();
        assert!(
            shard
                .send_observations(0, &[observation(tick, collided)])
                .unwrap()
        );
        shard.wake_robot(0).unwrap();
    }

    /// What the robot receives after one wait.
    fn wake_and_receive(&self) -> Vec<(u32, u8, u64)> {
        let robot = self.robot();
        assert!(robot.wait(WAIT).unwrap(), "the robot was not woken");
        let mut got = Vec::new();
        robot.receive(&mut got).unwrap();
        got.iter()
            .map(|o| (o.tick, o.collided, o.published_ns))
            .collect()
    }

    fn robot(&self) -> &RobotPorts {
        self.robot.as_ref().unwrap()
    }

    fn unplaced(&self) -> u64 {
        self.robot().unplaced_observations()
    }
}

impl Drop for Pair {
    fn drop(&mut self) {
        self.robot.take();
        self.shard.take();
        let _ = swarm_transport::cleanup::remove_run(&self.run);
    }
}

#[test]
fn a_sandboxed_robot_in_its_own_namespace_gets_its_ticks_and_wakes_its_shard_on_its_own_listener() {
    let pair = Pair::of_kind("own", LIMITS, RobotKind::Sandboxed, true);
    let shard = pair.shard();
    let dir = swarm_transport::namespace::robot_dir(&pair.run, 0);
    // Its services are in its directory, none in /dev/shm's own list.
    let prefix = swarm_transport::namespace::robot_prefix(&pair.run, 0);
    let outside = std::fs::read_dir("/dev/shm")
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        .count();
    assert_eq!(outside, 0);
    assert!(std::fs::read_dir(&dir).unwrap().count() > 3);
    pair.send_sample(1, 1);
    assert_eq!(pair.wake_and_receive(), vec![(1, 1, 1_001)]);
    let robot = pair.robot();
    assert!(robot.shard_alive());
    let answer = EstimateMsg::hello(0, 77);
    assert!(robot.publish(&[answer]).unwrap());
    robot.wake_shard().unwrap();
    let mut woke = ShardWake::default();
    shard.wait(WAIT, &mut woke).unwrap();
    assert_eq!(woke.robots, vec![0], "woken on the robot's own listener");
    let mut got = Vec::new();
    shard
        .drain_estimates(Some(&woke.robots), |i, sample| got.push((i, sample[0].pid)))
        .unwrap();
    assert_eq!(got, vec![(0, 77)]);
}

#[test]
fn a_carried_observation_is_the_tick_after_the_newest_and_comes_before_samples() {
    let pair = Pair::new("order");
    let shard = pair.shard();
    pair.send_sample(1, 1);
    assert_eq!(pair.wake_and_receive(), vec![(1, 1, 1_001)]);

    assert!(shard.carry_observation(0, 0).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![(2, 0, 0)]);

    // Tick 3 carried, then tick 4 as a sample, before the robot wakes: in tick order.
    assert!(shard.carry_observation(0, 1).unwrap());
    pair.send_sample(4, 0);
    assert_eq!(pair.wake_and_receive(), vec![(3, 1, 0), (4, 0, 1_004)]);

    assert!(shard.carry_observation(0, 1).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![(5, 1, 0)]);
    assert_eq!(pair.unplaced(), 0);
}

#[test]
fn carried_observations_that_cannot_be_ordered_are_dropped_not_misplaced() {
    let pair = Pair::new("unordered");
    let shard = pair.shard();
    // A robot that was never given a tick cannot place a carried one.
    assert!(shard.carry_observation(0, 1).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![]);
    assert_eq!(pair.unplaced(), 1);

    pair.send_sample(1, 0);
    assert_eq!(pair.wake_and_receive(), vec![(1, 0, 1_001)]);
    // Two carried before one wait: their order is lost, so neither is used.
    assert!(shard.carry_observation(0, 0).unwrap());
    assert!(shard.carry_observation(0, 1).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![]);
    assert_eq!(pair.unplaced(), 3);
    // The next sample still arrives whole.
    pair.send_sample(4, 1);
    assert_eq!(pair.wake_and_receive(), vec![(4, 1, 1_004)]);
}

#[test]
fn the_end_of_the_run_is_a_wake_up_that_carries_no_observation() {
    let pair = Pair::new("end");
    pair.send_sample(1, 1);
    assert_eq!(pair.wake_and_receive(), vec![(1, 1, 1_001)]);
    assert!(!pair.robot().run_over());

    pair.shard().end_run(0).unwrap();
    assert_eq!(pair.wake_and_receive(), vec![]);
    assert!(pair.robot().run_over());
    assert_eq!(pair.unplaced(), 0);
}

#[test]
fn a_shard_names_the_world_as_its_bits_source_until_the_world_leaves() {
    let pair = Pair::new("source");
    assert_eq!(pair.shard().bits_sources(), Vec::<u32>::new());
    let world = WorldPorts::create(&pair.run, LIMITS).expect("world ports");
    assert_eq!(pair.shard().bits_sources(), vec![std::process::id()]);
    assert!(swarm_transport::process_alive(std::process::id()));
    drop(world);
    assert_eq!(pair.shard().bits_sources(), Vec::<u32>::new());
}

#[test]
fn estimates_a_busy_shard_has_no_room_for_are_dropped_and_the_robot_goes_on() {
    let mut pair = Pair::new("crowded");
    let estimate = |tick| swarm_wire::EstimateMsg {
        tick,
        ..swarm_wire::EstimateMsg::hello(0, std::process::id())
    };
    // With W = 4 the shard holds W + 2 of a robot's samples (one estimate each here,
    // `estimates_per_sample` = 4 is only the most): more before it reads are dropped.
    let room = LIMITS.window + 2;
    for tick in 1..=room {
        assert!(pair.robot().publish(&[estimate(tick)]).unwrap());
    }
    assert_eq!(pair.robot().crowded_publishes(), 0);
    assert!(pair.robot().publish(&[estimate(room + 1)]).unwrap());
    assert_eq!(pair.robot().crowded_publishes(), 1);
    let mut got = Vec::new();
    pair.shard()
        .drain_estimates(None, |_, sample| got.extend(sample.iter().map(|e| e.tick)))
        .unwrap();
    assert_eq!(got, (1..=room).collect::<Vec<_>>());
    // Read, there is room again.
    assert!(pair.robot().publish(&[estimate(room + 2)]).unwrap());
    assert_eq!(pair.robot().crowded_publishes(), 1);
    // With no shard at all, a publish reaches nobody.
    pair.shard.take();
    assert!(!pair.robot().publish(&[estimate(room + 3)]).unwrap());
}

/// The same one-robot run in lockstep.
const LOCKSTEP: Limits = Limits {
    window: 1,
    ..LIMITS
};

/// Ticks of the estimates the shard reads now, per call of its closure.
fn drained(pair: &Pair) -> Vec<Vec<u32>> {
    let mut got = Vec::new();
    pair.shard()
        .drain_estimates(None, |_, sample| {
            got.push(sample.iter().map(|e| e.tick).collect())
        })
        .unwrap();
    got
}

fn estimate(tick: u32, pid: u32) -> swarm_wire::EstimateMsg {
    swarm_wire::EstimateMsg {
        tick,
        ..swarm_wire::EstimateMsg::hello(0, pid)
    }
}

#[test]
fn in_lockstep_a_built_in_robot_answers_in_its_slot_alone_and_each_estimate_is_read_once() {
    let pair = Pair::with("slot-alone", LOCKSTEP, true);
    assert!(pair.robot().answers_in_slot());
    // Its shard made it no estimate service: nothing of it but its slot is read.
    assert_eq!(pair.shard().estimate_subscribers(), 0);
    let pid = std::process::id();
    // Nothing written yet: nothing to read.
    assert_eq!(drained(&pair), Vec::<Vec<u32>>::new());
    assert!(pair.robot().publish(&[estimate(0, pid)]).unwrap());
    assert_eq!(drained(&pair), vec![vec![0]]);
    assert_eq!(drained(&pair), Vec::<Vec<u32>>::new());
    assert!(pair.robot().publish(&[estimate(1, pid)]).unwrap());
    assert_eq!(drained(&pair), vec![vec![1]]);
    // A robot catching up answers several ticks: the shard stood in for all but the newest.
    assert!(
        pair.robot()
            .publish(&[estimate(2, pid), estimate(3, pid)])
            .unwrap()
    );
    assert_eq!(drained(&pair), vec![vec![3]]);
    // A restarted process starts over with its hello, and that is new.
    assert!(pair.robot().publish(&[estimate(0, pid + 1)]).unwrap());
    assert_eq!(drained(&pair), vec![vec![0]]);
    assert_eq!(pair.shard().estimates_from_slots(), 4);
    assert_eq!(pair.robot().crowded_publishes(), 0);
    // Samples from it would reach no one: its shard reads its slot alone.
    pair.robot().answer_with_samples();
    assert!(!pair.robot().publish(&[estimate(4, pid)]).unwrap());
    assert_eq!(drained(&pair), Vec::<Vec<u32>>::new());
}

#[test]
fn a_robot_its_shard_does_not_trust_answers_in_its_bells_slot_and_a_windowed_one_with_samples() {
    let pid = std::process::id();
    // In lockstep the untrusted robot's bell holds its newest answer: read once each.
    let pair = Pair::with("untrusted", LOCKSTEP, false);
    assert!(pair.robot().answers_in_slot());
    assert_eq!(pair.shard().estimate_subscribers(), 1);
    assert_eq!(drained(&pair), Vec::<Vec<u32>>::new());
    assert!(pair.robot().publish(&[estimate(1, pid)]).unwrap());
    assert_eq!(drained(&pair), vec![vec![1]]);
    assert_eq!(drained(&pair), Vec::<Vec<u32>>::new());
    assert!(
        pair.robot()
            .publish(&[estimate(2, pid), estimate(3, pid)])
            .unwrap()
    );
    assert_eq!(drained(&pair), vec![vec![3]]);
    assert_eq!(pair.shard().estimates_from_slots(), 2);
    // Windowed: every sample arrives, none replaces another.
    let pair = Pair::with("windowed", LIMITS, true);
    assert!(!pair.robot().answers_in_slot());
    assert!(pair.robot().publish(&[estimate(1, pid)]).unwrap());
    assert!(pair.robot().publish(&[estimate(2, pid)]).unwrap());
    assert_eq!(drained(&pair), vec![vec![1], vec![2]]);
    assert_eq!(pair.shard().estimates_from_slots(), 0);
}

#[test]
fn after_a_hello_in_its_slot_a_robots_samples_are_not_read_until_its_process_is_replaced() {
    let mut pair = Pair::with("hello-slot", LOCKSTEP, false);
    let pid = std::process::id();
    assert!(pair.robot().publish(&[estimate(0, pid)]).unwrap());
    assert_eq!(drained(&pair), vec![vec![0]], "the hello, from the slot");
    // The same robot now sends a sample: not read, its process answers in its slot.
    pair.robot().answer_with_samples();
    assert!(pair.robot().publish(&[estimate(1, pid)]).unwrap());
    assert_eq!(drained(&pair), Vec::<Vec<u32>>::new());
    // Its process died: the next one may answer either way, and the waiting sample is read.
    pair.shard.as_mut().unwrap().ready_for_new_process(0);
    assert_eq!(drained(&pair), vec![vec![1]]);
}

#[test]
fn a_built_in_robot_that_starts_with_the_run_gets_tick_1_carried_and_opens_no_subscriber() {
    let pair = Pair::joining("first", LOCKSTEP, true, false);
    assert!(pair.shard().starts_unsubscribed(0));
    assert!(!pair.robot().subscribed());
    assert!(pair.shard().carry_observation(0, 1).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![(1, 1, 0)]);
    assert!(pair.shard().carry_observation(0, 0).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![(2, 0, 0)]);
    assert!(!pair.robot().subscribed());
    assert_eq!(pair.unplaced(), 0);
    // What wakes it is its shard, which it can tell is alive without a collision service.
    assert_eq!(pair.robot().observation_sources(), vec![std::process::id()]);
    // A robot that joins or answers with samples subscribes at once.
    for (name, limits, trusted, joins) in [
        ("eager-joins", LOCKSTEP, true, true),
        ("eager-untrusted", LOCKSTEP, false, false),
        ("eager-window", LIMITS, true, false),
    ] {
        let pair = Pair::joining(name, limits, trusted, joins);
        assert!(pair.robot().subscribed(), "{name}");
        assert_eq!(
            pair.shard().starts_unsubscribed(0),
            trusted && limits.window == 1
        );
    }
}

#[test]
fn a_built_in_robot_in_lockstep_knocks_on_its_shards_door_and_makes_no_node_until_it_subscribes() {
    let pair = Pair::joining("door", LOCKSTEP, true, false);
    let (shard, robot) = (pair.shard(), pair.robot());
    let nodes = || {
        swarm_transport::cleanup::count_nodes(&pair.run)
            .expect("listing nodes")
            .alive
    };
    assert_eq!(nodes(), 1, "the shard's node alone");
    // Its hello in its slot, then a knock: the shard is woken and names it.
    assert!(robot.publish(&[estimate(0, std::process::id())]).unwrap());
    robot.wake_shard().unwrap();
    let mut woke = ShardWake::default();
    shard.wait(WAIT, &mut woke).unwrap();
    assert_eq!((woke.robots.clone(), woke.timed_out), (vec![0], false));
    assert_eq!(drained(&pair), vec![vec![0]]);
    // Its shard asks it to subscribe (it fell behind): now it makes its node.
    assert!(shard.send_observations(0, &[observation(1, 0)]).unwrap());
    assert!(robot.wait(WAIT).unwrap());
    let mut got = Vec::new();
    robot.receive(&mut got).unwrap();
    assert!(robot.subscribed());
    assert_eq!(nodes(), 2, "the robot's node, made for its subscriber");
}

#[test]
fn samples_for_a_robot_without_a_subscriber_are_held_until_it_subscribes_then_come_in_order() {
    let pair = Pair::joining("held", LOCKSTEP, true, false);
    let (shard, robot) = (pair.shard(), pair.robot());
    assert!(shard.carry_observation(0, 0).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![(1, 0, 0)]);
    // It fell behind: ticks 2 and 3 go as samples, which wait for its subscriber.
    assert!(shard.send_observations(0, &[observation(2, 1)]).unwrap());
    shard.wake_robot(0).unwrap();
    assert!(shard.send_observations(0, &[observation(3, 0)]).unwrap());
    assert_eq!(shard.send_held().unwrap(), 0, "nothing to send to yet");
    // The wake-up asks it to subscribe; it does and wakes its shard.
    assert_eq!(pair.wake_and_receive(), vec![]);
    assert!(robot.subscribed());
    let mut woke = swarm_transport::ShardWake::default();
    shard.wait(WAIT, &mut woke).unwrap();
    assert_eq!(woke.robots, vec![0]);
    assert_eq!(shard.send_held().unwrap(), 1);
    assert_eq!(pair.wake_and_receive(), vec![(2, 1, 1_002), (3, 0, 1_003)]);
    // From then on samples go straight to it, and carried ones follow them in order.
    pair.send_sample(4, 1);
    assert_eq!(pair.wake_and_receive(), vec![(4, 1, 1_004)]);
    assert!(shard.carry_observation(0, 1).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![(5, 1, 0)]);
    assert_eq!(pair.unplaced(), 0);
}

#[test]
fn observations_held_for_a_robot_whose_process_died_are_not_sent_to_its_successor() {
    let mut pair = Pair::joining("successor", LOCKSTEP, true, false);
    assert!(
        pair.shard()
            .send_observations(0, &[observation(2, 1)])
            .unwrap()
    );
    pair.robot.take();
    pair.shard.as_mut().unwrap().ready_for_new_process(0);
    let successor = RobotPorts::open(
        &Namespace::of_run(&pair.run),
        &pair.run,
        0,
        LOCKSTEP,
        Start::Rejoin,
        RobotKind::BuiltIn,
    )
    .unwrap();
    pair.robot = Some(successor);
    assert!(pair.robot().subscribed());
    assert_eq!(pair.shard().send_held().unwrap(), 0);
    pair.send_sample(7, 0);
    assert_eq!(pair.wake_and_receive(), vec![(7, 0, 1_007)]);
}

#[test]
fn a_robot_that_stays_behind_is_held_only_the_newest_ticks_its_buffer_would_take() {
    let pair = Pair::joining("held-newest", LOCKSTEP, true, false);
    let (shard, robot) = (pair.shard(), pair.robot());
    // A robot stopped for a long time: its shard does not keep every tick for it.
    for tick in 1..=1_000 {
        assert!(
            shard
                .send_observations(0, &[observation(tick, (tick % 2) as u8)])
                .unwrap()
        );
    }
    assert_eq!(pair.wake_and_receive(), vec![]);
    assert!(robot.subscribed());
    let mut woke = swarm_transport::ShardWake::default();
    shard.wait(WAIT, &mut woke).unwrap();
    assert_eq!(shard.send_held().unwrap(), 1);
    // Lockstep: a buffer of two samples of one tick each, the newest two.
    assert_eq!(
        pair.wake_and_receive(),
        vec![(999, 1, 1_999), (1_000, 0, 2_000)]
    );
}

#[test]
fn in_lockstep_a_trusted_robot_waits_on_its_bell_and_still_hears_its_listener() {
    let pair = Pair::joining("bell", LOCKSTEP, true, false);
    let (shard, robot) = (pair.shard(), pair.robot());
    assert!(robot.has_bell());
    assert!(shard.carry_observation(0, 1).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![(1, 1, 0)]);
    // Two carried before one wait are dropped on the bell as on the listener.
    assert!(shard.carry_observation(0, 0).unwrap());
    assert!(shard.carry_observation(0, 1).unwrap());
    assert_eq!(pair.wake_and_receive(), vec![]);
    assert_eq!(pair.unplaced(), 2);
    // A bell that does not ring lets the wait time out.
    let started = std::time::Instant::now();
    assert!(!robot.wait(Duration::from_millis(50)).unwrap());
    assert!(started.elapsed() >= Duration::from_millis(50));
    // What is not an observation still comes on the listener, and the bell says so.
    shard.end_run(0).unwrap();
    assert_eq!(pair.wake_and_receive(), vec![]);
    assert!(robot.run_over());
    // In lockstep a robot program of the user's has a bell too; windowed runs have none.
    for (name, limits, trusted, bell) in [
        ("nb-untrusted", LOCKSTEP, false, true),
        ("nb-window", LIMITS, true, false),
        ("nb-wu", LIMITS, false, false),
    ] {
        let pair = Pair::joining(name, limits, trusted, false);
        assert_eq!(pair.robot().has_bell(), bell, "{name}");
    }
}
