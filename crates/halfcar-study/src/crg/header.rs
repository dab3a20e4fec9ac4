//! The text header of an OpenCRG file: its `$` blocks up to the `$$$$` separator.
//!
//! A block starts with a line whose first character is `$` (`$CT`, `$ROAD_CRG`, `$ROAD_CRG_OPTS`,
//! `$ROAD_CRG_MODS`, `$ROAD_CRG_MPRO`, `$KD_DEFINITION`) and ends at the next such line (a bare
//! `$`, or `$!…`). Outside `$CT`, a line whose first non-blank character is `*` is a comment, and
//! `!` starts a comment to the end of its line. Keywords and block names are read regardless of
//! case, as the reference reader does.

use std::collections::BTreeMap;

/// The keywords of `$ROAD_CRG` that halfcar reads, and those it accepts because they place the
/// road in the world (plan position, heading, absolute level, geodetic position) without changing
/// the heights along the cut relative to its first station.
pub const ROAD_KEYWORDS: [&str; 28] = [
    "REFERENCE_LINE_START_U",
    "REFERENCE_LINE_END_U",
    "REFERENCE_LINE_INCREMENT",
    "LONG_SECTION_V_RIGHT",
    "LONG_SECTION_V_LEFT",
    "LONG_SECTION_V_INCREMENT",
    "REFERENCE_LINE_START_Z",
    "REFERENCE_LINE_END_Z",
    "REFERENCE_LINE_START_S",
    "REFERENCE_LINE_END_S",
    "REFERENCE_LINE_START_B",
    "REFERENCE_LINE_END_B",
    "REFERENCE_LINE_START_X",
    "REFERENCE_LINE_START_Y",
    "REFERENCE_LINE_START_PHI",
    "REFERENCE_LINE_END_X",
    "REFERENCE_LINE_END_Y",
    "REFERENCE_LINE_END_PHI",
    "REFERENCE_LINE_OFFSET_X",
    "REFERENCE_LINE_OFFSET_Y",
    "REFERENCE_LINE_OFFSET_Z",
    "REFERENCE_LINE_OFFSET_PHI",
    "REFERENCE_LINE_START_LON",
    "REFERENCE_LINE_START_LAT",
    "REFERENCE_LINE_START_ALT",
    "REFERENCE_LINE_END_LON",
    "REFERENCE_LINE_END_LAT",
    "REFERENCE_LINE_END_ALT",
];

/// The modifiers (`$ROAD_CRG_MODS`) that change the cut's heights, all honoured: scaling of the
/// grid, slope, banking, length and width, and the filling of missing values.
pub const HEIGHT_MODIFIERS: [&str; 7] = [
    "SCALE_Z_GRID",
    "SCALE_SLOPE",
    "SCALE_BANKING",
    "SCALE_LENGTH",
    "SCALE_WIDTH",
    "GRID_NAN_MODE",
    "GRID_NAN_OFFSET",
];

/// The modifiers that only move or turn the whole road in the world (or bend its plan view):
/// honoured by leaving the cut's relative heights as they are.
pub const PLACING_MODIFIERS: [&str; 18] = [
    "SCALE_CURVATURE",
    "REFLINE_ROTCENTER_X",
    "REFLINE_ROTCENTER_Y",
    "REFLINE_OFFSET_PHI",
    "REFLINE_OFFSET_X",
    "REFLINE_OFFSET_Y",
    "REFLINE_OFFSET_Z",
    "REFPOINT_U_FRACTION",
    "REFPOINT_U_OFFSET",
    "REFPOINT_U",
    "REFPOINT_V_FRACTION",
    "REFPOINT_V_OFFSET",
    "REFPOINT_V",
    "REFPOINT_X",
    "REFPOINT_Y",
    "REFPOINT_Z",
    "REFPOINT_PHI",
    "REFLINE_CONTINUATION",
];

/// How the data section stores its numbers (`#:` in `$KD_DEFINITION`): `L`ong (each record starts
/// a new 80-byte line) or `K`ernel (records run on); `R`eal (single) or `D`ouble precision;
/// `F`ormatted text (10 or 20 characters a number) or `B`inary (big-endian IEEE 754).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Format {
    /// Each record starts a new line or block (`L`), or records run on (`K`).
    pub long: bool,
    /// Double precision (`D`), or single (`R`).
    pub double: bool,
    /// Formatted text (`F`), or binary (`B`).
    pub text: bool,
}

