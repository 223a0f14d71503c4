//! No import circle between the modules of any workspace crate.
//!
//! A small checker rather than a tool installed in CI: every `src/**/*.rs` file of every
//! workspace member (and of the binary) is a module; its `use` declarations and its
//! `crate::`, `super::` and `self::` paths are edges to the module that holds the item named,
//! a re-export followed to where the item is defined (so `crate::Result` is an edge to
//! `error`, not to the crate root). A cycle in that graph fails the test, printed module by
//! module. Comments and string literals are skipped; inline modules (`mod tests { .. }`)
//! count as part of their file.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// One crate's modules: their source (comments and strings blanked) by module path.
type Modules = BTreeMap<Vec<String>, String>;

/// Circles still to be taken apart, listed exactly: a new circle fails, and so does a listed
/// one that is gone, so the list only shrinks and stays true. Every circle this check found
/// when it was written has been untangled; the list is empty and stays so.
const NOT_YET_UNTANGLED: &[&str] = &[];

#[test]
fn no_module_imports_another_that_imports_it() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut crates = vec![".".to_string()];
    crates.extend(members(root));
    let mut checked = 0;
    let mut found = Vec::new();
    for name in &crates {
        let src = root.join(name).join("src");
        if !src.is_dir() {
            continue;
        }
        let modules = modules_of(&src);
        checked += modules.len();
        for circle in circles(&graph(&modules)) {
            let names: Vec<String> = circle.iter().map(|m| module_name(m)).collect();
            found.push(format!("{name}: {}", names.join(", ")));
        }
    }
    assert!(checked > 100, "only {checked} modules found");
    let new: Vec<&String> = found
        .iter()
        .filter(|c| !NOT_YET_UNTANGLED.contains(&c.as_str()))
        .collect();
    let gone: Vec<&&str> = NOT_YET_UNTANGLED
        .iter()
        .filter(|c| !found.iter().any(|f| f == **c))
        .collect();
    assert!(
        new.is_empty(),
        "import circles (modules that reach each other by their uses):\n{}",
        new.iter()
            .map(|c| c.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
    assert!(
        gone.is_empty(),
        "circles no longer there (take them off the list): {gone:?}"
    );
}

/// The checker sees the circles it is for: two modules that use each other, through a
/// grouped `use`, a `super::` path and a re-export of the root, and none where the uses go
/// one way (a test module's `use super::*` included).
#[test]
fn the_checker_finds_a_circle_and_only_a_circle() {
    let mut modules = Modules::new();
    let add = |modules: &mut Modules, path: &[&str], text: &str| {
        let path = path.iter().map(|s| s.to_string()).collect();
        modules.insert(path, blank_comments_and_strings(text));
    };
    add(
        &mut modules,
        &[],
        "mod a; mod b; pub mod c; pub use a::Thing;",
    );
    add(
        &mut modules,
        &["a"],
        "use crate::{c::{self, Other}, b::X}; pub struct Thing;",
    );
    add(
        &mut modules,
        &["b"],
        "// use crate::a::Thing;\nconst S: &str = \"crate::a\";",
    );
    add(
        &mut modules,
        &["c"],
        "pub struct Other; mod tests { use super::*; }",
    );
    assert_eq!(find_cycle(&graph(&modules)), None);
    add(
        &mut modules,
        &["c", "d"],
        "fn f() -> super::super::Thing { todo!() }",
    );
    add(
        &mut modules,
        &["c"],
        "mod d; pub use d::f; pub struct Other;",
    );
    let cycle = find_cycle(&graph(&modules)).expect("a -> c -> c::d -> a");
    let names: Vec<String> = cycle.iter().map(|m| module_name(m)).collect();
    assert_eq!(names, ["a", "c", "c::d", "a"]);
}

/// The workspace's members, from the root manifest's `members = [...]`.
fn members(root: &Path) -> Vec<String> {
    let manifest = fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let start = manifest.find("members").expect("a workspace");
    let list = &manifest[start..];
    let list = &list[list.find('[').unwrap() + 1..list.find(']').unwrap()];
    list.split(',')
        .map(|m| m.trim().trim_matches('"').to_string())
        .filter(|m| !m.is_empty())
        .collect()
}

/// Every module file under `src`, by module path (`lib.rs`/`main.rs` the root, `a/mod.rs`
/// and `a.rs` both `a`, a `#[path]` module where its declaration puts it).
fn modules_of(src: &Path) -> Modules {
    let mut files = Vec::new();
    collect_files(src, &mut files);
    let mut modules = Modules::new();
    let mut placed = BTreeMap::new();
    for file in &files {
        let text = blank_comments_and_strings(&fs::read_to_string(file).unwrap());
        let module = module_path(src, file);
        for (target, name) in path_attributes(&text) {
            let mut at = module.clone();
            at.push(name);
            placed.insert(file.parent().unwrap().join(target), at);
        }
        modules.insert(module, text);
    }
    for (file, at) in placed {
        if let Some(text) = modules.remove(&module_path(src, &file)) {
            modules.insert(at, text);
        }
    }
    modules
}

fn collect_files(dir: &Path, files: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            collect_files(&path, files);
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
}

fn module_path(src: &Path, file: &Path) -> Vec<String> {
    let relative = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = relative
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        parts.pop();
    }
    parts
}

