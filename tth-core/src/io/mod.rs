//! Files, written so that neither a crash nor a second run spoils them: [`write_atomic`]
//! replaces a file whole or not at all (and clears away what killed writers left), [`DirLock`]
//! keeps two runs out of one output directory, and [`same_file`] tells whether two paths name
//! one file (so that a command can refuse to write over its own input). Errors name the file
//! and what could not be done with it.
//!
//! Each part is its own module and the parts import only the leaves (`error`, `identity`),
//! never this one, so the module graph has no circle.

mod atomic;
mod error;
mod identity;
mod lock;
mod read;
#[cfg(test)]
mod scratch;

pub use atomic::write_atomic;
pub use error::{FileAction, FileError};
pub use identity::same_file;
pub use lock::{DirLock, LockError};
pub use read::read;
