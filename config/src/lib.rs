//! The scenario schema and its validation, and the model a robot knows. Knows nothing of
//! processes or IPC (the wire contract is `swarm-wire`).

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod calibration;
pub mod control;
/// Errors that name the file, the line, the field and the problem.
pub mod error;
pub mod estimator;
pub mod file;
pub mod model;
pub mod overlap;
pub mod scenario;
pub mod sensor;
pub mod trace_format;
mod validate;

pub use calibration::Calibration;
pub use control::{
    Action, Control, ControlledOccupancy, Controller, Occupancy, SpreadBelief, SpreadTask,
    StayRule, argmax_lowest, coin,
};
pub use error::ConfigError;
pub use estimator::Estimator;
pub use model::{Emission, Model, fixed_size_posterior};
pub use scenario::{
    EmissionFile, Geometry, Heading, LoopTrack, MAX_CELLS, Motion, Overrides, Scenario,
    ScenarioSource, Walk,
};
pub use sensor::SensorNoise;
pub use trace_format::{TRACE_COLUMNS, TraceFormat};
