//! The learner's trained senses (`tth perception --out FILE`, read by `tth sim` and `tth
//! paper --perception FILE`): JSON, checked for the networks' shapes so that no weight is
//! read out of bounds.

use crate::senses::SavedSenses;
use tth_input::json::syntax_error;
use tth_input::{InputError, Limits, text};

/// The senses of a file.
pub fn load(file: &str, bytes: &[u8], limits: &Limits) -> Result<SavedSenses, InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let text = text::decode(file, bytes)?;
    let saved: SavedSenses =
        serde_json::from_str(text).map_err(|e| syntax_error(file, text, &e))?;
    saved.validate().map_err(|e| InputError::file(file, e))?;
    Ok(saved)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SHIPPED: &str = include_str!("../../../../data/perception/ksim-seed1.json");

    #[test]
    fn the_shipped_senses_load_and_damaged_ones_are_refused_with_a_place() {
        let limits = Limits::DEFAULT;
        assert!(load("s.json", SHIPPED.as_bytes(), &limits).is_ok());
        // A number where the format's name belongs, at its place.
        let e = load("s.json", b"{\"format\": 3", &limits).unwrap_err();
        assert_eq!((e.file.as_str(), e.place), ("s.json", Some((1, 12))));
        let wrong = SHIPPED.replacen("\"format\": \"tth-senses\"", "\"format\": \"other\"", 1);
        let e = load("s.json", wrong.as_bytes(), &limits).unwrap_err();
        assert!(e.message.contains("not trained senses"), "{e}");
        // A network one weight short would be read out of bounds.
        let mut saved = SavedSenses::from_json(SHIPPED).unwrap();
        saved.senses.turns.nets[0].params.pop();
        let e = load("s.json", saved.to_json().as_bytes(), &limits).unwrap_err();
        assert!(e.message.contains("senses.turns.nets[0]"), "{e}");
        saved.senses.turns.nets.clear();
        saved.senses.light.net.layers[0].w[0] = f64::NAN;
        // NaN does not print as JSON; an empty detector is refused all the same.
        assert!(saved.validate().is_err());
    }
}
