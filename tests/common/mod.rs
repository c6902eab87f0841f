//! Helpers for tests that run the real `swarm` binary and its processes.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The `swarm` binary under test: this build's, or the one `SWARM_BIN` names (to show a
/// test failing on an older build: `SWARM_BIN=/old/swarm cargo test --test fault_corpus`).
pub fn swarm_bin() -> PathBuf {
    std::env::var_os("SWARM_BIN")
        .map_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_swarm")), PathBuf::from)
}

/// Sends `signal` (`libc::SIGINT`, …) to process `pid`, without `unsafe`; whether it
/// was delivered (a process that is gone is not an error of the test's).
pub fn send_signal(pid: impl TryInto<i32>, signal: i32) -> bool {
    let pid = pid.try_into().ok().and_then(rustix::process::Pid::from_raw);
    let signal = rustix::process::Signal::from_named_raw(signal);
    match (pid, signal) {
        (Some(pid), Some(signal)) => rustix::process::kill_process(pid, signal).is_ok(),
        _ => false,
    }
}

/// Says that this machine refuses what a test needs (`why`): under `CI=true` (`.ci/run`
/// sets it, and installs and allows everything the suite needs) that fails the test; on a
/// developer's machine it prints `SKIPPED` and the caller returns.
pub fn cannot_run_here(why: &str) {
    if std::env::var("CI").is_ok_and(|v| v == "true" || v == "1") {
        panic!("CI=true and this machine refuses what the test needs: {why}");
    }
    eprintln!("SKIPPED: {why}");
}

pub fn swarm() -> Command {
    let mut cmd = Command::new(swarm_bin());
    cmd.env_remove("RUST_LOG");
    cmd
}

/// Runs `swarm` with `args`, returning its output.
pub fn run(args: &[&str]) -> Output {
    swarm().args(args).output().expect("swarm runs")
}

/// Runs `swarm` with `args` and fails the test, with its stderr, unless it succeeds.
pub fn run_ok(args: &[&str]) -> Output {
    let result = run(args);
    assert!(
        result.status.success(),
        "swarm {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&result.stderr)
    );
    result
}

/// The numbers of JSON array `value`; panics on anything else.
pub fn numbers(value: &serde_json::Value) -> Vec<f64> {
    value
        .as_array()
        .expect("a JSON array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

pub fn report(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("report.json")).expect("report.json exists");
    serde_json::from_str(&text).expect("report.json is JSON")
}

/// The positive control of every leak check: while run `run` is alive its shared memory
/// is there to be found (so an empty list afterwards means it was removed, not missed).
pub fn assert_shm_present(run: &str) {
    let files = shm_files_of(run);
    assert!(
        files.len() >= 3,
        "a live run {run} shows only {} shared-memory files: {files:?}",
        files.len()
    );
}

pub fn out_dir(tmp: &tempfile::TempDir, name: &str) -> PathBuf {
    tmp.path().join(name)
}

/// Files of run `run` under iceoryx2's storage (`/dev/shm` and its root path), found by
/// the prefix the transport gives every file of the run.
pub fn shm_files_of(run: &str) -> Vec<PathBuf> {
    let prefix = swarm_transport::run_prefix(run);
    let mut found = Vec::new();
    for dir in ["/dev/shm", "/tmp/iceoryx2"] {
        walk(Path::new(dir), &prefix, &mut found);
    }
    found
}

fn walk(dir: &Path, prefix: &str, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        if e.file_name().to_string_lossy().starts_with(prefix) {
            found.push(e.path());
        } else if e.file_type().is_ok_and(|t| t.is_dir()) {
            walk(&e.path(), prefix, found);
        }
    }
}

/// Pids of the direct children of `parent`, with their command line.
pub fn children_of(parent: u32) -> Vec<(u32, Vec<String>)> {
    let Ok(all) = procfs::process::all_processes() else {
        return Vec::new();
    };
    all.flatten()
        .filter(|p| p.stat().is_ok_and(|s| s.ppid == parent as i32))
        .map(|p| (p.pid as u32, p.cmdline().unwrap_or_default()))
        .collect()
}

