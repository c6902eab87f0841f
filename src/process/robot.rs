//! A robot process: its own bits in, its own estimates out. It never learns its true cell
//! and has no port that reaches another robot.

use std::process::ExitCode;
use std::time::{Duration, Instant};

use swarm_robot::Localizer;
use swarm_transport::RobotPorts;
use swarm_wire::{EstimateMsg, RunSpec, wire_posterior};

use super::{POLL, Watch, load};
use crate::cli::RobotArgs;
use crate::exit::{self, fail};
use crate::signals::StopFlag;

/// How long a robot keeps trying to say hello before it gives up.
const HELLO_TIMEOUT: Duration = Duration::from_secs(30);

/// `swarm robot --spec FILE --robot I [--join]`.
pub fn main(args: RobotArgs) -> ExitCode {
    let stop = StopFlag::install();
    let spec = match load(&args.process) {
        Ok(s) => s,
        Err(code) => return code,
    };
    if args.robot >= spec.robots() {
        return exit::bad_input(format!(
            "--robot {}: the run has robots 0..{}",
            args.robot,
            spec.robots() - 1
        ));
    }
    let scenario = &spec.scenario;
    let ports = match RobotPorts::open(&spec.run, args.robot, spec.limits()) {
        Ok(p) => p,
        Err(e) => return fail(&format!("robot {}", args.robot), e),
    };
    // A restarted robot learns the current tick from its first observation.
    let mut localizer = (!args.join).then(|| Localizer::new(&scenario.model, scenario.estimator));
    match run(&ports, &mut localizer, &spec, &args, &stop) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(exit::INTERRUPTED),
        Err(e) => fail(&format!("robot {}", args.robot), e),
    }
}

fn run(
    ports: &RobotPorts,
    localizer: &mut Option<Localizer>,
    spec: &RunSpec,
    args: &RobotArgs,
    stop: &StopFlag,
) -> Result<bool, swarm_transport::Error> {
    let (model, estimator) = (&spec.scenario.model, spec.scenario.estimator);
    let pid = std::process::id();
    let started = Instant::now();
    while !ports.publish(&[EstimateMsg::hello(args.robot, pid)])? {
        if stop.is_set() {
            return Ok(false);
        }
        if started.elapsed() > HELLO_TIMEOUT {
            return Err("no shard received the hello".into());
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    ports.wake_shard()?;

    let last = spec.ticks();
    let mut msg = EstimateMsg::hello(args.robot, pid);
    // A wake-up may bring several ticks (up to the window): all are answered at once.
    let mut observations = Vec::new();
    let mut estimates = Vec::new();
    let mut watch = Watch::new(spec);
    // The first observation may take as long as the whole swarm takes to connect.
    let mut heard = watch.now() + spec.connect_timeout();
    let mut checked = heard;
    while localizer.as_ref().map_or(0, Localizer::last_tick) < last {
        if stop.is_set() {
            return Ok(false);
        }
        ports.wait(POLL)?;
        observations.clear();
        estimates.clear();
        ports.receive(&mut observations)?;
        let now = watch.now();
        if !observations.is_empty() {
            heard = now;
            checked = now;
        } else if let Some(why) = given_up(ports, &mut watch, now, heard, &mut checked) {
            return Err(why.into());
        }
        for obs in &observations {
            let localizer =
                localizer.get_or_insert_with(|| Localizer::joining_at(model, estimator, obs.tick));
            let Some(estimate) = localizer.observe(obs.tick, obs.collided != 0) else {
                tracing::warn!("robot {}: duplicate tick {}", args.robot, obs.tick);
                continue;
            };
            msg.tick = estimate.tick;
            msg.about = estimate.about;
            msg.estimate = estimate.cell as u16;
            msg.entropy = estimate.entropy;
            msg.gap = estimate.gap;
            msg.observation_published_ns = obs.published_ns;
            let posterior = localizer.posterior();
            msg.cells = posterior.len() as u16;
            msg.posterior = wire_posterior(posterior.as_slice());
            estimates.push(msg);
        }
        if let (Some(oldest), Some(newest)) = (estimates.first(), estimates.last()) {
            if !ports.publish(&estimates)? {
                return Err(format!(
                    "estimates of ticks {}..={} reached no shard",
                    oldest.tick, newest.tick
                )
                .into());
            }
            ports.wake_shard()?;
        }
    }
    Ok(true)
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
        let sources = ports.observation_sources();
        if !sources.iter().any(|pid| process_alive(*pid)) {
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

/// Whether process `pid` exists and is not a zombie.
fn process_alive(pid: u32) -> bool {
    procfs::process::Process::new(pid as i32)
        .and_then(|p| p.stat())
        .is_ok_and(|stat| !matches!(stat.state, 'Z' | 'X'))
}
