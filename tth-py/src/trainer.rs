//! `tth.SupervisedTrainer`: the engine's trainer on lists of numpy sequences. A sequence is a
//! matrix of inputs (steps by inputs) with a matrix of targets (steps by outputs); a step
//! without a target is a row of NaN in a target matrix, or `None` in a list of rows.

use crate::convert::{Matrix, array2, from_fields, to_json, to_python};
use crate::engine::{PyTth, events_list};
use crate::errors;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use tth_core::{
    Dataset, Evaluation, Step, SupervisedTrainer, TrainFailure, TrainReport, TrainState,
    TrainerConfig,
};

/// The supervised trainer.
///
/// ``SupervisedTrainer(config=None, **fields)``: the ``TrainerConfig`` fields ``max_epochs``
/// (100), ``tolerance`` (0.1), ``stream`` (``"reset_per_sequence"`` or ``"continuous"``),
/// ``update`` (``"online"``, ``"per_sequence"``, ``"per_sequence_mean"``) and
/// ``stop_when_converged`` (True), as a dict or keywords.
#[pyclass(name = "SupervisedTrainer", module = "tth")]
#[derive(Debug, Clone)]
pub struct PyTrainer {
    trainer: SupervisedTrainer,
}

/// The rows of a matrix argument (an array, or a list of rows).
fn rows(seq: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Vec<f64>>> {
    let m: Matrix<'_> = seq.extract().map_err(|_| {
        errors::InputError::new_err(format!("{what}: must be a matrix (steps by values)"))
    })?;
    Ok(m.as_array().outer_iter().map(|r| r.to_vec()).collect())
}

/// The targets of one sequence: a row of NaN (or `None` in a list) is a step without one.
fn targets(seq: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Option<Vec<f64>>>> {
    if let Ok(list) = seq.cast::<PyList>() {
        let mut out = Vec::with_capacity(list.len());
        for (t, row) in list.iter().enumerate() {
            out.push(match row.is_none() {
                true => None,
                false => Some(row.extract::<Vec<f64>>().map_err(|_| {
                    errors::InputError::new_err(format!("{what}, step {t}: not a row of numbers"))
                })?),
            });
        }
        return Ok(out);
    }
    rows(seq, what)?
        .into_iter()
        .enumerate()
        .map(|(t, row)| match row.iter().filter(|x| x.is_nan()).count() {
            0 => Ok(Some(row)),
            n if n == row.len() => Ok(None),
            _ => Err(errors::InputError::new_err(format!(
                "{what}, step {t}: some targets are NaN and some are not (a step has all its \
                 targets or none)"
            ))),
        })
        .collect()
}

/// A dataset from lists of input and target sequences, checked against the network.
fn dataset(
    net: &PyTth,
    inputs: &Bound<'_, PyAny>,
    target_seqs: Option<&Bound<'_, PyAny>>,
) -> PyResult<Dataset> {
    let inputs: Vec<Bound<'_, PyAny>> = inputs.extract()?;
    let target_seqs: Option<Vec<Bound<'_, PyAny>>> =
        target_seqs.map(|t| t.extract()).transpose()?;
    if let Some(t) = &target_seqs
        && t.len() != inputs.len()
    {
        return Err(errors::InputError::new_err(format!(
            "{} input sequences but {} target sequences",
            inputs.len(),
            t.len()
        )));
    }
    let mut sequences = Vec::with_capacity(inputs.len());
    for (s, seq) in inputs.iter().enumerate() {
        let xs = rows(seq, &format!("inputs[{s}]"))?;
        let ts = match &target_seqs {
            Some(t) => targets(&t[s], &format!("targets[{s}]"))?,
            None => vec![None; xs.len()],
        };
        if ts.len() != xs.len() {
            return Err(errors::InputError::new_err(format!(
                "sequence {s}: {} input steps but {} target steps",
                xs.len(),
                ts.len()
            )));
        }
        let steps = xs
            .into_iter()
            .zip(ts)
            .map(|(input, target)| Step { input, target })
            .collect();
        sequences.push(steps);
    }
    let data = Dataset {
        inputs: net.net.inputs(),
        outputs: net.net.outputs(),
        sequences,
    };
    data.validate().map_err(errors::engine)?;
    Ok(data)
}

/// An evaluation's fields, the outputs as one numpy matrix per sequence.
fn put_evaluation(d: &Bound<'_, PyDict>, eval: &Evaluation, outputs: usize) -> PyResult<()> {
    let py = d.py();
    d.set_item("converged", eval.converged)?;
    d.set_item("sse", eval.sse)?;
    d.set_item("wrong_steps", eval.wrong_steps)?;
    let outs = PyList::empty(py);
    for seq in &eval.outputs {
        outs.append(array2(py, seq, outputs)?)?;
    }
    d.set_item("outputs", outs)
}

/// The report as `tth fit --json` has it: the documented fields (`epochs`, `converged`,
/// `high_level_units`, `max_height`, `outputs`), then `converged_at`, `sse`, `wrong_steps`,
/// `refused_growth`, `created` (each with its epoch) and `history`.
fn report_dict<'py>(
    py: Python<'py>,
    report: &TrainReport,
    state: &TrainState,
    net: &PyTth,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("epochs", report.epochs)?;
    d.set_item("epochs_this_call", report.epochs_this_call)?;
    d.set_item("high_level_units", report.high_level_units)?;
    d.set_item("max_height", report.max_height)?;
    put_evaluation(&d, &report.final_evaluation, net.net.outputs())?;
    d.set_item("converged", report.converged)?;
    d.set_item("converged_at", report.converged_at)?;
    d.set_item("refused_growth", report.refused_growth)?;
    let width = net.net.input_width();
    let created = events_list(py, report.created.iter().map(|c| &c.event), width)?;
    for (item, c) in created.iter().zip(&report.created) {
        item.set_item("epoch", c.epoch)?;
    }
    d.set_item("created", created)?;
    d.set_item("history", to_python(py, &state.history)?)?;
    Ok(d)
}

