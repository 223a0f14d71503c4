//! `plans/one_default.toml` is an ablation of the paper's and the robust presets: every learner must be what its
//! name says, the paper's preset with one of the robust preset's switches turned on
//! (`paper+...`) or the robust preset with one turned off (`robust-...`). A plan's `phases`
//! replaces the preset's whole, so each learner writes every setting out; this checks them
//! against the presets themselves, so that the tables of docs/one-default.md measure what
//! they name.

use std::path::Path;
use tth_core::StatisticsMode;
use tth_rl::PhasesConfig;
use tth_sweep::learner::{LearnerSpec, Method, Start};
use tth_sweep::plan::load_plan;

/// A learner's settings: its phases and its trials per task.
type Setting = (PhasesConfig, usize);

fn preset(name: &str) -> Setting {
    let spec = LearnerSpec::preset(name, name).unwrap();
    (spec.phases, spec.max_trials)
}

/// `to` with the part `switch` taken from `from`.
fn take(to: &mut Setting, from: &Setting, switch: &str) {
    let (t, f) = (&mut to.0, &from.0);
    match switch {
        "steps" => t.network.step_size = f.network.step_size,
        "imitation-statistics" => t.network.growth.statistics = f.network.growth.statistics,
        "utilities-statistics" => t.utilities_growth.statistics = f.utilities_growth.statistics,
        "statistics" => {
            take(to, from, "imitation-statistics");
            take(to, from, "utilities-statistics");
        }
        "lesson" => t.bootstrap.replay = f.bootstrap.replay,
        "search" => t.continual.search = f.continual.search,
        "min" => t.continual.min_probability = f.continual.min_probability,
        "tolerance" => t.continual.replay_tolerance = f.continual.replay_tolerance,
        "margin" => t.continual.replay_margin = f.continual.replay_margin,
        "kept" => t.continual.successes_kept = f.continual.successes_kept,
        "trials" => {
            t.adaptation_max_trials = f.adaptation_max_trials;
            to.1 = from.1;
        }
        other => panic!("no switch {other}"),
    }
}

/// `s` with the growth criterion escalated on the learner's own evidence: an imitation
/// restart and an LTM replay restart run with on-change statistics (`+retry-on-change`).
fn retry_on_change(s: &mut Setting) {
    s.0.imitation.retry_statistics = Some(StatisticsMode::OnChange);
    s.0.continual.retry_statistics = Some(StatisticsMode::OnChange);
}

/// The setting a learner of the plan must have, from its name.
fn expected(name: &str) -> Setting {
    // The plan's tables (docs/one-default.md) were measured when the paper preset took the
    // paper's fixed steps (its default until 2026-12-25, now stable steps): the plan keeps
    // that preset, and `robust-fixed-steps` its steps.
    let (mut paper, robust) = (preset("continual-paper"), preset("continual-robust"));
    paper.0.network.step_size = tth_core::StepSize::Fixed;
    let on = [
        ("normalised", "steps"),
        ("on-change", "statistics"),
        ("lesson", "lesson"),
        ("search", "search"),
        ("min-0", "min"),
        ("tolerance-0.01", "tolerance"),
        ("margin-0.1", "margin"),
        ("kept-4", "kept"),
        ("100-trials", "trials"),
    ];
    let off = [
        ("fixed-steps", "steps"),
        ("every-step-imitation", "imitation-statistics"),
        ("every-step-utilities", "utilities-statistics"),
        ("every-step", "statistics"),
        ("no-lesson", "lesson"),
        ("no-search", "search"),
        ("min-0.02", "min"),
        ("tolerance-0.001", "tolerance"),
        ("margin-0", "margin"),
        ("kept-1", "kept"),
        ("500-trials", "trials"),
    ];
    if let Some(rest) = name.strip_prefix("paper+") {
        let mut s = paper;
        let (_, switch) = on.iter().find(|(n, _)| *n == rest).expect(name);
        take(&mut s, &robust, switch);
        return s;
    }
    // The switches no preset has, added last.
    let (name, keep) = match name.strip_suffix("+keep-followed") {
        Some(base) => (base, true),
        None => (name, false),
    };
    let (name, retry) = match name.strip_suffix("+retry-on-change") {
        Some(base) => (base, true),
        None => (name, false),
    };
    let mut rest = name.strip_prefix("robust-").expect(name);
    let mut s = robust;
    if retry {
        retry_on_change(&mut s);
    }
    // An attempt at a replay that stopped contracting kept when LTM follows every success.
    s.0.continual.keep_followed = keep;
    // A combination names its switches in turn, the longest name first.
    while !rest.is_empty() {
        let (n, switch) = off
            .iter()
            .find(|(n, _)| rest == *n || rest.starts_with(&format!("{n}-")))
            .unwrap_or_else(|| panic!("{name}: `{rest}` names no switch"));
        take(&mut s, &paper, switch);
        rest = rest[n.len()..].trim_start_matches('-');
    }
    s
}

