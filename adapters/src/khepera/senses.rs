//! The learner's trained senses: the light classifier, the distance-to-teacher estimator (a
//! pattern associator on the proximity readings) and the teacher-turn detector. How they are
//! trained is `training.rs`.

use super::detector::TurnDetector;
use super::light::LightClassifier;
use super::sensors::Readings;
use crate::nets::Mlp;
use serde::{Deserialize, Serialize};

/// The three trained networks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Senses {
    pub light: LightClassifier,
    pub distance: Mlp,
    pub turns: TurnDetector,
}

/// How well each network did on held-out data (never seen in training).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SensesReport {
    pub light_accuracy: f64,
    /// Mean and max |estimate - truth| of the distance, mm, teacher within 110 mm in sight.
    pub distance_mean_error_mm: f64,
    pub distance_max_error_mm: f64,
    /// Share of the teacher's departures detected with the right action, within 30 steps.
    pub turn_recall: f64,
    /// Detections with no matching departure.
    pub false_detections: usize,
    pub departures: usize,
}

/// The distance the estimator is trained to answer when the teacher is out of sight, mm.
pub const FAR_MM: f64 = 130.0;

/// The distance estimator's inputs: each proximity reading on a log scale, 0 to 1. Reflected
/// IR falls off about exponentially with distance, so on this scale a body's distance is
/// nearly a linear function of the readings.
pub fn distance_features(r: &Readings) -> Vec<f64> {
    let top = 1024f64.ln();
    r.proximity.iter().map(|p| (1.0 + p).ln() / top).collect()
}

/// The distance estimator's answer, mm. When no front sensor reads above its noise floor
/// nothing is in range ahead, so the answer is "far" without asking the network.
pub fn estimate_distance(net: &Mlp, r: &Readings) -> f64 {
    if r.proximity[1..5].iter().all(|p| *p < 7.0) {
        return FAR_MM;
    }
    net.forward(&distance_features(r))[0] * 100.0
}

impl Senses {
    /// The estimated centre distance to the teacher, mm (`far` when out of sight).
    pub fn distance_mm(&self, r: &Readings) -> f64 {
        estimate_distance(&self.distance, r)
    }
}

/// Trained senses as saved (`tth perception --out FILE`): what trained them, and how well
/// they did on held-out data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedSenses {
    /// Always [`SavedSenses::FORMAT`], so that any other JSON file is refused by name.
    pub format: String,
    pub version: u32,
    /// The sensor preset whose readings trained them.
    pub preset: String,
    /// The training seed.
    pub seed: u64,
    pub report: SensesReport,
    pub senses: Senses,
}

/// Why a saved file is not trained senses: where, and what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{line}:{column}: {message}")]
pub struct SensesFileError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

impl SavedSenses {
    pub const FORMAT: &'static str = "tth-senses";
    pub const VERSION: u32 = 1;

    pub fn new(preset: &str, seed: u64, senses: Senses, report: SensesReport) -> Self {
        SavedSenses {
            format: Self::FORMAT.into(),
            version: Self::VERSION,
            preset: preset.into(),
            seed,
            report,
            senses,
        }
    }

    /// Pretty JSON; every number prints so that it reads back to the same bits.
    pub fn to_json(&self) -> String {
        let mut text = serde_json::to_string_pretty(self).unwrap_or_default();
        text.push('\n');
        text
    }

    pub fn from_json(text: &str) -> Result<Self, SensesFileError> {
        let saved: SavedSenses = serde_json::from_str(text).map_err(|e| {
            let full = e.to_string();
            let at = format!(" at line {} column {}", e.line(), e.column());
            SensesFileError {
                line: e.line(),
                column: e.column(),
                message: full.strip_suffix(&at).unwrap_or(&full).to_string(),
            }
        })?;
        if saved.format != Self::FORMAT || saved.version != Self::VERSION {
            return Err(SensesFileError {
                line: 1,
                column: 1,
                message: format!(
                    "not trained senses of this program (format `{}` version {}, expected `{}` \
                     version {})",
                    saved.format,
                    saved.version,
                    Self::FORMAT,
                    Self::VERSION
                ),
            });
        }
        Ok(saved)
    }
}
