//! `swarm bench`: how far two cores carry the runtime. For each swarm size N it runs the
//! ring10 model (cells deepened in proportion to N, so the density and the science stay
//! those of ring10) with N robot processes over iceoryx2 at every window W, and the same
//! work three other ways: in one process (no IPC), over plain Unix sockets (same window),
//! and a bare futex wake-up loop (the machine's limit for one wake-up per robot per tick).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use swarm_bench::floor::{self, FloorRun};
use swarm_bench::{TransportResult, futex, sockets};
use swarm_config::{Overrides, Scenario};
use swarm_monitor::{Report, ReportFile};
use swarm_robot::Localizer;
use swarm_robot::process::INTERRUPTED;
use swarm_robot::process::put_estimate;
use swarm_wire::EstimateMsg;

use crate::cli::parse_counts;
use crate::cli::{BenchArgs, FloorSet};
use crate::error::{Error, Result};
use crate::run::resources::{GroupUsage, ProcessReport};
use swarm_wire::settings::MAX_WINDOW;

/// The transport label of the closed-loop rows.
const CLOSED_LOOP_ROW: &str = "iceoryx2 closed loop (home)";

/// Largest swarm with the trace rows.
const TRACE_MAX_ROBOTS: usize = 1000;

/// Ticks for a run of `robots` at `window`: about `work` robot updates, and at least 30
/// full windows up to 2 M updates (never fewer than 10 windows). The first windows run a
/// little slower than the steady state (cold caches, first touches of fresh buffers): at
/// N = 1,000, W = 64, 30 windows measured 1.31–1.42 M updates/s and 100 windows 1.47–1.57 M.
fn ticks_for(robots: usize, window: u32, work: u64, fixed: Option<u32>) -> u32 {
    let windows = (30 * window).min(((2_000_000 / robots as u64) as u32).max(10 * window));
    fixed.unwrap_or_else(|| ((work / robots as u64).clamp(20, 5000) as u32).max(windows))
}

/// A bench scenario: a built-in one at N robots with `--keep-density` (cells deepened in
/// proportion to N: ring10's density and science at any N), as `swarm run` gets it.
#[derive(Debug, Clone, Copy)]
struct Scaled {
    name: &'static str,
    robots: usize,
}

/// The row of the iceoryx2 event floor ([`swarm_bench::floor`]).
const EVENT_FLOOR_ROW: &str = "iceoryx2 events only (floor)";
/// The row of the event floor whose robots hold a runtime robot's three lockstep ports (its
/// wake-up listener, its shard's notifier, and the estimate written on a blackboard of its
/// own before it answers) and run the runtime's filter on the bit each wake-up carries:
/// a runtime robot's ports, path and science with none of the runtime around them (no
/// spec, deadlines, answer checks, stand-ins, batches, world model or monitor). So the most
/// the runtime's lockstep can reach, and the least its start-up can cost.
const FILTER_FLOOR_ROW: &str = "iceoryx2 events + board + filter";
/// The floor with the filter plus the traffic of a runtime tick around its robots: each
/// shard gets its robots' bits as one sample before it wakes them and hands one sample of
/// their estimates back once all have answered (to the coordinator, in the world's and the
/// monitor's place). The runtime's whole data path with none of its logic: no spec, world
/// model, deadlines, answer checks, stand-ins or statistics.
const BATCH_FLOOR_ROW: &str = "iceoryx2 events + board + filter + batches";

/// The event floors of the bench, each with the options of `swarm event-floor` it runs with
/// (`--estimate-blackboard` alone, the same floor without the filter, measures by hand what
/// the filter adds; `--observation-port` adds the collision subscriber a runtime robot held
/// in lockstep until it opened one only when its shard asks).
const FLOORS: [(&str, &[&str]); 3] = [
    (EVENT_FLOOR_ROW, &[]),
    (FILTER_FLOOR_ROW, &["--estimate-blackboard", "--filter"]),
    (
        BATCH_FLOOR_ROW,
        &["--estimate-blackboard", "--filter", "--batches"],
    ),
];

/// How many of [`FLOORS`] `floors` runs (the first ones).
fn floor_count(floors: FloorSet) -> usize {
    match floors {
        FloorSet::Events => 1,
        FloorSet::All => FLOORS.len(),
    }
}

/// One lockstep row of the bench: what the progress bar calls it, and its run in a given
/// round (from 0).
type LockstepRow<'a> = (String, Box<dyn Fn(u32) -> TransportResult + 'a>);

/// The bounds of the lockstep rows at `n` robots over `ticks`: the event floors and the
/// futex limit.
fn lockstep_bounds<'a>(n: usize, ticks: u32, floors: FloorSet) -> Vec<LockstepRow<'a>> {
    // The floors split their robots into shards as the runtime does by default.
    let shard_size = crate::run::machine::default_shard_size_for(
        n as u32,
        crate::run::machine::open_file_limit(),
        crate::run::machine::ShardRobots::InRunNamespace,
    );
    let mut rows: Vec<LockstepRow> = FLOORS[..floor_count(floors)]
        .iter()
        .map(|&(row, legs)| -> LockstepRow {
            (
                row.to_string(),
                Box::new(move |_| {
                    floor_row(row, n, ticks, event_floor_run(n, ticks, legs, shard_size))
                }),
            )
        })
        .collect();
    rows.push((
        "futex wake-up loop".into(),
        Box::new(move |_| lockstep_rate("futex-limit", n, ticks, futex::run(n, ticks))),
    ));
    rows
}

/// Runs `rows` `rounds` times, round by round (every row once, then every row again), and
/// keeps of each row its median round, with every round's rate in `rounds_updates_per_s`
/// (of an even number of rounds, the slower of the two middle ones). The lockstep rows are
/// compared with each other, on a machine whose speed drifts by a third within a minute:
/// interleaved, every row sees the same drift, and one round caught in a slow moment does
/// not decide a ratio. `groups` splits the rows (by index, each row in one group) into runs
/// that follow each other in every round; the groups rotate, each round starting one group
/// further along (round `r` with group `r mod groups`), so that no group always runs right
/// after the same one, and a group of several rows runs in its order in even rounds and in
/// reverse in odd ones. So rows compared with each other most (a robot program and the
/// built-in robots, [`program_group`]) run seconds apart and neither always first. The
/// results are in the order of `rows`. A row that failed in any round is reported failed.
fn interleaved(
    rows: &[LockstepRow],
    groups: &[Vec<usize>],
    rounds: u32,
    bar: &ProgressBar,
    n: usize,
) -> Vec<TransportResult> {
    let mut runs: Vec<Vec<TransportResult>> = vec![Vec::new(); rows.len()];
    for round in 0..rounds {
        for g in 0..groups.len() {
            let group = &groups[(g + round as usize) % groups.len()];
            let order: Vec<usize> = match round % 2 {
                0 => group.clone(),
                _ => group.iter().rev().copied().collect(),
            };
            for row in order {
                let (label, run) = &rows[row];
                bar.set_message(format!("N = {n}: {label}, round {} of {rounds}", round + 1));
                runs[row].push(run(round));
                bar.inc(1);
            }
        }
    }
    runs.into_iter().map(median_round).collect()
}

/// The groups of [`interleaved`] for `rows` rows: the program rows `programs` with the
/// built-in row `built_in` amid them (the first program before it, the others after), in
/// the built-in row's place, so that each program row runs next to it; every other row a
/// group of its own, in order. Without a built-in row or program rows, every row alone.
fn program_group(rows: usize, built_in: Option<usize>, programs: &[usize]) -> Vec<Vec<usize>> {
    let Some(built_in) = built_in.filter(|_| !programs.is_empty()) else {
        return (0..rows).map(|r| vec![r]).collect();
    };
    let mut together = vec![programs[0], built_in];
    together.extend(&programs[1..]);
    (0..rows)
        .filter(|r| !programs.contains(r))
        .map(|r| match r == built_in {
            true => together.clone(),
            false => vec![r],
        })
        .collect()
}

/// The rows every row of the tables is compared with, in their columns' order: the socket
/// baseline, the three event floors and the futex limit, each at W = 1 and the same N.
const BOUNDS: [&str; 5] = [
    "unix-sockets",
    EVENT_FLOOR_ROW,
    FILTER_FLOOR_ROW,
    BATCH_FLOOR_ROW,
    "futex-limit",
];

