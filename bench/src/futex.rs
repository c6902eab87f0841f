//! The machine's wake-up limit: N forked processes, each woken once per tick through a
//! futex in shared memory and waking the parent back when all are done. No data, no
//! filter: an upper bound for any design that wakes every robot every tick.

use std::sync::atomic::{AtomicU32, Ordering};
use std::time::Instant;

const STOP: u32 = u32::MAX;

fn futex_wait(word: &AtomicU32, expected: u32) {
    // SAFETY: futex on a valid, shared, 4-byte aligned word.
    unsafe {
        libc::syscall(
            libc::SYS_futex,
            word.as_ptr(),
            libc::FUTEX_WAIT,
            expected,
            std::ptr::null::<libc::timespec>(),
        );
    }
}

fn futex_wake(word: &AtomicU32) {
    // SAFETY: as above.
    unsafe {
        libc::syscall(libc::SYS_futex, word.as_ptr(), libc::FUTEX_WAKE, i32::MAX);
    }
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
    let mut pids = Vec::with_capacity(robots);
    for (i, mine) in shared[..robots].iter().enumerate() {
        // SAFETY: the child only touches the shared mapping and exits with _exit.
        let pid = unsafe { libc::fork() };
        if pid < 0 {
            return Err(format!("fork failed after {i} robots"));
        }
        if pid == 0 {
            let mut seen = 0;
            loop {
                let now = mine.load(Ordering::Acquire);
                if now == seen {
                    futex_wait(mine, seen);
                    continue;
                }
                seen = now;
                if now == STOP {
                    // SAFETY: a forked child that owes nothing leaves without unwinding.
                    unsafe { libc::_exit(0) };
                }
                if done.fetch_add(1, Ordering::AcqRel) + 1 == robots as u32 {
                    futex_wake(done);
                }
            }
        }
        pids.push(pid);
    }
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
    for pid in pids {
        // SAFETY: reaping our own children.
        unsafe { libc::waitpid(pid, std::ptr::null_mut(), 0) };
    }
    // SAFETY: unmapping what we mapped; no reference outlives this point.
    unsafe { libc::munmap(base, bytes) };
    Ok(robots as f64 * f64::from(ticks) / elapsed)
}
