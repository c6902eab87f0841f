//! A finished run from its files: every tick rebuilt from its trace (`trace.csv` or
//! `trace.parquet`, and `positions.bin` for a walk), posteriors recomputed on request
//! from the robot's own bits with the built-in estimator (deterministic: the same numbers
//! the robot had, for built-in robots).

use std::path::Path;
use std::sync::Arc;

use swarm_config::{Estimator, Model, Scenario, TraceFormat};
use swarm_robot::{EmissionModel, Localizer, argmax_lowest};

use crate::board::{Board, Goal, TickFrame};
use crate::server::PosteriorOf;

/// File name of the recorded positions in a run directory.
pub const POSITIONS_FILE: &str = "positions.bin";

/// One row of `trace.csv`.
#[derive(Debug, Clone, Copy)]
struct Row {
    tick: u32,
    robot: usize,
    truth: u16,
    estimate: Option<u16>,
    collided: bool,
    entropy: Option<f64>,
}

/// A run directory read back: the board of every tick and the posterior recomputation.
pub struct Replay {
    /// Every tick.
    pub board: Arc<Board>,
    /// Robot `i`'s posterior at tick `k`.
    pub posterior_of: PosteriorOf,
}

/// One record of the positions file: a tick and every robot's `[x, y]`, metres.
pub type PositionsRecord = (u32, Vec<[f32; 2]>);

/// Reads the positions file: `(tick, positions)` records, little-endian, each
/// `tick: u32, robots: u32`, then `robots` times `x: f32, y: f32` (metres).
pub fn read_positions(path: &Path) -> Result<Vec<PositionsRecord>, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut out = Vec::new();
    let mut at = 0;
    let word = |at: usize| -> Option<[u8; 4]> { bytes.get(at..at + 4)?.try_into().ok() };
    while at < bytes.len() {
        let (Some(t), Some(n)) = (word(at), word(at + 4)) else {
            return Err(format!(
                "{}: a record cut short at byte {at}",
                path.display()
            ));
        };
        let (tick, robots) = (u32::from_le_bytes(t), u32::from_le_bytes(n) as usize);
        at += 8;
        // No more than the bytes left can hold, whatever the record claims.
        let mut positions = Vec::with_capacity(robots.min((bytes.len() - at) / 8));
        for _ in 0..robots {
            let (Some(x), Some(y)) = (word(at), word(at + 4)) else {
                return Err(format!(
                    "{}: a record cut short at byte {at}",
                    path.display()
                ));
            };
            positions.push([f32::from_le_bytes(x), f32::from_le_bytes(y)]);
            at += 8;
        }
        out.push((tick, positions));
    }
    Ok(out)
}

/// [`read_positions`] of a file that must fit the run: no bigger than its ticks of its
/// robots can fill, each record of a tick of the run and of every robot.
fn read_checked_positions(path: &Path, bounds: Bounds) -> Result<Vec<PositionsRecord>, String> {
    let limit = u64::from(bounds.ticks) * (8 + 8 * bounds.robots as u64);
    let size = std::fs::metadata(path)
        .map_err(|e| format!("{}: {e}", path.display()))?
        .len();
    if size > limit {
        return Err(format!(
            "{}: {size} bytes, more than {} ticks of {} robots fill ({limit})",
            path.display(),
            bounds.ticks,
            bounds.robots
        ));
    }
    let records = read_positions(path)?;
    for (k, (tick, positions)) in records.iter().enumerate() {
        if *tick == 0 || *tick > bounds.ticks || positions.len() != bounds.robots {
            return Err(format!(
                "{}: record {k} is of tick {tick} with {} robots; the run has ticks 1..={} and {} robots",
                path.display(),
                positions.len(),
                bounds.ticks,
                bounds.robots
            ));
        }
    }
    Ok(records)
}

/// Appends one record to `out` in the layout [`read_positions`] reads.
pub fn encode_positions(tick: u32, positions: &[[f32; 2]], out: &mut Vec<u8>) {
    out.extend_from_slice(&tick.to_le_bytes());
    out.extend_from_slice(&(positions.len() as u32).to_le_bytes());
    for [x, y] in positions {
        out.extend_from_slice(&x.to_le_bytes());
        out.extend_from_slice(&y.to_le_bytes());
    }
}

