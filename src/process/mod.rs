//! The process shells: thin loops around the world, robot and monitor libraries and the
//! ports of `swarm_transport`. Each reads the run spec the launcher wrote and nothing else.
//!
//! A process tells the launcher how it is doing in [`Status`] lines on its stdout;
//! everything else goes to stderr.

pub mod gateway;
pub mod monitor;
pub mod robot;
pub mod shard;
pub mod world;

use std::io::Write;
use std::process::ExitCode;
use std::time::Duration;

use swarm_wire::RunSpec;
use swarm_wire::control::{self, Status};

use crate::cli::ProcessArgs;

/// How long a process blocks in one wait before it looks at its stop flag again.
pub const POLL: Duration = Duration::from_millis(100);

/// Tells the launcher `status`, one line on stdout.
pub fn emit(status: &Status) {
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "{}", control::line(status));
    let _ = out.flush();
}

/// Reads the run spec a process was started with and sets up its logging.
pub fn load(args: &ProcessArgs) -> Result<RunSpec, ExitCode> {
    match RunSpec::read(&args.spec) {
        Ok(spec) => {
            crate::init_logging(spec.log_level.as_deref(), true);
            Ok(spec)
        }
        Err(e) => {
            crate::init_logging(None, true);
            Err(crate::exit::bad_input(e))
        }
    }
}
