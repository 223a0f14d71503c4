//! Runs and their ids: an id depends on the run alone (not on the plan's order, nor on
//! sharding); shards are disjoint, cover the plan and differ in size by one at most; the
//! continual learner's run on the paper's two mazes is `tth paper --env abstract`'s, seed for
//! seed; a lifelong run's matrix says what its stages did; and a relearning in trouble on its
//! copy does not stop the run.

use std::collections::BTreeSet;
use std::path::Path;
use tth_input::Limits;
use tth_maze::{Aliasing, Maze, parse_maze};
use tth_path::PathTask;
use tth_path::paper::run_paper;
use tth_rl::PhasesConfig;
use tth_sweep::learner::LearnerSpec;
use tth_sweep::plan::expand::{plan_hash, shard};
use tth_sweep::plan::{Plan, RunSpec, expand, load_plan};
use tth_sweep::run::{Context, run};

fn small() -> Plan {
    let path = format!(
        "{}/../tests/data/sweep/small.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    load_plan(Path::new(&path), &Limits::DEFAULT).unwrap()
}

fn ids(runs: &[RunSpec]) -> BTreeSet<String> {
    runs.iter().map(|r| r.id.clone()).collect()
}

#[test]
fn ids_do_not_depend_on_the_plans_order_and_shards_partition_the_plan() {
    let plan = small();
    let runs = expand(&plan);
    assert_eq!(runs.len(), 72);
    assert_eq!(ids(&runs).len(), 72, "every run its own id");
    let mut reordered = plan.clone();
    reordered.sequences.reverse();
    reordered.learners.reverse();
    reordered.seeds.reverse();
    let again = expand(&reordered);
    assert_eq!(ids(&again), ids(&runs));
    assert_eq!(plan_hash(&again), plan_hash(&runs));
    for n in [1, 3, 7] {
        let slices: Vec<Vec<RunSpec>> = (0..n).map(|i| shard(&runs, i, n)).collect();
        let sizes: Vec<usize> = slices.iter().map(Vec::len).collect();
        assert_eq!(sizes.iter().sum::<usize>(), 72);
        assert!(sizes.iter().max().unwrap() - sizes.iter().min().unwrap() <= 1);
        let union: BTreeSet<String> = slices.iter().flat_map(|s| ids(s)).collect();
        assert_eq!(union, ids(&runs), "{n} shards cover the plan");
        // The same slices from the reordered plan.
        for (i, s) in slices.iter().enumerate() {
            assert_eq!(ids(&shard(&again, i, n)), ids(s));
        }
    }
    // Another seed is another run.
    let mut other = plan.clone();
    other.seeds = vec![4];
    assert!(ids(&expand(&other)).is_disjoint(&ids(&runs)));
}

#[test]
fn the_continual_learner_on_the_papers_mazes_is_tth_papers_run() {
    // The decision-level task (`run_paper` on `PathTask`) is `--env abstract` under
    // `no-progress`; the paper's rule's grid run is the test below.
    let mut plan = small();
    plan.trial_rule = tth_maze::TrialRule::NoProgress;
    let ctx = Context::default();
    let continual = expand(&plan)
        .into_iter()
        .filter(|r| r.entry.source.kind == "file" && r.entry.learner.name == "continual-paper");
    // With every preset: `continual` is `tth paper`'s default (standard), `continual-paper`
    // is `--preset paper`, `continual-robust` is `--preset robust`.
    let presets = [
        ("continual", PhasesConfig::standard()),
        ("continual-paper", PhasesConfig::paper()),
        ("continual-robust", PhasesConfig::robust()),
    ];
    for (mut spec, (preset, config)) in
        continual.flat_map(|r| presets.clone().map(|p| (r.clone(), p)))
    {
        spec.entry.learner = LearnerSpec::preset(preset, preset).unwrap();
        let record = run(&spec, "test", &ctx);
        let (outcome, _) = run_paper(
            &PathTask::fig1(),
            &PathTask::fig5(),
            &config,
            spec.entry.seed,
        )
        .unwrap();
        let (first, second) = (&record.stages[0], &record.stages[1]);
        assert_eq!(first.trials_to_learn, outcome.bootstrap.converged_at);
        assert_eq!(
            first.imitation.unwrap().epochs,
            outcome.imitation.train.epochs
        );
        assert_eq!(
            first.utilities,
            outcome.bootstrap.rollout.chosen_utilities()
        );
        assert_eq!(second.trials_to_learn, outcome.adaptation.solved_at);
        assert_eq!(second.trials.count, outcome.adaptation.log.len());
        assert_eq!(
            second.trials.rows.as_ref().map(Vec::len),
            Some(second.trials.count)
        );
        assert_eq!(
            second.utilities,
            outcome.adaptation.rollout.chosen_utilities()
        );
        assert_eq!(
            record.solved[1],
            vec![outcome.adaptation.solves_earlier[0], true]
        );
        assert_eq!(
            second.units,
            outcome.adaptation.learner.ltm().high_level_units()
        );
    }
}

#[test]
fn a_lifelong_runs_matrix_agrees_with_its_stages() {
    let plan = small();
    let ctx = Context::default();
    let runs = expand(&plan);
    let lifelong: Vec<&RunSpec> = runs
        .iter()
        .filter(|r| r.entry.source.sequence == "lifelong")
        .collect();
    assert_eq!(lifelong.len(), 12, "3 seeds, 4 learners");
    for spec in lifelong {
        let r = run(spec, "test", &ctx);
        assert_eq!(r.entry.tasks.len(), 5);
        assert_eq!(r.initial, vec![false; 5], "nothing solved before learning");
        // Lifelong sequences are observable by default: the record says solvable, as the
        // check of its mazes does.
        let mazes: Vec<Maze> = spec
            .mazes
            .iter()
            .map(|m| parse_maze(&m.text).unwrap())
            .collect();
        let verdict = Aliasing::of_mazes(&mazes).unwrap();
        assert!(verdict.solvable && verdict.pairs == 10);
        assert_eq!(r.aliasing.as_ref(), Some(&verdict));
        assert_eq!(r.solvability(), "solvable");
        for (j, stage) in r.stages.iter().enumerate() {
            assert_eq!(
                r.solved[j][j], stage.learned,
                "{}: task {j}",
                spec.entry.learner.name
            );
            let relearn = &r.relearn.as_ref().unwrap()[j];
            assert_eq!(relearn.len(), j);
            for (i, trials) in relearn.iter().enumerate() {
                // Still solved means nothing to relearn; not solved means trials, or never.
                assert_eq!(*trials == Some(0), r.solved[j][i], "after {j}, task {i}");
            }
        }
        let again = run(spec, "test", &ctx);
        assert_eq!(
            again.without_times(),
            r.without_times(),
            "same seed, same run"
        );
    }
}

/// A relearning whose copy runs into numerical trouble counts as not relearned and leaves the
/// run going: its accuracy row is recorded, the message kept, the run not stopped. The
/// learner takes the paper's fixed steps, under which these relearnings diverge (the default
/// stable steps do not).
#[test]
fn a_relearning_that_diverges_on_its_copy_does_not_stop_the_run() {
    let dir = std::env::temp_dir().join(format!("tth-sweep-relearn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("plan.toml");
    std::fs::write(
        &path,
        "name = \"relearn\"\nseeds = [1]\nrelearn = true\n[[generated]]\n\
         kinds = [\"tjunction\"]\nevents = [12]\nseeds = 20\nchanges = [\"goal\"]\n\
         [[learners]]\nname = \"imitation-only-fixed\"\nlearner = \"imitation-only\"\n\
         phases = { network = { step_size = \"fixed\" } }\n",
    )
    .unwrap();
    let plan = load_plan(&path, &Limits::DEFAULT).unwrap();
    let ctx = Context::default();
    let mut troubled = 0;
    for spec in expand(&plan) {
        let r = run(&spec, "test", &ctx);
        if r.relearn_errors.is_empty() || r.error.is_some() {
            continue;
        }
        troubled += 1;
        assert_eq!(r.stages.len(), 2, "both tasks learned in turn");
        assert_eq!(r.solved.len(), 2, "a row after each task");
        let relearn = r.relearn.as_ref().unwrap();
        let unsolved = relearn.iter().flatten().filter(|t| t.is_none()).count();
        assert!(unsolved >= r.relearn_errors.len(), "each failure a `null`");
        let e = &r.relearn_errors[0];
        assert!(
            e.starts_with("relearning task 0 after task 1 (imitation-only-fixed): diverged"),
            "{e}"
        );
    }
    assert!(
        troubled > 0,
        "no relearning ran into trouble: the test tests nothing"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn under_the_papers_rule_a_continual_run_is_tth_papers_grid_run_and_records_its_endings() {
    use tth_khepera::SimConfig;
    use tth_khepera::run::grid_timing;
    use tth_maze::TrialRule;
    use tth_maze::parse_maze;
    use tth_path::paper::run_paper_on_grid;
    let plan = small();
    let after = expand(&plan);
    let ctx = Context::default();
    let maze = |name: &str| {
        let path = format!("{}/../mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
        parse_maze(&std::fs::read_to_string(path).unwrap()).unwrap()
    };
    let (fig1, fig5) = (maze("fig1"), maze("fig5"));
    let timing = grid_timing(&SimConfig::default(), fig1.cell_mm);
    let mut spec = after
        .into_iter()
        .find(|r| r.entry.source.kind == "file" && r.entry.learner.name == "continual-paper")
        .unwrap();
    // The robust preset (the paper preset under this rule is docs/long-trials.md's matter;
    // this test is the rule's).
    spec.entry.learner = LearnerSpec::preset("continual-robust", "continual-robust").unwrap();
    let record = run(&spec, "test", &ctx);
    assert_eq!(record.error, None);
    assert_eq!(record.trial_rule, TrialRule::Paper);
    let config = PhasesConfig::robust();
    let (outcome, report) = run_paper_on_grid(
        &fig1,
        &fig5,
        TrialRule::Paper,
        timing,
        &config,
        spec.entry.seed,
    )
    .unwrap()
    .unwrap();
    let second = &record.stages[1];
    assert_eq!(second.trials.count, outcome.adaptation.log.len());
    let ends: Vec<String> = report
        .adaptation
        .trial_list
        .iter()
        .map(|t| t.end.clone())
        .collect();
    assert_eq!(second.trials.ends.as_ref(), Some(&ends));
    assert_eq!(second.trials.endings.values().sum::<usize>(), ends.len());
    assert!(
        ends.iter()
            .all(|e| tth_maze::TrialEnding::from_name(e).is_some())
    );
}

#[test]
fn a_record_with_a_non_finite_number_is_written_as_its_error_and_reads_back() {
    let plan = small();
    let runs = expand(&plan);
    let hash = plan_hash(&runs);
    let spec = runs
        .iter()
        .find(|r| r.entry.learner.name == "tabular")
        .unwrap();
    let mut record = run(spec, &hash, &Context::default());
    assert!(!record.stages.is_empty());
    // A diverged TD error: JSON has no NaN, and serde writes `null`, which no reader took
    // back (every later read of the folder failed).
    record.stages[0].trials.last_error = f64::NAN;
    let line = record.to_line().unwrap();
    let back: tth_sweep::record::RunRecord = serde_json::from_slice(&line).unwrap();
    assert_eq!(back.id, record.id);
    assert!(back.stages.is_empty() && !back.success());
    let error = back.error.unwrap();
    assert!(
        error.starts_with("the record would not read back"),
        "{error}"
    );
    // A record that reads back is written as it is.
    let fine = run(spec, &hash, &Context::default());
    let back: tth_sweep::record::RunRecord =
        serde_json::from_slice(&fine.to_line().unwrap()).unwrap();
    assert_eq!(back.without_times(), fine.without_times());
}

/// A plan's lifelong sequences are observable unless `observable = false` says otherwise;
/// `observable` beside `changes` is refused at its place in the file.
#[test]
fn a_plans_lifelong_sequences_are_observable_unless_it_says_otherwise() {
    let dir = std::env::temp_dir().join(format!("tth-sweep-observable-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("plan.toml");
    let verdicts = |observable: &str| -> Vec<bool> {
        std::fs::write(
            &path,
            format!(
                "name = \"o\"\nseeds = [1]\n[[generated]]\nkinds = [\"corners\", \"mixed\"]\n\
                 events = [6]\nseeds = 3\nlifelong = 6\n{observable}[[learners]]\n\
                 name = \"continual\"\n"
            ),
        )
        .unwrap();
        let plan = load_plan(&path, &Limits::DEFAULT).unwrap();
        plan.sequences
            .iter()
            .map(|s| {
                let mazes: Vec<Maze> = s
                    .tasks
                    .iter()
                    .map(|m| parse_maze(&m.text).unwrap())
                    .collect();
                Aliasing::of_mazes(&mazes).unwrap().solvable
            })
            .collect()
    };
    assert_eq!(verdicts(""), vec![true; 6]);
    assert_eq!(verdicts("observable = true\n"), vec![true; 6]);
    let drawn = verdicts("observable = false\n");
    assert_eq!(drawn.len(), 6);
    assert!(drawn.iter().any(|s| !s), "{drawn:?}");
    std::fs::write(
        &path,
        "name = \"o\"\nseeds = [1]\n[[generated]]\nevents = [6]\nseeds = 1\n\
         changes = [\"goal\"]\nobservable = true\n[[learners]]\nname = \"continual\"\n",
    )
    .unwrap();
    let e = load_plan(&path, &Limits::DEFAULT).unwrap_err().to_string();
    assert!(
        e.contains(":7:") && e.contains("`observable` is an option of `lifelong`"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A plan without `trial_rule` is the paper's now; a folder of runs recorded before the field
/// (all `no-progress`'s, their entries without it) keeps its ids: a plan naming `no-progress`
/// resumes it, the same plan without the field is refused there as another plan, so that one
/// folder never mixes the two rules.
#[test]
fn a_plan_without_a_rule_is_the_papers_and_an_old_folder_is_never_mixed_with_it() {
    use std::collections::HashSet;
    use tth_maze::TrialRule;
    use tth_sweep::plan::expand::RunEntry;
    use tth_sweep::record::RunRecord;
    use tth_sweep::store::{OutDir, PLAN, PlanMeta, RUNS, StoreError};
    let paper_plan = small();
    assert_eq!(paper_plan.trial_rule, TrialRule::Paper);
    assert_eq!(TrialRule::DEFAULT, TrialRule::Paper);
    let paper = expand(&paper_plan);
    let mut old_plan = paper_plan.clone();
    old_plan.trial_rule = TrialRule::NoProgress;
    let old = expand(&old_plan);
    // Every entry spells its rule; the two rules' runs never share an id.
    assert!(
        paper
            .iter()
            .all(|r| r.entry.trial_rule == Some(TrialRule::Paper))
    );
    assert!(
        old.iter()
            .all(|r| r.entry.trial_rule == Some(TrialRule::NoProgress))
    );
    assert!(ids(&paper).is_disjoint(&ids(&old)));
    assert_ne!(plan_hash(&paper), plan_hash(&old));
    // A record written before the field: its entry (and the record) without `trial_rule`.
    let spec = old
        .iter()
        .find(|r| r.entry.learner.name == "q" && r.entry.source.kind == "file")
        .unwrap();
    let hash = plan_hash(&old);
    let record = run(spec, &hash, &Context::default());
    assert_eq!(record.error, None);
    let mut value = serde_json::to_value(&record).unwrap();
    value.as_object_mut().unwrap().remove("trial_rule");
    value["entry"].as_object_mut().unwrap().remove("trial_rule");
    let line = serde_json::to_string(&value).unwrap() + "\n";
    let read: RunRecord = serde_json::from_str(&line).unwrap();
    assert_eq!(read.trial_rule, TrialRule::NoProgress);
    assert_eq!(read.entry.trial_rule, None);
    assert_eq!(read.entry.rule(), TrialRule::NoProgress);
    assert_eq!(read.entry.id(), spec.id, "the old entry keeps its id");
    let entry: RunEntry = read.entry.clone();
    assert_ne!(entry.id(), paper[spec.index].id);
    // The old folder.
    let dir = std::env::temp_dir().join(format!("tth-old-folder-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let meta = |plan: &Plan, runs: &[RunSpec]| PlanMeta {
        format: 1,
        plan: plan_hash(runs),
        name: plan.name.clone(),
        runs: runs.len(),
        shard: None,
        earlier: Vec::new(),
    };
    std::fs::write(
        dir.join(PLAN),
        serde_json::to_vec_pretty(&meta(&old_plan, &old)).unwrap(),
    )
    .unwrap();
    std::fs::write(dir.join(RUNS), &line).unwrap();
    let id_set = |runs: &[RunSpec]| runs.iter().map(|r| r.id.clone()).collect::<HashSet<_>>();
    let lock = tth_core::DirLock::acquire(&dir).unwrap();
    match OutDir::open(lock, &meta(&paper_plan, &paper), &id_set(&paper)) {
        Err(StoreError::Mismatch(why)) => assert!(why.contains("another plan"), "{why}"),
        other => panic!("the paper's plan took over an old folder: {other:?}"),
    }
    let lock = tth_core::DirLock::acquire(&dir).unwrap();
    let out = OutDir::open(lock, &meta(&old_plan, &old), &id_set(&old)).unwrap();
    assert_eq!(out.done, HashSet::from([spec.id.clone()]));
    assert!(out.grown.is_none());
    drop(out);
    std::fs::remove_dir_all(&dir).unwrap();
}
