//! The wire contract: every message that crosses a process boundary and every service name,
//! defined once so that all processes compile against the same layout.
//!
//! Payloads are plain `#[repr(C)]` data (no pointers, no heap), which is what lets iceoryx2
//! hand them over in shared memory without copying or serialising.

use iceoryx2::prelude::ZeroCopySend;

/// Largest number of cells; the posterior is a fixed-size array of this length.
pub const MAX_CELLS: usize = 32;

/// A posterior as the wire carries it: `f32`, the first `p.len()` (at most [`MAX_CELLS`])
/// entries valid, the rest zero.
pub fn wire_posterior(p: &[f64]) -> [f32; MAX_CELLS] {
    let mut out = [0.0f32; MAX_CELLS];
    for (slot, v) in out.iter_mut().zip(p) {
        *slot = *v as f32;
    }
    out
}

/// `tick` of the hello message a robot sends once its ports are up, before any observation.
pub const HELLO_TICK: u32 = 0;

/// Shard → robot `i`: robot `i`'s own collision bit for one tick, and nothing else. A
/// sample carries a slice of them: every tick that arrived since the robot's last batch.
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

impl EstimateBatchHeader {
    pub fn new(tick: u32, shard: u32, delivered: u32) -> Self {
        Self {
            tick,
            shard,
            delivered,
            _reserved: 0,
        }
    }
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
    /// Shard → robot `i`: slices of [`super::Observation`], one per batch of ticks.
    pub fn collision(run: &str, robot: u32) -> String {
        format!("swarm/{run}/robot/{robot}/collision")
    }
    /// Event the world raises when robot `i` has new observations.
    pub fn robot_wake(run: &str, robot: u32) -> String {
        format!("swarm/{run}/robot/{robot}/wake")
    }
    /// Robot `i` → its shard: slices of [`super::EstimateMsg`], one per batch of ticks.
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

/// The byte form of the two messages that cross hosts (through the zenoh gateway): a
/// shard's bits of one tick, and a shard's batch of estimates. Little-endian, field by
/// field, so the hosts need not share a compiler's struct layout.
pub mod bytes {
    use super::{EstimateBatchHeader, EstimateMsg, MAX_CELLS, ShardBitsHeader};

    /// Bytes of one encoded [`EstimateMsg`].
    pub const ESTIMATE_LEN: usize = 4 * 3 + 2 * 2 + 4 * 2 + 8 * 2 + 4 * MAX_CELLS;
    const BITS_HEADER_LEN: usize = 16;
    const BATCH_HEADER_LEN: usize = 16;

    /// Why bytes from the network could not be read.
    #[derive(Debug, Clone, PartialEq, Eq)]
    pub struct DecodeError(pub String);

    impl std::error::Error for DecodeError {}

    impl std::fmt::Display for DecodeError {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str(&self.0)
        }
    }

