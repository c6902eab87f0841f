//! What a shard knows of its robots and their open ticks, with no I/O: the shard's loop
//! (`super`) reads bits, samples and notices and hands them here (`on_bits`, `on_sample`,
//! `on_dead`, with the time passed in), then publishes what comes out (`hello_batch`,
//! `next_batch`). One [`RobotSlot`] per robot holds that robot's state.

use std::collections::VecDeque;
use std::time::Duration;

use swarm_wire::checks::{Rejection, check_content, check_hello, check_sender};
use swarm_wire::messages::REJECTION_REASONS;
use swarm_wire::{EstimateBatchHeader, EstimateMsg, HELLO_TICK, ShardBitsHeader};

use crate::repeated::RepeatedWarning;

/// One robot of the shard, as the shard sees it.
#[derive(Debug, Clone, Default)]
pub struct RobotSlot {
    /// Its hello (a stand-in if it died before saying one).
    hello: Option<EstimateMsg>,
    /// Its process ended and no new one has said hello: it is sent nothing and stood in for.
    dead: bool,
    /// Process id of its current process, from its hello.
    pid: Option<u32>,
    /// Alive but missed a deadline: stood in for, tick by tick, until it answers an open
    /// tick before the others have.
    late: Option<LateSpell>,
    /// The last tick it answered (well or badly): answers must come in order.
    answered: u32,
    /// The last tick its current process answered itself (0: none yet). A robot that has
    /// answered the newest tick it was given gets the next one carried by its wake-up,
    /// without a sample: it knows which tick that is.
    in_step: u32,
    /// Its first process has no collision subscriber, so it gets tick 1 carried by its
    /// wake-up (`RobotPorts`).
    starts_unsubscribed: bool,
    /// This round's observations were carried by its wake-up (no wake-up to ring after).
    carried: bool,
}

/// A robot that missed a deadline and has not answered a tick in time since.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LateSpell {
    pub from_tick: u32,
    pub ticks: u32,
}

/// How a robot gets this round's ticks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Route {
    /// Its process is gone: nothing.
    Skip,
    /// One tick it knows is next: the bit rides on its wake-up.
    Carry,
    /// A sample of every tick of the round, then a wake-up.
    Sample,
}

/// One tick's estimates of the shard's robots, as they arrive.
struct PendingTick {
    tick: u32,
    /// One per robot, valid where `filled` says so (the rest is whatever a recycled buffer
    /// held): the monitor's batch of the tick once complete, handed on without a copy.
    estimates: Vec<EstimateMsg>,
    /// Which robots' entries are in, a byte each: a deadline's scan reads these, not the
    /// estimates' cache lines.
    filled: Vec<bool>,
    received: usize,
    delivered: u32,
    /// Active time at which its observations went out: the robots' deadline counts from it.
    opened: Duration,
    /// When the world published the tick: the shard puts it in every answer, for the
    /// monitor's latency (a robot given the tick by its wake-up alone never saw it).
    published_ns: u64,
}

/// The shard's robots and open ticks. Ticks from `next_tick` on are open, in order; at most
/// a window of them at once.
pub struct ShardState {
    shard: u32,
    first: u32,
    last_tick: u32,
    cells: usize,
    per_sample: usize,
    robots: Vec<RobotSlot>,
    hellos: usize,
    hello_sent: bool,
    pending: VecDeque<PendingTick>,
    /// Buffers of handed-on batches and their ticks' `filled` bytes, for the next open
    /// ticks (a tick's estimates of 500 robots are 88 KB: allocating one per tick cost page
    /// faults in every shard).
    spare: Vec<(Vec<EstimateMsg>, Vec<bool>)>,
    next_tick: u32,
    tally: Tally,
    gone: RepeatedWarning,
}

/// What the shard is told about its run.
pub struct ShardShape {
    /// The shard's index.
    pub shard: u32,
    /// Its first robot's index.
    pub first: u32,
    /// The run's last tick.
    pub last_tick: u32,
    /// The model's cell count.
    pub cells: usize,
    /// Estimates read from one sample at most (the window); the rest is a flood.
    pub per_sample: usize,
}

