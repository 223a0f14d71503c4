//! A sensation gained in mid-life from a plan (`add_sense = "corridor_length"`,
//! `plans/switch_back_sense.toml`): before a task whose demonstration conflicts with an
//! earlier task's, the sense joins the learner's networks, every earlier greedy path checked
//! unchanged to the bit (a change would be the run's error); a pair the sense makes solvable
//! is then learned and both kept by the robust continual learner, on the grids and in the
//! simulator (the sense read from the robot's odometry); the plan's mistakes are refused with
//! their place.

use std::path::Path;
use tth_input::Limits;
use tth_maze::AddedSense;
use tth_maze::sensed_phases::GainsSense;
use tth_sweep::plan::load::parse_plan;
use tth_sweep::plan::{Plan, expand, load_plan};
use tth_sweep::run::{Context, run};

fn plans() -> String {
    format!("{}/../plans", env!("CARGO_MANIFEST_DIR"))
}

/// The plan's start changes (every kind, 6 and 10 events, family seeds 21-25), the default
/// (`continual`, the standard preset) and the robust learner: the sense joins on every
/// aliased pair, and every pair it makes solvable (the checker's 13) is learned and both kept.
#[test]
fn the_sense_joins_at_the_conflict_keeps_the_original_path_and_both_tasks_are_learned() {
    let path = format!("{}/switch_back_sense.toml", plans());
    let plan = load_plan(Path::new(&path), &Limits::DEFAULT).unwrap();
    assert_eq!(plan.add_sense, Some(AddedSense::CorridorLength));
    let runs = expand(&plan);
    assert_eq!(runs.len(), 360);
    for learner in ["continual", "continual-robust"] {
        start_changes_the_sense_parts_are_kept(&runs, learner);
    }
}

/// `learner`'s runs of the plan's start changes: the sense joins on all 28 aliased pairs, and
/// the 13 it parts are learned and both kept.
fn start_changes_the_sense_parts_are_kept(runs: &[tth_sweep::plan::RunSpec], learner: &str) {
    let ctx = Context::default();
    let (mut joined, mut parted, mut kept) = (0, 0, 0);
    // Every run of the learner on a start change: quick, and where the sense parts most
    // pairs (13 of 28 on these seeds, `examples/sense_aliasing`).
    for spec in runs
        .iter()
        .filter(|s| s.entry.learner.name == learner && s.entry.source.sequence == "start")
    {
        let r = run(spec, "test", &ctx);
        let name = &spec.id;
        assert_eq!(r.error, None, "{name}");
        let aliased = r.aliasing.as_ref().is_some_and(|a| !a.solvable);
        let Some(added) = r.added_sense.as_ref() else {
            assert!(
                !aliased,
                "{name}: an aliased pair conflicts on its demonstrations"
            );
            continue;
        };
        joined += 1;
        assert_eq!(added.sense, AddedSense::CorridorLength);
        assert_eq!((added.before, added.conflict_with), (1, 0), "{name}");
        assert_eq!((added.first_column, added.columns), (4, 1));
        assert_eq!(added.paths_checked, 1);
        assert!(added.decisions_checked >= 2, "{name}");
        if added.solvable_with_sense {
            parted += 1;
            kept += usize::from(r.solved[1] == [true, true]);
        }
    }
    println!(
        "{learner}, start changes: the sense joined {joined}, parted {parted}, both kept {kept}"
    );
    assert_eq!(
        joined, 28,
        "{learner}: the sense joins on every aliased start change"
    );
    assert_eq!(
        parted, 13,
        "{learner}: the checker's count (examples/sense_aliasing)"
    );
    // docs/continual.md: all 19 pairs the sense parts are learned and both kept (13 start
    // changes, 6 wall changes), by either learner.
    assert_eq!(kept, parted, "{learner}: both kept on {kept} of {parted}");
}

/// The simulated plan's start changes, as the grid's above: the sense joins on every aliased
/// pair (the demonstrations the learner perceived conflict where the grids' do), and every
/// pair it makes solvable is learned and both kept (docs/continual.md: 18 of the 19 over all
/// changes, the one not kept a wall change).
#[test]
fn in_the_simulator_the_start_changes_the_sense_parts_are_all_kept() {
    let path = format!("{}/switch_back_sense_khepera.toml", plans());
    let plan = load_plan(Path::new(&path), &Limits::DEFAULT).unwrap();
    let ctx = Context::default();
    let (mut joined, mut parted, mut kept) = (0, 0, 0);
    for spec in expand(&plan)
        .iter()
        .filter(|s| s.entry.source.sequence == "start")
    {
        let r = run(spec, "test", &ctx);
        assert_eq!(r.error, None, "{}", spec.id);
        let aliased = r.aliasing.as_ref().is_some_and(|a| !a.solvable);
        assert_eq!(r.added_sense.is_some(), aliased, "{}", spec.id);
        if let Some(added) = &r.added_sense {
            joined += 1;
            if added.solvable_with_sense {
                parted += 1;
                kept += usize::from(r.solved[1] == [true, true]);
            }
        }
    }
    assert_eq!((joined, parted, kept), (28, 13, 13));
}

