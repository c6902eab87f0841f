//! Faults injected from the live page (`POST /fault`): the launcher signals the robot's
//! process as a shell would, the run counts what follows exactly as it counts the same
//! signal from a shell, and the report says what was injected and when. Only the run's
//! own page may ask, and a bad ask is refused naming its field.

mod common;

use std::path::Path;
use std::process::Child;
use std::time::{Duration, Instant};

use common::*;

/// Posts `body` (as `content_type`, with `origin` if any) to the view's `/fault`.
fn post_fault(base: &str, body: &str, content_type: &str, origin: Option<&str>) -> (u16, String) {
    post_to_view(base, "/fault", body, content_type, origin)
}

/// A ring10 run of `ticks` ticks at 100 ticks a second with a live view; its address.
fn live_run(out: &Path, ticks: u64, extra: &[&str]) -> (Child, String) {
    let port = free_port();
    let addr = format!("127.0.0.1:{port}");
    let ticks = ticks.to_string();
    let mut args = vec![
        "run",
        "--ticks",
        &ticks,
        "--tick-rate",
        "100",
        "--live",
        &addr,
        "--quiet",
        "--out",
    ];
    args.push(out.to_str().unwrap());
    args.extend_from_slice(extra);
    (spawn(&args), format!("http://{addr}"))
}

/// Robot 7 missing from some tick on and every tick of it from then lost, in a complete
/// report of `ticks` ticks: the first missing tick.
fn robot_7_lost_from(r: &serde_json::Value, ticks: u64) -> u64 {
    assert_eq!(r["complete"], true, "{r}");
    let missing = r["missing_robots"].as_array().unwrap();
    assert_eq!(missing.len(), 1, "{missing:?}");
    assert_eq!(missing[0]["robot"], 7);
    let first = missing[0]["first_missing_tick"].as_u64().unwrap();
    assert!(first > 1 && first <= ticks, "{first}");
    let lost = r["lost"].as_u64().unwrap();
    assert_eq!(
        lost,
        ticks - first + 1,
        "lost counts exactly robot 7's ticks"
    );
    assert_eq!(r["estimates_received"].as_u64().unwrap(), 45 * ticks - lost);
    first
}

#[test]
fn a_robot_killed_from_the_live_page_is_counted_exactly_as_one_killed_from_a_shell() {
    let tmp = tempfile::tempdir().unwrap();
    let ticks = 600;
    let out = out_dir(&tmp, "page");
    let (launcher, base) = live_run(&out, ticks, &[]);
    wait_for_live_tick(&base, 30);
    // Not from another site's page, not a form, not a robot the run does not have.
    let kill = r#"{"fault":"kill","robot":7}"#;
    assert_eq!(
        post_fault(&base, kill, "application/json", Some("http://evil.example")).0,
        403
    );
    assert_eq!(post_fault(&base, kill, "text/plain", None).0, 415);
    let (status, why) = post_fault(
        &base,
        r#"{"fault":"kill","robot":45}"#,
        "application/json",
        None,
    );
    assert_eq!(status, 422);
    assert!(
        why.starts_with("robot: 45 is not a robot of this run"),
        "{why}"
    );
    let (status, why) = post_fault(
        &base,
        r#"{"fault":"stop","robot":3,"seconds":0}"#,
        "application/json",
        None,
    );
    assert_eq!(status, 422);
    assert!(why.starts_with("seconds: "), "{why}");
    let (status, answer) = post_fault(&base, kill, "application/json", None);
    assert_eq!(status, 202, "{answer}");
    assert!(answer.contains("kill robot 7"), "{answer}");
    let (code, _) = finish(launcher, Duration::from_secs(120), "the page's run");
    assert_eq!(code, Some(0), "the run goes on without the robot");
    let r = report(&out);
    let first = robot_7_lost_from(&r, ticks);
    let injected = r["injected"]
        .as_array()
        .expect("the report lists what was injected");
    assert_eq!(
        injected.len(),
        1,
        "only the good ask was done: {injected:?}"
    );
    let done = &injected[0];
    assert_eq!(done["what"], "kill robot 7");
    assert_eq!((&done["kind"], &done["robot"]), (&"kill".into(), &7.into()));
    assert_eq!(done["outcome"], "signalled");
    assert!(done["pid"].as_u64().is_some_and(|p| p > 1), "{done}");
    let at = done["tick"].as_u64().unwrap();
    assert!(
        at >= 30 && first > at && first <= at + 5,
        "killed at tick {at}, missing from {first}"
    );

    // The replay marks it on its timeline, at the same tick.
    let layout = replayed_json(&out, "/layout.json");
    assert_eq!(
        layout["injected"][0]["what"], "kill robot 7",
        "{}",
        layout["injected"]
    );
    assert_eq!(layout["injected"][0]["tick"].as_u64(), Some(at));

    // The same kill from a shell: the same accounting, and nothing listed as injected.
    let out = out_dir(&tmp, "shell");
    let ticks = 3000;
    let launcher = swarm()
        .args(["run", "--ticks", &ticks.to_string(), "--quiet", "--out"])
        .arg(&out)
        .spawn()
        .unwrap();
    kill_robot_once_ticking(&launcher, &out, 7);
    let (code, _) = finish(launcher, Duration::from_secs(120), "the shell's run");
    assert_eq!(code, Some(0));
    let shell = report(&out);
    robot_7_lost_from(&shell, ticks);
    assert!(shell.get("injected").is_none(), "{}", shell["injected"]);
}

