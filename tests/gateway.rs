//! Robots on another "host" over the zenoh gateway: a second launcher (`swarm host`) with
//! its own iceoryx2 namespace on this machine, linked to the run over TCP on 127.0.0.1.
#![cfg(feature = "zenoh")]

mod common;

use std::time::{Duration, Instant};

use common::*;

fn run_id(r: &serde_json::Value) -> String {
    r["run"].as_str().unwrap().to_string()
}

#[test]
fn half_the_robots_on_another_host_give_the_all_local_trace_and_lose_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let (local, linked) = (out_dir(&tmp, "local"), out_dir(&tmp, "linked"));
    let endpoint = free_endpoint();
    let alone = run(&["run", "--quiet", "--out", local.to_str().unwrap()]);
    assert!(alone.status.success());

    let main = spawn(&[
        "run",
        "--quiet",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--out",
        linked.to_str().unwrap(),
    ]);
    let host = spawn_host(&endpoint, &linked, "lab2");
    let (host_code, host_err) = finish(host, Duration::from_secs(60), "swarm host");
    let (main_code, main_err) = finish(main, Duration::from_secs(60), "swarm run");
    assert_eq!(main_code, Some(0), "{main_err}");
    assert_eq!(host_code, Some(0), "{host_err}");

    let r = report(&linked);
    assert_eq!(r["lost"], 0);
    assert_eq!(r["robot_processes"], 45);
    assert_eq!(r["remote_hosts"][0]["host"], "lab2");
    assert_eq!(r["remote_hosts"][0]["robots"], "23..44");
    assert_eq!(
        r["remote_hosts"][0]["lost_from_tick"],
        serde_json::Value::Null
    );
    let a = std::fs::read(local.join("trace.csv")).unwrap();
    let b = std::fs::read(linked.join("trace.csv")).unwrap();
    assert!(
        a == b,
        "the linked run's trace differs from the all-local one"
    );
    let run = run_id(&r);
    assert!(shm_files_of(&run).is_empty(), "run's shared memory left");
    assert!(
        shm_files_of(&format!("{run}-lab2")).is_empty(),
        "host's shared memory left"
    );
}

