//! Faults found by trying to break a run as a user, a terminal, a shared machine and a
//! second user would: real processes, real signals, concurrent runs. Assertions are on
//! state (exit codes, processes gone, files complete, report fields), never on wall time.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Child, Stdio};
use std::time::{Duration, Instant};

use common::*;

/// These tests run one at a time: `swarm clean` (which two of them call) takes any run
/// without a live process for dead, including another test's run that is just starting.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn one_at_a_time() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// ring10's text with `robots` robots and cells deepened so they fit.
fn ring10_with(robots: u32) -> String {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/config/scenarios/ring10.toml"
    ))
    .unwrap();
    let depth = 0.2 * f64::from(robots) / 45.0;
    text.replace("robots = 45\n", &format!("robots = {robots}\n"))
        .replace("length = 0.2\n", &format!("length = {depth}\n"))
}

/// Waits until `path` exists (a run's spec or trace), failing after a minute.
fn wait_for(path: &Path) {
    let start = Instant::now();
    while !path.exists() {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{path:?} never appeared"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Waits until the run in `out` is ticking (its trace grows past its first rows).
fn wait_until_ticking(out: &Path) {
    wait_for_trace(out, 20_000);
}

/// Every process whose command line names the spec of the run in `out`.
fn processes_of_run(out: &Path) -> Vec<u32> {
    let spec = out.join("spec.json").display().to_string();
    procfs::process::all_processes()
        .map(|all| {
            all.flatten()
                .filter(|p| p.cmdline().is_ok_and(|c| c.contains(&spec)))
                .filter(|p| p.stat().is_ok_and(|s| s.state != 'Z'))
                .map(|p| p.pid as u32)
                .collect()
        })
        .unwrap_or_default()
}

fn run_id_of(out: &Path) -> String {
    let spec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("spec.json")).unwrap()).unwrap();
    spec["run"].as_str().unwrap().to_string()
}

/// Kills a launcher (and so, by their parent-death signal, its run) when a test ends
/// early: a failed assertion must not leave a million-tick run behind.
struct KillOnDrop(u32);

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        if alive(self.0) {
            send_signal(self.0, libc::SIGKILL);
        }
    }
}

fn launch(args: &[&str], out: &Path) -> Child {
    swarm()
        .args(args)
        .arg("--quiet")
        .arg("--out")
        .arg(out)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// A default run of a million ticks, ticking: its launcher (killed if the test ends
/// early), its output, its run id and every process it started.
struct TickingRun {
    launcher: Child,
    _reap_launcher: KillOnDrop,
    out: PathBuf,
    run: String,
    children: Vec<u32>,
}

fn ticking_run(tmp: &tempfile::TempDir, name: &str) -> TickingRun {
    let out = out_dir(tmp, name);
    let launcher = launch(&["run", "--ticks", "1000000"], &out);
    let reap = KillOnDrop(launcher.id());
    wait_until_ticking(&out);
    let run = run_id_of(&out);
    let children = processes_of_run(&out);
    TickingRun {
        launcher,
        _reap_launcher: reap,
        out,
        run,
        children,
    }
}

/// Waits for `run`'s launcher, stopped by `signal`: its exit code is `128 + signal`, the
/// report is partial and names the signal, and no process or shared memory is left.
/// Returns the launcher's stderr.
fn assert_ended_by_signal(run: TickingRun, signal: i32) -> String {
    let (code, stderr) = finish(run.launcher, Duration::from_secs(60), "swarm run");
    assert_eq!(code, Some(128 + signal), "{stderr}");
    let r = report(&run.out);
    assert_eq!(r["complete"], false);
    assert!(
        r["failure"]
            .as_str()
            .unwrap()
            .contains(&format!("signal {signal}")),
        "{r}"
    );
    assert!(
        run.children.iter().all(|p| !alive(*p)),
        "a process outlived the run"
    );
    assert!(shm_files_of(&run.run).is_empty());
    stderr
}

#[test]
fn changing_the_scenario_file_while_a_run_starts_changes_nothing_in_it() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let scenario = tmp.path().join("mine.toml");
    std::fs::write(&scenario, ring10_with(45)).unwrap();
    let out = out_dir(&tmp, "run");
    let launcher = launch(
        &[
            "run",
            "--scenario",
            scenario.to_str().unwrap(),
            "--ticks",
            "2000",
        ],
        &out,
    );
    let _reap_launcher = KillOnDrop(launcher.id());
    // The launcher has read the scenario once it wrote the spec; from then on the file is
    // anyone's. Every process (and a robot restarted later) reads the spec instead.
    wait_for(&out.join("spec.json"));
    std::fs::write(&scenario, "this is not a scenario").unwrap();
    let (code, stderr) = finish(launcher, Duration::from_secs(120), "swarm run");
    assert_eq!(code, Some(0), "{stderr}");
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert_eq!(r["robot_processes"], 45);
    assert_eq!(r["lost"], 0);
}

