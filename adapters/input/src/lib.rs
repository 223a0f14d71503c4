//! The user's files from disk: [`mod@file`], the one reader of every command's and plan's
//! files (regular files only, within the size limit). What every loader shares, the placed
//! [`InputError`], [`Limits`] and the [`text`] and [`json`] helpers, is the engine's
//! (`tth_core::input`, beside the loaders of the engine's own formats) and is re-exported here
//! for the task crates' loaders, which read their files through this crate.

pub mod file;

pub use tth_core::input::{InputError, Limits, json, text};