#[test]
fn a_robot_stopped_from_the_live_page_sleeps_its_time_and_answers_again() {
    let tmp = tempfile::tempdir().unwrap();
    // Deadlines grow with the machine's load (`load1 / cores`): a stop 8 deadlines long is
    // still late on a machine loaded 8 times over its cores, as a fresh-clone check's is.
    let ticks = 800;
    let out = out_dir(&tmp, "stopped");
    let (launcher, base) = live_run(&out, ticks, &["--deadline", "0.5"]);
    wait_for_live_tick(&base, 30);
    let (status, answer) = post_fault(
        &base,
        r#"{"fault":"stop","robot":5,"seconds":4}"#,
        "application/json",
        None,
    );
    assert_eq!(status, 202, "{answer}");
    let asked = Instant::now();
    let (code, stderr) = finish(
        launcher,
        Duration::from_secs(120),
        "the stopped robot's run",
    );
    assert_eq!(code, Some(0), "{stderr}");
    assert!(asked.elapsed() >= Duration::from_millis(4000));
    let r = report(&out);
    let done = &r["injected"][0];
    assert_eq!(done["what"], "stop robot 5 for 4 s", "{}", r["injected"]);
    assert_eq!(done["stop_s"], 4.0);
    assert_eq!(done["outcome"], "signalled");
    let first_late = robot_5_late_then_back(&r, &out, ticks);
    assert!(
        first_late > done["tick"].as_u64().unwrap(),
        "{}",
        r["late_robots"]
    );

    // The same stop from a shell (SIGSTOP, and SIGCONT 4 s later): counted the same way.
    let out = out_dir(&tmp, "shell-stopped");
    let launcher = swarm()
        .args([
            "run",
            "--ticks",
            &ticks.to_string(),
            "--tick-rate",
            "100",
            "--deadline",
            "0.5",
        ])
        .args(["--quiet", "--out"])
        .arg(&out)
        .spawn()
        .unwrap();
    wait_for_trace(&out, 50_000);
    let robot_5 = children_of(launcher.id())
        .into_iter()
        .find(|(_, a)| {
            a.get(1).map(String::as_str) == Some("robot")
                && flag(a, "--robot").map(String::as_str) == Some("5")
        })
        .expect("robot 5's process")
        .0;
    send_signal(robot_5, libc::SIGSTOP);
    std::thread::sleep(Duration::from_millis(4000));
    send_signal(robot_5, libc::SIGCONT);
    let (code, stderr) = finish(
        launcher,
        Duration::from_secs(120),
        "the shell's stopped robot",
    );
    assert_eq!(code, Some(0), "{stderr}");
    let shell = report(&out);
    robot_5_late_then_back(&shell, &out, ticks);
    assert!(shell.get("injected").is_none());
}

