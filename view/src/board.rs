//! The board between the producer of ticks and the browsers: one summary point per tick
//! (kept for the whole run, a few numbers each), and the newest tick in full while a browser
//! is looking (or every tick, for a replay).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use serde::Serialize;

/// One tick in full, as the producer hands it over.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TickFrame {
    /// The tick, from 1.
    pub tick: u32,
    /// Robot `i`'s true cell.
    pub truth: Vec<u16>,
    /// Robot `i`'s estimate, `None` where it is missing (lost, late, rejected).
    pub estimate: Vec<Option<u16>>,
    /// Mean posterior entropy over the robots with an estimate, nats.
    pub mean_entropy: f64,
    /// The prediction-only guess of this tick (`argmax` of the expected occupancy).
    pub prediction_cell: u16,
    /// Every robot's posterior, `M` entries each (empty when not kept).
    pub posteriors: Vec<f32>,
    /// Walk worlds: every robot's position at the newest recorded tick, m.
    pub positions: Option<Vec<[f32; 2]>>,
    /// Robots whose process is gone at this tick.
    pub dead: Vec<u32>,
    /// Counts up to this tick.
    pub lost: u64,
    /// Late `(tick, robot)` pairs up to this tick.
    pub late: u64,
    /// Rejected `(tick, robot)` pairs up to this tick.
    pub rejected: u64,
    /// Ticks robots predicted through up to this tick.
    pub gaps: u64,
}

/// A tick's numbers for the curves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Point {
    /// The tick.
    pub tick: u32,
    /// Fraction of this tick's estimates equal to the true cell (`None`: no estimate).
    pub exact: Option<f64>,
    /// Fraction at most one cell off (wrapped on a ring).
    pub within_one: Option<f64>,
    /// Fraction of the robots in the prediction-only guess's cell.
    pub prediction_only: f64,
    /// Mean posterior entropy, nats.
    pub mean_entropy: Option<f64>,
    /// Fraction of the robots at their target, in a run of the home task.
    pub at_target: Option<f64>,
    /// Total variation distance of the true occupancy to the target, in a run of the
    /// spread task.
    pub distance: Option<f64>,
}

/// What a run with control aims at: a target cell per robot (home) or a target occupancy
/// (spread).
#[derive(Debug, Clone, PartialEq)]
pub enum Goal {
    /// Robot `i`'s target cell.
    Cells(Vec<u16>),
    /// The fraction of the robots each cell should hold.
    Occupancy(swarm_config::SpreadTask),
}

impl Goal {
    /// The goal of a run with `control` (`None` without).
    pub fn of(control: Option<&swarm_config::Control>) -> Option<Self> {
        let control = control?;
        Some(match &control.spread {
            Some(task) => Goal::Occupancy(task.clone()),
            None => Goal::Cells(control.targets.clone()),
        })
    }
}

impl Point {
    /// The numbers of `frame` (cells `cells`, on a ring or not, aiming at `goal`).
    pub fn of(frame: &TickFrame, cells: usize, ring: bool, goal: Option<&Goal>) -> Self {
        let (mut scored, mut right, mut near) = (0usize, 0usize, 0usize);
        for (truth, estimate) in frame.truth.iter().zip(&frame.estimate) {
            let Some(e) = estimate else { continue };
            scored += 1;
            let off = cell_distance(*e, *truth, cells, ring);
            right += usize::from(off == 0);
            near += usize::from(off <= 1);
        }
        let robots = frame.truth.len().max(1) as f64;
        let fraction = |n: usize| (scored > 0).then(|| n as f64 / scored as f64);
        Self {
            tick: frame.tick,
            exact: fraction(right),
            within_one: fraction(near),
            prediction_only: frame
                .truth
                .iter()
                .filter(|t| **t == frame.prediction_cell)
                .count() as f64
                / robots,
            mean_entropy: (scored > 0).then_some(frame.mean_entropy),
            at_target: match goal {
                Some(Goal::Cells(targets)) => Some(
                    frame
                        .truth
                        .iter()
                        .zip(targets)
                        .filter(|(c, t)| c == t)
                        .count() as f64
                        / robots,
                ),
                _ => None,
            },
            distance: match goal {
                Some(Goal::Occupancy(task)) if !frame.truth.is_empty() => {
                    Some(task.distance(&frame.truth))
                }
                _ => None,
            },
        }
    }
}

