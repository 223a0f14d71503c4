//! One generated pair on the grid, trial by trial: the paper's three phases on a family's
//! original and one of its changed versions (as `tth paper --env abstract`), then every
//! adaptation trial's ending, decisions and actions, and the replays of the long-term memory.
//! What a failure of the `any_maze` table looks like from inside.
//!
//!     cargo run --release --example grid_trials -- --kind corners --events 8 --seed 3 --change wall
//!
//! The run's seed is the family's, as in `any_maze`, unless `--run-seed` names another (a
//! sweep's plan gives its own, `seeds = [1]`). `--plan PLAN --learner NAME` takes a plan's
//! learner's phases (its `max_trials` as the adaptation budget) instead of a preset, so that a
//! failure of a sweep is seen from inside:
//!
//!     cargo run --release --example grid_trials -- --kind corners --events 4 --seed 4 \
//!         --change wall --run-seed 1 --plan plans/one_default_heldout.toml \
//!         --learner robust-every-step-tolerance-0.001+retry-on-change

use clap::Parser;
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::TrialRule;
use tth_maze::family::{Change, Kind, generate_family};
use tth_path::paper::run_paper_on_grid;
use tth_rl::{PhasesConfig, Preset};
use tth_sweep::plan::load_plan;

#[derive(Debug, Parser)]
struct Args {
    /// The kind of maze (as `tth maze generate --kind`).
    #[arg(long, value_parser = |s: &str| Kind::from_name(s).ok_or(format!("no kind `{s}`")))]
    kind: Kind,
    /// Significant events on the original's optimal path.
    #[arg(long)]
    events: usize,
    /// The family's seed (and the run's).
    #[arg(long)]
    seed: u64,
    /// What moved: goal, wall or start.
    #[arg(long, value_parser = |s: &str| Change::from_name(s).ok_or(format!("no change `{s}`")))]
    change: Change,
    /// The learners' parameters: `paper` or `robust`.
    #[arg(long, default_value = "paper", value_parser = |s: &str| Preset::from_name(s).ok_or(format!("no preset `{s}`")))]
    preset: Preset,
    /// How a trial ends: `paper` or `no-progress`.
    #[arg(long, default_value = TrialRule::DEFAULT.name(), value_parser = |s: &str| TrialRule::from_name(s).ok_or(format!("no trial rule `{s}`")))]
    trial_rule: TrialRule,
    /// The run's seed (default: the family's).
    #[arg(long)]
    run_seed: Option<u64>,
    /// A plan whose learner `--learner` gives the phases instead of `--preset`.
    #[arg(long, requires = "learner")]
    plan: Option<std::path::PathBuf>,
    /// The learner of `--plan`.
    #[arg(long, requires = "plan")]
    learner: Option<String>,
}

/// The phases of `--plan`'s `--learner`, or of `--preset`.
fn phases(args: &Args) -> Result<PhasesConfig, String> {
    let (Some(plan), Some(name)) = (&args.plan, &args.learner) else {
        return Ok(args.preset.config());
    };
    let plan = load_plan(plan, &Default::default()).map_err(|e| e.to_string())?;
    let spec = plan
        .learners
        .iter()
        .find(|l| &l.name == name)
        .ok_or(format!("the plan has no learner `{name}`"))?;
    Ok(PhasesConfig {
        adaptation_max_trials: spec.max_trials,
        ..spec.phases.clone()
    })
}

fn main() {
    let args = Args::parse();
    let fail = |e: String| -> ! {
        eprintln!("grid_trials: {e}");
        std::process::exit(2)
    };
    let family =
        generate_family(args.kind, args.events, args.seed).unwrap_or_else(|e| fail(e.to_string()));
    let changed = family.get(Some(args.change));
    println!("{}\n{}", family.original.to_text(), changed.to_text());
    let timing = grid_timing(&KheperaSetup::default().sim, family.original.cell_mm);
    let config = phases(&args).unwrap_or_else(|e| fail(e));
    let run = run_paper_on_grid(
        &family.original,
        changed,
        args.trial_rule,
        timing,
        &config,
        args.run_seed.unwrap_or(args.seed),
    );
    let (outcome, _) = match run {
        Ok(Some(done)) => done,
        Ok(None) => fail("the original has no optimal path".into()),
        Err(e) => fail(e.to_string()),
    };
    println!(
        "bootstrapping converged at {:?}; adaptation solved at {:?}, the original still solved: {:?}",
        outcome.bootstrap.converged_at,
        outcome.adaptation.solved_at,
        outcome.adaptation.solves_earlier
    );
    println!("trial ending decisions actions");
    for t in &outcome.adaptation.log.trials {
        let actions: Vec<usize> = t.steps.iter().map(|s| s.action).collect();
        println!("{} {:?} {} {actions:?}", t.trial, t.ending, t.step_count);
    }
    for r in outcome.adaptation.learner.replays() {
        println!("{r:?}");
    }
}
