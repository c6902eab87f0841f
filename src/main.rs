//! `swarm`: the launcher and every process of a swarm run in one binary.
//!
//! `swarm run` is what users call; `swarm world`, `swarm robot` and `swarm monitor` are the
//! processes the launcher spawns (one binary, so a launcher can never start a stale or
//! missing robot build).

mod bench;
mod calibrate;
mod cli;
mod collide;
mod compare;
#[cfg(feature = "zenoh")]
mod gateway;
#[cfg(feature = "zenoh")]
mod host;
mod inprocess;
mod launcher;
mod output;
mod process;
mod resources;
mod signals;

use std::process::ExitCode;

use clap::Parser;

use cli::{Cli, Command};

/// Exit code for input the program cannot use: a bad flag, scenario or path.
pub const EXIT_BAD_INPUT: u8 = 2;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { EXIT_BAD_INPUT } else { 0 });
        }
    };
    let mut command = cli.command.unwrap_or_default();
    if let Command::Run(args) = &mut command {
        args.log_level.clone_from(&cli.log_level);
    }
    let quiet = matches!(&command, Command::Run(a) if a.quiet)
        || matches!(&command, Command::Host(a) if a.quiet);
    init_logging(cli.log_level.as_deref(), command.is_process() || quiet);
    swarm_transport::quiet_iceoryx_log();
    match command {
        Command::Run(args) => launcher::run(args),
        Command::Collide(args) => collide::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Compare(args) => compare::run(args),
        Command::Calibrate(args) => calibrate::run(args),
        Command::Clean(args) => launcher::clean(args),
        Command::World(args) => process::world::main(args),
        Command::Robot(args) => process::robot::main(args),
        Command::Monitor(args) => process::monitor::main(args),
        Command::Shard(args) => process::shard::main(args),
        #[cfg(feature = "zenoh")]
        Command::Host(mut args) => {
            args.log_level.clone_from(&cli.log_level);
            host::run(args)
        }
        #[cfg(feature = "zenoh")]
        Command::Gateway(args) => gateway::main(args),
        #[cfg(not(feature = "zenoh"))]
        Command::Host(_) | Command::Gateway(_) => {
            eprintln!(
                "error: {}",
                launcher::NO_ZENOH.replace("{flag}", "swarm host")
            );
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

fn init_logging(level: Option<&str>, is_process: bool) {
    use tracing_subscriber::EnvFilter;
    let default = if is_process { "warn" } else { "info" };
    // zenoh's own start-up and shut-down chatter only when asked for.
    let quiet_link = "zenoh=warn,zenoh_transport=warn,zenoh_link_tcp=warn,zenoh_config=warn";
    let filter = level
        .map(EnvFilter::new)
        .or_else(|| EnvFilter::try_from_default_env().ok())
        .unwrap_or_else(|| EnvFilter::new(format!("{default},{quiet_link}")));
    tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_target(false)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .init();
}