impl Format {
    /// The format code, e.g. `LRFI`.
    pub fn code(&self) -> String {
        format!(
            "{}{}{}I",
            if self.long { 'L' } else { 'K' },
            if self.double { 'D' } else { 'R' },
            if self.text { 'F' } else { 'B' }
        )
    }

    /// The size of one number: characters in text, bytes in binary.
    pub fn width(&self) -> usize {
        match (self.text, self.double) {
            (true, false) => 10,
            (true, true) => 20,
            (false, false) => 4,
            (false, true) => 8,
        }
    }
}

/// One data channel (`D:` line), in file order.
#[derive(Clone, Debug, PartialEq)]
pub enum Channel {
    /// `long section at v = <v>,m`: heights at lateral position `v`.
    LongSectionAt(f64),
    /// `long section <n>,m`: the n-th long section from the right, placed by the header's v keys.
    LongSectionNumber(usize),
    /// `reference line u,m`: the station positions.
    U,
    /// `reference line x,m`: the plan position of the reference line, east.
    X,
    /// `reference line y,m`: the plan position of the reference line, north.
    Y,
    /// `reference line phi,rad`: its heading (plan view only).
    Phi,
    /// `reference line slope,m/m`: its longitudinal slope.
    Slope,
    /// `reference line banking,m/m`: its cross slope.
    Banking,
}

/// A keyword's value with the line it was read from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Valued {
    /// The number.
    pub value: f64,
    /// The file's line it was read from.
    pub line: usize,
}

/// The header of an OpenCRG file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Header {
    /// `$ROAD_CRG` keywords (upper case) and their values.
    pub road: BTreeMap<String, Valued>,
    /// `$ROAD_CRG_MODS` keywords (upper case) and their values; `None` when the file has no such
    /// block (OpenCRG then applies its default modifiers).
    pub mods: Option<BTreeMap<String, Valued>>,
    /// The data channels, in record order, with the line of each definition.
    pub channels: Vec<(Channel, usize)>,
    /// The data format; `None` when `#:` is not given (OpenCRG's default is KRBI).
    pub format: Option<Format>,
    /// The byte offset where the data section starts (just after the `$$$$` line).
    pub data_start: usize,
    /// The number of header lines, so that data records of text formats are named by line too.
    pub lines: usize,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Block {
    None,
    Comment,
    Road,
    Options,
    Modifiers,
    Projection,
    Definitions,
}

/// Reads the header of the file `shown` from its bytes; errors name the line.
pub fn parse(bytes: &[u8], shown: &str) -> Result<Header, String> {
    let mut header = Header::default();
    let mut block = Block::None;
    let mut offset = 0;
    let mut number = 0;
    while offset < bytes.len() {
        let end = bytes[offset..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |p| offset + p);
        // ISO-8859-1: every byte is the character of the same code.
        let raw: String = bytes[offset..end].iter().map(|&b| b as char).collect();
        let line = raw.trim_end_matches('\r');
        number += 1;
        offset = (end + 1).min(bytes.len());
        let at = |message: String| format!("{shown}, line {number}: {message}");
        if let Some(after) = line.strip_prefix('$') {
            let name = after
                .split('!')
                .next()
                .unwrap_or("")
                .trim()
                .to_ascii_uppercase();
            if name.starts_with("$$$") {
                header.data_start = offset;
                header.lines = number;
                return Ok(header);
            }
            block = match name.as_str() {
                "" => Block::None,
                "CT" => Block::Comment,
                "ROAD_CRG" => Block::Road,
                "ROAD_CRG_OPTS" => Block::Options,
                "ROAD_CRG_MODS" => {
                    header.mods.get_or_insert_with(BTreeMap::new);
                    Block::Modifiers
                }
                "ROAD_CRG_MPRO" => Block::Projection,
                "KD_DEFINITION" => Block::Definitions,
                "ROAD_CRG_FILE" => {
                    return Err(at("`$ROAD_CRG_FILE` refers to another file for this road's data; \
                         halfcar reads self-contained files: name the data file itself in `road.file`"
                        .into()))
                }
                other => {
                    return Err(at(format!(
                        "unknown block `${other}`; an OpenCRG header holds $CT, $ROAD_CRG, \
                         $ROAD_CRG_OPTS, $ROAD_CRG_MODS, $ROAD_CRG_MPRO and $KD_DEFINITION"
                    )))
                }
            };
            continue;
        }
        if block == Block::Comment {
            continue;
        }
        let content = line.split('!').next().unwrap_or("").trim();
        if content.is_empty() || content.starts_with('*') {
            continue;
        }
        match block {
            Block::Road => {
                let (key, value) = keyword(content).map_err(at)?;
                if !ROAD_KEYWORDS.contains(&key.as_str()) {
                    return Err(at(format!(
                        "unknown $ROAD_CRG keyword `{key}`; known: {}",
                        ROAD_KEYWORDS.join(", ")
                    )));
                }
                header.road.insert(
                    key,
                    Valued {
                        value,
                        line: number,
                    },
                );
            }
            Block::Modifiers => {
                let (key, value) = keyword(content).map_err(at)?;
                if !HEIGHT_MODIFIERS.contains(&key.as_str())
                    && !PLACING_MODIFIERS.contains(&key.as_str())
                {
                    return Err(at(format!(
                        "unknown modifier `{key}`: halfcar applies no modifier it does not know; \
                         known: {}, {}",
                        HEIGHT_MODIFIERS.join(", "),
                        PLACING_MODIFIERS.join(", ")
                    )));
                }
                if let Some(mods) = header.mods.as_mut() {
                    mods.insert(
                        key,
                        Valued {
                            value,
                            line: number,
                        },
                    );
                }
            }
            // Options say how a simulator evaluates the surface beyond its borders, warns and
            // logs; the cut lies inside the grid, and past its ends halfcar's road is flat.
            Block::Options | Block::Projection | Block::None => {}
            Block::Definitions => definition(content, &mut header, number).map_err(at)?,
            Block::Comment => unreachable!("comment lines are skipped above"),
        }
    }
    Err(format!(
        "{shown}: no data section: the header must end with a line of `$$$$…` before the data"
    ))
}

