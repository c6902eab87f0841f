//! What this machine allows a run: open files, processes, memory maps and memory, checked
//! before anything is spawned so that a run that cannot fit is refused with exit code 2 and
//! the limit to raise, instead of failing half-way.

/// Open files a shard process holds per robot it serves (iceoryx2 keeps each service's
/// static, port-tag and dynamic files open, plus a connection or socket per port).
pub const FDS_PER_ROBOT_IN_SHARD: u64 = 16;

/// Open files a shard holds per sandboxed robot program: its services live in a namespace
/// of the robot's own, which the shard joins with a node of its own there, and the
/// robot's own wake-up listener (12,530 at 500 robots, measured 2026-12-24).
pub const FDS_PER_SANDBOXED_ROBOT_IN_SHARD: u64 = 26;

/// What a shard's robots are, as far as its open files go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShardRobots {
    /// Built-in robots or unsandboxed robot programs: in the run's namespace.
    InRunNamespace,
    /// Sandboxed robot programs (some or all): each in a namespace of its own.
    Sandboxed,
}

impl ShardRobots {
    /// Those of a run with robot programs `programs`, sandboxed unless `no_sandbox`.
    pub fn of_run(programs: bool, no_sandbox: bool) -> Self {
        if programs && !no_sandbox {
            Self::Sandboxed
        } else {
            Self::InRunNamespace
        }
    }

    /// Open files a shard holds per robot.
    pub fn fds_per_robot(self) -> u64 {
        match self {
            Self::InRunNamespace => FDS_PER_ROBOT_IN_SHARD,
            Self::Sandboxed => FDS_PER_SANDBOXED_ROBOT_IN_SHARD,
        }
    }
}

/// Memory maps a shard holds per robot (each shared segment and connection is a map).
pub const MAPS_PER_ROBOT_IN_SHARD: u64 = 10;

/// Memory a robot costs the machine, counted with room to spare: its PSS, which includes
/// its share of the shared-memory segments of its ports (the bench measured 340–363 KiB in
/// lockstep and 435–562 KiB with a window of 4 to 256, at N = 1,000 to 5,000:
/// docs/bench/runs/2026-12-18-1931, 2026-12-22-1007), its shard's share for it (a shard of
/// 500 robots is a few MiB), and what the kernel holds for a process outside its PSS (page
/// tables, kernel stack, task: about 100 KiB).
pub const BYTES_PER_ROBOT: u64 = 1 << 20;

/// Memory the world, the monitor, the launcher and the spawner take besides the robots.
pub const BYTES_OF_A_RUN: u64 = 256 << 20;

/// Shared memory a robot's services take in `/dev/shm` at least, whatever the window:
/// 4.3 KiB were measured per robot of a lockstep run of 1,000 and of 10,000 robots and
/// 7.5 of one of 45 (2026-12-25, since a built-in robot in lockstep makes no iceoryx2
/// node), so a run refused for this could not have started.
pub const SHM_BYTES_PER_ROBOT: u64 = 4 << 10;

/// Shared memory each tick of the window adds per robot at least, up to
/// [`SHM_WINDOW_TICKS_COUNTED`] (its buffers and the samples in them): measured 76 KiB per
/// robot at W = 64, 145 KiB at 256 and 180 KiB at 1,024.
pub const SHM_BYTES_PER_ROBOT_AND_WINDOW_TICK: u64 = 256;

/// Window ticks counted in [`SHM_BYTES_PER_ROBOT_AND_WINDOW_TICK`]: beyond, a sample holds
/// up to 64 ticks and the buffers grow slowly.
pub const SHM_WINDOW_TICKS_COUNTED: u64 = 256;

/// Where iceoryx2 keeps a run's files and segments.
const SHM_DIR: &str = "/dev/shm";

/// Largest default shard: beyond this a shard's per-wake scan of its robots gets long.
pub const MAX_DEFAULT_SHARD: u32 = 500;

use rustix::process::{Resource, Rlimit, getrlimit, setrlimit};

/// Open files a shard keeps for itself besides its robots'.
const FDS_OF_A_SHARD: u64 = 256;

/// The open-file limit a process of this run will have (the launcher raises the soft limit
/// to the hard one before spawning).
pub fn open_file_limit() -> u64 {
    getrlimit(Resource::Nofile).maximum.unwrap_or(u64::MAX)
}

