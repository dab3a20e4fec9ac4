//! Range checks shared by every parameter group: one wording per kind of range.

use crate::Error;

fn check(path: &str, value: f64, ok: bool, expected: &'static str) -> Result<(), Error> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            path: path.to_owned(),
            value,
            expected,
        })
    }
}

/// `value` must be finite.
pub(crate) fn finite(path: &str, value: f64) -> Result<(), Error> {
    check(path, value, true, "a finite number")
}

/// `value` must be finite and strictly positive.
pub(crate) fn positive(path: &str, value: f64) -> Result<(), Error> {
    check(path, value, value > 0.0, "a finite number > 0")
}

/// `value` must be finite and not negative.
pub(crate) fn non_negative(path: &str, value: f64) -> Result<(), Error> {
    check(path, value, value >= 0.0, "a finite number >= 0")
}

/// `value` must be finite and within `[low, high]`; `why` says what the range stands for.
pub(crate) fn within(
    path: &str,
    value: f64,
    low: f64,
    high: f64,
    why: &'static str,
) -> Result<(), Error> {
    if value.is_finite() && (low..=high).contains(&value) {
        Ok(())
    } else {
        Err(Error::OutOfRange {
            path: path.to_owned(),
            value,
            low,
            high,
            why,
        })
    }
}

/// Joins a key path and a child key with a dot.
pub(crate) fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_owned()
    } else {
        format!("{prefix}.{key}")
    }
}
