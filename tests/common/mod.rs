//! What the end-to-end tests of the `tth` binary share.
// Each test crate uses its own subset.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs the `tth` binary built for these tests with `args` and waits for it.
pub fn tth(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tth"))
        .args(args)
        .output()
        .expect("the tth binary runs")
}
