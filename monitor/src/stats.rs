//! The accumulators the monitor feeds with every finalised `(tick, robot)`: one per
//! statistic of the report, each knowing nothing of the others or of how ticks are joined.

use std::collections::BTreeMap;
use std::io::Write;

use swarm_config::Model;
use swarm_robot::argmax_lowest;

use crate::records::TruthRecord;
use crate::report::{Accuracy, CellFidelity, Rejoin};

/// Exact and within-one accuracy, the error histogram, and the prediction-only guess scored
/// on the same `(tick, robot)` pairs.
#[derive(Debug, Clone)]
pub struct Scores {
    /// Count of each error `e`, at index `e + M - 1` (errors lie in `-(M-1)..=M-1`).
    errors: Vec<u64>,
    exact: u64,
    within_one: u64,
    prediction_exact: u64,
    scored: u64,
}

impl Scores {
    /// Scores for `cells` cells.
    pub fn new(cells: usize) -> Self {
        Self {
            errors: vec![0; 2 * cells - 1],
            exact: 0,
            within_one: 0,
            prediction_exact: 0,
            scored: 0,
        }
    }

    /// Scores one estimate whose (wrapped) error is `error`; `prediction_right`: the
    /// prediction-only guess was the true cell.
    pub fn add(&mut self, error: i64, prediction_right: bool) {
        let offset = (self.errors.len() / 2) as i64;
        self.errors[(error + offset) as usize] += 1;
        self.exact += u64::from(error == 0);
        self.within_one += u64::from(error.abs() <= 1);
        self.prediction_exact += u64::from(prediction_right);
        self.scored += 1;
    }

    /// The accuracy so far (0 before anything is scored).
    pub fn accuracy(&self) -> Accuracy {
        let n = self.scored.max(1) as f64;
        Accuracy {
            exact: self.exact as f64 / n,
            within_one: self.within_one as f64 / n,
            scored: self.scored,
            error_histogram: self
                .error_counts()
                .map(|(e, c)| (e.to_string(), c))
                .collect(),
        }
    }

    /// Accuracy of the prediction-only guess on the same estimates.
    pub fn prediction_exact(&self) -> f64 {
        self.prediction_exact as f64 / self.scored.max(1) as f64
    }

    /// `(error, count)` for every error that occurred, in increasing order.
    pub fn error_counts(&self) -> impl Iterator<Item = (i64, u64)> + '_ {
        let offset = (self.errors.len() / 2) as i64;
        self.errors
            .iter()
            .enumerate()
            .filter(|(_, c)| **c > 0)
            .map(move |(i, c)| (i as i64 - offset, *c))
    }
}

/// Per cell: robot-ticks, collisions the world produced, and the robots' predicted
/// collision probability summed over those robot-ticks.
#[derive(Debug, Clone)]
pub struct Fidelity {
    cells: Vec<(u64, u64, f64)>,
}

impl Fidelity {
    /// Fidelity for `cells` cells.
    pub fn new(cells: usize) -> Self {
        Self {
            cells: vec![(0, 0, 0.0); cells],
        }
    }

    /// A robot in `cell` that `collided`, where the model predicted `predicted`.
    pub fn add(&mut self, cell: usize, collided: bool, predicted: f64) {
        let f = &mut self.cells[cell];
        f.0 += 1;
        f.1 += u64::from(collided);
        f.2 += predicted;
    }

    /// Observed against predicted collision rate, per cell.
    pub fn report(&self) -> Vec<CellFidelity> {
        self.cells
            .iter()
            .enumerate()
            .map(|(cell, &(visits, hits, predicted))| {
                let n = visits.max(1) as f64;
                CellFidelity {
                    cell,
                    visits,
                    observed_collision_rate: hits as f64 / n,
                    predicted_collision_rate: predicted / n,
                }
            })
            .collect()
    }
}

/// Estimates that never arrived: how many, and per robot the first tick one was missing;
/// apart from them, the ticks robots were late for (alive, but not answering in time).
#[derive(Debug, Clone, Default)]
pub struct Liveness {
    /// `(tick, robot)` pairs without an estimate because the robot's process was gone.
    pub lost: u64,
    missing_from: BTreeMap<u32, u32>,
    /// `(tick, robot)` pairs without an estimate because the robot was late.
    pub late: u64,
    /// `(tick, robot)` pairs whose answer the shard rejected.
    pub rejected_ticks: u64,
    late_robots: BTreeMap<u32, (u32, u64)>,
}