/// A plan `p.toml` of `text` in the shipped plans' folder, read.
fn parsed(text: &str) -> Result<Plan, String> {
    let folder = Path::new(&plans()).to_path_buf();
    parse_plan(
        "p.toml",
        text.as_bytes(),
        &folder,
        "p",
        &Limits::DEFAULT,
        &|_, _| {},
    )
    .map_err(|e| e.to_string())
}

/// The error of a plan `p.toml` in the shipped plans' folder that must be refused.
fn refusal(text: &str) -> String {
    parsed(text).unwrap_err()
}

/// A simulated plan with the sense, one aliased pair (corners, 6 events, family seed 24, the
/// start moved), the robust learner: the sense joins before the changed maze, read from the
/// robot's odometry; the original's greedy path in the simulator is checked unchanged to the
/// bit (a change would be the run's error) and both mazes are kept. A sense the plan does not
/// know is refused with its place, in the simulator as on the grids.
#[test]
fn add_sense_in_the_simulator_joins_at_the_conflict_and_both_tasks_are_kept() {
    let text = "env = \"khepera\"\nseeds = [1]\nadd_sense = \"corridor_length\"\n\
                [[generated]]\nkinds = [\"corners\"]\nevents = [6]\nseeds = [24]\n\
                changes = [\"start\"]\n[[learners]]\nname = \"continual-robust\"\n";
    let plan = parsed(text).unwrap();
    let runs = expand(&plan);
    assert_eq!(runs.len(), 1);
    let r = run(&runs[0], "test", &Context::default());
    assert_eq!(r.error, None);
    assert!(r.aliasing.as_ref().is_some_and(|a| !a.solvable));
    let added = r
        .added_sense
        .as_ref()
        .expect("the sense joins at the conflict");
    assert_eq!((added.before, added.conflict_with), (1, 0));
    assert_eq!((added.first_column, added.columns), (4, 1));
    assert_eq!((added.paths_checked, added.decisions_checked), (1, 6));
    assert!(added.solvable_with_sense);
    assert_eq!(r.solved[1], [true, true], "both kept");
    for (env, sense) in [
        ("khepera", "\"smell\""),
        ("khepera", "1"),
        ("abstract", "\"smell\""),
    ] {
        let text = text.replace("khepera", env);
        let err = refusal(&text.replace("\"corridor_length\"", sense));
        assert!(err.starts_with("p.toml:3:"), "{env} {sense}: {err}");
    }
}

/// The paper's run (Fig. 1, then Fig. 5, the paper's rule), then corridor_length added: both
/// learned paths keep their decisions and utilities to the bit; the check is not vacuous, a
/// new column with one weight off zero changes the utilities and `unchanged_inputs` says
/// where.
#[test]
fn the_sense_keeps_the_papers_paths_to_the_bit_and_a_perturbed_addition_is_caught() {
    use tth_maze::{GridEnv, Timing, TrialRule, parse_maze};
    use tth_path::paper::run_paper_on_grid;
    use tth_rl::PhasesConfig;
    let timing = Timing {
        steps_per_cell: 30.0,
        steps_per_turn: 10.0,
    };
    let rule = TrialRule::Paper;
    let maze = |t: &str| parse_maze(t).unwrap();
    let fig1 = maze(include_str!("../../mazes/fig1.maze"));
    let fig5 = maze(include_str!("../../mazes/fig5.maze"));
    let sense = [AddedSense::CorridorLength];
    for config in [PhasesConfig::paper(), PhasesConfig::robust()] {
        for seed in 1..=3u64 {
            let (outcome, _) = run_paper_on_grid(&fig1, &fig5, rule, timing, &config, seed)
                .unwrap()
                .unwrap();
            let learner = outcome.adaptation.learner;
            let envs = [&fig1, &fig5].map(|m| GridEnv::new(m.clone(), rule, timing));
            paths_kept_and_a_perturbed_addition_caught(
                learner,
                envs,
                |e| e.with_senses(&sense),
                &config,
                seed,
            );
        }
    }
}

