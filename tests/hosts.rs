//! Several robots' hosts, each a host of its own: every `swarm host` runs in its own network
//! namespace, linked to the run's namespace by a veth pair on a bridge, with a private
//! tmpfs on `/dev/shm` (`swarm_netlab`). The hosts share nothing with the run but the
//! link. Where the machine does not allow namespaces, these tests say so and skip.
#![cfg(feature = "zenoh")]

mod common;

use std::path::{Path, PathBuf};
use std::process::Child;
use std::time::{Duration, Instant};

use common::*;
use swarm_netlab::{Impairment, Lab};

/// The port the run listens on in its own namespace.
const PORT: u16 = 7447;

/// A lab of `hosts` robots' hosts, or `None` (with the reason printed) where namespaces
/// are not available.
fn lab(hosts: usize) -> Option<Lab> {
    if let Err(why) = Lab::available() {
        cannot_run_here(&why);
        return None;
    }
    Some(Lab::new(hosts).expect("a lab of hosts of their own"))
}

fn endpoint(lab: &Lab) -> String {
    format!("tcp/{}:{PORT}", lab.run_address())
}

/// `swarm run --listen` in the run's namespace with `remote` robots' ranges.
fn start_run(lab: &Lab, out: &Path, remote: &str, extra: &[&str]) -> Child {
    let ep = endpoint(lab);
    let mut args = vec![
        "run",
        "--quiet",
        "--listen",
        &ep,
        "--remote-robots",
        remote,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    spawn_piped(lab.run_command(&swarm_bin(), &args))
}

/// `swarm host` for `robots` (share `k` of the run in `out`) on lab host `k`, named
/// `lab<k>`, with the credential the run wrote; what it leaves in its private `/dev/shm`
/// is listed in the returned file.
fn start_host(lab: &Lab, tmp: &Path, out: &Path, k: usize, robots: &str) -> (Child, PathBuf) {
    let left = tmp.join(format!("left-{k}"));
    let name = format!("lab{k}");
    let ep = endpoint(lab);
    let credential = credential(out, k);
    let args = [
        "host",
        "--quiet",
        "--connect",
        &ep,
        "--robots",
        robots,
        "--credential",
        &credential,
        "--name",
        &name,
    ];
    (
        spawn_piped(lab.host_command(k, &swarm_bin(), args, &left)),
        left,
    )
}

/// The all-local ring10 trace for the run's arguments `extra`.
fn local_trace(tmp: &Path, extra: &[&str]) -> Vec<u8> {
    let out = tmp.join("local");
    let mut args = vec!["run", "--quiet", "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    run_ok(&args);
    std::fs::read(out.join("trace.csv")).unwrap()
}

/// The host's private `/dev/shm` was empty when it exited.
fn assert_host_left_nothing(left: &Path) {
    let names = std::fs::read_to_string(left).expect("the host's /dev/shm was listed");
    assert!(
        names.trim().is_empty(),
        "left in the host's /dev/shm: {names}"
    );
}

fn assert_nothing_left(lab: &Lab, run: &str) {
    assert!(shm_files_of(run).is_empty(), "run's shared memory left");
    assert!(lab.pids().is_empty(), "processes left: {:?}", lab.pids());
}

const THREE_SHARES: [&str; 3] = ["15..24", "25..34", "35..44"];

#[test]
fn three_hosts_in_namespaces_of_their_own_give_the_all_local_trace_and_lose_nothing() {
    let Some(lab) = lab(3) else { return };
    let tmp = tempfile::tempdir().unwrap();
    let want = local_trace(tmp.path(), &[]);
    let out = tmp.path().join("hosted");
    let run = start_run(&lab, &out, &THREE_SHARES.join(","), &[]);
    let hosts: Vec<_> = (0..3)
        .map(|k| start_host(&lab, tmp.path(), &out, k, THREE_SHARES[k]))
        .collect();
    for (k, (host, left)) in hosts.into_iter().enumerate() {
        let (code, err) = finish(host, Duration::from_secs(120), "swarm host");
        assert_eq!(code, Some(0), "host {k}: {err}");
        assert_host_left_nothing(&left);
    }
    let (code, err) = finish(run, Duration::from_secs(120), "swarm run");
    assert_eq!(code, Some(0), "{err}");

    let r = report(&out);
    assert_eq!(r["lost"], 0);
    let hosts: Vec<(String, String, bool)> = r["remote_hosts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|h| {
            (
                h["host"].as_str().unwrap().to_string(),
                h["robots"].as_str().unwrap().to_string(),
                h["lost_from_tick"].is_null(),
            )
        })
        .collect();
    let expected: Vec<(String, String, bool)> = (0..3)
        .map(|k| (format!("lab{k}"), THREE_SHARES[k].to_string(), true))
        .collect();
    assert_eq!(hosts, expected);
    let got = std::fs::read(out.join("trace.csv")).unwrap();
    assert!(got == want, "the trace differs from the all-local run's");
    assert_nothing_left(&lab, r["run"].as_str().unwrap());
}

#[test]
fn a_delayed_lossy_link_still_gives_the_all_local_trace() {
    let Some(lab) = lab(1) else { return };
    let tmp = tempfile::tempdir().unwrap();
    let netem = Impairment::DelayLoss {
        delay_ms: 5,
        loss_percent: 1.0,
    };
    // A slow link whose short queue overflows: loss TCP must repair, where netem is missing.
    let slow = Impairment::SlowLink {
        kbit: 2000,
        burst: 2000,
        limit: 4000,
    };
    let impairment = match lab.impair(0, &netem) {
        Ok(()) => {
            eprintln!("link: netem delay 5 ms, loss 1 % on both ends");
            netem
        }
        Err(why) => {
            eprintln!(
                "netem is not available on this kernel ({why}); the link is a 2 Mbit/s \
                 token bucket with a 4 kB queue instead"
            );
            lab.impair(0, &slow).expect("tbf is available");
            slow
        }
    };
    // Lockstep over a link that loses a packet nearly every tick (TCP's retransmission
    // timeout each time): a short run.
    let args = ["--ticks", "100"];
    let want = local_trace(tmp.path(), &args);
    let out = tmp.path().join("impaired");
    let started = Instant::now();
    let run = start_run(&lab, &out, "23..44", &args);
    let (host, left) = start_host(&lab, tmp.path(), &out, 0, "23..44");
    let (code, err) = finish(host, Duration::from_secs(300), "swarm host");
    assert_eq!(code, Some(0), "{err}");
    let (code, err) = finish(run, Duration::from_secs(300), "swarm run");
    assert_eq!(code, Some(0), "{err}");
    let dropped = lab.dropped(0);
    eprintln!(
        "{impairment:?}: 100 ticks in {:.1} s, {dropped} packets dropped on the link",
        started.elapsed().as_secs_f64()
    );
    if matches!(impairment, Impairment::SlowLink { .. }) {
        assert!(
            dropped > 0,
            "the slow link never dropped a packet: no loss was tested"
        );
    }
    let r = report(&out);
    assert_eq!(r["lost"], 0);
    let got = std::fs::read(out.join("trace.csv")).unwrap();
    assert!(got == want, "the trace over the impaired link differs");
    assert_host_left_nothing(&left);
    assert_nothing_left(&lab, r["run"].as_str().unwrap());
}

/// The link lease: the run's deadline `--deadline`, as the tests below set it.
const LEASE_S: f64 = 2.0;

/// Seconds since midnight UTC of `t`.
fn seconds_of_day(t: std::time::SystemTime) -> f64 {
    let since = t.duration_since(std::time::UNIX_EPOCH).unwrap();
    (since.as_secs() % 86_400) as f64 + f64::from(since.subsec_micros()) * 1e-6
}

/// Seconds since midnight UTC of a log line's timestamp (`2026-12-17T17:25:13.585520Z`).
fn logged_at(line: &str) -> f64 {
    let time = line
        .split_whitespace()
        .next()
        .and_then(|stamp| stamp.split('T').nth(1))
        .unwrap_or_else(|| panic!("no timestamp in {line}"));
    let parts: Vec<f64> = time
        .trim_end_matches('Z')
        .split(':')
        .map(|p| p.parse().unwrap())
        .collect();
    parts[0] * 3600.0 + parts[1] * 60.0 + parts[2]
}

#[test]
fn a_link_taken_down_is_reported_within_the_lease_and_its_robots_count_as_lost() {
    let Some(lab) = lab(2) else { return };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("cut");
    let lease = LEASE_S.to_string();
    let run = start_run(
        &lab,
        &out,
        "15..29,30..44",
        &["--ticks", "3000", "--deadline", &lease],
    );
    let (kept, kept_left) = start_host(&lab, tmp.path(), &out, 0, "15..29");
    let (cut, cut_left) = start_host(&lab, tmp.path(), &out, 1, "30..44");
    wait_for_trace(&out, 200_000);
    lab.set_link(1, false).unwrap();
    let down = Instant::now();
    let down_at = seconds_of_day(std::time::SystemTime::now());
    let (code, err) = finish(cut, Duration::from_secs(60), "the cut-off swarm host");
    let noticed = down.elapsed().as_secs_f64();
    eprintln!("the cut-off host noticed after {noticed:.2} s (lease {LEASE_S} s)");
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("link"), "the host says why: {err}");
    assert!(
        noticed < 3.0 * LEASE_S + 5.0,
        "noticed only after {noticed:.1} s"
    );
    assert_host_left_nothing(&cut_left);
    let (code, err) = finish(kept, Duration::from_secs(120), "the other swarm host");
    assert_eq!(code, Some(0), "{err}");
    assert_host_left_nothing(&kept_left);
    let (code, err) = finish(run, Duration::from_secs(120), "swarm run");
    assert_eq!(code, Some(0), "{err}");
    let warning = err
        .lines()
        .find(|l| l.contains("robots' host lab1 (robots 30..44) was lost at tick"))
        .unwrap_or_else(|| panic!("the run names the host: {err}"));
    let seen = logged_at(warning) - down_at;
    eprintln!("the run warned {seen:.2} s after the link went down (lease {LEASE_S} s)");
    assert!(
        seen > 0.0 && seen < 2.0 * LEASE_S + 1.0,
        "warned after {seen:.1} s"
    );

    let r = report(&out);
    assert_eq!(r["complete"], true);
    let hosts = r["remote_hosts"].as_array().unwrap();
    assert!(hosts[0]["lost_from_tick"].is_null());
    let from = hosts[1]["lost_from_tick"].as_u64().expect("lab1 lost");
    assert!(from > 1 && from < 3000, "lost from tick {from}");
    assert_eq!(r["lost"].as_u64().unwrap(), 15 * (3000 - from + 1));
    assert_nothing_left(&lab, r["run"].as_str().unwrap());
}

