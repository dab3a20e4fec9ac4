//! The shape of the house, checked as a maintainer would: the Python wheel compiles no
//! command-line crate, no two modules of a crate import each other (directly or round a loop),
//! `main.rs` stays short and no source file grows past 600 lines.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

const CRATES: [&str; 6] = [
    "halfcar-core",
    "halfcar-study",
    "halfcar-design",
    "halfcar-cli",
    "halfcar-fmi",
    "halfcar-py",
];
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

/// Every path of two or more segments a piece of code names (`crate::a::b`, `super::c`,
/// `child::d`), the root segment kept, with `a::{b, c::{d, e}}` groups expanded.
fn paths_named(code: &str) -> Vec<Vec<String>> {
    fn word(s: &str) -> &str {
        let end = s
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(s.len());
        &s[..end]
    }
    /// The paths of `rest` after `prefix`; returns what follows them.
    fn path_from<'a>(
        mut rest: &'a str,
        mut prefix: Vec<String>,
        out: &mut Vec<Vec<String>>,
    ) -> &'a str {
        loop {
            rest = rest.trim_start();
            if let Some(group) = rest.strip_prefix('{') {
                rest = group;
                loop {
                    rest = rest.trim_start();
                    if let Some(after) = rest.strip_prefix('}') {
                        return after;
                    }
                    if let Some(after) = rest.strip_prefix(',') {
                        rest = after;
                        continue;
                    }
                    if rest.is_empty() {
                        return rest;
                    }
                    let before = rest.len();
                    rest = path_from(rest, prefix.clone(), out);
                    if rest.len() == before {
                        // Not a path (`*`, `self`, `as` …): skip one character.
                        rest = &rest[rest.chars().next().map_or(0, char::len_utf8)..];
                    }
                }
            }
            let w = word(rest);
            if w.is_empty() {
                break;
            }
            rest = &rest[w.len()..];
            if w != "self" || prefix.is_empty() {
                prefix.push(w.to_owned());
            }
            match rest.strip_prefix("::") {
                Some(after) => rest = after,
                None => break,
            }
        }
        if prefix.len() >= 2 {
            out.push(prefix);
        }
        rest
    }
    let mut paths = Vec::new();
    let bytes = code.as_bytes();
    let mut at = 0;
    while let Some(found) = code[at..].find("::") {
        let colons = at + found;
        // The start of the identifier before `::`, if it begins a path.
        let mut start = colons;
        while start > 0 && (bytes[start - 1].is_ascii_alphanumeric() || bytes[start - 1] == b'_') {
            start -= 1;
        }
        let begins = start < colons
            && (start < 2 || &code[start - 2..start] != "::")
            && !bytes[start].is_ascii_digit();
        if begins {
            let rest = path_from(&code[start..], Vec::new(), &mut paths);
            at = code.len() - rest.len();
            at = at.max(colons + 2);
        } else {
            at = colons + 2;
        }
    }
    paths
}

/// The module path a named path starts from in module `name` (`crate::a` from the crate root,
/// `super::b` from the parent, `c::d` from a child of `name`), as module segments.
fn absolute(
    name: &[String],
    path: &[String],
    modules: &BTreeMap<String, String>,
) -> Option<Vec<String>> {
    match path[0].as_str() {
        "crate" => Some(path[1..].to_vec()),
        "self" => Some(name.iter().chain(&path[1..]).cloned().collect()),
        "super" => {
            let mut base = name.to_vec();
            let mut rest = path;
            while rest.first().is_some_and(|s| s == "super") {
                base.pop()?;
                rest = &rest[1..];
            }
            Some(base.into_iter().chain(rest.iter().cloned()).collect())
        }
        child => {
            let mut candidate = name.to_vec();
            candidate.push(child.to_owned());
            modules
                .contains_key(&candidate.join("::"))
                .then(|| name.iter().chain(path).cloned().collect())
        }
    }
}

/// A module's code split into its re-exports (`pub use …;` statements, which hand names on) and
/// the rest.
fn split_reexports(code: &str) -> (Vec<&str>, String) {
    let mut reexports = Vec::new();
    let mut rest = String::new();
    let mut at = 0;
    for (start, _) in code.match_indices("use ") {
        if start < at {
            continue;
        }
        let line_start = code[..start].rfind('\n').map_or(0, |n| n + 1);
        let head = code[line_start..start].trim();
        if head != "pub" && !head.starts_with("pub(") {
            continue;
        }
        let end = start + code[start..].find(';').unwrap_or(code.len() - start);
        rest.push_str(&code[at..line_start]);
        reexports.push(&code[start + "use ".len()..end]);
        at = end;
    }
    rest.push_str(&code[at..]);
    (reexports, rest)
}

