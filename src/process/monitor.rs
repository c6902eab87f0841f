//! The monitor process: gathers every robot's estimates and the world's truth, tells the
//! world how far the swarm has got, and writes the trace and the report.

use std::fs::File;
use std::io::BufWriter;
use std::time::{Duration, Instant};

use crate::error::BoxedContext as _;
use anyhow::Context as _;

use swarm_monitor::stats::TraceOut;
use swarm_monitor::{Aggregator, EstimateRecord, RunInfo, TruthRecord};
use swarm_transport::MonitorPorts;
use swarm_view::pace::PaceState;
use swarm_wire::control::{Ending, Status};
use swarm_wire::{HELLO_TICK, Progress, RunSpec};

use super::{POLL, Watch, emit, load};
use crate::cli::ProcessArgs;
use crate::error::{Error, Result};
use crate::signals::{StopFlag, monotonic_ns};

/// `swarm monitor --spec FILE`.
pub fn main(args: ProcessArgs) -> Result<()> {
    let stop = StopFlag::install();
    // The launcher, watched through a pidfd: the death signal comes when the launcher's
    // thread that started this process ends, which may be before the launcher has.
    let launcher = rustix::process::getppid().and_then(|pid| {
        rustix::process::pidfd_open(pid, rustix::process::PidfdFlags::empty()).ok()
    });
    let spec = load(&args)?;
    let Some(out) = spec.out.clone() else {
        return Err(Error::bad_input(
            "the run spec names no output directory for the monitor",
        ));
    };
    let scenario = &spec.scenario;
    let ticks = spec.ticks();
    let ports = MonitorPorts::create(&spec.run, spec.limits())
        .context("creating the monitor's services")?;
    let trace = spec
        .trace
        .then(|| TraceOut::create(spec.trace_format, &out))
        .transpose()
        .map_err(anyhow::Error::msg)?;
    let mut agg = Aggregator::with_trace(&scenario.model, ticks, scenario.estimator.lag(), trace);
    agg.set_programs(
        &(0..spec.robots())
            .map(|i| spec.program_label(i))
            .collect::<Vec<_>>(),
    );
    let mut live =
        super::live::Live::start(&spec, &ports, &mut agg).context("starting the live view")?;
    emit(&Status::Ready);

    let result = run(&ports, &mut agg, &mut live, &spec, &stop);
    let wall_s = result.as_ref().map(|(_, t)| *t).unwrap_or(0.0);
    let info = RunInfo {
        run: Some(spec.run.clone()),
        scenario: scenario.name.clone(),
        seed: spec.seed,
        mode: "multi-process".into(),
        window: spec.window,
        wall_s,
        estimator: scenario.estimator,
        sensor: scenario.sensor,
    };
    let interrupted = !matches!(result, Ok((Ending::Completed, _)));
    if interrupted {
        let _ = agg.flush(agg.completed_tick());
    }
    let mut report = agg.report(&info, &scenario.model, ticks);
    report.complete &= !interrupted;
    // The launcher puts its own reason here when it ends the run; a launcher that was
    // killed cannot, so the monitor says what it knows.
    if interrupted && report.failure.is_none() {
        // SIGHUP is the death signal the launcher gave the monitor (or a closed terminal's,
        // after which the launcher, alive, puts its own reason here).
        let launcher_gone =
            stop.signal() == Some(libc::SIGHUP) || launcher_ended(launcher.as_ref());
        report.failure = Some(match (stop.signal(), launcher_gone) {
            (_, true) => "the launcher is gone (killed?): the run ended without it".into(),
            (Some(sig), false) => format!("interrupted by signal {sig}"),
            (None, false) => "stopped before its last tick".into(),
        });
    }
    report.sandbox = (!spec.robot_programs.is_empty()).then(|| spec.sandbox.name().to_string());
    if let Some(control) = report.control.as_mut() {
        control.references = crate::run::references::of(scenario, spec.seed);
        control.predicted_distance = crate::run::references::predicted_distance(scenario);
    }
    let recorded = live.finish();
    agg.finish(&out, &report)
        .map_err(anyhow::Error::msg)
        .and(recorded)
        .context("writing the report")?;
    match result.context("gathering estimates")?.0 {
        Ending::Completed => {
            emit(&Status::Done);
            Ok(())
        }
        Ending::Interrupted => Err(Error::Stopped),
    }
}