fn non_empty(s: &str) -> Option<&str> {
    (!s.is_empty()).then_some(s)
}

/// The longest row a trace can hold: tick, robot, truth, estimate, bit and an entropy
/// written in full (`f64`'s longest shortest form), with the commas.
const LONGEST_ROW: u64 = 10 + 1 + 10 + 1 + 5 + 1 + 5 + 1 + 1 + 1 + 24 + 1;

/// What a run of the spec's size can have written, which a trace is checked against: it
/// is a file anyone could have written, and a crafted one must not take the machine.
#[derive(Debug, Clone, Copy)]
struct Bounds {
    ticks: u32,
    robots: usize,
    cells: usize,
}

/// The trace of a run directory, CSV or Parquet (whichever is there), checked against
/// the run's size: every row's fields in range, ticks in order, at most one row per robot
/// and tick.
fn read_trace(dir: &Path, bounds: Bounds) -> Result<Vec<Row>, String> {
    let format = TraceFormat::found_in(dir)
        .ok_or_else(|| format!("{}: no trace.csv or trace.parquet", dir.display()))?;
    let path = dir.join(format.file_name());
    let limit = 64 + u64::from(bounds.ticks) * bounds.robots as u64 * LONGEST_ROW;
    let size = std::fs::metadata(&path)
        .map_err(|e| format!("{}: {e}", path.display()))?
        .len();
    if size > limit {
        return Err(format!(
            "{}: {size} bytes, more than a run of {} ticks and {} robots can write ({limit}): \
             not this run's trace",
            path.display(),
            bounds.ticks,
            bounds.robots
        ));
    }
    let mut checked = Checked::new(&path, bounds);
    match format {
        TraceFormat::Csv => {
            let text =
                std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            for (n, line) in text.lines().enumerate().skip(1) {
                checked.push(
                    n + 1,
                    csv_row(line).ok_or_else(|| {
                        format!(
                            "{}: line {}: not a trace row: {line:?}",
                            path.display(),
                            n + 1
                        )
                    })?,
                )?;
            }
        }
        TraceFormat::Parquet => parquet_rows(&path, bounds, &mut checked)?,
    }
    Ok(checked.rows)
}

/// A CSV trace line as a row, if it is one.
fn csv_row(line: &str) -> Option<Row> {
    let f: Vec<&str> = line.split(',').collect();
    if f.len() != 6 {
        return None;
    }
    Some(Row {
        tick: f[0].parse().ok()?,
        robot: f[1].parse().ok()?,
        truth: f[2].parse().ok()?,
        estimate: non_empty(f[3]).map(str::parse).transpose().ok()?,
        collided: match f[4] {
            "0" => false,
            "1" => true,
            _ => return None,
        },
        entropy: non_empty(f[5]).map(str::parse).transpose().ok()?,
    })
}

