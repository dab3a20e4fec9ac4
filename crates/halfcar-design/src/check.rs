//! A study's own groups checked wherever it is loaded: every command and every Python call, so
//! that a mistake in `design:` or `sensitivity:` is not found only by the command that reads it.

use halfcar_study::{ConfigError, Study};

use crate::sensitivity::SensitivitySettings;
use crate::settings::DesignSettings;

/// `study`, once its `design:` and `sensitivity:` groups (if it has them) are found valid: every command and every
/// Python call checks it, so that a mistake there is not found only by `halfcar optimize`.
pub fn checked(study: Study) -> Result<Study, ConfigError> {
    if study.design().is_some() {
        DesignSettings::of(&study)?;
    }
    if study.sensitivity().is_some() {
        SensitivitySettings::of(&study)?;
    }
    Ok(study)
}
