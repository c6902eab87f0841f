//! A shard's door: how robots wake their shard when they have answered, with no iceoryx2
//! node or service of theirs.
//!
//! A robot that wakes its shard through the shard's iceoryx2 event service needs a node
//! and that service opened, most of its start-up's system calls (a node is a directory,
//! a details file and three monitor files; a service its static config, a service tag, a
//! port tag, a segment and a socket). A sandboxed robot program cannot reach the shard's
//! listener at all (its services live in a namespace of its own, see
//! [`crate::namespace`]), and a wake-up service of its own costs a datagram, a `sendto` in
//! the robot and an `epoll` report and a `recvfrom` in the shard, for every robot and
//! every tick. The door gives both the same coalescing as the shard's listener, where a
//! shard woken once collects the answers of every robot that answered meanwhile:
//!
//! * a segment of 528 bytes holding a `pending` word and one bit per robot of the shard
//!   (iceoryx2's storage layer, as for the robots' bells), and
//! * a Unix datagram socket the shard reads,
//!
//! which built-in robots in lockstep open where the shard made them, and which the shard
//! hard-links into each sandboxed robot's own `/dev/shm` directory. A robot that has
//! published its answer sets its bit and, if `pending` was clear, sets it and sends one
//! byte; the shard clears `pending`, takes the bits and reads those robots' answers. The
//! door carries no data: it only says whom to look at. What a robot reads there is which
//! robots of its shard answered since the shard last looked, which its own bits do not
//! depend on.
//!
//! Every robot of the shard can write the segment, so the shard trusts nothing in it:
//!
//! * a bit set for a robot that did not answer makes the shard look at an empty service;
//! * a bit cleared, or `pending` held set so that no robot sends, makes the shard miss a
//!   wake-up: it still looks at every robot at least every `POLL` (the shard's safety net,
//!   `ShardPorts::wait`), and while `pending` stays set it waits at most a millisecond;
//! * a flood of datagrams wakes the shard as often as the flooding robot can send.
//!
//! So a hostile program can slow its shard down (as it can slow a lockstep run by
//! answering late), never change what is scored: the estimates come from each robot's own
//! service, checked as always. `tests/sandbox.rs` runs a robot that jams the door and
//! asserts that every other robot's trace rows equal a clean run's.
//!
//! A robot that finds no door (a Python robot, a robot program run with `--no-sandbox`, a
//! windowed run, or a shard that made none) wakes its shard through the shard's wake-up
//! service, or sandboxed, a copy of it in its own namespace.

use std::os::unix::net::UnixDatagram;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};

use iceoryx2::prelude::{FileName, SemanticString, ZeroCopySend};
use iceoryx2_bb_posix::file::AccessMode;
use iceoryx2_cal::dynamic_storage::posix_shared_memory::{Builder, Configuration, Storage};
use iceoryx2_cal::dynamic_storage::{DynamicStorage, DynamicStorageBuilder};
use iceoryx2_cal::named_concept::{NamedConceptBuilder, NamedConceptConfiguration};

use crate::namespace::{robot_dir, robot_prefix};
use crate::{Result, err, run_prefix};

/// How many robots a door has a bit for; a larger shard makes none.
pub const DOOR_ROBOTS: usize = 64 * WORDS;
const WORDS: usize = 64;

/// The door's shared state.
#[derive(Debug)]
#[repr(C)]
pub struct DoorState {
    /// Non-zero once a robot knocked since the shard last looked: a datagram is on its way,
    /// and later knocks set their bit only.
    pending: AtomicU32,
    _reserved: u32,
    /// Robots (by index in the shard) that knocked since the shard last looked.
    knocked: [AtomicU64; WORDS],
}

impl Default for DoorState {
    fn default() -> Self {
        Self {
            pending: AtomicU32::new(0),
            _reserved: 0,
            knocked: std::array::from_fn(|_| AtomicU64::new(0)),
        }
    }
}

// SAFETY: plain atomics and an integer, no pointers: valid at any address in any process.
unsafe impl ZeroCopySend for DoorState {}

