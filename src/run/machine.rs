//! What this machine allows a run: open files, processes, memory maps and memory, checked
//! before anything is spawned so that a run that cannot fit is refused with exit code 2 and
//! the limit to raise, instead of failing half-way.

/// Open files a shard process holds per robot it serves (iceoryx2 keeps each service's
/// static, port-tag and dynamic files open, plus a connection or socket per port).
pub const FDS_PER_ROBOT_IN_SHARD: u64 = 16;

/// Memory maps a shard holds per robot (each shared segment and connection is a map).
pub const MAPS_PER_ROBOT_IN_SHARD: u64 = 10;

/// Memory a robot costs the machine: its own PSS plus its share of its shard's segments.
pub const BYTES_PER_ROBOT: u64 = 3 << 20;

/// Largest default shard: beyond this a shard's per-wake scan of its robots gets long.
pub const MAX_DEFAULT_SHARD: u32 = 500;

/// Open files a shard keeps for itself besides its robots'.
const FDS_OF_A_SHARD: u64 = 256;

fn read_number(path: &str) -> Option<u64> {
    std::fs::read_to_string(path).ok()?.trim().parse().ok()
}

fn rlimit(resource: libc::__rlimit_resource_t) -> Option<libc::rlimit> {
    let mut limit = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: plain syscall on a valid struct.
    (unsafe { libc::getrlimit(resource, &mut limit) } == 0).then_some(limit)
}

/// The open-file limit a process of this run will have (the launcher raises the soft limit
/// to the hard one before spawning).
pub fn open_file_limit() -> u64 {
    rlimit(libc::RLIMIT_NOFILE).map_or(1024, |l| l.rlim_max)
}

/// Raises the soft open-file limit to the hard one (the launcher's children inherit it).
pub fn raise_open_file_limit() {
    if let Some(mut limit) = rlimit(libc::RLIMIT_NOFILE)
        && limit.rlim_cur < limit.rlim_max
    {
        limit.rlim_cur = limit.rlim_max;
        // SAFETY: plain syscall on a valid struct.
        unsafe { libc::setrlimit(libc::RLIMIT_NOFILE, &limit) };
    }
}

/// The most robots one shard can serve within the open-file limit.
pub fn robots_per_shard_that_fit(open_files: u64) -> u32 {
    (open_files.saturating_sub(FDS_OF_A_SHARD) / FDS_PER_ROBOT_IN_SHARD).max(1) as u32
}

/// The default shard size: as many robots as fit, at most [`MAX_DEFAULT_SHARD`].
pub fn default_shard_size(open_files: u64) -> u32 {
    robots_per_shard_that_fit(open_files).min(MAX_DEFAULT_SHARD)
}

/// Checks that `processes` more processes, shards of `shard_size` robots and `robots`
/// robots fit this machine's limits; the error names the limit and how to raise it.
pub fn check_machine_limits(robots: u32, shard_size: u32, processes: u64) -> Result<(), String> {
    let running = std::fs::read_dir("/proc")
        .map(|d| {
            d.flatten()
                .filter(|e| {
                    e.file_name()
                        .to_string_lossy()
                        .bytes()
                        .all(|b| b.is_ascii_digit())
                })
                .count() as u64
        })
        .unwrap_or(0);
    if let Some(pid_max) = read_number("/proc/sys/kernel/pid_max")
        && running + processes > pid_max
    {
        return Err(format!(
            "--robots {robots}: the run needs {processes} processes and {running} are running, \
             more than kernel.pid_max = {pid_max} (raise it: sysctl -w kernel.pid_max=4194304)"
        ));
    }
    if let Some(nproc) = rlimit(libc::RLIMIT_NPROC)
        && nproc.rlim_cur != libc::RLIM_INFINITY
        && running + processes > nproc.rlim_cur
    {
        return Err(format!(
            "--robots {robots}: the run needs {processes} processes, more than the process \
             limit RLIMIT_NPROC = {} allows (raise it with `ulimit -u`)",
            nproc.rlim_cur
        ));
    }
    if let Some(max_maps) = read_number("/proc/sys/vm/max_map_count") {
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
    let available = std::fs::read_to_string("/proc/meminfo").ok().and_then(|m| {
        m.lines()
            .find(|l| l.starts_with("MemAvailable:"))?
            .split_whitespace()
            .nth(1)?
            .parse::<u64>()
            .ok()
    });
    if let Some(kib) = available {
        let needed = u64::from(robots) * BYTES_PER_ROBOT;
        if needed > kib * 1024 {
            return Err(format!(
                "--robots {robots}: the run needs about {} MiB of memory, {} MiB are available",
                needed >> 20,
                kib >> 10
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_are_sized_to_the_open_file_limit_and_capped() {
        // 20,000 files: (20,000 - 256) / 16 = 1,234 robots fit, the default stops at 500.
        assert_eq!(robots_per_shard_that_fit(20_000), 1234);
        assert_eq!(default_shard_size(20_000), MAX_DEFAULT_SHARD);
        // 1,024 files: 48 robots.
        assert_eq!(default_shard_size(1024), 48);
        // Never zero, however low the limit.
        assert_eq!(default_shard_size(64), 1);
    }
}
