//! The Python robot (`examples/python/robot.py`, iceoryx2's own Python binding) in real
//! runs: alone it must estimate what the built-in forward filter estimates; mixed with
//! built-in robots it must share a run with them. Its virtual environment comes from
//! `scripts/python-venv.sh` (run by `.ci/run`; made here on first use otherwise).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use common::*;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// What the venv's Python prints as JSON running `script` on `dirs` (its argv[1..]).
fn python_json(script: &str, dirs: &[&Path]) -> serde_json::Value {
    let done = Command::new(venv_python())
        .args(["-c", script])
        .args(dirs)
        .output()
        .unwrap();
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    serde_json::from_slice(&done.stdout).unwrap()
}

fn robot_cmd(range: &str) -> String {
    format!(
        "{range}{} {ROOT}/examples/python/robot.py",
        venv_python().display()
    )
}

fn exact(dir: &Path) -> f64 {
    report(dir)["accuracy"]["exact"].as_f64().unwrap()
}

#[test]
fn a_swarm_of_python_robots_estimates_what_the_built_in_forward_filter_estimates() {
    let tmp = tempfile::tempdir().unwrap();
    let cmd = robot_cmd("");
    // Seeds 1 to 3, each at every window from lockstep to 16 that makes a sample hold a
    // different number of observations (a binding that counts bytes read past 1 of them,
    // not at 16 alone).
    let windows = ["1", "2", "3", "4", "5", "8", "16"];
    for (seed, window) in ["1", "2", "3"]
        .into_iter()
        .flat_map(|s| windows.into_iter().map(move |w| (s, w)))
    {
        {
            let built_in = out_dir(&tmp, &format!("rust-{seed}-{window}"));
            let python = out_dir(&tmp, &format!("python-{seed}-{window}"));
            let common = [
                "run", "--seed", seed, "--window", window, "--quiet", "--out",
            ];
            let mut args = common.to_vec();
            args.push(built_in.to_str().unwrap());
            run_ok(&args);
            let mut args = common.to_vec();
            args.extend([python.to_str().unwrap(), "--robot-cmd", &cmd]);
            run_ok(&args);

            let r = report(&python);
            assert_eq!((r["lost"].as_u64(), r["late"].as_u64()), (Some(0), Some(0)));
            assert_eq!(r["robot_processes"], 45);
            let (a, b) = (trace_rows(&built_in), trace_rows(&python));
            assert_eq!(a.len(), b.len());
            // Same world: the truth and the bits agree on every row.
            for (x, y) in a.iter().zip(&b) {
                assert_eq!((&x[0], &x[1], &x[2], &x[4]), (&y[0], &y[1], &y[2], &y[4]));
            }
            let agree = a.iter().zip(&b).filter(|(x, y)| x[3] == y[3]).count();
            let fraction = agree as f64 / a.len() as f64;
            println!(
                "seed {seed}, window {window}: Python and built-in estimates agree on {agree} of {} trace rows ({:.4} %); exact {:.4} against {:.4}",
                a.len(),
                100.0 * fraction,
                exact(&python),
                exact(&built_in)
            );
            assert_eq!(
                agree,
                a.len(),
                "seed {seed}, window {window}: the Python robots disagree on {} rows",
                a.len() - agree
            );
            assert_eq!(
                format!("{:.3}", exact(&python)),
                format!("{:.3}", exact(&built_in))
            );
        }
    }
}

#[test]
fn python_robots_leave_only_once_their_shard_says_the_run_is_over() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "end");
    let run = run_ok(&[
        "run",
        "--ticks",
        "30",
        "--window",
        "8",
        "--robot-cmd",
        &robot_cmd(""),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(report(&out)["lost"], 0);
    // A robot that never heard the end lingers until the launcher stops it, and says so.
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        !stderr.contains("before its shard said the run is over"),
        "{stderr}"
    );
}