/// User + system CPU time of a process in clock ticks.
pub fn cpu_ticks(pid: u32) -> Option<u64> {
    let stat = procfs::process::Process::new(pid as i32)
        .ok()?
        .stat()
        .ok()?;
    Some(stat.utime + stat.stime)
}

/// Whether process `pid` exists and is not a zombie.
pub fn alive(pid: u32) -> bool {
    procfs::process::Process::new(pid as i32)
        .and_then(|p| p.stat())
        .is_ok_and(|s| s.state != 'Z')
}

/// A TCP port on 127.0.0.1 that nothing listens on right now.
pub fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// A TCP endpoint on 127.0.0.1 that nothing listens on right now.
pub fn free_endpoint() -> String {
    format!("tcp/127.0.0.1:{}", free_port())
}

pub fn spawn(args: &[&str]) -> Child {
    let mut cmd = swarm();
    cmd.args(args);
    spawn_piped(cmd)
}

/// Starts `cmd` with no stdin, its stdout and stderr piped (for [`finish`]) and no
/// `RUST_LOG` of the test's.
pub fn spawn_piped(mut cmd: Command) -> Child {
    cmd.env_remove("RUST_LOG")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits for `child` at most `limit`; kills it and fails if it is still running then.
pub fn finish(mut child: Child, limit: Duration, what: &str) -> (Option<i32>, String) {
    let deadline = Instant::now() + limit;
    while Instant::now() < deadline {
        if child.try_wait().unwrap().is_some() {
            let out = child.wait_with_output().unwrap();
            return (
                out.status.code(),
                String::from_utf8_lossy(&out.stderr).into_owned(),
            );
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let _ = child.kill();
    panic!("{what} still running after {limit:?}");
}

/// The value after `name` in a command line.
pub fn flag<'a>(args: &'a [String], name: &str) -> Option<&'a String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
}

/// The run id of a spawned process, from the run spec its command line names.
pub fn spec_run_id(args: &[String]) -> String {
    let path = flag(args, "--spec").expect("a process is started with --spec");
    let spec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).expect("the spec is readable"))
            .expect("the spec is JSON");
    spec["run"]
        .as_str()
        .expect("the spec names its run")
        .to_string()
}

