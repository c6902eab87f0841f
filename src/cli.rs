//! Command-line interface.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use swarm_config::Estimator;
use swarm_wire::settings::MAX_WINDOW;
use swarm_wire::spec::IndexRange;

#[derive(Debug, Parser)]
#[command(
    name = "swarm",
    version,
    about = "Robots that localize themselves from collisions alone, one OS process per robot",
    long_about = "Runs a swarm whose robots each estimate which cell they are in from a single \
                  collision bit per tick. With no subcommand, `swarm` runs the default scenario \
                  (ring10, 45 robot processes)."
)]
pub struct Cli {
    /// Log filter for this process and the ones it spawns (e.g. `info`, `swarm=debug`);
    /// defaults to RUST_LOG, else `info`.
    #[arg(long, global = true)]
    pub log_level: Option<String>,
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a scenario: a world, a monitor and one process per robot (or all in one process).
    Run(Box<RunArgs>),
    /// Fig. 3: Monte Carlo collision rate against the Poisson model.
    Collide(CollideArgs),
    /// Stress test: N robot processes over iceoryx2 against in-process, Unix sockets and
    /// the machine's futex wake-up limit.
    Bench(BenchArgs),
    /// The estimators side by side over many seeds, and the cost of sensor noise, with
    /// one multi-process run per estimator showing the same trace as in-process.
    Compare(CompareArgs),
    /// Measure a walk scenario's Markov chain and collision rates; writes its model file.
    Calibrate(CalibrateArgs),
    /// Remove shared memory left behind by runs whose processes are gone.
    Clean(CleanArgs),
    /// Replay a finished run in the browser: the live view's page over the run's files.
    View(ViewArgs),
    /// Attach robots on this machine to a run started elsewhere with `swarm run --listen`
    /// (needs the `zenoh` feature).
    Host(HostArgs),
    /// [process] The bridge between this host's shared memory and the zenoh link (spawned
    /// by `swarm run --listen` and `swarm host`; needs the `zenoh` feature).
    #[command(hide = true)]
    Gateway(ProcessArgs),
    /// [process] The world of a run (spawned by `swarm run`).
    #[command(hide = true)]
    World(ProcessArgs),
    /// [process] One robot of a run (spawned by `swarm run`).
    #[command(hide = true)]
    Robot(RobotArgs),
    /// [process] The monitor of a run (spawned by `swarm run`).
    #[command(hide = true)]
    Monitor(ProcessArgs),
    /// [process] A shard relaying for a group of robots (spawned by `swarm run`).
    #[command(hide = true)]
    Shard(ShardArgs),
    /// [process] Forks the run's built-in robots without exec, from a process that has
    /// read the spec once (spawned by `swarm run`).
    #[command(hide = true)]
    Spawner(SpawnerArgs),
    /// [process] Tries every step of a robot program's sandbox once (spawned by `swarm
    /// run` before it starts robot programs).
    #[command(hide = true)]
    SandboxProbe,
    /// [process] What the sandbox's seccomp filters add to a system call (run by `swarm
    /// bench` beside its robot-program rows): prints nanoseconds without and with them.
    #[command(hide = true)]
    SeccompCost,
    /// [process] The iceoryx2 event floor of `swarm bench`: forked robots woken through
    /// events only; prints robot updates per second, start-up seconds and start-up CPU
    /// seconds.
    #[command(hide = true)]
    EventFloor(EventFloorArgs),
}

