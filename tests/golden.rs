//! Traces that must not change: every case of `tests/golden/cases.txt` run now gives the
//! trace whose SHA-256 `tests/golden/traces.sha256` recorded (from commit 89eab63, before
//! the workspace was reorganised; `scripts/golden-traces.sh` regenerates it when a change is
//! meant to change traces).

mod common;

use std::collections::BTreeMap;
use std::time::Duration;

use common::*;

fn cases() -> Vec<(String, Vec<String>)> {
    include_str!("golden/cases.txt")
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (name, args) = l.split_once('|').expect("name | args");
            let args = args.split_whitespace().map(String::from).collect();
            (name.trim().to_string(), args)
        })
        .collect()
}

fn recorded() -> BTreeMap<String, String> {
    include_str!("golden/traces.sha256")
        .lines()
        .filter_map(|l| l.split_once("  "))
        .map(|(hash, name)| (name.trim().to_string(), hash.to_string()))
        .collect()
}

fn sha256_of(path: &std::path::Path) -> String {
    let out = std::process::Command::new("sha256sum")
        .arg(path)
        .output()
        .expect("sha256sum runs");
    String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .next()
        .unwrap_or_default()
        .to_string()
}

/// Runs one case into `dir`; a case with `--remote-robots` gets its robots' host.
fn run_case(args: &[String], dir: &std::path::Path) -> bool {
    let mut full: Vec<String> = vec!["run".into(), "--quiet".into(), "--out".into()];
    full.push(dir.display().to_string());
    full.extend(args.iter().cloned());
    let Some(at) = args.iter().position(|a| a == "--remote-robots") else {
        return run_ok(&full.iter().map(String::as_str).collect::<Vec<_>>())
            .status
            .success();
    };
    if !cfg!(feature = "zenoh") {
        return false;
    }
    let endpoint = free_endpoint();
    full.extend(["--listen".into(), endpoint.clone()]);
    let main = spawn(&full.iter().map(String::as_str).collect::<Vec<_>>());
    let host = spawn(&[
        "host",
        "--quiet",
        "--connect",
        &endpoint,
        "--robots",
        &args[at + 1],
        "--credential",
        &credential(dir, 0),
        "--name",
        "golden",
    ]);
    let limit = Duration::from_secs(120);
    let (host_code, _) = finish(host, limit, "swarm host");
    let (main_code, stderr) = finish(main, limit, "swarm run");
    assert_eq!(main_code, Some(0), "{stderr}");
    host_code == Some(0)
}

#[test]
fn traces_are_byte_identical_to_the_ones_recorded_before_the_reorganisation() {
    let tmp = tempfile::tempdir().unwrap();
    let recorded = recorded();
    let mut checked = 0;
    for (name, args) in cases() {
        if args.iter().any(|a| a == "--remote-robots") && !cfg!(feature = "zenoh") {
            eprintln!("{name}: needs the zenoh feature, not run in this build");
            continue;
        }
        let dir = tmp.path().join(&name);
        assert!(run_case(&args, &dir), "{name}: the run failed");
        let got = sha256_of(&dir.join("trace.csv"));
        let want = recorded
            .get(&name)
            .unwrap_or_else(|| panic!("{name}: no recorded hash"));
        assert_eq!(
            &got, want,
            "{name}: trace.csv differs from the recorded one"
        );
        checked += 1;
    }
    eprintln!("{checked} traces byte-identical to the recorded ones");
    assert!(checked >= 8);
}
