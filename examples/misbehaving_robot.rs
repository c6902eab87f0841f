//! A robot that breaks the robot protocol on purpose, for the tests of untrusted robots:
//! it runs the forward filter, and on every third tick misbehaves in the way `MISBEHAVE`
//! names. Kinds that replace the tick's answer: `estimate-out-of-range`, `nan-posterior`,
//! `negative-posterior`, `unnormalised-posterior`, `wrong-cell-count`, `bad-entropy`,
//! `forged-stand-in`, `wrong-robot-instead` (another robot's index in place of its own).
//! Kinds that come on top of a correct answer: `wrong-robot`,
//! `never-sent-tick`, `duplicate`, `flood` (the answer sent 1,000 times: the service's
//! buffer takes a few). `silent` says hello and never answers; `exit-after-hello` says
//! hello and exits 0; `late-hello` waits `MISBEHAVE_AFTER_MS` (10 s) before its hello. `chatty` answers every
//! tick correctly and writes a line about it to stderr.

use std::time::Duration;

use swarm_robot::Localizer;
use swarm_robot::process::RobotContext;
use swarm_wire::{EstimateMsg, wire_posterior};

fn main() -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
    let kind = std::env::var("MISBEHAVE").unwrap_or_default();
    let ctx = RobotContext::from_env()?;
    let robot = ctx.robot;
    swarm_transport::quiet_iceoryx_log();
    let ports = ctx.open_ports()?;
    // Several of its misbehaviours are more than one message for a tick, which only
    // samples carry (in lockstep an answer slot holds the newest answer alone; what can
    // be done to a slot, `examples/hostile_robot.rs` does).
    ports.answer_with_samples();
    let mut filter = Localizer::new(ctx.model(), swarm_config::Estimator::Forward);
    if kind == "late-hello" {
        let ms = std::env::var("MISBEHAVE_AFTER_MS").unwrap_or_else(|_| "10000".into());
        std::thread::sleep(Duration::from_millis(ms.parse()?));
    }
    let hello = EstimateMsg::hello(robot, ctx.pid);
    while !ports.publish(&[hello])? {
        std::thread::sleep(Duration::from_millis(10));
    }
    ports.wake_shard()?;
    if kind == "exit-after-hello" {
        if let Ok(ms) = std::env::var("MISBEHAVE_AFTER_MS") {
            std::thread::sleep(Duration::from_millis(ms.parse()?));
        }
        return Ok(());
    }
    let (mut observations, mut out) = (Vec::new(), Vec::new());
    while filter.last_tick() < ctx.known.ticks {
        ports.wait(Duration::from_millis(100))?;
        observations.clear();
        ports.receive(&mut observations)?;
        for seen in &observations {
            let Some(e) = filter.observe(seen.tick, seen.collided != 0) else {
                continue;
            };
            let posterior = filter.posterior().as_slice();
            let good = EstimateMsg {
                tick: e.tick,
                about: e.about,
                estimate: e.cell as u16,
                entropy: e.entropy,
                gap: e.gap,
                observation_published_ns: seen.published_ns,
                cells: posterior.len() as u16,
                posterior: wire_posterior(posterior),
                ..hello
            };
            out.clear();
            let mut bad = good;
            if kind == "silent" {
                continue;
            }
            if kind == "chatty" {
                // `eprintln!` panics when stderr fails, as many a robot program's logging
                // gives up.
                eprintln!(
                    "robot {robot}: tick {} in cell {} with entropy {:.3}",
                    e.tick, e.cell, e.entropy
                );
                out.push(good);
            } else if e.tick % 3 != 0 {
                out.push(good);
            } else {
                match kind.as_str() {
                    "estimate-out-of-range" => bad.estimate = good.cells + 3,
                    "nan-posterior" => bad.posterior[1] = f32::NAN,
                    "negative-posterior" => bad.posterior[0] = -bad.posterior[0] - 0.1,
                    "unnormalised-posterior" => bad.posterior.iter_mut().for_each(|p| *p = 0.5),
                    "wrong-cell-count" => bad.cells += 1,
                    "bad-entropy" => bad.entropy = f64::NAN,
                    "forged-stand-in" => bad.stand_in = 1,
                    "wrong-robot" | "wrong-robot-instead" => {
                        bad.robot = (robot + 1) % ctx.known.robots
                    }
                    "never-sent-tick" => bad.tick += 1_000_000,
                    "duplicate" | "flood" => {}
                    other => return Err(format!("MISBEHAVE={other:?}: no such kind").into()),
                }
                let on_top = ["wrong-robot", "never-sent-tick", "duplicate", "flood"];
                if on_top.contains(&kind.as_str()) {
                    out.push(good);
                }
                let copies = if kind == "flood" { 1_000 } else { 1 };
                out.extend(std::iter::repeat_n(bad, copies));
            }
            // What does not fit the estimate service's buffer is dropped at this end.
            ports.publish(&out)?;
        }
        ports.wake_shard()?;
    }
    // As a robot on the SDK does, stay until the shard says the run is over: a silent
    // robot that left at once after the last observation would race its shard standing
    // in for that tick (counted late) with the shard seeing it gone (counted lost).
    let until = std::time::Instant::now() + Duration::from_secs(30);
    while !ports.run_over() && ports.shard_alive() && std::time::Instant::now() < until {
        ports.wait(Duration::from_millis(100))?;
    }
    Ok(())
}
