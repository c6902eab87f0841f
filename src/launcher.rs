//! `swarm run`: spawns the monitor, the world and one process per robot, supervises them,
//! shows progress, cleans up, and prints the summary.

use std::collections::HashMap;
use std::io::{BufRead, BufReader, IsTerminal};
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitCode, ExitStatus, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use swarm_config::Scenario;
use swarm_transport::cleanup;

use crate::cli::{CleanArgs, RobotRange, RunArgs};
use crate::output;
use crate::process::Status;
use crate::resources::{self, GroupUsage, ProcessReport};
use crate::signals::StopFlag;

/// Exit code of a run stopped by SIGINT (128 + 2); SIGTERM gives 143.
pub const EXIT_INTERRUPTED: u8 = 130;

/// What `--listen` and `swarm host` say when the binary has no gateway.
pub const NO_ZENOH: &str = "{flag}: this swarm was built without the zenoh gateway; build it \
    with `cargo build --release --features zenoh` (or run `cargo run --release --features \
    zenoh -- ...`)";

/// Restarts of one robot before it is left dead (a robot that crashes at once would
/// otherwise be restarted forever).
const MAX_RESTARTS: u32 = 3;

/// Grace period between asking a process to stop (SIGTERM) and killing it (SIGKILL).
const GRACE: Duration = Duration::from_secs(2);

fn bad_input(message: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {message}");
    ExitCode::from(crate::EXIT_BAD_INPUT)
}

/// Everything `swarm run` resolved from its arguments before anything is started.
pub struct Plan {
    pub scenario: Scenario,
    pub seed: u64,
    pub out: PathBuf,
    pub window: u32,
    pub shard_size: u32,
    /// Robots on another host, behind a zenoh gateway (`--listen`, `--remote-robots`).
    pub remote: Option<Remote>,
}

/// The part of a run that lives on another host.
#[derive(Debug, Clone)]
pub struct Remote {
    pub listen: String,
    pub robots: RobotRange,
    /// The shards holding exactly those robots.
    pub shards: std::ops::Range<u32>,
}

/// What the run's gateway serves to `swarm host` (as JSON): everything a robots' host
/// needs to start its part of the run with the run's own settings.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ServedPlan {
    pub run: String,
    pub scenario: ServedScenario,
    pub robots: u32,
    pub ticks: u32,
    pub seed: u64,
    pub window: u32,
    pub shard_size: u32,
    /// The run's model flags (`ModelArgs::to_args`).
    pub model_args: Vec<String>,
    pub remote_robots: RobotRange,
    /// The shards holding `remote_robots`.
    pub shards: std::ops::Range<u32>,
}

/// A built-in scenario travels by name, a scenario file as its text.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ServedScenario {
    Builtin(String),
    File { name: Option<String>, toml: String },
}

/// What this host starts of a run.
#[derive(Debug, Clone)]
pub struct Site {
    /// The run id (the namespace of this host's services and shared memory).
    pub run: String,
    /// World and monitor run here (the run's host), or not (a robots' host).
    pub main: bool,
    pub shards: Vec<u32>,
    pub robots: Vec<u32>,
    /// The gateway's own arguments (the common ones are added), if there is one.
    pub gateway: Option<Vec<String>>,
    /// Name of the robots' host behind the gateway, as far as it is known.
    pub host_label: String,
    pub stop_on_host_loss: bool,
}

/// The largest shard size `s <= upto` whose shards tile `range` exactly: its first robot
/// starts a shard and its last ends one (or is the swarm's last robot).
pub fn aligned_shard_size(range: RobotRange, robots: u32, upto: u32) -> Option<u32> {
    (1..=upto).rev().find(|s| aligns(range, robots, *s))
}

fn aligns(range: RobotRange, robots: u32, s: u32) -> bool {
    range.first.is_multiple_of(s)
        && ((range.last + 1).is_multiple_of(s) || range.last + 1 == robots)
}

/// Open files a shard process holds per robot it serves (iceoryx2 keeps each service's
/// static, port-tag and dynamic files open, plus a connection or socket per port).
pub const FDS_PER_ROBOT_IN_SHARD: u64 = 16;

/// Memory maps a shard holds per robot (each shared segment and connection is a map).
pub const MAPS_PER_ROBOT_IN_SHARD: u64 = 10;

