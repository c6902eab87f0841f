//! `swarm bench` end to end on a small swarm: every transport runs and nothing is lost.

mod common;

use common::*;

/// The lockstep rows ran three times each, interleaved, and report their median round;
/// the windowed rows and the closed loop ran once.
fn assert_lockstep_rows_report_their_median_round(results: &[serde_json::Value]) {
    for r in results {
        let lockstep = r["window"] == 1
            && r["transport"] != "in-process"
            && r["transport"] != "iceoryx2 closed loop (home)"
            && !r["transport"].as_str().unwrap().contains("zenoh");
        match r.get("rounds_updates_per_s").map(numbers) {
            Some(mut rates) => {
                assert!(lockstep, "{r}");
                assert_eq!(rates.len(), 3, "{r}");
                rates.sort_by(f64::total_cmp);
                assert_eq!(r["robot_updates_per_s"].as_f64().unwrap(), rates[1], "{r}");
            }
            None => assert!(!lockstep, "{r}"),
        }
    }
}

/// No row failed or lost anything; the rates are what the rows' counts say.
fn assert_every_row_is_whole(results: &[serde_json::Value]) {
    for r in results {
        assert!(r["error"].is_null(), "{r}");
        if r["transport"] == "iceoryx2" || r["transport"] == "in-process" {
            // The rate is the run's estimates over its wall time.
            let updates = r["robots"].as_f64().unwrap() * r["ticks"].as_f64().unwrap();
            let expected = updates / r["wall_s"].as_f64().unwrap();
            let rate = r["robot_updates_per_s"].as_f64().unwrap();
            assert!((rate / expected - 1.0).abs() < 1e-6, "{r}");
        }
        if r["transport"] != "futex-limit" {
            assert_eq!(r["lost"], 0, "{r}");
        }
        if r["transport"] == "iceoryx2" {
            assert!(r["pss_kib_per_robot"].as_f64().unwrap() > 0.0);
            assert!(r["world_fds"].as_u64().unwrap() > 0);
            assert!(r["startup_s"].as_f64().unwrap() > 0.0);
            assert!(r["startup_cpu_s"].as_f64().unwrap() > 0.0);
        }
    }
}

/// Every lockstep row against every bound of its N (sockets, the three floors, futex) and
/// the built-in robots' row, but itself, round by round.
fn assert_paired_ratios_come_from_the_rounds(
    json: &serde_json::Value,
    results: &[serde_json::Value],
) {
    let rounds_of = |robots: &serde_json::Value, transport: &str| -> Vec<f64> {
        let row = results
            .iter()
            .find(|r| &r["robots"] == robots && r["transport"] == transport && r["window"] == 1)
            .unwrap();
        numbers(&row["rounds_updates_per_s"])
    };
    let paired = json["paired_ratios"].as_array().unwrap();
    // Per N: iceoryx2 against all five bounds; the two trace rows against them and
    // iceoryx2; each bound against the four others and iceoryx2.
    assert_eq!(paired.len(), 2 * (5 + 2 * 6 + 5 * 5), "{paired:?}");
    for p in paired {
        let (rates, bounds) = (
            rounds_of(&p["robots"], p["transport"].as_str().unwrap()),
            rounds_of(&p["robots"], p["of"].as_str().unwrap()),
        );
        let rounds = numbers(&p["rounds"]);
        let expected: Vec<f64> = rates.iter().zip(&bounds).map(|(a, b)| a / b).collect();
        assert_eq!(rounds, expected, "{p}");
        let mut sorted = expected.clone();
        sorted.sort_by(f64::total_cmp);
        assert_eq!(p["median"].as_f64().unwrap(), sorted[1], "{p}");
    }
}

/// Each floor at both sizes times its own start-up: wall time and the CPU of all its
/// processes.
fn assert_each_floor_times_its_start_up(results: &[serde_json::Value]) {
    for floor in [
        "iceoryx2 events only (floor)",
        "iceoryx2 events + board + filter",
        "iceoryx2 events + board + filter + batches",
    ] {
        let rows: Vec<_> = results.iter().filter(|r| r["transport"] == floor).collect();
        assert_eq!(rows.len(), 2, "{floor}");
        assert!(rows.iter().all(|r| {
            r["robot_updates_per_s"].as_f64().unwrap() > 0.0
                && r["startup_s"].as_f64().unwrap() > 0.0
                && r["startup_cpu_s"].as_f64().unwrap() > 0.0
        }));
    }
}

