//! The data section of an OpenCRG file: one record per u station, one number per channel.
//!
//! Text numbers are fixed-width fields (10 characters in single precision, 20 in double), eight
//! or four to an 80-character line; a field that is not a number (`*missing*`, or a placeholder
//! starting with `*`) is a missing value. Binary numbers are big-endian IEEE 754 (4 or 8 bytes),
//! NaN for a missing value. In the long formats each record starts a new 80-byte line (text) or
//! block (binary); in the kernel formats records run on, and the last block is padded with NaN.

use crate::crg::header::{parse_number, Format};

/// The width of a line (text) or block (binary) of the data section.
const BLOCK: usize = 80;

/// The records of a data section, `channels` numbers each, in one run of memory (a vector per
/// record would cost more than its numbers): `records[i][c]` is record `i`'s channel `c`.
#[derive(Clone, Debug, PartialEq)]
pub struct Records {
    channels: usize,
    values: Vec<f64>,
}

impl Records {
    /// How many records there are.
    pub fn len(&self) -> usize {
        self.values.len() / self.channels
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Each record in turn.
    pub fn iter(&self) -> std::slice::ChunksExact<'_, f64> {
        self.values.chunks_exact(self.channels)
    }
}

impl std::ops::Index<usize> for Records {
    type Output = [f64];

    fn index(&self, i: usize) -> &[f64] {
        &self.values[i * self.channels..(i + 1) * self.channels]
    }
}

/// The records of the data section `data` (each `channels` numbers, NaN where missing).
/// `first_line` is the file's line number of the data's first line, so that text errors name it.
pub fn decode(
    data: &[u8],
    format: Format,
    channels: usize,
    first_line: usize,
    shown: &str,
) -> Result<Records, String> {
    if channels == 0 {
        return Err(format!(
            "{shown}: $KD_DEFINITION defines no data channel (`D:` lines)"
        ));
    }
    let values = if format.text {
        text_records(data, format, channels, first_line, shown)?
    } else {
        binary_records(data, format, channels, shown)?
    };
    let records = Records { channels, values };
    if records.is_empty() {
        return Err(format!("{shown}: the data section holds no record"));
    }
    Ok(records)
}

fn text_records(
    data: &[u8],
    format: Format,
    channels: usize,
    first_line: usize,
    shown: &str,
) -> Result<Vec<f64>, String> {
    let width = format.width();
    let per_line = BLOCK / width;
    let mut values: Vec<f64> = Vec::new();
    // In the long format, the numbers of the record being read so far.
    let mut current = 0;
    for (i, raw) in data.split(|&b| b == b'\n').enumerate() {
        let number = first_line + i;
        let line: String = raw.iter().map(|&b| b as char).collect();
        let line = line.trim_end_matches('\r');
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<String> = line
            .chars()
            .collect::<Vec<char>>()
            .chunks(width)
            .map(|c| c.iter().collect())
            .collect();
        if format.long {
            // A record takes as many lines as its channels need; this line holds the next ones.
            let wanted = (channels - current).min(per_line);
            if fields.len() < wanted || fields[..wanted].iter().any(|f| f.len() < width) {
                return Err(format!(
                    "{shown}, line {number} (record {}): expected {wanted} numbers of {width} \
                     characters each ({}), found {} characters",
                    values.len() / channels + 1,
                    format.code(),
                    line.len()
                ));
            }
            for field in &fields[..wanted] {
                values.push(field_value(field, number, shown)?);
            }
            current = (current + wanted) % channels;
        } else {
            for field in &fields {
                if field.len() == width || !field.trim().is_empty() {
                    values.push(field_value(field, number, shown)?);
                }
            }
        }
    }
    if format.long {
        if current != 0 {
            return Err(format!(
                "{shown}: the data ends in the middle of record {} ({current} of its {channels} \
                 numbers)",
                values.len() / channels + 1,
            ));
        }
        return Ok(values);
    }
    kernel_records(values, channels, per_line, shown)
}

/// The largest magnitude of any number in the data section, m: no road's coordinate or height
/// reaches 100 000 km, and a bound keeps every sum of squares over the surface finite.
pub const MAX_VALUE_M: f64 = 1e8;