/// The lockstep row of the runtime's own robots: iceoryx2 at window 1.
const BUILT_IN_ROW: &str = "iceoryx2";

/// The rows the paired table ([`paired_markdown`]) compares every lockstep row with, with
/// their headings, in its columns' order: the [`BOUNDS`], then the built-in robots in
/// lockstep (the row a robot program's and the trace rows' cost is read against).
fn paired_with() -> impl Iterator<Item = (&'static str, &'static str)> {
    (BOUNDS.into_iter().zip(BOUND_COLUMNS)).chain([(BUILT_IN_ROW, "of built-in robots")])
}

/// What the table of [`paired_markdown`] is, above it in `bench.md`.
const PAIRED_HEADING: &str = "Lockstep rows paired by round: in each round, the row's rate over \
    the other row's rate of the same round; the median of those ratios, and in parentheses each \
    round's. The robot programs run right before or after the built-in robots of their round.";

/// The tables' headings of the comparisons with [`BOUNDS`].
const BOUND_COLUMNS: [&str; 5] = [
    "vs sockets W=1",
    "of event floor",
    "of floor + filter",
    "of floor + batches",
    "of futex limit",
];

/// A lockstep row against one of the [`BOUNDS`] of the same N, round by round.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairedRatio {
    pub robots: usize,
    pub transport: String,
    /// The bound it is compared with.
    pub of: String,
    /// The row's rate over the bound's in each round: two runs of one round are seconds
    /// apart and saw the same moment of the machine.
    pub rounds: Vec<f64>,
    /// The median of `rounds` (of an even number, the lower of the two middle ones).
    pub median: f64,
}

/// Every lockstep row that ran in rounds against every bound of its N that ran as many
/// rounds: the main table divides two rows' median rounds, which may come from different
/// rounds; this divides within each round first. Rows that failed have none.
fn paired_ratios(results: &[TransportResult]) -> Vec<PairedRatio> {
    let in_rounds = |r: &&TransportResult| {
        r.window == 1 && r.error.is_none() && !r.rounds_updates_per_s.is_empty()
    };
    let mut paired = Vec::new();
    for row in results.iter().filter(in_rounds) {
        for (bound, _) in paired_with().filter(|(b, _)| *b != row.transport) {
            let Some(of) = results.iter().filter(in_rounds).find(|r| {
                r.robots == row.robots
                    && r.transport == *bound
                    && r.rounds_updates_per_s.len() == row.rounds_updates_per_s.len()
            }) else {
                continue;
            };
            let rounds: Vec<f64> = (row.rounds_updates_per_s.iter())
                .zip(&of.rounds_updates_per_s)
                .map(|(a, b)| a / b)
                .collect();
            let mut sorted = rounds.clone();
            sorted.sort_by(f64::total_cmp);
            paired.push(PairedRatio {
                robots: row.robots,
                transport: row.transport.clone(),
                of: bound.to_string(),
                median: lower_middle(sorted),
                rounds,
            });
        }
    }
    paired
}

/// The middle one of `sorted`, of an even number the lower of the two middle ones: the
/// median the bench reports, of rounds and of their ratios alike.
fn lower_middle<T>(mut sorted: Vec<T>) -> T {
    sorted.swap_remove((sorted.len() - 1) / 2)
}

/// The table of [`paired_ratios`]: per lockstep row, the median ratio to each bound and, in
/// parentheses, the ratio in each round.
fn paired_markdown(paired: &[PairedRatio]) -> String {
    let mut header = vec!["N", "transport"];
    header.extend(paired_with().map(|(_, column)| column));
    let mut rows: Vec<(usize, &str)> = paired
        .iter()
        .map(|p| (p.robots, p.transport.as_str()))
        .collect();
    rows.dedup();
    let lines = rows.into_iter().map(|(robots, transport)| {
        let mut line = vec![robots.to_string(), transport.to_string()];
        line.extend(paired_with().map(|(bound, _)| {
            paired
                .iter()
                .find(|p| p.robots == robots && p.transport == transport && p.of == *bound)
                .map_or("–".into(), |p| {
                    let each: Vec<String> = p.rounds.iter().map(|r| format!("{r:.2}")).collect();
                    format!("{:.2}x ({})", p.median, each.join(", "))
                })
        }));
        line
    });
    crate::output::markdown_table(&header, lines)
}

/// The median of one row's rounds ([`interleaved`]); a failed round if there is one.
fn median_round(mut rounds: Vec<TransportResult>) -> TransportResult {
    let rates: Vec<f64> = rounds.iter().map(|r| r.robot_updates_per_s).collect();
    let mut kept = match rounds.iter().position(|r| r.error.is_some()) {
        Some(failed) => rounds.swap_remove(failed),
        None => {
            rounds.sort_by(|a, b| a.robot_updates_per_s.total_cmp(&b.robot_updates_per_s));
            lower_middle(rounds)
        }
    };
    kept.rounds_updates_per_s = rates;
    kept
}

/// The open-loop rows' scenario.
const OPEN_LOOP: &str = "ring10";
/// The closed-loop rows' scenario: robots that act (`home`, targets `i mod 10`, delay 1).
const CLOSED_LOOP: &str = "ring10-home";

impl Scaled {
    /// The scenario itself, for the baselines run in this process.
    fn load(self, ticks: u32) -> Result<Scenario, String> {
        crate::run::plan::load_scenario(
            self.name,
            Overrides {
                robots: Some(u32::try_from(self.robots).map_err(|e| e.to_string())?),
                ticks: Some(ticks),
                keep_density: true,
                ..Overrides::default()
            },
        )
    }
}

/// `swarm run` of the bench: quiet, no trace (but in the trace rows, [`TRACE_ROWS`]), seed
/// 1, stderr kept for the error message.
fn run_command(scenario: Scaled, ticks: u32, window: u32, out: &Path) -> Result<Command, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let mut cmd = Command::new(exe);
    cmd.args(["run", "--quiet", "--seed", "1"])
        .args(["--scenario", scenario.name, "--keep-density"])
        .args(["--robots", &scenario.robots.to_string()])
        .args([
            "--ticks",
            &ticks.to_string(),
            "--window",
            &window.to_string(),
        ])
        .arg("--out")
        .arg(out)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    Ok(cmd)
}

fn swarm_run(
    scenario: Scaled,
    ticks: u32,
    window: u32,
    out: &Path,
    in_process: bool,
) -> Result<(Report, Option<ProcessReport>), String> {
    swarm_run_with(
        scenario,
        ticks,
        window,
        out,
        if in_process {
            &["--in-process", "--no-trace"]
        } else {
            &["--no-trace"]
        },
    )
}

/// [`run_command`] with `extra` flags (`--no-trace`, or a `--trace-format`, among them).
fn swarm_run_with(
    scenario: Scaled,
    ticks: u32,
    window: u32,
    out: &Path,
    extra: &[&str],
) -> Result<(Report, Option<ProcessReport>), String> {
    let mut cmd = run_command(scenario, ticks, window, out)?;
    cmd.args(extra);
    let output = cmd.output().map_err(|e| e.to_string())?;
    if !output.status.success() {
        return Err(last_error_line(&output));
    }
    run_outputs(out)
}

/// The last line a failed process wrote on stderr: its error message.
fn last_error_line(output: &std::process::Output) -> String {
    let stderr = String::from_utf8_lossy(&output.stderr);
    stderr.lines().last().unwrap_or("failed").to_string()
}

