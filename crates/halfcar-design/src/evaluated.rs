//! What a design gave over its duty cycle: its objectives, its constrained columns' worst cases,
//! whether it is feasible and how many of its cases failed.

/// What a design gave.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluated {
    /// The variables' values, in the order of `design.variables`.
    pub values: Vec<f64>,
    /// Each objective over the duty cycle (`design.aggregate`); `None` where a case failed.
    pub objectives: Vec<Option<f64>>,
    /// Each constrained column's worst case over the duty cycle (its greatest value under a `max`,
    /// its least under a `min`); `None` where a case failed.
    pub constraints: Vec<Option<f64>>,
    /// Whether every case rode and every constraint holds.
    pub feasible: bool,
    /// How many cases of its duty cycle failed (diverged, or were no valid vehicle).
    pub failed_cases: usize,
    /// The search step that first evaluated it (a generation of NSGA-II, an iteration otherwise;
    /// 0 the first).
    pub generation: usize,
    /// Why its first failed case failed, in words, where one did and it was evaluated in this
    /// process (`design.csv` keeps only the count).
    pub first_failure: Option<String>,
}

impl Evaluated {
    /// Whether every case rode.
    pub fn rode(&self) -> bool {
        self.failed_cases == 0
    }
}
