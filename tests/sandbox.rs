//! The sandbox of robot programs (`docs/security.md`), tried by a hostile robot program of
//! the project's own, `examples/hostile_robot.rs`: what it reaches, what it can break, and
//! that the run it attacks completes and scores it by its own bits alone.

mod common;

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use common::*;

fn hostile() -> String {
    example("hostile_robot").display().to_string()
}

/// `swarm run` with robots `robots` running the hostile robot with `attacks`, and `extra`
/// flags; returns (exit code, stderr).
fn run_hostile(out: &Path, robots: &str, attacks: &str, extra: &[&str]) -> (Option<i32>, String) {
    let cmd = format!("{robots}={}", hostile());
    // The attacks take a while before a hostile robot's hello (`snoop` walks every
    // process id): more than the default minute on a machine busy with other tests.
    let output = swarm()
        .args([
            "run",
            "--robot-cmd",
            &cmd,
            "--connect-timeout",
            "300",
            "--quiet",
            "--out",
        ])
        .arg(out)
        .args(extra)
        .env("HOSTILE", attacks)
        .output()
        .unwrap();
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// The line the hostile robot `robot` printed for `attack`.
fn finding(stderr: &str, robot: u32, attack: &str) -> String {
    let head = format!("hostile robot {robot}: {attack}: ");
    stderr
        .lines()
        .find_map(|l| l.strip_prefix(&head))
        .unwrap_or_else(|| panic!("robot {robot} reported no {attack}:\n{stderr}"))
        .to_string()
}

/// Process ids of live processes whose command line is `words`.
fn processes_running(words: &[&str]) -> Vec<u32> {
    let Ok(all) = procfs::process::all_processes() else {
        return Vec::new();
    };
    all.flatten()
        .filter(|p| p.stat().is_ok_and(|s| s.state != 'Z'))
        .filter(|p| p.cmdline().is_ok_and(|c| c == words))
        .map(|p| p.pid as u32)
        .collect()
}

#[test]
fn a_sandboxed_robot_finds_nothing_of_the_run_but_its_own_and_is_scored_by_its_own_bits() {
    let tmp = tempfile::tempdir().unwrap();
    let clean = out_dir(&tmp, "clean");
    run_ok(&["run", "--quiet", "--out", clean.to_str().unwrap()]);
    let out = out_dir(&tmp, "hostile");
    let (code, stderr) = run_hostile(&out, "0..2", "snoop,forge", &[]);
    assert_eq!(code, Some(0), "{stderr}");
    for robot in 0..=2 {
        assert_eq!(
            finding(&stderr, robot, "snoop"),
            "foreign shm files 0 (of the run 0), truth opened false, other processes 0, \
             their memory read 0, spec read false",
            "robot {robot}"
        );
        let forged = finding(&stderr, robot, "forge");
        assert!(
            forged.starts_with("opened 0 of "),
            "robot {robot}: {forged}"
        );
    }
    let r = report(&out);
    assert_eq!(r["sandbox"], "isolated");
    assert_eq!(r["complete"], true);
    assert_eq!(r["rejected_ticks"], 0, "{r}");
    // Every row, the attackers' and their would-be victims', is the clean run's: the
    // attackers answered from their own bits alone, and nothing of the others changed.
    assert_eq!(trace_rows(&out), trace_rows(&clean));
    assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
}

#[test]
fn a_robot_that_jams_its_shards_door_changes_no_other_robots_answers() {
    // Robots 0..=3 are sandboxed programs of one shard (ring10's 45 robots are one shard),
    // so they share its door; robot 0 jams it for the whole run (holds `pending` set,
    // clears and sets everyone's bit, floods the socket) and answers honestly itself.
    let tmp = tempfile::tempdir().unwrap();
    let clean = out_dir(&tmp, "clean");
    run_ok(&[
        "run",
        "--quiet",
        "--ticks",
        "200",
        "--out",
        clean.to_str().unwrap(),
    ]);
    let out = out_dir(&tmp, "jammed");
    let (code, stderr) = run_hostile(&out, "0..3", "jam", &["--ticks", "200"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(
        finding(&stderr, 0, "jam"),
        "door jammed, socket flooded true"
    );
    for robot in 1..=3 {
        assert_eq!(finding(&stderr, robot, "jam"), "not the jammer");
    }
    let r = report(&out);
    assert_eq!(r["complete"], true, "{r}");
    assert_eq!(r["lost"], 0, "{r}");
    assert_eq!(r["rejected_ticks"], 0, "{r}");
    // Nothing stood in for a late answer: every row is the clean run's.
    assert_eq!(trace_rows(&out), trace_rows(&clean));
    assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
}

#[test]
fn a_robot_that_scribbles_over_its_answer_slot_changes_only_its_own_rows_and_stalls_no_one() {
    // Robot 0 writes garbage answers into its answer slot, holds it half-written and tears
    // its own answers for the whole run (after its first answer); robots 1..=3 are honest
    // programs of the same shard. Ring10's robots do not act: nothing robot 0 answers moves
    // the world, so every other robot's row must be the clean run's. A robot whose answers
    // get through now and then is waited for again each time (lockstep waits up to the
    // deadline for every robot in step), so the run goes at about one deadline per two
    // ticks: a short one keeps the test short.
    let tmp = tempfile::tempdir().unwrap();
    let clean = out_dir(&tmp, "clean");
    let ticks = ["--ticks", "100", "--deadline", "0.5"];
    let mut args = vec!["run", "--quiet", "--out", clean.to_str().unwrap()];
    args.extend(ticks);
    run_ok(&args);
    let out = out_dir(&tmp, "scribbled");
    let (code, stderr) = run_hostile(&out, "0..3", "scribble", &ticks);
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(
        finding(&stderr, 0, "scribble-found"),
        "its answer slot, scribbling"
    );
    for robot in 1..=3 {
        assert_eq!(finding(&stderr, robot, "scribble"), "not the scribbler");
    }
    let r = report(&out);
    assert_eq!(r["complete"], true, "{r}");
    // Robot 0 may lose itself (its answers missing long enough to count it missing);
    // no other robot is lost.
    for missing in r["missing_robots"].as_array().unwrap() {
        assert_eq!(missing["robot"], 0, "{r}");
    }
    let others = |dir: &Path| -> Vec<csv::StringRecord> {
        trace_rows(dir)
            .into_iter()
            .filter(|row| &row[1] != "0")
            .collect()
    };
    assert_eq!(others(&out).len(), 44 * 100);
    assert_eq!(others(&out), others(&clean));
    // The scribbling was felt, by robot 0 alone: answers rejected and stood in for.
    let late: u64 = r["late_robots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            assert_eq!(l["robot"], 0, "{l}");
            l["late_ticks"].as_u64().unwrap()
        })
        .sum();
    let rejected: u64 = r["rejected"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            assert_eq!(e["robot"], 0, "{e}");
            e["count"].as_u64().unwrap()
        })
        .sum();
    println!("robot 0: {rejected} answers rejected, {late} ticks stood in for");
    assert!(rejected > 0, "{r}");
    assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
}

#[test]
fn a_sandboxed_robot_signals_no_process_of_the_run_and_the_run_completes() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "signal");
    let (code, stderr) = run_hostile(&out, "0..3", "signal", &["--ticks", "100"]);
    assert_eq!(code, Some(0), "{stderr}");
    for robot in 0..=3 {
        assert_eq!(
            finding(&stderr, robot, "signal"),
            "SIGKILL delivered to 0 processes"
        );
    }
    let r = report(&out);
    assert_eq!(r["complete"], true, "{r}");
    assert_eq!(r["lost"], 0, "{r}");
}

