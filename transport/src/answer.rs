//! A robot's answer slot: its newest estimate, in the robot's own bell segment
//! (`crate::bell`), for robots that answer in lockstep without an estimate blackboard —
//! robot programs of the user's, and a restarted built-in robot that could not get its
//! board's writer.
//!
//! An answer as a sample costs each tick a loan, a send and the reclaim of the last one on
//! the robot's side and a receive and a release on its shard's: at N = 1,000 a sixth of a
//! robot program's CPU. The slot is one copy each way. The board built-in robots answer on
//! is an iceoryx2 blackboard, whose reader retries for as long as a writer keeps writing;
//! a program is not trusted with that, so the slot is a sequence lock whose reader never
//! waits and never retries: it reads an answer that is whole (the sequence even and the
//! same before and after the copy) or none at all.
//!
//! What a hostile program can do with its slot: write anything, which the shard checks as
//! it checks every answer (a well-formed lie about itself is a bad estimate, scored as
//! such); leave it half-written for ever, which reads as no answer, so that its shard
//! stands in for it at the deadline. It reaches no other robot's slot: each is in its own
//! robot's segment, a sandboxed program's in its own `/dev/shm`.

use std::cell::UnsafeCell;
use std::sync::atomic::{AtomicU32, Ordering, fence};

use swarm_wire::EstimateMsg;

/// One robot's newest answer. Written by the robot alone, read by its shard.
#[repr(C)]
pub(crate) struct AnswerSlot {
    /// Even when `answer` is whole, odd while it is being written; 0 until the first
    /// answer.
    sequence: AtomicU32,
    answer: UnsafeCell<EstimateMsg>,
}

// SAFETY: an atomic and plain numbers (every bit pattern of an `EstimateMsg` is one), no
// pointers: valid at any address in any process.
unsafe impl iceoryx2::prelude::ZeroCopySend for AnswerSlot {}

// SAFETY: `answer` is written by one process (the robot) and read by another under the
// sequence lock; every access is a volatile copy of plain numbers, and a copy the writer
// overlapped is detected by the sequence and discarded.
unsafe impl Sync for AnswerSlot {}

/// Tick and process id of the estimate a shard took last from one robot's board or slot,
/// both of which hold the newest estimate only: one is new if either differs (a robot
/// answers ticks in order; a restarted one starts over with its hello, of another process).
#[derive(Debug, Default)]
pub(crate) struct LastTaken(std::cell::Cell<(u32, u32)>);

impl LastTaken {
    /// `estimate`, if it is not the one taken last (then it is taken).
    pub(crate) fn take_if_new(&self, estimate: EstimateMsg) -> Option<EstimateMsg> {
        let key = (estimate.tick, estimate.pid);
        (key != self.0.get()).then(|| {
            self.0.set(key);
            estimate
        })
    }
}

/// Where the estimate starts in a slot (after the sequence, 8-aligned).
#[cfg(test)]
pub(crate) const ESTIMATE_OFFSET: usize = std::mem::offset_of!(AnswerSlot, answer);

impl Default for AnswerSlot {
    fn default() -> Self {
        Self {
            sequence: AtomicU32::new(0),
            answer: UnsafeCell::new(EstimateMsg::hello(0, 0)),
        }
    }
}

impl std::fmt::Debug for AnswerSlot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("AnswerSlot")
            .field("sequence", &self.sequence.load(Ordering::Relaxed))
            .finish_non_exhaustive()
    }
}

impl AnswerSlot {
    /// Replaces the answer (the robot's side; one writer).
    pub(crate) fn write(&self, answer: &EstimateMsg) {
        let sequence = self.sequence.load(Ordering::Relaxed) | 1;
        self.sequence.store(sequence, Ordering::Relaxed);
        fence(Ordering::Release);
        // SAFETY: the slot's memory is valid for an `EstimateMsg`; a reader that copies it
        // meanwhile sees the odd sequence, or a changed one, and discards its copy.
        unsafe { std::ptr::write_volatile(self.answer.get(), *answer) };
        self.sequence
            .store(sequence.wrapping_add(1), Ordering::Release);
    }

    /// The answer if it is whole now, without waiting (the shard's side); `None` if there
    /// was none yet or it was being written.
    pub(crate) fn read(&self) -> Option<EstimateMsg> {
        let before = self.sequence.load(Ordering::Acquire);
        if before == 0 || before % 2 == 1 {
            return None;
        }
        // SAFETY: valid for an `EstimateMsg`, any bit pattern of which is one; a copy a
        // write overlapped is discarded below.
        let answer = unsafe { std::ptr::read_volatile(self.answer.get()) };
        fence(Ordering::Acquire);
        (self.sequence.load(Ordering::Relaxed) == before).then_some(answer)
    }

    /// Leaves the sequence odd, as a writer that stopped half-way would (tests).
    #[cfg(test)]
    fn break_off_a_write(&self) {
        self.sequence.fetch_or(1, Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn answer(tick: u32) -> EstimateMsg {
        let mut a = EstimateMsg::hello(3, 77);
        a.tick = tick;
        a.estimate = 2;
        a
    }

    #[test]
    fn an_empty_slot_reads_as_no_answer_and_a_written_one_as_the_newest() {
        let slot = AnswerSlot::default();
        assert_eq!(slot.read(), None);
        slot.write(&answer(1));
        assert_eq!(slot.read(), Some(answer(1)));
        slot.write(&answer(2));
        assert_eq!(slot.read(), Some(answer(2)));
        assert_eq!(slot.read(), Some(answer(2)), "reading takes nothing away");
    }

    #[test]
    fn a_write_broken_off_half_way_reads_as_no_answer_until_the_next_one() {
        let slot = AnswerSlot::default();
        slot.write(&answer(1));
        slot.break_off_a_write();
        assert_eq!(slot.read(), None);
        slot.write(&answer(2));
        assert_eq!(slot.read(), Some(answer(2)));
    }

    #[test]
    fn a_reader_beside_a_writer_that_never_stops_sees_whole_answers_or_none() {
        let slot = std::sync::Arc::new(AnswerSlot::default());
        let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let writer = {
            let (slot, stop) = (slot.clone(), stop.clone());
            std::thread::spawn(move || {
                let mut tick = 0u32;
                // At least one answer, however late this thread gets a core.
                while tick == 0 || !stop.load(Ordering::Relaxed) {
                    tick = tick.wrapping_add(1);
                    let mut a = answer(tick);
                    // Every field of a whole answer says the same tick.
                    a.gap = tick;
                    a.about = tick;
                    a.posterior = [tick as f32; swarm_wire::MAX_CELLS];
                    slot.write(&a);
                }
            })
        };
        let (mut whole, mut none) = (0u32, 0u32);
        for _ in 0..200_000 {
            match slot.read() {
                Some(a) => {
                    whole += 1;
                    assert_eq!((a.gap, a.about), (a.tick, a.tick));
                    assert!(
                        a.posterior.iter().all(|&p| p == a.tick as f32),
                        "a torn answer"
                    );
                }
                None => none += 1,
            }
        }
        stop.store(true, Ordering::Relaxed);
        writer.join().unwrap();
        println!("{whole} whole answers read, {none} reads found none");
        let last = slot
            .read()
            .expect("once the writer stopped, its last answer is whole");
        assert!(last.posterior.iter().all(|&p| p == last.tick as f32));
    }
}
