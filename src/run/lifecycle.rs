//! What the supervisor of a run decides, as a state machine without processes: it hears
//! what happened ([`Event`]: a child ended, a status line, a signal, time passing) and says
//! what to do ([`Action`]), until the run has an [`Outcome`]. The supervisor does the I/O.

use std::collections::{HashMap, HashSet};
use std::time::Duration;

use swarm_wire::control::{Fault, Status};

use crate::repeated::RepeatedWarning;

/// Restarts of one robot before it is left dead (a robot that crashes at once would
/// otherwise be restarted forever).
pub const MAX_RESTARTS: u32 = 3;

/// How long processes may run on once the monitor is done (a restarted robot that joined
/// too late to see a tick) before they are stopped.
pub const LINGER: Duration = Duration::from_secs(2);

/// A process of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Role {
    /// The world.
    World,
    /// The monitor.
    Monitor,
    /// Shard `k`.
    Shard(u32),
    /// Robot `i`.
    Robot(u32),
    /// The zenoh gateway.
    Gateway,
}

impl std::fmt::Display for Role {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Role::World => write!(f, "world"),
            Role::Monitor => write!(f, "monitor"),
            Role::Shard(k) => write!(f, "shard {k}"),
            Role::Robot(i) => write!(f, "robot {i}"),
            Role::Gateway => write!(f, "gateway"),
        }
    }
}

/// What the supervisor saw.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Event {
    /// A child ended; `how` says how ("exited with code 1", "was killed by signal 9").
    Exited {
        role: Role,
        pid: i32,
        success: bool,
        how: String,
    },
    /// A child's status line.
    Status(Role, Status),
    /// SIGINT, SIGTERM or SIGHUP reached the launcher.
    Signal(i32),
    /// Nothing happened for a while.
    Idle,
}

/// What the supervisor must do.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Action {
    /// Tell robot `robot`'s shard that its process `pid` is gone.
    ReportDeadRobot { robot: u32, pid: i32 },
    /// Start robot `robot` again (restart number `restart`).
    RestartRobot { robot: u32, restart: u32 },
    /// `robots` have said hello so far, of `of`.
    Connecting { robots: u32, of: u32 },
    /// Every robot said hello.
    Connected { robots: u32 },
    /// Every tick up to `tick` is complete.
    Progress { tick: u32 },
    /// Ticks flow: sample the processes' memory, files and CPU now.
    SampleResources { tick: u32 },
    /// The robots' host of share `share` joined under this name.
    HostJoined { name: String, share: u32 },
    /// The robots' host of share `share` was lost from tick `tick` on.
    HostLost { share: u32, tick: u32 },
    /// Do `fault` (from the live page) to its robot's process; `tick` is the last
    /// complete one.
    Inject { fault: Fault, tick: u32 },
    /// A robot stopped by an injected fault has slept its time: SIGCONT it.
    Continue { robot: u32 },
    /// Log a warning.
    Warn(String),
    /// A shard rejected `count` estimates of robot `robot` for `reason`.
    Rejected {
        robot: u32,
        reason: swarm_wire::checks::Rejection,
        count: u64,
    },
    /// The gateway rejected `count` messages of the robots' host of share `share`.
    HostRejected {
        share: u32,
        reason: String,
        count: u64,
    },
    /// The shards of the robots' host of share `share` rejected `count` messages of its
    /// robots that answered no tick.
    HostRobotsRejected {
        share: u32,
        reason: swarm_wire::checks::Rejection,
        count: u64,
    },
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Outcome {
    /// The monitor (or a robots' host's gateway) finished.
    Completed,
    /// A process the run cannot do without failed, or the run could not start.
    Failed(String),
    /// Robots' hosts the run waits for did not join within the connect timeout (what the
    /// user must start, in words): exit code 2, like other bad input.
    HostsMissing(String),
    /// A signal asked the launcher to stop.
    Interrupted(i32),
}

/// Where a run is.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Waiting for every robot's hello.
    Connecting,
    /// Ticking.
    Running,
    /// The monitor is done since this time; waiting for the others to exit.
    Finishing { since: Duration },
}