/// Robot 5, and only it, late for a stretch and never missing; its estimate back in the
/// trace at the last tick. The first late tick.
fn robot_5_late_then_back(r: &serde_json::Value, out: &Path, ticks: u64) -> u64 {
    assert_eq!(r["complete"], true, "{r}");
    assert_eq!(
        r["missing_robots"].as_array().unwrap().len(),
        0,
        "{}",
        r["missing_robots"]
    );
    let late = r["late_robots"].as_array().unwrap();
    assert_eq!(late.len(), 1, "{late:?}");
    assert_eq!(late[0]["robot"], 5);
    assert!(late[0]["late_ticks"].as_u64().unwrap() > 0);
    let rows = trace_rows(out);
    let last = rows
        .iter()
        .find(|row| row[0] == *ticks.to_string() && &row[1] == "5")
        .expect("robot 5's last row");
    assert!(
        !last[3].is_empty(),
        "robot 5 answers again after its stop: {last:?}"
    );
    late[0]["first_late_tick"].as_u64().unwrap()
}

#[cfg(feature = "zenoh")]
#[test]
fn a_hosts_link_cut_from_the_live_page_counts_its_robots_lost_as_a_link_gone_down_does() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "cut");
    let ticks = 600u64;
    let endpoint = free_endpoint();
    let (launcher, base) = live_run(
        &out,
        ticks,
        &["--listen", &endpoint, "--remote-robots", "23..44"],
    );
    let host = spawn_host(&endpoint, &out, "lab2");
    wait_for_live_tick(&base, 30);
    let (status, why) = post_fault(
        &base,
        r#"{"fault":"cut-host","share":1}"#,
        "application/json",
        None,
    );
    assert_eq!(status, 422);
    assert!(
        why.starts_with("share: 1 is not a robots' host of this run (0 to 0)"),
        "{why}"
    );
    let (status, answer) = post_fault(
        &base,
        r#"{"fault":"cut-host","share":0}"#,
        "application/json",
        None,
    );
    assert_eq!(status, 202, "{answer}");
    let (code, stderr) = finish(
        launcher,
        Duration::from_secs(120),
        "the run whose host was cut",
    );
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains("robots' host lab2 (robots 23..44) was lost at tick"),
        "the run names the host as for a link gone down: {stderr}"
    );
    let (host_code, host_err) = finish(host, Duration::from_secs(60), "the cut-off swarm host");
    let r = report(&out);
    assert_eq!(r["complete"], true);
    let from = r["remote_hosts"][0]["lost_from_tick"]
        .as_u64()
        .expect("the host counted lost");
    assert_eq!(
        r["lost"].as_u64().unwrap(),
        22 * (ticks - from + 1),
        "exactly its robots' ticks from then"
    );
    let done = &r["injected"][0];
    assert_eq!(done["kind"], "cut-host", "{}", r["injected"]);
    assert_eq!(done["share"], 0);
    assert_eq!(done["outcome"], "signalled");
    let at = done["tick"].as_u64().unwrap();
    assert!(
        from > at && from <= at + 10,
        "cut at tick {at}, lost from {from}"
    );
    let run = r["run"].as_str().unwrap();
    assert!(shm_files_of(run).is_empty(), "run's shared memory left");
    assert!(
        shm_files_of(&format!("{run}-lab2")).is_empty(),
        "host's shared memory left ({host_code:?}: {host_err})"
    );
    eprintln!(
        "the cut-off host exited {host_code:?}: {}",
        host_err.lines().last().unwrap_or("")
    );
}
