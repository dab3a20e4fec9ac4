//! A case that failed numerically: which, how (its [`Status`]) and why.

use halfcar_core::{Error as CoreError, Status};

/// One failed case of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseFailure {
    /// Its index in sweep order.
    pub case: usize,
    /// The kind of failure.
    pub status: Status,
    /// The reason, in words.
    pub reason: String,
}

impl CaseFailure {
    /// Case `case` failed with `error`.
    pub fn new(case: usize, error: &CoreError) -> Self {
        Self {
            case,
            status: error.status(),
            reason: error.to_string(),
        }
    }
}
