//! Removing what runs leave behind in shared memory.
//!
//! A run's segments and files all carry its prefix (`swarm_<run>_`) or live in its root
//! directory (`swarm_<run>_root/`). Once no node of the run is alive, everything of it is
//! removed by name. iceoryx2's own release of a dead node's resources is kept for a run that
//! goes on ([`remove_dead_nodes`], a restarted robot's ports): it lists every service of the
//! run for each dead node, so for a run whose whole swarm was killed it is quadratic in N
//! (1,003 dead nodes took 3 min 41 s and a million `openat` under `strace`), where removing
//! by name is one walk of the run's files.

use std::path::{Path, PathBuf};

use iceoryx2::prelude::*;

use crate::{Result, run_config, run_prefix};

/// Where a run keeps its files: shared memory and its iceoryx2 root directory
/// (`swarm_<run>_root/`, see [`crate::run_root`]) both live in `/dev/shm`.
pub fn storage_dirs() -> Vec<PathBuf> {
    vec![PathBuf::from("/dev/shm")]
}

/// Counts of nodes of a run as iceoryx2 sees them.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct NodeCount {
    /// Nodes whose process is alive.
    pub alive: usize,
    /// Nodes whose process is gone (their resources were released).
    pub dead: usize,
    /// Nodes whose state could not be read.
    pub inaccessible: usize,
}

/// Releases the resources of every dead node of `run` and reports how many nodes are left.
pub fn remove_dead_nodes(run: &str) -> Result<NodeCount> {
    nodes(run, true)
}

/// Releases the resources of every dead node in robot `robot`'s own namespace (a sandboxed
/// robot program's, [`crate::namespace`]), so that a new process of the robot can take
/// its ports.
pub fn remove_dead_nodes_of_robot(run: &str, robot: u32) -> Result<NodeCount> {
    crate::namespace::route_robot(run, robot)?;
    let config = crate::Namespace::of_robot(run, robot).config(run)?;
    count_in(&config, run, true)
}

/// Counts the nodes of `run` and changes nothing (`swarm clean --dry-run`).
pub fn count_nodes(run: &str) -> Result<NodeCount> {
    nodes(run, false)
}

fn nodes(run: &str, release_dead: bool) -> Result<NodeCount> {
    count_in(&run_config(run)?, run, release_dead)
}

fn count_in(config: &Config, run: &str, release_dead: bool) -> Result<NodeCount> {
    let mut count = NodeCount::default();
    Node::<crate::Ipc>::list(config, |state| {
        match state {
            NodeState::Alive(_) => count.alive += 1,
            NodeState::Dead(dead) => {
                count.dead += 1;
                if release_dead && let Err(e) = dead.try_remove_stale_resources() {
                    tracing::debug!("releasing a dead node of run {run}: {e:?}");
                }
            }
            NodeState::Inaccessible(_) | NodeState::Undefined(_) => count.inaccessible += 1,
        }
        CallbackProgression::Continue
    })
    .map_err(|e| format!("listing nodes of run {run}: {e:?}"))?;
    Ok(count)
}

/// Every file of `run` still present under the storage directories.
pub fn run_files(run: &str) -> Vec<PathBuf> {
    let prefix = run_prefix(run);
    let mut found = Vec::new();
    for dir in storage_dirs() {
        collect_with_prefix(&dir, &prefix, &mut found);
    }
    found
}

fn collect_with_prefix(dir: &Path, prefix: &str, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if name.to_string_lossy().starts_with(prefix) {
            found.push(path);
        } else if entry.file_type().is_ok_and(|t| t.is_dir()) {
            collect_with_prefix(&path, prefix, found);
        }
    }
}

/// Removes everything `run` left, once none of its nodes is alive. Returns how many files
/// were removed; refuses (and removes nothing) while a node of the run is alive.
pub fn remove_run(run: &str) -> Result<usize> {
    let nodes = count_nodes(run)?;
    if nodes.alive > 0 {
        return Err(format!("run {run} still has {} live nodes", nodes.alive).into());
    }
    let mut removed = 0;
    for path in run_files(run) {
        let before = files_under(&path);
        let _ = if path.is_dir() {
            std::fs::remove_dir_all(&path)
        } else {
            std::fs::remove_file(&path)
        };
        removed += before - files_under(&path).min(before);
    }
    Ok(removed)
}

/// How many files (anything but a directory) `run` has left, counted inside its
/// directories.
pub fn file_count(run: &str) -> usize {
    run_files(run).iter().map(|p| files_under(p)).sum()
}

/// How many files (anything but a directory) `path` is or holds; 0 if it is gone.
pub fn files_under(path: &Path) -> usize {
    match std::fs::symlink_metadata(path) {
        Ok(meta) if meta.is_dir() => std::fs::read_dir(path)
            .map(|entries| entries.flatten().map(|e| files_under(&e.path())).sum())
            .unwrap_or(0),
        Ok(_) => 1,
        Err(_) => 0,
    }
}

/// The last time any file of `run` (or its root directory's list of files) changed.
pub fn last_change(run: &str) -> Option<std::time::SystemTime> {
    run_files(run)
        .iter()
        .filter_map(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok())
        .max()
}

/// Run ids that have files under the storage directories (any prefix `swarm_<run>_`).
pub fn runs_with_files() -> Vec<String> {
    let mut runs = std::collections::BTreeSet::new();
    for dir in storage_dirs() {
        let mut found = Vec::new();
        collect_with_prefix(&dir, "swarm_", &mut found);
        for path in found {
            if let Some(run) = path
                .file_name()
                .and_then(|n| n.to_str())
                .and_then(|n| n.strip_prefix("swarm_"))
                .and_then(|rest| rest.split('_').next())
                .filter(|run| !run.is_empty())
            {
                runs.insert(run.to_string());
            }
        }
    }
    runs.into_iter().collect()
}
