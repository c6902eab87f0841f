//! A robot's bell: what its shard wakes it through in lockstep, a futex word in a
//! shared-memory segment that iceoryx2's storage layer creates for that robot alone.
//!
//! A wake-up through a robot's iceoryx2 event service is a Unix datagram: the shard's
//! `sendto` allocates, charges and queues a socket buffer, and the robot takes it with a
//! `poll` and a `recvfrom` or two and frees it. Through the bell it is one `futex` call on
//! each side and no buffer. The observation the wake-up carries (event id 1 or 2 on the
//! event service) is a counter in the same segment.
//!
//! The other events (the run is over, subscribe, read samples, still here:
//! [`swarm_wire::settings::robot_wake`]) are bits of the bell's `events` word, set with a
//! ring. A robot program also gets them on its event service's listener, and reads the bits
//! as "look at your listener", so it blocks on its bell alone; robots without a bell
//! (windowed runs) or that do not open it (Python robots) are woken through the event
//! service as before, and so is a program whose process has not opened its bell yet
//! ([`BellState::waiter`]). A built-in robot in lockstep has no event service at all: its
//! bell is its only wake-up, and the bits wait there for its process whenever it comes.
//!
//! A robot maps only its own bell, which its shard creates and removes. A sandboxed robot
//! program's bell is in its own namespace (its `/dev/shm`, see [`crate::namespace`]). The
//! shard reads two things from a bell: `waiter`, which only says whether to ring it, and
//! the robot's answer slot (`crate::answer`), whose reader never waits on what the robot
//! wrote and whose answers are checked like any other; so what a program writes into its
//! bell reaches no one else. The segment carries the run's prefix, so the launcher's clean-up
//! removes it with the rest of a run that crashed.

use std::cell::Cell;
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::Duration;

use iceoryx2::prelude::{FileName, SemanticString, ZeroCopySend};
use iceoryx2_bb_posix::file::AccessMode;
use iceoryx2_cal::dynamic_storage::posix_shared_memory::{Builder, Configuration, Storage};
use iceoryx2_cal::dynamic_storage::{DynamicStorage, DynamicStorageBuilder};
use iceoryx2_cal::named_concept::{NamedConceptBuilder, NamedConceptConfiguration};
use rustix::thread::futex;
use swarm_wire::EstimateMsg;

use crate::answer::AnswerSlot;
use crate::namespace::Namespace;
use crate::{Result, err};

/// The bell's shared state.
#[derive(Debug, Default)]
#[repr(C)]
pub struct BellState {
    /// The futex word: the number of rings so far (wrapping).
    rings: AtomicU32,
    /// Observations carried and not yet taken: how many with no contact in the low 16 bits,
    /// how many with a contact in the high 16 (in lockstep at most one is ever waiting).
    carried: AtomicU32,
    /// The events the shard raised since the robot last looked, bit `1 << id` for each id of
    /// [`swarm_wire::settings::robot_wake`] but the carried observations: non-zero means
    /// "look at your listener" to a robot that has one, and is the only way those events
    /// reach a built-in robot in lockstep, which has none.
    events: AtomicU32,
    /// The process id of the robot process that waits on this bell; 0 until one does.
    /// Its shard wakes the robot through its event service until then.
    waiter: AtomicU32,
    /// The robot's newest answer, if it answers here (`crate::answer`).
    answer: AnswerSlot,
    /// The process id of the shard that made the bell: how a robot that has nothing else
    /// of its shard's (a built-in robot in lockstep, `crate::robot`) finds out whether
    /// its shard is still there. After the answer slot, so that the slot's place in the
    /// segment is what it was.
    shard: AtomicU32,
}

// SAFETY: five plain atomics and an answer slot (itself `ZeroCopySend`), no pointers:
// valid at any address in any process.
unsafe impl ZeroCopySend for BellState {}

/// Carried observations with a contact count in the high half of [`BellState::carried`].
const CONTACT: u32 = 1 << 16;

fn storage_name(robot: u32) -> Result<FileName> {
    FileName::new(format!("bell_{robot}").as_bytes()).map_err(|e| err("bell name", e))
}

/// Bells live in the namespace of their robot's services: the run's, or a sandboxed robot
/// program's own (whose segments its shard reaches by a route, see [`crate::namespace`]).
fn config(namespace: &Namespace) -> Result<Configuration<BellState>> {
    let prefix = FileName::new(namespace.prefix.as_bytes()).map_err(|e| err("bell prefix", e))?;
    Ok(Configuration::default().prefix(&prefix))
}

/// The bell of one robot, mapped.
#[derive(Debug)]
struct Mapped {
    storage: Storage<BellState>,
}

impl Mapped {
    fn state(&self) -> &BellState {
        self.storage.get()
    }
}

/// The shard's side of a robot's bell: it creates the segment and removes it when dropped.
#[derive(Debug)]
pub(crate) struct BellRinger {
    bell: Mapped,
}

