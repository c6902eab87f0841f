//! Key expressions of a run on the zenoh link between hosts. The data keys are the names
//! of the iceoryx2 services they bridge ([`crate::services`]); every key carries the run id.

use crate::services;

/// Run's host → robots' host: shard `k`'s bits of one tick.
pub fn bits(run: &str, shard: u32) -> String {
    services::shard_bits(run, shard)
}

/// Robots' host → run's host: shard `k`'s batch of estimates of one tick.
pub fn estimates(run: &str, shard: u32) -> String {
    services::shard_estimates(run, shard)
}

/// Every shard's bits.
pub fn all_bits(run: &str) -> String {
    format!("{}/shard/*/bits", services::run_root(run))
}

/// Every shard's estimates.
pub fn all_estimates(run: &str) -> String {
    format!("{}/shard/*/estimates", services::run_root(run))
}

/// Liveliness of the run's own host.
pub fn run_alive(run: &str) -> String {
    format!("{}/run", services::run_root(run))
}

/// Liveliness of robots' host `name`.
pub fn host(run: &str, name: &str) -> String {
    format!("{}/host/{name}", services::run_root(run))
}

/// Every robots' host's liveliness.
pub fn all_hosts(run: &str) -> String {
    format!("{}/host/*", services::run_root(run))
}

/// The run's spec, queried by `swarm host` to attach with the same settings.
pub fn plan(run: &str) -> String {
    format!("{}/plan", services::run_root(run))
}

/// The spec of whichever run answers.
pub const ANY_PLAN: &str = "swarm/*/plan";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_keys_are_the_names_of_the_services_they_bridge() {
        assert_eq!(bits("r1", 3), services::shard_bits("r1", 3));
        assert_eq!(estimates("r1", 3), services::shard_estimates("r1", 3));
        assert!(all_bits("r1").starts_with("swarm/r1/"));
        assert_eq!(plan("r1"), "swarm/r1/plan");
    }
}