/// Returns how the run ended and the wall time from "go" to the last tick.
fn run(
    ports: &MonitorPorts,
    agg: &mut Aggregator<BufWriter<File>>,
    live: &mut super::live::Live,
    spec: &RunSpec,
    stop: &StopFlag,
) -> Result<(Ending, f64), swarm_transport::Error> {
    let robots = spec.robots();
    let mut heartbeat = Heartbeat::default();
    if wait_for_hellos(ports, agg, live, robots, stop, &mut heartbeat)? == Ending::Interrupted {
        return Ok((Ending::Interrupted, 0.0));
    }
    emit(&Status::Connected { robots });
    let start = Instant::now();
    heartbeat.publish(ports, progress(0, robots, live.pace(), spec.deadline_s))?;

    let mut reported = 0;
    let mut io_error = None;
    let mut watch = Watch::new(spec);
    let mut stall = StallWatch::new(spec.limits().shards(), spec.gateway.clone(), watch.now());
    while !agg.is_complete() {
        if stop.is_set() {
            return Ok((Ending::Interrupted, start.elapsed().as_secs_f64()));
        }
        let pace = live.pace();
        heartbeat.beat(ports, progress(reported, robots, pace, spec.deadline_s))?;
        ports.wait(POLL)?;
        live.poll()?;
        ports.drain_truth(|header, truth| {
            stall.truth_tick = stall.truth_tick.max(header.tick);
            let records = truth
                .iter()
                .map(|t| TruthRecord {
                    cell: t.cell,
                    collided: t.collided != 0,
                })
                .collect();
            if let Err(e) = agg.add_truth(header.tick, records) {
                io_error = Some(e);
            }
        })?;
        let now = monotonic_ns();
        ports.drain_batches(|header, batch| {
            stall.batch_arrived(header.shard, header.tick);
            agg.add_observations_sent(u64::from(header.delivered));
            for m in batch {
                if let Err(e) = take_estimate(agg, m, now) {
                    io_error = Some(e);
                }
            }
        })?;
        if let Some(e) = io_error.take() {
            return Err(anyhow::Error::new(e).context("writing the trace").into());
        }
        // Faults from the live page go to the launcher, which signals the robot.
        for fault in live.faults(reported) {
            emit(&Status::Inject {
                fault,
                tick: reported,
            });
        }
        let completed = agg.completed_tick();
        if completed > reported {
            heartbeat.publish(ports, progress(completed, robots, pace, spec.deadline_s))?;
            emit(&Status::Progress { tick: completed });
            reported = completed;
        }
        let now = watch.now();
        let deadline = watch.deadlines().role();
        // A held world owes no tick: the wait for the next starts when it lets one out.
        if pace.paused {
            stall.hold(now);
        }
        if let Some(status) = stall.check(completed, now, deadline) {
            tracing::error!(
                "monitor: {} has not answered tick {} for {:.1} s; the run stops",
                match &status {
                    Status::Stalled { role, .. } => role.as_str(),
                    _ => "?",
                },
                completed + 1,
                deadline.as_secs_f64()
            );
            emit(&status);
        }
    }
    Ok((Ending::Completed, start.elapsed().as_secs_f64()))
}

/// Waits until every robot's hello (or its shard's stand-in for it) has come, telling the
/// world how many are connected meanwhile. `Interrupted`: stopped first.
fn wait_for_hellos(
    ports: &MonitorPorts,
    agg: &mut Aggregator<BufWriter<File>>,
    live: &super::live::Live,
    robots: u32,
    stop: &StopFlag,
    heartbeat: &mut Heartbeat,
) -> Result<Ending, swarm_transport::Error> {
    let mut connected = 0u32;
    let mut told = 0u32;
    let mut early = 0usize;
    while connected < robots {
        if stop.is_set() {
            return Ok(Ending::Interrupted);
        }
        heartbeat.beat(ports, progress(0, connected, PaceState::default(), 1.0))?;
        ports.wait(POLL)?;
        ports.drain_batches(|header, batch| {
            if header.tick == HELLO_TICK {
                connected += batch.len() as u32;
                for m in batch.iter().filter(|m| !m.is_missing()) {
                    agg.add_robot_process(m.pid);
                }
            } else {
                early += batch.len();
            }
        })?;
        if connected != told {
            told = connected;
            live.connected(connected);
            emit(&Status::Connecting {
                robots: connected,
                of: robots,
            });
        }
    }
    if early > 0 {
        return Err(format!("{early} estimates arrived before the run started").into());
    }
    Ok(Ending::Completed)
}

