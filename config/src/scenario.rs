//! The scenario file: what a user writes in TOML, checked field by field.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::calibration::Calibration;
use crate::error::ConfigError;
use crate::estimator::Estimator;
use crate::model::{Emission, Model, stationary_distribution};
use crate::sensor::SensorNoise;

/// Scenarios shipped with the program, compiled in so that a name resolves from any
/// working directory and every process of a run reads the very same text.
pub const BUILTIN_SCENARIOS: &[(&str, &str)] = &[
    ("ring10", include_str!("../scenarios/ring10.toml")),
    ("static10", include_str!("../scenarios/static10.toml")),
    ("track4", include_str!("../scenarios/track4.toml")),
    (
        "track4-uniform",
        include_str!("../scenarios/track4-uniform.toml"),
    ),
];

/// Calibrated models of the built-in walk scenarios, by file name.
pub const BUILTIN_CALIBRATIONS: &[(&str, &str)] = &[
    (
        "track4.model.toml",
        include_str!("../scenarios/track4.model.toml"),
    ),
    (
        "track4-uniform.model.toml",
        include_str!("../scenarios/track4-uniform.model.toml"),
    ),
];

/// Tolerance for "sums to one" checks on `P`'s columns and on the initial distribution.
pub const SUM_TOLERANCE: f64 = 1e-6;

/// Largest number of cells a scenario may have: the posterior travels in a fixed-size array.
pub const MAX_CELLS: usize = 32;

/// The file as written. Every table rejects unknown keys, so a typo is an error, not a default.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Name of the scenario (in reports and default output directories).
    pub name: String,
    #[serde(default)]
    /// One line on what it is.
    pub description: String,
    /// Number of robots `N` in the swarm.
    pub robots: i64,
    /// Number of ticks the run lasts.
    pub ticks: i64,
    /// Seed used when the command line gives none.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// Robot disc radius `r` in metres.
    pub radius: f64,
    /// Whether the cells form a ring (cell `M-1` neighbours cell `0`); localization errors
    /// are then wrapped into `(-M/2, M/2]`.
    pub ring: bool,
    /// The cells.
    pub geometry: GeometryFile,
    /// How the true world moves.
    pub motion: MotionFile,
    /// The robots' estimator: `forward` (default), `fixed-lag:L` or `count-aware`.
    #[serde(default)]
    pub estimator: Option<String>,
    /// The contact sensor's errors; a perfect sensor when absent.
    #[serde(default)]
    pub sensor: Option<SensorFile>,
}

/// `[sensor]`: how the one-bit contact sensor errs, and what the robots are told of it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorFile {
    /// Probability that a real contact reads as none.
    #[serde(default)]
    pub miss: f64,
    /// Probability, per tick without contact, that the bit reads as a contact.
    #[serde(default)]
    pub false_alarm: f64,
    /// Whether the robots' emission model includes the noise (default true).
    #[serde(default = "default_true")]
    pub robots_know: bool,
}

fn default_true() -> bool {
    true
}

fn default_seed() -> u64 {
    1
}

/// How the domain is cut into cells.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum GeometryFile {
    /// Independent rectangular cells `widths[j] x length` (metres). In markov mode a robot
    /// only ever meets robots of its own cell, so the cells need no placement in the plane.
    Rectangles {
        /// Cell widths, m.
        widths: Vec<f64>,
        /// Depth of every cell, m.
        length: f64,
    },
    /// A rectangular loop track: the arena `[width, height]` (m) minus a central block,
    /// leaving four corridors whose widths are given anticlockwise from the bottom side:
    /// `[bottom, right, top, left]`. Each side is a cell; each corner square is split
    /// between its two sides along its diagonal.
    LoopTrack {
        /// Arena `[width, height]`, m.
        arena: [f64; 2],
        /// Corridor widths `[bottom, right, top, left]`, m.
        widths: Vec<f64>,
    },
}