/// The module graph of one crate: which modules each module's code names. A name reached through
/// a folder's re-export (`crate::table::result_row`, handed on from `table::results`) is an arrow
/// to the module that defines it. A module naming what its child (or a deeper descendant) defines
/// counts — `config` calling `objective::check` is an arrow to `config::objective` — while a
/// module naming what its own parent folder defines does not (a child uses its folder's types),
/// and a re-export is no arrow of its own. So a loop through a parent, a child and a third
/// module is seen.
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let modules: BTreeMap<String, String> = files
        .iter()
        .filter_map(|f| Some((module_of(src, f)?, code_of(&fs::read_to_string(f).unwrap()))))
        .collect();
    let segments = |name: &str| -> Vec<String> { name.split("::").map(str::to_owned).collect() };
    // (module, name) → the absolute path the module re-exports under that name.
    let mut handed_on: BTreeMap<(String, String), Vec<String>> = BTreeMap::new();
    let mut own_code = BTreeMap::new();
    for (name, code) in &modules {
        let (reexports, rest) = split_reexports(code);
        for statement in reexports {
            for path in paths_named(statement) {
                if let Some(target) = absolute(&segments(name), &path, &modules) {
                    let last = target.last().cloned().unwrap_or_default();
                    handed_on.insert((name.clone(), last), target);
                }
            }
        }
        own_code.insert(name.clone(), rest);
    }
    let module_of_path = |path: &[String]| -> Option<(usize, String)> {
        (1..=path.len())
            .rev()
            .map(|k| (k, path[..k].join("::")))
            .find(|(_, candidate)| modules.contains_key(candidate))
    };
    let mut graph = BTreeMap::new();
    for (name, code) in &own_code {
        let mut uses = BTreeSet::new();
        for path in paths_named(code) {
            let Some(mut path) = absolute(&segments(name), &path, &modules) else {
                continue;
            };
            let mut target = module_of_path(&path);
            // Follow re-exports to the module that defines the name (a few hops at most).
            for _ in 0..8 {
                let Some((k, module)) = &target else { break };
                let Some(next) = path.get(*k) else { break };
                let Some(origin) = handed_on.get(&(module.clone(), next.clone())) else {
                    break;
                };
                path = origin.iter().chain(&path[k + 1..]).cloned().collect();
                target = module_of_path(&path);
            }
            if let Some((_, target)) = target {
                let its_own_or_an_ancestor =
                    target == *name || name.starts_with(&format!("{target}::"));
                if !its_own_or_an_ancestor {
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
    let paths = paths_named(
        "use crate::config::{node::{Value, Node}, Study};\nlet x = crate::keys::A;\nobjective::check(&s);",
    );
    let path = |p: &[&str]| p.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(paths.contains(&path(&["crate", "config", "node", "Value"])));
    assert!(paths.contains(&path(&["crate", "config", "node", "Node"])));
    assert!(paths.contains(&path(&["crate", "config", "Study"])));
    assert!(paths.contains(&path(&["crate", "keys", "A"])));
    assert!(paths.contains(&path(&["objective", "check"])));
}

/// The loop this test was written to see: a folder module calling its child, the child naming a
/// third module, that one naming the folder's type.
#[test]
fn a_loop_through_a_parent_and_its_child_is_seen() {
    let src = std::env::temp_dir().join(format!("halfcar-house-{}", std::process::id()));
    let _ = fs::remove_dir_all(&src);
    fs::create_dir_all(src.join("config")).unwrap();
    fs::create_dir_all(src.join("table")).unwrap();
    fs::write(src.join("lib.rs"), "mod config;\nmod table;\n").unwrap();
    fs::write(
        src.join("config/mod.rs"),
        "mod objective;\npub struct Study;\nfn f() { objective::check(); }\n",
    )
    .unwrap();
    fs::write(
        src.join("config/objective.rs"),
        "use crate::table::COLUMNS;\nuse super::Study;\npub fn check() {}\n",
    )
    .unwrap();
    // The folder hands the list on from a child, which names the configuration's type.
    fs::write(
        src.join("table/mod.rs"),
        "mod results;\npub use results::{COLUMNS, row};\n",
    )
    .unwrap();
    fs::write(
        src.join("table/results.rs"),
        "use crate::config::Study;\npub const COLUMNS: u8 = 1;\npub fn row(_: &Study) {}\n",
    )
    .unwrap();
    let graph = module_graph(&src);
    fs::remove_dir_all(&src).unwrap();
    let found = find_loop(&graph).expect("the loop is seen");
    assert_eq!(found.len(), 4, "{found:?}");
    assert!(found.contains(&"config::objective".to_owned()), "{found:?}");
    assert!(found.contains(&"table::results".to_owned()), "{found:?}");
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
fn the_guides_rust_snippet_is_the_compiled_example() {
    let readme = fs::read_to_string(repo_root().join("docs/rust.md")).unwrap();
    let start = readme
        .find("```rust\n")
        .expect("docs/rust.md has a Rust snippet")
        + "```rust\n".len();
    let end = start + readme[start..].find("```").unwrap();
    let example = repo_root().join("crates/halfcar-core/examples/battery_position.rs");
    assert_eq!(
        &readme[start..end],
        fs::read_to_string(&example).unwrap(),
        "the snippet of docs/rust.md and {} differ: `cargo test` compiles the example, so the snippet must be it",
        example.display()
    );
}
