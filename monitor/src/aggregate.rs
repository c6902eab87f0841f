//! Joining truth with estimates by `(tick, robot)`, tick by tick, in order.

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::io::Write;

use hdrhistogram::Histogram;
use swarm_config::{Action, Model};
use swarm_robot::{EmissionModel, argmax_lowest};

use crate::calibration::{CalibrationStats, Reliability};
use crate::control::ControlTally;
use crate::plots::RunSeries;
use crate::records::{EstimateRecord, TruthRecord};
use crate::report::{Accuracy, Baselines, CellFidelity, Counts, EntropyStats, Latency, Rejoin};
use crate::stats::{Fidelity, History, Liveness, Rejoins, Scores, TraceOut};

#[derive(Debug)]
struct PendingTick {
    tick: u32,
    truth: Option<Vec<TruthRecord>>,
    /// `(cell, entropy, about)` per robot.
    estimates: Vec<Option<(u16, f64, u32)>>,
    /// Posteriors, `M` entries per robot.
    posteriors: Vec<f32>,
    /// Robots whose estimate arrived or is known never to come.
    resolved: Vec<bool>,
    /// Why each robot's estimate is missing, where a stand-in said so.
    missing: Vec<Missing>,
    /// Each robot's action.
    actions: Vec<Action>,
    received: usize,
}

/// Why an estimate is missing from a finalised tick (lost unless a stand-in said else).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Missing {
    /// The robot's process was gone, or nothing came (a flush).
    Lost,
    /// The robot was alive but did not answer in time.
    Late,
    /// The robot answered, but its shard rejected the answer.
    Rejected,
}

impl PendingTick {
    /// Makes a finalised tick's buffers ready for `tick` again, without allocating.
    fn reuse(&mut self, tick: u32) {
        self.tick = tick;
        self.truth = None;
        self.estimates.fill(None);
        self.resolved.fill(false);
        self.missing.fill(Missing::Lost);
        self.actions.fill(Action::Default);
        self.received = 0;
    }

    fn new(tick: u32, robots: usize, cells: usize) -> Self {
        Self {
            tick,
            truth: None,
            estimates: vec![None; robots],
            posteriors: vec![0.0; robots * cells],
            resolved: vec![false; robots],
            missing: vec![Missing::Lost; robots],
            actions: vec![Action::Default; robots],
            received: 0,
        }
    }
}

/// The monitor's state: the join of truth and estimates by `(tick, robot)` (pending ticks),
/// and the accumulators every finalised `(tick, robot)` feeds ([`crate::stats`]).
///
/// A tick is finalised (its rows written, its statistics counted) once its truth and an
/// estimate from every robot have arrived, or when [`Aggregator::flush`] gives up on it.
pub struct Aggregator<W: Write + Send> {
    model: Model,
    robots: usize,
    ticks: u32,
    /// Ticks between an estimate's tick and the tick it is about (the estimator's lag).
    lag: u32,
    /// `argmax P^(k-1) mu_bar` of every finalised tick: the prediction-only guess.
    prediction_cells: Vec<usize>,
    pending: VecDeque<PendingTick>,
    /// Finalised ticks whose buffers the next ticks reuse.
    spare: Vec<PendingTick>,
    /// Per robot, the estimate scored at the tick being finalised (reused buffer).
    scored_estimates: Vec<Option<(u16, f64)>>,
    next_tick: u32,
    /// `None` when the run keeps no trace (benchmarks).
    trace: Option<TraceOut<W>>,
    latency: Histogram<u64>,
    pids: BTreeSet<u32>,
    /// Each robot's last process id, so the set above is touched only when one changes.
    last_pid: Vec<Option<u32>>,
    scores: Scores,
    /// Message counts but `lost`, which `liveness` keeps.
    counts: Counts,
    liveness: Liveness,
    entropy_per_tick: Vec<f64>,
    /// The robot followed in the single-robot figures, and its series.
    focus: FocusSeries,
    reliability: Reliability,
    /// The robots' own emission model, advanced tick by tick, for the fidelity check.
    emission: EmissionModel,
    fidelity: Fidelity,
    history: History,
    rejoins: Rejoins,
    /// What each robot runs (an index into `programs`), when the run says.
    program_of: Vec<u16>,
    programs: Vec<ProgramTally>,
    /// Robots at target and the actions they sent, in a run with control.
    control: Option<ControlTally>,
    /// Who is told of every finished tick (the live view).
    on_tick: Option<TickWatcher>,
}