impl BellRinger {
    /// Creates robot `robot`'s bell in `namespace` (replacing one a crashed shard left).
    pub(crate) fn create(namespace: &Namespace, robot: u32) -> Result<Self> {
        let name = storage_name(robot)?;
        let config = config(namespace)?;
        let storage =
            crate::segment::create_replacing(&name, &config, &format!("bell of robot {robot}"))?;
        let bell = Mapped { storage };
        bell.state()
            .shard
            .store(std::process::id(), Ordering::Release);
        Ok(Self { bell })
    }

    /// Whether a robot process waits on this bell (then wake it through the bell).
    pub(crate) fn has_waiter(&self) -> bool {
        self.bell.state().waiter.load(Ordering::Acquire) != 0
    }

    /// The robot's newest answer in its slot, if one is whole (see `crate::answer`).
    pub(crate) fn answer(&self) -> Option<EstimateMsg> {
        self.bell.state().answer.read()
    }

    /// Rings with the next tick's observation `collided` (0 or 1).
    pub(crate) fn carry(&self, collided: u8) {
        let add = if collided == 0 { 1 } else { CONTACT };
        self.bell.state().carried.fetch_add(add, Ordering::AcqRel);
        self.ring();
    }

    /// Rings with event `id` (see [`BellState::events`]).
    pub(crate) fn raise(&self, id: usize) {
        self.bell.state().events.fetch_or(1 << id, Ordering::AcqRel);
        self.ring();
    }

    fn ring(&self) {
        let rings = &self.bell.state().rings;
        rings.fetch_add(1, Ordering::AcqRel);
        // Not `FUTEX_PRIVATE`: the one waiter, the robot, is another process.
        let _ = futex::wake(rings, futex::Flags::empty(), 1);
    }
}

/// What a robot found on its bell after a wait.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Rung {
    /// The bell rang since the last wait.
    pub rung: bool,
    /// Observations carried: how many with no contact and how many with one.
    pub carried: [u64; 2],
    /// The events raised since the last look, bit `1 << id` each (see [`BellState::events`]).
    pub events: u32,
}

/// The robot's side of its bell.
#[derive(Debug)]
pub(crate) struct BellWaiter {
    bell: Mapped,
    /// The ring count the robot last saw.
    seen: Cell<u32>,
}

impl BellWaiter {
    /// Opens robot `robot`'s bell in `namespace` and says this process waits on it; `None`
    /// if its shard made none.
    pub(crate) fn open(namespace: &Namespace, robot: u32) -> Option<Self> {
        let storage = Builder::<BellState>::new(&storage_name(robot).ok()?)
            .config(&config(namespace).ok()?)
            .open(AccessMode::ReadWrite)
            .ok()?;
        let bell = Mapped { storage };
        let state = bell.state();
        let seen = state.rings.load(Ordering::Acquire);
        state.waiter.store(std::process::id(), Ordering::Release);
        // What a robot's earlier process left untaken was for that process: its shard
        // carries nothing to this one before its hello.
        state.carried.store(0, Ordering::Release);
        Some(Self {
            bell,
            seen: Cell::new(seen),
        })
    }

    /// The process id of the shard that made this bell.
    pub(crate) fn shard(&self) -> u32 {
        self.bell.state().shard.load(Ordering::Acquire)
    }

    /// Replaces this robot's answer in its slot (see `crate::answer`).
    pub(crate) fn answer(&self, answer: &EstimateMsg) {
        self.bell.state().answer.write(answer);
    }

    /// Blocks until the bell rings or `timeout` passes (or a signal comes), then takes what
    /// it carried.
    pub(crate) fn wait(&self, timeout: Duration) -> Rung {
        let state = self.bell.state();
        let seen = self.seen.get();
        // Events raised before this process opened its bell rang no one: they do not wait.
        if state.rings.load(Ordering::Acquire) == seen && state.events.load(Ordering::Acquire) == 0
        {
            let timeout = rustix::time::Timespec {
                tv_sec: timeout.as_secs().min(i32::MAX as u64) as i64,
                tv_nsec: i64::from(timeout.subsec_nanos()),
            };
            // Woken, timed out, interrupted or already rung: the look at the word below
            // tells which.
            let _ = futex::wait(&state.rings, futex::Flags::empty(), seen, Some(&timeout));
        }
        let now = state.rings.load(Ordering::Acquire);
        self.seen.set(now);
        let carried = state.carried.swap(0, Ordering::AcqRel);
        Rung {
            rung: now != seen,
            carried: [u64::from(carried % CONTACT), u64::from(carried / CONTACT)],
            events: state.events.swap(0, Ordering::AcqRel),
        }
    }
}

