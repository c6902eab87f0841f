//! Validation of a scenario file, one function per section (sizes, geometry, motion,
//! estimator, sensor), each naming the field and the problem of the first thing wrong.
//! [`build`] puts the sections together into a [`Scenario`].

use std::path::Path;

use crate::calibration::Calibration;
use crate::control::{
    self, Control, Controller, MAX_ACTUATION_DELAY, Occupancy, SpreadBelief, SpreadTask, StayRule,
};
use crate::error::ConfigError;
use crate::estimator::Estimator;
use crate::file::{
    ControlFile, EmissionFile, GeometryFile, HeadingFile, InitialFile, MotionFile, ScenarioFile,
    SensorFile, StayFile, TargetOccupancyFile, TargetsFile, TransitionFile,
};
use crate::model::{Emission, Model, stationary_distribution};
use crate::scenario::{
    Geometry, Heading, LoopTrack, MAX_CELLS, Motion, Overrides, SUM_TOLERANCE, Scenario,
    ScenarioSource, Walk,
};
use crate::sensor::SensorNoise;

/// Loading a scenario is reading its text and validating it section by section.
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
}

/// What the motion section resolves to: the true world's motion and the robots' model of it.
struct MotionModel {
    motion: Motion,
    transition: Vec<Vec<f64>>,
    initial: Vec<f64>,
    emission: Emission,
    /// The calibration file a walk scenario names.
    calibration_file: Option<String>,
}

/// Validates `file` (from `source`, shown as `path`) with the command line's `overrides`;
/// `calibrated`: a walk scenario's calibration file is read (not for `swarm calibrate`).
pub(crate) fn build(
    file: ScenarioFile,
    source: ScenarioSource,
    path: &Path,
    overrides: Overrides,
    calibrated: bool,
) -> Result<Scenario, ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    let (robots, ticks) = sizes(&file, &overrides, path)?;
    let file_robots = file.robots;
    let geometry = geometry(file.geometry, file.radius, path)?;
    let geometry = keep_density(geometry, &overrides, file_robots, robots, path)?;
    let areas = geometry.cell_areas();
    swarm_fits(&geometry, &areas, robots, file.radius, &overrides, path)?;
    let motion = motion(
        file.motion,
        &geometry,
        &areas,
        file.radius,
        &source,
        overrides.emission,
        calibrated,
        path,
    )?;
    check_distribution(&motion.initial, areas.len()).map_err(|(f, p)| err(&f, p))?;
    let estimator = estimator(
        file.estimator.as_deref(),
        &overrides,
        ticks,
        &motion.motion,
        path,
    )?;
    let (sensor, robots_know) = sensor(file.sensor, &overrides, path)?;
    let mut model = Model::new(
        motion.transition,
        motion.initial,
        areas,
        robots as usize,
        file.radius,
        file.ring,
    )
    .with_emission(motion.emission)
    .with_sensor(if robots_know {
        sensor
    } else {
        SensorNoise::NONE
    });
    if let Some(sizes) = rectangle_sizes(&geometry) {
        model = model.with_cell_sizes(sizes);
    }
    let control = control(file.control, &overrides, &model, estimator, path)?;
    if control.as_ref().is_some_and(|c| c.spread.is_some())
        && !matches!(motion.motion, Motion::Markov)
    {
        return Err(ConfigError::new(
            path,
            "control.target_occupancy",
            "the spread task needs a markov world (robots there stay or move by P)".to_string(),
        ));
    }
    model = model.with_control(control);
    Ok(Scenario {
        name: file.name,
        description: file.description,
        ticks,
        seed: file.seed,
        geometry,
        motion: motion.motion,
        model,
        estimator,
        sensor,
        source,
        calibration_file: motion.calibration_file,
    })
}

/// Whether `robots` discs of radius `radius` fit in the cells at all.
fn swarm_fits(
    geometry: &Geometry,
    areas: &[f64],
    robots: u32,
    radius: f64,
    overrides: &Overrides,
    path: &Path,
) -> Result<(), ConfigError> {
    let disc = std::f64::consts::PI * radius * radius;
    let total_area: f64 = areas.iter().sum();
    if f64::from(robots) * disc <= total_area {
        return Ok(());
    }
    let hint = match (geometry, overrides.robots) {
        (Geometry::Rectangles { .. }, Some(_)) if !overrides.keep_density => {
            "; add --keep-density to deepen the cells with the swarm (the same density)"
        }
        _ => "; fewer robots, a smaller radius or larger cells",
    };
    Err(ConfigError::new(
        path,
        "robots",
        format!(
            "{robots} robots of radius {radius} m cover {:.3} m², more than the {:.3} m² of all cells{hint}",
            f64::from(robots) * disc,
            total_area
        ),
    ))
}