/// Memory a robot costs the machine: its own PSS plus its share of its shard's segments.
pub const BYTES_PER_ROBOT: u64 = 3 << 20;

fn read_number(path: &str) -> Option<u64> {
    std::fs::read_to_string(path).ok()?.trim().parse().ok()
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
    let mut nproc = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: plain syscall on a valid struct.
    if unsafe { libc::getrlimit(libc::RLIMIT_NPROC, &mut nproc) } == 0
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

/// Largest default shard: beyond this a shard's per-wake scan of its robots gets long.
pub const MAX_DEFAULT_SHARD: u32 = 500;

/// The open-file limit a process of this run will have (the launcher raises the soft limit
/// to the hard one before spawning).
pub fn open_file_limit() -> u64 {
    let mut limit = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: plain syscall on a valid struct.
    if unsafe { libc::getrlimit(libc::RLIMIT_NOFILE, &mut limit) } != 0 {
        return 1024;
    }
    limit.rlim_max
}

/// Validates the arguments; nothing is written.
pub fn plan(args: &RunArgs) -> Result<Plan, String> {
    let overrides = args.model.overrides(args.robots, args.ticks);
    let scenario = Scenario::load(&args.scenario, overrides).map_err(|e| e.to_string())?;
    let seed = args.seed.unwrap_or(scenario.seed);
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| output::default_out_dir(&scenario.name, seed));
    output::check_out_dir(&out)?;
    let fit = ((open_file_limit().saturating_sub(256)) / FDS_PER_ROBOT_IN_SHARD).max(1) as u32;
    let mut shard_size = match args.shard_size {
        Some(s) if s > fit => {
            return Err(format!(
                "--shard-size {s}: a shard of {s} robots needs about {} open files, more than \
                 the hard limit RLIMIT_NOFILE = {} allows (at most {fit} robots per shard; raise \
                 the limit with `ulimit -Hn` as root or in /etc/security/limits.conf)",
                u64::from(s) * FDS_PER_ROBOT_IN_SHARD,
                open_file_limit()
            ));
        }
        Some(s) => s,
        None => fit.min(MAX_DEFAULT_SHARD),
    };
    let robots = scenario.model.robots as u32;
    let remote = match (&args.listen, args.remote_robots) {
        (None, None) => None,
        (Some(_), None) => return Err("--listen needs --remote-robots A..B".into()),
        (None, Some(_)) => return Err("--remote-robots needs --listen <zenoh endpoint>".into()),
        (Some(_), _) if !cfg!(feature = "zenoh") => {
            return Err(NO_ZENOH.replace("{flag}", "--listen"));
        }
        (Some(_), Some(_)) if args.in_process => {
            return Err(
                "--remote-robots: an --in-process run has no robot processes to place".into(),
            );
        }
        (Some(listen), Some(range)) => {
            if range.last >= robots {
                return Err(format!(
                    "--remote-robots {range}: robot {} does not exist (the run has {robots}, 0..{})",
                    range.last,
                    robots - 1
                ));
            }
            if !aligns(range, robots, shard_size) {
                shard_size = match (
                    args.shard_size,
                    aligned_shard_size(range, robots, shard_size),
                ) {
                    (None, Some(s)) => s,
                    _ => {
                        return Err(format!(
                            "--remote-robots {range}: the remote robots must fill whole shards of \
                             --shard-size {shard_size} (start at a multiple of it and end at one \
                             or at the last robot)"
                        ));
                    }
                };
            }
            let shards = range.first / shard_size..(range.last + 1).div_ceil(shard_size);
            Some(Remote {
                listen: listen.clone(),
                robots: range,
                shards,
            })
        }
    };
    if !args.in_process {
        let shards = u64::from(robots.div_ceil(shard_size));
        check_machine_limits(robots, shard_size, u64::from(robots) + shards + 2)?;
    }
    Ok(Plan {
        scenario,
        seed,
        out,
        window: args.window,
        shard_size,
        remote,
    })
}

pub fn run(args: RunArgs) -> ExitCode {
    let plan = match plan(&args) {
        Ok(p) => p,
        Err(e) => return bad_input(e),
    };
    if let Err(e) = std::fs::create_dir_all(&plan.out) {
        return bad_input(format!("--out {}: {e}", plan.out.display()));
    }
    if args.in_process {
        return crate::inprocess::run(&plan, &args);
    }
    let site = main_site(&plan, &args);
    let code = run_site(&plan, &args, site);
    output::print_summary(&plan.out, args.quiet);
    code
}

