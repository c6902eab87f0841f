//! The shared contract of a swarm run: the scenario schema and its validation, the model a
//! robot knows, and the wire messages every process compiles against.

pub mod error;
pub mod model;
pub mod scenario;
pub mod wire;

pub use error::ConfigError;
pub use model::Model;
pub use scenario::{Geometry, Overrides, Scenario, ScenarioSource};
