//! No import circle between the modules of any workspace crate.
//!
//! A small checker rather than a tool installed in CI: every `src/**/*.rs` file of every
//! workspace member (and of the binary) is a module; its `use` declarations and its
//! `crate::`, `super::` and `self::` paths are edges to the module that holds the item named,
//! a re-export followed to where the item is defined (so `crate::Result` is an edge to
//! `error`, not to the crate root). A cycle in that graph fails the test, printed module by
//! module. Comments and string literals are skipped; inline modules (`mod tests { .. }`)
//! count as part of their file.
//!
//! The check in three files: this one reads a crate's modules (files, module paths, `#[path]`
//! attributes); `module_cycles/uses.rs` finds the paths a module writes; `module_cycles/graph.rs`
//! resolves them to modules and finds the circles. Reading and blanking the sources is
//! `support/source.rs`'s, shared with `tests/function_length.rs`.

#[path = "module_cycles/graph.rs"]
mod graph;
#[path = "support/source.rs"]
mod source;
#[path = "module_cycles/uses.rs"]
mod uses;

use graph::{Modules, circles, find_cycle, graph, module_name};
use source::{blank, is_ident, rust_files};
use std::collections::BTreeMap;
use std::fs;
use std::path::Path;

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
        modules.insert(path, blank(text));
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

/// Every module file under `src`, by module path (`lib.rs`/`main.rs` the root, both joined
/// where a package has both, `a/mod.rs` and `a.rs` both `a`, a `#[path]` module where its
/// declaration puts it).
fn modules_of(src: &Path) -> Modules {
    let files = rust_files(src);
    let mut modules = Modules::new();
    let mut placed = BTreeMap::new();
    for file in &files {
        let text = blank(&fs::read_to_string(file).unwrap());
        let module = module_path(src, file);
        for (target, name) in path_attributes(&text) {
            let mut at = module.clone();
            at.push(name);
            placed.insert(file.parent().unwrap().join(target), at);
        }
        // A package with a library and a binary (the root: `lib.rs` and `main.rs`) has two
        // roots; both are read as the one root module, so that the modules either declares
        // are found (the binary reaches the library's by `tth::`, which is no edge here).
        match modules.get_mut(&module) {
            Some(root) if module.is_empty() => root.push_str(&text),
            _ => {
                modules.insert(module, text);
            }
        }
    }
    for (file, at) in placed {
        if let Some(text) = modules.remove(&module_path(src, &file)) {
            modules.insert(at, text);
        }
    }
    modules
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