#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "mode", rename_all = "kebab-case", deny_unknown_fields)]
/// `[motion]`: how the true world moves.
pub enum MotionFile {
    /// The paper's section III world: every tick each robot jumps by `P`, then is dropped
    /// uniformly inside its new cell.
    Markov {
        /// The transition matrix.
        transition: TransitionFile,
        /// The initial distribution.
        initial: InitialFile,
        /// What the robots use as `Prob(contact | cell)`: `mean-field` (default) or
        /// `mean-field-corrected`.
        #[serde(default)]
        emission: Option<EmissionFile>,
    },
    /// The paper's section IV world: continuous motion at `speed` (m/s), a new heading
    /// every `interval` seconds (which is also one tick: one bit per interval), integrated
    /// in sub-steps of `substep` seconds; walls reflect, robots in contact back off.
    Walk {
        /// Speed, m/s.
        speed: f64,
        /// Seconds between heading changes.
        interval: f64,
        /// Integration sub-step, s.
        substep: f64,
        /// How headings are drawn.
        heading: HeadingFile,
        /// Model file written by `swarm calibrate`, relative to the scenario file.
        calibration: String,
        /// What the robots use as `Prob(bit = 1 | cell)`.
        emission: EmissionFile,
    },
}

/// How a walking robot picks a heading.
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum HeadingFile {
    /// Any direction, uniformly: a pure random walk.
    Uniform,
    /// The anticlockwise direction of the track at the robot's cell, plus a uniform
    /// deviation in `[-spread_deg, +spread_deg]`: robots traverse the loop.
    AlongTrack {
        /// Largest deviation from the track's direction, degrees.
        spread_deg: f64,
    },
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
/// The robots' emission model, as a scenario or the command line names it.
pub enum EmissionFile {
    /// The paper's Poisson model from `mu(k)`, `N`, `r` and the cell areas.
    MeanField,
    /// The Poisson model with `N - 1` others and the contact disc clipped by the walls
    /// (rectangle cells only).
    MeanFieldCorrected,
    /// The calibrated per-cell collision rate (walk scenarios).
    Calibrated,
}

/// The transition matrix `P[i][j] = Prob(next = i | now = j)` (columns sum to one).
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum TransitionFile {
    /// Written out, one row per line: `P[i]` is row `i`.
    Matrix(Vec<Vec<f64>>),
    /// `P = I`: robots never leave their cell (the paper's static case).
    Identity,
    /// The paper's congestion ring: `P(i,i) = epsilon / w_i`, `P(i+1,i) = 1 - P(i,i)`,
    /// cyclic; narrow cells hold robots longer.
    RingCongestion {
        /// `epsilon`: `P(i,i) = epsilon / w_i`.
        epsilon: f64,
    },
}

/// The initial cell distribution `mu_bar`.
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum InitialFile {
    /// Every cell alike.
    Uniform,
    /// The stationary distribution of `P` (needs a unique one), so the mean-field
    /// occupancy stays constant over the run.
    Stationary,
    /// Weights per cell, summing to one.
    Weights(Vec<f64>),
}

/// Geometry of the true world, which only the world process uses.
#[derive(Debug, Serialize, Deserialize, Clone, PartialEq)]
pub enum Geometry {
    /// Rectangular cells side by side.
    Rectangles {
        /// Cell widths, m.
        widths: Vec<f64>,
        /// Depth of every cell, m.
        length: f64,
    },
    /// A rectangular loop track.
    LoopTrack(LoopTrack),
}

impl Geometry {
    /// `|D_j|` per cell, m².
    pub fn cell_areas(&self) -> Vec<f64> {
        match self {
            Geometry::Rectangles { widths, length } => widths.iter().map(|w| w * length).collect(),
            Geometry::LoopTrack(track) => track.cell_areas().to_vec(),
        }
    }

    /// Size `(width, height)` of cell `j`'s rectangle (rectangle geometry; for a track,
    /// the bounding box of the side).
    pub fn cell_size(&self, j: usize) -> (f64, f64) {
        match self {
            Geometry::Rectangles { widths, length } => (widths[j], *length),
            Geometry::LoopTrack(track) => {
                let r = track.cell_rect(j);
                (r[2] - r[0], r[3] - r[1])
            }
        }
    }
}

/// A rectangular loop track: the arena minus the central block.
#[derive(Debug, Serialize, Deserialize, Clone, Copy, PartialEq)]
pub struct LoopTrack {
    /// Arena width, m.
    pub width: f64,
    /// Arena height, m.
    pub height: f64,
    /// Corridor widths `[bottom, right, top, left]`.
    pub widths: [f64; 4],
}

impl LoopTrack {
    /// The central block `[x0, y0, x1, y1]` robots cannot enter.
    pub fn block(&self) -> [f64; 4] {
        let [b, r, t, l] = self.widths;
        [l, b, self.width - r, self.height - t]
    }

    /// Bounding box `[x0, y0, x1, y1]` of cell `j` (its straight part and both corners).
    pub fn cell_rect(&self, j: usize) -> [f64; 4] {
        let [b, r, t, l] = self.widths;
        let (w, h) = (self.width, self.height);
        match j {
            0 => [0.0, 0.0, w, b],
            1 => [w - r, 0.0, w, h],
            2 => [0.0, h - t, w, h],
            _ => [0.0, 0.0, l, h],
        }
    }

    /// Areas of the four sides: each straight part plus half of each adjacent corner.
    pub fn cell_areas(&self) -> [f64; 4] {
        let [b, r, t, l] = self.widths;
        let (w, h) = (self.width, self.height);
        let (br, tr, tl, bl) = (r * b, r * t, l * t, l * b);
        [
            (w - l - r) * b + (bl + br) / 2.0,
            (h - b - t) * r + (br + tr) / 2.0,
            (w - l - r) * t + (tr + tl) / 2.0,
            (h - b - t) * l + (tl + bl) / 2.0,
        ]
    }

    /// The cell holding point `(x, y)` of the free space. A corner square is split along
    /// its diagonal from the block's corner to the arena's corner, so each side owns the
    /// half of the corner next to it and a robot turns where the track turns.
    pub fn cell_of(&self, x: f64, y: f64) -> usize {
        let [b, r, t, l] = self.widths;
        let (w, h) = (self.width, self.height);
        // (depth into the corner across the vertical side, depth across the horizontal one)
        let (right, left) = (x > w - r, x < l);
        let (bottom, top) = (y < b, y > h - t);
        let across = |u: f64, v: f64, horizontal: usize, vertical: usize| {
            if v > u { horizontal } else { vertical }
        };
        match (bottom, top, left, right) {
            (true, _, _, true) => across((x - (w - r)) / r, (b - y) / b, 0, 1),
            (true, _, true, _) => across((l - x) / l, (b - y) / b, 0, 3),
            (_, true, _, true) => across((x - (w - r)) / r, (y - (h - t)) / t, 2, 1),
            (_, true, true, _) => across((l - x) / l, (y - (h - t)) / t, 2, 3),
            (true, ..) => 0,
            (_, true, ..) => 2,
            (_, _, _, true) => 1,
            _ => 3,
        }
    }

    /// Direction of anticlockwise travel in cell `j`, in radians.
    pub fn tangent(&self, j: usize) -> f64 {
        std::f64::consts::FRAC_PI_2 * j as f64
    }
}

/// How the true world moves (only the world process uses this).
#[derive(Debug, Serialize, Deserialize, Clone, PartialEq)]
pub enum Motion {
    /// Robots jump between cells by `P` (paper III).
    Markov,
    /// Continuous random walk (paper IV).
    Walk(Walk),
}

#[derive(Debug, Serialize, Deserialize, Clone, PartialEq)]
/// Walk-mode settings.
pub struct Walk {
    /// Speed `v`, m/s.
    pub speed: f64,
    /// Seconds between heading changes (`T`), also the tick.
    pub interval: f64,
    /// Integration sub-step `dt`, s.
    pub substep: f64,
    /// How headings are drawn.
    pub heading: Heading,
    /// The robots' emission model.
    pub emission: EmissionFile,
}

#[derive(Debug, Serialize, Deserialize, Clone, Copy, PartialEq)]
/// How a walking robot draws its heading.
pub enum Heading {
    /// Any direction, uniformly.
    Uniform,
    /// Deviation from the track direction, radians.
    AlongTrack {
        /// Largest deviation, radians.
        spread: f64,
    },
}

/// A validated scenario with the model every robot knows and the geometry only the world knows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    /// Name (in reports and default output directories).
    pub name: String,
    /// One line on what it is.
    pub description: String,
    /// Ticks of a run.
    pub ticks: u32,
    /// Default seed of the world.
    pub seed: u64,
    /// The cells, which only the world uses.
    pub geometry: Geometry,
    /// How the true world moves.
    pub motion: Motion,
    /// The model every robot knows.
    pub model: Model,
    /// The estimator every robot runs.
    pub estimator: Estimator,
    /// The true sensor noise, which the world applies (the robots' belief about it is
    /// `model.sensor`).
    pub sensor: SensorNoise,
    /// Where it came from: a built-in name or a file path, as the user gave it.
    pub source: ScenarioSource,
    /// The calibration file a walk scenario names.
    pub calibration_file: Option<String>,
}

