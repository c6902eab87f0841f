//! The monitor's side of the view: every finished tick goes to the live board (whole only
//! while a browser looks) and, at most ten times a second, to the `live` service for any
//! iceoryx2 observer; walk positions are taken from the world and recorded in
//! `positions.bin`. Nothing here can hold the monitor up: the board is a short lock, the
//! services drop what nobody reads.

use std::cell::RefCell;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::rc::Rc;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::error::BoxedContext as _;
use anyhow::Context as _;

use swarm_monitor::{Aggregator, FinishedTick};
use swarm_transport::{LiveOut, MonitorPorts, PositionsIn};
use swarm_view::board::cell_distance;
use swarm_view::faults::FaultDesk;
use swarm_view::pace::{PaceControl, PaceState};

/// The environment variable that hands the monitor its live view's token (never the
/// spec, which robots' hosts receive).
pub const LIVE_TOKEN: &str = "SWARM_LIVE_TOKEN";
use swarm_view::replay::{POSITIONS_FILE, encode_positions};
use swarm_view::server::{Server, Steering};
use swarm_view::{Board, FRAMES_PER_S, Layout, TickFrame};
use swarm_wire::control::Fault;
use swarm_wire::{LiveFrame, RunSpec};

/// iceoryx2 observers the `live` service takes at once.
pub const MAX_OBSERVERS: usize = 8;

/// What the monitor runs for the view.
pub struct Live {
    positions_in: Option<PositionsIn>,
    recording: Option<BufWriter<File>>,
    latest_positions: Rc<RefCell<Option<Vec<[f32; 2]>>>>,
    board: Option<Arc<Board>>,
    server: Option<Server>,
    /// The pace the page asks for and the faults it injects (`--live` only).
    steering: Option<Steering>,
    held_back: HeldBack,
    record_buf: Vec<u8>,
}

impl Live {
    /// Sets up the view of `spec`'s run around `agg`: the live service always, the
    /// positions when the world records them, the HTTP server with `--live`.
    pub fn start(
        spec: &RunSpec,
        ports: &MonitorPorts,
        agg: &mut Aggregator<BufWriter<File>>,
    ) -> anyhow::Result<Self> {
        let scenario = &spec.scenario;
        let model = &scenario.model;
        let live_out = ports
            .live_out(&spec.run, MAX_OBSERVERS)
            .context("opening the live service")?;
        let (positions_in, recording) = match (spec.positions_every, &spec.out) {
            (0, _) | (_, None) => (None, None),
            (_, Some(out)) => {
                let path = out.join(POSITIONS_FILE);
                let file =
                    File::create(&path).with_context(|| format!("creating {}", path.display()))?;
                (
                    Some(
                        ports
                            .positions_in(&spec.run)
                            .context("opening the positions")?,
                    ),
                    Some(BufWriter::new(file)),
                )
            }
        };
        let (board, server, steering) = match &spec.live {
            None => (None, None, None),
            Some(addr) => {
                let board = Board::live(
                    model.robots,
                    model.cells(),
                    model.ring,
                    swarm_view::board::Goal::of(model.control.as_ref()),
                );
                let mut layout = Layout::of(scenario, spec.seed, "live");
                layout.hosts = spec.gateway.as_ref().map_or_else(Vec::new, |g| {
                    g.hosts.iter().map(|h| h.robots.to_string()).collect()
                });
                let token = std::env::var(LIVE_TOKEN).ok();
                let steering = Steering {
                    pace: Arc::new(PaceControl::default()),
                    faults: Arc::new(FaultDesk::new(
                        model.robots as u32,
                        layout.hosts.len() as u32,
                    )),
                };
                let server =
                    Server::start_live(addr, layout, board.clone(), token, steering.clone())
                        .context("starting the live view")?;
                (Some(board), Some(server), Some(steering))
            }
        };
        let latest_positions = Rc::new(RefCell::new(None));
        let held_back = HeldBack::default();
        let mut sink = Sink {
            live_out,
            board: board.clone(),
            positions: latest_positions.clone(),
            cells: model.cells(),
            ring: model.ring,
            ticks: spec.ticks(),
            targets: model
                .control
                .as_ref()
                .and_then(|c| c.home_targets())
                .map(<[u16]>::to_vec),
            last_sent: None,
            held_back: held_back.clone(),
        };
        agg.on_tick(move |t| sink.take(t));
        Ok(Self {
            positions_in,
            recording,
            latest_positions,
            board,
            server,
            steering,
            held_back,
            record_buf: Vec::new(),
        })
    }

    /// `robots` have said hello so far: the page shows it while the run starts.
    pub fn connected(&self, robots: u32) {
        if let Some(board) = &self.board {
            board.set_connected(robots);
        }
    }

    /// The pace the page asks for now (without a live view: run as the spec says).
    pub fn pace(&self) -> PaceState {
        self.steering
            .as_ref()
            .map(|s| s.pace.state())
            .unwrap_or_default()
    }

    /// The faults the page asked for since the last call, handed on at `tick`.
    pub fn faults(&self, tick: u32) -> Vec<Fault> {
        self.steering
            .as_ref()
            .map(|s| s.faults.take(tick))
            .unwrap_or_default()
    }