#[test]
fn two_runs_on_one_output_directory_one_runs_and_the_other_exits_2() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "shared");
    let a = launch(&["run", "--seed", "1"], &out);
    let _reap_a = KillOnDrop(a.id());
    let b = launch(&["run", "--seed", "2"], &out);
    let _reap_b = KillOnDrop(b.id());
    let (code_a, err_a) = finish(a, Duration::from_secs(120), "run a");
    let (code_b, err_b) = finish(b, Duration::from_secs(120), "run b");
    let mut codes = [code_a, code_b];
    codes.sort();
    assert_eq!(codes, [Some(0), Some(2)], "{err_a}\n{err_b}");
    let loser = if code_a == Some(2) { &err_a } else { &err_b };
    assert!(loser.contains(out.to_str().unwrap()), "{loser}");
    // The trace is the winner's alone: byte-identical to its seed's recorded trace.
    let seed = report(&out)["seed"].as_u64().unwrap();
    let recorded = include_str!("golden/traces.sha256");
    let want = recorded
        .lines()
        .find(|l| l.ends_with(&format!("  ring10-seed{seed}")))
        .and_then(|l| l.split_whitespace().next())
        .unwrap();
    let got = std::process::Command::new("sha256sum")
        .arg(out.join("trace.csv"))
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&got.stdout).starts_with(want));
}

#[test]
fn clean_dry_run_lists_a_dead_runs_files_and_removes_none() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "dead");
    let mut launcher = launch(&["run", "--ticks", "1000000"], &out);
    let _reap_launcher = KillOnDrop(launcher.id());
    wait_until_ticking(&out);
    let run = run_id_of(&out);
    assert_shm_present(&run);
    launcher.kill().unwrap();
    launcher.wait().unwrap();
    let start = Instant::now();
    while !processes_of_run(&out).is_empty() {
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "orphans survived"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let before = shm_files_of(&run);
    let dry = run_ok(&["clean", "--dry-run"]);
    let listed = String::from_utf8_lossy(&dry.stdout);
    assert!(
        listed.contains(&format!("run {run}")) && listed.contains("would be removed"),
        "{listed}"
    );
    assert_eq!(shm_files_of(&run), before, "--dry-run removed files");
    run_ok(&["clean"]);
    assert!(shm_files_of(&run).is_empty());
}

/// Every file of `run` under `/dev/shm`, counted inside its directories too.
fn shm_file_count(run: &str) -> usize {
    shm_files_of(run)
        .iter()
        .map(|p| swarm_transport::cleanup::files_under(p))
        .sum()
}

