//! Where a process's iceoryx2 files live: the run's namespace, which the world, the
//! monitor, the shards and the built-in robots share, or one robot's own.
//!
//! A robot program of the user's is untrusted (`docs/security.md`): it runs in a sandbox
//! whose `/dev/shm` is a directory of its own, [`robot_dir`], and nothing else of the run's
//! shared memory. Its four services live in that directory, in a namespace of their own
//! (file prefix `swarm_<run>_r<i>_`, root path `root/` inside it), which its shard creates
//! there before the robot starts. The shard, which sees the real `/dev/shm`, reaches them
//! through a route of the patched iceoryx2 POSIX layer (`vendor/README.md`): every segment
//! whose name starts with the robot's prefix is opened in the robot's directory instead of
//! in `/dev/shm`. The robot itself runs stock iceoryx2 (the Python binding too): in its
//! sandbox the directory *is* `/dev/shm`.

use std::path::PathBuf;

use iceoryx2::identifiers::UniqueNodeId;
use iceoryx2::node::NodeView;
use iceoryx2::prelude::*;

use crate::{Ipc, Result, err, run_prefix};

/// An iceoryx2 namespace: a file-name prefix and a root path (`config.global`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Namespace {
    /// Every shared-memory segment's name starts with it.
    pub prefix: String,
    /// The directory of node and service files, ending with `/`.
    pub root: String,
    /// Whether this is one robot's own namespace (a sandboxed robot program's) rather than
    /// the run's.
    pub isolated: bool,
}

impl Namespace {
    /// The run's namespace, shared by every trusted process of the run.
    pub fn of_run(run: &str) -> Self {
        Self {
            prefix: run_prefix(run),
            root: crate::run_root(run),
            isolated: false,
        }
    }

    /// Robot `robot`'s own namespace, as its shard (outside the robot's sandbox) reaches it.
    /// Call [`route_robot`] before using it.
    pub fn of_robot(run: &str, robot: u32) -> Self {
        Self {
            prefix: robot_prefix(run, robot),
            root: format!("{}/root/", robot_dir(run, robot).display()),
            isolated: true,
        }
    }

    /// Robot `robot`'s own namespace as the robot sees it from inside its sandbox, where
    /// [`robot_dir`] is `/dev/shm`: the same names, since iceoryx2 keeps a node's root path
    /// in the node's files, and the launcher, outside, releases a dead robot's node by it.
    /// [`route_robot`] makes the path resolve inside too.
    pub fn of_robot_inside(run: &str, robot: u32) -> Self {
        Self::of_robot(run, robot)
    }

    /// The namespace a robot program was given in its environment (`SWARM_IOX_PREFIX`,
    /// `SWARM_IOX_ROOT`), if it was given one; isolated when its prefix is not the run's.
    pub fn from_env(run: &str) -> Option<Self> {
        use swarm_wire::spec::env;
        let prefix = std::env::var(env::IOX_PREFIX).ok()?;
        let root = std::env::var(env::IOX_ROOT).ok()?;
        Some(Self {
            isolated: prefix != run_prefix(run),
            prefix,
            root,
        })
    }

    /// iceoryx2's configuration for this namespace: the run's settings
    /// ([`crate::run_config`]) with this prefix and root.
    pub fn config(&self, run: &str) -> Result<Config> {
        let mut config = crate::run_config(run)?;
        config.global.prefix =
            FileName::new(self.prefix.as_bytes()).map_err(|e| err("namespace prefix", e))?;
        config
            .global
            .set_root_path(&Path::new(self.root.as_bytes()).map_err(|e| err("namespace root", e))?);
        Ok(config)
    }

    /// A node named `name` in this namespace.
    pub fn node(&self, run: &str, name: &str) -> Result<Node<Ipc>> {
        let config = self.config(run)?;
        NodeBuilder::new()
            .name(&NodeName::new(name).map_err(|e| err("node name", e))?)
            .config(&config)
            .signal_handling_mode(SignalHandlingMode::Disabled)
            .create::<Ipc>()
            .map_err(|e| err(format!("creating node {name}"), e))
    }
}

