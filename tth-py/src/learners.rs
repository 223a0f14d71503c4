//! `tth.QLearner` and `tth.ContinualLearner`: the Rust learners driven one trial at a time in
//! the package's environments (a `tth.gym` environment, wrapped or not, or its core). Each owns
//! the seeded stream the Rust runs use for it, so a Python run with seed `s` makes the same
//! choices as `tth paper --env abstract --seed s` and the examples do.

use crate::convert::{from_fields, to_json, to_python};
use crate::engine::PyTth;
use crate::envs::PyEnv;
use crate::errors;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tth_rl::phases::streams;
use tth_rl::rng::stream;
use tth_rl::{
    ContinualConfig, ContinualLearner, Episode, ExplorationConfig, Learner, QConfig, QLearner,
    Trial,
};

/// The core of `env`: the object itself, or the `_core` of a Gymnasium environment (through
/// its wrappers).
fn core<'py>(env: &Bound<'py, PyAny>) -> PyResult<PyRefMut<'py, PyEnv>> {
    if let Ok(core) = env.cast::<PyEnv>() {
        return Ok(core.borrow_mut());
    }
    let inner = env
        .getattr("unwrapped")
        .and_then(|u| u.getattr("_core"))
        .map_err(|_| errors::EnvError::new_err("not an environment of this package (tth.gym)"))?;
    Ok(inner.cast_into::<PyEnv>()?.borrow_mut())
}

/// One trial of `learner` in `env`; its record as a dict.
fn run_trial<'py>(
    learner: &mut dyn Learner,
    env: &Bound<'py, PyAny>,
    trial: Trial,
) -> PyResult<Bound<'py, PyAny>> {
    let mut core = core(env)?;
    let record = learner
        .trial(core.env(), trial)
        .map_err(|e| errors::rl(e.into()))?;
    to_python(env.py(), &record)
}

/// The greedy path of `learner` in `env` (nothing learned); as a dict, with the path's
/// fields and `solved`, the judgement (the reward earned with no tie broken on the way), so
/// that a script reads the same verdict the Rust phases judge by.
fn run_greedy<'py>(
    learner: &dyn Learner,
    env: &Bound<'py, PyAny>,
    episode: Episode,
    max_steps: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let mut core = core(env)?;
    let rollout = learner
        .greedy(core.env(), episode, max_steps)
        .map_err(errors::rl)?;
    let path = to_python(env.py(), &rollout)?;
    path.set_item("solved", rollout.solved())?;
    Ok(path)
}

fn trial_spec(number: usize, seed: u64, start: usize, keep_steps: bool) -> Trial {
    let trial = Trial::new(number).seeded(seed).from_start(start);
    if keep_steps {
        trial.keeping_steps()
    } else {
        trial
    }
}

/// Lin's connectionist Q-learning on a TTH.
///
/// ``QLearner(net, seed=1, exploration=None, **config)``: ``net`` is copied; ``exploration``
/// a dict such as ``{"utility_proportional": {"min_probability": 0.02}}`` (the default),
/// ``{"epsilon_greedy": {"epsilon": 0.1}}``, ``{"boltzmann": {"temperature": 0.1}}`` or
/// ``"greedy"``; ``config`` the ``QConfig`` fields ``gamma`` (0.91) and ``max_steps`` (100).
#[pyclass(name = "QLearner", module = "tth")]
#[derive(Debug)]
pub struct PyQLearner {
    learner: QLearner,
}

#[pymethods]
impl PyQLearner {
    #[new]
    #[pyo3(signature = (net, seed=1, exploration=None, **config))]
    fn new(
        net: PyRef<'_, PyTth>,
        seed: u64,
        exploration: Option<&Bound<'_, PyAny>>,
        config: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let exploration: ExplorationConfig = match exploration {
            None => ExplorationConfig::UtilityProportional {
                min_probability: ContinualConfig::default().min_probability,
            },
            Some(e) => serde_json::from_value(to_json(e, "exploration")?)
                .map_err(|e| errors::config("exploration", e))?,
        };
        // The library's own check of the setting, the one plans and `tth paper` use.
        exploration
            .validate(net.net.outputs())
            .map_err(errors::rl)?;
        let q: QConfig = from_fields(None, config, "q")?;
        let rng = stream(seed, streams::BOOTSTRAP);
        let learner = QLearner::new(net.net.clone(), q, exploration, rng).map_err(errors::rl)?;
        Ok(PyQLearner { learner })
    }