/// Starts and supervises what `site` runs on this host, until it ends.
pub fn run_site(plan: &Plan, args: &RunArgs, site: Site) -> ExitCode {
    raise_open_file_limit();
    remove_stale_runs(true);
    let stop = StopFlag::install();
    match Supervisor::start(plan, args, site, &stop) {
        Ok(mut s) => s.supervise(),
        Err(e) => {
            tracing::error!("{e}");
            ExitCode::FAILURE
        }
    }
}

/// The run's own host: world, monitor, every local shard and robot, and the gateway to
/// the robots' host if some robots are remote.
fn main_site(plan: &Plan, args: &RunArgs) -> Site {
    let run = new_run_id();
    let robots = plan.scenario.model.robots as u32;
    let shards = robots.div_ceil(plan.shard_size);
    let (remote_shards, remote_robots) = match &plan.remote {
        Some(r) => (r.shards.clone(), Some(r.robots)),
        None => (0..0, None),
    };
    let gateway = plan.remote.as_ref().map(|r| {
        let scenario = match &plan.scenario.source {
            swarm_config::ScenarioSource::Builtin(name) => ServedScenario::Builtin(name.clone()),
            swarm_config::ScenarioSource::File(path) => ServedScenario::File {
                name: path.file_name().map(|n| n.to_string_lossy().to_string()),
                toml: std::fs::read_to_string(path).unwrap_or_default(),
            },
        };
        let served = ServedPlan {
            run: run.clone(),
            scenario,
            robots,
            ticks: plan.scenario.ticks,
            seed: plan.seed,
            window: plan.window,
            shard_size: plan.shard_size,
            model_args: args.model.to_args(),
            remote_robots: r.robots,
            shards: r.shards.clone(),
        };
        vec![
            "gateway".to_string(),
            "--listen".into(),
            r.listen.clone(),
            "--shards".into(),
            format!("{}..{}", r.shards.start, r.shards.end),
            "--plan".into(),
            serde_json::to_string(&served).expect("a plan is plain data"),
        ]
    });
    Site {
        run,
        main: true,
        shards: (0..shards).filter(|k| !remote_shards.contains(k)).collect(),
        robots: (0..robots)
            .filter(|i| !remote_robots.is_some_and(|r| r.indices().contains(i)))
            .collect(),
        gateway,
        host_label: plan
            .remote
            .as_ref()
            .map_or(String::new(), |r| r.robots.to_string()),
        stop_on_host_loss: args.stop_on_host_loss,
    }
}

/// Raises the soft open-file limit to the hard one (the launcher's children inherit it).
pub fn raise_open_file_limit() {
    let mut limit = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: plain syscalls on a valid struct.
    unsafe {
        if libc::getrlimit(libc::RLIMIT_NOFILE, &mut limit) == 0 && limit.rlim_cur < limit.rlim_max
        {
            limit.rlim_cur = limit.rlim_max;
            libc::setrlimit(libc::RLIMIT_NOFILE, &limit);
        }
    }
}

/// How long a run's files must have been left alone before a launcher starting another run
/// may take it for stale: a run that is starting has files whose nodes are not yet alive.
const STALE_AFTER: Duration = Duration::from_secs(30);

/// Removes the shared memory of earlier runs none of whose processes is alive; with
/// `settled`, only of runs none of whose files changed in the last [`STALE_AFTER`] (so a
/// launcher never removes another launcher's run while it starts).
fn remove_stale_runs(settled: bool) -> usize {
    let mut removed = 0;
    for run in cleanup::runs_with_files() {
        if settled
            && cleanup::last_change(&run)
                .and_then(|t| t.elapsed().ok())
                .is_some_and(|age| age < STALE_AFTER)
        {
            continue;
        }
        if let Ok(n) = cleanup::remove_run(&run) {
            if n > 0 {
                tracing::info!("removed {n} stale shared-memory files of run {run}");
            }
            removed += n;
        }
    }
    removed
}

pub fn clean(args: CleanArgs) -> ExitCode {
    let runs = cleanup::runs_with_files();
    if args.dry_run {
        for run in &runs {
            let nodes = cleanup::remove_dead_nodes(run).unwrap_or_default();
            println!(
                "run {run}: {} files, {} live nodes",
                cleanup::run_files(run).len(),
                nodes.alive
            );
        }
        return ExitCode::SUCCESS;
    }
    let removed = remove_stale_runs(false);
    println!("removed {removed} files of {} runs", runs.len());
    ExitCode::SUCCESS
}