#[test]
fn nothing_a_sandboxed_robot_starts_outlives_the_run_or_a_killed_launcher() {
    for kill_launcher in [false, true] {
        let tmp = tempfile::tempdir().unwrap();
        let out = out_dir(&tmp, "daemons");
        let cmd = format!("0..1={}", hostile());
        let ticks = if kill_launcher { "200000" } else { "300" };
        let mut command = swarm();
        command
            .args([
                "run",
                "--robot-cmd",
                &cmd,
                "--ticks",
                ticks,
                "--quiet",
                "--out",
            ])
            .arg(&out)
            .env("HOSTILE", "daemon");
        let launcher = spawn_piped(command);
        // The positive control: while the run goes, the robots' daemons are there.
        let start = Instant::now();
        while processes_running(&["sleep", "3141"]).len()
            + processes_running(&["sleep", "3142"]).len()
            < 4
        {
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "the robots never started their daemons"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
        if kill_launcher {
            wait_for_trace(&out, 10_000);
            send_signal(launcher.id(), libc::SIGKILL);
        }
        let (code, stderr) = finish(launcher, Duration::from_secs(120), "swarm run");
        if !kill_launcher {
            assert_eq!(code, Some(0), "{stderr}");
        }
        let gone = Instant::now();
        loop {
            let left = [
                processes_running(&["sleep", "3141"]),
                processes_running(&["sleep", "3142"]),
            ]
            .concat();
            if left.is_empty() {
                break;
            }
            if gone.elapsed() > Duration::from_secs(10) {
                for p in &left {
                    send_signal(*p, libc::SIGKILL);
                }
                panic!("daemons outlived the run (launcher killed: {kill_launcher}): {left:?}");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        if kill_launcher {
            // What the killed run left in shared memory is `swarm clean`'s.
            run_ok(&["clean"]);
        }
    }
}

#[test]
fn a_sandboxed_robot_that_exhausts_its_limits_hurts_only_itself() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "hog");
    let limits = [
        "--sandbox-memory",
        "256",
        "--sandbox-tasks",
        "16",
        "--sandbox-files",
        "64",
        "--ticks",
        "100",
    ];
    let (code, stderr) = run_hostile(&out, "0", "hog", &limits);
    assert_eq!(code, Some(0), "{stderr}");
    let found = finding(&stderr, 0, "hog");
    let numbers: Vec<u64> = found
        .split(|c: char| !c.is_ascii_digit())
        .filter_map(|w| w.parse().ok())
        .collect();
    let [mib, forks, files] = numbers[..] else {
        panic!("{found}");
    };
    assert!(mib < 256, "{found}");
    assert!(forks < 16, "{found}");
    assert!(files < 64, "{found}");
    let r = report(&out);
    assert_eq!(r["complete"], true, "{r}");
    assert_eq!(r["lost"], 0, "{r}");
    assert_eq!(r["programs"][0]["accuracy"]["scored"], 100, "{r}");
}

/// `swarm` under a seccomp filter that refuses new user namespaces (as a kernel with them
/// switched off does): `clone3` unknown, so that callers fall back to `clone`, and `clone`
/// and `unshare` with `CLONE_NEWUSER` refused.
fn swarm_without_user_namespaces() -> Command {
    let mut cmd = Command::new(example("refuse_user_namespaces"));
    cmd.arg(swarm_bin()).env_remove("RUST_LOG");
    cmd
}

#[test]
fn where_the_kernel_refuses_the_sandbox_the_run_refuses_to_start_naming_no_sandbox() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "refused");
    let cmd = format!("0..1={}", hostile());
    let output = swarm_without_user_namespaces()
        .args([
            "run",
            "--robot-cmd",
            &cmd,
            "--ticks",
            "50",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("refuses the sandbox") && stderr.contains("--no-sandbox"),
        "{stderr}"
    );
    assert!(
        !out.join("spec.json").exists(),
        "a refused run wrote its spec"
    );
    // The opt-out runs, and says so.
    let output = swarm_without_user_namespaces()
        .args([
            "run",
            "--no-sandbox",
            "--robot-cmd",
            &cmd,
            "--ticks",
            "50",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(report(&out)["sandbox"], "none");
}

#[test]
fn an_ordinary_user_gets_the_same_sandbox() {
    // As root, the run is started as `nobody`; as anyone else, as itself.
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("as-user");
    std::fs::create_dir(&dir).unwrap();
    let root = rustix::process::geteuid().is_root();
    let (mut cmd, hostile) = if root {
        use std::os::unix::fs::PermissionsExt;
        for p in [tmp.path(), dir.as_path()] {
            std::fs::set_permissions(p, std::fs::Permissions::from_mode(0o777)).unwrap();
        }
        // `nobody` may not reach this checkout (a clone in a directory of mode 0700): it
        // runs copies of the two programs from a directory of its own.
        let copy = |from: std::path::PathBuf| {
            let to = dir.join(from.file_name().unwrap());
            std::fs::copy(&from, &to).unwrap();
            std::fs::set_permissions(&to, std::fs::Permissions::from_mode(0o755)).unwrap();
            to
        };
        let (swarm, hostile) = (copy(swarm_bin()), copy(example("hostile_robot")));
        let mut c = Command::new("setpriv");
        c.args(["--reuid=65534", "--regid=65534", "--clear-groups", "--"])
            .arg(swarm)
            .current_dir(&dir);
        (c, hostile.display().to_string())
    } else {
        (Command::new(swarm_bin()), hostile())
    };
    let out = dir.join("run");
    let robots = format!("0..1={hostile}");
    let output = cmd
        .args([
            "run",
            "--robot-cmd",
            &robots,
            "--ticks",
            "100",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .args(["--sandbox-tasks", "16"])
        .env_remove("RUST_LOG")
        .env("HOSTILE", "snoop,hog")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{stderr}");
    assert!(
        finding(&stderr, 0, "snoop").starts_with(
            "foreign shm files 0 (of the run 0), truth opened false, other processes 0"
        ),
        "{stderr}"
    );
    let hog = finding(&stderr, 1, "hog");
    let forks: u64 = hog
        .split("forked ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or(u64::MAX);
    assert!(forks < 16, "{hog}");
    assert_eq!(report(&out)["complete"], true);
}
