//! The command lines of a run's processes: what the launcher execs, and what a forked robot
//! shows in `ps` (the spawner writes it over its own, see `crate::process::spawner`).

use std::path::Path;

use swarm_wire::spec::Start;

use super::lifecycle::Role;

/// The argument that makes room in the spawner's command line for a robot's (see the
/// spawner's `Title`): longer than what a robot's adds (`--robot 4294967295 --join`, and
/// `robot` is shorter than `spawner`).
pub const TITLE_ROOM: &str = "................................";

/// The command line of a child: its role, the spec, and its index if it has one; a restarted robot
/// (`start`) joins at the first tick it is sent.
pub fn child_args(role: Role, spec: &Path, start: Start) -> Vec<String> {
    let spec = spec.display().to_string();
    let mut args: Vec<String> = match role {
        Role::World => vec!["world".into(), "--spec".into(), spec],
        Role::Monitor => vec!["monitor".into(), "--spec".into(), spec],
        Role::Gateway => vec!["gateway".into(), "--spec".into(), spec],
        Role::Shard(k) => vec![
            "shard".into(),
            "--spec".into(),
            spec,
            "--shard".into(),
            k.to_string(),
        ],
        Role::Robot(i) => vec![
            "robot".into(),
            "--spec".into(),
            spec,
            "--robot".into(),
            i.to_string(),
        ],
    };
    if start == Start::Rejoin {
        args.push("--join".into());
    }
    args
}
