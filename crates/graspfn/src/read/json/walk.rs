//! The JSON part as a `serde_json` value, walked by hand so that every complaint names
//! its place in the file's own terms (`boundary arc 3: 'to' must be [x, y]`).

use crate::curve::arc::{Arc, CircularArc, RationalBezier, MAX_DEGREE};
use crate::error::PartError;
use crate::geom::Point;
use crate::part::LoopInput;
use crate::read::input::PartInput;
use serde_json::{Map, Value};

/// A part not yet validated from an already parsed JSON value.
pub fn input_from_value(value: &Value, default_name: &str) -> Result<PartInput, PartError> {
    let obj = value.as_object().ok_or_else(|| {
        PartError::new(
            "",
            format!(
                "the part file must be a JSON object with a 'boundary' or a 'polygon', not {}",
                type_name(value)
            ),
        )
    })?;
    input_from_object(obj, None, default_name)
}

/// A part not yet validated from the file's top-level object, its outline given where
/// it was read already (by the direct reading) and else read from the object.
pub fn input_from_object(
    obj: &Map<String, Value>,
    outline: Option<LoopInput>,
    default_name: &str,
) -> Result<PartInput, PartError> {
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
    let outline = match outline {
        Some(o) => o,
        None => outline_from_object(obj)?,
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

pub fn arc(v: &Value, place: &str) -> Result<Arc, PartError> {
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

/// The outline from the top-level object: its 'boundary' or its 'polygon'.
fn outline_from_object(obj: &Map<String, Value>) -> Result<LoopInput, PartError> {
    Ok(match (obj.get("boundary"), obj.get("polygon")) {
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
    })
}
