//! Sizes every side of a run must agree on, and the settings of each service derived from
//! them. Every service is created with `open_or_create` and these settings on every side,
//! so the processes of a run may start in any order.
//!
//! Why no buffer can overflow: the world publishes tick `k` only once every robot's
//! estimate of tick `k - window` has reached the monitor, so no subscriber ever holds more
//! than `window` unread samples of a tick stream; each buffer has one spare on top, and the
//! estimate streams one more for the hello.

use serde::{Deserialize, Serialize};

/// Upper bound of [`Limits::observations_per_sample`] (16 bytes each).
pub const MAX_OBSERVATIONS_PER_SAMPLE: usize = 64;

/// Upper bound of [`Limits::estimates_per_sample`]. An estimate is 168 bytes, and every
/// robot's estimate service has room for `window + 2` samples of this many (10.5 KiB each);
/// that is address space, not memory: iceoryx2 reuses the most recently freed sample
/// first, so a robot touches only the few samples in flight.
pub const MAX_ESTIMATES_PER_SAMPLE: usize = 64;

/// Largest window a run accepts.
pub const MAX_WINDOW: u32 = 1024;

/// The sizes of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Limits {
    /// Robots in the swarm.
    pub robots: u32,
    /// Ticks the world may run ahead of the slowest robot (1 = lockstep).
    pub window: u32,
    /// Robots per shard: the per-robot services of robots `k*S .. (k+1)*S` live in shard
    /// `k`'s process, so no process holds per-robot resources for the whole swarm.
    pub shard_size: u32,
    /// Whether the robots act: the world then reads every shard's estimate batches too
    /// (for their actions), as a second subscriber next to the monitor.
    #[serde(default)]
    pub robots_act: bool,
}

/// Settings of a publish-subscribe service.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChannelSettings {
    /// Most publishers.
    pub max_publishers: usize,
    /// Most subscribers.
    pub max_subscribers: usize,
    /// Most nodes that may open the service.
    pub max_nodes: usize,
    /// Samples a late subscriber gets on connecting (0: none).
    pub history: usize,
    /// Samples a subscriber buffers.
    pub buffer: usize,
    /// Whether a full buffer drops its oldest sample; otherwise it refuses the new one (the
    /// send reports fewer receivers), so nothing is ever replaced silently.
    pub overwrite_oldest: bool,
}

/// Settings of an event service.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EventSettings {
    /// Most notifiers.
    pub max_notifiers: usize,
    /// Most listeners.
    pub max_listeners: usize,
    /// Most nodes that may open the service.
    pub max_nodes: usize,
    /// Largest event id a notifier may raise.
    pub max_event_id: usize,
}

impl ChannelSettings {
    /// One publisher, one subscriber, no history: every data service of a run.
    pub const fn one_to_one(buffer: usize) -> Self {
        Self {
            max_publishers: 1,
            max_subscribers: 1,
            max_nodes: 2,
            history: 0,
            buffer,
            overwrite_oldest: false,
        }
    }
}

impl EventSettings {
    /// `notifiers` notifiers and one listener, event ids up to `max_event_id`.
    pub const fn to_one_listener(notifiers: usize, max_event_id: usize) -> Self {
        Self {
            max_notifiers: notifiers,
            max_listeners: 1,
            max_nodes: notifiers + 1,
            max_event_id,
        }
    }
}

/// The one event id of the wake-ups whose notifiers name none (`notify()` raises id 0):
/// `world/wake` and `monitor/wake`.
///
/// An event service's largest id is not free: a listener's every drain resets one counter
/// per id, each an atomic swap on memory that is cold after a context switch. At
/// iceoryx2's default of 255, that was 256 swaps over 2 KiB per wake-up of every robot.
pub const UNNAMED_EVENT_ID: usize = 0;