/// What [`Aggregator::on_tick`] keeps.
type TickWatcher = Box<dyn FnMut(&FinishedTick)>;

/// A tick as it is finalised, for whoever watches the run (the live view): borrowed, so a
/// watcher that copies nothing costs nothing.
#[derive(Debug)]
pub struct FinishedTick<'a> {
    /// The tick the estimates are about.
    pub tick: u32,
    /// Every robot's true cell (`None` where the truth never came).
    pub truth: &'a [Option<u16>],
    /// Every robot's scored `(estimate, entropy)`, `None` where it is missing.
    pub estimates: &'a [Option<(u16, f64)>],
    /// Every robot's posterior, `M` entries each (zeros where missing).
    pub posteriors: &'a [f32],
    /// Robots whose estimate is missing because their process is gone.
    pub dead: &'a [u32],
    /// The prediction-only guess of the tick.
    pub prediction_cell: usize,
    /// Mean entropy of the tick's estimates (NaN without any).
    pub mean_entropy: f64,
    /// Counts so far.
    pub counts: Counts,
}

/// One program's share of the scores and of the missing estimates.
#[derive(Debug, Clone)]
struct ProgramTally {
    label: String,
    robots: Vec<u32>,
    scores: Scores,
    lost: u64,
    late: u64,
}

#[derive(Debug, Default)]
struct FocusSeries {
    robot: u32,
    ticks: Vec<u32>,
    true_cell: Vec<Option<u16>>,
    estimate: Vec<Option<u16>>,
    entropy: Vec<Option<f64>>,
}

impl<W: Write + Send> Aggregator<W> {
    /// An aggregator for a run of `ticks` ticks whose estimates are `lag` ticks late
    /// (`fixed-lag:L`; 0 otherwise); the trace goes to `trace` as CSV (none if `None`;
    /// [`Aggregator::with_trace`] for another format).
    ///
    /// A tick `k` is complete when every robot has answered its bit; the estimates that
    /// answer it are about tick `k - lag` and are scored against that tick's truth. The
    /// first `lag` ticks are answered by no estimate, and the last `lag` ticks are never
    /// estimated: they are neither scored nor counted as lost.
    pub fn new(model: &Model, ticks: u32, lag: u32, trace: Option<W>) -> std::io::Result<Self> {
        let trace = trace
            .map(|w| TraceOut::new(swarm_config::TraceFormat::Csv, w))
            .transpose()?;
        Ok(Self::with_trace(model, ticks, lag, trace))
    }

    /// [`Aggregator::new`] with the trace written by `trace`, in its format.
    pub fn with_trace(model: &Model, ticks: u32, lag: u32, trace: Option<TraceOut<W>>) -> Self {
        Self {
            model: model.clone(),
            robots: model.robots,
            ticks,
            lag,
            prediction_cells: Vec::with_capacity(ticks as usize),
            pending: VecDeque::new(),
            spare: Vec::new(),
            scored_estimates: Vec::with_capacity(model.robots),
            next_tick: 1,
            trace,
            latency: Histogram::new_with_bounds(1, 3_600_000_000_000, 3).expect("valid bounds"),
            pids: BTreeSet::new(),
            last_pid: vec![None; model.robots],
            scores: Scores::new(model.cells()),
            counts: Counts::default(),
            liveness: Liveness::default(),
            entropy_per_tick: Vec::with_capacity(ticks as usize),
            focus: FocusSeries::default(),
            reliability: Reliability::default(),
            emission: EmissionModel::new(model),
            fidelity: Fidelity::new(model.cells()),
            history: History::new(model.robots, ticks),
            rejoins: Rejoins::new(model.robots),
            program_of: Vec::new(),
            programs: Vec::new(),
            control: model.control.as_ref().map(|c| ControlTally::new(c, ticks)),
            on_tick: None,
        }
    }

