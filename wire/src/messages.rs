//! The payloads of a run's iceoryx2 services.
//!
//! Plain `#[repr(C)]` data (no pointers, no heap): iceoryx2 hands them over in shared memory
//! without copying or serialising. Each has a stable iceoryx2 type name,
//! `swarm::v<PROTOCOL_VERSION>::<Name>`; a client in another language declares a struct of
//! the same layout and that name.

use iceoryx2::prelude::ZeroCopySend;

/// Largest number of cells; the posterior is a fixed-size array of this length.
pub const MAX_CELLS: usize = swarm_config::MAX_CELLS;

/// A posterior as the wire carries it: `f32`, the first `p.len()` (at most [`MAX_CELLS`])
/// entries valid, the rest zero.
pub use swarm_config::fixed_size_posterior as wire_posterior;

/// `tick` of the hello message a robot sends once its ports are up, before any observation.
pub const HELLO_TICK: u32 = 0;

/// How many reasons a shard has to reject a robot's message
/// ([`crate::checks::Rejection::ALL`]).
pub const REJECTION_REASONS: usize = 10;

/// Shard → robot `i`: robot `i`'s own collision bit for one tick, and nothing else. A
/// sample carries a slice of them: every tick that arrived since the robot's last batch.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[type_name("swarm::v4::Observation")]
#[repr(C)]
pub struct Observation {
    /// Tick number, starting at 1.
    pub tick: u32,
    /// 1 iff the robot's sensor read a contact during this tick.
    pub collided: u8,
    /// Zero.
    pub _reserved: [u8; 3],
    /// `CLOCK_MONOTONIC` nanoseconds when the world published this tick.
    pub published_ns: u64,
}

/// Robot → its shard (→ monitor): the robot's estimate after processing one tick.
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend)]
#[type_name("swarm::v4::Estimate")]
#[repr(C)]
pub struct EstimateMsg {
    /// Tick the estimate is for; [`HELLO_TICK`] for the hello.
    pub tick: u32,
    /// The robot's index in the swarm.
    pub robot: u32,
    /// OS process id of the robot process that computed it (never 0).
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
    /// [`StandIn::None`] for an estimate a robot computed; otherwise why its shard sent
    /// this in the robot's place ([`StandIn`] as `u16`).
    pub stand_in: u16,
    /// What the robot asks the world to do with it (`swarm_config::Action::code`): 0 no
    /// action (the default), 1 move, 2 stay (walk worlds: stop), 3 drive at `heading`.
    /// Read only in runs whose robots act; the move it applies to is the one after tick
    /// `tick + d` (the actuation delay).
    pub action: u16,
    /// With action 3, the heading in radians (anticlockwise from +x); otherwise zero.
    pub heading: f32,
    /// Entropy of the posterior in nats.
    pub entropy: f64,
    /// The observation's `published_ns`, echoed (0 for an observation a wake-up carried).
    /// The shard puts the tick's own in every estimate it passes on, for the monitor's
    /// latency.
    pub observation_published_ns: u64,
    /// Posterior `delta_k`, first `cells` entries valid.
    pub posterior: [f32; MAX_CELLS],
}

/// Why a shard sent an estimate in a robot's place.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u16)]
pub enum StandIn {
    /// Not a stand-in: the robot computed it.
    None = 0,
    /// The robot's process is gone (or never said hello): the monitor counts it as lost.
    Lost = 1,
    /// The robot's process is alive but did not answer the tick within its deadline
    /// (stopped, starved or stuck): the monitor counts it as late.
    Late = 2,
    /// The robot answered, but the shard rejected the answer (see [`crate::checks`]): the
    /// tick is not scored for it.
    Rejected = 3,
}

impl EstimateMsg {
    /// Stand-in a shard sends for a robot that died: process id 0 marks an estimate (or a
    /// hello) that will never come; the monitor counts it as lost.
    pub fn missing(robot: u32, tick: u32) -> Self {
        Self {
            tick,
            stand_in: StandIn::Lost as u16,
            ..Self::hello(robot, 0)
        }
    }

