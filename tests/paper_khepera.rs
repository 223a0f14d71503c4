//! The paper end to end in the simulator (issue: `tth paper`): the default run (the standard
//! preset) and the paper's preset (`--preset paper`) through the binary, ten run seeds with
//! each, the variant mazes, and a run killed after its first phase and resumed, all with the
//! built-in senses (the paper with senses trained for each seed is
//! `cargo run --release --example paper_seeds`).
//!
//! Heavy: each run drives the robot through every trial, so these run in release builds only
//! (CI runs `cargo test --workspace --release`).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use tth_khepera::paper::{KheperaSetup, MazeText, PaperError, PaperRun};
use tth_khepera::senses::SavedSenses;
use tth_rl::report::PaperReport;
use tth_rl::rollout::deviation;

const FIG3: [f64; 7] = [0.57, 0.62, 0.69, 0.75, 0.83, 0.91, 1.00];
const FIG6: [f64; 8] = [0.52, 0.57, 0.62, 0.69, 0.75, 0.83, 0.91, 1.00];
/// The paper's seven events (khepera.md): sensation, teacher's action.
const FIG2_EVENTS: [(&str, &str); 7] = [
    ("no_light", "move_forward"),
    ("light_left", "turn_right"),
    ("no_light", "turn_right"),
    ("light_left", "turn_right"),
    ("light_right", "turn_left"),
    ("no_light", "turn_left"),
    ("light_ahead", "stop"),
];

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn maze(name: &str) -> MazeText {
    let path = repo(&format!("mazes/{name}.maze"));
    MazeText::new(name, std::fs::read_to_string(path).unwrap())
}

/// The paper with the built-in senses (trained on generated mazes with seed 1), run seed
/// `seed`, the default preset (the standard one).
fn run_paper(
    maze: MazeText,
    changed: MazeText,
    setup: &KheperaSetup,
    seed: u64,
) -> Result<PaperRun, PaperError> {
    run_preset(maze, changed, setup, tth_rl::PhasesConfig::default(), seed)
}

