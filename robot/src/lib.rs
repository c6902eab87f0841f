//! A robot's own localization from its collision bits: the mean-field emission model and
//! the HMM forward filter. Knows nothing of processes or IPC.

pub mod count_aware;
pub mod filter;
pub mod fixed_lag;
pub mod localizer;
pub mod smoother;

pub use count_aware::{CountAwareFilter, CountModel};
pub use filter::{ForwardFilter, argmax_lowest, entropy};
pub use fixed_lag::FixedLag;
pub use localizer::{EmissionModel, Estimate, Localizer, SwarmFilters};
pub use smoother::{Smoother, smooth};