/// The trace rows at both sizes: the monitor's CPU measured, and its cost per row in the
/// notes.
fn assert_the_trace_rows_measure_the_monitor(json: &serde_json::Value) {
    let results = json["results"].as_array().unwrap();
    for format in ["trace.csv", "trace.parquet"] {
        let transport = format!("iceoryx2, window 1, {format}");
        let rows: Vec<_> = results
            .iter()
            .filter(|r| r["transport"] == *transport)
            .collect();
        assert_eq!(rows.len(), 2, "{format}");
        assert!(
            rows.iter()
                .all(|r| r["cpu_s_monitor"].as_f64().unwrap() > 0.0 && r["lost"] == 0)
        );
    }
    let notes: Vec<&str> = json["notes"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|n| n.as_str())
        .collect();
    assert!(
        notes
            .iter()
            .any(|n| n.starts_with("the trace's cost to the monitor at N = 30")),
        "{notes:?}"
    );
}

/// The rows over two hosts in namespaces of their own, where the machine allows them.
fn assert_the_rows_across_hosts_are_whole(
    results: &[serde_json::Value],
    hosts: usize,
    namespaces: Result<(), String>,
) {
    let split: Vec<_> = (results.iter())
        .filter(|r| r["transport"] == "iceoryx2+zenoh, 2 hosts (netns)")
        .collect();
    if hosts > 0 {
        assert_eq!(split.len(), 2);
        assert!(split.iter().all(|r| r["robots"] == 20 && r["lost"] == 0));
    } else if let Err(why) = namespaces {
        eprintln!("no bench rows across namespaces here: {why}");
    }
}

#[test]
fn bench_runs_every_transport_and_writes_its_table_and_plot() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "bench");
    run_ok(&[
        "bench",
        "--robots",
        "12,30",
        "--window",
        "1,4",
        "--socket-window",
        "1",
        "--ticks",
        "40",
        "--rounds",
        "3",
        "--floors",
        "all",
        "--zenoh-robots",
        "20",
        "--hosts",
        "2",
        "--hosts-robots",
        "20",
        "--out",
        out.to_str().unwrap(),
    ]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("bench.json")).unwrap()).unwrap();
    let results = json["results"].as_array().unwrap();
    let rows_of = |transport: &str| -> Vec<&serde_json::Value> {
        results
            .iter()
            .filter(|r| r["transport"] == transport)
            .collect()
    };
    // Per N: in-process, iceoryx2 at two windows and sockets at one, the closed loop
    // (lockstep), the event floor without and with boards and the filter and with the
    // batches too, futex, iceoryx2 lockstep writing trace.csv and trace.parquet; with the
    // gateway built in, 20 robots behind it at windows 1 and 4, on 127.0.0.1 and split
    // over two hosts in namespaces of their own.
    let zenoh = if cfg!(feature = "zenoh") { 2 } else { 0 };
    let namespaces = swarm_netlab::Lab::available();
    let hosts = if cfg!(feature = "zenoh") && namespaces.is_ok() {
        2
    } else {
        0
    };
    assert_eq!(
        results.len(),
        2 * (1 + 2 + 1 + 1 + 3 + 1 + 2) + zenoh + hosts
    );
    assert_the_trace_rows_measure_the_monitor(&json);
    let windows_of = |transport: &str| -> Vec<u64> {
        rows_of(transport)
            .iter()
            .map(|r| r["window"].as_u64().unwrap())
            .collect()
    };
    assert_eq!(windows_of("iceoryx2"), [1, 4, 1, 4]);
    assert_eq!(windows_of("unix-sockets"), [1, 1]);
    assert_each_floor_times_its_start_up(results);
    assert_the_rows_across_hosts_are_whole(results, hosts, namespaces);
    let closed = rows_of("iceoryx2 closed loop (home)");
    assert_eq!(closed.len(), 2);
    assert!(closed.iter().all(|r| r["window"] == 1 && r["lost"] == 0));
    if cfg!(feature = "zenoh") {
        let hop = rows_of("iceoryx2+zenoh");
        assert_eq!(hop.len(), 2);
        assert!(hop.iter().all(|r| r["robots"] == 20 && r["lost"] == 0));
    } else {
        assert!(
            json["notes"][0]
                .as_str()
                .unwrap()
                .contains("--features zenoh")
        );
    }
    assert_lockstep_rows_report_their_median_round(results);
    assert_every_row_is_whole(results);
    assert_paired_ratios_come_from_the_rounds(&json, results);
    let table = std::fs::read_to_string(out.join("bench.md")).unwrap();
    assert!(table.contains("Lockstep rows paired by round"), "{table}");
    let row_of =
        |line: &str| -> Vec<String> { line.split('|').map(|c| c.trim().to_string()).collect() };
    assert!(
        table
            .lines()
            .map(row_of)
            .any(|r| r.len() > 4 && r[1] == "30" && r[2] == "iceoryx2" && r[3] == "4"),
        "{table}"
    );
    assert!(out.join("bench.svg").exists() && out.join("bench.png").exists());
}