#[test]
fn a_link_back_within_the_lease_loses_nothing() {
    let Some(lab) = lab(1) else { return };
    let tmp = tempfile::tempdir().unwrap();
    // A lease of 4 s and a link down for 1 s: TCP's retransmissions bring it back in time.
    let args = ["--ticks", "1500", "--deadline", "4"];
    let want = local_trace(tmp.path(), &args);
    let out = tmp.path().join("blink");
    let run = start_run(&lab, &out, "23..44", &args);
    let (host, left) = start_host(&lab, tmp.path(), &out, 0, "23..44");
    wait_for_trace(&out, 100_000);
    lab.set_link(0, false).unwrap();
    std::thread::sleep(Duration::from_secs(1));
    lab.set_link(0, true).unwrap();
    let (code, err) = finish(host, Duration::from_secs(120), "swarm host");
    assert_eq!(code, Some(0), "{err}");
    let (code, err) = finish(run, Duration::from_secs(120), "swarm run");
    assert_eq!(code, Some(0), "{err}");
    let r = report(&out);
    assert_eq!(r["lost"], 0);
    assert!(r["remote_hosts"][0]["lost_from_tick"].is_null());
    let got = std::fs::read(out.join("trace.csv")).unwrap();
    assert!(got == want, "the trace differs after the link blinked");
    assert_host_left_nothing(&left);
    assert_nothing_left(&lab, r["run"].as_str().unwrap());
}
