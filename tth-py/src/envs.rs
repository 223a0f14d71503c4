//! The Rust side of the Gymnasium environments (`tth.gym`): the decision-level path task, the
//! simulated Khepera maze, McCallum's cheese maze, Bakker's T-maze and the Tiger problem, each
//! behind the `Environment` trait, so that changes to any of them flow through. The Python
//! classes in `python/tth/gym.py` add the spaces, seeding and registration; the learners of
//! `learners.rs` drive these cores directly.
//!
//! Two things are the bindings' own: an action must be an integer (`1.7`, `"1"` and `True`
//! are refused with `ArgumentError`, never cast), and an episode that ends returns the last
//! observation the agent really had when the task itself has none to show (the path task, lost
//! after a wrong turn, reports all zeros to the learners; a Gymnasium user gets the decision
//! point where it went wrong).

use crate::convert::{array1, array2};
use crate::errors;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use tth_hidden::cheese::CheeseMaze;
use tth_hidden::task::Task;
use tth_hidden::tiger::{self, Tiger};
use tth_hidden::tmaze::{self, TMaze};
use tth_input::{InputError, Limits};
use tth_khepera::SimConfig;
use tth_khepera::env::{EnvConfig, KheperaEnv};
use tth_khepera::run::grid_timing;
use tth_khepera::senses::SavedSenses;
use tth_maze::GridEnv;
use tth_maze::TrialRule;
use tth_maze::vocab::Sensation;
use tth_path::{PathEnv, PathTask};
use tth_rl::{DeterministicPomdp, Environment, Episode};

/// An environment of the package, with its observation buffers.
#[pyclass(name = "Env", module = "tth._tth")]
pub struct PyEnv {
    env: Box<dyn Environment + Send + Sync>,
    /// The path task's teacher, for imitation (none elsewhere).
    task: Option<PathTask>,
    name: String,
    observation_names: Vec<String>,
    /// The decisions after which the core truncates an episode, if it does.
    max_episode_steps: Option<usize>,
    /// How its trials end (the path task and the robot; none for the hidden-state tasks).
    rule: Option<TrialRule>,
    /// The time budget in control steps of 100 ms (the robot's; the grid's, modelled).
    max_time_steps: Option<usize>,
    observation: Vec<f64>,
    /// The observation before the last step (kept for an ending that shows nothing).
    previous: Vec<f64>,
}

impl std::fmt::Debug for PyEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Env({})", self.name)
    }
}

/// The names of the path task's and the robot's observations.
fn sensation_names() -> Vec<String> {
    Sensation::ALL
        .iter()
        .map(|s| s.name().to_string())
        .collect()
}