impl Drop for BellWaiter {
    fn drop(&mut self) {
        let _ = self.bell.state().waiter.compare_exchange(
            std::process::id(),
            0,
            Ordering::AcqRel,
            Ordering::Acquire,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run_id(name: &str) -> String {
        format!("belltest{}{name}", std::process::id())
    }

    /// The layout `docs/robot-protocol.md` gives a robot program of another language (and
    /// `examples/hostile_robot.rs` scribbles on).
    #[test]
    fn the_answer_slot_follows_the_four_words_and_its_estimate_is_8_aligned() {
        assert_eq!(std::mem::offset_of!(BellState, answer), 16);
        assert_eq!(crate::answer::ESTIMATE_OFFSET, 8);
        assert_eq!(
            std::mem::offset_of!(BellState, shard),
            16 + std::mem::size_of::<AnswerSlot>(),
            "the shard's process id comes after the slot"
        );
    }

    #[test]
    fn a_waiter_learns_which_process_made_its_bell() {
        let run = run_id("shardpid");
        let _ringer = BellRinger::create(&Namespace::of_run(&run), 2).unwrap();
        let waiter = BellWaiter::open(&Namespace::of_run(&run), 2).expect("a bell");
        assert_eq!(waiter.shard(), std::process::id());
    }

    #[test]
    fn a_carried_observation_reaches_the_waiter_in_one_ring() {
        let run = run_id("carry");
        let ringer = BellRinger::create(&Namespace::of_run(&run), 7).unwrap();
        assert!(!ringer.has_waiter());
        let waiter = BellWaiter::open(&Namespace::of_run(&run), 7).expect("the shard made it");
        assert!(ringer.has_waiter());
        ringer.carry(1);
        let rung = waiter.wait(Duration::from_secs(5));
        assert_eq!(
            rung,
            Rung {
                rung: true,
                carried: [0, 1],
                events: 0
            }
        );
        ringer.carry(0);
        ringer.raise(3);
        ringer.raise(5);
        let rung = waiter.wait(Duration::from_secs(5));
        assert_eq!(rung.carried, [1, 0]);
        assert_eq!(rung.events, 1 << 3 | 1 << 5, "each event its own bit");
        assert_eq!(
            waiter.wait(Duration::from_millis(1)).events,
            0,
            "taken once"
        );
    }

    #[test]
    fn events_raised_before_a_process_opens_its_bell_wait_there_for_it() {
        let run = run_id("early");
        let ringer = BellRinger::create(&Namespace::of_run(&run), 4).unwrap();
        ringer.raise(4);
        let waiter = BellWaiter::open(&Namespace::of_run(&run), 4).unwrap();
        let started = std::time::Instant::now();
        assert_eq!(waiter.wait(Duration::from_secs(120)).events, 1 << 4);
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "the wait blocked on an event that was already there"
        );
    }

    #[test]
    fn what_a_dead_process_left_on_its_bell_is_not_taken_by_the_next_one() {
        let run = run_id("next");
        let ringer = BellRinger::create(&Namespace::of_run(&run), 2).unwrap();
        // A process that dies (nothing of it is dropped) before it takes its observation.
        std::mem::forget(BellWaiter::open(&Namespace::of_run(&run), 2).unwrap());
        ringer.carry(1);
        let next = BellWaiter::open(&Namespace::of_run(&run), 2).unwrap();
        assert_eq!(next.wait(Duration::from_millis(1)).carried, [0, 0]);
        ringer.carry(0);
        assert_eq!(next.wait(Duration::from_secs(5)).carried, [1, 0]);
    }

    #[test]
    fn a_wait_on_a_silent_bell_times_out_with_nothing() {
        let run = run_id("silent");
        let _ringer = BellRinger::create(&Namespace::of_run(&run), 0).unwrap();
        let waiter = BellWaiter::open(&Namespace::of_run(&run), 0).unwrap();
        let started = std::time::Instant::now();
        assert_eq!(waiter.wait(Duration::from_millis(30)), Rung::default());
        assert!(started.elapsed() >= Duration::from_millis(30));
    }

    #[test]
    fn no_bell_opens_where_its_shard_made_none_and_a_dropped_ringer_removes_it() {
        let run = run_id("none");
        assert!(BellWaiter::open(&Namespace::of_run(&run), 3).is_none());
        let ringer = BellRinger::create(&Namespace::of_run(&run), 3).unwrap();
        drop(ringer);
        assert!(BellWaiter::open(&Namespace::of_run(&run), 3).is_none());
        assert!(crate::cleanup::run_files(&run).is_empty());
    }

    #[test]
    fn a_ring_wakes_a_waiter_blocked_in_another_process() {
        let run = run_id("fork");
        let ringer = BellRinger::create(&Namespace::of_run(&run), 1).unwrap();
        // SAFETY: the child only waits on the bell and leaves with _exit.
        let pid = unsafe { libc::fork() };
        assert!(pid >= 0);
        if pid == 0 {
            let code = match BellWaiter::open(&Namespace::of_run(&run), 1) {
                Some(w) => {
                    let rung = w.wait(Duration::from_secs(10));
                    i32::from(rung.carried != [1, 0])
                }
                None => 2,
            };
            // SAFETY: leaves the forked child without running the test harness' exit.
            unsafe { libc::_exit(code) };
        }
        while !ringer.has_waiter() {
            std::thread::sleep(Duration::from_millis(1));
        }
        // Give the child time to block in the futex.
        std::thread::sleep(Duration::from_millis(50));
        ringer.carry(0);
        let mut status = 0;
        // SAFETY: waits for our own child.
        unsafe { libc::waitpid(pid, &mut status, 0) };
        assert!(libc::WIFEXITED(status));
        assert_eq!(libc::WEXITSTATUS(status), 0);
    }
}
