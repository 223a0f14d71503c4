//! `tth maze`: generated maze files (`generate`, a kind, a number of events, a seed and
//! optionally a change, or a lifelong sequence of changes) and the facts of any maze file
//! (`check`: size, start, goal, lamps, and the significant events of the optimal path the
//! teacher drives); of several files, whether one network on the events can solve them all.
//! The flags make a [`request::MazeRequest`]; the library's [`tth::run::maze`] generates or
//! reads; [`render`] writes the files and the facts.

mod render;
mod request;

pub use request::MazeArgs;

use crate::cmd::{CliError, Format};
use request::MazeRequest;
use tth::fsio::{Files, write_atomic};
use tth::run::maze::{run_check, run_generate, run_lifelong};

pub fn run(args: MazeArgs) -> Result<(), CliError> {
    match request::request(args)? {
        MazeRequest::Generate { request, out } => {
            let text = render::maze_file(&request, &run_generate(&request, &mut |_| {})?);
            match &out {
                Some(path) => write_atomic(path, text.as_bytes()),
                None => {
                    out!("{text}");
                    Ok(())
                }
            }
        }
        MazeRequest::Lifelong {
            request,
            tasks,
            dir,
        } => {
            // Every task generated and checked before the first file is written.
            let seq = run_lifelong(&request, tasks, &mut |_| {})?;
            let files = render::lifelong_files(&request, tasks, &seq);
            let names: Vec<String> = files.iter().map(|(name, _)| name.clone()).collect();
            Files::default()
                .write_in("--out", Some(&dir), &names)
                .check()?;
            std::fs::create_dir_all(&dir).map_err(|e| {
                CliError::Failure(format!(
                    "{}: cannot create the directory: {e}",
                    dir.display()
                ))
            })?;
            for (name, text) in files {
                write_atomic(&dir.join(&name), text.as_bytes())?;
                outln!("{}", dir.join(name).display());
            }
            Ok(())
        }
        MazeRequest::Check { request, json } => {
            let outcome = run_check(&request, &mut |_| {})?;
            out!("{}", render::render_check(&outcome, Format::Text)?);
            if let Some(path) = &json {
                write_atomic(
                    path,
                    render::render_check(&outcome, Format::Json)?.as_bytes(),
                )?;
            }
            Ok(())
        }
    }
}