/// [`run_paper`] with the parameters `config`.
fn run_preset(
    maze: MazeText,
    changed: MazeText,
    setup: &KheperaSetup,
    config: tth_rl::PhasesConfig,
    seed: u64,
) -> Result<PaperRun, PaperError> {
    let text = include_str!("../data/perception/ksim-seed1.json");
    let saved = SavedSenses::from_json(text).unwrap();
    PaperRun::with_senses(maze, changed, setup, config, saved, seed)?.finish(setup)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-paper-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn within(got: &[f64], want: &[f64], tolerance: f64) -> bool {
    got.len() == want.len()
        && got
            .iter()
            .zip(want)
            .all(|(g, w)| (g - w).abs() <= tolerance)
}

/// Everything the issue asks of one run, as a list of what failed (empty: all held).
fn failures(run: &PaperRun) -> Vec<String> {
    let mut bad = Vec::new();
    let outcome = run.run.outcome().expect("all phases ran");
    let a = &run.apprenticeship;
    if !a.events_match_truth() {
        bad.push(format!(
            "perceived events {:?} differ from the teacher's",
            a.events
        ));
    }
    let imit = &outcome.imitation.train;
    if !(imit.converged && imit.epochs < 30 && imit.high_level_units == 3) {
        bad.push(format!(
            "imitation: {} epochs, {} units",
            imit.epochs, imit.high_level_units
        ));
    }
    let (boot_net, _) = run.run.bootstrap.as_ref().unwrap();
    let boot = outcome.bootstrap.rollout.chosen_utilities();
    if !(within(&boot, &FIG3, 0.03) && boot_net.high_level_units() == 5) {
        bad.push(format!(
            "bootstrap: {boot:.2?} with {} units",
            boot_net.high_level_units()
        ));
    }
    let adapt = outcome.adaptation.rollout.chosen_utilities();
    if !within(&adapt, &FIG6, 0.03) {
        bad.push(format!("adaptation: {adapt:.2?}"));
    }
    if outcome.adaptation.solves_earlier != [true] {
        bad.push("the original maze is no longer solved".into());
    }
    bad
}

/// The simulated set-up under the `no-progress` rule (not the paper's), named so that these
/// figures do not move when the default rule does.
fn no_progress_setup() -> KheperaSetup {
    KheperaSetup {
        env: tth_khepera::env::EnvConfig::for_rule(tth_maze::TrialRule::NoProgress),
        ..KheperaSetup::default()
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn the_default_run_reproduces_the_papers_tables_through_the_binary() {
    // The default run: the paper's trial rule (the default), seed 1, the default preset (the
    // standard one), named above the tables.
    let dir = scratch("default");
    let (text, r) = binary_report(&dir, &[]);
    assert!(
        text.starts_with("The learner followed")
            && text.contains(
                "\n\nParameters: the standard preset (the default; --preset paper for the \
                 paper's own)\n\nImitation (Fig. 2)"
            ),
        "{text}"
    );
    assert_eq!(r["preset"], "standard");
    // The standard preset's search finds the moved goal's way without a detour:
    // `tth paper --json FILE`, 2026-12-25: 2 trials of 8 decisions each.
    let adaptation = r["adaptation"]["trial_list"].as_array().unwrap();
    assert!(
        adaptation
            .iter()
            .all(|t| t["decisions"].as_u64().unwrap() == 8),
        "{adaptation:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The paper's own parameters through the binary, labelled: the same figures, and an
/// adaptation trial rewarded after living through wrong turns, drawn.
#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn the_papers_preset_reproduces_the_papers_tables_through_the_binary() {
    let dir = scratch("paper-preset");
    let (text, r) = binary_report(&dir, &["--preset", "paper", "--out", dir.to_str().unwrap()]);
    assert!(
        text.contains("\n\nParameters: the paper's (--preset paper)\n\nImitation (Fig. 2)"),
        "{text}"
    );
    assert_eq!(r["preset"], "paper");
    let adaptation = r["adaptation"]["trial_list"].as_array().unwrap();
    assert!(
        adaptation
            .iter()
            .any(|t| t["end"] == "stop_rewarded" && t["decisions"].as_u64().unwrap() > 8),
        "no rewarded adaptation trial with a detour: {adaptation:?}"
    );
    let detour = std::fs::read_to_string(dir.join("maze-3-adaptation-detour.svg"))
        .expect("the paper's preset draws an adaptation trial with a detour");
    assert!(
        detour.starts_with("<svg") && detour.contains("a rewarded adaptation trial with a detour"),
        "{detour}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// `tth paper ARGS --json DIR/run.json` (seed 1, the paper's rule): its text and report,
/// checked against the paper's figures whatever the preset: the seven events, 3 units after
/// imitation, 5 after bootstrapping in under 15 trials, none added in adaptation, the
/// utilities within 0.01 of 0.91^(T-t) and of Fig. 6, Fig. 1 still solved.
fn binary_report(dir: &Path, args: &[&str]) -> (String, serde_json::Value) {
    let json = dir.join("run.json");
    let out = Command::new(env!("CARGO_BIN_EXE_tth"))
        .arg("paper")
        .args(args)
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    common::succeeded(&out);
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        text.contains("Imitation (Fig. 2)") && text.contains("t=7:"),
        "{text}"
    );
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let numbers = |v: &serde_json::Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    assert_eq!(r["env"], "khepera");
    assert_eq!(r["seed"], 1);
    assert_eq!(r["trial_rule"], "paper");
    // Only a rule that is not the paper's is announced above the tables.
    assert!(!text.contains("Trial rule:"), "{text}");
    assert_eq!(r["events_match_teacher"], true);
    let events: Vec<(String, String)> = r["imitation"]["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["sensation"].as_str().unwrap().into(),
                e["action"].as_str().unwrap().into(),
            )
        })
        .collect();
    let want: Vec<(String, String)> = FIG2_EVENTS
        .iter()
        .map(|(s, a)| (s.to_string(), a.to_string()))
        .collect();
    assert_eq!(events, want);
    assert!(r["imitation"]["epochs"].as_u64().unwrap() < 30);
    assert_eq!(r["imitation"]["high_level_units"], 3);
    assert_eq!(r["bootstrap"]["high_level_units"], 5);
    // Fig. 3 "in less than 15 trials": the count is every trial run, none only a check.
    let boot_trials = r["bootstrap"]["trials"].as_u64().unwrap();
    assert!(boot_trials < 15, "{boot_trials} bootstrapping trials");
    assert_eq!(
        r["bootstrap"]["trial_list"].as_array().unwrap().len() as u64,
        boot_trials
    );
    let boot = numbers(&r["bootstrap"]["chosen_utilities"]);
    assert!(
        within(&boot, &FIG3, 0.03) && deviation(&boot, 0.91).unwrap_or(0.0) <= 0.01,
        "bootstrap utilities {boot:?}"
    );
    let adapt = numbers(&r["adaptation"]["chosen_utilities"]);
    assert!(
        within(&adapt, &FIG6, 0.01) && deviation(&adapt, 0.91).unwrap_or(0.0) <= 0.01,
        "adaptation utilities {adapt:?}"
    );
    // Every trial says how it ended: each phase's last trial is the rewarded `stop`, and an
    // adaptation trial lived through a wrong turn (the paper's rule ends a trial at `stop`).
    for phase in ["bootstrap", "adaptation"] {
        let trials = r[phase]["trial_list"].as_array().unwrap();
        assert!(!trials.is_empty(), "{phase}");
        assert!(
            trials
                .iter()
                .all(|t| t["end"].is_string() && t["decisions"].as_u64().unwrap() >= 1),
            "{phase}: {trials:?}"
        );
        assert_eq!(trials.last().unwrap()["end"], "stop_rewarded", "{phase}");
    }
    assert_eq!(r["adaptation"]["solves_original"], true);
    assert_eq!(r["adaptation"]["high_level_units"], 5);
    assert_eq!(r["adaptation"]["events"].as_array().unwrap().len(), 8);
    assert_eq!(r["adaptation"]["events"][6]["sensation"], "no_light");
    assert_eq!(r["adaptation"]["events"][6]["action"], "turn_left");
    (text, r)
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn at_least_nine_of_ten_seeds_reproduce_the_tables() {
    // Today's figures, under the rule they were measured with.
    let setup = no_progress_setup();
    let mut failed = Vec::new();
    for seed in 1..=10 {
        match run_paper(maze("fig1"), maze("fig5"), &setup, seed) {
            Ok(run) => {
                let bad = failures(&run);
                if !bad.is_empty() {
                    failed.push(format!("seed {seed}: {}", bad.join("; ")));
                }
            }
            Err(e) => failed.push(format!("seed {seed}: {e}")),
        }
    }
    eprintln!("{failed:#?}");
    assert!(
        failed.len() <= 1,
        "{} of 10 seeds failed: {failed:#?}",
        failed.len()
    );
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn the_pipeline_learns_and_adapts_on_the_variant_mazes() {
    // Today's figures, under the rule they were measured with.
    let setup = no_progress_setup();
    for variant in ["fig1-walls", "fig1-start", "fig1-goal"] {
        for (original, changed) in [("fig1", variant), (variant, "fig1")] {
            let run = run_paper(maze(original), maze(changed), &setup, 1)
                .unwrap_or_else(|e| panic!("{original} -> {changed}: {e}"));
            let outcome = run.run.outcome().unwrap();
            let report = PaperReport::new(
                &outcome,
                &run.run.demo,
                "khepera",
                &tth_path::paper::vocabulary(),
            );
            assert!(
                run.apprenticeship.events_match_truth(),
                "{original}: events"
            );
            assert!(
                report.imitation.converged,
                "{original} -> {changed}: imitation"
            );
            assert!(
                report.bootstrap.converged && report.bootstrap.solved,
                "{original} -> {changed}: bootstrap {:?}",
                report.bootstrap
            );
            assert!(
                report.adaptation.solved && report.adaptation.solves_original,
                "{original} -> {changed}: adaptation {:?}",
                report.adaptation
            );
        }
    }
}

/// Runs `tth paper` with `args`.
fn paper(args: &[&str]) -> std::process::Output {
    let mut all = vec!["paper"];
    all.extend_from_slice(args);
    common::tth(&all)
}

#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn a_run_killed_after_its_first_phase_resumes_to_the_same_report() {
    let whole = scratch("whole");
    let out = paper(&["--out", whole.to_str().unwrap()]);
    common::succeeded(&out);
    let expected = std::fs::read_to_string(whole.join("report.json")).unwrap();

    let cut = scratch("cut");
    let mut child = Command::new(env!("CARGO_BIN_EXE_tth"))
        .args(["paper", "--out", cut.to_str().unwrap()])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let first = cut.join("checkpoint-1-imitation.bin");
    let started = Instant::now();
    while !first.exists() {
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "no checkpoint appeared"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    let _ = child.kill();
    let _ = child.wait();
    // If the process outran the kill, put the directory back as a kill after the first
    // phase would have left it: the later checkpoints and the report go.
    for late in [
        "checkpoint-2-bootstrap.bin",
        "checkpoint-3-adaptation.bin",
        "report.json",
    ] {
        let _ = std::fs::remove_file(cut.join(late));
    }
    let out = paper(&["--resume", cut.to_str().unwrap()]);
    common::succeeded(&out);
    let resumed = std::fs::read_to_string(cut.join("report.json")).unwrap();
    assert_eq!(resumed, expected);
    for name in [
        "maze-3-adaptation.svg",
        "network-3-adaptation.svg",
        "learning-curves.svg",
    ] {
        assert!(cut.join(name).exists(), "{name} missing after resume");
    }
    let _ = std::fs::remove_dir_all(&whole);
    let _ = std::fs::remove_dir_all(&cut);
}

#[test]
fn bad_mazes_and_resume_dirs_are_refused_with_exit_code_2() {
    let dir = scratch("bad");
    let bad = dir.join("open.maze");
    std::fs::write(&bad, "name = open\n---\n#####\n#S.G.\n#####\n").unwrap();
    let out = paper(&["--maze", bad.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("open.maze:"));
    let out = paper(&["--resume", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no checkpoint"));
    std::fs::write(dir.join("checkpoint-1-imitation.bin"), b"not a checkpoint").unwrap();
    let out = paper(&["--resume", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("checkpoint-1-imitation.bin"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The paper's own trial rule (a trial ends at `stop`, a collision or its budget; wrong turns
/// are lived through) on the default mazes, run seeds 1-10, the default preset (the standard
/// one): Fig. 2, Fig. 3 and Fig. 6 at 0.01 in every seed, 3 units after imitation, 5 after
/// bootstrapping, none added in adaptation, Fig. 1 still solved. Measured by
/// `cargo run --release --example one_default -- plans/one_default_fresh.toml
/// robust-every-step-tolerance-0.001+retry-on-change+keep-followed` (the preset's candidate):
/// 15 epochs, 12 bootstrapping trials, Fig. 3 within 0.0069 and Fig. 6 within 0.0051.
#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn under_the_papers_trial_rule_the_default_holds_figs_2_3_and_6_at_0_01_in_ten_of_ten_seeds() {
    assert_eq!(
        tth_rl::PhasesConfig::default(),
        tth_rl::PhasesConfig::standard()
    );
    ten_seeds_under_the_papers_rule(tth_rl::PhasesConfig::default());
}

/// The same with the paper's preset (`--preset paper`). Successes that lived through wrong
/// turns used to be replayed whole: LTM diverged on them (seeds 1 and 6) or learned the detour
/// as the way (seeds 1, 3-7 and 10, 12-17 decisions). Replay now abandons an attempt that does
/// not contract, and replays a success with its loops erased (`tth_rl::loops`) and its
/// detours cut (`tth_rl::continual::shortest_actions`). The paper preset's networks take
/// stable steps; without the cut they lost Fig. 6 in seed 5 (10 decisions: a turn into a wall
/// at the start and the turn back, which loop erasure does not remove). Measured by
/// `cargo run --release --example long_trials` and `--example step_rules -- stable`.
#[test]
#[cfg_attr(debug_assertions, ignore = "slow in debug builds; CI runs release")]
fn under_the_papers_trial_rule_the_papers_preset_holds_figs_2_3_and_6_in_ten_of_ten_seeds() {
    let paper = tth_rl::PhasesConfig::paper();
    assert_eq!(paper.network.step_size, tth_core::StepSize::Stable);
    let (erased, cut) = ten_seeds_under_the_papers_rule(paper);
    // The successes did live through wrong turns: loop erasure and the cut are what this
    // measures (seed 5's success is cut by 2 decisions).
    assert!(erased > 0);
    assert!(cut > 0);
}

/// Figs. 2, 3 and 6 at 0.01 with `config` in run seeds 1-10 under the paper's rule; the
/// decisions the replays erased and cut.
fn ten_seeds_under_the_papers_rule(config: tth_rl::PhasesConfig) -> (usize, usize) {
    let setup = KheperaSetup {
        env: tth_khepera::env::EnvConfig::physical(),
        ..KheperaSetup::default()
    };
    let (mut erased, mut cut) = (0, 0);
    for seed in 1..=10 {
        let run = run_preset(maze("fig1"), maze("fig5"), &setup, config.clone(), seed)
            .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        let outcome = run.run.outcome().expect("all phases ran");
        // Fig. 2: the seven events, imitated with three units.
        assert!(run.apprenticeship.events_match_truth(), "seed {seed}");
        let imit = &outcome.imitation.train;
        assert!(imit.converged && imit.high_level_units == 3, "seed {seed}");
        // Fig. 3: two more units, the utilities 0.91^(T-t) within 0.01.
        let (boot_net, _) = run.run.bootstrap.as_ref().unwrap();
        let boot = outcome.bootstrap.rollout.chosen_utilities();
        assert_eq!(boot_net.high_level_units(), 5, "seed {seed}");
        assert!(
            boot.len() == 7 && deviation(&boot, 0.91).unwrap_or(0.0) <= 0.01,
            "seed {seed}: bootstrap {boot:?}"
        );
        assert!(
            // "in less than 15 trials", every one of them a learning trial.
            outcome.bootstrap.converged_at.is_some_and(|t| t < 15),
            "seed {seed}: {:?}",
            outcome.bootstrap.converged_at
        );
        // Fig. 6: no new unit, the eight decisions of the paper, within 0.01, and Fig. 1 still
        // solved.
        let adaptation = &outcome.adaptation;
        assert!(adaptation.solved_at.is_some(), "seed {seed}: not adapted");
        assert_eq!(adaptation.solves_earlier, [true], "seed {seed}");
        assert_eq!(
            adaptation.learner.ltm().high_level_units(),
            5,
            "seed {seed}: units grown in adaptation"
        );
        let adapt = adaptation.rollout.chosen_utilities();
        assert!(
            adapt.len() == 8
                && deviation(&adapt, 0.91).unwrap_or(0.0) <= 0.01
                && within(&adapt, &FIG6, 0.01),
            "seed {seed}: adaptation {adapt:?}"
        );
        for replay in adaptation.learner.replays() {
            assert!(replay.largest_error.is_finite(), "seed {seed}: {replay:?}");
            erased += replay.erased;
            cut += replay.cut;
        }
    }
    (erased, cut)
}
