//! The Rust side of the Gymnasium environments (`tth.gym`): the decision-level path task and
//! the simulated Khepera maze, each behind the `Environment` trait, so that changes to either
//! flow through. The Python classes in `python/tth/gym.py` add the spaces, seeding and
//! registration; the learners of `learners.rs` drive these cores directly.

use crate::convert::{array1, array2};
use crate::errors;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use tth_adapters::TrialRule;
use tth_adapters::input::{self, InputError, Limits};
use tth_adapters::khepera::SimConfig;
use tth_adapters::khepera::env::{EnvConfig, KheperaEnv};
use tth_adapters::khepera::run::grid_timing;
use tth_adapters::khepera::senses::SavedSenses;
use tth_adapters::maze::GridEnv;
use tth_adapters::path::{PathEnv, PathTask};
use tth_adapters::vocab::Sensation;
use tth_rl::{Environment, Episode};

/// An environment of the package, with its observation buffer.
#[pyclass(name = "Env", module = "tth._tth")]
pub struct PyEnv {
    env: Box<dyn Environment + Send + Sync>,
    /// How its trials end, and its budgets (decisions, control steps).
    rule: TrialRule,
    budgets: (usize, usize),
    /// The path task's teacher, for imitation (none in the simulator).
    task: Option<PathTask>,
    name: String,
    observation: Vec<f64>,
}

impl std::fmt::Debug for PyEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Env({})", self.name)
    }
}

impl PyEnv {
    fn new(
        env: Box<dyn Environment + Send + Sync>,
        (rule, budgets): (TrialRule, (usize, usize)),
        task: Option<PathTask>,
        name: String,
    ) -> Self {
        let observation = vec![0.0; env.observation_space().size()];
        PyEnv {
            env,
            rule,
            budgets,
            task,
            name,
            observation,
        }
    }

    /// The environment, for a learner.
    pub fn env(&mut self) -> &mut dyn Environment {
        &mut *self.env
    }
}

/// A numpy matrix handed to Python.
type Matrix<'py> = Bound<'py, PyArray2<f64>>;

fn bad_input(e: InputError) -> PyErr {
    errors::InputError::new_err(e.to_string())
}

/// The rule named `name` (`paper`, `no-progress`), or the library's default.
fn trial_rule(name: Option<&str>) -> PyResult<TrialRule> {
    match name {
        None => Ok(TrialRule::DEFAULT),
        Some(n) => TrialRule::from_name(n).ok_or_else(|| {
            errors::ConfigError::new_err(format!(
                "trial_rule must be `paper` or `no-progress`, not `{n}`"
            ))
        }),
    }
}

#[pymethods]
impl PyEnv {
    /// The decision-level path task of a file's bytes (task JSON or a maze grid; ``name``
    /// names it in messages), or the paper's Fig. 1 task.
    #[staticmethod]
    #[pyo3(signature = (name=None, data=None, trial_rule=None))]
    fn path_task(
        name: Option<&str>,
        data: Option<&[u8]>,
        trial_rule: Option<&str>,
    ) -> PyResult<Self> {
        let rule = self::trial_rule(trial_rule)?;
        let (task, maze) = match data {
            None => {
                let maze = input::maze::parse("fig1.maze", FIG1_MAZE).map_err(bad_input)?;
                (PathTask::fig1(), Some(maze))
            }
            Some(bytes) => {
                input::task::load_with_maze(name.unwrap_or("task"), bytes, &Limits::default())
                    .map_err(bad_input)?
            }
        };
        let label = task.name.clone();
        // Under `no-progress`, the decision-level task as before (any wrong action ends the
        // episode); under the paper's rule the maze's grid, where wrong turns are lived
        // through.
        let env: Box<dyn Environment + Send + Sync> = match (rule, maze) {
            (TrialRule::NoProgress, _) => Box::new(PathEnv::new(task.clone())),
            (rule, Some(maze)) => {
                let timing = grid_timing(&SimConfig::with_noise(false), maze.cell_mm);
                Box::new(GridEnv::new(maze, rule, timing))
            }
            (_, None) => {
                return Err(errors::ConfigError::new_err(
                    "a task file has only the right path's decisions: the paper's trial rule \
                     needs a maze file (or trial_rule=\"no-progress\")",
                ));
            }
        };
        let budgets = match rule {
            TrialRule::NoProgress => (task.events.len(), usize::MAX),
            rule => (rule.max_decisions(), rule.max_steps()),
        };
        Ok(PyEnv::new(env, (rule, budgets), Some(task), label))
    }