/// One estimate of a shard's batch, or the shard's stand-in for it (rejected, late,
/// missing), into the aggregate; `now` is when the batch was read.
fn take_estimate(
    agg: &mut Aggregator<BufWriter<File>>,
    m: &swarm_wire::EstimateMsg,
    now: u64,
) -> std::io::Result<()> {
    if m.is_rejected() {
        return agg.add_rejected(m.robot, m.tick);
    }
    if m.is_late() {
        return agg.add_late(m.robot, m.tick);
    }
    if m.is_missing() {
        return agg.add_missing(m.robot, m.tick);
    }
    agg.add_estimate(EstimateRecord {
        robot: m.robot,
        tick: m.tick,
        about: m.about,
        cell: m.estimate,
        entropy: m.entropy,
        pid: m.pid,
        gap: m.gap,
        latency_ns: now.saturating_sub(m.observation_published_ns),
        posterior: m.posterior,
        action: m.action().unwrap_or_default(),
    })
}

/// The progress the world hears: how far the swarm has got, and the pace the live view
/// asks for (a rate of at least one tick per robot deadline of `deadline_s`, which the
/// run's watchers wait at most between two ticks).
fn progress(completed_tick: u32, connected: u32, pace: PaceState, deadline_s: f64) -> Progress {
    let slowest = (1000.0 / deadline_s).ceil() as u32;
    Progress {
        completed_tick,
        connected,
        paused: u8::from(pace.paused),
        steps: pace.steps,
        tick_rate_millihertz: match pace.tick_rate_millihertz {
            0 => 0,
            asked => asked.max(slowest),
        },
        ..Progress::default()
    }
}

/// Progress for the world at once when it changed (a new tick, a pause), and at least
/// every [`POLL`] when nothing did: the world knows the monitor is alive from it.
#[derive(Default)]
struct Heartbeat {
    last: Option<(Instant, Progress)>,
}

impl Heartbeat {
    fn publish(
        &mut self,
        ports: &MonitorPorts,
        progress: Progress,
    ) -> Result<(), swarm_transport::Error> {
        self.last = Some((Instant::now(), progress));
        ports.publish_progress(progress)
    }

    fn beat(
        &mut self,
        ports: &MonitorPorts,
        progress: Progress,
    ) -> Result<(), swarm_transport::Error> {
        if self
            .last
            .is_none_or(|(t, last)| t.elapsed() >= POLL || last != progress)
        {
            self.publish(ports, progress)?;
        }
        Ok(())
    }
}

/// What the monitor waits for and since when: the world's truth of the next tick once it
/// has every tick the world sent, otherwise the batches of the shards that have not sent
/// that tick. Whichever it waits for longer than the role deadline is named, once.
struct StallWatch {
    truth_tick: u32,
    shard_tick: Vec<u32>,
    remote: Option<swarm_wire::spec::GatewaySpec>,
    waiting_since: Duration,
    last_seen: (u32, u32),
    named: bool,
}

impl StallWatch {
    /// Watching a run of `shards` shards (`remote`: those on robots' hosts) from `now`.
    fn new(shards: u32, remote: Option<swarm_wire::spec::GatewaySpec>, now: Duration) -> Self {
        Self {
            truth_tick: 0,
            shard_tick: vec![0; shards as usize],
            remote,
            waiting_since: now,
            last_seen: (0, 0),
            named: false,
        }
    }

    /// Nothing is owed at `now` (the world is held): the wait starts again.
    fn hold(&mut self, now: Duration) {
        self.waiting_since = now;
    }

