//! How long a process of a run may go without answering before the others stop waiting for
//! it. Nothing in a run waits for a live process without one of these deadlines.
//!
//! One number, the robot deadline `D` (`--deadline`, default [`DEFAULT_DEADLINE_S`] s),
//! sets all of them, each stretched by the machine's load factor
//! `max(1, load1 / cores)` (1-minute load average):
//!
//! * a **robot** must answer a tick within `D` of its shard delivering it; otherwise the
//!   shard stands in for it (counted `late`) until it answers a tick in time again;
//! * the **world**, a **shard** and the **monitor** must each answer within `3 D`
//!   ([`Deadlines::role`]): a shard may itself wait `D` for a robot, so `3 D` never
//!   mistakes a shard that waits for a robot for one that stalled. A stalled one ends the
//!   run (exit 1, a partial report naming it);
//! * a **robot** whose shard's process is gone exits within `D` of its last observation
//!   (it looks once per `D` of silence); one that has heard nothing at all for `10 D`
//!   ([`Deadlines::robot_silence`]) gives up even if its shard lives: by then the monitor
//!   has long named the stalled shard, and the margin covers processes that measured
//!   different loads.
//!
//! Time is counted by an [`ActiveClock`]: only while the watching process itself runs, so a
//! whole run suspended together (Ctrl-Z) and resumed misses no deadline, and a watcher that
//! a loaded machine seldom schedules stretches its deadlines by itself.

use std::time::{Duration, Instant};

/// Default robot deadline, seconds.
pub const DEFAULT_DEADLINE_S: f64 = 5.0;

/// Smallest robot deadline a run accepts, seconds: five [`MAX_STEP`]s, so that a
/// suspension (one step) never adds up to a deadline.
pub const MIN_DEADLINE_S: f64 = 0.5;

/// Largest robot deadline a run accepts, seconds.
pub const MAX_DEADLINE_S: f64 = 3600.0;

/// The deadlines of a run's roles, from the robot deadline and the load factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deadlines {
    robot: Duration,
}

impl Deadlines {
    /// Deadlines for robot deadline `base` on a machine whose load factor is `load_factor`
    /// (clamped to at least 1).
    pub fn new(base: Duration, load_factor: f64) -> Self {
        let factor = if load_factor.is_finite() {
            load_factor.max(1.0)
        } else {
            1.0
        };
        Self {
            robot: base.mul_f64(factor),
        }
    }

    /// How long a robot may take to answer a tick: `D`.
    pub fn robot(&self) -> Duration {
        self.robot
    }

    /// How long the world, a shard or the monitor may go without answering: `3 D`.
    pub fn role(&self) -> Duration {
        self.robot * 3
    }

    /// How long a robot waits for a live but silent shard before it gives up: `10 D`.
    pub fn robot_silence(&self) -> Duration {
        self.robot * 10
    }
}

/// The load factor `max(1, load1 / cores)` from `/proc/loadavg`'s text
/// (`"0.52 0.58 0.59 3/912 12345"`, the first field the 1-minute load average) and the
/// number of cores; 1 if the text cannot be read. The count of tasks runnable at this very
/// moment is not used: a swarm wakes all its robots at once every tick, so it jumps.
pub fn load_factor(loadavg: &str, cores: usize) -> f64 {
    let load1: f64 = loadavg
        .split_whitespace()
        .next()
        .and_then(|f| f.parse().ok())
        .unwrap_or(0.0);
    (load1 / cores.max(1) as f64).max(1.0)
}

/// Longest step an [`ActiveClock`] counts between two looks.
pub const MAX_STEP: Duration = Duration::from_millis(100);

/// A clock that advances only while its owner looks at it: each reading adds the time since
/// the last one, but at most [`MAX_STEP`]. A process that polls at least every
/// `MAX_STEP` sees real time; one that was stopped or not scheduled sees only what it was
/// there for.
#[derive(Debug, Clone, Copy)]
pub struct ActiveClock {
    total: Duration,
    last: Instant,
}

impl ActiveClock {
    /// A clock at zero, started now.
    pub fn new() -> Self {
        Self::starting_at(Instant::now())
    }

    /// A clock at zero whose first reading counts from `at`.
    pub fn starting_at(at: Instant) -> Self {
        Self {
            total: Duration::ZERO,
            last: at,
        }
    }

    /// The active time up to `now`.
    pub fn read_at(&mut self, now: Instant) -> Duration {
        self.total += now.saturating_duration_since(self.last).min(MAX_STEP);
        self.last = now.max(self.last);
        self.total
    }