/// The `[motion]` table, checked: a Markov chain as given, or a walk with the model
/// calibrated for it (`emission`: the command line's, over the file's).
#[allow(clippy::too_many_arguments)]
fn motion(
    file: MotionFile,
    geometry: &Geometry,
    areas: &[f64],
    radius: f64,
    source: &ScenarioSource,
    emission_override: Option<EmissionFile>,
    calibrated: bool,
    path: &Path,
) -> Result<MotionModel, ConfigError> {
    Ok(match file {
        MotionFile::Markov {
            transition,
            initial,
            emission,
        } => markov(
            transition,
            initial,
            emission_override.or(emission),
            geometry,
            radius,
            path,
        )?,
        MotionFile::Walk {
            speed,
            interval,
            substep,
            heading,
            calibration,
            emission,
        } => {
            let walk = walk(
                speed, interval, substep, heading, emission, geometry, radius, path,
            )?;
            walk_model(
                walk,
                calibration,
                areas,
                source,
                emission_override,
                calibrated,
                path,
            )?
        }
    })
}

/// `--keep-density`: rectangle cells `length * robots / file_robots` deep, so the swarm
/// of `robots` has the scenario's density in every cell (areas grow with `N`, `P` and
/// `mu_bar` do not change, so `phi_j = 1 - exp(-mu_j N A / |D_j|)` stays the same).
fn keep_density(
    geometry: Geometry,
    overrides: &Overrides,
    file_robots: i64,
    robots: u32,
    path: &Path,
) -> Result<Geometry, ConfigError> {
    if !overrides.keep_density {
        return Ok(geometry);
    }
    let err = |problem: String| ConfigError::new(path, "--keep-density", problem);
    if overrides.robots.is_none() {
        return Err(err("needs --robots N: the swarm the cells grow to".into()));
    }
    if file_robots < 1 {
        return Err(err(format!(
            "the scenario's own `robots` ({file_robots}) gives no density to keep"
        )));
    }
    match geometry {
        Geometry::Rectangles { widths, length } => {
            let deeper = length * f64::from(robots) / file_robots as f64;
            if !is_length(deeper) {
                return Err(err(format!(
                    "{robots} robots need cells {deeper} m deep; at most {MAX_METRES} m"
                )));
            }
            Ok(Geometry::Rectangles {
                widths,
                length: deeper,
            })
        }
        Geometry::LoopTrack(_) => Err(err(
            "only rectangle cells grow with the swarm; a loop track's corridors would change \
             the walk (scale its arena in the scenario file instead)"
                .into(),
        )),
    }
}

/// `robots`, `ticks` (as overridden) and `radius`.
fn sizes(
    file: &ScenarioFile,
    overrides: &Overrides,
    path: &Path,
) -> Result<(u32, u32), ConfigError> {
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
        return Err(err(
            "robots",
            format!("must be from 1 to {}, got {robots}", u32::MAX),
        ));
    }
    if ticks < 1 || ticks > i64::from(u32::MAX - 1) {
        return Err(err(
            "ticks",
            format!("must be from 1 to {}, got {ticks}", u32::MAX - 1),
        ));
    }
    if !(file.radius.is_finite() && (MIN_RADIUS..=MAX_METRES).contains(&file.radius)) {
        return Err(err(
            "radius",
            format!(
                "must be a number of metres from {MIN_RADIUS} to {MAX_METRES}, got {}",
                file.radius
            ),
        ));
    }
    Ok((robots as u32, ticks as u32))
}

/// Largest length (m) of a cell, an arena or a radius: beyond it areas lose their meaning
/// in `f64` products long before they overflow.
pub const MAX_METRES: f64 = 1e6;

/// Most integration steps per observation interval of a walk (each moves every robot).
pub const MAX_SUBSTEPS: f64 = 100_000.0;

