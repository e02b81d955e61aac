//! Units of length: the names graspfn knows, and `--units`.
//!
//! Where a file says how long its unit is, `--units U` converts the coordinates to `U`;
//! where it does not, `--units U` only says that the coordinates are in `U`.

use crate::error::PartError;
use crate::read::input::{PartInput, ReadOptions};

/// The units graspfn can convert between: names (the first is the one reported), and
/// the length of one unit in millimetres.
const UNITS: &[(&[&str], f64)] = &[
    (
        &[
            "mm",
            "millimeter",
            "millimeters",
            "millimetre",
            "millimetres",
        ],
        1.0,
    ),
    (
        &[
            "cm",
            "centimeter",
            "centimeters",
            "centimetre",
            "centimetres",
        ],
        10.0,
    ),
    (
        &["dm", "decimeter", "decimeters", "decimetre", "decimetres"],
        100.0,
    ),
    (&["m", "meter", "meters", "metre", "metres"], 1000.0),
    (
        &["km", "kilometer", "kilometers", "kilometre", "kilometres"],
        1e6,
    ),
    (
        &["um", "µm", "micron", "microns", "micrometer", "micrometers"],
        1e-3,
    ),
    (
        &["nm", "nanometer", "nanometers", "nanometre", "nanometres"],
        1e-6,
    ),
    (&["in", "inch", "inches"], 25.4),
    (&["ft", "foot", "feet"], 304.8),
    (&["yd", "yard", "yards"], 914.4),
    (&["mi", "mile", "miles"], 1_609_344.0),
    (&["mil", "mils", "thou"], 0.0254),
    (&["pt", "point", "points"], 25.4 / 72.0),
    (&["pc", "pica", "picas"], 25.4 / 6.0),
    (&["px", "pixel", "pixels"], 25.4 / 96.0),
    (&["q"], 0.25),
];

/// A unit that graspfn knows: its reported name and its length in millimetres.
fn lookup(name: &str) -> Option<(&'static str, f64)> {
    let n = name.trim().to_lowercase();
    UNITS
        .iter()
        .find(|(names, _)| names.contains(&n.as_str()))
        .map(|(names, mm)| (names[0], *mm))
}

/// The length of one `name` in millimetres, for a known unit.
pub fn mm_per_unit(name: &str) -> Option<f64> {
    lookup(name).map(|u| u.1)
}

fn known_names() -> String {
    UNITS
        .iter()
        .map(|(n, _)| n[0])
        .collect::<Vec<_>>()
        .join(", ")
}

/// Applies `--units`: `source_mm` is the length of one file coordinate in millimetres,
/// where the file says it. Without `--units` the input is unchanged.
pub fn apply_to_input(
    input: PartInput,
    source_mm: Option<f64>,
    opts: &ReadOptions,
) -> Result<PartInput, PartError> {
    let Some(want) = &opts.units else {
        return Ok(input);
    };
    match (source_mm, lookup(want)) {
        (Some(src), Some((name, mm))) => {
            let mut out = input.scaled(src / mm);
            out.units = Some(name.to_string());
            Ok(out)
        }
        (Some(_), None) => Err(PartError::new(
            "--units",
            format!(
                "'{want}' is not a unit graspfn can convert to (known: {})",
                known_names()
            ),
        )),
        (None, known) => {
            let mut out = input;
            out.units = Some(known.map(|k| k.0.to_string()).unwrap_or(want.clone()));
            Ok(out)
        }
    }
}

/// How many of the part's units one unit of the file is: the factor by which
/// [`apply_to_input`] scales the coordinates (1 where it leaves them as they are).
pub fn part_per_file(source_mm: Option<f64>, opts: &ReadOptions) -> f64 {
    match (source_mm, opts.units.as_deref().and_then(lookup)) {
        (Some(src), Some((_, mm))) => src / mm,
        _ => 1.0,
    }
}

/// The join tolerance in the file's own units: `--join-tolerance`, a length in the
/// part's units (those graspfn reports, after `--units`), converted back; else
/// [`JOIN_DRAWING_REL`](crate::tolerance::JOIN_DRAWING_REL) of `size`, the drawing's
/// size in the file's units. A tolerance that is not a positive length is refused.
pub fn join_tolerance(
    size: f64,
    source_mm: Option<f64>,
    opts: &ReadOptions,
) -> Result<f64, PartError> {
    match opts.join_tolerance {
        None => Ok(crate::tolerance::JOIN_DRAWING_REL * size),
        Some(t) if t.is_finite() && t > 0.0 => Ok(t / part_per_file(source_mm, opts)),
        Some(t) => Err(PartError::new(
            "--join-tolerance",
            format!("{t} is not a positive length"),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_are_known_by_their_names() {
        assert_eq!(lookup("MM"), Some(("mm", 1.0)));
        assert_eq!(lookup("inches"), Some(("in", 25.4)));
        assert_eq!(mm_per_unit("px"), Some(25.4 / 96.0));
        assert_eq!(lookup("furlong"), None);
    }

    #[test]
    fn the_join_tolerance_is_given_in_the_parts_units() {
        let opts = |units: Option<&str>, t: Option<f64>| ReadOptions {
            units: units.map(str::to_string),
            join_tolerance: t,
            ..ReadOptions::default()
        };
        // A file unit of 10 mm read in cm: 1 file unit is 1 cm, so 0.5 cm is 0.5 units.
        assert_eq!(part_per_file(Some(10.0), &opts(Some("cm"), None)), 1.0);
        assert_eq!(
            join_tolerance(1.0, Some(10.0), &opts(Some("mm"), Some(0.5))),
            Ok(0.05)
        );
        // Without --units the part's units are the file's.
        assert_eq!(
            join_tolerance(1.0, Some(10.0), &opts(None, Some(0.5))),
            Ok(0.5)
        );
        assert_eq!(join_tolerance(3.0, None, &opts(None, None)), Ok(3e-6));
        assert!(join_tolerance(1.0, None, &opts(None, Some(-1.0))).is_err());
        assert!(join_tolerance(1.0, None, &opts(None, Some(f64::NAN))).is_err());
    }
}
