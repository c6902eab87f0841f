//! The supervisor of a run on one host: spawns the monitor, the world, the shards, the
//! gateway and the robots, watches them, acts when one dies, shows progress, stops them all
//! and cleans up.

use std::collections::HashMap;
use std::io::{BufRead, BufReader, IsTerminal};
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, mpsc};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rustix::process::{self, Pid, Signal};
use swarm_monitor::{Injected, LauncherReport, RemoteHost, ReportFile};
use swarm_transport::cleanup;
use swarm_wire::RunSpec;
use swarm_wire::control::{self, Control, Fault, Status};
use swarm_wire::spec::Start;

use crate::error::{Error, Result};
use crate::output;
use crate::run::lifecycle::{Action, Event, Lifecycle, Outcome, Role};
use crate::run::plan::Site;
use crate::run::program_output::ProgramOutput;
use crate::run::resources::{self, GroupUsage, ProcessReport};
use crate::run::spawner::{self, Refusal, Spawner};
use crate::signals::StopFlag;

/// What the launcher decides for a run beyond the spec.
#[derive(Debug, Clone)]
pub struct Options {
    /// Seconds to wait for every process to connect.
    pub connect_timeout: Duration,
    /// Start a dead robot again.
    pub restart_robots: bool,
    /// Time between asking a process to stop (SIGTERM) and killing it (SIGKILL).
    pub stop_grace: Duration,
    /// No progress bar.
    pub quiet: bool,
    /// The live view's token, for the monitor (a live view off loopback).
    pub live_token: Option<String>,
}

/// The longest the launcher goes without asking the kernel for children that ended, even
/// without a SIGCHLD (one its parent blocked, or a handler that could not be installed).
const REAP_AT_LEAST_EVERY: Duration = Duration::from_millis(100);

/// How many robots the launcher asks the spawner for before it takes the answer to the
/// first: enough that the spawner forks the next robot while the launcher takes in the
/// last, so that neither waits for the other between robots.
const SPAWN_AHEAD: usize = 16;

/// A flag that SIGCHLD sets; set from the start, so that the first look reaps.
fn child_exit_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(true));
    if let Err(e) = signal_hook::flag::register(signal_hook::consts::SIGCHLD, flag.clone()) {
        tracing::debug!("no SIGCHLD handler ({e}): children are looked for every 0.1 s");
    }
    flag
}

fn describe(status: ExitStatus) -> String {
    match (status.code(), status.signal()) {
        (Some(c), _) => format!("exited with code {c}"),
        (_, Some(s)) => format!("was killed by signal {s}"),
        _ => "ended".into(),
    }
}

/// Starts and supervises what `site` runs on this host, until it ends.
pub fn run_site(spec: &RunSpec, spec_path: &Path, options: &Options, site: Site) -> Result<()> {
    crate::run::machine::raise_open_file_limit();
    spawner::become_subreaper().map_err(Error::failed)?;
    for (run, n) in crate::run::clean::remove_stale_runs(true).0 {
        tracing::info!("removed {n} stale shared-memory files of run {run}");
    }
    let stop = StopFlag::install();
    let mut s = Supervisor::new(spec, spec_path, options, site, &stop).map_err(Error::failed)?;
    // A start-up that fails half-way still goes through the end of a run: what was started
    // is stopped, the shared memory removed and the report says why.
    let started = s.launch();
    s.supervise(started.err())
}

struct Supervisor {
    spec: RunSpec,
    options: Options,
    /// Where the report is (the run's host), or the robots' host's scratch directory.
    out: PathBuf,
    stop: StopFlag,
    pgid: i32,
    /// Every live child of the run by process id (the spawner apart).
    children: HashMap<i32, Role>,
    /// Forks the built-in robots; none if every robot of this host runs a program.
    spawner: Option<Spawner>,
    status: mpsc::Receiver<(Role, Status)>,
    readers: Vec<std::thread::JoinHandle<()>>,
    /// The robot programs' stderr once one was started (`Some(None)`: the pipe could not
    /// be made, and they write to the launcher's).
    program_output: Option<Option<ProgramOutput>>,
    bar: ProgressBar,
    usage: ProcessReport,
    first_spawn: Option<Instant>,
    /// The launcher's CPU seconds at its first spawn.
    cpu_at_first_spawn: f64,
    /// `/dev/shm` before anything of the run was started, to read its shared memory from.
    shm_before: resources::ShmBaseline,
    /// Set by SIGCHLD: a child may have ended since the last [`Supervisor::reap`].
    child_exits: Arc<AtomicBool>,
    last_reap: Instant,
    /// Each shard's stdin, on which it learns which of its robots died.
    shard_control: HashMap<u32, std::process::ChildStdin>,
    /// The gateway's stdin, on which it learns which host's link to cut.
    gateway_control: Option<std::process::ChildStdin>,
    exe: PathBuf,
    /// The run spec every child reads.
    spec_path: PathBuf,
    site: Site,
    /// The robots' hosts behind the gateway, one per remote share: name once it joined,
    /// the tick it was lost.
    remote_hosts: Vec<RemoteHost>,
    /// What the shards rejected, as they told it when they ended.
    rejected: Vec<swarm_monitor::RejectedEstimates>,
    /// Faults injected from the live page, as done.
    injected: Vec<swarm_monitor::Injected>,
    /// Robots an injected fault stopped: the process stopped.
    stopped: HashMap<u32, i32>,
    /// When supervision began (the `at_s` of an injected fault).
    began: Instant,
    /// Hands the status lines of the processes spawned first to `status`; dropped once they
    /// are all started, so the channel ends when their readers do.
    status_tx: Option<mpsc::Sender<(Role, Status)>>,
}

