//! The true world: where every robot really is, how it moves and when it collides.
//! Knows nothing of processes or IPC: it steps and returns bits.

pub mod collide;
pub mod contact;
pub mod markov;

pub use markov::{MarkovWorld, TickTruth};
