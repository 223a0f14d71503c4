//! A behaviour gained in mid-life from a plan (`add_action` of a `[[files]]` table,
//! `plans/midlife.toml`): every run checks the earlier tasks' greedy paths unchanged to the
//! bit when `turn_back` joins (a change would be the run's error), and the continual
//! learners then learn `mazes/fig1-back.maze`, which under no-progress only `turn_back`
//! solves; the plan's mistakes are refused with their place.

use std::path::Path;
use tth_input::Limits;
use tth_maze::AddedAction;
use tth_sweep::plan::load::parse_plan;
use tth_sweep::plan::{expand, load_plan};
use tth_sweep::run::{Context, run};

fn plans() -> String {
    format!("{}/../plans", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn turn_back_joins_before_fig1_back_every_earlier_path_kept_and_the_continual_learners_learn_it() {
    let path = format!("{}/midlife.toml", plans());
    let plan = load_plan(Path::new(&path), &Limits::DEFAULT).unwrap();
    let runs = expand(&plan);
    assert_eq!(runs.len(), 40);
    let ctx = Context::default();
    let mut report = Vec::new();
    for spec in &runs {
        let r = run(spec, "test", &ctx);
        let name = format!("{} seed {}", spec.entry.learner.name, spec.entry.seed);
        assert_eq!(r.error, None, "{name}");
        let added = r
            .added_action
            .as_ref()
            .expect("the record says what joined");
        assert_eq!(added.action, AddedAction::TurnBack);
        assert_eq!((added.before, added.output, added.paths_checked), (2, 4, 2));
        assert!(added.decisions_checked >= 2, "{name}");
        assert_eq!(added.uses.len(), 3);
        let learned = r.stages[2].learned;
        if spec.entry.learner.name.starts_with("continual") {
            assert!(learned, "{name}: fig1-back learned");
            assert!(added.uses[2] >= 1, "{name}: its way takes turn_back");
        }
        // The robust learner and the default (the standard preset, whose search is the
        // robust one's): docs/continual.md, all three solved at the end in 10 of 10.
        if ["continual", "continual-robust"].contains(&spec.entry.learner.name.as_str()) {
            assert_eq!(r.solved[2], [true, true, true], "{name}: all three kept");
            // Fig. 1 and Fig. 5 have no dead end to turn round in on their way: the kept
            // paths do without it.
            assert_eq!(&added.uses[..2], &[0, 0], "{name}");
        }
        report.push(format!(
            "{name}: {} decisions kept; fig1-back learned {learned} in {:?} trials, turn_back \
             taken {:?}; solved at the end {:?}",
            added.decisions_checked, r.stages[2].trials_to_learn, added.uses, r.solved[2]
        ));
    }
    println!("{}", report.join("\n"));
}

fn refused(text: &str, expected: &str) {
    let folder = Path::new(&plans()).to_path_buf();
    let err = parse_plan(
        "bad.toml",
        text.as_bytes(),
        &folder,
        "bad",
        &Limits::DEFAULT,
        &|_, _| {},
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains(expected), "{err}");
}

#[test]
fn a_misplaced_or_unknown_added_action_is_refused_with_its_place() {
    let head = "seeds = 1\n[[learners]]\nname = \"continual\"\n[[files]]\n\
                tasks = [\"../mazes/fig1.maze\", \"../mazes/fig5.maze\"]\n";
    refused(
        &format!("{head}add_action = {{ action = \"turn_back\", before = 0 }}\n"),
        "bad.toml:6:14: add_action's `before` is 0",
    );
    refused(
        &format!("{head}add_action = {{ action = \"turn_back\", before = 2 }}\n"),
        "1 to 1 here",
    );
    refused(
        &format!("{head}add_action = {{ action = \"turn_around\", before = 1 }}\n"),
        "bad.toml:6",
    );
    refused(
        &format!(
            "env = \"khepera\"\n{head}add_action = {{ action = \"turn_back\", before = 1 }}\n"
        ),
        "add_action needs env = \"abstract\"",
    );
    refused(
        "seeds = 1\n[[learners]]\nname = \"continual\"\n[[files]]\neach = [\"../mazes/fig1.maze\"]\n\
         add_action = { action = \"turn_back\", before = 1 }\n",
        "not one task per file",
    );
}

#[test]
fn a_table_cannot_gain_an_action() {
    let text = "seeds = 1\ntrial_rule = \"no-progress\"\n[[learners]]\nname = \"tabular\"\n\
                [[files]]\ntasks = [\"../mazes/fig1.maze\", \"../mazes/fig1-back.maze\"]\n\
                add_action = { action = \"turn_back\", before = 1 }\n";
    let folder = Path::new(&plans()).to_path_buf();
    let plan = parse_plan(
        "t.toml",
        text.as_bytes(),
        &folder,
        "t",
        &Limits::DEFAULT,
        &|_, _| {},
    )
    .unwrap();
    let r = run(&expand(&plan)[0], "test", &Context::default());
    let err = r.error.unwrap();
    assert!(err.contains("cannot gain an action in mid-life"), "{err}");
}
