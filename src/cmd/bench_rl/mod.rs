//! `tth bench-rl`: the hidden-state benchmarks (McCallum's cheese maze, Bakker's T-maze, the
//! Tiger problem), several seeded runs of the TTH Q-learner and of the windowed tabular
//! baseline (windows 1 to 3) in one run: environment steps until each greedy policy is
//! optimal, tested exactly after every trial. The flags make a
//! [`tth::run::bench_rl::BenchRequest`], the library's [`run_bench`] runs it, [`render`]
//! shows it and gives the verdict.

mod render;
mod request;

pub use request::BenchRlArgs;

use crate::bar::Bar;
use crate::cmd::{CliError, Format};
use tth::fsio::write_atomic;
use tth::run::bench_rl::run_bench;

pub fn run(args: BenchRlArgs) -> Result<(), CliError> {
    let (request, json) = request::request(args)?;
    let bar = Bar::new("{bar:30} {pos}/{len} runs  {msg}", false);
    let report = run_bench(&request, &mut |p| bar.show(p))?;
    drop(bar);
    out!("{}", render::render_bench(&report, Format::Text)?);
    if let Some(path) = &json {
        write_atomic(
            path,
            render::render_bench(&report, Format::Json)?.as_bytes(),
        )?;
    }
    render::verdict(&report)
}
