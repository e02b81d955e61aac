//! The JSON part format of the conventions ("Part files"): a polygon shorthand, or a
//! boundary of typed arcs, with optional holes and center of mass.
//!
//! A file is first read straight into its points and arcs ([`direct`]); a file that
//! this fast reading does not take whole (any error, anything unusual) is read again the
//! careful way: the text (after a byte order mark, if any) parsed by `serde_json` into a
//! value that refuses duplicate keys ([`crate::read::strict`]) and then walked by hand
//! ([`walk`]), so that every complaint names its place in the file's own terms
//! (`boundary arc 3: 'to' must be [x, y]`). Syntax errors keep `serde_json`'s line and
//! column. Both readings take the same files to the same part.
//!
//! | module | what |
//! |---|---|
//! | [`direct`] | valid files straight into points and arcs, no value tree |
//! | [`walk`] | the value tree walked, with every error's place |

pub mod direct;
pub mod walk;

use crate::error::PartError;
use crate::part::Part;
use crate::read::input::PartInput;
use crate::read::strict::Strict;
use serde_json::Value;
use walk::input_from_value;

/// Parses a part file's text; `default_name` names a part whose file gives no name.
fn parse_part_bytes(bytes: &[u8], default_name: &str) -> Result<Part, PartError> {
    input_from_bytes(bytes, default_name)?.build()
}

/// Parses a part file's text into a part not yet validated.
pub fn input_from_bytes(bytes: &[u8], default_name: &str) -> Result<PartInput, PartError> {
    // A byte order mark, as editors on Windows write it (and the SVG reader takes).
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(PartError::new("", "the file is empty"));
    }
    if let Some(input) = direct::input(bytes, default_name) {
        return Ok(input);
    }
    let Strict(value) = serde_json::from_slice(bytes).map_err(|e| {
        let what = match e.classify() {
            serde_json::error::Category::Eof => "the JSON ends too early (truncated?)",
            serde_json::error::Category::Io => "could not be read",
            // Only the duplicate keys of `Strict` are data errors.
            serde_json::error::Category::Data => "ambiguous JSON",
            _ => "not valid JSON",
        };
        PartError::new(
            format!("line {}, column {}", e.line(), e.column()),
            format!(
                "{what}: {}{}",
                strip_position(&e.to_string()),
                drawing_hint(bytes)
            ),
        )
    })?;
    input_from_value(&value, default_name)
}

/// Parses a part from a string (see [`parse_part_bytes`]).
pub fn parse_part(text: &str) -> Result<Part, PartError> {
    parse_part_bytes(text.as_bytes(), "part")
}

/// A hint for a drawing read as JSON (from standard input, or a file without the
/// drawing's extension).
fn drawing_hint(bytes: &[u8]) -> &'static str {
    let start = bytes.trim_ascii_start();
    let head = &start[..start.len().min(4096)];
    let has = |w: &[u8]| head.windows(w.len()).any(|x| x == w);
    if start.starts_with(b"<") && has(b"<svg") {
        " (this is an SVG drawing: name the file .svg)"
    } else if start.starts_with(b"0") && has(b"SECTION") {
        " (this is a DXF drawing: name the file .dxf)"
    } else {
        ""
    }
}

fn strip_position(s: &str) -> String {
    match s.find(" at line ") {
        Some(i) => s[..i].to_string(),
        None => s.to_string(),
    }
}

/// A part from an already parsed JSON value.
pub fn part_from_value(value: &Value, default_name: &str) -> Result<Part, PartError> {
    input_from_value(value, default_name)?.build()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;

    fn err(s: &str) -> PartError {
        parse_part(s).unwrap_err()
    }

    #[test]
    fn polygon_shorthand_reads() {
        let p = parse_part(r#"{"name": "tri", "polygon": [[0,0],[1,0],[0,1]]}"#).unwrap();
        assert_eq!(p.name, "tri");
        assert_eq!(p.outline.arcs.len(), 3);
    }

    #[test]
    fn errors_name_the_place() {
        assert!(err("{").message.contains("truncated"));
        assert!(err("[1, 2]").message.contains("JSON object"));
        assert_eq!(
            err(r#"{"polygon": [[0,0],[1,"a"],[0,1]]}"#).place,
            "polygon vertex 1"
        );
        let e = err(r#"{"boundary": [{"type": "spline"}]}"#);
        assert_eq!(e.place, "boundary arc 0");
        assert!(e.message.contains("unknown arc type"));
        let e = err(r#"{"boundary": [{"type": "segment", "from": [0, 0]}]}"#);
        assert!(e.message.contains("missing 'to'"), "{e}");
        let e = err(r#"{"polygon": [[0,0],[1e13,0],[0,1]]}"#);
        assert!(e.message.contains("beyond the limit"), "{e}");
        assert!(err("1e999").message.contains("not valid JSON"));
        let e = err(
            r#"{"boundary": [{"type": "polynomial", "x": [0,1,2,3,4,5,6,7,8,9,10,11], "y": [0]}]}"#,
        );
        assert!(e.message.contains("degree 11"), "{e}");
    }

    #[test]
    fn the_flint_stone_reads_with_arcs_turned_round() {
        let p = parse_part(
            r#"{"boundary": [
            {"type": "polynomial", "x": [0, -3, 3, 1], "y": [0, 9, 3, -2]},
            {"type": "polynomial", "x": [1, 6, 0, -3], "y": [10, -6, -9, 5]},
            {"type": "polynomial", "x": [0, 6, -3, 1], "y": [0, -3, 3, 0]}]}"#,
        )
        .unwrap();
        // Given clockwise, with r running backwards: turned counterclockwise.
        assert_eq!(p.outline.arcs.len(), 3);
        assert!(p.outline.origin.iter().any(|o| o.reversed));
        assert!(crate::part::mass::loop_moments(&p.outline, Point::ZERO).area > 0.0);
    }
}
