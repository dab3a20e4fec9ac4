//! The shape of the house, checked as a maintainer would: the Python wheel compiles no
//! command-line crate, no two modules of a crate import each other (directly or round a loop),
//! `main.rs` stays short and no source file grows past 600 lines.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

const CRATES: [&str; 4] = ["halfcar-core", "halfcar-study", "halfcar-cli", "halfcar-py"];
const MAX_LINES: usize = 600;
const MAX_MAIN_LINES: usize = 120;

fn repo_root() -> PathBuf {
    // These tests belong to crates/halfcar-cli (see its Cargo.toml).
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module path of a source file below `src` (`ode::dopri5` for `src/ode/dopri5.rs`); `None`
/// for the crate root.
fn module_of(src: &Path, file: &Path) -> Option<String> {
    let relative = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = relative
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    match parts.as_slice() {
        [] => None,
        [only] if only == "lib" || only == "main" => None,
        _ => Some(parts.join("::")),
    }
}

/// The text of a source file without comments and without its inline test module.
fn code_of(text: &str) -> String {
    let code = match text.find("#[cfg(test)]") {
        Some(at) => &text[..at],
        None => text,
    };
    code.lines()
        .map(|line| line.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every `crate::a::b` path a piece of code names, with `crate::a::{b, c::d}` groups expanded.
fn crate_paths(code: &str) -> Vec<Vec<String>> {
    let mut paths = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("crate::") {
        rest = &rest[at + "crate::".len()..];
        let mut prefix = Vec::new();
        let mut chars = rest;
        loop {
            let word: String = chars
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            chars = &chars[word.len()..];
            if word.is_empty() {
                break;
            }
            prefix.push(word);
            if let Some(after) = chars.strip_prefix("::") {
                chars = after;
                if let Some(group) = chars.strip_prefix('{') {
                    let end = group.find('}').unwrap_or(group.len());
                    for item in group[..end].split(',') {
                        let mut path = prefix.clone();
                        path.extend(
                            item.trim()
                                .split("::")
                                .map(|s| s.split_whitespace().next().unwrap_or("").to_owned())
                                .filter(|s| !s.is_empty() && s != "self"),
                        );
                        paths.push(path);
                    }
                    prefix.clear();
                    break;
                }
            } else {
                break;
            }
        }
        if !prefix.is_empty() {
            paths.push(prefix);
        }
    }
    paths
}

/// The module graph of one crate: which modules each module's code names (its own children and
/// parents aside, which a folder module re-exports by design).
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let modules: BTreeMap<String, String> = files
        .iter()
        .filter_map(|f| Some((module_of(src, f)?, code_of(&fs::read_to_string(f).unwrap()))))
        .collect();
    let mut graph = BTreeMap::new();
    for (name, code) in &modules {
        let mut uses = BTreeSet::new();
        for path in crate_paths(code) {
            let target = (1..=path.len())
                .rev()
                .map(|k| path[..k].join("::"))
                .find(|candidate| modules.contains_key(candidate));
            if let Some(target) = target {
                let related = target == *name
                    || target.starts_with(&format!("{name}::"))
                    || name.starts_with(&format!("{target}::"));
                if !related {
                    uses.insert(target);
                }
            }
        }
        graph.insert(name.clone(), uses);
    }
    graph
}

/// A loop of modules, if the graph has one.
fn find_loop(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        stack: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = stack.iter().position(|n| n == node) {
            let mut found = stack[at..].to_vec();
            found.push(node.to_owned());
            return Some(found);
        }
        if done.contains(node) {
            return None;
        }
        stack.push(node.to_owned());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(found) = visit(next, graph, stack, done) {
                return Some(found);
            }
        }
        stack.pop();
        done.insert(node.to_owned());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|node| visit(node, graph, &mut Vec::new(), &mut done))
}

#[test]
fn no_module_of_any_crate_imports_round_a_loop() {
    for krate in CRATES {
        let graph = module_graph(&repo_root().join("crates").join(krate).join("src"));
        assert!(graph.len() > 1, "{krate}: no modules found");
        if let Some(found) = find_loop(&graph) {
            panic!(
                "{krate}: the modules import each other: {}",
                found.join(" -> ")
            );
        }
    }
}

#[test]
fn the_loop_finder_finds_a_loop() {
    let mut graph = BTreeMap::new();
    graph.insert("a".to_owned(), BTreeSet::from(["b".to_owned()]));
    graph.insert("b".to_owned(), BTreeSet::from(["c".to_owned()]));
    graph.insert("c".to_owned(), BTreeSet::from(["a".to_owned()]));
    assert_eq!(find_loop(&graph).map(|l| l.len()), Some(4));
    graph.insert("c".to_owned(), BTreeSet::new());
    assert_eq!(find_loop(&graph), None);
    let paths = crate_paths("use crate::config::{node::Value, Study};\nlet x = crate::keys::A;");
    assert!(paths.contains(&vec!["config".into(), "node".into(), "Value".into()]));
    assert!(paths.contains(&vec!["keys".into(), "A".into()]));
}

#[test]
fn no_source_file_is_over_600_lines_and_main_is_short() {
    let mut files = Vec::new();
    for krate in CRATES {
        rust_files(&repo_root().join("crates").join(krate), &mut files);
    }
    rust_files(&repo_root().join("tests"), &mut files);
    for file in &files {
        let lines = fs::read_to_string(file).unwrap().lines().count();
        assert!(lines <= MAX_LINES, "{} has {lines} lines", file.display());
    }
    let main = repo_root().join("crates/halfcar-cli/src/main.rs");
    let lines = fs::read_to_string(main).unwrap().lines().count();
    assert!(lines < MAX_MAIN_LINES, "main.rs has {lines} lines");
}

#[test]
fn the_python_wheel_compiles_no_command_line_crate() {
    let output = Command::new(env!("CARGO"))
        .args([
            "tree",
            "-p",
            "halfcar-py",
            "-e",
            "normal",
            "--prefix",
            "none",
        ])
        .args(["--format", "{p}"])
        .current_dir(repo_root())
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let tree = String::from_utf8(output.stdout).unwrap();
    let names: BTreeSet<&str> = tree.lines().filter_map(|l| l.split(' ').next()).collect();
    assert!(
        names.contains("halfcar-study") && names.contains("pyo3"),
        "{tree}"
    );
    for banned in [
        "clap",
        "clap_complete",
        "plotters",
        "indicatif",
        "ctrlc",
        "halfcar-cli",
    ] {
        assert!(!names.contains(banned), "the wheel compiles {banned}");
    }
}

#[test]
fn the_readmes_rust_snippet_is_the_compiled_example() {
    let readme = fs::read_to_string(repo_root().join("README.md")).unwrap();
    let start = readme
        .find("```rust\n")
        .expect("the README has a Rust snippet")
        + "```rust\n".len();
    let end = start + readme[start..].find("```").unwrap();
    let example = repo_root().join("crates/halfcar-core/examples/battery_position.rs");
    assert_eq!(
        &readme[start..end],
        fs::read_to_string(&example).unwrap(),
        "the README's snippet and {} differ: `cargo test` compiles the example, so the snippet must be it",
        example.display()
    );
}
