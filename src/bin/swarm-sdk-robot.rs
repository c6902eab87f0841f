//! `swarm-sdk-robot`: a robot program on the robot SDK (`swarm_robot::process`) with the
//! built-in forward filter, started with the robot protocol's environment like any
//! `--robot-cmd` program of a user's. `swarm bench` runs it in its robot-program rows.
//!
//! It is linked statically and without PIE (`build.rs`), as `docs/own-robot.md` advises for
//! robot programs: a thousand copies of it then share every page a tick reads instead of
//! each reading its own relocated tables cold (docs/bench/runs/2026-12-25-static-programs).
//! The `swarm` binary, which also serves the live view and the zenoh port, stays dynamic
//! with PIE and ASLR.

fn main() -> std::process::ExitCode {
    swarm_robot::process::main(|model, first_tick| {
        swarm_robot::Localizer::joining_at(model, swarm_config::Estimator::Forward, first_tick)
    })
}
