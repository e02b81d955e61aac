//! The text of an ASCII DXF file as the pairs of lines it is made of (a group code, then
//! its value), checked before the `dxf` crate reads it, so that a file cut short or
//! malformed is refused with its places: which section was open, the line it began on,
//! and the line where the file ends. The crate's own errors say only "the code pair
//! '[@17]0/EOF' was not expected at this time"; [`Layout::explain`] turns those it
//! still raises into sentences with the same places.
//!
//! The scan also notes the line on which each entity of the ENTITIES section begins, so
//! that an entity without a handle (R12 files often have none) is named by its line.

use dxf::DxfError;
use std::collections::{HashMap, VecDeque};

/// A section of the file: its name and the lines of its `0/SECTION` and `0/ENDSEC`.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Section {
    name: String,
    begin: usize,
    end: Option<usize>,
}

/// What the scan found: the sections, and the lines where the entities begin.
#[derive(Debug, Default)]
pub struct Layout {
    sections: Vec<Section>,
    /// The entities of the ENTITIES section in order: the line each begins on, and
    /// whether the file gives it a handle (the `dxf` crate makes one up where not).
    entities: Vec<(usize, bool)>,
    /// For each entity type, its entities (indices into `entities`) in order.
    by_type: HashMap<String, VecDeque<usize>>,
    /// The file's lines, where it is text (empty for a binary DXF).
    lines: Vec<String>,
}

/// Parts of an entity that follow it in the file and belong to it.
const SUB_ENTITIES: &[&str] = &["VERTEX", "SEQEND", "ATTRIB"];

/// A line quoted in a message: as it is where it is printable text (its start where it
/// is long).
fn quote(s: &str) -> String {
    let s = s.trim();
    if !s.chars().all(|c| (' '..='~').contains(&c)) {
        "bytes that are not text".to_string()
    } else if s.len() > 40 {
        format!("'{}…'", &s[..30])
    } else {
        format!("'{s}'")
    }
}

/// What the value of a group code must be, by the DXF reference's ranges of codes:
/// `a number` (a double) or `an integer`; `None` for text. The `dxf` crate drops an
/// entity whose number it cannot read without a word, so the scan checks them.
fn value_kind(code: i32) -> Option<&'static str> {
    match code {
        10..=59 | 110..=149 | 210..=239 | 460..=469 | 1010..=1059 => Some("a number"),
        60..=99
        | 160..=179
        | 270..=299
        | 370..=389
        | 400..=409
        | 420..=429
        | 440..=459
        | 1060..=1071 => Some("an integer"),
        _ => None,
    }
}

impl Layout {
    /// Scans the file; an error is the sentence that says what is wrong and where.
    pub fn scan(bytes: &[u8]) -> Result<Layout, String> {
        if bytes.starts_with(b"AutoCAD Binary DXF") || bytes.starts_with(b"AutoCAD DXB") {
            return Ok(Layout::default());
        }
        let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
        let mut lines: Vec<String> = bytes
            .split(|&b| b == b'\n')
            .map(|l| {
                let l = l.strip_suffix(b"\r").unwrap_or(l);
                String::from_utf8_lossy(l).into_owned()
            })
            .collect();
        // The lines after the last one with text are the file's trailing blank lines.
        let last = lines
            .iter()
            .rposition(|l| !l.trim().is_empty())
            .map_or(0, |i| i + 1);
        lines.truncate(last);
        let mut layout = Layout {
            lines,
            ..Layout::default()
        };
        layout.check()?;
        Ok(layout)
    }

    fn open(&self) -> Option<&Section> {
        self.sections.last().filter(|s| s.end.is_none())
    }

    /// `in the ENTITIES section begun at line 3` for line `l`, where it is in one.
    fn context(&self, l: usize) -> String {
        self.sections
            .iter()
            .find(|s| s.begin <= l && s.end.is_none_or(|e| l <= e))
            .map(|s| format!(" (in the {} section begun at line {})", s.name, s.begin))
            .unwrap_or_default()
    }