/// The supervisor's state.
#[derive(Debug, Clone)]
pub struct Lifecycle {
    phase: Phase,
    /// The process whose `Progress` and `Done` count: the monitor, or on a robots' host the
    /// gateway.
    lead: Role,
    connect_timeout: Duration,
    restart_robots: bool,
    stop_on_host_loss: bool,
    /// Tick at which resources are sampled (once).
    sample_at: u32,
    sampled: bool,
    restarts: HashMap<u32, u32>,
    /// Per remote share: its robots (`A..B`) and the name of its host once it joined.
    shares: Vec<(String, Option<String>)>,
    last_tick: u32,
    outcome: Option<Outcome>,
    /// Warnings about robots that ended or were restarted: a robot program that fails for
    /// every robot must not give one per robot.
    robot_warnings: RepeatedWarning,
    /// How many robots the run has, when this launcher starts every one of them.
    every_robot_here: Option<u32>,
    /// Robots whose process ended and will not be started again.
    gone: HashSet<u32>,
    /// How the first of them ended.
    first_gone: Option<String>,
    /// Per shard still connecting, the robots it last said have not said hello (the first
    /// ones) and how many more.
    silent: std::collections::BTreeMap<u32, (Vec<u32>, u32)>,
    /// Robots stopped by an injected fault, and when to let each go on.
    stopped: Vec<(Duration, u32)>,
}

impl Lifecycle {
    /// A run of `ticks` ticks on the run's host (`main`, whose robots' hosts run the
    /// robot ranges `shares`) or a robots' host.
    pub fn new(
        main: bool,
        ticks: u32,
        connect_timeout: Duration,
        restart_robots: bool,
        stop_on_host_loss: bool,
        shares: &[String],
    ) -> Self {
        Self {
            // A robots' host has no monitor: its gateway reports progress and the end.
            phase: if main {
                Phase::Connecting
            } else {
                Phase::Running
            },
            lead: if main { Role::Monitor } else { Role::Gateway },
            connect_timeout,
            restart_robots,
            stop_on_host_loss,
            sample_at: ticks.div_ceil(10).clamp(1, 20),
            sampled: false,
            restarts: HashMap::new(),
            shares: shares.iter().map(|r| (r.clone(), None)).collect(),
            last_tick: 0,
            outcome: None,
            robot_warnings: RepeatedWarning::default(),
            every_robot_here: None,
            gone: HashSet::new(),
            first_gone: None,
            silent: Default::default(),
            stopped: Vec::new(),
        }
    }

    /// "robots 3, 7 and 12 more": those the shards last named as without a hello.
    fn silent_robots(&self) -> Option<String> {
        let named: Vec<String> = self
            .silent
            .values()
            .flat_map(|(robots, _)| robots.iter().map(u32::to_string))
            .collect();
        let more: u32 = self.silent.values().map(|(_, more)| more).sum();
        if named.is_empty() {
            return None;
        }
        let more = if more > 0 {
            format!(" and {more} more")
        } else {
            String::new()
        };
        Some(format!("robots {}{more}", named.join(", ")))
    }

    /// This launcher starts all `robots` robots of the run (none is on another host): once
    /// every one of them has ended for good (dead, not restarted, before the run is done),
    /// the run fails instead of going on with nothing to localize. A robot program that
    /// cannot start at all then ends the run at once, with exit 1 and the first robot's
    /// end in the failure, instead of a whole run of stand-ins and a report of lost
    /// estimates.
    pub fn with_every_robot_here(mut self, robots: u32) -> Self {
        self.every_robot_here = Some(robots);
        self
    }

    /// Robot `robot` ended for good (`how`: "robot 3 exited with code 1"): the run goes
    /// on without it, unless it was the last one left.
    fn robot_gone(&mut self, robot: u32, how: String, actions: &mut Vec<Action>) {
        self.gone.insert(robot);
        let last_left = self
            .every_robot_here
            .is_some_and(|robots| self.gone.len() as u32 >= robots);
        if last_left && !self.lead_done() {
            let first = self.first_gone.as_deref().unwrap_or(&how);
            self.outcome.get_or_insert(Outcome::Failed(format!(
                "every robot's process has ended, so nothing is left to localize (the first: {first})"
            )));
        } else {
            self.robot_warning(
                format!("{how}; the run goes on and its estimates count as lost"),
                actions,
            );
        }
        self.first_gone.get_or_insert(how);
    }

    /// How the run ended, once it has.
    pub fn outcome(&self) -> Option<&Outcome> {
        self.outcome.as_ref()
    }

    /// Share `share`'s host joined under `name`.
    fn joined(&mut self, share: u32, name: &str) {
        if let Some((_, host)) = self.shares.get_mut(share as usize) {
            *host = Some(name.to_string());
        }
    }

    /// Whether the lead process finished its work.
    pub fn lead_done(&self) -> bool {
        matches!(self.phase, Phase::Finishing { .. })
    }

    /// The last tick the lead reported complete.
    pub fn last_tick(&self) -> u32 {
        self.last_tick
    }