impl ShardState {
    /// Robots `shape.first..` that have said nothing yet; `starts_unsubscribed[i]` for
    /// each of them.
    pub fn new(shape: ShardShape, starts_unsubscribed: impl IntoIterator<Item = bool>) -> Self {
        let robots: Vec<RobotSlot> = starts_unsubscribed
            .into_iter()
            .map(|starts_unsubscribed| RobotSlot {
                starts_unsubscribed,
                ..RobotSlot::default()
            })
            .collect();
        Self {
            shard: shape.shard,
            first: shape.first,
            last_tick: shape.last_tick,
            cells: shape.cells,
            per_sample: shape.per_sample,
            robots,
            hellos: 0,
            hello_sent: false,
            pending: VecDeque::new(),
            spare: Vec::new(),
            next_tick: 1,
            tally: Tally::default(),
            gone: RepeatedWarning::default(),
        }
    }

    /// The shard's index.
    pub fn shard(&self) -> u32 {
        self.shard
    }

    /// The index of its first robot.
    pub fn first(&self) -> u32 {
        self.first
    }

    /// How many robots the shard has.
    pub fn size(&self) -> usize {
        self.robots.len()
    }

    /// Every tick of the run is answered and handed on.
    pub fn done(&self) -> bool {
        self.next_tick > self.last_tick
    }

    /// The newest tick sent to the robots (0: none yet).
    pub fn newest_sent(&self) -> u32 {
        self.next_tick + self.pending.len() as u32 - 1
    }

    /// How robot `i` (local) gets `ticks`, this round's ticks in order (not empty).
    pub fn route(&mut self, i: usize, ticks: &[ShardBitsHeader]) -> Route {
        let r = &mut self.robots[i];
        r.carried = false;
        if r.dead {
            return Route::Skip;
        }
        // The process whose hello came first started with the run: one without a
        // collision subscriber knows its first tick is 1.
        let knows_tick = r.in_step > 0
            || (r.starts_unsubscribed && r.pid.is_some() && r.pid == r.hello.map(|h| h.pid));
        if ticks.len() == 1 && knows_tick && r.in_step + 1 == ticks[0].tick {
            r.carried = true;
            Route::Carry
        } else {
            Route::Sample
        }
    }

    /// Whether robot `i` is to be woken for this round's sample.
    pub fn needs_wake(&self, i: usize) -> bool {
        !self.robots[i].dead && !self.robots[i].carried
    }

    /// Robots expected to answer: alive and not late.
    pub fn answering(&self) -> u32 {
        self.robots
            .iter()
            .filter(|r| !r.dead && r.late.is_none())
            .count() as u32
    }

    /// This round's `ticks` went out at active time `now`, `delivered` observations each:
    /// they are open (a dead robot's estimates are stood in for at once).
    pub fn on_bits(&mut self, ticks: &[ShardBitsHeader], delivered: u32, now: Duration) {
        for header in ticks {
            let index = (header.tick - self.next_tick) as usize;
            while self.pending.len() <= index {
                let tick = self.next_tick + self.pending.len() as u32;
                let first = self.first;
                let size = self.robots.len();
                let (mut estimates, mut filled) = match self.spare.pop() {
                    Some((buffer, mut filled)) => {
                        filled.fill(false);
                        (buffer, filled)
                    }
                    None => (
                        (0..size)
                            .map(|i| EstimateMsg::missing(first + i as u32, tick))
                            .collect(),
                        vec![false; size],
                    ),
                };
                let mut received = 0;
                for (i, r) in self.robots.iter().enumerate() {
                    if r.dead {
                        estimates[i] = EstimateMsg::missing(first + i as u32, tick);
                        filled[i] = true;
                        received += 1;
                    }
                }
                self.pending.push_back(PendingTick {
                    tick,
                    received,
                    estimates,
                    filled,
                    delivered: 0,
                    opened: now,
                    published_ns: header.published_ns,
                });
            }
            self.pending[index].delivered = delivered;
        }
    }

