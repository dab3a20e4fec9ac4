//! An OpenCRG road surface as halfcar needs it: the u stations, the long sections' lateral
//! positions and heights, and the reference line's own elevation and banking — everything that
//! sets the height along a cut at a lateral offset `v`:
//! `z(u, v) = z_ref(u) + z_grid(u, v) + v · banking(u)`, with `z_grid` linear between long sections.

use std::collections::BTreeMap;

use crate::crg::header::{self, Channel, Format, Header, Valued};
use crate::crg::records::{self, Records};

/// OpenCRG's default station spacing when `REFERENCE_LINE_INCREMENT` is not given, m.
const DEFAULT_INCREMENT_M: f64 = 0.01;
/// OpenCRG's smallest spacing of stations or long sections, m.
const SMALLEST_SPACING_M: f64 = 1e-6;

/// What becomes of the grid's missing values (`GRID_NAN_MODE`).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Missing {
    /// 0: they stay missing; a cut through one is refused.
    Keep,
    /// 1: they become `GRID_NAN_OFFSET`.
    Set(f64),
    /// 2 (the default): at a border of a cross section, the last value there plus
    /// `GRID_NAN_OFFSET`; between two values, linear along v (as the OpenCRG tools).
    Extend(f64),
}

/// A road surface read from an OpenCRG file.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// The station positions along the reference line, m.
    u: Vec<f64>,
    /// The long sections' lateral positions, increasing (right to left), m.
    v: Vec<f64>,
    /// The grid's heights, station by station (`v.len()` per station), missing values filled
    /// as the file's modifiers ask (NaN where they stay missing), m.
    z: Vec<f64>,
    /// The reference line's elevation relative to the first station, m.
    reference_z: Vec<f64>,
    /// The reference line's cross slope at each station, m/m.
    banking: Vec<f64>,
    /// The file's format code, for messages.
    format: String,
}

/// The data format of a file whose `$KD_DEFINITION` declares none (`#:`): kernel, single
/// precision, binary (KRBI).
const UNDECLARED_FORMAT: Format = Format {
    long: false,
    double: false,
    text: false,
};

impl Surface {
    /// The surface in the file `shown`, from its bytes.
    pub fn parse(bytes: &[u8], shown: &str) -> Result<Surface, String> {
        let (header, records) = Surface::decode(bytes, shown)?;
        Surface::build(header, records, shown)
    }

    /// The header and the records of the file `shown`: all that is needed of its bytes, which
    /// the caller may drop before the surface is built.
    pub(crate) fn decode(bytes: &[u8], shown: &str) -> Result<(Header, Records), String> {
        let header = header::parse(bytes, shown)?;
        let format = header.format.unwrap_or(UNDECLARED_FORMAT);
        let records = records::decode(
            &bytes[header.data_start..],
            format,
            header.channels.len(),
            header.lines + 1,
            shown,
        )?;
        Ok((header, records))
    }

