//! `tth perception`: trains the learner's senses (light classifier, distance estimator, turn
//! detector) on simulated readings from generated mazes and saves them. The senses built into
//! `tth sim` and `tth paper` are `data/perception/ksim-seed1.json`, made by
//! `tth perception --seed 1 --out data/perception/ksim-seed1.json`. The flags make a
//! [`PerceptionRequest`] (every flag is valid as clap parses it), the library's
//! [`run_perception`] does the work, [`render_perception`] shows it.

use super::{CliError, Format};
use clap::Args;
use std::path::PathBuf;
use tth::fsio::write_atomic;
use tth::run::perception::{PerceptionRequest, run_perception};
use tth_khepera::senses::SavedSenses;

#[derive(Debug, Args)]
pub struct PerceptionArgs {
    /// Seeds the training data and the networks' initial weights.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Writes the trained senses (JSON) to this file.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

/// The trained senses as the saved file (JSON), or their scores on held-out data (text).
fn render_perception(saved: &SavedSenses, format: Format) -> Result<String, CliError> {
    let r = &saved.report;
    match format {
        Format::Json => Ok(saved.to_json()),
        Format::Text => Ok(format!(
            "senses trained with seed {} ({} preset), on held-out data: light {:.1} %, distance \
             error mean {:.1} mm (max {:.1}), turns {} of {} detected, {} false\n",
            saved.seed,
            saved.preset,
            100.0 * r.light_accuracy,
            r.distance_mean_error_mm,
            r.distance_max_error_mm,
            (r.turn_recall * r.departures as f64).round(),
            r.departures,
            r.false_detections
        )),
        Format::Svg => Err(CliError::Failure("senses have no picture".into())),
    }
}

pub fn run(args: PerceptionArgs) -> Result<(), CliError> {
    let request = PerceptionRequest { seed: args.seed };
    let saved = run_perception(&request, &mut |_| {})?;
    write_atomic(
        &args.out,
        render_perception(&saved, Format::Json)?.as_bytes(),
    )?;
    out!("{}", render_perception(&saved, Format::Text)?);
    Ok(())
}