#[test]
fn garbage_and_forged_batches_from_a_peer_on_the_link_are_rejected_counted_and_never_scored() {
    use swarm_wire::{EstimateBatchHeader, EstimateMsg, keys};
    let tmp = tempfile::tempdir().unwrap();
    let (local, linked) = (out_dir(&tmp, "local"), out_dir(&tmp, "linked"));
    run_ok(&[
        "run",
        "--quiet",
        "--ticks",
        "20000",
        "--out",
        local.to_str().unwrap(),
    ]);
    let endpoint = free_endpoint();
    let mut main = spawn(&[
        "run",
        "--quiet",
        "--ticks",
        "20000",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--out",
        linked.to_str().unwrap(),
    ]);
    let host = spawn_host(&endpoint, &linked, "lab2");
    wait_for_trace(&linked, 20_000);
    let spec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(linked.join("spec.json")).unwrap()).unwrap();
    let run = spec["run"].as_str().unwrap().to_string();
    let shard = spec["gateway"]["hosts"][0]["shards"]["first"]
        .as_u64()
        .unwrap() as u32;
    let size = spec["shard_size"].as_u64().unwrap() as u32;
    let key = keys::estimates(&run, shard);
    let batch = |tick: u32, first_robot: u32| {
        let estimates: Vec<EstimateMsg> = (first_robot..(first_robot + size).min(45))
            .map(|r| {
                let mut m = EstimateMsg::hello(r, 1);
                m.tick = tick;
                m.cells = 10;
                m.entropy = 1.0;
                m.posterior = swarm_wire::wire_posterior(&[0.1; 10]);
                m
            })
            .collect();
        let mut out = Vec::new();
        swarm_wire::bytes::encode_batch(
            &EstimateBatchHeader::new(tick, shard, estimates.len() as u32),
            &estimates,
            &mut out,
        );
        out
    };
    let first = shard * size;
    let forged: [(&str, Vec<u8>); 4] = [
        ("nine bytes of garbage", vec![7; 9]),
        ("robot 100000", batch(5, 100_000)),
        ("a tick far ahead", batch(1_000_000, first)),
        ("tick 1 again", batch(1, first)),
    ];
    let payloads: Vec<Vec<u8>> = forged.iter().map(|(_, p)| p.clone()).collect();
    // The peer stole the host's credential: it gets on the link, and what it sends is
    // checked like anything else.
    let stolen = swarm_wire::spec::Credential::read(credential(&linked, 0).as_ref()).unwrap();
    swarm_transport::gateway::publish_raw(&endpoint, Some(&stolen), &key, &payloads)
        .unwrap_or_else(|e| panic!("{:?}: {e}", forged.map(|(what, _)| what)));
    assert!(
        main.try_wait().unwrap().is_none(),
        "the run ended before the forged batches went out"
    );
    let (host_code, host_err) = finish(host, Duration::from_secs(120), "swarm host");
    let (main_code, main_err) = finish(main, Duration::from_secs(120), "swarm run");
    assert_eq!(main_code, Some(0), "{main_err}");
    assert_eq!(host_code, Some(0), "{host_err}");
    let r = report(&linked);
    assert_eq!(r["complete"], true);
    assert_eq!(r["lost"], 0, "{r}");
    let rejected = &r["remote_hosts"][0]["rejected"];
    assert_eq!(rejected["malformed-batch"], 2, "{rejected}");
    assert_eq!(rejected["never-sent-tick"], 1, "{rejected}");
    assert_eq!(rejected["duplicate"], 1, "{rejected}");
    // Nothing forged was scored: the trace is the all-local run's.
    assert!(
        std::fs::read(local.join("trace.csv")).unwrap()
            == std::fs::read(linked.join("trace.csv")).unwrap(),
        "the forged batches changed the trace"
    );
}

#[test]
fn a_peer_without_the_runs_credential_hears_nothing_of_it_and_nothing_it_publishes_is_read() {
    use swarm_transport::gateway::{eavesdrop, publish_raw};
    use swarm_wire::spec::Credential;
    let tmp = tempfile::tempdir().unwrap();
    let linked = out_dir(&tmp, "linked");
    let endpoint = free_endpoint();
    let main = spawn(&[
        "run",
        "--quiet",
        "--ticks",
        "20000",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--out",
        linked.to_str().unwrap(),
    ]);
    let host = spawn_host(&endpoint, &linked, "lab2");
    wait_for_trace(&linked, 20_000);
    let spec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(linked.join("spec.json")).unwrap()).unwrap();
    let run = spec["run"].as_str().unwrap().to_string();
    let shard = spec["gateway"]["hosts"][0]["shards"]["first"]
        .as_u64()
        .unwrap() as u32;
    let real = Credential::read(credential(&linked, 0).as_ref()).unwrap();
    let guessed = Credential {
        password: "0".repeat(32),
        ..real.clone()
    };
    for (who, credential) in [
        ("no credential", None),
        ("a guessed password", Some(&guessed)),
    ] {
        let heard = eavesdrop(&endpoint, credential, Duration::from_secs(3)).unwrap();
        assert_eq!(heard, 0, "a peer with {who} heard the run");
        publish_raw(
            &endpoint,
            credential,
            &swarm_wire::keys::estimates(&run, shard),
            &[vec![7; 9], vec![0; 64]],
        )
        .unwrap();
    }
    // Positive control: with the run's credential the same peer hears it.
    let heard = eavesdrop(&endpoint, Some(&real), Duration::from_secs(2)).unwrap();
    assert!(
        heard > 0,
        "the eavesdropper hears nothing even with the credential"
    );
    let (host_code, host_err) = finish(host, Duration::from_secs(120), "swarm host");
    let (main_code, main_err) = finish(main, Duration::from_secs(120), "swarm run");
    assert_eq!(main_code, Some(0), "{main_err}");
    assert_eq!(host_code, Some(0), "{host_err}");
    let r = report(&linked);
    assert_eq!(r["complete"], true, "{r}");
    assert_eq!(r["lost"], 0, "{r}");
    assert_eq!(
        r["remote_hosts"][0]["rejected"],
        serde_json::json!({}),
        "what the peers without the credential sent was read"
    );
    assert!(
        !linked.join("credentials").exists(),
        "the run left its credentials behind"
    );
}

