//! No function in the `src/` of any workspace crate (the binary's and every library's) is
//! longer than 80 lines.
//!
//! The binary's commands are split into a typed request, a run and a rendering, and the
//! libraries' long procedures into named steps; a function that grows past a screen is the
//! sign that two of those have merged again. A small scanner rather than a lint: every `fn`
//! item in `src/**/*.rs` is measured from the line of its `fn` to the line of its closing
//! brace (its doc comment not counted), after comments, string and character literals are
//! blanked so that their braces do not count. Tests, examples and benchmarks outside `src/`
//! (the benchmarks' package has none) are not measured.

#[path = "support/source.rs"]
mod source;

use source::{blank, is_ident, rust_files};
use std::fs;
use std::path::Path;

/// The longest a function of `src/` may be, in lines.
const MAX_LINES: usize = 80;

#[test]
fn no_function_in_any_src_is_longer_than_80_lines() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut crates = vec![".".to_string()];
    crates.extend(members(root));
    let mut files_seen = 0;
    let mut measured = 0;
    let mut long = Vec::new();
    for name in &crates {
        let src = root.join(name).join("src");
        if !src.is_dir() {
            // The benchmarks' package keeps its fixtures beside the benches, not in a src/.
            continue;
        }
        let files = rust_files(&src);
        files_seen += files.len();
        for file in &files {
            let text = fs::read_to_string(file).expect("a readable source file");
            for f in functions(&text) {
                measured += 1;
                if f.lines > MAX_LINES {
                    let shown = file.strip_prefix(root).unwrap_or(file).display();
                    long.push(format!(
                        "{shown}:{}: fn {} has {} lines",
                        f.line, f.name, f.lines
                    ));
                }
            }
        }
    }
    assert!(crates.len() > 10, "only {} crates found", crates.len());
    assert!(files_seen > 200, "only {files_seen} files found");
    assert!(measured > 1000, "only {measured} functions found");
    assert!(
        long.is_empty(),
        "functions over {MAX_LINES} lines (split them):\n{}",
        long.join("\n")
    );
}

/// The workspace's members, from the root manifest's `members = [...]`.
fn members(root: &Path) -> Vec<String> {
    let manifest = fs::read_to_string(root.join("Cargo.toml")).expect("the root manifest");
    let start = manifest.find("members").expect("a workspace");
    let list = &manifest[start..];
    let list = &list[list.find('[').unwrap() + 1..list.find(']').unwrap()];
    list.split(',')
        .map(|m| m.trim().trim_matches('"').to_string())
        .filter(|m| !m.is_empty())
        .collect()
}

/// The scanner measures what it is for: signatures with braces and semicolons in their
/// types, braces inside strings, raw strings, characters and comments, nested functions,
/// and bodiless trait methods.
#[test]
fn the_scanner_measures_functions_and_only_functions() {
    let text = r###"
trait T {
    fn bodiless(&self) -> [u8; 2];
}
/// fn not_this() {
fn one(x: [u8; 4]) -> impl Fn() {
    let s = "}}}";
    let r = r#"{ "quoted" }"#;
    let c = '}';
    let l: &'static str = "";
    // }
    /* { */
    fn inner() {
    }
    move || ()
}
fn two<'a>(x: &'a str) where 'a: 'a {}
"###;
    let found = functions(text);
    let got: Vec<(&str, usize, usize)> = found
        .iter()
        .map(|f| (f.name.as_str(), f.line, f.lines))
        .collect();
    assert_eq!(got, vec![("one", 6, 11), ("inner", 13, 2), ("two", 17, 1)]);
}

/// One function: its name, the line its `fn` is on (from 1) and its length in lines.
struct Function {
    name: String,
    line: usize,
    lines: usize,
}

/// Every function with a body in `text`, in the order their `fn` appears.
fn functions(text: &str) -> Vec<Function> {
    let code: Vec<char> = blank(text).chars().collect();
    let line_of = |at: usize| 1 + code[..at].iter().filter(|&&c| c == '\n').count();
    let mut found = Vec::new();
    let mut i = 0;
    while i + 2 < code.len() {
        let keyword = code[i] == 'f'
            && code[i + 1] == 'n'
            && code[i + 2].is_whitespace()
            && (i == 0 || !is_ident(code[i - 1]));
        if !keyword {
            i += 1;
            continue;
        }
        let name: String = code[i + 2..]
            .iter()
            .skip_while(|c| c.is_whitespace())
            .take_while(|&&c| is_ident(c))
            .collect();
        if let Some(open) = body_start(&code, i + 2) {
            let close = matching_brace(&code, open);
            let line = line_of(i);
            found.push(Function {
                name,
                line,
                lines: line_of(close) - line + 1,
            });
        }
        i += 2;
    }
    found
}

/// The `{` opening the body of the function whose signature starts at `from`, or none for a
/// declaration (`;` outside brackets: `[u8; 4]` is a type, not the end).
fn body_start(code: &[char], from: usize) -> Option<usize> {
    let mut depth = 0i32;
    for (j, &c) in code.iter().enumerate().skip(from) {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            '{' if depth == 0 => return Some(j),
            ';' if depth == 0 => return None,
            _ => {}
        }
    }
    None
}

/// The `}` that closes the `{` at `open` (the end of the text if none does).
fn matching_brace(code: &[char], open: usize) -> usize {
    let mut depth = 0;
    for (j, &c) in code.iter().enumerate().skip(open) {
        match c {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return j;
                }
            }
            _ => {}
        }
    }
    code.len() - 1
}
