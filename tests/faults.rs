//! Faults with real processes and real signals: nothing hangs, nothing is left behind.

mod common;

use std::collections::HashMap;
use std::path::Path;
use std::process::Child;
use std::time::{Duration, Instant};

use common::*;

/// Starts a long static10 run and waits until it is ticking; returns the launcher and the
/// pid of the child whose role is `role` (`world`, `monitor`, ...).
fn start_long_run(out: &Path, robots: &str) -> Child {
    start_long_run_with(out, robots, &[])
}

fn start_long_run_with(out: &Path, robots: &str, extra: &[&str]) -> Child {
    let launcher = swarm()
        .args([
            "run",
            "--scenario",
            "static10",
            "--robots",
            robots,
            "--ticks",
            "1000000",
            "--quiet",
            "--out",
        ])
        .arg(out)
        .args(extra)
        .spawn()
        .unwrap();
    wait_for_trace(out, 20_000);
    launcher
}

fn role_pid(launcher: &Child, role: &str) -> u32 {
    children_of(launcher.id())
        .into_iter()
        .find(|(_, args)| args.get(1).map(String::as_str) == Some(role))
        .unwrap_or_else(|| panic!("no {role} process"))
        .0
}

fn wait_exit(mut launcher: Child, limit: Duration) -> (Option<i32>, Duration) {
    let start = Instant::now();
    loop {
        if let Some(status) = launcher.try_wait().unwrap() {
            return (status.code(), start.elapsed());
        }
        if start.elapsed() > limit {
            let _ = launcher.kill();
            panic!("launcher still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn killing_a_core_process_ends_the_run_cleanly(role: &str) {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, role);
    let launcher = start_long_run(&out, "10");
    let run = run_id(&launcher);
    assert_shm_present(&run);
    let children: Vec<u32> = children_of(launcher.id())
        .into_iter()
        .map(|(p, _)| p)
        .collect();
    let victim = role_pid(&launcher, role);
    send_signal(victim, libc::SIGKILL);
    let (code, _) = wait_exit(launcher, Duration::from_secs(30));
    assert_eq!(
        code,
        Some(1),
        "the launcher exits non-zero when the {role} dies"
    );
    for pid in children {
        assert!(!alive(pid), "process {pid} outlived the {role}");
    }
    let r = report(&out);
    assert_eq!(r["complete"], false);
    // However the monitor died, the trace ends at a row boundary.
    let trace = std::fs::read(out.join("trace.csv")).unwrap();
    assert_eq!(trace.last(), Some(&b'\n'), "a torn last trace row");
    assert!(
        r["failure"].as_str().unwrap().contains(role),
        "{}",
        r["failure"]
    );
    assert!(
        shm_files_of(&run).is_empty(),
        "shared memory of run {run} remains"
    );
}

#[test]
fn world_sigkill_stops_every_process_and_leaves_a_partial_report() {
    killing_a_core_process_ends_the_run_cleanly("world");
}

#[test]
fn monitor_sigkill_stops_every_process_and_leaves_a_partial_report() {
    killing_a_core_process_ends_the_run_cleanly("monitor");
}

#[test]
fn launcher_sigkill_leaves_no_orphan_and_clean_removes_its_shared_memory() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "killed");
    let mut launcher = start_long_run(&out, "10");
    let run_of_launcher = run_id(&launcher);
    assert_shm_present(&run_of_launcher);
    let children: Vec<u32> = children_of(launcher.id())
        .into_iter()
        .map(|(p, _)| p)
        .collect();
    assert_eq!(
        children.len(),
        14,
        "world, monitor, shard, the robot spawner and 10 robots"
    );
    launcher.kill().unwrap();
    launcher.wait().unwrap();
    let start = Instant::now();
    while children.iter().any(|p| alive(*p)) {
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "orphans survived the launcher"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let clean = run(&["clean"]);
    assert!(clean.status.success());
    assert!(
        shm_files_of(&run_of_launcher).is_empty(),
        "swarm clean left files of run {run_of_launcher}"
    );
    // The monitor, ending with it, says why in the report.
    let r = report(&out);
    assert_eq!(r["complete"], false);
    assert!(
        r["failure"]
            .as_str()
            .is_some_and(|f| f.contains("the launcher is gone")),
        "{r}"
    );
}

#[test]
fn two_runs_at_once_with_the_same_seed_match_a_run_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let args = |out: &Path| {
        vec![
            "run".to_string(),
            "--ticks".into(),
            "150".into(),
            "--seed".into(),
            "9".into(),
            "--quiet".into(),
            "--out".into(),
            out.display().to_string(),
        ]
    };
    let alone = out_dir(&tmp, "alone");
    assert!(swarm().args(args(&alone)).status().unwrap().success());
    let (a, b) = (out_dir(&tmp, "a"), out_dir(&tmp, "b"));
    let mut first = swarm().args(args(&a)).spawn().unwrap();
    let mut second = swarm().args(args(&b)).spawn().unwrap();
    assert!(first.wait().unwrap().success() && second.wait().unwrap().success());
    let trace = |d: &Path| std::fs::read(d.join("trace.csv")).unwrap();
    assert!(trace(&a) == trace(&alone) && trace(&b) == trace(&alone));
    assert_ne!(report(&a)["run"], report(&b)["run"]);
}

#[test]
fn a_second_sigint_ends_the_launcher_at_once() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "twice");
    // A minute's grace: a launcher that waited it out for the stopped world would outlast
    // `wait_exit`'s limit below.
    let launcher = start_long_run_with(&out, "10", &["--stop-grace", "60"]);
    let children: Vec<u32> = children_of(launcher.id())
        .into_iter()
        .map(|(p, _)| p)
        .collect();
    // Stop the world so the graceful path has to wait for it.
    send_signal(role_pid(&launcher, "world"), libc::SIGSTOP);
    send_signal(launcher.id(), libc::SIGINT);
    std::thread::sleep(Duration::from_millis(200));
    send_signal(launcher.id(), libc::SIGINT);
    let (code, _) = wait_exit(launcher, Duration::from_secs(30));
    assert_eq!(code, Some(130));
    for pid in children {
        assert!(!alive(pid), "process {pid} survived");
    }
}

