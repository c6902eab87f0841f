//! The gateway process (feature `zenoh`): `swarm_transport::gateway` for this host's part of
//! the run, with the launcher's stop signals and status lines.

use std::process::ExitCode;

use crate::cli::ProcessArgs;
use crate::exit;

/// `swarm gateway --spec FILE`.
#[cfg(feature = "zenoh")]
pub fn main(args: ProcessArgs) -> ExitCode {
    use super::{emit, load};
    use crate::signals::StopFlag;

    let stop = StopFlag::install();
    let spec = match load(&args) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let stopped = std::sync::Arc::new(move || stop.is_set());
    match swarm_transport::gateway::run(&spec, stopped, &mut |s| emit(&s)) {
        Ok(true) => {
            emit(&swarm_wire::control::Status::Done);
            ExitCode::SUCCESS
        }
        Ok(false) => ExitCode::from(exit::INTERRUPTED),
        Err(e) => exit::fail("gateway", e),
    }
}

/// Without the feature there is no gateway to run.
#[cfg(not(feature = "zenoh"))]
pub fn main(_args: ProcessArgs) -> ExitCode {
    exit::bad_input(exit::NO_ZENOH.replace("{flag}", "swarm gateway"))
}