#[derive(Debug, Serialize, Deserialize, Clone, PartialEq)]
/// Where a scenario came from.
pub enum ScenarioSource {
    /// A built-in scenario, by name.
    Builtin(String),
    /// A scenario file, by path.
    File(PathBuf),
}

impl ScenarioSource {
    /// Resolves `NAME|PATH`: a built-in name, else a path to a TOML file.
    pub fn resolve(name_or_path: &str) -> Result<Self, ConfigError> {
        if BUILTIN_SCENARIOS.iter().any(|(n, _)| *n == name_or_path) {
            return Ok(Self::Builtin(name_or_path.to_string()));
        }
        let path = PathBuf::from(name_or_path);
        if path.is_file() {
            return Ok(Self::File(path));
        }
        let names: Vec<&str> = BUILTIN_SCENARIOS.iter().map(|(n, _)| *n).collect();
        Err(ConfigError::new(
            &path,
            "scenario",
            format!(
                "no built-in scenario of that name and no such file (built-in: {})",
                names.join(", ")
            ),
        ))
    }

    /// The argument that makes another process resolve the same scenario.
    pub fn argument(&self) -> String {
        match self {
            Self::Builtin(name) => name.clone(),
            Self::File(path) => std::fs::canonicalize(path)
                .unwrap_or_else(|_| path.clone())
                .display()
                .to_string(),
        }
    }