#[derive(Debug, Args, Clone)]
pub struct EventFloorArgs {
    /// Robot processes.
    #[arg(long)]
    pub robots: u32,
    /// Lockstep ticks.
    #[arg(long)]
    pub ticks: u32,
    /// Also send each robot its observation as a publish-subscribe sample.
    #[arg(long)]
    pub observation_samples: bool,
    /// Also have each robot send an estimate sample before it answers.
    #[arg(long)]
    pub estimate_samples: bool,
    /// Also have each robot hold an observation subscriber that nothing is sent on (with
    /// `--estimate-blackboard`: the four ports a runtime robot held in lockstep before it
    /// opened its subscriber only when its shard asks).
    #[arg(long)]
    pub observation_port: bool,
    /// Also have each robot write its estimate into a blackboard of its own before it
    /// answers (the estimate without a sample, as the runtime's robots do in lockstep).
    #[arg(long)]
    pub estimate_blackboard: bool,
    /// Also carry the runtime's traffic around its robots (with `--estimate-blackboard`):
    /// each shard gets its robots' bits as one sample before it wakes them, and hands the
    /// coordinator one sample of their estimates once all have answered, as a runtime
    /// shard does with the world and the monitor.
    #[arg(long, requires = "estimate_blackboard")]
    pub batches: bool,
    /// Also have each robot run the runtime's filter on the bit its wake-up carries and
    /// answer with that estimate (ring10's model at `--robots` with its density kept, the
    /// bench's lockstep scenario).
    #[arg(long)]
    pub filter: bool,
    /// Split the robots into shards of this many, each woken by a process of its own (0:
    /// one process wakes them all).
    #[arg(long, default_value_t = 0)]
    pub shard_size: u32,
    /// Run namespace of its iceoryx2 files (default: a new one), removed at the end.
    #[arg(long)]
    pub run: Option<String>,
}

impl Default for Command {
    fn default() -> Self {
        Command::Run(Box::default())
    }
}

impl Command {
    /// Whether this is one of a run's processes, as the launcher spawns them (not a user's
    /// command).
    pub fn is_process(&self) -> bool {
        self.role().is_some()
    }

    /// The name a process of a run logs its errors under; `None` for a user's command.
    pub fn role(&self) -> Option<String> {
        Some(match self {
            Command::World(_) => "world".into(),
            Command::Robot(a) => format!("robot {}", a.robot),
            Command::Monitor(_) => "monitor".into(),
            Command::Shard(a) => format!("shard {}", a.shard),
            Command::Gateway(_) => "gateway".into(),
            Command::Spawner(_) => "spawner".into(),
            Command::SandboxProbe => "sandbox probe".into(),
            Command::SeccompCost => "seccomp cost".into(),
            Command::EventFloor(_) => "event floor".into(),
            _ => return None,
        })
    }
}

