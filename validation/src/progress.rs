//! The one progress bar of long runs (the critical sweep, the validation suite): on stderr
//! when it is a terminal, with the time elapsed and left; hidden otherwise (pipes, CI), so
//! that nothing it draws reaches an output that is read.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

/// A bar over `total` units of work (0 when the total is set later), labelled by its message.
pub fn progress_bar(total: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    if let Ok(style) = ProgressStyle::with_template(
        "{msg:18} [{bar:30}] {percent:>3}%  {elapsed} elapsed, {eta} left",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}
