//! The subcommands besides `swarm run`: each a module with a `run(args) ->
//! crate::error::Result`.

pub mod bench;
pub mod calibrate;
pub mod collide;
pub mod compare;
pub mod compare_control;
pub mod host;
pub mod view;

/// `swarm compare`: robots that act are compared by controller (they act on the forward
/// filter), the others by estimator.
pub fn compare(args: crate::cli::CompareArgs) -> crate::error::Result<()> {
    let acting = swarm_config::Scenario::load(
        &args.scenario,
        swarm_config::Overrides {
            robots: args.robots,
            ticks: args.ticks,
            ..swarm_config::Overrides::default()
        },
    )
    .is_ok_and(|s| s.model.robots_act());
    if acting {
        compare_control::run(&args)
    } else {
        compare::run(args)
    }
}