    /// The surface of a decoded file.
    pub(crate) fn build(header: Header, records: Records, shown: &str) -> Result<Surface, String> {
        let format = header.format.unwrap_or(UNDECLARED_FORMAT);
        let at = |v: &Valued, message: String| format!("{shown}, line {}: {message}", v.line);
        let road = |key: &str| header.road.get(key).copied();
        let modifier = |key: &str| header.mods.as_ref().and_then(|m| m.get(key)).copied();
        let column = |wanted: &Channel| header.channels.iter().position(|(c, _)| c == wanted);
        let n = records.len();

        let (v, sections) = long_sections(&header, shown)?;
        let (u, increment) = stations(&header, &records, shown)?;
        let scale = |key: &str| -> Result<f64, String> {
            match modifier(key) {
                None => Ok(1.0),
                Some(m) if m.value > 0.0 || !matches!(key, "SCALE_LENGTH" | "SCALE_WIDTH") => {
                    Ok(m.value)
                }
                Some(m) => Err(at(&m, format!("{key} = {} must be > 0", m.value))),
            }
        };

        // The reference line's elevation: its slope integrated station to station (the slope of
        // record i holds from station i − 1 to i, so the first record's is unused), then bent
        // linearly to REFERENCE_LINE_END_Z where that is given, as the OpenCRG tools do.
        let start_slope = road("REFERENCE_LINE_START_S").map_or(0.0, |s| s.value);
        let slope = per_station(
            &records,
            column(&Channel::Slope),
            "reference line slope",
            start_slope,
            road("REFERENCE_LINE_END_S"),
            "REFERENCE_LINE_START_S",
            1,
            shown,
        )?;
        let mut reference_z = vec![0.0; n];
        for i in 1..n {
            // Equally spaced stations step by the increment itself, as the OpenCRG tools do.
            let du = increment.unwrap_or(u[i] - u[i - 1]);
            reference_z[i] = reference_z[i - 1] + slope[i] * du;
        }
        if let Some(end) = road("REFERENCE_LINE_END_Z") {
            let start = road("REFERENCE_LINE_START_Z").map_or(0.0, |s| s.value);
            let gap = end.value - start - reference_z[n - 1];
            if n > 1 {
                for (i, z) in reference_z.iter_mut().enumerate() {
                    *z += gap * i as f64 / (n - 1) as f64;
                }
            }
        }
        let slope_scale = scale("SCALE_SLOPE")?;
        for z in &mut reference_z {
            *z *= slope_scale;
        }
        let start_banking = road("REFERENCE_LINE_START_B").map_or(0.0, |b| b.value);
        let banking_scale = scale("SCALE_BANKING")?;
        let banking: Vec<f64> = per_station(
            &records,
            column(&Channel::Banking),
            "reference line banking",
            start_banking,
            road("REFERENCE_LINE_END_B"),
            "REFERENCE_LINE_START_B",
            0,
            shown,
        )?
        .into_iter()
        .map(|b| b * banking_scale)
        .collect();

        // Stretching the length or the width scales the positions (the heights stay).
        let length_scale = scale("SCALE_LENGTH")?;
        let u: Vec<f64> = u
            .iter()
            .map(|&x| u[0] + (x - u[0]) * length_scale)
            .collect();
        let width_scale = scale("SCALE_WIDTH")?;
        let v: Vec<f64> = v.iter().map(|&x| x * width_scale).collect();

        let z_scale = scale("SCALE_Z_GRID")?;
        let missing = missing_mode(header.mods.as_ref(), shown)?;
        let mut z = Vec::with_capacity(n * v.len());
        for (i, record) in records.iter().enumerate() {
            let mut row: Vec<f64> = sections.iter().map(|&c| record[c] * z_scale).collect();
            fill_missing(&mut row, &v, missing).map_err(|()| {
                format!(
                    "{shown}: record {} (u = {} m) has no height in any long section",
                    i + 1,
                    u[i]
                )
            })?;
            z.extend(row);
        }
        Ok(Surface {
            u,
            v,
            z,
            reference_z,
            banking,
            format: format.code(),
        })
    }

    /// The lateral span of the long sections, m (right, left).
    pub fn v_span(&self) -> (f64, f64) {
        (self.v[0], self.v[self.v.len() - 1])
    }

    /// The cut at lateral offset `v_m`: `(u, height)` at every station.
    pub fn cut(&self, v_m: f64, shown: &str) -> Result<Vec<(f64, f64)>, String> {
        let (right, left) = self.v_span();
        if !(right..=left).contains(&v_m) {
            return Err(format!(
                "the cut at v = {v_m} m lies outside the surface in {shown}, whose long sections \
                 span v = {right} … {left} m; choose an offset within it"
            ));
        }
        let nv = self.v.len();
        // the long sections either side of the cut, and its fraction of the way between them
        let j = self.v.partition_point(|&x| x <= v_m).clamp(1, nv - 1) - 1;
        let t = (v_m - self.v[j]) / (self.v[j + 1] - self.v[j]);
        let mut cut = Vec::with_capacity(self.u.len());
        for (i, &u) in self.u.iter().enumerate() {
            let row = &self.z[i * nv..(i + 1) * nv];
            let grid = if t == 0.0 {
                row[j]
            } else if t == 1.0 {
                row[j + 1]
            } else {
                row[j] + t * (row[j + 1] - row[j])
            };
            if grid.is_nan() {
                return Err(format!(
                    "{shown}, record {} (u = {u} m): the cut at v = {v_m} m meets a missing height \
                     that the file's modifiers keep missing (GRID_NAN_MODE = 0); fill it, or cut \
                     elsewhere",
                    i + 1
                ));
            }
            cut.push((u, self.reference_z[i] + grid + v_m * self.banking[i]));
        }
        Ok(cut)
    }

