//! The wire contract: every message that crosses a process boundary and every service name,
//! defined once so that all processes compile against the same layout.
//!
//! Payloads are plain `#[repr(C)]` data (no pointers, no heap), which is what lets iceoryx2
//! hand them over in shared memory without copying or serialising.

use iceoryx2::prelude::ZeroCopySend;

/// Largest number of cells; the posterior is a fixed-size array of this length.
pub const MAX_CELLS: usize = 32;

/// `tick` of the hello message a robot sends once its ports are up, before any observation.
pub const HELLO_TICK: u32 = 0;

/// Shard → robot `i`: robot `i`'s own collision bit for one tick, and nothing else.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[repr(C)]
pub struct Observation {
    /// Tick number, starting at 1.
    pub tick: u32,
    /// 1 iff the robot's disc overlapped another robot's during this tick.
    pub collided: u8,
    pub _reserved: [u8; 3],
    /// `CLOCK_MONOTONIC` nanoseconds when the world published this tick.
    pub published_ns: u64,
}

/// Robot → its shard (→ monitor): the robot's estimate after processing one tick.
#[derive(Debug, Clone, Copy, ZeroCopySend)]
#[repr(C)]
pub struct EstimateMsg {
    /// Tick the estimate is for; [`HELLO_TICK`] for the hello.
    pub tick: u32,
    pub robot: u32,
    /// OS process id of the robot process that computed it.
    pub pid: u32,
    /// PMAP estimate `q*(k) = argmax delta_k` (0-based cell).
    pub estimate: u16,
    /// Number of valid entries in `posterior`.
    pub cells: u16,
    /// Ticks the robot never received just before this one (it predicted through them).
    pub gap: u32,
    /// Tick the estimate is about: `tick` itself, or `tick - L` for a `fixed-lag:L`
    /// estimator; 0 while a lagged estimator warms up (no estimate yet).
    pub about: u32,
    /// Entropy of the posterior in nats.
    pub entropy: f64,
    /// The observation's `published_ns`, echoed so the monitor can measure latency.
    pub observation_published_ns: u64,
    /// Posterior `delta_k`, first `cells` entries valid.
    pub posterior: [f32; MAX_CELLS],
}

impl EstimateMsg {
    /// Stand-in a shard sends for a robot that died: process id 0 marks an estimate (or a
    /// hello) that will never come; the monitor counts it as lost.
    pub fn missing(robot: u32, tick: u32) -> Self {
        Self {
            tick,
            ..Self::hello(robot, 0)
        }
    }

    /// Whether this is a shard's stand-in for a dead robot's estimate.
    pub fn is_missing(&self) -> bool {
        self.pid == 0
    }

    pub fn hello(robot: u32, pid: u32) -> Self {
        Self {
            tick: HELLO_TICK,
            robot,
            pid,
            estimate: 0,
            cells: 0,
            gap: 0,
            about: 0,
            entropy: 0.0,
            observation_published_ns: 0,
            posterior: [0.0; MAX_CELLS],
        }
    }
}

/// Header of the world → shard sample of one tick: the bits of the shard's robots,
/// `first_robot..first_robot + len`, one byte each (0 or 1).
#[derive(Debug, Clone, Copy, Default, ZeroCopySend)]
#[repr(C)]
pub struct ShardBitsHeader {
    pub tick: u32,
    pub first_robot: u32,
    pub published_ns: u64,
}

/// Header of the shard → monitor batch of one tick: one [`EstimateMsg`] per robot of the
/// shard ([`HELLO_TICK`]: the hellos, once every robot of the shard is connected).
#[derive(Debug, Clone, Copy, Default, ZeroCopySend)]
#[repr(C)]
pub struct EstimateBatchHeader {
    pub tick: u32,
    pub shard: u32,
    /// Observations of this tick that reached a robot of the shard.
    pub delivered: u32,
    pub _reserved: u32,
}

/// Header of the world → monitor truth sample for one tick; the payload is one
/// [`RobotTruth`] per robot.
#[derive(Debug, Clone, Copy, Default, ZeroCopySend)]
#[repr(C)]
pub struct TruthHeader {
    pub tick: u32,
    pub _reserved: u32,
    pub published_ns: u64,
}

/// One robot's truth for one tick: its cell and its bit.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[repr(C)]
pub struct RobotTruth {
    pub cell: u16,
    pub collided: u8,
    pub _reserved: u8,
}

/// Monitor → world: how far the swarm has got, which paces the world.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[repr(C)]
pub struct Progress {
    /// Every live robot's estimate up to and including this tick has reached the monitor;
    /// 0 once every robot has said hello ("go").
    pub completed_tick: u32,
    /// Robots that have said hello.
    pub connected: u32,
}

/// Service names. Every one starts with `swarm/<run>/`, so runs never see each other.
pub mod services {
    /// World → shard `k`: the bits of its robots for one tick.
    pub fn shard_bits(run: &str, shard: u32) -> String {
        format!("swarm/{run}/shard/{shard}/bits")
    }
    /// Event that wakes shard `k`: raised by the world and by the shard's robots.
    pub fn shard_wake(run: &str, shard: u32) -> String {
        format!("swarm/{run}/shard/{shard}/wake")
    }
    /// Shard `k` → monitor: one batch of estimates per tick.
    pub fn shard_estimates(run: &str, shard: u32) -> String {
        format!("swarm/{run}/shard/{shard}/estimates")
    }
    /// World → robot `i`: [`super::Observation`].
    pub fn collision(run: &str, robot: u32) -> String {
        format!("swarm/{run}/robot/{robot}/collision")
    }
    /// Event the world raises when robot `i` has new observations.
    pub fn robot_wake(run: &str, robot: u32) -> String {
        format!("swarm/{run}/robot/{robot}/wake")
    }
    /// Robot `i` → monitor: [`super::EstimateMsg`].
    pub fn estimate(run: &str, robot: u32) -> String {
        format!("swarm/{run}/robot/{robot}/estimate")
    }
    /// Event shards and the world raise when the monitor has new input.
    pub fn monitor_wake(run: &str) -> String {
        format!("swarm/{run}/monitor/wake")
    }
    /// World → monitor: the truth of each tick.
    pub fn truth(run: &str) -> String {
        format!("swarm/{run}/truth")
    }
    /// Monitor → world: [`super::Progress`].
    pub fn progress(run: &str) -> String {
        format!("swarm/{run}/progress")
    }
    /// Event the monitor raises when progress moved.
    pub fn world_wake(run: &str) -> String {
        format!("swarm/{run}/world/wake")
    }
}