/// The `#[path = "file"] mod name;` declarations of a module: (file, name).
fn path_attributes(text: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find("#[path") {
        rest = &rest[at..];
        let quote = rest.find('"').unwrap();
        let end = quote + 1 + rest[quote + 1..].find('"').unwrap();
        let file = rest[quote + 1..end].to_string();
        let after = &rest[end..];
        let name = after[after.find("mod ").unwrap() + 4..]
            .split(|c: char| !is_ident(c))
            .next()
            .unwrap()
            .to_string();
        found.push((file, name));
        rest = after;
    }
    found
}

/// `text` with comments and the inside of string and char literals replaced by spaces, so
/// that paths in them are not read as imports. (The path attribute's file name is kept.)
fn blank_comments_and_strings(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let next = chars.get(i + 1).copied();
        if chars[i] == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if chars[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 1;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 1;
                    if depth == 0 {
                        i += 1;
                        break;
                    }
                }
                i += 1;
            }
            out.push(' ');
        } else if chars[i] == '"' {
            let keep = out.trim_end().ends_with("#[path =") || out.ends_with("#[path=");
            out.push('"');
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                if chars[i] == '\\' {
                    i += 1;
                }
                out.push(if keep { chars[i] } else { ' ' });
                i += 1;
            }
            out.push('"');
            i += 1;
        } else if chars[i] == 'r' && (next == Some('#') || next == Some('"')) && !ident_before(&out)
        {
            i = skip_raw_string(&chars, i, &mut out);
        } else if chars[i] == '\'' && chars.get(i + 2) == Some(&'\'') {
            out.push_str("' '");
            i += 3;
        } else if chars[i] == '\'' && next == Some('\\') {
            // An escaped char literal: past the quote, the backslash and the escaped char.
            let mut j = i + 3;
            while j < chars.len() && chars[j] != '\'' {
                j += 1;
            }
            out.push_str("' '");
            i = j + 1;
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    out
}

fn ident_before(out: &str) -> bool {
    out.chars().last().is_some_and(is_ident)
}

/// Skips a raw string `r#".."#` starting at `i` (or copies the `r` of an identifier).
fn skip_raw_string(chars: &[char], i: usize, out: &mut String) -> usize {
    let mut j = i + 1;
    let mut hashes = 0;
    while chars.get(j) == Some(&'#') {
        hashes += 1;
        j += 1;
    }
    if chars.get(j) != Some(&'"') {
        out.push('r');
        return i + 1;
    }
    j += 1;
    loop {
        if j >= chars.len() {
            return j;
        }
        if chars[j] == '"' && (0..hashes).all(|k| chars.get(j + 1 + k) == Some(&'#')) {
            out.push_str("\"\"");
            return j + 1 + hashes;
        }
        j += 1;
    }
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// A path as written: where it starts and its segments (`use` trees expanded).
#[derive(Debug, Clone)]
struct Written {
    /// The module the path is relative to.
    base: Vec<String>,
    segments: Vec<String>,
    /// The name it is known by in the module that writes it (`use a::B as C`: `C`).
    alias: Option<String>,
    /// Written in a `use` declaration (so it can re-export).
    is_use: bool,
    /// Begins with a name, not `crate`, `super` or `self` (in a `use`: maybe another crate).
    bare: bool,
}

/// The paths module `module` writes: its `use` declarations and its `crate::`, `super::`
/// and `self::` paths elsewhere.
fn written_paths(module: &[String], text: &str) -> Vec<Written> {
    let chars: Vec<char> = text.chars().collect();
    let mut found = Vec::new();
    let mut inline: Vec<usize> = Vec::new(); // brace depths at which inline modules opened
    let mut depth = 0;
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c == '{' {
            depth += 1;
        } else if c == '}' {
            depth -= 1;
            if inline.last() == Some(&depth) {
                inline.pop();
            }
        }
        let boundary = i == 0 || !(is_ident(chars[i - 1]) || chars[i - 1] == ':');
        if !boundary || !is_ident(c) {
            i += 1;
            continue;
        }
        let word: String = chars[i..].iter().take_while(|&&c| is_ident(c)).collect();
        let end = i + word.chars().count();
        if word == "mod" && next_nonspace_after_ident(&chars, end) == Some('{') {
            inline.push(depth);
        }
        if word == "use" {
            let mut j = end;
            let mut trees = Vec::new();
            parse_tree(&chars, &mut j, Vec::new(), &mut trees);
            for (segments, alias) in trees {
                if let Some(w) = anchor(module, inline.len(), segments, alias, true) {
                    found.push(w);
                }
            }
            i = j;
            continue;
        }
        if matches!(word.as_str(), "crate" | "super" | "self") && chars.get(end) == Some(&':') {
            let mut j = i;
            let mut trees = Vec::new();
            parse_tree(&chars, &mut j, Vec::new(), &mut trees);
            for (segments, _) in trees {
                if let Some(w) = anchor(module, inline.len(), segments, None, false) {
                    found.push(w);
                }
            }
            i = j;
            continue;
        }
        i = end;
    }
    found
}