    /// The simulated robot in a maze given as a file's bytes (the paper's Fig. 1 maze by
    /// default), perceiving with the light classifier of saved senses (``tth perception
    /// --out FILE``; ``senses_name`` names them in messages), by default the ones built into
    /// the `tth` binary (trained with seed 1 on generated mazes).
    #[staticmethod]
    #[pyo3(signature = (name=None, data=None, noise=true, senses_name=None, senses=None, max_decisions=None, trial_rule=None))]
    fn khepera(
        name: Option<&str>,
        data: Option<&[u8]>,
        noise: bool,
        senses_name: Option<&str>,
        senses: Option<&[u8]>,
        max_decisions: Option<usize>,
        trial_rule: Option<&str>,
    ) -> PyResult<Self> {
        let rule = self::trial_rule(trial_rule)?;
        let max_decisions = max_decisions.unwrap_or(rule.max_decisions());
        let (file, bytes) = match data {
            Some(bytes) => (name.unwrap_or("maze"), bytes),
            None => ("fig1.maze", FIG1_MAZE.as_bytes()),
        };
        let (maze, _) = input::maze::load(file, bytes, &Limits::default()).map_err(bad_input)?;
        if max_decisions == 0 {
            return Err(errors::ConfigError::new_err(
                "max_decisions must be at least 1",
            ));
        }
        let sim = SimConfig::with_noise(noise);
        let saved = match senses {
            Some(bytes) => {
                input::senses::load(senses_name.unwrap_or("senses"), bytes, &Limits::default())
                    .map_err(bad_input)?
            }
            None => SavedSenses::from_json(SHIPPED_SENSES).map_err(|e| {
                errors::TthError::new_err(format!("the built-in senses are damaged: {e}"))
            })?,
        };
        let config = EnvConfig {
            max_decisions,
            ..EnvConfig::for_rule(rule)
        };
        let label = maze.name.clone();
        let env = KheperaEnv::new(maze, sim, saved.senses.light, config);
        let budgets = (config.max_decisions, config.max_steps);
        Ok(PyEnv::new(Box::new(env), (rule, budgets), None, label))
    }

    /// Starts an episode; returns the first observation.
    #[pyo3(signature = (seed=0, start=0))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: u64,
        start: usize,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let episode = Episode::seeded(seed).from_start(start);
        self.env
            .reset(episode, &mut self.observation)
            .map_err(errors::env)?;
        Ok(array1(py, &self.observation))
    }

    /// One action; returns ``(observation, reward, terminated, truncated)``.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: usize,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, f64, bool, bool)> {
        let o = self
            .env
            .step(action, &mut self.observation)
            .map_err(errors::env)?;
        Ok((
            array1(py, &self.observation),
            o.reward,
            o.terminated,
            o.truncated,
        ))
    }

    /// How the last episode ended (``stop_rewarded``, ``stop_outside_goal``, ``collision``,
    /// ``decision_budget``, ``time_budget``, ``no_progress``; the path task under
    /// ``no-progress``: ``stop_rewarded``, ``off_path``), or ``None`` while it runs.
    #[getter]
    fn ending(&self) -> Option<&'static str> {
        self.env.ending()
    }

    /// The trial rule (``paper`` or ``no-progress``).
    #[getter]
    fn trial_rule(&self) -> &'static str {
        self.rule.name()
    }

    /// Decisions after which an episode is truncated (Gymnasium's ``max_episode_steps``).
    #[getter]
    fn max_decisions(&self) -> usize {
        self.budgets.0
    }

    /// The simulator's time budget in control steps of 100 ms (the grid's, modelled);
    /// ``None`` where there is none.
    #[getter]
    fn max_time_steps(&self) -> Option<usize> {
        (self.budgets.1 != usize::MAX).then_some(self.budgets.1)
    }

    /// Components of an observation.
    #[getter]
    fn observation_size(&self) -> usize {
        self.observation.len()
    }

    /// Number of actions.
    #[getter]
    fn actions(&self) -> usize {
        self.env.action_space().size()
    }

    /// The actions' names, in index order.
    #[getter]
    fn action_names(&self) -> Vec<String> {
        self.env.action_names()
    }

    /// The observation components' names (the sensations), in index order.
    #[getter]
    fn observation_names(&self) -> Vec<&'static str> {
        Sensation::ALL.iter().map(|s| s.name()).collect()
    }

    /// Number of start states.
    #[getter]
    fn start_states(&self) -> usize {
        self.env.start_states()
    }

    /// The task's or maze's name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The teacher's demonstration of a path task: one-hot sensations (steps by 4) and the
    /// right actions one-hot (steps by 4), ready for ``SupervisedTrainer.train``.
    fn demonstration<'py>(&self, py: Python<'py>) -> PyResult<(Matrix<'py>, Matrix<'py>)> {
        let Some(task) = &self.task else {
            return Err(errors::EnvError::new_err(
                "only the path task has a demonstration here",
            ));
        };
        let demo = task.demonstration();
        let actions = self.actions();
        let inputs: Vec<Vec<f64>> = demo.steps.iter().map(|s| s.observation.clone()).collect();
        let targets: Vec<Vec<f64>> = demo
            .steps
            .iter()
            .map(|s| {
                (0..actions)
                    .map(|a| f64::from(u8::from(a == s.action)))
                    .collect()
            })
            .collect();
        Ok((
            array2(py, &inputs, self.observation.len())?,
            array2(py, &targets, actions)?,
        ))
    }

    fn __repr__(&self) -> String {
        format!("{self:?}")
    }
}

/// The paper's Fig. 1 maze, the simulator's default.
const FIG1_MAZE: &str = include_str!("../../mazes/fig1.maze");
/// The senses the `tth` binary perceives with by default (`tth perception --seed 1`).
const SHIPPED_SENSES: &str = include_str!("../../data/perception/ksim-seed1.json");
