//! `metrics.battery_fds`'s duty cycle: how long the vehicle drives the study's roads in its life
//! (`duration_h`, or `distance_km`) and the vibration test the pack is qualified by (`test`). The
//! oscillators and the material law (`f_min_hz` … `c`) belong to each case and are read with it.

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::config::error::ConfigError;
use crate::config::node::{Node, Value};
use crate::regular_file;

/// The group's path.
const GROUP: &str = "metrics.battery_fds";
/// The group's keys that are the study's rather than each case's.
pub const DUTY_KEYS: [&str; 3] = ["duration_h", "distance_km", "test"];
/// The most of a test profile read, bytes.
const MAX_TEST_BYTES: u64 = 1 << 20;

/// How much of each road the vehicle's life holds: the study's weights share it out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CycleLength {
    /// Hours of driving, each road its weighted share of the time.
    Hours(f64),
    /// Kilometres, each road its weighted share of the distance (ridden at its speed).
    Kilometres(f64),
}

/// A random vibration test: its acceleration PSD as the standards write it, straight lines
/// between the points in log-log, and how long it runs.
#[derive(Clone, Debug, PartialEq)]
pub struct TestProfile {
    /// The file it was read from, as written in the configuration.
    pub file: String,
    /// `(frequency_hz, psd_g2_hz)`, frequencies increasing.
    pub points: Vec<(f64, f64)>,
    /// Test duration, h.
    pub duration_h: f64,
}

impl TestProfile {
    /// The lowest and highest frequency of the test, Hz.
    pub fn band_hz(&self) -> (f64, f64) {
        (self.points[0].0, self.points[self.points.len() - 1].0)
    }

    /// The PSD at `f_hz` in g²/Hz: log-log interpolation between the points, 0 outside them.
    pub fn psd_g2_hz(&self, f_hz: f64) -> f64 {
        let p = &self.points;
        if p.is_empty() || f_hz < p[0].0 || f_hz > p[p.len() - 1].0 {
            return 0.0;
        }
        let k = p
            .partition_point(|q| q.0 <= f_hz)
            .clamp(1, p.len().max(2) - 1);
        let ((f0, g0), (f1, g1)) = (p[k - 1], p[k]);
        if f1 == f0 {
            return g0;
        }
        let slope = (g1 / g0).ln() / (f1 / f0).ln();
        g0 * (f_hz / f0).powf(slope)
    }
}

/// A study's battery duty cycle.
#[derive(Clone, Debug, PartialEq)]
pub struct BatteryDuty {
    /// The life the roads are scaled to.
    pub cycle: CycleLength,
    /// The qualification test, when one is named.
    pub test: Option<TestProfile>,
}

/// Takes `duration_h`, `distance_km` and `test` out of the document's `metrics.battery_fds`
/// (which then holds only what each case reads) and reads them; `None` without the group.
/// `base` is the folder a relative test file is taken from.
pub(crate) fn take(document: &mut Node, base: &Path) -> Result<Option<BatteryDuty>, ConfigError> {
    let Some(group) = document
        .get_mut("metrics")
        .and_then(|metrics| metrics.get_mut("battery_fds"))
    else {
        return Ok(None);
    };
    if matches!(group.value, Value::Null) {
        group.value = Value::Map(Vec::new());
    }
    if !matches!(group.value, Value::Map(_)) {
        return Err(ConfigError::new(
            GROUP,
            group.location,
            format!(
                "the battery's fatigue spectrum is a mapping (`battery_fds: {{q: 10, b: 8}}`, or `{{}}` for the defaults), not {}",
                group.kind()
            ),
        ));
    }
    let duration = group.take("duration_h");
    let distance = group.take("distance_km");
    let test = group.take("test");
    let cycle =
        match (duration, distance) {
            (Some(d), Some(k)) => return Err(ConfigError::new(
                format!("{GROUP}.distance_km"),
                k.location.or(d.location),
                "give the life as hours (`duration_h`) or as kilometres (`distance_km`), not both",
            )),
            (Some(d), None) => CycleLength::Hours(positive(&d, "duration_h", 1e7)?),
            (None, Some(k)) => CycleLength::Kilometres(positive(&k, "distance_km", 1e8)?),
            (None, None) => CycleLength::Hours(1.0),
        };
    let test = test.map(|t| read_test(&t, base)).transpose()?;
    if let Value::Map(entries) = &group.value {
        if let Some((key, node)) = entries
            .iter()
            .find(|(_, v)| matches!(v.value, Value::Seq(_)))
        {
            return Err(ConfigError::new(
                format!("{GROUP}.{}", key.name),
                node.location.or(key.location),
                "the fatigue spectrum's oscillators and material law are one for the whole study (the cases' spectra are summed over the duty cycle); give a single value",
            ));
        }
    }
    Ok(Some(BatteryDuty { cycle, test }))
}

