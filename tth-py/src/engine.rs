//! `tth.Tth`: the engine's network. Inputs are read from numpy arrays as slices, outputs come
//! back as new numpy arrays made from the engine's output slice; the step itself allocates
//! nothing on the Rust side.

use crate::convert::{Vector, array1, from_fields, from_python, to_json, to_python, with_slice};
use crate::{checks, errors, files};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList, PyString, PyTuple};
use tth_core::{GrowthConfig, GrowthEvent, Tth, TthConfig};

/// A temporal transition hierarchy.
///
/// ``Tth(config=None, **fields)``: ``config`` is a dict of ``TthConfig`` fields (the names
/// of the TOML configuration: ``inputs``, ``outputs``, ``learning_rate``, ``growth``, ...) or
/// a TOML text; keyword arguments set fields on top. Missing fields take the paper's values;
/// no configuration at all is the paper's 4-input, 4-output imitation network.
#[pyclass(name = "Tth", module = "tth", eq)]
#[derive(Debug, Clone, PartialEq)]
pub struct PyTth {
    /// The network itself.
    pub net: Tth,
    /// Steps taken since the network was made, read or reset: a learn call needs one (a
    /// step `lag` back needs `lag + 1`), else it would learn from activations of nothing.
    since_reset: u64,
}

impl PyTth {
    /// A network as Python sees it, fresh (no step to learn from yet).
    pub fn of(net: Tth) -> Self {
        PyTth {
            net,
            since_reset: 0,
        }
    }

    /// Refuses a learn call about the step `lag` back when there is no such step.
    fn check_stepped(&self, what: &str, lag: usize) -> PyResult<()> {
        if self.since_reset <= lag as u64 {
            return Err(errors::InputError::new_err(format!(
                "{what} learns about the step {lag} back, but the network has taken {} step(s) \
                 since it was made, read or reset: call step first",
                self.since_reset
            )));
        }
        Ok(())
    }
}

/// A vector argument, or an `ArgumentError` naming `what`.
fn vector<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Vector<'py>> {
    obj.extract::<Vector<'py>>().map_err(|e| {
        errors::wrong_type(
            obj.py(),
            format!("{what}: must be a vector of numbers (a list or a numpy array): {e}"),
        )
    })
}

/// A configuration from a dict or TOML text, with keyword fields on top.
pub fn config_from(
    config: Option<&Bound<'_, PyAny>>,
    fields: Option<&Bound<'_, PyDict>>,
) -> PyResult<TthConfig> {
    let base = match config {
        None => None,
        Some(c) if c.is_instance_of::<PyString>() => {
            let parsed =
                TthConfig::from_toml_str(&c.extract::<String>()?).map_err(errors::engine)?;
            Some(serde_json::to_value(parsed).map_err(|e| errors::config("configuration", e))?)
        }
        Some(c) => Some(to_json(c, "configuration")?),
    };
    let config: TthConfig = from_fields(base, fields, "configuration")?;
    let config = checks::network_config(config)?;
    config.validate().map_err(errors::engine)?;
    Ok(config)
}

/// A growth event with the paper's unit numbers.
fn event_dict<'py>(py: Python<'py>, e: &GrowthEvent, width: usize) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let link = e.link.numbered(width);
    d.set_item("learn_step", e.learn_step)?;
    d.set_item("unit", e.node.unit_number(width))?;
    d.set_item("to", link.to)?;
    d.set_item("from", link.from)?;
    d.set_item("height", e.height)?;
    Ok(d)
}

/// Growth events as dicts (`learn_step`, `unit`, `to`, `from`, `height`).
pub fn events_list<'py>(
    py: Python<'py>,
    events: impl IntoIterator<Item = &'py GrowthEvent>,
    width: usize,
) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for e in events {
        list.append(event_dict(py, e, width)?)?;
    }
    Ok(list)
}

#[pymethods]
impl PyTth {
    #[new]
    #[pyo3(signature = (config=None, **fields))]
    fn new(
        config: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let net = config_from(config, fields)?
            .build()
            .map_err(errors::engine)?;
        Ok(PyTth::of(net))
    }

