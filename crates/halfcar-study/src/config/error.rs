//! Errors of the configuration layer: what was wrong, at which key, where in the file, and what
//! would be valid.

use std::fmt;

use crate::config::node::Location;

/// A configuration that cannot run. Its display reads
/// `FILE:LINE:COLUMN: KEY: what is wrong and what would be valid`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct ConfigError {
    /// The file (or `<string>`, `<dict>`) the configuration came from.
    pub source_name: String,
    /// Dotted key path of the offending value; empty for the document itself.
    pub path: String,
    /// Where it stands, when the source has positions.
    pub location: Option<Location>,
    /// What is wrong, and what would be valid.
    pub message: String,
}

impl ConfigError {
    /// An error at `path` (dotted), at `location`.
    pub fn new(
        path: impl Into<String>,
        location: Option<Location>,
        message: impl Into<String>,
    ) -> Self {
        Self {
            source_name: String::new(),
            path: path.into(),
            location,
            message: message.into(),
        }
    }

    /// The same error, attributed to `source_name`.
    pub fn in_source(mut self, source_name: &str) -> Self {
        self.source_name = source_name.to_owned();
        self
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.source_name.is_empty() {
            write!(f, "{}:", self.source_name)?;
        }
        if let Some(l) = self.location {
            write!(f, "{}:{}:", l.line, l.column)?;
        }
        if !self.source_name.is_empty() || self.location.is_some() {
            f.write_str(" ")?;
        }
        if !self.path.is_empty() {
            write!(f, "`{}`: ", self.path)?;
        }
        f.write_str(&self.message)
    }
}