/// A finished run's `report.json` and, if there is one, its `processes.json`.
fn run_outputs(out: &Path) -> Result<(Report, Option<ProcessReport>), String> {
    let report = match ReportFile::read(out) {
        Some(ReportFile::Monitor(r)) => *r,
        Some(ReportFile::Launcher(r)) => return Err(r.failure),
        None => return Err("no report.json".into()),
    };
    let processes = std::fs::read_to_string(out.join("processes.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok());
    Ok((report, processes))
}

/// `swarm event-floor`: [`swarm_bench::floor`] in a fresh, single-threaded process (it
/// forks the robots), in a run namespace of its own that is removed afterwards; prints
/// robot updates per second, start-up seconds and start-up CPU seconds on one line.
pub fn event_floor(args: crate::cli::EventFloorArgs) -> ExitCode {
    // Before the forks: each forked process inherits the handlers and sets its own copy.
    let stop = crate::signals::StopFlag::install();
    crate::run::machine::raise_open_file_limit();
    let scenario = match args
        .filter
        .then(|| {
            Scaled {
                name: OPEN_LOOP,
                robots: args.robots as usize,
            }
            .load(args.ticks)
        })
        .transpose()
    {
        Ok(scenario) => scenario,
        Err(e) => {
            eprintln!("event floor: {e}");
            return ExitCode::from(crate::exit::BAD_INPUT);
        }
    };
    let filter = scenario.as_ref().map(|scenario| {
        move |robot: u32| -> Box<dyn FnMut(u32, bool) -> EstimateMsg> {
            let mut localizer = Localizer::new(&scenario.model, scenario.estimator);
            let mut msg = EstimateMsg::hello(robot, std::process::id());
            Box::new(move |tick, collided| {
                if let Some(estimate) = localizer.observe(tick, collided) {
                    put_estimate(&mut msg, &estimate, localizer.posterior().as_slice());
                }
                msg
            })
        }
    });
    let run = args.run.unwrap_or_else(crate::run::plan::new_run_id);
    let result = floor::events_only_lockstep(
        &run,
        args.robots,
        args.ticks,
        floor::Legs {
            observation_samples: args.observation_samples,
            estimate_samples: args.estimate_samples,
            observation_port: args.observation_port,
            estimate_blackboard: args.estimate_blackboard,
            batches: args.batches,
        },
        filter.as_ref().map(|f| f as floor::Work),
        args.shard_size,
        stop.flag(),
    );
    remove_floor_run(&run);
    match result {
        Ok(floor) => {
            println!(
                "{} {} {}",
                floor.updates_per_s, floor.startup_s, floor.startup_cpu_s
            );
            ExitCode::SUCCESS
        }
        // A hidden process sets up no logging: the bench reads the reason from stderr.
        Err(e) => {
            eprintln!("event floor: {e}");
            if stop.is_set() {
                ExitCode::from(INTERRUPTED)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}

/// Removes what floor run `run` left. A floor that failed killed its shards, and their
/// robots die by their parent-death signal a moment later, not with them: until they are
/// gone their nodes count as alive and nothing may be removed, so this waits up to 10 s
/// for them.
fn remove_floor_run(run: &str) {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
    while swarm_transport::cleanup::remove_run(run).is_err() && std::time::Instant::now() < deadline
    {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// The event floor of `robots` robots over `ticks` lockstep ticks, in shards of
/// `shard_size` (0: one process wakes all), from `swarm event-floor` with `legs` (its
/// options, [`FLOORS`]) in a process of its own.
fn event_floor_run(
    robots: usize,
    ticks: u32,
    legs: &[&str],
    shard_size: u32,
) -> Result<FloorRun, String> {
    let robots = robots.to_string();
    let ticks = ticks.to_string();
    let shard_size = shard_size.to_string();
    let mut args = vec!["event-floor", "--robots", &robots, "--ticks", &ticks];
    args.extend(["--shard-size", &shard_size]);
    args.extend(legs);
    match own_numbers("event floor", &args)?[..] {
        [updates_per_s, startup_s, startup_cpu_s] => Ok(FloorRun {
            updates_per_s,
            startup_s,
            startup_cpu_s,
        }),
        ref other => Err(format!("event floor printed {other:?}")),
    }
}

/// The numbers a subcommand of this binary (`args`) prints on its stdout, in a process of
/// its own; its last line on stderr if it fails.
fn own_numbers(what: &str, args: &[&str]) -> Result<Vec<f64>, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let output = Command::new(exe)
        .args(args)
        .stdin(Stdio::null())
        .output()
        .map_err(|e| e.to_string())?;
    if !output.status.success() {
        return Err(last_error_line(&output));
    }
    let text = String::from_utf8_lossy(&output.stdout);
    text.split_whitespace()
        .map(str::parse)
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{what}: {e} in `{}`", text.trim()))
}

/// The row of an event floor run.
fn floor_row(
    row: &str,
    robots: usize,
    ticks: u32,
    run: Result<FloorRun, String>,
) -> TransportResult {
    match run {
        Ok(floor) => TransportResult {
            startup_s: floor.startup_s,
            startup_cpu_s: Some(floor.startup_cpu_s),
            ..lockstep_rate(row, robots, ticks, Ok(floor.updates_per_s))
        },
        Err(e) => failed(row, robots, 1, ticks, e),
    }
}

/// The row of a lockstep measurement that yields only a rate (the futex limit; the event
/// floors add their start-up, [`floor_row`]).
fn lockstep_rate(
    transport: &str,
    robots: usize,
    ticks: u32,
    rate: Result<f64, String>,
) -> TransportResult {
    match rate {
        Ok(rate) => TransportResult {
            transport: transport.into(),
            robots,
            window: 1,
            ticks,
            robot_updates_per_s: rate,
            ticks_per_s: rate / robots as f64,
            // A lockstep tick ends only once every robot has answered it.
            lost: Some(0),
            ..TransportResult::default()
        },
        Err(e) => failed(transport, robots, 1, ticks, e),
    }
}

/// Robot ranges `A..B` that split `robots` evenly over `hosts` (the last takes the rest).
fn split_evenly(robots: usize, hosts: usize) -> Vec<String> {
    let share = robots / hosts;
    (0..hosts)
        .map(|k| {
            let last = if k + 1 == hosts {
                robots
            } else {
                (k + 1) * share
            };
            format!("{}..{}", k * share, last - 1)
        })
        .collect()
}

/// The same run with every robot on robots' hosts linked by zenoh over TCP: one second
/// "host" on 127.0.0.1 (`lab` = `None`; each side in its own iceoryx2 namespace), or the
/// hosts of `lab`, each in its own network and mount namespace, the robots split evenly.
/// Each tick crosses the link twice.
fn zenoh_run(
    scenario: Scaled,
    ticks: u32,
    window: u32,
    out: &Path,
    lab: Option<&swarm_netlab::Lab>,
) -> Result<(Report, Option<ProcessReport>), String> {
    let endpoint = match lab {
        Some(lab) => format!("tcp/{}:7447", lab.run_address()),
        None => {
            let port = std::net::TcpListener::bind("127.0.0.1:0")
                .and_then(|l| l.local_addr())
                .map_err(|e| e.to_string())?
                .port();
            format!("tcp/127.0.0.1:{port}")
        }
    };
    let ranges = split_evenly(scenario.robots, lab.map_or(1, |l| l.hosts()));
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let mut main = run_command(scenario, ticks, window, out)?;
    main.args([
        "--no-trace",
        "--listen",
        &endpoint,
        "--remote-robots",
        &ranges.join(","),
    ]);
    if let Some(lab) = lab {
        main = lab.run_command(&exe, main.get_args());
        main.stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped());
    }
    let main = main.spawn().map_err(|e| e.to_string())?;
    let mut hosts = Vec::new();
    for (k, range) in ranges.iter().enumerate() {
        let name = format!("bench{k}");
        let credential = wait_for_credential(out, k)?;
        let args = [
            "host",
            "--quiet",
            "--connect",
            &endpoint,
            "--robots",
            range,
            "--credential",
            &credential,
            "--name",
            &name,
        ];
        let mut host = match lab {
            Some(lab) => lab.host_command(k, &exe, args, &out.join(format!("host{k}-shm-left"))),
            None => {
                let mut cmd = Command::new(&exe);
                cmd.args(args);
                cmd
            }
        };
        hosts.push(
            host.stdin(Stdio::null())
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .map_err(|e| e.to_string())?,
        );
    }
    let mut outputs = Vec::new();
    for (k, host) in hosts.into_iter().enumerate() {
        let o = host.wait_with_output().map_err(|e| e.to_string())?;
        outputs.push((format!("host {k}"), o));
    }
    let main = main.wait_with_output().map_err(|e| e.to_string())?;
    outputs.push(("run".into(), main));
    for (what, o) in &outputs {
        if !o.status.success() {
            return Err(format!("{what}: {}", last_error_line(o)));
        }
    }
    run_outputs(out)
}

/// The credential file the run in `out` writes for share `share`, once written.
fn wait_for_credential(out: &Path, share: usize) -> Result<String, String> {
    let file = crate::run::credentials::share_file(out, share);
    let started = std::time::Instant::now();
    while !std::fs::read_to_string(&file).is_ok_and(|t| t.ends_with('\n')) {
        if started.elapsed() > std::time::Duration::from_secs(60) {
            return Err(format!("the run never wrote {}", file.display()));
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    Ok(file.display().to_string())
}

fn from_report(
    transport: &str,
    robots: usize,
    window: u32,
    ticks: u32,
    report: &Report,
    processes: Option<&ProcessReport>,
) -> TransportResult {
    let t = &report.timing;
    let mut r = TransportResult {
        transport: transport.into(),
        robots,
        window,
        ticks,
        wall_s: t.wall_s,
        ticks_per_s: t.ticks_per_s,
        robot_updates_per_s: t.robot_updates_per_s,
        latency_us_p50: t.latency_us_p50,
        latency_us_p99: t.latency_us_p99,
        lost: Some(report.lost),
        ..TransportResult::default()
    };
    if let Some(p) = processes {
        r.startup_s = p.startup_s;
        r.startup_cpu_s = Some(p.startup_cpu_s);
        r.cpu_s_world = Some(p.world.cpu_s_total);
        r.cpu_s_monitor = Some(p.monitor.cpu_s_total);
        r.cpu_s_shards = Some(p.shard.cpu_s_total);
        r.cpu_s_robots = Some(p.robot.cpu_s_total);
        // The ticks after the launcher's resource sample, without start-up.
        let updates = robots as f64 * (f64::from(ticks) - f64::from(p.sample_tick));
        let steady = |groups: &[&GroupUsage]| -> Option<f64> {
            let cpu: f64 = groups
                .iter()
                .map(|g| g.cpu_s_total - g.cpu_s_at_sample)
                .sum();
            (updates > 0.0).then(|| cpu * 1e6 / updates)
        };
        r.cpu_us_per_update_fanout = steady(&[&p.world, &p.monitor, &p.shard]);
        r.cpu_us_per_update_robots = steady(&[&p.robot]);
        r.pss_kib_per_robot = p.robot_pss_kib_mean;
        r.pss_kib_total = Some(
            [&p.world, &p.monitor, &p.shard, &p.robot]
                .iter()
                .map(|g| g.pss_kib_of_all())
                .sum(),
        );
        r.world_fds = Some(p.world.fds_max);
        r.world_maps = Some(p.world.maps_max);
        r.shard_fds_max = Some(p.shard.fds_max);
        r.shm_bytes = Some(p.shm_bytes);
    }
    r
}

/// `swarm bench`.
pub fn run(args: BenchArgs) -> Result<()> {
    let mut plan = BenchPlan::of(&args).map_err(Error::BadInput)?;
    crate::run::machine::raise_open_file_limit();
    let mut notes = Vec::new();
    let python_rows = plan.sizes.iter().any(|n| plan.python_sizes.contains(n));
    if let Some(missing) = python_rows
        .then(|| python_missing(&args.python_robot))
        .flatten()
    {
        notes.push(format!("no Python rows: {missing}"));
        plan.python_sizes.clear();
    }
    let bar = progress_bar(&plan, &args);
    let mut results = Vec::new();
    for &n in &plan.sizes {
        bench_size(&plan, &args, n, &bar, &mut results, &mut notes).map_err(Error::BadInput)?;
    }
    if !cfg!(feature = "zenoh") && !plan.zenoh_sizes.is_empty() {
        notes.push(
            "no zenoh hop: this swarm was built without the `zenoh` feature \
             (cargo build --release --features zenoh)"
                .to_string(),
        );
    }
    bench_links(&plan, &args, &bar, &mut results, &mut notes);
    bar.finish_and_clear();
    write_results(&plan, &args, &results, notes)
}

/// What `swarm bench` is to run, from its flags, checked before anything runs.
struct BenchPlan {
    sizes: Vec<usize>,
    windows: Vec<u32>,
    socket_windows: Vec<u32>,
    /// Both sweeps' windows, each once, in order.
    all_windows: Vec<u32>,
    zenoh_sizes: Vec<usize>,
    /// W = 1 and the largest window, where batching shows.
    zenoh_windows: Vec<u32>,
    host_counts: Vec<usize>,
    sandbox_sizes: Vec<usize>,
    /// Sizes with a Python row, empty if its interpreter or script is missing.
    python_sizes: Vec<usize>,
    out: PathBuf,
}

/// A list of counts (`1000,5000`), empty if `list` is blank.
fn counts_or_none(flag: &str, list: &str) -> Result<Vec<usize>, String> {
    if list.trim().is_empty() {
        return Ok(Vec::new());
    }
    parse_counts(list).map_err(|e| format!("{flag} {list}: {e}"))
}

/// A list of windows, each at most [`MAX_WINDOW`].
fn windows_of(flag: &str, list: &str) -> Result<Vec<u32>, String> {
    match parse_counts(list) {
        Ok(v) if v.iter().all(|w| *w <= MAX_WINDOW as usize) => {
            Ok(v.into_iter().map(|w| w as u32).collect())
        }
        Ok(_) => Err(format!("{flag} {list}: at most {MAX_WINDOW}")),
        Err(e) => Err(format!("{flag} {list}: {e}")),
    }
}

impl BenchPlan {
    fn of(args: &BenchArgs) -> Result<Self, String> {
        let sizes =
            parse_counts(&args.robots).map_err(|e| format!("--robots {}: {e}", args.robots))?;
        let windows = windows_of("--window", &args.window)?;
        let socket_windows = windows_of("--socket-window", &args.socket_window)?;
        let mut all_windows: Vec<u32> = windows.iter().chain(&socket_windows).copied().collect();
        all_windows.sort_unstable();
        all_windows.dedup();
        // Every size must fit the machine before anything runs (as `swarm run` checks).
        let largest_window = windows.iter().copied().max().unwrap_or(1);
        for &n in &sizes {
            fits(n, largest_window, args)
                .map_err(|e| format!("--robots {}: N = {n}: {e}", args.robots))?;
        }
        let out = args
            .out
            .clone()
            .unwrap_or_else(|| crate::output::default_out_dir("bench", 1));
        if out.join("bench.json").exists() {
            return Err(format!("--out {}: holds an earlier bench", out.display()));
        }
        crate::output::check_out_dir(&out)?;
        std::fs::create_dir_all(out.join("runs")).map_err(|e| e.to_string())?;
        let zenoh_sizes = counts_or_none("--zenoh-robots", &args.zenoh_robots)?;
        let mut zenoh_windows = vec![1];
        zenoh_windows.extend(windows.iter().copied().filter(|w| *w > 1).max());
        let host_counts = counts_or_none("--hosts", &args.hosts)?;
        if !host_counts
            .iter()
            .all(|k| (1..=args.hosts_robots).contains(k))
        {
            return Err(format!(
                "--hosts {}: between 1 and --hosts-robots ({}) hosts",
                args.hosts, args.hosts_robots
            ));
        }
        let sandbox_sizes = counts_or_none("--sandbox-robots", &args.sandbox_robots)?;
        let python_sizes = counts_or_none("--python-robots", &args.python_robots)?;
        Ok(Self {
            sizes,
            windows,
            socket_windows,
            all_windows,
            zenoh_sizes,
            zenoh_windows,
            host_counts,
            sandbox_sizes,
            python_sizes,
            out,
        })
    }
}

/// Whether a run of `n` robots fits this machine (as `swarm run` checks it).
fn fits(n: usize, window: u32, args: &BenchArgs) -> Result<(), String> {
    let n = u32::try_from(n).map_err(|_| format!("at most {} robots", u32::MAX))?;
    let ticks = ticks_for(n as usize, 1, args.work * 10, args.ticks);
    let shard_size = crate::run::machine::default_shard_size_for(
        n,
        crate::run::machine::open_file_limit(),
        crate::run::machine::ShardRobots::InRunNamespace,
    );
    crate::run::machine::check_run_size(n, ticks)?;
    crate::run::machine::check_machine_limits(n, shard_size)?;
    crate::run::machine::check_shm(&format!("--window {window}"), n, window)
}

/// A progress bar over every run of the plan (hidden off a terminal).
fn progress_bar(plan: &BenchPlan, args: &BenchArgs) -> ProgressBar {
    let zenoh_runs = if cfg!(feature = "zenoh") {
        ((plan.zenoh_sizes.len() + plan.host_counts.len()) * plan.zenoh_windows.len()) as u64
    } else {
        0
    };
    // In-process; the lockstep rows (the transports at W = 1, the floors and the futex
    // limit), each once per round; then the other windows of each transport.
    let lockstep_per_round = (plan.windows.contains(&1) as usize
        + plan.socket_windows.contains(&1) as usize
        + floor_count(args.floors)
        + 1) as u64;
    let trace_runs = u64::from(args.rounds)
        * TRACE_ROWS.len() as u64
        * (plan.sizes.iter())
            .filter(|n| **n <= TRACE_MAX_ROBOTS && plan.windows.contains(&1))
            .count() as u64;
    let program_runs = u64::from(args.rounds)
        * (plan.sizes.iter())
            .map(|n| {
                2 * plan.sandbox_sizes.contains(n) as usize + plan.python_sizes.contains(n) as usize
            })
            .sum::<usize>() as u64;
    let windowed = (plan.windows.iter().filter(|&&w| w > 1).count()
        + plan.socket_windows.iter().filter(|&&w| w > 1).count()) as u64;
    let per_size = 1 + u64::from(args.rounds) * lockstep_per_round + windowed;
    let closed_loop_runs = plan.sizes.len() as u64;
    let total = per_size * plan.sizes.len() as u64
        + closed_loop_runs
        + zenoh_runs
        + program_runs
        + trace_runs;
    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::new(total)
    } else {
        ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden())
    };
    bar.set_style(
        ProgressStyle::with_template("{spinner} bench [{bar:30}] {pos}/{len}  {msg}")
            .expect("template")
            .progress_chars("=> "),
    );
    bar
}

/// Every row of swarm size `n` on this host: in-process, the lockstep rows by rounds, the
/// other windows, robots that act.
fn bench_size(
    plan: &BenchPlan,
    args: &BenchArgs,
    n: usize,
    bar: &ProgressBar,
    results: &mut Vec<TransportResult>,
    notes: &mut Vec<String>,
) -> Result<(), String> {
    let ticks = ticks_for(n, 1, args.work, args.ticks);
    let open_loop = Scaled {
        name: OPEN_LOOP,
        robots: n,
    };
    let scenario = open_loop.load(ticks)?;
    bar.set_message(format!("N = {n}: in-process"));
    let dir = plan.out.join("runs").join(format!("n{n}-in-process"));
    // Ten times the work: at millions of updates per second the others' amount is
    // over in tens of milliseconds, too short to time on a shared machine.
    let in_process_ticks = ticks_for(n, 1, args.work * 10, args.ticks);
    results.push(
        match swarm_run(open_loop, in_process_ticks, 1, &dir, true) {
            Ok((report, _)) => from_report("in-process", n, 1, in_process_ticks, &report, None),
            Err(e) => failed("in-process", n, 1, in_process_ticks, e),
        },
    );
    bar.inc(1);
    let mut lockstep: Vec<LockstepRow> = Vec::new();
    let built_in = plan.windows.contains(&1).then_some(lockstep.len());
    if plan.windows.contains(&1) {
        let out = &plan.out;
        lockstep.push((
            "iceoryx2, window 1".into(),
            Box::new(move |round| {
                let dir = out
                    .join("runs")
                    .join(format!("n{n}-iceoryx2-w1-r{}", round + 1));
                iceoryx2_row(BUILT_IN_ROW, open_loop, 1, ticks, &dir)
            }),
        ));
    }
    if plan.socket_windows.contains(&1) {
        let scenario = &scenario;
        lockstep.push((
            "unix sockets, window 1".into(),
            Box::new(move |_| socket_row(scenario, n, 1, ticks)),
        ));
    }
    lockstep.extend(lockstep_bounds(n, ticks, args.floors));
    let first_program = lockstep.len();
    lockstep.extend(program_rows(plan, args, open_loop, ticks));
    let programs: Vec<usize> = (first_program..lockstep.len()).collect();
    if n <= TRACE_MAX_ROBOTS && plan.windows.contains(&1) {
        lockstep.extend(trace_rows(&plan.out, open_loop, ticks));
    }
    let groups = program_group(lockstep.len(), built_in, &programs);
    results.extend(interleaved(&lockstep, &groups, args.rounds, bar, n));
    // What the filters add to a system call, measured next to the program rows.
    let seccomp = plan.sandbox_sizes.contains(&n).then(seccomp_cost);
    if let Some(note) = seccomp.and_then(|per_call| sandbox_cost(results, n, per_call)) {
        notes.push(note);
    }
    if let Some(note) = trace_cost(results, n) {
        notes.push(note);
    }
    for &w in plan.all_windows.iter().filter(|&&w| w > 1) {
        let ticks = ticks_for(n, w, args.work, args.ticks);
        if plan.windows.contains(&w) {
            bar.set_message(format!("N = {n}: iceoryx2, window {w}"));
            let dir = plan.out.join("runs").join(format!("n{n}-iceoryx2-w{w}"));
            results.push(iceoryx2_row(BUILT_IN_ROW, open_loop, w, ticks, &dir));
            bar.inc(1);
        }
        if !plan.socket_windows.contains(&w) {
            continue;
        }
        bar.set_message(format!("N = {n}: unix sockets, window {w}"));
        results.push(socket_row(&scenario, n, w, ticks));
        bar.inc(1);
    }
    // Robots that act: the world waits for every robot's action (delay 1), lockstep.
    bar.set_message(format!("N = {n}: iceoryx2 closed loop, lockstep"));
    results.push(closed_loop_row(plan, args, n));
    bar.inc(1);
    Ok(())
}

/// The lockstep rows of robot programs at `scenario`'s size: the SDK's, sandboxed and not
/// (at the sizes of `--sandbox-robots`), and the Python robot (`--python-robots`).
fn program_rows<'a>(
    plan: &'a BenchPlan,
    args: &'a BenchArgs,
    open_loop: Scaled,
    ticks: u32,
) -> Vec<LockstepRow<'a>> {
    let n = open_loop.robots;
    let mut rows: Vec<LockstepRow<'a>> = Vec::new();
    if plan.sandbox_sizes.contains(&n) {
        for (name, no_sandbox) in [(SANDBOXED_ROW, false), (UNSANDBOXED_ROW, true)] {
            let out = &plan.out;
            let tag = if no_sandbox {
                "unsandboxed"
            } else {
                "sandboxed"
            };
            rows.push((
                name.into(),
                Box::new(move |round| {
                    let dir = out
                        .join("runs")
                        .join(format!("n{n}-programs-{tag}-r{}", round + 1));
                    let program = RobotProgram::Sdk { no_sandbox };
                    program_row(name, open_loop, ticks, &dir, &program)
                }),
            ));
        }
    }
    if plan.python_sizes.contains(&n) {
        let out = &plan.out;
        // A tenth of the work: a Python robot updates about ten times slower, and its
        // start-up (about 0.1 s per robot) would otherwise lengthen the default bench by
        // minutes.
        let python_ticks = ticks_for(n, 1, args.work / 10, args.ticks);
        rows.push((
            PYTHON_ROW.into(),
            Box::new(move |round| {
                let dir = out.join("runs").join(format!("n{n}-python-r{}", round + 1));
                let program = RobotProgram::Python(&args.python_robot);
                program_row(PYTHON_ROW, open_loop, python_ticks, &dir, &program)
            }),
        ));
    }
    rows
}

/// The closed-loop row of `n` robots: ring10-home, lockstep.
fn closed_loop_row(plan: &BenchPlan, args: &BenchArgs, n: usize) -> TransportResult {
    let ticks = ticks_for(n, 1, args.work, args.ticks);
    let dir = plan.out.join("runs").join(format!("n{n}-closed-loop-w1"));
    let closed_loop = Scaled {
        name: CLOSED_LOOP,
        robots: n,
    };
    iceoryx2_row(CLOSED_LOOP_ROW, closed_loop, 1, ticks, &dir)
}

/// The rows over the zenoh link: a second "host" on loopback, then hosts in network
/// namespaces of their own.
fn bench_links(
    plan: &BenchPlan,
    args: &BenchArgs,
    bar: &ProgressBar,
    results: &mut Vec<TransportResult>,
    notes: &mut Vec<String>,
) {
    // Loopback rows (a second "host" on 127.0.0.1), then rows across namespaces.
    let mut placements: Vec<(usize, Option<usize>)> = plan
        .zenoh_sizes
        .iter()
        .filter(|_| cfg!(feature = "zenoh"))
        .map(|n| (*n, None))
        .collect();
    if cfg!(feature = "zenoh") && !plan.host_counts.is_empty() {
        match swarm_netlab::Lab::available() {
            Ok(()) => placements.extend(
                plan.host_counts
                    .iter()
                    .map(|k| (args.hosts_robots, Some(*k))),
            ),
            Err(why) => notes.push(format!("no rows across namespaces: {why}")),
        }
    }
    for (n, hosts) in placements {
        let open_loop = Scaled {
            name: OPEN_LOOP,
            robots: n,
        };
        let transport = match hosts {
            None => "iceoryx2+zenoh".to_string(),
            Some(1) => "iceoryx2+zenoh, 1 host (netns)".to_string(),
            Some(k) => format!("iceoryx2+zenoh, {k} hosts (netns)"),
        };
        for &w in &plan.zenoh_windows {
            let ticks = ticks_for(n, w, args.work, args.ticks);
            bar.set_message(format!("N = {n}: {transport}, window {w}"));
            let dir = plan.out.join("runs").join(match hosts {
                None => format!("n{n}-zenoh-w{w}"),
                Some(k) => format!("n{n}-zenoh-{k}hosts-w{w}"),
            });
            let lab = match hosts.map(swarm_netlab::Lab::new).transpose() {
                Ok(lab) => lab,
                Err(e) => {
                    results.push(failed(&transport, n, w, ticks, e));
                    bar.inc(1);
                    continue;
                }
            };
            results.push(match zenoh_run(open_loop, ticks, w, &dir, lab.as_ref()) {
                Ok((report, processes)) => {
                    let mut r = from_report(&transport, n, w, ticks, &report, processes.as_ref());
                    // The robots and shards run under `swarm host`, which this run's
                    // process accounting does not see.
                    r.cpu_s_robots = None;
                    r.cpu_s_shards = None;
                    r.startup_cpu_s = None;
                    r.cpu_us_per_update_fanout = None;
                    r.cpu_us_per_update_robots = None;
                    r.pss_kib_per_robot = None;
                    r.pss_kib_total = None;
                    r.shard_fds_max = None;
                    r
                }
                Err(e) => failed(&transport, n, w, ticks, e),
            });
            bar.inc(1);
        }
    }
}

/// Writes `bench.json`, `bench.md` and the plot, and prints the table.
fn write_results(
    plan: &BenchPlan,
    args: &BenchArgs,
    results: &[TransportResult],
    notes: Vec<String>,
) -> Result<()> {
    let paired = paired_ratios(results);
    let mut table = markdown(results);
    if !paired.is_empty() {
        table.push_str(&format!(
            "\n{PAIRED_HEADING}\n\n{}",
            paired_markdown(&paired)
        ));
    }
    let json = serde_json::json!({
        "machine": { "cpus": std::thread::available_parallelism().map(|n| n.get()).unwrap_or(0) },
        "work_per_run": args.work,
        "results": results,
        "paired_ratios": paired,
        "notes": notes,
    });
    let written = std::fs::write(
        plan.out.join("bench.json"),
        serde_json::to_string_pretty(&json).expect("json") + "\n",
    )
    .and_then(|_| std::fs::write(plan.out.join("bench.md"), &table))
    .map_err(|e| e.to_string())
    .and_then(|_| plot(&plan.out, results));
    written.map_err(|e| Error::failed(format!("writing results: {e}")))?;
    say!("{table}");
    say!("files: {}/bench.{{json,md,svg,png}}", plan.out.display());
    if results
        .iter()
        .any(|r| r.error.is_some() || r.lost.is_some_and(|lost| lost != 0))
    {
        return Err(Error::failed(
            "some runs failed or lost messages (see the table)",
        ));
    }
    Ok(())
}

/// The row `transport` of `swarm run` of `scenario` over iceoryx2 at window `w`, in `dir`.
fn iceoryx2_row(
    transport: &str,
    scenario: Scaled,
    w: u32,
    ticks: u32,
    dir: &Path,
) -> TransportResult {
    let n = scenario.robots;
    match swarm_run(scenario, ticks, w, dir, false) {
        Ok((report, processes)) => from_report(transport, n, w, ticks, &report, processes.as_ref()),
        Err(e) => failed(transport, n, w, ticks, e),
    }
}

/// The rows of robot programs: every robot [`SDK_ROBOT`] (the SDK's loop around the built-in
/// filter, started as a program of the user's would be), sandboxed and not.
pub const SANDBOXED_ROW: &str = "robot programs (SDK), sandboxed";
/// See [`SANDBOXED_ROW`].
pub const UNSANDBOXED_ROW: &str = "robot programs (SDK), --no-sandbox";

/// Why the Python robot `command` cannot run here, if it cannot: a path in it (the
/// interpreter, the script) that is not there.
fn python_missing(command: &str) -> Option<String> {
    let words = shell_words::split(command).ok()?;
    words
        .iter()
        .take(2)
        .filter(|w| w.contains('/'))
        .find(|w| !Path::new(w).exists())
        .map(|w| {
            format!(
                "{w} is not there (scripts/python-venv.sh makes the venv; --python-robots '' skips the rows)"
            )
        })
}

/// `command` with its relative paths (words with a `/`) made absolute, so that it runs the
/// same from a robot's sandbox.
fn absolute_paths(command: &str) -> String {
    let Ok(words) = shell_words::split(command) else {
        return command.to_string();
    };
    let cwd = std::env::current_dir().unwrap_or_default();
    let words: Vec<String> = words
        .into_iter()
        .map(|w| match w.contains('/') && !w.starts_with('/') {
            true => cwd.join(&w).display().to_string(),
            false => w,
        })
        .collect();
    shell_words::join(words)
}

/// The robot program of the SDK rows: `src/bin/swarm-sdk-robot.rs`, linked statically as
/// the own-robot guide advises, built beside the `swarm` binary.
pub const SDK_ROBOT: &str = "swarm-sdk-robot";

/// Where [`SDK_ROBOT`] is: beside this binary.
fn sdk_robot() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("this binary's path: {e}"))?;
    let program = exe.with_file_name(SDK_ROBOT);
    match program.is_file() {
        true => Ok(program),
        false => Err(format!(
            "{} is not there (`cargo build --release` builds it beside {})",
            program.display(),
            exe.display()
        )),
    }
}

/// The row of Python robots: every robot `--python-robot` (by default the 40-line example
/// on the `swarm_robot` package), sandboxed.
pub const PYTHON_ROW: &str = "robot programs (Python), sandboxed";

/// How long the Python rows' runs wait for every robot to connect, in seconds (`swarm
/// run` waits 60 by default).
const PYTHON_CONNECT_TIMEOUT_S: &str = "900";

/// Which robot program a row runs.
enum RobotProgram<'a> {
    /// [`SDK_ROBOT`], in its sandbox unless `no_sandbox`.
    Sdk { no_sandbox: bool },
    /// This Python command line, sandboxed.
    Python(&'a str),
}

/// The row `transport` of a lockstep run whose every robot is `program`.
fn program_row(
    transport: &str,
    scenario: Scaled,
    ticks: u32,
    dir: &Path,
    program: &RobotProgram,
) -> TransportResult {
    let n = scenario.robots;
    let (command, no_sandbox) = match program {
        RobotProgram::Sdk { no_sandbox } => match sdk_robot() {
            Ok(exe) => (
                shell_words::quote(&exe.display().to_string()).into_owned(),
                *no_sandbox,
            ),
            Err(e) => return failed(transport, n, 1, ticks, e),
        },
        RobotProgram::Python(command) => (absolute_paths(command), false),
    };
    let mut extra = vec!["--no-trace", "--robot-cmd", command.as_str()];
    if no_sandbox {
        extra.push("--no-sandbox");
    }
    if let RobotProgram::Python(_) = program {
        // A thousand Python robots take about two minutes to start on two cores (each
        // imports numpy and iceoryx2): the row measures their rate once they are in.
        extra.extend(["--connect-timeout", PYTHON_CONNECT_TIMEOUT_S]);
    }
    match swarm_run_with(scenario, ticks, 1, dir, &extra) {
        Ok((report, processes)) => from_report(transport, n, 1, ticks, &report, processes.as_ref()),
        Err(e) => failed(transport, n, 1, ticks, e),
    }
}

/// The rows with the trace on (lockstep, iceoryx2, up to N = 1,000), by format: what
/// writing it costs the monitor per row, against the window-1 row without a trace.
pub const TRACE_ROWS: [(&str, &str); 2] = [
    ("iceoryx2, window 1, trace.csv", "csv"),
    ("iceoryx2, window 1, trace.parquet", "parquet"),
];

/// The [`TRACE_ROWS`] of `scenario`, to run in rounds with the other lockstep rows.
fn trace_rows(out: &Path, scenario: Scaled, ticks: u32) -> Vec<LockstepRow<'_>> {
    let n = scenario.robots;
    TRACE_ROWS
        .into_iter()
        .map(|(name, format)| -> LockstepRow<'_> {
            (
                name.into(),
                Box::new(move |round| {
                    let dir = out
                        .join("runs")
                        .join(format!("n{n}-trace-{format}-r{}", round + 1));
                    traced_row(name, scenario, ticks, &dir, format)
                }),
            )
        })
        .collect()
}

