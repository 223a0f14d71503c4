//! The learner's trained senses: the light classifier, the distance-to-teacher estimator (a
//! pattern associator on the proximity readings) and the teacher-turn detector. How they are
//! trained is `training.rs`.

use super::detector::{TURN_CLASSES, TURN_INPUTS, TurnDetector};
use super::light::LightClassifier;
use super::sensors::{NOISE_FLOOR, Readings, log_proximity};
use serde::{Deserialize, Serialize};
use tth_nets::Mlp;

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

/// The distance estimator's inputs: each proximity reading on a log scale.
pub fn distance_features(r: &Readings) -> Vec<f64> {
    r.proximity.iter().map(|p| log_proximity(*p)).collect()
}

/// The distance estimator's answer, mm. When no front sensor reads above its noise floor
/// nothing is in range ahead, so the answer is "far" without asking the network.
pub fn estimate_distance(net: &Mlp, r: &Readings) -> f64 {
    if r.proximity[1..5].iter().all(|p| *p < NOISE_FLOOR) {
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

    /// Whether this is saved senses of this program, every network of the right shape.
    pub fn validate(&self) -> Result<(), String> {
        if self.format != Self::FORMAT || self.version != Self::VERSION {
            return Err(format!(
                "not trained senses of this program (format `{}` version {}, expected `{}` \
                 version {})",
                self.format,
                self.version,
                Self::FORMAT,
                Self::VERSION
            ));
        }
        self.senses.validate().map_err(|e| format!("senses.{e}"))
    }

    /// Parses and validates saved senses (the binary's loader adds the file's name and the
    /// place of a syntax error).
    pub fn from_json(text: &str) -> Result<Self, String> {
        let saved: SavedSenses = serde_json::from_str(text).map_err(|e| e.to_string())?;
        saved.validate()?;
        Ok(saved)
    }
}

impl Senses {
    /// Whether every network has the shape the learner runs it with and finite weights: any
    /// other would make the robot read out of its weights. The error names the network.
    pub fn validate(&self) -> Result<(), String> {
        let s = self;
        mlp_shape(&s.light.net, 8, 4).map_err(|e| format!("light: {e}"))?;
        mlp_shape(&s.distance, 8, 1).map_err(|e| format!("distance: {e}"))?;
        if s.turns.nets.is_empty() {
            return Err("turns: no networks".into());
        }
        for (k, n) in s.turns.nets.iter().enumerate() {
            let shape = n.shape;
            if shape.inputs != TURN_INPUTS || shape.outputs != TURN_CLASSES || shape.hidden == 0 {
                return Err(format!(
                    "turns.nets[{k}]: shape {} -> {} -> {}, expected {TURN_INPUTS} inputs \
                     and {TURN_CLASSES} outputs",
                    shape.inputs, shape.hidden, shape.outputs
                ));
            }
            if n.params.len() != shape.parameters() || n.params.iter().any(|w| !w.is_finite()) {
                return Err(format!(
                    "turns.nets[{k}]: {} weights, expected {} finite ones",
                    n.params.len(),
                    shape.parameters()
                ));
            }
        }
        Ok(())
    }
}

/// Whether `net` maps `inputs` to `outputs` through layers that fit each other, every weight
/// finite.
fn mlp_shape(net: &Mlp, inputs: usize, outputs: usize) -> Result<(), String> {
    let mut width = inputs;
    for (k, layer) in net.layers.iter().enumerate() {
        if layer.inp != width || layer.out == 0 || layer.w.len() != layer.out * (layer.inp + 1) {
            return Err(format!(
                "layer {k} does not fit: {} inputs, {} outputs, {} weights after a layer of {width}",
                layer.inp,
                layer.out,
                layer.w.len()
            ));
        }
        if layer.w.iter().any(|w| !w.is_finite()) {
            return Err(format!(
                "layer {k} has a weight that is not a finite number"
            ));
        }
        width = layer.out;
    }
    if net.layers.is_empty() || width != outputs {
        return Err(format!("{width} outputs, expected {outputs}"));
    }
    Ok(())
}
