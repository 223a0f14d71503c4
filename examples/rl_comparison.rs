//! Every learner and setting on the paper's tasks, over 20 seeds (1-20), in one table: trials
//! until the greedy path (always the best action, no learning) solves the task.
//!
//! - Fig. 1 from scratch: each named learner of [`LearnerSpec`] on a zero network;
//! - Fig. 1 after imitation: the three phases' first two with the paper's and the robust preset;
//! - Fig. 5 after Fig. 1: the continual learner as the paper's runner uses it (after imitation
//!   and bootstrapping), the robust continual learner going on after learning Fig. 1 from
//!   scratch, and plain Q-learning (with and without replay) going on with the bootstrapped
//!   network; with how many still solve Fig. 1 afterwards.
//! - with `--sim`: the robust continual learner from scratch in the simulator (the shipped
//!   mazes, the perception trained once with seed 1), Fig. 1 then Fig. 5.
//!
//! Run: `cargo run --release --example rl_comparison [-- --sim]` (prints markdown; the
//! README's comparison table came from this command). Nothing here was tuned on these tasks:
//! the robust settings were chosen on generated maze families (generator seeds 101-200).

use tth_adapters::khepera::paper::{KheperaSetup, environment};
use tth_adapters::khepera::senses::train_senses;
use tth_adapters::maze::parse_maze;
use tth_adapters::path::{PathEnv, PathTask};
use tth_rl::phases::{bootstrap_phase, imitation_phase};
use tth_rl::record::median_trials;
use tth_rl::spec::LearnerSpec;
use tth_rl::{Environment, Episode, Learner, Preset, Trial};

const SEEDS: u64 = 20;
const MAX_TRIALS: usize = 20_000;
const FIG1_MAZE: &str = include_str!("../mazes/fig1.maze");
const FIG5_MAZE: &str = include_str!("../mazes/fig5.maze");

/// Whether the learner's greedy path solves `env`.
fn solves(learner: &dyn Learner, env: &mut dyn Environment) -> bool {
    learner
        .greedy(env, Episode::default(), 100)
        .is_ok_and(|r| r.solved)
}

/// Trials until the greedy path solves `env` (0: before the first), at most `max`.
fn until_solved(learner: &mut dyn Learner, env: &mut dyn Environment, max: usize) -> Option<usize> {
    if solves(learner, env) {
        return Some(0);
    }
    (1..=max).find(|&t| {
        learner.trial(env, Trial::new(t)).expect("the trial runs");
        solves(learner, env)
    })
}

/// `median | range | got there`, unsolved runs counting as larger than any number.
fn summary(counts: &[Option<usize>]) -> String {
    let done: Vec<usize> = counts.iter().flatten().copied().collect();
    let median = median_trials(counts).map_or("-".into(), |m| m.to_string());
    let range = match (done.iter().min(), done.iter().max()) {
        (Some(lo), Some(hi)) => format!("{lo}-{hi}"),
        _ => "-".into(),
    };
    format!("{median} | {range} | {}/{}", done.len(), counts.len())
}

/// One row: the task, the learner, the counts, and how many still solve Fig. 1 (if asked).
struct Row {
    task: &'static str,
    learner: String,
    counts: Vec<Option<usize>>,
    keeps_fig1: Option<usize>,
}

fn print(rows: &[Row]) {
    println!("| task | learner and setting | median trials | range | runs solved | Fig. 1 still solved |");
    println!("|---|---|---|---|---|---|");
    for r in rows {
        let keeps = r.keeps_fig1.map_or("".into(), |k| format!("{k}/{}", r.counts.len()));
        println!("| {} | {} | {} | {keeps} |", r.task, r.learner, summary(&r.counts));
    }
}

