//! The terminal's progress bar: it shows the [`Progress`] a run reports on standard error
//! (indicatif hides it when standard error is not a terminal, so files and pipes see none).

use indicatif::{ProgressBar, ProgressStyle};
use std::time::Duration;
use tth::Progress;

/// A progress bar in a command's style; cleared when dropped.
pub struct Bar(ProgressBar);

impl Bar {
    /// A bar drawn by the indicatif `template` (`{pos}`, `{len}`, `{msg}`, ...); `ticking`
    /// redraws it on its own (for runs whose steps take long).
    pub fn new(template: &str, ticking: bool) -> Self {
        let bar = ProgressBar::new(0);
        bar.set_style(
            ProgressStyle::with_template(template)
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        if ticking {
            bar.enable_steady_tick(Duration::from_millis(120));
        }
        Bar(bar)
    }

    /// Shows one report.
    pub fn show(&self, p: Progress) {
        self.0.set_length(p.total);
        self.0.set_position(p.done);
        self.0.set_message(p.message);
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        self.0.finish_and_clear();
    }
}