    /// Stand-in a shard sends for a robot that is alive but missed the deadline of `tick`;
    /// the monitor counts it as late.
    pub fn late(robot: u32, tick: u32) -> Self {
        Self {
            stand_in: StandIn::Late as u16,
            ..Self::missing(robot, tick)
        }
    }

    /// The action it carries; `None` for an unknown code or a heading that is no number.
    pub fn action(&self) -> Option<swarm_config::Action> {
        swarm_config::Action::from_wire(self.action, self.heading)
    }

    /// Whether this is a shard's stand-in rather than the robot's own estimate.
    pub fn is_missing(&self) -> bool {
        self.pid == 0 || self.stand_in != StandIn::None as u16
    }

    /// Whether this is a stand-in for a robot that was late (alive, not answering).
    pub fn is_late(&self) -> bool {
        self.stand_in == StandIn::Late as u16
    }

    /// Whether this is a stand-in for an answer the shard rejected.
    pub fn is_rejected(&self) -> bool {
        self.stand_in == StandIn::Rejected as u16
    }

    /// The hello a robot sends once its ports are up: tick [`HELLO_TICK`], its index and
    /// its process id, everything else zero.
    pub fn hello(robot: u32, pid: u32) -> Self {
        Self {
            tick: HELLO_TICK,
            robot,
            pid,
            estimate: 0,
            cells: 0,
            gap: 0,
            about: 0,
            stand_in: StandIn::None as u16,
            action: 0,
            heading: 0.0,
            entropy: 0.0,
            observation_published_ns: 0,
            posterior: [0.0; MAX_CELLS],
        }
    }
}

/// Header of the world → shard sample of one tick: the bits of the shard's robots,
/// `first_robot..first_robot + len`, one byte each (0 or 1).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[type_name("swarm::v4::ShardBitsHeader")]
#[repr(C)]
pub struct ShardBitsHeader {
    /// Tick number, starting at 1.
    pub tick: u32,
    /// Index of the shard's first robot.
    pub first_robot: u32,
    /// `CLOCK_MONOTONIC` nanoseconds when the world published this tick.
    pub published_ns: u64,
}

/// Header of the shard → monitor batch of one tick: one [`EstimateMsg`] per robot of the
/// shard ([`HELLO_TICK`]: the hellos, once every robot of the shard is connected).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[type_name("swarm::v4::EstimateBatchHeader")]
#[repr(C)]
pub struct EstimateBatchHeader {
    /// Tick of every estimate of the batch.
    pub tick: u32,
    /// The shard's index.
    pub shard: u32,
    /// Observations of this tick that reached a robot of the shard.
    pub delivered: u32,
    /// Messages of the shard's robots rejected since its previous batch that answered no
    /// tick (a duplicate, a tick never sent, another robot's index, a flood), so that no
    /// stand-in in a batch carries them: how many for each reason, at the reason's code
    /// ([`crate::checks::Rejection::code`]). The run's gateway counts a robots' host's in
    /// the report; a local shard's reach the launcher directly.
    pub answered_nothing: [u32; REJECTION_REASONS],
}

impl EstimateBatchHeader {
    /// The header of shard `shard`'s batch of `tick`, of which `delivered` observations
    /// reached a robot.
    pub fn new(tick: u32, shard: u32, delivered: u32) -> Self {
        Self {
            tick,
            shard,
            delivered,
            answered_nothing: [0; REJECTION_REASONS],
        }
    }
}

/// Header of the world → monitor truth sample for one tick; the payload is one
/// [`RobotTruth`] per robot.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[type_name("swarm::v4::TruthHeader")]
#[repr(C)]
pub struct TruthHeader {
    /// Tick number, starting at 1.
    pub tick: u32,
    /// Zero.
    pub _reserved: u32,
    /// `CLOCK_MONOTONIC` nanoseconds when the world published this tick.
    pub published_ns: u64,
}

/// One robot's truth for one tick: its cell and its bit. Only the monitor receives it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[type_name("swarm::v4::RobotTruth")]
#[repr(C)]
pub struct RobotTruth {
    /// The cell holding the robot (0-based).
    pub cell: u16,
    /// The bit the robot was sent (1 = contact).
    pub collided: u8,
    /// Zero.
    pub _reserved: u8,
}