fn next_nonspace_after_ident(chars: &[char], mut j: usize) -> Option<char> {
    while j < chars.len() && chars[j].is_whitespace() {
        j += 1;
    }
    while j < chars.len() && is_ident(chars[j]) {
        j += 1;
    }
    chars[j..].iter().copied().find(|c| !c.is_whitespace())
}

/// Parses a path or a `use` tree at `j` (after `prefix`), pushing every leaf path.
fn parse_tree(
    chars: &[char],
    j: &mut usize,
    prefix: Vec<String>,
    out: &mut Vec<(Vec<String>, Option<String>)>,
) {
    let skip_space = |j: &mut usize| {
        while *j < chars.len() && chars[*j].is_whitespace() {
            *j += 1;
        }
    };
    let mut path = prefix;
    loop {
        skip_space(j);
        match chars.get(*j) {
            Some('{') => {
                *j += 1;
                loop {
                    parse_tree(chars, j, path.clone(), out);
                    skip_space(j);
                    match chars.get(*j) {
                        Some(',') => *j += 1,
                        Some('}') => {
                            *j += 1;
                            return;
                        }
                        _ => return,
                    }
                    skip_space(j);
                    if chars.get(*j) == Some(&'}') {
                        *j += 1;
                        return;
                    }
                }
            }
            Some('*') => {
                *j += 1;
                out.push((path, None));
                return;
            }
            Some(&c) if is_ident(c) => {
                let word: String = chars[*j..].iter().take_while(|&&c| is_ident(c)).collect();
                *j += word.chars().count();
                if word == "self" && !path.is_empty() {
                    // `a::{self}`: the module itself.
                } else {
                    path.push(word);
                }
                skip_space(j);
                if chars.get(*j) == Some(&':') && chars.get(*j + 1) == Some(&':') {
                    *j += 2;
                    continue;
                }
                let mut alias = None;
                let rest: String = chars[*j..].iter().take(3).collect();
                if rest.starts_with("as") && rest.chars().nth(2).is_some_and(|c| !is_ident(c)) {
                    *j += 2;
                    skip_space(j);
                    let name: String = chars[*j..].iter().take_while(|&&c| is_ident(c)).collect();
                    *j += name.chars().count();
                    alias = Some(name);
                }
                out.push((path, alias));
                return;
            }
            _ => {
                out.push((path, None));
                return;
            }
        }
    }
}

/// Where a written path starts: `crate` the root, `super` the parent (an inline module's
/// `super` is its file), `self` or a bare first segment the module itself.
fn anchor(
    module: &[String],
    inline: usize,
    mut segments: Vec<String>,
    alias: Option<String>,
    is_use: bool,
) -> Option<Written> {
    let first = segments.first()?.clone();
    let mut base = module.to_vec();
    let mut inline = inline;
    let bare = !matches!(first.as_str(), "crate" | "super" | "self");
    match first.as_str() {
        "crate" => {
            base.clear();
            segments.remove(0);
        }
        "super" => {
            while segments.first().map(String::as_str) == Some("super") {
                segments.remove(0);
                if inline > 0 {
                    inline -= 1;
                } else {
                    base.pop()?;
                }
            }
        }
        "self" => {
            segments.remove(0);
        }
        _ if !is_use => return None,
        _ => {}
    }
    Some(Written {
        base,
        segments,
        alias,
        is_use,
        bare,
    })
}

