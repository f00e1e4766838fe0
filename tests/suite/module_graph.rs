//! No import circles between the top-level modules of each crate (issue 13, "levels in order").
//!
//! Every file under a crate's `src/` belongs to a top-level module (`core/src/body/rigid.rs` to
//! `body`); every path `crate::m` (also inside `use crate::{a, b::c}` and `super::`
//! chains that climb to the crate root) outside comments and `#[cfg(test)]` tails is an edge
//! to `m`. The test fails with the circle it finds. Run it alone with
//! `cargo test --workspace --test suite module_graph::`. Paths inside one folder (`super::x` from `model/builder.rs`)
//! stay inside their module and are not edges: a folder is one level.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

/// The crates checked, by their `src/` folder.
const CRATES: [&str; 5] =
    ["core/src", "plugins/tribology/src", "plugins/bearing/src", "plugins/roller/src", "src"];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The module path of a file relative to `src/`: `body/rigid.rs` → [body, rigid],
/// `model/mod.rs` → [model], `lib.rs` → [].
fn module_path(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel.iter().map(|s| s.to_string_lossy().into_owned()).collect();
    let last = parts.pop().unwrap();
    let stem = last.trim_end_matches(".rs");
    if !matches!(stem, "mod" | "lib" | "main") {
        parts.push(stem.to_string());
    }
    parts
}

/// The code of a file without comments and without its `#[cfg(test)]` tail (tests may use any
/// level). String literals are kept: a `crate::` inside one is rare and would only add an edge.
fn code_of(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        if line.trim_start().starts_with("#[cfg(test)]") {
            break;
        }
        let code = match line.find("//") {
            Some(i) => &line[..i],
            None => line,
        };
        out.push_str(code);
        out.push('\n');
    }
    out
}

fn ident_at(s: &str) -> &str {
    let end = s.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(s.len());
    &s[..end]
}

/// Top-level modules named by the group after `crate::{` (the text just after the brace).
fn group_heads(s: &str) -> Vec<String> {
    let mut heads = Vec::new();
    let (mut depth, mut start) = (0usize, true);
    for (i, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => start = true,
            c if start && depth == 0 && !c.is_whitespace() => {
                start = false;
                let id = ident_at(&s[i..]);
                if !id.is_empty() && id != "self" {
                    heads.push(id.to_string());
                }
            }
            _ => {}
        }
    }
    heads
}

/// The top-level modules a file's code refers to.
fn referenced(code: &str, path: &[String]) -> Vec<String> {
    let mut out = Vec::new();
    let bytes = code.as_bytes();
    let boundary = |i: usize| {
        i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_' || bytes[i - 1] == b':')
    };
    for (i, _) in code.match_indices("crate::") {
        if !boundary(i) {
            continue;
        }
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            out.extend(group_heads(group));
        } else {
            out.push(ident_at(rest).to_string());
        }
    }
    // `super::super::x` that climbs out of the file's top-level module
    for (i, _) in code.match_indices("super::") {
        if !boundary(i) {
            continue;
        }
        let mut rest = &code[i..];
        let mut ups = 0;
        while let Some(r) = rest.strip_prefix("super::") {
            ups += 1;
            rest = r;
        }
        if ups == path.len() {
            out.push(ident_at(rest).to_string());
        }
    }
    out
}

/// Edges between the top-level modules of the crate at `src` (`a → b`: a file of `a` uses `b`).
fn module_graph(src: &Path) -> BTreeMap<String, BTreeMap<String, String>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let tops: Vec<String> =
        files.iter().filter_map(|f| module_path(f.strip_prefix(src).unwrap()).first().cloned()).collect();
    let mut graph: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    for f in &files {
        let rel = f.strip_prefix(src).unwrap();
        let path = module_path(rel);
        let Some(top) = path.first() else { continue };
        let node = graph.entry(top.clone()).or_default();
        let code = code_of(&fs::read_to_string(f).unwrap());
        for m in referenced(&code, &path) {
            if &m != top && tops.contains(&m) {
                node.entry(m).or_insert_with(|| rel.display().to_string());
            }
        }
    }
    graph
}

/// A circle of the graph, as `a → b (file) → … → a`, if there is one.
fn find_cycle(graph: &BTreeMap<String, BTreeMap<String, String>>) -> Option<String> {
    // 0 unvisited, 1 on the current path, 2 done
    fn visit(
        n: &str,
        graph: &BTreeMap<String, BTreeMap<String, String>>,
        mark: &mut BTreeMap<String, u8>,
        stack: &mut Vec<(String, String)>,
    ) -> Option<String> {
        mark.insert(n.to_string(), 1);
        for (m, file) in graph.get(n).into_iter().flatten() {
            stack.push((m.clone(), file.clone()));
            match mark.get(m).copied().unwrap_or(0) {
                1 => {
                    let start = stack.iter().position(|(s, _)| s == m).map_or(0, |i| i + 1);
                    let mut text = m.clone();
                    for (s, f) in &stack[start..] {
                        text.push_str(&format!(" → {s} (in {f})"));
                    }
                    return Some(text);
                }
                0 => {
                    if let Some(c) = visit(m, graph, mark, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
            stack.pop();
        }
        mark.insert(n.to_string(), 2);
        None
    }
    let mut mark = BTreeMap::new();
    for n in graph.keys() {
        if mark.get(n).copied().unwrap_or(0) == 0 {
            let mut stack = vec![(n.clone(), String::new())];
            if let Some(c) = visit(n, graph, &mut mark, &mut stack) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn no_import_circles_between_top_level_modules() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut circles = Vec::new();
    for c in CRATES {
        let graph = module_graph(&root.join(c));
        assert!(graph.len() > 1, "{c}: no modules found");
        if let Some(cycle) = find_cycle(&graph) {
            circles.push(format!("{c}: {cycle}"));
        }
    }
    assert!(circles.is_empty(), "import circles:\n{}", circles.join("\n"));
}

#[test]
fn the_check_finds_a_circle() {
    let mut g: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    g.entry("a".into()).or_default().insert("b".into(), "a.rs".into());
    g.entry("b".into()).or_default().insert("c".into(), "b/x.rs".into());
    g.entry("c".into()).or_default().insert("a".into(), "c.rs".into());
    assert_eq!(find_cycle(&g).as_deref(), Some("a → b (in a.rs) → c (in b/x.rs) → a (in c.rs)"));
    g.get_mut("c").unwrap().clear();
    assert_eq!(find_cycle(&g), None);
    let code = "use crate::{body::X, joint::{A, B}};\nlet k = crate::model::Kinematics::GROUND;";
    assert_eq!(referenced(code, &["element".into()]), ["body", "joint", "model"]);
    assert_eq!(
        referenced("use super::super::geometry::G;", &["dynamics".into(), "race".into()]),
        ["geometry"]
    );
}
