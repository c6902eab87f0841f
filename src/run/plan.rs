//! Planning a run: from the command line to the run spec and what this host starts, with
//! every check done before anything is spawned or written.

use std::path::PathBuf;

use swarm_config::Scenario;
use swarm_wire::spec::{
    GatewaySide, GatewaySpec, IndexRange, RemoteShare, RobotProgram, Sandbox, SandboxLimits,
};
use swarm_wire::{PROTOCOL_VERSION, RunSpec};

use crate::cli::RunArgs;
use crate::exit::NO_ZENOH;
use crate::output;
use crate::run::machine;

/// Everything `swarm run` resolved from its arguments before anything is started: the spec
/// every process reads, and what only the launcher needs.
pub struct Plan {
    /// The run as every process sees it.
    pub spec: RunSpec,
    /// The run's directory (also `spec.out` on the run's host).
    pub out: PathBuf,
}

/// What this host starts of a run.
#[derive(Debug, Clone)]
pub struct Site {
    /// World and monitor run here (the run's host), or not (a robots' host).
    pub main: bool,
    /// The shards started here.
    pub shards: Vec<u32>,
    /// The robots started here.
    pub robots: Vec<u32>,
    /// End the run when the robots' host is lost.
    pub stop_on_host_loss: bool,
}

/// The largest shard size `s <= upto` whose shards tile every range of `ranges` exactly:
/// each range's first robot starts a shard and its last ends one (or is the swarm's last
/// robot).
pub fn aligned_shard_size(ranges: &[IndexRange], robots: u32, upto: u32) -> Option<u32> {
    (1..=upto)
        .rev()
        .find(|s| ranges.iter().all(|r| aligns(*r, robots, *s)))
}

/// Every remote range names robots of the swarm, and no two overlap.
fn check_remote_ranges(ranges: &[IndexRange], robots: u32) -> Result<(), String> {
    for (i, range) in ranges.iter().enumerate() {
        if range.last >= robots {
            return Err(format!(
                "--remote-robots {range}: robot {} does not exist (the run has {robots}, 0..{})",
                range.last,
                robots - 1
            ));
        }
        if let Some(other) = ranges[..i].iter().find(|o| o.overlaps(range)) {
            return Err(format!(
                "--remote-robots: {other} and {range} overlap; each robot runs on one host"
            ));
        }
    }
    Ok(())
}

fn aligns(range: IndexRange, robots: u32, s: u32) -> bool {
    range.first.is_multiple_of(s)
        && ((range.last + 1).is_multiple_of(s) || range.last + 1 == robots)
}

/// A fresh run id: namespaces the run's services and shared memory.
pub fn new_run_id() -> String {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos() as u64)
        .unwrap_or(0);
    let mixed =
        (nanos ^ u64::from(std::process::id()).rotate_left(32)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    format!("{:010x}", mixed >> 24)
}

/// Validates the arguments and resolves the run spec; nothing is written.
pub fn plan(args: &RunArgs) -> Result<Plan, String> {
    let overrides = args.model.overrides(args.robots, args.ticks);
    let scenario = load_scenario(&args.scenario, overrides)?;
    check_window_under_control(&scenario, args.window)?;
    let seed = args.seed.unwrap_or(scenario.seed);
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| output::default_out_dir(&scenario.name, seed));
    output::check_out_dir(&out)?;
    let open_files = machine::open_file_limit();
    let kind = machine::ShardRobots::of_run(!args.robot_cmd.is_empty(), args.no_sandbox);
    let fit = machine::robots_per_shard_that_fit(open_files, kind);
    let robots = scenario.model.robots as u32;
    let mut shard_size = match args.shard_size {
        Some(s) if s > fit => {
            return Err(format!(
                "--shard-size {s}: a shard of {s} robots needs about {} open files, more than \
                 the hard limit RLIMIT_NOFILE = {open_files} allows (at most {fit} robots per \
                 shard; raise the limit with `ulimit -Hn` as root or in \
                 /etc/security/limits.conf)",
                u64::from(s) * kind.fds_per_robot(),
            ));
        }
        Some(s) => s,
        None => machine::default_shard_size_for(robots, open_files, kind),
    };
    let gateway = gateway_of(args, robots, &mut shard_size, open_files, kind, &out)?;
    machine::check_run_size(robots, scenario.ticks)?;
    if !args.in_process {
        machine::check_open_files(shard_size, kind)?;
        machine::check_machine_limits(robots, shard_size)?;
        let remote: u32 = args.remote_robots.iter().map(IndexRange::len).sum();
        machine::check_shm(
            &format!("--robots {robots}"),
            robots.saturating_sub(remote),
            args.window,
        )?;
    }
    let (scenario_motion, ticks) = (scenario.motion.clone(), scenario.ticks);
    let spec = RunSpec {
        protocol: PROTOCOL_VERSION,
        run: new_run_id(),
        scenario,
        seed,
        window: args.window,
        shard_size,
        out: Some(out.clone()),
        trace: !args.no_trace,
        trace_format: args.trace_format.into(),
        log_level: args.log_level.clone(),
        gateway,
        deadline_s: args.deadline,
        connect_timeout_s: args.connect_timeout,
        robot_programs: robot_programs(&args.robot_cmd, robots)?,
        live: args.live.as_deref().map(live_address).transpose()?,
        tick_rate: check_tick_rate(args)?,
        positions_every: positions_every(&scenario_motion, ticks),
        sandbox: sandbox_of(args)?,
    };
    if !spec.robot_programs.is_empty()
        && !args.in_process
        && let Sandbox::Isolated(limits) = &spec.sandbox
    {
        crate::sandbox::check_available(limits)?;
    }
    Ok(Plan { spec, out })
}