/// Monitor → world: how far the swarm has got, which paces the world, and the pace the
/// live view asks for (pause, single steps, tick rate). Pacing changes when ticks happen,
/// never what they hold.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[type_name("swarm::v4::Progress")]
#[repr(C)]
pub struct Progress {
    /// Every live robot's estimate up to and including this tick has reached the monitor;
    /// 0 once every robot has said hello ("go").
    pub completed_tick: u32,
    /// Robots that have said hello.
    pub connected: u32,
    /// 1: the world publishes no tick but the single steps asked for; 0: it runs.
    pub paused: u8,
    /// Zero.
    pub _reserved: [u8; 3],
    /// Single steps asked for since the run began: a paused world lets out one tick per
    /// step it has not taken yet (a count, so that no step is lost between two looks).
    pub steps: u32,
    /// Ticks per second asked for, in thousandths; 0: the run's own `--tick-rate` (or as
    /// fast as the robots go, without one).
    pub tick_rate_millihertz: u32,
}

/// Header of the world → monitor positions sample (walk worlds); the payload is one
/// [`RobotPosition`] per robot. Only the monitor (and the view) receives it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, ZeroCopySend)]
#[type_name("swarm::v4::PositionsHeader")]
#[repr(C)]
pub struct PositionsHeader {
    /// The tick at the end of whose interval the positions were taken.
    pub tick: u32,
    /// Zero.
    pub _reserved: u32,
}

/// One robot's position, metres.
#[derive(Debug, Clone, Copy, Default, PartialEq, ZeroCopySend)]
#[type_name("swarm::v4::RobotPosition")]
#[repr(C)]
pub struct RobotPosition {
    /// x, m.
    pub x: f32,
    /// y, m.
    pub y: f32,
}

/// Monitor → observers: how the run stands at one finished tick. Published at most ten
/// times a second, and for the last tick.
#[derive(Debug, Clone, Copy, Default, PartialEq, ZeroCopySend)]
#[type_name("swarm::v4::LiveFrame")]
#[repr(C)]
pub struct LiveFrame {
    /// The tick.
    pub tick: u32,
    /// Ticks of the run.
    pub ticks: u32,
    /// Estimates of this tick scored against the truth.
    pub scored: u32,
    /// Of them, equal to the true cell.
    pub exact: u32,
    /// Of them, at most one cell off (wrapped on a ring).
    pub within_one: u32,
    /// Robots at their target this tick (0 without control).
    pub at_target: u32,
    /// `(tick, robot)` pairs lost up to this tick.
    pub lost: u64,
    /// Late pairs up to this tick.
    pub late: u64,
    /// Rejected pairs up to this tick.
    pub rejected: u64,
    /// Mean posterior entropy of this tick's estimates, nats.
    pub mean_entropy: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use iceoryx2::prelude::ZeroCopySend;

    #[test]
    fn every_message_has_a_versioned_type_name_and_a_fixed_size() {
        // SAFETY: `type_name` only returns the derive's literal.
        let names = unsafe {
            [
                Observation::type_name(),
                EstimateMsg::type_name(),
                ShardBitsHeader::type_name(),
                EstimateBatchHeader::type_name(),
                TruthHeader::type_name(),
                RobotTruth::type_name(),
                Progress::type_name(),
                PositionsHeader::type_name(),
                RobotPosition::type_name(),
                LiveFrame::type_name(),
            ]
        };
        let prefix = format!("swarm::v{}::", crate::PROTOCOL_VERSION);
        for name in names {
            assert!(name.starts_with(&prefix), "{name} lacks {prefix}");
        }
        assert_eq!(std::mem::size_of::<Observation>(), 16);
        assert_eq!(std::mem::size_of::<EstimateMsg>(), 48 + 4 * MAX_CELLS);
        assert_eq!(std::mem::size_of::<ShardBitsHeader>(), 16);
        assert_eq!(std::mem::size_of::<EstimateBatchHeader>(), 52);
        assert_eq!(std::mem::size_of::<TruthHeader>(), 16);
        assert_eq!(std::mem::size_of::<RobotTruth>(), 4);
        assert_eq!(std::mem::size_of::<Progress>(), 20);
    }

