//! The searches: Brent's method for one objective of one variable, Nelder–Mead (argmin) for one
//! objective of several, NSGA-II (moors) for several objectives. Each works in the unit box — a
//! variable's `min` at 0, its `max` at 1 — and asks for designs in batches, every batch one
//! parallel sweep of the designs' duty cycles; every design is remembered ([`Memo`]).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use argmin::core::{CostFunction, Executor};
use argmin::solver::neldermead::NelderMead;
use halfcar_core::brent::{minimize_bracketed, minimize_from_edge};
use halfcar_core::sweep::Control;
use halfcar_study::Study;
use moors::{
    AdaptiveController, AlgorithmContext, CloseDuplicatesCleaner, ConstraintsFn, ControlSignal,
    GaussianMutation, Nsga2Builder, Population, RandomSamplingFloat, SimulatedBinaryCrossover,
};
use ndarray::{Array2, Ix2};

use crate::evaluate::{evaluate, Evaluated};
use crate::memo::Memo;
use crate::pareto::front;
use crate::settings::{DesignSettings, SearchMethod};

/// What the search minimises for a design that did not ride (a case failed): worse than any ride.
const FAILED_FITNESS: f64 = 1e9;
/// How much a broken constraint costs a design's fitness, per unit of relative violation: enough
/// that the search leaves it, not so much that the objectives stop guiding it.
const PENALTY: f64 = 10.0;
/// Brent's tolerance, as a share of the variable's range.
const BRENT_TOLERANCE: f64 = 1e-4;
/// The most designs Brent's method adds to its scan.
const BRENT_EVALUATIONS: usize = 40;

/// The outcome of a search.
#[derive(Clone, Debug)]
pub struct Optimized {
    /// Every design evaluated, in the order first evaluated.
    pub memo: Memo,
    /// The indices into `memo.designs()` of the result: the feasible Pareto front, or for one
    /// objective the single best feasible design (empty where none is feasible).
    pub best: Vec<usize>,
    /// Which search ran: `brent`, `nelder-mead` or `nsga2`.
    pub method: SearchMethod,
    /// Whether `control` was cancelled before the search ended (its result is then partial).
    pub stopped: bool,
}

/// The method a study's design runs: `design.method`, or by default Brent's method for one
/// objective of one variable, Nelder–Mead for one of several, NSGA-II for several objectives.
pub fn method(settings: &DesignSettings) -> SearchMethod {
    if let Some(method) = settings.method {
        return method;
    }
    match (settings.objectives.len(), settings.variables.len()) {
        (1, 1) => SearchMethod::Brent,
        (1, _) => SearchMethod::NelderMead,
        _ => SearchMethod::Nsga2,
    }
}

/// Searches `study`'s `design` from `memo` (empty, or the designs of an interrupted search to
/// replay), on the current rayon pool; `on_case` is called as each ridden case finishes, and
/// `on_step` with every design so far after each step that rode new ones (to checkpoint). Once
/// `control` is cancelled no design is added and the search ends, `stopped`.
pub fn optimize(
    study: &Study,
    settings: &DesignSettings,
    memo: Memo,
    control: &Control,
    on_case: &(dyn Fn() + Sync),
    on_step: &(dyn Fn(&Memo) + Sync),
) -> Optimized {
    optimize_with(study, settings, memo, control, on_case, on_step, None)
}

/// Rides a batch of designs elsewhere (on a cluster, say): given the designs and the search step,
/// what [`evaluate`] would give for each, `None` for one left unridden.
pub type ExternalEvaluator<'a> = &'a (dyn Fn(&[Vec<f64>], usize) -> Vec<Option<Evaluated>> + Sync);

