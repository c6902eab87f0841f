//! The process shells: thin loops around the world, robot and monitor libraries and the
//! iceoryx2 ports of `swarm_transport`.
//!
//! A process tells the launcher how it is doing in single lines on its stdout
//! ([`Status`]); everything else goes to stderr.

pub mod monitor;
pub mod robot;
pub mod shard;
pub mod world;

use std::io::Write;
use std::process::ExitCode;
use std::time::Duration;

use swarm_config::Scenario;
use swarm_transport::Limits;

use crate::cli::ProcessArgs;

/// How long a process blocks in one wait before it looks at its stop flag again.
pub const POLL: Duration = Duration::from_millis(100);

/// A line a process writes to the launcher.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Status {
    /// Ports are up.
    Ready,
    /// (monitor) every robot said hello.
    Connected(u32),
    /// (monitor) every tick up to this one is complete.
    Progress(u32),
    /// Finished its work and wrote its output.
    Done,
    /// (gateway) the robots' host of this name joined over the link.
    Host(String),
    /// (gateway) the robots' host is gone; its robots' estimates are missing from this tick.
    HostLost(u32),
}

impl Status {
    pub fn emit(self) {
        let line = self.line();
        let mut out = std::io::stdout().lock();
        let _ = writeln!(out, "{line}");
        let _ = out.flush();
    }

    fn line(&self) -> String {
        match self {
            Status::Ready => "ready".to_string(),
            Status::Connected(n) => format!("connected {n}"),
            Status::Progress(k) => format!("progress {k}"),
            Status::Done => "done".to_string(),
            Status::Host(name) => format!("host {name}"),
            Status::HostLost(k) => format!("host-lost {k}"),
        }
    }

    pub fn parse(line: &str) -> Option<Self> {
        let mut words = line.split_whitespace();
        let status = match (words.next()?, words.next()) {
            ("ready", None) => Status::Ready,
            ("done", None) => Status::Done,
            ("connected", Some(n)) => Status::Connected(n.parse().ok()?),
            ("progress", Some(k)) => Status::Progress(k.parse().ok()?),
            ("host", Some(name)) => Status::Host(name.to_string()),
            ("host-lost", Some(k)) => Status::HostLost(k.parse().ok()?),
            _ => return None,
        };
        Some(status)
    }
}

/// Loads the scenario a process was started with.
pub fn load(args: &ProcessArgs) -> Result<(Scenario, Limits), ExitCode> {
    let overrides = args.model.overrides(Some(args.robots), Some(args.ticks));
    match Scenario::load(&args.scenario, overrides) {
        Ok(s) => Ok((
            s,
            Limits {
                robots: args.robots,
                window: args.window,
                shard_size: args.shard_size,
            },
        )),
        Err(e) => {
            eprintln!("error: {e}");
            Err(ExitCode::from(crate::EXIT_BAD_INPUT))
        }
    }
}

/// Logs a fatal error of a process and turns it into its exit code.
pub fn fail(role: &str, error: impl std::fmt::Display) -> ExitCode {
    tracing::error!("{role}: {error}");
    ExitCode::FAILURE
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_lines_round_trip() {
        for s in [
            Status::Ready,
            Status::Connected(45),
            Status::Progress(300),
            Status::Done,
            Status::Host("lab-2".into()),
            Status::HostLost(17),
        ] {
            let line = s.line();
            assert_eq!(Status::parse(&line), Some(s));
        }
        assert_eq!(Status::parse("progress x"), None);
    }
}