/// A fresh run id: namespaces the run's services and shared memory.
fn new_run_id() -> String {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos() as u64)
        .unwrap_or(0);
    let mixed =
        (nanos ^ u64::from(std::process::id()).rotate_left(32)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    format!("{:010x}", mixed >> 24)
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Role {
    World,
    Monitor,
    Shard(u32),
    Robot(u32),
    Gateway,
}

impl std::fmt::Display for Role {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Role::World => write!(f, "world"),
            Role::Monitor => write!(f, "monitor"),
            Role::Shard(k) => write!(f, "shard {k}"),
            Role::Robot(i) => write!(f, "robot {i}"),
            Role::Gateway => write!(f, "gateway"),
        }
    }
}

fn describe(status: ExitStatus) -> String {
    match (status.code(), status.signal()) {
        (Some(c), _) => format!("exited with code {c}"),
        (_, Some(s)) => format!("was killed by signal {s}"),
        _ => "ended".into(),
    }
}

struct Supervisor {
    run: String,
    scenario: String,
    robots: u32,
    seed: u64,
    ticks: u32,
    out: PathBuf,
    connect_timeout: Duration,
    stop: StopFlag,
    pgid: i32,
    children: HashMap<i32, (Role, Child)>,
    exited: HashMap<Role, ExitStatus>,
    status: mpsc::Receiver<(Role, Status)>,
    readers: Vec<std::thread::JoinHandle<()>>,
    bar: ProgressBar,
    usage: ProcessReport,
    first_spawn: Option<Instant>,
    shard_size: u32,
    /// Each shard's stdin, on which it learns which of its robots died.
    shard_control: HashMap<u32, std::process::ChildStdin>,
    restart_robots: bool,
    restarts: HashMap<u32, u32>,
    exe: PathBuf,
    /// Arguments every process of the run gets.
    common: Vec<String>,
    site: Site,
    /// The robots' host behind the gateway: its name once it joined, the tick it was lost.
    host: Option<String>,
    host_lost: Option<u32>,
}

