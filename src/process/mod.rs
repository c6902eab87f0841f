//! The process shells: thin loops around the world, robot and monitor libraries and the
//! ports of `swarm_transport`. Each reads the run spec the launcher wrote and nothing else.
//!
//! A process tells the launcher how it is doing in [`Status`] lines on its stdout;
//! everything else goes to stderr.

pub mod gateway;
pub mod live;
pub mod monitor;
pub mod pacing;
pub mod robot;
pub mod shard;
pub mod spawner;
pub mod world;

use std::time::Duration;

use swarm_wire::RunSpec;
use swarm_wire::control::{self, Control, Status};
pub use swarm_wire::deadline::Watch;

use crate::cli::ProcessArgs;

/// How long a process blocks in one wait before it looks at its stop flag again.
pub const POLL: Duration = Duration::from_millis(100);

/// How long a process keeps trying to hand the launcher a status line other than progress
/// while the pipe to it is full (a stopped launcher) before it drops the line.
const STATUS_PATIENCE: Duration = Duration::from_secs(30);

/// Tells the launcher `status`, one line on stdout. When stdout is a pipe it is written
/// without blocking: a progress line or a connection count that does not fit is dropped
/// (the next one says more), any other line is retried for [`STATUS_PATIENCE`]; so a
/// launcher that is stopped never stalls its run. A closed pipe is ignored.
pub fn emit(status: &Status) {
    use std::sync::Once;
    static NONBLOCKING: Once = Once::new();
    NONBLOCKING.call_once(|| {
        let stdout = std::io::stdout();
        let is_pipe = rustix::fs::fstat(&stdout)
            .is_ok_and(|st| rustix::fs::FileType::from_raw_mode(st.st_mode).is_fifo());
        if is_pipe && let Ok(flags) = rustix::fs::fcntl_getfl(&stdout) {
            let _ = rustix::fs::fcntl_setfl(&stdout, flags | rustix::fs::OFlags::NONBLOCK);
        }
    });
    let line = control::line(status) + "\n";
    let droppable = matches!(status, Status::Progress { .. } | Status::Connecting { .. });
    // Straight to the file descriptor, past std's line buffer, so that "would block" is
    // seen here and not hidden in a buffer.
    let out = std::io::stdout().lock();
    let mut rest = line.as_bytes();
    let started = std::time::Instant::now();
    while !rest.is_empty() {
        match rustix::io::write(&out, rest) {
            Ok(n) => rest = &rest[n..],
            Err(rustix::io::Errno::INTR) => {}
            Err(rustix::io::Errno::AGAIN) => {
                // A line is written whole or not at all: a part already out must be finished.
                let partial = rest.len() < line.len();
                if (droppable && !partial) || started.elapsed() > STATUS_PATIENCE {
                    return;
                }
                std::thread::sleep(Duration::from_millis(5));
            }
            Err(_) => return,
        }
    }
}

/// Reads the run spec a process was started with and sets up its logging.
pub fn load(args: &ProcessArgs) -> crate::error::Result<RunSpec> {
    match RunSpec::read(&args.spec) {
        Ok(spec) => {
            crate::init_logging(spec.log_level.as_deref(), true);
            Ok(spec)
        }
        Err(e) => {
            crate::init_logging(None, true);
            Err(crate::error::Error::bad_input(e))
        }
    }
}

/// What the launcher writes to a process's stdin (a shard's, the gateway's), read on a thread of their own; lines that
/// are no [`Control`] are ignored.
pub fn control_lines() -> std::sync::mpsc::Receiver<Control> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        use std::io::BufRead;
        for line in std::io::stdin().lock().lines().map_while(Result::ok) {
            if let Some(message) = control::parse::<Control>(&line)
                && tx.send(message).is_err()
            {
                break;
            }
        }
    });
    rx
}
