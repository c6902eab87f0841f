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

/// What a file system held before a run started, to tell the run's shared memory by the
/// growth of the mount instead of a `stat` of each of the run's files: those are 25,000
/// at 5,000 robots, and stating them took the launcher 0.45 CPU s in the middle of the
/// ticks it was measuring (0.09 s at 1,000 robots).
#[derive(Debug, Clone)]
pub struct ShmBaseline {
    dir: std::path::PathBuf,
    prefix: String,
    /// Bytes in use on the mount, if `dir` is one and its root holds only files.
    used: Option<u64>,
    /// Names in `dir` that are not the run's.
    others: Vec<std::ffi::OsString>,
}

impl ShmBaseline {
    /// Reads `dir` before the run whose files start with `prefix` makes any.
    pub fn take(dir: &Path, prefix: &str) -> Self {
        let others = other_files(dir, prefix);
        Self {
            dir: dir.to_path_buf(),
            prefix: prefix.to_string(),
            used: others.as_ref().and_then(|_| mount_used(dir)),
            others: others.unwrap_or_default(),
        }
    }

    /// Bytes the run's files take now: the mount's growth since [`ShmBaseline::take`] if
    /// nothing but the run's files came or went in `dir` meanwhile (one `statvfs` and one
    /// listing), otherwise [`shm_bytes`]. A file of someone else's that grew in place
    /// without changing its name would count as the run's; iceoryx2's segments keep their
    /// size.
    pub fn run_bytes(&self) -> u64 {
        self.growth()
            .unwrap_or_else(|| shm_bytes(&self.dir, &self.prefix))
    }

    /// The mount's growth, if nothing but the run's files came or went.
    fn growth(&self) -> Option<u64> {
        let before = self.used?;
        let others = other_files(&self.dir, &self.prefix)?;
        let used = mount_used(&self.dir)?;
        (others == self.others).then(|| used.saturating_sub(before))
    }
}

/// Bytes in use on the file system whose root is `dir`; `None` if `dir` is not the root
/// of a mount (then the mount's use says nothing about `dir` alone) or the file system
/// does not count its blocks.
fn mount_used(dir: &Path) -> Option<u64> {
    use std::os::unix::fs::MetadataExt;
    let here = std::fs::metadata(dir).ok()?;
    let parent = std::fs::metadata(dir.join("..")).ok()?;
    if here.dev() == parent.dev() && here.ino() != parent.ino() {
        return None;
    }
    let fs = rustix::fs::statvfs(dir).ok()?;
    // A tmpfs mounted without a size reports no blocks at all, used or free.
    if fs.f_blocks == 0 {
        return None;
    }
    Some(
        fs.f_blocks
            .saturating_sub(fs.f_bfree)
            .saturating_mul(fs.f_frsize),
    )
}

/// Names in `dir` that do not start with `prefix`, sorted; `None` if `dir` cannot be read
/// or holds a directory that is not the run's (whose contents a listing does not see).
fn other_files(dir: &Path, prefix: &str) -> Option<Vec<std::ffi::OsString>> {
    let mut others = Vec::new();
    for e in std::fs::read_dir(dir).ok()? {
        let e = e.ok()?;
        let name = e.file_name();
        if name.as_encoded_bytes().starts_with(prefix.as_bytes()) {
            continue;
        }
        if e.file_type().ok()?.is_dir() {
            return None;
        }
        others.push(name);
    }
    others.sort();
    Some(others)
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
            if !inside
                && !e
                    .file_name()
                    .as_encoded_bytes()
                    .starts_with(prefix.as_bytes())
            {
                continue;
            }
            let Ok(meta) = e.metadata() else { continue };
            if meta.is_dir() {
                total += walk(&e.path(), true, prefix);
            } else {
                total += meta.blocks() * 512;
            }
        }
        total
    }
    walk(dir, false, prefix)
}

