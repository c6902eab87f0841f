//! When the world may publish its next tick, with no I/O: the monitor's progress and the
//! time are passed in, decisions come out (the world process does the waiting, the
//! waking and the telling).
//!
//! - [`Window`]: no robot is ever more than `window` ticks behind;
//! - [`MonitorWatch`]: a monitor silent for longer than the role deadline is named, once;
//! - [`Cadence`]: `--tick-rate`, at most one tick every `1 / rate` seconds;
//! - [`Hold`]: the live view's pause and single steps.

use std::time::Duration;

use swarm_wire::Progress;
use swarm_wire::control::Status;

/// The window of ticks the swarm may lag. Tick `t` may go out once every robot is
/// connected and the monitor has every tick up to `t - window`. A window that ran dry
/// refills only once it has drained: every robot then gets a whole batch of `window`
/// ticks per wake-up instead of one tick per progress step.
#[derive(Debug)]
pub struct Window {
    size: u32,
    robots: u32,
    /// The last tick the monitor has from every robot; `None` until every robot is
    /// connected.
    completed: Option<u32>,
    refilling: bool,
}

impl Window {
    /// A window of `size` ticks for a swarm of `robots`.
    pub fn new(size: u32, robots: u32) -> Self {
        Self {
            size,
            robots,
            completed: None,
            refilling: false,
        }
    }

    /// Takes in the monitor's latest progress.
    pub fn progress(&mut self, p: Progress) {
        if self.completed.is_some() || p.connected == self.robots {
            self.completed = Some(self.completed.unwrap_or(0).max(p.completed_tick));
        }
    }

    /// The last tick the monitor has from every robot (0 before any).
    pub fn completed(&self) -> u32 {
        self.completed.unwrap_or(0)
    }

    /// Whether the window admits tick `tick` now.
    pub fn admits(&self, tick: u32) -> bool {
        match self.completed {
            Some(done) if self.refilling => done + 1 >= tick,
            Some(done) => tick <= done + self.size,
            None => false,
        }
    }

    /// The next tick went out.
    pub fn sent(&mut self) {
        self.refilling = false;
    }

    /// The next tick has to wait (for the window, or for the robots' actions): the window
    /// now refills until drained.
    pub fn held(&mut self) {
        self.refilling = true;
    }
}

/// The monitor's heartbeat as the world hears it: progress at least every poll while the
/// monitor runs. Silence for longer than the role deadline names the monitor, once.
#[derive(Debug)]
pub struct MonitorWatch {
    last_heard: Duration,
    named: bool,
}

impl MonitorWatch {
    /// Watching from `now`.
    pub fn new(now: Duration) -> Self {
        Self {
            last_heard: now,
            named: false,
        }
    }

    /// Takes in whether progress arrived since the last look at `now` (`completed`: the
    /// last complete tick known); the stall to tell the launcher when the monitor has been
    /// silent for longer than `deadline`, once.
    pub fn heard(
        &mut self,
        arrived: bool,
        completed: u32,
        now: Duration,
        deadline: Duration,
    ) -> Option<Status> {
        if arrived {
            self.last_heard = now;
            return None;
        }
        let silent = now.saturating_sub(self.last_heard);
        if self.named || silent <= deadline {
            return None;
        }
        self.named = true;
        Some(Status::Stalled {
            role: "monitor".into(),
            tick: completed + 1,
            waited_ms: silent.as_millis() as u64,
        })
    }
}

/// `--tick-rate`: the world publishes a tick at most every `1 / rate` seconds. A world
/// that fell behind (slow robots, a suspended run) starts the cadence again from now
/// instead of catching up in a burst.
#[derive(Debug)]
pub struct Cadence {
    interval: Option<Duration>,
    next: Option<Duration>,
}

impl Cadence {
    /// At most `rate` ticks per second; `None`: as fast as the robots go.
    pub fn new(rate: Option<f64>) -> Self {
        Self {
            interval: rate.map(|r| Duration::from_secs_f64(1.0 / r)),
            next: None,
        }
    }

    /// At most `rate` ticks per second from now on (`None`: as fast as the robots go);
    /// the tick already booked keeps its time.
    pub fn set_rate(&mut self, rate: Option<f64>) {
        self.interval = rate.map(|r| Duration::from_secs_f64(1.0 / r));
        if self.interval.is_none() {
            self.next = None;
        }
    }

    /// How long the next tick must still wait at `now` (zero when it is due).
    pub fn wait_at(&self, now: Duration) -> Duration {
        self.next.map_or(Duration::ZERO, |n| n.saturating_sub(now))
    }

    /// A tick goes out at `now`: books the one after.
    pub fn went_out(&mut self, now: Duration) {
        let Some(interval) = self.interval else {
            return;
        };
        self.next = Some(match self.next {
            Some(next) if next + interval > now => next + interval,
            _ => now + interval,
        });
    }
}

/// The live view's pause and single steps, as the monitor's progress carries them: a held
/// world lets out one tick per step asked for and not yet taken, and none else.
#[derive(Debug, Default)]
pub struct Hold {
    paused: bool,
    asked: u32,
    taken: u32,
}