/// Raises the soft open-file limit to the hard one (the launcher's children inherit it).
pub fn raise_open_file_limit() {
    let limit = getrlimit(Resource::Nofile);
    if limit.current < limit.maximum {
        let _ = setrlimit(
            Resource::Nofile,
            Rlimit {
                current: limit.maximum,
                maximum: limit.maximum,
            },
        );
    }
}

/// The most robots (of `kind`) one shard can serve within the open-file limit.
pub fn robots_per_shard_that_fit(open_files: u64, kind: ShardRobots) -> u32 {
    (open_files.saturating_sub(FDS_OF_A_SHARD) / kind.fds_per_robot()).max(1) as u32
}

/// The default shard size: as many robots as fit, at most [`MAX_DEFAULT_SHARD`].
pub fn default_shard_size(open_files: u64, kind: ShardRobots) -> u32 {
    robots_per_shard_that_fit(open_files, kind).min(MAX_DEFAULT_SHARD)
}

/// The default shard size for `robots` robots when a shard may serve at most `most`: as few
/// shards as that allows, as even as they can be, `⌈robots / ⌈robots / most⌉⌉` (1,001 robots
/// in shards of at most 500 are three shards of 334, 334 and 333, not 500, 500 and 1).
pub fn even_shard_size(robots: u32, most: u32) -> u32 {
    let most = most.max(1);
    robots.div_ceil(robots.div_ceil(most).max(1)).max(1)
}

/// The shard size a run of `robots` robots gets without `--shard-size`: the default split
/// evenly ([`even_shard_size`] of [`default_shard_size`]).
pub fn default_shard_size_for(robots: u32, open_files: u64, kind: ShardRobots) -> u32 {
    even_shard_size(robots, default_shard_size(open_files, kind))
}

/// Checks that `robots` robots in shards of `shard_size` fit this machine's limits; the
/// error names the limit and how to raise it. The processes counted are the robots, their
/// shards and two more (world and monitor, or a robots' host's gateway and spawner).
pub fn check_machine_limits(robots: u32, shard_size: u32) -> Result<(), String> {
    let processes = u64::from(robots) + u64::from(robots.div_ceil(shard_size.max(1))) + 2;
    let running = procfs::process::all_processes().map_or(0, |all| all.count() as u64);
    if let Ok(pid_max) = procfs::sys::kernel::pid_max().map(|p| p as u64)
        && running + processes > pid_max
    {
        return Err(format!(
            "--robots {robots}: the run needs {processes} processes and {running} are running, \
             more than kernel.pid_max = {pid_max} (raise it: sysctl -w kernel.pid_max=4194304)"
        ));
    }
    // RLIMIT_NPROC counts the tasks (threads included) of this user, and the kernel does not
    // enforce it for root.
    let uid = rustix::process::getuid();
    if let Some(nproc) = getrlimit(Resource::Nproc).current
        && !uid.is_root()
    {
        let mine = tasks_of_user(uid.as_raw());
        if mine + processes > nproc {
            return Err(format!(
                "--robots {robots}: the run needs {processes} processes and this user already runs \
                 {mine} tasks, more than the process limit RLIMIT_NPROC = {nproc} allows (raise \
                 it with `ulimit -u`)"
            ));
        }
    }
    if let Ok(max_maps) = procfs::sys::vm::max_map_count() {
        let needed = u64::from(shard_size) * MAPS_PER_ROBOT_IN_SHARD + 512;
        if needed > max_maps {
            return Err(format!(
                "--shard-size {shard_size}: a shard maps about {needed} memory regions, more than \
                 vm.max_map_count = {max_maps} (use a smaller --shard-size or raise it: \
                 sysctl -w vm.max_map_count={})",
                needed * 2
            ));
        }
    }
    match available_memory() {
        Some(bytes) => check_memory(robots, bytes),
        None => Ok(()),
    }
}

/// Whether `robots` robot processes fit in `available` bytes of memory
/// ([`BYTES_PER_ROBOT`] each, and [`BYTES_OF_A_RUN`]).
pub fn check_memory(robots: u32, available: u64) -> Result<(), String> {
    let needed = u64::from(robots) * BYTES_PER_ROBOT + BYTES_OF_A_RUN;
    if needed > available {
        return Err(format!(
            "--robots {robots}: the run needs about {} MiB of memory ({} MiB per robot \
             process), {} MiB are available",
            needed >> 20,
            BYTES_PER_ROBOT >> 20,
            available >> 20
        ));
    }
    Ok(())
}