    fn slot(&mut self, tick: u32) -> Option<&mut PendingTick> {
        if tick < self.next_tick || tick > self.ticks {
            return None;
        }
        let index = (tick - self.next_tick) as usize;
        while self.pending.len() <= index {
            let t = self.next_tick + self.pending.len() as u32;
            let slot = match self.spare.pop() {
                Some(mut slot) => {
                    slot.reuse(t);
                    slot
                }
                None => PendingTick::new(t, self.robots, self.model.cells()),
            };
            self.pending.push_back(slot);
        }
        Some(&mut self.pending[index])
    }

    /// Calls `f` with every tick as it is finalised, in tick order.
    pub fn on_tick(&mut self, f: impl FnMut(&FinishedTick) + 'static) {
        self.on_tick = Some(Box::new(f));
    }

    /// Scores the robots by program too: robot `i` runs `programs[i]` (a label such as the
    /// program's command line).
    pub fn set_programs(&mut self, programs: &[String]) {
        self.program_of.clear();
        self.programs.clear();
        for (robot, label) in programs.iter().enumerate() {
            let index = match self.programs.iter().position(|p| &p.label == label) {
                Some(i) => i,
                None => {
                    self.programs.push(ProgramTally {
                        label: label.clone(),
                        robots: Vec::new(),
                        scores: Scores::new(self.model.cells()),
                        lost: 0,
                        late: 0,
                    });
                    self.programs.len() - 1
                }
            };
            self.programs[index].robots.push(robot as u32);
            self.program_of.push(index as u16);
        }
    }

    /// Accuracy and missing estimates per program (empty unless [`Self::set_programs`]).
    pub fn programs(&self) -> Vec<crate::report::ProgramStats> {
        self.programs
            .iter()
            .map(|p| crate::report::ProgramStats {
                program: p.label.clone(),
                robots: crate::report::index_ranges(&p.robots),
                accuracy: p.scores.accuracy(),
                lost: p.lost,
                late: p.late,
            })
            .collect()
    }

    /// Records the world's truth for `tick`.
    pub fn add_truth(&mut self, tick: u32, truth: Vec<TruthRecord>) -> std::io::Result<()> {
        if let Some(slot) = self.slot(tick)
            && slot.truth.is_none()
        {
            slot.truth = Some(truth);
        }
        self.finalize_ready()
    }

    /// Counts observations that reached a robot.
    pub fn add_observations_sent(&mut self, count: u64) {
        self.counts.observations_sent += count;
    }

    /// Records one estimate. Estimates for a tick already finalised, or a second one for
    /// the same `(tick, robot)`, are counted as duplicates and otherwise ignored.
    pub fn add_estimate(&mut self, estimate: EstimateRecord) -> std::io::Result<()> {
        match self.last_pid.get_mut(estimate.robot as usize) {
            Some(last) if *last == Some(estimate.pid) => {}
            Some(last) => {
                *last = Some(estimate.pid);
                self.pids.insert(estimate.pid);
            }
            None => {
                self.pids.insert(estimate.pid);
            }
        }
        self.counts.gaps += u64::from(estimate.gap);
        let robot = estimate.robot as usize;
        let accepted = robot < self.robots
            && match self.slot(estimate.tick) {
                Some(slot) if !slot.resolved[robot] => {
                    slot.estimates[robot] = Some((estimate.cell, estimate.entropy, estimate.about));
                    slot.actions[robot] = estimate.action;
                    let m = slot.posteriors.len() / slot.estimates.len();
                    slot.posteriors[robot * m..(robot + 1) * m]
                        .copy_from_slice(&estimate.posterior[..m]);
                    slot.resolved[robot] = true;
                    slot.received += 1;
                    true
                }
                _ => false,
            };
        if accepted {
            self.counts.estimates_received += 1;
            let _ = self.latency.record(estimate.latency_ns.max(1));
        } else {
            self.counts.duplicates += 1;
        }
        self.finalize_ready()
    }