#[derive(Debug, Args, Clone)]
pub struct RunArgs {
    /// Built-in scenario name (ring10, static10) or path to a scenario TOML file.
    #[arg(long, default_value = "ring10")]
    pub scenario: String,
    /// Number of robots (overrides the scenario's).
    #[arg(long, allow_negative_numbers = true, value_parser = clap::value_parser!(u32).range(1..))]
    pub robots: Option<u32>,
    /// Number of ticks (overrides the scenario's).
    #[arg(long, allow_negative_numbers = true, value_parser = clap::value_parser!(u32).range(1..))]
    pub ticks: Option<u32>,
    /// Seed of the world (defaults to the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    pub seed: Option<u64>,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Output directory; must not hold an earlier run. Default: runs/<scenario>-seed<S>-<time>.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Run world, filters and monitor in this one process, without IPC (the baseline).
    #[arg(long)]
    pub in_process: bool,
    /// Ticks the world may run ahead of the slowest robot (1 = lockstep). Robots are woken
    /// once per batch, which is where shared memory pays.
    #[arg(long, default_value_t = 1, allow_negative_numbers = true, value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_WINDOW)))]
    pub window: u32,
    /// Robots per shard process (default: as few shards as one process's open-file limit
    /// allows, at most 500 robots each, split evenly).
    #[arg(long, allow_negative_numbers = true, value_parser = clap::value_parser!(u32).range(1..))]
    pub shard_size: Option<u32>,
    /// Seconds to wait for every process to connect before giving up.
    #[arg(long, default_value_t = 60.0, value_parser = parse_timeout)]
    pub connect_timeout: f64,
    /// Seconds a robot may take to answer a tick before its shard stands in for it (counted
    /// `late`); the world, the shards and the monitor get three times as long, after which
    /// the run ends naming the one that stalled. Stretched by the machine's load.
    #[arg(long, default_value_t = swarm_wire::deadline::DEFAULT_DEADLINE_S, value_parser = parse_deadline)]
    pub deadline: f64,
    /// Seconds the launcher gives its processes to stop after SIGTERM before it kills them
    /// (a second Ctrl-C kills them at once).
    #[arg(long, default_value_t = 2.0, value_parser = parse_seconds)]
    pub stop_grace: f64,
    /// Run robots as a program of your own instead of `swarm robot`: `'PROGRAM ARGS'` for
    /// every robot, or `A..B='PROGRAM ARGS'` for robots A to B (repeatable; a later flag
    /// wins where ranges overlap). No shell: quotes group words, nothing is expanded. The
    /// program speaks the robot protocol (docs/robot-protocol.md).
    #[arg(long, value_name = "[A..B=]COMMAND")]
    pub robot_cmd: Vec<String>,
    /// Run robot programs (`--robot-cmd`) unsandboxed, as you, with everything you can
    /// reach (the run's truth included). The report records it (`"sandbox": "none"`).
    #[arg(long)]
    pub no_sandbox: bool,
    #[command(flatten)]
    pub sandbox: SandboxArgs,
    /// Start a robot process again when it dies; it rejoins at the current tick from the
    /// prediction-only prior (at most 3 restarts per robot).
    #[arg(long)]
    pub restart_robots: bool,
    /// Write no trace (for benchmarks: the report and figures are still written).
    #[arg(long)]
    pub no_trace: bool,
    /// The trace's format: csv (trace.csv, the default) or parquet (trace.parquet: the same
    /// columns in a third of the size, read several times faster; for big swarms and long
    /// runs).
    #[arg(long, value_enum, default_value_t = TraceFormatArg::Csv)]
    pub trace_format: TraceFormatArg,
    /// Serve robots of other hosts over zenoh on this endpoint (e.g. tcp/0.0.0.0:7447);
    /// with --remote-robots.
    #[arg(long, value_parser = parse_endpoint)]
    pub listen: Option<String>,
    /// Robots that run on other hosts, one range `A..B` (inclusive) per robots' host:
    /// `15..29,30..44` is two hosts, each attached with `swarm host --robots A..B`.
    #[arg(long, value_parser = parse_range, value_delimiter = ',')]
    pub remote_robots: Vec<IndexRange>,
    /// End the run (exit 1) when a robots' host is lost, instead of counting its robots as
    /// lost and going on.
    #[arg(long)]
    pub stop_on_host_loss: bool,
    /// Serve a live view of the run in the browser on this address (default
    /// 127.0.0.1 and a free port; the URL is printed when the run starts).
    #[arg(long, value_name = "ADDR", num_args = 0..=1, default_missing_value = "127.0.0.1:0")]
    pub live: Option<String>,
    /// Once a --live run is over, serve its replay on the same address for this many
    /// seconds (0: not at all). Default: until Ctrl-C when the terminal is interactive,
    /// else 0.
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub live_linger: Option<f64>,
    /// Publish at most this many ticks per second (e.g. 20 to watch with --live); the
    /// trace is the same as without. At least one tick per --deadline.
    #[arg(long, value_name = "HZ", value_parser = parse_tick_rate)]
    pub tick_rate: Option<f64>,
    /// Print nothing but errors.
    #[arg(long, short)]
    pub quiet: bool,
    /// Filled from the global `--log-level`, to hand it on to the spawned processes.
    #[arg(skip)]
    pub log_level: Option<String>,
}

impl Default for RunArgs {
    fn default() -> Self {
        Self {
            scenario: "ring10".into(),
            robots: None,
            ticks: None,
            seed: None,
            model: ModelArgs::default(),
            out: None,
            in_process: false,
            window: 1,
            shard_size: None,
            connect_timeout: 60.0,
            deadline: swarm_wire::deadline::DEFAULT_DEADLINE_S,
            stop_grace: 2.0,
            robot_cmd: Vec::new(),
            no_sandbox: false,
            sandbox: SandboxArgs::default(),
            restart_robots: false,
            no_trace: false,
            trace_format: TraceFormatArg::Csv,
            listen: None,
            remote_robots: Vec::new(),
            stop_on_host_loss: false,
            live: None,
            live_linger: None,
            tick_rate: None,
            quiet: false,
            log_level: None,
        }
    }
}

