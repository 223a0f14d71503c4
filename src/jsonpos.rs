//! Finding where a value sits in a JSON text, so that an error found after parsing (a vector of
//! the wrong length, say) can still name its line and column. serde_json reports positions only
//! for syntax errors; this scanner walks the text once, skipping strings, to the element wanted.

/// The 1-based line and column of `sequences[seq][step]` in a `tth fit` data file.
pub fn locate_step(text: &str, seq: usize, step: usize) -> Option<(usize, usize)> {
    let bytes = text.as_bytes();
    let key = find_top_level_key(bytes, b"sequences")?;
    let outer = skip_to_value(bytes, key)?;
    let inner = nth_element(bytes, outer, seq)?;
    let at = nth_element(bytes, inner, step)?;
    Some(line_col(bytes, at))
}

/// The 1-based line and column of byte `offset`.
pub fn line_col(bytes: &[u8], offset: usize) -> (usize, usize) {
    let before = &bytes[..offset.min(bytes.len())];
    let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
    let col = 1 + before.iter().rev().take_while(|&&b| b != b'\n').count();
    (line, col)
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

/// The offset just after `"key"` at nesting depth 1 of the top-level object.
fn find_top_level_key(bytes: &[u8], key: &[u8]) -> Option<usize> {
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                let end = skip_string(bytes, i);
                if depth == 1 && end >= i + 2 && &bytes[i + 1..end - 1] == key {
                    return Some(end);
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
        assert_eq!(locate_step(text, 0, 0), Some((3, 4)));
        assert_eq!(locate_step(text, 0, 1), Some((3, 20)));
        assert_eq!(locate_step(text, 1, 0), Some((4, 5)));
        assert_eq!(locate_step(text, 1, 1), None);
        assert_eq!(locate_step(text, 2, 0), None);
    }
}
