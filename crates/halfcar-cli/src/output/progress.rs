//! The progress bar of a sweep, on a terminal only.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

/// A bar over `cases` cases, or nothing when `quiet`, when standard error is not a terminal, or
/// for a single case.
pub fn bar(cases: usize, quiet: bool) -> Option<ProgressBar> {
    (!quiet && std::io::stderr().is_terminal() && cases > 1).then(|| {
        let bar = ProgressBar::new(cases as u64);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} cases  {per_sec}  ETA {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    })
}
