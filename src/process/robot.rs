//! A robot process: its own bits in, its own estimates out. It never learns its true cell
//! and has no port that reaches another robot. The loop is the robot SDK's
//! ([`swarm_robot::process`]), around the built-in estimator the scenario names.

use std::process::ExitCode;

use swarm_robot::Localizer;
use swarm_robot::process::{self, Ending, RobotContext};
use swarm_wire::RunSpec;
use swarm_wire::spec::Start;

use super::load;
use crate::cli::RobotArgs;
use crate::exit;

/// `swarm robot --spec FILE --robot I [--join]`.
pub fn main(args: RobotArgs) -> ExitCode {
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
    ExitCode::from(run(spec, args.robot, Start::from_flag(args.join)))
}

/// Runs robot `robot` of `spec` with the scenario's estimator (`join`: a restarted robot)
/// and returns its exit code: 0 done, 130 stopped by a signal, 1 anything else (logged).
/// Called by `swarm robot` and by the spawner's forked children alike.
pub fn run(spec: RunSpec, robot: u32, start: Start) -> u8 {
    let estimator = spec.scenario.estimator;
    let index = robot as usize;
    let ctx = match RobotContext::of_spec(&spec, robot, start) {
        Ok(ctx) => ctx,
        Err(e) => {
            tracing::error!("{e}");
            return exit::BAD_INPUT;
        }
    };
    drop(spec);
    match process::run(&ctx, |model, first_tick| {
        Localizer::joining_at(model, estimator, first_tick).acting_as(model, index)
    }) {
        Ok(Ending::Completed) => 0,
        Ok(Ending::Interrupted) => exit::INTERRUPTED,
        Err(e) => {
            tracing::error!("robot {robot}: {e}");
            1
        }
    }
}