    /// A sample from robot `local`'s own estimate service: hellos, answers, and whatever
    /// else it sent, each checked. Returns the robot if a hello brought it back to life.
    pub fn on_sample(&mut self, local: usize, sample: &[EstimateMsg]) -> Option<u32> {
        let robot = self.first + local as u32;
        // A robot never has more than a window of ticks to answer: the rest of a bigger
        // sample is not even read.
        let (read, flood) = sample.split_at(sample.len().min(self.per_sample));
        if !flood.is_empty() {
            self.reject_answering_nothing(robot, Rejection::Flood, flood.len() as u64, 0);
        }
        let mut revived = None;
        for m in read {
            if m.tick == HELLO_TICK {
                if self.on_hello(local, m) {
                    revived = Some(robot);
                }
            } else {
                self.on_answer(local, m);
            }
        }
        revived
    }

    /// A hello from robot `local`; whether it brought the robot back to life.
    fn on_hello(&mut self, local: usize, m: &EstimateMsg) -> bool {
        let robot = self.first + local as u32;
        let newest_sent = self.newest_sent();
        if let Err(reason) = check_hello(m, robot) {
            self.reject_answering_nothing(robot, reason, 1, 0);
            return false;
        }
        let r = &mut self.robots[local];
        if r.dead {
            // A restarted robot says hello once its ports are up: from the next tick on
            // it gets observations again (open ticks stay stood in for).
            r.dead = false;
            r.pid = Some(m.pid);
            r.in_step = 0;
            r.answered = newest_sent;
            return true;
        }
        if r.hello.is_none() {
            r.pid = Some(m.pid);
            r.hello = Some(*m);
            self.hellos += 1;
        } else if r.pid != Some(m.pid) {
            // A restarted robot whose hello came before the notice of its old process's
            // death: the new process answers from now on.
            r.pid = Some(m.pid);
            r.in_step = 0;
            r.answered = newest_sent;
        } else {
            self.reject_answering_nothing(robot, Rejection::Duplicate, 1, 0);
        }
        false
    }

    /// An answer (or what claims to be one) from robot `local`.
    fn on_answer(&mut self, local: usize, m: &EstimateMsg) {
        let robot = self.first + local as u32;
        let newest_sent = self.newest_sent();
        if self.robots[local].dead {
            return;
        }
        // Which tick: what fails here answers no tick.
        let open = if m.tick > newest_sent {
            Err(Rejection::NeverSentTick)
        } else if m.tick <= self.robots[local].answered {
            Err(Rejection::Duplicate)
        } else {
            Ok(())
        };
        // Who it is from: a message on robot i's own service that names another robot
        // still answers i's open tick, with a stand-in, so that the tick is not waited for
        // until the deadline.
        let sender = check_sender(m, robot);
        if let Err(tick_reason) = open {
            let reason = sender.err().unwrap_or(tick_reason);
            self.reject_answering_nothing(robot, reason, 1, m.tick);
            return;
        }
        let r = &mut self.robots[local];
        r.answered = m.tick;
        if r.pid == Some(m.pid) {
            r.in_step = m.tick;
        }
        // A tick answered badly is answered, by a stand-in the monitor does not score.
        let mut answer = match sender.and_then(|()| check_content(m, self.cells)) {
            Ok(()) => *m,
            Err(reason) => {
                self.tally.add(robot, reason, 1, m.tick, self.shard);
                reason.stand_in(robot, m.tick)
            }
        };
        let slot = m
            .tick
            .checked_sub(self.next_tick)
            .and_then(|i| self.pending.get_mut(i as usize))
            .filter(|slot| !slot.filled[local]);
        // A late robot is waited for again once it answers an open tick, or the newest
        // tick sent even if that was already stood in for (it has caught up).
        if (slot.is_some() || m.tick == newest_sent)
            && let Some(spell) = self.robots[local].late.take()
        {
            tracing::warn!(
                "shard {}: robot {robot} answers in time again at tick {} after {} late ticks from tick {}",
                self.shard,
                m.tick,
                spell.ticks,
                spell.from_tick
            );
        }
        if let Some(slot) = slot {
            answer.observation_published_ns = slot.published_ns;
            slot.estimates[local] = answer;
            slot.filled[local] = true;
            slot.received += 1;
        }
    }