#[test]
fn built_in_and_python_robots_share_a_run_with_nothing_lost() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "mixed");
    run_ok(&[
        "run",
        "--robot-cmd",
        &robot_cmd("23..44="),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert_eq!((r["lost"].as_u64(), r["late"].as_u64()), (Some(0), Some(0)));
    let programs = r["programs"].as_array().unwrap();
    assert_eq!(programs.len(), 2, "{programs:?}");
    assert_eq!(programs[0]["program"], "swarm robot (forward)");
    assert_eq!(programs[0]["robots"], "0..22");
    assert_eq!(programs[0]["accuracy"]["scored"], 23 * 300);
    assert!(
        programs[1]["program"]
            .as_str()
            .unwrap()
            .ends_with("robot.py")
    );
    assert_eq!(programs[1]["robots"], "23..44");
    assert_eq!(programs[1]["accuracy"]["scored"], 22 * 300);
    for p in programs {
        let exact = p["accuracy"]["exact"].as_f64().unwrap();
        assert!(exact > 0.2, "{p}: no better than prediction alone");
    }
}

#[test]
fn python_home_robots_give_the_built_in_controllers_trace_on_ring10_home() {
    python_robots_give_the_built_in_controllers_trace_on("ring10-home", &["--seed", "1"]);
}

#[test]
fn python_spread_robots_give_the_built_in_controllers_trace_on_ring10_spread() {
    python_robots_give_the_built_in_controllers_trace_on("ring10-spread", &["--seed", "1"]);
    // The other way to pick a move probability, another seed, and a window the delay
    // allows.
    let tmp = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(Path::new(ROOT).join("config/scenarios/ring10-spread.toml"))
        .unwrap()
        .replace(
            "occupancy = \"controlled\"",
            "occupancy = \"controlled\"\nspread_by = \"posterior\"",
        );
    let file = tmp.path().join("ring10-spread-posterior.toml");
    std::fs::write(&file, text).unwrap();
    python_robots_give_the_built_in_controllers_trace_on(
        file.to_str().unwrap(),
        &["--seed", "2", "--window", "2"],
    );
}

/// Built-in and Python robots (the 24-line example on `swarm_robot`, `home` or `spread`
/// as the scenario says) give the same trace byte for byte.
fn python_robots_give_the_built_in_controllers_trace_on(scenario: &str, extra: &[&str]) {
    let tmp = tempfile::tempdir().unwrap();
    let built_in = out_dir(&tmp, "rust-acting");
    let python = out_dir(&tmp, "python-acting");
    let mut common = vec!["run", "--scenario", scenario, "--quiet"];
    common.extend(extra);
    let mut args = common.to_vec();
    args.extend(["--out", built_in.to_str().unwrap()]);
    run_ok(&args);
    let cmd = robot_cmd("");
    let mut args = common.to_vec();
    args.extend(["--out", python.to_str().unwrap(), "--robot-cmd", &cmd]);
    run_ok(&args);
    let (r, c) = (report(&python), report(&built_in));
    assert_eq!((r["lost"].as_u64(), r["late"].as_u64()), (Some(0), Some(0)));
    assert_eq!(
        r["control"]["default_actions"], 0,
        "every Python robot acted"
    );
    assert_eq!(r["control"]["stay_actions"], c["control"]["stay_actions"]);
    // The same actions move the world the same way: the traces are the same bytes.
    let (a, b) = (
        std::fs::read(built_in.join("trace.csv")).unwrap(),
        std::fs::read(python.join("trace.csv")).unwrap(),
    );
    assert!(
        a == b,
        "the Python robots' trace differs from the built-in one"
    );
    println!(
        "{scenario} {extra:?}: Python and built-in robots give the same trace ({} bytes), {} stay actions",
        a.len(),
        r["control"]["stay_actions"]
    );
}

#[test]
fn the_python_observer_prints_the_traces_accuracy_while_a_run_goes() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "watched");
    let run = swarm()
        .args(["run", "--ticks", "3000", "--quiet", "--out"])
        .arg(&out)
        .spawn()
        .unwrap();
    let observer = Command::new(venv_python())
        .arg(Path::new(ROOT).join("examples/python/observer.py"))
        .arg(&out)
        .output()
        .expect("the observer runs");
    let (code, _) = finish(run, Duration::from_secs(120), "the watched run");
    assert_eq!(code, Some(0));
    let printed = String::from_utf8_lossy(&observer.stdout);
    assert!(
        observer.status.success(),
        "observer: {}",
        String::from_utf8_lossy(&observer.stderr)
    );
    // Per tick of the trace: (right, scored).
    let mut trace = std::collections::BTreeMap::<u32, (u32, u32)>::new();
    for row in trace_rows(&out) {
        if !row[3].is_empty() {
            let e = trace.entry(row[0].parse().unwrap()).or_default();
            e.0 += u32::from(row[2] == row[3]);
            e.1 += 1;
        }
    }
    let mut lines = 0;
    for line in printed.lines() {
        // "tick K/T: exact E/S = ..., within one W, lost L"
        let (tick, rest) = line
            .strip_prefix("tick ")
            .and_then(|l| l.split_once('/'))
            .unwrap();
        let tick: u32 = tick.parse().unwrap();
        let exact = rest.split("exact ").nth(1).unwrap();
        let (e, s) = exact.split_once(" =").unwrap().0.split_once('/').unwrap();
        assert_eq!(
            (e.parse::<u32>().unwrap(), s.parse::<u32>().unwrap()),
            trace[&tick],
            "tick {tick}: {line}"
        );
        lines += 1;
    }
    assert!(
        printed
            .lines()
            .last()
            .unwrap()
            .starts_with("tick 3000/3000"),
        "{printed}"
    );
    println!("the observer printed {lines} ticks, each equal to the trace's");
}

