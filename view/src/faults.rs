//! Faults a live page injects: the page posts a [`FaultRequest`] (`POST /fault`), the
//! monitor takes the queued ones each time it looks and hands them to the launcher on its
//! status line, and the launcher signals the robot's process as a shell would. The desk
//! also keeps what was asked and when, for the page's timeline.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

use serde::{Deserialize, Serialize};
use swarm_wire::control::Fault;

/// What the page may ask for (the JSON body of `POST /fault`).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(tag = "fault", rename_all = "kebab-case", deny_unknown_fields)]
pub enum FaultRequest {
    /// SIGKILL to the robot's process.
    Kill {
        /// The robot's index.
        robot: u32,
    },
    /// SIGSTOP to the robot's process, SIGCONT `seconds` later.
    Stop {
        /// The robot's index.
        robot: u32,
        /// How long it stays stopped.
        seconds: f64,
    },
    /// Cut the link to a robots' host.
    CutHost {
        /// The host's share of the swarm (its index among the run's robots' hosts).
        share: u32,
    },
}

impl FaultRequest {
    /// The fault asked for in a swarm of `robots` with `hosts` robots' hosts, or what is
    /// wrong with it (naming the field).
    pub fn fault(self, robots: u32, hosts: u32) -> Result<Fault, String> {
        let fault = match self {
            FaultRequest::Kill { robot } => Fault::Kill { robot },
            FaultRequest::Stop { robot, seconds } => {
                if !seconds.is_finite() || seconds <= 0.0 {
                    return Err(format!("seconds: {seconds} is not a positive duration"));
                }
                let ms = (seconds * 1000.0).round().min(f64::from(u32::MAX)) as u32;
                Fault::Stop { robot, ms }
            }
            FaultRequest::CutHost { share } => Fault::CutHost { share },
        };
        fault.check(robots, hosts)?;
        Ok(fault)
    }
}

/// A fault handed on, and the tick it was handed on at.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Asked {
    /// The last complete tick when the monitor handed it on.
    pub tick: u32,
    /// In words (`kill robot 7`).
    pub what: String,
    /// The fault.
    pub fault: Fault,
}

#[derive(Debug, Default)]
struct Desk {
    queued: Vec<Fault>,
    asked: Vec<Asked>,
}

/// Faults the page asked for: queued by the server's thread, taken by the monitor.
#[derive(Debug)]
pub struct FaultDesk {
    robots: u32,
    hosts: u32,
    /// Whether a fault waits: the monitor looks at this every pass of its loop, and takes
    /// the lock only when it says so.
    queued: AtomicBool,
    desk: Mutex<Desk>,
}

/// At most this many faults wait for the monitor; more are refused (a page that floods).
pub const MAX_QUEUED: usize = 64;

impl FaultDesk {
    /// A desk for a swarm of `robots` with `hosts` robots' hosts.
    pub fn new(robots: u32, hosts: u32) -> Self {
        Self {
            robots,
            hosts,
            queued: AtomicBool::new(false),
            desk: Mutex::new(Desk::default()),
        }
    }

    /// Queues `request` for the monitor, or says what is wrong with it.
    pub fn ask(&self, request: FaultRequest) -> Result<Fault, String> {
        let fault = request.fault(self.robots, self.hosts)?;
        let mut desk = self.desk.lock().expect("the fault desk is never poisoned");
        if desk.queued.len() >= MAX_QUEUED {
            return Err(format!(
                "{MAX_QUEUED} faults already wait for the run: try again in a moment"
            ));
        }
        desk.queued.push(fault);
        self.queued.store(true, Ordering::Release);
        Ok(fault)
    }

    /// (monitor) the faults queued since the last call, recorded as handed on at `tick`.
    pub fn take(&self, tick: u32) -> Vec<Fault> {
        if !self.queued.swap(false, Ordering::AcqRel) {
            return Vec::new();
        }
        let mut desk = self.desk.lock().expect("the fault desk is never poisoned");
        let taken = std::mem::take(&mut desk.queued);
        desk.asked.extend(taken.iter().map(|f| Asked {
            tick,
            what: f.to_string(),
            fault: *f,
        }));
        taken
    }

    /// Every fault handed on so far, the oldest first.
    pub fn asked(&self) -> Vec<Asked> {
        self.desk
            .lock()
            .expect("the fault desk is never poisoned")
            .asked
            .clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fault_asked_by_the_page_is_taken_once_and_remembered_with_its_tick() {
        let desk = FaultDesk::new(45, 1);
        assert_eq!(
            desk.ask(FaultRequest::Kill { robot: 7 }),
            Ok(Fault::Kill { robot: 7 })
        );
        let stop = FaultRequest::Stop {
            robot: 3,
            seconds: 2.5,
        };
        assert_eq!(desk.ask(stop), Ok(Fault::Stop { robot: 3, ms: 2500 }));
        assert_eq!(
            desk.ask(FaultRequest::CutHost { share: 0 }),
            Ok(Fault::CutHost { share: 0 })
        );
        assert_eq!(desk.take(12).len(), 3);
        assert!(desk.take(13).is_empty());
        let asked = desk.asked();
        assert_eq!(asked.len(), 3);
        assert_eq!(
            (asked[0].tick, asked[0].what.as_str()),
            (12, "kill robot 7")
        );
    }

    #[test]
    fn a_bad_fault_is_refused_naming_its_field_and_a_flood_is_bounded() {
        let desk = FaultDesk::new(45, 0);
        let e = desk.ask(FaultRequest::Kill { robot: 45 }).unwrap_err();
        assert!(e.starts_with("robot: "), "{e}");
        let e = desk.ask(FaultRequest::CutHost { share: 0 }).unwrap_err();
        assert!(e.starts_with("share: "), "{e}");
        for seconds in [0.0, -1.0, f64::NAN, 0.05, 601.0] {
            let e = desk
                .ask(FaultRequest::Stop { robot: 1, seconds })
                .unwrap_err();
            assert!(e.starts_with("seconds: "), "{seconds}: {e}");
        }
        for _ in 0..MAX_QUEUED {
            desk.ask(FaultRequest::Kill { robot: 1 }).unwrap();
        }
        assert!(desk.ask(FaultRequest::Kill { robot: 1 }).is_err());
        assert_eq!(desk.take(1).len(), MAX_QUEUED);
        assert!(desk.ask(FaultRequest::Kill { robot: 1 }).is_ok());
        let body: Result<FaultRequest, _> =
            serde_json::from_str(r#"{"fault":"kill","robot":1,"pid":1}"#);
        assert!(body.is_err(), "unknown fields are refused");
    }
}
