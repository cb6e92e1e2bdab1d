//! No module of either crate imports, directly or through others, a module that imports it.
//!
//! Every `.rs` file under `bspline-core/src` and `bspline-wasm/src` is a module (`lib.rs` the
//! crate root, `x/mod.rs` the module `x`), and every inline `mod name { … }` (the unit tests) is
//! a module of its own. A module depends on another when its code names it: a `use` of
//! `crate::…`, `super::…`, `self::…` or of a child module, or a `crate::…` / `super::…` path in
//! the code. A name that a module re-exports (`pub use …`) is followed to the module that
//! defines it, so importing `crate::Point` is an edge to `point.rs`, not to `lib.rs`. Comments
//! (doc links included) and string literals are not code.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A crate's module files: module path (`crate`, `crate::general::knots`, …) → source text.
type Sources = BTreeMap<String, String>;

/// What the scan of one crate found.
#[derive(Default)]
struct Graph {
    /// Every module, file or inline.
    modules: BTreeSet<String>,
    /// Per module, the names it re-exports → the absolute path they stand for.
    reexports: BTreeMap<String, BTreeMap<String, Vec<String>>>,
    /// Per module, the modules it depends on.
    edges: BTreeMap<String, BTreeSet<String>>,
}

/// The module files of the crate whose sources are in `src`.
fn read_crate(src: &Path) -> Sources {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        for entry in entries {
            let path = entry.unwrap_or_else(|e| panic!("{e}")).path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|x| x == "rs") {
                out.push(path);
            }
        }
    }
    let mut files = Vec::new();
    walk(src, &mut files);
    let mut sources = Sources::new();
    for file in files {
        let relative = file.strip_prefix(src).unwrap_or_else(|e| panic!("{e}"));
        let mut parts: Vec<String> = relative
            .iter()
            .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
            .collect();
        if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
            parts.pop();
        }
        let module = std::iter::once("crate".to_string())
            .chain(parts)
            .collect::<Vec<_>>()
            .join("::");
        let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{e}"));
        sources.insert(module, text);
    }
    sources
}

/// The code of `text` with comments and the contents of string and character literals blanked
/// out (replaced by spaces, so that positions and line structure stay).
fn code_only(text: &str) -> String {
    let b: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let blank = |out: &mut String, c: char| out.push(if c == '\n' { '\n' } else { ' ' });
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                blank(&mut out, b[i]);
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    blank(&mut out, b[i]);
                    i += 1;
                }
            }
        } else if c == 'r' && (next == Some('"') || next == Some('#')) && is_raw_string(&b, i) {
            let mut j = i + 1;
            let mut hashes = 0;
            while b[j] == '#' {
                hashes += 1;
                j += 1;
            }
            // b[j] == '"': the literal ends at '"' followed by as many '#'.
            j += 1;
            while j < b.len()
                && !(b[j] == '"' && (0..hashes).all(|h| b.get(j + 1 + h) == Some(&'#')))
            {
                j += 1;
            }
            let end = (j + 1 + hashes).min(b.len());
            for &ch in &b[i..end] {
                blank(&mut out, ch);
            }
            i = end;
        } else if c == '"' {
            out.push(' ');
            i += 1;
            while i < b.len() && b[i] != '"' {
                if b[i] == '\\' {
                    blank(&mut out, b[i]);
                    i += 1;
                }
                if i < b.len() {
                    blank(&mut out, b[i]);
                    i += 1;
                }
            }
            out.push(' ');
            i += 1;
        } else if c == '\'' && next == Some('\\') {
            // An escaped character literal: up to the closing quote.
            let mut j = i + 2;
            while j < b.len() && b[j] != '\'' {
                j += 1;
            }
            for &ch in &b[i..=j.min(b.len() - 1)] {
                blank(&mut out, ch);
            }
            i = j + 1;
        } else if c == '\'' && b.get(i + 2) == Some(&'\'') {
            out.push_str("   ");
            i += 3;
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// Whether `b[i..]` starts a raw string literal `r"…"` / `r#"…"#` (not an identifier ending
/// in `r`).
fn is_raw_string(b: &[char], i: usize) -> bool {
    if i > 0 && (b[i - 1].is_alphanumeric() || b[i - 1] == '_') {
        return false;
    }
    let mut j = i + 1;
    while j < b.len() && b[j] == '#' {
        j += 1;
    }
    b.get(j) == Some(&'"')
}

/// The paths of a `use` tree (`a::{b, c::d as e}` → `a::b`, `a::c::d` named `e`), each with the
/// name it brings into scope (`*` for a glob, `self` for `a::{self}`).
fn expand_use_tree(tree: &str) -> Vec<(Vec<String>, String)> {
    fn split_top(s: &str) -> Vec<&str> {
        let (mut depth, mut start, mut parts) = (0, 0, Vec::new());
        for (i, c) in s.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    parts.push(&s[start..i]);
                    start = i + 1;
                }
                _ => {}
            }
        }
        parts.push(&s[start..]);
        parts
    }
    fn go(prefix: &[String], tree: &str, out: &mut Vec<(Vec<String>, String)>) {
        let tree = tree.trim();
        if tree.is_empty() {
            return;
        }
        if let Some(brace) = tree.find('{') {
            let head: Vec<String> = tree[..brace]
                .split("::")
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(String::from)
                .collect();
            let inner = &tree[brace + 1..tree.rfind('}').unwrap_or(tree.len())];
            let mut p = prefix.to_vec();
            p.extend(head);
            for part in split_top(inner) {
                go(&p, part, out);
            }
            return;
        }
        let (path, alias) = match tree.split_once(" as ") {
            Some((path, alias)) => (path, Some(alias.trim().to_string())),
            None => (tree, None),
        };
        let mut p = prefix.to_vec();
        p.extend(path.split("::").map(|s| s.trim().to_string()));
        if p.last().is_some_and(|s| s == "self") {
            p.pop();
            let name = alias.unwrap_or_else(|| p.last().cloned().unwrap_or_default());
            out.push((p, name));
            return;
        }
        let name = alias.unwrap_or_else(|| p.last().cloned().unwrap_or_default());
        out.push((p, name));
    }
    let mut out = Vec::new();
    go(&[], tree, &mut out);
    out
}

