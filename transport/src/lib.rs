//! The iceoryx2 transport of a swarm run: one typed set of ports per process kind (world,
//! robot, monitor), built from the contract of `swarm_wire`: its message types, service
//! names and settings.
//!
//! Everything that knows about iceoryx2 lives here; the process shells only call these
//! ports. The second transport, zenoh between hosts, is [`gateway`] (feature `zenoh`).
//!
//! Services are opened with `open_or_create` and identical settings on every side, so the
//! processes of a run may start in any order. All service limits are derived from the swarm
//! size and the pacing window, which is what guarantees that no buffer ever overflows.
#![warn(missing_docs)]

use iceoryx2::prelude::*;
pub use swarm_wire::Limits;

mod answer;
mod bell;
mod board;
mod channels;
pub mod cleanup;
mod door;
#[cfg(feature = "zenoh")]
pub mod gateway;
mod monitor;
pub mod namespace;
mod robot;
mod segment;
mod shard;
mod standin;
mod view;
mod world;

pub use monitor::MonitorPorts;
pub use namespace::Namespace;
pub use robot::RobotPorts;
pub use shard::{RobotKind, ShardPorts, ShardWake};
pub use standin::{HostBatches, HostBits, StandInBatches, StandInBits};
pub use view::{LiveOut, PositionsIn, PositionsOut};
pub use world::WorldPorts;

/// The pieces the ports above are made of, for harnesses that measure the transport piece
/// by piece (`swarm-bench`'s floors). A run needs none of them.
pub mod parts {
    pub use crate::board::{Board, BoardReader, BoardWriter};
    /// A robot's blackboard of its newest estimate.
    pub mod board {
        pub use crate::board::{create, open};
    }
    pub use crate::channels::{Channel, wait_for_events, with_settings};
}

/// The iceoryx2 service type of every port of a run.
pub type Ipc = ipc::Service;

/// What can go wrong in the transport, with what it was doing.
pub type Error = Box<dyn std::error::Error + Send + Sync>;
/// A transport result.
pub type Result<T> = std::result::Result<T, Error>;

/// A failure of the layer below (iceoryx2, the operating system) with what the transport was
/// doing: its message is `context: cause`, and the cause stays reachable as its `source`.
#[derive(Debug, thiserror::Error)]
#[error("{context}: {cause}")]
pub struct Failure {
    context: String,
    #[source]
    cause: Box<dyn std::error::Error + Send + Sync>,
}

/// An [`Error`] saying what the transport was doing (`context`) when `e` happened; `e` is
/// kept as the error's source.
pub fn err(
    context: impl std::fmt::Display,
    e: impl std::error::Error + Send + Sync + 'static,
) -> Error {
    Box::new(Failure {
        context: context.to_string(),
        cause: Box::new(e),
    })
}

/// iceoryx2 file-name prefix of a run: every shared-memory segment and file of the run
/// starts with it, which keeps concurrent runs apart and makes their leftovers findable.
pub fn run_prefix(run: &str) -> String {
    format!("swarm_{run}_")
}

/// Directory holding a run's iceoryx2 node and service files: on tmpfs, next to its
/// shared-memory segments. (iceoryx2's default, `/tmp/iceoryx2`, is on disk here, and
/// creating thousands of small files there dominated start-up.)
pub fn run_root(run: &str) -> String {
    format!("/dev/shm/{}root/", run_prefix(run))
}