    fn display_path(&self) -> PathBuf {
        match self {
            Self::Builtin(name) => PathBuf::from(format!("config/scenarios/{name}.toml")),
            Self::File(path) => path.clone(),
        }
    }

    /// Reads a file that the scenario names, relative to the scenario (or built in).
    fn read_sibling(&self, name: &str, field: &str) -> Result<String, ConfigError> {
        match self {
            Self::Builtin(scenario) => BUILTIN_CALIBRATIONS
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, text)| text.to_string())
                .ok_or_else(|| {
                    ConfigError::new(
                        &self.display_path(),
                        field,
                        format!(
                            "no built-in file {name}; run `swarm calibrate --scenario {scenario}`"
                        ),
                    )
                }),
            Self::File(path) => {
                let sibling = self.sibling_path(name);
                std::fs::read_to_string(&sibling).map_err(|e| {
                    ConfigError::new(
                        path,
                        field,
                        format!(
                            "cannot read {}: {e}; run `swarm calibrate --scenario {}`",
                            sibling.display(),
                            path.display()
                        ),
                    )
                })
            }
        }
    }

    /// Where a file named by the scenario lives (built-ins: `config/scenarios/`).
    pub fn sibling_path(&self, name: &str) -> PathBuf {
        match self {
            Self::Builtin(_) => PathBuf::from("config/scenarios").join(name),
            Self::File(path) => path
                .parent()
                .map(|p| p.join(name))
                .unwrap_or_else(|| PathBuf::from(name)),
        }
    }

    fn read(&self) -> Result<String, ConfigError> {
        match self {
            Self::Builtin(name) => Ok(BUILTIN_SCENARIOS
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, text)| text.to_string())
                .expect("resolved built-in scenario exists")),
            Self::File(path) => std::fs::read_to_string(path)
                .map_err(|e| ConfigError::new(path, "scenario", format!("cannot read: {e}"))),
        }
    }
}

/// What the command line may change in a scenario.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Overrides {
    /// `--robots`.
    pub robots: Option<u32>,
    /// `--ticks`.
    pub ticks: Option<u32>,
    /// The robots' emission model.
    pub emission: Option<EmissionFile>,
    /// `--estimator`.
    pub estimator: Option<Estimator>,
    /// `sensor.miss`.
    pub miss: Option<f64>,
    /// `sensor.false_alarm`.
    pub false_alarm: Option<f64>,
    /// Robots are told nothing of the sensor noise (overrides `sensor.robots_know`).
    pub noise_unaware: bool,
}

