//! The project's own Rust source, for the tests that read it (`module_graph.rs`,
//! `function_length.rs`).

use std::path::{Path, PathBuf};

/// Every crate of the workspace, by its source directory.
pub const CRATES: &[&str] = &[
    "src",
    "config/src",
    "wire/src",
    "world/src",
    "robot/src",
    "monitor/src",
    "transport/src",
    "view/src",
    "netlab/src",
    "bench/src",
];

/// Every `.rs` file under `dir`, into `into`.
pub fn rust_files(dir: &Path, into: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, into);
        } else if path.extension().is_some_and(|e| e == "rs") {
            into.push(path);
        }
    }
}