#[test]
fn clean_removes_and_counts_every_file_of_a_run_whose_every_process_was_sigkilled() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let TickingRun {
        mut launcher,
        _reap_launcher,
        out,
        run,
        children: mut everyone,
    } = ticking_run(&tmp, "all_killed");
    everyone.push(launcher.id());
    assert!(
        everyone.len() >= 49,
        "launcher, world, monitor, shard, spawner and 45 robots"
    );
    // Stopped first, so that no robot sees its shard die and cleans up after itself
    // before its own SIGKILL arrives.
    for signal in [libc::SIGSTOP, libc::SIGKILL] {
        for pid in &everyone {
            send_signal(*pid, signal);
        }
    }
    launcher.wait().unwrap();
    let start = Instant::now();
    while !processes_of_run(&out).is_empty() {
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "a process survived SIGKILL"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let dry = String::from_utf8_lossy(&run_ok(&["clean", "--dry-run"]).stdout).into_owned();
    let files = shm_file_count(&run);
    assert!(
        files > 100,
        "a killed swarm of 45 leaves its segments and its nodes' files: {files}"
    );
    assert!(
        dry.contains(&format!("run {run}: {files} files, 0 live and ")),
        "--dry-run counts the files inside the run's directories: {dry}"
    );
    let dead: usize = dry
        .split(&format!("run {run}: {files} files, 0 live and "))
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap();
    // World, monitor and shard; the built-in robots of a lockstep run make no node.
    assert!(
        dead >= 3,
        "the swarm's processes died without cleaning up: {dry}"
    );
    let clean = String::from_utf8_lossy(&run_ok(&["clean"]).stdout).into_owned();
    assert!(
        clean.contains(&format!("run {run}: removed {files} files\n")),
        "{clean}"
    );
    assert!(
        shm_files_of(&run).is_empty(),
        "left: {:?}",
        shm_files_of(&run)
    );
}

#[test]
fn sighup_from_a_closed_terminal_ends_a_run_like_sigterm() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let run = ticking_run(&tmp, "hup");
    assert!(run.children.len() >= 45);
    send_signal(run.launcher.id(), libc::SIGHUP);
    let out = run.out.clone();
    assert_ended_by_signal(run, libc::SIGHUP);
    assert!(out.join("processes.json").exists());
}

#[test]
fn sigterm_to_every_process_of_a_run_at_once_ends_it_as_interrupted_with_no_robot_reported_lost() {
    // What `pkill swarm` or a service manager stopping its control group does: the
    // launcher first, then every other process, all within a moment.
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let run = ticking_run(&tmp, "all_terminated");
    assert!(
        run.children.len() >= 49,
        "world, monitor, shard, spawner and 45 robots"
    );
    send_signal(run.launcher.id(), libc::SIGTERM);
    for pid in &run.children {
        send_signal(*pid, libc::SIGTERM);
    }
    let stderr = assert_ended_by_signal(run, libc::SIGTERM);
    assert!(
        !stderr.contains("the run goes on") && !stderr.contains("that robot"),
        "robots stopped with the run were reported lost one by one:\n{stderr}"
    );
}

/// `swarm run ARGS` with a `/dev/shm` of its own of `size` (a tmpfs in a mount namespace,
/// as a container has); `None` where mount namespaces are not allowed.
fn run_with_shm_of(size: &str, args: &[&str]) -> Option<std::process::Output> {
    let allowed = std::process::Command::new("unshare")
        .args(["-m", "true"])
        .status()
        .is_ok_and(|s| s.success());
    if !allowed {
        cannot_run_here("unshare -m is not allowed here");
        return None;
    }
    let script = format!("mount -t tmpfs -o size={size} tmpfs /dev/shm && exec \"$0\" \"$@\"");
    let output = std::process::Command::new("unshare")
        .args(["-m", "sh", "-c", &script])
        .arg(swarm_bin())
        .args(args)
        .env_remove("RUST_LOG")
        .output()
        .unwrap();
    Some(output)
}

#[test]
fn a_dev_shm_too_small_for_the_swarm_is_refused_before_anything_starts_and_one_that_fills_up_is_named()
 {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    // 45 robots take about 0.33 MiB; at least 0.19 MiB by the launcher's bound.
    let out = out_dir(&tmp, "shm_tiny");
    let out_arg = out.to_str().unwrap();
    let Some(refused) = run_with_shm_of("128K", &["run", "--quiet", "--out", out_arg]) else {
        return;
    };
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("at least 0.2 MiB of /dev/shm")
            && stderr.contains("0.1 MiB free of 0.1 MiB")
            && stderr.contains("--shm-size"),
        "{stderr}"
    );
    assert!(
        !out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(),
        "a refused run wrote to its --out"
    );
    // Room for the bound but not for the swarm: the run fails as it starts and says why.
    let out = out_dir(&tmp, "shm_small");
    let out_arg = out.to_str().unwrap();
    let failed = run_with_shm_of("256K", &["run", "--quiet", "--out", out_arg]).unwrap();
    let stderr = String::from_utf8_lossy(&failed.stderr);
    assert_eq!(failed.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("/dev/shm is nearly full"), "{stderr}");
    let r = report(&out);
    assert_eq!(r["complete"], false);
    assert!(
        r["failure"]
            .as_str()
            .unwrap()
            .contains("/dev/shm is nearly full"),
        "{r}"
    );
}

