//! A learner whose greedy path cannot have changed since it was last judged keeps that
//! judgement (a table while no entry's best actions change, judged by a walk without rows;
//! the continual learner while LTM is unchanged): every record is the one a sweep that
//! judges every greedy path afresh after every trial writes, to the bit, but for the wall
//! times. On pairs and a lifelong sequence under the paper's trial rule, every trial's row
//! kept, relearning on: the tables (memoryless and windowed) and the continual learner's
//! three presets (the lifelong one replays its kept ways into LTM at each task's end).

use std::path::Path;
use tth_input::Limits;
use tth_sweep::plan::{expand, load_plan};
use tth_sweep::record::RunRecord;
use tth_sweep::run::{Context, run};

/// The record as JSON without its wall times.
fn timeless(record: &RunRecord) -> serde_json::Value {
    let mut v = serde_json::to_value(record).unwrap();
    v.as_object_mut().unwrap().remove("seconds");
    for stage in v["stages"].as_array_mut().unwrap() {
        stage.as_object_mut().unwrap().remove("seconds");
    }
    v
}

#[test]
fn kept_judgements_leave_every_record_as_judging_afresh_writes_it() {
    let dir = std::env::temp_dir().join(format!("tth-kept-judgements-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan_file = dir.join("kept.toml");
    std::fs::write(
        &plan_file,
        "name = \"kept\"\nseeds = [1]\nrelearn = true\nkeep_trials = true\n\
         [[generated]]\nkinds = [\"corners\", \"tjunction\"]\nevents = [6]\nseeds = 1\n\
         changes = [\"goal\", \"wall\"]\n\
         [[generated]]\nkinds = [\"corners\"]\nevents = [6]\nseeds = 1\nlifelong = 4\n\
         [[learners]]\nname = \"tabular\"\nmax_trials = 1500\n\
         [[learners]]\nname = \"windowed\"\nwindow = 2\nmax_trials = 1500\n\
         [[learners]]\nname = \"continual\"\n\
         [[learners]]\nname = \"continual-robust\"\n\
         [[learners]]\nname = \"continual-lifelong\"\n",
    )
    .unwrap();
    let plan = load_plan(Path::new(&plan_file), &Limits::DEFAULT).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let runs = expand(&plan);
    assert_eq!(runs.len(), 25, "five sequences, five learners");
    let (kept, afresh) = (Context::default(), Context::judging_always());
    let mut trials = 0;
    for spec in &runs {
        let record = run(spec, "test", &kept);
        assert_eq!(record.error, None, "{}", spec.entry.learner.name);
        trials += record.stages.iter().map(|s| s.trials.count).sum::<usize>();
        let again = run(spec, "test", &afresh);
        assert_eq!(
            timeless(&record),
            timeless(&again),
            "{} on {}",
            spec.entry.learner.name,
            spec.mazes[0].name
        );
    }
    // Enough trials after which a judgement could be kept for the comparison to mean
    // something.
    assert!(trials > 10_000, "{trials} trials");
}