/// Every row of a Parquet trace into `checked`; a file of another shape, or with more
/// rows than the run can have, is refused.
fn parquet_rows(path: &Path, bounds: Bounds, checked: &mut Checked) -> Result<(), String> {
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::Field;
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let file = std::fs::File::open(path).map_err(|e| at(&e))?;
    let reader = SerializedFileReader::new(file).map_err(|e| at(&e))?;
    let meta = reader.metadata().file_metadata();
    let names: Vec<&str> = meta
        .schema_descr()
        .columns()
        .iter()
        .map(|c| c.name())
        .collect();
    if names != swarm_config::TRACE_COLUMNS {
        return Err(at(&format!("columns {names:?} are not a trace's")));
    }
    let most = u64::from(bounds.ticks) * bounds.robots as u64;
    if meta.num_rows() < 0 || meta.num_rows() as u64 > most {
        return Err(at(&format!(
            "{} rows, more than the run's {most}",
            meta.num_rows()
        )));
    }
    let int = |f: &Field| match f {
        Field::Int(v) => u32::try_from(*v).ok(),
        _ => None,
    };
    for (n, row) in reader.get_row_iter(None).map_err(|e| at(&e))?.enumerate() {
        let row = row.map_err(|e| at(&e))?;
        let f: Vec<&Field> = row.get_column_iter().map(|(_, f)| f).collect();
        let bad = || format!("{}: row {}: not a trace row", path.display(), n + 1);
        let parsed = Row {
            tick: int(f[0]).ok_or_else(bad)?,
            robot: int(f[1]).ok_or_else(bad)? as usize,
            truth: int(f[2])
                .and_then(|v| u16::try_from(v).ok())
                .ok_or_else(bad)?,
            estimate: match f[3] {
                Field::Null => None,
                other => Some(
                    int(other)
                        .and_then(|v| u16::try_from(v).ok())
                        .ok_or_else(bad)?,
                ),
            },
            collided: match f[4] {
                Field::Bool(b) => *b,
                _ => return Err(bad()),
            },
            entropy: match f[5] {
                Field::Null => None,
                Field::Double(h) => Some(*h),
                _ => return Err(bad()),
            },
        };
        checked.push(n + 1, parsed)?;
    }
    Ok(())
}

/// Rows taken in only if they fit the run ([`Bounds`]) and come in order.
struct Checked<'a> {
    path: &'a Path,
    bounds: Bounds,
    most_entropy: f64,
    rows: Vec<Row>,
    in_tick: usize,
}

impl<'a> Checked<'a> {
    fn new(path: &'a Path, bounds: Bounds) -> Self {
        Self {
            path,
            bounds,
            most_entropy: (bounds.cells as f64).ln() + 1e-6,
            rows: Vec::new(),
            in_tick: 0,
        }
    }

    /// Takes in `row`, number `n` of the file (a CSV line, a Parquet row), or says why not.
    fn push(&mut self, n: usize, row: Row) -> Result<(), String> {
        let bounds = self.bounds;
        let unit = if self.path.extension().is_some_and(|e| e == "parquet") {
            "row"
        } else {
            "line"
        };
        let at = || format!("{}: {unit} {n}", self.path.display());
        let out_of = |field: &str, value: String, range: String| {
            format!(
                "{}: {field} {value} is not in {range} (the run's spec.json)",
                at()
            )
        };
        if row.tick == 0 || row.tick > bounds.ticks {
            let ticks = format!("1..={}", bounds.ticks);
            return Err(out_of("tick", row.tick.to_string(), ticks));
        }
        if row.robot >= bounds.robots {
            let robots = format!("0..{}", bounds.robots);
            return Err(out_of("robot", row.robot.to_string(), robots));
        }
        let cells = format!("0..{}", bounds.cells);
        if usize::from(row.truth) >= bounds.cells {
            return Err(out_of("true cell", row.truth.to_string(), cells));
        }
        if let Some(e) = row.estimate.filter(|&e| usize::from(e) >= bounds.cells) {
            return Err(out_of("estimate", e.to_string(), cells));
        }
        if let Some(h) = row
            .entropy
            .filter(|h| !(0.0..=self.most_entropy).contains(h))
        {
            return Err(out_of(
                "entropy",
                h.to_string(),
                format!("0..=ln {}", bounds.cells),
            ));
        }
        match self.rows.last() {
            Some(last) if row.tick < last.tick => {
                return Err(format!(
                    "{}: tick {} after tick {}: rows out of order",
                    at(),
                    row.tick,
                    last.tick
                ));
            }
            Some(last) if row.tick == last.tick => self.in_tick += 1,
            _ => self.in_tick = 1,
        }
        if self.in_tick > bounds.robots {
            return Err(format!(
                "{}: more than {} rows for tick {}",
                at(),
                bounds.robots,
                row.tick
            ));
        }
        self.rows.push(row);
        Ok(())
    }
}