/// The least `/dev/shm` a run of `robots` robot processes on this host at window `window`
/// takes: `robots × (4 KiB + 256 B × min(window, 256))`.
pub fn shm_bytes_at_least(robots: u32, window: u32) -> u64 {
    let window = u64::from(window).min(SHM_WINDOW_TICKS_COUNTED);
    u64::from(robots) * (SHM_BYTES_PER_ROBOT + SHM_BYTES_PER_ROBOT_AND_WINDOW_TICK * window)
}

/// Free and total bytes of the file system at `/dev/shm`.
pub fn shm_space() -> Option<(u64, u64)> {
    let fs = rustix::fs::statvfs(SHM_DIR).ok()?;
    Some((
        fs.f_bavail.saturating_mul(fs.f_frsize),
        fs.f_blocks.saturating_mul(fs.f_frsize),
    ))
}

/// How to get a larger `/dev/shm`.
const SHM_LARGER: &str = "`mount -o remount,size=2G /dev/shm`, or `docker run --shm-size=2g`";

/// Checks that `/dev/shm` has room for `robots` robot processes at window `window` (a
/// container's is often 64 MiB); the error, which starts with `what` (the flag that asks
/// for the robots), says how much there is and how to get more.
pub fn check_shm(what: &str, robots: u32, window: u32) -> Result<(), String> {
    let needed = shm_bytes_at_least(robots, window);
    match shm_space() {
        Some((free, total)) if needed > free => Err(format!(
            "{what}: the run's shared memory takes at least {} of /dev/shm at \
             --window {window}, and /dev/shm has {} free of {} (make it larger: {SHM_LARGER}; \
             or run fewer robots or a smaller --window)",
            mib(needed),
            mib(free),
            mib(total)
        )),
        _ => Ok(()),
    }
}

/// What to add to the failure of a run when `/dev/shm` is nearly full (less than a tenth
/// or 4 MiB free), as it is once iceoryx2 could not create a segment there: the error
/// iceoryx2 gives then names the service it could not open, not the lack of room.
pub fn shm_full_note() -> Option<String> {
    let (free, total) = shm_space()?;
    (total > 0 && free < (total / 10).max(4 << 20)).then(|| {
        format!(
            " (/dev/shm is nearly full, {} free of {}: make it larger, {SHM_LARGER})",
            mib(free),
            mib(total)
        )
    })
}

/// `bytes` in MiB with one decimal.
fn mib(bytes: u64) -> String {
    format!("{:.1} MiB", bytes as f64 / f64::from(1 << 20))
}

/// Tasks (threads) of the processes of user `uid`, as RLIMIT_NPROC counts them.
fn tasks_of_user(uid: u32) -> u64 {
    let Ok(all) = procfs::process::all_processes() else {
        return 0;
    };
    all.flatten()
        .filter(|p| p.uid().is_ok_and(|u| u == uid))
        .filter_map(|p| p.stat().ok())
        .map(|s| s.num_threads.max(1) as u64)
        .sum()
}

/// Checks that a shard of `shard_size` robots fits the open-file limit; the error says
/// what to raise.
pub fn check_open_files(shard_size: u32, kind: ShardRobots) -> Result<(), String> {
    let limit = open_file_limit();
    let needed = FDS_OF_A_SHARD + u64::from(shard_size) * kind.fds_per_robot();
    if needed > limit {
        return Err(format!(
            "the open-file limit RLIMIT_NOFILE = {limit} is too low: a shard process of \
             {shard_size} robots needs about {needed} (raise it with `ulimit -n`, e.g. \
             `ulimit -n 4096`)"
        ));
    }
    Ok(())
}

/// `MemAvailable` in bytes.
fn available_memory() -> Option<u64> {
    use procfs::Current;
    procfs::Meminfo::current().ok()?.mem_available
}

/// Memory the monitor (or an in-process run) keeps for a run of `robots` robots and
/// `ticks` ticks: every robot's bit and true cell of every tick (3 bytes, the offline
/// smoother's input) and a few numbers per tick (the curves of the figures).
pub fn run_history_bytes(robots: u32, ticks: u32) -> u64 {
    u64::from(robots) * u64::from(ticks) * 3 + u64::from(ticks) * 64
}

