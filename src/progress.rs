//! How a long run tells the person waiting where it is: a run reports [`Progress`] through a
//! callback and knows nothing of terminals (the binary's `Bar` shows those reports on standard
//! error; a library user does with them what it likes).

/// Where a run is: `done` of `total` steps (runs, phases, families), working on `message`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Progress {
    pub done: u64,
    pub total: u64,
    pub message: String,
}

impl Progress {
    pub fn new(done: u64, total: u64, message: impl Into<String>) -> Self {
        Progress {
            done,
            total,
            message: message.into(),
        }
    }
}
