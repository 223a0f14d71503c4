//! `tth sim`: the teacher drives the optimal path of a maze; the learner follows with its own
//! trained senses and the command prints the significant events it perceived.

use super::CliError;
use crate::fsio::{Files, read_input, write_atomic};
use crate::khepera_run::load_senses;
use crate::limits::LimitArgs;
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use tth_khepera::SimConfig;
use tth_khepera::follower::Event;
use tth_khepera::imitation::{ImitationConfig, Sensing, run_imitation};
use tth_khepera::svg::{Track, maze_svg};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Switch {
    On,
    Off,
}

#[derive(Debug, Args)]
pub struct SimArgs {
    /// The maze file (format in the documentation: header, `---`, grid of # . S G L).
    #[arg(long)]
    pub maze: PathBuf,
    /// Seeds every random choice of the simulator.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The learner's trained senses (written by `tth perception`; default: the built-in ones,
    /// trained with seed 1).
    #[arg(long, value_name = "FILE")]
    pub perception: Option<PathBuf>,
    /// Writes the events and measurements as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Writes a picture of the maze and both robots' trajectories.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Motor and sensor noise.
    #[arg(long, value_enum, default_value_t = Switch::On)]
    pub noise: Switch,
    #[command(flatten)]
    pub limits: LimitArgs,
}

fn event_json(events: &[Event]) -> serde_json::Value {
    serde_json::Value::Array(
        events
            .iter()
            .map(
                |e| serde_json::json!({"sensation": e.sensation.name(), "action": e.action.name()}),
            )
            .collect(),
    )
}

pub fn run(args: SimArgs) -> Result<(), CliError> {
    Files::default()
        .read("--maze", Some(&args.maze))
        .read("--perception", args.perception.as_deref())
        .write("--json", args.json.as_deref())
        .write("--svg", args.svg.as_deref())
        .check()?;
    let limits = args.limits.limits();
    let shown = args.maze.display().to_string();
    let bytes = read_input(&args.maze, limits.max_file_bytes)?;
    let (maze, _) = tth_maze::input::load(&shown, &bytes, &limits)
        .map_err(|e| CliError::BadInput(e.to_string()))?;
    let sim = SimConfig::with_noise(args.noise == Switch::On);
    let saved = load_senses(args.perception.as_deref(), &limits)?;
    let (senses, report) = (saved.senses, saved.report);
    let cfg = ImitationConfig::default();
    let run = run_imitation(
        &maze,
        &sim,
        &cfg,
        Sensing::Trained(&senses),
        args.seed,
        false,
    )
    .ok_or_else(|| CliError::Failure(format!("{shown}: the imitation run could not start")))?;

    outln!(
        "maze {} (seed {}, noise {:?}, senses trained with seed {})",
        maze.name,
        args.seed,
        args.noise,
        saved.seed
    );
    outln!("  t  sensation    action");
    for (t, e) in run.events.iter().enumerate() {
        outln!(
            "{:>3}  {:<12} {}",
            t + 1,
            e.sensation.name(),
            e.action.name()
        );
    }
    outln!(
        "reached goal: {}",
        if run.reached_goal { "yes" } else { "no" }
    );
    outln!(
        "perceived events match the grid's: {}",
        if run.events == run.truth { "yes" } else { "no" }
    );
    let fe = &run.follow_errors;
    let follow_mean = fe.iter().sum::<f64>() / fe.len().max(1) as f64;
    let follow_max = fe.iter().cloned().fold(0.0, f64::max);
    outln!(
        "perception: light {:.1} %, distance error mean {:.1} mm, turn recall {:.1} % ({} false); following error mean {:.1} mm, max {:.1} mm",
        100.0 * report.light_accuracy,
        report.distance_mean_error_mm,
        100.0 * report.turn_recall,
        report.false_detections,
        follow_mean,
        follow_max
    );
    if let Some(path) = &args.json {
        let value = serde_json::json!({
            "maze": maze.name,
            "seed": args.seed,
            "senses_seed": saved.seed,
            "noise": args.noise == Switch::On,
            "events": event_json(&run.events),
            "reached_goal": run.reached_goal,
            "ground_truth_events": event_json(&run.truth),
            "events_match_ground_truth": run.events == run.truth,
            "control_steps": run.steps,
            "follow_error_mm": {"mean": follow_mean, "max": follow_max},
            "perception": report,
        });
        let text = serde_json::to_string_pretty(&value)
            .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
        write_atomic(path, text.as_bytes())?;
    }
    if let Some(path) = &args.svg {
        let svg = maze_svg(
            &maze,
            &[
                Track {
                    label: "teacher",
                    colour: "#1f5fbf",
                    points: &run.teacher_trail,
                },
                Track {
                    label: "learner",
                    colour: "#d62728",
                    points: &run.learner_trail,
                },
            ],
        );
        write_atomic(path, svg.as_bytes())?;
    }
    Ok(())
}
