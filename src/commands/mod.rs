//! The subcommands besides `swarm run`: each a module with a `run(args) -> ExitCode`.

pub mod bench;
pub mod calibrate;
pub mod collide;
pub mod compare;
pub mod compare_control;
pub mod host;
pub mod view;
