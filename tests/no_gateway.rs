//! The default build has no zenoh gateway, and says exactly how to get one.
#![cfg(not(feature = "zenoh"))]

mod common;

use common::*;

#[test]
fn without_the_zenoh_feature_host_and_listen_say_how_to_enable_it() {
    let host = run(&[
        "host",
        "--connect",
        "tcp/127.0.0.1:7447",
        "--robots",
        "0..9",
        "--credential",
        "host-0",
    ]);
    assert_eq!(host.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&host.stderr);
    assert!(
        stderr.contains("cargo build --release --features zenoh"),
        "{stderr}"
    );

    let tmp = tempfile::tempdir().unwrap();
    let out = out_dir(&tmp, "listen");
    let listen = run(&[
        "run",
        "--listen",
        "tcp/127.0.0.1:7447",
        "--remote-robots",
        "23..44",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(listen.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&listen.stderr);
    assert!(
        stderr.contains("--listen") && stderr.contains("--features zenoh"),
        "{stderr}"
    );
    assert!(!out.exists());
}