/// How many robots' memory a run reads, spread evenly over the swarm: robots are alike,
/// and each read walks the robot's page tables while the run ticks (200 of them took the
/// launcher 0.21 CPU s at 5,000 robots, 0.10 s at 1,000; reading thousands takes seconds).
pub const ROBOTS_READ: usize = 40;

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
    /// the run had used when every robot had said hello.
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
        assert_eq!(picked.len(), 40);
        assert_eq!((picked[0], picked[1], picked[39]), (0, 125, 4875));
        assert_eq!(evenly_spread(40, ROBOTS_READ).count(), 40);
        assert_eq!(evenly_spread(45, ROBOTS_READ).count(), 23);
        assert_eq!(
            evenly_spread(201, 200).collect::<Vec<_>>(),
            (0..201).step_by(2).collect::<Vec<_>>()
        );
        assert_eq!(evenly_spread(0, 200).count(), 0);
    }

    /// Writes `n` files of `size` bytes (every page written, so tmpfs holds them) named
    /// `prefix` and a number into `dir`.
    fn write_files(dir: &Path, prefix: &str, n: usize, size: usize) {
        for i in 0..n {
            std::fs::write(dir.join(format!("{prefix}{i}")), vec![1u8; size]).unwrap();
        }
    }

    /// Reads a run's three files in `dir` (a mount's root) by the mount's growth and by a
    /// walk, with someone else's file and the run's own directory coming meanwhile; returns
    /// whether the growth could be read at all.
    fn check_run_bytes(dir: &Path) -> bool {
        let prefix = format!("swarm_resources_test_{}_", std::process::id());
        // Other tests of this binary, and other programs of the machine, make and remove
        // files in /dev/shm too: then the growth says nothing (`None`, as it must) and the
        // test measures again, a little later, for up to a minute. A /dev/shm that is no
        // mount of its own, a tmpfs without a size, or one holding a directory of someone
        // else's (whose contents a listing does not see) has no growth to read at all:
        // then the reading must be the walk of the run's files.
        let give_up = std::time::Instant::now() + std::time::Duration::from_secs(60);
        let (before, by_growth, countable) = std::iter::repeat(())
            .enumerate()
            .map(|(attempt, ())| {
                if attempt > 0 {
                    std::thread::sleep(std::time::Duration::from_millis(5));
                }
                for i in 0..3 {
                    let _ = std::fs::remove_file(dir.join(format!("{prefix}{i}")));
                }
                let before = ShmBaseline::take(dir, &prefix);
                write_files(dir, &prefix, 3, 64 << 10);
                let by_growth = before.growth();
                let countable = before.used.is_some();
                (before, by_growth, countable)
            })
            .find(|(_, growth, countable)| {
                growth.is_some() || !countable || std::time::Instant::now() > give_up
            })
            .expect("an endless iterator");
        assert!(
            by_growth.is_some() || !countable,
            "no moment in a minute when no other file of /dev/shm came or went"
        );
        eprintln!(
            "/dev/shm read by {}",
            if countable {
                "its growth"
            } else {
                "a walk of the run's files"
            }
        );
        let walked = shm_bytes(dir, &prefix);
        let expected_growth = countable.then_some(walked);
        // Someone else's file that came meanwhile: the files are walked instead.
        let stranger = dir.join(format!("swarm_resources_stranger_{}", std::process::id()));
        std::fs::write(&stranger, vec![1u8; 8 << 10]).unwrap();
        let with_stranger = before.run_bytes();
        std::fs::remove_file(&stranger).unwrap();
        // The run's own directory (its iceoryx2 root) counts like its files.
        let root = dir.join(format!("{prefix}root"));
        std::fs::create_dir(&root).unwrap();
        write_files(&root, "node_", 1, 16 << 10);
        let with_root = before.run_bytes();
        std::fs::remove_dir_all(&root).unwrap();
        for i in 0..3 {
            std::fs::remove_file(dir.join(format!("{prefix}{i}"))).unwrap();
        }
        assert_eq!(walked, 3 * (64 << 10));
        assert_eq!(by_growth, expected_growth, "read by the growth of /dev/shm");
        assert_eq!(with_stranger, walked);
        assert_eq!(with_root, walked + (16 << 10));
        countable
    }

    #[test]
    fn a_runs_shared_memory_is_the_growth_of_dev_shm_when_nothing_else_came_or_went() {
        check_run_bytes(Path::new("/dev/shm"));
    }

    /// Set to a tmpfs of the test's own by [`on_a_tmpfs_of_its_own_a_runs_shared_memory_is_the_mounts_growth`].
    const OWN_TMPFS: &str = "SWARM_RESOURCES_TEST_TMPFS";

    /// Whatever the machine's /dev/shm holds, the growth is read: on a tmpfs mounted in a
    /// mount namespace of the test's own, in which this test binary runs itself again.
    #[test]
    fn on_a_tmpfs_of_its_own_a_runs_shared_memory_is_the_mounts_growth() {
        if let Some(dir) = std::env::var_os(OWN_TMPFS) {
            assert!(
                check_run_bytes(Path::new(&dir)),
                "{dir:?}: no growth to read"
            );
            return;
        }
        let mount_point = tempfile::tempdir().unwrap();
        let out = std::process::Command::new("unshare")
            .args(["--user", "--map-root-user", "--mount", "sh", "-c"])
            .arg(r#"mount -t tmpfs -o size=4m swarm-test "$0" && exec "$1" --exact "$2" --nocapture"#)
            .arg(mount_point.path())
            .arg(std::env::current_exe().unwrap())
            .arg("run::resources::tests::on_a_tmpfs_of_its_own_a_runs_shared_memory_is_the_mounts_growth")
            .env(OWN_TMPFS, mount_point.path())
            .output()
            .expect("unshare(1), from util-linux");
        let said = String::from_utf8_lossy(&out.stdout) + String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{said}");
        assert!(
            said.contains("1 passed") && said.contains("read by its growth"),
            "{said}"
        );
    }

    #[test]
    fn in_a_directory_that_is_no_mounts_root_the_runs_files_are_walked() {
        let dir = tempfile::tempdir().unwrap();
        let before = ShmBaseline::take(dir.path(), "run_");
        assert_eq!(before.growth(), None);
        write_files(dir.path(), "run_", 2, 4096);
        write_files(dir.path(), "other_", 1, 4096);
        assert_eq!(before.run_bytes(), shm_bytes(dir.path(), "run_"));
        assert_eq!(shm_bytes(dir.path(), "run_"), 2 * 4096);
    }
}
