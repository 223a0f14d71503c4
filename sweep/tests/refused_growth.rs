//! A run whose network a unit cap refuses growth says so: each stage's record carries the
//! engine's count of refusals so far (the network that decides), and the report lists the
//! learners whose runs were refused. A run that never met a cap writes no such field, so its
//! record is as it was, and a record from before the field reads back with 0.

use std::path::Path;
use tth_input::Limits;
use tth_sweep::plan::{RunSpec, expand, load_plan};
use tth_sweep::record::RunRecord;
use tth_sweep::report::Report;
use tth_sweep::run::{Context, run};

fn pairs() -> Vec<RunSpec> {
    let dir = std::env::temp_dir().join(format!("tth-refused-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan_file = dir.join("refused.toml");
    std::fs::write(
        &plan_file,
        "name = \"refused\"\nseeds = [1]\n\
         [[generated]]\nkinds = [\"corners\"]\nevents = [8]\nseeds = 1\nchanges = [\"goal\"]\n\
         [[learners]]\nname = \"continual\"\n",
    )
    .unwrap();
    let plan = load_plan(Path::new(&plan_file), &Limits::DEFAULT).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    expand(&plan)
}

#[test]
fn a_run_refused_growth_by_its_cap_records_and_reports_it() {
    let free = pairs().remove(0);
    let mut capped = free.clone();
    let phases = &mut capped.entry.learner.phases;
    phases.network.growth.max_units = Some(1);
    phases.utilities_growth.max_units = Some(1);
    let ctx = Context::default();
    let (free, capped) = (run(&free, "test", &ctx), run(&capped, "test", &ctx));
    assert_eq!(free.error, None);
    assert_eq!(capped.error, None);
    // The free run grows past one unit and is refused nothing: no field in its record.
    assert!(free.stages.iter().any(|s| s.units > 1), "{:?}", free.stages);
    assert!(free.stages.iter().all(|s| s.refused_growth == 0));
    let free_text = serde_json::to_string(&free).unwrap();
    assert!(!free_text.contains("refused_growth"));
    // The capped one stays at its cap, refused at each stage's end more than before.
    let refused: Vec<u64> = capped.stages.iter().map(|s| s.refused_growth).collect();
    assert!(
        capped.stages.iter().all(|s| s.units <= 1),
        "{:?}",
        capped.stages
    );
    assert!(refused[0] > 0, "{refused:?}");
    assert!(refused.windows(2).all(|w| w[0] <= w[1]), "{refused:?}");
    let text = serde_json::to_string(&capped).unwrap();
    let back: RunRecord = serde_json::from_str(&text).unwrap();
    assert_eq!(back, capped);
    // A record from before the field reads back with 0.
    let old: RunRecord = serde_json::from_str(&strip_refused(&text)).unwrap();
    assert!(old.stages.iter().all(|s| s.refused_growth == 0));
    // The report lists the capped run alone, with its refusals at the end.
    let report = Report::new("refused", "test", &[free.clone(), capped.clone()]);
    assert_eq!(report.refused_growth.len(), 1);
    let g = &report.refused_growth[0];
    assert_eq!((g.learner.as_str(), g.runs), ("continual", 1));
    assert_eq!(g.refusals, *refused.last().unwrap());
    let md = report.markdown();
    assert!(md.contains("## Growth refused"), "{md}");
    assert!(md.contains(&format!(
        "- continual: runs refused 1, refusals {}",
        g.refusals
    )));
    let free_only = Report::new("free", "test", &[free]);
    assert!(free_only.refused_growth.is_empty());
    assert!(!free_only.markdown().contains("Growth refused"));
    let json = serde_json::to_string(&free_only).unwrap();
    assert!(!json.contains("refused_growth"));
}

/// The record's text with every stage's `refused_growth` taken out.
fn strip_refused(text: &str) -> String {
    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
    for stage in v["stages"].as_array_mut().unwrap() {
        stage.as_object_mut().unwrap().remove("refused_growth");
    }
    v.to_string()
}
