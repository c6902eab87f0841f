//! `--tick-rate`: a run paced to a human speed holds exactly what an unpaced run holds;
//! only when its ticks happen changes.

mod common;

use common::*;

fn trace_of(tmp: &tempfile::TempDir, name: &str, extra: &[&str]) -> (Vec<u8>, serde_json::Value) {
    let out = out_dir(tmp, name);
    let mut args = vec![
        "run",
        "--ticks",
        "40",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run_ok(&args);
    (std::fs::read(out.join("trace.csv")).unwrap(), report(&out))
}

#[test]
fn a_paced_run_gives_the_unpaced_trace_and_takes_at_least_its_ticks_over_the_rate() {
    let tmp = tempfile::tempdir().unwrap();
    let (unpaced, _) = trace_of(&tmp, "unpaced", &[]);
    for window in ["1", "4"] {
        let (paced, r) = trace_of(
            &tmp,
            &format!("paced-{window}"),
            &["--tick-rate", "20", "--window", window],
        );
        assert!(
            paced == unpaced,
            "window {window}: pacing changed the trace"
        );
        // 40 ticks at 20 a second: 39 intervals of 50 ms at least from the first to the last.
        let wall = r["timing"]["wall_s"].as_f64().unwrap();
        assert!(
            wall >= 1.9,
            "window {window}: 40 ticks at 20/s took {wall} s"
        );
        assert_eq!(r["lost"], 0);
        assert_eq!(r["late"], 0);
    }
}