/// `|estimate - truth|` in cells, wrapped on a ring (`swarm_config::model::cell_error`).
pub fn cell_distance(estimate: u16, truth: u16, cells: usize, ring: bool) -> usize {
    swarm_config::model::cell_error(usize::from(estimate), usize::from(truth), cells, ring)
        .unsigned_abs() as usize
}

/// Whole frames a live board keeps besides the newest: a page that asks for a robot of
/// the frame it shows gets that frame's tick, not a newer one (at most ten frames a
/// second are kept, so this is most of a second).
pub const RECENT_FRAMES: usize = 8;

#[derive(Debug, Default)]
struct Inner {
    points: Vec<Point>,
    /// A live board's last [`RECENT_FRAMES`] whole frames, the newest last.
    recent: std::collections::VecDeque<Arc<TickFrame>>,
    /// A replay's every tick.
    all: Vec<Arc<TickFrame>>,
}

impl Inner {
    /// The newest whole frame (a live board's, or a replay's last).
    fn latest(&self) -> Option<&Arc<TickFrame>> {
        self.recent.back().or(self.all.last())
    }

    /// Keeps `frame` as the newest of a live board's recent frames.
    fn keep_recent(&mut self, frame: Arc<TickFrame>) {
        if self.recent.len() == RECENT_FRAMES {
            self.recent.pop_front();
        }
        self.recent.push_back(frame);
    }
}

/// Shared between the producer and the server.
#[derive(Debug)]
pub struct Board {
    cells: usize,
    ring: bool,
    goal: Option<Goal>,
    replay: bool,
    /// Time between two whole frames.
    every: std::time::Duration,
    inner: Mutex<Inner>,
    watchers: AtomicUsize,
    finished: AtomicBool,
    /// Robots that have said hello, while the run starts.
    connected: std::sync::atomic::AtomicU32,
    /// When the last whole frame was kept (live boards keep at most
    /// [`crate::frames_per_s`] a second: a browser is never sent more).
    kept_at: Mutex<Option<std::time::Instant>>,
}

impl Board {
    /// A live board for a run of `robots` robots and `cells` cells.
    pub fn live(robots: usize, cells: usize, ring: bool, goal: Option<Goal>) -> Arc<Self> {
        let mut board = Self::new(cells, ring, goal, false);
        board.every = crate::frame_interval(robots);
        Arc::new(board)
    }

    /// A replay board: every tick is kept.
    pub fn replay(cells: usize, ring: bool, goal: Option<Goal>) -> Arc<Self> {
        Arc::new(Self::new(cells, ring, goal, true))
    }

    fn new(cells: usize, ring: bool, goal: Option<Goal>, replay: bool) -> Self {
        Self {
            cells,
            ring,
            goal,
            replay,
            every: crate::frame_interval(1),
            inner: Mutex::new(Inner::default()),
            watchers: AtomicUsize::new(0),
            finished: AtomicBool::new(false),
            connected: std::sync::atomic::AtomicU32::new(0),
            kept_at: Mutex::new(None),
        }
    }

    /// Whether the producer should hand over whole ticks (a browser is looking, or this
    /// is a replay); otherwise [`Board::push`] is given summaries only and the run pays
    /// nothing for the view but one point per tick.
    pub fn wants_frames(&self) -> bool {
        if self.replay {
            return true;
        }
        if self.watchers.load(Ordering::Relaxed) == 0 {
            return false;
        }
        let every = self.every;
        let mut kept = self.kept_at.lock().unwrap_or_else(|e| e.into_inner());
        let due = kept.is_none_or(|at| at.elapsed() >= every);
        if due {
            *kept = Some(std::time::Instant::now());
        }
        due
    }

    /// Whether a browser is looking now (a replay counts as always looked at).
    pub fn is_watched(&self) -> bool {
        self.replay || self.watchers.load(Ordering::Relaxed) > 0
    }

    /// Takes in a finished tick. A live board keeps it whole only if it carries posteriors
    /// (the producer fills them in when [`Board::wants_frames`] says so, at most ten times a
    /// second); otherwise only its point.
    pub fn push(&self, frame: TickFrame) {
        let point = Point::of(&frame, self.cells, self.ring, self.goal.as_ref());
        let keep = !frame.truth.is_empty() && (self.replay || !frame.posteriors.is_empty());
        let mut inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        inner.points.push(point);
        if keep {
            let frame = Arc::new(frame);
            if self.replay {
                inner.all.push(frame);
            } else {
                inner.keep_recent(frame);
            }
        }
    }

