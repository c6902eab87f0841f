//! The estimators beyond the paper, compared on the same worlds with `swarm compare`
//! (in-process sweeps over seeds, plus multi-process runs that must give the same trace).

mod common;

use common::*;

fn compare(tmp: &tempfile::TempDir, name: &str, args: &[&str]) -> serde_json::Value {
    let out = out_dir(tmp, name);
    let mut all = vec!["compare", "--quiet", "--out", out.to_str().unwrap()];
    all.extend_from_slice(args);
    run_ok(&all);
    for file in ["compare.md", "accuracy-vs-lag.svg", "accuracy-vs-lag.png"] {
        assert!(out.join(file).is_file(), "{name}: no {file}");
    }
    serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).unwrap()).unwrap()
}

fn row<'a>(c: &'a serde_json::Value, estimator: &str) -> &'a serde_json::Value {
    c["estimators"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["estimator"] == estimator)
        .unwrap_or_else(|| panic!("no row for {estimator}"))
}

fn mean(v: &serde_json::Value, metric: &str) -> f64 {
    v[metric]["mean"].as_f64().unwrap()
}

#[test]
fn count_aware_is_more_accurate_and_better_calibrated_than_forward_on_static10() {
    let tmp = tempfile::tempdir().unwrap();
    let c = compare(
        &tmp,
        "static10",
        &[
            "--scenario",
            "static10",
            "--seeds",
            "1..10",
            "--estimators",
            "forward,count-aware",
            "--noise",
            "",
            "--no-multi-process",
        ],
    );
    let (forward, counted) = (row(&c, "forward"), row(&c, "count-aware"));
    assert_eq!(forward["exact"]["per_seed"].as_array().unwrap().len(), 10);
    let (fe, ce) = (mean(forward, "exact"), mean(counted, "exact"));
    assert!(ce > fe + 0.02, "exact: count-aware {ce} vs forward {fe}");
    let (fc, cc) = (
        mean(forward, "calibration_error"),
        mean(counted, "calibration_error"),
    );
    assert!(
        cc < fc / 2.0,
        "calibration error: count-aware {cc} vs forward {fc}"
    );
}

#[test]
fn fixed_lag_beats_forward_on_ring10_and_the_smoother_bounds_every_estimator() {
    let tmp = tempfile::tempdir().unwrap();
    let c = compare(
        &tmp,
        "ring10",
        &[
            "--seeds",
            "1..10",
            "--estimators",
            "forward,fixed-lag:5,count-aware",
            "--noise",
            "",
        ],
    );
    let forward = mean(row(&c, "forward"), "exact");
    let lagged = mean(row(&c, "fixed-lag:5"), "exact");
    assert!(
        lagged > forward + 0.01,
        "fixed-lag:5 {lagged} vs forward {forward}"
    );
    for r in c["estimators"].as_array().unwrap() {
        let (e, bound) = (mean(r, "exact"), mean(r, "smoother_exact"));
        assert!(
            bound >= e,
            "{}: {e} above the smoother's {bound}",
            r["estimator"]
        );
    }
    // One multi-process run per estimator, 45 robot processes each, same trace.
    let checks = c["multi_process"].as_array().unwrap();
    assert_eq!(checks.len(), 3);
    for check in checks {
        assert_eq!(check["identical"], true, "{check}");
        assert_eq!(check["robot_processes"], 45, "{check}");
    }
}

#[test]
fn the_noise_aware_filter_beats_the_noise_unaware_one_on_the_same_bits() {
    let tmp = tempfile::tempdir().unwrap();
    // The same bits: the world's noise does not depend on what the robots are told.
    let noisy = ["--in-process", "--miss", "0.1", "--false-alarm", "0.1"];
    let told = out_dir(&tmp, "told");
    let untold = out_dir(&tmp, "untold");
    for (dir, extra) in [(&told, None), (&untold, Some("--noise-unaware"))] {
        let mut args = vec!["run", "--quiet", "--out", dir.to_str().unwrap()];
        args.extend_from_slice(&noisy);
        args.extend(extra);
        assert!(run(&args).status.success());
    }
    let bits = |dir: &std::path::Path| -> Vec<String> {
        std::fs::read_to_string(dir.join("trace.csv"))
            .unwrap()
            .lines()
            .map(|l| l.split(',').take(5).collect::<Vec<_>>().join(","))
            .collect()
    };
    let (a, b) = (bits(&told), bits(&untold));
    assert_eq!(a.len(), 13_501);
    let columns = |rows: &[String]| -> Vec<String> {
        rows.iter()
            .map(|r| {
                let f: Vec<&str> = r.split(',').collect();
                format!("{},{},{},{}", f[0], f[1], f[2], f[4])
            })
            .collect()
    };
    assert_eq!(columns(&a), columns(&b), "same ticks, cells and bits");
    let r = report(&told);
    assert_eq!(r["sensor"]["miss"], 0.1);
    assert_eq!(r["model"]["sensor"]["miss"], 0.1);
    assert_eq!(report(&untold)["model"]["sensor"]["miss"], 0.0);
    // The noise flips about 10 % of the bits compared with a perfect sensor.
    let clean = out_dir(&tmp, "clean");
    assert!(
        run(&[
            "run",
            "--quiet",
            "--in-process",
            "--out",
            clean.to_str().unwrap()
        ])
        .status
        .success()
    );
    let flipped = columns(&a)
        .iter()
        .zip(columns(&bits(&clean)))
        .skip(1)
        .filter(|(x, y)| *x != y)
        .count() as f64
        / 13_500.0;
    assert!((0.07..0.13).contains(&flipped), "flipped {flipped}");

    let c = compare(
        &tmp,
        "noise",
        &[
            "--seeds",
            "1..10",
            "--estimators",
            "forward",
            "--noise",
            "0.1",
            "--no-multi-process",
        ],
    );
    let noise = c["noise"].as_array().unwrap();
    let exact = |told: bool| {
        let r = noise.iter().find(|r| r["robots_told"] == told).unwrap();
        assert_eq!(
            (r["miss"].as_f64(), r["false_alarm"].as_f64()),
            (Some(0.1), Some(0.1))
        );
        mean(r, "exact")
    };
    assert!(
        exact(true) > exact(false) + 0.01,
        "{} vs {}",
        exact(true),
        exact(false)
    );
}

#[test]
fn a_lagged_run_scores_every_tick_but_the_last_lag_and_loses_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "lag");
    run_ok(&[
        "run",
        "--quiet",
        "--estimator",
        "fixed-lag:5",
        "--window",
        "4",
        "--out",
        out.to_str().unwrap(),
    ]);
    let r = report(&out);
    assert_eq!(r["estimator"], "fixed-lag:5");
    assert_eq!(r["lost"], 0);
    assert_eq!(r["accuracy"]["scored"], 45 * 295);
    let trace = std::fs::read_to_string(out.join("trace.csv")).unwrap();
    assert_eq!(trace.lines().count(), 1 + 45 * 295);
    assert!(trace.lines().last().unwrap().starts_with("295,44,"));
}