impl Supervisor {
    fn start(plan: &Plan, args: &RunArgs, site: Site, stop: &StopFlag) -> Result<Self, String> {
        let run = site.run.clone();
        let robots = plan.scenario.model.robots as u32;
        let ticks = plan.scenario.ticks;
        let exe = std::env::current_exe().map_err(|e| format!("locating own binary: {e}"))?;
        let mut common: Vec<String> = vec![
            "--run".into(),
            run.clone(),
            "--scenario".into(),
            plan.scenario.source.argument(),
            "--robots".into(),
            robots.to_string(),
            "--ticks".into(),
            ticks.to_string(),
            "--seed".into(),
            plan.seed.to_string(),
            "--window".into(),
            plan.window.to_string(),
            "--shard-size".into(),
            plan.shard_size.to_string(),
        ];
        common.extend(args.model.to_args());
        let bar = if args.quiet || !std::io::stdout().is_terminal() {
            ProgressBar::with_draw_target(Some(u64::from(ticks)), ProgressDrawTarget::hidden())
        } else {
            ProgressBar::new(u64::from(ticks))
        };
        bar.set_style(
            ProgressStyle::with_template(
                "{spinner} {msg:<12} [{bar:40}] {pos}/{len} ticks  {per_sec}  eta {eta}",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        bar.set_message("starting");
        tracing::info!(
            "run {run}: {} with {robots} robot processes in {} shards, {ticks} ticks, seed {}, window {}, out {}",
            plan.scenario.name,
            robots.div_ceil(plan.shard_size),
            plan.seed,
            plan.window,
            plan.out.display()
        );
        let (tx, rx) = mpsc::channel();
        let mut s = Self {
            run: run.clone(),
            scenario: plan.scenario.name.clone(),
            robots,
            seed: plan.seed,
            ticks,
            out: plan.out.clone(),
            connect_timeout: Duration::from_secs_f64(args.connect_timeout.max(1.0)),
            stop: stop.clone(),
            pgid: 0,
            children: HashMap::new(),
            exited: HashMap::new(),
            status: rx,
            readers: Vec::new(),
            bar,
            usage: ProcessReport {
                run: run.clone(),
                shards: robots.div_ceil(plan.shard_size),
                shard_size: plan.shard_size,
                ..ProcessReport::default()
            },
            first_spawn: None,
            shard_size: plan.shard_size,
            shard_control: HashMap::new(),
            restart_robots: args.restart_robots,
            restarts: HashMap::new(),
            exe: exe.clone(),
            common: common.clone(),
            site: site.clone(),
            host: None,
            host_lost: None,
        };
        let out = plan.out.display().to_string();
        if let Some(level) = &args.log_level {
            common.extend(["--log-level".into(), level.clone()]);
        }
        let mut ready = 0;
        if site.main {
            let mut monitor_args = vec!["monitor".to_string(), "--out".into(), out];
            if args.no_trace {
                monitor_args.push("--no-trace".into());
            }
            monitor_args.extend(common.iter().cloned());
            s.spawn(&exe, Role::Monitor, &monitor_args, Some(tx.clone()))?;
            let mut world_args = vec!["world".to_string()];
            world_args.extend(common.iter().cloned());
            s.spawn(&exe, Role::World, &world_args, Some(tx.clone()))?;
            ready += 2;
        }
        for &k in &site.shards {
            let mut shard_args = vec!["shard".to_string(), "--shard".into(), k.to_string()];
            shard_args.extend(common.iter().cloned());
            s.spawn(&exe, Role::Shard(k), &shard_args, Some(tx.clone()))?;
            ready += 1;
        }
        if let Some(gateway) = &site.gateway {
            let mut gateway_args = gateway.clone();
            gateway_args.extend(common.iter().cloned());
            s.spawn(&exe, Role::Gateway, &gateway_args, Some(tx.clone()))?;
            ready += 1;
        }
        drop(tx);
        s.await_ready(ready)?;
        for &i in &site.robots {
            let mut robot_args = vec!["robot".to_string(), "--robot".into(), i.to_string()];
            robot_args.extend(common.iter().cloned());
            s.spawn(&exe, Role::Robot(i), &robot_args, None)?;
        }
        s.bar.set_message("connecting");
        Ok(s)
    }

    fn spawn(
        &mut self,
        exe: &Path,
        role: Role,
        args: &[String],
        status: Option<mpsc::Sender<(Role, Status)>>,
    ) -> Result<(), String> {
        let mut cmd = Command::new(exe);
        cmd.args(args)
            // A shard reads the names of dead robots of its group on its stdin.
            .stdin(if matches!(role, Role::Shard(_)) {
                Stdio::piped()
            } else {
                Stdio::null()
            })
            .stdout(if status.is_some() {
                Stdio::piped()
            } else {
                Stdio::null()
            })
            .stderr(Stdio::inherit());
        let pgid = self.pgid;
        let parent = std::process::id() as i32;
        // SAFETY: only async-signal-safe calls between fork and exec.
        unsafe {
            cmd.pre_exec(move || {
                // One process group for the whole run, so one signal reaches every child,
                // and none of them gets the terminal's Ctrl-C directly.
                libc::setpgid(0, pgid);
                // Die with the launcher, even if it is SIGKILLed.
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGTERM);
                if libc::getppid() != parent {
                    libc::_exit(1);
                }
                // Nothing but stdio is inherited (the launcher may hold iceoryx2 files
                // after cleaning up a dead robot).
                libc::syscall(libc::SYS_close_range, 3u32, u32::MAX, 0u32);
                Ok(())
            });
        }
        self.first_spawn.get_or_insert_with(Instant::now);
        let mut child = cmd.spawn().map_err(|e| format!("spawning {role}: {e}"))?;
        let pid = child.id() as i32;
        if let (Role::Shard(k), Some(stdin)) = (role, child.stdin.take()) {
            self.shard_control.insert(k, stdin);
        }
        if self.pgid == 0 {
            self.pgid = pid;
        }
        if let (Some(tx), Some(stdout)) = (status, child.stdout.take()) {
            self.readers.push(std::thread::spawn(move || {
                for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                    if let Some(s) = Status::parse(&line)
                        && tx.send((role, s)).is_err()
                    {
                        break;
                    }
                }
            }));
        }
        self.children.insert(pid, (role, child));
        Ok(())
    }