/// The failure as the exception of its kind, carrying `epoch`, `sequence`, `step` and the
/// `report` up to the failure.
fn failure(py: Python<'_>, f: TrainFailure, state: &TrainState, net: &PyTth) -> PyErr {
    let err = errors::engine(f.error.clone());
    let value = err.value(py);
    let attach = || -> PyResult<()> {
        value.setattr("epoch", f.epoch)?;
        value.setattr("sequence", f.sequence)?;
        value.setattr("step", f.step)?;
        value.setattr("report", report_dict(py, &f.report, state, net)?)
    };
    match attach() {
        Ok(()) => err,
        Err(e) => e,
    }
}

#[pymethods]
impl PyTrainer {
    #[new]
    #[pyo3(signature = (config=None, **fields))]
    fn new(
        config: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let base = config.map(|c| to_json(c, "trainer")).transpose()?;
        let config: TrainerConfig = from_fields(base, fields, "trainer")?;
        if !(config.tolerance.is_finite() && config.tolerance > 0.0) {
            return Err(errors::ConfigError::new_err(format!(
                "trainer: `tolerance` must be a positive number, got {}",
                config.tolerance
            )));
        }
        Ok(PyTrainer {
            trainer: SupervisedTrainer::new(config),
        })
    }

    /// Trains ``net`` on the sequences (``inputs``: a list of matrices, steps by inputs;
    /// ``targets``: a list of matrices, steps by outputs, NaN rows or ``None`` for steps
    /// without a target). Returns the report as a dict; a diverging run raises
    /// ``DivergenceError`` with ``epoch``, ``sequence``, ``step`` and ``report`` attached.
    /// The interpreter is released while training.
    fn train<'py>(
        &self,
        py: Python<'py>,
        mut net: PyRefMut<'py, PyTth>,
        inputs: &Bound<'py, PyAny>,
        targets: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let data = dataset(&net, inputs, Some(targets))?;
        let mut state = TrainState::default();
        let trainer = &self.trainer;
        let network = &mut net.net;
        let result = py.detach(|| trainer.train(network, &data, &mut state, |_| {}));
        match result {
            Ok(report) => report_dict(py, &report, &state, &net),
            Err(f) => Err(failure(py, f, &state, &net)),
        }
    }

    /// Runs ``net`` over the sequences without learning (the network is untouched) and
    /// judges the steps that have targets: ``converged``, ``sse``, ``wrong_steps`` and
    /// ``outputs`` (one matrix per sequence).
    #[pyo3(signature = (net, inputs, targets=None))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        net: PyRef<'py, PyTth>,
        inputs: &Bound<'py, PyAny>,
        targets: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let data = dataset(&net, inputs, targets)?;
        let eval = self
            .trainer
            .evaluate(&net.net, &data)
            .map_err(errors::engine)?;
        let d = PyDict::new(py);
        put_evaluation(&d, &eval, net.net.outputs())?;
        Ok(d)
    }

    /// The configuration as a dict.
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, &self.trainer.config)
    }

    fn __repr__(&self) -> String {
        let c = &self.trainer.config;
        format!(
            "SupervisedTrainer(max_epochs={}, tolerance={}, stream={:?}, update={:?})",
            c.max_epochs, c.tolerance, c.stream, c.update
        )
    }
}
