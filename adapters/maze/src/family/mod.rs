//! Generated maze families: a maze of a given [`Kind`] whose optimal path has a requested
//! number of significant events, and its three changed versions (goal, a wall, start moved),
//! all from one seed.
//!
//! ```
//! use tth_maze::family::{Change, GenSpec, Kind, generate};
//! use tth_maze::plan;
//!
//! let spec = GenSpec { kind: Kind::Tjunction, events: 9, seed: 4, change: None };
//! let maze = generate(&spec).unwrap();
//! assert_eq!(plan(&maze).unwrap().len(), 9);
//! let moved = generate(&GenSpec { change: Some(Change::Goal), ..spec }).unwrap();
//! assert_ne!(plan(&moved), plan(&maze));
//! ```
//!
//! How: a route is laid out on a lattice of rooms (corridors one cell wide, 150 mm cells)
//! from a dead-end start to a dead-end goal through exactly `events - 2` decision points of
//! the kind's shapes; side corridors hang off the junctions and nothing else is drawn, so the
//! route is the only way and its decision points are the plan's. Lamps follow the kind's
//! recipe, at most one beside any cell. The changes edit that layout, and all four mazes are
//! rendered in one frame. Every result is checked with the planner itself; a layout that
//! fails a check is drawn again from the same seeded stream.

mod change;
mod generate;
mod judge;
mod junction;
mod kind;
mod lamps;
mod observable;
mod route;
mod sequence;
mod sketch;
pub mod streams;

// The parts import each other and the leaves, never this module: it only re-exports.
pub use generate::{
    Change, Family, GenError, GenSpec, MAX_EVENTS, MIN_EVENTS, generate, generate_family,
};
pub use kind::Kind;
pub use sequence::{Lifelong, change_of_task, generate_sequence};
