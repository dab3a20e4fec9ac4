//! Many cases at once: in parallel, results in input order whatever the thread count.

use std::collections::VecDeque;
use std::ops::Range;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::OnceLock;

use rayon::iter::{ParallelBridge, ParallelIterator};

use crate::lanes::lockstep::{can_run_together, simulate_lockstep_until, LANES, WIDE_LANES};
use crate::ode::Stop;
use crate::simulate::{simulate_until, Case, Outcome};
use crate::Error;

/// Where a sweep's cases come from: a slice held in memory, or a study that builds each case when
/// the sweep reaches it, so that a sweep of a million cases holds only those in flight.
pub trait CaseSource: Sync {
    /// How many cases there are.
    fn count(&self) -> usize;
    /// Case `i` (`i < count()`), in sweep order.
    fn case(&self, i: usize) -> Case;
}

impl CaseSource for [Case] {
    fn count(&self) -> usize {
        self.len()
    }

    fn case(&self, i: usize) -> Case {
        self[i].clone()
    }
}

impl CaseSource for Vec<Case> {
    fn count(&self) -> usize {
        self.len()
    }

    fn case(&self, i: usize) -> Case {
        self[i].clone()
    }
}

/// Simulates every case in parallel on the current rayon pool. Result `i` belongs to case `i`; each
/// case is computed by the same sequential code whichever thread takes it, so the numbers are
/// bit-identical for any thread count. A failing case fails alone.
pub fn run_all(cases: &[Case]) -> Vec<Result<Outcome, Error>> {
    run_controlled(cases, &Control::new(), |_, _| {})
        .into_iter()
        .map(|r| r.expect("an uncancelled sweep runs every case"))
        .collect()
}

/// A unit of work: neighbouring cases simulated together, and their indices.
struct Unit {
    first: usize,
    cases: Vec<Case>,
}

impl Unit {
    fn range(&self) -> Range<usize> {
        self.first..self.first + self.cases.len()
    }
}

/// The sweep cut into units of work, in order, building each case only when its unit is formed:
/// runs of [`WIDE_LANES`] or [`LANES`] neighbouring cases that differ only in the battery's
/// position go together ([`simulate_lockstep`]), every other case alone. The cut depends on the
/// cases only, and a group's outcomes are its cases' own, so neither the grouping nor the thread
/// count changes a number.
struct Units<'a, S: CaseSource + ?Sized> {
    source: &'a S,
    /// Index of the first case of `ahead`.
    next: usize,
    /// Cases built but not yet handed out (at most [`WIDE_LANES`]).
    ahead: VecDeque<Case>,
}

impl<'a, S: CaseSource + ?Sized> Units<'a, S> {
    fn new(source: &'a S) -> Self {
        Self {
            source,
            next: 0,
            ahead: VecDeque::with_capacity(WIDE_LANES),
        }
    }
}

impl<S: CaseSource + ?Sized> Iterator for Units<'_, S> {
    type Item = Unit;

    fn next(&mut self) -> Option<Unit> {
        let count = self.source.count();
        while self.ahead.len() < WIDE_LANES && self.next + self.ahead.len() < count {
            let i = self.next + self.ahead.len();
            self.ahead.push_back(self.source.case(i));
        }
        let first = self.ahead.front()?;
        // Equality up to the battery is an equivalence, so the run from `first` is contiguous.
        let run = 1 + self
            .ahead
            .iter()
            .skip(1)
            .take_while(|c| can_run_together(first, c))
            .count();
        let take = match run {
            WIDE_LANES => WIDE_LANES,
            r if r >= LANES => LANES,
            _ => 1,
        };
        let unit = Unit {
            first: self.next,
            cases: self.ahead.drain(..take).collect(),
        };
        self.next += take;
        Some(unit)
    }
}

/// Progress and cancellation shared between a running sweep and whoever watches it.
#[derive(Debug, Default)]
pub struct Control {
    done: AtomicUsize,
    cancelled: AtomicBool,
}

impl Control {
    /// A fresh control: nothing done, not cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// Cases finished so far.
    pub fn done(&self) -> usize {
        self.done.load(Ordering::Relaxed)
    }

    /// Asks the sweep to start no further case; the cases running stop within a few milliseconds
    /// with [`Error::Stopped`].
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }

    /// The stop request a cancel makes, for integrations outside a sweep (a refinement, say).
    pub fn stop(&self) -> Stop<'_> {
        Stop::on(&self.cancelled)
    }

    /// Whether [`Control::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }
}

/// As [`run_all`], counting finished cases in `control` and starting no case once it is cancelled:
/// entry `i` is `None` for a case that never ran. `on_done(i, &result)` is called from the worker
/// as soon as case `i` finishes (to checkpoint it, say).
pub fn run_controlled<S: CaseSource + ?Sized>(
    cases: &S,
    control: &Control,
    on_done: impl Fn(usize, &Result<Outcome, Error>) + Sync,
) -> Vec<Option<Result<Outcome, Error>>> {
    let slots: Vec<OnceLock<Result<Outcome, Error>>> =
        (0..cases.count()).map(|_| OnceLock::new()).collect();
    for_each_controlled(cases, control, |i, outcome| {
        on_done(i, &outcome);
        // Each case finishes once, so its slot is always free.
        let _ = slots[i].set(outcome);
    });
    slots.into_iter().map(OnceLock::into_inner).collect()
}

