//! `history.csv` streamed to disk as the single case rides (memory does not grow with the road),
//! and a copy thinned in time kept for `history.svg`.

use std::fmt::Write as _;
use std::io;
use std::path::Path;

use halfcar_core::model::dof;
use halfcar_core::ode::Stop;
use halfcar_core::simulate::Sample;
use halfcar_core::History;
use halfcar_study::sweep::{single_observed, Finished};
use halfcar_study::table::{history_columns, sample_row};
use halfcar_study::Study;

use crate::output::write::Staged;

/// About how many points of the ride the figure keeps.
pub const FIGURE_POINTS: usize = 4000;

/// Rides the single case of `study`, writing every output point to `dir/history.csv` as it comes
/// (atomically: the file appears complete, or not at all). Returns the case's row and, when it did
/// not fail, the thinned history for the figure; `None` (and no file) when `stop` ended it.
pub fn ride_and_write(
    dir: &Path,
    study: &Study,
    stop: Stop<'_>,
) -> io::Result<Option<(Finished, Option<History>)>> {
    let mut staged = Staged::new(&dir.join("history.csv"))?;
    let mut writer = csv::Writer::from_writer(staged.writer());
    writer.write_record(history_columns())?;
    let case = study.first_case();
    let every_s = case.road.length_m() / case.speed_m_s() / FIGURE_POINTS as f64;
    let mut thinned = History::default();
    let mut next_kept = 0.0;
    let mut written = Ok(());
    let mut text = String::new();
    let finished = single_observed(study, stop, |sample: &Sample| {
        if written.is_ok() {
            written = write_sample(&mut writer, sample, &mut text);
        }
        if sample.t >= next_kept {
            next_kept = sample.t + every_s;
            thinned.t.push(sample.t);
            thinned.states.push(*sample.state);
            thinned.accelerations.push(
                sample
                    .derivative
                    .fixed_rows::<7>(dof::VELOCITY)
                    .into_owned(),
            );
            thinned.road.push(sample.road());
        }
    });
    written?;
    writer.flush()?;
    drop(writer);
    Ok(match finished {
        // Stopped mid-road: the staged file is dropped with its rows.
        None => None,
        Some(f) if f.failure.is_some() => Some((f, None)),
        Some(f) => {
            staged.commit()?;
            Some((f, Some(thinned)))
        }
    })
}

/// One row, each number in its shortest exact form as every other table writes it.
fn write_sample<W: io::Write>(
    writer: &mut csv::Writer<W>,
    sample: &Sample,
    text: &mut String,
) -> io::Result<()> {
    for x in sample_row(sample) {
        text.clear();
        let _ = write!(text, "{x}");
        writer.write_field(&*text)?;
    }
    writer.write_record(None::<&[u8]>)?;
    Ok(())
}
