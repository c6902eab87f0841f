//! End-to-end tests: the real launcher spawning real world, monitor and robot processes.

mod common;

use std::time::Duration;

use common::*;

#[test]
fn default_scenario_runs_one_process_per_robot_and_loses_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "ring10");
    run_ok(&["run", "--out", out.to_str().unwrap(), "--quiet"]);

    let r = report(&out);
    assert_eq!(r["scenario"], "ring10");
    assert_eq!(r["complete"], true);
    assert_eq!(r["robots"], 45);
    assert_eq!(
        r["robot_processes"], 45,
        "distinct robot pids seen by the monitor"
    );
    assert_eq!(r["observations_sent"], 13500);
    assert_eq!(r["estimates_received"], 13500);
    assert_eq!(r["lost"], 0);
    assert_eq!(r["duplicates"], 0);
    let exact = r["accuracy"]["exact"].as_f64().unwrap();
    let chance = r["baselines"]["uniform_exact"].as_f64().unwrap();
    assert!(exact > 2.0 * chance, "exact {exact} vs chance {chance}");
    assert_eq!(r["model"]["transition"].as_array().unwrap().len(), 10);
    // The paper's mean-field model counts the robot itself among its cell's robots and
    // ignores the walls, so it predicts more collisions than the world produces in every
    // cell (seed 1, deterministic).
    let fidelity = r["model_fidelity"].as_array().unwrap();
    assert_eq!(fidelity.len(), 10);
    let visits: u64 = fidelity.iter().map(|c| c["visits"].as_u64().unwrap()).sum();
    assert_eq!(visits, 13500);
    for c in fidelity {
        let observed = c["observed_collision_rate"].as_f64().unwrap();
        let predicted = c["predicted_collision_rate"].as_f64().unwrap();
        assert!(
            observed < predicted,
            "cell {}: {observed} vs {predicted}",
            c["cell"]
        );
    }

    let trace = std::fs::read_to_string(out.join("trace.csv")).unwrap();
    let mut lines = trace.lines();
    assert_eq!(
        lines.next(),
        Some("tick,robot,true_cell,estimate,collided,entropy")
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 13500);
    for row in rows.iter().step_by(997) {
        let f: Vec<&str> = row.split(',').collect();
        assert_eq!(f.len(), 6, "{row}");
        assert!(f[2].parse::<u16>().unwrap() < 10 && f[3].parse::<u16>().unwrap() < 10);
        assert!(f[4] == "0" || f[4] == "1");
        let h: f64 = f[5].parse().unwrap();
        assert!((0.0..=10f64.ln() + 1e-12).contains(&h));
    }

    let run_id = r["run"].as_str().expect("run id in report");
    assert_eq!(shm_files_of(run_id), Vec::<std::path::PathBuf>::new());
}

#[test]
fn same_seed_gives_identical_traces_in_every_mode_and_another_seed_does_not() {
    let tmp = tempfile::tempdir().unwrap();
    let trace = |name: &str, extra: &[&str]| {
        let out = out_dir(&tmp, name);
        let mut args = vec![
            "run",
            "--ticks",
            "120",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let result = run(&args);
        assert!(
            result.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&result.stderr)
        );
        std::fs::read(out.join("trace.csv")).unwrap()
    };
    let first = trace("a", &["--seed", "5"]);
    let second = trace("b", &["--seed", "5"]);
    let windowed = trace("c", &["--seed", "5", "--window", "16"]);
    let in_process = trace("d", &["--seed", "5", "--in-process"]);
    let other = trace("e", &["--seed", "6"]);
    assert!(first == second, "two multi-process runs differ");
    assert!(first == windowed, "window 16 changes the trace");
    assert!(first == in_process, "in-process differs from multi-process");
    assert!(first != other, "seed 6 gives the same trace as seed 5");
}

