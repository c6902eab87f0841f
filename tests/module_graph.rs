//! No two source files of a crate use each other, directly or around a loop: each module
//! can be read, tested and moved knowing only what it uses.
//!
//! The graph is read from the source: a file's edges are the modules its `crate::…` and
//! `super::…` paths name (brace groups included), outside comments and `#[cfg(test)] mod
//! tests`. A parent module's `mod child;` is not an edge; its bare `child::item` paths are
//! not read either (a parent dispatching to its children is the one direction allowed).

use std::collections::{BTreeMap, BTreeSet};
mod source;

use std::path::{Path, PathBuf};

use source::{CRATES, rust_files};

type Module = Vec<String>;

/// The module a file is: `src/run/mod.rs` is `run`, `src/run/plan.rs` is `run::plan`.
fn module_of(root: &Path, file: &Path) -> Module {
    let rel = file.strip_prefix(root).unwrap().with_extension("");
    let mut parts: Module = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    if parts.len() == 1 && (parts[0] == "main" || parts[0] == "lib") {
        parts.clear();
    }
    parts
}

/// The code of a file without comments and without its unit tests.
fn code_of(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => &text[..i],
        None => text,
    };
    text.lines()
        .map(|line| match line.find("//") {
            Some(i) => &line[..i],
            None => line,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The paths that follow each `crate::` or `super::` in `code`, as segments, with `super`
/// resolved against `module`; brace groups give one path per item.
fn paths_in(code: &str, module: &Module) -> Vec<Module> {
    let mut paths = Vec::new();
    for anchor in ["crate::", "super::"] {
        let mut from = 0;
        while let Some(at) = code[from..].find(anchor).map(|i| i + from) {
            from = at + anchor.len();
            if code[..at].chars().next_back().is_some_and(is_ident) {
                continue;
            }
            let mut base: Module = if anchor == "crate::" {
                Vec::new()
            } else {
                module[..module.len().saturating_sub(1)].to_vec()
            };
            let rest = &code[from..];
            let path: String = rest
                .chars()
                .take_while(|&c| is_ident(c) || c == ':')
                .collect();
            let mut segments: Vec<&str> = path.split("::").filter(|s| !s.is_empty()).collect();
            while segments.first() == Some(&"super") {
                segments.remove(0);
                base.pop();
            }
            base.extend(segments.iter().map(|s| s.to_string()));
            let after = &rest[path.len()..];
            if (path.is_empty() || path.ends_with("::")) && after.starts_with('{') {
                let group = &after[1..after.find('}').unwrap_or(after.len())];
                for item in group.split(',') {
                    let mut p = base.clone();
                    p.extend(
                        item.trim()
                            .split("::")
                            .map(|s| s.trim().to_string())
                            .filter(|s| !s.is_empty() && s.chars().all(is_ident)),
                    );
                    paths.push(p);
                }
            } else {
                paths.push(base);
            }
        }
    }
    paths
}

/// The module graph of one crate: each module and the modules it uses.
fn graph(root: &Path) -> BTreeMap<Module, BTreeSet<Module>> {
    let mut files = Vec::new();
    rust_files(root, &mut files);
    let modules: BTreeMap<Module, PathBuf> = files
        .iter()
        .map(|f| (module_of(root, f), f.clone()))
        .collect();
    let resolve = |path: &Module| -> Option<Module> {
        (0..=path.len())
            .rev()
            .map(|n| path[..n].to_vec())
            .find(|p| modules.contains_key(p))
    };
    modules
        .iter()
        .map(|(module, file)| {
            let code = code_of(&std::fs::read_to_string(file).unwrap());
            let uses = paths_in(&code, module)
                .iter()
                .filter_map(&resolve)
                .filter(|m| m != module && !module.starts_with(m))
                .collect();
            (module.clone(), uses)
        })
        .collect()
}

/// A loop of modules in `graph`, if there is one.
fn a_loop(graph: &BTreeMap<Module, BTreeSet<Module>>) -> Option<Vec<Module>> {
    fn visit(
        at: &Module,
        graph: &BTreeMap<Module, BTreeSet<Module>>,
        path: &mut Vec<Module>,
        done: &mut BTreeSet<Module>,
    ) -> Option<Vec<Module>> {
        if let Some(i) = path.iter().position(|m| m == at) {
            return Some(path[i..].to_vec());
        }
        if done.contains(at) {
            return None;
        }
        path.push(at.clone());
        for next in graph.get(at).into_iter().flatten() {
            if let Some(found) = visit(next, graph, path, done) {
                return Some(found);
            }
        }
        path.pop();
        done.insert(at.clone());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|m| visit(m, graph, &mut Vec::new(), &mut done))
}

#[test]
fn no_two_modules_of_a_crate_use_each_other_directly_or_around_a_loop() {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR"));
    for dir in CRATES {
        let graph = graph(&workspace.join(dir));
        assert!(graph.len() > 1 || *dir != "src", "{dir}: no modules read");
        if let Some(cycle) = a_loop(&graph) {
            let names: Vec<String> = cycle.iter().map(|m| m.join("::")).collect();
            panic!("{dir}: a loop of modules: {}", names.join(" -> "));
        }
    }
}

#[test]
fn the_reader_finds_paths_groups_and_loops() {
    let module: Module = vec!["run".into(), "supervisor".into()];
    let code = code_of(
        "use crate::run::spawner::{self, Refusal};\nuse super::{lifecycle::Role, plan};\n\
         // crate::commented::out\nlet x = crate::exit::bad_input(e);",
    );
    let paths = paths_in(&code, &module);
    let has = |p: &[&str]| paths.iter().any(|q| q == p);
    assert!(has(&["run", "spawner", "self"]), "{paths:?}");
    assert!(has(&["run", "lifecycle", "Role"]), "{paths:?}");
    assert!(has(&["run", "plan"]), "{paths:?}");
    assert!(has(&["exit", "bad_input"]), "{paths:?}");
    assert!(!paths.iter().any(|p| p.contains(&"commented".to_string())));
    let m = |s: &str| -> Module { s.split("::").map(String::from).collect() };
    let mut graph = BTreeMap::new();
    graph.insert(m("a"), BTreeSet::from([m("b")]));
    graph.insert(m("b"), BTreeSet::from([m("c")]));
    graph.insert(m("c"), BTreeSet::from([m("a")]));
    assert_eq!(a_loop(&graph), Some(vec![m("a"), m("b"), m("c")]));
    graph.insert(m("c"), BTreeSet::new());
    assert_eq!(a_loop(&graph), None);
}
