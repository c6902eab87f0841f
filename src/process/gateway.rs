//! The gateway process (feature `zenoh`): `swarm_transport::gateway` for this host's part of
//! the run, with the launcher's stop signals and status lines.

use crate::cli::ProcessArgs;
use crate::error::{Error, Result};

/// `swarm gateway --spec FILE`.
#[cfg(feature = "zenoh")]
pub fn main(args: ProcessArgs) -> Result<()> {
    use crate::error::BoxedContext as _;
    use swarm_wire::control::{Ending, Status};

    use super::{emit, load};
    use crate::signals::StopFlag;

    let stop = StopFlag::install();
    let spec = load(&args)?;
    let stopped = std::sync::Arc::new(move || stop.is_set());
    // The launcher's control lines: hosts whose link to cut (a fault from the live page).
    let control = super::control_lines();
    let cuts = Box::new(move || {
        control
            .try_iter()
            .filter_map(|c| match c {
                swarm_wire::control::Control::CutHost { share } => Some(share),
                _ => None,
            })
            .collect()
    });
    match swarm_transport::gateway::run(&spec, stopped, cuts, &mut |s| emit(&s))
        .context("relaying between hosts")?
    {
        Ending::Completed => {
            emit(&Status::Done);
            Ok(())
        }
        Ending::Interrupted => Err(Error::Stopped),
    }
}

/// Without the feature there is no gateway to run.
#[cfg(not(feature = "zenoh"))]
pub fn main(_args: ProcessArgs) -> Result<()> {
    Err(Error::no_zenoh("swarm gateway"))
}
