//! A robot process around any [`Estimator`]: the robot's side of the robot protocol
//! (`docs/robot-protocol.md`). It opens the robot's own ports, says hello, answers every
//! batch of ticks its shard hands over with one estimate per tick, gives up if its shard
//! goes away, and ends cleanly after the last tick or on SIGINT, SIGTERM or SIGHUP.
//!
//! `swarm robot` is this loop around the built-in estimators; a robot of your own is this
//! loop around yours:
//!
//! ```no_run
//! # use swarm_robot::{Localizer, process};
//! fn main() -> std::process::ExitCode {
//!     process::main(|model, first_tick| {
//!         Localizer::joining_at(model, swarm_config::Estimator::Forward, first_tick)
//!     })
//! }
//! ```

use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use swarm_config::Model;
use swarm_transport::{Namespace, RobotKind, RobotPorts};
use swarm_wire::deadline::Watch;
use swarm_wire::spec::{RobotModel, Start, env};
use swarm_wire::{EstimateMsg, RunSpec, wire_posterior};

use crate::Estimate;
use crate::estimator::Estimator;

/// The longest a robot blocks in one wait. A stop signal interrupts the wait at once and
/// deadlines are waited for exactly; this only bounds how late a signal that lands just
/// before a wait is seen. Robots wait this long mostly before their first observation,
/// while the rest of the swarm starts: thousands of them waking every few milliseconds
/// would slow that start-up down.
const LONGEST_WAIT: Duration = Duration::from_secs(1);

/// How long a robot keeps trying to say hello before it gives up.
const HELLO_TIMEOUT: Duration = Duration::from_secs(30);

/// Exit code of a robot stopped by a signal.
pub const INTERRUPTED: u8 = 130;

/// Exit code of a robot started wrongly (environment, spec, index).
pub const BAD_INPUT: u8 = 2;

/// What a robot process is: what it may know of its run (the model file, never its true
/// cell nor the run spec), its index, whether it was started again after a crash (then it
/// joins at the first tick it is sent), where its ports live and its process id.
#[derive(Debug, Clone)]
pub struct RobotContext {
    /// What the robot may know: `model.json`.
    pub known: RobotModel,
    /// The robot's index in the swarm.
    pub robot: u32,
    /// Whether it starts with the run or was started again after its process died.
    pub start: Start,
    /// Where its shard made its services: the run's namespace, or a sandboxed robot
    /// program's own.
    pub namespace: Namespace,
    /// Its process id as the run's host sees it, for its answers.
    pub pid: u32,
    /// What its shard takes it for: a built-in robot, or a robot program (sandboxed or
    /// not); its ports are opened to match.
    pub kind: RobotKind,
}

impl RobotContext {
    /// The context of built-in robot `robot` of `spec`'s run, in the run's namespace.
    pub fn of_spec(spec: &RunSpec, robot: u32, start: Start) -> Result<Self, String> {
        if robot >= spec.robots() {
            return Err(format!(
                "robot {robot}: the run has robots 0..{}",
                spec.robots() - 1
            ));
        }
        Ok(Self {
            known: RobotModel::of(spec),
            robot,
            start,
            namespace: Namespace::of_run(&spec.run),
            pid: std::process::id(),
            kind: RobotKind::BuiltIn,
        })
    }

    /// The context the launcher gives a robot program, from its environment
    /// (`SWARM_MODEL`, `SWARM_ROBOT`, `SWARM_JOIN`, `SWARM_IOX_PREFIX`, `SWARM_IOX_ROOT`,
    /// `SWARM_PID`).
    pub fn from_env() -> Result<Self, String> {
        let var = |name: &str| std::env::var(name).map_err(|_| format!("{name} is not set"));
        let robot: u32 = var(env::ROBOT)?
            .parse()
            .map_err(|_| format!("{} is not a robot index", env::ROBOT))?;
        let start = Start::from_env_value(std::env::var(env::JOIN).ok().as_deref());
        let known = RobotModel::read(var(env::MODEL)?.as_ref()).map_err(|e| e.to_string())?;
        if robot >= known.robots {
            return Err(format!(
                "robot {robot}: the run has robots 0..{}",
                known.robots - 1
            ));
        }
        let namespace =
            Namespace::from_env(&known.run).unwrap_or_else(|| Namespace::of_run(&known.run));
        let pid = match std::env::var(env::PID) {
            Ok(pid) => pid
                .parse()
                .map_err(|_| format!("{} is not a process id", env::PID))?,
            Err(_) => std::process::id(),
        };
        let kind = if namespace.isolated {
            RobotKind::Sandboxed
        } else {
            RobotKind::Program
        };
        Ok(Self {
            known,
            robot,
            start,
            namespace,
            pid,
            kind,
        })
    }

    /// The run id.
    pub fn run(&self) -> &str {
        &self.known.run
    }

    /// The model: `P`, `mu_bar`, areas, `N`, `r`, emission, sensor noise, control.
    pub fn model(&self) -> &Model {
        &self.known.model
    }

