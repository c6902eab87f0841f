//! The paper's results, reproduced by the shipped scenarios with real robot processes.

mod common;

use common::*;

fn multi_process_report(tmp: &tempfile::TempDir, name: &str, args: &[&str]) -> serde_json::Value {
    let out = out_dir(tmp, name);
    let mut all = vec!["run", "--quiet", "--out", out.to_str().unwrap()];
    all.extend_from_slice(args);
    run_ok(&all);
    let r = report(&out);
    assert_eq!(r["lost"], 0, "{name}");
    r
}

fn f(r: &serde_json::Value, path: &str) -> f64 {
    path.split('.')
        .fold(r, |v, k| &v[k])
        .as_f64()
        .unwrap_or_else(|| panic!("{path} missing"))
}

#[test]
fn ring10_localizes_well_above_prediction_alone_in_every_seed() {
    let tmp = tempfile::tempdir().unwrap();
    let mut exact = Vec::new();
    let mut within = Vec::new();
    for seed in 1..=10 {
        let s = seed.to_string();
        let r = multi_process_report(&tmp, &s, &["--seed", &s]);
        assert_eq!(r["robot_processes"], 45);
        let e = f(&r, "accuracy.exact");
        let p = f(&r, "baselines.prediction_only_exact");
        assert!(
            e >= p + 0.08,
            "seed {seed}: exact {e} vs prediction-only {p}"
        );
        exact.push(e);
        within.push(f(&r, "accuracy.within_one"));
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    assert!(mean(&exact) >= 0.32, "mean exact {}", mean(&exact));
    assert!(mean(&within) >= 0.66, "mean within one {}", mean(&within));
}

#[test]
fn static10_entropy_falls_from_ln10_to_below_half_a_nat() {
    let tmp = tempfile::tempdir().unwrap();
    let r = multi_process_report(&tmp, "static", &["--scenario", "static10"]);
    assert_eq!(r["ticks_completed"], 1500);
    let ln10 = 10f64.ln();
    assert!((f(&r, "entropy.maximum") - ln10).abs() < 1e-12);
    // One bit barely moves a uniform prior: the first tick is just below ln 10.
    assert!(f(&r, "entropy.first_tick") > ln10 - 0.1);
    assert!(
        f(&r, "entropy.last_tick") < 0.5,
        "{}",
        f(&r, "entropy.last_tick")
    );
    // Confident and wrong: the posterior's calibration error is large (issue 6's starting
    // point), and it is in the report with its bins.
    let ece = f(&r, "calibration.expected_calibration_error");
    assert!(ece > 0.3, "ECE {ece}");
    let bins = r["calibration"]["bins"].as_array().unwrap();
    assert_eq!(bins.len(), 10);
    let scored: u64 = bins.iter().map(|b| b["count"].as_u64().unwrap()).sum();
    assert_eq!(scored, r["accuracy"]["scored"].as_u64().unwrap());
    let curve = r["entropy"]["mean_per_tick"].as_array().unwrap();
    let at = |k: usize| curve[k - 1].as_f64().unwrap();
    assert!(
        at(1) > at(100) && at(100) > at(1500),
        "entropy does not fall"
    );
}

#[test]
fn track4_with_calibrated_collision_rates_beats_prediction_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let (mut exact, mut gain) = (0.0, 0.0);
    for seed in 1..=5 {
        let s = seed.to_string();
        let r = multi_process_report(&tmp, &s, &["--scenario", "track4", "--seed", &s]);
        assert_eq!(r["robot_processes"], 12);
        assert!(r["model"]["emission"]["calibrated"].is_object());
        exact += f(&r, "accuracy.exact") / 5.0;
        gain += (f(&r, "accuracy.exact") - f(&r, "baselines.prediction_only_exact")) / 5.0;
    }
    assert!(exact >= 0.36, "mean exact {exact}");
    assert!(gain >= 0.05, "mean gain over prediction-only {gain}");
}

#[test]
fn every_run_draws_its_figures_as_svg_and_png() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "plots");
    let result = run(&[
        "run",
        "--quiet",
        "--ticks",
        "50",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(result.status.success());
    for (stem, words) in [
        ("cells", &["tick", "cell", "true cell", "estimate"][..]),
        (
            "entropy",
            &["tick", "entropy (nats)", "mean over robots"][..],
        ),
        ("errors", &["error (cells)", "fraction of estimates"][..]),
        (
            "reliability",
            &[
                "probability the robot gave its estimate",
                "perfectly calibrated",
            ][..],
        ),
    ] {
        let svg = std::fs::read_to_string(out.join(format!("{stem}.svg"))).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{stem}.svg"
        );
        for w in words {
            assert!(
                svg.contains(&format!(">{w}<")) || svg.contains(w),
                "{stem}.svg lacks `{w}`"
            );
        }
        let png = std::fs::read(out.join(format!("{stem}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{stem}.png signature");
        let width = u32::from_be_bytes(png[16..20].try_into().unwrap());
        let height = u32::from_be_bytes(png[20..24].try_into().unwrap());
        assert_eq!((width, height), (960, 540));
        // Not a blank canvas: the image compresses to more than a flat colour would.
        assert!(
            png.len() > 10_000,
            "{stem}.png looks empty ({} bytes)",
            png.len()
        );
    }
}

#[test]
fn collide_writes_its_table_and_figure_and_stays_close_to_the_model() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "collide");
    run_ok(&[
        "collide",
        "--trials",
        "2000",
        "--robots",
        "10..120:55",
        "--out",
        out.to_str().unwrap(),
    ]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("collide.json")).unwrap()).unwrap();
    assert_eq!(json["rows"].as_array().unwrap().len(), 3);
    assert!(json["max_abs_difference"].as_f64().unwrap() <= 0.005);
    let csv = std::fs::read_to_string(out.join("collide.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4);
    assert!(out.join("collide.svg").exists() && out.join("collide.png").exists());
}
