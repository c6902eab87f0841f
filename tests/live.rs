//! The live view and the replay over HTTP, as a browser reads them: the event stream's
//! accuracy at every tick it sends is the trace's; a browser that never reads stalls
//! nothing and changes nothing; `swarm view` serves a finished run's ticks as its trace has
//! them and recomputes a robot's posterior to the estimate the robot sent.

mod common;

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::time::{Duration, Instant};

use common::*;

/// Per tick: (estimates equal to the true cell, estimates) from `trace.csv`.
fn exact_per_tick(dir: &Path) -> BTreeMap<u32, (u32, u32)> {
    let mut per_tick = BTreeMap::new();
    for row in trace_rows(dir) {
        if row[3].is_empty() {
            continue;
        }
        let e: &mut (u32, u32) = per_tick.entry(row[0].parse().unwrap()).or_default();
        e.0 += u32::from(row[2] == row[3]);
        e.1 += 1;
    }
    per_tick
}

fn get_json(url: &str) -> serde_json::Value {
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        match ureq::get(url).call() {
            Ok(mut r) => {
                return serde_json::from_str(&r.body_mut().read_to_string().unwrap()).unwrap();
            }
            Err(e) if Instant::now() < deadline => {
                let _ = e;
                std::thread::sleep(Duration::from_millis(50));
            }
            Err(e) => panic!("{url}: {e}"),
        }
    }
}

fn assert_points_match_trace(points: &[serde_json::Value], dir: &Path) -> usize {
    let trace = exact_per_tick(dir);
    let mut checked = 0;
    for p in points {
        let tick = p["tick"].as_u64().unwrap() as u32;
        let Some(exact) = p["exact"].as_f64() else {
            continue;
        };
        let (right, scored) = trace[&tick];
        assert!(
            (exact - f64::from(right) / f64::from(scored)).abs() < 1e-12,
            "tick {tick}: the view says {exact}, the trace {right}/{scored}"
        );
        checked += 1;
    }
    checked
}

#[test]
fn the_live_event_stream_gives_the_traces_accuracy_at_every_tick_it_sends() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "live");
    let port = free_port();
    let addr = format!("127.0.0.1:{port}");
    let launcher = swarm()
        .args([
            "run", "--ticks", "3000", "--live", &addr, "--quiet", "--out",
        ])
        .arg(&out)
        .spawn()
        .unwrap();
    let url = format!("http://{addr}/events");
    let layout = get_json(&format!("http://{addr}/layout.json"));
    assert_eq!(layout["cells"].as_array().unwrap().len(), 10);
    let response = ureq::get(&url).call().expect("the event stream");
    let mut reader = BufReader::new(response.into_body().into_reader());
    let (mut points, mut frames) = (Vec::new(), 0);
    let mut last_frame = None;
    let mut line = String::new();
    while reader.read_line(&mut line).unwrap_or(0) > 0 {
        if let Some(data) = line.strip_prefix("data: ") {
            let event: serde_json::Value = serde_json::from_str(data.trim()).unwrap();
            points.extend(event["points"].as_array().unwrap().iter().cloned());
            if let Some(frame) = event["frame"].as_object() {
                assert_eq!(frame["robots"].as_array().unwrap().len(), 45);
                frames += 1;
                last_frame = Some(frame.clone());
            }
            if event["finished"] == true {
                break;
            }
        }
        line.clear();
    }
    let (code, _) = finish(launcher, Duration::from_secs(60), "the live run");
    assert_eq!(code, Some(0));
    assert!(frames >= 3, "{frames} frames");
    // The page's last frame is the run's last tick (it was a tick or two short), and its
    // robots are the trace's at that tick.
    let last = last_frame.expect("a frame");
    assert_eq!(last["tick"], 3000, "the last frame shown");
    let mut trace = csv::Reader::from_path(out.join("trace.csv")).unwrap();
    let at_last: Vec<[i64; 2]> = trace
        .records()
        .map(|r| r.unwrap())
        .filter(|r| &r[0] == "3000")
        .map(|r| [r[2].parse().unwrap(), r[3].parse().unwrap()])
        .collect();
    let shown: Vec<[i64; 2]> = last["robots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| [r[0].as_i64().unwrap(), r[1].as_i64().unwrap()])
        .collect();
    assert_eq!(shown, at_last, "robots (true cell, estimate) at tick 3000");
    let checked = assert_points_match_trace(&points, &out);
    println!("{frames} frames, {checked} ticks of accuracy checked against the trace");
    assert!(checked >= 1000, "only {checked} ticks had an accuracy");
}