/// `--listen` and `--remote-robots`: the gateway's plan, the robots' hosts' shares in
/// whole shards (`shard_size` is changed to one that fits them when the user left it to
/// the launcher).
fn gateway_of(
    args: &RunArgs,
    robots: u32,
    shard_size: &mut u32,
    open_files: u64,
    kind: machine::ShardRobots,
    out: &std::path::Path,
) -> Result<Option<GatewaySpec>, String> {
    Ok(match (&args.listen, args.remote_robots.as_slice()) {
        (None, []) => None,
        (Some(_), []) => return Err("--listen needs --remote-robots A..B[,C..D...]".into()),
        (None, _) => return Err("--remote-robots needs --listen <zenoh endpoint>".into()),
        (Some(_), _) if !cfg!(feature = "zenoh") => {
            return Err(NO_ZENOH.replace("{flag}", "--listen"));
        }
        (Some(_), _) if args.in_process => {
            return Err(
                "--remote-robots: an --in-process run has no robot processes to place".into(),
            );
        }
        (Some(listen), ranges) => {
            check_listen_port(listen)?;
            check_remote_ranges(ranges, robots)?;
            if !ranges.iter().all(|r| aligns(*r, robots, *shard_size)) {
                *shard_size = match (
                    args.shard_size,
                    aligned_shard_size(
                        ranges,
                        robots,
                        machine::default_shard_size(open_files, kind),
                    ),
                ) {
                    (None, Some(s)) => s,
                    _ => {
                        return Err(format!(
                            "--remote-robots {}: each host's robots must fill whole shards of \
                             --shard-size {shard_size} (start at a multiple of it and end at one \
                             or at the last robot); without --shard-size the launcher picks one",
                            IndexRange::join(ranges)
                        ));
                    }
                };
            }
            Some(GatewaySpec {
                hosts: ranges
                    .iter()
                    .map(|range| RemoteShare {
                        robots: *range,
                        shards: IndexRange {
                            first: range.first / *shard_size,
                            last: range.last / *shard_size,
                        },
                    })
                    .collect(),
                side: GatewaySide::Listen {
                    endpoint: listen.clone(),
                    dictionary: crate::run::credentials::dictionary(out),
                },
            })
        }
    })
}

/// `--no-sandbox` and the `--sandbox-*` limits; every hidden directory must exist.
fn sandbox_of(args: &RunArgs) -> Result<Sandbox, String> {
    if args.no_sandbox {
        return Ok(Sandbox::None);
    }
    let a = &args.sandbox;
    let mut hidden = Vec::new();
    for dir in &a.sandbox_hide {
        let canonical = std::fs::canonicalize(dir)
            .ok()
            .filter(|d| d.is_dir())
            .ok_or_else(|| format!("--sandbox-hide {}: no such directory", dir.display()))?;
        hidden.push(canonical);
    }
    Ok(Sandbox::Isolated(SandboxLimits {
        memory_mib: a.sandbox_memory,
        tasks: a.sandbox_tasks,
        files: a.sandbox_files,
        file_size_mib: a.sandbox_file_size,
        cpu_s: a.sandbox_cpu,
        hidden,
    }))
}