#[test]
fn a_closed_stdout_and_stderr_change_neither_the_run_nor_its_exit_code() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "pipes");
    // Not quiet: the launcher logs and prints its summary into pipes nobody reads.
    let mut child = swarm()
        .args(["run", "--out"])
        .arg(&out)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    drop(child.stderr.take());
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        assert!(start.elapsed() < Duration::from_secs(120), "run hangs");
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(status.code(), Some(0));
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
}

/// A scenario file of `robots` robots in `dir`.
fn big_scenario(dir: &Path, robots: u32) -> PathBuf {
    let path = dir.join(format!("ring10-{robots}.toml"));
    std::fs::write(&path, ring10_with(robots)).unwrap();
    path
}

#[test]
fn ctrl_c_while_robots_are_being_started_ends_the_run_as_interrupted() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let scenario = big_scenario(tmp.path(), 400);
    let out = out_dir(&tmp, "early");
    let launcher = launch(&["run", "--scenario", scenario.to_str().unwrap()], &out);
    let _reap_launcher = KillOnDrop(launcher.id());
    // Once the spec is written the launcher starts spawning; interrupt it among the robots.
    wait_for(&out.join("spec.json"));
    let run = run_id_of(&out);
    std::thread::sleep(Duration::from_millis(150));
    send_signal(launcher.id(), libc::SIGINT);
    let (code, stderr) = finish(launcher, Duration::from_secs(60), "swarm run");
    assert_eq!(code, Some(130), "{stderr}");
    assert!(
        processes_of_run(&out).is_empty(),
        "processes outlived the run"
    );
    assert!(shm_files_of(&run).is_empty());
}

#[test]
fn killing_the_launcher_at_any_moment_of_the_spawn_leaves_no_robot_behind() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let scenario = big_scenario(tmp.path(), 300);
    for (i, after_ms) in [0u64, 40, 80, 120, 160, 200, 300].into_iter().enumerate() {
        let out = out_dir(&tmp, &format!("kill{i}"));
        let mut launcher = launch(&["run", "--scenario", scenario.to_str().unwrap()], &out);
        let _reap_launcher = KillOnDrop(launcher.id());
        wait_for(&out.join("spec.json"));
        std::thread::sleep(Duration::from_millis(after_ms));
        launcher.kill().unwrap();
        launcher.wait().unwrap();
        let start = Instant::now();
        loop {
            let left = processes_of_run(&out);
            if left.is_empty() {
                break;
            }
            assert!(
                start.elapsed() < Duration::from_secs(10),
                "{} processes outlived a launcher killed {after_ms} ms into the spawn",
                left.len()
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }
    run_ok(&["clean"]);
}

/// A tmpfs of `size` at a fresh directory under `tmp`, or why there cannot be one here.
fn small_disk(tmp: &Path, size: &str) -> Result<PathBuf, String> {
    let dir = tmp.join("disk");
    std::fs::create_dir_all(&dir).unwrap();
    let out = std::process::Command::new("mount")
        .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
        .arg(&dir)
        .output()
        .map_err(|e| format!("mount: {e}"))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).trim().to_string());
    }
    Ok(dir)
}

fn unmount(dir: &Path) {
    let _ = std::process::Command::new("umount").arg(dir).status();
}