#[test]
fn a_host_with_a_wrong_credential_gets_no_spec_and_says_why() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "linked");
    let endpoint = free_endpoint();
    let main = spawn(&[
        "run",
        "--quiet",
        "--connect-timeout",
        "20",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--out",
        out.to_str().unwrap(),
    ]);
    let real = credential(&out, 0);
    let wrong = tmp.path().join("wrong");
    std::fs::write(&wrong, "host-0:00000000000000000000000000000000\n").unwrap();
    let refused = run(&[
        "host",
        "--connect-timeout",
        "3",
        "--connect",
        &endpoint,
        "--robots",
        "23..44",
        "--credential",
        wrong.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("is --credential the file that run"),
        "{stderr}"
    );
    let missing = run(&[
        "host",
        "--connect",
        &endpoint,
        "--robots",
        "23..44",
        "--credential",
        tmp.path().join("nowhere").to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&missing.stderr);
    assert_eq!(missing.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("--credential"), "{stderr}");
    // The right one still gets in.
    let host = spawn(&[
        "host",
        "--quiet",
        "--connect",
        &endpoint,
        "--robots",
        "23..44",
        "--credential",
        &real,
    ]);
    let (host_code, host_err) = finish(host, Duration::from_secs(120), "swarm host");
    let (main_code, main_err) = finish(main, Duration::from_secs(120), "swarm run");
    assert_eq!(main_code, Some(0), "{main_err}");
    assert_eq!(host_code, Some(0), "{host_err}");
}

#[test]
fn a_second_host_under_a_name_in_use_is_refused_with_exit_2_and_the_run_goes_on() {
    let tmp = tempfile::tempdir().unwrap();
    let linked = out_dir(&tmp, "linked");
    let endpoint = free_endpoint();
    let main = spawn(&[
        "run",
        "--quiet",
        "--ticks",
        "5000",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--out",
        linked.to_str().unwrap(),
    ]);
    let host = spawn_host(&endpoint, &linked, "lab2");
    wait_for_trace(&linked, 20_000);
    let impostor = spawn_host(&endpoint, &linked, "lab2");
    let (code, stderr) = finish(impostor, Duration::from_secs(60), "the second swarm host");
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("host name lab2 is in use"), "{stderr}");
    let (host_code, host_err) = finish(host, Duration::from_secs(120), "swarm host");
    let (main_code, main_err) = finish(main, Duration::from_secs(120), "swarm run");
    assert_eq!(main_code, Some(0), "{main_err}");
    assert_eq!(host_code, Some(0), "{host_err}");
    let r = report(&linked);
    assert_eq!(r["lost"], 0, "{r}");
    assert_eq!(r["duplicates"], 0, "{r}");
}