/// The row `transport`: a lockstep run writing its trace as `format`.
fn traced_row(
    transport: &str,
    scenario: Scaled,
    ticks: u32,
    dir: &Path,
    format: &str,
) -> TransportResult {
    let n = scenario.robots;
    match swarm_run_with(scenario, ticks, 1, dir, &["--trace-format", format]) {
        Ok((report, processes)) => from_report(transport, n, 1, ticks, &report, processes.as_ref()),
        Err(e) => failed(transport, n, 1, ticks, e),
    }
}

/// The monitor's CPU per trace row at `n` robots, from the trace rows and the window-1
/// row without a trace (median rounds).
fn trace_cost(results: &[TransportResult], n: usize) -> Option<String> {
    let per_row = |name: &str| {
        let r = results
            .iter()
            .find(|r| r.transport == name && r.robots == n && r.window == 1 && r.error.is_none())?;
        Some(r.cpu_s_monitor? * 1e6 / (n as f64 * f64::from(r.ticks)))
    };
    let none = per_row(BUILT_IN_ROW)?;
    let csv = per_row(TRACE_ROWS[0].0)?;
    let parquet = per_row(TRACE_ROWS[1].0)?;
    Some(format!(
        "the trace's cost to the monitor at N = {n} (median rounds): {none:.3} µs of CPU per \
         robot-tick without a trace, {csv:.3} with trace.csv, {parquet:.3} with trace.parquet"
    ))
}

