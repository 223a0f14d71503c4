//! Loading the user's sequence data and engine configuration, with errors that name the file,
//! the line and column, and what is wrong.

use crate::cmd::CliError;
use crate::fsio::read_text;
use crate::jsonpos::{line_col, locate_step};
use std::path::Path;
use tth_core::{Dataset, TthConfig, TthError};

/// Reads and checks a `tth fit` data file.
pub fn load_dataset(path: &Path) -> Result<Dataset, CliError> {
    let text = read_text(path)?;
    let data: Dataset = serde_json::from_str(&text).map_err(|e| {
        CliError::BadInput(format!(
            "{}:{}:{}: {}",
            path.display(),
            e.line(),
            e.column(),
            strip_position(&e.to_string())
        ))
    })?;
    data.validate().map_err(|e| match e {
        TthError::Data { sequence, step, .. } => match locate_step(&text, sequence, step) {
            Some((line, col)) => {
                CliError::BadInput(format!("{}:{line}:{col}: {e}", path.display()))
            }
            None => CliError::BadInput(format!("{}: {e}", path.display())),
        },
        other => CliError::BadInput(format!("{}: {other}", path.display())),
    })?;
    Ok(data)
}

/// serde_json appends " at line L column C" to its messages; the position is printed up front.
fn strip_position(message: &str) -> &str {
    message.split(" at line ").next().unwrap_or(message)
}

/// Reads a TOML engine configuration for `data`. The network's widths come from the data; a
/// configuration that names other widths is an error rather than silently overridden.
pub fn load_config(path: Option<&Path>, data: &Dataset) -> Result<TthConfig, CliError> {
    let mut config = match path {
        None => TthConfig::default(),
        Some(path) => {
            let text = read_text(path)?;
            let config: TthConfig = toml::from_str(&text).map_err(|e| {
                let at = e
                    .span()
                    .map(|s| {
                        let (l, c) = line_col(text.as_bytes(), s.start);
                        format!("{l}:{c}:")
                    })
                    .unwrap_or_default();
                CliError::BadInput(format!(
                    "{}:{at} {}",
                    path.display(),
                    e.message().trim_end()
                ))
            })?;
            let table: toml::Table = toml::from_str(&text).unwrap_or_default();
            for (key, wanted) in [("inputs", data.inputs), ("outputs", data.outputs)] {
                if table.contains_key(key) && table[key].as_integer() != Some(wanted as i64) {
                    return Err(CliError::BadInput(format!(
                        "{}: `{key}` is {} but the data has {wanted}",
                        path.display(),
                        table[key]
                    )));
                }
            }
            config
        }
    };
    config.inputs = data.inputs;
    config.outputs = data.outputs;
    config.validate().map_err(|e| {
        let name = path.map_or("configuration".to_string(), |p| p.display().to_string());
        CliError::BadInput(format!("{name}: {e}"))
    })?;
    Ok(config)
}
