//! The iceoryx2 event floor (for `swarm bench`): the least a lockstep tick can cost when
//! every robot is woken through iceoryx2's event service. The world wakes robot `i`
//! through an event service of its own, with the tick's collision bit in the event id
//! (`1 + bit`), and robot `i` answers with event id `i` on one back service that every
//! robot shares. No publish-subscribe, no filter, no monitor: only the wake-ups that any
//! design built on iceoryx2 events pays. The robots are forked before this process holds
//! any iceoryx2 resource, so they inherit none. Every wait is the runtime's own
//! (`poll`, then iceoryx2's non-blocking drain), the cheapest this machine has found.
//!
//! With [`Legs`] the same loop also carries payloads through publish-subscribe, one
//! sample per robot and tick in either direction, which measures what each of the
//! runtime's two sample legs adds to the wake-ups.
//!
//! Measurement only; the runtime itself is `world`, `shard` and `robot`.

use std::time::{Duration, Instant};

use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use swarm_wire::{EstimateMsg, Observation};

use crate::channels::wait_for_events;
use crate::{Ipc, Result, err, run_config, service_name};

/// Which publish-subscribe legs a floor tick carries besides its two events.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Legs {
    /// The world sends each robot its observation as a sample before it wakes it.
    pub observation_samples: bool,
    /// Each robot sends an estimate sample before it answers.
    pub estimate_samples: bool,
}

fn observation_service(run: &str, robot: u32) -> String {
    format!("swarm/{run}/floor/observation/{robot}")
}

fn estimate_service(run: &str, robot: u32) -> String {
    format!("swarm/{run}/floor/estimate/{robot}")
}