/// One `use` statement or in-code path, found in module `at`.
struct Reference {
    at: String,
    path: Vec<String>,
    /// `Some(name)` for a `pub …use` (a re-export of `name`), `None` otherwise.
    reexport: Option<String>,
}

/// The references of the (comment-free) `code` of `file_module`, each with the module (file or
/// inline) it is in, and the inline `mod name { … }` modules.
fn references(file_module: &str, code: &str) -> (Vec<Reference>, BTreeSet<String>) {
    let mut refs = Vec::new();
    let mut inline = BTreeSet::new();
    let bytes = code.as_bytes();
    let mut stack: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let current = |stack: &[(String, usize)]| {
        let mut m = file_module.to_string();
        for (name, _) in stack {
            m = format!("{m}::{name}");
        }
        m
    };
    let ident_at =
        |i: usize| i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
    let mut i = 0;
    while i < bytes.len() {
        let rest = &code[i..];
        if bytes[i] == b'{' {
            depth += 1;
            i += 1;
            continue;
        }
        if bytes[i] == b'}' {
            depth -= 1;
            if stack.last().is_some_and(|(_, d)| *d == depth) {
                stack.pop();
            }
            i += 1;
            continue;
        }
        if ident_at(i) && rest.starts_with("mod ") {
            let after = rest[4..].trim_start();
            let name: String = after
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            let tail = after[name.len()..].trim_start();
            if tail.starts_with('{') {
                let open = i + rest.find('{').unwrap_or(0);
                stack.push((name, depth));
                inline.insert(current(&stack));
                depth += 1;
                i = open + 1;
                continue;
            }
        }
        if ident_at(i) && rest.starts_with("use ") {
            // `pub use`, `pub(crate) use`, … re-export: look back over the visibility.
            let before = code[..i].trim_end();
            let reexporting = before.ends_with("pub")
                || before.ends_with(')') && {
                    let open = before.rfind('(').unwrap_or(0);
                    before[..open].trim_end().ends_with("pub")
                };
            let end = rest.find(';').unwrap_or(rest.len());
            let tree = &rest[4..end];
            for (path, name) in expand_use_tree(tree) {
                refs.push(Reference {
                    at: current(&stack),
                    path,
                    reexport: reexporting.then_some(name),
                });
            }
            i += end;
            continue;
        }
        for prefix in ["crate::", "super::"] {
            if ident_at(i) && rest.starts_with(prefix) {
                let path: Vec<String> = rest
                    .split(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                    .next()
                    .unwrap_or("")
                    .split("::")
                    .filter(|s| !s.is_empty())
                    .map(String::from)
                    .collect();
                refs.push(Reference {
                    at: current(&stack),
                    path,
                    reexport: None,
                });
            }
        }
        i += 1;
    }
    (refs, inline)
}

/// `path` as seen from module `at`, made absolute (`crate::…`); `None` for another crate's path.
fn absolute(at: &str, path: &[String], modules: &BTreeSet<String>) -> Option<Vec<String>> {
    let mut base: Vec<String> = at.split("::").map(String::from).collect();
    let mut rest = path;
    match rest.first().map(String::as_str) {
        Some("crate") => return Some(path.to_vec()),
        Some("self") => rest = &rest[1..],
        Some("super") => {
            while rest.first().is_some_and(|s| s == "super") {
                base.pop();
                rest = &rest[1..];
            }
        }
        Some(first) if modules.contains(&format!("{at}::{first}")) => {}
        _ => return None,
    }
    base.extend(rest.iter().cloned());
    Some(base)
}

impl Graph {
    fn build(sources: &Sources) -> Graph {
        let mut graph = Graph::default();
        let mut all = Vec::new();
        for (module, text) in sources {
            graph.modules.insert(module.clone());
            let (refs, inline) = references(module, &code_only(text));
            graph.modules.extend(inline);
            all.extend(refs);
        }
        let mut absolute_refs = Vec::new();
        for r in &all {
            if let Some(path) = absolute(&r.at, &r.path, &graph.modules) {
                if let Some(name) = &r.reexport {
                    graph
                        .reexports
                        .entry(r.at.clone())
                        .or_default()
                        .insert(name.clone(), path.clone());
                }
                absolute_refs.push((r.at.clone(), path));
            }
        }
        for (at, path) in absolute_refs {
            let target = graph.resolve(&path, 0);
            if target != at {
                graph.edges.entry(at).or_default().insert(target);
            }
        }
        graph
    }

    /// The module that defines what the absolute `path` names, following re-exports.
    fn resolve(&self, path: &[String], hops: usize) -> String {
        let mut module = vec![path[0].clone()];
        let mut i = 1;
        while i < path.len()
            && self
                .modules
                .contains(&format!("{}::{}", module.join("::"), path[i]))
        {
            module.push(path[i].clone());
            i += 1;
        }
        let m = module.join("::");
        if let (Some(name), true) = (path.get(i), hops < 16) {
            if let Some(target) = self.reexports.get(&m).and_then(|r| r.get(name)) {
                let mut next = target.clone();
                next.extend(path[i + 1..].iter().cloned());
                return self.resolve(&next, hops + 1);
            }
        }
        m
    }

    /// A cycle of the graph (its modules in order, the first repeated at the end), if any.
    fn cycle(&self) -> Option<Vec<String>> {
        #[derive(Clone, Copy, PartialEq)]
        enum State {
            Open,
            Done,
        }
        fn visit(
            g: &Graph,
            m: &str,
            state: &mut BTreeMap<String, State>,
            path: &mut Vec<String>,
        ) -> Option<Vec<String>> {
            match state.get(m) {
                Some(State::Done) => return None,
                Some(State::Open) => {
                    let start = path.iter().position(|p| p == m).unwrap_or(0);
                    let mut cycle = path[start..].to_vec();
                    cycle.push(m.to_string());
                    return Some(cycle);
                }
                None => {}
            }
            state.insert(m.to_string(), State::Open);
            path.push(m.to_string());
            for next in g.edges.get(m).into_iter().flatten() {
                if let Some(cycle) = visit(g, next, state, path) {
                    return Some(cycle);
                }
            }
            path.pop();
            state.insert(m.to_string(), State::Done);
            None
        }
        let mut state = BTreeMap::new();
        for m in &self.modules {
            if let Some(cycle) = visit(self, m, &mut state, &mut Vec::new()) {
                return Some(cycle);
            }
        }
        None
    }
}

fn assert_acyclic(name: &str, src: &Path) -> Graph {
    let graph = Graph::build(&read_crate(src));
    if let Some(cycle) = graph.cycle() {
        panic!("{name}: module import cycle {}", cycle.join(" → "));
    }
    graph
}

#[test]
fn bspline_core_has_no_module_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let graph = assert_acyclic("bspline-core", &src);
    // The scan sees the layout: the general curve uses its knots, the uniform curve its
    // segments, and a root re-export resolves to the defining module.
    let edges = |m: &str| graph.edges.get(m).cloned().unwrap_or_default();
    assert!(edges("crate::general::bspline").contains("crate::general::knots"));
    assert!(edges("crate::uniform::curve").contains("crate::uniform::segment"));
    assert!(edges("crate::general::bspline").contains("crate::error"));
    assert!(!edges("crate::general::bspline").contains("crate"));
    assert!(graph.modules.contains("crate::general::bspline::tests"));
}