    /// Walks the pairs: every code an integer with a value after it, sections opened and
    /// closed in turn, and the file ended by `0/EOF`.
    fn check(&mut self) -> Result<(), String> {
        let n = self.lines.len();
        let mut i = 0;
        let mut named = true;
        while i < n {
            let line = i + 1;
            let code_text = self.lines[i].trim().to_string();
            let Ok(code) = code_text.parse::<i32>() else {
                let what = if code_text.is_empty() {
                    "an empty line".to_string()
                } else {
                    quote(&code_text)
                };
                return Err(format!(
                    "line {line}{}: {what} where a group code should be (a DXF file is pairs of lines: a group code, then its value)",
                    self.context(line)
                ));
            };
            let Some(value) = self.lines.get(i + 1).map(|v| v.trim().to_string()) else {
                return Err(format!(
                    "the file ends at line {line}{} with group code {code}, before its value (truncated?)",
                    self.context(line)
                ));
            };
            if let Some(kind) = value_kind(code) {
                let ok = match kind {
                    "a number" => value.parse::<f64>().is_ok(),
                    _ => value.parse::<i64>().is_ok(),
                };
                if !ok {
                    return Err(format!(
                        "line {}{}: {} is not {kind} (the value of group code {code})",
                        line + 1,
                        self.context(line),
                        quote(&value)
                    ));
                }
            }
            i += 2;
            if !named {
                // The pair after 0/SECTION names the section.
                named = true;
                if let Some(s) = self.sections.last_mut().filter(|s| s.name.is_empty()) {
                    if code != 2 {
                        return Err(format!(
                            "line {line}: the SECTION begun at line {} has no name (a 2/HEADER, 2/ENTITIES … pair)",
                            s.begin
                        ));
                    }
                    s.name = value;
                    continue;
                }
            }
            if code == 5 && self.open().is_some_and(|s| s.name == "ENTITIES") {
                if let Some(e) = self.entities.last_mut() {
                    e.1 = true;
                }
            }
            if code != 0 {
                continue;
            }
            match value.as_str() {
                "SECTION" => {
                    if let Some(s) = self.open() {
                        return Err(format!(
                            "line {line}: a new SECTION begins inside the {} section begun at line {}, which has no 0/ENDSEC",
                            s.name, s.begin
                        ));
                    }
                    self.sections.push(Section {
                        name: String::new(),
                        begin: line,
                        end: None,
                    });
                    named = false;
                }
                "ENDSEC" => match self.sections.last_mut().filter(|s| s.end.is_none()) {
                    Some(s) => s.end = Some(line),
                    None => return Err(format!("line {line}: 0/ENDSEC, but no section is open")),
                },
                "EOF" => {
                    if let Some(s) = self.open() {
                        return Err(format!(
                            "the file ends (0/EOF at line {line}) inside the {} section begun at line {}, which has no 0/ENDSEC (truncated?)",
                            s.name, s.begin
                        ));
                    }
                    return Ok(());
                }
                kind => match self.open() {
                    None => {
                        return Err(format!(
                            "line {line}: 0/{kind} outside any section (a DXF file is sections, each from 0/SECTION to 0/ENDSEC)"
                        ))
                    }
                    Some(s) if s.name == "ENTITIES" && !SUB_ENTITIES.contains(&kind) => {
                        self.by_type
                            .entry(kind.to_string())
                            .or_default()
                            .push_back(self.entities.len());
                        self.entities.push((line, false));
                    }
                    Some(_) => {}
                },
            }
        }
        let end = n.max(1);
        Err(match (self.open(), self.sections.last()) {
            (Some(s), _) => format!(
                "the file ends at line {end} inside the {} section begun at line {}, which has no 0/ENDSEC, and without the 0/EOF that ends a DXF file (truncated?)",
                s.name, s.begin
            ),
            (None, Some(s)) => format!(
                "the file ends at line {end} after the {} section (lines {} to {}), without the 0/EOF that ends a DXF file (truncated?)",
                s.name,
                s.begin,
                s.end.unwrap_or(end)
            ),
            (None, None) => "the file has no sections and does not end with 0/EOF".to_string(),
        })
    }