/// The learners of plan `file` checked against their names; how many are variants.
fn check_learners(file: &str) -> usize {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    let plan = load_plan(&path, &Default::default()).unwrap();
    let mut variants = 0;
    for spec in &plan.learners {
        assert_eq!(
            (spec.method, spec.start, spec.bootstrap),
            (Method::Continual, Start::Imitation, true),
            "{}",
            spec.name
        );
        let got = (spec.phases.clone(), spec.max_trials);
        let want = match spec.name.as_str() {
            "continual-paper" | "continual-robust" => preset(&spec.name),
            name => {
                variants += 1;
                // A variant differs from both presets: every switch it names does something.
                assert!(
                    got != preset("continual-paper") && got != preset("continual-robust"),
                    "{name} is a preset"
                );
                expected(name)
            }
        };
        assert_eq!(got, want, "{}", spec.name);
    }
    variants
}

#[test]
fn every_learner_is_a_preset_with_the_switches_its_name_says() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("plans/one_default.toml");
    let plan = load_plan(&path, &Default::default()).unwrap();
    assert_eq!(
        plan.sequences.len(),
        630,
        "the pairs of plans/default_grid.toml"
    );
    assert_eq!(check_learners("plans/one_default.toml"), 24);
}

/// The selection, check and held-out plans of the escalated growth criterion: the grid's
/// kinds, events and changes on family seeds 1-3, 4-5 and 6-10, and the fresh plan of the
/// second round (seeds 11-15, held out from the choice of `keep_followed`), the same five
/// learners.
#[test]
fn the_selection_and_the_held_out_plans_split_the_family_seeds() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let grid = load_plan(&root.join("plans/default_grid.toml"), &Default::default()).unwrap();
    let mut names = None;
    for (file, seeds) in [
        ("plans/one_default_select.toml", 1..=3),
        ("plans/one_default_check.toml", 4..=5),
        ("plans/one_default_heldout.toml", 6..=10),
        ("plans/one_default_fresh.toml", 11..=15),
    ] {
        let plan = load_plan(&root.join(file), &Default::default()).unwrap();
        let mut got: Vec<u64> = plan
            .sequences
            .iter()
            .map(|s| s.info.family_seed.unwrap())
            .collect();
        got.dedup();
        got.sort_unstable();
        got.dedup();
        assert_eq!(got, seeds.clone().collect::<Vec<_>>(), "{file}");
        // Per family seed, the grid's sequences: 6 kinds x 7 event counts x 3 changes.
        for seed in seeds {
            let of = |p: &tth_sweep::plan::Plan, seed| {
                let mut v: Vec<(String, usize, String)> = p
                    .sequences
                    .iter()
                    .filter(|s| s.info.family_seed == Some(seed))
                    .map(|s| (s.info.kind.clone(), s.info.events, s.info.sequence.clone()))
                    .collect();
                v.sort();
                v
            };
            assert_eq!(of(&plan, seed).len(), 126, "{file}");
            assert_eq!(of(&plan, seed), of(&grid, 1), "{file}");
        }
        let learners: Vec<String> = plan.learners.iter().map(|l| l.name.clone()).collect();
        for candidate in [
            "robust-every-step-tolerance-0.001+retry-on-change",
            "robust-every-step-tolerance-0.001+retry-on-change+keep-followed",
        ] {
            assert!(learners.contains(&candidate.to_string()), "{file}");
        }
        assert_eq!(*names.get_or_insert(learners.clone()), learners, "{file}");
        assert_eq!(check_learners(file), 3, "{file}");
    }
}

/// The standard preset (the default: the sweeps' `continual`, `tth paper`'s, and
/// `PhasesConfig::default()`) is the candidate the one-default plans chose and judged, exactly
/// as `plans/one_default_fresh.toml` resolves it: every setting of the three phases and the
/// trials a task. The fields apart are `exploration`, how Q-learning trials choose actions
/// (the continual method never reads it: its choice is `phases.continual`'s, and each preset
/// sets it from its own minimum probability), and bootstrapping's second budget, added after.
#[test]
fn the_standard_preset_is_the_judged_candidate_field_by_field() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("plans/one_default_fresh.toml");
    let plan = load_plan(&path, &Default::default()).unwrap();
    let name = "robust-every-step-tolerance-0.001+retry-on-change+keep-followed";
    let mut candidate = plan
        .learners
        .iter()
        .find(|l| l.name == name)
        .expect(name)
        .clone();
    let standard = LearnerSpec::preset("continual", "continual").unwrap();
    // Judged without a second bootstrapping budget, which came after, judged on the any-maze
    // sets of `tth paper` (docs/one-default.md): nothing else differs.
    assert_eq!(candidate.phases.bootstrap.retry_statistics, None);
    candidate.phases.bootstrap.retry_statistics = Some(StatisticsMode::OnChange);
    assert_eq!(standard.phases, PhasesConfig::standard());
    assert_eq!(PhasesConfig::default(), PhasesConfig::standard());
    assert_eq!(standard.phases, candidate.phases);
    assert_eq!(standard.max_trials, 100);
    assert_eq!(
        standard.exploration,
        tth_rl::ExplorationConfig::UtilityProportional {
            min_probability: standard.phases.continual.min_probability
        }
    );
    candidate.name = standard.name.clone();
    candidate.exploration = standard.exploration;
    assert_eq!(candidate, standard);
    // And the paper's preset is what `continual` was: the paper's phases, 500 trials.
    let paper = LearnerSpec::preset("continual-paper", "continual-paper").unwrap();
    assert_eq!(
        (paper.phases, paper.max_trials),
        (PhasesConfig::paper(), 500)
    );
}