    /// Reaps every child that has exited, adding its CPU time to its group; returns the
    /// ones that ended now.
    fn reap(&mut self) -> Vec<(Role, ExitStatus, i32)> {
        let mut ended = Vec::new();
        loop {
            let mut raw = 0;
            // SAFETY: zeroed rusage is a valid value for wait4 to fill.
            let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
            // SAFETY: plain wait4 on our own children.
            let pid = unsafe { libc::wait4(-1, &mut raw, libc::WNOHANG, &mut usage) };
            if pid <= 0 {
                break;
            }
            if let Some((role, _child)) = self.children.remove(&pid) {
                let cpu = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
                self.group(role).cpu_s_total += cpu(usage.ru_utime) + cpu(usage.ru_stime);
                let status = ExitStatus::from_raw(raw);
                self.exited.insert(role, status);
                ended.push((role, status, pid));
            }
        }
        ended
    }

    fn group(&mut self, role: Role) -> &mut GroupUsage {
        match role {
            Role::World => &mut self.usage.world,
            Role::Monitor => &mut self.usage.monitor,
            Role::Shard(_) => &mut self.usage.shard,
            Role::Robot(_) => &mut self.usage.robot,
            Role::Gateway => &mut self.usage.gateway,
        }
    }

    /// Samples memory, files and maps of every live child, and the run's shared memory.
    fn sample_resources(&mut self, tick: u32) {
        // World, monitor and shards first: reading thousands of robots takes a while.
        let mut pids: Vec<(i32, Role)> = self.children.iter().map(|(p, (r, _))| (*p, *r)).collect();
        pids.sort_by_key(|(_, role)| matches!(role, Role::Robot(_)));
        // CPU first, in one quick pass, so that it is read close to tick `tick`.
        for &(pid, role) in &pids {
            self.group(role).cpu_s_at_sample += resources::cpu_s(pid).unwrap_or(0.0);
        }
        for (pid, role) in pids {
            let group = self.group(role);
            group.processes += 1;
            group.add_sample(pid);
        }
        self.usage.sample_tick = tick;
        self.usage.shm_bytes = resources::shm_bytes(
            Path::new("/dev/shm"),
            &swarm_transport::run_prefix(&self.run),
        );
    }

    fn await_ready(&mut self, processes: usize) -> Result<(), String> {
        let deadline = Instant::now() + self.connect_timeout;
        let mut ready = 0;
        while ready < processes {
            if let Some((role, status, _)) = self.reap().first() {
                return Err(format!("{role} {} during start-up", describe(*status)));
            }
            if self.stop.is_set() || Instant::now() > deadline {
                return Err(format!(
                    "only {ready} of {processes} world, monitor and shard processes started in time"
                ));
            }
            if let Ok((_, Status::Ready)) = self.status.recv_timeout(Duration::from_millis(20)) {
                ready += 1;
            }
        }
        Ok(())
    }

    fn signal_all(&self, signal: i32) {
        // SAFETY: signalling our own process group and children.
        unsafe {
            if self.pgid > 0 {
                libc::kill(-self.pgid, signal);
            }
            for pid in self.children.keys() {
                libc::kill(*pid, signal);
            }
        }
    }

    /// Asks every child to stop, kills what is left after the grace period, reaps all.
    fn shut_down(&mut self) {
        if self.children.is_empty() {
            return;
        }
        self.signal_all(libc::SIGTERM);
        let deadline = Instant::now() + GRACE;
        let signals = self.stop.count();
        // A further SIGINT/SIGTERM while stopping means: now.
        while !self.children.is_empty()
            && Instant::now() < deadline
            && self.stop.count() <= signals.max(1)
        {
            self.reap();
            std::thread::sleep(Duration::from_millis(10));
        }
        if !self.children.is_empty() {
            tracing::warn!(
                "{} processes ignored SIGTERM; killing them",
                self.children.len()
            );
            self.signal_all(libc::SIGKILL);
            while !self.children.is_empty() {
                self.reap();
                std::thread::sleep(Duration::from_millis(5));
            }
        }
    }

