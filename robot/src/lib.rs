//! A robot's own localization from its collision bits: the mean-field emission model and
//! the HMM forward filter, behind the [`Estimator`] trait every robot implements. The
//! filters know nothing of processes or IPC; [`process`] (feature `process`) runs a robot
//! process around any estimator.
#![warn(missing_docs)]

pub mod control;
pub mod count_aware;
pub mod emission;
pub mod estimator;
pub mod filter;
pub mod fixed_lag;
#[cfg(feature = "process")]
pub mod idle_memory;
pub mod localizer;
pub mod mean_field;
#[cfg(feature = "process")]
pub mod process;
pub mod smoother;

pub use control::{HomeController, PendingActions, RobotController, SpreadController};
pub use count_aware::{CountAwareFilter, CountModel};
pub use emission::EmissionModel;
pub use estimator::Estimator;
pub use filter::{ForwardFilter, argmax_lowest, entropy};
pub use fixed_lag::FixedLag;
pub use localizer::{Estimate, Localizer, SwarmFilters};
pub use smoother::{Smoother, smooth};
pub use swarm_config::Action;

/// Models the unit tests of several modules share.
#[cfg(test)]
pub(crate) mod test_models {
    use swarm_config::Model;

    /// Two cells, `P = [[0.9, 0.2], [0.1, 0.8]]`, `mu_bar = (0.5, 0.5)`, areas 1 and 2 m²,
    /// N = 10, r = 0.05 m, so `A = pi (0.1)^2` and `N A = 0.1 pi`: the hand-computed cases.
    pub fn two_cell() -> Model {
        Model::new(
            vec![vec![0.9, 0.2], vec![0.1, 0.8]],
            vec![0.5, 0.5],
            vec![1.0, 2.0],
            10,
            0.05,
            false,
        )
    }

    /// Three cells on a ring with every kind of move, 20 robots.
    pub fn three_cell_ring() -> Model {
        Model::new(
            vec![
                vec![0.7, 0.1, 0.2],
                vec![0.2, 0.8, 0.3],
                vec![0.1, 0.1, 0.5],
            ],
            vec![0.3, 0.3, 0.4],
            vec![0.5, 1.0, 2.0],
            20,
            0.04,
            true,
        )
    }
}