    fn reject_answering_nothing(&mut self, robot: u32, reason: Rejection, count: u64, tick: u32) {
        self.tally
            .add_answering_nothing(robot, reason, count, tick, self.shard);
    }

    /// The launcher says process `pid` of robot `robot` (one of the shard's) ended: unless
    /// a new process of it has said hello already, it is sent nothing more and stood in
    /// for, so the run goes on and the monitor counts it as lost. One that had answered
    /// every tick (it left without waiting for the end) is no news.
    pub fn on_dead(&mut self, robot: u32, pid: u32) {
        let local = (robot - self.first) as usize;
        let next_tick = self.next_tick;
        let r = &mut self.robots[local];
        if r.dead {
            return;
        }
        // A restarted process may have said hello before this notice arrived: then the
        // robot stays alive; only the ticks the dead process left open are stood in for.
        let replaced = r.pid.is_some_and(|known| known != pid);
        r.dead = !replaced;
        if r.dead {
            r.late = None;
        }
        if r.answered < self.last_tick && self.gone.give() {
            tracing::warn!(
                "shard {}: robot {robot} is gone from tick {next_tick} on",
                self.shard
            );
        }
        if r.hello.is_none() {
            r.hello = Some(EstimateMsg::missing(robot, HELLO_TICK));
            self.hellos += 1;
        }
        for p in self.pending.iter_mut() {
            if !p.filled[local] {
                p.estimates[local] = EstimateMsg::missing(robot, p.tick);
                p.filled[local] = true;
                p.received += 1;
            }
        }
    }

    /// Some robot has not said hello yet.
    pub fn waiting_for_hellos(&self) -> bool {
        self.hellos < self.size()
    }

    /// The robots that have not said hello.
    pub fn silent(&self) -> Vec<u32> {
        (self.robots.iter().enumerate())
            .filter(|(_, r)| r.hello.is_none())
            .map(|(i, _)| self.first + i as u32)
            .collect()
    }

    /// Once every robot has said hello (or died first), the hellos' batch, into `batch`,
    /// once.
    pub fn hello_batch(&mut self, batch: &mut Vec<EstimateMsg>) -> Option<EstimateBatchHeader> {
        if self.hello_sent || self.hellos < self.size() {
            return None;
        }
        self.hello_sent = true;
        batch.clear();
        batch.extend(
            self.robots
                .iter()
                .map(|r| r.hello.expect("every robot said hello")),
        );
        Some(self.tally.header(HELLO_TICK, self.shard, 0))
    }

    /// The oldest open tick's batch, into `batch`, if it is complete at active time `now`:
    /// a robot that has not answered within `deadline` of the tick going out, or is late
    /// already once the others have answered, is stood in for (late). Call until `None`.
    pub fn next_batch(
        &mut self,
        now: Duration,
        deadline: Duration,
        batch: &mut Vec<EstimateMsg>,
    ) -> Option<EstimateBatchHeader> {
        let front = self.pending.front_mut()?;
        stand_in_for_late(
            front,
            &mut self.robots,
            deadline,
            now,
            self.first,
            self.shard,
        );
        if front.received < front.estimates.len() {
            return None;
        }
        let mut done = self.pending.pop_front().expect("a complete tick");
        // The tick's estimates become the batch; the batch's last buffer serves a later tick.
        std::mem::swap(batch, &mut done.estimates);
        if done.estimates.len() == self.robots.len() {
            self.spare.push((done.estimates, done.filled));
        }
        self.next_tick = done.tick + 1;
        Some(self.tally.header(done.tick, self.shard, done.delivered))
    }

