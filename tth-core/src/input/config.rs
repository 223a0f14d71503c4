//! Engine configuration (`tth fit --config`): TOML naming any `TthConfig` field. The network's
//! widths come from the data; a configuration naming other widths is refused rather than
//! silently overridden. Every error, of syntax or of validation, is placed at its key.

use super::{InputError, Limits, text};
use crate::{TthConfig, TthError};
use toml::de::{DeTable, DeValue};

/// The configuration for data of `widths` (inputs, outputs): the file's if given as
/// `(name, bytes)`, else the default (the paper's imitation parameters); the unit cap of
/// `limits` applied either way.
pub fn load(
    file: Option<(&str, &[u8])>,
    limits: &Limits,
    widths: (usize, usize),
) -> Result<TthConfig, InputError> {
    let Some((file, bytes)) = file else {
        let mut config = TthConfig {
            inputs: widths.0,
            outputs: widths.1,
            ..TthConfig::default()
        };
        config.growth = limits.cap_growth(config.growth);
        return config
            .validate()
            .map(|()| config)
            .map_err(|e| InputError::file("configuration", e.to_string()));
    };
    limits.check_size(file, bytes.len() as u64)?;
    let text = text::decode(file, bytes)?;
    let mut config: TthConfig = toml::from_str(text).map_err(|e| {
        let message = e.message().trim_end().to_string();
        match e.span() {
            Some(span) => {
                InputError::at(file, text::line_col(text.as_bytes(), span.start), message)
            }
            None => InputError::file(file, message),
        }
    })?;
    let at_field = |field: &str, message: String| match locate(text, field) {
        Some(place) => InputError::at(file, place, message),
        None => InputError::file(file, message),
    };
    let table: toml::Table = toml::from_str(text).unwrap_or_default();
    for (key, wanted) in [("inputs", widths.0), ("outputs", widths.1)] {
        if table.contains_key(key) && table[key].as_integer() != Some(wanted as i64) {
            return Err(at_field(
                key,
                format!("`{key}` is {} but the data has {wanted}", table[key]),
            ));
        }
    }
    config.inputs = widths.0;
    config.outputs = widths.1;
    config.growth = limits.cap_growth(config.growth);
    config.validate().map_err(|e| match &e {
        TthError::InvalidConfig { field, .. } => at_field(field, e.to_string()),
        _ => InputError::file(file, e.to_string()),
    })?;
    Ok(config)
}

/// The line and column of the value of the dotted `field` (`growth.rule.theta`) in a TOML
/// text. An enum's variant table (`rule = { ratio = { theta = 1 } }`) is looked through, so
/// the place is found however the file spells the value; without the whole path, the deepest
/// key found.
fn locate(text: &str, field: &str) -> Option<(usize, usize)> {
    let doc = DeTable::parse(text).ok()?;
    let mut table = doc.get_ref();
    let mut place = None;
    for segment in field.split('.') {
        let mut found = entry(table, segment);
        if found.is_none() {
            // Through a one-entry variant table.
            if let [(_, only)] = table.iter().collect::<Vec<_>>()[..]
                && let DeValue::Table(inner) = only.get_ref()
            {
                found = entry(inner, segment);
            }
        }
        let value = found?;
        place = Some(text::line_col(text.as_bytes(), value.span().start));
        match value.get_ref() {
            DeValue::Table(inner) => table = inner,
            _ => break,
        }
    }
    place
}

fn entry<'t, 'i>(table: &'t DeTable<'i>, key: &str) -> Option<&'t toml::Spanned<DeValue<'i>>> {
    table
        .iter()
        .find(|(k, _)| k.get_ref().as_ref() == key)
        .map(|(_, v)| v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(text: &str) -> String {
        load(Some(("c.toml", text.as_bytes())), &Limits::DEFAULT, (4, 4))
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn errors_are_placed_at_their_key() {
        assert!(
            error("learning_rate = 0.5\ninitial_weights = { uniform = { range = 1e308, seed = 1 } }\n")
                .starts_with("c.toml:2:41: invalid configuration: `initial_weights.range` must be a number from 0 to 1000"),
        );
        assert!(
            error("[growth]\nsigma = 2.0\n")
                .starts_with("c.toml:2:9: invalid configuration: `growth.sigma`")
        );
        assert!(error("inputs = 3\n").starts_with("c.toml:1:10: `inputs` is 3 but the data has 4"));
        let capped = load(None, &Limits::DEFAULT, (4, 4)).unwrap();
        assert_eq!(capped.growth.max_units, Some(Limits::DEFAULT.max_units));
        let own = load(
            Some(("c.toml", b"[growth]\nmax_units = 40\n")),
            &Limits::DEFAULT,
            (4, 4),
        )
        .unwrap();
        assert_eq!(own.growth.max_units, Some(40));
    }
}