/// As [`optimize`], each batch of new designs ridden by `external` where given (the search, and so
/// its result, is the same: each design's numbers are).
pub fn optimize_with(
    study: &Study,
    settings: &DesignSettings,
    memo: Memo,
    control: &Control,
    on_case: &(dyn Fn() + Sync),
    on_step: &(dyn Fn(&Memo) + Sync),
    external: Option<ExternalEvaluator<'_>>,
) -> Optimized {
    let batches = Batches {
        external,
        study,
        settings,
        memo: Mutex::new(memo),
        control,
        on_case,
        on_step,
        step: AtomicUsize::new(0),
        stopped: Arc::new(AtomicBool::new(false)),
    };
    let method = method(settings);
    match method {
        SearchMethod::Brent => brent(&batches),
        SearchMethod::NelderMead => nelder_mead(&batches),
        SearchMethod::Nsga2 => nsga2(&batches),
    }
    let stopped = control.is_cancelled() || batches.stopped.load(Ordering::Relaxed);
    let memo = batches.memo.into_inner().unwrap_or_else(|p| p.into_inner());
    let best = if settings.objectives.len() == 1 {
        best_single(memo.designs()).into_iter().collect()
    } else {
        // Along the front, by the first objective.
        let mut on_front = front(memo.designs());
        let first = |i: usize| memo.designs()[i].objectives[0].unwrap_or(f64::INFINITY);
        on_front.sort_by(|&a, &b| first(a).total_cmp(&first(b)).then(a.cmp(&b)));
        on_front
    };
    Optimized {
        memo,
        best,
        method,
        stopped,
    }
}

/// The feasible design of least objective; of equals the first evaluated.
fn best_single(designs: &[Evaluated]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, d) in designs.iter().enumerate() {
        if let (true, Some(f)) = (d.feasible, d.objectives[0]) {
            if best.is_none_or(|(_, b)| f < b) {
                best = Some((i, f));
            }
        }
    }
    best.map(|(i, _)| i)
}

/// Designs asked for in batches, answered from the memo or ridden.
struct Batches<'a> {
    study: &'a Study,
    settings: &'a DesignSettings,
    memo: Mutex<Memo>,
    control: &'a Control,
    on_case: &'a (dyn Fn() + Sync),
    on_step: &'a (dyn Fn(&Memo) + Sync),
    /// Where batches ride when not here.
    external: Option<ExternalEvaluator<'a>>,
    /// The search step the next batch belongs to.
    step: AtomicUsize,
    /// Set once a batch could not be answered in full (the control was cancelled).
    stopped: Arc<AtomicBool>,
}

impl Batches<'_> {
    /// The variables' values of unit-box point `unit`.
    fn values(&self, unit: &[f64]) -> Vec<f64> {
        self.settings
            .variables
            .iter()
            .zip(unit)
            .map(|(v, &u)| v.at(u))
            .collect()
    }

    /// The designs at `units` (unit-box points), one search step: those not remembered ridden in
    /// one sweep. `None` for a design left unridden by a cancel.
    fn ask(&self, units: &[Vec<f64>]) -> Vec<Option<Evaluated>> {
        let step = self.step.fetch_add(1, Ordering::Relaxed);
        let designs: Vec<Vec<f64>> = units.iter().map(|u| self.values(u)).collect();
        let mut missing: Vec<Vec<f64>> = Vec::new();
        {
            let memo = self.memo.lock().unwrap_or_else(|p| p.into_inner());
            let mut asked = std::collections::HashSet::new();
            for d in &designs {
                if memo.get(d).is_none() && asked.insert(crate::memo::key(d)) {
                    missing.push(d.clone());
                }
            }
        }
        if !missing.is_empty() && !self.control.is_cancelled() {
            let ridden = match self.external {
                Some(external) => external(&missing, step),
                None => evaluate(
                    self.study,
                    self.settings,
                    &missing,
                    step,
                    self.control,
                    self.on_case,
                ),
            };
            let mut memo = self.memo.lock().unwrap_or_else(|p| p.into_inner());
            for e in ridden.into_iter().flatten() {
                memo.insert(e);
            }
            (self.on_step)(&memo);
        }
        let memo = self.memo.lock().unwrap_or_else(|p| p.into_inner());
        let answers: Vec<Option<Evaluated>> =
            designs.iter().map(|d| memo.get(d).cloned()).collect();
        if answers.iter().any(Option::is_none) {
            self.stopped.store(true, Ordering::Relaxed);
        }
        answers
    }

    /// Relative violation of each constraint by `e` (≤ 0 where it holds; 1 for a design that did
    /// not ride).
    fn violations(&self, e: &Evaluated) -> Vec<f64> {
        self.settings
            .constraints
            .iter()
            .zip(&e.constraints)
            .map(|(c, v)| match v {
                Some(v) => {
                    let limit = match c.bound {
                        crate::settings::Bound::Max(x) | crate::settings::Bound::Min(x) => x,
                    };
                    c.violation(*v) / limit.abs().max(f64::MIN_POSITIVE)
                }
                None => 1.0,
            })
            .collect()
    }

    /// What the search minimises for objective `j` of `e`: the objective, raised by the broken
    /// constraints; [`FAILED_FITNESS`] for a design that did not ride or was not ridden.
    fn fitness(&self, e: Option<&Evaluated>, j: usize) -> f64 {
        let Some(e) = e else {
            return FAILED_FITNESS;
        };
        let Some(f) = e.objectives[j] else {
            return FAILED_FITNESS;
        };
        let broken: f64 = self.violations(e).iter().map(|v| v.max(0.0)).sum();
        f + PENALTY * broken * (1.0 + f.abs())
    }
}