    fn batch_arrived(&mut self, shard: u32, tick: u32) {
        if let Some(t) = self.shard_tick.get_mut(shard as usize) {
            *t = (*t).max(tick);
        }
    }

    /// At `now`, with every tick up to `completed` gathered: the stall to tell the
    /// launcher when the next has been awaited for longer than `deadline`, once.
    fn check(&mut self, completed: u32, now: Duration, deadline: Duration) -> Option<Status> {
        if (completed, self.truth_tick) != self.last_seen {
            self.last_seen = (completed, self.truth_tick);
            self.waiting_since = now;
        }
        let waited = now.saturating_sub(self.waiting_since);
        if self.named || waited <= deadline {
            return None;
        }
        let next = completed + 1;
        let role = if self.truth_tick < next {
            "world".to_string()
        } else {
            let late: Vec<String> = (0..self.shard_tick.len() as u32)
                .filter(|k| self.shard_tick[*k as usize] < next)
                .map(|k| {
                    if let Some(robots) = self
                        .remote
                        .as_ref()
                        .and_then(|g| g.share_of_shard(k).map(|share| g.hosts[share].robots))
                    {
                        format!("shard {k} (on the robots' host of robots {robots})")
                    } else {
                        format!("shard {k}")
                    }
                })
                .collect();
            late.join(", ")
        };
        if role.is_empty() {
            return None;
        }
        self.named = true;
        Some(Status::Stalled {
            role,
            tick: next,
            waited_ms: waited.as_millis() as u64,
        })
    }
}

/// Whether the launcher (its pidfd) has ended, or ends within a moment: a killed one goes
/// at once; one that is stopping the run goes on, and then puts its own reason in the
/// report.
fn launcher_ended(launcher: Option<&std::os::fd::OwnedFd>) -> bool {
    use rustix::event::{PollFd, PollFlags, Timespec, poll};
    let Some(fd) = launcher else {
        return false;
    };
    let mut fds = [PollFd::new(fd, PollFlags::IN)];
    let moment = Timespec {
        tv_sec: 0,
        tv_nsec: 300_000_000,
    };
    poll(&mut fds, Some(&moment)).is_ok_and(|ready| ready > 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SECOND: Duration = Duration::from_secs(1);

    fn stalled_role(status: Option<Status>) -> Option<String> {
        match status {
            Some(Status::Stalled { role, .. }) => Some(role),
            _ => None,
        }
    }

    #[test]
    fn a_world_that_sends_no_truth_is_named_once_after_the_deadline() {
        let mut watch = StallWatch::new(2, None, Duration::ZERO);
        assert_eq!(watch.check(0, SECOND, 2 * SECOND), None);
        assert_eq!(
            stalled_role(watch.check(0, 3 * SECOND, 2 * SECOND)).as_deref(),
            Some("world")
        );
        assert_eq!(watch.check(0, 9 * SECOND, 2 * SECOND), None);
    }

    #[test]
    fn only_the_shards_late_with_the_next_tick_are_named() {
        let mut watch = StallWatch::new(3, None, Duration::ZERO);
        watch.truth_tick = 1;
        watch.batch_arrived(1, 1);
        assert_eq!(watch.check(0, SECOND, 2 * SECOND), None);
        assert_eq!(
            stalled_role(watch.check(0, 4 * SECOND, 2 * SECOND)).as_deref(),
            Some("shard 0, shard 2")
        );
    }

    #[test]
    fn progress_restarts_the_wait() {
        let mut watch = StallWatch::new(1, None, Duration::ZERO);
        watch.truth_tick = 1;
        assert_eq!(watch.check(0, SECOND, 2 * SECOND), None);
        watch.batch_arrived(0, 1);
        watch.truth_tick = 2;
        // Tick 1 complete at 2 s: the wait for tick 2 starts then.
        assert_eq!(watch.check(1, 2 * SECOND, 2 * SECOND), None);
        assert_eq!(watch.check(1, 4 * SECOND, 2 * SECOND), None);
        assert!(watch.check(1, 5 * SECOND, 2 * SECOND).is_some());
    }
}
