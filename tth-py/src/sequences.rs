//! The data of Ring's benchmark sequences for learners written in Python (the PyTorch peers of
//! `examples/python/peers/`): exactly the strings `tth sequences` presents for a seed, drawn by
//! the same Rust code from the same random streams, so that a peer and the engine are measured
//! on the same data and nobody writes the grammar a second time.

use crate::errors;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tth_sequences::benchmark::{embedded_reber_sets, reber_strings};
use tth_sequences::gap::{GapTask, MAX_GAP};
use tth_sequences::reber::SYMBOLS;
use tth_sequences::{LabelledSequence, SymbolSet};

/// The most strings one call hands out: far beyond any run's budget, small enough that a typo
/// cannot fill the memory.
const MAX_STRINGS: usize = 1_000_000;

/// One labelled sequence as a dict of plain lists: `symbols`, `next` (None where nothing
/// follows) and `legal` (the symbols that may follow, empty where nothing is judged).
fn sequence_dict<'py>(py: Python<'py>, seq: &LabelledSequence) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let legal: Vec<Vec<usize>> = seq
        .legal
        .iter()
        .map(|set| {
            (0..SymbolSet::CAPACITY)
                .filter(|&s| set.contains(s))
                .collect()
        })
        .collect();
    d.set_item("symbols", seq.symbols.clone())?;
    d.set_item("next", seq.next.clone())?;
    d.set_item("legal", legal)?;
    Ok(d)
}

fn sequences<'py>(py: Python<'py>, seqs: &[LabelledSequence]) -> PyResult<Vec<Bound<'py, PyDict>>> {
    seqs.iter().map(|s| sequence_dict(py, s)).collect()
}

/// The sequences of one benchmark and seed, as `tth sequences TASK --seed SEED` presents them:
///
/// - `"reber"`: the first `strings` strings of the training stream and the first
///   `test_strings` fresh test strings (Ring's continuous stream: the last step of each string
///   learns towards the next string's `B`);
/// - `"embedded-reber"`: the 256 training and 256 test strings (reset after each);
/// - `"gap"`: the two sequences of the gap task of `gap` symbols, both the training and the
///   test set.
///
/// Returns a dict with `task`, `seed`, `alphabet` (the symbols' names, in the order of the
/// network's inputs and outputs), `train` and `test` (lists of dicts with `symbols`, `next`
/// and `legal`).
#[pyfunction]
#[pyo3(signature = (task, seed=1, strings=0, test_strings=128, gap=None))]
pub fn sequence_data<'py>(
    py: Python<'py>,
    task: &str,
    seed: u64,
    strings: usize,
    test_strings: usize,
    gap: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    if strings > MAX_STRINGS || test_strings > MAX_STRINGS {
        return Err(errors::ConfigError::new_err(format!(
            "sequence_data: at most {MAX_STRINGS} strings at once (asked for {strings} and \
             {test_strings})"
        )));
    }
    let reber_alphabet = || SYMBOLS.iter().map(char::to_string).collect::<Vec<_>>();
    let (alphabet, train, test) = match (task, gap) {
        ("reber", None) => {
            let (train, test) = reber_strings(seed, strings, test_strings);
            (reber_alphabet(), train, test)
        }
        ("embedded-reber", None) => {
            let (train, test) = embedded_reber_sets(seed);
            (reber_alphabet(), train, test)
        }
        ("gap", Some(g)) => {
            let task = GapTask::new(g).ok_or_else(|| {
                errors::ConfigError::new_err(format!(
                    "sequence_data: gap {g} is outside 1..={MAX_GAP}"
                ))
            })?;
            let mut names = vec!["X".to_string(), "Y".to_string()];
            names.extend((0..task.common_symbols()).map(|i| format!("c{i}")));
            (names, task.epoch(), task.epoch())
        }
        ("gap", None) => {
            return Err(errors::ConfigError::new_err(
                "sequence_data: the gap task needs gap=N",
            ));
        }
        ("reber" | "embedded-reber", Some(_)) => {
            return Err(errors::ConfigError::new_err(format!(
                "sequence_data: gap= is for the gap task, not {task}"
            )));
        }
        (other, _) => {
            return Err(errors::ConfigError::new_err(format!(
                "sequence_data: unknown task {other:?} (expected reber, embedded-reber or gap)"
            )));
        }
    };
    let d = PyDict::new(py);
    d.set_item("task", task)?;
    d.set_item("seed", seed)?;
    d.set_item("alphabet", alphabet)?;
    d.set_item("train", sequences(py, &train)?)?;
    d.set_item("test", sequences(py, &test)?)?;
    Ok(d)
}
