//! What the monitor takes in: one robot's estimate or truth for one tick.

use swarm_config::{Action, MAX_CELLS, fixed_size_posterior};
use swarm_robot::Estimate;

/// One robot's report for one tick, as the monitor receives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EstimateRecord {
    /// The robot's index.
    pub robot: u32,
    /// Tick whose bit produced the estimate.
    pub tick: u32,
    /// Tick the estimate is about (`tick - L` for `fixed-lag:L`; 0: none yet).
    pub about: u32,
    /// Its estimated cell.
    pub cell: u16,
    /// Posterior entropy, nats.
    pub entropy: f64,
    /// The robot process's id (0 in-process).
    pub pid: u32,
    /// Ticks it predicted through without a bit.
    pub gap: u32,
    /// Observation publish to estimate receipt, in nanoseconds.
    pub latency_ns: u64,
    /// The robot's posterior `delta_k` (first `M` entries).
    pub posterior: [f32; MAX_CELLS],
    /// What it asked the world to do with it.
    pub action: Action,
}

/// One robot's truth for one tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TruthRecord {
    /// The robot's true cell.
    pub cell: u16,
    /// The bit it was sent.
    pub collided: bool,
}

impl EstimateRecord {
    /// Robot `robot`'s `estimate` with its `posterior`, computed in this process (no
    /// process id), `latency_ns` after the world published the tick.
    pub fn in_process(
        robot: usize,
        estimate: &Estimate,
        posterior: &[f64],
        latency_ns: u64,
    ) -> Self {
        Self {
            robot: robot as u32,
            tick: estimate.tick,
            about: estimate.about,
            cell: estimate.cell as u16,
            entropy: estimate.entropy,
            pid: 0,
            gap: estimate.gap,
            latency_ns,
            posterior: fixed_size_posterior(posterior),
            action: estimate.action,
        }
    }
}
