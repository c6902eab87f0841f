//! A robot's own localization from its collision bits: the mean-field emission model and
//! the HMM forward filter. Knows nothing of processes or IPC.

pub mod filter;
pub mod localizer;
pub mod smoother;

pub use filter::{ForwardFilter, argmax_lowest, entropy};
pub use localizer::{EmissionModel, Estimate, Localizer, SwarmFilters};
pub use smoother::smooth;
