//! `--trace-format parquet`: the same rows and values as `trace.csv`, missing estimates
//! included (lost and late robots leave nulls where the CSV leaves empty fields), and
//! `swarm view` replays either.

mod common;

use std::path::Path;

use common::*;
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::Field;

/// One trace row as values: tick, robot, true cell, estimate, collided, entropy.
type Values = (
    u32,
    u32,
    Option<u32>,
    Option<u32>,
    Option<bool>,
    Option<f64>,
);

fn csv_values(dir: &Path) -> Vec<Values> {
    let opt = |s: &str| (!s.is_empty()).then(|| s.parse::<u32>().unwrap());
    trace_rows(dir)
        .iter()
        .map(|r| {
            (
                r[0].parse().unwrap(),
                r[1].parse().unwrap(),
                opt(&r[2]),
                opt(&r[3]),
                (!r[4].is_empty()).then(|| &r[4] == "1"),
                (!r[5].is_empty()).then(|| r[5].parse::<f64>().unwrap()),
            )
        })
        .collect()
}

fn parquet_values(dir: &Path) -> Vec<Values> {
    let file = std::fs::File::open(dir.join("trace.parquet")).unwrap();
    let reader = SerializedFileReader::new(file).unwrap();
    let int = |f: &Field| match f {
        Field::Int(v) => Some(*v as u32),
        Field::Null => None,
        other => panic!("not an int: {other:?}"),
    };
    reader
        .get_row_iter(None)
        .unwrap()
        .map(|row| {
            let row = row.unwrap();
            let f: Vec<&Field> = row.get_column_iter().map(|(_, f)| f).collect();
            (
                int(f[0]).unwrap(),
                int(f[1]).unwrap(),
                int(f[2]),
                int(f[3]),
                match f[4] {
                    Field::Bool(b) => Some(*b),
                    _ => None,
                },
                match f[5] {
                    Field::Double(h) => Some(*h),
                    _ => None,
                },
            )
        })
        .collect()
}

/// A ring10 run with robot 7 silent (late every tick) and robot 30 gone after its hello
/// (lost every tick), with `extra` flags.
fn faulty_run(out: &Path, extra: &[&str]) {
    let misbehaving = example("misbehaving_robot");
    let silent = format!("7=env MISBEHAVE=silent {}", misbehaving.display());
    let gone = format!(
        "30=env MISBEHAVE=exit-after-hello MISBEHAVE_AFTER_MS=300 {}",
        misbehaving.display()
    );
    let mut args = vec![
        "run",
        "--ticks",
        "120",
        "--deadline",
        "0.5",
        "--robot-cmd",
        &silent,
        "--robot-cmd",
        &gone,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run_ok(&args);
}

#[test]
fn a_parquet_trace_holds_the_csv_traces_rows_value_for_value_missing_estimates_included() {
    let tmp = tempfile::tempdir().unwrap();
    let (csv, parquet) = (out_dir(&tmp, "csv"), out_dir(&tmp, "parquet"));
    faulty_run(&csv, &[]);
    faulty_run(&parquet, &["--trace-format", "parquet"]);
    assert!(
        !parquet.join("trace.csv").exists(),
        "one trace, in the format asked for"
    );
    let (a, b) = (csv_values(&csv), parquet_values(&parquet));
    assert_eq!(a.len(), 45 * 120);
    let missing = a.iter().filter(|r| r.3.is_none()).count();
    assert_eq!(missing, 2 * 120, "robots 7 and 30 answer no tick");
    assert_eq!(a, b, "the Parquet trace differs from the CSV one");
    // Both reports say the same (the trace's format changes nothing else).
    let (ra, rb) = (report(&csv), report(&parquet));
    assert_eq!(ra["accuracy"], rb["accuracy"]);
    assert_eq!((&ra["lost"], &ra["late"]), (&rb["lost"], &rb["late"]));
}

#[test]
fn swarm_view_replays_a_parquet_trace_as_it_does_the_csv_one() {
    let tmp = tempfile::tempdir().unwrap();
    let (csv, parquet) = (out_dir(&tmp, "csv"), out_dir(&tmp, "parquet"));
    for (dir, format) in [(&csv, "csv"), (&parquet, "parquet")] {
        run_ok(&[
            "run",
            "--ticks",
            "80",
            "--trace-format",
            format,
            "--quiet",
            "--out",
            dir.to_str().unwrap(),
        ]);
    }
    let (a, b) = (
        replayed_json(&csv, "/points"),
        replayed_json(&parquet, "/points"),
    );
    assert_eq!(a["points"].as_array().unwrap().len(), 80);
    assert_eq!(a, b);
    // A trace.parquet that is not one: refused, naming the file, exit 2.
    std::fs::write(parquet.join("trace.parquet"), b"PAR1 not a parquet file").unwrap();
    let out = run(&[
        "view",
        parquet.to_str().unwrap(),
        "--addr",
        "127.0.0.1:0",
        "--for-seconds",
        "1",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("trace.parquet"), "{err}");
}
