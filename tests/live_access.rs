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

#[test]
fn a_flood_of_idle_connections_and_event_streams_is_refused_past_its_bounds_and_the_run_completes()
{
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "flood");
    let port = free_port();
    // Paced, so that the run outlasts the flood and the wait after it on any machine
    // (3,000 ticks at 100 a second: 30 s at least).
    let launcher = spawn(&[
        "run",
        "--ticks",
        "3000",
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
    // 3,000 connections that send nothing, and 100 event streams.
    let idle: Vec<TcpStream> = (0..3000)
        .filter_map(|_| TcpStream::connect(("127.0.0.1", port)).ok())
        .collect();
    let mut streams = Vec::new();
    let mut refused = 0;
    for _ in 0..100 {
        let Ok(mut s) = TcpStream::connect(("127.0.0.1", port)) else {
            refused += 1;
            continue;
        };
        s.set_read_timeout(Some(Duration::from_secs(2))).unwrap();
        let _ = s.write_all(
            format!("GET /events HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n").as_bytes(),
        );
        let mut head = [0u8; 16];
        let n = s.read(&mut head).unwrap_or(0);
        let status = String::from_utf8_lossy(&head[..n]).to_string();
        if status.starts_with("HTTP/1.1 200") {
            streams.push(s);
        } else {
            refused += 1;
        }
    }
    assert!(
        streams.len() <= swarm_view::server::MAX_STREAMS,
        "{} event streams open",
        streams.len()
    );
    assert!(
        refused >= 100 - swarm_view::server::MAX_STREAMS,
        "{refused} refused"
    );
    let rss = rss_kib(monitor);
    assert!(
        rss < 200 * 1024,
        "the monitor holds {rss} KiB under the flood"
    );
    drop(streams);
    // The idle ones that were let in are dropped once their headers are overdue; the view
    // answers again.
    std::thread::sleep(swarm_view::server::HEADER_TIMEOUT + Duration::from_secs(1));
    let (status, answer) = request(
        port,
        &format!("GET /layout.json HTTP/1.1\r\nHost: 127.0.0.1:{port}"),
    );
    assert_eq!(status, 200, "{answer}");
    drop(idle);
    let (code, stderr) = finish(launcher, Duration::from_secs(300), "swarm run");
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(report(&out)["complete"], true);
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
