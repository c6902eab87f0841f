//! Service names of a run. Every one starts with `swarm/<run>/`, so runs never see each
//! other. The zenoh keys between hosts are built from the same names.

/// The part every name of run `run` starts with.
pub fn run_root(run: &str) -> String {
    format!("swarm/{run}")
}

/// World → shard `k`: the bits of its robots for one tick.
pub fn shard_bits(run: &str, shard: u32) -> String {
    format!("swarm/{run}/shard/{shard}/bits")
}

/// Event that wakes shard `k`: raised by the world and by the shard's robots.
pub fn shard_wake(run: &str, shard: u32) -> String {
    format!("swarm/{run}/shard/{shard}/wake")
}

/// Shard `k` → monitor: one batch of estimates per tick.
pub fn shard_estimates(run: &str, shard: u32) -> String {
    format!("swarm/{run}/shard/{shard}/estimates")
}

/// Shard → robot `i`: slices of [`crate::Observation`], one per batch of ticks.
pub fn collision(run: &str, robot: u32) -> String {
    format!("swarm/{run}/robot/{robot}/collision")
}

/// Event the shard raises when robot `i` has new observations.
pub fn robot_wake(run: &str, robot: u32) -> String {
    format!("swarm/{run}/robot/{robot}/wake")
}

/// Robot `i` → its shard: slices of [`crate::EstimateMsg`], one per batch of ticks.
pub fn estimate(run: &str, robot: u32) -> String {
    format!("swarm/{run}/robot/{robot}/estimate")
}

/// A blackboard with one entry, robot `i`'s newest estimate: what `swarm bench`'s floors
/// answer on. A run's robots answer in lockstep in their bell's answer slot instead.
pub fn estimate_board(run: &str, robot: u32) -> String {
    format!("swarm/{run}/robot/{robot}/board")
}

/// Event shards and the world raise when the monitor has new input.
pub fn monitor_wake(run: &str) -> String {
    format!("swarm/{run}/monitor/wake")
}

/// World → monitor: the truth of each tick.
pub fn truth(run: &str) -> String {
    format!("swarm/{run}/truth")
}

/// Monitor → world: [`crate::Progress`].
pub fn progress(run: &str) -> String {
    format!("swarm/{run}/progress")
}

/// Event the monitor raises when progress moved.
pub fn world_wake(run: &str) -> String {
    format!("swarm/{run}/world/wake")
}

/// World → monitor (walk worlds): every robot's position at every
/// [`crate::spec::RunSpec::positions_every`]-th tick, for the view. No robot opens it.
pub fn positions(run: &str) -> String {
    format!("swarm/{run}/positions")
}

/// Monitor → observers: [`crate::LiveFrame`], at most ten a second while the run goes.
pub fn live(run: &str) -> String {
    format!("swarm/{run}/live")
}