/// The limits of every sandboxed robot program (docs/security.md).
#[derive(Debug, Args, Clone)]
pub struct SandboxArgs {
    /// Address space of each sandboxed robot program, MiB.
    #[arg(long, value_name = "MIB", default_value_t = 2048, value_parser = clap::value_parser!(u64).range(16..=1_048_576))]
    pub sandbox_memory: u64,
    /// Processes and threads each sandboxed robot program may have at once.
    #[arg(long, value_name = "N", default_value_t = 64, value_parser = clap::value_parser!(u64).range(1..=100_000))]
    pub sandbox_tasks: u64,
    /// Open files of each sandboxed robot program.
    #[arg(long, value_name = "N", default_value_t = 256, value_parser = clap::value_parser!(u64).range(16..=20_000))]
    pub sandbox_files: u64,
    /// Largest file a sandboxed robot program may write, MiB.
    #[arg(long, value_name = "MIB", default_value_t = 64, value_parser = clap::value_parser!(u64).range(1..=1_048_576))]
    pub sandbox_file_size: u64,
    /// CPU seconds after which the kernel ends a sandboxed robot program (default: none).
    #[arg(long, value_name = "SECONDS", value_parser = clap::value_parser!(u64).range(1..=86_400))]
    pub sandbox_cpu: Option<u64>,
    /// A directory to hide from sandboxed robot programs, besides the run's own output and
    /// `runs/` (repeatable): where earlier runs' traces are kept, say.
    #[arg(long, value_name = "DIR")]
    pub sandbox_hide: Vec<PathBuf>,
}

impl Default for SandboxArgs {
    fn default() -> Self {
        let limits = swarm_wire::spec::SandboxLimits::default();
        Self {
            sandbox_memory: limits.memory_mib,
            sandbox_tasks: limits.tasks,
            sandbox_files: limits.files,
            sandbox_file_size: limits.file_size_mib,
            sandbox_cpu: limits.cpu_s,
            sandbox_hide: limits.hidden,
        }
    }
}

#[derive(Debug, Args, Clone)]
pub struct CollideArgs {
    /// Robot radius r in metres.
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub radius: f64,
    /// Side of the square domain in metres.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub side: f64,
    /// Robot counts: `A..B:STEP`, `A..B` (every count) or a list `A,B,C`.
    #[arg(long, default_value = "10..120:10")]
    pub robots: String,
    /// Independent drops per robot count.
    #[arg(long, default_value_t = 10_000, allow_negative_numbers = true, value_parser = clap::value_parser!(u64).range(1..))]
    pub trials: u64,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output directory (default runs/collide-seed<S>-<time>).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Which event floors `swarm bench` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FloorSet {
    /// The floor of iceoryx2 wake-ups alone.
    Events,
    /// Every floor: wake-ups, then with boards and filter, then with batches.
    All,
}

#[derive(Debug, Args, Clone)]
pub struct BenchArgs {
    /// Swarm sizes: a list `100,1000` or a range `A..B:STEP`.
    #[arg(long, default_value = "100,1000,5000")]
    pub robots: String,
    /// Windows (ticks the world may run ahead) to sweep over iceoryx2.
    #[arg(long, default_value = "1,16,256,1024")]
    pub window: String,
    /// Windows to sweep over the Unix-socket baseline. It sends one message per robot and
    /// tick whatever the window, so its rate hardly moves with W, while a run at a large
    /// window is long (at least 30 windows: at W = 64 and N = 5,000, 40 s); every row is
    /// compared with its W = 1.
    #[arg(long, default_value = "1")]
    pub socket_window: String,
    /// Ticks per run (default: about `--work` robot updates per run, at least 20 ticks).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub ticks: Option<u32>,
    /// Robot updates per run when `--ticks` is not given.
    #[arg(long, default_value_t = 200_000)]
    pub work: u64,
    /// The iceoryx2 event floors to run beside the futex limit: `events` (wake-ups alone)
    /// or `all` (also with the boards and the filter, and with the batches: what each leg
    /// of the runtime's data path costs).
    #[arg(long, value_enum, default_value_t = FloorSet::Events)]
    pub floors: FloorSet,
    /// Rounds of the lockstep rows (the transports at window 1, the event floors and the
    /// futex limit): each runs this many times, interleaved with the others round by round,
    /// and is reported by its median round.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..))]
    pub rounds: u32,
    /// Swarm sizes to run with every robot behind a zenoh gateway on 127.0.0.1 (a second
    /// "host" on this machine), at window 1 and the largest window; '' skips them. Needs
    /// the `zenoh` feature.
    #[arg(long, default_value = "1000")]
    pub zenoh_robots: String,
    /// Numbers of robots' hosts, each in its own network and mount namespace (needs root),
    /// with `--hosts-robots` robots split evenly over them, at window 1 and the largest
    /// window; '' skips them. Needs the `zenoh` feature.
    #[arg(long, default_value = "1,4")]
    pub hosts: String,
    /// Robots of the runs across namespaces.
    #[arg(long, default_value_t = 1000)]
    pub hosts_robots: usize,
    /// Swarm sizes (of `--robots`) at which every robot also runs as a robot program on
    /// the SDK, sandboxed and with `--no-sandbox`, interleaved with the lockstep rows: what
    /// the sandbox costs. '' skips them.
    #[arg(long, default_value = "1000")]
    pub sandbox_robots: String,
    /// Swarm sizes (of `--robots`) at which every robot also runs as a Python robot on the
    /// `swarm_robot` package (`--python-robot`), sandboxed, interleaved with the lockstep
    /// rows. '' skips them.
    #[arg(long, default_value = "100")]
    pub python_robots: String,
    /// The Python robot of those rows: a command line, run as `--robot-cmd` is.
    #[arg(
        long,
        default_value = "target/python/bin/python examples/python/robot.py"
    )]
    pub python_robot: String,
    /// Output directory (default runs/bench-seed1-<time>).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args, Clone)]