    /// The sizes every side of the run agrees on.
    pub fn limits(&self) -> swarm_wire::Limits {
        self.known.limits()
    }

    /// The ports of this robot: in its namespace, as its shard made them.
    pub fn open_ports(&self) -> Result<RobotPorts, Error> {
        RobotPorts::open(
            &self.namespace,
            &self.known.run,
            self.robot,
            self.limits(),
            self.start,
            self.kind,
        )
    }
}

/// How a robot's run ended: it answered the last tick, or a stop signal came first.
pub use swarm_wire::control::Ending;

/// What can stop a robot early.
pub type Error = Box<dyn std::error::Error + Send + Sync>;

/// Runs robot `ctx` with the estimator `make(model, first_tick)` builds: at once with
/// `first_tick` 1, or for a robot that joins late, at its first observation with that
/// observation's tick.
pub fn run<E: Estimator>(
    ctx: &RobotContext,
    mut make: impl FnMut(&Model, u32) -> E,
) -> Result<Ending, Error> {
    let stop = stop_flag();
    let model = ctx.model();
    let ports = ctx.open_ports()?;
    let mut estimator = (ctx.start == Start::Fresh).then(|| make(model, 1));
    let pid = ctx.pid;
    let started = Instant::now();
    while !ports.publish(&[EstimateMsg::hello(ctx.robot, pid)])? {
        if stop.load(Ordering::SeqCst) {
            return Ok(Ending::Interrupted);
        }
        if started.elapsed() > HELLO_TIMEOUT {
            return Err("no shard received the hello".into());
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    ports.wake_shard()?;
    // Set up: what that took of stack and heap is not needed again.
    let given_back = crate::idle_memory::give_back();
    tracing::trace!("robot {}: gave back {given_back} bytes of stack", ctx.robot);

    let last = ctx.known.ticks;
    let mut answered = 0;
    let mut msg = EstimateMsg::hello(ctx.robot, pid);
    // A wake-up may bring several ticks (up to the window): all are answered at once.
    let mut observations = Vec::new();
    let mut estimates = Vec::new();
    let mut watch = Watch::with_deadline_s(ctx.known.deadline_s);
    // The first observation may take as long as the whole swarm takes to connect.
    let mut heard = watch.now() + Duration::from_secs_f64(ctx.known.connect_timeout_s);
    let mut checked = heard;
    let mut warned_unplaced = false;
    let mut warned_crowded = false;
    while answered < last {
        if stop.load(Ordering::SeqCst) {
            return Ok(Ending::Interrupted);
        }
        ports.wait(next_wait(&mut watch, heard, checked))?;
        observations.clear();
        estimates.clear();
        ports.receive(&mut observations)?;
        if ports.unplaced_observations() > 0 && !warned_unplaced {
            warned_unplaced = true;
            tracing::warn!(
                "robot {}: its shard's wake-ups carried observations it could not put in tick order; \
                 it predicts through them",
                ctx.robot
            );
        }
        let now = watch.now();
        if !observations.is_empty() || ports.take_still_here() {
            heard = now;
            checked = now;
        } else if let Some(why) = given_up(&ports, &mut watch, now, heard, &mut checked) {
            return Err(why.into());
        }
        for obs in &observations {
            let estimator = estimator.get_or_insert_with(|| make(model, obs.tick));
            let Some(estimate) = estimator.observe(obs.tick, obs.collided != 0) else {
                tracing::warn!("robot {}: duplicate tick {}", ctx.robot, obs.tick);
                continue;
            };
            answered = answered.max(estimate.tick);
            put_estimate(&mut msg, &estimate, estimator.posterior());
            msg.observation_published_ns = obs.published_ns;
            estimates.push(msg);
        }
        if let (Some(oldest), Some(newest)) = (estimates.first(), estimates.last()) {
            if !ports.publish(&estimates)? {
                // A run being stopped ends its shards too, often before this robot's last
                // answer: that is no failure of the robot's.
                if stop.load(Ordering::SeqCst) {
                    return Ok(Ending::Interrupted);
                }
                return Err(format!(
                    "estimates of ticks {}..={} reached no shard",
                    oldest.tick, newest.tick
                )
                .into());
            }
            ports.wake_shard()?;
            if ports.crowded_publishes() > 0 && !warned_crowded {
                warned_crowded = true;
                tracing::warn!(
                    "robot {}: its shard had no room for some of its estimates (it had not read \
                     the earlier ones yet); the shard stands in for those ticks",
                    ctx.robot
                );
            }
        }
    }
    let why = linger(&ports, &stop, &mut watch, heard);
    tracing::debug!("robot {}: leaves after its last tick: {why}", ctx.robot);
    Ok(Ending::Completed)
}

/// Writes `estimate` and the `posterior` it came from into the answer `msg` (which keeps
/// its robot, process id and observation time).
pub fn put_estimate(msg: &mut EstimateMsg, estimate: &Estimate, posterior: &[f64]) {
    msg.tick = estimate.tick;
    msg.about = estimate.about;
    msg.estimate = estimate.cell as u16;
    msg.entropy = estimate.entropy;
    msg.gap = estimate.gap;
    msg.action = estimate.action.code();
    msg.heading = estimate.action.heading();
    msg.cells = posterior.len() as u16;
    msg.posterior = wire_posterior(posterior);
}

/// Keeps a robot that has answered the last tick, ports and all, until its shard says the
/// run is over (or is gone, or has not been heard from for the robot's silence deadline
/// since active time `heard`, or a signal came). A robot's exit costs about a millisecond
/// of CPU (unmapping and unlinking its shared memory); robots that left while others still
/// answered the last window took that from them, so the last ticks of a 5,000-robot run
/// came seconds late.
fn linger(
    ports: &RobotPorts,
    stop: &AtomicBool,
    watch: &mut Watch,
    heard: Duration,
) -> &'static str {
    loop {
        if ports.run_over() {
            return "the run is over";
        }
        if stop.load(Ordering::SeqCst) {
            return "stopped by a signal";
        }
        if watch.now().saturating_sub(heard) > watch.deadlines().robot_silence() {
            return "its shard has been silent for the silence deadline";
        }
        if !ports.shard_alive() {
            return "its shard is gone";
        }
        if ports.wait(LONGEST_WAIT).is_err() {
            return "its wake-up failed";
        }
    }
}

/// The whole `main` of a robot program: its context from the environment the launcher
/// set, [`run`], and the exit code (0 done, 130 stopped by a signal, 2 started wrongly,
/// 1 anything else, with the reason on stderr).
pub fn main<E: Estimator>(make: impl FnMut(&Model, u32) -> E) -> ExitCode {
    swarm_transport::quiet_iceoryx_log();
    let ctx = match RobotContext::from_env() {
        Ok(ctx) => ctx,
        Err(e) => {
            eprintln!("robot: {e}");
            return ExitCode::from(BAD_INPUT);
        }
    };
    match run(&ctx, make) {
        Ok(Ending::Completed) => ExitCode::SUCCESS,
        Ok(Ending::Interrupted) => ExitCode::from(INTERRUPTED),
        Err(e) => {
            eprintln!("robot {}: {e}", ctx.robot);
            ExitCode::FAILURE
        }
    }
}

/// Set once SIGINT, SIGTERM or SIGHUP arrived.
fn stop_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    for signal in [
        signal_hook::consts::SIGINT,
        signal_hook::consts::SIGTERM,
        signal_hook::consts::SIGHUP,
    ] {
        let _ = signal_hook::flag::register(signal, flag.clone());
        interrupt_waits_on(signal);
    }
    flag
}

