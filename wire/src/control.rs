//! The control plane between a launcher and the processes it started: one JSON object per
//! line, [`Status`] on a process's stdout, [`Control`] on a shard's stdin. Data never
//! travels here; only what the supervisor needs to know and to say.

use serde::{Deserialize, Serialize, de::DeserializeOwned};

impl Status {
    /// How many silent robots a [`Status::Waiting`] names.
    pub const SILENT_NAMED: usize = 10;
}

/// How a process's run loop ended when nothing failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ending {
    /// It did its part of the run to the last tick.
    Completed,
    /// A stop signal (SIGINT, SIGTERM or SIGHUP) ended it first.
    Interrupted,
}

/// What a process tells its launcher.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "status")]
pub enum Status {
    /// Ports are up.
    Ready,
    /// (monitor, while the robots connect, when the count grows) robots that have said
    /// hello so far.
    Connecting {
        /// Robots connected so far.
        robots: u32,
        /// Robots of the run.
        of: u32,
    },
    /// (monitor) every robot said hello.
    Connected {
        /// Robots connected.
        robots: u32,
    },
    /// (shard, while its robots connect, about once a second) the robots of shard `shard`
    /// that have not said hello yet: the first [`Status::SILENT_NAMED`] of them, and how
    /// many more.
    Waiting {
        /// The shard.
        shard: u32,
        /// Robots without a hello, the first ones.
        silent: Vec<u32>,
        /// How many more there are.
        more: u32,
    },
    /// (monitor, or a robots' host's gateway) every tick up to this one is complete.
    Progress {
        /// The last complete tick.
        tick: u32,
    },
    /// Finished its work and wrote its output.
    Done,
    /// (gateway) the robots' host of this name joined over the link to run share `share`
    /// (an index into the gateway spec's `hosts`).
    HostJoined {
        /// The host's name.
        name: String,
        /// Its share of the swarm.
        share: u32,
    },
    /// (gateway) the robots' host of share `share` is gone; its robots' estimates are
    /// missing from this tick.
    HostLost {
        /// Its share of the swarm.
        share: u32,
        /// First tick without their estimates.
        tick: u32,
    },
    /// (shard, as it ends) estimates of robot `robot` it rejected for `reason`.
    Rejected {
        /// The robot.
        robot: u32,
        /// Why.
        reason: crate::checks::Rejection,
        /// How many.
        count: u64,
    },
    /// (gateway, as it ends) messages from the robots' host of share `share` it rejected
    /// for `reason` (a batch that does not decode, names a shard or robot not the host's,
    /// a tick not sent or already answered).
    HostRejected {
        /// The host's share of the swarm.
        share: u32,
        /// Why, in words of one kind (`malformed-batch`, `not-its-shard`, ...).
        reason: String,
        /// How many.
        count: u64,
    },
    /// (gateway, as it ends) messages of the robots of share `share` that its host's shards
    /// rejected for `reason` and that answered no tick (a duplicate, a tick never sent,
    /// another robot's index, a flood), as the host's batches counted them.
    HostRobotsRejected {
        /// The host's share of the swarm.
        share: u32,
        /// Why.
        reason: crate::checks::Rejection,
        /// How many.
        count: u64,
    },
    /// (monitor, from its live page) a fault to inject: the launcher does it as a shell
    /// would (a signal to the robot's process), and the run counts what follows as it
    /// counts any such fault.
    Inject {
        /// What to do.
        fault: Fault,
        /// The last complete tick when the page asked.
        tick: u32,
    },
    /// Another process of the run stopped answering within its deadline (see
    /// [`crate::deadline`]): `world`, `monitor` or `shard K`.
    Stalled {
        /// The process that stalled.
        role: String,
        /// The tick it was to answer.
        tick: u32,
        /// Milliseconds waited for it (active time).
        waited_ms: u64,
    },
}

/// A fault a live page may inject into a running run (through the monitor's status line
/// to the launcher, which signals the robot's process).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "fault")]
pub enum Fault {
    /// SIGKILL to robot `robot`'s process: it is dead, and restarted where the run says.
    Kill {
        /// The robot's index in the swarm.
        robot: u32,
    },
    /// SIGSTOP to robot `robot`'s process, and SIGCONT `ms` milliseconds later: it misses
    /// the ticks it sleeps through, as a hung robot would.
    Stop {
        /// The robot's index in the swarm.
        robot: u32,
        /// How long it stays stopped, 100 ms to [`Fault::MAX_STOP_MS`].
        ms: u32,
    },
    /// Cut the link to the robots' host of share `share` (an index into the gateway
    /// spec's `hosts`): the run's gateway sends it nothing more and takes nothing more
    /// from it, and counts it lost at once, as it does a host whose link went down.
    CutHost {
        /// The host's share of the swarm.
        share: u32,
    },
}

impl Fault {
    /// The shortest stop, milliseconds.
    pub const MIN_STOP_MS: u32 = 100;
    /// The longest stop, milliseconds (ten minutes).
    pub const MAX_STOP_MS: u32 = 600_000;

    /// The robot it is done to (none for a host's link).
    pub fn robot(&self) -> Option<u32> {
        match self {
            Fault::Kill { robot } | Fault::Stop { robot, .. } => Some(*robot),
            Fault::CutHost { .. } => None,
        }
    }