    /// The robots (local indices) whose process is alive.
    pub fn alive(&self) -> impl Iterator<Item = usize> + '_ {
        (self.robots.iter().enumerate())
            .filter(|(_, r)| !r.dead)
            .map(|(i, _)| i)
    }

    /// What was rejected, and the warnings counted but not given.
    pub fn tally(&self) -> &Tally {
        &self.tally
    }

    /// Gone robots not named in a warning.
    pub fn unnamed_gone(&self) -> u32 {
        self.gone.unnamed()
    }
}

/// Closes what tick `front` waits for from robots that cannot answer it in time: every
/// robot already late once the others have answered, and every robot that has not answered
/// within `deadline` of the tick going out (which then becomes late, with a warning naming
/// it).
fn stand_in_for_late(
    front: &mut PendingTick,
    robots: &mut [RobotSlot],
    deadline: Duration,
    now: Duration,
    first: u32,
    shard: u32,
) {
    let size = front.filled.len();
    if front.received == size {
        return;
    }
    let expired = now.saturating_sub(front.opened) > deadline;
    let only_late_left = (0..size).all(|i| front.filled[i] || robots[i].late.is_some());
    if !expired && !only_late_left {
        return;
    }
    for (i, slot) in front.estimates.iter_mut().enumerate() {
        if front.filled[i] {
            continue;
        }
        let robot = first + i as u32;
        let spell = robots[i].late.get_or_insert_with(|| {
            tracing::warn!(
                "shard {shard}: robot {robot} has not answered tick {} within {:.1} s; \
                 standing in for it (counted late) until it answers in time",
                front.tick,
                deadline.as_secs_f64()
            );
            LateSpell {
                from_tick: front.tick,
                ticks: 0,
            }
        });
        spell.ticks += 1;
        *slot = EstimateMsg::late(robot, front.tick);
        front.filled[i] = true;
        front.received += 1;
    }
}

/// What a shard rejected, per robot and reason; each kind is warned about once per robot.
#[derive(Default)]
pub struct Tally {
    /// Every rejection, per robot and reason.
    per_robot: std::collections::BTreeMap<(u32, Rejection), u64>,
    /// Those since the last batch that answered no tick, per reason code: the next
    /// batch's header carries them (so a robots' host's reach the run's report).
    answered_nothing: [u32; REJECTION_REASONS],
}

impl Tally {
    /// Counts `count` messages of `robot` rejected for `reason`, the first with a warning.
    fn add(&mut self, robot: u32, reason: Rejection, count: u64, tick: u32, shard: u32) {
        let n = self.per_robot.entry((robot, reason)).or_default();
        if *n == 0 {
            tracing::warn!(
                "shard {shard}: robot {robot} sent an estimate rejected as {reason} (tick {tick}); \
                 rejected estimates are counted in the report and never scored"
            );
        }
        *n += count;
    }

    /// Counts rejected messages that answered no tick (no stand-in carries them).
    fn add_answering_nothing(
        &mut self,
        robot: u32,
        reason: Rejection,
        count: u64,
        tick: u32,
        shard: u32,
    ) {
        self.add(robot, reason, count, tick, shard);
        let n = &mut self.answered_nothing[usize::from(reason.code())];
        *n = n.saturating_add(u32::try_from(count).unwrap_or(u32::MAX));
    }

    /// The header of the shard's next batch, which carries (and clears) what answered
    /// nothing since the last one.
    fn header(&mut self, tick: u32, shard: u32, delivered: u32) -> EstimateBatchHeader {
        EstimateBatchHeader {
            answered_nothing: std::mem::take(&mut self.answered_nothing),
            ..EstimateBatchHeader::new(tick, shard, delivered)
        }
    }

