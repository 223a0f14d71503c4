//! The terminal: standard output that survives its reader going away, and notes on standard
//! error. `tth ... | head -1` closes the pipe early, and a plain `println!` then panics with a
//! broken pipe; here printing just stops (the command still finishes, its files included).
//! Any other failure to write standard output is remembered and fails the command at the end.

use std::io::{ErrorKind, Write};
use std::sync::Mutex;

static FAILURE: Mutex<Option<String>> = Mutex::new(None);

/// Writes to standard output (the `out!` and `outln!` macros call this).
pub fn write(args: std::fmt::Arguments) {
    if let Err(e) = std::io::stdout().lock().write_fmt(args) {
        remember(e);
    }
}

/// A note for the person at the terminal (standard error); lost if nobody reads it.
pub fn note(args: std::fmt::Arguments) {
    let _ = writeln!(std::io::stderr().lock(), "tth: note: {args}");
}

fn remember(e: std::io::Error) {
    if e.kind() != ErrorKind::BrokenPipe
        && let Ok(mut failure) = FAILURE.lock()
    {
        failure.get_or_insert_with(|| e.to_string());
    }
}

/// Flushes standard output; the first failure to write it, other than a closed pipe.
pub fn finish() -> Result<(), String> {
    if let Err(e) = std::io::stdout().lock().flush() {
        remember(e);
    }
    match FAILURE.lock().map(|f| f.clone()) {
        Ok(Some(e)) => Err(format!("cannot write the standard output: {e}")),
        _ => Ok(()),
    }
}

/// `print!` that does not panic on a closed pipe.
macro_rules! out {
    ($($arg:tt)*) => { $crate::console::write(format_args!($($arg)*)) };
}

/// `println!` that does not panic on a closed pipe.
macro_rules! outln {
    () => { $crate::console::write(format_args!("\n")) };
    ($($arg:tt)*) => {{
        $crate::console::write(format_args!($($arg)*));
        $crate::console::write(format_args!("\n"));
    }};
}

/// A note on standard error, prefixed `tth: note:`.
macro_rules! note {
    ($($arg:tt)*) => { $crate::console::note(format_args!($($arg)*)) };
}