/// A finite number above 0 and at most `most`, at `metrics.battery_fds.<key>`.
fn positive(node: &Node, key: &str, most: f64) -> Result<f64, ConfigError> {
    let path = format!("{GROUP}.{key}");
    let value = match node.value {
        Value::Int(i) => i as f64,
        Value::Float(f) => f,
        _ => {
            return Err(ConfigError::new(
                path,
                node.location,
                format!("a number above 0 is wanted here, not {}", node.kind()),
            ))
        }
    };
    if !(value > 0.0 && value <= most) {
        return Err(ConfigError::new(
            path,
            node.location,
            format!("{value} is out of range; give a number above 0, at most {most:e}"),
        ));
    }
    Ok(value)
}

/// `test: {file, duration_h}`.
fn read_test(node: &Node, base: &Path) -> Result<TestProfile, ConfigError> {
    let path = format!("{GROUP}.test");
    let Value::Map(entries) = &node.value else {
        return Err(ConfigError::new(
            path,
            node.location,
            format!(
                "the test is a mapping `{{file: test.csv, duration_h: 8}}`, not {}",
                node.kind()
            ),
        ));
    };
    for (key, _) in entries {
        if !["file", "duration_h"].contains(&key.name.as_str()) {
            return Err(ConfigError::new(
                format!("{path}.{}", key.name),
                key.location,
                format!(
                    "`{}` is not a key of the test; it has `file` and `duration_h`",
                    key.name
                ),
            ));
        }
    }
    let file = match node.get("file") {
        Some(Node {
            value: Value::Str(s),
            ..
        }) => s.clone(),
        other => {
            return Err(ConfigError::new(
                format!("{path}.file"),
                other.and_then(|n| n.location).or(node.location),
                "name the test profile's CSV (`frequency_hz,psd_g2_hz` rows): `file: test.csv`",
            ))
        }
    };
    let duration_h = match node.get("duration_h") {
        Some(d) => positive(d, "test.duration_h", 1e7)?,
        None => {
            return Err(ConfigError::new(
                format!("{path}.duration_h"),
                node.location,
                "give the test's duration in hours: `duration_h: 8`",
            ))
        }
    };
    let location = node.get("file").and_then(|n| n.location);
    let full: PathBuf = base.join(&file);
    let points = read_profile(&full, &file)
        .map_err(|message| ConfigError::new(format!("{path}.file"), location, message))?;
    Ok(TestProfile {
        file,
        points,
        duration_h,
    })
}

/// The `frequency_hz,psd_g2_hz` rows of the test profile at `path` (named `shown`).
fn read_profile(path: &Path, shown: &str) -> Result<Vec<(f64, f64)>, String> {
    let file = regular_file::open(path, &format!("the test profile {shown}"))?;
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(file.take(MAX_TEST_BYTES));
    let headers: Vec<String> = reader
        .headers()
        .map_err(|e| format!("{shown}: {e}"))?
        .iter()
        .map(|h| {
            h.chars()
                .map(|c| if c.is_control() { '?' } else { c })
                .collect()
        })
        .collect();
    if headers != ["frequency_hz", "psd_g2_hz"] {
        return Err(format!(
            "{shown}: the header must be `frequency_hz,psd_g2_hz`, not `{}`",
            headers.join(",").chars().take(60).collect::<String>()
        ));
    }
    let mut points: Vec<(f64, f64)> = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let row = i + 1;
        let record = record.map_err(|e| format!("{shown}, data row {row}: {e}"))?;
        let number = |k: usize| -> Result<f64, String> {
            let text = record.get(k).unwrap_or("");
            text.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && *x > 0.0)
                .ok_or_else(|| format!("{shown}, data row {row}: `{text}` is not a number above 0"))
        };
        let point = (number(0)?, number(1)?);
        if let Some(last) = points.last() {
            if point.0 <= last.0 {
                return Err(format!(
                    "{shown}, data row {row}: the frequencies must increase ({} Hz follows {} Hz)",
                    point.0, last.0
                ));
            }
        }
        points.push(point);
    }
    if points.len() < 2 {
        return Err(format!(
            "{shown}: a test profile needs at least two points, the ends of its band"
        ));
    }
    Ok(points)
}
