//! Why a run failed, in the two kinds a caller acts on differently: the input was unusable
//! (a file, a flag, a parameter: the user's to change) or something else went wrong
//! (numerical trouble, an I/O failure while writing). The binary maps the first to exit
//! code 2 and the second to 1 (`cmd::exit_code`); a library user reads the message.

use std::fmt;

/// Why a run failed, with a message that names the file, the flag or the step.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RunError {
    /// The user gave something unusable: a file, a flag, a parameter.
    BadInput(String),
    /// Anything else went wrong (numerical trouble, an I/O failure while writing).
    Failure(String),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::BadInput(m) | RunError::Failure(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for RunError {}