#[test]
fn a_particle_filter_robot_of_sixty_lines_runs_and_is_scored_as_a_program() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "particles");
    let cmd = format!(
        "23..44={} {ROOT}/examples/python/particle_robot.py",
        venv_python().display()
    );
    run_ok(&[
        "run",
        "--robot-cmd",
        &cmd,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let r = report(&out);
    assert_eq!((r["lost"].as_u64(), r["late"].as_u64()), (Some(0), Some(0)));
    assert_eq!(r["rejected_ticks"], 0, "{r}");
    let program = &r["programs"][1];
    assert!(
        program["program"]
            .as_str()
            .unwrap()
            .ends_with("particle_robot.py"),
        "{program}"
    );
    assert_eq!(program["accuracy"]["scored"], 22 * 300);
    // Its own estimator, well above chance (0.1) on ring10.
    let exact = program["accuracy"]["exact"].as_f64().unwrap();
    println!("particle filter robots: exact {exact:.3}");
    assert!(exact > 0.2, "{program}");
    let lines = std::fs::read_to_string(format!("{ROOT}/examples/python/particle_robot.py"))
        .unwrap()
        .lines()
        .count();
    assert!(lines <= 60, "{lines} lines");
}

#[test]
fn read_run_gives_the_trace_and_per_tick_statistics_marking_lost_and_late_rows() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "faulty");
    let misbehaving = example("misbehaving_robot");
    // Robot 7 says hello and never answers (late); robot 30 exits after its hello (lost).
    let silent = format!("7=env MISBEHAVE=silent {}", misbehaving.display());
    let gone = format!(
        "30=env MISBEHAVE=exit-after-hello MISBEHAVE_AFTER_MS=300 {}",
        misbehaving.display()
    );
    run_ok(&[
        "run",
        "--deadline",
        "0.5",
        "--robot-cmd",
        &silent,
        "--robot-cmd",
        &gone,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let script = r#"
import json, sys
from swarm_robot import read_run
run = read_run(sys.argv[1])
t = run.trace
missing = t[t["estimate"].isna()]
scored = t[t["estimate"].notna()]
print(json.dumps({
    "rows": len(t),
    "missing": len(missing),
    "missing_robots": sorted(int(r) for r in missing["robot"].unique()),
    "exact": float((scored["error"] == 0).mean()),
    "per_tick_missing": int(run.per_tick["missing"].sum()),
    "per_tick_ticks": len(run.per_tick),
    "report_exact": run.report.exact,
    "lost": run.report.lost,
    "late": run.report.late,
}))
"#;
    let got = python_json(script, &[out.as_path()]);
    let r = report(&out);
    assert_eq!(got["rows"], 45 * 300);
    assert_eq!(
        (r["lost"].as_u64(), r["late"].as_u64()),
        (Some(300), Some(300)),
        "{r}"
    );
    assert_eq!(got["missing"], 600, "{got}");
    assert_eq!(got["missing_robots"], serde_json::json!([7, 30]));
    assert_eq!(got["per_tick_missing"], 600);
    assert_eq!(got["per_tick_ticks"], 300);
    assert_eq!(got["lost"], 300);
    let (exact, report_exact) = (
        got["exact"].as_f64().unwrap(),
        got["report_exact"].as_f64().unwrap(),
    );
    assert!((exact - report_exact).abs() < 1e-12, "{got}");
}

#[test]
fn the_analysis_example_draws_accuracy_against_density_from_a_robots_sweep() {
    let tmp = tempfile::tempdir().unwrap();
    let ticks = 400u32;
    let mut dirs = Vec::new();
    for robots in [10, 20, 45] {
        let out = out_dir(&tmp, &format!("sweep-{robots}"));
        run_ok(&[
            "run",
            "--robots",
            &robots.to_string(),
            "--ticks",
            &ticks.to_string(),
            "--in-process",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ]);
        dirs.push(out);
    }
    let figure = tmp.path().join("accuracy-vs-density.png");
    let done = Command::new(venv_python())
        .arg(Path::new(ROOT).join("examples/python/analysis.py"))
        .args(&dirs)
        .arg("--out")
        .arg(&figure)
        .output()
        .unwrap();
    let printed = String::from_utf8_lossy(&done.stdout);
    assert!(
        done.status.success(),
        "{printed}{}",
        String::from_utf8_lossy(&done.stderr)
    );
    // One line per run, sparsest first, whose accuracy is the trace's over the second half.
    let lines: Vec<Vec<&str>> = printed
        .lines()
        .skip(1)
        .take(3)
        .map(|l| l.split(' ').collect())
        .collect();
    for (line, (robots, dir)) in lines.iter().zip([10, 20, 45].iter().zip(&dirs)) {
        assert_eq!(line[0], robots.to_string(), "{printed}");
        let mut per_tick = std::collections::BTreeMap::<u32, (u32, u32)>::new();
        for row in trace_rows(dir) {
            let tick: u32 = row[0].parse().unwrap();
            if tick > ticks / 2 && !row[3].is_empty() {
                let e = per_tick.entry(tick).or_default();
                e.0 += u32::from(row[2] == row[3]);
                e.1 += 1;
            }
        }
        let settled = per_tick
            .values()
            .map(|&(right, scored)| f64::from(right) / f64::from(scored))
            .sum::<f64>()
            / per_tick.len() as f64;
        let shown: f64 = line[2].parse().unwrap();
        assert!(
            (shown - settled).abs() < 1e-4,
            "{robots} robots: {shown} against {settled}"
        );
    }
    let png = std::fs::read(&figure).expect("the figure");
    assert!(
        png.starts_with(b"\x89PNG") && png.len() > 10_000,
        "{} bytes",
        png.len()
    );
}

#[test]
fn a_run_held_three_times_the_python_robots_silence_deadline_loses_none_of_its_robots() {
    // With --deadline 0.5 a Python robot gives up a shard it has not heard from for 10 D,
    // 5 s of real time; the page holds this run for 15 s. The shards say they are still
    // here meanwhile (event id 5), and every robot — Python, the Rust SDK's example and
    // the built-in ones — restarts its silence clock on it.
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "held-long");
    let addr = format!("127.0.0.1:{}", free_port());
    let base = format!("http://{addr}");
    let python = robot_cmd("0..5=");
    let rust = format!("5..10={}", example("own_robot").display());
    let launcher = spawn(&[
        "run",
        "--ticks",
        "200",
        "--tick-rate",
        "20",
        "--deadline",
        "0.5",
        "--live",
        &addr,
        "--robot-cmd",
        &python,
        "--robot-cmd",
        &rust,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    wait_for_live_tick(&base, 5);
    let pause = post_to_view(
        &base,
        "/pace",
        r#"{"action":"pause"}"#,
        "application/json",
        None,
    );
    assert_eq!(pause.0, 200, "{}", pause.1);
    std::thread::sleep(Duration::from_secs(2));
    let held = live_tick(&base);
    std::thread::sleep(Duration::from_secs(13));
    assert_eq!(live_tick(&base), held, "a paused run moved on");
    let resume = post_to_view(
        &base,
        "/pace",
        r#"{"action":"resume"}"#,
        "application/json",
        None,
    );
    assert_eq!(resume.0, 200, "{}", resume.1);
    let (code, stderr) = finish(launcher, Duration::from_secs(60), "the long-held run");
    assert_eq!(code, Some(0), "{stderr}");
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert_eq!(r["lost"], 0, "{}", r["missing_robots"]);
    assert_eq!(r["late"], 0, "{}", r["late_robots"]);
    assert_eq!(
        r["programs"].as_array().unwrap().len(),
        3,
        "{}",
        r["programs"]
    );
}

#[test]
fn read_run_gives_the_same_frames_from_a_parquet_trace_and_with_polars_as_with_pandas() {
    let tmp = tempfile::tempdir().unwrap();
    let misbehaving = example("misbehaving_robot");
    let silent = format!("7=env MISBEHAVE=silent {}", misbehaving.display());
    let mut dirs = Vec::new();
    for format in ["csv", "parquet"] {
        let out = out_dir(&tmp, format);
        run_ok(&[
            "run",
            "--ticks",
            "100",
            "--deadline",
            "0.5",
            "--robot-cmd",
            &silent,
            "--trace-format",
            format,
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ]);
        dirs.push(out);
    }
    let script = r#"
import json, math, sys
from swarm_robot import read_run
csv, parquet = sys.argv[1], sys.argv[2]
a, b = read_run(csv, "pandas"), read_run(parquet, "pandas")
c, d = read_run(csv, "polars"), read_run(parquet, "polars")
def same(x, y):
    return all((math.isnan(p) and math.isnan(q)) or p == q for p, q in zip(x, y)) and len(x) == len(y)
cols = ["scored", "exact", "within_one", "missing", "mean_entropy"]
print(json.dumps({
    "pandas_traces_equal": bool(a.trace.equals(b.trace)),
    "pandas_per_tick_equal": bool(a.per_tick.equals(b.per_tick)),
    "polars_traces_equal": c.trace.equals(d.trace),
    "polars_like_pandas": all(same([float(v) for v in a.per_tick[k]], [float("nan") if v is None else float(v) for v in c.per_tick[k].to_list()]) for k in cols),
    "polars_missing": int(c.trace["estimate"].null_count()),
    "rows": len(b.trace),
}))
"#;
    let got = python_json(
        script,
        &dirs.iter().map(PathBuf::as_path).collect::<Vec<_>>(),
    );
    assert_eq!(got["rows"], 45 * 100, "{got}");
    assert_eq!(
        got["polars_missing"], 100,
        "robot 7's rows have no estimate: {got}"
    );
    for key in [
        "pandas_traces_equal",
        "pandas_per_tick_equal",
        "polars_traces_equal",
        "polars_like_pandas",
    ] {
        assert_eq!(got[key], true, "{key}: {got}");
    }
}

/// The Python robots stretch their silence deadline by the load factor the shard stretches
/// its still-here word by: unstretched, a Python robot on a loaded machine gave up a live
/// shard held by a page (the shard said it was still here every `D × load`, later than the
/// robot's `10 D`).
#[test]
fn the_python_robots_load_factor_is_the_shards() {
    let cases = [
        ("0.52 0.58 0.59 3/912 12345", 2),
        ("7.00 3.10 1.00 9/912 12345", 2),
        ("31.5 20.0 9.0 40/912 1", 4),
        ("", 2),
        ("busy", 2),
        ("nan 1 1 1/1 1", 1),
    ];
    let texts: Vec<String> = cases.iter().map(|(t, c)| format!("({t:?}, {c})")).collect();
    let script = format!(
        "import json\nfrom swarm_robot.deadline import load_factor\n\
         print(json.dumps([load_factor(text, cores) for text, cores in [{}]]))",
        texts.join(", ")
    );
    let python: Vec<f64> = serde_json::from_value(python_json(&script, &[])).unwrap();
    let rust: Vec<f64> = cases
        .iter()
        .map(|(t, c)| swarm_wire::deadline::load_factor(t, *c))
        .collect();
    assert_eq!(python, rust);
    assert_eq!(
        rust[1], 3.5,
        "a load of 7 on two cores stretches deadlines 3.5 times"
    );
}
