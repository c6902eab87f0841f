//! The machine's wake-up limit: N forked processes, each woken once per tick through a
//! futex in shared memory and waking the parent back when all are done. No data, no
//! filter: an upper bound for any design that wakes every robot every tick.

use std::sync::atomic::{AtomicU32, Ordering};
use std::time::Instant;

use rustix::thread::futex;

use crate::children::{self, Reap};

const STOP: u32 = u32::MAX;

fn futex_wait(word: &AtomicU32, expected: u32) {
    // Woken, interrupted or already changed: the caller looks at the word again either way.
    let _ = futex::wait(word, futex::Flags::empty(), expected, None);
}

fn futex_wake(word: &AtomicU32) {
    let _ = futex::wake(word, futex::Flags::empty(), i32::MAX as u32);
}

/// Runs `ticks` lockstep rounds with `robots` processes; returns robot wake-ups per second.
pub fn run(robots: usize, ticks: u32) -> Result<f64, String> {
    let words = robots + 1;
    let bytes = words * 4;
    // SAFETY: anonymous shared mapping, inherited by the forked children.
    let base = unsafe {
        libc::mmap(
            std::ptr::null_mut(),
            bytes,
            libc::PROT_READ | libc::PROT_WRITE,
            libc::MAP_SHARED | libc::MAP_ANONYMOUS,
            -1,
            0,
        )
    };
    if base == libc::MAP_FAILED {
        return Err("mmap failed".into());
    }
    // SAFETY: the mapping holds `words` zeroed u32s for the lifetime of this function.
    let shared: &[AtomicU32] = unsafe { std::slice::from_raw_parts(base.cast(), words) };
    let done = &shared[robots];
    let pids = children::fork_each(shared[..robots].iter(), |mine| {
        let mut seen = 0;
        loop {
            let now = mine.load(Ordering::Acquire);
            if now == seen {
                futex_wait(mine, seen);
                continue;
            }
            seen = now;
            if now == STOP {
                return Ok(());
            }
            if done.fetch_add(1, Ordering::AcqRel) + 1 == robots as u32 {
                futex_wake(done);
            }
        }
    })?;
    let start = Instant::now();
    for tick in 1..=ticks {
        done.store(0, Ordering::Release);
        for word in &shared[..robots] {
            word.store(tick, Ordering::Release);
            futex_wake(word);
        }
        loop {
            let d = done.load(Ordering::Acquire);
            if d == robots as u32 {
                break;
            }
            futex_wait(done, d);
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    for word in &shared[..robots] {
        word.store(STOP, Ordering::Release);
        futex_wake(word);
    }
    children::reap(&pids, Reap::Wait);
    // SAFETY: unmapping what we mapped; no reference outlives this point.
    unsafe { libc::munmap(base, bytes) };
    Ok(robots as f64 * f64::from(ticks) / elapsed)
}
