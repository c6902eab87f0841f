//! Every malformed scenario and flag combination in `tests/bad_input/` (one file each,
//! named after what is wrong) must exit with code 2, name the field at fault, and create
//! nothing under `--out`.
//!
//! `*.toml`: a scenario whose first line is `# expect: <field>`; it is run with
//! `swarm run --scenario <file>`. `*.args`: line 1 the arguments, line 2 `expect: <field>`.

mod common;

use std::path::Path;

use common::*;

fn check(name: &str, args: &[String], expected: &str, out: &Path) -> Result<(), String> {
    let mut all: Vec<String> = args.to_vec();
    let has_out = all.iter().any(|a| a == "--out");
    if !has_out && matches!(all[0].as_str(), "run" | "collide" | "bench") {
        all.extend(["--out".to_string(), out.display().to_string()]);
    }
    let result = swarm().args(&all).output().map_err(|e| e.to_string())?;
    let stderr = String::from_utf8_lossy(&result.stderr);
    if result.status.code() != Some(2) {
        return Err(format!(
            "{name}: exit {:?}, expected 2; stderr: {stderr}",
            result.status.code()
        ));
    }
    if !stderr.contains(expected) {
        return Err(format!(
            "{name}: message does not name `{expected}`: {stderr}"
        ));
    }
    if stderr
        .trim()
        .lines()
        .filter(|l| l.starts_with("error"))
        .count()
        != 1
    {
        return Err(format!("{name}: expected one error message: {stderr}"));
    }
    if out.exists() {
        return Err(format!("{name}: created {}", out.display()));
    }
    Ok(())
}

#[test]
fn every_malformed_scenario_and_flag_exits_2_naming_the_field_and_writes_nothing() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_input");
    let tmp = tempfile::tempdir().unwrap();
    let mut cases = 0;
    let mut failures = Vec::new();
    let mut entries: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path.file_stem().unwrap().to_string_lossy().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        let out = tmp.path().join(&name);
        let (args, expected): (Vec<String>, String) =
            match path.extension().and_then(|e| e.to_str()) {
                Some("toml") => {
                    let expected = text
                        .lines()
                        .next()
                        .unwrap()
                        .trim_start_matches("# expect:")
                        .trim();
                    (
                        vec![
                            "run".into(),
                            "--scenario".into(),
                            path.display().to_string(),
                        ],
                        expected.to_string(),
                    )
                }
                Some("args") => {
                    let mut lines = text.lines();
                    let args = lines
                        .next()
                        .unwrap()
                        .split_whitespace()
                        .map(String::from)
                        .collect();
                    let expected = lines.next().unwrap().trim_start_matches("expect:").trim();
                    (args, expected.to_string())
                }
                _ => continue,
            };
        cases += 1;
        if let Err(e) = check(&name, &args, &expected, &out) {
            failures.push(e);
        }
    }
    assert!(cases >= 20, "only {cases} cases in {}", dir.display());
    assert!(
        failures.is_empty(),
        "{} of {cases} cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