impl Liveness {
    /// Robot `robot`'s estimate of tick `tick` never came.
    pub fn add_missing(&mut self, robot: u32, tick: u32) {
        self.lost += 1;
        self.missing_from.entry(robot).or_insert(tick);
    }

    /// Robot `robot` did not answer tick `tick` in time.
    pub fn add_late(&mut self, robot: u32, tick: u32) {
        self.late += 1;
        self.late_robots.entry(robot).or_insert((tick, 0)).1 += 1;
    }

    /// Per late robot: its first late tick and its number of late ticks.
    pub fn late_robots(&self) -> &BTreeMap<u32, (u32, u64)> {
        &self.late_robots
    }

    /// Robots with missing estimates and the first tick each went missing.
    pub fn missing_from(&self) -> &BTreeMap<u32, u32> {
        &self.missing_from
    }
}

/// Robots whose estimates come back after missing ones (a restarted process), and how long
/// each took to be as sure as the swarm again.
#[derive(Debug, Clone)]
pub struct Rejoins {
    /// Per robot: the tick since which its estimates are missing, while they are.
    gone_since: Vec<Option<u32>>,
    /// Per robot: the rejoin whose re-convergence is still being watched.
    converging: Vec<Option<usize>>,
    rejoins: Vec<Rejoin>,
}

impl Rejoins {
    /// For a swarm of `robots`.
    pub fn new(robots: usize) -> Self {
        Self {
            gone_since: vec![None; robots],
            converging: vec![None; robots],
            rejoins: Vec::new(),
        }
    }

    /// Takes in tick `tick`'s estimates (`(cell, entropy)` per robot, `None` where missing)
    /// and the swarm's mean entropy at that tick.
    pub fn add_tick(&mut self, tick: u32, estimates: &[Option<(u16, f64)>], mean_entropy: f64) {
        for (robot, estimate) in estimates.iter().enumerate() {
            match (estimate, self.gone_since[robot]) {
                (None, None) => self.gone_since[robot] = Some(tick),
                (Some(_), Some(since)) => {
                    self.gone_since[robot] = None;
                    self.converging[robot] = Some(self.rejoins.len());
                    self.rejoins.push(Rejoin {
                        robot: robot as u32,
                        first_missing_tick: since,
                        rejoined_at_tick: tick,
                        reconverged_after_ticks: None,
                    });
                }
                _ => {}
            }
            if let (Some((_, h)), Some(i)) = (estimate, self.converging[robot])
                && *h <= mean_entropy
            {
                self.rejoins[i].reconverged_after_ticks =
                    Some(tick - self.rejoins[i].rejoined_at_tick);
                self.converging[robot] = None;
            }
        }
    }

    /// Every return so far.
    pub fn rejoins(&self) -> &[Rejoin] {
        &self.rejoins
    }
}

/// Cell of a tick whose truth never arrived, in the [`History`].
pub const NO_TRUTH: u16 = u16::MAX;

/// Every finalised tick's true bit and cell per robot: the offline smoother's input and its
/// answer key. Tick-major: entry `(k - 1) * N + robot` is tick `k`'s.
#[derive(Debug, Clone)]
pub struct History {
    robots: usize,
    bits: Vec<bool>,
    cells: Vec<u16>,
}

impl History {
    /// Room for `ticks` ticks of `robots` robots.
    pub fn new(robots: usize, ticks: u32) -> Self {
        Self {
            robots,
            bits: Vec::with_capacity(ticks as usize * robots),
            cells: Vec::with_capacity(ticks as usize * robots),
        }
    }

    /// The next tick's truth (anything but one record per robot: the truth never came).
    pub fn push(&mut self, truth: &[TruthRecord]) {
        if truth.len() == self.robots {
            self.bits.extend(truth.iter().map(|t| t.collided));
            self.cells.extend(truth.iter().map(|t| t.cell));
        } else {
            let n = self.cells.len() + self.robots;
            self.bits.resize(n, false);
            self.cells.resize(n, NO_TRUTH);
        }
    }

    /// Robot `robot`'s truth at tick `tick` (from 1), if it arrived.
    pub fn truth(&self, tick: u32, robot: usize) -> Option<TruthRecord> {
        let at = (tick as usize - 1) * self.robots + robot;
        Some(self.cells[at])
            .filter(|c| *c != NO_TRUTH)
            .map(|cell| TruthRecord {
                cell,
                collided: self.bits[at],
            })
    }

