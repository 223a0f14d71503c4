//! Every picture the project draws can be read: each text's box (from its font size and
//! length) inside the viewBox, off every other text, and off every point where two drawn lines
//! cross (`common::legible`). Checked on the pictures as the README and the reports show them
//! (the SVGs under `docs/`) and on fresh ones from the binary: the network (`tth fit --svg`, the
//! paper's three phases), the maze with trajectories (`tth sim --svg` on every shipped maze and
//! on a small generated one, the paper's four), the learning curves, and a sweep report's
//! charts (success by events, trials by learner, heat maps).

mod common;

use common::legible::faults;
use common::{scratch, succeeded, tth};
use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The SVG files under `dir`, sorted.
fn svgs(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut dirs = vec![dir.to_path_buf()];
    while let Some(d) = dirs.pop() {
        for entry in fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "svg") {
                found.push(path);
            }
        }
    }
    found.sort();
    found
}

/// Asserts that every picture in `files` is legible, naming every fault of every one.
fn assert_legible(files: &[PathBuf]) {
    assert!(!files.is_empty(), "no picture to check");
    let mut report = Vec::new();
    for file in files {
        let svg = fs::read_to_string(file).unwrap();
        for fault in faults(&svg) {
            report.push(format!("{}: {fault}", file.display()));
        }
    }
    assert!(
        report.is_empty(),
        "pictures that cannot be read:\n{}",
        report.join("\n")
    );
}

#[test]
fn the_checker_finds_overlaps_crossings_and_texts_outside() {
    let svg = |body: &str| format!(r#"<svg viewBox="0 0 200 100" font-size="10">{body}</svg>"#);
    let clear = svg(r#"<text x="10" y="20">abc</text><text x="10" y="40">abc</text>"#);
    assert!(faults(&clear).is_empty(), "{:?}", faults(&clear));
    let on_each_other = svg(r#"<text x="10" y="20">abc</text><text x="20" y="22">abc</text>"#);
    assert_eq!(faults(&on_each_other).len(), 1);
    let outside = svg(r#"<text x="190" y="20">abcdef</text>"#);
    assert_eq!(faults(&outside).len(), 1);
    let crossing = svg(concat!(
        r#"<line x1="0" y1="0" x2="100" y2="100"/><line x1="0" y1="100" x2="100" y2="0"/>"#,
        r#"<text x="50" y="53" text-anchor="middle">x</text>"#
    ));
    assert_eq!(faults(&crossing).len(), 1, "{:?}", faults(&crossing));
    // A rotated axis label: tall and narrow.
    let rotated = svg(
        r#"<text x="16" y="50" text-anchor="middle" transform="rotate(-90 16 50)">abcdef</text><text x="30" y="50">ab</text>"#,
    );
    assert!(faults(&rotated).is_empty(), "{:?}", faults(&rotated));
}

/// The pictures under `docs/` but the windowed baselines', which `tth sweep report` drew with
/// an older renderer from records that take 14 minutes to run again (and that `report.json`
/// cannot give back: it writes the runs that never learned as `null`); the same charts fresh
/// from today's renderer are `a_sweep_reports_pictures_can_be_read`'s.
#[test]
fn the_pictures_in_docs_can_be_read() {
    let windowed = root().join("docs/validation/windowed");
    let pictures: Vec<PathBuf> = svgs(&root().join("docs"))
        .into_iter()
        .filter(|p| !p.starts_with(&windowed))
        .collect();
    assert_legible(&pictures);
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn the_paper_runs_pictures_can_be_read() {
    let dir = scratch("pictures-paper");
    let out = dir.join("run");
    succeeded(&tth(&["paper", "--out", out.to_str().unwrap()]));
    // Every phase's maze and network and the learning curves: the default (standard) preset's
    // search adapts without a rewarded detour to draw.
    assert_eq!(svgs(&out).len(), 8, "{:?}", svgs(&out));
    assert_legible(&svgs(&out));
    let out = dir.join("paper");
    succeeded(&tth(&[
        "paper",
        "--preset",
        "paper",
        "--out",
        out.to_str().unwrap(),
    ]));
    let pictures = svgs(&out);
    // And with the paper's preset (the default trial rule being the paper's) the rewarded
    // adaptation trial that lived through wrong decisions.
    assert_eq!(pictures.len(), 9, "{pictures:?}");
    assert!(
        pictures
            .iter()
            .any(|p| p.ends_with("maze-3-adaptation-detour.svg")),
        "{pictures:?}"
    );
    assert_legible(&pictures);
    let robust = dir.join("robust");
    succeeded(&tth(&[
        "paper",
        "--preset",
        "robust",
        "--out",
        robust.to_str().unwrap(),
    ]));
    assert_legible(&svgs(&robust));
}

#[test]
fn the_network_drawn_by_fit_can_be_read() {
    let dir = scratch("pictures-fit");
    let data = root().join("examples/data");
    let mut pictures = Vec::new();
    for (file, extra) in [
        ("fig2.json", &["--paper-names"][..]),
        ("fig2.json", &[][..]),
        (
            "fig2-noisy.json",
            &["--epochs", "30", "--tolerance", "0.3"][..],
        ),
    ] {
        let svg = dir.join(format!("{}-{}.svg", file, pictures.len()));
        let data = data.join(file);
        let mut args = vec![
            "fit",
            "--data",
            data.to_str().unwrap(),
            "--svg",
            svg.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        succeeded(&tth(&args));
        pictures.push(svg);
    }
    assert_legible(&pictures);
}

#[test]
fn the_simulators_mazes_can_be_read() {
    let dir = scratch("pictures-sim");
    let small = dir.join("small.maze");
    succeeded(&tth(&[
        "maze",
        "generate",
        "--kind",
        "corners",
        "--events",
        "4",
        "--out",
        small.to_str().unwrap(),
    ]));
    let mut mazes: Vec<PathBuf> = fs::read_dir(root().join("mazes"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    mazes.sort();
    mazes.push(small);
    let mut pictures = Vec::new();
    for maze in &mazes {
        let svg = dir.join(format!(
            "{}.svg",
            maze.file_stem().unwrap().to_string_lossy()
        ));
        succeeded(&tth(&[
            "sim",
            "--maze",
            maze.to_str().unwrap(),
            "--svg",
            svg.to_str().unwrap(),
        ]));
        pictures.push(svg);
    }
    assert_legible(&pictures);
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn a_sweep_reports_pictures_can_be_read() {
    let dir = scratch("pictures-sweep");
    let plan = root().join("tests/data/sweep/pictures.toml");
    let runs = dir.join("runs");
    succeeded(&tth(&[
        "sweep",
        plan.to_str().unwrap(),
        "--out",
        runs.to_str().unwrap(),
    ]));
    succeeded(&tth(&["sweep", "report", runs.to_str().unwrap()]));
    let pictures = svgs(&runs);
    let has = |part: &str| pictures.iter().any(|p| p.to_string_lossy().contains(part));
    assert!(
        has("success-by-events") && has("trials-by-learner") && has("transfer-"),
        "{pictures:?}"
    );
    assert_legible(&pictures);
}