/// `KEY = value`, the key in upper case.
fn keyword(content: &str) -> Result<(String, f64), String> {
    let Some((key, value)) = content.split_once('=') else {
        return Err(format!("`{content}` is not `KEYWORD = value`"));
    };
    let key = key.trim().to_ascii_uppercase();
    let text = value.trim();
    let number = parse_number(text)
        .ok_or_else(|| format!("the value of {key}, `{text}`, is not a number"))?;
    Ok((key, number))
}

/// A number as Fortran and C write it (`1.5`, `-2.0e-03`, `1.0D+00`).
pub fn parse_number(text: &str) -> Option<f64> {
    let text = text.trim().replace(['d', 'D'], "e");
    text.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// One line of `$KD_DEFINITION`: `#:<format>`, `U:<virtual channel>` or `D:<channel>,<unit>`.
fn definition(content: &str, header: &mut Header, line: usize) -> Result<(), String> {
    let upper = content.to_ascii_uppercase();
    if let Some(code) = upper.strip_prefix("#:") {
        let code = code.trim();
        let chars: Vec<char> = code.chars().collect();
        let valid = chars.len() == 4
            && matches!(chars[0], 'L' | 'K')
            && matches!(chars[1], 'R' | 'D')
            && matches!(chars[2], 'F' | 'B')
            && chars[3] == 'I';
        if !valid {
            return Err(format!(
                "unknown data format `{code}`; OpenCRG's are LRFI, LDFI, KRBI and KDBI \
                 (L/K long or kernel, R/D single or double, F/B text or binary, I interchangeable)"
            ));
        }
        header.format = Some(Format {
            long: chars[0] == 'L',
            double: chars[1] == 'D',
            text: chars[2] == 'F',
        });
        return Ok(());
    }
    // A virtual channel is not in the records (the reference reader ignores it too).
    if upper.starts_with("U:") {
        return Ok(());
    }
    let Some(rest) = content.get(2..).filter(|_| upper.starts_with("D:")) else {
        return Err(format!(
            "`{content}` is not a channel definition (`D:name,unit`), a virtual channel (`U:`) \
             or the format (`#:`)"
        ));
    };
    let mut parts = rest.split(',');
    let name = parts.next().unwrap_or("").trim().to_ascii_lowercase();
    let unit = parts.next().unwrap_or("").trim().to_ascii_lowercase();
    let words: Vec<&str> = name.split_whitespace().collect();
    let expect = |channel: Channel, wanted: &str| -> Result<Channel, String> {
        if unit == wanted {
            Ok(channel)
        } else {
            Err(format!(
                "the channel `{name}` is in `{wanted}`, not `{unit}`"
            ))
        }
    };
    let channel = match words.as_slice() {
        ["long", "section", "at", "v", "=", v] => {
            let v = parse_number(v).ok_or_else(|| format!("`{v}` is not a lateral position"))?;
            expect(Channel::LongSectionAt(v), "m")?
        }
        ["long", "section", "at", "v", v] if v.starts_with('=') => {
            let v =
                parse_number(&v[1..]).ok_or_else(|| format!("`{v}` is not a lateral position"))?;
            expect(Channel::LongSectionAt(v), "m")?
        }
        ["long", "section", n] => {
            let n: usize = n
                .parse()
                .ok()
                .filter(|&n| n >= 1)
                .ok_or_else(|| format!("`{n}` is not a long-section number (1, 2, …)"))?;
            expect(Channel::LongSectionNumber(n), "m")?
        }
        ["reference", "line", "u"] => expect(Channel::U, "m")?,
        ["reference", "line", "x"] => expect(Channel::X, "m")?,
        ["reference", "line", "y"] => expect(Channel::Y, "m")?,
        ["reference", "line", "phi"] => expect(Channel::Phi, "rad")?,
        ["reference", "line", "slope"] => expect(Channel::Slope, "m/m")?,
        ["reference", "line", "banking"] => expect(Channel::Banking, "m/m")?,
        _ => {
            return Err(format!(
                "unknown channel `{name}`; OpenCRG's are `long section at v = <v>`, \
                 `long section <n>` and `reference line` u, x, y, phi, slope and banking"
            ))
        }
    };
    header.channels.push((channel, line));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = "$CT\nanything at all, even $ signs inside\n$ROAD_CRG\n\
        reference_line_increment = 0.5 ! comment\n* a comment line\nLONG_SECTION_V_RIGHT=-1.0D+00\n\
        $KD_Definition\n#:LRFI\nU:reference line u,m,0,0.5\nD:long section 1,m\nD:long section at v = 1.000,m\n$\n\
        $$$$$$$$10$$$$$$$$20\n 0.0000000 0.0000000\n";

    #[test]
    fn a_minimal_header_reads_its_keywords_channels_and_data_start_in_any_case() {
        let h = parse(MINIMAL.as_bytes(), "m.crg").unwrap();
        assert_eq!(h.road["REFERENCE_LINE_INCREMENT"].value, 0.5);
        assert_eq!(h.road["LONG_SECTION_V_RIGHT"].value, -1.0);
        assert_eq!(h.road["LONG_SECTION_V_RIGHT"].line, 6);
        assert_eq!(
            h.format,
            Some(Format {
                long: true,
                double: false,
                text: true
            })
        );
        let channels: Vec<Channel> = h.channels.iter().map(|c| c.0.clone()).collect();
        assert_eq!(
            channels,
            [Channel::LongSectionNumber(1), Channel::LongSectionAt(1.0)]
        );
        assert_eq!(&MINIMAL[h.data_start..], " 0.0000000 0.0000000\n");
        assert!(h.mods.is_none());
    }

    #[test]
    fn unknown_keywords_modifiers_blocks_and_channels_are_refused_with_their_line() {
        let bad = |from: &str, to: &str| {
            parse(MINIMAL.replace(from, to).as_bytes(), "m.crg").unwrap_err()
        };
        let e = bad("reference_line_increment", "reference_line_incremnt");
        assert!(
            e.starts_with("m.crg, line 4: unknown $ROAD_CRG keyword `REFERENCE_LINE_INCREMNT`"),
            "{e}"
        );
        let e = bad(
            "$KD_Definition",
            "$ROAD_CRG_MODS\nSCALE_Z = 2\n$KD_Definition",
        );
        assert!(e.contains("line 8: unknown modifier `SCALE_Z`"), "{e}");
        let e = bad("$ROAD_CRG\n", "$ROAD_CRG_FILE\nother.crg\n$ROAD_CRG\n");
        assert!(e.contains("line 3: `$ROAD_CRG_FILE`"), "{e}");
        let e = bad("D:long section 1,m", "D:long section 1,mm");
        assert!(
            e.contains("line 10: the channel `long section 1` is in `m`, not `mm`"),
            "{e}"
        );
        let e = bad("#:LRFI", "#:LRXI");
        assert!(e.contains("line 8: unknown data format `LRXI`"), "{e}");
        let e = bad("= 0.5", "= half");
        assert!(
            e.contains("the value of REFERENCE_LINE_INCREMENT, `half`, is not a number"),
            "{e}"
        );
        let e = bad("$$$$$$$$10$$$$$$$$20", "");
        assert!(e.contains("no data section"), "{e}");
    }
}