/// File-name prefix of robot `robot`'s own namespace.
pub fn robot_prefix(run: &str, robot: u32) -> String {
    format!("{}r{robot}_", run_prefix(run))
}

/// The directory that is robot `robot`'s `/dev/shm` in its sandbox. It carries the run's
/// prefix, so the run's clean-up removes it with the rest.
pub fn robot_dir(run: &str, robot: u32) -> PathBuf {
    PathBuf::from(format!("/dev/shm/{}r{robot}", run_prefix(run)))
}

/// Makes robot `robot`'s directory (and its root path) and routes its namespace's shared
/// memory there, in this process. Idempotent.
pub fn route_robot(run: &str, robot: u32) -> Result<()> {
    let dir = robot_dir(run, robot);
    std::fs::create_dir_all(dir.join("root"))
        .map_err(|e| err(format!("making {}", dir.display()), e))?;
    // Inside the sandbox the directory is `/dev/shm` itself: a link to itself under its
    // own name makes its path outside (`/dev/shm/swarm_<run>_r<i>/root/`) the same there.
    let name = dir.file_name().expect("a directory name");
    match std::os::unix::fs::symlink(".", dir.join(name)) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
        Err(e) => return Err(err(format!("linking {}", dir.display()), e)),
    }
    iceoryx2_pal_posix::posix::shm_route(
        robot_prefix(run, robot).as_bytes(),
        dir.as_os_str().as_encoded_bytes(),
    );
    Ok(())
}

/// Whether a node of namespace `ns` other than `own` is alive, by iceoryx2's own liveness
/// token (a file lock, which works across PID namespaces, where `/proc` does not). What a
/// sandboxed robot asks to learn whether its shard is still there.
pub fn other_node_alive(ns: &Namespace, run: &str, own: &UniqueNodeId) -> bool {
    let Ok(config) = ns.config(run) else {
        return false;
    };
    let mut alive = false;
    let _ = Node::<Ipc>::list(&config, |state| {
        if let NodeState::Alive(view) = state
            && view.id() != own
        {
            alive = true;
            return CallbackProgression::Stop;
        }
        CallbackProgression::Continue
    });
    alive
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_robots_prefix_never_starts_another_robots() {
        let (a, b) = (robot_prefix("x", 1), robot_prefix("x", 12));
        assert!(!b.starts_with(&a) && !a.starts_with(&b));
        assert!(a.starts_with(&run_prefix("x")));
        // Its directory is found by the run's clean-up, which looks for the run's prefix.
        let dir = robot_dir("x", 1);
        assert!(
            dir.file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with(&run_prefix("x"))
        );
    }

    #[test]
    fn segments_of_a_routed_namespace_are_made_in_the_robots_directory_only() {
        crate::quiet_iceoryx_log();
        let run = format!("t{}route", std::process::id());
        route_robot(&run, 3).unwrap();
        let ns = Namespace::of_robot(&run, 3);
        let node = ns.node(&run, "shard-side").unwrap();
        let service = node
            .service_builder(&ServiceName::new("swarm/x/robot/3/estimate").unwrap())
            .publish_subscribe::<u64>()
            .create()
            .unwrap();
        let publisher = service.publisher_builder().create().unwrap();
        let in_dir = std::fs::read_dir(robot_dir(&run, 3))
            .unwrap()
            .flatten()
            .filter(|e| e.file_name().to_string_lossy().starts_with(&ns.prefix))
            .count();
        let outside = std::fs::read_dir("/dev/shm")
            .unwrap()
            .flatten()
            .filter(|e| e.file_name().to_string_lossy().starts_with(&ns.prefix))
            .count();
        assert!(in_dir >= 2, "{in_dir} segments in the robot's directory");
        assert_eq!(outside, 0, "segments of the robot's namespace in /dev/shm");
        drop((publisher, service, node));
        let _ = std::fs::remove_dir_all(robot_dir(&run, 3));
        let _ = crate::cleanup::remove_run(&run);
    }
}