#[test]
fn robot_sigkill_mid_run_completes_the_run_and_counts_exactly_its_missing_estimates() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "robot");
    let ticks = 4000;
    let launcher = swarm()
        .args(["run", "--ticks", &ticks.to_string(), "--quiet", "--out"])
        .arg(&out)
        .spawn()
        .unwrap();
    let r = robot_7_killed_is_counted_lost(launcher, &out, ticks);
    let lost = r["lost"].as_u64().unwrap();
    assert_eq!(r["estimates_received"].as_u64().unwrap(), 45 * ticks - lost);
    assert_eq!(r["robot_processes"], 45);
    // The trace keeps a row for every (tick, robot); robot 7's estimate is empty from then on.
    let trace = std::fs::read_to_string(out.join("trace.csv")).unwrap();
    let empty = trace
        .lines()
        .filter(|l| l.split(',').nth(3) == Some(""))
        .count() as u64;
    assert_eq!(empty, lost);
}

/// Kills robot 7 of the run of `launcher` once it ticks, waits for the launcher, and
/// checks that the run went on without it: robot 7 missing from some tick on, every tick
/// of it from then lost, no shared memory left. Returns the report.
fn robot_7_killed_is_counted_lost(launcher: Child, out: &Path, ticks: u64) -> serde_json::Value {
    let run = kill_robot_once_ticking(&launcher, out, 7);
    let (code, _) = wait_exit(launcher, Duration::from_secs(60));
    assert_eq!(code, Some(0), "the run goes on without the robot");
    let r = report(out);
    assert_eq!(r["complete"], true);
    let missing = r["missing_robots"].as_array().unwrap();
    assert_eq!(missing.len(), 1, "{missing:?}");
    assert_eq!(missing[0]["robot"], 7);
    let first = missing[0]["first_missing_tick"].as_u64().unwrap();
    assert!(first > 1 && first <= ticks, "{first}");
    assert_eq!(
        r["lost"].as_u64().unwrap(),
        ticks - first + 1,
        "lost counts exactly robot 7's missing ticks"
    );
    assert!(shm_files_of(&run).is_empty());
    r
}