    /// Warnings about robots that ended or were restarted that were counted, not given
    /// (beyond the first [`crate::repeated::NAMED`]).
    pub fn unnamed_robot_warnings(&self) -> u32 {
        self.robot_warnings.unnamed()
    }

    /// `warning`, unless enough robots were named already.
    fn robot_warning(&mut self, warning: String, actions: &mut Vec<Action>) {
        if self.robot_warnings.give() {
            actions.push(Action::Warn(warning));
        }
    }

    /// Restarts of robot `robot` so far.
    #[cfg(test)]
    fn restarts(&self, robot: u32) -> u32 {
        self.restarts.get(&robot).copied().unwrap_or(0)
    }

    /// The run failed before it could be supervised (start-up).
    pub fn fail(&mut self, why: String) {
        self.outcome.get_or_insert(Outcome::Failed(why));
    }

    /// Every child has exited: the run is over, completed if the lead finished.
    pub fn all_exited(&mut self) {
        if self.outcome.is_none() {
            self.outcome = Some(if self.lead_done() {
                Outcome::Completed
            } else {
                Outcome::Failed(format!("the {} ended without finishing", self.lead))
            });
        }
    }

    /// A status line read after the run ended (while it was being stopped): the lead's
    /// `done` and the robots' host joining or leaving still count; nothing else changes.
    pub fn on_late_status(&mut self, role: Role, status: Status) -> Vec<Action> {
        match status {
            Status::Done if role == self.lead && !self.lead_done() => {
                self.phase = Phase::Finishing {
                    since: Duration::ZERO,
                };
                Vec::new()
            }
            Status::HostJoined { name, share } if role == Role::Gateway => {
                self.joined(share, &name);
                vec![Action::HostJoined { name, share }]
            }
            Status::HostLost { share, tick } if role == Role::Gateway => {
                vec![Action::HostLost { share, tick }]
            }
            status => rejected(role, status).into_iter().collect(),
        }
    }

    /// Takes in `event`, which happened `now` after supervision started, and returns what
    /// to do about it.
    pub fn on(&mut self, event: Event, now: Duration) -> Vec<Action> {
        let mut actions = Vec::new();
        if self.outcome.is_some() {
            return actions;
        }
        match event {
            // A robot that ends before the run starts will not answer: it counts as dead.
            Event::Exited {
                success: true,
                role: Role::Robot(robot),
                pid,
                ..
            } if self.phase == Phase::Connecting => {
                actions.push(Action::ReportDeadRobot { robot, pid });
                let how = format!("robot {robot} ended (exit 0) before the run started");
                self.robot_gone(robot, how, &mut actions);
            }
            // Later, a robot exits 0 once it has answered the last tick, or too early: its
            // shard knows which (and stands in for the ticks it left, counted lost).
            Event::Exited {
                success: true,
                role: Role::Robot(robot),
                pid,
                ..
            } if !self.lead_done() => actions.push(Action::ReportDeadRobot { robot, pid }),
            Event::Exited { success: true, .. } => {}
            // After the lead is done (every tick in, the report written) no process's end
            // matters: shards and robots stay only to leave after the last tick.
            Event::Exited { .. } if self.lead_done() => {}
            // A robot that dies does not end the run: its shard stands in for it and the
            // monitor counts its estimates as lost from then on.
            Event::Exited {
                role: Role::Robot(robot),
                pid,
                how,
                ..
            } => {
                actions.push(Action::ReportDeadRobot { robot, pid });
                let restarts = self.restarts.entry(robot).or_default();
                if self.restart_robots && *restarts < MAX_RESTARTS {
                    *restarts += 1;
                    let restart = *restarts;
                    self.robot_warning(
                        format!("robot {robot} {how}; starting it again (restart {restart})"),
                        &mut actions,
                    );
                    actions.push(Action::RestartRobot { robot, restart });
                } else {
                    self.robot_gone(robot, format!("robot {robot} {how}"), &mut actions);
                }
            }
            Event::Exited { role, how, .. } => {
                self.outcome = Some(Outcome::Failed(format!("{role} {how}")));
            }
            Event::Signal(signal) => self.outcome = Some(Outcome::Interrupted(signal)),
            Event::Status(role, status) => self.on_status(role, status, now, &mut actions),
            Event::Idle => {}
        }
        match self.phase {
            Phase::Connecting if now > self.connect_timeout => {
                let waited = self.connect_timeout.as_secs_f64();
                let missing: Vec<&str> = self
                    .shares
                    .iter()
                    .filter(|(_, name)| name.is_none())
                    .map(|(robots, _)| robots.as_str())
                    .collect();
                let silent = self.silent_robots();
                self.outcome.get_or_insert(if missing.is_empty() {
                    Outcome::Failed(match silent {
                        Some(robots) => format!(
                            "not every robot connected within {waited:.0} s: {robots} said no \
                             hello (raise --connect-timeout for robots that start slowly)"
                        ),
                        None => format!("not every robot connected within {waited:.0} s"),
                    })
                } else {
                    Outcome::HostsMissing(format!(
                        "no robots' host joined within {waited:.0} s for robots {} (start \
                         `swarm host --connect <this run's endpoint> --robots A..B --name NAME` \
                         on each, or raise --connect-timeout)",
                        missing.join(", ")
                    ))
                });
            }
            Phase::Finishing { since } if now.saturating_sub(since) > LINGER => {
                self.outcome.get_or_insert(Outcome::Completed);
            }
            _ => {}
        }
        self.let_go(now, &mut actions);
        actions
    }