/// Starts a 3000-tick ring10 with robots 23..44 on host `name`, kills that host's gateway
/// once ticks flow, and returns the run's exit code, stderr and output directory.
fn run_and_lose_the_host(
    tmp: &tempfile::TempDir,
    name: &str,
    extra: &[&str],
) -> (Option<i32>, String, std::path::PathBuf) {
    let out = out_dir(tmp, name);
    let endpoint = free_endpoint();
    let mut args = vec![
        "run",
        "--quiet",
        "--ticks",
        "3000",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let main = spawn(&args);
    let host = spawn_host(&endpoint, &out, name);
    let started = Instant::now();
    let gateway = loop {
        let gateways: Vec<u32> = children_of(host.id())
            .into_iter()
            .filter(|(_, cmd)| cmd.iter().any(|a| a == "gateway"))
            .map(|(pid, _)| pid)
            .collect();
        // Two seconds in, ticks are flowing.
        if let Some(pid) = gateways.first()
            && started.elapsed() > Duration::from_secs(2)
        {
            break *pid;
        }
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "no gateway under swarm host"
        );
        std::thread::sleep(Duration::from_millis(100));
    };
    // Positive control of the leak checks: both namespaces are there while the run is.
    let run = spec_run_id(&children_of(main.id())[0].1);
    assert_shm_present(&run);
    assert_shm_present(&format!("{run}-{name}"));
    send_signal(gateway, libc::SIGKILL);
    let (host_code, _) = finish(host, Duration::from_secs(10), "swarm host");
    assert_ne!(host_code, Some(0), "the host notices its gateway died");
    let (code, stderr) = finish(main, Duration::from_secs(60), "swarm run");
    (code, stderr, out)
}

#[test]
fn killing_the_remote_gateway_ends_neither_world_nor_monitor_and_names_the_host() {
    let tmp = tempfile::tempdir().unwrap();
    let (code, stderr, out) = run_and_lose_the_host(&tmp, "lab3", &[]);
    assert_eq!(code, Some(0), "{stderr}");
    let r = report(&out);
    assert_eq!(r["complete"], true);
    assert_eq!(r["ticks_completed"], 3000);
    let from = r["remote_hosts"][0]["lost_from_tick"]
        .as_u64()
        .expect("host lost");
    assert_eq!(r["remote_hosts"][0]["host"], "lab3");
    assert!(from > 1 && from < 3000, "lost from tick {from}");
    assert_eq!(r["lost"].as_u64().unwrap(), 22 * (3000 - from + 1));
    let missing: Vec<u64> = r["missing_robots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["robot"].as_u64().unwrap())
        .collect();
    assert_eq!(missing, (23..=44).collect::<Vec<u64>>());
    let run = run_id(&r);
    assert!(shm_files_of(&run).is_empty());
    assert!(shm_files_of(&format!("{run}-lab3")).is_empty());
}

#[test]
fn with_stop_on_host_loss_losing_the_host_ends_the_run_with_a_partial_report() {
    let tmp = tempfile::tempdir().unwrap();
    let (code, _, out) = run_and_lose_the_host(&tmp, "lab4", &["--stop-on-host-loss"]);
    assert_eq!(code, Some(1));
    let r = report(&out);
    assert_eq!(r["complete"], false);
    let failure = r["failure"].as_str().unwrap();
    assert!(
        failure.contains("lab4") && failure.contains("23..44"),
        "{failure}"
    );
    assert!(shm_files_of(&run_id(&r)).is_empty());
}

#[test]
fn hosts_asking_for_taken_overlapping_or_local_robots_are_refused_and_missing_ones_named() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "refused");
    let endpoint = free_endpoint();
    let main = spawn(&[
        "run",
        "--quiet",
        "--connect-timeout",
        "8",
        "--listen",
        &endpoint,
        "--remote-robots",
        "15..29,30..44",
        "--out",
        out.to_str().unwrap(),
    ]);
    let first = spawn(&[
        "host",
        "--quiet",
        "--connect",
        &endpoint,
        "--robots",
        "15..29",
        "--credential",
        &credential(&out, 0),
        "--name",
        "lab-a",
    ]);
    // The first host has its share before the others ask.
    let started = Instant::now();
    while !children_of(first.id())
        .iter()
        .any(|(_, cmd)| cmd.iter().any(|a| a == "gateway"))
    {
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "the first host never attached"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    for (robots, name, expected) in [
        (
            "15..29",
            "lab-b",
            "robots 15..29 are already host lab-a's (free shares: 30..44)",
        ),
        (
            "20..35",
            "lab-c",
            "cut across this run's remote shares (15..29,30..44)",
        ),
        ("0..14", "lab-d", "robots 0..14 are not remote in this run"),
        ("30..44", "lab-a", "host name lab-a is taken"),
    ] {
        let host = run(&[
            "host",
            "--connect",
            &endpoint,
            "--robots",
            robots,
            "--credential",
            &credential(&out, 0),
            "--name",
            name,
        ]);
        let stderr = String::from_utf8_lossy(&host.stderr);
        assert_eq!(host.status.code(), Some(2), "{robots} as {name}: {stderr}");
        assert!(stderr.contains(expected), "{robots} as {name}: {stderr}");
    }
    // No host ever takes 30..44: the run gives up after its connect timeout, naming it.
    let (code, stderr) = finish(main, Duration::from_secs(60), "swarm run");
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("refused robots' host lab-c"), "{stderr}");
    assert!(
        stderr.contains("no robots' host joined within 8 s for robots 30..44"),
        "{stderr}"
    );
    let (host_code, _) = finish(first, Duration::from_secs(30), "the first swarm host");
    assert_eq!(host_code, Some(1), "the host whose run gave up fails too");
    let r = report(&out);
    assert_eq!(r["remote_hosts"][0]["host"], "lab-a");
    assert_eq!(r["remote_hosts"][1]["joined"], false);
    let run = run_id(&r);
    assert!(shm_files_of(&run).is_empty());
    assert!(shm_files_of(&format!("{run}-lab-a")).is_empty());
}