    /// The format code the file was written in (`LRFI`, `KRBI`, …).
    pub fn format(&self) -> &str {
        &self.format
    }
}

/// The long sections' lateral positions, increasing, and the record column of each.
fn long_sections(header: &Header, shown: &str) -> Result<(Vec<f64>, Vec<usize>), String> {
    let mut at: Vec<(f64, usize, usize)> = Vec::new();
    let mut numbered: Vec<(usize, usize, usize)> = Vec::new();
    for (column, (channel, line)) in header.channels.iter().enumerate() {
        match channel {
            Channel::LongSectionAt(v) => at.push((*v, column, *line)),
            Channel::LongSectionNumber(k) => numbered.push((*k, column, *line)),
            _ => {}
        }
    }
    if !at.is_empty() && !numbered.is_empty() {
        return Err(format!(
            "{shown}, line {}: long sections are given both by position (`long section at v = …`) \
             and by number (`long section <n>`); use one way for all",
            at[0].2.max(numbered[0].2)
        ));
    }
    let mut placed: Vec<(f64, usize)> = at.iter().map(|&(v, c, _)| (v, c)).collect();
    if !numbered.is_empty() {
        numbered.sort_unstable();
        for (i, &(k, _, line)) in numbered.iter().enumerate() {
            if k != i + 1 {
                return Err(format!(
                    "{shown}, line {line}: long section {k} out of sequence; number them 1, 2, … \
                     {} from the right",
                    numbered.len()
                ));
            }
        }
        let count = numbered.len();
        let get = |key: &str| header.road.get(key).map(|v| v.value);
        let (right, increment) = match (
            get("LONG_SECTION_V_RIGHT"),
            get("LONG_SECTION_V_LEFT"),
            get("LONG_SECTION_V_INCREMENT"),
        ) {
            (Some(r), _, Some(i)) => (r, i),
            (None, Some(l), Some(i)) => (l - (count as f64 - 1.0) * i, i),
            (Some(r), Some(l), None) if count > 1 => (r, (l - r) / (count as f64 - 1.0)),
            _ => {
                return Err(format!(
                    "{shown}: the long sections are numbered, so the header must place them: \
                     LONG_SECTION_V_RIGHT with LONG_SECTION_V_INCREMENT or LONG_SECTION_V_LEFT"
                ))
            }
        };
        placed = numbered
            .iter()
            .map(|&(k, column, _)| (right + (k as f64 - 1.0) * increment, column))
            .collect();
    }
    if placed.len() < 2 {
        return Err(format!(
            "{shown}: a surface needs at least two long sections (`D:long section …` channels), \
             found {}",
            placed.len()
        ));
    }
    placed.sort_by(|a, b| a.0.total_cmp(&b.0));
    for pair in placed.windows(2) {
        if pair[1].0 - pair[0].0 < SMALLEST_SPACING_M {
            return Err(format!(
                "{shown}: two long sections lie at v = {} and {} m; give each its own position, \
                 at least 1 µm apart",
                pair[0].0, pair[1].0
            ));
        }
    }
    Ok(placed.into_iter().unzip())
}