impl Scenario {
    /// Loads `NAME|PATH`, applies the overrides and validates everything.
    pub fn load(name_or_path: &str, overrides: Overrides) -> Result<Self, ConfigError> {
        let source = ScenarioSource::resolve(name_or_path)?;
        let text = source.read()?;
        Self::from_toml(&text, source, overrides)
    }

    /// Loads a walk scenario without its calibration (for `swarm calibrate` itself): the
    /// robots' model is then a placeholder (`P = I`) that must not be used to localize.
    pub fn load_uncalibrated(
        name_or_path: &str,
        overrides: Overrides,
    ) -> Result<Self, ConfigError> {
        let source = ScenarioSource::resolve(name_or_path)?;
        let text = source.read()?;
        let path = source.display_path();
        let file: ScenarioFile =
            toml::from_str(&text).map_err(|e| ConfigError::from_toml(&path, &text, &e))?;
        build(file, source, &path, overrides, false)
    }

    /// Parses and validates scenario text that came from `source`.
    pub fn from_toml(
        text: &str,
        source: ScenarioSource,
        overrides: Overrides,
    ) -> Result<Self, ConfigError> {
        let path = source.display_path();
        let file: ScenarioFile =
            toml::from_str(text).map_err(|e| ConfigError::from_toml(&path, text, &e))?;
        build(file, source, &path, overrides, true)
    }

    /// Where `swarm calibrate` writes this scenario's model, if it is a walk.
    pub fn calibration_path(&self) -> Option<PathBuf> {
        self.calibration_file
            .as_ref()
            .map(|name| self.source.sibling_path(name))
    }
}