#[test]
fn a_swarm_beyond_the_process_limit_is_refused_before_anything_starts() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = tmp.path().join("huge.toml");
    let ring = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/config/scenarios/ring10.toml"
    ))
    .unwrap()
    .replace("robots = 45", "robots = 100000")
    .replace("length = 0.2", "length = 500.0");
    std::fs::write(&scenario, ring).unwrap();
    let out = out_dir(&tmp, "never");
    let result = run(&[
        "run",
        "--scenario",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(result.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(
        stderr.contains("pid_max") || stderr.contains("RLIMIT_NPROC"),
        "{stderr}"
    );
    assert!(!out.exists());
}

/// A run namespace of this test's own: tests run at once, so the clock alone (to about a
/// millisecond) does not tell them apart; the test's name does.
fn floor_run_id(test: &str) -> String {
    use std::hash::{Hash, Hasher};
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_nanos() as u64;
    let mut name = std::collections::hash_map::DefaultHasher::new();
    test.hash(&mut name);
    format!(
        "{:07x}{:04x}",
        (nanos >> 20) & 0xfff_ffff,
        name.finish() & 0xffff
    )
}

#[test]
fn a_sharded_event_floor_wakes_every_robot_and_leaves_nothing_behind() {
    // A floor robot fails if a sample comes on its idle observation port, and a floor
    // fails if its waker reads a board that does not hold the tick just answered (with
    // `--filter`: if the filter's estimate is not of that tick; with `--batches`, if a
    // shard's batch is not every robot's estimate of that tick).
    for estimates in [
        &["--estimate-samples"][..],
        &["--estimate-blackboard"],
        &["--estimate-blackboard", "--filter"],
        &["--estimate-blackboard", "--filter", "--batches"],
    ] {
        let run = floor_run_id(&estimates.concat());
        // 30 robots in shards of 8: four shard processes, the last with 6 robots.
        let out = run_ok(
            &[
                "event-floor",
                "--robots",
                "30",
                "--ticks",
                "50",
                "--shard-size",
                "8",
                "--observation-port",
                "--run",
                &run,
            ]
            .iter()
            .chain(estimates)
            .copied()
            .collect::<Vec<_>>(),
        );
        let text = String::from_utf8_lossy(&out.stdout);
        let numbers: Vec<f64> = text
            .split_whitespace()
            .map(|w| w.parse().unwrap())
            .collect();
        assert_eq!(numbers.len(), 3, "{estimates:?}: {text}");
        assert!(numbers.iter().all(|&x| x > 0.0), "{estimates:?}: {text}");
        assert!(shm_files_of(&run).is_empty(), "{:?}", shm_files_of(&run));
    }
}

/// Starts a floor of 24 robots in three shards of 8 that would tick for hours, in a
/// process group of its own (as a terminal's foreground job), and waits until every robot
/// is forked and the floor has ticked for a second: the floor, and each shard's pid with
/// its robots' pids.
fn ticking_floor(run: &str) -> (std::process::Child, Vec<(u32, Vec<u32>)>) {
    use std::os::unix::process::CommandExt;
    let mut cmd = swarm();
    cmd.args([
        "event-floor",
        "--robots",
        "24",
        "--ticks",
        "100000000",
        "--shard-size",
        "8",
        "--run",
        run,
    ])
    .process_group(0);
    let mut floor = spawn_piped(cmd);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    let shards = loop {
        if floor.try_wait().unwrap().is_some() {
            let (code, stderr) = finish(floor, std::time::Duration::from_secs(1), "the floor");
            panic!("the floor exited ({code:?}) before it ticked: {stderr}");
        }
        let shards: Vec<(u32, Vec<u32>)> = children_of(floor.id())
            .into_iter()
            .map(|(pid, _)| (pid, children_of(pid).into_iter().map(|(p, _)| p).collect()))
            .collect();
        if shards.len() == 3 && shards.iter().all(|(_, robots)| robots.len() == 8) {
            break shards;
        }
        assert!(
            std::time::Instant::now() < deadline,
            "the floor never forked every robot: {shards:?}"
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    // Ticking: the robots have used CPU answering.
    std::thread::sleep(std::time::Duration::from_secs(1));
    (floor, shards)
}

#[test]
fn an_event_floor_whose_shard_is_killed_fails_naming_the_tick_and_leaves_nothing_behind() {
    let run = floor_run_id("killed shard");
    let (floor, shards) = ticking_floor(&run);
    let (shard, robots) = shards[0].clone();
    rustix::process::kill_process(
        rustix::process::Pid::from_raw(shard as i32).unwrap(),
        rustix::process::Signal::KILL,
    )
    .unwrap();
    let (code, stderr) = finish(floor, std::time::Duration::from_secs(60), "the floor");
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("answered, and one has exited"), "{stderr}");
    assert!(stderr.contains("event floor: tick "), "{stderr}");
    // The killed shard's robots died with it.
    assert!(robots.iter().all(|&pid| !alive(pid)), "{robots:?}");
    assert!(shm_files_of(&run).is_empty(), "{:?}", shm_files_of(&run));
}

#[test]
fn an_event_floor_stopped_by_ctrl_c_or_sigterm_ends_every_process_and_leaves_nothing_behind() {
    // Ctrl-C reaches every process of the terminal's foreground group at once; SIGTERM
    // only the floor's first process.
    for (signal, group) in [(libc::SIGINT, true), (libc::SIGTERM, false)] {
        let run = floor_run_id(&format!("stopped {signal}"));
        let (floor, shards) = ticking_floor(&run);
        // The floor's process group, or its first process.
        let pid = rustix::process::Pid::from_raw(floor.id() as i32).unwrap();
        let sig = rustix::process::Signal::from_named_raw(signal).unwrap();
        if group {
            rustix::process::kill_process_group(pid, sig).unwrap();
        } else {
            rustix::process::kill_process(pid, sig).unwrap();
        }
        let (code, stderr) = finish(floor, std::time::Duration::from_secs(60), "the floor");
        assert_eq!(code, Some(130), "signal {signal}: {stderr}");
        assert!(stderr.contains("stopped by a signal"), "{stderr}");
        let left: Vec<u32> = shards
            .iter()
            .flat_map(|(shard, robots)| std::iter::once(shard).chain(robots))
            .copied()
            .filter(|&pid| alive(pid))
            .collect();
        assert!(left.is_empty(), "signal {signal}: still running {left:?}");
        assert!(shm_files_of(&run).is_empty(), "{:?}", shm_files_of(&run));
    }
}

/// `bench.json` of a one-round lockstep bench into `out` (40 ticks, sockets at W = 1, no
/// zenoh or hosts rows) with `extra` flags (at least `--robots`).
fn lockstep_bench(out: &std::path::Path, extra: &[&str]) -> serde_json::Value {
    let mut args = vec![
        "bench",
        "--window",
        "1",
        "--socket-window",
        "1",
        "--ticks",
        "40",
        "--rounds",
        "1",
        "--zenoh-robots",
        "",
        "--hosts",
        "",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run_ok(&args);
    serde_json::from_str(&std::fs::read_to_string(out.join("bench.json")).unwrap()).unwrap()
}

#[test]
fn bench_measures_a_robot_programs_rate_and_start_up_with_and_without_the_sandbox() {
    let tmp = tempfile::tempdir().unwrap();
    let json = lockstep_bench(
        &out_dir(&tmp, "sandbox-cost"),
        &["--robots", "20", "--sandbox-robots", "20"],
    );
    let row = |transport: &str| {
        json["results"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["transport"] == transport)
            .unwrap_or_else(|| panic!("no row {transport}: {json}"))
            .clone()
    };
    for transport in [
        "robot programs (SDK), sandboxed",
        "robot programs (SDK), --no-sandbox",
    ] {
        let r = row(transport);
        assert!(r["error"].is_null() && r["lost"] == 0, "{r}");
        assert!(r["robot_updates_per_s"].as_f64().unwrap() > 0.0, "{r}");
        assert!(r["startup_s"].as_f64().unwrap() > 0.0, "{r}");
    }
    // Each is compared with the built-in robots of its round, which ran right beside it.
    let paired = json["paired_ratios"].as_array().unwrap();
    for transport in [
        "robot programs (SDK), sandboxed",
        "robot programs (SDK), --no-sandbox",
    ] {
        let of_built_in = paired
            .iter()
            .find(|p| p["transport"] == transport && p["of"] == "iceoryx2")
            .unwrap_or_else(|| panic!("{transport} not paired with iceoryx2: {paired:?}"));
        let ratio = row(transport)["robot_updates_per_s"].as_f64().unwrap()
            / row("iceoryx2")["robot_updates_per_s"].as_f64().unwrap();
        assert_eq!(
            of_built_in["median"].as_f64().unwrap(),
            ratio,
            "{of_built_in}"
        );
    }
    // The note gives the ratio and the start-up per robot the sandbox costs.
    let notes = json["notes"].to_string();
    assert!(
        notes.contains("sandbox cost at N = 20") && notes.contains("ms per robot"),
        "{notes}"
    );
    // And what the seccomp filters add to each system call, measured beside the rows.
    assert!(notes.contains("ns under them"), "{notes}");
}

#[test]
fn bench_measures_the_python_robots_rate_and_says_when_it_has_no_python() {
    let tmp = tempfile::tempdir().unwrap();
    let bench = |name: &str, python_robot: &str| {
        lockstep_bench(
            &out_dir(&tmp, name),
            &[
                "--robots",
                "12",
                "--python-robots",
                "12",
                "--python-robot",
                python_robot,
                "--sandbox-robots",
                "",
            ],
        )
    };
    let root = env!("CARGO_MANIFEST_DIR");
    let robot = format!(
        "{} {root}/examples/python/robot.py",
        venv_python().display()
    );
    let json = bench("python", &robot);
    let rows: Vec<&serde_json::Value> = json["results"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["transport"] == "robot programs (Python), sandboxed")
        .collect();
    assert_eq!(rows.len(), 1, "{json}");
    let r = rows[0];
    assert!(r["error"].is_null() && r["lost"] == 0, "{r}");
    assert!(r["robot_updates_per_s"].as_f64().unwrap() > 0.0, "{r}");
    assert!(r["startup_s"].as_f64().unwrap() > 0.0, "{r}");
    // Without the interpreter, no row and a note that says what is missing.
    let json = bench("no-python", "/nonexistent/venv/bin/python robot.py");
    assert!(
        json["results"]
            .as_array()
            .unwrap()
            .iter()
            .all(|r| r["transport"] != "robot programs (Python), sandboxed"),
        "{json}"
    );
    let notes = json["notes"].to_string();
    assert!(
        notes.contains("no Python rows") && notes.contains("/nonexistent/venv/bin/python"),
        "{notes}"
    );
}
