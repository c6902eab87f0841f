//! Who the live view and the replay answer (`docs/security.md`): a page under a foreign
//! `Host` (DNS rebinding) is refused on loopback; off loopback nothing is answered without
//! the run's token; a flood of idle connections and event streams is refused past its
//! bounds and neither takes the view down nor changes the run.

mod common;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::Path;
use std::time::{Duration, Instant};

use common::*;

/// One request on a new connection; the status code and the whole answer.
fn request(port: u16, head: &str) -> (u16, String) {
    let deadline = Instant::now() + Duration::from_secs(20);
    let mut stream = loop {
        match TcpStream::connect(("127.0.0.1", port)) {
            Ok(s) => break s,
            Err(_) if Instant::now() < deadline => std::thread::sleep(Duration::from_millis(50)),
            Err(e) => panic!("connecting to the view: {e}"),
        }
    };
    stream
        .set_read_timeout(Some(Duration::from_secs(10)))
        .unwrap();
    stream
        .write_all(format!("{head}\r\nConnection: close\r\n\r\n").as_bytes())
        .unwrap();
    let mut answer = String::new();
    let _ = stream.read_to_string(&mut answer);
    let status = answer
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    (status, answer)
}

/// A finished ring10 run of 100 ticks to replay.
fn finished_run(tmp: &tempfile::TempDir) -> std::path::PathBuf {
    let out = out_dir(tmp, "run");
    run_ok(&[
        "run",
        "--ticks",
        "100",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    out
}

/// `swarm view DIR --addr ADDR`, and the URL it printed.
fn view(dir: &Path, addr: &str) -> (std::process::Child, String) {
    let mut child = swarm()
        .arg("view")
        .arg(dir)
        .args(["--addr", addr, "--for-seconds", "120"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let url = line
        .split_whitespace()
        .last()
        .unwrap_or_else(|| panic!("no URL in {line:?}"))
        .to_string();
    (child, url)
}

#[test]
fn on_loopback_a_page_under_a_foreign_host_name_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let out = finished_run(&tmp);
    let port = free_port();
    let (mut child, url) = view(&out, &format!("127.0.0.1:{port}"));
    assert!(!url.contains("token"), "{url}");
    let (status, answer) = request(port, "GET /layout.json HTTP/1.1\r\nHost: evil.example");
    assert_eq!(status, 403, "{answer}");
    assert!(answer.contains("evil.example"), "{answer}");
    for host in [format!("127.0.0.1:{port}"), format!("localhost:{port}")] {
        let (status, answer) = request(port, &format!("GET /layout.json HTTP/1.1\r\nHost: {host}"));
        assert_eq!(status, 200, "{host}: {answer}");
    }
    // No 404 for the icon every browser asks for.
    let (status, _) = request(
        port,
        &format!("GET /favicon.ico HTTP/1.1\r\nHost: 127.0.0.1:{port}"),
    );
    assert_eq!(status, 204);
    let _ = child.kill();
    let _ = child.wait();
}

#[test]
fn off_loopback_the_view_answers_only_requests_with_its_token() {
    let tmp = tempfile::tempdir().unwrap();
    let out = finished_run(&tmp);
    let port = free_port();
    let (mut child, url) = view(&out, &format!("0.0.0.0:{port}"));
    let token = url
        .split("?token=")
        .nth(1)
        .unwrap_or_else(|| panic!("the URL carries no token: {url}"))
        .to_string();
    assert_eq!(token.len(), 32, "{token}");
    let host = format!("Host: 127.0.0.1:{port}");
    let (status, answer) = request(port, &format!("GET /layout.json HTTP/1.1\r\n{host}"));
    assert_eq!(status, 403, "{answer}");
    assert!(answer.contains("token"), "{answer}");
    let (status, _) = request(
        port,
        // The token with its first digit changed (to another digit, whatever it was).
        &format!(
            "GET /layout.json?token={}{} HTTP/1.1\r\n{host}",
            if token.starts_with('0') { '1' } else { '0' },
            &token[1..]
        ),
    );
    assert_eq!(status, 403, "a wrong token");
    let (status, answer) = request(port, &format!("GET /?token={token} HTTP/1.1\r\n{host}"));
    assert_eq!(status, 200, "{answer}");
    assert!(
        answer
            .to_lowercase()
            .contains(&format!("set-cookie: swarm_token={token}")),
        "{answer}"
    );
    let (status, _) = request(
        port,
        &format!("GET /layout.json HTTP/1.1\r\n{host}\r\nCookie: swarm_token={token}"),
    );
    assert_eq!(status, 200, "the page's own requests carry the cookie");
    let (status, _) = request(
        port,
        &format!("GET /points HTTP/1.1\r\n{host}\r\nAuthorization: Bearer {token}"),
    );
    assert_eq!(status, 200);
    let _ = child.kill();
    let _ = child.wait();
}

/// The resident memory of process `pid`, KiB.
fn rss_kib(pid: u32) -> u64 {
    procfs::process::Process::new(pid as i32)
        .and_then(|p| p.status())
        .ok()
        .and_then(|s| s.vmrss)
        .unwrap_or(0)
}

/// The descriptors process `pid` holds.
fn open_files(pid: u32) -> usize {
    std::fs::read_dir(format!("/proc/{pid}/fd")).map_or(0, |d| d.count())
}

/// What one `view_flood` process got (its one line of counts).
#[derive(Debug, Default)]
struct Flood {
    idle_connected: usize,
    idle_failed: usize,
    streams_open: usize,
    streams_refused: usize,
    streams_failed: usize,
}

impl Flood {
    fn parse(line: &str) -> Flood {
        let words: Vec<&str> = line.split_whitespace().collect();
        let count = |name: &str| -> usize {
            let at = words.iter().position(|w| *w == name);
            at.and_then(|i| words.get(i + 1))
                .and_then(|n| n.parse().ok())
                .unwrap_or_else(|| panic!("no {name} in {line:?}"))
        };
        Flood {
            idle_connected: count("idle_connected"),
            idle_failed: count("idle_failed"),
            streams_open: count("streams_open"),
            streams_refused: count("streams_refused"),
            streams_failed: count("streams_failed"),
        }
    }

    fn add(&mut self, other: &Flood) {
        self.idle_connected += other.idle_connected;
        self.idle_failed += other.idle_failed;
        self.streams_open += other.streams_open;
        self.streams_refused += other.streams_refused;
        self.streams_failed += other.streams_failed;
    }
}

/// Connections that send nothing, and requests for event streams, from several
/// processes (one process may hold at most 20,000 descriptors).
const FLOOD_PROCESSES: usize = 5;
const IDLE_CONNECTIONS: usize = 20_000;
const EVENT_STREAMS: usize = 500;
/// What the monitor may hold under the flood (stated in docs/security.md).
const MONITOR_MEMORY_BOUND_KIB: u64 = 64 * 1024;

/// Starts [`FLOOD_PROCESSES`] `view_flood` processes that share `idle` connections and
/// `streams` requests for event streams; returns each with what it got.
fn flood(port: u16, idle: usize, streams: usize) -> Vec<(std::process::Child, Flood)> {
    let children: Vec<std::process::Child> = (0..FLOOD_PROCESSES)
        .map(|_| {
            std::process::Command::new(example("view_flood"))
                .args([
                    format!("127.0.0.1:{port}"),
                    (idle / FLOOD_PROCESSES).to_string(),
                    (streams / FLOOD_PROCESSES).to_string(),
                ])
                .stdin(std::process::Stdio::piped())
                .stdout(std::process::Stdio::piped())
                .spawn()
                .expect("view_flood starts")
        })
        .collect();
    children
        .into_iter()
        .map(|mut child| {
            let mut line = String::new();
            BufReader::new(child.stdout.take().unwrap())
                .read_line(&mut line)
                .unwrap();
            (child, Flood::parse(&line))
        })
        .collect()
}

/// What the flood got and what the monitor held under it: every connection answered,
/// exactly as many streams as the bound let in and the rest refused, memory and
/// descriptors bounded.
fn assert_the_view_stayed_within_its_bounds(
    total: &Flood,
    rss: u64,
    files: usize,
    files_before: usize,
) {
    assert_eq!(
        (total.idle_connected, total.idle_failed),
        (IDLE_CONNECTIONS, 0),
        "every idle connection reaches the view: {total:?}"
    );
    assert_eq!(
        total.streams_open,
        swarm_view::server::MAX_STREAMS,
        "as many event streams as the bound are let in: {total:?}"
    );
    assert_eq!(
        total.streams_open + total.streams_refused,
        EVENT_STREAMS,
        "every event stream past the bounds gets a refusal: {total:?}"
    );
    assert!(
        rss < MONITOR_MEMORY_BOUND_KIB,
        "the monitor held {rss} KiB under the flood"
    );
    assert!(
        files <= files_before + swarm_view::server::MAX_CONNECTIONS + 8,
        "the monitor held {files} descriptors ({files_before} before the flood)"
    );
}

#[test]
fn a_flood_of_idle_connections_and_event_streams_is_refused_past_its_bounds_and_the_run_completes()
{
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "flood");
    let port = free_port();
    // Paced, so that the run outlasts the flood and the wait after it on any machine
    // (9,000 ticks at 100 a second: 90 s at least; the flood took 50 s on a busy machine).
    let launcher = spawn(&[
        "run",
        "--ticks",
        "9000",
        "--tick-rate",
        "100",
        "--live",
        &format!("127.0.0.1:{port}"),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    wait_for_trace(&out, 50_000);
    let monitor = children_of(launcher.id())
        .into_iter()
        .find(|(_, a)| a.get(1).map(String::as_str) == Some("monitor"))
        .expect("the monitor")
        .0;
    let files_before = open_files(monitor);

    // The monitor's memory, sampled every 50 ms from the first connection to the last.
    let sampling = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let sampler = {
        let sampling = sampling.clone();
        std::thread::spawn(move || {
            let (mut rss, mut files) = (0, 0);
            while sampling.load(std::sync::atomic::Ordering::Acquire) {
                rss = rss.max(rss_kib(monitor));
                files = files.max(open_files(monitor));
                std::thread::sleep(Duration::from_millis(50));
            }
            (rss, files)
        })
    };
    // First the idle connections, all held; once those the view let in are overdue and
    // dropped, the requests for event streams.
    let mut flooders = flood(port, IDLE_CONNECTIONS, 0);
    std::thread::sleep(swarm_view::server::HEADER_TIMEOUT + Duration::from_secs(1));
    flooders.extend(flood(port, 0, EVENT_STREAMS));
    // Every flooder holds all it got; the view is at its bounds.
    std::thread::sleep(Duration::from_secs(1));
    sampling.store(false, std::sync::atomic::Ordering::Release);
    let (rss, files) = sampler.join().unwrap();
    let mut total = Flood::default();
    for (_, flood) in &flooders {
        total.add(flood);
    }
    eprintln!(
        "flood: {total:?}; the monitor held at most {rss} KiB and {files} descriptors \
         ({files_before} before)"
    );
    assert_the_view_stayed_within_its_bounds(&total, rss, files, files_before);
    // The event streams close; the view answers again while the idle connections are
    // still held.
    for (child, flood) in &mut flooders {
        if flood.streams_open > 0 {
            drop(child.stdin.take());
            let _ = child.wait();
        }
    }
    let (status, answer) = request(
        port,
        &format!("GET /layout.json HTTP/1.1\r\nHost: 127.0.0.1:{port}"),
    );
    assert_eq!(status, 200, "{answer}");
    for (child, _) in &mut flooders {
        drop(child.stdin.take());
        let _ = child.wait();
    }
    let (code, stderr) = finish(launcher, Duration::from_secs(300), "swarm run");
    assert_eq!(code, Some(0), "{stderr}");
    let report = report(&out);
    assert_eq!(report["complete"], true);
    assert_eq!(report["lost"], 0, "{report}");
}

#[test]
fn with_quiet_the_live_views_address_is_still_printed() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "quiet");
    let port = free_port();
    let done = run_ok(&[
        "run",
        "--ticks",
        "50",
        "--live",
        &format!("127.0.0.1:{port}"),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&done.stdout);
    assert_eq!(
        stdout.trim(),
        format!("live view: http://127.0.0.1:{port}/"),
        "--quiet prints the page's address and nothing else"
    );
}