/// Smallest robot radius (m).
pub const MIN_RADIUS: f64 = 1e-9;

/// Whether `v` is a usable length: finite, positive, at most [`MAX_METRES`].
fn is_length(v: f64) -> bool {
    v.is_finite() && v > 0.0 && v <= MAX_METRES
}

/// `[geometry]`: the cells, which must be usable by robots of radius `radius`.
fn geometry(geometry: GeometryFile, radius: f64, path: &Path) -> Result<Geometry, ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    Ok(match geometry {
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
            if let Some((j, w)) = widths.iter().enumerate().find(|(_, w)| !is_length(**w)) {
                return Err(err(
                    &format!("geometry.widths[{j}]"),
                    format!(
                        "cell width must be positive (a cell of zero area is unusable) and at \
                         most {MAX_METRES} m, got {w}"
                    ),
                ));
            }
            if !is_length(length) {
                return Err(err(
                    "geometry.length",
                    format!("must be positive and at most {MAX_METRES} m, got {length}"),
                ));
            }
            Geometry::Rectangles { widths, length }
        }
        GeometryFile::LoopTrack { arena, widths } => {
            let [w, h] = arena;
            if !(is_length(w) && is_length(h)) {
                return Err(err(
                    "geometry.arena",
                    format!(
                        "must be two positive lengths of at most {MAX_METRES} m, got [{w}, {h}]"
                    ),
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
                .find(|(_, c)| !(c.is_finite() && **c > 2.0 * radius))
            {
                return Err(err(
                    &format!("geometry.widths[{j}]"),
                    format!(
                        "corridor of {c} m is not wider than a robot ({} m across)",
                        2.0 * radius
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
    })
}

/// `[motion]` of a markov scenario: the robots' `P`, `mu_bar` and emission.
fn markov(
    transition: TransitionFile,
    initial: InitialFile,
    emission: Option<EmissionFile>,
    geometry: &Geometry,
    radius: f64,
    path: &Path,
) -> Result<MotionModel, ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    let cells = geometry.cell_areas().len();
    if matches!(geometry, Geometry::LoopTrack(_)) {
        return Err(err(
            "motion.mode",
            "\"markov\" needs rectangle cells (geometry.kind = \"rectangles\")".into(),
        ));
    }
    let transition = match transition {
        TransitionFile::Identity => identity(cells),
        TransitionFile::RingCongestion { epsilon } => {
            ring_congestion(geometry, epsilon).map_err(|p| err("motion.transition", p))?
        }
        TransitionFile::Matrix(rows) => rows,
    };
    check_transition(&transition, cells).map_err(|(f, p)| err(&f, p))?;
    let initial = match initial {
        InitialFile::Uniform => vec![1.0 / cells as f64; cells],
        InitialFile::Stationary => stationary_distribution(&transition).ok_or_else(|| {
            err(
                "motion.initial",
                "\"stationary\" needs a transition matrix with a unique stationary \
                 distribution; give \"uniform\" or weights instead"
                    .into(),
            )
        })?,
        InitialFile::Weights(w) => w,
    };
    let emission = match emission {
        None | Some(EmissionFile::MeanField) => Emission::MeanField,
        Some(EmissionFile::MeanFieldCorrected) => Emission::corrected(
            &rectangle_sizes(geometry).expect("markov has rectangle cells"),
            radius,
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
    Ok(MotionModel {
        motion: Motion::Markov,
        transition,
        initial,
        emission,
        calibration_file: None,
    })
}

/// `[motion]` of a walk scenario: speed, interval, sub-step and headings.
#[allow(clippy::too_many_arguments)]
fn walk(
    speed: f64,
    interval: f64,
    substep: f64,
    heading: HeadingFile,
    emission: EmissionFile,
    geometry: &Geometry,
    radius: f64,
    path: &Path,
) -> Result<Walk, ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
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
    if interval / substep > MAX_SUBSTEPS {
        return Err(err(
            "motion.substep",
            format!(
                "{substep} s makes {:.0} steps per interval of {interval} s, at most {MAX_SUBSTEPS} are allowed",
                interval / substep
            ),
        ));
    }
    if speed * substep > radius {
        return Err(err(
            "motion.substep",
            format!(
                "a robot moves {} m per sub-step, more than its radius {} m: contacts \
                 could be stepped over",
                speed * substep,
                radius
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
    Ok(Walk {
        speed,
        interval,
        substep,
        heading,
        emission,
    })
}

/// The robots' model of a walk: its calibration file's `P`, `mu_bar` and rates (or, for
/// `swarm calibrate` itself, a placeholder `P = I` that must not be used to localize).
fn walk_model(
    walk: Walk,
    calibration: String,
    areas: &[f64],
    source: &ScenarioSource,
    emission_override: Option<EmissionFile>,
    calibrated: bool,
    path: &Path,
) -> Result<MotionModel, ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    let cells = areas.len();
    let (transition, initial, emission) = if calibrated {
        let text = source.read_sibling(&calibration, "motion.calibration")?;
        let cal_path = source.sibling_path(&calibration);
        let cal: Calibration =
            toml::from_str(&text).map_err(|e| ConfigError::from_toml(&cal_path, &text, &e))?;
        check_transition(&cal.transition, cells)
            .map_err(|(f, p)| ConfigError::new(&cal_path, f, p))?;
        check_distribution(&cal.initial, cells)
            .map_err(|(f, p)| ConfigError::new(&cal_path, f.replace("motion.", ""), p))?;
        if cal.collision_rate.len() != cells
            || cal.collision_rate.iter().any(|r| !(0.0..=1.0).contains(r))
        {
            return Err(ConfigError::new(
                &cal_path,
                "collision_rate",
                format!("needs {cells} probabilities in [0, 1]"),
            ));
        }
        let emission = match emission_override.unwrap_or(walk.emission) {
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
    Ok(MotionModel {
        motion: Motion::Walk(walk),
        transition,
        initial,
        emission,
        calibration_file: Some(calibration),
    })
}

/// `estimator` (or `--estimator`), which must fit the run's length and motion.
fn estimator(
    text: Option<&str>,
    overrides: &Overrides,
    ticks: u32,
    motion: &Motion,
    path: &Path,
) -> Result<Estimator, ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    let estimator = match overrides.estimator {
        Some(e) => e,
        None => match text {
            Some(text) => text.parse().map_err(|p| err("estimator", p))?,
            None => Estimator::Forward,
        },
    };
    let estimator_field = if overrides.estimator.is_some() {
        "--estimator"
    } else {
        "estimator"
    };
    if estimator.lag() >= ticks {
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
    Ok(estimator)
}

/// `[control]` (or `--controller`, `--actuation-delay`, `--occupancy`): every robot's
/// target and how robots decide. `None` for a run without either.
fn control(
    file: Option<ControlFile>,
    overrides: &Overrides,
    model: &Model,
    estimator: Estimator,
    path: &Path,
) -> Result<Option<Control>, ConfigError> {
    let (robots, cells) = (model.robots, model.cells());
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    let file = match (file, overrides.controller) {
        (Some(file), _) => file,
        // Flags of acting robots in a run whose robots do not act would change nothing.
        (None, None) if overrides.actuation_delay.is_some() || overrides.occupancy.is_some() => {
            let flag = if overrides.actuation_delay.is_some() {
                "--actuation-delay"
            } else {
                "--occupancy"
            };
            return Err(err(
                flag,
                "only robots that act have one; add --controller home (or a [control] table \
                 to the scenario)"
                    .into(),
            ));
        }
        (None, None) => return Ok(None),
        // A controller from the command line alone aims robot i at cell i mod M.
        (None, Some(_)) => ControlFile {
            controller: None,
            targets: None,
            target_occupancy: None,
            spread_by: None,
            stay_when: None,
            actuation_delay: None,
            occupancy: None,
        },
    };
    let (controller, spread) = controller_and_task(&file, overrides, model, path)?;
    let targets_file = file
        .targets
        .unwrap_or_else(|| TargetsFile::Rule(format!("index mod {cells}")));
    let (targets, targets_rule) = targets(targets_file, robots, cells, path)?;
    let stay = stay_rule(file.stay_when, path)?;
    let (delay, delay_field) = match (overrides.actuation_delay, file.actuation_delay) {
        (Some(d), _) => (i64::from(d), "--actuation-delay"),
        (None, Some(d)) => (d, "control.actuation_delay"),
        (None, None) => (1, "control.actuation_delay"),
    };
    if !(0..=i64::from(MAX_ACTUATION_DELAY)).contains(&delay) {
        return Err(err(
            delay_field,
            format!("{delay} ticks; the delay must be from 0 to {MAX_ACTUATION_DELAY}"),
        ));
    }
    let occupancy = match (overrides.occupancy, file.occupancy.as_deref()) {
        (Some(o), _) => o,
        (None, Some(text)) => text.parse().map_err(|p| err("control.occupancy", p))?,
        (None, None) => Occupancy::default(),
    };
    if controller.robots_act() && estimator != Estimator::Forward {
        return Err(err(
            "estimator",
            format!(
                "{estimator}: robots that act (controller {controller}) decide on the forward \
                 filter's posterior of the current tick; use the forward estimator"
            ),
        ));
    }
    Ok(Some(Control {
        controller,
        targets,
        targets_rule,
        stay,
        actuation_delay: delay as u32,
        occupancy,
        controlled: None,
        spread,
    }))
}

/// `control.controller` (or `--controller`) and the task: a spread task where
/// `control.target_occupancy` is given (the controller then `spread` by default, never
/// `home`), the home task otherwise (never `spread`).
fn controller_and_task(
    file: &ControlFile,
    overrides: &Overrides,
    model: &Model,
    path: &Path,
) -> Result<(Controller, Option<SpreadTask>), ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    let belief = match file.spread_by.as_deref() {
        None => SpreadBelief::default(),
        Some(text) => text.parse().map_err(|p| err("control.spread_by", p))?,
    };
    let spread = match file.target_occupancy.clone() {
        None if file.spread_by.is_some() => {
            return Err(err(
                "control.spread_by",
                "only the spread task (control.target_occupancy) has one".into(),
            ));
        }
        None => None,
        Some(t) => {
            Some(spread_task(t, model, belief).map_err(|p| err("control.target_occupancy", p))?)
        }
    };
    let controller = match (overrides.controller, file.controller.as_deref()) {
        (Some(c), _) => c,
        (None, Some(text)) => text.parse().map_err(|p| err("control.controller", p))?,
        (None, None) if spread.is_some() => Controller::Spread,
        (None, None) => Controller::Home,
    };
    let controller_field = if overrides.controller.is_some() {
        "--controller"
    } else {
        "control.controller"
    };
    match (controller, &spread) {
        (Controller::Spread, None) => {
            return Err(err(
                "control.target_occupancy",
                "controller spread needs a target occupancy (\"area\" or one fraction per \
                 cell)"
                    .into(),
            ));
        }
        (Controller::Home, Some(_)) => {
            return Err(err(
                controller_field,
                "home sends each robot to its own target cell; a run with target_occupancy \
                 runs spread (or the references oracle and blind)"
                    .into(),
            ));
        }
        _ => {}
    }
    Ok((controller, spread))
}

/// `control.stay_when`: argmax (default), a posterior threshold or a hysteresis.
fn stay_rule(file: Option<StayFile>, path: &Path) -> Result<StayRule, ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    Ok(match file {
        None | Some(StayFile::Argmax) => StayRule::Argmax,
        Some(StayFile::PosteriorAtLeast(p)) if p > 0.0 && p <= 1.0 => StayRule::PosteriorAtLeast(p),
        Some(StayFile::PosteriorAtLeast(p)) => {
            return Err(err(
                "control.stay_when.posterior-at-least",
                format!("{p} is no probability in (0, 1]"),
            ));
        }
        Some(StayFile::Hysteresis(h)) => hysteresis(h).map_err(|(field, why)| err(field, why))?,
    })
}

/// `control.target_occupancy`: `"area"` or one fraction per cell (non-negative, summing to
/// 1), where the world's own stationary distribution is positive.
fn spread_task(
    file: TargetOccupancyFile,
    model: &Model,
    belief: SpreadBelief,
) -> Result<SpreadTask, String> {
    let cells = model.cells();
    let (target, rule) = match file {
        TargetOccupancyFile::Rule(rule) if rule == "area" => {
            let total: f64 = model.areas.iter().sum();
            (model.areas.iter().map(|a| a / total).collect(), rule)
        }
        TargetOccupancyFile::Rule(rule) => {
            return Err(format!(
                "{rule:?} is no target occupancy; write \"area\" or one fraction per cell"
            ));
        }
        TargetOccupancyFile::List(list) => {
            if list.len() != cells {
                return Err(format!(
                    "has {} entries, the geometry has {cells} cells",
                    list.len()
                ));
            }
            if let Some((j, v)) = list
                .iter()
                .enumerate()
                .find(|(_, v)| !(v.is_finite() && **v >= 0.0))
            {
                return Err(format!("entry {j} is {v}; fractions are at least 0"));
            }
            let sum: f64 = list.iter().sum();
            if (sum - 1.0).abs() > SUM_TOLERANCE {
                return Err(format!("sums to {sum}, not 1"));
            }
            (list, "list".to_string())
        }
    };
    let stationary = stationary_distribution(&model.transition)
        .ok_or("the world's P has no unique stationary distribution to steer from")?;
    if let Some(j) = (0..cells).find(|&j| target[j] > 0.0 && stationary[j] <= 1e-12) {
        return Err(format!(
            "cell {j} should hold {} of the robots, but P never keeps any there",
            target[j]
        ));
    }
    Ok(SpreadTask::new(target, rule, &stationary, belief))
}

/// `control.targets`: `"index mod M"` (robot i aims at cell i mod M) or one cell per robot;
/// the targets and the rule as the report names it.
fn targets(
    file: TargetsFile,
    robots: usize,
    cells: usize,
    path: &Path,
) -> Result<(Vec<u16>, String), ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    Ok(match file {
        TargetsFile::Rule(rule) => {
            let m = control::parse_index_mod(&rule).ok_or_else(|| {
                err(
                    "control.targets",
                    format!("{rule:?} is no target rule; write \"index mod M\" or a list of cells"),
                )
            })?;
            if m == 0 || m as usize > cells {
                return Err(err(
                    "control.targets",
                    format!("\"index mod {m}\": M must be from 1 to the {cells} cells"),
                ));
            }
            let targets = (0..robots).map(|i| (i % m as usize) as u16).collect();
            (targets, format!("index mod {m}"))
        }
        TargetsFile::List(list) => {
            if list.len() != robots {
                return Err(err(
                    "control.targets",
                    format!(
                        "{} targets for {robots} robots; give one cell per robot or \"index mod M\"",
                        list.len()
                    ),
                ));
            }
            let targets = list
                .iter()
                .enumerate()
                .map(|(i, &t)| {
                    u16::try_from(t)
                        .ok()
                        .filter(|t| usize::from(*t) < cells)
                        .ok_or_else(|| {
                            err(
                                &format!("control.targets[{i}]"),
                                format!("{t} is no cell (cells are 0..{})", cells - 1),
                            )
                        })
                })
                .collect::<Result<Vec<u16>, _>>()?;
            (targets, "list".to_string())
        }
    })
}

/// `[sensor]` (or `--miss`, `--false-alarm`, `--noise-unaware`): the noise the world applies
/// and whether the robots are told it.
fn sensor(
    file: Option<SensorFile>,
    overrides: &Overrides,
    path: &Path,
) -> Result<(SensorNoise, bool), ConfigError> {
    let err = |field: &str, problem: String| ConfigError::new(path, field, problem);
    let sensor_file = file.unwrap_or(SensorFile {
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
    Ok((sensor, robots_know))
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

/// `stay_when = { hysteresis = { enter, keep } }`: both probabilities in (0, 1], `keep` no
/// more than `enter`.
fn hysteresis(h: crate::file::HysteresisFile) -> Result<StayRule, (&'static str, String)> {
    let in_range = |p: f64| p > 0.0 && p <= 1.0;
    if !in_range(h.enter) {
        return Err((
            "control.stay_when.hysteresis.enter",
            format!("{} is no probability in (0, 1]", h.enter),
        ));
    }
    if !in_range(h.keep) {
        return Err((
            "control.stay_when.hysteresis.keep",
            format!("{} is no probability in (0, 1]", h.keep),
        ));
    }
    if h.keep > h.enter {
        return Err((
            "control.stay_when.hysteresis.keep",
            format!(
                "{} is above enter ({}): a staying robot would need more than a moving one",
                h.keep, h.enter
            ),
        ));
    }
    Ok(StayRule::Hysteresis {
        enter: h.enter,
        keep: h.keep,
    })
}