/// The stations' u: the `reference line u` channel, the arc length of the `x`/`y` channels, or
/// `REFERENCE_LINE_START_U` plus the record index times `REFERENCE_LINE_INCREMENT`; and the
/// increment, where the stations are equally spaced by construction.
fn stations(
    header: &Header,
    records: &Records,
    shown: &str,
) -> Result<(Vec<f64>, Option<f64>), String> {
    let column = |wanted: Channel| header.channels.iter().position(|(c, _)| *c == wanted);
    let get = |key: &str| header.road.get(key).copied();
    let start = get("REFERENCE_LINE_START_U").map_or(0.0, |s| s.value);
    let n = records.len();
    let value = |i: usize, c: usize, name: &str| -> Result<f64, String> {
        let x = records[i][c];
        if x.is_finite() {
            Ok(x)
        } else {
            Err(format!(
                "{shown}, record {}: the `{name}` channel has no value; every record needs one",
                i + 1
            ))
        }
    };
    if let Some(c) = column(Channel::U) {
        let u = (0..n)
            .map(|i| value(i, c, "reference line u"))
            .collect::<Result<Vec<_>, _>>()?;
        for i in 1..n {
            if u[i] - u[i - 1] < SMALLEST_SPACING_M {
                return Err(format!(
                    "{shown}, record {}: u = {} m does not follow {} m; stations must increase",
                    i + 1,
                    u[i],
                    u[i - 1]
                ));
            }
        }
        Ok((u, None))
    } else if let (Some(cx), Some(cy)) = (column(Channel::X), column(Channel::Y)) {
        // As the reference reader: stations equally spaced along the polyline's length.
        let mut length = 0.0;
        for i in 1..n {
            let dx = value(i, cx, "reference line x")? - value(i - 1, cx, "reference line x")?;
            let dy = value(i, cy, "reference line y")? - value(i - 1, cy, "reference line y")?;
            length += dx.hypot(dy);
        }
        let increment = length / (n.max(2) - 1) as f64;
        if increment < SMALLEST_SPACING_M {
            return Err(format!(
                "{shown}: the reference line's x and y channels do not advance"
            ));
        }
        Ok((
            (0..n).map(|i| start + i as f64 * increment).collect(),
            Some(increment),
        ))
    } else if column(Channel::X).is_some() != column(Channel::Y).is_some() {
        Err(format!(
            "{shown}: the reference line has an x channel or a y channel without the other; \
             give both, or neither"
        ))
    } else {
        let increment = get("REFERENCE_LINE_INCREMENT");
        let step = increment.map_or(DEFAULT_INCREMENT_M, |i| i.value);
        if step < SMALLEST_SPACING_M {
            let line = increment.map_or(0, |i| i.line);
            return Err(format!(
                "{shown}, line {line}: REFERENCE_LINE_INCREMENT = {step} must be > 0"
            ));
        }
        if let Some(end) = get("REFERENCE_LINE_END_U") {
            let last = start + (n as f64 - 1.0) * step;
            if (last - end.value).abs() > 0.5 * step {
                return Err(format!(
                    "{shown}, line {}: REFERENCE_LINE_END_U = {} m, but the data's {n} records \
                     every {step} m from {start} m end at u = {last} m",
                    end.line, end.value
                ));
            }
        }
        Ok((
            (0..n).map(|i| start + i as f64 * step).collect(),
            Some(step),
        ))
    }
}

/// A per-station quantity of the reference line: its channel, or the header's constant (which
/// must then be the same at the end). Records before `first` are not read (a slope belongs to the
/// interval ending at its station, so the first record's is unused).
#[allow(clippy::too_many_arguments)]
fn per_station(
    records: &Records,
    column: Option<usize>,
    name: &str,
    start: f64,
    end: Option<Valued>,
    start_key: &str,
    first: usize,
    shown: &str,
) -> Result<Vec<f64>, String> {
    match column {
        Some(c) => records
            .iter()
            .enumerate()
            .map(|(i, r)| match r[c] {
                _ if i < first => Ok(0.0),
                x if x.is_finite() => Ok(x),
                _ => Err(format!(
                    "{shown}, record {}: the `{name}` channel has no value; every record needs one",
                    i + 1
                )),
            })
            .collect(),
        None => {
            if let Some(end) = end.filter(|e| e.value != start) {
                let end_key = start_key.replace("_START_", "_END_");
                return Err(format!(
                    "{shown}, line {}: {end_key} = {} differs from {start_key} = {start}, but \
                     there is no `{name}` channel to say how it changes; give the channel",
                    end.line, end.value
                ));
            }
            Ok(vec![start; records.len()])
        }
    }
}