/// What the sandbox costs, from the two program rows of `n` robots: robot updates per
/// second sandboxed over unsandboxed, the start-up it adds per robot, and `seccomp`, what
/// its filters add to a system call ([`seccomp_cost`]).
fn sandbox_cost(
    results: &[TransportResult],
    n: usize,
    seccomp: Result<(f64, f64), String>,
) -> Option<String> {
    let row = |name: &str| {
        results
            .iter()
            .find(|r| r.transport == name && r.robots == n && r.error.is_none())
    };
    let (on, off) = (row(SANDBOXED_ROW)?, row(UNSANDBOXED_ROW)?);
    let per_call = match seccomp {
        Ok((without, with)) => format!(
            "; the seccomp filters add {:.0} ns to a system call that passes them (a futex \
             wake: {without:.0} ns without, {with:.0} ns under them)",
            with - without
        ),
        Err(e) => format!("; the seccomp filters' cost per system call was not measured: {e}"),
    };
    Some(format!(
        "sandbox cost at N = {n} (median rounds): robot updates/s {:.0} sandboxed, {:.0} without, \
         ratio {:.3}; start-up {:.2} s and {:.2} s, {:+.3} ms per robot{per_call}",
        on.robot_updates_per_s,
        off.robot_updates_per_s,
        on.robot_updates_per_s / off.robot_updates_per_s,
        on.startup_s,
        off.startup_s,
        (on.startup_s - off.startup_s) * 1e3 / n as f64
    ))
}

