//! The plain-socket baseline: the same pipeline as the iceoryx2 runtime (the real world,
//! one process per robot running the real filter, the same window pacing and the same
//! 16-byte observation), over one Unix `SOCK_SEQPACKET` socket pair per robot instead of
//! shared memory. World and monitor share the parent process here; robots are forked.
//! This transport exists for measurement only.

use std::cell::Cell;
use std::os::fd::{AsFd, BorrowedFd, OwnedFd};
use std::time::Instant;

use hdrhistogram::Histogram;
use rustix::buffer::spare_capacity;
use rustix::event::epoll;
use rustix::net;
use rustix::process::Pid;
use swarm_config::Scenario;
use swarm_robot::Localizer;
use swarm_world::World;

use crate::TransportResult;
use crate::children::{self, Reap};

fn socket_pair() -> Result<(OwnedFd, OwnedFd), String> {
    net::socketpair(
        net::AddressFamily::UNIX,
        net::SocketType::SEQPACKET,
        net::SocketFlags::CLOEXEC,
        None,
    )
    .map_err(|e| format!("socketpair: {e}"))
}

fn send(fd: BorrowedFd, bytes: &[u8]) -> bool {
    net::send(fd, bytes, net::SendFlags::empty()) == Ok(bytes.len())
}

/// How many bytes came (0 at the end or on an error); without blocking if `dont_wait`.
fn recv(fd: BorrowedFd, buf: &mut [u8], flags: net::RecvFlags) -> usize {
    net::recv(fd, buf, flags).map_or(0, |(got, _)| got)
}

/// CPU seconds (user + system) of this process (`RUSAGE_SELF`) or of its reaped children.
fn cpu_s(who: libc::c_int) -> f64 {
    // SAFETY: zeroed rusage is valid for getrusage to fill.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: valid pointer.
    unsafe { libc::getrusage(who, &mut usage) };
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(usage.ru_utime) + t(usage.ru_stime)
}

