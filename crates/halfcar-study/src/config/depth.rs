//! How deep a configuration may nest, checked before anything recurses into it.

use crate::config::error::ConfigError;
use crate::config::node::{Location, Node, Value};

/// The deepest a configuration may nest mappings and lists. The deepest key halfcar has sits six
/// levels down (`design.variables[0].…`, a range under a vehicle key); a bound far above that
/// keeps every reader's recursion (and a dict that contains itself) finite.
pub const MAX_DEPTH: usize = 64;

/// The error for a document nested deeper than [`MAX_DEPTH`] at `path`.
pub fn too_deep(path: &str, location: Option<Location>) -> ConfigError {
    ConfigError::new(
        path,
        location,
        format!(
            "the configuration nests mappings and lists more than {MAX_DEPTH} levels deep, where halfcar's deepest key is six; does a dict or list contain itself?"
        ),
    )
}

/// Refuses a document nested deeper than [`MAX_DEPTH`], walking it without recursion.
pub fn check_depth(root: &Node) -> Result<(), ConfigError> {
    let mut stack = vec![(root, 0usize)];
    while let Some((node, depth)) = stack.pop() {
        let children: Box<dyn Iterator<Item = &Node>> = match &node.value {
            Value::Seq(items) => Box::new(items.iter()),
            Value::Map(entries) => Box::new(entries.iter().map(|(_, v)| v)),
            _ => continue,
        };
        if depth >= MAX_DEPTH {
            return Err(too_deep("", node.location));
        }
        stack.extend(children.map(|child| (child, depth + 1)));
    }
    Ok(())
}
