//! How a command or a process of a run ends when it does not succeed, and the one place
//! that turns that into a message and an exit code ([`Error::report`]).
//!
//! Every command returns `Result<(), Error>`; [`crate::main`] reports the error. Input the
//! program cannot use is [`Error::BadInput`] (exit 2, the message names the flag, field or
//! path and the problem); a failure while working carries its cause chain
//! ([`Error::Failed`], an `anyhow` error with context; exit 1).

use std::process::ExitCode;

use crate::exit::{BAD_INPUT, NO_ZENOH};

/// Why a command did not succeed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Input the program cannot use: a bad flag, scenario field, path, run directory or a
    /// run too big for the machine. Exit 2.
    #[error("{0}")]
    BadInput(String),
    /// Writing `what` before anything started failed. A file system that is full or
    /// failing is the machine's fault (exit 1, and the message says so); anything else (no
    /// permission, not a directory) is the input's (exit 2).
    #[error("writing {what}: {source}{}", if is_full(source) { FULL } else { "" })]
    Write {
        what: String,
        #[source]
        source: std::io::Error,
    },
    /// Stopped by a signal; exit 128 + the signal (SIGINT 130, SIGTERM 143, SIGHUP 129).
    #[error("interrupted by signal {0}")]
    Interrupted(i32),
    /// A process of a run told to stop (by its launcher's signal) before the run's end;
    /// exit 130 whatever the signal, as the robot SDK's processes exit.
    #[error("stopped before the end of the run")]
    Stopped,
    /// A run that started and then failed: the report says why. Exit 1.
    #[error("run failed: {0}")]
    RunFailed(String),
    /// Anything else that stopped a command while it worked, with its context. Exit 1.
    #[error(transparent)]
    Failed(#[from] anyhow::Error),
}

const FULL: &str = " (the file system is full or failing; nothing was started)";

fn is_full(e: &std::io::Error) -> bool {
    e.kind() == std::io::ErrorKind::StorageFull
        || matches!(
            e.raw_os_error(),
            Some(libc::ENOSPC | libc::EDQUOT | libc::EIO)
        )
}

/// A command's result.
pub type Result<T = (), E = Error> = std::result::Result<T, E>;

impl Error {
    /// Input the program cannot use, with a message naming what and why.
    pub fn bad_input(message: impl std::fmt::Display) -> Self {
        Error::BadInput(message.to_string())
    }

    /// Writing `what` failed with `source`.
    pub fn write(what: impl std::fmt::Display, source: std::io::Error) -> Self {
        Error::Write {
            what: what.to_string(),
            source,
        }
    }

    /// A failure described by `message` alone (no cause to carry).
    pub fn failed(message: impl std::fmt::Display) -> Self {
        Error::Failed(anyhow::Error::msg(message.to_string()))
    }

    /// What `flag` says in a binary built without the zenoh gateway.
    pub fn no_zenoh(flag: &str) -> Self {
        Error::BadInput(NO_ZENOH.replace("{flag}", flag))
    }

    /// The exit code of this error: the one mapping from kinds to codes.
    pub fn code(&self) -> u8 {
        match self {
            Error::BadInput(_) => BAD_INPUT,
            Error::Write { source, .. } if is_full(source) => 1,
            Error::Write { .. } => BAD_INPUT,
            Error::Interrupted(signal) => 128u8.saturating_add(*signal as u8),
            Error::Stopped => crate::exit::INTERRUPTED,
            Error::RunFailed(_) | Error::Failed(_) => 1,
        }
    }

    /// Says what went wrong and returns the exit code. A user's command prints
    /// `error: …` on stderr; a process of a run (`role`) logs it, for the launcher's log.
    /// An interruption is no error: a command warns that its output is partial, a process
    /// says nothing.
    pub fn report(&self, role: Option<&str>) -> ExitCode {
        match (self, role) {
            (Error::Interrupted(_) | Error::Stopped, Some(_)) => {}
            (Error::Interrupted(_), None) => tracing::warn!("{self}; the report is partial"),
            (_, Some(role)) => tracing::error!("{role}: {self:#}"),
            (Error::RunFailed(_), None) => tracing::error!("{self}"),
            (_, None) => say_err!("error: {self:#}"),
        }
        ExitCode::from(self.code())
    }
}

/// The error of the transport and the robot SDK: a boxed error with its cause chain.
pub type BoxedError = Box<dyn std::error::Error + Send + Sync>;

impl From<BoxedError> for Error {
    fn from(e: BoxedError) -> Self {
        Error::Failed(anyhow::Error::from_boxed(e))
    }
}

/// `anyhow`'s `context` for results whose error is a [`BoxedError`] (which `anyhow::Context`
/// does not take): the cause chain is kept.
pub trait BoxedContext<T> {
    /// The error, said to have happened while doing `what`.
    fn context(self, what: &'static str) -> anyhow::Result<T>;
}

impl<T> BoxedContext<T> for std::result::Result<T, BoxedError> {
    fn context(self, what: &'static str) -> anyhow::Result<T> {
        self.map_err(|e| anyhow::Error::from_boxed(e).context(what))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_kind_of_error_has_its_exit_code() {
        assert_eq!(Error::bad_input("--robots 0: too few").code(), 2);
        assert_eq!(Error::failed("the world died").code(), 1);
        assert_eq!(Error::RunFailed("robot 3 lost".into()).code(), 1);
        assert_eq!(Error::Interrupted(2).code(), 130);
        assert_eq!(Error::Interrupted(15).code(), 143);
        assert_eq!(Error::Stopped.code(), 130);
        let denied = std::io::Error::from(std::io::ErrorKind::PermissionDenied);
        assert_eq!(Error::write("out/spec.json", denied).code(), 2);
        let full = std::io::Error::from_raw_os_error(libc::ENOSPC);
        let e = Error::write("out/spec.json", full);
        assert_eq!(e.code(), 1);
        assert!(e.to_string().contains("full or failing"), "{e}");
    }

    #[test]
    fn a_failure_keeps_its_cause_chain() {
        use anyhow::Context as _;
        let cause: std::result::Result<(), std::io::Error> =
            Err(std::io::Error::from(std::io::ErrorKind::NotFound));
        let e: Error = cause.context("opening the trace").unwrap_err().into();
        let shown = format!("{e:#}");
        assert!(shown.starts_with("opening the trace: "), "{shown}");
        assert!(shown.contains("not found"), "{shown}");
        assert!(std::error::Error::source(&e).is_some());
    }
}
