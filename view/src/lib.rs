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

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod board;
pub mod faults;
pub mod layout;
pub mod pace;
pub mod replay;
pub mod server;

pub use board::{Board, TickFrame};
pub use layout::Layout;

/// Most frames a browser is sent per second.
pub const FRAMES_PER_S: u32 = 10;

/// Frames a second for a swarm of `robots`: [`FRAMES_PER_S`] up to 200 robots, fewer for
/// larger swarms (`2000 / N`, at least 2), since drawing a frame costs the browser in
/// proportion to N and on a small machine the browser's CPU is the run's.
pub fn frames_per_s(robots: usize) -> u32 {
    (2000 / robots.max(1)).clamp(2, FRAMES_PER_S as usize) as u32
}

/// The time between two frames for a swarm of `robots`.
pub fn frame_interval(robots: usize) -> std::time::Duration {
    std::time::Duration::from_millis(u64::from(1000 / frames_per_s(robots)))
}