/// Writes `message` on a child's stdin (a shard's, the gateway's), one line, flushed.
fn tell(stdin: &mut std::process::ChildStdin, message: &Control) -> std::io::Result<()> {
    use std::io::Write;
    writeln!(stdin, "{}", control::line(message)).and_then(|()| stdin.flush())
}

impl Supervisor {
    /// The supervisor of a run that has not started yet.
    fn new(
        spec: &RunSpec,
        spec_path: &Path,
        options: &Options,
        site: Site,
        stop: &StopFlag,
    ) -> Result<Self, String> {
        let run = spec.run.clone();
        let robots = spec.robots();
        let ticks = spec.ticks();
        let shards = spec.limits().shards();
        let exe = std::env::current_exe().map_err(|e| format!("locating own binary: {e}"))?;
        let bar = if options.quiet || !std::io::stdout().is_terminal() {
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
        let out = spec_path.parent().unwrap_or(Path::new(".")).to_path_buf();
        tracing::info!(
            "run {run}: {} with {robots} robot processes in {shards} shard{}, {ticks} ticks, seed {}, window {}, out {}",
            spec.scenario.name,
            if shards == 1 { "" } else { "s" },
            spec.seed,
            spec.window,
            out.display()
        );
        let (tx, rx) = mpsc::channel();
        Ok(Self {
            spec: spec.clone(),
            options: Options {
                connect_timeout: options.connect_timeout.max(Duration::from_secs(1)),
                ..options.clone()
            },
            out,
            stop: stop.clone(),
            pgid: 0,
            children: HashMap::new(),
            spawner: None,
            status: rx,
            readers: Vec::new(),
            program_output: None,
            bar,
            usage: ProcessReport {
                run: run.clone(),
                shards,
                shard_size: spec.shard_size,
                ..ProcessReport::default()
            },
            first_spawn: None,
            cpu_at_first_spawn: 0.0,
            shm_before: resources::ShmBaseline::take(
                Path::new("/dev/shm"),
                &swarm_transport::run_prefix(&run),
            ),
            child_exits: child_exit_flag(),
            last_reap: Instant::now(),
            shard_control: HashMap::new(),
            gateway_control: None,
            exe,
            spec_path: spec_path.to_path_buf(),
            remote_hosts: remote_hosts(spec, &site),
            site,
            rejected: Vec::new(),
            injected: Vec::new(),
            stopped: HashMap::new(),
            began: Instant::now(),
            status_tx: Some(tx),
        })
    }

    /// Starts the world, monitor, shards and gateway of this host, waits until each is
    /// ready, then starts the robots. Returns early, without error, once a stop signal
    /// arrived: supervision then ends the run as interrupted.
    fn launch(&mut self) -> Result<(), String> {
        let site = self.site.clone();
        let tx = self.status_tx.take().expect("launched once");
        let mut first = Vec::new();
        if site.main {
            first.extend([Role::Monitor, Role::World]);
        }
        first.extend(site.shards.iter().map(|&k| Role::Shard(k)));
        if self.spec.gateway.is_some() {
            first.push(Role::Gateway);
        }
        let ready = first.len();
        if site.robots.iter().any(|&i| self.forked(i)) {
            let mut cmd = Command::new(&self.exe);
            cmd.args(["spawner", "--spec"])
                .arg(&self.spec_path)
                .args(["--title-room", crate::run::command_line::TITLE_ROOM]);
            self.prepare(&mut cmd, Signal::TERM);
            if site.robots.iter().any(|&i| self.spec.is_sandboxed(i)) {
                self.hand_program_stderr_to(&mut cmd)?;
            }
            let spawner = Spawner::start(cmd)?;
            self.join_group(spawner.pid());
            self.spawner = Some(spawner);
        }
        for role in first {
            if self.stop.is_set() {
                return Ok(());
            }
            self.spawn(role, Some(tx.clone()), Start::Fresh)?;
        }
        drop(tx);
        self.await_ready(ready)?;
        tracing::debug!(
            "world, monitor and shards ready {:.2} s after the first spawn",
            self.first_spawn.map_or(0.0, |t| t.elapsed().as_secs_f64())
        );
        self.spawn_robots(&site.robots)?;
        self.bar.set_message("connecting");
        Ok(())
    }

    /// Starts `robots` until a stop signal arrives: the built-in ones through the spawner,
    /// up to [`SPAWN_AHEAD`] asked for before the answer to the first of them is taken; the
    /// others, and every robot once the spawner has failed, by exec.
    fn spawn_robots(&mut self, robots: &[u32]) -> Result<(), String> {
        for (k, &i) in robots.iter().enumerate() {
            if self.stop.is_set() {
                break;
            }
            if k % 100 == 0 {
                self.bar
                    .set_message(format!("starting robots {k}/{}", robots.len()));
            }
            let forked = self.forked(i);
            if forked
                && self
                    .spawner
                    .as_ref()
                    .is_some_and(|s| s.pending() >= SPAWN_AHEAD)
            {
                self.take_spawner_answer()?;
            }
            match self.spawner.as_mut() {
                Some(spawner) if forked => {
                    if let Err(why) = spawner.request(i, Start::Fresh) {
                        self.give_up_spawner(i, Start::Fresh, why)?;
                    }
                }
                _ => self.spawn(Role::Robot(i), None, Start::Fresh)?,
            }
        }
        // Also after a stop signal: a robot forked and not known would be left running.
        while self.spawner.as_ref().is_some_and(|s| s.pending() > 0) {
            self.take_spawner_answer()?;
        }
        Ok(())
    }

    /// Takes the spawner's answer to its oldest request, if one waits.
    fn take_spawner_answer(&mut self) -> Result<(), String> {
        let Some((robot, answer)) = self.spawner.as_mut().and_then(Spawner::answer) else {
            return Ok(());
        };
        match answer {
            Ok(pid) => {
                self.children.insert(pid, Role::Robot(robot));
                Ok(())
            }
            Err(why) => self.give_up_spawner(robot, Start::Fresh, why),
        }
    }

    /// Ends the spawner, which did not fork robot `robot` (`start`: whether it was a restarted one) for
    /// `why`, and starts by exec that robot and every one asked for and not forked. The
    /// spawner only saves start-up time: without it robots start by exec. One that refused
    /// a robot still answers the requests after it, and those answers are taken first; a
    /// robot it forked and did not report is found among the launcher's children and taken
    /// on; so no robot it forked is started twice.
    fn give_up_spawner(&mut self, robot: u32, start: Start, why: Refusal) -> Result<(), String> {
        tracing::warn!("{why}; built-in robots are started by exec from now on");
        let mut unforked = vec![(robot, start)];
        if let Some(mut spawner) = self.spawner.take() {
            let mut answering = matches!(why, Refusal::Refused(_));
            while answering && let Some((robot, answer)) = spawner.answer() {
                match answer {
                    Ok(pid) => {
                        self.children.insert(pid, Role::Robot(robot));
                    }
                    Err(why) => {
                        tracing::debug!("{why}");
                        unforked.push((robot, Start::Fresh));
                        answering = matches!(why, Refusal::Refused(_));
                    }
                }
            }
            unforked.extend(
                spawner
                    .take_pending()
                    .into_iter()
                    .map(|r| (r, Start::Fresh)),
            );
            spawner.abandon();
            let left = spawner::left_behind(|pid| self.children.contains_key(&pid));
            let mut killed = left.killed;
            for (robot, pid) in left.robots {
                if let Some(at) = unforked.iter().position(|&(r, _)| r == robot) {
                    tracing::debug!("robot {robot}: forked as {pid} and not reported; taken on");
                    unforked.swap_remove(at);
                    self.children.insert(pid, Role::Robot(robot));
                } else {
                    // A robot that has a process already.
                    spawner::kill(pid);
                    killed += 1;
                }
            }
            if killed > 0 {
                tracing::debug!("killed {killed} processes the spawner left");
                // A killed robot may hold its place in its one-to-one services already.
                cleanup::remove_dead_nodes(&self.spec.run).map_err(|e| e.to_string())?;
            }
            unforked.sort_unstable();
        }
        for (robot, start) in unforked {
            self.spawn(Role::Robot(robot), None, start)?;
        }
        Ok(())
    }

    /// Starts the process of `role` (`start`: fresh or restarted); its status lines go to
    /// `status`, if given.
    fn spawn(
        &mut self,
        role: Role,
        status: Option<mpsc::Sender<(Role, Status)>>,
        start: Start,
    ) -> Result<(), String> {
        let program = match role {
            Role::Robot(i) => self.spec.program_of(i).cloned(),
            _ => None,
        };
        if let Role::Robot(i) = role
            && self.forked(i)
        {
            let Some(spawner) = self.spawner.as_mut() else {
                if self.spec.is_sandboxed(i) {
                    return Err(format!(
                        "robot {i}: sandboxed robot programs are started by the robot spawner,                          which is gone"
                    ));
                }
                return self.exec_robot(role, start, program);
            };
            return match spawner.spawn(i, start) {
                Ok(pid) => {
                    self.children.insert(pid, role);
                    Ok(())
                }
                Err(why) => self.give_up_spawner(i, start, why),
            };
        }
        self.exec_child(role, status, start, program)
    }

    /// Whether robot `robot` is forked by the spawner: built-in robots, and robot programs
    /// in their sandbox.
    fn forked(&self, robot: u32) -> bool {
        self.spec.program_of(robot).is_none() || self.spec.is_sandboxed(robot)
    }

    /// Hands the robot programs' stderr to the spawner as its descriptor 3.
    fn hand_program_stderr_to(&mut self, cmd: &mut Command) -> Result<(), String> {
        let output = self
            .program_output
            .get_or_insert_with(|| ProgramOutput::start().ok())
            .as_ref()
            .ok_or("the robot programs' stderr pipe could not be made")?;
        let fd = output
            .raw_writer()
            .map_err(|e| format!("the robot programs' stderr: {e}"))?;
        // SAFETY: dup2 is async-signal-safe; the descriptor stays open in the launcher.
        unsafe {
            cmd.pre_exec(move || {
                if libc::dup2(fd, 3) < 0 {
                    return Err(std::io::Error::last_os_error());
                }
                Ok(())
            });
        }
        Ok(())
    }

    /// Starts the process of `role` by exec: every role but the forked robots.
    fn exec_robot(
        &mut self,
        role: Role,
        start: Start,
        program: Option<swarm_wire::spec::RobotProgram>,
    ) -> Result<(), String> {
        let status: Option<mpsc::Sender<(Role, Status)>> = None;
        self.exec_child(role, status, start, program)
    }

    fn exec_child(
        &mut self,
        role: Role,
        status: Option<mpsc::Sender<(Role, Status)>>,
        start: Start,
        program: Option<swarm_wire::spec::RobotProgram>,
    ) -> Result<(), String> {
        let mut cmd = match (&program, role) {
            (Some(program), Role::Robot(i)) => self.external_robot(&program.command, i, start),
            _ => {
                let mut cmd = Command::new(&self.exe);
                cmd.args(crate::run::command_line::child_args(
                    role,
                    &self.spec_path,
                    start,
                ));
                if let (Role::Monitor, Some(token)) = (role, &self.options.live_token) {
                    cmd.env(crate::process::live::LIVE_TOKEN, token);
                }
                cmd
            }
        };
        // A program of the user's may ignore SIGTERM: it dies with the launcher by SIGKILL.
        // The monitor learns of the launcher's death by a signal the launcher never sends
        // it (SIGHUP), so that its report can say the run ended without its launcher.
        let death_signal = match (&program, role) {
            (Some(_), _) => Signal::KILL,
            (None, Role::Monitor) => Signal::HUP,
            (None, _) => Signal::TERM,
        };
        cmd
            // A shard reads the names of dead robots of its group on its stdin, the
            // gateway which host's link to cut.
            .stdin(if matches!(role, Role::Shard(_) | Role::Gateway) {
                Stdio::piped()
            } else {
                Stdio::null()
            })
            .stdout(if status.is_some() {
                Stdio::piped()
            } else {
                Stdio::null()
            })
            .stderr(match &program {
                Some(_) => self.program_stderr(),
                None => Stdio::inherit(),
            });
        self.prepare(&mut cmd, death_signal);
        let mut child = cmd.spawn().map_err(|e| match &program {
            Some(p) => format!("starting {role} as `{}`: {e}", p.label()),
            None => format!("spawning {role}: {e}"),
        })?;
        let pid = child.id() as i32;
        self.join_group(pid);
        match (role, child.stdin.take()) {
            (Role::Shard(k), Some(stdin)) => {
                self.shard_control.insert(k, stdin);
            }
            (Role::Gateway, Some(stdin)) => self.gateway_control = Some(stdin),
            _ => {}
        }
        if let (Some(tx), Some(stdout)) = (status, child.stdout.take()) {
            self.readers.push(std::thread::spawn(move || {
                for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                    if let Some(s) = control::parse::<Status>(&line)
                        && tx.send((role, s)).is_err()
                    {
                        break;
                    }
                }
            }));
        }
        // Reaped by process id (`reap`); the handle is not needed.
        drop(child);
        self.children.insert(pid, role);
        Ok(())
    }