fn shard_config(run: &str) -> Result<Configuration<DoorState>> {
    let prefix = FileName::new(run_prefix(run).as_bytes()).map_err(|e| err("run id", e))?;
    Ok(Configuration::default().prefix(&prefix))
}

fn robot_config(run: &str, robot: u32) -> Result<Configuration<DoorState>> {
    let prefix =
        FileName::new(robot_prefix(run, robot).as_bytes()).map_err(|e| err("robot prefix", e))?;
    Ok(Configuration::default().prefix(&prefix))
}

fn shard_name(shard: u32) -> Result<FileName> {
    FileName::new(format!("door_{shard}").as_bytes()).map_err(|e| err("door name", e))
}

fn robot_name() -> FileName {
    FileName::new(b"door").expect("a valid name")
}

/// The file in `/dev/shm` of segment `name` under `config`.
fn segment_file(config: &Configuration<DoorState>, name: &FileName) -> PathBuf {
    let path = config.path_for(name);
    let bytes = path.as_bytes();
    let file = bytes.rsplit(|&b| b == b'/').next().unwrap_or(bytes);
    Path::new("/dev/shm").join(String::from_utf8_lossy(file).as_ref())
}

/// Where robot `robot` finds its shard's door socket (the same path inside its sandbox,
/// see [`crate::namespace::route_robot`]).
fn robot_socket(run: &str, robot: u32) -> PathBuf {
    robot_dir(run, robot).join(format!("{}door.sock", robot_prefix(run, robot)))
}

/// Where shard `shard` binds its door's socket.
fn shard_socket(run: &str, shard: u32) -> PathBuf {
    PathBuf::from(format!("/dev/shm/{}door_{shard}.sock", run_prefix(run)))
}

/// The shard's side: it makes the segment and the socket, links them into each sandboxed
/// robot's directory, and removes both when dropped.
#[derive(Debug)]
pub(crate) struct Door {
    storage: Storage<DoorState>,
    socket: UnixDatagram,
    socket_path: PathBuf,
    segment: PathBuf,
    run: String,
    /// How many looks in a row found `pending` set and no robot: the door may be jammed.
    idle_looks: std::cell::Cell<u32>,
}

impl Door {
    /// Makes shard `shard`'s door in run `run`, replacing one a crashed shard left.
    pub(crate) fn create(run: &str, shard: u32) -> Result<Self> {
        let name = shard_name(shard)?;
        let config = shard_config(run)?;
        let storage =
            crate::segment::create_replacing(&name, &config, &format!("door of shard {shard}"))?;
        let socket_path = shard_socket(run, shard);
        let _ = std::fs::remove_file(&socket_path);
        let socket = UnixDatagram::bind(&socket_path)
            .map_err(|e| err(format!("binding {}", socket_path.display()), e))?;
        socket
            .set_nonblocking(true)
            .map_err(|e| err("door socket", e))?;
        Ok(Self {
            storage,
            socket,
            socket_path,
            segment: segment_file(&config, &name),
            run: run.to_string(),
            idle_looks: std::cell::Cell::new(0),
        })
    }

    /// Lets sandboxed robot `robot` knock: links the segment and the socket into its
    /// directory (made by [`crate::namespace::route_robot`]) under its own prefix.
    pub(crate) fn admit(&self, robot: u32) -> Result<()> {
        let segment = robot_dir(&self.run, robot).join(
            segment_file(&robot_config(&self.run, robot)?, &robot_name())
                .file_name()
                .expect("a file name"),
        );
        for (from, to) in [
            (&self.segment, segment),
            (&self.socket_path, robot_socket(&self.run, robot)),
        ] {
            let _ = std::fs::remove_file(&to);
            std::fs::hard_link(from, &to)
                .map_err(|e| err(format!("linking {} to {}", from.display(), to.display()), e))?;
        }
        Ok(())
    }

