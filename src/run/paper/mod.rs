//! `tth paper`'s work: the paper's three phases (imitation, bootstrapping by Q-learning,
//! continual adaptation to a changed task).
//!
//! The abstract environment runs them on the decision-level path tasks (task files or maze
//! grids reduced to their optimal path's events, the paper's Fig. 1 and Fig. 5 by default;
//! `abstract_run.rs`), with a behaviour added in mid-life (`added.rs`) or a sensation added
//! at a conflict (`sensed.rs`, which runs in the simulator too); the simulator runs them with
//! the robot, new or resumed from its checkpoints (`khepera.rs`). What they read is `inputs.rs`'s; the request is
//! `request.rs`'s. [`run_paper`] picks the one the request asks for.

mod abstract_run;
mod added;
mod inputs;
mod khepera;
mod request;
mod sensed;

pub use abstract_run::AbstractOutcome;
pub use added::AddedOutcome;
pub use khepera::KheperaOutcome;
pub use request::{DEFAULT_SEED, EnvKind, PaperRequest};
pub use sensed::SensedOutcome;

use crate::error::RunError;
use crate::out_dir::HeldDir;
use crate::progress::Progress;
use tth_rl::report::PaperReport;

/// Which run was made, with everything it found (boxed: the runs' outcomes differ in size by
/// kilobytes).
#[derive(Debug)]
pub enum Finished {
    /// The abstract run on the paper's tasks or the user's.
    Abstract(Box<AbstractOutcome>),
    /// The abstract run on the grids with a behaviour added in mid-life.
    Added(Box<AddedOutcome>),
    /// The run on the grids or in the simulator with a sensation added at a conflict.
    Sensed(Box<SensedOutcome>),
    /// The run in the simulator.
    Khepera(Box<KheperaOutcome>),
}

impl Finished {
    /// The paper's report of the run (with the variant's preset, rule and fewest units).
    pub fn report(&self) -> &PaperReport {
        match self {
            Finished::Abstract(o) => &o.report,
            Finished::Added(o) => &o.run.report,
            Finished::Sensed(o) => &o.run.report,
            Finished::Khepera(o) => &o.report,
        }
    }

    /// The output directory the run holds, if it was given one.
    pub fn held(&self) -> Option<&HeldDir> {
        match self {
            Finished::Abstract(o) => o.lock.as_ref(),
            Finished::Added(o) => o.lock.as_ref(),
            Finished::Sensed(o) => o.lock.as_ref(),
            Finished::Khepera(o) => o.lock.as_ref(),
        }
    }
}

/// A finished paper run and the notes for the person who asked, in the order they arose (a
/// killed run's lock taken over, the unit cap reached). The run's directory stays held until
/// the outcome is dropped, so that its caller writes the reports into it first.
#[derive(Debug)]
pub struct PaperOutcome {
    pub run: Finished,
    pub notes: Vec<String>,
}

/// Runs the paper as the request asks: in the simulator (`progress` hears of every phase) or
/// on the decision-level tasks, with a behaviour or a sensation added (`progress` hears of
/// the start and the end: the run takes well under a second; the simulated run with a
/// sensation added, about a second, hears nothing).
pub fn run_paper(
    request: &PaperRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<PaperOutcome, RunError> {
    request.check()?;
    let run = match request.env {
        EnvKind::Khepera => match request.add_sense {
            Some(sense) => Finished::Sensed(Box::new(sensed::run_sensed(request, sense)?)),
            None => Finished::Khepera(Box::new(khepera::run_khepera(request, progress)?)),
        },
        EnvKind::Abstract => {
            progress(Progress::new(0, 1, "the three phases"));
            let run = abstract_paper(request)?;
            progress(Progress::new(1, 1, "the three phases"));
            run
        }
    };
    let mut notes: Vec<String> = run
        .held()
        .and_then(|h| h.note.clone())
        .into_iter()
        .collect();
    notes.extend(unit_cap_note(run.report(), request.limits.max_units));
    Ok(PaperOutcome { run, notes })
}

fn abstract_paper(request: &PaperRequest) -> Result<Finished, RunError> {
    Ok(match (request.add_action, request.add_sense) {
        (Some(action), _) => {
            let run = added::run_added_action(request, action)?;
            Finished::Added(Box::new(run))
        }
        (None, Some(sense)) => Finished::Sensed(Box::new(sensed::run_sensed(request, sense)?)),
        (None, None) => Finished::Abstract(Box::new(abstract_run::run_abstract(request)?)),
    })
}

/// Says when the unit cap refused growth (the report's `adaptation.refused_growth` counts the
/// refusals over the network's whole life).
fn unit_cap_note(report: &PaperReport, max_units: usize) -> Option<String> {
    let refused = report.adaptation.refused_growth;
    (refused > 0).then(|| {
        format!(
            "the unit cap of {max_units} units was reached and refused {refused} creations; \
             the network may be too small (raise it with --max-units)"
        )
    })
}