/// Configuration of a run's iceoryx2 namespace: its own file prefix and root directory.
/// Dead-node clean-up on node creation and destruction is off: with thousands of robots it
/// scans every node each time, which makes start-up and shut-down grow super-linearly. The
/// launcher cleans once instead.
pub fn run_config(run: &str) -> Result<Config> {
    let mut config = Config::default();
    config.global.prefix =
        FileName::new(run_prefix(run).as_bytes()).map_err(|e| err("run id", e))?;
    config
        .global
        .set_root_path(&Path::new(run_root(run).as_bytes()).map_err(|e| err("run root", e))?);
    config.global.node.cleanup_dead_nodes_on_creation = false;
    config.global.node.cleanup_dead_nodes_on_destruction = false;
    config.global.service.cleanup_dead_nodes_on_open = false;
    // Room for connections to publishers that left with samples unread, per subscriber.
    // iceoryx2's default, 128, allocates and touches that many connection slots in every
    // subscriber; every channel of a run has one publisher at a time (a restarted shard or
    // gateway replaces it), and a subscriber holds at most 2 samples.
    config
        .defaults
        .publish_subscribe
        .subscriber_expired_connection_buffer = 4;
    Ok(config)
}

/// Silences iceoryx2's own log below warnings ("No config file was loaded" on every start).
pub fn quiet_iceoryx_log() {
    set_log_level(LogLevel::Warn);
}

/// A node named `name` in the run's namespace.
pub(crate) fn node(run: &str, name: &str) -> Result<Node<Ipc>> {
    Namespace::of_run(run).node(run, name)
}

/// Whether process `pid` exists and is not a zombie (state `Z` or `X` in
/// `/proc/<pid>/stat`, the field after the command name in parentheses): what tells a live
/// peer from a dead one whose iceoryx2 entries are still there.
pub fn process_alive(pid: u32) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat")).is_ok_and(|stat| {
        stat.rsplit_once(") ")
            .and_then(|(_, rest)| rest.chars().next())
            .is_some_and(|state| !matches!(state, 'Z' | 'X'))
    })
}

/// CPU time a live process has used so far, in seconds, to the nanosecond
/// (`/proc/<pid>/schedstat`; `/proc/<pid>/stat` counts in 10 ms clock ticks, coarser than a
/// robot's whole start-up).
pub fn cpu_s(pid: i32) -> Option<f64> {
    let stat = procfs::process::Process::new(pid).ok()?.schedstat().ok()?;
    Some(stat.sum_exec_runtime as f64 * 1e-9)
}

/// The iceoryx2 service name `name`, checked.
pub fn service_name(name: &str) -> Result<ServiceName> {
    ServiceName::new(name).map_err(|e| err(format!("service name {name}"), e))
}

pub use swarm_wire::settings::{MAX_ESTIMATES_PER_SAMPLE, MAX_OBSERVATIONS_PER_SAMPLE};

#[cfg(test)]
mod tests {
    use super::process_alive;

    #[test]
    fn a_process_is_alive_until_it_ends_and_its_zombie_is_not() {
        let mut child = std::process::Command::new("sleep")
            .arg("30")
            .spawn()
            .expect("sleep");
        let pid = child.id();
        assert!(process_alive(pid));
        child.kill().expect("kill");
        // Killed and not yet reaped, it is a zombie once the kernel has ended it.
        let zombie = (0..500).any(|_| {
            std::thread::sleep(std::time::Duration::from_millis(10));
            std::fs::read_to_string(format!("/proc/{pid}/stat"))
                .is_ok_and(|s| s.rsplit_once(") ").is_some_and(|(_, r)| r.starts_with('Z')))
        });
        assert!(zombie, "process {pid} never became a zombie");
        assert!(!process_alive(pid));
        child.wait().expect("reap");
        assert!(!process_alive(pid));
    }

    #[test]
    fn a_transport_error_says_what_it_was_doing_and_keeps_its_cause() {
        let cause = std::io::Error::new(std::io::ErrorKind::StorageFull, "no room in /dev/shm");
        let e = super::err("creating the board of robot 7", cause);
        assert_eq!(
            e.to_string(),
            "creating the board of robot 7: no room in /dev/shm"
        );
        let source = std::error::Error::source(&*e).expect("the cause");
        let io = source
            .downcast_ref::<std::io::Error>()
            .expect("the cause as it was");
        assert_eq!(io.kind(), std::io::ErrorKind::StorageFull);
    }
}