fn brent(batches: &Batches<'_>) {
    let n = batches.settings.scan_points;
    let units: Vec<Vec<f64>> = (0..n).map(|k| vec![k as f64 / (n - 1) as f64]).collect();
    let scanned = batches.ask(&units);
    if batches.stopped.load(Ordering::Relaxed) {
        return;
    }
    let values: Vec<f64> = scanned
        .iter()
        .map(|e| batches.fitness(e.as_ref(), 0))
        .collect();
    let best = (0..n)
        .min_by(|&a, &b| values[a].total_cmp(&values[b]))
        .expect("a scan has three points or more");
    let f = |u: f64| -> Option<f64> {
        let e = batches.ask(&[vec![u]]).pop().flatten()?;
        Some(batches.fitness(Some(&e), 0))
    };
    let point = |i: usize| (units[i][0], values[i]);
    if best == 0 || best == n - 1 {
        let other = if best == 0 { 1 } else { n - 2 };
        minimize_from_edge(
            f,
            point(best),
            point(other),
            BRENT_TOLERANCE,
            BRENT_EVALUATIONS,
        );
    } else {
        minimize_bracketed(
            f,
            point(best - 1),
            point(best),
            point(best + 1),
            BRENT_TOLERANCE,
            BRENT_EVALUATIONS,
        );
    }
}

/// Nelder–Mead's cost: a design's penalised objective at the unit-box point, clamped into the box.
struct UnitCost<'b, 'a> {
    batches: &'b Batches<'a>,
}

impl CostFunction for UnitCost<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, unit: &Self::Param) -> Result<f64, argmin::core::Error> {
        let clamped: Vec<f64> = unit.iter().map(|u| u.clamp(0.0, 1.0)).collect();
        match self.batches.ask(&[clamped]).pop().flatten() {
            Some(e) => Ok(self.batches.fitness(Some(&e), 0)),
            None => Err(argmin::core::Error::msg("stopped")),
        }
    }
}

/// The most variables whose box corners Nelder–Mead's start scans (2⁶ = 64 designs).
const MAX_CORNER_VARIABLES: usize = 6;

fn nelder_mead(batches: &Batches<'_>) {
    let n = batches.settings.variables.len();
    // One batch first: the box's centre and, for a few variables, its corners — ride-comfort
    // optima often sit on a bound (the softest isolator, say), where a simplex from the centre
    // may never look. The simplex starts at the best of them, stepping a quarter of each range
    // into the box.
    let mut starts = vec![vec![0.5; n]];
    if n <= MAX_CORNER_VARIABLES {
        for corner in 0..1usize << n {
            starts.push((0..n).map(|i| ((corner >> i) & 1) as f64).collect());
        }
    }
    let scanned = batches.ask(&starts);
    if batches.stopped.load(Ordering::Relaxed) {
        return;
    }
    let best = (0..starts.len())
        .min_by(|&a, &b| {
            let f = |k: usize| batches.fitness(scanned[k].as_ref(), 0);
            f(a).total_cmp(&f(b))
        })
        .expect("the centre is always scanned");
    let start = starts[best].clone();
    let mut simplex = vec![start.clone()];
    for i in 0..n {
        let mut vertex = start.clone();
        vertex[i] += if vertex[i] > 0.5 { -0.25 } else { 0.25 };
        simplex.push(vertex);
    }
    let Ok(solver) = NelderMead::new(simplex).with_sd_tolerance(1e-9) else {
        return;
    };
    let iterations = batches.settings.iterations as u64;
    // The search ends at its budget, its tolerance, or a cancel (reported as `stopped`); the
    // designs it rode are all in the memo either way.
    let _ = Executor::new(UnitCost { batches }, solver)
        .configure(|state| state.max_iters(iterations))
        .run();
}