#[test]
fn a_launcher_whose_parent_blocked_sigchld_still_counts_a_killed_robot_as_lost() {
    use std::os::unix::process::CommandExt;
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "sigchld-blocked");
    let ticks = 3000;
    let mut cmd = swarm();
    cmd.args(["run", "--ticks", &ticks.to_string(), "--quiet", "--out"])
        .arg(&out);
    // The launcher looks for children that ended when SIGCHLD says so; a parent that
    // blocked the signal (inherited across exec) leaves it its look every 0.1 s.
    // SAFETY: sigemptyset, sigaddset and sigprocmask are async-signal-safe.
    unsafe {
        cmd.pre_exec(|| {
            let mut set: libc::sigset_t = std::mem::zeroed();
            libc::sigemptyset(&mut set);
            libc::sigaddset(&mut set, libc::SIGCHLD);
            libc::sigprocmask(libc::SIG_BLOCK, &set, std::ptr::null_mut());
            Ok(())
        });
    }
    robot_7_killed_is_counted_lost(cmd.spawn().unwrap(), &out, ticks);
}

#[test]
fn a_restarted_robot_rejoins_and_its_return_is_reported() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "restart");
    let ticks = 4000u64;
    let launcher = swarm()
        .args([
            "run",
            "--ticks",
            &ticks.to_string(),
            "--restart-robots",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .spawn()
        .unwrap();
    let run = kill_robot_once_ticking(&launcher, &out, 7);
    let (code, _) = wait_exit(launcher, Duration::from_secs(60));
    assert_eq!(code, Some(0));
    let r = report(&out);
    assert_robot_7_rejoined_once(&r, ticks);
    assert!(
        r["rejoins"][0]["reconverged_after_ticks"].is_u64(),
        "{}",
        r["rejoins"][0]
    );
    assert!(shm_files_of(&run).is_empty());
}

/// The report of a complete ring10 run of `ticks` in which robot 7 died once and was
/// started again: one rejoin, and lost exactly the ticks between death and return.
fn assert_robot_7_rejoined_once(r: &serde_json::Value, ticks: u64) {
    assert_eq!(r["complete"], true);
    let rejoins = r["rejoins"].as_array().unwrap();
    assert_eq!(rejoins.len(), 1, "{rejoins:?}");
    assert_eq!(rejoins[0]["robot"], 7);
    let gone = rejoins[0]["first_missing_tick"].as_u64().unwrap();
    let back = rejoins[0]["rejoined_at_tick"].as_u64().unwrap();
    assert!(gone < back && back <= ticks, "{gone} -> {back}");
    assert_eq!(r["lost"].as_u64().unwrap(), back - gone);
    assert_eq!(
        r["estimates_received"].as_u64().unwrap(),
        45 * ticks - (back - gone)
    );
    assert_eq!(
        r["robot_processes"], 46,
        "the restarted robot is a new process"
    );
}

/// A ring10 run of `ticks` that restarts dead robots, its output piped.
fn restarting_run(out: &Path, ticks: u64) -> Child {
    let mut cmd = swarm();
    cmd.args(["run", "--ticks", &ticks.to_string(), "--restart-robots"])
        .args(["--quiet", "--out"])
        .arg(out);
    spawn_piped(cmd)
}

#[test]
fn robots_are_forked_as_the_launchers_children_and_without_the_spawner_start_by_exec() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "spawner");
    let ticks = 4000u64;
    let launcher = restarting_run(&out, ticks);
    wait_for_trace(&out, 100_000);
    let children = children_of(launcher.id());
    let role = |args: &Vec<String>| args.get(1).cloned().unwrap_or_default();
    let spawners: Vec<u32> = children
        .iter()
        .filter(|(_, a)| role(a) == "spawner")
        .map(|(p, _)| *p)
        .collect();
    assert_eq!(spawners.len(), 1, "{children:?}");
    // Every robot is the launcher's own child (forked for it by the spawner), and says
    // which robot it is on its command line as `swarm robot` would.
    let mut robots: Vec<u32> = children
        .iter()
        .filter(|(_, a)| role(a) == "robot")
        .map(|(_, a)| flag(a, "--robot").unwrap().parse().unwrap())
        .collect();
    robots.sort_unstable();
    assert_eq!(robots, (0..45).collect::<Vec<u32>>());

    // Without its spawner the run goes on, and a robot that dies is started again by exec.
    send_signal(spawners[0], libc::SIGKILL);
    std::thread::sleep(Duration::from_millis(200));
    let run = kill_robot_once_ticking(&launcher, &out, 7);
    let output = launcher.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("built-in robots are started by exec from now on"),
        "{stderr}"
    );
    assert_robot_7_rejoined_once(&report(&out), ticks);
    assert!(shm_files_of(&run).is_empty());
}

