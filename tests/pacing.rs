//! `--tick-rate` and the live page's pause, steps and rate: a run paced to a human speed,
//! or held and stepped, holds exactly what an unpaced run holds; only when its ticks happen
//! changes.

mod common;

use std::time::{Duration, Instant};

use common::*;

/// The trace and report of a run of `ticks` ticks with `extra` flags.
fn trace_of(
    tmp: &tempfile::TempDir,
    name: &str,
    ticks: &str,
    extra: &[&str],
) -> (Vec<u8>, serde_json::Value) {
    let out = out_dir(tmp, name);
    let mut args = vec![
        "run",
        "--ticks",
        ticks,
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
    let (unpaced, _) = trace_of(&tmp, "unpaced", "40", &[]);
    for window in ["1", "4"] {
        let (paced, r) = trace_of(
            &tmp,
            &format!("paced-{window}"),
            "40",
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

/// Posts `body` to the view's `/pace` (with `origin`, if any): the status and the answer.
fn post_pace(base: &str, body: &str, origin: Option<&str>) -> (u16, String) {
    post_to_view(base, "/pace", body, "application/json", origin)
}

/// Waits until the view's tick stops moving for `calm` (at most 10 s); that tick.
fn settled_tick(base: &str, calm: Duration) -> u64 {
    let deadline = Instant::now() + Duration::from_secs(10);
    let mut last = (live_tick(base), Instant::now());
    loop {
        std::thread::sleep(Duration::from_millis(100));
        let now = live_tick(base);
        if now != last.0 {
            last = (now, Instant::now());
        } else if let Some(tick) = now
            && last.1.elapsed() >= calm
        {
            return tick;
        }
        assert!(Instant::now() < deadline, "the view's tick never settled");
    }
}

/// CPU clock ticks of every process of the run: the launcher and its children.
fn run_cpu(launcher: u32) -> u64 {
    children_of(launcher)
        .iter()
        .filter_map(|(pid, _)| cpu_ticks(*pid))
        .chain(cpu_ticks(launcher))
        .sum()
}

#[test]
fn the_live_page_pauses_steps_and_resumes_a_run_that_then_holds_the_unpaced_trace() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "held");
    let addr = format!("127.0.0.1:{}", free_port());
    let base = format!("http://{addr}");
    let launcher = spawn(&[
        "run",
        "--ticks",
        "300",
        "--tick-rate",
        "20",
        "--live",
        &addr,
        "--live-linger",
        "0",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let deadline = Instant::now() + Duration::from_secs(30);
    while live_tick(&base).is_none_or(|t| t < 5) {
        assert!(
            Instant::now() < deadline,
            "the live run never reached tick 5"
        );
        std::thread::sleep(Duration::from_millis(50));
    }

    let (status, answer) = post_pace(&base, r#"{"action":"pause"}"#, None);
    assert_eq!(status, 200, "{answer}");
    assert!(answer.contains(r#""paused":true"#), "{answer}");
    let held = settled_tick(&base, Duration::from_millis(800));
    assert!(held < 300, "the run ended before the pause held");

    // Held, the run's processes block: launcher, robots, shards and world take next to no
    // CPU, so nothing spins while it waits (1 clock tick of all of them together in 2 s
    // where measured, on a busy machine; one process spinning would take 200).
    let before = run_cpu(launcher.id());
    std::thread::sleep(Duration::from_secs(2));
    let spent = run_cpu(launcher.id()) - before;
    assert_eq!(live_tick(&base), Some(held), "a paused run moved on");
    assert!(
        spent <= 5,
        "a paused run spent {spent} clock ticks of CPU in 2 s"
    );

    // Another page may not resume it; this page's steps let out one tick each.
    let (status, _) = post_pace(&base, r#"{"action":"resume"}"#, Some("http://evil.example"));
    assert_eq!(status, 403);
    let (status, _) = post_pace(&base, "resume", None);
    assert_eq!(status, 400, "a body that is no JSON command");
    for _ in 0..3 {
        assert_eq!(post_pace(&base, r#"{"action":"step"}"#, None).0, 200);
    }
    assert_eq!(settled_tick(&base, Duration::from_millis(800)), held + 3);

    let (status, _) = post_pace(&base, r#"{"action":"rate","ticks_per_s":1000}"#, None);
    assert_eq!(status, 200);
    assert_eq!(post_pace(&base, r#"{"action":"resume"}"#, None).0, 200);
    let (code, stderr) = finish(launcher, Duration::from_secs(60), "the resumed run");
    assert_eq!(code, Some(0), "{stderr}");

    let held_trace = std::fs::read(out.join("trace.csv")).unwrap();
    let (unpaced, _) = trace_of(&tmp, "unheld", "300", &[]);
    assert!(
        held_trace == unpaced,
        "pausing and stepping changed the trace"
    );
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert_eq!(r["lost"], 0);
    assert_eq!(r["late"], 0);
}