    /// Accuracy (exact, within one) of the offline forward-backward smoother run on every
    /// robot's whole bit sequence: the bound for any estimator that sees only a robot's own
    /// bits under `model`. The last `leave_out` ticks are not scored (a lag of `L` leaves
    /// them out of the estimator's score too).
    pub fn smoother_accuracy(&self, model: &Model, leave_out: u32) -> (f64, f64) {
        let (mut exact, mut within, mut n) = (0u64, 0u64, 0u64);
        let mut smoother = swarm_robot::Smoother::new(model);
        let ticks = self.cells.len() / self.robots.max(1);
        let scored = ticks.saturating_sub(leave_out as usize);
        let (mut bits, mut cells) = (Vec::with_capacity(ticks), Vec::with_capacity(ticks));
        for robot in 0..self.robots {
            bits.clear();
            cells.clear();
            for k in 0..ticks {
                bits.push(self.bits[k * self.robots + robot]);
                cells.push(self.cells[k * self.robots + robot]);
            }
            smoother.smooth_with(&bits, |k, gamma| {
                if k < scored && cells[k] != NO_TRUTH {
                    let err = model.cell_error(argmax_lowest(gamma), cells[k] as usize);
                    exact += u64::from(err == 0);
                    within += u64::from(err.abs() <= 1);
                    n += 1;
                }
            });
        }
        let n = n.max(1) as f64;
        (exact as f64 / n, within as f64 / n)
    }
}

/// `trace.csv`, one row per `(tick, robot)`: `tick,robot,true_cell,estimate,collided,entropy`.
pub struct Trace<W: Write> {
    writer: csv::Writer<W>,
    /// One reused buffer for formatting fields.
    field: String,
}

impl<W: Write> Trace<W> {
    /// A trace into `out`, header written.
    pub fn new(out: W) -> std::io::Result<Self> {
        let mut writer = csv::Writer::from_writer(out);
        writer.write_record(swarm_config::TRACE_COLUMNS)?;
        Ok(Self {
            writer,
            field: String::new(),
        })
    }

    /// One row; a missing truth or estimate leaves its fields empty.
    pub fn row(
        &mut self,
        tick: u32,
        robot: usize,
        truth: Option<TruthRecord>,
        estimate: Option<(u16, f64)>,
    ) -> std::io::Result<()> {
        use std::fmt::Display;
        let cell = truth.map(|t| t.cell);
        let collided = truth.map(|t| u8::from(t.collided));
        let fields: [Option<&dyn Display>; 6] = [
            Some(&tick),
            Some(&robot),
            cell.as_ref().map(|c| c as &dyn Display),
            estimate.as_ref().map(|e| &e.0 as &dyn Display),
            collided.as_ref().map(|c| c as &dyn Display),
            estimate.as_ref().map(|e| &e.1 as &dyn Display),
        ];
        for value in fields {
            use std::fmt::Write as _;
            self.field.clear();
            if let Some(v) = value {
                let _ = write!(self.field, "{v}");
            }
            self.writer.write_field(self.field.as_bytes())?;
        }
        self.writer.write_record(None::<&[u8]>)?;
        Ok(())
    }

    /// Flushes what is buffered.
    pub fn flush(&mut self) -> std::io::Result<()> {
        self.writer.flush()
    }

    /// Flushes and returns the writer.
    pub fn into_inner(self) -> std::io::Result<W> {
        self.writer
            .into_inner()
            .map_err(|e| std::io::Error::other(e.to_string()))
    }
}

/// A run's trace in the format it asked for ([`swarm_config::TraceFormat`]).
pub enum TraceOut<W: Write + Send> {
    /// `trace.csv`.
    Csv(Trace<W>),
    /// `trace.parquet`.
    Parquet(crate::parquet_trace::ParquetTrace<W>),
}

impl TraceOut<std::io::BufWriter<std::fs::File>> {
    /// A trace of `format` in run directory `dir`, under the format's file name, its
    /// header written; an error names the file.
    pub fn create(
        format: swarm_config::TraceFormat,
        dir: &std::path::Path,
    ) -> Result<Self, String> {
        let path = dir.join(format.file_name());
        std::fs::File::create(&path)
            .and_then(|f| Self::new(format, std::io::BufWriter::new(f)))
            .map_err(|e| format!("creating {}: {e}", path.display()))
    }
}

impl<W: Write + Send> TraceOut<W> {
    /// A trace of `format` into `out`.
    pub fn new(format: swarm_config::TraceFormat, out: W) -> std::io::Result<Self> {
        Ok(match format {
            swarm_config::TraceFormat::Csv => TraceOut::Csv(Trace::new(out)?),
            swarm_config::TraceFormat::Parquet => {
                TraceOut::Parquet(crate::parquet_trace::ParquetTrace::new(out)?)
            }
        })
    }