/// Waits until the run writing to `out` has written `bytes` of trace (it is ticking);
/// fails after a minute.
pub fn wait_for_trace(out: &Path, bytes: u64) {
    let start = Instant::now();
    while std::fs::metadata(out.join("trace.csv")).map_or(0, |m| m.len()) < bytes {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the run never started ticking"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// The rows of a run's `trace.csv`, without the header.
pub fn trace_rows(dir: &Path) -> Vec<csv::StringRecord> {
    csv::Reader::from_path(dir.join("trace.csv"))
        .expect("the run wrote a trace")
        .records()
        .map(|r| r.expect("a trace row"))
        .collect()
}

/// An example binary (`examples/<name>.rs`), which `cargo test` builds next to the tests.
pub fn example(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    let dir = exe
        .parent()
        .and_then(Path::parent)
        .expect("target/<profile>");
    let path = dir.join("examples").join(name);
    assert!(path.exists(), "{path:?} was not built");
    path
}

/// The run id of the run behind `launcher` (from its first child's spec).
pub fn run_id(launcher: &Child) -> String {
    let (_, args) = children_of(launcher.id())
        .into_iter()
        .next()
        .expect("a child");
    spec_run_id(&args)
}

/// Waits until the run behind `launcher` is ticking (its trace grows), then SIGKILLs the
/// process of robot `robot`; returns the run id.
pub fn kill_robot_once_ticking(launcher: &Child, out: &Path, robot: u32) -> String {
    wait_for_trace(out, 100_000);
    assert_shm_present(&run_id(launcher));
    let index = robot.to_string();
    let victim = children_of(launcher.id())
        .into_iter()
        .find(|(_, a)| {
            a.get(1).map(String::as_str) == Some("robot") && flag(a, "--robot") == Some(&index)
        })
        .unwrap_or_else(|| panic!("no process of robot {robot}"))
        .0;
    send_signal(victim, libc::SIGKILL);
    run_id(launcher)
}

/// The credential file the run in `out` wrote for its robots' host of share `share`, once
/// it is there (the run writes it just after it starts).
pub fn credential(out: &Path, share: usize) -> String {
    let file = out.join("credentials").join(format!("host-{share}"));
    let started = Instant::now();
    while !file.exists() {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "the run never wrote {}",
            file.display()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    // Written by create-then-write: wait until the line is complete.
    while !std::fs::read_to_string(&file).is_ok_and(|t| t.ends_with('\n')) {
        std::thread::sleep(Duration::from_millis(20));
    }
    file.display().to_string()
}

/// The last tick the live view at `base` (`http://ADDR`) has: its curves' last point.
pub fn live_tick(base: &str) -> Option<u64> {
    let mut r = ureq::get(&format!("{base}/points")).call().ok()?;
    let all: serde_json::Value = serde_json::from_str(&r.body_mut().read_to_string().ok()?).ok()?;
    all["points"].as_array()?.last()?["tick"].as_u64()
}

/// Waits (at most a minute) until the live view at `base` has passed tick `tick`.
pub fn wait_for_live_tick(base: &str, tick: u64) {
    let deadline = Instant::now() + Duration::from_secs(60);
    while live_tick(base).is_none_or(|t| t < tick) {
        assert!(
            Instant::now() < deadline,
            "the live view never reached tick {tick}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Posts `body` as `content_type` (with `origin`, if any) to `path` of the view at `base`:
/// the status and the answer.
pub fn post_to_view(
    base: &str,
    path: &str,
    body: &str,
    content_type: &str,
    origin: Option<&str>,
) -> (u16, String) {
    let mut request = ureq::post(&format!("{base}{path}"))
        .config()
        .http_status_as_error(false)
        .build()
        .header("content-type", content_type);
    if let Some(origin) = origin {
        request = request.header("origin", origin);
    }
    let mut r = request.send(body).expect("the view answers");
    (r.status().as_u16(), r.body_mut().read_to_string().unwrap())
}

/// `path` of `swarm view DIR` (`/layout.json`, `/points`) as JSON: starts the view on a
/// free port, asks until it answers (at most 30 s), and stops it.
pub fn replayed_json(dir: &Path, path: &str) -> serde_json::Value {
    let addr = format!("127.0.0.1:{}", free_port());
    let mut view = spawn(&[
        "view",
        dir.to_str().unwrap(),
        "--addr",
        &addr,
        "--for-seconds",
        "60",
    ]);
    let deadline = Instant::now() + Duration::from_secs(30);
    let answer = loop {
        if let Ok(mut r) = ureq::get(&format!("http://{addr}{path}")).call() {
            break serde_json::from_str(&r.body_mut().read_to_string().unwrap()).unwrap();
        }
        assert!(Instant::now() < deadline, "swarm view never answered");
        std::thread::sleep(Duration::from_millis(50));
    };
    view.kill().unwrap();
    view.wait().unwrap();
    answer
}

/// `swarm host` for robots 23..44 of the run in `out` listening on `endpoint`, as host
/// `name`, with the credential that run wrote.
pub fn spawn_host(endpoint: &str, out: &Path, name: &str) -> Child {
    spawn(&[
        "host",
        "--quiet",
        "--connect",
        endpoint,
        "--robots",
        "23..44",
        "--credential",
        &credential(out, 0),
        "--name",
        name,
    ])
}

/// The venv's python, made once per test binary (and under a file lock across binaries).
pub fn venv_python() -> &'static Path {
    static PYTHON: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    PYTHON.get_or_init(|| {
        let lock =
            std::fs::File::create(Path::new(env!("CARGO_MANIFEST_DIR")).join("target/python.lock"))
                .unwrap();
        rustix::fs::flock(&lock, rustix::fs::FlockOperation::LockExclusive).unwrap();
        let out =
            Command::new(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/python-venv.sh"))
                .output()
                .expect("scripts/python-venv.sh runs");
        assert!(
            out.status.success(),
            "making the Python robot's venv (python3 -m venv, pip install) failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        PathBuf::from(String::from_utf8(out.stdout).unwrap().trim())
    })
}
