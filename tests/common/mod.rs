//! What the end-to-end tests of the `tth` binary share.
// Each test crate uses its own subset.
#![allow(dead_code)]

pub mod legible;

use std::io::Read;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The binary under test: the one built for these tests, or the one named by `TTH_TEST_BIN`
/// (to check that a regression test fails on an older build).
pub fn binary() -> String {
    std::env::var("TTH_TEST_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_tth").to_string())
}

/// Runs the `tth` binary with `args` and waits for it.
pub fn tth(args: &[&str]) -> Output {
    Command::new(binary())
        .args(args)
        .output()
        .expect("the tth binary runs")
}

/// Runs the `tth` binary with `args`, killing it (and failing the test) if it has not finished
/// within `limit`: for inputs that once made it hang.
pub fn tth_within(args: &[&str], limit: Duration) -> Output {
    let mut child = Command::new(binary())
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the tth binary runs");
    let (mut out, mut err) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    let readers = (
        std::thread::spawn(move || {
            let mut v = Vec::new();
            let _ = out.read_to_end(&mut v);
            v
        }),
        std::thread::spawn(move || {
            let mut v = Vec::new();
            let _ = err.read_to_end(&mut v);
            v
        }),
    );
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waiting for tth") {
            break status;
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("tth {args:?} did not finish within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        status,
        stdout: readers.0.join().unwrap(),
        stderr: readers.1.join().unwrap(),
    }
}

/// A fresh scratch directory for one test of one test crate.
pub fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `tth paper --env abstract ARGS --json FILE`, the report in a fresh scratch directory
/// `name`: the run must succeed; its standard output and its JSON report.
pub fn abstract_paper(name: &str, args: &[&str]) -> (String, serde_json::Value) {
    let json = scratch(name).join("report.json");
    let mut all = vec!["paper", "--env", "abstract"];
    all.extend_from_slice(args);
    all.extend(["--json", json.to_str().unwrap()]);
    let out = tth(&all);
    succeeded(&out);
    let text = String::from_utf8(out.stdout).unwrap();
    let report = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    (text, report)
}

/// A checkpoint's bytes with `payload` in place of its payload, framed and checksummed anew
/// (so only the content is wrong, as a producer bug or a hand edit would make it).
pub fn reframed(original: &[u8], payload: &[u8]) -> Vec<u8> {
    let mut bytes = original[..12].to_vec();
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(payload);
    let sum = tth_core::envelope::fnv1a64(&bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
    bytes
}

/// Exit code 0; otherwise the test fails showing what the binary said on standard error.
#[track_caller]
pub fn succeeded(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Exit code 2, no panic, and one message line starting `tth: PREFIX` and containing `part`.
pub fn refused(out: &Output, prefix: &str, part: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.lines().count(), 1, "one message: {err}");
    assert!(err.starts_with(&format!("tth: {prefix}")), "{err}");
    assert!(err.contains(part), "{err}");
}

/// A sweep folder's records by run id, wall times zeroed: what two sweeps of the same plan
/// must agree on.
pub fn sweep_records(
    dir: &std::path::Path,
) -> std::collections::BTreeMap<String, tth_sweep::record::RunRecord> {
    tth_sweep::store::read_records(dir)
        .unwrap()
        .records
        .into_iter()
        .map(|r| (r.id.clone(), r.without_times()))
        .collect()
}
