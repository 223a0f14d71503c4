//! Places in a JSON text. serde_json reports positions only for syntax errors, and counts
//! columns in bytes (0 just after a line break); these turn its positions into characters and
//! find the place of a value checked after parsing (a vector of the wrong length, a width over
//! a limit), by one walk over the text that skips strings.

use super::InputError;
use super::text::line_col;
use serde_json::error::Category;

/// The error of `serde_json` on `text`, with its place in characters: the end of the text for
/// an unexpected end, else the character serde_json stopped at.
pub fn syntax_error(file: &str, text: &str, e: &serde_json::Error) -> InputError {
    let message = e.to_string();
    let message = message.split(" at line ").next().unwrap_or(&message);
    let place = if e.classify() == Category::Eof || e.line() == 0 {
        line_col(text.as_bytes(), text.len())
    } else {
        let start: usize = text
            .split_inclusive('\n')
            .take(e.line() - 1)
            .map(str::len)
            .sum();
        let line = text[start..].split('\n').next().unwrap_or("");
        let upto = e.column().saturating_sub(1).min(line.len());
        line_col(text.as_bytes(), start + upto)
    };
    InputError::at(file, place, message)
}

/// The line and column of top-level `key`'s name in an object, if it is there.
pub fn locate_key(text: &str, key: &str) -> Option<(usize, usize)> {
    let (start, _) = find_top_level_key(text.as_bytes(), key.as_bytes())?;
    Some(line_col(text.as_bytes(), start))
}

/// The line and column of `key[seq][step]` (an array of arrays) in a top-level object.
pub fn locate_element(
    text: &str,
    key: &str,
    seq: usize,
    step: Option<usize>,
) -> Option<(usize, usize)> {
    let bytes = text.as_bytes();
    let (_, end) = find_top_level_key(bytes, key.as_bytes())?;
    let outer = skip_to_value(bytes, end)?;
    let mut at = nth_element(bytes, outer, seq)?;
    if let Some(step) = step {
        at = nth_element(bytes, at, step)?;
    }
    Some(line_col(bytes, at))
}

/// Index just past the end of the string starting at `i` (which is a quote).
fn skip_string(bytes: &[u8], mut i: usize) -> usize {
    i += 1;
    while i < bytes.len() {
        match bytes[i] {
            b'\\' => i += 2,
            b'"' => return i + 1,
            _ => i += 1,
        }
    }
    i
}

/// The offsets of the start of `"key"` at nesting depth 1 of the top-level object, and just
/// after it (a key: followed by a colon, not a string value that happens to read the same).
fn find_top_level_key(bytes: &[u8], key: &[u8]) -> Option<(usize, usize)> {
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                let end = skip_string(bytes, i);
                if depth == 1
                    && end >= i + 2
                    && &bytes[i + 1..end - 1] == key
                    && skip_to_value(bytes, end).is_some_and(|v| bytes[end..v].contains(&b':'))
                {
                    return Some((i, end));
                }
                i = end;
                continue;
            }
            b'{' | b'[' => depth += 1,
            b'}' | b']' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    None
}

/// After a key, the offset of its value (past the colon and white space).
fn skip_to_value(bytes: &[u8], mut i: usize) -> Option<usize> {
    while i < bytes.len() && (bytes[i].is_ascii_whitespace() || bytes[i] == b':') {
        i += 1;
    }
    (i < bytes.len()).then_some(i)
}

/// The offset of element `n` of the array starting at `start` (which must be `[`).
fn nth_element(bytes: &[u8], start: usize, n: usize) -> Option<usize> {
    if bytes.get(start) != Some(&b'[') {
        return None;
    }
    let mut depth = 0usize;
    let mut index = 0usize;
    let mut i = start + 1;
    let mut at_element_start = true;
    while i < bytes.len() {
        let b = bytes[i];
        if depth == 0 && at_element_start && !b.is_ascii_whitespace() {
            if b == b']' {
                return None;
            }
            if index == n {
                return Some(i);
            }
            at_element_start = false;
        }
        match b {
            b'"' => {
                i = skip_string(bytes, i);
                continue;
            }
            b'{' | b'[' => depth += 1,
            b'}' | b']' => {
                if depth == 0 {
                    return None;
                }
                depth -= 1;
            }
            b',' if depth == 0 => {
                index += 1;
                at_element_start = true;
            }
            _ => {}
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_steps_across_lines() {
        let text = "{\"inputs\": 1, \"outputs\": 1,\n \"sequences\": [\n  [{\"input\": [1]}, {\"input\": [\"]\"]}],\n  [ {\"input\": [0]}]]}";
        let at = |s, t| locate_element(text, "sequences", s, Some(t));
        assert_eq!(at(0, 0), Some((3, 4)));
        assert_eq!(at(0, 1), Some((3, 20)));
        assert_eq!(at(1, 0), Some((4, 5)));
        assert_eq!(at(1, 1), None);
        assert_eq!(at(2, 0), None);
        assert_eq!(locate_key(text, "sequences"), Some((2, 2)));
        let text = "{\"name\": \"events\", \"events\": [1]}";
        assert_eq!(locate_key(text, "events"), Some((1, 20)));
    }

    #[test]
    fn syntax_errors_count_characters_and_end_of_file_has_a_column() {
        let text = "{\"é\": 1,\n \"ü\": x}";
        let e = serde_json::from_str::<serde_json::Value>(text).unwrap_err();
        assert_eq!(syntax_error("f", text, &e).place, Some((2, 7)));
        let text = "{\"a\": [1,\n";
        let e = serde_json::from_str::<serde_json::Value>(text).unwrap_err();
        assert_eq!(syntax_error("f", text, &e).place, Some((2, 1)));
    }
}