#[test]
fn a_full_disk_costs_the_figures_first_and_leaves_no_torn_file() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let disk = match small_disk(tmp.path(), "200k") {
        Ok(d) => d,
        Err(why) => {
            cannot_run_here(&format!("this machine gives no tmpfs to the tests ({why})"));
            return;
        }
    };
    let result = std::panic::catch_unwind(|| {
        for (name, extra) in [("no-trace", &["--no-trace"][..]), ("trace", &[][..])] {
            let out = disk.join(name);
            let mut args = vec!["run"];
            args.extend_from_slice(extra);
            let launcher = launch(&args, &out);
            let _reap = KillOnDrop(launcher.id());
            let (code, stderr) = finish(launcher, Duration::from_secs(120), "swarm run");
            // The report is there, whole, whatever else did not fit.
            let r = report(&out);
            let names: Vec<String> = std::fs::read_dir(&out)
                .unwrap()
                .flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect();
            assert!(
                !names.iter().any(|n| n.ends_with(".tmp")),
                "{name}: a temporary file was left: {names:?}"
            );
            if name == "trace" {
                let trace = std::fs::read(out.join("trace.csv")).unwrap();
                assert_eq!(trace.last(), Some(&b'\n'), "the trace ends mid-row");
                assert_eq!(code, Some(1), "{stderr}");
                assert!(
                    r["failure"].as_str().unwrap_or("").contains("trace.csv"),
                    "{r}"
                );
            } else if code != Some(0) {
                // What did not fit is named: a figure.
                assert!(
                    stderr.contains(".svg") || stderr.contains(".png"),
                    "{stderr}"
                );
            }
            let _ = std::fs::remove_dir_all(&out);
        }
        // A disk with no room left even for the spec: a failure (exit 1), not bad input.
        let out = disk.join("full");
        std::fs::create_dir(&out).unwrap();
        let mut filler = std::fs::File::create(disk.join("filler")).unwrap();
        while std::io::Write::write_all(&mut filler, &[0u8; 4096]).is_ok() {}
        drop(filler);
        let launcher = launch(&["run"], &out);
        let (code, stderr) = finish(launcher, Duration::from_secs(60), "swarm run");
        assert_eq!(code, Some(1), "{stderr}");
        assert!(stderr.contains("the file system is full"), "{stderr}");
        assert!(!out.join("spec.json").exists(), "a torn spec was left");
    });
    unmount(&disk);
    if let Err(panic) = result {
        std::panic::resume_unwind(panic);
    }
}

/// `swarm` with a resource limit set in the child only (as `ulimit` would in a shell).
fn swarm_with_limit(resource: rustix::process::Resource, value: u64) -> std::process::Command {
    use std::os::unix::process::CommandExt;
    let mut cmd = swarm();
    // SAFETY: setrlimit is a plain system call, safe between fork and exec.
    unsafe {
        cmd.pre_exec(move || {
            let limit = rustix::process::Rlimit {
                current: Some(value),
                maximum: Some(value),
            };
            rustix::process::setrlimit(resource, limit).map_err(std::io::Error::from)
        });
    }
    cmd
}

#[test]
fn a_too_low_open_file_limit_is_refused_before_anything_starts() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "fd");
    let before = swarm_files_in_shm();
    let result = swarm_with_limit(rustix::process::Resource::Nofile, 64)
        .args(["run", "--quiet", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("RLIMIT_NOFILE") && stderr.contains("ulimit -n"),
        "{stderr}"
    );
    assert!(!out.exists());
    assert_eq!(swarm_files_in_shm(), before, "shared memory was created");
}

#[test]
fn a_low_open_file_limit_splits_the_swarm_into_even_shards() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "even");
    // 1,024 files leave room for 48 robots per shard: 49 robots are two shards of 25 and
    // 24, not 48 and 1.
    let result = swarm_with_limit(rustix::process::Resource::Nofile, 1024)
        .args([
            "run",
            "--quiet",
            "--robots",
            "49",
            "--keep-density",
            "--ticks",
            "5",
            "--no-trace",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(0), "{stderr}");
    assert_eq!(report(&out)["complete"], true);
    let processes: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("processes.json")).unwrap()).unwrap();
    assert_eq!(processes["shards"], 2, "{processes}");
    assert_eq!(processes["shard_size"], 25, "{processes}");
}