pub struct CompareArgs {
    /// Built-in scenario name or path to a scenario TOML file.
    #[arg(long, default_value = "ring10")]
    pub scenario: String,
    /// Seeds: an inclusive range `A..B` or a list `A,B,C`.
    #[arg(long, default_value = "1..10")]
    pub seeds: String,
    /// Estimators to compare (count-aware is skipped where it does not apply).
    #[arg(
        long,
        default_value = "forward,fixed-lag:1,fixed-lag:2,fixed-lag:5,fixed-lag:10,fixed-lag:20,count-aware"
    )]
    pub estimators: String,
    /// Sensor noise levels; every (miss, false_alarm) pair of them is run, with the robots
    /// told the true noise and told none. An empty list (`--noise ''`) skips the sweep.
    #[arg(long, default_value = "0,0.05,0.1,0.2")]
    pub noise: String,
    /// Number of robots (overrides the scenario's).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub robots: Option<u32>,
    /// Number of ticks (overrides the scenario's).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub ticks: Option<u32>,
    /// Skip the multi-process runs (one per estimator, first seed).
    #[arg(long)]
    pub no_multi_process: bool,
    /// Output directory (default runs/compare-<scenario>-seed<S>-<time>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print nothing but errors.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Args, Clone)]
pub struct CalibrateArgs {
    /// Walk scenario: built-in name (track4, track4-uniform) or path.
    #[arg(long)]
    pub scenario: String,
    /// Independent in-process runs to measure.
    #[arg(long, default_value_t = 400, value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub runs: u32,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Model file to write (default: the one the scenario names, next to it).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args, Clone)]
pub struct ViewArgs {
    /// A finished run's directory (with trace.csv and report.json).
    pub run_dir: PathBuf,
    /// Address to serve on (default 127.0.0.1 and a free port).
    #[arg(long, default_value = "127.0.0.1:0")]
    pub addr: String,
    /// Serve this many seconds, then exit (default: until interrupted).
    #[arg(long, value_parser = parse_seconds)]
    pub for_seconds: Option<f64>,
}

#[derive(Debug, Args, Clone)]
pub struct CleanArgs {
    /// Only list what would be removed.
    #[arg(long)]
    pub dry_run: bool,
}

/// What every process of a run is told: where the run spec is. Everything else it knows
/// comes from there.
#[derive(Debug, Args, Clone)]
pub struct ProcessArgs {
    /// The run spec (`spec.json`) the launcher wrote.
    #[arg(long)]
    pub spec: PathBuf,
}

/// `swarm spawner`: the run spec, and room for the robots' command lines.
#[derive(Debug, Args, Clone)]
pub struct SpawnerArgs {
    #[command(flatten)]
    pub process: ProcessArgs,
    /// Unused text that makes this command line long enough for each forked robot to write
    /// its own (`swarm robot --spec FILE --robot I`) over it, as `ps` then shows it.
    #[arg(long, hide = true)]
    pub title_room: Option<String>,
}

/// What the robots run and what their sensor does, as the command line may change it.
#[derive(Debug, Args, Clone, Default, PartialEq)]
pub struct ModelArgs {
    /// The robots' emission model (overrides the scenario's): mean-field, or for markov
    /// scenarios mean-field-corrected, for walk scenarios calibrated.
    #[arg(long, value_enum)]
    pub emission: Option<EmissionArg>,
    /// The robots' estimator: forward (the paper's filter), fixed-lag:L (the posterior of
    /// L ticks back, published L ticks late) or count-aware (markov scenarios).
    #[arg(long, value_parser = parse_estimator)]
    pub estimator: Option<Estimator>,
    /// Probability that the sensor misses a real contact (overrides `sensor.miss`).
    #[arg(long, allow_negative_numbers = true)]
    pub miss: Option<f64>,
    /// Probability per tick that the sensor reads a contact that is not there (overrides
    /// `sensor.false_alarm`).
    #[arg(long, allow_negative_numbers = true)]
    pub false_alarm: Option<f64>,
    /// Tell the robots nothing of the sensor noise: their model assumes a perfect sensor.
    #[arg(long)]
    pub noise_unaware: bool,
    /// Who decides whether a robot stays or moves: none (the world's own law), home (each
    /// robot, from its belief: stay while it believes it is at its target), spread (each
    /// robot, in a scenario with a target occupancy: move with the probability its believed
    /// cell needs), or the references the world decides from the truth, oracle (home: stay
    /// iff truly at the target; spread: move with the true cell's probability) and blind
    /// (always move). Overrides the scenario's `[control] controller`; without a
    /// `[control]` table robot i's target is cell i mod M.
    #[arg(long, value_parser = parse_controller)]
    pub controller: Option<swarm_config::Controller>,
    /// Ticks from the estimate an action is computed from to the move it applies to
    /// (default 1): the action of tick k moves the robot after tick k + d.
    #[arg(long, allow_negative_numbers = true, value_parser = clap::value_parser!(u32).range(0..=i64::from(swarm_config::control::MAX_ACTUATION_DELAY)))]
    pub actuation_delay: Option<u32>,
    /// The occupancy the acting robots' emission assumes: controlled (the mean field of a
    /// swarm running the same controller) or open-loop (the paper's P^k mu_bar).
    #[arg(long, value_parser = parse_occupancy)]
    pub occupancy: Option<swarm_config::Occupancy>,
    /// With --robots N: deepen the scenario's rectangle cells in proportion to N, so robots
    /// per area stay the scenario's (`swarm run --robots 5000 --keep-density`).
    #[arg(long)]
    pub keep_density: bool,
}

fn parse_controller(s: &str) -> Result<swarm_config::Controller, String> {
    s.parse()
}

fn parse_occupancy(s: &str) -> Result<swarm_config::Occupancy, String> {
    s.parse()
}

fn parse_estimator(s: &str) -> Result<Estimator, String> {
    s.parse()
}

impl ModelArgs {
    pub fn overrides(&self, robots: Option<u32>, ticks: Option<u32>) -> swarm_config::Overrides {
        swarm_config::Overrides {
            robots,
            ticks,
            emission: self.emission.map(Into::into),
            estimator: self.estimator,
            miss: self.miss,
            false_alarm: self.false_alarm,
            noise_unaware: self.noise_unaware,
            controller: self.controller,
            actuation_delay: self.actuation_delay,
            occupancy: self.occupancy,
            keep_density: self.keep_density,
        }
    }
}

/// A non-negative, finite number of seconds.
/// Longest time any time flag accepts, seconds (a day).
pub const MAX_SECONDS: f64 = 86_400.0;

fn seconds_in(s: &str, min: f64, max: f64) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v >= min && v <= max => Ok(v),
        _ => Err(format!(
            "{s:?} is not a number of seconds from {min} to {max}"
        )),
    }
}

