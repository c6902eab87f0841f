//! When a shard tells its robots it is still here: the world has sent no tick for a robot
//! deadline (a live page holds the run, or the world waits on other shards), so its robots
//! hear nothing from it; without a word they would give it up after their silence
//! deadline. No I/O: time is passed in.

use std::time::Duration;

/// The shard's last tick from the world and its last word to its robots.
#[derive(Debug, Clone, Copy, Default)]
pub struct StillHere {
    /// Active time of the last tick from the world (or of the last word, whichever is later).
    quiet_since: Duration,
}

impl StillHere {
    /// A tick came from the world at `now`.
    pub fn world_ticked(&mut self, now: Duration) {
        self.quiet_since = now;
    }

    /// Whether to tell the robots at `now`: the shard has handed on a tick already (every
    /// robot said hello: `running`), and neither a tick nor a word for `deadline`. Once
    /// told, the next word is a deadline later.
    pub fn due(&mut self, now: Duration, deadline: Duration, running: bool) -> bool {
        if !running {
            self.quiet_since = now;
            return false;
        }
        let due = now.saturating_sub(self.quiet_since) >= deadline;
        if due {
            self.quiet_since = now;
        }
        due
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const D: Duration = Duration::from_secs(5);

    fn s(secs: f64) -> Duration {
        Duration::from_secs_f64(secs)
    }

    #[test]
    fn a_shard_the_world_keeps_waiting_tells_its_robots_once_a_deadline_and_not_before_it_runs() {
        let mut w = StillHere::default();
        // Robots still connecting: never, however long.
        assert!(!w.due(s(60.0), D, false));
        // Running with ticks coming: never.
        for t in 61..100 {
            w.world_ticked(s(f64::from(t) * 0.1 + 60.0));
            assert!(!w.due(s(f64::from(t) * 0.1 + 60.0), D, true));
        }
        let last = s(69.9);
        // The world holds: a word a deadline after its last tick, then one a deadline.
        assert!(!w.due(last + s(4.9), D, true));
        assert!(w.due(last + s(5.0), D, true));
        assert!(!w.due(last + s(9.9), D, true));
        assert!(w.due(last + s(10.0), D, true));
        // Ticks again: quiet again.
        w.world_ticked(last + s(11.0));
        assert!(!w.due(last + s(15.9), D, true));
    }
}