#[test]
fn the_process_limit_counts_this_users_tasks_and_not_for_root() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "nproc");
    // 48 processes under a limit of 60: the machine's other processes do not count, and
    // for root (which the kernel does not limit) nothing does.
    let result = swarm_with_limit(rustix::process::Resource::Nproc, 60)
        .args(["run", "--quiet", "--ticks", "50", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    if rustix::process::getuid().is_root() {
        assert_eq!(result.status.code(), Some(0), "{stderr}");
        assert_eq!(report(&out)["complete"], true);
    } else {
        // An unprivileged user with other tasks running may really not fit; then the
        // message says how many this user runs.
        assert!(
            result.status.code() == Some(0) || stderr.contains("this user already runs"),
            "{stderr}"
        );
    }
}

/// Entries of any run in /dev/shm.
fn swarm_files_in_shm() -> usize {
    std::fs::read_dir("/dev/shm")
        .map(|d| {
            d.flatten()
                .filter(|e| e.file_name().to_string_lossy().starts_with("swarm_"))
                .count()
        })
        .unwrap_or(0)
}

/// The process of the run in `out` whose command line ends with `tail` (`["world"]` is
/// matched as the subcommand; `["--robot", "3"]` as the last arguments).
fn process_of_run(out: &Path, role: &[&str]) -> u32 {
    let spec = out.join("spec.json").display().to_string();
    let all = procfs::process::all_processes().unwrap();
    all.flatten()
        .find(|p| {
            p.cmdline().is_ok_and(|c| {
                c.contains(&spec)
                    && if role.len() == 1 {
                        c.get(1).map(String::as_str) == Some(role[0])
                    } else {
                        c.ends_with(&role.iter().map(|s| s.to_string()).collect::<Vec<_>>())
                    }
            })
        })
        .map(|p| p.pid as u32)
        .unwrap_or_else(|| panic!("no process {role:?} in the run"))
}

fn trace_len(out: &Path) -> u64 {
    std::fs::metadata(out.join("trace.csv")).map_or(0, |m| m.len())
}

#[test]
fn a_stopped_robot_is_stood_in_for_counted_late_and_the_run_completes() {
    let _serial = one_at_a_time();
    for (window, ticks) in [("1", "20000"), ("16", "80000")] {
        let tmp = tempfile::tempdir().unwrap();
        let out = out_dir(&tmp, "stopped-robot");
        let launcher = launch(
            &[
                "run",
                "--ticks",
                ticks,
                "--window",
                window,
                "--deadline",
                "0.5",
            ],
            &out,
        );
        let _reap_launcher = KillOnDrop(launcher.id());
        wait_until_ticking(&out);
        let run = run_id_of(&out);
        let robot = process_of_run(&out, &["--robot", "3"]);
        send_signal(robot, libc::SIGSTOP);
        // The run goes on without it: the trace grows by hundreds of ticks while the robot
        // is stopped (before this fix it stopped growing until SIGCONT).
        let stopped_at = trace_len(&out);
        let start = Instant::now();
        while trace_len(&out) < stopped_at + 300_000 {
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "window {window}: the run stalled behind a stopped robot"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
        send_signal(robot, libc::SIGCONT);
        let (code, stderr) = finish(launcher, Duration::from_secs(120), "swarm run");
        assert_eq!(code, Some(0), "window {window}: {stderr}");
        assert!(
            stderr.contains("robot 3 has not answered tick"),
            "window {window}: no warning names the robot: {stderr}"
        );
        let r = report(&out);
        assert_eq!(r["complete"], true);
        let robot_said: Vec<&str> = stderr.lines().filter(|l| l.contains("robot 3:")).collect();
        assert_eq!(
            r["lost"], 0,
            "a late robot is not a lost one; it said {robot_said:#?}; report: {r}"
        );
        let late = r["late"].as_u64().unwrap();
        assert!(late > 0, "{r}");
        // It answers again once continued (in lockstep it catches up on samples its shard
        // held until it had subscribed): stood in for far fewer ticks than the run has.
        assert!(
            late * 4 < r["ticks"].as_u64().unwrap(),
            "window {window}: robot 3 did not answer after SIGCONT: {r}"
        );
        let late_robots = r["late_robots"].as_array().unwrap();
        assert_eq!(late_robots.len(), 1, "{r}");
        assert_eq!(late_robots[0]["robot"], 3);
        assert_eq!(late_robots[0]["late_ticks"].as_u64(), Some(late));
        // Every other (tick, robot) has the robot's own estimate.
        let robots = r["robots"].as_u64().unwrap();
        assert_eq!(
            r["estimates_received"].as_u64().unwrap() + late,
            robots * r["ticks"].as_u64().unwrap()
        );
        assert!(
            processes_of_run(&out).is_empty(),
            "a process outlived the run"
        );
        assert!(shm_files_of(&run).is_empty());
    }
}

#[test]
fn a_stopped_world_monitor_or_shard_ends_the_run_with_exit_1_naming_it() {
    let _serial = one_at_a_time();
    for (role, name) in [
        (&["world"][..], "world"),
        (&["monitor"][..], "monitor"),
        (&["--shard", "0"][..], "shard 0"),
    ] {
        let tmp = tempfile::tempdir().unwrap();
        let out = out_dir(&tmp, "stopped-role");
        let launcher = launch(
            &[
                "run",
                "--ticks",
                "1000000",
                "--deadline",
                "0.5",
                "--window",
                "4",
            ],
            &out,
        );
        let _reap_launcher = KillOnDrop(launcher.id());
        wait_until_ticking(&out);
        let run = run_id_of(&out);
        let children = processes_of_run(&out);
        let stalled = process_of_run(&out, role);
        send_signal(stalled, libc::SIGSTOP);
        // Never continued: the run must end by itself.
        let (code, stderr) = finish(launcher, Duration::from_secs(120), "swarm run");
        assert_eq!(code, Some(1), "{name}: {stderr}");
        let r = report(&out);
        assert_eq!(r["complete"], false, "{name}");
        let failure = r["failure"].as_str().unwrap();
        assert!(
            failure.starts_with(&format!("{name} stalled")),
            "{name}: {failure}"
        );
        assert!(r["ticks_completed"].as_u64().unwrap() > 0);
        assert!(
            children.iter().all(|p| !alive(*p)),
            "{name}: a process outlived the run"
        );
        assert!(shm_files_of(&run).is_empty(), "{name}");
    }
}

fn state_of(pid: u32) -> Option<char> {
    procfs::process::Process::new(pid as i32)
        .and_then(|p| p.stat())
        .ok()
        .map(|s| s.state)
}

#[test]
fn ctrl_z_suspends_the_whole_run_and_fg_continues_it_without_a_missed_deadline() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "suspend");
    let launcher = launch(&["run", "--ticks", "20000", "--deadline", "0.5"], &out);
    let _reap_launcher = KillOnDrop(launcher.id());
    wait_until_ticking(&out);
    let children = processes_of_run(&out);
    send_signal(launcher.id(), libc::SIGTSTP);
    let start = Instant::now();
    // The launcher stops its children first, then itself.
    let run_and_launcher: Vec<_> = children.iter().copied().chain([launcher.id()]).collect();
    while !run_and_launcher.iter().all(|p| state_of(*p) == Some('T')) {
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "Ctrl-Z did not stop every process of the run and the launcher: {:?}",
            run_and_launcher
                .iter()
                .map(|p| (*p, state_of(*p)))
                .collect::<Vec<_>>()
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    let paused_at = trace_len(&out);
    // Far longer than every deadline of the run (0.5 s for robots, 1.5 s for the others).
    std::thread::sleep(Duration::from_secs(2));
    assert_eq!(
        trace_len(&out),
        paused_at,
        "the run went on while suspended"
    );
    send_signal(launcher.id(), libc::SIGCONT);
    let (code, stderr) = finish(launcher, Duration::from_secs(120), "swarm run");
    assert_eq!(code, Some(0), "{stderr}");
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert_eq!(
        (r["late"].as_u64(), r["lost"].as_u64()),
        (Some(0), Some(0)),
        "{r}"
    );
}

#[test]
fn a_stopped_launcher_does_not_stall_its_run() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "stopped-launcher");
    // Progress lines to the launcher outgrow a pipe's 64 KiB within these ticks.
    let launcher = launch(&["run", "--ticks", "8000"], &out);
    let _reap_launcher = KillOnDrop(launcher.id());
    wait_until_ticking(&out);
    let run = run_id_of(&out);
    send_signal(launcher.id(), libc::SIGSTOP);
    let start = Instant::now();
    while trace_len(&out) < 8000 * 45 * 10 {
        assert!(
            start.elapsed() < Duration::from_secs(90),
            "the run stalled behind its stopped launcher"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    send_signal(launcher.id(), libc::SIGCONT);
    let (code, stderr) = finish(launcher, Duration::from_secs(120), "swarm run");
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(report(&out)["complete"], true);
    assert!(shm_files_of(&run).is_empty());
}

#[test]
fn ctrl_c_of_an_in_process_run_leaves_a_partial_report_naming_the_signal() {
    let tmp = tempfile::tempdir().unwrap();
    for (signal, name) in [(libc::SIGINT, "int"), (libc::SIGTERM, "term")] {
        let out = out_dir(&tmp, name);
        let launcher = launch(
            &["run", "--in-process", "--ticks", "2000000", "--no-trace"],
            &out,
        );
        wait_for(&out.join("spec.json"));
        std::thread::sleep(Duration::from_millis(500));
        send_signal(launcher.id(), signal);
        let (code, stderr) = finish(launcher, Duration::from_secs(60), "swarm run --in-process");
        assert_eq!(code, Some(128 + signal), "{stderr}");
        let r = report(&out);
        assert_eq!(r["complete"], false, "{r}");
        let failure = r["failure"].as_str().unwrap();
        assert!(
            failure.contains(&format!("interrupted by signal {signal}")),
            "{failure}"
        );
        let done = r["ticks_completed"].as_u64().unwrap();
        assert!(done > 0 && done < 2_000_000, "{done} ticks");
        assert!(
            failure.contains(&format!("after tick {done} of 2000000")),
            "{failure}"
        );
    }
}

#[test]
fn a_robot_late_while_dev_shm_is_full_is_counted_and_the_run_goes_on() {
    let _serial = one_at_a_time();
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "full_shm");
    // In a mount namespace of its own with an 8 MiB /dev/shm: fill it once the run ticks,
    // then stop robot 2 for 4 s, or for twice the deadline in effect and 2 s where the
    // machine's load has stretched the 0.5 s (`swarm_wire::deadline`); it comes back
    // needing a collision service (a lockstep robot in step gets its bits with its wake-up)
    // that cannot be made.
    let script = format!(
        "mount -t tmpfs -o size=8m tmpfs /dev/shm || exit 97
         \"$0\" run --quiet --ticks 30000 --deadline 0.5 --out {out} &
         launcher=$!
         while [ ! -s {out}/trace.csv ]; do sleep 0.05; done
         sleep 0.5
         dd if=/dev/zero of=/dev/shm/filler bs=64k 2>/dev/null
         robot=$(pgrep -f -- '--spec {out}/spec.json --robot 2$')
         stop=$(awk -v cores=$(nproc) '{{f = $1 / cores; if (f < 1) f = 1; s = 2 * 0.5 * f + 2; if (s < 4) s = 4; print s}}' /proc/loadavg)
         kill -STOP $robot; sleep $stop; kill -CONT $robot
         wait $launcher",
        out = out.display()
    );
    let allowed = std::process::Command::new("unshare")
        .args(["-m", "true"])
        .status()
        .is_ok_and(|s| s.success());
    if !allowed {
        cannot_run_here("unshare -m is not allowed here");
        return;
    }
    let run = std::process::Command::new("unshare")
        .args(["-m", "sh", "-c", &script])
        .arg(swarm_bin())
        .env_remove("RUST_LOG")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("robot 2 gets no observations while its collision service cannot be made"),
        "{stderr}"
    );
    let r = report(&out);
    assert_eq!(r["complete"], true, "{r}");
    let late: Vec<u64> = r["late_robots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["robot"].as_u64().unwrap())
        .collect();
    assert_eq!(late, [2], "{r}");
    assert!(r["late"].as_u64().unwrap() > 0, "{r}");
    // Only robot 2 misses estimates (late, then lost when it gives up on its shard).
    for m in r["missing_robots"].as_array().unwrap() {
        assert_eq!(m["robot"], 2, "{r}");
    }
}
