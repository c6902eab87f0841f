//! What a robot process gives back to the kernel once it is set up.
//!
//! Opening a robot's ports (its iceoryx2 node and services) runs deep on the stack and
//! allocates and frees on the heap; a robot's loop afterwards needs a few KiB of either.
//! Those pages stay the robot's own (its proportional set size, PSS) for the whole run,
//! times every robot of the swarm: at N = 1,000 about 200 KiB of stack and 110 KiB of heap
//! per robot were written once and never used again. [`give_back`] returns them:
//!
//! * the stack below the caller's frame (and a margin) is dropped with
//!   `madvise(MADV_DONTNEED)`: still mapped, read as zeros, faulted in again if a deeper
//!   call ever needs it;
//! * glibc's `malloc_trim(0)` returns the free pages of the heap.
//!
//! Neither changes what the robot computes; a page it touches again is one page fault.

/// Pages of stack kept below the caller's frame: the frames of the calls it makes next
/// (this function's own, libc's, a signal handler's) stay mapped as they are.
const KEPT_PAGES: usize = 8;

/// Returns the stack below the caller's frame and the heap's free pages to the kernel;
/// the bytes of stack given back (0 where that could not be done).
///
/// Call it from the frame the process loops in, after its set-up and before its loop:
/// nothing below that frame may be in use. The caller's own frame and every frame above it
/// are kept.
#[inline(never)]
pub fn give_back() -> usize {
    // SAFETY: trims only memory glibc's allocator holds free.
    unsafe { libc::malloc_trim(0) };
    let marker = 0u8;
    let here = std::hint::black_box(&marker) as *const u8 as usize;
    // SAFETY: sysconf has no preconditions.
    let page = match unsafe { libc::sysconf(libc::_SC_PAGESIZE) } {
        n if n > 0 => n as usize,
        _ => return 0,
    };
    let Some(bottom) = mapping_start(here) else {
        return 0;
    };
    let top = (here & !(page - 1)).saturating_sub(KEPT_PAGES * page);
    if top <= bottom {
        return 0;
    }
    // SAFETY: [bottom, top) lies in this thread's stack mapping, below every live frame
    // (the stack grows down from `here`, and KEPT_PAGES pages below it are left alone).
    // MADV_DONTNEED on private anonymous memory keeps the range mapped and reads it back
    // as zeros, which no frame depends on since none is there.
    let done = unsafe {
        libc::madvise(
            bottom as *mut libc::c_void,
            top - bottom,
            libc::MADV_DONTNEED,
        )
    };
    if done == 0 { top - bottom } else { 0 }
}

/// The start of the mapping of this process that holds `address`, from `/proc/self/maps`.
fn mapping_start(address: usize) -> Option<usize> {
    let maps = std::fs::read_to_string("/proc/self/maps").ok()?;
    maps.lines().find_map(|line| {
        let range = line.split_whitespace().next()?;
        let (start, end) = range.split_once('-')?;
        let start = usize::from_str_radix(start, 16).ok()?;
        let end = usize::from_str_radix(end, 16).ok()?;
        (start <= address && address < end).then_some(start)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Writes `bytes` of stack in a frame of its own and returns their sum.
    #[inline(never)]
    fn deep(bytes: usize) -> u64 {
        let mut block = [1u8; 256 << 10];
        let block = std::hint::black_box(&mut block);
        block[bytes.min(block.len()) - 1] = 2;
        block.iter().map(|&b| u64::from(b)).sum()
    }

    fn private_dirty_kib_of(region_holding: usize) -> Option<u64> {
        let smaps = std::fs::read_to_string("/proc/self/smaps").ok()?;
        let mut inside = false;
        for line in smaps.lines() {
            if let Some(range) = line.split_whitespace().next().filter(|r| r.contains('-'))
                && line.split_whitespace().nth(1).is_some_and(|p| p.len() == 4)
            {
                let (s, e) = range.split_once('-')?;
                let (s, e) = (
                    usize::from_str_radix(s, 16).ok()?,
                    usize::from_str_radix(e, 16).ok()?,
                );
                inside = s <= region_holding && region_holding < e;
            } else if inside && line.starts_with("Private_Dirty:") {
                return line.split_whitespace().nth(1)?.parse().ok();
            }
        }
        None
    }

    #[test]
    fn the_stack_a_deep_call_wrote_is_given_back_and_the_callers_frame_is_kept() {
        // In a thread of its own, so no other test's frames are below this one.
        std::thread::Builder::new()
            .stack_size(1 << 20)
            .spawn(|| {
                let kept = [7u64; 64];
                let kept = std::hint::black_box(&kept);
                assert_eq!(deep(256 << 10), (256 << 10) + 1);
                let here = kept.as_ptr() as usize;
                let before = private_dirty_kib_of(here).expect("the stack's mapping");
                let given = give_back();
                let after = private_dirty_kib_of(here).expect("the stack's mapping");
                assert!(given >= 200 << 10, "gave back {given} bytes");
                assert!(
                    before >= after + 200,
                    "private dirty stack {before} KiB before, {after} KiB after"
                );
                // The caller's frame is whole, and the stack works below it again.
                assert!(kept.iter().all(|&v| v == 7));
                assert_eq!(deep(1 << 10), (256 << 10) + 1);
            })
            .unwrap()
            .join()
            .unwrap();
    }
}
