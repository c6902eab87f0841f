//! `swarm view` reads files anyone could have written: a run directory whose trace,
//! positions or report does not fit its own spec is refused with exit 2 naming the line
//! and the field, before anything the size of a crafted number is allocated.

mod common;

use std::path::Path;

use common::*;

/// `swarm view DIR` for a moment: its exit code and stderr.
fn view(dir: &Path) -> (Option<i32>, String) {
    let out = swarm()
        .args(["view", "--for-seconds", "0.2"])
        .arg(dir)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A copy of the finished run in `from` named `name`, with `file` replaced by `bytes`.
fn crafted(tmp: &Path, from: &Path, name: &str, file: &str, bytes: &[u8]) -> std::path::PathBuf {
    let dir = tmp.join(name);
    std::fs::create_dir_all(&dir).unwrap();
    for entry in std::fs::read_dir(from).unwrap().flatten() {
        if entry.path().is_file() {
            std::fs::copy(entry.path(), dir.join(entry.file_name())).unwrap();
        }
    }
    std::fs::write(dir.join(file), bytes).unwrap();
    dir
}

#[test]
fn a_run_directory_that_does_not_fit_its_own_spec_is_refused_naming_the_line_and_field() {
    let tmp = tempfile::tempdir().unwrap();
    let run = out_dir(&tmp, "real");
    run_ok(&["run", "--quiet", "--out", run.to_str().unwrap()]);
    // Positive control: the real run is served.
    let (code, stderr) = view(&run);
    assert_eq!(code, Some(0), "{stderr}");

    let header = "tick,robot,true_cell,estimate,collided,entropy\n";
    let trace = |row: &str| format!("{header}{row}\n").into_bytes();
    let cases: [(&str, &str, Vec<u8>, &str); 8] = [
        (
            "tick-far-ahead",
            "trace.csv",
            trace("4294967295,0,0,0,0,0.5"),
            "line 2: tick 4294967295 is not in 1..=300",
        ),
        (
            "cell-60000",
            "trace.csv",
            trace("1,0,0,60000,0,0.5"),
            "line 2: estimate 60000 is not in 0..10",
        ),
        (
            "robot-1000",
            "trace.csv",
            trace("1,1000,0,0,0,0.5"),
            "line 2: robot 1000 is not in 0..45",
        ),
        (
            "entropy-nan",
            "trace.csv",
            trace("1,0,0,0,0,NaN"),
            "line 2: entropy NaN",
        ),
        (
            "bit-7",
            "trace.csv",
            trace("1,0,0,0,7,0.5"),
            "line 2: not a trace row",
        ),
        (
            "out-of-order",
            "trace.csv",
            format!("{header}2,0,0,0,0,0.5\n1,0,0,0,0,0.5\n").into_bytes(),
            "line 3: tick 1 after tick 2",
        ),
        (
            "positions-of-four-billion-robots",
            "positions.bin",
            [1u32.to_le_bytes(), u32::MAX.to_le_bytes()].concat(),
            "positions.bin: a record cut short",
        ),
        (
            "report-cut-short",
            "report.json",
            b"{\"run\": \"abc\", \"scen".to_vec(),
            "report.json: corrupt: EOF while parsing",
        ),
    ];
    for (name, file, bytes, expected) in cases {
        let dir = crafted(tmp.path(), &run, name, file, &bytes);
        let (code, stderr) = view(&dir);
        assert_eq!(code, Some(2), "{name}: {stderr}");
        assert!(stderr.contains(expected), "{name}: {stderr}");
    }
    // A trace bigger than the run could have written is refused before it is read.
    let mut big = header.as_bytes().to_vec();
    big.resize(10_000_000, b'1');
    let dir = crafted(tmp.path(), &run, "too-big", "trace.csv", &big);
    let (code, stderr) = view(&dir);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("more than a run of 300 ticks and 45 robots can write"),
        "{stderr}"
    );
}
