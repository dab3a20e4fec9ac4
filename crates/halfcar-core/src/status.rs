//! What became of a case, as one word: the `status` column of `results.csv`.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// The outcome of a case: `ok`, or the kind of failure. Callers match the variants; the words
/// (serde `snake_case`, [`Status::as_str`]) are what the output files carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum Status {
    /// The case ran to the end of its road.
    Ok,
    /// A parameter of the case is outside its valid range.
    Invalid,
    /// Newton's method found no static equilibrium.
    NoEquilibrium,
    /// The state became non-finite: the integration was unstable.
    Diverged,
    /// The adaptive integrator used up its step budget (`solver.max_steps`).
    MaxSteps,
    /// The adaptive step fell below what the time resolution can represent.
    StepUnderflow,
    /// The run was asked to stop before the end of its road; a sweep keeps no row of it.
    Stopped,
}

impl Status {
    /// Every status, in the order above.
    pub const ALL: [Status; 7] = [
        Status::Ok,
        Status::Invalid,
        Status::NoEquilibrium,
        Status::Diverged,
        Status::MaxSteps,
        Status::StepUnderflow,
        Status::Stopped,
    ];

    /// The word written to the `status` column.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Invalid => "invalid",
            Status::NoEquilibrium => "no_equilibrium",
            Status::Diverged => "diverged",
            Status::MaxSteps => "max_steps",
            Status::StepUnderflow => "step_underflow",
            Status::Stopped => "stopped",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A word that names no status.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("`{0}` is not a case status")]
pub struct UnknownStatus(pub String);

impl FromStr for Status {
    type Err = UnknownStatus;

    fn from_str(word: &str) -> Result<Self, Self::Err> {
        Status::ALL
            .into_iter()
            .find(|s| s.as_str() == word)
            .ok_or_else(|| UnknownStatus(word.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_status_reads_back_from_its_word_and_serde_agrees() {
        for status in Status::ALL {
            assert_eq!(status.as_str().parse::<Status>(), Ok(status));
            let json = serde_json::to_value(status).unwrap();
            assert_eq!(json, serde_json::Value::from(status.as_str()));
            assert_eq!(serde_json::from_value::<Status>(json).unwrap(), status);
        }
        assert!("exploded".parse::<Status>().is_err());
    }
}
