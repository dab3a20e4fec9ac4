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

/// The lightest and heaviest lumped mass of a road vehicle halfcar accepts, kg: a gram (far below
/// any seat, wheel or motor) to a thousand tonnes. Below, the model's frequencies leave what double
/// precision resolves (a subnormal mass makes them infinite).
pub(crate) const MASS_RANGE_KG: (f64, f64) = (1e-3, 1e6);

/// `value` must be a lumped mass within [`MASS_RANGE_KG`].
pub(crate) fn mass(path: &str, value: f64) -> Result<(), Error> {
    let (low, high) = MASS_RANGE_KG;
    within(
        path,
        value,
        low,
        high,
        "a lumped mass of a road vehicle lies between a gram and a thousand tonnes",
    )
}

/// The shortest and longest road halfcar rides, m: a centimetre to ten thousand kilometres (a
/// day's drive is a thousandth of that), so that every road is described and ridden in bounded
/// time.
pub const ROAD_LENGTH_RANGE_M: (f64, f64) = (1e-2, 1e7);

/// `value` must be a road length within [`ROAD_LENGTH_RANGE_M`].
pub(crate) fn road_length(path: &str, value: f64) -> Result<(), Error> {
    let (low, high) = ROAD_LENGTH_RANGE_M;
    within(
        path,
        value,
        low,
        high,
        "a road is a centimetre to ten thousand kilometres long",
    )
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
