//! Robots that act, in real runs: `home` on ring10-home beats the blind reference with
//! robot processes on every seed, the trace is the same whatever runs it (two runs, one
//! process, every window the actuation delay allows), and a dead robot's moves fall back to
//! the default, counted.

mod common;

use std::path::Path;
use std::time::Duration;

use common::*;

fn control(dir: &Path) -> serde_json::Value {
    report(dir)["control"].clone()
}

fn second_half(stats: &serde_json::Value) -> f64 {
    stats["mean_at_target_second_half"].as_f64().unwrap()
}

fn reference(control: &serde_json::Value, name: &str) -> f64 {
    let refs = control["references"].as_array().unwrap();
    second_half(
        refs.iter()
            .find(|r| r["controller"] == name)
            .unwrap_or_else(|| panic!("no {name} reference in {control}")),
    )
}

/// The report's `control` of `scenario` on `seed` with one robot process each, once the
/// run has shown it lost nothing and every robot acted.
fn acting_run(tmp: &tempfile::TempDir, scenario: &str, seed: u32) -> serde_json::Value {
    let out = out_dir(tmp, &format!("{scenario}-seed{seed}"));
    let seed = seed.to_string();
    run_ok(&[
        "run",
        "--scenario",
        scenario,
        "--seed",
        &seed,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let r = report(&out);
    assert_eq!(r["robot_processes"], 45);
    assert_eq!((r["lost"].as_u64(), r["late"].as_u64()), (Some(0), Some(0)));
    let c = control(&out);
    assert_eq!(c["default_actions"], 0, "every robot sent its action");
    c
}

#[test]
fn home_robots_on_ring10_home_spend_at_least_two_and_a_half_times_blind_at_their_target() {
    let tmp = tempfile::tempdir().unwrap();
    let mut ratios = Vec::new();
    for seed in 1..=10 {
        let c = acting_run(&tmp, "ring10-home", seed);
        assert_eq!(c["run"]["controller"], "home");
        let (home, blind, oracle) = (
            second_half(&c["run"]),
            reference(&c, "blind"),
            reference(&c, "oracle"),
        );
        println!("seed {seed}: home {home:.3}, blind {blind:.3}, oracle {oracle:.3}");
        assert!(
            (0.05..0.2).contains(&blind),
            "blind is the open-loop chain: {blind}"
        );
        assert!(oracle > 0.95, "the oracle gets everyone home: {oracle}");
        ratios.push(home / blind);
        assert!(home / blind >= 2.5, "seed {seed}: {home} against {blind}");
        assert_eq!(
            c["run"]["at_target"].as_array().unwrap().len(),
            300,
            "one fraction per tick"
        );
    }
    println!("home / blind per seed: {ratios:.2?}");
}

#[test]
fn spread_robots_on_ring10_spread_end_closer_to_the_oracle_than_to_blind_as_the_mean_field_predicts()
 {
    let tmp = tempfile::tempdir().unwrap();
    let (mut measured, mut predicted) = (Vec::new(), Vec::new());
    for seed in 1..=5 {
        let c = acting_run(&tmp, "ring10-spread", seed);
        assert_eq!(c["run"]["controller"], "spread");
        let distance = |s: &serde_json::Value| s["mean_distance_second_half"].as_f64().unwrap();
        let pick = |name: &str| {
            c["references"]
                .as_array()
                .unwrap()
                .iter()
                .find(|r| r["controller"] == name)
                .map(distance)
                .unwrap()
        };
        let (spread, blind, oracle) = (distance(&c["run"]), pick("blind"), pick("oracle"));
        println!("seed {seed}: spread {spread:.3}, blind {blind:.3}, oracle {oracle:.3}");
        assert!(
            oracle < blind,
            "the oracle spreads the swarm: {oracle} against {blind}"
        );
        assert!(
            spread < (blind + oracle) / 2.0,
            "seed {seed}: spread {spread} is not closer to the oracle ({oracle}) than to blind ({blind})"
        );
        assert_eq!(c["run"]["distance"].as_array().unwrap().len(), 300);
        assert_eq!(c["target_occupancy"].as_array().unwrap().len(), 10);
        measured.push(spread);
        predicted.push(c["predicted_distance"]["sampled"].as_f64().unwrap());
    }
    // The mean field's prediction (N robots drawn around its occupancy) is the same for
    // every seed, and the measured mean lies near it.
    assert!(predicted.windows(2).all(|w| w[0] == w[1]));
    let mean = measured.iter().sum::<f64>() / measured.len() as f64;
    println!(
        "spread: measured {mean:.3} on seeds 1-5, predicted {:.3}",
        predicted[0]
    );
    assert!(
        (mean - predicted[0]).abs() < 0.03,
        "measured {mean} against the mean field's {}",
        predicted[0]
    );
}

#[test]
fn a_controlled_run_gives_the_same_trace_twice_in_process_and_at_every_window_the_delay_allows() {
    same_trace_whatever_runs_it("ring10-home");
}

#[test]
fn a_spread_run_gives_the_same_trace_twice_in_process_and_at_every_window_the_delay_allows() {
    same_trace_whatever_runs_it("ring10-spread");
}

/// Two multi-process runs, one in-process and windows 2 to `d + 1` (`d` = 3) of
/// `scenario` give the same trace; a window beyond is refused; no control is another trace.
fn same_trace_whatever_runs_it(scenario: &str) {
    let tmp = tempfile::tempdir().unwrap();
    let trace = |name: &str, extra: &[&str]| -> Vec<u8> {
        let out = out_dir(&tmp, name);
        let mut args = vec![
            "run",
            "--scenario",
            scenario,
            "--seed",
            "4",
            "--ticks",
            "200",
            "--actuation-delay",
            "3",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend(extra);
        run_ok(&args);
        std::fs::read(out.join("trace.csv")).unwrap()
    };
    let in_process = trace("in-process", &["--in-process"]);
    assert!(in_process.len() > 200 * 45 * 10);
    assert_eq!(trace("first", &[]), in_process, "multi-process, window 1");
    assert_eq!(trace("second", &[]), in_process, "a second run");
    for window in ["2", "3", "4"] {
        assert_eq!(
            trace(&format!("window{window}"), &["--window", window]),
            in_process,
            "window {window}"
        );
    }
    // A delay of 3 lets the world be 3 ticks ahead, no more.
    let refused = run(&[
        "run",
        "--scenario",
        scenario,
        "--actuation-delay",
        "3",
        "--window",
        "5",
        "--out",
        out_dir(&tmp, "window5").to_str().unwrap(),
    ]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--window at most 4"));
    assert!(!out_dir(&tmp, "window5").exists(), "nothing written");
    // Acting changes the world: the same seed without control is another trace.
    assert_ne!(
        trace("open-loop", &["--in-process", "--controller", "none"]),
        in_process
    );
}

#[test]
fn a_dead_robot_moves_by_default_counted_and_lost_counts_exactly_its_missing_estimates() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "dead");
    let ticks: u64 = 3000;
    let launcher = swarm()
        .args([
            "run",
            "--scenario",
            "ring10-home",
            "--ticks",
            "3000",
            "--quiet",
        ])
        .arg("--out")
        .arg(&out)
        .spawn()
        .unwrap();
    let run = kill_robot_once_ticking(&launcher, &out, 7);
    let (code, _) = finish(launcher, Duration::from_secs(120), "the run");
    assert_eq!(code, Some(0), "the run goes on without the robot");
    let r = report(&out);
    let missing = r["missing_robots"].as_array().unwrap();
    assert_eq!(missing.len(), 1, "{missing:?}");
    let first = missing[0]["first_missing_tick"].as_u64().unwrap();
    let lost = r["lost"].as_u64().unwrap();
    assert_eq!(lost, ticks - first + 1, "robot 7's missing ticks, no more");
    assert_eq!(r["estimates_received"].as_u64().unwrap(), 45 * ticks - lost);
    // Every missing tick's action is filled in with the default, except those of the last
    // d + 1 = 2 ticks, which no move follows (the last move, after tick 2999, takes the
    // action of tick 2998).
    let c = control(&out);
    assert_eq!(c["default_actions"].as_u64().unwrap(), lost - 2);
    // The default moves it: robot 7 does not stay put for the rest of the run.
    let cells: std::collections::BTreeSet<String> = trace_rows(&out)
        .iter()
        .filter(|row| &row[1] == "7" && row[0].parse::<u64>().unwrap() > first + 1)
        .map(|row| row[2].to_string())
        .collect();
    assert!(cells.len() > 1, "robot 7 stayed in {cells:?} after dying");
    assert!(shm_files_of(&run).is_empty());
}

/// Visit-weighted mean of |world's collision rate - the robots' predicted rate| per cell.
fn emission_error(dir: &Path) -> f64 {
    let cells = report(dir)["model_fidelity"].as_array().unwrap().clone();
    let visits: f64 = cells.iter().map(|c| c["visits"].as_f64().unwrap()).sum();
    cells
        .iter()
        .map(|c| {
            let gap = c["observed_collision_rate"].as_f64().unwrap()
                - c["predicted_collision_rate"].as_f64().unwrap();
            c["visits"].as_f64().unwrap() * gap.abs()
        })
        .sum::<f64>()
        / visits
}

#[test]
fn the_controlled_occupancy_predicts_the_collision_rates_of_a_controlled_swarm_better() {
    let tmp = tempfile::tempdir().unwrap();
    let mut errors = [0.0, 0.0];
    for seed in 1..=5 {
        for (i, occupancy) in ["open-loop", "controlled"].into_iter().enumerate() {
            let out = out_dir(&tmp, &format!("{occupancy}-{seed}"));
            run_ok(&[
                "run",
                "--scenario",
                "ring10-home",
                "--in-process",
                "--seed",
                &seed.to_string(),
                "--occupancy",
                occupancy,
                "--quiet",
                "--out",
                out.to_str().unwrap(),
            ]);
            errors[i] += emission_error(&out) / 5.0;
        }
    }
    println!(
        "mean |observed - predicted| collision rate: open-loop {:.4}, controlled {:.4}",
        errors[0], errors[1]
    );
    assert!(errors[1] < 0.8 * errors[0], "{errors:?}");
}
