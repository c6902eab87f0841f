//! Robots that are programs of the user's (`--robot-cmd`): the Rust SDK example next to
//! built-in robots, supervised like them.

mod common;

use std::path::PathBuf;
use std::time::Duration;

use common::*;

fn own_robot() -> PathBuf {
    example("own_robot")
}

#[test]
fn the_rust_example_robot_runs_under_robot_cmd_and_the_report_has_its_accuracy() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "own");
    let cmd = format!("0..9={}", own_robot().display());
    run_ok(&[
        "run",
        "--robot-cmd",
        &cmd,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert_eq!(r["lost"], 0);
    let programs = r["programs"].as_array().unwrap();
    assert_eq!(programs.len(), 2, "{programs:?}");
    let own = &programs[0];
    assert!(own["program"].as_str().unwrap().ends_with("own_robot"));
    assert_eq!(own["robots"], "0..9");
    assert_eq!(own["accuracy"]["scored"], 10 * 300);
    let built_in = &programs[1];
    assert_eq!(built_in["program"], "swarm robot (forward)");
    assert_eq!(built_in["robots"], "10..44");
    assert_eq!(built_in["accuracy"]["scored"], 35 * 300);
    // Its own estimator is not the forward filter: the two programs score differently,
    // and the swarm's accuracy is their robot-weighted mean.
    let exact = |p: &serde_json::Value| p["accuracy"]["exact"].as_f64().unwrap();
    assert_ne!(exact(own), exact(built_in));
    let mean = (10.0 * exact(own) + 35.0 * exact(built_in)) / 45.0;
    assert!((r["accuracy"]["exact"].as_f64().unwrap() - mean).abs() < 1e-12);
}

#[test]
fn a_killed_external_robot_is_lost_like_a_built_in_one_and_rejoins_when_restarted() {
    for restart in [false, true] {
        let tmp = tempfile::tempdir().unwrap();
        let out = out_dir(&tmp, "killed");
        let cmd = own_robot().display().to_string();
        let mut args = vec![
            "run",
            "--robot-cmd",
            &cmd,
            "--ticks",
            "4000",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ];
        if restart {
            args.push("--restart-robots");
        }
        let launcher = spawn(&args);
        wait_for_trace(&out, 20_000);
        let victim = children_of(launcher.id())
            .into_iter()
            .find(|(_, cmd)| cmd[0].ends_with("own_robot"))
            .expect("an external robot process");
        send_signal(victim.0, libc::SIGKILL);
        let (code, stderr) = finish(launcher, Duration::from_secs(120), "swarm run");
        assert_eq!(code, Some(0), "{stderr}");
        let r = report(&out);
        let lost = r["lost"].as_u64().unwrap();
        assert!(lost > 0, "{r}");
        let missing = r["missing_robots"].as_array().unwrap();
        assert_eq!(missing.len(), 1, "{r}");
        assert_eq!(r["programs"][0]["lost"].as_u64(), Some(lost));
        let rejoins = r["rejoins"].as_array().unwrap();
        if restart {
            assert_eq!(rejoins.len(), 1, "{r}");
            assert_eq!(rejoins[0]["robot"], missing[0]["robot"]);
            assert_eq!(r["robot_processes"], 46);
        } else {
            assert!(rejoins.is_empty(), "{r}");
        }
        assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
    }
}

#[test]
fn what_an_unsandboxed_robot_program_leaves_running_outside_the_run_group_is_stopped_with_the_run()
{
    // Robots 0..4 start a daemon of their own (`setsid`: out of the run's process group,
    // which the launcher signals) and then run the SDK example; robots 5..9 start one and
    // exit at once, so theirs is orphaned long before the run ends. Without the sandbox
    // (which ends them with its PID namespace, `tests/sandbox.rs`), the launcher, their
    // child subreaper, stops them.
    let tmp = tempfile::tempdir().unwrap();
    let pids = tmp.path().join("daemon_pids");
    let script = tmp.path().join("with_daemon.sh");
    std::fs::write(
        &script,
        format!(
            "setsid sh -c 'echo $$ >> \"$0\"; exec sleep 300' {} </dev/null >/dev/null 2>&1 &\n\
             sleep 0.1\n\
             [ \"$1\" = exit ] && exit 3\n\
             exec {}\n",
            pids.display(),
            own_robot().display()
        ),
    )
    .unwrap();
    let out = out_dir(&tmp, "daemons");
    let running = format!("0..4=sh {}", script.display());
    let exiting = format!("5..9=sh {} exit", script.display());
    let done = run_ok(&[
        "run",
        "--no-sandbox",
        "--robot-cmd",
        &running,
        "--robot-cmd",
        &exiting,
        "--ticks",
        "100",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let r = report(&out);
    assert_eq!(r["complete"], true);
    let daemons: Vec<u32> = std::fs::read_to_string(&pids)
        .unwrap()
        .lines()
        .map(|l| l.trim().parse().unwrap())
        .collect();
    assert_eq!(daemons.len(), 10, "every robot program started its daemon");
    let left: Vec<u32> = daemons.into_iter().filter(|&p| alive(p)).collect();
    for &p in &left {
        send_signal(p, libc::SIGKILL);
    }
    assert!(left.is_empty(), "daemons outlived the run: {left:?}");
    // The warning says what it knows: they outlived their robots (not where they were).
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(
        stderr.contains("10 processes that robot programs started are still running after the robot that started them"),
        "{stderr}"
    );
}

#[test]
fn a_robot_program_that_fails_for_every_robot_ends_the_run_at_once_naming_ten_and_counting_the_rest()
 {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "all_fail");
    let output = swarm()
        .args([
            "run",
            "--robot-cmd",
            "false",
            "--ticks",
            "50",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    // Nothing is left to localize: the run fails instead of ticking on stand-ins.
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(
            "every robot's process has ended, so nothing is left to localize (the first: robot "
        ),
        "{stderr}"
    );
    let lines = |needle: &str| stderr.lines().filter(|l| l.contains(needle)).count();
    // 44 robots leave a run that goes on, the 45th ends it: 10 named, 34 counted.
    assert_eq!(lines("the run goes on"), 10, "{stderr}");
    assert!(
        stderr.contains("and 34 more robots ended or were restarted"),
        "{stderr}"
    );
    // The shards, stopped as the run ends, name at most ten too.
    assert!(lines(" is gone from tick ") <= 10, "{stderr}");
    let r = report(&out);
    assert_eq!(r["complete"], false, "{r}");
    assert!(
        r["failure"]
            .as_str()
            .is_some_and(|f| f.starts_with("every robot's process has ended")),
        "{r}"
    );
    assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
}

#[test]
fn robot_programs_that_log_to_stderr_run_on_when_the_launchers_stderr_is_closed() {
    use std::io::BufRead;
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "chatty");
    let cmd = format!("0..9={}", example("misbehaving_robot").display());
    let mut command = swarm();
    command
        .args([
            "run",
            "--robot-cmd",
            &cmd,
            "--ticks",
            "1000",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .env("MISBEHAVE", "chatty");
    let mut launcher = spawn_piped(command);
    // `swarm run 2>&1 | head -1`: the reader leaves after the first line, which comes from
    // a robot program through the launcher.
    let mut first = String::new();
    std::io::BufReader::new(launcher.stderr.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(
        first.starts_with("robot ") && first.contains(": tick "),
        "{first:?}"
    );
    let (code, _) = finish(launcher, Duration::from_secs(120), "swarm run");
    assert_eq!(code, Some(0));
    // Before, each of the ten died at its next line (`eprintln!` panics on a closed pipe).
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert_eq!(r["lost"], 0, "{}", r["missing_robots"]);
    assert_eq!(r["robot_processes"], 45);
    assert!(shm_files_of(r["run"].as_str().unwrap()).is_empty());
}

#[test]
fn a_script_without_a_shebang_line_is_named_as_one_exec_cannot_start() {
    let tmp = tempfile::tempdir().unwrap();
    let script = tmp.path().join("robot.sh");
    std::fs::write(&script, "echo 'I am a robot'\n").unwrap();
    std::fs::set_permissions(&script, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    let out = out_dir(&tmp, "noshebang");
    let done = run(&[
        "run",
        "--ticks",
        "20",
        "--robot-cmd",
        &format!("7={}", script.display()),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert_eq!(done.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("Exec format error") && stderr.contains("a script needs a `#!` line"),
        "{stderr}"
    );
    assert_eq!(report(&out)["missing_robots"][0]["robot"], 7);
}

/// The robot program of the bench's SDK rows (`src/bin/swarm-sdk-robot.rs`) is a static
/// executable of a fixed address (ELF type `ET_EXEC`, no PIE, no program interpreter: a
/// thousand copies share every page they read per tick, `build.rs`), and a swarm of it,
/// sandboxed, gives the built-in robots' trace.
#[test]
fn the_benchs_sdk_robot_is_a_static_executable_and_gives_the_built_in_robots_trace() {
    let program = PathBuf::from(env!("CARGO_BIN_EXE_swarm-sdk-robot"));
    let elf = std::fs::read(&program).unwrap();
    assert_eq!(&elf[..4], b"\x7fELF");
    let elf_type = u16::from_le_bytes([elf[16], elf[17]]);
    assert_eq!(elf_type, 2, "ET_EXEC (no PIE), not {elf_type}");
    assert!(
        !elf_segment_types(&elf).contains(&PT_INTERP),
        "a program interpreter: swarm-sdk-robot is linked dynamically (see the build's warning)"
    );
    let swarm = std::fs::read(swarm_bin()).unwrap();
    assert_eq!(
        u16::from_le_bytes([swarm[16], swarm[17]]),
        3,
        "swarm keeps PIE"
    );
    assert!(
        elf_segment_types(&swarm).contains(&PT_INTERP),
        "swarm stays dynamically linked"
    );
    let tmp = tempfile::tempdir().unwrap();
    let (built_in, sdk) = (out_dir(&tmp, "built-in"), out_dir(&tmp, "sdk"));
    let common = ["run", "--seed", "4", "--ticks", "200", "--quiet", "--out"];
    let mut args = common.to_vec();
    args.push(built_in.to_str().unwrap());
    run_ok(&args);
    let cmd = program.display().to_string();
    let mut args = common.to_vec();
    args.extend([sdk.to_str().unwrap(), "--robot-cmd", &cmd]);
    run_ok(&args);
    let r = report(&sdk);
    let counts = ["lost", "late", "rejected_ticks"].map(|k| r[k].as_u64());
    assert_eq!(counts, [Some(0); 3], "lost, late, rejected");
    let programs = r["programs"].as_array().unwrap();
    assert_eq!(programs.len(), 1, "{programs:?}");
    assert!(
        programs[0]["program"]
            .as_str()
            .unwrap()
            .ends_with("swarm-sdk-robot")
    );
    let (a, b) = (
        std::fs::read(built_in.join("trace.csv")).unwrap(),
        std::fs::read(sdk.join("trace.csv")).unwrap(),
    );
    assert!(
        a == b,
        "the SDK robots' trace differs from the built-in one"
    );
}

/// The ELF program header type of the dynamic loader's path: a dynamically linked binary has one.
const PT_INTERP: u32 = 3;

/// The types of the program headers of the 64-bit little-endian ELF file `elf`.
fn elf_segment_types(elf: &[u8]) -> Vec<u32> {
    let u16_at = |at: usize| u16::from_le_bytes([elf[at], elf[at + 1]]) as usize;
    let offset = u64::from_le_bytes(elf[0x20..0x28].try_into().unwrap()) as usize;
    let (size, count) = (u16_at(0x36), u16_at(0x38));
    (0..count)
        .map(|i| {
            let at = offset + i * size;
            u32::from_le_bytes(elf[at..at + 4].try_into().unwrap())
        })
        .collect()
}
