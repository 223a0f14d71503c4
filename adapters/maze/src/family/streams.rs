//! The random streams of a family's seed ([`tth_rl::rng::stream`]): one per kind and size, so
//! that the families of one seed are independent, and the lifelong sequences' apart from them.
//! Stream ids, not seeds, carry the kind and size: the seed the user gives is never changed.

use super::kind::Kind;

/// Kinds and sizes below this many fit in the family streams (`kind * 256 + events`).
const KIND_STRIDE: u64 = 256;
/// The first stream of the lifelong sequences, above every family stream.
const SEQUENCE_BASE: u64 = 1 << 20;
/// A sequence's attempts are this far apart, above every sequence's first stream.
const ATTEMPT_STRIDE: u64 = 1 << 32;

fn kind_and_size(kind: Kind, events: usize) -> u64 {
    let kind_index = Kind::ALL.iter().position(|k| *k == kind).unwrap_or(0);
    kind_index as u64 * KIND_STRIDE + events as u64
}

/// The stream a family of `kind` with `events` events is drawn from.
pub fn family(kind: Kind, events: usize) -> u64 {
    kind_and_size(kind, events)
}

/// The stream attempt `attempt` of a lifelong sequence of `kind` and `events` draws its
/// changes from.
pub fn sequence(kind: Kind, events: usize, attempt: u64) -> u64 {
    SEQUENCE_BASE + kind_and_size(kind, events) + attempt * ATTEMPT_STRIDE
}
