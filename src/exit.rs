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

/// Logs a fatal error of `role` and returns failure (1).
pub fn fail(role: &str, error: impl std::fmt::Display) -> ExitCode {
    tracing::error!("{role}: {error}");
    ExitCode::FAILURE
}
