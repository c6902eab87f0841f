//! One robot process over iceoryx2, the loop every robot of a run goes through: read the
//! run spec, open this robot's own ports, say hello, then for every batch of ticks the
//! shard hands over, run the filter on the bits and answer with one estimate per tick.
//! Started as the launcher starts a robot: `... --spec RUN_DIR/spec.json --robot I`.

use std::time::Duration;

use swarm_robot::Localizer;
use swarm_transport::RobotPorts;
use swarm_wire::{EstimateMsg, RunSpec, wire_posterior};

fn main() -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str| {
        let at = args.iter().position(|a| a == name);
        at.and_then(|i| args.get(i + 1))
            .ok_or(format!("{name} is missing"))
    };
    let spec = RunSpec::read(flag("--spec")?.as_ref())?;
    let robot: u32 = flag("--robot")?.parse()?;
    swarm_transport::quiet_iceoryx_log();
    let ports = RobotPorts::open(&spec.run, robot, spec.limits())?;
    let mut filter = Localizer::new(&spec.scenario.model, spec.scenario.estimator);
    let hello = EstimateMsg::hello(robot, std::process::id());
    while !ports.publish(&[hello])? {
        std::thread::sleep(Duration::from_millis(10));
    }
    ports.wake_shard()?;
    let (mut observations, mut estimates) = (Vec::new(), Vec::new());
    while filter.last_tick() < spec.ticks() {
        ports.wait(Duration::from_millis(100))?;
        observations.clear();
        estimates.clear();
        ports.receive(&mut observations)?;
        for seen in &observations {
            let Some(e) = filter.observe(seen.tick, seen.collided != 0) else {
                continue;
            };
            let posterior = filter.posterior().as_slice();
            estimates.push(EstimateMsg {
                tick: e.tick,
                about: e.about,
                estimate: e.cell as u16,
                entropy: e.entropy,
                gap: e.gap,
                observation_published_ns: seen.published_ns,
                cells: posterior.len() as u16,
                posterior: wire_posterior(posterior),
                ..hello
            });
        }
        if !estimates.is_empty() {
            ports.publish(&estimates)?;
            ports.wake_shard()?;
        }
    }
    Ok(())
}
