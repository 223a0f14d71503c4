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

/// The distance estimator's answer, mm. When no front sensor reads above its noise floor
/// nothing is in range ahead, so the answer is "far" without asking the network.
pub fn estimate_distance(net: &Mlp, r: &Readings) -> f64 {
    if r.proximity[1..5].iter().all(|p| *p < 7.0) {
        return FAR_MM;
    }
    let x: Vec<f64> = r.proximity.iter().map(|p| p / 1023.0).collect();
    net.forward(&x)[0] * 100.0
}

impl Senses {
    /// The estimated centre distance to the teacher, mm (`far` when out of sight).
    pub fn distance_mm(&self, r: &Readings) -> f64 {
        estimate_distance(&self.distance, r)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    pub fn from_json(text: &str) -> Result<Senses, serde_json::Error> {
        serde_json::from_str(text)
    }
}