/// Loads and validates a scenario and completes the model its robots get: with robots that
/// act and assume a controlled occupancy, that occupancy is computed here, once, from the
/// model alone (`swarm_robot::mean_field`), so every process of a run reads the same one.
pub fn load_scenario(
    name_or_path: &str,
    overrides: swarm_config::Overrides,
) -> Result<Scenario, String> {
    let mut scenario = Scenario::load(name_or_path, overrides).map_err(|e| e.to_string())?;
    scenario.model =
        swarm_robot::mean_field::with_controlled_occupancy(scenario.model, scenario.ticks);
    Ok(scenario)
}

/// Most position records a walk run keeps in `positions.bin`.
pub const MAX_POSITION_RECORDS: u32 = 2000;

/// Walk worlds record every robot's position every `ceil(ticks / 2000)` ticks (every tick
/// of the shipped walks); Markov worlds none (their robots are redrawn inside their cell
/// every tick: the view places them itself).
fn positions_every(motion: &swarm_config::Motion, ticks: u32) -> u32 {
    match motion {
        swarm_config::Motion::Walk(_) => ticks.div_ceil(MAX_POSITION_RECORDS).max(1),
        swarm_config::Motion::Markov => 0,
    }
}

/// `--tick-rate HZ`: a tick at least every `--deadline` (the run's watchers wait that long
/// for the world), and a world to pace.
fn check_tick_rate(args: &RunArgs) -> Result<Option<f64>, String> {
    let Some(rate) = args.tick_rate else {
        return Ok(None);
    };
    if args.in_process {
        return Err(
            "--tick-rate: an --in-process run has no world process to pace; drop --in-process"
                .into(),
        );
    }
    if 1.0 / rate > args.deadline {
        return Err(format!(
            "--tick-rate {rate}: a tick every {:.1} s is slower than --deadline {} s allows; \
             raise the rate or the deadline",
            1.0 / rate,
            args.deadline
        ));
    }
    Ok(Some(rate))
}

/// `--listen tcp/HOST:PORT` must be free to listen on now, before anything is started
/// (zenoh listens on it only once the gateway runs).
fn check_listen_port(endpoint: &str) -> Result<(), String> {
    let address = endpoint.strip_prefix("tcp/").unwrap_or(endpoint);
    std::net::TcpListener::bind(address)
        .map(drop)
        .map_err(|e| format!("--listen {endpoint}: cannot listen there: {e}"))
}

/// `--live ADDR`: a socket address; port 0 is replaced by a free port now, so the URL can
/// be printed before the monitor starts serving.
fn live_address(addr: &str) -> Result<String, String> {
    let listener = std::net::TcpListener::bind(addr)
        .map_err(|e| format!("--live {addr}: cannot serve there: {e}"))?;
    let bound = listener
        .local_addr()
        .map_err(|e| format!("--live {addr}: {e}"))?;
    Ok(bound.to_string())
}

/// With robots that act after delay `d`, the move after tick `t` needs the actions of tick
/// `t - d`: the world may run at most `d` ticks ahead of the slowest robot, so the window
/// (ticks in flight, 1 = lockstep) is at most `d + 1`.
pub fn check_window_under_control(scenario: &Scenario, window: u32) -> Result<(), String> {
    let Some(control) = scenario.model.control.as_ref() else {
        return Ok(());
    };
    let most = control.actuation_delay + 1;
    if control.controller.robots_act() && window > most {
        return Err(format!(
            "--window {window}: robots act on their estimates with an actuation delay of {d} \
             tick(s), so the world may run at most {d} tick(s) ahead of them (--window at most \
             {most}; raise --actuation-delay for a larger window)",
            d = control.actuation_delay
        ));
    }
    Ok(())
}

