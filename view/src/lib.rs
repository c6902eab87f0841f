//! What a researcher sees of a run in a browser: the cells drawn to scale, the true and the
//! estimated occupancy side by side, every robot coloured by whether its estimate is right,
//! the accuracy and entropy curves up to the current tick, and one robot's posterior on a
//! click. Live during a run (`swarm run --live`), and the same page over a finished run's
//! files (`swarm view`).
//!
//! The producer (the monitor, or a replay) hands every finished tick to a [`Board`]; the
//! server reads the board at most [`FRAMES_PER_S`] times a second per browser and never
//! makes the producer wait: a slow browser gets fewer frames, nothing queues. Knows nothing
//! of IPC.
#![warn(missing_docs)]

pub mod board;
pub mod layout;
pub mod replay;
pub mod server;

pub use board::{Board, TickFrame};
pub use layout::Layout;

/// Most frames a browser is sent per second.
pub const FRAMES_PER_S: u32 = 10;
