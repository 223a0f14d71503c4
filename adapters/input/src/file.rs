//! Reading a user's file from disk: the one place that decides what may be read. Only a
//! regular file is opened (a FIFO would block forever waiting for a writer, a device such as
//! `/dev/zero` never ends, a directory is no file): the kind is checked before opening, by
//! name. The size is checked before reading and again while reading, so a file that grows or
//! reports no size (as special files do) stops at the limit instead of filling memory.

use super::InputError;
use std::fs;
use std::io::Read;
use std::path::Path;

/// What a path that is not a regular file is, for the message.
fn kind(meta: &fs::Metadata) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = meta.file_type();
        if t.is_fifo() {
            return "a named pipe (FIFO)";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if meta.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

/// The bytes of the regular file at `path`, at most `max_bytes` of them; else an error naming
/// the file and what is wrong (not there, not a regular file, too big, unreadable).
pub fn read_file(path: &Path, max_bytes: u64) -> Result<Vec<u8>, InputError> {
    let shown = path.display().to_string();
    let fail = |e: std::io::Error| InputError::file(&shown, format!("cannot read: {e}"));
    // Follows links: a link to a regular file is read, a link to a FIFO refused.
    let meta = fs::metadata(path).map_err(fail)?;
    if !meta.is_file() {
        return Err(InputError::file(
            &shown,
            format!("is {}, not a regular file", kind(&meta)),
        ));
    }
    let too_big = |len: u64| {
        InputError::file(
            &shown,
            format!(
                "the file has {len} bytes or more, over the limit of {max_bytes} (raise it with \
                 --max-file-mib)"
            ),
        )
    };
    if meta.len() > max_bytes {
        return Err(too_big(meta.len()));
    }
    let file = fs::File::open(path).map_err(fail)?;
    // Checked again on the open file: the path may have been swapped since.
    let meta = file.metadata().map_err(fail)?;
    if !meta.is_file() {
        return Err(InputError::file(
            &shown,
            format!("is {}, not a regular file", kind(&meta)),
        ));
    }
    let mut bytes = Vec::new();
    file.take(max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(fail)?;
    if bytes.len() as u64 > max_bytes {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_directories_and_devices_by_name() {
        let e = read_file(Path::new("."), 1 << 20).unwrap_err();
        assert!(e.to_string().contains("is a directory"), "{e}");
        #[cfg(unix)]
        {
            let e = read_file(Path::new("/dev/zero"), 1 << 20).unwrap_err();
            assert!(e.to_string().contains("is a device"), "{e}");
        }
        let e = read_file(Path::new("no-such-file.maze"), 1 << 20).unwrap_err();
        assert!(
            e.to_string().starts_with("no-such-file.maze: cannot read"),
            "{e}"
        );
    }
}
