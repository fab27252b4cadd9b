//! The module graph (issue 44's "one place for dialects"): inside each crate, no two
//! top-level modules depend on each other, whether directly or round a longer loop, and the
//! window, the CLI, the renderer and the language server never branch on a dialect's name. Read from the sources: a
//! `crate::NAME` path in any file of module `M` is an edge from `M` to `NAME`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return out;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(rust_files(&p));
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
    out
}

/// The top-level module a file of `src` belongs to (`scene/mod.rs` → `scene`).
fn top_module(src: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(src).ok()?;
    let first = rel.components().next()?.as_os_str().to_str()?;
    let name = first.strip_suffix(".rs").unwrap_or(first);
    (name != "lib" && name != "main").then(|| name.to_string())
}

/// The top-level module names `text` reaches through `crate::` paths, grouped ones
/// (`crate::{a::X, b}`) included.
fn crate_paths(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (i, _) in text.match_indices("crate::") {
        // `marchlab_crate::` or `some_crate::` are other crates' paths.
        let before = text[..i].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let rest = &text[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let mut depth = 0;
            let mut start = true;
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => start = true,
                    c if start && (c.is_alphanumeric() || c == '_') => {
                        out.insert(ident_at(&group[j..]));
                        start = false;
                    }
                    c if c.is_whitespace() => {}
                    _ => start = false,
                }
            }
        } else {
            out.insert(ident_at(rest));
        }
    }
    out
}

fn ident_at(text: &str) -> String {
    text.chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect()
}

/// `module → modules it uses` for the crate whose sources are `src`.
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let files = rust_files(src);
    let modules: BTreeSet<String> = files.iter().filter_map(|f| top_module(src, f)).collect();
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        let Some(from) = top_module(src, f) else {
            continue;
        };
        let text = std::fs::read_to_string(f).expect("read a source file");
        let uses = graph.entry(from.clone()).or_default();
        for to in crate_paths(&text) {
            if to != from && modules.contains(&to) {
                uses.insert(to);
            }
        }
    }
    graph
}

/// A loop of modules in `graph`, if there is one (depth-first search).
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|p| p == node) {
            let mut cycle = path[at..].to_vec();
            cycle.push(node.to_string());
            return Some(cycle);
        }
        if done.contains(node) {
            return None;
        }
        path.push(node.to_string());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(c) = visit(next, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(node.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|start| visit(start, graph, &mut Vec::new(), &mut done))
}

/// The modules of `graph` that reach each other, a group per loop.
fn tangles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<BTreeSet<String>> {
    let reach = |from: &str| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.to_string()];
        while let Some(n) = todo.pop() {
            for next in graph.get(&n).into_iter().flatten() {
                if seen.insert(next.clone()) {
                    todo.push(next.clone());
                }
            }
        }
        seen
    };
    let reached: BTreeMap<&String, BTreeSet<String>> =
        graph.keys().map(|k| (k, reach(k))).collect();
    let mut groups: Vec<BTreeSet<String>> = Vec::new();
    for (k, r) in &reached {
        if !r.contains(*k) || groups.iter().any(|g| g.contains(*k)) {
            continue;
        }
        let group = r
            .iter()
            .filter(|o| reached.get(o).is_some_and(|back| back.contains(*k)))
            .cloned()
            .collect();
        groups.push(group);
    }
    groups
}

/// `graph` with only the modules in `keep`.
fn sub_graph(
    graph: &BTreeMap<String, BTreeSet<String>>,
    keep: &BTreeSet<String>,
) -> BTreeMap<String, BTreeSet<String>> {
    graph
        .iter()
        .filter(|(k, _)| keep.contains(*k))
        .map(|(k, v)| (k.clone(), v.intersection(keep).cloned().collect()))
        .collect()
}

fn crate_sources() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut out = vec![root.join("src")];
    for e in std::fs::read_dir(root.join("crates"))
        .expect("crates/")
        .flatten()
    {
        out.push(e.path().join("src"));
    }
    out.sort();
    out
}

#[test]
fn the_reader_finds_plain_grouped_and_nested_paths() {
    let text = "use crate::error::SceneError;\nuse crate::{dialects::{isf, shadertoy}, passes::Channel};\nlet x = marchlab_crate::nope;";
    let found: Vec<String> = crate_paths(text).into_iter().collect();
    assert_eq!(found, ["dialects", "error", "passes"]);
    let mut graph = BTreeMap::new();
    graph.insert("a".to_string(), BTreeSet::from(["b".to_string()]));
    graph.insert("b".to_string(), BTreeSet::from(["c".to_string()]));
    assert_eq!(find_cycle(&graph), None);
    graph.insert("c".to_string(), BTreeSet::from(["a".to_string()]));
    assert_eq!(
        find_cycle(&graph).map(|c| c.join(" -> ")),
        Some("a -> b -> c -> a".to_string())
    );
}

#[test]
fn no_crate_has_a_loop_between_its_top_level_modules() {
    let mut loops = Vec::new();
    let mut read = 0;
    for src in crate_sources() {
        let graph = module_graph(&src);
        read += graph.len();
        for group in tangles(&graph) {
            let cycle = find_cycle(&sub_graph(&graph, &group)).unwrap_or_default();
            let all: Vec<&String> = group.iter().collect();
            loops.push(format!(
                "{}: {} (all of {all:?} reach each other)",
                src.display(),
                cycle.join(" -> ")
            ));
        }
    }
    assert!(read > 50, "only {read} modules read");
    assert!(loops.is_empty(), "module loops:\n{}", loops.join("\n"));
}

#[test]
fn only_the_dialects_name_a_dialect() {
    // The window, the CLI, the renderer and the LSP ask a dialect's home; they never match on one.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut named = Vec::new();
    for src in crate_sources() {
        for f in rust_files(&src) {
            let rel = f.strip_prefix(root).expect("under the root");
            let home = rel.components().any(|c| c.as_os_str() == "dialects");
            let text = std::fs::read_to_string(&f).expect("read a source file");
            let variant = text
                .match_indices("Dialect::")
                .any(|(i, m)| text[i + m.len()..].starts_with(|c: char| c.is_ascii_uppercase()));
            if !home && variant {
                named.push(rel.display().to_string());
            }
        }
    }
    assert!(
        named.is_empty(),
        "files that branch on a dialect: {named:?}"
    );
}