    /// One trial in ``env`` (learning as it goes); returns its record as a dict
    /// (``step_count``, ``reward``, ``solved``, ``end``, ``largest_error``, ...).
    #[pyo3(signature = (env, number=1, seed=0, start=0, keep_steps=false))]
    fn trial<'py>(
        &mut self,
        env: &Bound<'py, PyAny>,
        number: usize,
        seed: u64,
        start: usize,
        keep_steps: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        run_trial(
            &mut self.learner,
            env,
            trial_spec(number, seed, start, keep_steps),
        )
    }

    /// The greedy path in ``env`` (the best action at every decision, nothing learned):
    /// ``solved`` (the reward earned with no tie for the best utility broken on the way),
    /// ``rewarded`` (the reward earned), ``reward``, ``end``, ``rows`` (``input``,
    /// ``outputs``, ``action``, ``reward``), ``tied_decisions``.
    #[pyo3(signature = (env, seed=0, start=0, max_steps=100))]
    fn greedy<'py>(
        &self,
        env: &Bound<'py, PyAny>,
        seed: u64,
        start: usize,
        max_steps: usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        let episode = Episode::seeded(seed).from_start(start);
        run_greedy(&self.learner, env, episode, max_steps)
    }

    /// A copy of the learner's network.
    #[getter]
    fn network(&self) -> PyTth {
        PyTth::of(self.learner.network().clone())
    }
}

/// The LTM/STM learner of the paper's Fig. 4: LTM learns from successful trials only (by
/// replay), STM takes the search's updates.
///
/// ``ContinualLearner(net, seed=1, **config)``: ``net`` (copied) becomes LTM; ``config`` the
/// ``ContinualConfig`` fields (``ltm_probability`` 0.5, ``choice`` ``"per_trial"``,
/// ``min_probability`` 0.02, ``dominance``, ``stm_learning_rate``, ``replay_tolerance``,
/// ``max_replay_sweeps``, ``q``: ``{"gamma": 0.91, "max_steps": 100}``).
#[pyclass(name = "ContinualLearner", module = "tth")]
#[derive(Debug)]
pub struct PyContinualLearner {
    learner: ContinualLearner,
}

#[pymethods]
impl PyContinualLearner {
    #[new]
    #[pyo3(signature = (net, seed=1, **config))]
    fn new(net: PyRef<'_, PyTth>, seed: u64, config: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let config: ContinualConfig = from_fields(None, config, "continual")?;
        let rng = stream(seed, streams::ADAPTATION);
        let learner = ContinualLearner::new(net.net.clone(), config, rng).map_err(errors::rl)?;
        Ok(PyContinualLearner { learner })
    }

    /// One trial in ``env``; returns its record as a dict (see ``QLearner.trial``).
    #[pyo3(signature = (env, number=1, seed=0, start=0, keep_steps=false))]
    fn trial<'py>(
        &mut self,
        env: &Bound<'py, PyAny>,
        number: usize,
        seed: u64,
        start: usize,
        keep_steps: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        run_trial(
            &mut self.learner,
            env,
            trial_spec(number, seed, start, keep_steps),
        )
    }

    /// LTM's greedy path in ``env`` (see ``QLearner.greedy``).
    #[pyo3(signature = (env, seed=0, start=0, max_steps=100))]
    fn greedy<'py>(
        &self,
        env: &Bound<'py, PyAny>,
        seed: u64,
        start: usize,
        max_steps: usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        let episode = Episode::seeded(seed).from_start(start);
        run_greedy(&self.learner, env, episode, max_steps)
    }

    /// A copy of the long-term memory.
    #[getter]
    fn ltm(&self) -> PyTth {
        PyTth::of(self.learner.ltm().clone())
    }

    /// A copy of the short-term memory.
    #[getter]
    fn stm(&self) -> PyTth {
        PyTth::of(self.learner.stm().clone())
    }

    /// Every replay into LTM so far (dicts: ``trial``, ``sweeps``, ``converged``, ...).
    #[getter]
    fn replays<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, self.learner.replays())
    }
}