#[test]
fn a_stopped_spawner_is_given_up_within_10_s_and_a_dead_robot_restarts_by_exec() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "stopped-spawner");
    let launcher = restarting_run(&out, 1_000_000);
    wait_for_trace(&out, 100_000);
    let spawner = children_of(launcher.id())
        .into_iter()
        .find(|(_, a)| a.get(1).map(String::as_str) == Some("spawner"))
        .expect("a spawner")
        .0;
    send_signal(spawner, libc::SIGSTOP);
    let run = kill_robot_once_ticking(&launcher, &out, 7);
    let killed = Instant::now();
    // Robot 7 comes back as an exec'd `swarm robot --join`, the launcher's child.
    let restarted = loop {
        let back = children_of(launcher.id()).into_iter().find(|(_, a)| {
            flag(a, "--robot").map(String::as_str) == Some("7") && a.iter().any(|w| w == "--join")
        });
        if let Some((pid, _)) = back {
            break pid;
        }
        assert!(
            killed.elapsed() < Duration::from_secs(30),
            "robot 7 was not started again"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    assert!(
        killed.elapsed() >= Duration::from_secs(9),
        "restarted after {:?}, before the spawner was given up",
        killed.elapsed()
    );
    assert!(!alive(spawner), "the stopped spawner was not ended");
    assert!(alive(restarted));
    send_signal(launcher.id(), libc::SIGINT);
    let output = launcher.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{stderr}");
    assert!(
        stderr.contains("the robot spawner did not answer within 10 s"),
        "{stderr}"
    );
    assert!(!alive(restarted));
    assert!(shm_files_of(&run).is_empty());
}

/// Interrupts the launcher it holds if the test fails while the run goes on, so that a
/// failed attempt does not leave a swarm running under the tests after it.
struct InterruptOnPanic(Option<u32>);

impl Drop for InterruptOnPanic {
    fn drop(&mut self) {
        if let Some(pid) = self.0
            && std::thread::panicking()
        {
            send_signal(pid, libc::SIGINT);
        }
    }
}

/// Starts 600 robots once per entry of `after`, hits the spawner with `signal` once that
/// many robots run (600, so that the spawner still has robots to fork when the signal
/// lands on a machine where the test's look at `/proc` is slow against its forks), and checks that each robot ends up with exactly one process, and that a
/// robot that had a process right after the hit keeps it. Returns in how many attempts the
/// launcher gave the spawner up while robots were still to start.
fn hit_the_spawner_while_it_starts_the_swarm(signal: i32, after: &[usize]) -> usize {
    let tmp = tempfile::tempdir().unwrap();
    let robots = 600usize;
    let mut mid_launch = 0;
    for (attempt, &after) in after.iter().enumerate() {
        let out = out_dir(&tmp, &format!("spawner-hit-{attempt}"));
        let mut cmd = swarm();
        cmd.args(["run", "--robots", &robots.to_string(), "--keep-density"])
            .args(["--ticks", "1000000", "--quiet", "--out"])
            .arg(&out);
        let launcher = spawn_piped(cmd);
        let mut interrupt_if_failed = InterruptOnPanic(Some(launcher.id()));
        let robots_of = |children: &[(u32, Vec<String>)]| -> Vec<(u32, u32)> {
            children
                .iter()
                .filter(|(_, a)| a.get(1).map(String::as_str) == Some("robot"))
                .map(|(pid, a)| (flag(a, "--robot").unwrap().parse().unwrap(), *pid))
                .collect()
        };
        let started = Instant::now();
        let spawner = loop {
            let children = children_of(launcher.id());
            let spawner = children
                .iter()
                .find(|(_, a)| a.get(1).map(String::as_str) == Some("spawner"));
            if let Some((pid, _)) = spawner
                && robots_of(&children).len() >= after
            {
                break *pid;
            }
            assert!(started.elapsed() < Duration::from_secs(60), "no robots");
        };
        send_signal(spawner, signal);
        std::thread::sleep(Duration::from_millis(200));
        let before: HashMap<u32, u32> =
            robots_of(&children_of(launcher.id())).into_iter().collect();
        // Ticking means every robot said hello.
        wait_for_trace(&out, 200_000);
        let run = run_id(&launcher);
        let mut now = robots_of(&children_of(launcher.id()));
        now.sort_unstable();
        let indices: Vec<u32> = now.iter().map(|&(robot, _)| robot).collect();
        assert_eq!(
            indices,
            (0..robots as u32).collect::<Vec<u32>>(),
            "attempt {attempt}: each robot has exactly one process"
        );
        for (robot, pid) in now {
            if let Some(&first) = before.get(&robot) {
                assert_eq!(
                    pid, first,
                    "attempt {attempt}: robot {robot} was started again"
                );
            }
        }
        send_signal(launcher.id(), libc::SIGINT);
        let output = launcher.wait_with_output().unwrap();
        interrupt_if_failed.0 = None;
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(130), "{stderr}");
        assert!(!stderr.contains("exited with code"), "{stderr}");
        // A robot is counted once it runs, which can be well after its fork: the launch may
        // have been over, and the spawner's end then goes unnoticed.
        mid_launch +=
            usize::from(stderr.contains("built-in robots are started by exec from now on"));
        assert!(shm_files_of(&run).is_empty());
    }
    mid_launch
}

