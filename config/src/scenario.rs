//! The scenario file: what a user writes in TOML, checked field by field.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::ConfigError;
use crate::model::{Model, stationary_distribution};

/// Scenarios shipped with the program, compiled in so that a name resolves from any
/// working directory and every process of a run reads the very same text.
pub const BUILTIN_SCENARIOS: &[(&str, &str)] = &[
    ("ring10", include_str!("../scenarios/ring10.toml")),
    ("static10", include_str!("../scenarios/static10.toml")),
];

/// Tolerance for "sums to one" checks on `P`'s columns and on the initial distribution.
pub const SUM_TOLERANCE: f64 = 1e-6;

/// Largest number of cells a scenario may have: the posterior travels in a fixed-size array.
pub const MAX_CELLS: usize = crate::wire::MAX_CELLS;

/// The file as written. Every table rejects unknown keys, so a typo is an error, not a default.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    pub name: String,
    #[serde(default)]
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
    pub geometry: GeometryFile,
    pub motion: MotionFile,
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
    Rectangles { widths: Vec<f64>, length: f64 },
}

#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "mode", rename_all = "kebab-case", deny_unknown_fields)]
pub enum MotionFile {
    /// The paper's section III world: every tick each robot jumps by `P`, then is dropped
    /// uniformly inside its new cell.
    Markov {
        transition: TransitionFile,
        initial: InitialFile,
    },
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
    RingCongestion { epsilon: f64 },
}

/// The initial cell distribution `mu_bar`.
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum InitialFile {
    Uniform,
    /// The stationary distribution of `P` (needs a unique one), so the mean-field
    /// occupancy stays constant over the run.
    Stationary,
    Weights(Vec<f64>),
}

/// Geometry of the true world, which only the world process uses.
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    Rectangles { widths: Vec<f64>, length: f64 },
}

impl Geometry {
    pub fn cell_areas(&self) -> Vec<f64> {
        match self {
            Geometry::Rectangles { widths, length } => widths.iter().map(|w| w * length).collect(),
        }
    }

    /// Size `(width, height)` of cell `j`'s rectangle.
    pub fn cell_size(&self, j: usize) -> (f64, f64) {
        match self {
            Geometry::Rectangles { widths, length } => (widths[j], *length),
        }
    }
}

/// A validated scenario with the model every robot knows and the geometry only the world knows.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    pub ticks: u32,
    pub seed: u64,
    pub geometry: Geometry,
    pub model: Model,
    /// Where it came from: a built-in name or a file path, as the user gave it.
    pub source: ScenarioSource,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ScenarioSource {
    Builtin(String),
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
    pub robots: Option<u32>,
    pub ticks: Option<u32>,
}

impl Scenario {
    /// Loads `NAME|PATH`, applies the overrides and validates everything.
    pub fn load(name_or_path: &str, overrides: Overrides) -> Result<Self, ConfigError> {
        let source = ScenarioSource::resolve(name_or_path)?;
        let text = source.read()?;
        Self::from_toml(&text, source, overrides)
    }

    pub fn from_toml(
        text: &str,
        source: ScenarioSource,
        overrides: Overrides,
    ) -> Result<Self, ConfigError> {
        let path = source.display_path();
        let file: ScenarioFile =
            toml::from_str(text).map_err(|e| ConfigError::from_toml(&path, text, &e))?;
        build(file, source, &path, overrides)
    }
}

fn build(
    file: ScenarioFile,
    source: ScenarioSource,
    path: &Path,
    overrides: Overrides,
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

    let MotionFile::Markov {
        transition,
        initial,
    } = file.motion;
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
        InitialFile::Stationary => stationary_distribution(&transition).ok_or_else(|| {
            err(
                "motion.initial",
                "\"stationary\" needs a transition matrix with a unique stationary distribution; \
                 give \"uniform\" or weights instead"
                    .into(),
            )
        })?,
        InitialFile::Weights(w) => w,
    };
    check_distribution(&initial, cells).map_err(|(f, p)| err(&f, p))?;

    Ok(Scenario {
        name: file.name,
        description: file.description,
        ticks: ticks as u32,
        seed: file.seed,
        geometry,
        model: Model::new(
            transition,
            initial,
            areas,
            robots as usize,
            file.radius,
            file.ring,
        ),
        source,
    })
}

fn identity(cells: usize) -> Vec<Vec<f64>> {
    (0..cells)
        .map(|i| (0..cells).map(|j| f64::from(u8::from(i == j))).collect())
        .collect()
}

fn ring_congestion(geometry: &Geometry, epsilon: f64) -> Result<Vec<Vec<f64>>, String> {
    let Geometry::Rectangles { widths, .. } = geometry;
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