/// Ticks per second: a positive, finite number up to a million.
fn parse_tick_rate(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= 1e6 => Ok(v),
        _ => Err(format!(
            "{s:?} is not a number of ticks per second above 0, up to 1e6"
        )),
    }
}

fn parse_seconds(s: &str) -> Result<f64, String> {
    seconds_in(s, 0.0, MAX_SECONDS)
}

fn parse_timeout(s: &str) -> Result<f64, String> {
    seconds_in(s, 1.0, MAX_SECONDS)
}

fn parse_deadline(s: &str) -> Result<f64, String> {
    seconds_in(
        s,
        swarm_wire::deadline::MIN_DEADLINE_S,
        swarm_wire::deadline::MAX_DEADLINE_S,
    )
}

/// Most values a list flag may expand to.
pub const MAX_VALUES: usize = 10_000;

/// Positive whole numbers, written `A..B` (both included, as every range of this program),
/// `A..B:STEP` or a list `A,B,C`: robot counts, windows, seeds.
pub fn parse_values(text: &str) -> Result<Vec<u64>, String> {
    let number = |s: &str| {
        s.trim()
            .parse::<u64>()
            .map_err(|_| format!("`{}` is not a whole number", s.trim()))
    };
    let values: Vec<u64> = match text.split_once("..") {
        Some((a, rest)) => {
            let (b, step) = match rest.split_once(':') {
                Some((b, step)) => (number(b)?, number(step)?),
                None => (number(rest)?, 1),
            };
            let a = number(a)?;
            if step == 0 || a > b {
                return Err("needs A <= B and a step of at least 1".into());
            }
            if (b - a) / step >= MAX_VALUES as u64 {
                return Err(format!("more than {MAX_VALUES} values"));
            }
            (a..=b).step_by(step as usize).collect()
        }
        None => text.split(',').map(number).collect::<Result<_, _>>()?,
    };
    if values.is_empty() || values.len() > MAX_VALUES {
        return Err(format!("needs 1 to {MAX_VALUES} values"));
    }
    Ok(values)
}