    /// Records that robot `robot`'s estimate of `tick` will never arrive (its process is
    /// gone): the tick need not wait for it, and it counts as lost.
    pub fn add_missing(&mut self, robot: u32, tick: u32) -> std::io::Result<()> {
        self.add_stand_in(robot, tick, Missing::Lost)
    }

    /// Records that robot `robot` did not answer tick `tick` in time though its process is
    /// alive (its shard stood in for it): the tick need not wait for it, and it counts as
    /// late, not lost.
    pub fn add_late(&mut self, robot: u32, tick: u32) -> std::io::Result<()> {
        self.add_stand_in(robot, tick, Missing::Late)
    }

    /// Records that robot `robot`'s answer to tick `tick` was rejected by its shard (see
    /// `swarm_wire::checks`): the tick is not scored for it, and counts as rejected.
    pub fn add_rejected(&mut self, robot: u32, tick: u32) -> std::io::Result<()> {
        self.add_stand_in(robot, tick, Missing::Rejected)
    }

    fn add_stand_in(&mut self, robot: u32, tick: u32, why: Missing) -> std::io::Result<()> {
        let r = robot as usize;
        if r < self.robots
            && let Some(slot) = self.slot(tick)
            && !slot.resolved[r]
        {
            slot.resolved[r] = true;
            slot.missing[r] = why;
            slot.received += 1;
        }
        self.finalize_ready()
    }

    /// Notes that a robot process said hello (its pid counts as a robot process).
    pub fn add_robot_process(&mut self, pid: u32) {
        self.pids.insert(pid);
    }

    fn finalize_ready(&mut self) -> std::io::Result<()> {
        while let Some(front) = self.pending.front() {
            if front.truth.is_some() && front.received == self.robots {
                self.finalize_front()?;
            } else {
                break;
            }
        }
        Ok(())
    }

    fn finalize_front(&mut self) -> std::io::Result<()> {
        let mut slot = self.pending.pop_front().expect("a pending tick");
        let result = self.finalize(&mut slot);
        self.spare.push(slot);
        result
    }

