//! Bytes to text, and text to safe messages: the one place that decides what a text file is.
//!
//! Every text file (maze, JSON, TOML) must be UTF-8; a leading byte-order mark is accepted and
//! skipped, for every kind alike (editors on some systems write one), so line 1, column 1 is
//! the first character after it. Positions are 1-based lines and columns counted in
//! characters, as an editor shows them.

use super::InputError;

const BOM: &[u8] = b"\xEF\xBB\xBF";

/// The text of `bytes`: UTF-8, without a leading byte-order mark. Invalid UTF-8 is refused
/// with the line and column of the first bad byte.
pub fn decode<'a>(file: &str, bytes: &'a [u8]) -> Result<&'a str, InputError> {
    let bytes = bytes.strip_prefix(BOM).unwrap_or(bytes);
    std::str::from_utf8(bytes).map_err(|e| {
        let at = e.valid_up_to();
        let hint = if bytes.starts_with(b"\xFF\xFE") || bytes.starts_with(b"\xFE\xFF") {
            " (this looks like UTF-16: save the file as UTF-8)"
        } else {
            ""
        };
        InputError::at(
            file,
            line_col(bytes, at),
            format!(
                "not UTF-8 text: byte 0x{:02x} cannot start or continue a character{hint}",
                bytes[at]
            ),
        )
    })
}

/// The 1-based line and column, in characters, of byte `offset` of `bytes` (UTF-8 up to the
/// offset).
pub fn line_col(bytes: &[u8], offset: usize) -> (usize, usize) {
    let before = &bytes[..offset.min(bytes.len())];
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
    (line, 1 + chars_in(&before[line_start..]))
}

/// The number of characters in UTF-8 `bytes` (continuation bytes are not counted).
pub fn chars_in(bytes: &[u8]) -> usize {
    bytes.iter().filter(|&&b| b & 0xC0 != 0x80).count()
}

/// `text` with control characters (and the invisible characters that reorder or hide text)
/// written as escapes, so that a file's content quoted in a message cannot move the cursor,
/// clear the screen or disguise itself.
pub fn escape_controls(text: &str) -> String {
    let hidden = |c: char| {
        c.is_control()
            || matches!(c, '\u{200B}'..='\u{200F}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}' | '\u{FEFF}')
    };
    if !text.chars().any(hidden) {
        return text.to_string();
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if hidden(c) {
            out.extend(c.escape_unicode());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_count_characters_and_skip_the_bom() {
        assert_eq!(line_col("ab\nçé x".as_bytes(), "ab\nçé ".len()), (2, 4));
        assert_eq!(decode("f", b"\xEF\xBB\xBFname").unwrap(), "name");
        let e = decode("f", b"ok\n\xC3\xA9t\xE9!").unwrap_err();
        assert_eq!(
            e.to_string(),
            "f:2:3: not UTF-8 text: byte 0xe9 cannot start or continue a character"
        );
        assert_eq!(escape_controls("a\u{1b}[2Jb\n"), "a\\u{1b}[2Jb\\u{a}");
    }
}