/// As [`run_controlled`], handing each outcome to `on_done(i, result)` and keeping none, building
/// each case only when the sweep reaches it: a caller that streams the outcomes away holds no
/// memory per case.
///
/// Units of work start in case order (the workers take them one at a time from one cursor), and a
/// cancelled sweep starts none after the cancel, while the units already running end within a few
/// milliseconds, their cases [`Error::Stopped`] where the cancel caught them mid-road: the cases
/// reported when it returns are always the first `control.done()` ones, and those up to the first
/// stopped one rode to the end.
pub fn for_each_controlled<S: CaseSource + ?Sized>(
    cases: &S,
    control: &Control,
    on_done: impl Fn(usize, Result<Outcome, Error>) + Sync,
) {
    let mut units = Units::new(cases);
    // Checked under the cursor's lock, so no unit is taken after the cancel.
    let pending = std::iter::from_fn(move || {
        if control.is_cancelled() {
            None
        } else {
            units.next()
        }
    });
    pending.par_bridge().for_each(|unit| {
        let stop = control.stop();
        let outcomes = if unit.cases.len() > 1 {
            simulate_lockstep_until(&unit.cases, stop)
        } else {
            vec![simulate_until(&unit.cases[0], stop, |_| {})]
        };
        for (i, outcome) in unit.range().zip(outcomes) {
            on_done(i, outcome);
        }
        control.done.fetch_add(unit.cases.len(), Ordering::Relaxed);
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::simulate;

    #[test]
    fn neighbours_that_differ_only_in_the_battery_are_grouped_by_eight_or_four() {
        let mut cases = vec![Case::default(); 25];
        for (i, c) in cases.iter_mut().enumerate() {
            c.vehicle.battery.position_m = 0.1 * i as f64;
            c.speed_kmh = if i < 11 { 60.0 } else { 90.0 };
        }
        cases[5].speed_kmh = 30.0;
        let units: Vec<Range<usize>> = Units::new(&cases[..]).map(|u| u.range()).collect();
        assert_eq!(
            units,
            vec![
                0..4,
                4..5,
                5..6,
                6..10,
                10..11,
                11..19,
                19..23,
                23..24,
                24..25
            ]
        );
        let outcomes = run_all(&cases);
        for (case, outcome) in cases.iter().zip(&outcomes) {
            assert_eq!(outcome, &simulate(case));
        }
    }

    #[test]
    fn a_cancelled_sweep_runs_no_case_and_counts_none() {
        let cases = vec![Case::default(); 3];
        let control = Control::new();
        control.cancel();
        let out = run_controlled(&cases, &control, |_, _| {});
        assert!(out.iter().all(Option::is_none));
        assert_eq!(control.done(), 0);
    }

    /// A source that builds each case on demand and counts how often it was asked.
    struct Built {
        count: usize,
        asked: AtomicUsize,
    }

    impl CaseSource for Built {
        fn count(&self) -> usize {
            self.count
        }

        fn case(&self, i: usize) -> Case {
            self.asked.fetch_add(1, Ordering::Relaxed);
            let mut case = Case::default();
            case.road = crate::Road::Sine(crate::SineRoad {
                length_m: 2.0,
                ..Default::default()
            });
            // Every fifth case changes the speed: runs of five, cut into a four and a one.
            case.speed_kmh = 40.0 + (i / 5) as f64;
            case.vehicle.battery.position_m = 0.1 * (i % 5) as f64;
            case
        }
    }

    #[test]
    fn a_sweep_builds_each_case_once_and_a_cancel_leaves_the_first_cases_done() {
        let source = Built {
            count: 60,
            asked: AtomicUsize::new(0),
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let control = Control::new();
        let done: std::sync::Mutex<Vec<(usize, bool)>> = std::sync::Mutex::new(Vec::new());
        pool.install(|| {
            for_each_controlled(&source, &control, |i, outcome| {
                // A case either rides to the end or, running at the cancel, is stopped.
                let ok = match outcome {
                    Ok(_) => true,
                    Err(e) => {
                        assert!(matches!(e, Error::Stopped { .. }), "{e}");
                        false
                    }
                };
                // A later case reported before the cancel waits for it (units start in case
                // order, so case 17's unit is already riding on another worker): otherwise a
                // worker that raced ahead while the one riding case 17 was starved — by other
                // tests, on a loaded machine — could finish the whole sweep before the cancel.
                let waited = std::time::Instant::now();
                while i > 17
                    && !control.is_cancelled()
                    && waited.elapsed() < std::time::Duration::from_secs(30)
                {
                    std::thread::sleep(std::time::Duration::from_millis(1));
                }
                done.lock().unwrap().push((i, ok));
                if i == 17 {
                    control.cancel();
                }
            })
        });
        let mut done = done.into_inner().unwrap();
        done.sort_unstable();
        // Every case up to the cancel was reported, for units start in case order (a unit that
        // started before the cancel but ran slower — its worker starved by other tests, say — may
        // have been stopped mid-road, so which of them rode to the end depends on the timing);
        // the cancel's own case had finished; and not every case started.
        assert!(
            done.len() >= 18 && done.len() < 60,
            "{} reported",
            done.len()
        );
        assert!(done[17].1, "case 17, whose report cancelled, was stopped");
        let reported: Vec<usize> = done.iter().map(|&(i, _)| i).collect();
        assert_eq!(reported, (0..done.len()).collect::<Vec<_>>());
        assert_eq!(control.done(), done.len());
        // Built once each, and none beyond the units started plus one unit's look-ahead.
        let asked = source.asked.load(Ordering::Relaxed);
        assert!(
            asked >= done.len() && asked <= done.len() + WIDE_LANES,
            "{asked} built"
        );
    }
}