/// `swarm seccomp-cost` in a process of its own (the filters stay on the process that
/// applies them): a system call's nanoseconds without and under the sandbox's filters.
fn seccomp_cost() -> Result<(f64, f64), String> {
    match own_numbers("seccomp cost", &["seccomp-cost"])?[..] {
        [without, with] => Ok((without, with)),
        ref other => Err(format!("seccomp cost printed {other:?}")),
    }
}

/// The Unix-socket baseline of `scenario` (`n` robots, `ticks` ticks) at window `w`.
fn socket_row(scenario: &Scenario, n: usize, w: u32, ticks: u32) -> TransportResult {
    let scenario = Scenario {
        ticks,
        ..scenario.clone()
    };
    match sockets::run(&scenario, w, 1) {
        Ok(mut r) => {
            r.transport = "unix-sockets".into();
            r.robots = n;
            r.window = w;
            r.ticks = ticks;
            r.ticks_per_s = f64::from(ticks) / r.wall_s;
            r
        }
        Err(e) => failed("unix-sockets", n, w, ticks, e),
    }
}

fn failed(transport: &str, robots: usize, window: u32, ticks: u32, e: String) -> TransportResult {
    TransportResult {
        transport: transport.into(),
        robots,
        window,
        ticks,
        robot_updates_per_s: f64::NAN,
        error: Some(e),
        ..TransportResult::default()
    }
}