    /// The next entity of type `kind` of the ENTITIES section (taken in the order the
    /// file has them): the line it begins on, and whether the file gives it a handle.
    /// `None` for a binary file.
    pub fn next_entity(&mut self, kind: &str) -> Option<(usize, bool)> {
        let i = self.by_type.get_mut(kind)?.pop_front()?;
        Some(self.entities[i])
    }

    /// The entities of type `kind` that the file has and [`Layout::next_entity`] has not
    /// given: those the `dxf` crate did not read.
    pub fn left(&self, kind: &str) -> usize {
        self.by_type.get(kind).map_or(0, VecDeque::len)
    }

    /// A sentence for an error of the `dxf` crate, with its line and section where it
    /// gives one.
    pub fn explain(&self, e: &DxfError) -> String {
        let at = |l: usize| {
            if self.lines.is_empty() {
                format!("byte {l}")
            } else {
                format!("line {l}{}", self.context(l))
            }
        };
        let text = |l: usize| {
            self.lines
                .get(l.wrapping_sub(1))
                .map_or_else(|| "nothing".to_string(), |s| quote(s))
        };
        let code = |l: usize| {
            self.lines
                .get(l.wrapping_sub(2))
                .map_or_else(String::new, |s| {
                    format!(" (the value of group code {})", s.trim())
                })
        };
        match e {
            DxfError::ParseFloatError(_, l) => {
                format!("{}: {} is not a number{}", at(*l), text(*l), code(*l))
            }
            DxfError::ParseIntError(_, l) => {
                format!("{}: {} is not an integer{}", at(*l), text(*l), code(*l))
            }
            DxfError::UnexpectedCodePair(cp, expected) => format!(
                "{}: {}/{} was not expected there ({expected})",
                at(cp.offset),
                cp.code,
                cp.value
            ),
            DxfError::UnexpectedEnumValue(l) => format!(
                "{}: group code {} is not one DXF defines",
                at(l.saturating_sub(1)),
                text(l.saturating_sub(1))
            ),
            DxfError::UnexpectedCode(c, l) => {
                format!("{}: group code {c} was not expected there", at(*l))
            }
            DxfError::ParseError(l)
            | DxfError::UnexpectedByte(_, l)
            | DxfError::ExpectedTableType(l)
            | DxfError::WrongValueType(l) => format!("{}: {e}", at(*l)),
            other => other.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        Layout::scan(text.as_bytes()).unwrap_err()
    }

    #[test]
    fn sections_and_their_ends_are_named() {
        let ok = "0\nSECTION\n2\nENTITIES\n0\nLINE\n10\n0\n0\nENDSEC\n0\nEOF\n";
        let mut l = Layout::scan(ok.as_bytes()).unwrap();
        assert_eq!(l.next_entity("LINE"), Some((5, false)));
        assert_eq!(l.next_entity("LINE"), None);
        assert!(
            err("0\nSECTION\n2\nHEADER\n9\n$ACADVER\n1\nAC1009\n0\nEOF\n")
                .contains("0/EOF at line 9) inside the HEADER section begun at line 1")
        );
        assert!(err("0\nSECTION\n2\nENTITIES\n0\nLINE\n10\n")
            .contains("ends at line 7 (in the ENTITIES section begun at line 1) with group code 10, before its value"));
        assert!(err("0\nSECTION\n2\nENTITIES\n0\nENDSEC\n").contains(
            "ends at line 6 after the ENTITIES section (lines 1 to 5), without the 0/EOF"
        ));
        assert!(err("0\nSECTION\n2\nENTITIES\n0\nLINE\n\n1\n")
            .contains("line 7 (in the ENTITIES section begun at line 1): an empty line"));
        assert!(err("0\nSECTION\n2\nHEADER\n0\nSECTION\n")
            .contains("line 5: a new SECTION begins inside the HEADER section"));
    }
}
