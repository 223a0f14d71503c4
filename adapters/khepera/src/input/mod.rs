//! The simulator's files, each loader with its checks and placed messages (the shared parts,
//! [`tth_input::InputError`] and [`tth_input::Limits`], from `tth-input`): [`senses`] (trained
//! perception, JSON) and [`paper_run`] (`tth paper` phase checkpoints).

pub mod paper_run;
pub mod senses;