    /// Makes `frame`, a tick already pushed without its posteriors, the one the page
    /// shows: for the last tick before the run holds or slows down, which would otherwise
    /// stay a thin frame behind the newest whole one. Its point is not added again.
    pub fn show_whole(&self, frame: TickFrame) {
        let mut inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        if inner.latest().is_none_or(|l| l.tick < frame.tick) {
            inner.keep_recent(Arc::new(frame));
        }
    }

    /// `robots` have said hello so far (the page shows the start-up).
    pub fn set_connected(&self, robots: u32) {
        self.connected.store(robots, Ordering::Relaxed);
    }

    /// Robots that have said hello so far.
    pub fn connected(&self) -> u32 {
        self.connected.load(Ordering::Relaxed)
    }

    /// The run is over (the page stops waiting for ticks).
    pub fn finish(&self) {
        self.finished.store(true, Ordering::Relaxed);
    }

    /// Whether [`Board::finish`] was called.
    pub fn is_finished(&self) -> bool {
        self.finished.load(Ordering::Relaxed)
    }

    /// A browser starts or stops looking.
    pub(crate) fn watching(&self, on: bool) {
        if on {
            self.watchers.fetch_add(1, Ordering::Relaxed);
        } else {
            self.watchers.fetch_sub(1, Ordering::Relaxed);
        }
    }

    /// The points from index `from` on, and the newest frame.
    pub(crate) fn since(&self, from: usize) -> (Vec<Point>, Option<Arc<TickFrame>>) {
        let (points, latest, _) = self.newest_since(from, usize::MAX);
        (points, latest)
    }

    /// The points from index `from` on, at most the newest `most` of them, the newest
    /// frame, and the index after the last point.
    pub(crate) fn newest_since(
        &self,
        from: usize,
        most: usize,
    ) -> (Vec<Point>, Option<Arc<TickFrame>>, usize) {
        let inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        let end = inner.points.len();
        let start = from.max(end.saturating_sub(most)).min(end);
        (inner.points[start..].to_vec(), inner.latest().cloned(), end)
    }

    /// A replay's frame of `tick`; live, that frame if it is one of the recent ones, else
    /// the newest.
    pub(crate) fn frame(&self, tick: Option<u32>) -> Option<Arc<TickFrame>> {
        let inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        match tick {
            Some(t) if self.replay => t
                .checked_sub(1)
                .and_then(|i| inner.all.get(i as usize))
                .cloned(),
            Some(t) => inner
                .recent
                .iter()
                .rev()
                .find(|f| f.tick == t)
                .or(inner.latest())
                .cloned(),
            None => inner.latest().cloned(),
        }
    }

    /// Cells of the run.
    pub fn cells(&self) -> usize {
        self.cells
    }

    /// Whether errors wrap.
    pub fn ring(&self) -> bool {
        self.ring
    }

    /// Time between two frames a browser is sent.
    pub fn frame_interval(&self) -> std::time::Duration {
        self.every
    }
}

/// A frame as the page reads it: per cell the true and estimated occupancy, per robot
/// `[true cell, estimate or -1, status]` (status 0 right, 1 one cell off, 2 wrong,
/// 3 missing, 4 dead), and the counters.
#[derive(Debug, Serialize)]
pub struct FrameView<'a> {
    tick: u32,
    true_counts: Vec<u32>,
    estimated_counts: Vec<u32>,
    robots: Vec<[i32; 3]>,
    positions: &'a Option<Vec<[f32; 2]>>,
    dead: &'a [u32],
    lost: u64,
    late: u64,
    rejected: u64,
    gaps: u64,
}

