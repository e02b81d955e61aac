//! The JSON part format of the conventions ("Part files"): a polygon shorthand, or a
//! boundary of typed arcs, with optional holes and center of mass.
//!
//! The text (after a byte order mark, if any) is parsed by `serde_json` into a value
//! that refuses duplicate keys ([`crate::read::strict`]) and then walked by hand, so that every
//! complaint names its place in the file's own terms (`boundary arc 3: 'to' must be
//! [x, y]`). Syntax errors keep `serde_json`'s line and column.

use crate::curve::arc::{Arc, CircularArc, RationalBezier, MAX_DEGREE};
use crate::error::PartError;
use crate::geom::Point;
use crate::part::{LoopInput, Part};
use crate::read::input::PartInput;
use crate::read::strict::Strict;
use serde_json::{Map, Value};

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

/// A part not yet validated from an already parsed JSON value.
fn input_from_value(value: &Value, default_name: &str) -> Result<PartInput, PartError> {
    let obj = value.as_object().ok_or_else(|| {
        PartError::new(
            "",
            format!(
                "the part file must be a JSON object with a 'boundary' or a 'polygon', not {}",
                type_name(value)
            ),
        )
    })?;
    let name = match obj.get("name") {
        None | Some(Value::Null) => default_name.to_string(),
        Some(Value::String(s)) => s.clone(),
        Some(v) => {
            return Err(PartError::new(
                "name",
                format!("must be a string, not {}", type_name(v)),
            ))
        }
    };
    let units = match obj.get("units") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(s.clone()),
        Some(v) => {
            return Err(PartError::new(
                "units",
                format!("must be a string, not {}", type_name(v)),
            ))
        }
    };
    let outline = match (obj.get("boundary"), obj.get("polygon")) {
        (Some(_), Some(_)) => {
            return Err(PartError::new(
                "",
                "give either 'boundary' or 'polygon', not both",
            ))
        }
        (Some(b), None) => LoopInput::Arcs(arcs(b, "boundary")?),
        (None, Some(p)) => LoopInput::Polygon(points(p, "polygon")?),
        (None, None) => return Err(PartError::new(
            "",
            "the part needs a 'boundary' (a list of arcs) or a 'polygon' (a list of [x, y] points)",
        )),
    };
    let holes = match obj.get("holes") {
        None | Some(Value::Null) => vec![],
        Some(Value::Array(hs)) => hs
            .iter()
            .enumerate()
            .map(|(k, h)| hole(h, &format!("holes[{k}]")))
            .collect::<Result<_, _>>()?,
        Some(v) => {
            return Err(PartError::new(
                "holes",
                format!("must be a list of boundaries, not {}", type_name(v)),
            ))
        }
    };
    let center_of_mass = match obj.get("center_of_mass") {
        None | Some(Value::Null) => None,
        Some(v) => Some(point(v, || "center_of_mass".to_string())?),
    };
    Ok(PartInput {
        name,
        units,
        outline,
        holes,
        center_of_mass,
    })
}

fn hole(v: &Value, place: &str) -> Result<LoopInput, PartError> {
    match v {
        Value::Array(_) => Ok(LoopInput::Arcs(arcs(v, place)?)),
        Value::Object(o) => match (o.get("polygon"), o.get("boundary")) {
            (Some(p), None) => Ok(LoopInput::Polygon(points(p, place)?)),
            (None, Some(b)) => Ok(LoopInput::Arcs(arcs(b, place)?)),
            _ => Err(PartError::new(
                place,
                "a hole is a list of arcs, or an object with a 'polygon' or a 'boundary'",
            )),
        },
        _ => Err(PartError::new(
            place,
            format!(
                "a hole is a list of arcs or {{\"polygon\": …}}, not {}",
                type_name(v)
            ),
        )),
    }
}

fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "an object",
    }
}

