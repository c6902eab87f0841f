//! The measuring harness of `swarm bench`, apart from the product: the rows it reports
//! ([`TransportResult`]) and the baselines the runtime is measured against, each the same
//! pipeline with less in it.
//!
//! - [`floor`]: iceoryx2 event wake-ups alone, then with the boards, the filter and the
//!   batches: what is left between a floor and the runtime is the runtime's own cost;
//! - [`futex`]: the same lockstep with nothing but futex wake-ups, the machine's limit;
//! - [`sockets`]: the runtime's pipeline over one Unix socket pair per robot, the peer a
//!   robotics middleware would use without shared memory.
//!
//! Nothing of a run uses this crate; `swarm bench` (in the launcher) runs these and
//! `swarm run` side by side and writes the table.

pub mod children;
pub mod floor;
pub mod futex;
pub mod sockets;

use serde::Serialize;

/// What one transport measured at one N and window.
#[derive(Debug, Clone, Default, Serialize)]
pub struct TransportResult {
    pub transport: String,
    pub robots: usize,
    pub window: u32,
    pub ticks: u32,
    pub startup_s: f64,
    /// CPU seconds every process of the run spent in its start-up.
    pub startup_cpu_s: Option<f64>,
    pub wall_s: f64,
    pub ticks_per_s: f64,
    pub robot_updates_per_s: f64,
    pub latency_us_p50: f64,
    pub latency_us_p99: f64,
    /// Estimates that never came; `None` for a row that failed before it could count.
    pub lost: Option<u64>,
    pub cpu_s_world: Option<f64>,
    pub cpu_s_monitor: Option<f64>,
    pub cpu_s_shards: Option<f64>,
    pub cpu_s_robots: Option<f64>,
    /// CPU microseconds per robot update, start-up left out: of the processes that fan the
    /// ticks out and collect the estimates (iceoryx2: world, monitor and shards; sockets:
    /// the one parent process), and of the robot processes.
    pub cpu_us_per_update_fanout: Option<f64>,
    pub cpu_us_per_update_robots: Option<f64>,
    pub pss_kib_per_robot: Option<f64>,
    pub pss_kib_total: Option<u64>,
    /// A lockstep row's rate in each of its rounds, in the order they ran; the row is its
    /// median round ((`swarm bench` runs them interleaved)). Empty for rows run once.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub rounds_updates_per_s: Vec<f64>,
    pub world_fds: Option<usize>,
    pub world_maps: Option<usize>,
    pub shard_fds_max: Option<usize>,
    pub shm_bytes: Option<u64>,
    pub error: Option<String>,
}