    fn finalize(&mut self, slot: &mut PendingTick) -> std::io::Result<()> {
        let tick = slot.tick;
        let truth = slot.truth.take().unwrap_or_default();
        // The mean-field occupancy mu(k) = P^(k-1) mu_bar gives both the prediction-only
        // guess and, through the robots' emission model, the predicted collision rates.
        self.emission.advance_to(tick);
        self.prediction_cells
            .push(argmax_lowest(self.emission.occupancy().as_slice()));
        let predicted = self.emission.collision_probability();
        self.history.push(&truth);
        if let Some(control) = self.control.as_mut() {
            control.add_truth(tick, truth.iter().map(|t| t.cell));
            for (e, a) in slot.estimates.iter().zip(&slot.actions) {
                control.add_action(tick, e.map(|_| *a));
            }
        }
        for t in &truth {
            let cell = t.cell as usize;
            self.fidelity.add(cell, t.collided, predicted[cell]);
        }
        self.next_tick = tick + 1;
        // The tick this tick's estimates are about; none during a lagged warm-up.
        let Some(about) = tick.checked_sub(self.lag).filter(|a| *a >= 1) else {
            return Ok(());
        };
        let prediction_cell = self.prediction_cells[about as usize - 1];
        let mut scored = std::mem::take(&mut self.scored_estimates);
        scored.clear();
        let mut entropy_sum = 0.0;
        let mut entropy_count = 0usize;
        for robot in 0..self.robots {
            let t = self.history.truth(about, robot);
            // An estimate about another tick (a restarted lagged robot still warming up)
            // is no estimate of this one.
            let e = slot.estimates[robot]
                .filter(|e| e.2 == about)
                .map(|(cell, entropy, _)| (cell, entropy));
            scored.push(e);
            if let Some(trace) = self.trace.as_mut() {
                trace.row(about, robot, t, e)?;
            }
            if robot as u32 == self.focus.robot {
                self.focus.ticks.push(about);
                self.focus.true_cell.push(t.map(|t| t.cell));
                self.focus.estimate.push(e.map(|e| e.0));
                self.focus.entropy.push(e.map(|e| e.1));
            }
            if let Some((cell, entropy)) = e {
                entropy_sum += entropy;
                entropy_count += 1;
                if let Some(t) = t {
                    let m = self.model.cells();
                    let post = &slot.posteriors[robot * m..(robot + 1) * m];
                    self.reliability.add(
                        f64::from(post[cell as usize]),
                        cell == t.cell,
                        f64::from(post[t.cell as usize]),
                    );
                    let err = self.model.cell_error(cell as usize, t.cell as usize);
                    let prediction_right = prediction_cell == t.cell as usize;
                    self.scores.add(err, prediction_right);
                    if let Some(&g) = self.program_of.get(robot) {
                        self.programs[g as usize].scores.add(err, prediction_right);
                    }
                }
            } else {
                self.count_missing(robot, about, slot.missing[robot]);
            }
        }
        let mean_entropy = entropy_sum / entropy_count.max(1) as f64;
        self.rejoins.add_tick(about, &scored, mean_entropy);
        if self.on_tick.is_some() {
            let mean = (entropy_count > 0).then_some(mean_entropy);
            self.tell_on_tick(about, slot, &scored, prediction_cell, mean);
        }
        self.scored_estimates = scored;
        self.entropy_per_tick.push(if entropy_count > 0 {
            entropy_sum / entropy_count as f64
        } else {
            f64::NAN
        });
        Ok(())
    }

    /// Counts robot `robot`'s estimate about tick `about`, missing for `why`.
    fn count_missing(&mut self, robot: usize, about: u32, why: Missing) {
        let program = self.program_of.get(robot).map(|g| *g as usize);
        match why {
            Missing::Rejected => self.liveness.rejected_ticks += 1,
            Missing::Late => {
                self.liveness.add_late(robot as u32, about);
                if let Some(g) = program {
                    self.programs[g].late += 1;
                }
            }
            Missing::Lost => {
                self.liveness.add_missing(robot as u32, about);
                if let Some(g) = program {
                    self.programs[g].lost += 1;
                }
            }
        }
    }

    /// Hands the finished tick `about` to the `on_tick` callback (the live view).
    fn tell_on_tick(
        &mut self,
        about: u32,
        slot: &PendingTick,
        scored: &[Option<(u16, f64)>],
        prediction_cell: usize,
        mean_entropy: Option<f64>,
    ) {
        let truth: Vec<Option<u16>> = (0..self.robots)
            .map(|r| self.history.truth(about, r).map(|t| t.cell))
            .collect();
        let dead: Vec<u32> = (0..self.robots)
            .filter(|&r| scored[r].is_none() && slot.missing[r] == Missing::Lost)
            .map(|r| r as u32)
            .collect();
        let counts = self.counts();
        let finished = FinishedTick {
            tick: about,
            truth: &truth,
            estimates: scored,
            posteriors: &slot.posteriors,
            dead: &dead,
            prediction_cell,
            mean_entropy: mean_entropy.unwrap_or(f64::NAN),
            counts,
        };
        if let Some(f) = self.on_tick.as_mut() {
            f(&finished);
        }
    }

