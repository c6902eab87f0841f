//! A scenario as every process uses it: validated, with the model the robots know and the
//! geometry and motion only the world knows; where it came from, and how it is loaded.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::control::{Controller, Occupancy};
use crate::error::ConfigError;
use crate::estimator::Estimator;
pub use crate::file::EmissionFile;
use crate::model::Model;
use crate::sensor::SensorNoise;

/// Scenarios shipped with the program, compiled in so that a name resolves from any
/// working directory and every process of a run reads the very same text.
pub const BUILTIN_SCENARIOS: &[(&str, &str)] = &[
    ("ring10", include_str!("../scenarios/ring10.toml")),
    ("ring10-home", include_str!("../scenarios/ring10-home.toml")),
    (
        "ring10-spread",
        include_str!("../scenarios/ring10-spread.toml"),
    ),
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
        if let Ok(meta) = std::fs::metadata(&path) {
            let what = if meta.is_dir() {
                "is a directory"
            } else {
                "is not a regular file (a FIFO, socket or device)"
            };
            return Err(ConfigError::new(
                &path,
                "scenario",
                format!("{what}; give a scenario TOML file or a built-in name"),
            ));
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

    pub(crate) fn display_path(&self) -> PathBuf {
        match self {
            Self::Builtin(name) => PathBuf::from(format!("config/scenarios/{name}.toml")),
            Self::File(path) => path.clone(),
        }
    }

    /// Reads a file that the scenario names, relative to the scenario (or built in).
    pub(crate) fn read_sibling(&self, name: &str, field: &str) -> Result<String, ConfigError> {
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

    pub(crate) fn read(&self) -> Result<String, ConfigError> {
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

impl Scenario {
    /// Where `swarm calibrate` writes this scenario's model, if it is a walk.
    pub fn calibration_path(&self) -> Option<PathBuf> {
        self.calibration_file
            .as_ref()
            .map(|name| self.source.sibling_path(name))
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
    /// `--controller`.
    pub controller: Option<Controller>,
    /// `--actuation-delay`.
    pub actuation_delay: Option<u32>,
    /// `--occupancy`.
    pub occupancy: Option<Occupancy>,
    /// `--keep-density`: with `robots`, rectangle cells are deepened in proportion to the
    /// swarm, so robots per area (and with it the collision model) stay the scenario's.
    pub keep_density: bool,
}