/// [`parse_values`] where every value must be at least 1.
pub fn parse_counts(text: &str) -> Result<Vec<usize>, String> {
    let values = parse_values(text)?;
    if values.contains(&0) {
        return Err("every count must be at least 1".into());
    }
    Ok(values.into_iter().map(|v| v as usize).collect())
}

/// A zenoh endpoint of the one transport this swarm has: `tcp/HOST:PORT`, HOST an
/// address or a name that resolves, PORT 1 to 65535.
pub fn parse_endpoint(s: &str) -> Result<String, String> {
    use std::net::ToSocketAddrs;
    let Some(address) = s.strip_prefix("tcp/") else {
        return Err(format!(
            "{s:?}: write tcp/HOST:PORT (the gateway speaks TCP only), e.g. tcp/10.0.0.5:7447"
        ));
    };
    let port_ok = address
        .rsplit_once(':')
        .and_then(|(_, port)| port.parse::<u16>().ok())
        .is_some_and(|p| p > 0);
    if !port_ok {
        return Err(format!(
            "{s:?}: no port 1..65535 after HOST: (tcp/HOST:PORT)"
        ));
    }
    match address.to_socket_addrs().map(|mut addrs| addrs.next()) {
        Ok(Some(_)) => Ok(s.to_string()),
        Ok(None) => Err(format!("{s:?}: {address} is no address")),
        Err(e) => Err(format!("{s:?}: {address}: {e}")),
    }
}

/// Parses `A..B` (both included) for clap.
pub fn parse_range(s: &str) -> Result<IndexRange, String> {
    s.parse()
}