#[test]
fn bspline_wasm_has_no_module_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../bspline-wasm/src");
    let graph = assert_acyclic("bspline-wasm", &src);
    let edges = |m: &str| graph.edges.get(m).cloned().unwrap_or_default();
    assert!(edges("crate::dispatch").contains("crate::session"));
}

/// The check can fail: two modules that import each other (one through a re-export of the
/// root, one through `super::`) are reported.
#[test]
fn a_cycle_is_named() {
    let mut sources = Sources::new();
    sources.insert(
        "crate".into(),
        "mod a;\nmod b;\npub use crate::a::Thing;\n".into(),
    );
    sources.insert(
        "crate::a".into(),
        "// use crate::b; (a comment)\npub struct Thing;\nfn f() { let _ = \"crate::b\"; }\n#[cfg(test)]\nmod tests { use super::*; }\n".into(),
    );
    sources.insert("crate::b".into(), "use crate::Thing;\n".into());
    let acyclic = Graph::build(&sources);
    assert_eq!(acyclic.cycle(), None, "{:?}", acyclic.edges);
    sources.insert(
        "crate::a".into(),
        "pub struct Thing;\nfn f() { super::b::g(); }\n".into(),
    );
    let cyclic = Graph::build(&sources);
    let cycle = cyclic.cycle().unwrap_or_default();
    assert_eq!(cycle.len(), 3, "{cycle:?}");
    assert!(cycle.contains(&"crate::a".to_string()) && cycle.contains(&"crate::b".to_string()));
}