/// Makes `signal` end a blocking wait instead of resuming it. signal-hook installs its
/// handler with `SA_RESTART`, under which the kernel resumes a futex wait (a robot waiting
/// on its bell) after the handler: the robot would see a stop only when its wait timed
/// out, up to [`LONGEST_WAIT`] later. A `poll` ends either way.
fn interrupt_waits_on(signal: libc::c_int) {
    // SAFETY: reads and writes back this process's own action for `signal`, changing only
    // its flags; the handler signal-hook installed stays.
    unsafe {
        let mut action: libc::sigaction = std::mem::zeroed();
        if libc::sigaction(signal, std::ptr::null(), &mut action) == 0 {
            action.sa_flags &= !libc::SA_RESTART;
            libc::sigaction(signal, &action, std::ptr::null_mut());
        }
    }
}

/// How long to wait for the next observation: until the next look at the shard or the
/// silence deadline (see [`given_up`], which decides on them at the current load), at
/// most [`LONGEST_WAIT`].
fn next_wait(watch: &mut Watch, heard: Duration, checked: Duration) -> Duration {
    let deadlines = watch.deadlines_as_last_read();
    let now = watch.now();
    let look = (checked + deadlines.robot()).saturating_sub(now);
    let silence = (heard + deadlines.robot_silence()).saturating_sub(now);
    look.min(silence)
        .clamp(Duration::from_millis(1), LONGEST_WAIT)
}

/// Why a robot that has heard nothing since active time `heard` stops waiting, if it
/// should: its shard's process is gone (looked at once per robot deadline of silence), or
/// nothing came for the robot's silence deadline.
fn given_up(
    ports: &RobotPorts,
    watch: &mut Watch,
    now: Duration,
    heard: Duration,
    checked: &mut Duration,
) -> Option<String> {
    let deadlines = watch.deadlines();
    let silent = now.saturating_sub(heard);
    if now.saturating_sub(*checked) >= deadlines.robot() {
        *checked = now;
        if !ports.shard_alive() {
            return Some(format!(
                "its shard is gone (no live process publishes its observations; last heard {:.1} s ago)",
                silent.as_secs_f64()
            ));
        }
    }
    (silent > deadlines.robot_silence()).then(|| {
        format!(
            "no observation for {:.1} s (the deadline is {:.1} s); its shard does not answer",
            silent.as_secs_f64(),
            deadlines.robot_silence().as_secs_f64()
        )
    })
}
