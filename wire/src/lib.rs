//! The contract of a swarm run: everything that crosses a process or host boundary.
//!
//! * [`messages`]: the `#[repr(C)]` payloads of every iceoryx2 service, each with a stable
//!   iceoryx2 type name that carries the protocol version (`swarm::v4::Observation`), so a
//!   process built against another version of this contract is refused when it opens a
//!   service instead of misreading its bytes;
//! * [`services`]: the service names (every one starts with `swarm/<run>/`);
//! * [`settings`]: the sizes every side of a run must agree on ([`Limits`]) and the settings
//!   of each service derived from them (buffers, ports, event ids);
//! * [`keys`]: the zenoh key expressions between hosts, built from the same names;
//! * [`bytes`]: the little-endian byte form of the messages that cross hosts;
//! * [`spec`]: the run spec, the one typed description of a run that every process reads;
//! * [`control`]: the lines a process and its launcher exchange on stdin/stdout;
//! * [`deadline`]: how long each role may take to answer before the others stop waiting;
//! * [`checks`]: what a shard checks in every estimate before it is believed.
//!
//! A robot written outside this repository implements exactly this contract.
#![warn(missing_docs)]

pub mod bytes;
pub mod checks;
pub mod control;
pub mod deadline;
pub mod keys;
pub mod messages;
pub mod services;
pub mod settings;
pub mod spec;

pub use messages::*;
pub use settings::Limits;
pub use spec::RunSpec;

/// Version of the protocol between the processes of a run. It is part of every message's
/// type name and of the run spec; it changes whenever a layout, a service or a rule of the
/// protocol changes.
pub const PROTOCOL_VERSION: u32 = 4;