#[test]
fn robot_processes_use_no_cpu_while_the_world_is_paused() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "paused");
    let mut launcher = swarm()
        .args([
            "run",
            "--scenario",
            "static10",
            "--robots",
            "20",
            "--ticks",
            "1000000",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .spawn()
        .unwrap();

    wait_for_trace(&out, 50_000);
    let children = children_of(launcher.id());
    assert_shm_present(&spec_run_id(&children[0].1));
    let world = children
        .iter()
        .find(|(_, args)| args.get(1).map(String::as_str) == Some("world"))
        .expect("a world process")
        .0;
    let robots: Vec<u32> = children
        .iter()
        .filter(|(_, args)| args.get(1).map(String::as_str) == Some("robot"))
        .map(|(pid, _)| *pid)
        .collect();
    assert_eq!(robots.len(), 20);

    send_signal(world, libc::SIGSTOP);
    std::thread::sleep(Duration::from_millis(300));
    let before: Vec<u64> = robots.iter().map(|p| cpu_ticks(*p).unwrap()).collect();
    std::thread::sleep(Duration::from_secs(2));
    let after: Vec<u64> = robots.iter().map(|p| cpu_ticks(*p).unwrap()).collect();
    send_signal(world, libc::SIGCONT);

    // A busy-polling robot would burn ~200 clock ticks in 2 s; a blocked one none
    // (it wakes every 100 ms to look at its stop flag, a few microseconds each).
    for ((pid, b), a) in robots.iter().zip(&before).zip(&after) {
        assert!(
            a - b <= 2,
            "robot pid {pid} used {} clock ticks while the world was paused",
            a - b
        );
    }

    send_signal(launcher.id(), libc::SIGINT);
    let status = launcher.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    let r = report(&out);
    assert_eq!(
        r["complete"], false,
        "an interrupted run's report is partial"
    );
    let run_id = r["run"].as_str().unwrap();
    assert!(shm_files_of(run_id).is_empty());
    for pid in robots.iter().chain([&world]) {
        assert!(!alive(*pid), "process {pid} survived the launcher");
    }
}

#[test]
fn unknown_scenario_exits_2_naming_it_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "never");
    let result = run(&[
        "run",
        "--scenario",
        "ring11",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(result.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(
        stderr.contains("ring11") && stderr.contains("scenario"),
        "{stderr}"
    );
    assert!(!out.exists());
}

#[test]
fn a_directory_holding_only_a_parquet_trace_is_refused_as_an_earlier_run() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "crashed");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("trace.parquet"), "PAR1").unwrap();
    let result = run(&["run", "--in-process", "--out", out.to_str().unwrap()]);
    assert_eq!(result.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&result.stderr).contains("earlier run"));
    assert_eq!(std::fs::read(out.join("trace.parquet")).unwrap(), b"PAR1");
}

#[test]
fn an_earlier_run_directory_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "done");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("report.json"), "{}").unwrap();
    let result = run(&["run", "--in-process", "--out", out.to_str().unwrap()]);
    assert_eq!(result.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&result.stderr).contains("earlier run"));
    assert_eq!(
        std::fs::read_to_string(out.join("report.json")).unwrap(),
        "{}"
    );
}

/// How a run's shard 0 says its observations went out and its estimates came in.
struct Delivery {
    /// Observations carried by wake-ups.
    carried: u64,
    /// Robots the shard made a collision publisher for (it sent them samples).
    publishers: u64,
    /// Observations sent in samples.
    sampled: u64,
    /// Estimates read from the answer slots of the robots' bells.
    from_slots: u64,
    /// Robots the shard has an estimate subscriber for (they may answer with samples).
    answering_with_samples: u64,
}

/// The numbers of the one line of `stderr` that contains `marker`.
fn numbers_of_line(stderr: &str, marker: &str) -> Vec<u64> {
    let line = stderr
        .lines()
        .find(|l| l.contains(marker))
        .unwrap_or_else(|| panic!("no line with {marker:?} in:\n{stderr}"));
    line.split(|c: char| !c.is_ascii_digit())
        .filter_map(|w| w.parse().ok())
        .collect()
}

