//! Reading a configuration file: a regular file of bounded size, parsed as YAML.

use std::io::Read;
use std::path::Path;

use crate::config::error::ConfigError;
use crate::config::node::Node;

/// The largest configuration file read, bytes.
pub const MAX_CONFIG_BYTES: u64 = 64 << 20;

/// The configuration file at `path` parsed, not yet validated: a regular file of at most
/// [`MAX_CONFIG_BYTES`], its errors labelled with the path.
pub fn read_document(path: &Path) -> Result<Node, ConfigError> {
    let name = path.display().to_string();
    let cannot = |why: String| ConfigError::new("", None, why).in_source(&name);
    let mut text = String::new();
    crate::regular_file::open(path, "the configuration")
        .map_err(cannot)?
        .take(MAX_CONFIG_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(|e| cannot(format!("cannot read the configuration: {e}")))?;
    if text.len() as u64 > MAX_CONFIG_BYTES {
        return Err(cannot(format!(
            "the configuration is larger than {} MiB; a sweep's values belong in ranges (`{{from, to, step}}`), not in the file",
            MAX_CONFIG_BYTES >> 20
        )));
    }
    crate::config::yaml::parse(&text).map_err(|e| e.in_source(&name))
}
