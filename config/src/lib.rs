//! The shared contract of a swarm run: the scenario schema and its validation, the model a
//! robot knows, and the wire messages every process compiles against.

pub mod calibration;
pub mod error;
pub mod estimator;
pub mod model;
pub mod overlap;
pub mod scenario;
pub mod sensor;
pub mod wire;

pub use calibration::Calibration;
pub use error::ConfigError;
pub use estimator::Estimator;
pub use model::{Emission, Model};
pub use scenario::{
    EmissionFile, Geometry, Heading, LoopTrack, Motion, Overrides, Scenario, ScenarioSource, Walk,
};
pub use sensor::SensorNoise;