    /// The stderr for a robot program: the pipe the launcher copies to its own
    /// ([`ProgramOutput`]), or, if that cannot be had, the launcher's stderr itself.
    fn program_stderr(&mut self) -> Stdio {
        self.program_output
            .get_or_insert_with(|| {
                ProgramOutput::start()
                    .map_err(|e| {
                        tracing::warn!(
                            "robot programs write to the launcher's stderr directly: {e}"
                        )
                    })
                    .ok()
            })
            .as_ref()
            .and_then(|output| output.stderr().ok())
            .unwrap_or_else(Stdio::inherit)
    }

    /// Makes the first child's process group the run's.
    fn join_group(&mut self, pid: i32) {
        if self.pgid == 0 {
            self.pgid = pid;
        }
    }

    /// What every child of the run gets between fork and exec: default signal handlers, the
    /// run's process group, `death_signal` when the launcher dies, no inherited descriptor
    /// but stdio. The first child's process id becomes the run's process group, and the
    /// first child's start the start of the run's start-up.
    fn prepare(&mut self, cmd: &mut Command, death_signal: Signal) {
        if self.first_spawn.is_none() {
            self.first_spawn = Some(Instant::now());
            self.cpu_at_first_spawn = resources::cpu_s(std::process::id() as i32).unwrap_or(0.0);
        }
        let pgid = Pid::from_raw(self.pgid);
        let parent = Pid::from_raw(std::process::id() as i32);
        // SAFETY: only async-signal-safe calls between fork and exec (rustix's are plain
        // system calls; `_exit` and `close_range` are libc's, both async-signal-safe).
        unsafe {
            cmd.pre_exec(move || {
                // The launcher's handlers are inherited until exec: a parent-death signal
                // arriving now must kill the child, not set a flag in its copy of them.
                for signal in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
                    libc::signal(signal, libc::SIG_DFL);
                }
                // One process group for the whole run, so one signal reaches every child,
                // and none of them gets the terminal's Ctrl-C directly.
                let _ = process::setpgid(None, pgid);
                // Die with the launcher, even if it is SIGKILLed.
                let _ = process::set_parent_process_death_signal(Some(death_signal));
                if process::getppid() != parent {
                    libc::_exit(1);
                }
                // Nothing but stdio is inherited (the launcher may hold iceoryx2 files
                // after cleaning up a dead robot): every other descriptor closes at exec.
                // Marked, not closed now, so that std's own pipe still reports a failed
                // exec (a robot program that does not exist) to the launcher.
                const CLOSE_RANGE_CLOEXEC: u32 = 4;
                libc::syscall(libc::SYS_close_range, 3u32, u32::MAX, CLOSE_RANGE_CLOEXEC);
                Ok(())
            });
        }
    }

    /// Reaps every child that has exited, adding its CPU time to its group; returns the
    /// ones that ended now. It asks the kernel only once a SIGCHLD came since it last did,
    /// or [`REAP_AT_LEAST_EVERY`] has passed: each `wait4` walks the launcher's whole list
    /// of children, thousands of them, and the supervisor loop turns once per status line
    /// (every tick the monitor completes).
    fn reap(&mut self) -> Vec<(Role, ExitStatus, i32)> {
        let signalled = self.child_exits.swap(false, Ordering::SeqCst);
        if !signalled && self.last_reap.elapsed() < REAP_AT_LEAST_EVERY {
            return Vec::new();
        }
        self.last_reap = Instant::now();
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
            if let Some(role) = self.children.remove(&pid) {
                let cpu = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
                self.group(role).cpu_s_total += cpu(usage.ru_utime) + cpu(usage.ru_stime);
                ended.push((role, ExitStatus::from_raw(raw), pid));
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

    /// CPU seconds spent so far by the launcher since its first spawn, the spawner and every
    /// live child.
    fn startup_cpu_s(&self) -> f64 {
        let launcher =
            resources::cpu_s(std::process::id() as i32).unwrap_or(0.0) - self.cpu_at_first_spawn;
        let spawner = self.spawner.as_ref().map(Spawner::pid);
        let children: f64 = self
            .children
            .keys()
            .copied()
            .chain(spawner)
            .filter_map(resources::cpu_s)
            .sum();
        launcher + children
    }

    /// Samples CPU of every live child; memory, files and maps of every one but the robots,
    /// of which an evenly spread [`resources::ROBOTS_READ`] are read; and the run's shared
    /// memory. All of it while the run still goes: a short run of thousands of robots can
    /// be over within a second or two.
    fn sample_resources(&mut self, tick: u32) {
        let (mut robots, others): (Vec<_>, Vec<_>) = self
            .children
            .iter()
            .map(|(p, r)| (*p, *r))
            .partition(|(_, role)| matches!(role, Role::Robot(_)));
        // In index order, so that those read are spread over the swarm.
        robots.sort_by_key(|(_, role)| match role {
            Role::Robot(i) => *i,
            _ => 0,
        });
        // CPU first, in one quick pass, so that it is read close to tick `tick`.
        for &(pid, role) in others.iter().chain(&robots) {
            let group = self.group(role);
            group.cpu_s_at_sample += resources::cpu_s(pid).unwrap_or(0.0);
            group.alive += 1;
        }
        let read =
            resources::evenly_spread(robots.len(), resources::ROBOTS_READ).map(|i| robots[i]);
        for (pid, role) in others.into_iter().chain(read) {
            self.group(role).add_sample(pid);
        }
        self.usage.shm_bytes = self.shm_before.run_bytes();
        self.usage.sample_tick = tick;
    }

    fn await_ready(&mut self, processes: usize) -> Result<(), String> {
        let deadline = Instant::now() + self.options.connect_timeout;
        let mut ready = 0;
        while ready < processes {
            if let Some((role, status, _)) = self.reap().first() {
                return Err(format!("{role} {} during start-up", describe(*status)));
            }
            if self.stop.is_set() {
                return Ok(());
            }
            if Instant::now() > deadline {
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

    fn signal_all(&self, signal: Signal) {
        if let Some(group) = Pid::from_raw(self.pgid) {
            let _ = process::kill_process_group(group, signal);
        }
        for pid in self.children.keys().filter_map(|p| Pid::from_raw(*p)) {
            let _ = process::kill_process(pid, signal);
        }
    }

    /// The command of a robot that runs a program of the user's: the program, its
    /// arguments, and the robot protocol's environment (`docs/robot-protocol.md`).
    fn external_robot(&self, command: &[String], robot: u32, start: Start) -> Command {
        use swarm_wire::spec::env;
        let dir = self.spec_path.parent().unwrap_or(Path::new("."));
        let mut cmd = Command::new(&command[0]);
        cmd.args(&command[1..])
            .env(env::RUN, &self.spec.run)
            .env(env::ROBOT, robot.to_string())
            .env(env::SPEC, &self.spec_path)
            .env(env::MODEL, dir.join(swarm_wire::spec::MODEL_FILE))
            .env(env::IOX_ROOT, swarm_transport::run_root(&self.spec.run))
            .env(env::IOX_PREFIX, swarm_transport::run_prefix(&self.spec.run))
            .env(env::JOIN, start.env_value());
        cmd
    }

    /// Ctrl-Z (SIGTSTP) reached the launcher, whose children are in a process group of
    /// their own: stops them, stops itself, and when continued (`fg`, SIGCONT) continues
    /// them. Their deadlines count only time they ran, so none expires for the pause.
    fn suspend_with_children(&self) {
        tracing::info!("suspended with every process of the run; `fg` continues it");
        self.signal_all(Signal::STOP);
        let _ = process::kill_process(process::getpid(), Signal::STOP);
        self.signal_all(Signal::CONT);
        tracing::info!("continued");
    }

    /// Asks every child to stop, kills what is left after the grace period, reaps all.
    fn shut_down(&mut self) {
        if self.children.is_empty() {
            return;
        }
        self.signal_all(Signal::TERM);
        // A stopped process acts on SIGTERM only once it runs again.
        self.signal_all(Signal::CONT);
        let deadline = Instant::now() + self.options.stop_grace;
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
            self.signal_all(Signal::KILL);
            while !self.children.is_empty() {
                self.reap();
                std::thread::sleep(Duration::from_millis(5));
            }
        }
    }

    /// Ends every process left that the launcher did not start itself: what a robot program
    /// left behind outside the run's process group (a `setsid` child, a daemon), which no
    /// signal to the group reaches. The launcher is the child subreaper of everything it
    /// started, so such a process is its child once the process that forked it is gone;
    /// SIGTERM, then SIGKILL after the stop grace, until none is left (a stray's own
    /// children become the launcher's as it dies).
    fn end_strays(&mut self) {
        let strays = || -> Vec<i32> { spawner::live_children().iter().map(|p| p.pid).collect() };
        let mut left = strays();
        if left.is_empty() {
            return;
        }
        tracing::warn!(
            "{} processes that robot programs started are still running after the robot that \
             started them (one that ignores SIGTERM, a daemon, a session of its own); stopping \
             them",
            left.len()
        );
        let started = Instant::now();
        // Each is asked once to stop; past the grace, whatever is left is killed.
        let mut asked = std::collections::HashSet::new();
        while !left.is_empty() {
            let elapsed = started.elapsed();
            if elapsed > self.options.stop_grace * 2 + Duration::from_secs(1) {
                tracing::warn!("{} of them could not be stopped", left.len());
                return;
            }
            for pid in left.iter().filter_map(|&p| Pid::from_raw(p)) {
                if elapsed > self.options.stop_grace {
                    let _ = process::kill_process(pid, Signal::KILL);
                } else if asked.insert(pid) {
                    let _ = process::kill_process(pid, Signal::TERM);
                    let _ = process::kill_process(pid, Signal::CONT);
                }
            }
            std::thread::sleep(Duration::from_millis(10));
            self.reap();
            left = strays();
        }
    }

    /// Starts robot `robot` again. Its dead process still holds its place in its one-to-one
    /// services, so that place is released first (iceoryx2's dead-node clean-up); the new
    /// process joins at the first tick it is sent.
    fn restart_robot(&mut self, robot: u32) -> Result<(), String> {
        let nodes = if self.spec.is_sandboxed(robot) {
            cleanup::remove_dead_nodes_of_robot(&self.spec.run, robot)
        } else {
            cleanup::remove_dead_nodes(&self.spec.run)
        }
        .map_err(|e| e.to_string())?;
        tracing::debug!("robot {robot}: before its restart, nodes {nodes:?}");
        self.spawn(Role::Robot(robot), None, Start::Rejoin)
    }

    /// Tells robot `robot`'s shard that its process is gone.
    fn report_dead_robot(&mut self, robot: u32, pid: i32) {
        let shard = self.spec.limits().shard_of(robot);
        let dead = Control::RobotDead {
            robot,
            pid: pid as u32,
        };
        if let Some(stdin) = self.shard_control.get_mut(&shard)
            && let Err(e) = tell(stdin, &dead)
        {
            // A shard that has ended (every tick in; or dead, which the launcher sees
            // for itself) has no one left to stand in for.
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                self.shard_control.remove(&shard);
            } else {
                tracing::warn!("telling shard {shard} that robot {robot} is gone: {e}");
            }
        }
    }

    /// Marks the report failed; when the monitor could not write one (it died), writes what
    /// the launcher knows instead, so a failed run always leaves `report.json` with
    /// `complete: false` and the reason.
    fn ensure_report(&self, failure: &str, last_tick: u32) {
        // A monitor that died mid-row leaves a torn last row; the trace ends at a row.
        let trace = self.out.join(output::TRACE);
        if trace.exists()
            && let Ok(cut) = swarm_monitor::truncate_to_last_row(&trace)
            && cut > 0
        {
            tracing::warn!("{}: cut a torn last row ({cut} bytes)", trace.display());
        }
        let mut report = match ReportFile::read(&self.out) {
            Some(report) => report,
            None if self.out.join(output::REPORT).exists() => {
                tracing::warn!(
                    "{} is not a report this swarm can read; leaving it as it is",
                    self.out.join(output::REPORT).display()
                );
                return;
            }
            None => ReportFile::Launcher(LauncherReport {
                run: self.spec.run.clone(),
                scenario: self.spec.scenario.name.clone(),
                robots: self.spec.robots(),
                ticks: self.spec.ticks(),
                seed: self.spec.seed,
                complete: false,
                failure: String::new(),
                written_by: "launcher (the monitor left no report)".into(),
                ticks_completed: last_tick,
                remote_hosts: Vec::new(),
                injected: self.injected.clone(),
                rejected: Vec::new(),
            }),
        };
        report.set_failure(failure);
        if let Err(e) = report.write(&self.out) {
            tracing::error!("writing {}: {e}", self.out.join(output::REPORT).display());
        }
    }

    /// Reads the report the monitor left, lets `amend` add what the launcher knows, and
    /// writes it back (nothing if there is no report to amend).
    fn amend_report(&self, amend: impl FnOnce(&mut ReportFile)) {
        let Some(mut report) = ReportFile::read(&self.out) else {
            return;
        };
        amend(&mut report);
        if let Err(e) = report.write(&self.out) {
            tracing::error!("writing {}: {e}", self.out.join(output::REPORT).display());
        }
    }

    /// Adds `rejected` to the report: every estimate the shards rejected, per robot and
    /// reason.
    fn note_rejected(&mut self) {
        let mut rejected = std::mem::take(&mut self.rejected);
        rejected.sort_by(|a, b| (a.robot, &a.reason).cmp(&(b.robot, &b.reason)));
        self.amend_report(|r| r.set_rejected(rejected));
    }

    /// Adds `remote_hosts` to the report: the robots' host, whether it joined, and the tick
    /// from which it was lost.
    fn note_remote_host(&self) {
        self.amend_report(|r| r.set_remote_hosts(self.remote_hosts.clone()));
    }

    /// Does `fault` from the live page: to a robot's process the signal a shell would send
    /// (`kill -KILL`, `kill -STOP`), to a robots' host's link a cut by the run's gateway;
    /// what follows is counted as it would be.
    fn inject(&mut self, fault: Fault, tick: u32) {
        let (pid, outcome) = match fault {
            Fault::Kill { robot } => self.signal_robot(robot, Signal::KILL),
            Fault::Stop { robot, .. } => self.signal_robot(robot, Signal::STOP),
            Fault::CutHost { share } => (None, self.cut_host(share)),
        };
        tracing::warn!("injected from the live page at tick {tick}: {fault} ({outcome})");
        let (kind, stop_s, share) = match fault {
            Fault::Kill { .. } => ("kill", None, None),
            Fault::Stop { ms, .. } => ("stop", Some(f64::from(ms) / 1000.0), None),
            Fault::CutHost { share } => ("cut-host", None, Some(share)),
        };
        self.injected.push(Injected {
            what: fault.to_string(),
            kind: kind.into(),
            robot: fault.robot(),
            share,
            stop_s,
            tick,
            at_s: self.began.elapsed().as_secs_f64(),
            pid,
            outcome,
        });
    }

    /// Sends robot `robot`'s process `signal`: the process, and what came of it.
    fn signal_robot(&mut self, robot: u32, signal: Signal) -> (Option<i32>, String) {
        let pid = self
            .children
            .iter()
            .find(|(_, role)| **role == Role::Robot(robot))
            .map(|(pid, _)| *pid);
        let outcome = match pid.and_then(Pid::from_raw) {
            None => "not done: the robot has no process of this launcher (it ended, or runs \
                     on a robots' host)"
                .to_string(),
            Some(p) => match process::kill_process(p, signal) {
                Ok(()) => {
                    if signal == Signal::STOP {
                        self.stopped.insert(robot, p.as_raw_nonzero().get());
                    }
                    Injected::SIGNALLED.to_string()
                }
                Err(e) => format!("not done: {e}"),
            },
        };
        (pid, outcome)
    }

    /// Tells the run's gateway to cut the link of the robots' host of share `share`.
    fn cut_host(&mut self, share: u32) -> String {
        let Some(stdin) = self.gateway_control.as_mut() else {
            return "not done: this run has no gateway of its own".into();
        };
        match tell(stdin, &Control::CutHost { share }) {
            Ok(()) => Injected::SIGNALLED.to_string(),
            Err(e) => format!("not done: the gateway did not take it: {e}"),
        }
    }

    /// Adds `injected` to the report: the faults done from the live page.
    fn note_injected(&self) {
        self.amend_report(|r| r.set_injected(self.injected.clone()));
    }

    /// Does what the lifecycle decided.
    fn apply(&mut self, action: Action) {
        match action {
            Action::ReportDeadRobot { robot, pid } => self.report_dead_robot(robot, pid),
            Action::RestartRobot { robot, .. } => {
                if let Err(e) = self.restart_robot(robot) {
                    tracing::error!("restarting robot {robot}: {e}");
                }
            }
            Action::Connecting { robots, of } => {
                self.bar.set_message(format!("connecting {robots}/{of}"));
            }
            Action::Connected { robots } => {
                self.bar.set_message("running");
                self.usage.startup_s = self.first_spawn.map_or(0.0, |t| t.elapsed().as_secs_f64());
                self.usage.startup_cpu_s = self.startup_cpu_s();
                tracing::info!(
                    "{robots} robots connected {:.2} s after the first process was spawned",
                    self.usage.startup_s
                );
            }
            Action::Progress { tick } => self.bar.set_position(u64::from(tick)),
            Action::SampleResources { tick } => self.sample_resources(tick),
            Action::HostJoined { name, share } => {
                if let Some(host) = self.remote_hosts.get_mut(share as usize) {
                    tracing::info!("robots' host {name} (robots {}) joined", host.robots);
                    host.host = Some(name);
                    host.joined = true;
                }
            }
            Action::HostLost { share, tick } => {
                if let Some(host) = self.remote_hosts.get_mut(share as usize) {
                    host.lost_from_tick = Some(tick);
                }
            }
            Action::Inject { fault, tick } => self.inject(fault, tick),
            Action::Continue { robot } => {
                if let Some(pid) = self.stopped.remove(&robot)
                    && self.children.contains_key(&pid)
                    && let Some(pid) = Pid::from_raw(pid)
                {
                    let _ = process::kill_process(pid, Signal::CONT);
                    tracing::info!("robot {robot}: continued after its injected stop");
                }
            }
            Action::Warn(message) => tracing::warn!("{message}"),
            Action::Rejected {
                robot,
                reason,
                count,
            } => self.rejected.push(swarm_monitor::RejectedEstimates {
                robot,
                reason: reason.to_string(),
                count,
            }),
            Action::HostRejected {
                share,
                reason,
                count,
            } => {
                if let Some(host) = self.remote_hosts.get_mut(share as usize) {
                    *host.rejected.entry(reason).or_default() += count;
                }
            }
            Action::HostRobotsRejected {
                share,
                reason,
                count,
            } => {
                if let Some(host) = self.remote_hosts.get_mut(share as usize) {
                    *host.robots_rejected.entry(reason.to_string()).or_default() += count;
                }
            }
        }
    }

    /// Watches the run until it ends (`startup_failure`: it could not even start), then
    /// stops every process, cleans up and says how it went.
    fn supervise(&mut self, startup_failure: Option<String>) -> Result<()> {
        let mut life = Lifecycle::new(
            self.site.main,
            self.spec.ticks(),
            self.options.connect_timeout,
            self.options.restart_robots,
            self.site.stop_on_host_loss,
            &self
                .remote_hosts
                .iter()
                .map(|h| h.robots.clone())
                .collect::<Vec<_>>(),
        );
        if self.site.main && self.remote_hosts.is_empty() {
            life = life.with_every_robot_here(self.site.robots.len() as u32);
        }
        if let Some(why) = startup_failure {
            life.fail(why);
        }
        self.watch(&mut life);
        let mut outcome = life.outcome().cloned().unwrap_or(Outcome::Completed);
        // Looked at before the run's files are removed, which frees the room again.
        if let (Outcome::Failed(why), Some(note)) =
            (&mut outcome, crate::run::machine::shm_full_note())
        {
            why.push_str(&note);
        }
        let last_tick = life.last_tick();
        self.end_processes(&mut life, &outcome);
        let lead_done = life.lead_done();
        self.clean_up();
        self.conclude(outcome, lead_done, last_tick)
    }

    /// Feeds the lifecycle what happens (signals, exits, status lines, time) and carries
    /// out what it asks, until it names an outcome or every process has exited.
    fn watch(&mut self, life: &mut Lifecycle) {
        let started = Instant::now();
        let suspend = crate::signals::SuspendFlag::install();
        while life.outcome().is_none() {
            if suspend.take() {
                self.suspend_with_children();
            }
            if self.children.is_empty() && self.stop.signal().is_none() {
                // Every process has exited, but their last status lines (the monitor's
                // `done`) may still be in the reader threads: take them in first, or a
                // loaded machine turns a finished run into "ended without finishing".
                for reader in self.readers.drain(..) {
                    let _ = reader.join();
                }
                while let Ok((role, status)) = self.status.try_recv() {
                    for action in life.on(Event::Status(role, status), started.elapsed()) {
                        self.apply(action);
                    }
                }
                life.all_exited();
                break;
            }
            // A stop signal goes first: when the whole run was signalled at once (`pkill
            // swarm`, a service manager stopping its control group), the robots that died
            // of it are part of the stop, not robots lost from a run that goes on.
            let mut events: Vec<Event> =
                self.stop.signal().map(Event::Signal).into_iter().collect();
            events.extend(
                self.reap()
                    .into_iter()
                    .map(|(role, status, pid)| Event::Exited {
                        role,
                        pid,
                        success: status.success(),
                        how: describe(status),
                    }),
            );
            if events.is_empty() {
                let wait = Duration::from_millis(50);
                events.push(match self.status.recv_timeout(wait) {
                    Ok((role, status)) => Event::Status(role, status),
                    Err(mpsc::RecvTimeoutError::Timeout) => Event::Idle,
                    // No process with a status line is left: nothing to wait on but time.
                    Err(mpsc::RecvTimeoutError::Disconnected) => {
                        std::thread::sleep(wait);
                        Event::Idle
                    }
                });
            }
            for event in events {
                for action in life.on(event, started.elapsed()) {
                    self.apply(action);
                }
            }
        }
    }

    /// Stops what is left of the run's processes and takes in their last words.
    fn end_processes(&mut self, life: &mut Lifecycle, outcome: &Outcome) {
        self.bar.finish_and_clear();
        self.shut_down();
        if let Some(spawner) = self.spawner.take() {
            spawner.finish();
        }
        self.end_strays();
        if let Some(Some(output)) = self.program_output.take() {
            let dropped = output.finish(Duration::from_secs(1));
            if dropped > 0 {
                tracing::warn!(
                    "{dropped} bytes that robot programs wrote to stderr were dropped: the \
                     launcher's stderr was closed or did not take them"
                );
            }
        }
        // The readers end at the children's EOF; then every status line is in the channel,
        // and those written while the run was stopping still count (the monitor's `done`,
        // the robots' host coming or going).
        for reader in self.readers.drain(..) {
            let _ = reader.join();
        }
        while let Ok((role, status)) = self.status.try_recv() {
            for action in life.on_late_status(role, status) {
                self.apply(action);
            }
        }
        let unnamed = life.unnamed_robot_warnings();
        if unnamed > 0 {
            // A complete report has every robot lost; a partial one only those of the
            // ticks it completed.
            let listed = if *outcome == Outcome::Completed {
                "; report.json lists every robot lost"
            } else {
                ""
            };
            tracing::warn!(
                "and {unnamed} more robots ended or were restarted (the first {} are named \
                 above{listed})",
                crate::repeated::NAMED
            );
        }
    }

    /// Removes the run's shared memory and task groups and writes `processes.json`.
    fn clean_up(&mut self) {
        let run = &self.spec.run;
        if let Err(e) = cleanup::remove_run(run) {
            tracing::warn!("cleaning shared memory of run {run}: {e}");
        }
        crate::sandbox::remove_task_groups(run);
        self.usage.robot_pss_kib_mean = self.usage.robot.pss_kib_mean();
        let usage = serde_json::to_string_pretty(&self.usage).expect("usage serialises");
        if let Err(e) =
            output::write_atomic(&self.out.join("processes.json"), (usage + "\n").as_bytes())
        {
            tracing::warn!("writing processes.json: {e}");
        }
        let left = cleanup::run_files(&self.spec.run);
        if !left.is_empty() {
            tracing::warn!(
                "{} shared-memory files of run {} remain",
                left.len(),
                self.spec.run
            );
        }
    }

    /// Completes the report and says how the run ended.
    fn conclude(&mut self, outcome: Outcome, lead_done: bool, last_tick: u32) -> Result<()> {
        if self.spec.gateway.is_some() && self.site.main {
            self.note_remote_host();
        }
        if !self.rejected.is_empty() && self.site.main {
            self.note_rejected();
        }
        if !self.injected.is_empty() {
            self.note_injected();
        }
        match outcome {
            Outcome::Interrupted(sig) => {
                self.ensure_report(&format!("interrupted by signal {sig}"), last_tick);
                return Err(Error::Interrupted(sig));
            }
            Outcome::Failed(f) => {
                self.ensure_report(&f, last_tick);
                return Err(Error::RunFailed(f));
            }
            Outcome::HostsMissing(f) => {
                // The hosts the run was told to wait for never came: the input's fault.
                self.ensure_report(&f, last_tick);
                return Err(Error::bad_input(format!("run failed: {f}")));
            }
            Outcome::Completed if !lead_done => {
                return Err(Error::RunFailed(
                    "the monitor ended without finishing its report".into(),
                ));
            }
            Outcome::Completed => {}
        }
        tracing::info!("output in {}", self.out.display());
        Ok(())
    }
}

/// The report's `remote_hosts` before any joined: one per remote share of the run's host.
fn remote_hosts(spec: &RunSpec, site: &Site) -> Vec<RemoteHost> {
    match (&spec.gateway, site.main) {
        (Some(gateway), true) => gateway
            .hosts
            .iter()
            .map(|share| RemoteHost {
                host: None,
                robots: share.robots.to_string(),
                joined: false,
                lost_from_tick: None,
                rejected: Default::default(),
                robots_rejected: Default::default(),
            })
            .collect(),
        _ => Vec::new(),
    }
}