fn build(
    file: ScenarioFile,
    source: ScenarioSource,
    path: &Path,
    overrides: Overrides,
    calibrated: bool,
) -> Result<Scenario, ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);

    let robots = match overrides.robots {
        Some(n) => i64::from(n),
        None => file.robots,
    };
    let ticks = match overrides.ticks {
        Some(k) => i64::from(k),
        None => file.ticks,
    };
    if robots < 1 || robots > i64::from(u32::MAX) {
        return Err(err("robots", format!("must be at least 1, got {robots}")));
    }
    if ticks < 1 || ticks > i64::from(u32::MAX - 1) {
        return Err(err("ticks", format!("must be at least 1, got {ticks}")));
    }
    if !(file.radius.is_finite() && file.radius > 0.0) {
        return Err(err(
            "radius",
            format!("must be a positive number of metres, got {}", file.radius),
        ));
    }

    let geometry = match file.geometry {
        GeometryFile::Rectangles { widths, length } => {
            if widths.is_empty() {
                return Err(err("geometry.widths", "needs at least one cell".into()));
            }
            if widths.len() > MAX_CELLS {
                return Err(err(
                    "geometry.widths",
                    format!("{} cells, at most {MAX_CELLS} are supported", widths.len()),
                ));
            }
            if let Some((j, w)) = widths
                .iter()
                .enumerate()
                .find(|(_, w)| !(w.is_finite() && **w > 0.0))
            {
                return Err(err(
                    &format!("geometry.widths[{j}]"),
                    format!(
                        "cell width must be positive (a cell of zero area is unusable), got {w}"
                    ),
                ));
            }
            if !(length.is_finite() && length > 0.0) {
                return Err(err(
                    "geometry.length",
                    format!("must be positive, got {length}"),
                ));
            }
            Geometry::Rectangles { widths, length }
        }
        GeometryFile::LoopTrack { arena, widths } => {
            let [w, h] = arena;
            if !(w.is_finite() && h.is_finite() && w > 0.0 && h > 0.0) {
                return Err(err(
                    "geometry.arena",
                    format!("must be two positive lengths, got [{w}, {h}]"),
                ));
            }
            let widths: [f64; 4] = widths.try_into().map_err(|v: Vec<f64>| {
                err(
                    "geometry.widths",
                    format!(
                        "a loop track has 4 sides [bottom, right, top, left], got {}",
                        v.len()
                    ),
                )
            })?;
            if let Some((j, c)) = widths
                .iter()
                .enumerate()
                .find(|(_, c)| !(c.is_finite() && **c > 2.0 * file.radius))
            {
                return Err(err(
                    &format!("geometry.widths[{j}]"),
                    format!(
                        "corridor of {c} m is not wider than a robot ({} m across)",
                        2.0 * file.radius
                    ),
                ));
            }
            if widths[0] + widths[2] >= h || widths[1] + widths[3] >= w {
                return Err(err(
                    "geometry.widths",
                    format!("corridors {widths:?} leave no central block in a {w} x {h} arena"),
                ));
            }
            Geometry::LoopTrack(LoopTrack {
                width: w,
                height: h,
                widths,
            })
        }
    };
    let areas = geometry.cell_areas();
    let cells = areas.len();

    let disc = std::f64::consts::PI * file.radius * file.radius;
    let total_area: f64 = areas.iter().sum();
    if robots as f64 * disc > total_area {
        return Err(err(
            "robots",
            format!(
                "{robots} robots of radius {} m cover {:.3} m², more than the {:.3} m² of all cells",
                file.radius,
                robots as f64 * disc,
                total_area
            ),
        ));
    }

    let (motion, transition, initial, emission, calibration_file) = match file.motion {
        MotionFile::Markov {
            transition,
            initial,
            emission,
        } => {
            if matches!(geometry, Geometry::LoopTrack(_)) {
                return Err(err(
                    "motion.mode",
                    "\"markov\" needs rectangle cells (geometry.kind = \"rectangles\")".into(),
                ));
            }
            let transition = match transition {
                TransitionFile::Identity => identity(cells),
                TransitionFile::RingCongestion { epsilon } => {
                    ring_congestion(&geometry, epsilon).map_err(|p| err("motion.transition", p))?
                }
                TransitionFile::Matrix(rows) => rows,
            };
            check_transition(&transition, cells).map_err(|(f, p)| err(&f, p))?;
            let initial = match initial {
                InitialFile::Uniform => vec![1.0 / cells as f64; cells],
                InitialFile::Stationary => {
                    stationary_distribution(&transition).ok_or_else(|| {
                        err(
                            "motion.initial",
                            "\"stationary\" needs a transition matrix with a unique stationary \
                         distribution; give \"uniform\" or weights instead"
                                .into(),
                        )
                    })?
                }
                InitialFile::Weights(w) => w,
            };
            let emission = match overrides.emission.or(emission) {
                None | Some(EmissionFile::MeanField) => Emission::MeanField,
                Some(EmissionFile::MeanFieldCorrected) => Emission::corrected(
                    &rectangle_sizes(&geometry).expect("markov has rectangle cells"),
                    file.radius,
                ),
                Some(EmissionFile::Calibrated) => {
                    return Err(err(
                        "motion.emission",
                        "\"calibrated\" needs a walk scenario and its calibration file; a markov \
                         scenario has \"mean-field\" or \"mean-field-corrected\""
                            .into(),
                    ));
                }
            };
            (Motion::Markov, transition, initial, emission, None)
        }
        MotionFile::Walk {
            speed,
            interval,
            substep,
            heading,
            calibration,
            emission,
        } => {
            if !matches!(geometry, Geometry::LoopTrack(_)) {
                return Err(err(
                    "motion.mode",
                    "\"walk\" needs a track (geometry.kind = \"loop-track\")".into(),
                ));
            }
            for (field, v) in [
                ("motion.speed", speed),
                ("motion.interval", interval),
                ("motion.substep", substep),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(err(field, format!("must be positive, got {v}")));
                }
            }
            if substep > interval {
                return Err(err(
                    "motion.substep",
                    format!("{substep} s is longer than the interval of {interval} s"),
                ));
            }
            if speed * substep > file.radius {
                return Err(err(
                    "motion.substep",
                    format!(
                        "a robot moves {} m per sub-step, more than its radius {} m: contacts \
                         could be stepped over",
                        speed * substep,
                        file.radius
                    ),
                ));
            }
            let heading = match heading {
                HeadingFile::Uniform => Heading::Uniform,
                HeadingFile::AlongTrack { spread_deg } => {
                    if !(spread_deg.is_finite() && (0.0..=180.0).contains(&spread_deg)) {
                        return Err(err(
                            "motion.heading.along-track.spread_deg",
                            format!("must be between 0 and 180 degrees, got {spread_deg}"),
                        ));
                    }
                    Heading::AlongTrack {
                        spread: spread_deg.to_radians(),
                    }
                }
            };
            let walk = Walk {
                speed,
                interval,
                substep,
                heading,
                emission,
            };
            let (transition, initial, emission) = if calibrated {
                let text = source.read_sibling(&calibration, "motion.calibration")?;
                let cal_path = source.sibling_path(&calibration);
                let cal: Calibration = toml::from_str(&text)
                    .map_err(|e| ConfigError::from_toml(&cal_path, &text, &e))?;
                check_transition(&cal.transition, cells)
                    .map_err(|(f, p)| ConfigError::new(&cal_path, f, p))?;
                if cal.collision_rate.len() != cells
                    || cal.collision_rate.iter().any(|r| !(0.0..=1.0).contains(r))
                {
                    return Err(ConfigError::new(
                        &cal_path,
                        "collision_rate",
                        format!("needs {cells} probabilities in [0, 1]"),
                    ));
                }
                let emission = match overrides.emission.unwrap_or(emission) {
                    EmissionFile::MeanField => Emission::MeanField,
                    EmissionFile::MeanFieldCorrected => {
                        return Err(err(
                            "motion.emission",
                            "\"mean-field-corrected\" needs rectangle cells (a markov \
                             scenario); a walk scenario has \"mean-field\" or \"calibrated\""
                                .into(),
                        ));
                    }
                    EmissionFile::Calibrated => Emission::Calibrated {
                        collision_rate: cal.collision_rate.clone(),
                    },
                };
                (cal.transition, cal.initial, emission)
            } else {
                let total: f64 = areas.iter().sum();
                (
                    identity(cells),
                    areas.iter().map(|a| a / total).collect(),
                    Emission::MeanField,
                )
            };
            (
                Motion::Walk(walk),
                transition,
                initial,
                emission,
                Some(calibration),
            )
        }
    };
    check_distribution(&initial, cells).map_err(|(f, p)| err(&f, p))?;

    let estimator = match overrides.estimator {
        Some(e) => e,
        None => match &file.estimator {
            Some(text) => text.parse().map_err(|p| err("estimator", p))?,
            None => Estimator::Forward,
        },
    };
    let estimator_field = if overrides.estimator.is_some() {
        "--estimator"
    } else {
        "estimator"
    };
    if estimator.lag() >= ticks as u32 {
        return Err(err(
            estimator_field,
            format!(
                "{estimator} looks back {} ticks, the run has only {ticks}",
                estimator.lag()
            ),
        ));
    }
    if estimator == Estimator::CountAware && !matches!(motion, Motion::Markov) {
        return Err(err(
            estimator_field,
            "count-aware needs rectangle cells with markov motion (it models how walls clip \
             the contact disc of each cell)"
                .into(),
        ));
    }
    let sensor_file = file.sensor.unwrap_or(SensorFile {
        miss: 0.0,
        false_alarm: 0.0,
        robots_know: true,
    });
    let sensor = SensorNoise {
        miss: overrides.miss.unwrap_or(sensor_file.miss),
        false_alarm: overrides.false_alarm.unwrap_or(sensor_file.false_alarm),
    };
    for (field, v) in [
        (
            if overrides.miss.is_some() {
                "--miss"
            } else {
                "sensor.miss"
            },
            sensor.miss,
        ),
        (
            if overrides.false_alarm.is_some() {
                "--false-alarm"
            } else {
                "sensor.false_alarm"
            },
            sensor.false_alarm,
        ),
    ] {
        if !(v.is_finite() && (0.0..1.0).contains(&v)) {
            return Err(err(
                field,
                format!("must be a probability in [0, 1), got {v}"),
            ));
        }
    }
    if sensor.miss + sensor.false_alarm >= 1.0 {
        return Err(err(
            "sensor",
            format!(
                "miss + false_alarm = {} leaves the bit no information about contact (needs < 1)",
                sensor.miss + sensor.false_alarm
            ),
        ));
    }
    let robots_know = sensor_file.robots_know && !overrides.noise_unaware;
    let mut model = Model::new(
        transition,
        initial,
        areas,
        robots as usize,
        file.radius,
        file.ring,
    )
    .with_emission(emission)
    .with_sensor(if robots_know {
        sensor
    } else {
        SensorNoise::NONE
    });
    if let Some(sizes) = rectangle_sizes(&geometry) {
        model = model.with_cell_sizes(sizes);
    }

    Ok(Scenario {
        name: file.name,
        description: file.description,
        ticks: ticks as u32,
        seed: file.seed,
        geometry,
        motion,
        model,
        estimator,
        sensor,
        source,
        calibration_file,
    })
}

