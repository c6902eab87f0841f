//! What the processes of a run cost the machine: memory (PSS), open files, memory maps,
//! shared memory and CPU time, read from `/proc` and from `wait4`'s resource usage.

use std::path::Path;

use serde::{Deserialize, Serialize};

fn process(pid: i32) -> Option<procfs::process::Process> {
    procfs::process::Process::new(pid).ok()
}

/// Proportional set size of a process in KiB (`/proc/<pid>/smaps_rollup`): its private
/// memory plus its share of memory it shares with others, so PSS adds up across processes.
pub fn pss_kib(pid: i32) -> Option<u64> {
    let rollup = process(pid)?.smaps_rollup().ok()?;
    let whole = rollup.memory_map_rollup.iter().next()?;
    Some(whole.extension.map.get("Pss")? / 1024)
}

pub use swarm_transport::cpu_s;

/// Open file descriptors of a process.
pub fn open_fds(pid: i32) -> Option<usize> {
    process(pid)?.fd_count().ok()
}

/// Memory maps of a process (each counts against `vm.max_map_count`).
pub fn memory_maps(pid: i32) -> Option<usize> {
    Some(process(pid)?.maps().ok()?.len())
}

/// Bytes of memory used by files under `dir` whose names start with `prefix` (recursing
/// into matching directories).
pub fn shm_bytes(dir: &Path, prefix: &str) -> u64 {
    use std::os::unix::fs::MetadataExt;
    fn walk(dir: &Path, inside: bool, prefix: &str) -> u64 {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return 0;
        };
        let mut total = 0;
        for e in entries.flatten() {
            let matches = inside || e.file_name().to_string_lossy().starts_with(prefix);
            let Ok(meta) = e.metadata() else { continue };
            if meta.is_dir() && matches {
                total += walk(&e.path(), true, prefix);
            } else if matches {
                total += meta.blocks() * 512;
            }
        }
        total
    }
    walk(dir, false, prefix)
}

/// How many robots' memory a run reads, spread evenly over the swarm: robots are alike,
/// and reading thousands takes seconds of the launcher's CPU, longer than a short run of
/// 5,000 robots lasts.
pub const ROBOTS_READ: usize = 200;

/// Every `k`-th of `count` items so that at most `most` are picked, evenly spread.
pub fn evenly_spread(count: usize, most: usize) -> impl Iterator<Item = usize> {
    (0..count).step_by(count.div_ceil(most.max(1)).max(1))
}

/// Resource use of one group of processes (all robots, all shards, ...).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct GroupUsage {
    /// Processes whose memory was read: one that left before the launcher reached it
    /// counts in nothing. Of the robots only an evenly spread few are read (see
    /// [`ROBOTS_READ`]).
    pub processes: usize,
    /// Processes of the group alive when it was sampled.
    #[serde(default)]
    pub alive: usize,
    pub pss_kib_total: u64,
    pub pss_kib_max: u64,
    pub fds_max: usize,
    pub maps_max: usize,
    pub cpu_s_total: f64,
    /// CPU seconds the group had used when it was sampled: `cpu_s_total` minus this is
    /// what the ticks after the sample cost, without start-up.
    pub cpu_s_at_sample: f64,
}

impl GroupUsage {
    /// Adds process `pid`'s memory, files and maps, if it is still there.
    pub fn add_sample(&mut self, pid: i32) {
        let Some(pss) = pss_kib(pid) else {
            return;
        };
        self.processes += 1;
        self.pss_kib_total += pss;
        self.pss_kib_max = self.pss_kib_max.max(pss);
        self.fds_max = self.fds_max.max(open_fds(pid).unwrap_or(0));
        self.maps_max = self.maps_max.max(memory_maps(pid).unwrap_or(0));
    }

    /// Mean PSS of the processes read, if any was.
    pub fn pss_kib_mean(&self) -> Option<f64> {
        (self.processes > 0).then(|| self.pss_kib_total as f64 / self.processes as f64)
    }

    /// PSS of the whole group: the mean of those read times those alive.
    pub fn pss_kib_of_all(&self) -> u64 {
        self.pss_kib_mean().map_or(0, |mean| {
            (mean * self.alive.max(self.processes) as f64) as u64
        })
    }
}

/// `processes.json`: what the launcher measured about a run's processes.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ProcessReport {
    pub run: String,
    /// First spawn until every robot has said hello, in seconds.
    pub startup_s: f64,
    /// CPU seconds the launcher (since its first spawn), the spawner and every process of
    /// the run had used when every robot had said hello; not the spawner's short-lived
    /// middle processes.
    #[serde(default)]
    pub startup_cpu_s: f64,
    pub shards: u32,
    pub shard_size: u32,
    /// Tick at which memory, files and maps were sampled (connections are opened lazily,
    /// so the sample is taken once ticks are flowing).
    pub sample_tick: u32,
    pub shm_bytes: u64,
    pub world: GroupUsage,
    pub monitor: GroupUsage,
    pub shard: GroupUsage,
    pub robot: GroupUsage,
    /// The zenoh gateway, in a run with robots on another host.
    pub gateway: GroupUsage,
    /// Mean PSS of the robots read; `None` if the run was over before any was.
    pub robot_pss_kib_mean: Option<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_process_that_has_left_counts_in_no_sample() {
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let gone = child.id() as i32;
        child.wait().unwrap();
        let mut group = GroupUsage::default();
        group.add_sample(gone);
        assert_eq!(group.processes, 0);
        assert_eq!(group.pss_kib_mean(), None);
        group.add_sample(std::process::id() as i32);
        assert_eq!(group.processes, 1);
        assert!(group.pss_kib_total > 0);
        assert_eq!(group.pss_kib_mean(), Some(group.pss_kib_total as f64));
        // One read of ten alive: the group's total is ten times it.
        group.alive = 10;
        assert_eq!(group.pss_kib_of_all(), 10 * group.pss_kib_total);
    }

    #[test]
    fn robots_read_are_at_most_the_bound_and_spread_over_the_swarm() {
        let picked: Vec<usize> = evenly_spread(5000, ROBOTS_READ).collect();
        assert_eq!(picked.len(), 200);
        assert_eq!((picked[0], picked[1], picked[199]), (0, 25, 4975));
        assert_eq!(evenly_spread(45, ROBOTS_READ).count(), 45);
        assert_eq!(
            evenly_spread(201, 200).collect::<Vec<_>>(),
            (0..201).step_by(2).collect::<Vec<_>>()
        );
        assert_eq!(evenly_spread(0, 200).count(), 0);
    }
}
