//! A robot process: its own bits in, its own estimates out. It never learns its true cell
//! and has no port that reaches another robot. The loop is the robot SDK's
//! ([`swarm_robot::process`]), around the built-in estimator the scenario names.

use std::process::ExitCode;

use swarm_robot::Localizer;
use swarm_robot::process::{self, Ending, RobotContext};

use super::load;
use crate::cli::RobotArgs;
use crate::exit::{self, fail};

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
    let estimator = spec.scenario.estimator;
    let robot = args.robot as usize;
    let ctx = RobotContext {
        spec,
        robot: args.robot,
        join: args.join,
    };
    match process::run(&ctx, |model, first_tick| {
        Localizer::joining_at(model, estimator, first_tick).acting_as(model, robot)
    }) {
        Ok(Ending::Completed) => ExitCode::SUCCESS,
        Ok(Ending::Interrupted) => ExitCode::from(exit::INTERRUPTED),
        Err(e) => fail(&format!("robot {}", args.robot), e),
    }
}
