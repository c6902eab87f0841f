//! Termination requests (SIGINT, SIGTERM, and SIGHUP from a closed terminal) as a flag that
//! every wait loop checks.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicI32, Ordering};

use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};

/// Set once SIGINT, SIGTERM or SIGHUP arrived; remembers which.
#[derive(Clone)]
pub struct StopFlag {
    stop: Arc<AtomicBool>,
    signal: Arc<AtomicI32>,
    count: Arc<AtomicI32>,
}

impl StopFlag {
    /// Installs handlers for SIGINT, SIGTERM and SIGHUP.
    pub fn install() -> Self {
        let flag = Self {
            stop: Arc::new(AtomicBool::new(false)),
            signal: Arc::new(AtomicI32::new(0)),
            count: Arc::new(AtomicI32::new(0)),
        };
        for sig in [SIGINT, SIGTERM, SIGHUP] {
            let stop = flag.stop.clone();
            let signal = flag.signal.clone();
            let count = flag.count.clone();
            // SAFETY: the handler only stores into atomics, which is async-signal-safe.
            let _ = unsafe {
                signal_hook::low_level::register(sig, move || {
                    if signal.load(Ordering::SeqCst) == 0 {
                        signal.store(sig, Ordering::SeqCst);
                    }
                    count.fetch_add(1, Ordering::SeqCst);
                    stop.store(true, Ordering::SeqCst);
                })
            };
        }
        flag
    }

    pub fn is_set(&self) -> bool {
        self.stop.load(Ordering::SeqCst)
    }

    /// The flag itself, for code that knows nothing of this type (the event floor).
    pub fn flag(&self) -> &AtomicBool {
        &self.stop
    }

    /// How many termination signals arrived.
    pub fn count(&self) -> i32 {
        self.count.load(Ordering::SeqCst)
    }

    /// The signal that stopped us, if any.
    pub fn signal(&self) -> Option<i32> {
        match self.signal.load(Ordering::SeqCst) {
            0 => None,
            s => Some(s),
        }
    }
}

/// Set when SIGTSTP (Ctrl-Z) arrives, which then no longer stops the process by itself: the
/// launcher stops its children first.
pub struct SuspendFlag(Arc<AtomicBool>);

impl SuspendFlag {
    /// Installs the SIGTSTP handler.
    pub fn install() -> Self {
        let flag = Arc::new(AtomicBool::new(false));
        let _ = signal_hook::flag::register(signal_hook::consts::SIGTSTP, flag.clone());
        Self(flag)
    }

    /// Whether SIGTSTP arrived since the last call.
    pub fn take(&self) -> bool {
        self.0.swap(false, Ordering::SeqCst)
    }
}

/// `CLOCK_MONOTONIC` in nanoseconds: one clock for every process on the machine, so a
/// timestamp taken in the world can be compared with one taken in the monitor.
pub fn monotonic_ns() -> u64 {
    let ts = rustix::time::clock_gettime(rustix::time::ClockId::Monotonic);
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}
