//! The README and the book in `docs/` stay whole: the README a front door of at most 200 lines
//! with the two commands (the test command the one `.ci/run` runs), every chapter of
//! `docs/SUMMARY.md` there and every page of `docs/` in it, every relative link and picture
//! pointing at a file that exists (and at a heading that exists, for `page.md#heading`), every
//! Rust and Python block on a page whose examples are run (the README and `docs/library.md`:
//! `tth-rl`'s doctests and `tth-py/tests/test_readme.py`), and no placeholder or issue number.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &Path) -> String {
    fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The pages whose Rust and Python blocks are run as examples.
const RUN_PAGES: [&str; 2] = ["README.md", "docs/library.md"];

/// The book's pages, relative to the repository: the README and every chapter SUMMARY.md lists.
fn pages() -> Vec<String> {
    let summary = read(&root().join("docs/SUMMARY.md"));
    let mut pages = vec!["README.md".to_string(), "docs/SUMMARY.md".to_string()];
    for (target, _) in links(&summary) {
        pages.push(format!("docs/{target}"));
    }
    pages
}

/// The text outside fenced blocks and inline code, where links are links.
fn prose(text: &str) -> String {
    let mut out = String::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            out.push('\n');
            continue;
        }
        if !fenced {
            // Inline code spans hold paths and flags, not links.
            let mut in_code = false;
            for ch in line.chars() {
                if ch == '`' {
                    in_code = !in_code;
                } else if !in_code {
                    out.push(ch);
                }
            }
        }
        out.push('\n');
    }
    out
}

/// Every `[text](target)` and `![alt](target)` of a page's prose: (target, line).
fn links(text: &str) -> Vec<(String, usize)> {
    let mut found = Vec::new();
    for (n, line) in prose(text).lines().enumerate() {
        let mut rest = line;
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let Some(end) = after.find(')') else { break };
            found.push((after[..end].to_string(), n + 1));
            rest = &after[end..];
        }
    }
    found
}

/// A heading's anchor, as GitHub and mdBook make it: lower case, letters, digits, `-` and `_`
/// kept, spaces made `-`, everything else dropped.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of a page's headings (outside fenced blocks).
fn anchors(text: &str) -> BTreeSet<String> {
    let mut fenced = false;
    let mut found = BTreeSet::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        } else if !fenced && line.starts_with('#') {
            found.insert(slug(line.trim_start_matches('#')));
        }
    }
    found
}

#[test]
fn the_readme_is_a_front_door_with_the_two_commands() {
    let readme = read(&root().join("README.md"));
    let lines = readme.lines().count();
    assert!(lines <= 200, "README.md has {lines} lines, more than 200");
    for command in [
        "cargo run --release -- paper",
        "cargo test --workspace --release",
    ] {
        assert!(
            readme.contains(&format!("```sh\n{command}\n```")),
            "README.md lacks the command `{command}` in a block of its own"
        );
    }
    let ci = read(&root().join(".ci/run"));
    assert!(
        ci.lines()
            .any(|l| l.trim() == "cargo test --workspace --release"),
        ".ci/run no longer runs the README's test command verbatim"
    );
}

#[test]
fn every_chapter_is_in_the_summary_and_every_summary_entry_exists() {
    let listed: BTreeSet<String> = pages().into_iter().collect();
    for page in &listed {
        assert!(
            root().join(page).is_file(),
            "docs/SUMMARY.md lists {page}, which is missing"
        );
    }
    let mut dirs = vec![root().join("docs")];
    while let Some(dir) = dirs.pop() {
        for entry in fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                let page = path
                    .strip_prefix(root())
                    .unwrap()
                    .to_string_lossy()
                    .into_owned();
                assert!(
                    listed.contains(&page),
                    "{page} is not in docs/SUMMARY.md: link it as a chapter or a part of one"
                );
            }
        }
    }
}

#[test]
fn every_link_and_picture_points_at_something_that_exists() {
    for page in pages() {
        let path = root().join(&page);
        let text = read(&path);
        let dir = path.parent().unwrap();
        for (target, line) in links(&text) {
            if target.contains("://") || target.starts_with("mailto:") {
                continue;
            }
            let (file, anchor) = match target.split_once('#') {
                Some((file, anchor)) => (file, Some(anchor)),
                None => (target.as_str(), None),
            };
            let linked = if file.is_empty() {
                path.clone()
            } else {
                dir.join(file)
            };
            assert!(
                linked.exists(),
                "{page}:{line}: the link `{target}` points at nothing"
            );
            if let Some(anchor) = anchor {
                assert!(
                    anchors(&read(&linked)).contains(anchor),
                    "{page}:{line}: the link `{target}` names no heading of {}",
                    linked.display()
                );
            }
        }
    }
}

#[test]
fn every_rust_and_python_block_is_on_a_page_whose_examples_run() {
    for page in pages() {
        let text = read(&root().join(&page));
        let mut fenced = false;
        for (n, line) in text.lines().enumerate() {
            let Some(info) = line.trim_start().strip_prefix("```") else {
                continue;
            };
            if fenced {
                fenced = false;
                continue;
            }
            fenced = true;
            let lang = info.trim();
            assert!(
                !lang.is_empty(),
                "{page}:{}: a code block without a language (rustdoc would run it as Rust)",
                n + 1
            );
            if lang == "rust" || lang == "python" {
                assert!(
                    RUN_PAGES.contains(&page.as_str()),
                    "{page}:{}: a {lang} block on a page whose examples are not run \
                     (move it to docs/library.md, or run this page's too)",
                    n + 1
                );
            }
        }
    }
}

#[test]
fn no_placeholder_and_no_issue_number() {
    for page in pages() {
        let text = read(&root().join(&page));
        for (n, line) in text.lines().enumerate() {
            for word in ["TIMING", "TODO", "TBD", "FIXME", "XXX"] {
                assert!(
                    !line.contains(word),
                    "{page}:{}: the placeholder {word}",
                    n + 1
                );
            }
            let lower = line.to_lowercase();
            let mut rest = lower.as_str();
            while let Some(at) = rest.find("issue ") {
                let after = &rest[at + 6..];
                assert!(
                    !after.starts_with(|c: char| c.is_ascii_digit()),
                    "{page}:{}: an issue number (say what happened instead): {line}",
                    n + 1
                );
                rest = after;
            }
        }
    }
}