/// A one-publisher, one-subscriber sample service of the floor (its ports outlive it).
fn sample_service<T: std::fmt::Debug + ZeroCopySend>(
    node: &Node<Ipc>,
    name: &str,
) -> Result<iceoryx2::service::port_factory::publish_subscribe::PortFactory<Ipc, T, ()>> {
    node.service_builder(&service_name(name)?)
        .publish_subscribe::<T>()
        .max_publishers(1)
        .max_subscribers(1)
        .max_nodes(2)
        .history_size(0)
        .subscriber_max_buffer_size(2)
        .enable_safe_overflow(true)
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

/// Event id that tells a robot to exit.
const STOP: usize = 3;

fn robot_service(run: &str, robot: u32) -> String {
    format!("swarm/{run}/floor/robot/{robot}")
}

fn back_service(run: &str) -> String {
    format!("swarm/{run}/floor/back")
}

fn floor_node(run: &str) -> Result<Node<Ipc>> {
    NodeBuilder::new()
        .config(&run_config(run)?)
        .signal_handling_mode(SignalHandlingMode::Disabled)
        .create::<Ipc>()
        .map_err(|e| err("floor node", e))
}

/// What a forked robot does: open its service and the back service (waiting until the
/// parent has made them), say it is ready, then answer every wake-up until told to stop.
fn robot_main(run: &str, robot: u32, legs: Legs) -> Result<()> {
    let node = floor_node(run)?;
    let open = |name: String| -> Result<_> {
        let started = Instant::now();
        loop {
            match node.service_builder(&service_name(&name)?).event().open() {
                Ok(service) => return Ok(service),
                Err(_) if started.elapsed() < Duration::from_secs(120) => {
                    std::thread::sleep(Duration::from_millis(5))
                }
                Err(e) => return Err(err(format!("opening {name}"), e)),
            }
        }
    };
    let mine = open(robot_service(run, robot))?;
    let back = open(back_service(run))?;
    let listener = mine
        .listener_builder()
        .create()
        .map_err(|e| err("robot listener", e))?;
    let answer = back
        .notifier_builder()
        .create()
        .map_err(|e| err("robot notifier", e))?;
    let observations = sample_subscriber::<Observation>(
        legs.observation_samples,
        &node,
        &observation_service(run, robot),
    )?;
    let estimates = sample_publisher::<EstimateMsg>(
        legs.estimate_samples,
        &node,
        &estimate_service(run, robot),
    )?;
    let me = EventId::new(robot as usize);
    let mut estimate = EstimateMsg::hello(robot, std::process::id());
    answer
        .notify_with_custom_event_id(me)
        .map_err(|e| err("ready", e))?;
    loop {
        let mut stop = false;
        let mut woken = 0;
        wait_for_events(&listener, Duration::from_secs(1), |event| {
            stop |= event.id.as_value() == STOP;
            woken += event.count;
        })?;
        if stop {
            return Ok(());
        }
        if let Some(observations) = &observations {
            while let Some(sample) = observations.receive().map_err(|e| err("receive", e))? {
                estimate.tick = sample.tick;
                estimate.estimate = u16::from(sample.collided);
            }
        }
        for _ in 0..woken {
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

/// Runs `ticks` lockstep ticks of `robots` forked robots over iceoryx2 events only, in run
/// namespace `run`; returns robot updates per second. Call it from a process that holds
/// no iceoryx2 resource and runs one thread (it forks).
pub fn events_only_lockstep(run: &str, robots: u32, ticks: u32, legs: Legs) -> Result<f64> {
    // The robots wait on this pipe until the world's services exist (its end of writing
    // closes then), rather than poll for them while the world makes them.
    let mut go = [0; 2];
    // SAFETY: pipe fills two fds on success.
    if unsafe { libc::pipe(go.as_mut_ptr()) } != 0 {
        return Err("pipe failed".into());
    }
    let mut children = Vec::new();
    for robot in 0..robots {
        // SAFETY: this process is single-threaded and holds no iceoryx2 resource; the
        // child runs the robot and leaves with `_exit`, never returning here.
        let pid = unsafe { libc::fork() };
        if pid < 0 {
            return Err(format!("fork failed after {robot} robots").into());
        }
        if pid == 0 {
            let mut byte = 0u8;
            // SAFETY: closing our copy of the writing end, then a blocking read into a
            // valid byte: returns 0 once the world closes its end.
            unsafe {
                libc::close(go[1]);
                libc::read(go[0], (&raw mut byte).cast(), 1);
                libc::close(go[0]);
            }
            let code = match robot_main(run, robot, legs) {
                Ok(()) => 0,
                Err(e) => {
                    eprintln!("floor robot {robot}: {e}");
                    1
                }
            };
            // SAFETY: ends the forked child without running the parent's exit handlers.
            unsafe { libc::_exit(code) };
        }
        children.push(pid);
    }
    // SAFETY: our copy of the reading end is not needed.
    unsafe { libc::close(go[0]) };
    let result = world(run, robots, ticks, legs, go[1]);
    for pid in children {
        // SAFETY: ends and reaps our own children (a no-op for those already gone).
        unsafe {
            if result.is_err() {
                libc::kill(pid, libc::SIGKILL);
            }
            libc::waitpid(pid, std::ptr::null_mut(), 0);
        }
    }
    result
}

/// The world's side: one notifier per robot, one listener for every answer; `go` is
/// closed once every service exists.
fn world(run: &str, robots: u32, ticks: u32, legs: Legs, go: i32) -> Result<f64> {
    let node = floor_node(run)?;
    let back = node
        .service_builder(&service_name(&back_service(run))?)
        .event()
        .max_notifiers(robots as usize)
        .max_listeners(1)
        .max_nodes(robots as usize + 1)
        .event_id_max_value(robots as usize)
        .create()
        .map_err(|e| err("back service", e))?;
    let answers = back
        .listener_builder()
        .create()
        .map_err(|e| err("back listener", e))?;
    let mut wake = Vec::with_capacity(robots as usize);
    for robot in 0..robots {
        let service = node
            .service_builder(&service_name(&robot_service(run, robot))?)
            .event()
            .max_notifiers(1)
            .max_listeners(1)
            .max_nodes(2)
            .event_id_max_value(STOP)
            .create()
            .map_err(|e| err(format!("robot {robot}'s service"), e))?;
        let notifier = service
            .notifier_builder()
            .create()
            .map_err(|e| err("world notifier", e))?;
        let observations = sample_publisher::<Observation>(
            legs.observation_samples,
            &node,
            &observation_service(run, robot),
        )?;
        let estimates = sample_subscriber::<EstimateMsg>(
            legs.estimate_samples,
            &node,
            &estimate_service(run, robot),
        )?;
        wake.push((service, notifier, observations, estimates));
    }
    // SAFETY: closing our own fd: every robot's read returns.
    unsafe { libc::close(go) };
    let mut answered = Vec::new();
    let mut gather = |what: &str| -> Result<()> {
        let mut heard = 0u32;
        let started = Instant::now();
        while heard < robots {
            answered.clear();
            wait_for_events(&answers, Duration::from_secs(1), |event| {
                heard += event.count as u32;
                answered.push(event.id.as_value());
            })
            .map_err(|e| err(format!("waiting for {what}"), e))?;
            for &robot in &answered {
                if let Some((_, _, _, Some(subscriber))) = wake.get(robot) {
                    while subscriber
                        .receive()
                        .map_err(|e| err("receiving an estimate", e))?
                        .is_some()
                    {}
                }
            }
            if started.elapsed() > Duration::from_secs(120) {
                return Err(format!("{what}: {heard} of {robots} robots answered").into());
            }
        }
        Ok(())
    };
    gather("every robot's ready")?;
    // A cheap stream of bits (xorshift): the ids must vary as real collision bits do.
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let started = Instant::now();
    for tick in 1..=ticks {
        for (_, notifier, observations, _) in &wake {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            if let Some(publisher) = observations {
                publisher
                    .send_copy(Observation {
                        tick,
                        collided: (state & 1) as u8,
                        ..Observation::default()
                    })
                    .map_err(|e| err("sending an observation", e))?;
            }
            notifier
                .notify_with_custom_event_id(EventId::new(1 + (state & 1) as usize))
                .map_err(|e| err("waking a robot", e))?;
        }
        gather(&format!("tick {tick}"))?;
    }
    let elapsed = started.elapsed().as_secs_f64();
    for (_, notifier, _, _) in &wake {
        let _ = notifier.notify_with_custom_event_id(EventId::new(STOP));
    }
    Ok(f64::from(robots) * f64::from(ticks) / elapsed)
}