#[derive(Debug, Args, Clone)]
pub struct HostArgs {
    /// The zenoh endpoint the run listens on (`swarm run --listen`), e.g. tcp/10.0.0.5:7447.
    #[arg(long, value_parser = parse_endpoint)]
    pub connect: String,
    /// The robots to run here, `A..B` as given to `swarm run --remote-robots`.
    #[arg(long, value_parser = parse_range)]
    pub robots: IndexRange,
    /// This host's name in the run's report (letters, digits and '-').
    #[arg(long, default_value = "host")]
    pub name: String,
    /// The credential file the run wrote for these robots (`<out>/credentials/host-<k>`,
    /// copied here): without it the run refuses the link.
    #[arg(long)]
    pub credential: std::path::PathBuf,
    /// Seconds to wait for the run to answer on the link.
    #[arg(long, default_value_t = 30.0, value_parser = parse_timeout)]
    pub connect_timeout: f64,
    /// Print nothing but errors.
    #[arg(long, short)]
    pub quiet: bool,
    /// Filled from the global `--log-level`.
    #[arg(skip)]
    #[cfg_attr(not(feature = "zenoh"), allow(dead_code))]
    pub log_level: Option<String>,
}

#[derive(Debug, Args, Clone)]
pub struct ShardArgs {
    #[command(flatten)]
    pub process: ProcessArgs,
    /// This shard's index.
    #[arg(long)]
    pub shard: u32,
}

/// The robots' `Prob(bit = 1 | cell)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum EmissionArg {
    /// The paper's Poisson model.
    MeanField,
    /// The Poisson model with N-1 others and the contact disc clipped by the walls.
    MeanFieldCorrected,
    /// The per-cell rate measured by `swarm calibrate`.
    Calibrated,
}

impl From<EmissionArg> for swarm_config::EmissionFile {
    fn from(e: EmissionArg) -> Self {
        match e {
            EmissionArg::MeanField => Self::MeanField,
            EmissionArg::MeanFieldCorrected => Self::MeanFieldCorrected,
            EmissionArg::Calibrated => Self::Calibrated,
        }
    }
}

#[derive(Debug, Args, Clone)]
pub struct RobotArgs {
    #[command(flatten)]
    pub process: ProcessArgs,
    /// This robot's index.
    #[arg(long)]
    pub robot: u32,
    /// A restarted robot: it joins at the first tick it receives, from `P^(k-1) mu_bar`.
    #[arg(long)]
    pub join: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_include_both_ends_and_refuse_reversed_or_malformed_ones() {
        let r = parse_range("23..44").unwrap();
        assert_eq!((r.first, r.last, r.len()), (23, 44, 22));
        assert!(r.contains(44) && !r.contains(45));
        assert_eq!(parse_range("7").unwrap().len(), 1);
        assert_eq!(parse_range("1..=3").unwrap().last, 3);
        assert!(parse_range("44..23").unwrap_err().contains("after"));
        assert!(parse_range("a..3").is_err());
        assert!(parse_range("-1..3").is_err());
        assert_eq!(r.to_string().parse::<IndexRange>(), Ok(r));
    }

    #[test]
    fn lists_and_ranges_of_values_have_one_meaning_of_a_range() {
        assert_eq!(parse_values("1..3").unwrap(), vec![1, 2, 3]);
        assert_eq!(parse_values("10..40:10").unwrap(), vec![10, 20, 30, 40]);
        assert_eq!(parse_values("1..5:2").unwrap(), vec![1, 3, 5]);
        assert_eq!(parse_values("4, 9").unwrap(), vec![4, 9]);
        assert!(parse_values("3..1").is_err());
        assert!(parse_values("1..3:0").is_err());
        assert!(parse_values("a").is_err());
        assert!(parse_values("").is_err());
        assert!(parse_values("0..100000000").unwrap_err().contains("10000"));
        assert!(parse_counts("0,4").is_err());
        assert_eq!(parse_counts("3,7").unwrap(), vec![3, 7]);
    }

    #[test]
    fn a_bare_swarm_runs_the_default_scenario() {
        let cli = Cli::try_parse_from(["swarm"]).unwrap();
        assert!(cli.command.is_none());
        match Command::default() {
            Command::Run(args) => assert_eq!(args.scenario, "ring10"),
            _ => panic!("the default command is run"),
        }
    }
}

/// `--trace-format`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TraceFormatArg {
    /// trace.csv
    Csv,
    /// trace.parquet
    Parquet,
}

impl From<TraceFormatArg> for swarm_config::TraceFormat {
    fn from(f: TraceFormatArg) -> Self {
        match f {
            TraceFormatArg::Csv => swarm_config::TraceFormat::Csv,
            TraceFormatArg::Parquet => swarm_config::TraceFormat::Parquet,
        }
    }
}