    /// One step forward on input ``x`` (one value per input); returns the outputs.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = vector(x, "input")?;
        let out = with_slice(&x, |x| self.net.step(x).map(|o| array1(py, o)));
        let out = out.map_err(errors::engine)?;
        self.since_reset += 1;
        Ok(out)
    }

    /// Learns the last step's outputs towards ``targets`` (one per output; a list may hold
    /// ``None`` for outputs without a target). Returns the number of units created.
    fn learn_targets(&mut self, targets: &Bound<'_, PyAny>) -> PyResult<usize> {
        self.check_stepped("learn_targets", 0)?;
        let partial = targets.is_instance_of::<PyList>() || targets.is_instance_of::<PyTuple>();
        let outcome = if partial && targets.try_iter()?.any(|t| t.is_ok_and(|t| t.is_none())) {
            let t = targets.extract::<Vec<Option<f64>>>().map_err(|e| {
                errors::wrong_type(targets.py(), format!("targets: numbers or None: {e}"))
            })?;
            self.net.learn_partial_targets(&t)
        } else {
            let t = vector(targets, "targets")?;
            with_slice(&t, |t| self.net.learn_targets(t))
        };
        Ok(outcome.map_err(errors::engine)?.created)
    }

    /// Learns from output errors ``T - O`` of the step ``lag`` steps ago (0: the last step;
    /// at most the configuration's ``max_lag``). Returns the number of units created.
    #[pyo3(signature = (errors, lag=0))]
    fn learn_errors(&mut self, errors: &Bound<'_, PyAny>, lag: usize) -> PyResult<usize> {
        self.check_stepped("learn_errors", lag)?;
        let errors = vector(errors, "errors")?;
        let outcome = with_slice(&errors, |e| self.net.learn_errors(e, lag));
        Ok(outcome.map_err(errors::engine)?.created)
    }

    /// Resets the activations and the input history (the weights and units stay).
    fn reset(&mut self) {
        self.net.reset();
        self.since_reset = 0;
    }

    /// The outputs of the last step.
    #[getter]
    fn last_outputs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, self.net.output_values())
    }

    /// Number of inputs.
    #[getter]
    fn inputs(&self) -> usize {
        self.net.inputs()
    }

    /// Number of outputs.
    #[getter]
    fn outputs(&self) -> usize {
        self.net.outputs()
    }

    /// High-level units the network holds.
    #[getter]
    fn high_level_units(&self) -> usize {
        self.net.high_level_units()
    }

    /// The greatest unit height (outputs are height 0).
    #[getter]
    fn max_height(&self) -> usize {
        self.net.max_height()
    }

    /// Unit creations a cap refused.
    #[getter]
    fn refused_growth(&self) -> u64 {
        self.net.refused_growth()
    }

    /// Steps taken, and learn steps, over the network's life.
    #[getter]
    fn steps(&self) -> (u64, u64) {
        (self.net.steps(), self.net.learn_steps())
    }

    /// Every unit the network created, in order: dicts with ``learn_step``, ``unit`` (the
    /// paper's unit number), the weight it modifies as ``to`` and ``from`` (unit numbers) and
    /// ``height``.
    #[getter]
    fn growth_events<'py>(&'py self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        events_list(py, self.net.growth_log(), self.net.input_width())
    }

    /// The configuration as a dict (the TOML field names).
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_python(py, self.net.config())
    }

    /// The weights: one row per non-input unit (outputs, then high-level units in creation
    /// order), one column per input (the bias last, if any).
    #[getter]
    fn weights<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let w = self.net.weights();
        let (rows, cols) = (self.net.node_count(), self.net.input_width());
        let mut flat = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            flat.extend((0..cols).map(|j| w.get(i, j)));
        }
        PyArray1::from_vec(py, flat).reshape([rows, cols])
    }

    /// Sets the learning rate.
    fn set_learning_rate(&mut self, learning_rate: f64) -> PyResult<()> {
        self.net
            .set_learning_rate(learning_rate)
            .map_err(errors::engine)
    }

    /// Replaces the growth parameters (a dict of ``GrowthConfig`` fields, as in the
    /// configuration's ``growth`` table).
    fn set_growth(&mut self, growth: &Bound<'_, PyAny>) -> PyResult<()> {
        let growth: GrowthConfig = from_python(growth, "growth")?;
        self.net
            .set_growth(checks::growth(growth))
            .map_err(errors::engine)
    }

    /// The network alone, in the engine's checkpoint frame (what ``Tth::to_bytes`` writes;
    /// ``tth predict --model`` reads it).
    fn to_bytes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let bytes = self.net.to_bytes().map_err(errors::checkpoint)?;
        Ok(PyBytes::new(py, &bytes))
    }

    /// A network from the bytes ``to_bytes`` wrote; damaged or foreign bytes raise
    /// ``CheckpointError``.
    #[staticmethod]
    fn from_bytes(data: &[u8]) -> PyResult<Self> {
        let mut net = Tth::from_bytes(data).map_err(errors::checkpoint)?;
        checks::network(&mut net)?;
        Ok(PyTth::of(net))
    }

    /// Writes ``to_bytes()`` to ``path`` (through a temporary file renamed over it).
    fn save(&self, path: std::path::PathBuf) -> PyResult<()> {
        self.net.save(path).map_err(errors::checkpoint)
    }

    /// Reads a network written by ``save`` (or ``Tth::save`` in Rust). Only a regular file
    /// of at most 64 MiB is read (``InputError`` otherwise); damaged bytes raise
    /// ``CheckpointError``.
    #[staticmethod]
    fn load(path: &Bound<'_, PyAny>) -> PyResult<Self> {
        let path = files::path_of(path)?;
        let bytes = files::read_regular(&path)?;
        let mut net = Tth::from_bytes(&bytes)
            .map_err(|e| errors::CheckpointError::new_err(format!("{}: {e}", path.display())))?;
        checks::network(&mut net)?;
        Ok(PyTth::of(net))
    }

    /// An independent copy.
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }

    /// Pickles as its bytes.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyBytes>,))> {
        let rebuild = slf.get_type().getattr("from_bytes")?;
        Ok((rebuild, (slf.borrow().to_bytes(slf.py())?,)))
    }

    fn __repr__(&self) -> String {
        format!(
            "Tth(inputs={}, outputs={}, high_level_units={}, max_height={})",
            self.net.inputs(),
            self.net.outputs(),
            self.net.high_level_units(),
            self.net.max_height()
        )
    }
}
