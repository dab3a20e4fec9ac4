//! `zip: [[keyA, keyB, …], …]`: swept keys whose lists run together as one axis — the i-th value of
//! each in the same case — instead of in every combination, e.g. the front and rear spring
//! stiffness of a set of suspension tunes.

use crate::config::error::ConfigError;
use crate::config::expand::Axis;
use crate::config::node::{Node, Value};
use crate::keys::POSITION_KEY;

/// Joins the axes each group of `zip:` (absent: none) names into one, at the place of the group's
/// first key in file order; the others keep their order. Refused: a key not swept, named twice, a
/// group of fewer than two keys, lists of different lengths, and the battery position (the axis
/// the optimum runs along).
pub(crate) fn join(node: Option<&Node>, axes: Vec<Axis>) -> Result<Vec<Axis>, ConfigError> {
    let Some(node) = node else {
        return Ok(axes);
    };
    let shape = "zip is a list of groups of swept keys, `zip: [[vehicle.front.suspension.spring.linear, vehicle.rear.suspension.spring.linear]]`";
    let Value::Seq(groups) = &node.value else {
        return Err(ConfigError::new(
            "zip",
            node.location,
            format!("{shape}, not {}", node.kind()),
        ));
    };
    let swept: Vec<&str> = axes.iter().map(|a| a.key.as_str()).collect();
    // For every group, the indices of its axes in `axes`, in the group's order.
    let mut members: Vec<Vec<usize>> = Vec::with_capacity(groups.len());
    let mut seen: Vec<usize> = Vec::new();
    for (g, group) in groups.iter().enumerate() {
        let path = format!("zip[{g}]");
        let Value::Seq(keys) = &group.value else {
            return Err(ConfigError::new(
                path,
                group.location.or(node.location),
                format!(
                    "{shape}; this group is {}, not a list of keys",
                    group.kind()
                ),
            ));
        };
        if keys.len() < 2 {
            return Err(ConfigError::new(
                path,
                group.location.or(node.location),
                "a zipped group names at least two swept keys to run together",
            ));
        }
        let mut indices = Vec::with_capacity(keys.len());
        for key in keys {
            let Value::Str(name) = &key.value else {
                return Err(ConfigError::new(
                    path,
                    key.location,
                    format!("a zipped group holds key names, not {}", key.kind()),
                ));
            };
            // A road list is swept by its roads' names.
            let wanted = if name == "road" { "road.name" } else { name };
            let Some(a) = axes.iter().position(|axis| axis.key == wanted) else {
                return Err(ConfigError::new(
                    path,
                    key.location,
                    format!(
                        "`{name}` is not a swept key; a zip joins swept keys, here {}",
                        if swept.is_empty() {
                            "none (give each key its list first)".to_string()
                        } else {
                            swept.join(", ")
                        }
                    ),
                ));
            };
            if wanted == POSITION_KEY {
                return Err(ConfigError::new(
                    path,
                    key.location,
                    "the battery position is the axis every optimum runs along and cannot be zipped; zip the other keys",
                ));
            }
            if seen.contains(&a) {
                return Err(ConfigError::new(
                    path,
                    key.location,
                    format!("`{name}` is zipped twice; a key belongs to one group at most"),
                ));
            }
            let first = indices.first().map(|&f: &usize| &axes[f]);
            if let Some(first) = first {
                if first.values.len() != axes[a].values.len() {
                    return Err(ConfigError::new(
                        path,
                        key.location,
                        format!(
                            "`{name}` has {} values and `{}` {}: zipped keys run together, so their lists must be equally long",
                            axes[a].values.len(),
                            first.key,
                            first.values.len()
                        ),
                    ));
                }
            }
            seen.push(a);
            indices.push(a);
        }
        members.push(indices);
    }
    let mut slots: Vec<Option<Axis>> = axes.into_iter().map(Some).collect();
    let mut joined: Vec<(usize, Axis)> = Vec::new();
    for indices in &members {
        let mut axis = slots[indices[0]].take().expect("each key is in one group");
        axis.linked = indices[1..]
            .iter()
            .map(|&a| slots[a].take().expect("each key is in one group"))
            .collect();
        let place = *indices.iter().min().expect("a group has two keys or more");
        joined.push((place, axis));
    }
    let mut out = Vec::new();
    for (a, slot) in slots.into_iter().enumerate() {
        if let Some(i) = joined.iter().position(|(place, _)| *place == a) {
            out.push(joined.swap_remove(i).1);
        }
        if let Some(axis) = slot {
            out.push(axis);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::expand::find_axes;
    use crate::config::yaml::parse;

    fn joined(text: &str) -> Result<Vec<Axis>, ConfigError> {
        let root = parse(text).unwrap();
        let axes = find_axes(&root, &["zip"]).unwrap();
        join(root.get("zip"), axes)
    }

    #[test]
    fn a_group_becomes_one_axis_at_its_first_key_in_file_order() {
        let axes = joined("a: [1, 2]\nb: [5, 6, 7]\nc: [3, 4]\nzip: [[c, a]]\n").unwrap();
        let keys: Vec<Vec<&str>> = axes
            .iter()
            .map(|a| a.members().map(|m| m.key.as_str()).collect())
            .collect();
        assert_eq!(keys, [vec!["c", "a"], vec!["b"]]);
        assert!(axes[0].sets("a") && axes[0].sets("c") && !axes[0].sets("b"));
    }

    #[test]
    fn unequal_lengths_unknown_keys_and_repeats_are_refused_at_the_key() {
        for (text, words) in [
            ("a: [1, 2]\nb: [5, 6, 7]\nzip: [[a, b]]\n", "equally long"),
            ("a: [1, 2]\nb: [5, 6]\nzip: [[a, x]]\n", "not a swept key"),
            (
                "a: [1, 2]\nb: [5, 6]\nzip: [[a, b], [b, a]]\n",
                "zipped twice",
            ),
            ("a: [1, 2]\nzip: [[a]]\n", "at least two"),
            ("a: [1, 2]\nzip: a\n", "list of groups"),
        ] {
            let e = joined(text).unwrap_err();
            assert!(e.message.contains(words), "{text}: {}", e.message);
            assert!(e.path.starts_with("zip"), "{}", e.path);
            assert!(e.location.is_some());
        }
    }
}