/// The check above in the simulator: the paper's simulated run (Fig. 1, then Fig. 5, the
/// built-in senses, the default rule), then corridor_length added, read from the robot's
/// odometry: both learned paths, driven in the simulator, keep their decisions and utilities
/// to the bit, and one weight off zero on the new column is caught at the first decision after
/// a long corridor.
#[test]
fn in_the_simulator_the_sense_keeps_the_papers_paths_to_the_bit_and_a_perturbed_addition_is_caught()
{
    use tth_khepera::paper::{KheperaSetup, MazeText, PaperRun};
    use tth_khepera::senses::SavedSenses;
    use tth_rl::PhasesConfig;
    let text = include_str!("../../data/perception/ksim-seed1.json");
    let saved = SavedSenses::from_json(text).unwrap();
    let setup = KheperaSetup::default();
    let maze = |name: &str| {
        let text = std::fs::read_to_string(format!("{}/../mazes/{name}.maze", plans())).unwrap();
        MazeText::new(name, text)
    };
    for config in [PhasesConfig::paper(), PhasesConfig::robust()] {
        for seed in 1..=3u64 {
            let mazes = (maze("fig1"), maze("fig5"));
            let run = PaperRun::with_senses(
                mazes.0,
                mazes.1,
                &setup,
                config.clone(),
                saved.clone(),
                seed,
            )
            .and_then(|r| r.finish(&setup))
            .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
            let worlds = run.worlds(&setup).unwrap();
            let learner = run.run.adaptation.unwrap().learner;
            let sense = [AddedSense::CorridorLength];
            let envs = [worlds.original, worlds.changed];
            paths_kept_and_a_perturbed_addition_caught(
                learner,
                envs,
                |e| e.with_senses(&sense),
                &config,
                seed,
            );
        }
    }
}

/// Adds corridor_length to `learner` after its paper run (`add_sense_phase`, the worlds
/// `envs` without the sense, `sensed` gives them it): both paths checked to the bit and kept;
/// then one weight of 1e-9 from the new column into LTM's first unit changes the utilities at
/// the first decision after a long corridor, which some learned path meets.
fn paths_kept_and_a_perturbed_addition_caught<E: tth_rl::Environment + 'static>(
    mut learner: tth_rl::ContinualLearner,
    mut envs: [E; 2],
    sensed: impl Fn(E) -> E,
    config: &tth_rl::PhasesConfig,
    seed: u64,
) {
    use tth_core::{InputId, Link, NodeId};
    use tth_rl::sensation::{add_input_columns, add_sense_phase, unchanged_inputs};
    use tth_rl::{Episode, Learner, greedy_rollout};
    let max_steps = config.continual.q.max_steps;
    let before: Vec<_> = envs
        .iter_mut()
        .map(|e| learner.greedy(e, Episode::default(), max_steps).unwrap())
        .collect();
    let ltm = learner.ltm().clone();
    let [mut a, mut b] = envs.map(sensed);
    let out = add_sense_phase(&mut learner, 1, &before, &mut [&mut a, &mut b], max_steps)
        .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
    let decisions: usize = before.iter().map(|r| r.rows.len()).sum();
    assert_eq!((out.first_column, out.columns), (4, 1));
    assert_eq!((out.paths_checked, out.decisions_checked), (2, decisions));
    assert_eq!((learner.ltm().inputs(), learner.stm().inputs()), (5, 5));
    let solved = before.iter().filter(|r| r.solved()).count();
    assert_eq!(out.paths_kept, solved.min(config.continual.successes_kept));
    // One weight from the new column off zero: the first decision after a long corridor
    // changes its utilities.
    let mut off = ltm;
    add_input_columns(&mut off, 1);
    let link = Link {
        to: NodeId(0),
        from: InputId(4),
    };
    off.set_weight(link, 1e-9).unwrap();
    let mut caught = 0;
    for (old, env) in before.iter().zip([&mut a, &mut b]) {
        let after = greedy_rollout(&off, env, Episode::default(), max_steps).unwrap();
        let Some(t) = after.rows.iter().position(|r| r.input[4] == 1.0) else {
            unchanged_inputs(old, &after).unwrap();
            continue;
        };
        let why = unchanged_inputs(old, &after).unwrap_err();
        assert_eq!(
            why,
            format!("t={}: the utilities changed", t + 1),
            "seed {seed}"
        );
        caught += 1;
    }
    assert!(
        caught >= 1,
        "seed {seed}: a learned path meets a long corridor"
    );
}