    /// The socket, for the shard's epoll set.
    pub(crate) fn socket(&self) -> std::os::fd::BorrowedFd<'_> {
        use std::os::fd::AsFd;
        self.socket.as_fd()
    }

    /// Whether a knock may wait to be taken: then the shard looks before it blocks.
    pub(crate) fn pending(&self) -> bool {
        self.storage.get().pending.load(Ordering::Acquire) != 0
    }

    /// How long the shard may block while `pending` is set: not at all the first time, a
    /// millisecond once looks keep finding no one (a robot holds the door open).
    pub(crate) fn wait_while_pending(&self) -> std::time::Duration {
        if self.idle_looks.get() < 2 {
            std::time::Duration::ZERO
        } else {
            std::time::Duration::from_millis(1)
        }
    }

    /// Takes every knock: clears `pending`, reads the socket if `readable`, and calls `f`
    /// with the index of each robot that knocked. Returns how many did.
    pub(crate) fn look(&self, readable: bool, mut f: impl FnMut(usize)) -> usize {
        let state = self.storage.get();
        // Cleared first: a robot that knocks from here on sends a datagram, so none is
        // missed between this look and the next wait.
        state.pending.store(0, Ordering::SeqCst);
        if readable {
            let mut buf = [0u8; 16];
            // At most what the socket's queue holds; a robot that floods it is read as
            // fast as it sends, and no faster than the queue lets it.
            for _ in 0..64 {
                if self.socket.recv(&mut buf).is_err() {
                    break;
                }
            }
        }
        let mut knocked = 0;
        for (w, word) in state.knocked.iter().enumerate() {
            let mut bits = word.swap(0, Ordering::SeqCst);
            while bits != 0 {
                let bit = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                f(w * 64 + bit);
                knocked += 1;
            }
        }
        self.idle_looks.set(if knocked == 0 {
            self.idle_looks.get().saturating_add(1)
        } else {
            0
        });
        knocked
    }
}

impl Drop for Door {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.socket_path);
    }
}

/// A robot's side of its shard's door.
#[derive(Debug)]
pub(crate) struct DoorKnocker {
    storage: Storage<DoorState>,
    socket: UnixDatagram,
    word: usize,
    bit: u64,
}

impl DoorKnocker {
    /// Opens the door its shard linked into robot `robot`'s directory, for the robot with
    /// index `index` in its shard; `None` if there is none (then it wakes its shard through
    /// its own wake-up service).
    pub(crate) fn open(run: &str, robot: u32, index: usize) -> Option<Self> {
        Self::open_at(
            &robot_name(),
            &robot_config(run, robot).ok()?,
            &robot_socket(run, robot),
            index,
        )
    }

    /// Opens shard `shard`'s door where the shard made it, in the run's namespace, for the
    /// robot with index `index` in the shard: how a built-in robot in lockstep wakes its
    /// shard (`crate::robot`). `None` if the shard made none.
    pub(crate) fn open_shard(run: &str, shard: u32, index: usize) -> Option<Self> {
        Self::open_at(
            &shard_name(shard).ok()?,
            &shard_config(run).ok()?,
            &shard_socket(run, shard),
            index,
        )
    }

    fn open_at(
        name: &FileName,
        config: &Configuration<DoorState>,
        socket_path: &Path,
        index: usize,
    ) -> Option<Self> {
        if index >= DOOR_ROBOTS {
            return None;
        }
        let storage = Builder::<DoorState>::new(name)
            .config(config)
            .open(AccessMode::ReadWrite)
            .ok()?;
        let socket = UnixDatagram::unbound().ok()?;
        socket.connect(socket_path).ok()?;
        socket.set_nonblocking(true).ok()?;
        Some(Self {
            storage,
            socket,
            word: index / 64,
            bit: 1 << (index % 64),
        })
    }

