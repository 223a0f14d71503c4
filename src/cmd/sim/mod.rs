//! `tth sim`: the teacher drives the optimal path of a maze; the learner follows with its own
//! trained senses and the command prints the significant events it perceived. The flags make
//! a [`request::SimRequest`], [`run::run_sim`] does the work, [`render::render_sim`] shows it.

mod render;
mod request;
mod run;

pub use request::SimArgs;

use crate::cmd::{CliError, Format};
use crate::fsio::write_atomic;

pub fn run(args: SimArgs) -> Result<(), CliError> {
    let request = request::SimRequest::new(args)?;
    let outcome = run::run_sim(&request)?;
    out!("{}", render::render_sim(&outcome, Format::Text)?);
    if let Some(path) = &request.json {
        write_atomic(path, render::render_sim(&outcome, Format::Json)?.as_bytes())?;
    }
    if let Some(path) = &request.svg {
        write_atomic(path, render::render_sim(&outcome, Format::Svg)?.as_bytes())?;
    }
    Ok(())
}