/// The event ids a shard raises on `robot/<i>/wake`. A wake-up either says "read your
/// observation samples", or is itself the observation of the tick after the newest one the
/// robot was given (a collision bit needs no sample). The shard sends the second kind only
/// to a robot that has answered every tick it was given, so that robot knows the tick
/// number; it never raises two of them before the robot answered the first. A robot
/// therefore takes an observation carried by a wake-up before any sample of the same
/// wake-up: the samples, if any, are of later ticks.
pub mod robot_wake {
    /// Read the observation samples waiting on `robot/<i>/collision`.
    pub const READ_SAMPLES: usize = 0;
    /// The next tick's observation, no contact (`collided` 0).
    pub const NEXT_TICK_NO_CONTACT: usize = 1;
    /// The next tick's observation, a contact (`collided` 1).
    pub const NEXT_TICK_CONTACT: usize = 2;
    /// The run is over: every tick of the run is in, nothing more will come. A robot that
    /// has answered the last tick keeps its process until then (or until its shard is
    /// gone), so that its exit does not take the CPU from robots still answering; a robot
    /// that leaves at once may ignore it.
    pub const RUN_OVER: usize = 3;
    /// Open your subscriber on `robot/<i>/collision` and wake your shard: it holds
    /// observation samples for you. Only this project's own robots in lockstep hear it:
    /// they start without that subscriber, because their shard carries every tick they
    /// keep up with in the wake-up (their first, tick 1, too), and a subscriber per robot
    /// was a fifth of a swarm's start-up. A shard raises it when such a robot fell behind
    /// (or joined late) and sends the samples once the subscriber is there.
    pub const SUBSCRIBE: usize = 4;
    /// Nothing to hand on, but the shard is here: the world has sent no tick for a robot
    /// deadline (a page holds the run, or the world waits for other shards). A robot
    /// counts it as word from its shard, so a run held for longer than the robot's silence
    /// deadline loses no robot, while a shard that hangs still sends nothing. Sent at most
    /// once a robot deadline, and never before every robot of the shard said hello.
    pub const STILL_HERE: usize = 5;
    /// The largest of these ids, the largest `robot/<i>/wake` supports.
    pub const LARGEST: usize = STILL_HERE;

    /// The event id that carries the next tick's observation `collided` (0 or 1).
    pub const fn next_tick(collided: u8) -> usize {
        if collided == 0 {
            NEXT_TICK_NO_CONTACT
        } else {
            NEXT_TICK_CONTACT
        }
    }

    /// The observation an event id carries, if it carries one: `Some(collided)`.
    pub const fn carried(id: usize) -> Option<u8> {
        match id {
            NEXT_TICK_NO_CONTACT => Some(0),
            NEXT_TICK_CONTACT => Some(1),
            _ => None,
        }
    }
}

impl Limits {
    /// Number of shards.
    pub fn shards(&self) -> u32 {
        self.robots.div_ceil(self.shard_size.max(1))
    }

    /// The shard holding robot `robot`.
    pub fn shard_of(&self, robot: u32) -> u32 {
        robot / self.shard_size.max(1)
    }

    /// The robots of shard `shard` (the last shard may be smaller).
    pub fn shard_robots(&self, shard: u32) -> std::ops::Range<u32> {
        let s = self.shard_size.max(1);
        (shard * s).min(self.robots)..((shard + 1) * s).min(self.robots)
    }

    /// Most ticks of observations one sample to a robot carries: a robot woken for a batch
    /// of ticks reads them from one sample.
    pub fn observations_per_sample(&self) -> usize {
        (self.window as usize).min(MAX_OBSERVATIONS_PER_SAMPLE)
    }

    /// Whether the run goes in lockstep (a window of one tick): a robot is given a tick
    /// only once its shard has read or stood in for the one before, so robots are woken
    /// through a bell and may answer in its slot, which holds the newest answer only (an
    /// answer it overwrites was never needed).
    pub fn is_lockstep(&self) -> bool {
        self.window == 1
    }

    /// Most estimates one sample from a robot carries.
    pub fn estimates_per_sample(&self) -> usize {
        (self.window as usize).min(MAX_ESTIMATES_PER_SAMPLE)
    }

    /// Buffer of a stream of one sample per tick (or per batch): `window` outstanding, one
    /// spare.
    fn tick_buffer(&self) -> usize {
        self.window as usize + 1
    }

    /// `robot/<i>/collision` and `shard/<k>/bits`.
    pub fn downstream_channel(&self) -> ChannelSettings {
        ChannelSettings::one_to_one(self.tick_buffer())
    }

    /// `robot/<i>/estimate`, `shard/<k>/estimates` and `truth`: one more for the hello.
    pub fn upstream_channel(&self) -> ChannelSettings {
        ChannelSettings::one_to_one(self.tick_buffer() + 1)
    }

