//! `swarm`: the launcher and every process of a swarm run, as a library; the `swarm`
//! binary is [`main`] and nothing else.
//!
//! `swarm run` is what users call; `swarm world`, `swarm shard`, `swarm robot`,
//! `swarm monitor` and `swarm gateway` are the processes the launcher spawns, each given
//! only the path of the run spec and its index (one binary, so a launcher can never start a
//! stale or missing robot build).
//!
//! Layout: [`cli`] (the flags), [`run`] (planning, machine limits, the supervisor, clean-up,
//! the in-process mode), [`commands`] (every other subcommand), [`process`] (the thin shells
//! of the spawned processes), [`error`] (how a command fails, and its exit code), [`exit`]
//! (exit codes), [`output`] (the run directory).

/// `println!` that ignores a closed or full stdout (a pipe to `head`, a full disk): output
/// is for the user, and failing to show it must not abort a run or change its exit code.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

/// `eprintln!` that ignores a closed or full stderr (see [`say!`]).
macro_rules! say_err {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

pub mod cli;
mod commands;
pub mod error;
pub mod exit;
pub mod output;
mod process;
mod repeated;
pub mod run;
mod sandbox;
mod signals;

use std::process::ExitCode;

use clap::Parser;

use cli::{Cli, Command};

/// The `swarm` command: parses the command line and runs the subcommand it names (a user's
/// command, or one of a run's processes as the launcher spawns them); its exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { exit::BAD_INPUT } else { 0 });
        }
    };
    let mut command = cli.command.unwrap_or_default();
    if let Command::Run(args) = &mut command {
        args.log_level.clone_from(&cli.log_level);
    }
    if let Command::Host(args) = &mut command {
        args.log_level.clone_from(&cli.log_level);
    }
    let quiet = matches!(&command, Command::Run(a) if a.quiet)
        || matches!(&command, Command::Host(a) if a.quiet);
    // A spawned process sets up its logging from the run spec.
    if !command.is_process() {
        init_logging(cli.log_level.as_deref(), quiet);
    }
    swarm_transport::quiet_iceoryx_log();
    let role = command.role();
    match dispatch(command) {
        Ok(code) => code,
        Err(e) => e.report(role.as_deref()),
    }
}

/// Runs `command`; its exit code when it ends as it should.
fn dispatch(command: Command) -> error::Result<ExitCode> {
    let done = |()| ExitCode::SUCCESS;
    match command {
        Command::Run(args) => run::run(*args).map(done),
        Command::Collide(args) => commands::collide::run(args).map(done),
        Command::Bench(args) => commands::bench::run(args).map(done),
        Command::Compare(args) => commands::compare(args).map(done),
        Command::Calibrate(args) => commands::calibrate::run(args).map(done),
        Command::Clean(args) => run::clean::clean(args).map(done),
        Command::View(args) => commands::view::run(args).map(done),
        Command::Host(args) => commands::host::run(args).map(done),
        Command::World(args) => process::world::main(args).map(done),
        Command::Robot(args) => process::robot::main(args).map(done),
        Command::Monitor(args) => process::monitor::main(args).map(done),
        Command::Shard(args) => process::shard::main(args).map(done),
        Command::Gateway(args) => process::gateway::main(args).map(done),
        Command::Spawner(args) => process::spawner::main(args).map(done),
        // These answer their caller in their exit code and output alone (the event floor
        // on its stderr, having no logging).
        Command::SandboxProbe => Ok(sandbox::probe_main()),
        Command::SeccompCost => Ok(sandbox::seccomp_cost_main()),
        Command::EventFloor(args) => Ok(commands::bench::event_floor(args)),
    }
}

/// Logs to stderr with `level` (else `RUST_LOG`, else `info`, or `warn` for spawned
/// processes and quiet commands).
pub fn init_logging(level: Option<&str>, quiet: bool) {
    use tracing_subscriber::EnvFilter;
    let default = if quiet { "warn" } else { "info" };
    // zenoh's own start-up and shut-down chatter only when asked for.
    let quiet_link = "zenoh=warn,zenoh_transport=warn,zenoh_link_tcp=warn,zenoh_config=warn";
    let filter = level
        .map(EnvFilter::new)
        .or_else(|| EnvFilter::try_from_default_env().ok())
        .unwrap_or_else(|| EnvFilter::new(format!("{default},{quiet_link}")));
    // A log line that cannot be written (stderr closed, full) is dropped, not reported on
    // that same stderr (which would panic).
    let _ = tracing_subscriber::fmt()
        .log_internal_errors(false)
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_target(false)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .try_init();
}