impl Hold {
    /// Takes in the pause and the steps `progress` asks for. Steps asked while running
    /// are not saved up for a later pause.
    pub fn progress(&mut self, progress: &Progress) {
        self.paused = progress.paused != 0;
        self.asked = self.asked.max(progress.steps);
        if !self.paused {
            self.taken = self.asked;
        }
    }

    /// Whether the next tick must wait.
    pub fn holds(&self) -> bool {
        self.paused && self.taken >= self.asked
    }

    /// A tick went out.
    pub fn sent(&mut self) {
        if self.paused {
            self.taken = (self.taken + 1).min(self.asked);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn progress(completed_tick: u32, connected: u32) -> Progress {
        Progress {
            completed_tick,
            connected,
            ..Progress::default()
        }
    }

    #[test]
    fn no_tick_goes_out_before_every_robot_is_connected() {
        let mut w = Window::new(4, 10);
        assert!(!w.admits(1));
        w.progress(progress(0, 9));
        assert!(!w.admits(1));
        w.progress(progress(0, 10));
        assert!(w.admits(1));
        assert!(w.admits(4));
        assert!(!w.admits(5));
    }

    #[test]
    fn a_window_that_ran_dry_refills_only_once_drained() {
        let mut w = Window::new(4, 2);
        w.progress(progress(0, 2));
        for tick in 1..=4 {
            assert!(w.admits(tick));
            w.sent();
        }
        assert!(!w.admits(5));
        w.held();
        // One tick answered: a window that refilled at once would send tick 5 now.
        w.progress(progress(1, 2));
        assert!(!w.admits(5));
        w.progress(progress(4, 2));
        assert!(w.admits(5));
        w.sent();
        assert!(w.admits(8));
        assert!(!w.admits(9));
    }

    #[test]
    fn progress_never_goes_back() {
        let mut w = Window::new(1, 1);
        w.progress(progress(5, 1));
        w.progress(progress(3, 1));
        assert_eq!(w.completed(), 5);
    }

    #[test]
    fn a_silent_monitor_is_named_once_after_the_deadline() {
        let second = Duration::from_secs(1);
        let mut watch = MonitorWatch::new(Duration::ZERO);
        assert_eq!(watch.heard(false, 7, second, 2 * second), None);
        assert_eq!(watch.heard(true, 7, 2 * second, 2 * second), None);
        assert_eq!(watch.heard(false, 7, 4 * second, 2 * second), None);
        let stall = watch.heard(false, 7, 5 * second, 2 * second);
        assert_eq!(
            stall,
            Some(Status::Stalled {
                role: "monitor".into(),
                tick: 8,
                waited_ms: 3000,
            })
        );
        assert_eq!(watch.heard(false, 7, 9 * second, 2 * second), None);
    }

    #[test]
    fn a_paced_world_waits_its_interval_and_does_not_catch_up_in_a_burst() {
        let ms = Duration::from_millis;
        let mut c = Cadence::new(Some(10.0));
        assert_eq!(c.wait_at(ms(0)), Duration::ZERO);
        c.went_out(ms(0));
        assert_eq!(c.wait_at(ms(30)), ms(70));
        c.went_out(ms(100));
        assert_eq!(c.wait_at(ms(100)), ms(100));
        // Half a second late (a suspended run): the next is an interval from now.
        c.went_out(ms(700));
        assert_eq!(c.wait_at(ms(700)), ms(100));
    }

    #[test]
    fn an_unpaced_world_never_waits() {
        let mut c = Cadence::new(None);
        c.went_out(Duration::from_secs(1));
        assert_eq!(c.wait_at(Duration::from_secs(1)), Duration::ZERO);
    }

    fn asking(paused: bool, steps: u32) -> Progress {
        Progress {
            paused: u8::from(paused),
            steps,
            ..Progress::default()
        }
    }

    #[test]
    fn a_held_world_lets_out_one_tick_per_step_and_no_more() {
        let mut hold = Hold::default();
        assert!(!hold.holds());
        hold.progress(&asking(true, 0));
        assert!(hold.holds());
        hold.progress(&asking(true, 2));
        assert!(!hold.holds());
        hold.sent();
        assert!(!hold.holds());
        hold.sent();
        assert!(hold.holds());
        // The same request heard again (a heartbeat) lets nothing more out.
        hold.progress(&asking(true, 2));
        assert!(hold.holds());
        hold.progress(&asking(false, 2));
        assert!(!hold.holds());
    }

    #[test]
    fn steps_asked_while_running_are_not_saved_for_a_pause() {
        let mut hold = Hold::default();
        hold.progress(&asking(false, 5));
        hold.sent();
        hold.progress(&asking(true, 5));
        assert!(hold.holds());
    }

    #[test]
    fn a_new_rate_takes_the_next_interval() {
        let ms = Duration::from_millis;
        let mut c = Cadence::new(Some(10.0));
        c.went_out(ms(0));
        c.set_rate(Some(2.0));
        assert_eq!(c.wait_at(ms(0)), ms(100));
        c.went_out(ms(100));
        assert_eq!(c.wait_at(ms(100)), ms(500));
        c.set_rate(None);
        assert_eq!(c.wait_at(ms(100)), Duration::ZERO);
    }
}
