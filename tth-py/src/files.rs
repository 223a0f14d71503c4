//! The user's files, read as the command line reads them: regular files only (a FIFO, a
//! device or a directory is refused by name before it is opened, so that `/dev/zero` or a
//! pipe can neither hang nor fill memory), and no more than the command line's 64 MiB
//! (`Limits::DEFAULT`), checked before reading and while reading (a file that grows).

use crate::errors;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::fs;
use std::io::Read;
use std::path::Path;
use tth_input::Limits;

/// The largest file read, in bytes (the command line's default, `--max-file-mib 64`).
pub const MAX_FILE_BYTES: u64 = Limits::DEFAULT.max_file_bytes;

/// The bytes of the regular file at `path`, of at most [`MAX_FILE_BYTES`]; anything else is an
/// `InputError` naming the file.
pub fn read_regular(path: &Path) -> PyResult<Vec<u8>> {
    let shown = path.display();
    let fail =
        |e: std::io::Error| errors::InputError::new_err(format!("{shown}: cannot read: {e}"));
    // `metadata` follows links but opens nothing: a FIFO is refused before `open` can block.
    let meta = fs::metadata(path).map_err(fail)?;
    if !meta.is_file() {
        let kind = if meta.is_dir() {
            "a directory"
        } else {
            "not a regular file (a device, a FIFO or a socket)"
        };
        return Err(errors::InputError::new_err(format!("{shown}: is {kind}")));
    }
    let too_big = |len: u64| {
        errors::InputError::new_err(format!(
            "{shown}: the file has {len} bytes or more, over the limit of {MAX_FILE_BYTES}"
        ))
    };
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_big(meta.len()));
    }
    let file = fs::File::open(path).map_err(fail)?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(fail)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
}

/// ``read_input(path) -> bytes``: a user's file as the package reads it (regular files of at
/// most 64 MiB; anything else raises ``InputError``). The Gymnasium environments read their
/// ``task=``, ``maze=`` and ``senses=`` files through it.
#[pyfunction]
pub fn read_input<'py>(py: Python<'py>, path: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyBytes>> {
    let path = path_of(path)?;
    let bytes = read_regular(&path)?;
    Ok(PyBytes::new(py, &bytes))
}

/// A path argument: a `str` or an `os.PathLike`; anything else is an `ArgumentError`.
pub fn path_of(obj: &Bound<'_, PyAny>) -> PyResult<std::path::PathBuf> {
    obj.extract::<std::path::PathBuf>().map_err(|_| {
        let name = obj
            .get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_default();
        errors::wrong_type(
            obj.py(),
            format!("a path must be a str or an os.PathLike, not {name}"),
        )
    })
}
