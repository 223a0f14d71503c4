//! Sequence data (`tth fit`, `tth predict`): JSON `{"inputs", "outputs", "sequences":
//! [[{"input", "target"}]]}`, checked against the limits and by the engine's own validation,
//! every error placed in the file.

use super::json::{locate_element, locate_key, syntax_error};
use super::{InputError, Limits, text};
use crate::{Dataset, Tth, TthError};

/// Decodes and checks a data file.
pub fn load(file: &str, bytes: &[u8], limits: &Limits) -> Result<Dataset, InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let text = text::decode(file, bytes)?;
    let data: Dataset = serde_json::from_str(text).map_err(|e| syntax_error(file, text, &e))?;
    let at_key = |key: &str, message: String| match locate_key(text, key) {
        Some(place) => InputError::at(file, place, message),
        None => InputError::file(file, message),
    };
    for (key, width) in [("inputs", data.inputs), ("outputs", data.outputs)] {
        if width > limits.max_width {
            return Err(at_key(
                key,
                format!(
                    "`{key}` is {width}, over the limit of {} (raise it with --max-width)",
                    limits.max_width
                ),
            ));
        }
    }
    let steps = data.steps();
    if steps > limits.max_steps {
        return Err(at_key(
            "sequences",
            format!(
                "the sequences hold {steps} steps, over the limit of {} (raise it with --max-steps)",
                limits.max_steps
            ),
        ));
    }
    data.validate().map_err(|e| match &e {
        TthError::Data { sequence, step, .. } => {
            match locate_element(text, "sequences", *sequence, Some(*step))
                .or_else(|| locate_element(text, "sequences", *sequence, None))
            {
                Some(place) => InputError::at(file, place, e.to_string()),
                None => InputError::file(file, e.to_string()),
            }
        }
        TthError::DataShape { field, .. } => at_key(field, e.to_string()),
        _ => InputError::file(file, e.to_string()),
    })?;
    Ok(data)
}

/// Refuses data (the file `file`) that does not fit the network saved in `model`: another
/// number of inputs or outputs.
pub fn check_fits(file: &str, data: &Dataset, model: &str, net: &Tth) -> Result<(), InputError> {
    if (data.inputs, data.outputs) == (net.inputs(), net.outputs()) {
        return Ok(());
    }
    Err(InputError::file(
        file,
        format!(
            "the data has {} inputs and {} outputs, but the network in {model} has {} and {}",
            data.inputs,
            data.outputs,
            net.inputs(),
            net.outputs()
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(text: &str) -> String {
        load("d.json", text.as_bytes(), &Limits::DEFAULT)
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn limits_and_shapes_are_placed() {
        assert_eq!(
            error("{\"inputs\": 1, \"outputs\": 1,\n \"sequences\": []}"),
            "d.json:2:2: `sequences` is empty: there is nothing to learn (give at least one sequence)"
        );
        assert!(
            error("{\"inputs\": 30000, \"outputs\": 1, \"sequences\": [[{\"input\": [0]}]]}")
                .starts_with("d.json:1:2: `inputs` is 30000, over the limit of 1024")
        );
        let small = Limits {
            max_steps: 1,
            ..Limits::DEFAULT
        };
        let two = "{\"inputs\": 1, \"outputs\": 1, \"sequences\": [[{\"input\": [0]}, {\"input\": [1]}]]}";
        let e = load("d.json", two.as_bytes(), &small).unwrap_err();
        assert!(
            e.to_string().contains("2 steps, over the limit of 1"),
            "{e}"
        );
        assert!(
            error(
                "\u{feff}{\"inputs\": 1, \"outputs\": 1, \"sequences\": [[{\"input\": [1, 2]}]]}"
            )
            .starts_with("d.json:1:44: sequence 0, step 0: input has 2 values")
        );
    }
}