/// Checks that the history a run of `robots` x `ticks` keeps fits in the machine's
/// available memory; the error names the flags to change.
pub fn check_run_size(robots: u32, ticks: u32) -> Result<(), String> {
    let needed = run_history_bytes(robots, ticks);
    match available_memory() {
        Some(bytes) if needed > bytes => Err(format!(
            "--ticks {ticks} with --robots {robots}: the monitor keeps every robot's bit and \
             cell of every tick for the offline smoother, about {} MiB, more than the {} MiB of \
             memory available; run fewer ticks or robots",
            needed >> 20,
            bytes >> 20
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_thousand_robots_fit_in_the_memory_this_machine_has_and_thirty_thousand_do_not() {
        // 23,577 MiB available: what this machine had when 10,000 robots were refused with
        // 3 MiB counted per robot.
        let available = 23_577u64 << 20;
        assert!(check_memory(10_000, available).is_ok());
        let refused = check_memory(30_000, available).unwrap_err();
        assert!(refused.contains("--robots 30000"), "{refused}");
        assert!(refused.contains("23577 MiB are available"), "{refused}");
        // The run's own processes are counted too: no room for them, no run.
        assert!(check_memory(1, BYTES_OF_A_RUN).is_err());
    }

    #[test]
    fn shards_are_sized_to_the_open_file_limit_and_capped() {
        // 20,000 files: (20,000 - 256) / 16 = 1,234 robots fit, the default stops at 500.
        assert_eq!(
            robots_per_shard_that_fit(20_000, ShardRobots::InRunNamespace),
            1234
        );
        assert_eq!(
            default_shard_size(20_000, ShardRobots::InRunNamespace),
            MAX_DEFAULT_SHARD
        );
        // Sandboxed robot programs cost a shard 26 files each: (20,000 - 256) / 26 = 759
        // (a shard of 1,234 of them would need 32,340 and fail half-way).
        assert_eq!(
            robots_per_shard_that_fit(20_000, ShardRobots::Sandboxed),
            759
        );
        assert_eq!(
            default_shard_size(1024, ShardRobots::Sandboxed),
            (1024 - 256) / 26
        );
        assert_eq!(ShardRobots::of_run(true, false), ShardRobots::Sandboxed);
        assert_eq!(ShardRobots::of_run(true, true), ShardRobots::InRunNamespace);
        assert_eq!(
            ShardRobots::of_run(false, false),
            ShardRobots::InRunNamespace
        );
        // 1,024 files: 48 robots.
        assert_eq!(default_shard_size(1024, ShardRobots::InRunNamespace), 48);
        // Never zero, however low the limit.
        assert_eq!(default_shard_size(64, ShardRobots::InRunNamespace), 1);
    }

    #[test]
    fn shared_memory_needed_grows_with_robots_and_window_and_stays_under_what_was_measured() {
        // Measured per robot: 4.3 KiB in lockstep (2026-12-25, robots with no iceoryx2
        // node), 76 KiB at W = 64, 145 KiB at 256, 180 KiB at 1,024; the bound is below each.
        let kib = |w| shm_bytes_at_least(1, w) >> 10;
        assert_eq!(kib(1), 4);
        assert_eq!(kib(64), 20);
        assert_eq!(kib(256), 68);
        assert_eq!(kib(1024), 68);
        assert_eq!(shm_bytes_at_least(1000, 1), 1000 * (4 << 10) + 1000 * 256);
    }

    #[test]
    fn robots_are_split_into_as_few_shards_as_fit_and_as_even_as_they_can_be() {
        // Whole shards stay whole.
        assert_eq!(even_shard_size(1000, 500), 500);
        assert_eq!(even_shard_size(5000, 500), 500);
        assert_eq!(even_shard_size(45, 500), 45);
        // 1,001 robots: three shards of 334, 334 and 333 instead of 500, 500 and 1.
        assert_eq!(even_shard_size(1001, 500), 334);
        assert_eq!(1001u32.div_ceil(334), 3);
        // 501: two shards of 251 and 250.
        assert_eq!(even_shard_size(501, 500), 251);
        // Never zero.
        assert_eq!(even_shard_size(0, 500), 1);
        assert_eq!(even_shard_size(7, 0), 1);
    }
}