    /// Robots stopped by an injected fault whose time is up go on (all of them once the
    /// run has an outcome).
    fn let_go(&mut self, now: Duration, actions: &mut Vec<Action>) {
        let ended = self.outcome.is_some();
        self.stopped.retain(|&(due, robot)| {
            let go = ended || now >= due;
            if go {
                actions.push(Action::Continue { robot });
            }
            !go
        });
    }

    /// A fault from the live page: done only while the run runs (not while robots connect,
    /// nor once the monitor is done).
    fn inject(&mut self, fault: Fault, now: Duration, actions: &mut Vec<Action>) {
        if self.phase != Phase::Running {
            actions.push(Action::Warn(format!(
                "{fault}: asked while the run was not running; not done"
            )));
            return;
        }
        actions.push(Action::Inject {
            fault,
            tick: self.last_tick,
        });
        if let Fault::Stop { robot, ms } = fault {
            self.stopped
                .push((now + Duration::from_millis(u64::from(ms)), robot));
        }
    }

    fn on_status(&mut self, role: Role, status: Status, now: Duration, actions: &mut Vec<Action>) {
        match status {
            Status::Connecting { robots, of }
                if role == Role::Monitor && self.phase == Phase::Connecting =>
            {
                actions.push(Action::Connecting { robots, of });
            }
            Status::Connected { robots } if role == Role::Monitor => {
                if self.phase == Phase::Connecting {
                    self.phase = Phase::Running;
                }
                actions.push(Action::Connected { robots });
            }
            Status::HostJoined { name, share } if role == Role::Gateway => {
                self.joined(share, &name);
                actions.push(Action::HostJoined { name, share });
            }
            Status::HostLost { share, tick } if role == Role::Gateway => {
                actions.push(Action::HostLost { share, tick });
                let (robots, name) = self
                    .shares
                    .get(share as usize)
                    .cloned()
                    .unwrap_or_else(|| ("?".into(), None));
                let name = name.unwrap_or_else(|| "?".into());
                let what = format!("robots' host {name} (robots {robots}) was lost at tick {tick}");
                if self.stop_on_host_loss {
                    self.outcome = Some(Outcome::Failed(what));
                } else {
                    actions.push(Action::Warn(format!(
                        "{what}; the run goes on and their estimates count as lost"
                    )));
                }
            }
            Status::Waiting {
                shard,
                silent,
                more,
            } => {
                if silent.is_empty() {
                    self.silent.remove(&shard);
                } else {
                    self.silent.insert(shard, (silent, more));
                }
            }
            Status::Progress { tick } if role == self.lead => {
                self.last_tick = tick;
                actions.push(Action::Progress { tick });
                if !self.sampled && tick >= self.sample_at {
                    self.sampled = true;
                    actions.push(Action::SampleResources { tick });
                }
            }
            Status::Done if role == self.lead && !self.lead_done() => {
                self.phase = Phase::Finishing { since: now };
            }
            Status::Inject { fault, .. } if role == Role::Monitor => {
                self.inject(fault, now, actions);
            }
            status @ (Status::Rejected { .. }
            | Status::HostRejected { .. }
            | Status::HostRobotsRejected { .. }) => actions.extend(rejected(role, status)),
            // A process that stalls is alive but holds up the run: the run ends with exit 1
            // and a partial report naming it.
            Status::Stalled {
                role: stalled,
                tick,
                waited_ms,
            } if !self.lead_done() => {
                self.outcome = Some(Outcome::Failed(format!(
                    "{stalled} stalled: no answer for tick {tick} in {:.1} s (seen by the {role})",
                    waited_ms as f64 / 1000.0
                )));
            }
            _ => {}
        }
    }
}