/// `--robot-cmd [A..B=]'PROGRAM ARGS'`, each split as a shell would split it (quotes,
/// backslashes; no variables, no globs), ranges checked against the swarm.
fn robot_programs(flags: &[String], robots: u32) -> Result<Vec<RobotProgram>, String> {
    flags
        .iter()
        .map(|flag| {
            let (range, command) = match flag.split_once('=') {
                Some((range, command))
                    if !range.is_empty()
                        && range.chars().all(|c| c.is_ascii_digit() || c == '.') =>
                {
                    let range: IndexRange = range
                        .parse()
                        .map_err(|e| format!("--robot-cmd {flag:?}: {e}"))?;
                    (range, command)
                }
                _ => (
                    IndexRange {
                        first: 0,
                        last: robots - 1,
                    },
                    flag.as_str(),
                ),
            };
            if range.last >= robots {
                return Err(format!(
                    "--robot-cmd {flag:?}: robots {range}, but the run has robots 0..{}",
                    robots - 1
                ));
            }
            let command =
                shell_words::split(command).map_err(|e| format!("--robot-cmd {flag:?}: {e}"))?;
            let Some(program) = command.first() else {
                return Err(format!("--robot-cmd {flag:?}: names no program"));
            };
            if !is_executable(program) {
                return Err(format!(
                    "--robot-cmd {flag:?}: {program} is not an executable file{}",
                    if program.contains('/') {
                        ""
                    } else {
                        " on PATH"
                    }
                ));
            }
            Ok(RobotProgram {
                robots: range,
                command,
            })
        })
        .collect()
}

/// Whether `program` names an executable file: a path as it is, a bare name on `PATH`.
fn is_executable(program: &str) -> bool {
    use std::os::unix::fs::PermissionsExt;
    let runs = |path: &std::path::Path| {
        std::fs::metadata(path).is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
    };
    if program.contains('/') {
        return runs(std::path::Path::new(program));
    }
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| runs(&dir.join(program))))
}

/// The run's own host: world, monitor, every local shard and robot, and the gateway to
/// the robots' host if some robots are remote.
pub fn main_site(spec: &RunSpec, stop_on_host_loss: bool) -> Site {
    let limits = spec.limits();
    let remote = spec.gateway.as_ref();
    Site {
        main: true,
        shards: (0..limits.shards())
            .filter(|k| !remote.is_some_and(|g| g.is_remote_shard(*k)))
            .collect(),
        robots: (0..limits.robots)
            .filter(|i| !remote.is_some_and(|g| g.is_remote_robot(*i)))
            .collect(),
        stop_on_host_loss,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn remote_robots_get_the_largest_shard_size_that_tiles_them() {
        let range = |first, last| IndexRange { first, last };
        // Half of ring10 remote: 23..44 tiles with shards of 23.
        assert_eq!(aligned_shard_size(&[range(23, 44)], 45, 500), Some(23));
        // All of a thousand robots with shards of 500.
        assert_eq!(aligned_shard_size(&[range(0, 999)], 1000, 500), Some(500));
        // A middle block 100..199 of 1000: shards of 100.
        assert_eq!(aligned_shard_size(&[range(100, 199)], 1000, 500), Some(100));
        assert!(!aligns(range(23, 44), 45, 10));
        // Three hosts of ring10: 15..29 and 30..44 with shards of 15.
        assert_eq!(
            aligned_shard_size(&[range(15, 29), range(30, 44)], 45, 500),
            Some(15)
        );
        // A thousand robots over four hosts: shards of 250.
        let quarters: Vec<_> = (0..4).map(|k| range(250 * k, 250 * k + 249)).collect();
        assert_eq!(aligned_shard_size(&quarters, 1000, 500), Some(250));
    }

    #[test]
    fn overlapping_or_missing_remote_robots_are_refused_naming_them() {
        let range = |first, last| IndexRange { first, last };
        let overlap = check_remote_ranges(&[range(15, 30), range(30, 44)], 45).unwrap_err();
        assert!(overlap.contains("15..30 and 30..44 overlap"), "{overlap}");
        let missing = check_remote_ranges(&[range(30, 45)], 45).unwrap_err();
        assert!(missing.contains("robot 45 does not exist"), "{missing}");
        assert!(check_remote_ranges(&[range(15, 29), range(30, 44)], 45).is_ok());
    }

    #[test]
    fn run_ids_differ_between_calls() {
        let ids: std::collections::HashSet<String> = (0..100).map(|_| new_run_id()).collect();
        assert!(ids.len() > 90, "only {} distinct ids of 100", ids.len());
    }
}
