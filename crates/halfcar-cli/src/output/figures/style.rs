//! What every figure shares: its colours, and how a swept key and its value read in a title, a
//! legend or an axis ("front suspension spring linear = 40000 N/m", not "linear = 40000").

use halfcar_study::config::expand::Axis;
use halfcar_study::key_reference::unit_of;
use halfcar_study::table::columns::result_column;
use plotters::style::RGBColor;

/// Colours that stay apart on white (the common "category 10" cycle).
pub const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The colour of the `i`-th curve.
pub fn colour(i: usize) -> RGBColor {
    COLOURS[i % COLOURS.len()]
}

/// The groups a key's name need not repeat in a figure.
const GROUPS: [&str; 4] = ["vehicle.", "road.", "model.", "solver."];

/// Unit endings of key names, said by the unit itself in a figure (longest first).
const UNIT_ENDINGS: [&str; 6] = ["_kg_m2", "_kmh", "_hz", "_kg", "_m", "_s"];

/// A key as a figure says it: without its group and its unit ending, in words
/// (`vehicle.battery.position_m` → "battery position").
pub fn key_name(key: &str) -> String {
    // A road list is swept by its roads' names: the road is what varies.
    if key == "road.name" {
        return "road".into();
    }
    let mut name = key;
    for group in GROUPS {
        if let Some(rest) = name.strip_prefix(group) {
            name = rest;
            break;
        }
    }
    if !unit_of(key).is_empty() {
        if let Some(ending) = UNIT_ENDINGS.iter().find(|e| name.ends_with(*e)) {
            name = &name[..name.len() - ending.len()];
        }
    }
    name.replace(['.', '_'], " ")
}

/// A key and one of its values: "speed = 30 km/h".
pub fn key_value(key: &str, value: &str) -> String {
    let unit = unit_of(key);
    if unit.is_empty() {
        format!("{} = {value}", key_name(key))
    } else {
        format!("{} = {value} {unit}", key_name(key))
    }
}

/// A swept axis at its value `i` under its keys' names, the keys zipped with it too:
/// "front suspension spring linear = 40000 N/m, rear suspension spring linear = 30000 N/m".
pub fn axis_label(axis: &Axis, i: usize) -> String {
    axis.members()
        .map(|m| key_value(&m.key, &m.labels[i]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A swept axis' keys by name, "speed with road" for keys zipped together.
pub fn axis_name(axis: &Axis) -> String {
    axis.members()
        .map(|m| key_name(&m.key))
        .collect::<Vec<_>>()
        .join(" with ")
}

/// A key as an axis' description: "speed (km/h)".
pub fn key_axis(key: &str) -> String {
    let unit = unit_of(key);
    if unit.is_empty() {
        key_name(key)
    } else {
        format!("{} ({unit})", key_name(key))
    }
}

/// A metric column in words, with its unit when it has one: "seat acceleration RMS (m/s²)".
pub fn metric_axis(column: &str) -> String {
    match result_column(column) {
        Some(c) if c.unit.is_empty() => c.words.to_owned(),
        Some(c) => format!("{} ({})", c.words, c.unit),
        None => column.replace('_', " "),
    }
}

/// A metric column's words alone: "seat acceleration RMS".
pub fn metric_words(column: &str) -> String {
    result_column(column).map_or_else(|| column.replace('_', " "), |c| c.words.to_owned())
}

/// A metric column's words, capitalised for a title: "Seat acceleration RMS".
pub fn metric_title(column: &str) -> String {
    let words = metric_words(column);
    let mut chars = words.chars();
    chars
        .next()
        .map(|first| first.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_read_as_words_with_their_units() {
        assert_eq!(key_name("vehicle.battery.position_m"), "battery position");
        assert_eq!(key_value("speed_kmh", "30"), "speed = 30 km/h");
        assert_eq!(key_value("road.amplitude_m", "0.01"), "amplitude = 0.01 m");
        assert_eq!(
            key_value("vehicle.front.suspension.spring.linear", "40000"),
            "front suspension spring linear = 40000 N/m"
        );
        assert_eq!(key_value("road", "city"), "road = city");
        assert_eq!(key_value("road.name", "humps"), "road = humps");
        assert_eq!(
            key_value("model.seat_offset", "signed"),
            "seat offset = signed"
        );
        assert_eq!(key_axis("road.wavelength_m"), "wavelength (m)");
        assert_eq!(
            metric_axis("seat_acc_wk_rms_m_s2"),
            "Wk-weighted seat acceleration RMS (m/s²)"
        );
        assert_eq!(
            metric_axis("front_tire_load_rms_ratio"),
            "front dynamic tyre load RMS over static"
        );
        assert_eq!(
            metric_title("body_pitch_acc_rms_rad_s2"),
            "Body pitch acceleration RMS"
        );
    }
}