fn opt<T: std::fmt::Display>(v: Option<T>) -> String {
    v.map_or("–".into(), |v| v.to_string())
}

/// The table: one row per (N, transport, window), with ratios measured in the same bench.
fn markdown(results: &[TransportResult]) -> String {
    let header = [
        "N",
        "transport",
        "W",
        "start-up s / CPU s",
        "robot-updates/s",
    ]
    .into_iter()
    .chain(BOUND_COLUMNS)
    .chain([
        "latency p50 / p99 µs",
        "CPU s world / monitor / shards / robots",
        "CPU µs per update: fan-out / robots",
        "PSS KiB per robot / total MiB",
        "world fds / maps",
        "shard fds",
        "/dev/shm MiB",
        "lost",
    ])
    .collect::<Vec<_>>();
    let rows = results.iter().map(|r| {
        let same_n = |t: &str, w: u32| {
            results
                .iter()
                .find(|x| x.robots == r.robots && x.transport == t && x.window == w)
                .map(|x| x.robot_updates_per_s)
        };
        let ratio = |base: Option<f64>| match base {
            Some(b) if b > 0.0 && r.robot_updates_per_s.is_finite() => {
                format!("{:.2}x", r.robot_updates_per_s / b)
            }
            _ => "–".into(),
        };
        let f1 = |v: Option<f64>| v.map_or("–".into(), |v| format!("{v:.1}"));
        let rate = if let Some(e) = &r.error {
            format!("failed: {e}")
        } else {
            format!("{:.0}", r.robot_updates_per_s)
        };
        let mut line = vec![
            r.robots.to_string(),
            r.transport.clone(),
            r.window.to_string(),
            match (r.startup_s > 0.0, r.startup_cpu_s) {
                (true, Some(cpu)) => format!("{:.2} / {cpu:.2}", r.startup_s),
                (true, None) => format!("{:.2}", r.startup_s),
                _ => "–".into(),
            },
            rate,
        ];
        line.extend(BOUNDS.iter().map(|bound| ratio(same_n(bound, 1))));
        line.extend([
            if r.latency_us_p50 > 0.0 {
                format!("{:.0} / {:.0}", r.latency_us_p50, r.latency_us_p99)
            } else {
                "–".into()
            },
            match (
                r.cpu_s_world,
                r.cpu_s_monitor,
                r.cpu_s_shards,
                r.cpu_s_robots,
            ) {
                (Some(a), Some(b), Some(c), Some(d)) => {
                    format!("{a:.1} / {b:.1} / {c:.1} / {d:.1}")
                }
                _ => "–".into(),
            },
            match (r.cpu_us_per_update_fanout, r.cpu_us_per_update_robots) {
                (Some(a), Some(b)) => format!("{a:.2} / {b:.2}"),
                _ => "–".into(),
            },
            match (r.pss_kib_per_robot, r.pss_kib_total) {
                (Some(a), Some(t)) => format!("{a:.0} / {:.0}", t as f64 / 1024.0),
                _ => "–".into(),
            },
            match (r.world_fds, r.world_maps) {
                (Some(a), Some(b)) => format!("{a} / {b}"),
                _ => "–".into(),
            },
            opt(r.shard_fds_max),
            f1(r.shm_bytes.map(|b| b as f64 / (1024.0 * 1024.0))),
            opt(r.lost),
        ]);
        line
    });
    crate::output::markdown_table(&header, rows)
}

