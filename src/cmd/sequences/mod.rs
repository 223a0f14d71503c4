//! `tth sequences`: Ring's benchmark sequences, several seeded runs of the TTH and of an Elman
//! baseline under the published protocol, printed beside the published figures. The flags make
//! a [`tth::run::sequences::SequencesRequest`], the library's [`run_sequences`] runs it,
//! [`render`] shows it.

mod render;
mod request;

pub use request::SequencesArgs;

use crate::bar::Bar;
use crate::cmd::{CliError, Format};
use tth::fsio::write_atomic;
use tth::run::sequences::run_sequences;

pub fn run(args: SequencesArgs) -> Result<(), CliError> {
    let (request, json) = request::request(args)?;
    let bar = Bar::new("{bar:30} {pos}/{len} runs  {msg}", false);
    let report = run_sequences(&request, &mut |p| bar.show(p))?;
    drop(bar);
    let (title, task) = (&request.plan.title, request.task);
    out!(
        "{}",
        render::render_sequences(&report, title, task, Format::Text)?
    );
    for note in render::notes(&report) {
        note!("{note}");
    }
    if let Some(path) = &json {
        let json = render::render_sequences(&report, title, task, Format::Json)?;
        write_atomic(path, json.as_bytes())?;
    }
    Ok(())
}
