//! Changes to a learner in mid-life, between tasks: a new action, a new sensation, and the
//! earlier tasks' paths kept as the robot perceives them after it. Apart from
//! [`super::state`], which runs the learner through its tasks, because these change what
//! the learner is, not how it learns.

use super::state::{Body, LearnerState, text};
use tth_rl::StoredTrial;

impl LearnerState {
    /// Gives the learner a new action in mid-life and returns its output index: a new output
    /// unit of every network it decides with ([`tth_rl::midlife::add_output_unit`], both
    /// memories of the continual learner), whose utility starts below every learned one.
    /// A table has no network to keep unchanged, so tabular learners are refused.
    pub fn add_action(&mut self) -> Result<usize, String> {
        let start = tth_rl::midlife::ADDED_START_UTILITY;
        let add = tth_rl::midlife::add_output_unit;
        match &mut self.body {
            Body::Continual(c) => c.add_action(start),
            Body::Net(net) => add(net, start),
            Body::Q(q) => add(q.network_mut(), start),
            Body::Table(_) | Body::Window(_) => {
                return Err(format!(
                    "the {} learner cannot gain an action in mid-life (a table, not a network)",
                    self.spec.name
                ));
            }
        }
        .map_err(text)
    }

    /// Gives the learner `columns` new inputs in mid-life (a sensation) and returns the first:
    /// new input columns of every network it decides with, their weights zero
    /// ([`tth_rl::sensation`], both memories of the continual learner). Only the continual
    /// learner and a network no trial learner holds yet: the others keep trials of the old
    /// observations (Q-learning's replay) or a table keyed by them.
    pub fn add_inputs(&mut self, columns: usize) -> Result<usize, String> {
        match &mut self.body {
            Body::Continual(c) => {
                let first = c.add_inputs(columns).map_err(text)?;
                if let Some(tasks) = &mut self.tasks {
                    tasks.widen(first + columns);
                }
                Ok(first)
            }
            Body::Net(net) => {
                let first = tth_rl::sensation::add_input_columns(net, columns);
                if let Some(lesson) = &mut self.lesson {
                    for e in &mut lesson.steps {
                        e.observation.resize(first + columns, 0.0);
                    }
                }
                Ok(first)
            }
            _ => Err(format!(
                "the {} learner cannot gain a sensation in mid-life (only the continual \
                 learner's memories and a network before its trials can)",
                self.spec.name
            )),
        }
    }

    /// Keeps `paths` (the earlier tasks' solved greedy paths as perceived after a new
    /// sensation, oldest first) as the successes the learner replays; returns how many it
    /// keeps (the continual learner's `successes_kept` newest; a network before its trials
    /// keeps the newest as its lesson, which its continual learner will take).
    pub fn keep_paths(&mut self, paths: Vec<StoredTrial>) -> usize {
        if paths.is_empty() {
            return 0;
        }
        match &mut self.body {
            Body::Continual(c) => {
                let n = paths.len().min(c.config.successes_kept);
                c.keep_paths(paths);
                n
            }
            Body::Net(_) => {
                self.lesson = paths.into_iter().last();
                1
            }
            _ => 0,
        }
    }
}
