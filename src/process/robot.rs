//! A robot process: its own bits in, its own estimates out. It never learns its true cell
//! and has no port that reaches another robot. The loop is the robot SDK's
//! ([`swarm_robot::process`]), around the built-in estimator the scenario names.

use swarm_robot::Localizer;
use swarm_robot::process::{self, Ending, RobotContext};
use swarm_wire::RunSpec;
use swarm_wire::spec::Start;

use super::load;
use crate::cli::RobotArgs;
use crate::error::{Error, Result};

/// `swarm robot --spec FILE --robot I [--join]`.
pub fn main(args: RobotArgs) -> Result<()> {
    let spec = load(&args.process)?;
    if args.robot >= spec.robots() {
        return Err(Error::bad_input(format!(
            "--robot {}: the run has robots 0..{}",
            args.robot,
            spec.robots() - 1
        )));
    }
    run(spec, args.robot, Start::from_flag(args.join))
}

/// Runs robot `robot` of `spec` with the scenario's estimator (`start`: fresh, or a
/// restarted robot rejoining) to the end of the run. Called by `swarm robot` and by the
/// spawner's forked children alike.
pub fn run(spec: RunSpec, robot: u32, start: Start) -> Result<()> {
    let estimator = spec.scenario.estimator;
    let index = robot as usize;
    let ctx = RobotContext::of_spec(&spec, robot, start).map_err(Error::bad_input)?;
    drop(spec);
    let ending = process::run(&ctx, |model, first_tick| {
        Localizer::joining_at(model, estimator, first_tick).acting_as(model, index)
    })
    .map_err(|e| anyhow::anyhow!(e))?;
    match ending {
        Ending::Completed => Ok(()),
        Ending::Interrupted => Err(Error::Stopped),
    }
}
