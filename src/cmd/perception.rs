//! `tth perception`: trains the learner's senses (light classifier, distance estimator, turn
//! detector) on simulated readings from generated mazes and saves them. The senses built into
//! `tth sim` and `tth paper` are `data/perception/ksim-seed1.json`, made by
//! `tth perception --seed 1 --out data/perception/ksim-seed1.json`.

use super::CliError;
use crate::fsio::write_atomic;
use clap::Args;
use std::path::PathBuf;
use tth_khepera::SimConfig;
use tth_khepera::training::train_saved;

#[derive(Debug, Args)]
pub struct PerceptionArgs {
    /// Seeds the training data and the networks' initial weights.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Writes the trained senses (JSON) to this file.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

pub fn run(args: PerceptionArgs) -> Result<(), CliError> {
    let saved = train_saved(args.seed, &SimConfig::with_noise(true));
    write_atomic(&args.out, saved.to_json().as_bytes())?;
    let r = &saved.report;
    outln!(
        "senses trained with seed {} ({} preset), on held-out data: light {:.1} %, distance \
         error mean {:.1} mm (max {:.1}), turns {} of {} detected, {} false",
        saved.seed,
        saved.preset,
        100.0 * r.light_accuracy,
        r.distance_mean_error_mm,
        r.distance_max_error_mm,
        (r.turn_recall * r.departures as f64).round(),
        r.departures,
        r.false_detections
    );
    Ok(())
}
