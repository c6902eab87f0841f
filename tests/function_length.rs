//! No function of the project's source, tests and examples is over 100 lines (issue 42),
//! the one generated table aside (`swarm_wire::messages::layouts`, one entry per field of
//! the wire). Lengths are counted as `scripts/code_counts.py` counts them: from the `fn`
//! line to the brace that closes its body, comments after `//` ignored.

mod source;

use std::path::Path;

use source::{CRATES, rust_files};

const LIMIT: usize = 100;

/// Where the project's own Rust lives besides the crates (not `vendor/`, not `target/`).
const OTHER_DIRS: &[&str] = &["tests", "examples", "benches"];

/// Functions allowed over the limit: tables generated from types, one line per entry.
const GENERATED: &[&str] = &["wire/src/messages.rs:layouts"];

/// The name of the function a line starts, if it does.
fn function_name(line: &str) -> Option<&str> {
    let mut words = line.split_whitespace().peekable();
    while let Some(w) = words.next() {
        match w {
            "pub" | "const" | "async" | "unsafe" | "extern" => continue,
            w if w.starts_with("pub(") => continue,
            "fn" => {
                let name = words.next()?;
                let end = name
                    .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .unwrap_or(name.len());
                return (end > 0).then(|| &name[..end]);
            }
            _ => return None,
        }
    }
    None
}

/// `(name, lines)` of every function with a body in `text`.
fn functions(text: &str) -> Vec<(String, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let Some(name) = function_name(line) else {
            continue;
        };
        let (mut depth, mut started) = (0i64, false);
        for (j, l) in lines.iter().enumerate().skip(i) {
            let code = l.split("//").next().unwrap_or("");
            if !started && code.contains(';') && !code.contains('{') {
                break;
            }
            depth += code.matches('{').count() as i64 - code.matches('}').count() as i64;
            started |= code.contains('{');
            if started && depth <= 0 {
                out.push((name.to_string(), j - i + 1));
                break;
            }
        }
    }
    out
}

#[test]
fn the_length_rule_counts_a_function_from_its_line_to_its_closing_brace() {
    let text = "pub fn a(x: u32) -> u32 {\n    // {\n    x\n}\nfn b();\n    pub(crate) fn c() {}\n";
    assert_eq!(
        functions(text),
        [("a".to_string(), 4), ("c".to_string(), 1)]
    );
    assert_eq!(function_name("let f = fn_like();"), None);
}

#[test]
fn no_function_is_over_a_hundred_lines() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in CRATES.iter().chain(OTHER_DIRS) {
        rust_files(&root.join(dir), &mut files);
    }
    assert!(files.len() > 50, "found only {} files", files.len());
    let mut long = Vec::new();
    for file in &files {
        let rel = file.strip_prefix(root).unwrap().display().to_string();
        let text = std::fs::read_to_string(file).unwrap();
        for (name, n) in functions(&text) {
            let at = format!("{rel}:{name}");
            if n > LIMIT && !GENERATED.contains(&at.as_str()) {
                long.push(format!("{at} ({n} lines)"));
            }
        }
    }
    assert!(
        long.is_empty(),
        "functions over {LIMIT} lines:\n{}",
        long.join("\n")
    );
}