    /// The report's `control` section, in a run with control (references not yet added).
    pub fn control(&self) -> Option<crate::control::ControlReport> {
        self.control.as_ref().map(ControlTally::report)
    }

    /// Per cell, the collision rate the robots' model predicts against the world's.
    pub fn model_fidelity(&self) -> Vec<CellFidelity> {
        self.fidelity.report()
    }

    /// Reliability of the posteriors scored so far.
    pub fn calibration(&self) -> CalibrationStats {
        self.reliability.stats()
    }

    /// Robots that came back after missing estimates.
    pub fn rejoins(&self) -> &[Rejoin] {
        self.rejoins.rejoins()
    }

    /// Highest tick `k` such that every tick up to `k` is finalised (0 before the first).
    pub fn completed_tick(&self) -> u32 {
        self.next_tick - 1
    }

    /// Whether every tick is complete.
    pub fn is_complete(&self) -> bool {
        self.next_tick > self.ticks
    }

    /// Gives up waiting: finalises every tick up to `through` with what arrived, counting
    /// the missing estimates as lost.
    pub fn flush(&mut self, through: u32) -> std::io::Result<()> {
        while self.next_tick <= through.min(self.ticks) {
            self.slot(self.next_tick);
            self.finalize_front()?;
        }
        match self.trace.as_mut() {
            Some(trace) => trace.flush(),
            None => Ok(()),
        }
    }

    /// Message counts so far.
    pub fn counts(&self) -> Counts {
        Counts {
            lost: self.liveness.lost,
            late: self.liveness.late,
            rejected_ticks: self.liveness.rejected_ticks,
            ..self.counts
        }
    }

    /// Distinct robot process ids seen.
    pub fn robot_processes(&self) -> usize {
        self.pids.len()
    }

    /// Robots with missing estimates and the first tick each went missing.
    pub fn missing_from(&self) -> &BTreeMap<u32, u32> {
        self.liveness.missing_from()
    }

    /// Robots that were late, with their first late tick and how many ticks they were late.
    pub fn late_robots(&self) -> &BTreeMap<u32, (u32, u64)> {
        self.liveness.late_robots()
    }

    /// Accuracy over the completed ticks.
    pub fn accuracy(&self) -> Accuracy {
        self.scores.accuracy()
    }

    /// The references the estimates are measured against.
    pub fn baselines(&self) -> Baselines {
        let (exact, within_one) = self.history.smoother_accuracy(&self.model, self.lag);
        Baselines {
            prediction_only_exact: self.scores.prediction_exact(),
            uniform_exact: 1.0 / self.model.cells() as f64,
            smoother_exact: exact,
            smoother_within_one: within_one,
        }
    }

    /// Mean posterior entropy per tick.
    pub fn entropy(&self) -> EntropyStats {
        EntropyStats {
            first_tick: self.entropy_per_tick.first().copied().unwrap_or(f64::NAN),
            last_tick: self.entropy_per_tick.last().copied().unwrap_or(f64::NAN),
            maximum: (self.model.cells() as f64).ln(),
            mean_per_tick: self.entropy_per_tick.clone(),
        }
    }

    /// Latency percentiles, µs.
    pub fn latency(&self) -> Latency {
        let us = |q: f64| self.latency.value_at_quantile(q) as f64 / 1000.0;
        Latency {
            p50: us(0.5),
            p99: us(0.99),
            max: self.latency.max() as f64 / 1000.0,
        }
    }

    /// The data of the per-run figures.
    pub fn series(&self, title: &str) -> RunSeries {
        RunSeries {
            title: title.to_string(),
            cells: self.model.cells(),
            robot: self.focus.robot,
            ticks: self.focus.ticks.clone(),
            true_cell: self.focus.true_cell.clone(),
            estimate: self.focus.estimate.clone(),
            entropy: self.focus.entropy.clone(),
            mean_entropy: self.entropy_per_tick.clone(),
            max_entropy: (self.model.cells() as f64).ln(),
            errors: self.scores.error_counts().collect(),
        }
    }

