//! Reading the workspace's own Rust sources, for the checks that scan them
//! (`tests/function_length.rs`, `tests/module_cycles.rs`): every `.rs` file under a folder,
//! and a file's text with comments and literals blanked so that their braces and paths do
//! not count.

use std::fs;
use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`, in sorted order (folders walked depth first).
pub fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    walk(dir, &mut files);
    files
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = fs::read_dir(dir)
        .expect("a readable directory")
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            walk(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

pub fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// `text` with comments and the insides of string and character literals replaced by spaces
/// (newlines kept, so line numbers stay true; a string's quotes kept, and the file name of a
/// `#[path = "file"]` attribute, so that the module it places can be found).
pub fn blank(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            i = skip_block_comment(&c, i, &mut out);
        } else if c[i] == 'r' && matches!(next, Some('#') | Some('"')) && !ident_before(&out) {
            i = skip_raw_string(&c, i, &mut out);
        } else if c[i] == '"' {
            let keep = out.trim_end().ends_with("#[path =") || out.ends_with("#[path=");
            out.push('"');
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    blank_char(&mut out, c[i], keep);
                    i += 1;
                }
                if let Some(&ch) = c.get(i) {
                    blank_char(&mut out, ch, keep);
                }
                i += 1;
            }
            out.push('"');
            i += 1;
        } else if c[i] == '\'' && next == Some('\\') {
            // An escaped char literal: past the quote, the backslash and the escaped char.
            let mut j = i + 3;
            while j < c.len() && c[j] != '\'' {
                j += 1;
            }
            i = j + 1;
        } else if c[i] == '\'' && c.get(i + 2) == Some(&'\'') {
            i += 3;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// `ch` as it is (`keep`) or blanked: a space, or a newline for a newline.
fn blank_char(out: &mut String, ch: char, keep: bool) {
    out.push(if keep || ch == '\n' { ch } else { ' ' });
}

fn ident_before(out: &str) -> bool {
    out.chars().last().is_some_and(is_ident)
}

/// Past a (nested) block comment starting at `i`, its newlines kept.
fn skip_block_comment(c: &[char], mut i: usize, out: &mut String) -> usize {
    let mut depth = 0;
    while i < c.len() {
        if c[i] == '/' && c.get(i + 1) == Some(&'*') {
            depth += 1;
            i += 1;
        } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
            depth -= 1;
            i += 1;
            if depth == 0 {
                return i + 1;
            }
        }
        blank_char(out, c[i], false);
        i += 1;
    }
    i
}

/// Past a raw string `r#".."#` starting at `i`, blanked between its quotes (or only the `r`
/// copied, where it begins an identifier such as `r#type`).
fn skip_raw_string(c: &[char], i: usize, out: &mut String) -> usize {
    let hashes = c[i + 1..].iter().take_while(|&&h| h == '#').count();
    let mut j = i + 1 + hashes;
    if c.get(j) != Some(&'"') {
        out.push('r');
        return i + 1;
    }
    out.push('"');
    j += 1;
    while j < c.len() {
        if c[j] == '"' && (0..hashes).all(|k| c.get(j + 1 + k) == Some(&'#')) {
            out.push('"');
            return j + 1 + hashes;
        }
        blank_char(out, c[j], false);
        j += 1;
    }
    j
}