    struct Reader<'a> {
        bytes: &'a [u8],
        at: usize,
    }

    impl Reader<'_> {
        fn take<const N: usize>(&mut self) -> [u8; N] {
            let mut out = [0u8; N];
            out.copy_from_slice(&self.bytes[self.at..self.at + N]);
            self.at += N;
            out
        }
        fn u16(&mut self) -> u16 {
            u16::from_le_bytes(self.take())
        }
        fn u32(&mut self) -> u32 {
            u32::from_le_bytes(self.take())
        }
        fn u64(&mut self) -> u64 {
            u64::from_le_bytes(self.take())
        }
        fn f64(&mut self) -> f64 {
            f64::from_le_bytes(self.take())
        }
        fn f32(&mut self) -> f32 {
            f32::from_le_bytes(self.take())
        }
    }

    /// `header` and the shard's bits (one byte per robot).
    pub fn encode_bits(header: &ShardBitsHeader, bits: &[u8], out: &mut Vec<u8>) {
        out.clear();
        out.extend_from_slice(&header.tick.to_le_bytes());
        out.extend_from_slice(&header.first_robot.to_le_bytes());
        out.extend_from_slice(&header.published_ns.to_le_bytes());
        out.extend_from_slice(bits);
    }

    pub fn decode_bits(bytes: &[u8]) -> Result<(ShardBitsHeader, &[u8]), DecodeError> {
        if bytes.len() < BITS_HEADER_LEN {
            return Err(DecodeError(format!(
                "bits message of {} bytes, shorter than its header",
                bytes.len()
            )));
        }
        let mut r = Reader { bytes, at: 0 };
        let header = ShardBitsHeader {
            tick: r.u32(),
            first_robot: r.u32(),
            published_ns: r.u64(),
        };
        Ok((header, &bytes[BITS_HEADER_LEN..]))
    }

    /// `header` and its estimates.
    pub fn encode_batch(header: &EstimateBatchHeader, batch: &[EstimateMsg], out: &mut Vec<u8>) {
        out.clear();
        out.reserve(BATCH_HEADER_LEN + batch.len() * ESTIMATE_LEN);
        for v in [
            header.tick,
            header.shard,
            header.delivered,
            header._reserved,
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for m in batch {
            for v in [m.tick, m.robot, m.pid] {
                out.extend_from_slice(&v.to_le_bytes());
            }
            out.extend_from_slice(&m.estimate.to_le_bytes());
            out.extend_from_slice(&m.cells.to_le_bytes());
            out.extend_from_slice(&m.gap.to_le_bytes());
            out.extend_from_slice(&m.about.to_le_bytes());
            out.extend_from_slice(&m.entropy.to_le_bytes());
            out.extend_from_slice(&m.observation_published_ns.to_le_bytes());
            for p in &m.posterior {
                out.extend_from_slice(&p.to_le_bytes());
            }
        }
    }

    pub fn decode_batch(
        bytes: &[u8],
        batch: &mut Vec<EstimateMsg>,
    ) -> Result<EstimateBatchHeader, DecodeError> {
        let body = bytes.len().checked_sub(BATCH_HEADER_LEN);
        if body.is_none_or(|b| b % ESTIMATE_LEN != 0) {
            return Err(DecodeError(format!(
                "estimate batch of {} bytes is not a header plus whole estimates",
                bytes.len()
            )));
        }
        let mut r = Reader { bytes, at: 0 };
        let header = EstimateBatchHeader {
            tick: r.u32(),
            shard: r.u32(),
            delivered: r.u32(),
            _reserved: r.u32(),
        };
        batch.clear();
        while r.at < bytes.len() {
            let mut m = EstimateMsg::hello(0, 0);
            m.tick = r.u32();
            m.robot = r.u32();
            m.pid = r.u32();
            m.estimate = r.u16();
            m.cells = r.u16();
            m.gap = r.u32();
            m.about = r.u32();
            m.entropy = r.f64();
            m.observation_published_ns = r.u64();
            for p in m.posterior.iter_mut() {
                *p = r.f32();
            }
            batch.push(m);
        }
        Ok(header)
    }

    #[cfg(test)]
    mod tests {
        use super::*;

        #[test]
        fn bits_and_batches_survive_the_round_trip() {
            let header = ShardBitsHeader {
                tick: 7,
                first_robot: 23,
                published_ns: 123_456_789_012,
            };
            let mut buf = Vec::new();
            encode_bits(&header, &[1, 0, 1], &mut buf);
            let (h, bits) = decode_bits(&buf).unwrap();
            assert_eq!(
                (h.tick, h.first_robot, h.published_ns),
                (7, 23, 123_456_789_012)
            );
            assert_eq!(bits, &[1, 0, 1]);

            let mut m = EstimateMsg::hello(24, 999);
            m.tick = 7;
            m.about = 2;
            m.estimate = 3;
            m.cells = 10;
            m.gap = 1;
            m.entropy = 1.25;
            m.observation_published_ns = 42;
            m.posterior[3] = 0.75;
            let bh = EstimateBatchHeader::new(7, 1, 22);
            encode_batch(&bh, &[m, EstimateMsg::missing(25, 7)], &mut buf);
            let mut batch = Vec::new();
            let got = decode_batch(&buf, &mut batch).unwrap();
            assert_eq!((got.tick, got.shard, got.delivered), (7, 1, 22));
            assert_eq!(batch.len(), 2);
            let back = batch[0];
            assert_eq!(
                (
                    back.tick,
                    back.robot,
                    back.pid,
                    back.about,
                    back.estimate,
                    back.cells
                ),
                (7, 24, 999, 2, 3, 10)
            );
            assert_eq!(
                (back.gap, back.entropy, back.observation_published_ns),
                (1, 1.25, 42)
            );
            assert_eq!(back.posterior, m.posterior);
            assert!(batch[1].is_missing());
            assert!(decode_batch(&buf[..buf.len() - 1], &mut batch).is_err());
            assert!(decode_bits(&buf[..3]).is_err());
        }
    }
}