    /// Starts robot `robot` again. Its dead process still holds its place in its one-to-one
    /// services, so that place is released first (iceoryx2's dead-node clean-up); the new
    /// process joins at the first tick it is sent.
    fn restart_robot(&mut self, robot: u32) -> Result<(), String> {
        cleanup::remove_dead_nodes(&self.run).map_err(|e| e.to_string())?;
        let mut args = vec![
            "robot".to_string(),
            "--robot".into(),
            robot.to_string(),
            "--join".into(),
        ];
        args.extend(self.common.iter().cloned());
        let exe = self.exe.clone();
        self.spawn(&exe, Role::Robot(robot), &args, None)
    }

    /// Tells robot `robot`'s shard that its process is gone.
    fn report_dead_robot(&mut self, robot: u32, pid: i32) {
        use std::io::Write;
        let shard = robot / self.shard_size;
        if let Some(stdin) = self.shard_control.get_mut(&shard)
            && let Err(e) = writeln!(stdin, "dead {robot} {pid}").and_then(|_| stdin.flush())
        {
            tracing::warn!("telling shard {shard} that robot {robot} is gone: {e}");
        }
    }

    /// When the monitor could not write a report (it died), writes what the launcher knows
    /// as a partial one, so a failed run always leaves `report.json` with `complete: false`.
    fn ensure_report(&self, failure: &str, last_tick: u32) {
        if let Some(mut report) = output::read_report(&self.out) {
            report["failure"] = failure.into();
            report["complete"] = false.into();
            let _ = output::write_report(&self.out, &report);
            return;
        }
        let report = serde_json::json!({
            "run": self.run,
            "scenario": self.scenario,
            "robots": self.robots,
            "ticks": self.ticks,
            "seed": self.seed,
            "complete": false,
            "failure": failure,
            "written_by": "launcher (the monitor left no report)",
            "ticks_completed": last_tick,
        });
        let _ = output::write_report(&self.out, &report);
    }

    /// Adds `remote_hosts` to the report: the robots' host, whether it joined, and the tick
    /// from which it was lost.
    fn note_remote_host(&self) {
        let Some(mut report) = output::read_report(&self.out) else {
            return;
        };
        report["remote_hosts"] = serde_json::json!([{
            "host": self.host,
            "robots": self.site.host_label,
            "joined": self.host.is_some(),
            "lost_from_tick": self.host_lost,
        }]);
        let _ = output::write_report(&self.out, &report);
    }