/// `(width, height)` of every cell of a rectangles geometry.
fn rectangle_sizes(geometry: &Geometry) -> Option<Vec<[f64; 2]>> {
    match geometry {
        Geometry::Rectangles { widths, length } => {
            Some(widths.iter().map(|w| [*w, *length]).collect())
        }
        Geometry::LoopTrack(_) => None,
    }
}

fn identity(cells: usize) -> Vec<Vec<f64>> {
    (0..cells)
        .map(|i| (0..cells).map(|j| f64::from(u8::from(i == j))).collect())
        .collect()
}

fn ring_congestion(geometry: &Geometry, epsilon: f64) -> Result<Vec<Vec<f64>>, String> {
    let Geometry::Rectangles { widths, .. } = geometry else {
        return Err("ring-congestion needs rectangle cells".into());
    };
    let m = widths.len();
    let mut p = vec![vec![0.0; m]; m];
    for (j, w) in widths.iter().enumerate() {
        let stay = epsilon / w;
        if !(stay.is_finite() && (0.0..=1.0).contains(&stay)) {
            return Err(format!(
                "ring-congestion gives P({j},{j}) = epsilon / w_{j} = {stay}, outside [0, 1]; lower epsilon"
            ));
        }
        p[j][j] += stay;
        p[(j + 1) % m][j] += 1.0 - stay;
    }
    Ok(p)
}