    #[test]
    fn every_layout_covers_its_message_without_gaps_or_overlaps() {
        for m in layouts() {
            let mut at = 0;
            for f in &m.fields {
                assert_eq!(
                    f.offset, at,
                    "{}.{} is not where the last field ended",
                    m.name, f.name
                );
                at += f.size;
            }
            assert_eq!(at, m.size, "{}: the fields do not fill the message", m.name);
        }
    }
}

/// One field of a message as the robot protocol document lists it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FieldLayout {
    /// Field name.
    pub name: &'static str,
    /// Rust type (`u32`, `[f32; 32]`).
    pub ty: &'static str,
    /// Byte offset in the `#[repr(C)]` struct.
    pub offset: usize,
    /// Size in bytes.
    pub size: usize,
    /// What it means.
    pub meaning: &'static str,
}

/// A message as the robot protocol document lists it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MessageLayout {
    /// Rust type name.
    pub name: &'static str,
    /// iceoryx2 type name.
    pub type_name: &'static str,
    /// Size in bytes.
    pub size: usize,
    /// Alignment in bytes.
    pub align: usize,
    /// Every field, in order.
    pub fields: Vec<FieldLayout>,
}

macro_rules! layout {
    ($t:ty, [$(($field:ident, $ty:literal, $fty:ty, $meaning:literal)),* $(,)?]) => {
        MessageLayout {
            name: stringify!($t),
            // SAFETY: `type_name` only returns the derive's literal.
            type_name: unsafe { <$t as ZeroCopySend>::type_name() },
            size: std::mem::size_of::<$t>(),
            align: std::mem::align_of::<$t>(),
            fields: vec![$(FieldLayout {
                name: stringify!($field),
                ty: $ty,
                offset: std::mem::offset_of!($t, $field),
                size: std::mem::size_of::<$fty>(),
                meaning: $meaning,
            }),*],
        }
    };
}