    /// Says this robot answered: sets its bit, and sends a byte unless a knock is already
    /// on its way. A full queue means the shard has one to read anyway; a socket nobody
    /// reads any more (refused) means the shard has gone, which a knock does not report,
    /// as a notifier does not: the robot finds out by watching its shard.
    pub(crate) fn knock(&self) -> Result<()> {
        use std::io::ErrorKind;
        let state = self.storage.get();
        state.knocked[self.word].fetch_or(self.bit, Ordering::SeqCst);
        if state.pending.swap(1, Ordering::SeqCst) == 0 {
            match self.socket.send(&[1]) {
                Ok(_) => {}
                Err(e)
                    if matches!(
                        e.kind(),
                        ErrorKind::WouldBlock | ErrorKind::ConnectionRefused
                    ) => {}
                Err(e) => return Err(err("knocking on the shard's door", e)),
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::namespace::route_robot;

    fn run_id(name: &str) -> String {
        format!("doortest{}{name}", std::process::id())
    }

    fn knocked(door: &Door) -> Vec<usize> {
        let mut who = Vec::new();
        door.look(true, |i| who.push(i));
        who
    }

    #[test]
    fn knocks_of_several_robots_are_taken_in_one_look_after_one_datagram() {
        let run = run_id("many");
        let door = Door::create(&run, 0).unwrap();
        for robot in [0, 5, 70] {
            route_robot(&run, robot).unwrap();
            door.admit(robot).unwrap();
        }
        let knockers: Vec<_> = [(0, 0), (5, 5), (70, 70)]
            .into_iter()
            .map(|(robot, index)| DoorKnocker::open(&run, robot, index).expect("linked"))
            .collect();
        for k in &knockers {
            k.knock().unwrap();
        }
        assert!(door.pending());
        // One datagram for three knocks: the first one sent, the others saw `pending`.
        let mut buf = [0u8; 4];
        assert!(door.socket.recv(&mut buf).is_ok());
        assert!(door.socket.recv(&mut buf).is_err());
        assert_eq!(knocked(&door), vec![0, 5, 70]);
        assert!(!door.pending());
        // The next knock sends again.
        knockers[1].knock().unwrap();
        assert!(door.socket.recv(&mut buf).is_ok());
        assert_eq!(knocked(&door), vec![5]);
        drop((knockers, door));
        let _ = crate::cleanup::remove_run(&run);
    }

    #[test]
    fn a_knock_on_the_door_of_a_shard_that_has_gone_is_no_error() {
        let run = run_id("gone");
        let door = Door::create(&run, 0).unwrap();
        let knocker = DoorKnocker::open_shard(&run, 0, 3).expect("the shard's door");
        knocker.knock().unwrap();
        assert_eq!(knocked(&door), vec![3]);
        drop(door);
        knocker.knock().unwrap();
        drop(knocker);
        let _ = crate::cleanup::remove_run(&run);
    }

    #[test]
    fn a_robot_without_a_link_finds_no_door() {
        let run = run_id("none");
        let _door = Door::create(&run, 0).unwrap();
        route_robot(&run, 3).unwrap();
        assert!(DoorKnocker::open(&run, 3, 3).is_none());
        assert!(DoorKnocker::open(&run, 3, DOOR_ROBOTS).is_none());
        let _ = crate::cleanup::remove_run(&run);
    }

    #[test]
    fn a_door_held_open_makes_the_shard_wait_a_millisecond_not_spin() {
        let run = run_id("jam");
        let door = Door::create(&run, 1).unwrap();
        route_robot(&run, 2).unwrap();
        door.admit(2).unwrap();
        let knocker = DoorKnocker::open(&run, 2, 0).unwrap();
        // A hostile robot sets `pending` and clears every bit, again and again.
        let jam = || {
            knocker.storage.get().pending.store(1, Ordering::SeqCst);
            for w in &knocker.storage.get().knocked {
                w.store(0, Ordering::SeqCst);
            }
        };
        jam();
        assert_eq!(door.wait_while_pending(), std::time::Duration::ZERO);
        for _ in 0..2 {
            jam();
            assert!(door.pending());
            assert_eq!(knocked(&door), Vec::<usize>::new());
        }
        assert_eq!(
            door.wait_while_pending(),
            std::time::Duration::from_millis(1)
        );
        // An honest knock resets it.
        knocker.knock().unwrap();
        assert_eq!(knocked(&door), vec![0]);
        assert_eq!(door.wait_while_pending(), std::time::Duration::ZERO);
        let _ = crate::cleanup::remove_run(&run);
    }
}