fn check_transition(p: &[Vec<f64>], cells: usize) -> Result<(), (String, String)> {
    let field = "motion.transition";
    if p.len() != cells {
        return Err((
            field.into(),
            format!("has {} rows, the geometry has {cells} cells", p.len()),
        ));
    }
    for (i, row) in p.iter().enumerate() {
        if row.len() != cells {
            return Err((
                format!("{field}[{i}]"),
                format!("row has {} entries, expected {cells}", row.len()),
            ));
        }
        if let Some((j, v)) = row
            .iter()
            .enumerate()
            .find(|(_, v)| !(v.is_finite() && **v >= 0.0 && **v <= 1.0))
        {
            return Err((
                format!("{field}[{i}][{j}]"),
                format!("must be a probability in [0, 1], got {v}"),
            ));
        }
    }
    for j in 0..cells {
        let sum: f64 = p.iter().map(|row| row[j]).sum();
        if (sum - 1.0).abs() > SUM_TOLERANCE {
            return Err((
                field.into(),
                format!(
                    "column {j} sums to {sum}, not 1 (P[i][j] = Prob(next = i | now = j) must be \
                     column-stochastic within {SUM_TOLERANCE})"
                ),
            ));
        }
    }
    Ok(())
}

fn check_distribution(mu: &[f64], cells: usize) -> Result<(), (String, String)> {
    let field = "motion.initial";
    if mu.len() != cells {
        return Err((
            field.into(),
            format!("has {} entries, the geometry has {cells} cells", mu.len()),
        ));
    }
    if let Some((j, v)) = mu
        .iter()
        .enumerate()
        .find(|(_, v)| !(v.is_finite() && **v >= 0.0))
    {
        return Err((
            format!("{field}[{j}]"),
            format!("must be a non-negative probability, got {v}"),
        ));
    }
    let sum: f64 = mu.iter().sum();
    if (sum - 1.0).abs() > SUM_TOLERANCE {
        return Err((
            field.into(),
            format!("sums to {sum}, not 1 (tolerance {SUM_TOLERANCE})"),
        ));
    }
    Ok(())
}