/// `GRID_NAN_MODE` and `GRID_NAN_OFFSET`; OpenCRG's defaults (mode 2, offset 0) when the file has
/// no `$ROAD_CRG_MODS` block.
fn missing_mode(mods: Option<&BTreeMap<String, Valued>>, shown: &str) -> Result<Missing, String> {
    let Some(mods) = mods else {
        return Ok(Missing::Extend(0.0));
    };
    let offset = mods.get("GRID_NAN_OFFSET");
    let mode = match (mods.get("GRID_NAN_MODE"), offset) {
        (Some(m), _) => m,
        (None, Some(o)) => return Ok(Missing::Extend(o.value)),
        (None, None) => return Ok(Missing::Keep),
    };
    let offset_value = offset.map_or(0.0, |o| o.value);
    match mode.value {
        0.0 => match offset {
            Some(o) => Err(format!(
                "{shown}, line {}: GRID_NAN_OFFSET cannot go with GRID_NAN_MODE = 0 (missing \
                 values kept missing)",
                o.line
            )),
            None => Ok(Missing::Keep),
        },
        1.0 => Ok(Missing::Set(offset_value)),
        2.0 => Ok(Missing::Extend(offset_value)),
        m => Err(format!(
            "{shown}, line {}: GRID_NAN_MODE = {m}; valid: 0 (keep missing), 1 (set to \
             GRID_NAN_OFFSET), 2 (extend the last value, plus GRID_NAN_OFFSET)",
            mode.line
        )),
    }
}

/// Fills the missing values of one cross section (heights at `v`); `Err` when it has none.
fn fill_missing(row: &mut [f64], v: &[f64], missing: Missing) -> Result<(), ()> {
    if !row.iter().any(|z| z.is_nan()) {
        return Ok(());
    }
    match missing {
        Missing::Keep => Ok(()),
        Missing::Set(offset) => {
            row.iter_mut()
                .filter(|z| z.is_nan())
                .for_each(|z| *z = offset);
            Ok(())
        }
        Missing::Extend(offset) => {
            let valid: Vec<usize> = (0..row.len()).filter(|&k| !row[k].is_nan()).collect();
            let (&first, &last) = (valid.first().ok_or(())?, valid.last().ok_or(())?);
            for k in 0..first {
                row[k] = row[first] + offset;
            }
            for k in last + 1..row.len() {
                row[k] = row[last] + offset;
            }
            for pair in valid.windows(2) {
                let (a, b) = (pair[0], pair[1]);
                for k in a + 1..b {
                    let t = (v[k] - v[a]) / (v[b] - v[a]);
                    row[k] = row[a] + t * (row[b] - row[a]);
                }
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_values_extend_from_the_borders_and_interpolate_between() {
        let v = [-1.0, -0.5, 0.0, 0.5, 1.0];
        let mut row = [f64::NAN, 1.0, f64::NAN, 3.0, f64::NAN];
        fill_missing(&mut row, &v, Missing::Extend(0.5)).unwrap();
        assert_eq!(row, [1.5, 1.0, 2.0, 3.0, 3.5]);
        let mut row = [f64::NAN, 1.0];
        fill_missing(&mut row, &v[..2], Missing::Set(-2.0)).unwrap();
        assert_eq!(row, [-2.0, 1.0]);
        let mut row = [f64::NAN, f64::NAN];
        assert!(fill_missing(&mut row, &v[..2], Missing::Extend(0.0)).is_err());
    }
}