#[test]
fn remote_ranges_that_do_not_fit_the_run_are_refused_before_anything_starts() {
    let tmp = tempfile::tempdir().unwrap();
    for (args, expected) in [
        (
            vec!["--remote-robots", "40..50"],
            "--remote-robots 40..50: robot 50 does not exist",
        ),
        (
            vec!["--remote-robots", "23..44", "--shard-size", "10"],
            "must fill whole shards",
        ),
        (
            vec!["--remote-robots", "0..44", "--in-process"],
            "--in-process",
        ),
    ] {
        let out = out_dir(&tmp, "refused");
        let mut all = vec![
            "run",
            "--listen",
            "tcp/127.0.0.1:1",
            "--out",
            out.to_str().unwrap(),
        ];
        all.extend(args.iter().copied());
        let result = run(&all);
        assert_eq!(result.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
    }
}

/// Runs robots 23..44 on a robots' host with robot 30 the misbehaving robot program
/// (`MISBEHAVE=kind`, every third tick); returns the run's report.
fn run_with_a_misbehaving_robot_on_a_host(
    tmp: &tempfile::TempDir,
    kind: &str,
) -> serde_json::Value {
    let linked = out_dir(tmp, kind);
    let endpoint = free_endpoint();
    let program = format!("30={}", example("misbehaving_robot").display());
    let main = spawn(&[
        "run",
        "--quiet",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--robot-cmd",
        &program,
        "--out",
        linked.to_str().unwrap(),
    ]);
    let mut host = swarm();
    host.env("MISBEHAVE", kind).args([
        "host",
        "--quiet",
        "--connect",
        &endpoint,
        "--robots",
        "23..44",
        "--credential",
        &credential(&linked, 0),
    ]);
    let host = spawn_piped(host);
    let (host_code, host_err) = finish(host, Duration::from_secs(120), "swarm host");
    let (main_code, main_err) = finish(main, Duration::from_secs(120), "swarm run");
    assert_eq!(main_code, Some(0), "{kind}: {main_err}");
    assert_eq!(host_code, Some(0), "{kind}: {host_err}");
    let r = report(&linked);
    assert_eq!(r["lost"], 0, "{r}");
    r
}

#[test]
fn an_answer_a_robots_hosts_shard_rejected_is_counted_in_the_runs_report_with_its_reason() {
    let tmp = tempfile::tempdir().unwrap();
    let r = run_with_a_misbehaving_robot_on_a_host(&tmp, "nan-posterior");
    // Ticks 3, 6, ..., 300: robot 30's 100 bad answers, rejected on its host.
    assert_eq!(
        r["rejected"],
        serde_json::json!([{"robot": 30, "reason": "bad-posterior", "count": 100}]),
        "{r}"
    );
    assert_eq!(r["rejected_ticks"], 100, "{r}");
    assert_eq!(
        r["remote_hosts"][0]["robots_rejected"],
        serde_json::json!({}),
        "{r}"
    );
}

#[test]
fn messages_a_robots_hosts_shard_rejected_that_answer_no_tick_are_counted_in_the_runs_report() {
    let tmp = tempfile::tempdir().unwrap();
    // On top of its answers, robot 30 sends a second copy, or a tick never sent, on ticks
    // 3, 6, ..., 300: 100 messages that answer nothing, rejected on its host, each counted
    // in the host's entry of the run's report; no answer is rejected, none is lost.
    for (kind, reason) in [
        ("duplicate", "duplicate"),
        ("never-sent-tick", "never-sent-tick"),
    ] {
        let r = run_with_a_misbehaving_robot_on_a_host(&tmp, kind);
        let host = &r["remote_hosts"][0];
        assert_eq!(
            host["robots_rejected"],
            serde_json::json!({ reason: 100 }),
            "{kind}: {r}"
        );
        assert_eq!(host["rejected"], serde_json::json!({}), "{kind}: {r}");
        assert_eq!(r["rejected_ticks"], 0, "{kind}: {r}");
    }
}

/// Runs robots 23..44 on a robots' host with robot 30 the hostile robot program reading
/// the host's credential file, the run sandboxed or not (`extra`); returns its line.
fn hostile_robot_reads_the_credential(
    tmp: &tempfile::TempDir,
    name: &str,
    extra: &[&str],
) -> String {
    let linked = out_dir(tmp, name);
    let endpoint = free_endpoint();
    let program = format!("30={}", example("hostile_robot").display());
    let mut args = vec![
        "run",
        "--quiet",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--robot-cmd",
        &program,
        "--out",
        linked.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let main = spawn(&args);
    // The host's own copy of its credential, as a user would have it.
    let copy = tmp.path().join(format!("{name}-credential"));
    std::fs::copy(credential(&linked, 0), &copy).unwrap();
    let mut host = swarm();
    host.env("HOSTILE", "read")
        .env("HOSTILE_FILES", &copy)
        .args([
            "host",
            "--connect",
            &endpoint,
            "--robots",
            "23..44",
            "--credential",
        ])
        .arg(&copy);
    let host = spawn_piped(host);
    let (host_code, host_err) = finish(host, Duration::from_secs(120), "swarm host");
    let (main_code, main_err) = finish(main, Duration::from_secs(120), "swarm run");
    assert_eq!(main_code, Some(0), "{main_err}");
    assert_eq!(host_code, Some(0), "{host_err}");
    host_err
        .lines()
        .find(|l| l.contains("hostile robot 30: read:"))
        .unwrap_or_else(|| panic!("no line of the hostile robot: {host_err}"))
        .to_string()
}

#[test]
fn a_sandboxed_robot_program_on_a_robots_host_cannot_read_the_hosts_credential() {
    let tmp = tempfile::tempdir().unwrap();
    let sandboxed = hostile_robot_reads_the_credential(&tmp, "sandboxed", &[]);
    assert!(sandboxed.ends_with("0 of 1 files read"), "{sandboxed}");
    // Positive control: without the sandbox the same program reads it.
    let open = hostile_robot_reads_the_credential(&tmp, "open", &["--no-sandbox"]);
    assert!(open.ends_with("1 of 1 files read"), "{open}");
}

#[test]
fn listening_on_a_port_in_use_is_refused_before_anything_starts() {
    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "in-use");
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let endpoint = format!("tcp/{}", taken.local_addr().unwrap());
    let refused = run(&[
        "run",
        "--listen",
        &endpoint,
        "--remote-robots",
        "23..44",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains(&format!("--listen {endpoint}: cannot listen there")),
        "{stderr}"
    );
    assert!(!out.exists(), "a refused run wrote its --out");
}