impl Replay {
    /// Reads `dir` (a run of `scenario` with `estimator`): its trace, its positions if
    /// recorded, and which robots died when (`first_missing`: robot, tick).
    pub fn read(
        dir: &Path,
        scenario: &Scenario,
        estimator: Estimator,
        first_missing: &[(u32, u32)],
    ) -> Result<Self, String> {
        let model = scenario.model.clone();
        let (n, m) = (model.robots, model.cells());
        let bounds = Bounds {
            ticks: scenario.ticks,
            robots: n,
            cells: m,
        };
        let rows = read_trace(dir, bounds)?;
        let positions = match dir.join(POSITIONS_FILE) {
            p if p.exists() => read_checked_positions(&p, bounds)?,
            _ => Vec::new(),
        };
        let ticks = rows.iter().map(|r| r.tick).max().unwrap_or(0);
        let board = Board::replay(m, model.ring, Goal::of(model.control.as_ref()));
        let mut bits = vec![vec![false; ticks as usize]; n];
        let mut frame = TickFrame::default();
        let mut emission = EmissionModel::new(&model);
        let mut next_positions = positions.iter().peekable();
        let mut shown: Option<Vec<[f32; 2]>> = None;
        let mut missing_so_far = 0u64;
        let mut by_tick = rows.chunk_by(|a, b| a.tick == b.tick);
        for tick in 1..=ticks {
            let Some(chunk) = by_tick.next() else { break };
            frame.tick = tick;
            frame.truth = vec![0; n];
            frame.estimate = vec![None; n];
            let mut entropy = (0.0, 0usize);
            for r in chunk.iter().filter(|r| r.robot < n) {
                frame.truth[r.robot] = r.truth;
                frame.estimate[r.robot] = r.estimate;
                if let Some(b) = bits[r.robot].get_mut(tick as usize - 1) {
                    *b = r.collided;
                }
                if let Some(h) = r.entropy.filter(|_| r.estimate.is_some()) {
                    entropy = (entropy.0 + h, entropy.1 + 1);
                }
                missing_so_far += u64::from(r.estimate.is_none());
            }
            frame.mean_entropy = entropy.0 / entropy.1.max(1) as f64;
            emission.advance_to(tick);
            frame.prediction_cell = argmax_lowest(emission.occupancy().as_slice()) as u16;
            while let Some((t, p)) = next_positions.peek() {
                if *t > tick {
                    break;
                }
                shown = Some(p.clone());
                next_positions.next();
            }
            frame.positions = shown.clone();
            frame.dead = first_missing
                .iter()
                .filter(|(_, from)| *from <= tick)
                .map(|(r, _)| *r)
                .collect();
            frame.lost = missing_so_far;
            board.push(frame.clone());
        }
        board.finish();
        let bits = Arc::new(bits);
        let posterior_of: PosteriorOf = Arc::new(move |robot, tick| {
            posterior_at(&model, estimator, bits.get(robot)?, robot, tick)
        });
        Ok(Self {
            board,
            posterior_of,
        })
    }
}

/// The built-in estimator's posterior after `bits[..tick]` of robot `robot`.
fn posterior_at(
    model: &Model,
    estimator: Estimator,
    bits: &[bool],
    robot: usize,
    tick: u32,
) -> Option<Vec<f64>> {
    let mut localizer = Localizer::new(model, estimator).acting_as(model, robot);
    for (k, bit) in bits.iter().take(tick as usize).enumerate() {
        localizer.observe(k as u32 + 1, *bit);
    }
    (tick >= 1).then(|| localizer.posterior().as_slice().to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_survive_the_file_and_a_cut_record_is_named() {
        let mut bytes = Vec::new();
        encode_positions(3, &[[0.5, 1.25], [2.0, -0.0]], &mut bytes);
        encode_positions(6, &[[1.0, 1.0], [2.0, 2.0]], &mut bytes);
        let dir = std::env::temp_dir().join(format!("swarm-view-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(POSITIONS_FILE);
        std::fs::write(&path, &bytes).unwrap();
        let back = read_positions(&path).unwrap();
        assert_eq!(back.len(), 2);
        assert_eq!(back[0], (3, vec![[0.5, 1.25], [2.0, -0.0]]));
        std::fs::write(&path, &bytes[..bytes.len() - 3]).unwrap();
        assert!(read_positions(&path).unwrap_err().contains("cut short"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