/// [`FrameView`] of `frame`.
pub fn frame_view(frame: &TickFrame, cells: usize, ring: bool) -> FrameView<'_> {
    let mut true_counts = vec![0u32; cells];
    let mut estimated_counts = vec![0u32; cells];
    let mut dead = frame.dead.iter().peekable();
    let robots: Vec<[i32; 3]> = frame
        .truth
        .iter()
        .zip(&frame.estimate)
        .enumerate()
        .map(|(i, (truth, estimate))| {
            if let Some(c) = true_counts.get_mut(usize::from(*truth)) {
                *c += 1;
            }
            while dead.next_if(|d| (**d as usize) < i).is_some() {}
            let is_dead = dead.next_if(|d| **d as usize == i).is_some();
            let status = match estimate {
                _ if is_dead => 4,
                None => 3,
                Some(e) => {
                    if let Some(c) = estimated_counts.get_mut(usize::from(*e)) {
                        *c += 1;
                    }
                    cell_distance(*e, *truth, cells, ring).min(2) as i32
                }
            };
            [i32::from(*truth), estimate.map_or(-1, i32::from), status]
        })
        .collect();
    FrameView {
        tick: frame.tick,
        true_counts,
        estimated_counts,
        robots,
        positions: &frame.positions,
        dead: &frame.dead,
        lost: frame.lost,
        late: frame.late,
        rejected: frame.rejected,
        gaps: frame.gaps,
    }
}

/// [`frame_view`] as JSON.
pub fn frame_json(frame: &TickFrame, cells: usize, ring: bool) -> serde_json::Value {
    serde_json::to_value(frame_view(frame, cells, ring)).expect("a frame serialises")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame() -> TickFrame {
        TickFrame {
            tick: 3,
            truth: vec![0, 1, 2, 9],
            estimate: vec![Some(0), Some(2), None, Some(0)],
            mean_entropy: 1.5,
            prediction_cell: 1,
            ..TickFrame::default()
        }
    }

    #[test]
    fn a_point_scores_the_estimates_of_its_tick_with_wrapped_errors() {
        let p = Point::of(&frame(), 10, true, Some(&Goal::Cells(vec![0, 0, 2, 9])));
        // Three estimates: right (0/0), one off (2/1), one off across the wrap (0/9).
        assert_eq!(p.exact, Some(1.0 / 3.0));
        assert_eq!(p.within_one, Some(1.0));
        assert_eq!(p.prediction_only, 0.25);
        assert_eq!(p.at_target, Some(0.75));
        assert_eq!(p.distance, None);
        let mut target = vec![0.0; 10];
        target[0] = 1.0;
        let spread = Goal::Occupancy(swarm_config::SpreadTask {
            target,
            rule: "list".into(),
            move_probability: vec![1.0; 10],
            belief: swarm_config::SpreadBelief::Argmax,
        });
        let d = Point::of(&frame(), 10, true, Some(&spread));
        let truth = &frame().truth;
        let away = truth.iter().filter(|c| **c != 0).count() as f64 / truth.len() as f64;
        assert_eq!((d.at_target, d.distance), (None, Some(away)));
        let flat = Point::of(&frame(), 10, false, None);
        assert_eq!(flat.within_one, Some(2.0 / 3.0));
    }

    #[test]
    fn the_board_keeps_whole_frames_only_while_someone_looks() {
        let board = Board::live(4, 10, true, None);
        board.push(frame());
        assert!(board.since(0).1.is_none(), "no browser, no frame kept");
        board.watching(true);
        assert!(board.wants_frames());
        assert!(!board.wants_frames(), "at most ten whole frames a second");
        board.push(TickFrame {
            tick: 4,
            posteriors: vec![0.1; 40],
            ..frame()
        });
        let (points, latest) = board.since(1);
        assert_eq!(points.len(), 1);
        assert_eq!(latest.unwrap().tick, 4);
        let json = frame_json(&frame(), 10, true);
        assert_eq!(json["true_counts"][9], 1);
        assert_eq!(json["estimated_counts"][0], 2);
        assert_eq!(json["robots"][2], serde_json::json!([2, -1, 3]));
    }

    #[test]
    fn a_live_board_answers_for_a_recent_tick_with_that_tick_not_the_newest() {
        let board = Board::live(4, 10, true, None);
        for tick in 1..=20 {
            board.push(TickFrame {
                tick,
                posteriors: vec![0.1; 40],
                ..frame()
            });
        }
        let newest = 20;
        assert_eq!(board.frame(None).unwrap().tick, newest);
        let oldest_kept = newest - RECENT_FRAMES as u32 + 1;
        assert_eq!(board.frame(Some(oldest_kept)).unwrap().tick, oldest_kept);
        assert_eq!(board.frame(Some(17)).unwrap().tick, 17);
        // Older than what is kept: the newest, as before.
        assert_eq!(board.frame(Some(oldest_kept - 1)).unwrap().tick, newest);
    }
}
