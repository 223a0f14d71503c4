//! The report lists the episodes the continual learner ran to cut its successes' detours
//! (each stage's `detour_trials`) where it lists a stage's trial costs: beside the trials to
//! learn in every run's line (Markdown and JSON), and per learner in its own section; a
//! report of runs that cut none has neither.

use std::path::Path;
use tth_input::Limits;
use tth_sweep::plan::{expand, load_plan};
use tth_sweep::record::RunRecord;
use tth_sweep::report::Report;
use tth_sweep::run::{Context, run};

/// The records of a one-pair plan of generated mazes (corners, 6 events, family seed
/// `seed`, the start moved), the paper's preset; its plan in a scratch folder `name` (one per
/// test: tests run at once).
fn records(name: &str, seed: u64) -> Vec<RunRecord> {
    let dir = std::env::temp_dir().join(format!("tth-detours-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan_file = dir.join("detours.toml");
    std::fs::write(
        &plan_file,
        format!(
            "name = \"detours\"\nseeds = [1]\n\
             [[generated]]\nkinds = [\"corners\"]\nevents = [6]\nseeds = [{seed}]\n\
             changes = [\"start\"]\n[[learners]]\nname = \"continual-paper\"\n"
        ),
    )
    .unwrap();
    let plan = load_plan(Path::new(&plan_file), &Limits::DEFAULT).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let ctx = Context::default();
    expand(&plan).iter().map(|s| run(s, "test", &ctx)).collect()
}

#[test]
fn the_report_lists_each_stages_detour_trials_beside_its_trials() {
    let records = records("listed", 24);
    let r = &records[0];
    assert_eq!(r.error, None);
    let per_stage: Vec<usize> = r.stages.iter().map(|s| s.detour_trials).collect();
    let total: usize = per_stage.iter().sum();
    assert!(total > 0, "this pair's successes are cut: {per_stage:?}");
    let report = Report::new("detours", "test", &records);
    // JSON: the run's line, stage by stage, and the learner's total.
    let json = serde_json::to_value(&report).unwrap();
    let lines: Vec<usize> = json["run_lines"][0]["stages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["detour_trials"].as_u64().unwrap() as usize)
        .collect();
    assert_eq!(lines, per_stage);
    let learner = &json["detour_trials"][0];
    assert_eq!(learner["learner"], "continual-paper");
    assert_eq!(learner["trials"].as_u64(), Some(total as u64));
    assert_eq!(
        (learner["runs"].as_u64(), learner["cut_in"].as_u64()),
        (Some(1), Some(1))
    );
    assert_eq!(learner["stages"].as_u64(), Some(r.stages.len() as u64));
    // Markdown: beside the trials of each stage that ran any, and the section.
    let text = report.markdown();
    for (stage, &d) in r.stages.iter().zip(&per_stage) {
        let trials = stage.trials_to_learn.expect("learned");
        let beside = format!("{trials} trials + {d} detour trials");
        assert_eq!(text.contains(&beside), d > 0, "{beside}: {text}");
    }
    assert!(
        text.contains(&format!(
            "- continual-paper: {total} detour trials over {} stages of 1 runs (1 runs cut any)",
            r.stages.len()
        )),
        "{text}"
    );
}

#[test]
fn runs_that_cut_nothing_report_no_detour_trials() {
    let mut records = records("none", 24);
    for s in &mut records[0].stages {
        s.detour_trials = 0;
    }
    let report = Report::new("detours", "test", &records);
    let json = serde_json::to_value(&report).unwrap();
    assert!(json.get("detour_trials").is_none());
    let text = report.markdown();
    assert!(
        !text.contains("## Detour trials") && !text.contains("trials + "),
        "{text}"
    );
}