fn main() {
    let sim = std::env::args().any(|a| a == "--sim");
    let (fig1, fig5) = (PathTask::fig1(), PathTask::fig5());
    let demo = fig1.demonstration();
    let mut rows = Vec::new();
    let seeds = 1..=SEEDS;

    // Fig. 1 from scratch, and (for the robust continual learner) Fig. 5 after it.
    for name in LearnerSpec::NAMES {
        let spec = LearnerSpec::named(name, 4, 4).expect("a named learner");
        let (mut first, mut then, mut keeps) = (Vec::new(), Vec::new(), 0);
        for seed in seeds.clone() {
            let mut learner = spec.build(seed).expect("the learner builds");
            let mut env1 = PathEnv::new(fig1.clone());
            first.push(until_solved(learner.as_mut(), &mut env1, MAX_TRIALS));
            if name == "continual-robust" {
                let mut env5 = PathEnv::new(fig5.clone());
                then.push(until_solved(learner.as_mut(), &mut env5, MAX_TRIALS));
                keeps += usize::from(solves(learner.as_ref(), &mut env1));
            }
        }
        rows.push(Row {
            task: "Fig. 1 from scratch",
            learner: format!("`{name}`"),
            counts: first,
            keeps_fig1: None,
        });
        if !then.is_empty() {
            rows.push(Row {
                task: "Fig. 5 after Fig. 1 from scratch",
                learner: format!("`{name}`, going on"),
                counts: then,
                keeps_fig1: Some(keeps),
            });
        }
    }

    // Imitation, then bootstrapping and adaptation as `tth paper --env abstract` runs them,
    // and plain Q-learning going on from the bootstrapped network.
    for preset in Preset::ALL {
        let config = preset.config();
        let (mut imitated, mut boot, mut adapt, mut keeps) = (vec![], vec![], vec![], 0);
        let (mut plain, mut plain_keeps) = (Vec::new(), [0usize; 2]);
        let mut plain_replay = Vec::new();
        for seed in seeds.clone() {
            let mut env1 = PathEnv::new(fig1.clone());
            let mut env5 = PathEnv::new(fig5.clone());
            let (mut net, imitation) = imitation_phase(&mut env1, &demo, &config).unwrap();
            imitated.push(imitation.rollout.solved.then_some(0));
            net.set_growth(config.utilities_growth.clone()).unwrap();
            let (net, b) = bootstrap_phase(net, &mut env1, &demo, &config.bootstrap, seed).unwrap();
            boot.push(b.converged_at);
            let mut run = tth_rl::PhasedRun::new(demo.clone(), config.clone(), seed);
            while run.next_phase().is_some() {
                run.advance(&mut env1, &mut env5).unwrap();
            }
            let outcome = run.outcome().unwrap();
            adapt.push(outcome.adaptation.solved_at);
            keeps += usize::from(outcome.adaptation.solves_earlier[0]);
            if preset == Preset::Paper {
                for (k, name) in ["q", "q-replay"].into_iter().enumerate() {
                    let spec = LearnerSpec::named(name, 4, 4).unwrap();
                    let mut q = spec.build_on(Some(net.clone()), seed).unwrap();
                    let t = until_solved(q.as_mut(), &mut env5, MAX_TRIALS);
                    [&mut plain, &mut plain_replay][k].push(t);
                    plain_keeps[k] += usize::from(solves(q.as_ref(), &mut env1));
                }
            }
        }
        let p = preset.name();
        rows.push(Row {
            task: "Fig. 1 after imitation",
            learner: format!("imitation only (`--preset {p}`)"),
            counts: imitated,
            keeps_fig1: None,
        });
        rows.push(Row {
            task: "Fig. 1 after imitation: utilities converged",
            learner: format!("bootstrapping (`--preset {p}`)"),
            counts: boot,
            keeps_fig1: None,
        });
        rows.push(Row {
            task: "Fig. 5 after Fig. 1 (imitated, bootstrapped)",
            learner: format!("continual learner (`tth paper --env abstract --preset {p}`)"),
            counts: adapt,
            keeps_fig1: Some(keeps),
        });
        if preset == Preset::Paper {
            for (k, (name, counts)) in [("q", plain), ("q-replay", plain_replay)]
                .into_iter()
                .enumerate()
            {
                rows.push(Row {
                    task: "Fig. 5 after Fig. 1 (imitated, bootstrapped)",
                    learner: format!("`{name}` on the bootstrapped network"),
                    counts,
                    keeps_fig1: Some(plain_keeps[k]),
                });
            }
        }
    }

    if sim {
        let setup = KheperaSetup::default();
        let (senses, _) = train_senses(1, &setup.sim);
        let maze1 = parse_maze(FIG1_MAZE).expect("the shipped maze");
        let maze5 = parse_maze(FIG5_MAZE).expect("the shipped maze");
        let spec = LearnerSpec::named("continual-robust", 4, 4).unwrap();
        let (mut first, mut then, mut keeps) = (Vec::new(), Vec::new(), 0);
        for seed in seeds.clone() {
            let mut env1 = environment(&maze1, &setup, &senses);
            let mut env5 = environment(&maze5, &setup, &senses);
            let mut learner = spec.build(seed).unwrap();
            first.push(until_solved(learner.as_mut(), &mut env1, 2_000));
            then.push(until_solved(learner.as_mut(), &mut env5, 2_000));
            keeps += usize::from(solves(learner.as_ref(), &mut env1));
        }
        rows.push(Row {
            task: "simulator: Fig. 1 from scratch",
            learner: "`continual-robust`".into(),
            counts: first,
            keeps_fig1: None,
        });
        rows.push(Row {
            task: "simulator: Fig. 5 after Fig. 1 from scratch",
            learner: "`continual-robust`, going on".into(),
            counts: then,
            keeps_fig1: Some(keeps),
        });
    }

    println!(
        "Trials until the greedy path solves the task, seeds 1-{SEEDS}, at most {MAX_TRIALS} \
         per run ({} in the simulator); 0: solved before the first trial.\n",
        2_000
    );
    print(&rows);
}