fn plot(out: &Path, results: &[TransportResult]) -> Result<(), String> {
    let mut lines: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for r in results.iter().filter(|r| r.robot_updates_per_s.is_finite()) {
        let label = if r.transport.starts_with("iceoryx2") || r.transport == "unix-sockets" {
            format!("{} W={}", r.transport, r.window)
        } else {
            r.transport.clone()
        };
        match lines.iter_mut().find(|(l, _)| *l == label) {
            Some((_, pts)) => pts.push((r.robots as f64, r.robot_updates_per_s)),
            None => lines.push((label, vec![(r.robots as f64, r.robot_updates_per_s)])),
        }
    }
    swarm_monitor::plots::write_line_plot(
        out,
        "bench",
        "Robot updates per second on this machine",
        "robots N",
        "robot updates / s (log)",
        &lines,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round(rate: f64) -> TransportResult {
        TransportResult {
            robot_updates_per_s: rate,
            ..TransportResult::default()
        }
    }

    #[test]
    fn a_row_of_several_rounds_is_its_median_round_with_every_rate_kept() {
        let odd = median_round(vec![round(3.0), round(1.0), round(2.0)]);
        assert_eq!(odd.robot_updates_per_s, 2.0);
        assert_eq!(odd.rounds_updates_per_s, [3.0, 1.0, 2.0]);
        // Of an even number, the slower of the two middle rounds.
        let even = median_round(vec![round(4.0), round(1.0), round(3.0), round(2.0)]);
        assert_eq!(even.robot_updates_per_s, 2.0);
        let one = median_round(vec![round(5.0)]);
        assert_eq!(one.robot_updates_per_s, 5.0);
    }

    fn lockstep(transport: &str, robots: usize, rounds: &[f64]) -> TransportResult {
        TransportResult {
            transport: transport.into(),
            robots,
            window: 1,
            rounds_updates_per_s: rounds.to_vec(),
            ..median_round(rounds.iter().map(|r| round(*r)).collect())
        }
    }

    /// Rows "a" to "e" that record the order they ran in.
    fn recording_rows<'a>(
        order: &'a std::cell::RefCell<Vec<(&'static str, u32)>>,
    ) -> Vec<LockstepRow<'a>> {
        ["a", "b", "c", "d", "e"]
            .into_iter()
            .map(|name| -> LockstepRow {
                (
                    name.to_string(),
                    Box::new(move |r| {
                        order.borrow_mut().push((name, r));
                        TransportResult {
                            transport: name.into(),
                            ..round(f64::from(r))
                        }
                    }),
                )
            })
            .collect()
    }

    #[test]
    fn every_round_starts_one_row_further_along_and_each_row_keeps_its_rounds_in_order() {
        let order = std::cell::RefCell::new(Vec::new());
        let rows = recording_rows(&order);
        let rows = &rows[..3];
        let groups = program_group(3, Some(0), &[]);
        let results = interleaved(rows, &groups, 3, &ProgressBar::hidden(), 10);
        assert_eq!(
            *order.borrow(),
            [
                ("a", 0),
                ("b", 0),
                ("c", 0),
                ("b", 1),
                ("c", 1),
                ("a", 1),
                ("c", 2),
                ("a", 2),
                ("b", 2)
            ]
        );
        let names: Vec<&str> = results.iter().map(|r| r.transport.as_str()).collect();
        assert_eq!(names, ["a", "b", "c"]);
        for r in &results {
            assert_eq!(r.rounds_updates_per_s, [0.0, 1.0, 2.0]);
        }
    }

    #[test]
    fn program_rows_run_next_to_the_built_in_row_in_every_round_first_and_last_in_turn() {
        // Rows a (built-in), b, c, then the programs d and e.
        let groups = program_group(5, Some(0), &[3, 4]);
        assert_eq!(groups, [vec![3, 0, 4], vec![1], vec![2]]);
        let order = std::cell::RefCell::new(Vec::new());
        let rows = recording_rows(&order);
        let results = interleaved(&rows, &groups, 3, &ProgressBar::hidden(), 10);
        let names = |round: u32| -> String {
            (order.borrow().iter())
                .filter(|(_, r)| *r == round)
                .map(|(name, _)| *name)
                .collect()
        };
        assert_eq!(names(0), "daebc");
        assert_eq!(names(1), "bcead");
        assert_eq!(names(2), "cdaeb");
        // The tables keep the rows' order.
        let names: Vec<&str> = results.iter().map(|r| r.transport.as_str()).collect();
        assert_eq!(names, ["a", "b", "c", "d", "e"]);
        // With no built-in row or no program rows, every row runs alone.
        assert_eq!(program_group(2, None, &[1]), [vec![0], vec![1]]);
        assert_eq!(program_group(2, Some(0), &[]), [vec![0], vec![1]]);
    }

    #[test]
    fn a_paired_ratio_divides_within_each_round_before_it_takes_the_median() {
        let results = vec![
            lockstep("iceoryx2", 1000, &[98.0, 110.0, 97.0]),
            lockstep(EVENT_FLOOR_ROW, 1000, &[140.0, 110.0, 100.0]),
            // Rows of another N are never compared.
            lockstep(FILTER_FLOOR_ROW, 5000, &[1.0, 1.0, 1.0]),
        ];
        let paired = paired_ratios(&results);
        // The built-in row against the floor, and the floor against the built-in row.
        assert_eq!(paired.len(), 2, "{paired:?}");
        let p = &paired[0];
        assert_eq!((p.robots, p.transport.as_str()), (1000, "iceoryx2"));
        assert_eq!(p.of, EVENT_FLOOR_ROW);
        assert_eq!(p.rounds, [98.0 / 140.0, 1.0, 97.0 / 100.0]);
        assert_eq!(p.median, 0.97);
        // The ratio of the two rows' median rounds, which ran in different rounds: 98 / 110.
        let medians = results[0].robot_updates_per_s / results[1].robot_updates_per_s;
        assert!((medians - 98.0 / 110.0).abs() < 1e-12);
        assert_eq!(
            (paired[1].transport.as_str(), paired[1].of.as_str()),
            (EVENT_FLOOR_ROW, BUILT_IN_ROW)
        );
        assert_eq!(paired[1].median, 100.0 / 97.0);
        let table = paired_markdown(&paired);
        assert!(table.contains("| 0.97x (0.70, 1.00, 0.97) |"), "{table}");
        assert!(table.contains("| of built-in robots"), "{table}");
        assert!(table.contains("| 1.03x (1.43, 1.00, 1.03) |"), "{table}");
    }

    #[test]
    fn rows_that_failed_or_ran_other_rounds_are_not_paired() {
        let mut failed = lockstep(EVENT_FLOOR_ROW, 100, &[1.0, 2.0, 3.0]);
        failed.error = Some("a shard died".into());
        let results = vec![
            lockstep("iceoryx2", 100, &[1.0, 2.0, 3.0]),
            failed,
            lockstep(FILTER_FLOOR_ROW, 100, &[1.0, 2.0]),
            lockstep("futex-limit", 100, &[4.0, 2.0, 1.0, 8.0]),
            lockstep("iceoryx2", 200, &[1.0, 2.0, 3.0, 4.0]),
            lockstep("futex-limit", 200, &[4.0, 2.0, 1.0, 8.0]),
        ];
        let paired = paired_ratios(&results);
        let pairs: Vec<(usize, &str, &str)> = paired
            .iter()
            .map(|p| (p.robots, p.transport.as_str(), p.of.as_str()))
            .collect();
        assert_eq!(
            pairs,
            [
                (200, BUILT_IN_ROW, "futex-limit"),
                (200, "futex-limit", BUILT_IN_ROW)
            ]
        );
        // Of an even number of rounds, the lower middle ratio: 0.25, 1, 3, 0.5.
        assert_eq!(paired[0].median, 0.5);
    }

    #[test]
    fn a_row_that_failed_in_any_round_is_reported_failed() {
        let mut broken = round(f64::NAN);
        broken.error = Some("the floor stopped".into());
        let row = median_round(vec![round(3.0), broken, round(2.0)]);
        assert_eq!(row.error.as_deref(), Some("the floor stopped"));
        assert_eq!(row.rounds_updates_per_s.len(), 3);
    }
}