/// The layout of every message of a run, from the types themselves: the source of the
/// tables in `docs/robot-protocol.md` (a test checks the document against it).
pub fn layouts() -> Vec<MessageLayout> {
    vec![
        layout!(
            Observation,
            [
                (tick, "u32", u32, "tick number, from 1"),
                (
                    collided,
                    "u8",
                    u8,
                    "1 if the robot's sensor read a contact during the tick, else 0"
                ),
                (_reserved, "[u8; 3]", [u8; 3], "zero"),
                (
                    published_ns,
                    "u64",
                    u64,
                    "CLOCK_MONOTONIC ns when the world published the tick; echo it"
                ),
            ]
        ),
        layout!(
            EstimateMsg,
            [
                (tick, "u32", u32, "the tick answered; 0 for the hello"),
                (robot, "u32", u32, "the robot's index"),
                (pid, "u32", u32, "the robot's process id (never 0)"),
                (
                    estimate,
                    "u16",
                    u16,
                    "the cell the robot believes it is in, 0..M-1"
                ),
                (cells, "u16", u16, "M: valid entries of posterior"),
                (
                    gap,
                    "u32",
                    u32,
                    "ticks just before this one that never arrived (predicted through)"
                ),
                (
                    about,
                    "u32",
                    u32,
                    "the tick the estimate is about: tick, or tick - L for a lag L; 0 while warming up"
                ),
                (
                    stand_in,
                    "u16",
                    u16,
                    "0 from a robot; 1 lost, 2 late, 3 rejected (estimate: why): set by a shard standing in"
                ),
                (
                    action,
                    "u16",
                    u16,
                    "0 none (the default), 1 move, 2 stay (walk: stop), 3 drive at heading; read when robots act"
                ),
                (
                    heading,
                    "f32",
                    f32,
                    "with action 3, the heading in radians anticlockwise from +x; else 0"
                ),
                (entropy, "f64", f64, "entropy of the posterior, nats"),
                (
                    observation_published_ns,
                    "u64",
                    u64,
                    "the observation's published_ns"
                ),
                (
                    posterior,
                    "[f32; 32]",
                    [f32; MAX_CELLS],
                    "the posterior, first M entries valid, summing to 1; the rest 0"
                ),
            ]
        ),
        layout!(
            ShardBitsHeader,
            [
                (tick, "u32", u32, "tick number"),
                (first_robot, "u32", u32, "index of the shard's first robot"),
                (
                    published_ns,
                    "u64",
                    u64,
                    "CLOCK_MONOTONIC ns when the world published the tick"
                ),
            ]
        ),
        layout!(
            EstimateBatchHeader,
            [
                (
                    tick,
                    "u32",
                    u32,
                    "tick of every estimate of the batch (0: the hellos)"
                ),
                (shard, "u32", u32, "the shard"),
                (
                    delivered,
                    "u32",
                    u32,
                    "observations of the tick that reached a robot"
                ),
                (
                    answered_nothing,
                    "[u32; 10]",
                    [u32; REJECTION_REASONS],
                    "messages rejected since the previous batch that answered no tick, per reason code"
                ),
            ]
        ),
        layout!(
            TruthHeader,
            [
                (tick, "u32", u32, "tick number"),
                (_reserved, "u32", u32, "zero"),
                (
                    published_ns,
                    "u64",
                    u64,
                    "CLOCK_MONOTONIC ns when the world published the tick"
                ),
            ]
        ),
        layout!(
            RobotTruth,
            [
                (cell, "u16", u16, "the robot's true cell"),
                (collided, "u8", u8, "the bit it was sent"),
                (_reserved, "u8", u8, "zero"),
            ]
        ),
        layout!(
            Progress,
            [
                (
                    completed_tick,
                    "u32",
                    u32,
                    "every estimate up to this tick has reached the monitor"
                ),
                (connected, "u32", u32, "robots that said hello"),
                (
                    paused,
                    "u8",
                    u8,
                    "1: no tick goes out but the single steps asked for"
                ),
                (_reserved, "[u8; 3]", [u8; 3], "zero"),
                (
                    steps,
                    "u32",
                    u32,
                    "single steps asked for since the run began"
                ),
                (
                    tick_rate_millihertz,
                    "u32",
                    u32,
                    "ticks per second asked for, in thousandths (0: the run's own)"
                ),
            ]
        ),
        layout!(
            PositionsHeader,
            [
                (
                    tick,
                    "u32",
                    u32,
                    "the tick at the end of whose interval they were taken"
                ),
                (_reserved, "u32", u32, "zero"),
            ]
        ),
        layout!(
            RobotPosition,
            [(x, "f32", f32, "x, m"), (y, "f32", f32, "y, m"),]
        ),
        layout!(
            LiveFrame,
            [
                (tick, "u32", u32, "the finished tick"),
                (ticks, "u32", u32, "ticks of the run"),
                (scored, "u32", u32, "estimates of this tick scored"),
                (exact, "u32", u32, "of them, equal to the true cell"),
                (
                    within_one,
                    "u32",
                    u32,
                    "of them, at most one cell off (wrapped on a ring)"
                ),
                (
                    at_target,
                    "u32",
                    u32,
                    "robots at their target (0 without control)"
                ),
                (lost, "u64", u64, "(tick, robot) pairs lost up to this tick"),
                (late, "u64", u64, "late pairs up to this tick"),
                (rejected, "u64", u64, "rejected pairs up to this tick"),
                (
                    mean_entropy,
                    "f64",
                    f64,
                    "mean posterior entropy of this tick's estimates, nats"
                ),
            ]
        ),
    ]
}

impl MessageLayout {
    /// The message as a markdown table, as `docs/robot-protocol.md` has it.
    pub fn markdown(&self) -> String {
        let mut out = format!(
            "`{}`: {} bytes, aligned to {}\n\n| field | type | offset | meaning |\n| --- | --- | --- | --- |\n",
            self.type_name, self.size, self.align
        );
        for f in &self.fields {
            out += &format!(
                "| `{}` | `{}` | {} | {} |\n",
                f.name, f.ty, f.offset, f.meaning
            );
        }
        out
    }
}