    /// Every rejection so far, per robot and reason.
    pub fn per_robot(&self) -> impl Iterator<Item = (u32, Rejection, u64)> + '_ {
        self.per_robot.iter().map(|(&(r, why), &n)| (r, why, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIRST: u32 = 10;
    const CELLS: usize = 4;
    const DEADLINE: Duration = Duration::from_secs(5);

    /// Robots 10, 11 and 12, five ticks, a window of two.
    fn shard() -> ShardState {
        ShardState::new(
            ShardShape {
                shard: 3,
                first: FIRST,
                last_tick: 5,
                cells: CELLS,
                per_sample: 2,
            },
            [false; 3],
        )
    }

    fn secs(s: u64) -> Duration {
        Duration::from_secs(s)
    }

    fn pid(local: usize) -> u32 {
        1000 + local as u32
    }

    /// A well-formed answer of robot `local` to `tick`: certain it is in cell 2.
    fn answer(local: usize, tick: u32) -> EstimateMsg {
        let mut m = EstimateMsg::hello(FIRST + local as u32, pid(local));
        m.tick = tick;
        m.cells = CELLS as u16;
        m.estimate = 2;
        m.posterior[2] = 1.0;
        m
    }

    fn bits(tick: u32) -> ShardBitsHeader {
        ShardBitsHeader {
            tick,
            first_robot: FIRST,
            published_ns: 77 * u64::from(tick),
        }
    }

    /// Every robot says hello; the hellos' batch goes out.
    fn connected() -> ShardState {
        let mut s = shard();
        for local in 0..3 {
            s.on_sample(
                local,
                &[EstimateMsg::hello(FIRST + local as u32, pid(local))],
            );
        }
        assert!(s.hello_batch(&mut Vec::new()).is_some());
        s
    }

    /// Tick `tick` goes out at `at` to every robot.
    fn send(s: &mut ShardState, tick: u32, at: Duration) {
        let ticks = [bits(tick)];
        for local in 0..3 {
            s.route(local, &ticks);
        }
        s.on_bits(&ticks, 3, at);
    }

    #[test]
    fn the_hellos_go_out_once_in_robot_order_when_the_last_robot_has_said_hello() {
        let mut s = shard();
        let mut batch = Vec::new();
        for local in [2, 0] {
            s.on_sample(
                local,
                &[EstimateMsg::hello(FIRST + local as u32, pid(local))],
            );
            assert!(s.hello_batch(&mut batch).is_none());
        }
        assert_eq!(s.silent(), [11]);
        s.on_sample(1, &[EstimateMsg::hello(11, pid(1))]);
        let header = s.hello_batch(&mut batch).expect("every robot said hello");
        assert_eq!((header.tick, header.shard), (HELLO_TICK, 3));
        let robots: Vec<u32> = batch.iter().map(|m| m.robot).collect();
        assert_eq!(robots, [10, 11, 12]);
        assert!(!s.waiting_for_hellos());
        assert!(s.hello_batch(&mut batch).is_none(), "only once");
    }

    #[test]
    fn a_tick_is_handed_on_once_every_robot_answered_it_and_not_before() {
        let mut s = connected();
        let mut batch = Vec::new();
        send(&mut s, 1, secs(0));
        s.on_sample(0, &[answer(0, 1)]);
        s.on_sample(2, &[answer(2, 1)]);
        assert!(s.next_batch(secs(1), DEADLINE, &mut batch).is_none());
        s.on_sample(1, &[answer(1, 1)]);
        let header = s
            .next_batch(secs(1), DEADLINE, &mut batch)
            .expect("complete");
        assert_eq!((header.tick, header.delivered), (1, 3));
        assert_eq!(header.answered_nothing, [0; REJECTION_REASONS]);
        assert!(batch.iter().all(|m| m.stand_in == 0 && m.estimate == 2));
        // The shard stamps each answer with when the world published the tick.
        assert!(batch.iter().all(|m| m.observation_published_ns == 77));
        assert!(s.next_batch(secs(1), DEADLINE, &mut batch).is_none());
        assert_eq!(s.newest_sent(), 1);
    }

    #[test]
    fn a_duplicate_and_a_tick_never_sent_answer_nothing_and_are_counted_in_the_next_header() {
        let mut s = connected();
        let mut batch = Vec::new();
        send(&mut s, 1, secs(0));
        s.on_sample(0, &[answer(0, 1), answer(0, 1)]);
        s.on_sample(1, &[answer(1, 9)]);
        s.on_sample(1, &[answer(1, 1)]);
        s.on_sample(2, &[answer(2, 1)]);
        let header = s
            .next_batch(secs(1), DEADLINE, &mut batch)
            .expect("complete");
        let mut expected = [0; REJECTION_REASONS];
        expected[usize::from(Rejection::Duplicate.code())] = 1;
        expected[usize::from(Rejection::NeverSentTick.code())] = 1;
        assert_eq!(header.answered_nothing, expected);
        assert!(
            batch.iter().all(|m| m.stand_in == 0),
            "every tick answered well"
        );
        // Counted once: the next batch starts from nothing.
        send(&mut s, 2, secs(1));
        for local in 0..3 {
            s.on_sample(local, &[answer(local, 2)]);
        }
        let header = s
            .next_batch(secs(2), DEADLINE, &mut batch)
            .expect("complete");
        assert_eq!(header.answered_nothing, [0; REJECTION_REASONS]);
        let counted: Vec<_> = s.tally().per_robot().collect();
        assert_eq!(
            counted,
            [
                (10, Rejection::Duplicate, 1),
                (11, Rejection::NeverSentTick, 1)
            ]
        );
    }

    #[test]
    fn a_bad_answer_answers_its_tick_with_a_stand_in_naming_the_reason() {
        let mut s = connected();
        let mut batch = Vec::new();
        send(&mut s, 1, secs(0));
        let mut bad = answer(1, 1);
        bad.estimate = CELLS as u16;
        s.on_sample(1, &[bad]);
        // Another robot's index on robot 12's own service answers 12's tick, badly.
        s.on_sample(2, &[answer(0, 1)]);
        s.on_sample(0, &[answer(0, 1)]);
        s.next_batch(secs(1), DEADLINE, &mut batch)
            .expect("complete");
        assert_eq!(
            Rejection::of_stand_in(&batch[1]),
            Some(Rejection::EstimateOutOfRange)
        );
        assert_eq!(
            Rejection::of_stand_in(&batch[2]),
            Some(Rejection::WrongRobot)
        );
        assert_eq!((batch[1].robot, batch[2].robot), (11, 12));
        assert_eq!(batch[0].stand_in, 0);
    }

    #[test]
    fn a_robot_past_the_deadline_is_stood_in_for_as_late_and_waited_for_again_once_it_answers() {
        let mut s = connected();
        let mut batch = Vec::new();
        send(&mut s, 1, secs(0));
        s.on_sample(0, &[answer(0, 1)]);
        s.on_sample(1, &[answer(1, 1)]);
        assert!(
            s.next_batch(DEADLINE, DEADLINE, &mut batch).is_none(),
            "not yet"
        );
        s.next_batch(DEADLINE + secs(1), DEADLINE, &mut batch)
            .expect("robot 12 stood in for");
        assert!(batch[2].is_late() && !batch[0].is_late());
        assert_eq!(s.answering(), 2);
        // While it is late, a tick the others have answered is not waited for.
        send(&mut s, 2, secs(7));
        s.on_sample(0, &[answer(0, 2)]);
        s.on_sample(1, &[answer(1, 2)]);
        s.next_batch(secs(7), DEADLINE, &mut batch)
            .expect("only the late robot left");
        assert!(batch[2].is_late());
        // It catches up on the newest tick: waited for again from the next one.
        s.on_sample(2, &[answer(2, 1), answer(2, 2)]);
        assert_eq!(s.answering(), 3);
        send(&mut s, 3, secs(8));
        s.on_sample(0, &[answer(0, 3)]);
        s.on_sample(1, &[answer(1, 3)]);
        assert!(s.next_batch(secs(8), DEADLINE, &mut batch).is_none());
        s.on_sample(2, &[answer(2, 3)]);
        s.next_batch(secs(8), DEADLINE, &mut batch)
            .expect("complete");
        assert!(batch.iter().all(|m| m.stand_in == 0));
    }

    #[test]
    fn a_dead_robot_is_stood_in_for_and_sent_nothing_until_a_new_process_says_hello() {
        let mut s = connected();
        let mut batch = Vec::new();
        send(&mut s, 1, secs(0));
        s.on_sample(0, &[answer(0, 1)]);
        s.on_sample(2, &[answer(2, 1)]);
        s.on_dead(11, pid(1));
        s.next_batch(secs(1), DEADLINE, &mut batch)
            .expect("stood in for");
        assert!(batch[1].is_missing() && !batch[1].is_late());
        let ticks = [bits(2)];
        assert_eq!(s.route(1, &ticks), Route::Skip);
        assert!(!s.needs_wake(1));
        assert_eq!(s.alive().collect::<Vec<_>>(), [0, 2]);
        // What a dead robot's old process still sends is not read.
        s.on_sample(1, &[answer(1, 2)]);
        assert_eq!(s.tally().per_robot().count(), 0);
        // A new process says hello: it gets the next ticks, in a sample.
        assert_eq!(s.on_sample(1, &[EstimateMsg::hello(11, 4242)]), Some(11));
        assert_eq!(s.route(1, &ticks), Route::Sample);
        assert!(s.needs_wake(1));
    }

    #[test]
    fn a_new_process_whose_hello_comes_before_the_old_ones_death_notice_stays_alive() {
        let mut s = connected();
        send(&mut s, 1, secs(0));
        assert_eq!(s.on_sample(1, &[EstimateMsg::hello(11, 4242)]), None);
        s.on_dead(11, pid(1));
        assert_eq!(s.route(1, &[bits(2)]), Route::Sample);
        // Tick 1 was open when the old process died: stood in for.
        let mut batch = Vec::new();
        s.on_sample(0, &[answer(0, 1)]);
        s.on_sample(2, &[answer(2, 1)]);
        s.next_batch(secs(1), DEADLINE, &mut batch)
            .expect("complete");
        assert!(batch[1].is_missing());
    }

    #[test]
    fn a_robot_in_step_gets_its_next_tick_carried_by_its_wake_up_and_several_in_a_sample() {
        let mut s = connected();
        send(&mut s, 1, secs(0));
        assert_eq!(
            s.route(0, &[bits(2)]),
            Route::Sample,
            "has answered nothing"
        );
        s.on_sample(0, &[answer(0, 1)]);
        assert_eq!(s.route(0, &[bits(2)]), Route::Carry);
        assert!(!s.needs_wake(0));
        assert_eq!(s.route(0, &[bits(2), bits(3)]), Route::Sample);
        assert!(s.needs_wake(0));
    }

    #[test]
    fn a_sample_longer_than_the_window_is_read_only_up_to_the_window() {
        let mut s = connected();
        let mut batch = Vec::new();
        send(&mut s, 1, secs(0));
        s.on_sample(0, &[answer(0, 1), answer(0, 2), answer(0, 3), answer(0, 4)]);
        for local in 1..3 {
            s.on_sample(local, &[answer(local, 1)]);
        }
        let header = s
            .next_batch(secs(1), DEADLINE, &mut batch)
            .expect("complete");
        // Two read (tick 1, and tick 2 never sent), two not read at all.
        let mut expected = [0; REJECTION_REASONS];
        expected[usize::from(Rejection::Flood.code())] = 2;
        expected[usize::from(Rejection::NeverSentTick.code())] = 1;
        assert_eq!(header.answered_nothing, expected);
    }
}