/// moors' bounds of the genes and constraints: the unit box, and each constraint's relative
/// violation (≤ 0 where it holds), read from the designs the fitness just evaluated.
struct UnitBox<'b, 'a> {
    batches: &'b Batches<'a>,
}

impl ConstraintsFn for UnitBox<'_, '_> {
    type Dim = Ix2;

    fn call(&self, genes: &Array2<f64>) -> Array2<f64> {
        let width = self.batches.settings.constraints.len().max(1);
        let memo = self.batches.memo.lock().unwrap_or_else(|p| p.into_inner());
        let mut out = Array2::zeros((genes.nrows(), width));
        for (r, row) in genes.rows().into_iter().enumerate() {
            let unit: Vec<f64> = row.iter().copied().collect();
            let values = self.batches.values(&unit);
            let violations = match memo.get(&values) {
                Some(e) if e.rode() => self.batches.violations(e),
                _ => vec![1.0; width],
            };
            for (c, v) in violations.into_iter().enumerate().take(width) {
                out[[r, c]] = v;
            }
            if self.batches.settings.constraints.is_empty() {
                out[[r, 0]] = if memo.get(&values).is_some_and(Evaluated::rode) {
                    -1.0
                } else {
                    1.0
                };
            }
        }
        out
    }

    fn lower_bound(&self) -> Option<f64> {
        Some(0.0)
    }

    fn upper_bound(&self) -> Option<f64> {
        Some(1.0)
    }
}

/// Ends the generations once a batch went unanswered (a cancel).
#[derive(Debug)]
struct StopWhenAsked(Arc<AtomicBool>);

impl AdaptiveController<Ix2, Ix2> for StopWhenAsked {
    fn observe(
        &mut self,
        _iteration: usize,
        _population: &Population<Ix2, Ix2>,
        _context: &AlgorithmContext,
    ) -> ControlSignal {
        ControlSignal {
            stop: self.0.load(Ordering::Relaxed),
            ..ControlSignal::default()
        }
    }
}

fn nsga2(batches: &Batches<'_>) {
    let settings = batches.settings;
    let objectives = settings.objectives.len();
    let fitness = |genes: &Array2<f64>| -> Array2<f64> {
        let units: Vec<Vec<f64>> = genes.rows().into_iter().map(|r| r.to_vec()).collect();
        let answers = batches.ask(&units);
        let mut out = Array2::zeros((genes.nrows(), objectives));
        for (r, e) in answers.iter().enumerate() {
            for j in 0..objectives {
                out[[r, j]] = batches.fitness(e.as_ref(), j);
            }
        }
        out
    };
    let built = Nsga2Builder::default()
        .fitness_fn(fitness)
        .constraints_fn(UnitBox { batches })
        .sampler(RandomSamplingFloat::new(0.0, 1.0))
        .crossover(SimulatedBinaryCrossover::new(15.0))
        .mutation(GaussianMutation::new(0.5, 0.1))
        .duplicates_cleaner(CloseDuplicatesCleaner::new(1e-9))
        .controller(StopWhenAsked(batches.stopped.clone()))
        .num_vars(settings.variables.len())
        .population_size(settings.population)
        .num_offsprings(settings.population)
        .num_iterations(settings.generations)
        .mutation_rate(0.2)
        .crossover_rate(0.9)
        .keep_infeasible(true)
        .seed(settings.seed)
        .build();
    if let Ok(mut algorithm) = built {
        // Every design it rode is in the memo whatever it returns; a cancel ends it early.
        let _ = algorithm.run();
    }
}