fn now_ns() -> u64 {
    let ts = rustix::time::clock_gettime(rustix::time::ClockId::Monotonic);
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

/// Observation: tick u32, bit u8, 3 spare, publish time u64 (16 bytes, as on iceoryx2).
fn encode_observation(tick: u32, bit: bool, ns: u64) -> [u8; 16] {
    let mut b = [0u8; 16];
    b[..4].copy_from_slice(&tick.to_le_bytes());
    b[4] = u8::from(bit);
    b[8..].copy_from_slice(&ns.to_le_bytes());
    b
}

pub fn run(scenario: &Scenario, window: u32, seed: u64) -> Result<TransportResult, String> {
    let robots = scenario.model.robots;
    let ticks = scenario.ticks;
    let children_cpu_before = cpu_s(libc::RUSAGE_CHILDREN);
    let spawn_start = Instant::now();
    let (parents, pids) = spawn_robots(scenario)?;
    let startup_s = spawn_start.elapsed().as_secs_f64();
    let epoll = epoll_over(&parents)?;
    let mut world = World::new(scenario, seed);
    let mut latency = Histogram::<u64>::new_with_bounds(1, 3_600_000_000_000, 3).expect("bounds");
    let mut replies = vec![0u32; ticks as usize + 2];
    let mut completed = 0u32;
    let mut published = vec![0u64; ticks as usize + 2];
    let mut events = Vec::with_capacity(256);
    let mut buf = [0u8; 64];
    let mut received = 0u64;
    let start = Instant::now();
    let parent_cpu_before = cpu_s(libc::RUSAGE_SELF);
    let mut next = 1u32;
    while completed < ticks {
        while next <= ticks && next <= completed + window {
            let state = world.step();
            let ns = now_ns();
            published[next as usize] = ns;
            for (fd, bit) in parents.iter().zip(state.collided) {
                if !send(fd.as_fd(), &encode_observation(next, *bit, ns)) {
                    return Err(format!("send: {}", std::io::Error::last_os_error()));
                }
            }
            next += 1;
        }
        events.clear();
        let second = rustix::time::Timespec {
            tv_sec: 1,
            tv_nsec: 0,
        };
        let _ = epoll::wait(&epoll, spare_capacity(&mut events), Some(&second));
        for ev in &events {
            let fd = parents[ev.data.u64() as usize].as_fd();
            // Drain this robot's replies without blocking.
            loop {
                let got = recv(fd, &mut buf, net::RecvFlags::DONTWAIT);
                if got < 8 {
                    break;
                }
                let tick = u32::from_le_bytes(buf[..4].try_into().expect("4 bytes"));
                let _ = latency.record(now_ns().saturating_sub(published[tick as usize]).max(1));
                replies[tick as usize] += 1;
                received += 1;
            }
        }
        while completed < ticks && replies[completed as usize + 1] == robots as u32 {
            completed += 1;
        }
    }
    let wall_s = start.elapsed().as_secs_f64();
    let parent_cpu = cpu_s(libc::RUSAGE_SELF) - parent_cpu_before;
    for fd in &parents {
        send(fd.as_fd(), &encode_observation(u32::MAX, false, 0));
    }
    children::reap(&pids, Reap::Wait);
    drop(epoll);
    let robots_cpu = cpu_s(libc::RUSAGE_CHILDREN) - children_cpu_before;
    let expected = robots as u64 * u64::from(ticks);
    let per_update = |cpu: f64| Some(cpu * 1e6 / expected.max(1) as f64);
    Ok(TransportResult {
        startup_s,
        wall_s,
        robot_updates_per_s: received as f64 / wall_s,
        latency_us_p50: latency.value_at_quantile(0.5) as f64 / 1000.0,
        latency_us_p99: latency.value_at_quantile(0.99) as f64 / 1000.0,
        lost: Some(expected.saturating_sub(received)),
        cpu_s_world: Some(parent_cpu),
        cpu_s_robots: Some(robots_cpu),
        cpu_us_per_update_fanout: per_update(parent_cpu),
        cpu_us_per_update_robots: per_update(robots_cpu),
        ..TransportResult::default()
    })
}

/// Forks one robot process per robot, each with its end of a socket pair; the parent's
/// ends and the children's pids.
fn spawn_robots(scenario: &Scenario) -> Result<(Vec<OwnedFd>, Vec<Pid>), String> {
    let robots = scenario.model.robots;
    let mut parents = Vec::with_capacity(robots);
    let mut pids = Vec::with_capacity(robots);
    for i in 0..robots {
        // Each end is taken from its cell by the process it belongs to: the robot its own
        // copy of the child's end (dropping the parent's), the parent the other.
        let (parent, child) = match socket_pair() {
            Ok((p, c)) => (Cell::new(Some(p)), Cell::new(Some(c))),
            Err(e) => {
                children::reap(&pids, Reap::Kill);
                return Err(e);
            }
        };
        let forked = children::fork(|| {
            drop(std::mem::take(&mut parents));
            drop(parent.take());
            let end = child.take().expect("the robot's end");
            robot_loop(end.as_fd(), i as u32, scenario);
            Ok(())
        });
        match forked {
            Ok(pid) => pids.push(pid),
            Err(e) => {
                children::reap(&pids, Reap::Kill);
                return Err(format!("{e} after {i} robots"));
            }
        }
        drop(child.take());
        parents.extend(parent.take());
    }
    Ok((parents, pids))
}

/// An epoll descriptor over the parent ends, to wait for any robot's reply (event data:
/// the robot's index).
fn epoll_over(parents: &[OwnedFd]) -> Result<OwnedFd, String> {
    let e = |e: rustix::io::Errno| format!("epoll: {e}");
    let epoll = epoll::create(epoll::CreateFlags::CLOEXEC).map_err(e)?;
    for (i, fd) in parents.iter().enumerate() {
        epoll::add(
            &epoll,
            fd,
            epoll::EventData::new_u64(i as u64),
            epoll::EventFlags::IN,
        )
        .map_err(e)?;
    }
    Ok(epoll)
}

fn robot_loop(fd: BorrowedFd, robot: u32, scenario: &Scenario) {
    let mut localizer = Localizer::new(&scenario.model, scenario.estimator);
    let mut buf = [0u8; 16];
    loop {
        if recv(fd, &mut buf, net::RecvFlags::empty()) < 16 {
            return;
        }
        let tick = u32::from_le_bytes(buf[..4].try_into().expect("4 bytes"));
        if tick == u32::MAX {
            return;
        }
        let estimate = localizer.observe(tick, buf[4] != 0);
        let mut reply = [0u8; 24];
        reply[..4].copy_from_slice(&tick.to_le_bytes());
        reply[4..8].copy_from_slice(&robot.to_le_bytes());
        if let Some(e) = estimate {
            reply[8..12].copy_from_slice(&(e.cell as u32).to_le_bytes());
            reply[16..24].copy_from_slice(&e.entropy.to_le_bytes());
        }
        if !send(fd, &reply) {
            return;
        }
    }
}