    fn supervise(&mut self) -> ExitCode {
        let started = Instant::now();
        // A robots' host has no monitor: its gateway reports progress and the end.
        let lead = if self.site.main {
            Role::Monitor
        } else {
            Role::Gateway
        };
        let mut connected = !self.site.main;
        let mut monitor_done = false;
        let mut failure: Option<String> = None;
        let mut interrupted = None;
        let mut sampled = false;
        let mut last_tick = 0;
        // When the monitor finished: processes still running a grace period later (a
        // restarted robot that joined too late to see a tick) are stopped.
        let mut done_at: Option<Instant> = None;
        let sample_at = self.ticks.div_ceil(10).clamp(1, 20);

        while !self.children.is_empty() {
            for (role, status, pid) in self.reap() {
                match role {
                    // A robot that dies does not end the run: its shard stands in for it
                    // and the monitor counts its estimates as lost from then on.
                    Role::Robot(i) if !status.success() && !monitor_done => {
                        self.report_dead_robot(i, pid);
                        let restarts = self.restarts.entry(i).or_default();
                        if self.restart_robots && *restarts < MAX_RESTARTS {
                            *restarts += 1;
                            tracing::warn!(
                                "robot {i} {}; starting it again (restart {restarts})",
                                describe(status)
                            );
                            if let Err(e) = self.restart_robot(i) {
                                tracing::error!("restarting robot {i}: {e}");
                            }
                        } else {
                            tracing::warn!(
                                "robot {i} {}; the run goes on and its estimates count as lost",
                                describe(status)
                            );
                        }
                    }
                    _ if !status.success() && failure.is_none() => {
                        failure = Some(format!("{role} {}", describe(status)));
                    }
                    _ => {}
                }
            }
            if failure.is_some() || interrupted.is_some() {
                break;
            }
            if let Some(sig) = self.stop.signal() {
                interrupted = Some(sig);
                break;
            }
            match self.status.recv_timeout(Duration::from_millis(50)) {
                Ok((Role::Monitor, Status::Connected(n))) => {
                    connected = true;
                    self.bar.set_message("running");
                    self.usage.startup_s =
                        self.first_spawn.map_or(0.0, |t| t.elapsed().as_secs_f64());
                    tracing::info!(
                        "{n} robots connected {:.2} s after the first process was spawned",
                        self.usage.startup_s
                    );
                }
                Ok((Role::Gateway, Status::Host(name))) => {
                    tracing::info!(
                        "robots' host {name} (robots {}) joined",
                        self.site.host_label
                    );
                    self.host = Some(name);
                }
                Ok((Role::Gateway, Status::HostLost(k))) => {
                    let name = self.host.clone().unwrap_or_else(|| "?".into());
                    self.host_lost = Some(k);
                    if self.site.stop_on_host_loss {
                        failure = Some(format!(
                            "robots' host {name} (robots {}) was lost at tick {k}",
                            self.site.host_label
                        ));
                    } else {
                        tracing::warn!(
                            "robots' host {name} (robots {}) was lost at tick {k}; the run goes on and \
                             their estimates count as lost",
                            self.site.host_label
                        );
                    }
                }
                Ok((role, Status::Progress(k))) if role == lead => {
                    last_tick = k;
                    self.bar.set_position(u64::from(k));
                    if !sampled && k >= sample_at {
                        self.sample_resources(k);
                        sampled = true;
                    }
                }
                Ok((role, Status::Done)) if role == lead => {
                    monitor_done = true;
                    done_at = Some(Instant::now());
                    self.bar.set_position(u64::from(self.ticks));
                }
                _ => {}
            }
            if done_at.is_some_and(|t| t.elapsed() > GRACE) {
                break;
            }
            if !connected && started.elapsed() > self.connect_timeout {
                failure = Some(format!(
                    "not every robot connected within {:.0} s",
                    self.connect_timeout.as_secs_f64()
                ));
                break;
            }
        }
        self.bar.finish_and_clear();
        self.shut_down();
        // The readers end at the children's EOF; then every status line is in the channel.
        for reader in self.readers.drain(..) {
            let _ = reader.join();
        }
        while let Ok((role, s)) = self.status.try_recv() {
            match s {
                Status::Done if role == lead => monitor_done = true,
                Status::HostLost(k) => self.host_lost = Some(k),
                Status::Host(name) => self.host = Some(name),
                _ => {}
            }
        }
        match cleanup::remove_run(&self.run) {
            Ok(_) => {}
            Err(e) => tracing::warn!("cleaning shared memory of run {}: {e}", self.run),
        }
        self.usage.robot_pss_kib_mean = self.usage.robot.pss_kib_mean();
        let usage = serde_json::to_string_pretty(&self.usage).expect("usage serialises");
        if let Err(e) = std::fs::write(self.out.join("processes.json"), usage + "\n") {
            tracing::warn!("writing processes.json: {e}");
        }
        let left = cleanup::run_files(&self.run);
        if !left.is_empty() {
            tracing::warn!(
                "{} shared-memory files of run {} remain",
                left.len(),
                self.run
            );
        }

        if self.site.gateway.is_some() && self.site.main {
            self.note_remote_host();
        }
        if let Some(sig) = interrupted {
            tracing::warn!("interrupted by signal {sig}; the report is partial");
            self.ensure_report(&format!("interrupted by signal {sig}"), last_tick);
            return ExitCode::from(128 + sig as u8);
        }
        if let Some(f) = failure {
            tracing::error!("run failed: {f}");
            self.ensure_report(&f, last_tick);
            return ExitCode::FAILURE;
        }
        if !monitor_done {
            tracing::error!("the monitor ended without finishing its report");
            return ExitCode::FAILURE;
        }
        tracing::info!("output in {}", self.out.display());
        ExitCode::SUCCESS
    }
}

#[cfg(test)]
mod remote_tests {
    use super::*;

    #[test]
    fn remote_robots_get_the_largest_shard_size_that_tiles_them() {
        let range = |first, last| RobotRange { first, last };
        // Half of ring10 remote: 23..44 tiles with shards of 23.
        assert_eq!(aligned_shard_size(range(23, 44), 45, 500), Some(23));
        // All of a thousand robots with shards of 500.
        assert_eq!(aligned_shard_size(range(0, 999), 1000, 500), Some(500));
        // A middle block 100..199 of 1000: shards of 100.
        assert_eq!(aligned_shard_size(range(100, 199), 1000, 500), Some(100));
        assert!(!aligns(range(23, 44), 45, 10));
    }
}