#[test]
fn a_browser_that_never_reads_neither_stalls_the_run_nor_changes_its_trace() {
    let tmp = tempfile::tempdir().unwrap();
    let (plain, watched) = (out_dir(&tmp, "plain"), out_dir(&tmp, "watched"));
    run_ok(&[
        "run",
        "--ticks",
        "2000",
        "--quiet",
        "--out",
        plain.to_str().unwrap(),
    ]);
    let port = free_port();
    let addr = format!("127.0.0.1:{port}");
    let launcher = swarm()
        .args([
            "run", "--ticks", "2000", "--live", &addr, "--quiet", "--out",
        ])
        .arg(&watched)
        .spawn()
        .unwrap();
    // A browser that asks for the stream and never reads a byte of it.
    let deadline = Instant::now() + Duration::from_secs(20);
    let mut stuck = loop {
        match std::net::TcpStream::connect(&addr) {
            Ok(s) => break s,
            Err(_) if Instant::now() < deadline => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => panic!("{addr}: {e}"),
        }
    };
    stuck
        .write_all(b"GET /events HTTP/1.1\r\nHost: view\r\n\r\n")
        .unwrap();
    let (code, _) = finish(launcher, Duration::from_secs(60), "the watched run");
    assert_eq!(code, Some(0));
    assert_eq!(
        std::fs::read(plain.join("trace.csv")).unwrap(),
        std::fs::read(watched.join("trace.csv")).unwrap(),
        "--live changed the trace"
    );
    drop(stuck);
}

#[test]
fn swarm_view_replays_a_walk_run_as_its_trace_has_it_and_recomputes_posteriors() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "track4");
    run_ok(&[
        "run",
        "--scenario",
        "track4",
        "--ticks",
        "200",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        out.join("positions.bin").exists(),
        "a walk records its positions"
    );
    let addr = format!("127.0.0.1:{}", free_port());
    let view = swarm()
        .arg("view")
        .arg(&out)
        .args(["--addr", &addr, "--for-seconds", "60"])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let points = get_json(&format!("http://{addr}/points"));
    let points = points["points"].as_array().unwrap();
    assert_eq!(points.len(), 200);
    assert_eq!(assert_points_match_trace(points, &out), 200);
    let frame = get_json(&format!("http://{addr}/frame?tick=100"));
    assert_eq!(frame["tick"], 100);
    let positions = frame["positions"].as_array().expect("a walk's positions");
    assert_eq!(positions.len(), 12);
    // Robot 3's posterior, recomputed from its bits, gives the estimate it sent.
    let rows = trace_rows(&out);
    let row = rows
        .iter()
        .find(|r| &r[0] == "100" && &r[1] == "3")
        .unwrap();
    let robot = get_json(&format!("http://{addr}/robot/3?tick=100"));
    let posterior = numbers(&robot["posterior"]);
    assert!((posterior.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    let argmax = (0..posterior.len()).fold(0, |best, j| {
        if posterior[j] > posterior[best] {
            j
        } else {
            best
        }
    });
    assert_eq!(
        argmax.to_string(),
        row[3],
        "the recomputed posterior's estimate"
    );
    assert_eq!(robot["truth"].to_string(), row[2].to_string());
    let mut view = view;
    let _ = view.kill();
    let _ = view.wait();
}

#[test]
fn once_a_live_run_is_over_its_replay_stays_on_the_same_address_until_interrupted() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "linger");
    let port = free_port();
    let addr = format!("127.0.0.1:{port}");
    let launcher = swarm()
        .args([
            "run",
            "--ticks",
            "300",
            "--live",
            &addr,
            "--live-linger",
            "60",
            "--out",
        ])
        .arg(&out)
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The live view first, then (once the run is over and its files are written) the
    // replay on the same address.
    let deadline = Instant::now() + Duration::from_secs(60);
    let layout = loop {
        let layout = get_json(&format!("http://{addr}/layout.json"));
        if layout["mode"] == "replay" || Instant::now() > deadline {
            break layout;
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    assert_eq!(layout["mode"], "replay", "{layout}");
    assert!(out.join("report.json").is_file());
    // The replay's last tick is the trace's.
    let frame = get_json(&format!("http://{addr}/frame?tick=300"));
    assert_eq!(frame["tick"], 300);
    let (right, scored) = exact_per_tick(&out)[&300];
    let shown_right = frame["robots"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r[2] == 0)
        .count() as u32;
    let shown_scored = frame["robots"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r[2].as_i64().unwrap() <= 2)
        .count() as u32;
    assert_eq!((shown_right, shown_scored), (right, scored));
    // Still there a while later; Ctrl-C ends it, and the run's exit code is kept.
    std::thread::sleep(Duration::from_millis(500));
    assert_eq!(
        get_json(&format!("http://{addr}/layout.json"))["mode"],
        "replay"
    );
    send_signal(launcher.id(), libc::SIGINT);
    let deadline = Instant::now() + Duration::from_secs(20);
    let mut launcher = launcher;
    while launcher.try_wait().unwrap().is_none() {
        assert!(
            Instant::now() < deadline,
            "the lingering launcher did not stop"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let output = launcher.wait_with_output().unwrap();
    let said = String::from_utf8_lossy(&output.stdout);
    assert_eq!(output.status.code(), Some(0), "{said}");
    assert!(
        said.contains("its replay stays at") && said.contains("swarm view"),
        "{said}"
    );
}
