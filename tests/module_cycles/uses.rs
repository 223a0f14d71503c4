//! The paths a module writes: its `use` declarations (trees expanded, aliases kept) and its
//! `crate::`, `super::` and `self::` paths elsewhere, each anchored at the module it starts
//! from.

use super::source::is_ident;

/// A path as written: where it starts and its segments (`use` trees expanded).
#[derive(Debug, Clone)]
pub struct Written {
    /// The module the path is relative to.
    pub base: Vec<String>,
    pub segments: Vec<String>,
    /// The name it is known by in the module that writes it (`use a::B as C`: `C`).
    pub alias: Option<String>,
    /// Written in a `use` declaration (so it can re-export).
    pub is_use: bool,
    /// Begins with a name, not `crate`, `super` or `self` (in a `use`: maybe another crate).
    pub bare: bool,
}

/// The paths module `module` writes: its `use` declarations and its `crate::`, `super::`
/// and `self::` paths elsewhere.
pub fn written_paths(module: &[String], text: &str) -> Vec<Written> {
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