fn number(v: &Value, place: impl Fn() -> String) -> Result<f64, PartError> {
    match v {
        Value::Number(n) => n
            .as_f64()
            .ok_or_else(|| PartError::new(place(), "a number out of range")),
        _ => Err(PartError::new(
            place(),
            format!("expected a number, not {}", type_name(v)),
        )),
    }
}

fn point(v: &Value, place: impl Fn() -> String) -> Result<Point, PartError> {
    match v.as_array() {
        Some(a) if a.len() == 2 => Ok(Point::new(number(&a[0], &place)?, number(&a[1], &place)?)),
        _ => Err(PartError::new(
            place(),
            format!("expected a point [x, y], not {}", describe(v)),
        )),
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::Array(a) => format!("a list of {} items", a.len()),
        _ => type_name(v).to_string(),
    }
}

fn points(v: &Value, place: &str) -> Result<Vec<Point>, PartError> {
    let a = v.as_array().ok_or_else(|| {
        PartError::new(
            place,
            format!("must be a list of [x, y] points, not {}", type_name(v)),
        )
    })?;
    a.iter()
        .enumerate()
        .map(|(i, p)| point(p, || format!("{place} vertex {i}")))
        .collect()
}

fn arcs(v: &Value, place: &str) -> Result<Vec<Arc>, PartError> {
    let a = v.as_array().ok_or_else(|| {
        PartError::new(
            place,
            format!("must be a list of arcs, not {}", type_name(v)),
        )
    })?;
    a.iter()
        .enumerate()
        .map(|(i, x)| arc(x, &format!("{place} arc {i}")))
        .collect()
}

fn field<'a>(o: &'a Map<String, Value>, key: &str, place: &str) -> Result<&'a Value, PartError> {
    o.get(key)
        .ok_or_else(|| PartError::new(place, format!("missing '{key}'")))
}

fn numbers(v: &Value, place: &str, key: &str) -> Result<Vec<f64>, PartError> {
    let a = v.as_array().ok_or_else(|| {
        PartError::new(
            place,
            format!("'{key}' must be a list of numbers, not {}", type_name(v)),
        )
    })?;
    if a.is_empty() {
        return Err(PartError::new(place, format!("'{key}' is empty")));
    }
    a.iter()
        .enumerate()
        .map(|(i, x)| number(x, || format!("{place}: '{key}'[{i}]")))
        .collect()
}

fn check_degree(len: usize, place: &str) -> Result<(), PartError> {
    if len > MAX_DEGREE + 1 {
        return Err(PartError::new(
            place,
            format!("degree {} is above the limit of {MAX_DEGREE}", len - 1),
        ));
    }
    Ok(())
}

/// Drops trailing coefficients that are zero in every coordinate.
fn trim(x: &mut Vec<f64>, y: &mut Vec<f64>, w: &mut Vec<f64>) {
    let n = x.len().max(y.len()).max(w.len());
    for v in [&mut *x, &mut *y, &mut *w] {
        v.resize(n, 0.0);
    }
    while x.len() > 1 && x[x.len() - 1] == 0.0 && y[y.len() - 1] == 0.0 && w[w.len() - 1] == 0.0 {
        x.pop();
        y.pop();
        w.pop();
    }
}

