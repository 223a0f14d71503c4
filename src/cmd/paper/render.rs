//! `tth paper`'s outcome for people (the paper's tables, and before them what perception and
//! following did and any variant of the paper's set-up), for programs (the JSON report) and as
//! pictures (the simulated run's mazes, networks and learning curves).

use crate::cmd::CliError;
use crate::render::paper_pictures::paper_pictures;
use serde::Serialize;
use tth::run::paper::{AbstractOutcome, AddedOutcome, Finished, KheperaOutcome, SensedOutcome};
use tth_maze::TrialRule;
use tth_rl::preset::Preset;
use tth_rl::report::{NamedEvent, PaperReport};

/// The run's text: the variant's headers and the paper's tables (with what perception and
/// following did, before them, for the simulated run).
pub fn paper_text(run: &Finished) -> String {
    match run {
        Finished::Abstract(o) => abstract_text(o),
        Finished::Added(o) => added_text(o),
        Finished::Sensed(o) => sensed_text(o),
        Finished::Khepera(o) => khepera_text(o),
    }
}

/// The run's JSON report.
pub fn paper_json(run: &Finished) -> Result<String, CliError> {
    match run {
        Finished::Abstract(o) => abstract_json(o),
        Finished::Added(o) => added_json(o),
        Finished::Sensed(o) => sensed_json(o),
        Finished::Khepera(o) => khepera_json(o),
    }
}

/// A line before the tables naming the preset that printed them. Every preset gets one: the
/// default is not the paper's parameters, so tables without the line could be taken for the
/// paper's own, and the paper's own could be taken for the default's.
fn preset_header(preset: Preset) -> String {
    let what = match preset {
        Preset::Standard => "the standard preset (the default; --preset paper for the paper's own)",
        Preset::Paper => "the paper's (--preset paper)",
        Preset::Robust => "the robust preset (not the paper's)",
    };
    format!("Parameters: {what}\n\n")
}

/// A line before the tables naming a rule other than the paper's.
fn rule_header(rule: TrialRule) -> String {
    if rule.is_papers() {
        String::new()
    } else {
        format!(
            "Trial rule: {} (not the paper's: a behaviour that makes no progress ends the trial)\n\n",
            rule.name()
        )
    }
}

/// The abstract run's text: the variant's headers and the paper's tables.
fn abstract_text(o: &AbstractOutcome) -> String {
    rule_header(o.rule) + &preset_header(o.preset) + &PaperReport::text(&o.outcome, &o.report)
}

/// The text of a run with a behaviour added: the variant's headers, the paper's tables and
/// the mid-life section.
fn added_text(o: &AddedOutcome) -> String {
    rule_header(o.rule) + &preset_header(o.preset) + &o.run.text()
}

/// The JSON report of a run with a behaviour added (the paper's, with `added_action`).
fn added_json(o: &AddedOutcome) -> Result<String, CliError> {
    o.run
        .json()
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))
}

/// The text of a run with a sensation added: the variant's headers, the paper's tables and
/// the sense's section.
fn sensed_text(o: &SensedOutcome) -> String {
    rule_header(o.rule) + &preset_header(o.preset) + &o.run.text()
}

/// The JSON report of a run with a sensation added (the paper's, with the sense's part).
fn sensed_json(o: &SensedOutcome) -> Result<String, CliError> {
    o.run
        .json()
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))
}

/// The abstract run's JSON report.
fn abstract_json(o: &AbstractOutcome) -> Result<String, CliError> {
    encode(&o.report)
}

/// The simulated report: the abstract report's fields, and what perception and following did.
#[derive(Debug, Serialize)]
struct KheperaReport<'a> {
    #[serde(flatten)]
    paper: &'a PaperReport,
    maze: &'a str,
    changed: &'a str,
    perception: &'a tth_khepera::senses::SensesReport,
    follow_error_mm: FollowError,
    /// The events the learner perceived equal the teacher's true actions.
    events_match_teacher: bool,
    teacher_events: Vec<NamedEvent>,
}

#[derive(Debug, Serialize)]
struct FollowError {
    mean: f64,
    max: f64,
}

/// The simulated run's JSON report.
fn khepera_json(o: &KheperaOutcome) -> Result<String, CliError> {
    let (state, a) = (&o.state, &o.state.apprenticeship);
    let teacher_events = a
        .truth
        .iter()
        .map(|e| NamedEvent {
            sensation: e.sensation.name().to_string(),
            action: e.action.name().to_string(),
        })
        .collect();
    encode(&KheperaReport {
        paper: &o.report,
        maze: &state.maze.name,
        changed: &state.changed.name,
        perception: &a.senses_report,
        follow_error_mm: FollowError {
            mean: a.follow_error_mm.0,
            max: a.follow_error_mm.1,
        },
        events_match_teacher: a.events_match_truth(),
        teacher_events,
    })
}

/// The simulated run's text: following and perception, the variant's headers, the tables.
fn khepera_text(o: &KheperaOutcome) -> String {
    let (state, a) = (&o.state, &o.state.apprenticeship);
    let mut text = format!(
        "The learner followed the teacher through {} and recorded {} events ({} the teacher's \
         true actions)\nperception on held-out readings: light {:.1} %, turn recall {:.1} % \
         ({} false); following error mean {:.1} mm\n\n",
        state.maze.name,
        a.events.len(),
        if a.events_match_truth() {
            "equal to"
        } else {
            "NOT equal to"
        },
        100.0 * a.senses_report.light_accuracy,
        100.0 * a.senses_report.turn_recall,
        a.senses_report.false_detections,
        a.follow_error_mm.0
    );
    text.push_str(&o.rule.map_or(String::new(), rule_header));
    text.push_str(&o.preset.map_or(String::new(), preset_header));
    text.push_str(&PaperReport::text(&o.outcome, &o.report));
    text
}

/// The simulated run's pictures as (file name, SVG text).
pub fn khepera_pictures(o: &KheperaOutcome) -> Result<Vec<(String, String)>, CliError> {
    let cli = tth::khepera_run::cli_error;
    let original = o.state.maze.parse().map_err(cli)?;
    let changed = o.state.changed.parse().map_err(cli)?;
    Ok(paper_pictures(&o.state, &original, &changed))
}

fn encode(value: &impl Serialize) -> Result<String, CliError> {
    serde_json::to_string_pretty(value)
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))
}
