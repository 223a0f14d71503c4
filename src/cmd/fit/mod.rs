//! `tth fit --data FILE`: trains a TTH on the user's sequences and reports what happened.
//! `--save`/`--resume` checkpoint the whole run, so that training k epochs, saving, resuming
//! and training N-k more gives the same network and report as N epochs straight; `--prune`
//! removes negligible units after training; `--export-json` and `--svg` describe the network.
//! The flags make a [`tth::run::fit::FitRequest`], the library's [`run_fit`] trains,
//! [`render::render_fit`] shows the outcome.

mod render;
mod request;

pub use request::FitArgs;

use crate::cmd::{CliError, Format};
use tth::ckptfile::save_checkpoint;
use tth::fsio::write_atomic;
use tth::run::fit::run_fit;

pub fn run(args: FitArgs) -> Result<(), CliError> {
    let (request, outputs) = request::request(args)?;
    let outcome = run_fit(&request, &mut |_| {})?;
    let paper_names = request.paper_names;
    out!(
        "{}",
        render::render_fit(&outcome, Format::Text, paper_names)?
    );
    for note in render::notes(&outcome) {
        note!("{note}");
    }
    if let Some(path) = &outputs.save {
        save_checkpoint(path, &outcome.checkpoint)?;
    }
    if let Some(path) = &outputs.export_json {
        write_atomic(path, render::network_json(&outcome)?.as_bytes())?;
    }
    if let Some(path) = &outputs.svg {
        let svg = render::render_fit(&outcome, Format::Svg, paper_names)?;
        write_atomic(path, svg.as_bytes())?;
    }
    if let Some(path) = &outputs.json {
        let json = render::render_fit(&outcome, Format::Json, paper_names)?;
        write_atomic(path, json.as_bytes())?;
    }
    Ok(())
}