#[test]
fn a_spawner_killed_while_it_starts_the_swarm_leaves_each_robot_started_exactly_once() {
    // Killed at a different point of the start-up each time, the spawner leaves robots
    // asked for and not forked (started by exec instead), and most times one forked and not
    // reported (taken on as it is).
    let mid_launch = hit_the_spawner_while_it_starts_the_swarm(libc::SIGKILL, &[10, 40, 70, 100]);
    assert!(mid_launch > 0, "the spawner was never killed mid-launch");
}

#[test]
fn a_spawner_stopped_while_it_starts_the_swarm_leaves_each_robot_started_exactly_once() {
    // Given up after 10 s without an answer. A robot it forked and did not report has said
    // hello by then: a second process of that robot could not take its place in its shard.
    let mid_launch = hit_the_spawner_while_it_starts_the_swarm(libc::SIGSTOP, &[10, 40, 100]);
    assert!(mid_launch > 0, "the spawner was never stopped mid-launch");
}

#[test]
fn an_interrupted_run_reports_no_error_from_processes_whose_peers_stopped_first() {
    // Ten robots tick fast, so a signal finds most of them mid-tick: their shard, stopped
    // by the same signal, is often gone by the time they answer, and the world's shards
    // by the time it publishes. None of that is an error of theirs.
    let tmp = tempfile::tempdir().unwrap();
    for attempt in 0..4 {
        let out = out_dir(&tmp, &format!("interrupted-{attempt}"));
        let mut cmd = swarm();
        cmd.args(["run", "--scenario", "static10", "--robots", "10"])
            .args(["--ticks", "1000000", "--quiet", "--out"])
            .arg(&out);
        let launcher = spawn_piped(cmd);
        wait_for_trace(&out, 500_000);
        send_signal(launcher.id(), libc::SIGINT);
        let (code, stderr) = finish(launcher, Duration::from_secs(60), "swarm run");
        assert_eq!(code, Some(130), "{stderr}");
        let complaints: Vec<&str> = stderr
            .lines()
            .filter(|l| l.contains("ERROR") || l.contains("reached"))
            .collect();
        assert!(complaints.is_empty(), "attempt {attempt}:\n{stderr}");
    }
}