/// The module graph: an edge from each module to every other module whose item it names.
fn graph(modules: &Modules) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let written: BTreeMap<&Vec<String>, Vec<Written>> = modules
        .iter()
        .map(|(m, text)| (m, written_paths(m, text)))
        .collect();
    // Re-exports: (module, name) -> the module that defines the name, followed to the end.
    let mut exports: BTreeMap<(Vec<String>, String), Vec<String>> = BTreeMap::new();
    for _ in 0..8 {
        for (m, paths) in &written {
            for w in paths.iter().filter(|w| w.is_use) {
                if let Some((target, Some(name))) = resolve(modules, &exports, w) {
                    let known_as = w.alias.clone().unwrap_or(name);
                    exports.insert(((*m).clone(), known_as), target);
                }
            }
        }
    }
    let mut graph = BTreeMap::new();
    for (m, paths) in &written {
        let edges: &mut BTreeSet<Vec<String>> = graph.entry((*m).clone()).or_default();
        for w in paths {
            if let Some((target, _)) = resolve(modules, &exports, w)
                && &target != *m
            {
                edges.insert(target);
            }
        }
    }
    graph
}

/// The module a written path lands in, and the item it names there (if it names one):
/// the longest prefix that is a module, then a re-export of that module followed.
fn resolve(
    modules: &Modules,
    exports: &BTreeMap<(Vec<String>, String), Vec<String>>,
    w: &Written,
) -> Option<(Vec<String>, Option<String>)> {
    let mut at = w.base.clone();
    let mut used = 0;
    for segment in &w.segments {
        let mut deeper = at.clone();
        deeper.push(segment.clone());
        if modules.contains_key(&deeper) {
            at = deeper;
            used += 1;
        } else if let Some(target) = exports.get(&(at.clone(), segment.clone())) {
            // A re-exported module or item: continue from where it is defined.
            at = target.clone();
            used += 1;
            if !w.segments[used..].is_empty() {
                continue;
            }
            return Some((at, Some(segment.clone())));
        } else {
            break;
        }
    }
    if used == 0 && !modules.contains_key(&at) {
        return None;
    }
    if used == 0 && w.bare {
        // A bare `use name::..` that is no module of ours: another crate or a local item.
        return None;
    }
    Some((at, w.segments.get(used).cloned()))
}

/// A cycle of the graph, as its modules with the first repeated at the end.
fn find_cycle(graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Option<Vec<Vec<String>>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    let mut marks: BTreeMap<&Vec<String>, Mark> = graph.keys().map(|k| (k, Mark::New)).collect();
    fn visit<'a>(
        node: &'a Vec<String>,
        graph: &'a BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        marks: &mut BTreeMap<&'a Vec<String>, Mark>,
        stack: &mut Vec<&'a Vec<String>>,
    ) -> Option<Vec<Vec<String>>> {
        marks.insert(node, Mark::Open);
        stack.push(node);
        for next in graph.get(node).into_iter().flatten() {
            match marks.get(next).copied().unwrap_or(Mark::Done) {
                Mark::Open => {
                    let from = stack.iter().position(|n| *n == next).unwrap();
                    let mut cycle: Vec<Vec<String>> =
                        stack[from..].iter().map(|n| (*n).clone()).collect();
                    cycle.push(next.clone());
                    return Some(cycle);
                }
                Mark::New => {
                    if let Some(cycle) = visit(next, graph, marks, stack) {
                        return Some(cycle);
                    }
                }
                Mark::Done => {}
            }
        }
        stack.pop();
        marks.insert(node, Mark::Done);
        None
    }
    let nodes: Vec<&Vec<String>> = graph.keys().collect();
    for node in nodes {
        if marks[node] == Mark::New {
            let mut stack = Vec::new();
            if let Some(cycle) = visit(node, graph, &mut marks, &mut stack) {
                return Some(cycle);
            }
        }
    }
    None
}

fn module_name(module: &[String]) -> String {
    if module.is_empty() {
        "crate".into()
    } else {
        module.join("::")
    }
}

/// The graph's circles: its strongly connected components of more than one module.
fn circles(graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Vec<Vec<Vec<String>>> {
    // Reachability by closure is enough at this size (a few hundred modules).
    let nodes: Vec<&Vec<String>> = graph.keys().collect();
    let reach = |from: &Vec<String>| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.clone()];
        while let Some(n) = todo.pop() {
            for next in graph.get(&n).into_iter().flatten() {
                if seen.insert(next.clone()) {
                    todo.push(next.clone());
                }
            }
        }
        seen
    };
    let reached: BTreeMap<&Vec<String>, BTreeSet<Vec<String>>> =
        nodes.iter().map(|n| (*n, reach(n))).collect();
    let mut placed = BTreeSet::new();
    let mut found = Vec::new();
    for n in &nodes {
        if placed.contains(*n) || !reached[n].contains(*n) {
            continue;
        }
        let circle: Vec<Vec<String>> = nodes
            .iter()
            .filter(|m| reached[n].contains(**m) && reached[**m].contains(*n))
            .map(|m| (*m).clone())
            .collect();
        placed.extend(circle.iter().cloned());
        found.push(circle);
    }
    found
}