    /// The trace's format (CSV when there is none).
    pub fn trace_format(&self) -> swarm_config::TraceFormat {
        self.trace
            .as_ref()
            .map_or_else(Default::default, TraceOut::format)
    }

    /// Flushes and returns the trace writer, if there is one.
    pub fn into_trace(self) -> std::io::Result<Option<W>> {
        self.trace.map(TraceOut::into_inner).transpose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarm_config::MAX_CELLS;

    fn model() -> Model {
        Model::new(
            vec![
                vec![1.0, 0.0, 0.0],
                vec![0.0, 1.0, 0.0],
                vec![0.0, 0.0, 1.0],
            ],
            vec![0.5, 0.3, 0.2],
            vec![1.0, 1.0, 1.0],
            2,
            0.01,
            true,
        )
    }

    fn est(robot: u32, tick: u32, cell: u16) -> EstimateRecord {
        EstimateRecord {
            robot,
            tick,
            about: tick,
            cell,
            entropy: 0.5,
            pid: 100 + robot,
            gap: 0,
            latency_ns: 1000,
            posterior: {
                let mut p = [0.0; MAX_CELLS];
                p[cell as usize] = 0.8;
                p[(cell as usize + 1) % 3] = 0.2;
                p
            },
            action: Action::Default,
        }
    }

    fn truth(cells: [u16; 2]) -> Vec<TruthRecord> {
        cells
            .iter()
            .map(|&cell| TruthRecord {
                cell,
                collided: false,
            })
            .collect()
    }

    #[test]
    fn ticks_are_finalised_in_order_once_truth_and_every_estimate_arrived() {
        let mut agg = Aggregator::new(&model(), 3, 0, Some(Vec::new())).unwrap();
        agg.add_estimate(est(0, 2, 1)).unwrap();
        agg.add_truth(2, truth([1, 1])).unwrap();
        agg.add_estimate(est(1, 2, 1)).unwrap();
        assert_eq!(agg.completed_tick(), 0, "tick 1 still open");
        agg.add_truth(1, truth([0, 2])).unwrap();
        agg.add_estimate(est(0, 1, 0)).unwrap();
        agg.add_estimate(est(1, 1, 0)).unwrap();
        assert_eq!(agg.completed_tick(), 2);
        let acc = agg.accuracy();
        assert_eq!(acc.scored, 4);
        assert_eq!(acc.exact, 0.75);
        // Robot 1 at tick 1: estimate 0, truth 2 on a 3-ring wraps to +1.
        assert_eq!(acc.error_histogram.get("1"), Some(&1));
        assert_eq!(agg.baselines().prediction_only_exact, 0.25);
        let csv = String::from_utf8(agg.into_trace().unwrap().unwrap()).unwrap();
        assert_eq!(
            csv,
            "tick,robot,true_cell,estimate,collided,entropy\n\
             1,0,0,0,0,0.5\n1,1,2,0,0,0.5\n2,0,1,1,0,0.5\n2,1,1,1,0,0.5\n"
        );
    }

    #[test]
    fn lagged_estimates_are_scored_against_the_truth_of_the_tick_they_are_about() {
        // fixed-lag:1 over 3 ticks: tick 1 is answered by warm-up estimates, ticks 2 and 3
        // by estimates of ticks 1 and 2; tick 3 itself is never estimated.
        let mut agg = Aggregator::new(&model(), 3, 1, Some(Vec::new())).unwrap();
        let lagged = |robot, tick, about, cell| EstimateRecord {
            about,
            ..est(robot, tick, cell)
        };
        agg.add_truth(1, truth([0, 2])).unwrap();
        agg.add_truth(2, truth([1, 1])).unwrap();
        agg.add_truth(3, truth([2, 2])).unwrap();
        agg.add_estimate(lagged(0, 1, 0, 0)).unwrap();
        agg.add_estimate(lagged(1, 1, 0, 0)).unwrap();
        assert_eq!(agg.completed_tick(), 1);
        agg.add_estimate(lagged(0, 2, 1, 0)).unwrap();
        agg.add_estimate(lagged(1, 2, 1, 1)).unwrap();
        agg.add_estimate(lagged(0, 3, 2, 1)).unwrap();
        agg.add_estimate(lagged(1, 3, 2, 2)).unwrap();
        assert!(agg.is_complete());
        let acc = agg.accuracy();
        assert_eq!(acc.scored, 4);
        assert_eq!(acc.exact, 0.5);
        assert_eq!(agg.counts().lost, 0);
        let csv = String::from_utf8(agg.into_trace().unwrap().unwrap()).unwrap();
        assert_eq!(
            csv,
            "tick,robot,true_cell,estimate,collided,entropy\n\
             1,0,0,0,0,0.5\n1,1,2,1,0,0.5\n2,0,1,1,0,0.5\n2,1,1,2,0,0.5\n"
        );
    }

    #[test]
    fn duplicates_and_missing_estimates_are_counted_never_silent() {
        let mut agg = Aggregator::new(&model(), 2, 0, Some(Vec::new())).unwrap();
        agg.add_truth(1, truth([0, 0])).unwrap();
        agg.add_estimate(est(0, 1, 0)).unwrap();
        agg.add_estimate(est(0, 1, 0)).unwrap();
        agg.add_truth(2, truth([0, 0])).unwrap();
        agg.add_estimate(est(0, 2, 0)).unwrap();
        agg.add_observations_sent(4);
        agg.flush(2).unwrap();
        let counts = agg.counts();
        assert_eq!(counts.duplicates, 1);
        assert_eq!(counts.lost, 2);
        assert_eq!(counts.estimates_received, 2);
        assert_eq!(counts.observations_sent, 4);
        assert_eq!(agg.missing_from().get(&1), Some(&1));
        assert!(agg.is_complete());
    }

    fn info() -> crate::RunInfo {
        crate::RunInfo {
            run: Some("r".into()),
            scenario: "three".into(),
            seed: 1,
            mode: "in-process".into(),
            window: 1,
            wall_s: 0.5,
            estimator: swarm_config::Estimator::Forward,
            sensor: swarm_config::SensorNoise::NONE,
        }
    }

    #[test]
    fn a_report_reads_back_as_itself_even_with_nothing_scored() {
        use crate::ReportFile;
        // Nothing aggregated: every rate is NaN, written as null.
        let empty = Aggregator::new(&model(), 3, 0, None::<Vec<u8>>).unwrap();
        let mut report = empty.report(&info(), &model(), 3);
        assert!(report.entropy.first_tick.is_nan());
        report.failure = Some("stopped".into());
        let text = report.to_json();
        let Some(ReportFile::Monitor(back)) = serde_json::from_str::<ReportFile>(&text).ok() else {
            panic!("the monitor's report does not read back as one: {text}");
        };
        assert_eq!(back.to_json(), text);
        assert!(back.entropy.first_tick.is_nan());
        assert_eq!(back.failure.as_deref(), Some("stopped"));

        let mut full = Aggregator::new(&model(), 1, 0, Some(Vec::new())).unwrap();
        full.add_truth(1, truth([0, 1])).unwrap();
        full.add_estimate(est(0, 1, 0)).unwrap();
        full.add_estimate(est(1, 1, 2)).unwrap();
        let report = full.report(&info(), &model(), 1);
        let back: ReportFile = serde_json::from_str(&report.to_json()).unwrap();
        assert_eq!(back, ReportFile::Monitor(Box::new(report)));
    }
}