/// A ring10 run of 100 ticks at `window` in `dir`, logging at debug level: its report and
/// what the shard's lines say of how its observations and estimates travelled.
fn delivery_run(dir: &std::path::Path, window: u32) -> (serde_json::Value, Delivery) {
    let window = window.to_string();
    let out = run_ok(&[
        "run",
        "--ticks",
        "100",
        "--window",
        &window,
        "--log-level",
        "swarm=debug",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    // ... shard 0: C observations carried by wake-ups, S in samples
    let observations = numbers_of_line(&stderr, "observations carried by wake-ups");
    // ... shard 0: S estimates read from robots' answer slots, R robots answering with samples
    let estimates = numbers_of_line(&stderr, "estimates read from robots' answer slots");
    let n = observations.len();
    // ... shard 0: P collision publishers made for its R robots
    let publishers = numbers_of_line(&stderr, "collision publishers made for its");
    let delivery = Delivery {
        publishers: publishers[publishers.len() - 2],
        carried: observations[n - 2],
        sampled: observations[n - 1],
        from_slots: estimates[estimates.len() - 2],
        answering_with_samples: estimates[estimates.len() - 1],
    };
    (report(dir), delivery)
}

#[test]
fn lockstep_carries_every_observation_in_the_wake_up_and_subscribes_only_robots_that_fell_behind() {
    let tmp = tempfile::tempdir().unwrap();
    let lockstep = out_dir(&tmp, "lockstep");
    let (
        r,
        Delivery {
            carried,
            sampled,
            publishers,
            ..
        },
    ) = delivery_run(&lockstep, 1);
    assert_eq!(r["lost"], 0);
    assert_eq!(carried + sampled, 45 * 100);
    // Tick 1 is carried too; after a tick it answered late, the next ones come as samples
    // until it has caught up, and only then does a robot get a collision service.
    let late = r["late"].as_u64().unwrap();
    assert!(sampled <= 2 * late, "{sampled} in samples, {late} late");
    assert!(
        publishers <= sampled.min(45),
        "{publishers} collision publishers, {sampled} samples"
    );

    // With a window the world runs ahead, and batches go as samples.
    let windowed = out_dir(&tmp, "windowed");
    let (
        _,
        Delivery {
            carried,
            sampled,
            publishers,
            ..
        },
    ) = delivery_run(&windowed, 16);
    assert_eq!(carried + sampled, 45 * 100);
    assert!(sampled > 45, "{sampled} in samples with a window of 16");
    assert_eq!(publishers, 45);
    // The trace does not depend on how the observations travelled.
    assert_eq!(
        std::fs::read(lockstep.join("trace.csv")).unwrap(),
        std::fs::read(windowed.join("trace.csv")).unwrap()
    );
}

#[test]
fn lockstep_estimates_come_in_the_robots_answer_slots_and_windowed_ones_in_samples() {
    let tmp = tempfile::tempdir().unwrap();
    let lockstep = out_dir(&tmp, "lockstep");
    let (r, delivery) = delivery_run(&lockstep, 1);
    assert_eq!(r["lost"], 0);
    // Every hello and every tick a robot answers goes into its slot; a robot catching up
    // after a late tick writes only the newest of the ticks it answers at once.
    let late = r["late"].as_u64().unwrap();
    assert!(
        (45 * 101 - 2 * late..=45 * 101).contains(&delivery.from_slots),
        "{} estimates from slots, {late} late",
        delivery.from_slots
    );
    // Built-in robots in lockstep have no estimate service at all.
    assert_eq!(delivery.answering_with_samples, 0);

    let windowed = out_dir(&tmp, "windowed");
    let (r, delivery) = delivery_run(&windowed, 16);
    assert_eq!(r["lost"], 0);
    assert_eq!(
        (delivery.from_slots, delivery.answering_with_samples),
        (0, 45)
    );
    // The trace does not depend on how the estimates travelled.
    assert_eq!(
        std::fs::read(lockstep.join("trace.csv")).unwrap(),
        std::fs::read(windowed.join("trace.csv")).unwrap()
    );
}

#[test]
fn robots_leave_after_their_last_tick_only_once_their_shard_says_the_run_is_over() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "end");
    let run = run_ok(&[
        "run",
        "--ticks",
        "30",
        "--window",
        "8",
        "--log-level",
        "swarm=debug",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(report(&out)["lost"], 0);
    let stderr = String::from_utf8_lossy(&run.stderr);
    // The shard waits for the world, which leaves once the monitor has every tick.
    assert!(
        stderr.contains("shard 0: the world has left; 45 robots told the run is over"),
        "{stderr}"
    );
    let left: Vec<&str> = stderr
        .lines()
        .filter(|l| l.contains("leaves after its last tick"))
        .collect();
    assert_eq!(left.len(), 45, "{stderr}");
    assert!(
        left.iter().all(|l| l.ends_with("the run is over")),
        "{left:#?}"
    );
}

#[test]
fn the_summary_names_a_trace_only_when_the_run_wrote_one() {
    let tmp = tempfile::tempdir().unwrap();
    for (name, extra) in [("traced", None), ("untraced", Some("--no-trace"))] {
        let out = out_dir(&tmp, name);
        let mut args = vec!["run", "--ticks", "20", "--out", out.to_str().unwrap()];
        args.extend(extra);
        let run = run_ok(&args);
        let said = String::from_utf8_lossy(&run.stdout).into_owned()
            + &String::from_utf8_lossy(&run.stderr);
        assert!(said.contains("report: "), "{name}: {said}");
        let trace = out.join("trace.csv");
        assert_eq!(trace.is_file(), extra.is_none(), "{name}");
        assert_eq!(
            said.contains(&format!("trace:  {}", trace.display())),
            extra.is_none(),
            "{name}: {said}"
        );
    }
}