    /// Its format.
    pub fn format(&self) -> swarm_config::TraceFormat {
        match self {
            TraceOut::Csv(_) => swarm_config::TraceFormat::Csv,
            TraceOut::Parquet(_) => swarm_config::TraceFormat::Parquet,
        }
    }

    /// One row; a missing truth or estimate leaves its fields empty (null).
    pub fn row(
        &mut self,
        tick: u32,
        robot: usize,
        truth: Option<TruthRecord>,
        estimate: Option<(u16, f64)>,
    ) -> std::io::Result<()> {
        match self {
            TraceOut::Csv(t) => t.row(tick, robot, truth, estimate),
            TraceOut::Parquet(t) => t.row(tick, robot, truth, estimate),
        }
    }

    /// Flushes what can be (a CSV's buffer; a Parquet trace writes whole row groups only).
    pub fn flush(&mut self) -> std::io::Result<()> {
        match self {
            TraceOut::Csv(t) => t.flush(),
            TraceOut::Parquet(t) => t.flush(),
        }
    }

    /// Writes the rest (a Parquet trace's last row group and footer) and returns the writer.
    pub fn into_inner(self) -> std::io::Result<W> {
        match self {
            TraceOut::Csv(t) => t.into_inner(),
            TraceOut::Parquet(t) => t.into_inner(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scores_count_exact_within_one_and_the_histogram() {
        let mut s = Scores::new(10);
        s.add(0, true);
        s.add(1, false);
        s.add(-5, false);
        s.add(0, false);
        let a = s.accuracy();
        assert_eq!((a.exact, a.within_one, a.scored), (0.5, 0.75, 4));
        assert_eq!(s.prediction_exact(), 0.25);
        assert_eq!(
            s.error_counts().collect::<Vec<_>>(),
            vec![(-5, 1), (0, 2), (1, 1)]
        );
    }

    #[test]
    fn fidelity_averages_the_prediction_over_the_visits_of_each_cell() {
        let mut f = Fidelity::new(2);
        f.add(1, true, 0.5);
        f.add(1, false, 0.25);
        let r = f.report();
        assert_eq!(r[0].visits, 0);
        assert_eq!((r[1].visits, r[1].observed_collision_rate), (2, 0.5));
        assert_eq!(r[1].predicted_collision_rate, 0.375);
    }

    #[test]
    fn a_robot_that_returns_is_a_rejoin_until_it_is_as_sure_as_the_swarm() {
        let mut r = Rejoins::new(2);
        r.add_tick(1, &[Some((0, 1.0)), Some((0, 1.0))], 1.0);
        r.add_tick(2, &[None, Some((0, 1.0))], 1.0);
        r.add_tick(3, &[Some((0, 2.0)), Some((0, 1.0))], 1.5);
        assert_eq!(r.rejoins()[0].first_missing_tick, 2);
        assert_eq!(r.rejoins()[0].rejoined_at_tick, 3);
        assert_eq!(r.rejoins()[0].reconverged_after_ticks, None);
        r.add_tick(4, &[Some((0, 0.5)), Some((0, 1.0))], 0.75);
        assert_eq!(r.rejoins()[0].reconverged_after_ticks, Some(1));
    }

    #[test]
    fn liveness_remembers_the_first_missing_tick() {
        let mut l = Liveness::default();
        l.add_missing(3, 7);
        l.add_missing(3, 8);
        assert_eq!(l.lost, 2);
        assert_eq!(l.missing_from().get(&3), Some(&7));
        l.add_late(5, 9);
        l.add_late(5, 10);
        assert_eq!((l.lost, l.late), (2, 2));
        assert_eq!(l.late_robots().get(&5), Some(&(9, 2)));
        assert_eq!(l.missing_from().get(&5), None);
    }

    #[test]
    fn trace_rows_leave_what_is_missing_empty() {
        let mut t = Trace::new(Vec::new()).unwrap();
        let truth = TruthRecord {
            cell: 4,
            collided: true,
        };
        t.row(2, 7, Some(truth), Some((3, 1.25))).unwrap();
        t.row(2, 8, Some(truth), None).unwrap();
        t.row(3, 0, None, None).unwrap();
        let text = String::from_utf8(t.into_inner().unwrap()).unwrap();
        assert_eq!(
            text,
            "tick,robot,true_cell,estimate,collided,entropy\n2,7,4,3,1,1.25\n2,8,4,,1,\n3,0,,,,\n"
        );
    }
}