/// A text field's number: NaN for a missing-value placeholder (a field that starts with `*`),
/// 0 for `**unused**` (as the reference reader has it); any other text is an error.
fn field_value(field: &str, line: usize, shown: &str) -> Result<f64, String> {
    let trimmed = field.trim();
    if trimmed.is_empty() {
        return Ok(f64::NAN);
    }
    if trimmed.starts_with('*') {
        return Ok(if trimmed == "**unused**" {
            0.0
        } else {
            f64::NAN
        });
    }
    let value = parse_number(trimmed).ok_or_else(|| {
        format!(
            "{shown}, line {line}: `{trimmed}` is not a finite number; write a missing value as \
             `*missing*`"
        )
    })?;
    within_bound(value).map_err(|e| format!("{shown}, line {line}: {e}"))
}

/// `value` if it is missing (NaN) or within ±[`MAX_VALUE_M`]; otherwise why not.
fn within_bound(value: f64) -> Result<f64, String> {
    if value.is_nan() || value.abs() <= MAX_VALUE_M {
        Ok(value)
    } else {
        Err(format!(
            "the number {value:e} is beyond ±{MAX_VALUE_M:e} m, larger than any road's coordinate \
             or height"
        ))
    }
}

fn binary_records(
    data: &[u8],
    format: Format,
    channels: usize,
    shown: &str,
) -> Result<Vec<f64>, String> {
    let size = format.width();
    let read = |bytes: &[u8]| -> f64 {
        if format.double {
            f64::from_be_bytes(bytes.try_into().unwrap_or([0xff; 8]))
        } else {
            f64::from(f32::from_be_bytes(bytes.try_into().unwrap_or([0xff; 4])))
        }
    };
    // Binary NaN is a missing value; anything else must be a number within bounds.
    let beyond = |values: &[f64]| -> Result<(), String> {
        match values.iter().position(|v| within_bound(*v).is_err()) {
            Some(k) => Err(format!(
                "{shown}: number {} of the data section: {}",
                k + 1,
                within_bound(values[k]).unwrap_err()
            )),
            None => Ok(()),
        }
    };
    if format.long {
        let record_bytes = (channels * size).div_ceil(BLOCK) * BLOCK;
        if !data.len().is_multiple_of(record_bytes) {
            return Err(format!(
                "{shown}: the data section ({} bytes) is not a whole number of {}-byte records \
                 ({channels} numbers of {size} bytes, padded to {BLOCK}-byte blocks, {}): record {} \
                 is cut short",
                data.len(),
                record_bytes,
                format.code(),
                data.len() / record_bytes + 1
            ));
        }
        let mut values = Vec::with_capacity(data.len() / record_bytes * channels);
        for (i, record) in data.chunks(record_bytes).enumerate() {
            let start = values.len();
            values.extend(record[..channels * size].chunks(size).map(read));
            beyond(&values[start..]).map_err(|e| format!("{e} (record {})", i + 1))?;
        }
        return Ok(values);
    }
    if !data.len().is_multiple_of(size) {
        return Err(format!(
            "{shown}: the data section ({} bytes) is not a whole number of {size}-byte numbers ({})",
            data.len(),
            format.code()
        ));
    }
    let values: Vec<f64> = data.chunks(size).map(read).collect();
    beyond(&values)?;
    kernel_records(values, channels, BLOCK / size, shown)
}