    /// The active time up to now.
    pub fn read(&mut self) -> Duration {
        self.read_at(Instant::now())
    }
}

impl Default for ActiveClock {
    fn default() -> Self {
        Self::new()
    }
}

/// The machine's load factor now (see [`swarm_wire::deadline::load_factor`]).
///
/// The core count is looked up once per process: `available_parallelism` reads cgroup
/// files and `/proc/self/mountinfo`, which five thousand robots doing it every second
/// turned into a measurable share of the machine.
pub fn machine_load_factor() -> f64 {
    static CORES: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    let cores = *CORES.get_or_init(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    std::fs::read_to_string("/proc/loadavg").map_or(1.0, |text| load_factor(&text, cores))
}

/// A process's view of the run's deadlines: its active clock, and the deadlines at the
/// machine's current load (read again every second of active time).
pub struct Watch {
    base: Duration,
    clock: ActiveClock,
    deadlines: Deadlines,
    refreshed: Duration,
}

impl Watch {
    /// The deadlines of `spec`'s run at the load of now.
    pub fn new(spec: &crate::RunSpec) -> Self {
        Self::with_deadline_s(spec.deadline_s)
    }

    /// The deadlines of a run whose robot deadline is `deadline_s` seconds, at the load of
    /// now (what a robot program knows from its model file).
    pub fn with_deadline_s(deadline_s: f64) -> Self {
        let base = Duration::from_secs_f64(deadline_s);
        Self {
            base,
            clock: ActiveClock::new(),
            deadlines: Deadlines::new(base, machine_load_factor()),
            refreshed: Duration::ZERO,
        }
    }

    /// Active time since the watch started.
    pub fn now(&mut self) -> Duration {
        self.clock.read()
    }

    /// The deadlines at the load last read, without reading it again: for what only
    /// schedules the next look (how long to wait), whose decisions then read
    /// [`Self::deadlines`]. A robot that hears every tick never needs more, and so never
    /// reads `/proc/loadavg` while the run goes (a robot per second each, before: at 5,000
    /// robots 5,000 opens, reads and closes a second).
    pub fn deadlines_as_last_read(&self) -> Deadlines {
        self.deadlines
    }

    /// The deadlines at the current load.
    pub fn deadlines(&mut self) -> Deadlines {
        let now = self.now();
        if now.saturating_sub(self.refreshed) >= Duration::from_secs(1) {
            self.refreshed = now;
            self.deadlines = Deadlines::new(self.base, machine_load_factor());
        }
        self.deadlines
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ms(n: u64) -> Duration {
        Duration::from_millis(n)
    }

    #[test]
    fn an_active_clock_counts_polled_time_and_caps_a_suspension() {
        let t0 = Instant::now();
        let mut c = ActiveClock::starting_at(t0);
        assert_eq!(c.read_at(t0 + ms(60)), ms(60));
        assert_eq!(c.read_at(t0 + ms(200)), ms(160));
        // Suspended for a minute: one step of at most MAX_STEP.
        assert_eq!(c.read_at(t0 + ms(60_200)), ms(160) + MAX_STEP);
        // Time does not run backwards.
        assert_eq!(c.read_at(t0 + ms(100)), ms(160) + MAX_STEP);
    }

    #[test]
    fn deadlines_grow_with_the_load_and_keep_their_ratios() {
        let d = Deadlines::new(Duration::from_secs(2), 0.3);
        assert_eq!(d.robot(), Duration::from_secs(2));
        assert_eq!(d.role(), Duration::from_secs(6));
        assert_eq!(d.robot_silence(), Duration::from_secs(20));
        let loaded = Deadlines::new(Duration::from_secs(2), 2.5);
        assert_eq!(loaded.robot(), Duration::from_secs(5));
        assert_eq!(
            Deadlines::new(Duration::from_secs(2), f64::NAN).robot(),
            ms(2000)
        );
    }

    #[test]
    fn the_load_factor_is_the_one_minute_load_per_core_at_least_one() {
        assert_eq!(load_factor("0.52 0.58 0.59 300/912 12345", 2), 1.0);
        assert_eq!(load_factor("9.00 4.00 1.00 1/912 12345", 2), 4.5);
        assert_eq!(load_factor("0.10 0.10 0.10 1/100 1", 4), 1.0);
        assert_eq!(load_factor("garbage", 2), 1.0);
        assert_eq!(load_factor("", 0), 1.0);
    }
}
