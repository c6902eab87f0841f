//! Robots are untrusted input: a robot program that breaks the protocol in each way the
//! shard checks (`examples/misbehaving_robot.rs`, robot 7 of ring10, every third tick) is
//! rejected and counted per reason, never scored, and changes nothing for the others.

mod common;

use std::path::Path;

use common::*;

fn run_with(kind: &str, out: &Path) -> serde_json::Value {
    let cmd = format!("7={}", example("misbehaving_robot").display());
    let result = swarm()
        .env("MISBEHAVE", kind)
        .args(["run", "--robot-cmd", &cmd, "--quiet", "--out"])
        .arg(out)
        .output()
        .unwrap();
    assert!(
        result.status.success(),
        "{kind}: {}",
        String::from_utf8_lossy(&result.stderr)
    );
    report(out)
}

#[test]
fn each_kind_of_bad_estimate_is_rejected_counted_and_leaves_the_other_robots_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let clean = out_dir(&tmp, "clean");
    run_ok(&["run", "--quiet", "--out", clean.to_str().unwrap()]);
    let clean_rows = trace_rows(&clean);
    // (kind, reason counted, whether the bad estimate replaced the tick's answer)
    let kinds = [
        ("estimate-out-of-range", "estimate-out-of-range", true),
        ("nan-posterior", "bad-posterior", true),
        ("negative-posterior", "bad-posterior", true),
        ("unnormalised-posterior", "bad-posterior", true),
        ("wrong-cell-count", "wrong-cell-count", true),
        ("bad-entropy", "bad-entropy", true),
        ("forged-stand-in", "forged-stand-in", true),
        // On its own service under another's index: it answers its tick, rejected, so
        // the shard does not wait the deadline out for it (`late` stays 0 below).
        ("wrong-robot-instead", "wrong-robot", true),
        ("wrong-robot", "wrong-robot", false),
        ("never-sent-tick", "never-sent-tick", false),
        ("duplicate", "duplicate", false),
    ];
    for (kind, reason, replaced) in kinds {
        let out = out_dir(&tmp, kind);
        let r = run_with(kind, &out);
        assert_eq!(r["complete"], true, "{kind}");
        assert_eq!(
            (r["lost"].as_u64(), r["late"].as_u64()),
            (Some(0), Some(0)),
            "{kind}: {r}"
        );
        // Ticks 3, 6, ..., 300: exactly 100 bad estimates, all counted under their reason.
        let rejected = r["rejected"].as_array().unwrap();
        assert_eq!(rejected.len(), 1, "{kind}: {rejected:?}");
        assert_eq!(rejected[0]["robot"], 7);
        assert_eq!(rejected[0]["reason"], reason, "{kind}");
        assert_eq!(rejected[0]["count"], 100, "{kind}");
        let program = &r["programs"][1];
        assert!(
            program["program"]
                .as_str()
                .unwrap()
                .ends_with("misbehaving_robot")
        );
        let (rejected_ticks, scored) = if replaced { (100, 200) } else { (0, 300) };
        assert_eq!(r["rejected_ticks"], rejected_ticks, "{kind}");
        assert_eq!(program["accuracy"]["scored"], scored, "{kind}");
        // Nothing changes for the 44 others: their rows are those of the clean run.
        let got = trace_rows(&out);
        assert_eq!(got.len(), clean_rows.len());
        for (a, b) in got.iter().zip(&clean_rows) {
            if &b[1] != "7" {
                assert_eq!(a, b, "{kind}: another robot's row changed");
            } else if replaced && b[0].parse::<u32>().unwrap() % 3 == 0 {
                assert_eq!(&a[3], "", "{kind}: a rejected estimate reached the trace");
            } else {
                assert_eq!(a, b, "{kind}: one of robot 7's good estimates changed");
            }
        }
        assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
    }
}

#[test]
fn a_flooding_or_silent_robot_holds_up_no_one_beyond_its_deadline() {
    let tmp = tempfile::tempdir().unwrap();
    let clean = out_dir(&tmp, "clean");
    run_ok(&["run", "--quiet", "--out", clean.to_str().unwrap()]);
    let clean_rows = trace_rows(&clean);
    for kind in ["flood", "silent"] {
        let out = out_dir(&tmp, kind);
        let r = run_with(kind, &out);
        assert_eq!(r["complete"], true, "{kind}");
        assert_eq!(r["lost"], 0, "{kind}");
        if kind == "flood" {
            // Its copies beyond the service's buffer never reach the shard; those that do
            // are duplicates, and none is scored.
            let rejected = r["rejected"].as_array().unwrap();
            assert_eq!(rejected.len(), 1, "{rejected:?}");
            assert_eq!(rejected[0]["reason"], "duplicate");
            let count = rejected[0]["count"].as_u64().unwrap();
            assert!((100..=100 * 1000).contains(&count), "{count}");
        } else {
            assert_eq!(r["late"], 300, "{r}");
            assert_eq!(r["late_robots"][0]["robot"], 7);
        }
        for (a, b) in trace_rows(&out).iter().zip(&clean_rows) {
            if &b[1] != "7" {
                assert_eq!(a, b, "{kind}: another robot's row changed");
            }
        }
    }
}

#[test]
fn a_robot_program_that_exits_0_after_its_hello_is_lost_from_its_first_unanswered_tick() {
    let tmp = tempfile::tempdir().unwrap();
    // At once, and once the run is ticking (it waits for robot 7's first answer).
    for after_ms in ["0", "300"] {
        let out = out_dir(&tmp, &format!("exit-{after_ms}"));
        let result = swarm()
            .env("MISBEHAVE", "exit-after-hello")
            .env("MISBEHAVE_AFTER_MS", after_ms)
            .args(["run", "--quiet", "--out"])
            .arg(&out)
            .arg("--robot-cmd")
            .arg(format!("7={}", example("misbehaving_robot").display()))
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert!(result.status.success(), "{after_ms} ms: {stderr}");
        let r = report(&out);
        assert_eq!(
            (r["lost"].as_u64(), r["late"].as_u64()),
            (Some(300), Some(0)),
            "{after_ms} ms: {r}"
        );
        assert_eq!(
            r["missing_robots"],
            serde_json::json!([{"robot": 7, "first_missing_tick": 1}]),
            "{after_ms} ms"
        );
        assert!(stderr.contains("robot 7 is gone from tick 1"), "{stderr}");
        assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
    }
}

#[test]
fn robots_that_never_say_hello_in_time_are_named_when_the_run_gives_up() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "late-hello");
    let result = swarm()
        .env("MISBEHAVE", "late-hello")
        .env("MISBEHAVE_AFTER_MS", "20000")
        .args(["run", "--quiet", "--connect-timeout", "3", "--out"])
        .arg(&out)
        .arg("--robot-cmd")
        .arg(format!("7={}", example("misbehaving_robot").display()))
        .arg("--robot-cmd")
        .arg(format!("30={}", example("misbehaving_robot").display()))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("not every robot connected within 3 s: robots 7, 30 said no hello"),
        "{stderr}"
    );
    let r = report(&out);
    assert!(
        r["failure"].as_str().unwrap().contains("robots 7, 30"),
        "{r}"
    );
    assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
}
