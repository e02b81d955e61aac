//! Lengths with their units (CSS Values 4, as SVG 2 takes them): a number and a unit,
//! absolute (`px`, `in`, `cm`, `mm`, `Q`, `pt`, `pc`, or none, which is px) or relative
//! to something a part does not have (a font, a viewport, a line).
//!
//! `svgtypes` knows the units of SVG 1.1 only, so a length in `vw` or `Q` came out as
//! "unexpected data at position 2"; this parser names every unit of CSS and says, in one
//! sentence, why a relative one cannot be used.

use crate::error::PartError;
use crate::read::svg::attribute::{name_of, short};
use crate::read::units;
use roxmltree::{Document, Node};
use std::str::FromStr;

/// A unit of length.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// An absolute unit: its name as graspfn reports it (`mm`, `q`, `px`, …).
    Absolute(&'static str),
    /// A unit relative to something a part does not have: its name as written and what
    /// it is relative to.
    Relative(&'static str, &'static str),
}

/// The CSS units by name (compared without regard to case, as CSS does), and either the
/// name `units` knows them by (absolute) or what they are relative to.
const UNITS: &[(&str, Unit)] = &[
    ("", Unit::Absolute("px")),
    ("px", Unit::Absolute("px")),
    ("in", Unit::Absolute("in")),
    ("cm", Unit::Absolute("cm")),
    ("mm", Unit::Absolute("mm")),
    ("q", Unit::Absolute("q")),
    ("pt", Unit::Absolute("pt")),
    ("pc", Unit::Absolute("pc")),
    ("%", Unit::Relative("%", "the viewport")),
    ("em", Unit::Relative("em", "the font size")),
    ("ex", Unit::Relative("ex", "the font's x-height")),
    ("ch", Unit::Relative("ch", "the font's width of a zero")),
    ("cap", Unit::Relative("cap", "the font's cap height")),
    ("ic", Unit::Relative("ic", "the font's ideograph width")),
    ("rem", Unit::Relative("rem", "the root element's font size")),
    ("lh", Unit::Relative("lh", "the line height")),
    (
        "rlh",
        Unit::Relative("rlh", "the root element's line height"),
    ),
    ("vw", Unit::Relative("vw", "the viewport")),
    ("vh", Unit::Relative("vh", "the viewport")),
    ("vi", Unit::Relative("vi", "the viewport")),
    ("vb", Unit::Relative("vb", "the viewport")),
    ("vmin", Unit::Relative("vmin", "the viewport")),
    ("vmax", Unit::Relative("vmax", "the viewport")),
];

/// A length as written: its number and unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Length {
    /// The number.
    pub number: f64,
    /// The unit.
    pub unit: Unit,
}

/// Why a length could not be read: not a number, or a unit CSS does not have.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BadLength(pub String);

impl Unit {
    /// The length of one unit in millimetres, for an absolute unit.
    pub fn mm(self) -> Option<f64> {
        match self {
            Unit::Absolute(name) => units::mm_per_unit(name),
            Unit::Relative(..) => None,
        }
    }

    /// The length of one unit in px (CSS: 96 px to the inch), for an absolute unit.
    pub fn px(self) -> Option<f64> {
        match self {
            Unit::Absolute("px") => Some(1.0),
            _ => self.mm().map(|mm| mm * 96.0 / 25.4),
        }
    }
}

impl FromStr for Length {
    type Err = BadLength;

    /// A number followed at once by a unit (`12.5mm`, `1e-3in`, `3Q`, `50%`).
    fn from_str(s: &str) -> Result<Length, BadLength> {
        let s = s.trim();
        let split = s
            .char_indices()
            .rev()
            .take_while(|(_, c)| c.is_ascii_alphabetic() || *c == '%')
            .last()
            .map_or(s.len(), |(i, _)| i);
        let (num, unit) = s.split_at(split);
        if num != num.trim_end() {
            return Err(BadLength("a space parts the number from its unit".into()));
        }
        let number = svgtypes::Number::from_str(num)
            .map_err(|_| BadLength(format!("'{}' is not a number", short(num))))?
            .0;
        let lower = unit.to_ascii_lowercase();
        let Some(&(_, unit)) = UNITS.iter().find(|(n, _)| *n == lower) else {
            return Err(BadLength(format!(
                "'{}' is not a unit of length",
                short(unit)
            )));
        };
        Ok(Length { number, unit })
    }
}

/// A length attribute in user units (absolute units converted as CSS does, 96 px to the
/// inch); `None` where the attribute is absent, or `auto` for `rx`/`ry`. A relative
/// unit is refused in a sentence that names the attribute and its value.
pub fn length(doc: &Document, n: Node, key: &str) -> Result<Option<f64>, PartError> {
    let Some(s) = n.attribute(key) else {
        return Ok(None);
    };
    let s = s.trim();
    if s == "auto" && (key == "rx" || key == "ry") {
        return Ok(None);
    }
    let place = || name_of(doc, n);
    let l = Length::from_str(s).map_err(|BadLength(e)| {
        PartError::new(place(), format!("bad {key} '{}': {e}", short(s)))
    })?;
    let px = match l.unit {
        Unit::Absolute(_) => l.unit.px().unwrap_or(1.0),
        Unit::Relative(name, to) => {
            return Err(PartError::new(
                place(),
                format!(
                    "{key} '{}' is in {name}, a unit relative to {to}, which a part does not have: give it in an absolute unit (px or none, mm, cm, Q, in, pt, pc)",
                    short(s)
                ),
            ))
        }
    };
    let v = l.number * px;
    if !v.is_finite() {
        return Err(PartError::new(
            place(),
            format!("{key} '{}' is not a finite number", short(s)),
        ));
    }
    Ok(Some(v))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Length, BadLength> {
        Length::from_str(s)
    }

    #[test]
    fn numbers_and_units_are_split_where_the_letters_begin() {
        assert_eq!(
            parse("1e-3mm").unwrap(),
            Length {
                number: 1e-3,
                unit: Unit::Absolute("mm")
            }
        );
        assert_eq!(parse(" 4Q ").unwrap().unit, Unit::Absolute("q"));
        assert_eq!(parse("2E3").unwrap().number, 2000.0);
        assert_eq!(
            parse("5vw").unwrap().unit,
            Unit::Relative("vw", "the viewport")
        );
        assert_eq!(parse("50%").unwrap().unit.mm(), None);
        assert!(parse("5furlong")
            .unwrap_err()
            .0
            .contains("'furlong' is not a unit"));
        assert!(parse("mm").unwrap_err().0.contains("is not a number"));
        assert!(parse("1 mm").is_err());
    }

    #[test]
    fn a_quarter_millimetre_is_a_quarter_of_a_millimetre() {
        assert_eq!(Unit::Absolute("q").mm(), Some(0.25));
        assert_eq!(Unit::Absolute("px").px(), Some(1.0));
    }
}
