//! Exit codes and the one way a command reports input it cannot use.

use std::process::ExitCode;

/// Input the program cannot use: a bad flag, scenario, path or machine limit.
pub const BAD_INPUT: u8 = 2;

/// A run stopped by SIGINT (128 + 2); SIGTERM gives 143, SIGHUP 129.
pub const INTERRUPTED: u8 = 130;

/// The exit code of a process stopped by signal `signal`.
pub fn interrupted_by(signal: i32) -> ExitCode {
    ExitCode::from(128u8.saturating_add(signal as u8))
}

/// What `--listen` and `swarm host` say when the binary has no gateway.
pub const NO_ZENOH: &str = "{flag}: this swarm was built without the zenoh gateway; build it \
    with `cargo build --release --features zenoh` (or run `cargo run --release --features \
    zenoh -- ...`)";

/// Prints `error: <message>` and returns [`BAD_INPUT`].
pub fn bad_input(message: impl std::fmt::Display) -> ExitCode {
    say_err!("error: {message}");
    ExitCode::from(BAD_INPUT)
}

/// Writing `what` failed with `e`: a file system that is full or failing is no bad input
/// (exit 1, and says so); anything else (no permission, not a directory) is (exit 2).
pub fn write_failed(what: impl std::fmt::Display, e: &std::io::Error) -> ExitCode {
    let full = e.kind() == std::io::ErrorKind::StorageFull
        || matches!(
            e.raw_os_error(),
            Some(libc::ENOSPC | libc::EDQUOT | libc::EIO)
        );
    if full {
        say_err!(
            "error: writing {what}: {e} (the file system is full or failing; nothing was started)"
        );
        ExitCode::FAILURE
    } else {
        bad_input(format!("writing {what}: {e}"))
    }
}

/// Logs a fatal error of `role` and returns failure (1).
pub fn fail(role: &str, error: impl std::fmt::Display) -> ExitCode {
    tracing::error!("{role}: {error}");
    ExitCode::FAILURE
}