/// Kernel-format values cut into records; the NaN padding of the last block (fewer numbers than
/// a block holds) is dropped, whole padded records included.
fn kernel_records(
    mut values: Vec<f64>,
    channels: usize,
    per_block: usize,
    shown: &str,
) -> Result<Vec<f64>, String> {
    let mut padding = 0;
    while padding < per_block && values.last().is_some_and(|v| v.is_nan()) {
        values.pop();
        padding += 1;
    }
    // Only the padding beyond the last record is padding; NaN within it are missing values.
    let kept = values.len();
    let whole = kept.div_ceil(channels) * channels;
    values.resize(whole, f64::NAN);
    if whole > kept + padding {
        return Err(format!(
            "{shown}: the data ends in the middle of record {}",
            whole / channels
        ));
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    const LRFI: Format = Format {
        long: true,
        double: false,
        text: true,
    };

    #[test]
    fn long_text_records_wrap_over_lines_and_read_placeholders_as_missing() {
        // Nine channels: eight numbers on the first line of each record, one on the second.
        let line = " 1.0000000".repeat(8);
        let data = format!("{line}\n *missing*\n{line}\r\n 2.0000D+00\n\n");
        let r = decode(data.as_bytes(), LRFI, 9, 20, "r.crg").unwrap();
        assert_eq!(r.len(), 2);
        assert!(r[0][8].is_nan());
        assert_eq!(r[1][8], 2.0);
        let e = decode(b" 1.0000000 2.00\n", LRFI, 2, 20, "r.crg").unwrap_err();
        assert!(
            e.contains("line 20 (record 1): expected 2 numbers of 10 characters"),
            "{e}"
        );
    }

    #[test]
    fn kernel_binary_records_drop_the_nan_padding_of_the_last_block() {
        let kernel = Format {
            long: false,
            double: false,
            text: false,
        };
        // Three records of seven numbers (21) padded to two blocks of twenty (40).
        let mut bytes = Vec::new();
        for i in 0..21 {
            bytes.extend((i as f32).to_be_bytes());
        }
        for _ in 21..40 {
            bytes.extend(f32::NAN.to_be_bytes());
        }
        let r = decode(&bytes, kernel, 7, 1, "k.crg").unwrap();
        assert_eq!(r.len(), 3);
        assert_eq!(r[2][6], 20.0);
        // A record with its last number missing is still a record.
        let mut missing = bytes.clone();
        missing[80..84].copy_from_slice(&f32::NAN.to_be_bytes());
        let r = decode(&missing, kernel, 7, 1, "k.crg").unwrap();
        assert_eq!(r.len(), 3);
        assert!(r[2][6].is_nan());
        // Data that stops within a record, with no padding to complete it, is cut short.
        let e = decode(&bytes[..20 * 4], kernel, 7, 1, "k.crg").unwrap_err();
        assert!(e.contains("ends in the middle of record 3"), "{e}");
    }

    #[test]
    fn long_binary_records_are_padded_to_blocks() {
        let long = Format {
            long: true,
            double: true,
            text: false,
        };
        let mut bytes = Vec::new();
        for record in 0..2 {
            for c in 0..11 {
                bytes.extend(f64::from(record * 100 + c).to_be_bytes());
            }
            bytes.extend([0u8; 160 - 88]);
        }
        let r = decode(&bytes, long, 11, 1, "l.crg").unwrap();
        assert_eq!(
            r.iter().map(<[f64]>::to_vec).collect::<Vec<_>>(),
            vec![
                (0..11).map(f64::from).collect::<Vec<_>>(),
                (100..111).map(f64::from).collect()
            ]
        );
        let e = decode(&bytes[..200], long, 11, 1, "l.crg").unwrap_err();
        assert!(e.contains("record 2 is cut short"), "{e}");
    }

    #[test]
    fn text_that_is_not_a_placeholder_and_numbers_beyond_any_road_are_refused() {
        let two = |a: &str, b: &str| format!("{a:>10}{b:>10}\n");
        for bad in ["hello", "inf", "nan", "1.0e309"] {
            let e = decode(two("1.0", bad).as_bytes(), LRFI, 2, 7, "r.crg").unwrap_err();
            assert!(
                e.contains(&format!("line 7: `{bad}` is not a finite number")),
                "{bad}: {e}"
            );
        }
        let e = decode(two("1.0", "1.0e308").as_bytes(), LRFI, 2, 7, "r.crg").unwrap_err();
        assert!(
            e.contains("line 7: the number 1e308 is beyond ±1e8 m"),
            "{e}"
        );
        let r = decode(two("-1.0e8", "*fill*").as_bytes(), LRFI, 2, 7, "r.crg").unwrap();
        assert_eq!(r[0][0], -1e8);
        assert!(r[0][1].is_nan());
        let kernel = Format {
            long: false,
            double: true,
            text: false,
        };
        let mut bytes = Vec::new();
        for x in [0.0, 1.0, f64::INFINITY, 3.0] {
            bytes.extend(x.to_be_bytes());
        }
        let e = decode(&bytes, kernel, 2, 1, "k.crg").unwrap_err();
        assert!(
            e.contains("number 3 of the data section: the number inf is beyond"),
            "{e}"
        );
    }
}
