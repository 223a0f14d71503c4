//! `tth sim`: the teacher drives the optimal path of a maze; the learner follows with its own
//! trained senses and the command prints the significant events it perceived. The flags make
//! a [`tth::run::sim::SimRequest`], the library's [`run_sim`] does the work,
//! [`render::render_sim`] shows it.

mod render;
mod request;

pub use request::SimArgs;

use crate::cmd::{CliError, Format};
use tth::fsio::write_atomic;
use tth::run::sim::run_sim;

pub fn run(args: SimArgs) -> Result<(), CliError> {
    let (request, outputs) = request::request(args)?;
    let outcome = run_sim(&request, &mut |_| {})?;
    out!("{}", render::render_sim(&outcome, Format::Text)?);
    if let Some(path) = &outputs.json {
        write_atomic(path, render::render_sim(&outcome, Format::Json)?.as_bytes())?;
    }
    if let Some(path) = &outputs.svg {
        write_atomic(path, render::render_sim(&outcome, Format::Svg)?.as_bytes())?;
    }
    Ok(())
}