impl PyEnv {
    fn new(
        env: Box<dyn Environment + Send + Sync>,
        name: String,
        observation_names: Vec<String>,
        max_episode_steps: Option<usize>,
    ) -> Self {
        let size = env.observation_space().size();
        PyEnv {
            env,
            task: None,
            name,
            observation_names,
            max_episode_steps,
            rule: None,
            max_time_steps: None,
            observation: vec![0.0; size],
            previous: vec![0.0; size],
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

/// An action argument as an index: an integer (a Python `int` or a numpy integer), never a
/// bool, a float or a string.
fn action_index(action: &Bound<'_, PyAny>, actions: usize) -> PyResult<usize> {
    let py = action.py();
    let type_name = action.get_type().name()?.to_string();
    // `bool` is an `int` in Python, and numpy's is named `bool` too: neither is an action.
    if type_name == "bool" || type_name == "bool_" {
        return Err(errors::wrong_type(
            py,
            format!("an action is an integer 0..{actions}, not a bool ({action})"),
        ));
    }
    let index: i64 = action.extract().map_err(|_| {
        errors::wrong_type(
            py,
            format!("an action is an integer 0..{actions}, not a {type_name} ({action})"),
        )
    })?;
    usize::try_from(index).map_err(|_| {
        errors::EnvError::new_err(format!(
            "action {index} is outside the action space (0..{actions})"
        ))
    })
}

/// A decision count argument: at least 1.
fn at_least_one(what: &str, n: usize) -> PyResult<usize> {
    if n == 0 {
        return Err(errors::ConfigError::new_err(format!(
            "{what} must be at least 1"
        )));
    }
    Ok(n)
}

/// The cheese maze's observation names: each wall configuration by the sides that are walls
/// (`walls-NW` for a corner), in the order of the observation's components; the cheese last.
fn cheese_names(maze: &CheeseMaze) -> Vec<String> {
    let mut names = vec![String::new(); maze.observations()];
    for cell in maze.starts() {
        let sides: String = maze
            .walls(cell)
            .iter()
            .zip(["N", "E", "S", "W"])
            .filter_map(|(&wall, side)| wall.then_some(side))
            .collect();
        names[maze.observe(cell)] = format!("walls-{sides}");
    }
    names[maze.observe(maze.goal())] = "cheese".to_string();
    names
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
    /// names it in messages), or the paper's Fig. 1 task. Under ``no-progress`` the task of
    /// the decision points (any wrong action ends the episode); under the paper's rule the
    /// maze's grid, where wrong turns are lived through (a task file is refused there: it has
    /// only the right path's decisions).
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
                let maze = tth_maze::input::parse("fig1.maze", FIG1_MAZE).map_err(bad_input)?;
                (PathTask::fig1(), Some(maze))
            }
            Some(bytes) => {
                tth_path::input::load_with_maze(name.unwrap_or("task"), bytes, &Limits::default())
                    .map_err(bad_input)?
            }
        };
        let label = task.name.clone();
        let mut env = match (rule, maze) {
            (TrialRule::NoProgress, _) => PyEnv::new(
                Box::new(PathEnv::new(task.clone())),
                label,
                sensation_names(),
                None,
            ),
            (rule, Some(maze)) => {
                let timing = grid_timing(&SimConfig::with_noise(false), maze.cell_mm);
                let mut env = PyEnv::new(
                    Box::new(GridEnv::new(maze, rule, timing)),
                    label,
                    sensation_names(),
                    Some(rule.max_decisions()),
                );
                env.max_time_steps = Some(rule.max_steps());
                env
            }
            (_, None) => {
                return Err(errors::ConfigError::new_err(
                    "a task file has only the right path's decisions: the paper's trial rule \
                     needs a maze file (or trial_rule=\"no-progress\")",
                ));
            }
        };
        env.rule = Some(rule);
        env.task = Some(task);
        Ok(env)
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
        let (maze, _) =
            tth_maze::input::load(file, bytes, &Limits::default()).map_err(bad_input)?;
        let max_decisions = at_least_one("max_decisions", max_decisions)?;
        let sim = SimConfig::with_noise(noise);
        let saved = match senses {
            Some(bytes) => tth_khepera::input::senses::load(
                senses_name.unwrap_or("senses"),
                bytes,
                &Limits::default(),
            )
            .map_err(bad_input)?,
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
        let mut env = PyEnv::new(Box::new(env), label, sensation_names(), Some(max_decisions));
        env.rule = Some(rule);
        env.max_time_steps = Some(config.max_steps);
        Ok(env)
    }

    /// McCallum's cheese maze: ten start cells, episodes truncated after ``max_steps``
    /// decisions (by default the hidden-state benchmark's, 100).
    #[staticmethod]
    #[pyo3(signature = (max_steps=None))]
    fn cheese(max_steps: Option<usize>) -> PyResult<Self> {
        let max_steps = at_least_one("max_steps", max_steps.unwrap_or(Task::Cheese.trial_steps()))?;
        let names = cheese_names(&CheeseMaze::new());
        Ok(PyEnv::new(
            Box::new(CheeseMaze::env(max_steps)),
            "cheese".to_string(),
            names,
            Some(max_steps),
        ))
    }

    /// Bakker's T-maze with a corridor of ``length`` (1 to 1,000): two start states (the
    /// signal up or down), episodes truncated after ``max_steps`` decisions (by default the
    /// hidden-state benchmark's, ``4 (length + 1)``).
    #[staticmethod]
    #[pyo3(signature = (length=10, max_steps=None))]
    fn tmaze(length: usize, max_steps: Option<usize>) -> PyResult<Self> {
        let Some(maze) = TMaze::new(length) else {
            return Err(errors::ConfigError::new_err(format!(
                "length must be 1 to {}, got {length}",
                tmaze::MAX_LENGTH
            )));
        };
        let protocol = Task::TMaze { length }.trial_steps();
        let max_steps = at_least_one("max_steps", max_steps.unwrap_or(protocol))?;
        let names = ["start-up", "start-down", "corridor", "junction"]
            .map(String::from)
            .to_vec();
        Ok(PyEnv::new(
            Box::new(maze.env(max_steps)),
            format!("tmaze-{length}"),
            names,
            Some(max_steps),
        ))
    }

    /// The Tiger problem: two start states (the tiger behind the left door or the right one),
    /// what is heard drawn from the episode's seed, episodes truncated after ``max_steps``
    /// decisions (by default the hidden-state benchmark's, 50).
    #[staticmethod]
    #[pyo3(signature = (max_steps=None))]
    fn tiger(max_steps: Option<usize>) -> PyResult<Self> {
        let protocol = Task::Tiger { depth: 0 }.trial_steps();
        let max_steps = at_least_one("max_steps", max_steps.unwrap_or(protocol))?;
        let names = tiger::OBSERVATIONS.map(String::from).to_vec();
        Ok(PyEnv::new(
            Box::new(Tiger::new(max_steps)),
            "tiger".to_string(),
            names,
            Some(max_steps),
        ))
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

    /// One action (an integer); returns ``(observation, reward, terminated, truncated)``.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, f64, bool, bool)> {
        let action = action_index(action, self.actions())?;
        self.previous.copy_from_slice(&self.observation);
        let o = self
            .env
            .step(action, &mut self.observation)
            .map_err(errors::env)?;
        if o.terminated && self.observation.iter().all(|&x| x == 0.0) {
            self.observation.copy_from_slice(&self.previous);
        }
        Ok((
            array1(py, &self.observation),
            o.reward,
            o.terminated,
            o.truncated,
        ))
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

    /// The observation components' names, in index order.
    #[getter]
    fn observation_names(&self) -> Vec<String> {
        self.observation_names.clone()
    }

    /// How the last episode ended (``stop_rewarded``, ``stop_outside_goal``, ``collision``,
    /// ``decision_budget``, ``time_budget``, ``no_progress``; the path task under
    /// ``no-progress``: ``stop_rewarded``, ``off_path``), or ``None`` while it runs or where
    /// the task does not say.
    #[getter]
    fn ending(&self) -> Option<&'static str> {
        self.env.ending()
    }

    /// The trial rule (``paper`` or ``no-progress``), or ``None`` for the hidden-state tasks.
    #[getter]
    fn trial_rule(&self) -> Option<&'static str> {
        self.rule.map(TrialRule::name)
    }

    /// The time budget in control steps of 100 ms (the robot's; the grid's, modelled), or
    /// ``None`` where there is none.
    #[getter]
    fn max_time_steps(&self) -> Option<usize> {
        self.max_time_steps
    }

    /// Number of start states.
    #[getter]
    fn start_states(&self) -> usize {
        self.env.start_states()
    }

    /// The decisions after which the core truncates an episode (``None``: it never does).
    #[getter]
    fn max_episode_steps(&self) -> Option<usize> {
        self.max_episode_steps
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
