//! `tth sim`'s outcome for people (text), for programs (JSON) and as a picture (SVG).

use crate::cmd::{CliError, Format};
use std::fmt::Write;
use tth::run::sim::SimOutcome;
use tth_khepera::follower::Event;
use tth_khepera::svg::{Track, maze_svg};

/// The outcome in `format`.
pub fn render_sim(o: &SimOutcome, format: Format) -> Result<String, CliError> {
    match format {
        Format::Text => Ok(text(o)),
        Format::Json => json(o),
        Format::Svg => Ok(svg(o)),
    }
}

/// The following error's mean and maximum (mm).
fn follow_error(o: &SimOutcome) -> (f64, f64) {
    let fe = &o.run.follow_errors;
    let mean = fe.iter().sum::<f64>() / fe.len().max(1) as f64;
    (mean, fe.iter().cloned().fold(0.0, f64::max))
}

fn yes_no(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

fn text(o: &SimOutcome) -> String {
    let (run, report) = (&o.run, &o.senses.report);
    let noise = if o.noise { "On" } else { "Off" };
    let mut s = format!(
        "maze {} (seed {}, noise {noise}, senses trained with seed {})\n  t  sensation    action\n",
        o.maze.name, o.seed, o.senses.seed
    );
    for (t, e) in run.events.iter().enumerate() {
        let _ = writeln!(
            s,
            "{:>3}  {:<12} {}",
            t + 1,
            e.sensation.name(),
            e.action.name()
        );
    }
    let _ = writeln!(s, "reached goal: {}", yes_no(run.reached_goal));
    let matching = yes_no(run.events == run.truth);
    let _ = writeln!(s, "perceived events match the grid's: {matching}");
    let (mean, max) = follow_error(o);
    let _ = writeln!(
        s,
        "perception: light {:.1} %, distance error mean {:.1} mm, turn recall {:.1} % ({} false); following error mean {:.1} mm, max {:.1} mm",
        100.0 * report.light_accuracy,
        report.distance_mean_error_mm,
        100.0 * report.turn_recall,
        report.false_detections,
        mean,
        max
    );
    s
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

fn json(o: &SimOutcome) -> Result<String, CliError> {
    let (mean, max) = follow_error(o);
    let run = &o.run;
    let value = serde_json::json!({
        "maze": o.maze.name,
        "seed": o.seed,
        "senses_seed": o.senses.seed,
        "noise": o.noise,
        "events": event_json(&run.events),
        "reached_goal": run.reached_goal,
        "ground_truth_events": event_json(&run.truth),
        "events_match_ground_truth": run.events == run.truth,
        "control_steps": run.steps,
        "follow_error_mm": {"mean": mean, "max": max},
        "perception": o.senses.report,
    });
    serde_json::to_string_pretty(&value)
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))
}

fn svg(o: &SimOutcome) -> String {
    let tracks = [
        Track {
            label: "teacher",
            colour: "#1f5fbf",
            points: &o.run.teacher_trail,
        },
        Track {
            label: "learner",
            colour: "#d62728",
            points: &o.run.learner_trail,
        },
    ];
    maze_svg(&o.maze, &tracks)
}