    /// Takes in the positions the world sent since the last call.
    pub fn poll(&mut self) -> anyhow::Result<()> {
        if let Some(board) = &self.board {
            let mut held = self.held_back.borrow_mut();
            if held
                .as_ref()
                .is_some_and(|(at, _)| at.elapsed() >= board.frame_interval())
                && let Some((_, frame)) = held.take()
            {
                board.show_whole(frame);
            }
        }
        let Some(input) = &self.positions_in else {
            return Ok(());
        };
        let mut newest = None;
        let buf = &mut self.record_buf;
        buf.clear();
        input
            .drain(|tick, positions| {
                let p: Vec<[f32; 2]> = positions.iter().map(|p| [p.x, p.y]).collect();
                encode_positions(tick, &p, buf);
                newest = Some(p);
            })
            .context("reading the positions")?;
        if let Some(file) = self.recording.as_mut()
            && !buf.is_empty()
        {
            file.write_all(buf)
                .with_context(|| format!("writing {POSITIONS_FILE}"))?;
        }
        if newest.is_some() {
            *self.latest_positions.borrow_mut() = newest;
        }
        Ok(())
    }

    /// The run is over: the page is told, the recording flushed. A browser gets a last
    /// round of frames before the server goes.
    pub fn finish(mut self) -> anyhow::Result<()> {
        let _ = self.poll();
        if let Some(board) = &self.board {
            board.finish();
        }
        if let Some(mut file) = self.recording.take() {
            file.flush()
                .with_context(|| format!("writing {POSITIONS_FILE}"))?;
        }
        if let (Some(_), Some(board)) = (&self.server, &self.board) {
            std::thread::sleep(3 * board.frame_interval());
        }
        Ok(())
    }
}

/// What every finished tick is handed to.
struct Sink {
    live_out: LiveOut,
    board: Option<Arc<Board>>,
    positions: Rc<RefCell<Option<Vec<[f32; 2]>>>>,
    cells: usize,
    ring: bool,
    ticks: u32,
    targets: Option<Vec<u16>>,
    last_sent: Option<Instant>,
    /// The last tick whole when the board took it thin, and when: the page is shown it
    /// once no tick has followed for a frame's time (a held run, slow robots).
    held_back: HeldBack,
}

/// A tick the board took without its posteriors, whole, and when it came.
type HeldBack = Rc<RefCell<Option<(Instant, TickFrame)>>>;

impl Sink {
    fn take(&mut self, t: &FinishedTick) {
        let due = self
            .last_sent
            .is_none_or(|at| at.elapsed() >= Duration::from_millis(1000 / u64::from(FRAMES_PER_S)));
        if due || t.tick == self.ticks {
            self.last_sent = Some(Instant::now());
            let _ = self.live_out.send(self.live_frame(t));
        }
        let Some(board) = &self.board else {
            return;
        };
        // The last tick always whole: it is the frame a page shows once the run is over.
        let whole = board.wants_frames() || t.tick == self.ticks;
        // A tick is copied whole only where a page may be shown it: now, or as the last
        // tick held back for a page that is looking. Unwatched, the run pays for points.
        let copied_whole = whole || board.is_watched();
        let mut frame = TickFrame {
            tick: t.tick,
            truth: t.truth.iter().map(|c| c.unwrap_or(0)).collect(),
            estimate: t.estimates.iter().map(|e| e.map(|(c, _)| c)).collect(),
            mean_entropy: t.mean_entropy,
            prediction_cell: t.prediction_cell as u16,
            posteriors: if copied_whole {
                t.posteriors.to_vec()
            } else {
                Vec::new()
            },
            positions: if copied_whole {
                self.positions.borrow().clone()
            } else {
                None
            },
            dead: t.dead.to_vec(),
            lost: t.counts.lost,
            late: t.counts.late,
            rejected: t.counts.rejected_ticks,
            gaps: t.counts.gaps,
        };
        if whole || !copied_whole {
            *self.held_back.borrow_mut() = None;
            board.push(frame);
        } else {
            let posteriors = std::mem::take(&mut frame.posteriors);
            let positions = frame.positions.take();
            board.push(frame.clone());
            frame.posteriors = posteriors;
            frame.positions = positions;
            *self.held_back.borrow_mut() = Some((Instant::now(), frame));
        }
    }

    fn live_frame(&self, t: &FinishedTick) -> LiveFrame {
        let (mut scored, mut exact, mut within_one) = (0, 0, 0);
        for (truth, e) in t.truth.iter().zip(t.estimates) {
            if let (Some(truth), Some((cell, _))) = (truth, e) {
                scored += 1;
                let off = cell_distance(*cell, *truth, self.cells, self.ring);
                exact += u32::from(off == 0);
                within_one += u32::from(off <= 1);
            }
        }
        let at_target = self.targets.as_ref().map_or(0, |targets| {
            t.truth
                .iter()
                .zip(targets)
                .filter(|(c, target)| **c == Some(**target))
                .count() as u32
        });
        LiveFrame {
            tick: t.tick,
            ticks: self.ticks,
            scored,
            exact,
            within_one,
            at_target,
            lost: t.counts.lost,
            late: t.counts.late,
            rejected: t.counts.rejected_ticks,
            mean_entropy: t.mean_entropy,
        }
    }
}