/// What a shard's or the gateway's `rejected` line (sent as it ends, so possibly while the
/// run stops) asks.
fn rejected(role: Role, status: Status) -> Option<Action> {
    match (role, status) {
        (
            Role::Gateway,
            Status::HostRejected {
                share,
                reason,
                count,
            },
        ) => Some(Action::HostRejected {
            share,
            reason,
            count,
        }),
        (
            Role::Gateway,
            Status::HostRobotsRejected {
                share,
                reason,
                count,
            },
        ) => Some(Action::HostRobotsRejected {
            share,
            reason,
            count,
        }),
        (
            Role::Shard(_) | Role::Gateway,
            Status::Rejected {
                robot,
                reason,
                count,
            },
        ) => Some(Action::Rejected {
            robot,
            reason,
            count,
        }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn secs(s: u64) -> Duration {
        Duration::from_secs(s)
    }

    fn life(restart: bool) -> Lifecycle {
        Lifecycle::new(true, 300, Duration::from_secs(60), restart, false, &[])
    }

    fn died(role: Role) -> Event {
        Event::Exited {
            role,
            pid: 42,
            success: false,
            how: "was killed by signal 9".into(),
        }
    }

    fn inject(fault: Fault) -> Event {
        Event::Status(Role::Monitor, Status::Inject { fault, tick: 0 })
    }

    #[test]
    fn a_fault_from_the_page_is_done_only_while_running_and_a_stop_ends_on_time() {
        let mut l = life(false);
        // While the robots connect: refused, said why.
        let early = l.on(inject(Fault::Kill { robot: 1 }), secs(1));
        assert!(
            matches!(&early[..], [Action::Warn(w)] if w.contains("not running")),
            "{early:?}"
        );
        l.on(
            Event::Status(Role::Monitor, Status::Connected { robots: 45 }),
            secs(2),
        );
        l.on(
            Event::Status(Role::Monitor, Status::Progress { tick: 9 }),
            secs(3),
        );
        // A kill at the last complete tick; a stop of 2.5 s, let go 2.5 s later.
        assert_eq!(
            l.on(inject(Fault::Kill { robot: 1 }), secs(4)),
            vec![Action::Inject {
                fault: Fault::Kill { robot: 1 },
                tick: 9
            }]
        );
        let stop = Fault::Stop { robot: 2, ms: 2500 };
        assert_eq!(
            l.on(inject(stop), secs(5)),
            vec![Action::Inject {
                fault: stop,
                tick: 9
            }]
        );
        assert!(l.on(Event::Idle, Duration::from_millis(7400)).is_empty());
        assert_eq!(
            l.on(Event::Idle, Duration::from_millis(7500)),
            vec![Action::Continue { robot: 2 }]
        );
        assert!(l.on(Event::Idle, secs(9)).is_empty(), "let go once");
        // A robot still stopped when the run ends is let go with it.
        l.on(
            inject(Fault::Stop {
                robot: 3,
                ms: 60_000,
            }),
            secs(10),
        );
        let end = l.on(Event::Signal(15), secs(11));
        assert_eq!(end, vec![Action::Continue { robot: 3 }]);
        // Only the monitor's line counts: another process cannot ask for one.
        let mut l = life(false);
        l.on(
            Event::Status(Role::Monitor, Status::Connected { robots: 45 }),
            secs(2),
        );
        let forged = Event::Status(
            Role::World,
            Status::Inject {
                fault: Fault::Kill { robot: 1 },
                tick: 0,
            },
        );
        assert!(l.on(forged, secs(3)).is_empty());
    }

    #[test]
    fn status_read_while_stopping_still_counts_the_leads_done_and_the_host() {
        let mut l = life(false);
        l.on(Event::Signal(2), secs(1));
        assert!(!l.lead_done());
        assert!(l.on_late_status(Role::World, Status::Done).is_empty());
        assert!(!l.lead_done());
        l.on_late_status(Role::Monitor, Status::Done);
        assert!(l.lead_done());
        assert_eq!(
            l.on_late_status(Role::Gateway, Status::HostLost { share: 0, tick: 4 }),
            vec![Action::HostLost { share: 0, tick: 4 }]
        );
        assert_eq!(l.outcome(), Some(&Outcome::Interrupted(2)));
    }

    #[test]
    fn a_robot_that_ends_with_code_0_before_the_run_starts_is_dead_and_said_so() {
        let mut l = life(false);
        let actions = l.on(
            Event::Exited {
                role: Role::Robot(3),
                pid: 9,
                success: true,
                how: "exited with code 0".into(),
            },
            secs(1),
        );
        assert_eq!(actions[0], Action::ReportDeadRobot { robot: 3, pid: 9 });
        assert!(
            actions
                .iter()
                .any(|a| matches!(a, Action::Warn(w) if w.contains("before the run started"))),
            "{actions:?}"
        );
        assert_eq!(l.outcome(), None);
    }

    #[test]
    fn every_dead_robot_is_reported_to_its_shard_but_only_the_first_ten_are_warned_about() {
        let mut l = life(false);
        let mut dead = 0;
        let mut warned = 0;
        for robot in 0..45 {
            let actions = l.on(
                Event::Exited {
                    role: Role::Robot(robot),
                    pid: 100 + robot as i32,
                    success: false,
                    how: "exited with code 1".into(),
                },
                secs(1),
            );
            dead += actions
                .iter()
                .filter(|a| matches!(a, Action::ReportDeadRobot { .. }))
                .count();
            warned += actions
                .iter()
                .filter(|a| matches!(a, Action::Warn(_)))
                .count();
        }
        assert_eq!((dead, warned), (45, 10));
        assert_eq!(l.unnamed_robot_warnings(), 35);
        assert!(l.outcome().is_none(), "dead robots do not end the run");
    }

    #[test]
    fn a_robot_ending_with_code_0_while_the_run_ticks_is_named_to_its_shard_without_a_warning() {
        let mut l = life(false).with_every_robot_here(3);
        l.on(
            Event::Status(Role::Monitor, Status::Connected { robots: 3 }),
            secs(1),
        );
        let exit_0 = |robot| Event::Exited {
            role: Role::Robot(robot),
            pid: 40 + robot as i32,
            success: true,
            how: "exited with code 0".into(),
        };
        // Its shard knows whether it left ticks unanswered (then they count as lost).
        let actions = l.on(exit_0(1), secs(2));
        assert_eq!(actions, [Action::ReportDeadRobot { robot: 1, pid: 41 }]);
        // Once the monitor is done, robots leave as they should: no news.
        l.on(Event::Status(Role::Monitor, Status::Done), secs(3));
        assert!(l.on(exit_0(2), secs(3)).is_empty());
        assert_eq!(l.outcome(), None);
    }

    #[test]
    fn a_run_whose_every_robot_has_ended_for_good_fails_naming_the_first_to_end() {
        let mut l = life(false).with_every_robot_here(3);
        let warned = |actions: &[Action]| actions.iter().any(|a| matches!(a, Action::Warn(_)));
        let actions = l.on(
            Event::Exited {
                role: Role::Robot(1),
                pid: 7,
                success: false,
                how: "exited with code 1".into(),
            },
            secs(1),
        );
        assert!(warned(&actions));
        // Ending with code 0 before its hello is dead too.
        l.on(
            Event::Exited {
                role: Role::Robot(0),
                pid: 8,
                success: true,
                how: "exited with code 0".into(),
            },
            secs(1),
        );
        assert_eq!(l.outcome(), None, "one robot is left");
        let actions = l.on(died(Role::Robot(2)), secs(2));
        assert!(
            actions.contains(&Action::ReportDeadRobot { robot: 2, pid: 42 }),
            "{actions:?}"
        );
        assert!(
            !warned(&actions),
            "the last one is not said to leave a run going on"
        );
        assert_eq!(
            l.outcome(),
            Some(&Outcome::Failed(
                "every robot's process has ended, so nothing is left to localize \
                 (the first: robot 1 exited with code 1)"
                    .into()
            ))
        );
    }

    #[test]
    fn robots_restarted_or_on_other_hosts_or_ending_after_the_run_do_not_fail_it() {
        // Restarted robots are not gone until their last restart is used up.
        let mut l = life(true).with_every_robot_here(1);
        for _ in 0..MAX_RESTARTS {
            l.on(died(Role::Robot(0)), secs(1));
            assert_eq!(l.outcome(), None);
        }
        l.on(died(Role::Robot(0)), secs(2));
        assert!(matches!(l.outcome(), Some(Outcome::Failed(_))));
        // Without every robot here (some on robots' hosts) the launcher cannot tell.
        let mut l = life(false);
        for robot in 0..45 {
            l.on(died(Role::Robot(robot)), secs(1));
        }
        assert_eq!(l.outcome(), None);
        // Once the monitor is done, robots that end change nothing.
        let mut l = life(false).with_every_robot_here(2);
        l.on(
            Event::Status(Role::Monitor, Status::Connected { robots: 2 }),
            secs(1),
        );
        l.on(Event::Status(Role::Monitor, Status::Done), secs(2));
        l.on(died(Role::Robot(0)), secs(2));
        l.on(died(Role::Robot(1)), secs(2));
        assert_eq!(l.outcome(), None);
    }

    #[test]
    fn a_stalled_process_ends_the_run_naming_it_and_who_saw_it() {
        let mut l = life(false);
        l.on(
            Event::Status(Role::Monitor, Status::Connected { robots: 3 }),
            secs(1),
        );
        l.on(
            Event::Status(
                Role::Monitor,
                Status::Stalled {
                    role: "shard 2".into(),
                    tick: 17,
                    waited_ms: 15_000,
                },
            ),
            secs(20),
        );
        assert_eq!(
            l.outcome(),
            Some(&Outcome::Failed(
                "shard 2 stalled: no answer for tick 17 in 15.0 s (seen by the monitor)".into()
            ))
        );
    }

    #[test]
    fn a_dead_robot_is_reported_to_its_shard_and_the_run_goes_on() {
        let mut l = life(false);
        let actions = l.on(died(Role::Robot(7)), secs(0));
        assert_eq!(actions[0], Action::ReportDeadRobot { robot: 7, pid: 42 });
        assert!(
            !actions
                .iter()
                .any(|a| matches!(a, Action::RestartRobot { .. }))
        );
        assert_eq!(l.outcome(), None);
    }

    #[test]
    fn a_dead_robot_is_restarted_at_most_three_times() {
        let mut l = life(true);
        for n in 1..=MAX_RESTARTS {
            let actions = l.on(died(Role::Robot(3)), secs(0));
            assert!(actions.contains(&Action::RestartRobot {
                robot: 3,
                restart: n
            }));
        }
        let actions = l.on(died(Role::Robot(3)), secs(0));
        assert!(
            !actions
                .iter()
                .any(|a| matches!(a, Action::RestartRobot { .. }))
        );
        assert_eq!(l.restarts(3), MAX_RESTARTS);
        assert_eq!(l.outcome(), None);
    }

    #[test]
    fn a_dead_world_monitor_shard_or_gateway_fails_the_run_naming_it() {
        for role in [Role::World, Role::Monitor, Role::Shard(2), Role::Gateway] {
            let mut l = life(true);
            l.on(died(role), secs(0));
            match l.outcome() {
                Some(Outcome::Failed(why)) => assert!(why.starts_with(&role.to_string()), "{why}"),
                other => panic!("{role}: {other:?}"),
            }
        }
    }

    #[test]
    fn a_signal_interrupts_and_nothing_after_it_changes_the_outcome() {
        let mut l = life(false);
        l.on(Event::Signal(15), secs(0));
        assert!(l.on(died(Role::World), secs(0)).is_empty());
        assert_eq!(l.outcome(), Some(&Outcome::Interrupted(15)));
    }

    #[test]
    fn a_run_that_never_connects_fails_after_the_timeout_and_not_before() {
        let mut l = life(false);
        l.on(Event::Idle, secs(59));
        assert_eq!(l.outcome(), None);
        l.on(Event::Idle, secs(61));
        assert!(matches!(l.outcome(), Some(Outcome::Failed(w)) if w.contains("connected")));

        let mut l = life(false);
        l.on(
            Event::Status(Role::Monitor, Status::Connected { robots: 45 }),
            secs(0),
        );
        l.on(Event::Idle, secs(600));
        assert_eq!(l.outcome(), None);
    }

    #[test]
    fn the_monitors_connection_count_is_shown_only_while_the_run_connects() {
        let mut l = life(false);
        let a = l.on(
            Event::Status(Role::Monitor, Status::Connecting { robots: 20, of: 45 }),
            secs(0),
        );
        assert_eq!(a, vec![Action::Connecting { robots: 20, of: 45 }]);
        l.on(
            Event::Status(Role::Monitor, Status::Connected { robots: 45 }),
            secs(1),
        );
        let late = l.on(
            Event::Status(Role::Monitor, Status::Connecting { robots: 44, of: 45 }),
            secs(2),
        );
        assert!(late.is_empty(), "{late:?}");
    }

    #[test]
    fn progress_samples_resources_once_and_done_completes_after_the_linger() {
        let mut l = life(false);
        l.on(
            Event::Status(Role::Monitor, Status::Connected { robots: 45 }),
            secs(0),
        );
        let a = l.on(
            Event::Status(Role::Monitor, Status::Progress { tick: 5 }),
            secs(0),
        );
        assert_eq!(a, vec![Action::Progress { tick: 5 }]);
        let a = l.on(
            Event::Status(Role::Monitor, Status::Progress { tick: 20 }),
            secs(0),
        );
        assert!(a.contains(&Action::SampleResources { tick: 20 }));
        let a = l.on(
            Event::Status(Role::Monitor, Status::Progress { tick: 25 }),
            secs(0),
        );
        assert!(
            !a.iter()
                .any(|a| matches!(a, Action::SampleResources { .. }))
        );
        // Progress from anyone but the lead does not count.
        l.on(
            Event::Status(Role::World, Status::Progress { tick: 299 }),
            secs(0),
        );
        assert_eq!(l.last_tick(), 25);

        l.on(Event::Status(Role::Monitor, Status::Done), secs(10));
        // A robot or a shard that dies now changes nothing.
        assert!(l.on(died(Role::Robot(1)), secs(10)).is_empty());
        assert!(l.on(died(Role::Shard(0)), secs(10)).is_empty());
        assert_eq!(l.outcome(), None);
        l.on(Event::Idle, secs(11));
        assert_eq!(l.outcome(), None);
        l.on(Event::Idle, secs(13));
        assert_eq!(l.outcome(), Some(&Outcome::Completed));
    }

    #[test]
    fn everyone_exiting_before_the_lead_is_done_is_a_failure() {
        let mut l = life(false);
        l.all_exited();
        assert!(matches!(l.outcome(), Some(Outcome::Failed(w)) if w.contains("monitor")));
        let mut l = life(false);
        l.on(Event::Status(Role::Monitor, Status::Done), secs(0));
        l.all_exited();
        assert_eq!(l.outcome(), Some(&Outcome::Completed));
    }

    /// A run's host whose robots' hosts run 15..29 and 30..44.
    fn with_two_shares(connect_timeout_s: u64, stop_on_host_loss: bool) -> Lifecycle {
        let shares = ["15..29".to_string(), "30..44".to_string()];
        Lifecycle::new(
            true,
            300,
            Duration::from_secs(connect_timeout_s),
            false,
            stop_on_host_loss,
            &shares,
        )
    }

    #[test]
    fn a_lost_host_warns_or_fails_the_run_as_asked() {
        let mut l = with_two_shares(60, false);
        l.on(
            Event::Status(
                Role::Gateway,
                Status::HostJoined {
                    name: "lab3".into(),
                    share: 1,
                },
            ),
            secs(0),
        );
        let a = l.on(
            Event::Status(Role::Gateway, Status::HostLost { share: 1, tick: 17 }),
            secs(0),
        );
        assert!(a.contains(&Action::HostLost { share: 1, tick: 17 }));
        assert!(
            a.iter().any(
                |a| matches!(a, Action::Warn(w) if w.contains("lab3") && w.contains("30..44"))
            )
        );
        assert_eq!(l.outcome(), None);

        let mut l = with_two_shares(60, true);
        l.on(
            Event::Status(Role::Gateway, Status::HostLost { share: 0, tick: 17 }),
            secs(0),
        );
        assert!(matches!(l.outcome(), Some(Outcome::Failed(w)) if w.contains("15..29")));
    }

    #[test]
    fn hosts_that_never_joined_are_named_when_the_connect_timeout_passes() {
        let mut l = with_two_shares(5, false);
        l.on(
            Event::Status(
                Role::Gateway,
                Status::HostJoined {
                    name: "lab1".into(),
                    share: 0,
                },
            ),
            secs(1),
        );
        l.on(Event::Idle, secs(6));
        match l.outcome() {
            Some(Outcome::HostsMissing(w)) => {
                assert!(w.contains("robots 30..44") && !w.contains("15..29"), "{w}")
            }
            other => panic!("{other:?}"),
        }
        // Every host there, robots missing: an ordinary failure.
        let mut l = Lifecycle::new(true, 300, Duration::from_secs(5), false, false, &[]);
        l.on(Event::Idle, secs(6));
        assert!(matches!(l.outcome(), Some(Outcome::Failed(_))));
    }

    #[test]
    fn a_robots_host_is_led_by_its_gateway_and_needs_no_connection() {
        let mut l = Lifecycle::new(false, 300, Duration::from_secs(1), false, false, &[]);
        l.on(Event::Idle, secs(100));
        assert_eq!(l.outcome(), None);
        l.on(
            Event::Status(Role::Gateway, Status::Progress { tick: 9 }),
            secs(0),
        );
        assert_eq!(l.last_tick(), 9);
        l.on(Event::Status(Role::Gateway, Status::Done), secs(0));
        assert!(l.lead_done());
    }
}