fn arc(v: &Value, place: &str) -> Result<Arc, PartError> {
    let o = v.as_object().ok_or_else(|| {
        PartError::new(
            place,
            format!("an arc is an object with a 'type', not {}", type_name(v)),
        )
    })?;
    let ty = match o.get("type") {
        Some(Value::String(s)) => s.as_str(),
        Some(t) => {
            return Err(PartError::new(
                place,
                format!("'type' must be a string, not {}", type_name(t)),
            ))
        }
        None => return Err(PartError::new(place, "missing 'type'")),
    };
    let pt = |key: &str| -> Result<Point, PartError> {
        point(field(o, key, place)?, || format!("{place}: '{key}'"))
    };
    match ty {
        "segment" => Ok(Arc::Segment {
            from: pt("from")?,
            to: pt("to")?,
        }),
        "polynomial" => {
            let mut x = numbers(field(o, "x", place)?, place, "x")?;
            let mut y = numbers(field(o, "y", place)?, place, "y")?;
            check_degree(x.len().max(y.len()), place)?;
            let mut w = vec![1.0];
            trim(&mut x, &mut y, &mut w);
            Ok(Arc::Bezier(RationalBezier::from_power(&x, &y, &w)))
        }
        "rational" => {
            let mut x = numbers(field(o, "x", place)?, place, "x")?;
            let mut y = numbers(field(o, "y", place)?, place, "y")?;
            let mut w = numbers(field(o, "w", place)?, place, "w")?;
            check_degree(x.len().max(y.len()).max(w.len()), place)?;
            trim(&mut x, &mut y, &mut w);
            Ok(Arc::Bezier(RationalBezier::from_power(&x, &y, &w)))
        }
        "bezier" => {
            let pv = field(o, "points", place)?;
            let pa = pv.as_array().ok_or_else(|| {
                PartError::new(place, format!("'points' must be a list, not {}", type_name(pv)))
            })?;
            if pa.len() < 2 {
                return Err(PartError::new(place, "a Bézier arc needs at least two points"));
            }
            check_degree(pa.len(), place)?;
            let pts = pa
                .iter()
                .enumerate()
                .map(|(i, p)| point(p, || format!("{place}: 'points'[{i}]")))
                .collect::<Result<Vec<_>, _>>()?;
            match o.get("weights") {
                None | Some(Value::Null) => Ok(Arc::Bezier(RationalBezier::from_points(&pts))),
                Some(wv) => {
                    let w = numbers(wv, place, "weights")?;
                    if w.len() != pts.len() {
                        return Err(PartError::new(
                            place,
                            format!("{} weights for {} points", w.len(), pts.len()),
                        ));
                    }
                    if let Some(i) = w.iter().position(|&x| x.is_nan() || x <= 0.0) {
                        return Err(PartError::new(
                            format!("{place}: 'weights'[{i}]"),
                            "weights must be positive",
                        ));
                    }
                    Ok(Arc::Bezier(RationalBezier::from_weighted(&pts, &w)))
                }
            }
        }
        "circular_arc" => {
            let center = pt("center")?;
            let radius = number(field(o, "radius", place)?, || format!("{place}: 'radius'"))?;
            let a = number(field(o, "start_deg", place)?, || format!("{place}: 'start_deg'"))?;
            let b = number(field(o, "end_deg", place)?, || format!("{place}: 'end_deg'"))?;
            if radius.is_nan() || radius <= 0.0 || !radius.is_finite() {
                return Err(PartError::new(place, "the radius must be a positive number"));
            }
            if !a.is_finite() || !b.is_finite() || a.abs() > 1e6 || b.abs() > 1e6 {
                return Err(PartError::new(place, "the angles must be finite numbers of degrees"));
            }
            // Counterclockwise from a to b: a sweep of b − a where b > a (at most a whole
            // turn: more would run over the arc twice), and of (b − a) mod 360° where
            // b < a, a whole turn where the two name one direction (360° to 0°).
            if b - a > 360.0 {
                return Err(PartError::new(
                    place,
                    format!(
                        "the arc sweeps {}° (from start_deg {a} to end_deg {b}), more than a whole turn: it would run over itself",
                        b - a
                    ),
                ));
            }
            if a == b {
                return Err(PartError::new(place, "the arc has zero length (start_deg = end_deg)"));
            }
            let sweep = if b > a {
                b - a
            } else {
                match (b - a).rem_euclid(360.0) {
                    0.0 => 360.0,
                    s => s,
                }
            };
            Ok(Arc::Circular(CircularArc {
                center,
                radius,
                start: a.to_radians(),
                sweep: sweep.to_radians(),
            }))
        }
        other => Err(PartError::new(
            place,
            format!(
                "unknown arc type '{other}' (expected segment, polynomial, rational, bezier or circular_arc)"
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