    /// What is wrong with it for a swarm of `robots` with `hosts` robots' hosts, naming
    /// the field.
    pub fn check(&self, robots: u32, hosts: u32) -> Result<(), String> {
        match self {
            Fault::Kill { robot } | Fault::Stop { robot, .. } if *robot >= robots => Err(format!(
                "robot: {robot} is not a robot of this run (0 to {})",
                robots.saturating_sub(1)
            )),
            Fault::Stop { ms, .. } if !(Self::MIN_STOP_MS..=Self::MAX_STOP_MS).contains(ms) => {
                Err(format!(
                    "seconds: {} is not within {}..={}",
                    f64::from(*ms) / 1000.0,
                    f64::from(Self::MIN_STOP_MS) / 1000.0,
                    f64::from(Self::MAX_STOP_MS) / 1000.0
                ))
            }
            Fault::CutHost { share } if *share >= hosts => Err(if hosts == 0 {
                format!("share: {share}: this run has no robots' hosts")
            } else {
                format!(
                    "share: {share} is not a robots' host of this run (0 to {})",
                    hosts - 1
                )
            }),
            _ => Ok(()),
        }
    }
}

impl std::fmt::Display for Fault {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Fault::Kill { robot } => write!(f, "kill robot {robot}"),
            Fault::Stop { robot, ms } => {
                write!(f, "stop robot {robot} for {} s", f64::from(*ms) / 1000.0)
            }
            Fault::CutHost { share } => write!(f, "cut the link of robots' host {share}"),
        }
    }
}

/// What a launcher tells a shard (or the run's gateway: [`Control::CutHost`]).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "control")]
pub enum Control {
    /// (gateway) cut the link to the robots' host of share `share` ([`Fault::CutHost`]).
    CutHost {
        /// The host's share of the swarm.
        share: u32,
    },
    /// The process `pid` of robot `robot` is gone: stand in for it from now on (unless a
    /// newer process of the robot has already said hello).
    RobotDead {
        /// The robot's index in the swarm.
        robot: u32,
        /// The process that died.
        pid: u32,
    },
}

/// The line that carries `message` (no newline).
pub fn line<T: Serialize>(message: &T) -> String {
    serde_json::to_string(message).expect("control messages are plain data")
}

/// The message a line carries, or `None` for anything else (a stray line is ignored, never
/// mistaken for a message).
pub fn parse<T: DeserializeOwned>(line: &str) -> Option<T> {
    serde_json::from_str(line.trim()).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_and_control_lines_round_trip_and_strays_are_ignored() {
        for s in [
            Status::Ready,
            Status::Connecting { robots: 20, of: 45 },
            Status::Connected { robots: 45 },
            Status::Progress { tick: 300 },
            Status::Done,
            Status::HostJoined {
                name: "lab-2".into(),
                share: 1,
            },
            Status::HostLost { share: 1, tick: 17 },
            Status::Stalled {
                role: "shard 3".into(),
                tick: 9,
                waited_ms: 15_000,
            },
            Status::Inject {
                fault: Fault::Kill { robot: 7 },
                tick: 40,
            },
            Status::Inject {
                fault: Fault::Stop { robot: 2, ms: 2500 },
                tick: 41,
            },
        ] {
            assert_eq!(parse::<Status>(&line(&s)), Some(s));
        }
        let c = Control::RobotDead { robot: 3, pid: 99 };
        assert_eq!(parse::<Control>(&line(&c)), Some(c));
        let c = Control::CutHost { share: 1 };
        assert_eq!(parse::<Control>(&line(&c)), Some(c));
        assert_eq!(parse::<Status>("progress 7"), None);
        assert_eq!(parse::<Status>(r#"{"status":"progress","tick":"x"}"#), None);
        assert_eq!(parse::<Control>(&line(&Status::Done)), None);
    }

    #[test]
    fn a_fault_names_the_field_it_gets_wrong() {
        assert_eq!(Fault::Kill { robot: 44 }.check(45, 0), Ok(()));
        let e = Fault::Kill { robot: 45 }.check(45, 0).unwrap_err();
        assert!(
            e.starts_with("robot: 45 is not a robot of this run (0 to 44)"),
            "{e}"
        );
        let e = Fault::Stop { robot: 1, ms: 50 }.check(45, 0).unwrap_err();
        assert!(
            e.starts_with("seconds: 0.05 is not within 0.1..=600"),
            "{e}"
        );
        assert!(
            Fault::Stop {
                robot: 1,
                ms: 600_001
            }
            .check(45, 0)
            .is_err()
        );
        assert_eq!(
            Fault::Stop { robot: 1, ms: 2500 }.to_string(),
            "stop robot 1 for 2.5 s"
        );
        assert_eq!(Fault::CutHost { share: 1 }.check(45, 2), Ok(()));
        let e = Fault::CutHost { share: 2 }.check(45, 2).unwrap_err();
        assert!(
            e.starts_with("share: 2 is not a robots' host of this run (0 to 1)"),
            "{e}"
        );
        let e = Fault::CutHost { share: 0 }.check(45, 0).unwrap_err();
        assert!(
            e.starts_with("share: 0: this run has no robots' hosts"),
            "{e}"
        );
    }
}