    /// `shard/<k>/estimates`: the shard (or a gateway) publishes, the monitor subscribes,
    /// and in a run whose robots act the world subscribes too, for the actions.
    pub fn shard_estimates_channel(&self) -> ChannelSettings {
        let readers = 1 + usize::from(self.robots_act);
        ChannelSettings {
            max_subscribers: readers,
            max_nodes: 1 + readers,
            ..self.upstream_channel()
        }
    }

    /// `progress`: the world reads only the newest, so old ones may be dropped.
    pub fn progress_channel(&self) -> ChannelSettings {
        ChannelSettings {
            history: 1,
            overwrite_oldest: true,
            ..ChannelSettings::one_to_one(4)
        }
    }

    /// `robot/<i>/wake`: one notifier (the shard), the ids of [`robot_wake`].
    pub fn robot_wake(&self) -> EventSettings {
        EventSettings::to_one_listener(1, robot_wake::LARGEST)
    }

    /// `world/wake`: one notifier (the monitor), which names no id.
    pub fn world_wake(&self) -> EventSettings {
        EventSettings::to_one_listener(1, UNNAMED_EVENT_ID)
    }

    /// `monitor/wake`: every shard (or a gateway standing in for remote ones) and the world
    /// notify it.
    pub fn monitor_wake(&self) -> EventSettings {
        let shards = self.shards() as usize;
        EventSettings::to_one_listener(shards + 2, UNNAMED_EVENT_ID)
    }

    /// `shard/<k>/wake`: each robot of the shard notifies with its index in the shard
    /// ([`Limits::robot_event_id`]), the world with [`Limits::world_event_id`].
    pub fn shard_wake(&self, shard: u32) -> EventSettings {
        let robots = self.shard_robots(shard).len();
        EventSettings::to_one_listener(robots + 1, robots + 1)
    }

    /// The event id robot `robot` raises on its shard's wake-up: its index in the shard.
    pub fn robot_event_id(&self, robot: u32) -> usize {
        (robot - self.shard_robots(self.shard_of(robot)).start) as usize
    }

    /// The event id the world raises on shard `shard`'s wake-up: one past its last robot.
    pub fn world_event_id(&self, shard: u32) -> usize {
        self.shard_robots(shard).len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits(robots: u32, window: u32, shard_size: u32) -> Limits {
        Limits {
            robots_act: false,
            robots,
            window,
            shard_size,
        }
    }

    #[test]
    fn shards_tile_the_swarm_and_the_last_one_takes_the_rest() {
        let l = limits(45, 1, 20);
        assert_eq!(l.shards(), 3);
        assert_eq!(l.shard_robots(0), 0..20);
        assert_eq!(l.shard_robots(2), 40..45);
        assert_eq!(l.shard_of(39), 1);
        assert_eq!(l.shard_of(44), 2);
        let all: u32 = (0..l.shards())
            .map(|k| l.shard_robots(k).len() as u32)
            .sum();
        assert_eq!(all, 45);
        assert_eq!(limits(45, 1, 45).shards(), 1);
        assert_eq!(limits(46, 1, 45).shard_robots(1), 45..46);
    }

    #[test]
    fn event_ids_name_the_robot_in_its_shard_and_the_world_one_past_the_last() {
        let l = limits(45, 1, 20);
        assert_eq!(l.robot_event_id(0), 0);
        assert_eq!(l.robot_event_id(27), 7);
        assert_eq!(l.world_event_id(0), 20);
        assert_eq!(l.world_event_id(2), 5);
        assert_eq!(l.shard_wake(2).max_event_id, 6);
        assert_eq!(l.shard_wake(0).max_notifiers, 21);
    }

    #[test]
    fn buffers_hold_the_window_and_samples_are_capped() {
        let l = limits(10, 8, 10);
        assert_eq!(l.downstream_channel().buffer, 9);
        assert_eq!(l.upstream_channel().buffer, 10);
        assert_eq!(l.observations_per_sample(), 8);
        let wide = limits(10, 1000, 10);
        assert_eq!(wide.observations_per_sample(), MAX_OBSERVATIONS_PER_SAMPLE);
        assert_eq!(wide.estimates_per_sample(), MAX_ESTIMATES_PER_SAMPLE);
        assert_eq!(limits(10, 1, 10).downstream_channel().buffer, 2);
    }
}
