//! Attributes of SVG elements: lengths with their units, and the names by which
//! messages call elements and quote the file.

use crate::error::PartError;
use crate::read::units;
use roxmltree::{Document, Node};
use std::str::FromStr;
use svgtypes::{Length, LengthUnit};

/// The length of an absolute unit in millimetres (a bare number is in px).
pub fn absolute_mm(u: LengthUnit) -> Option<f64> {
    match u {
        LengthUnit::Em | LengthUnit::Ex | LengthUnit::Percent => None,
        _ => Some(unit_name(u).1),
    }
}

pub fn unit_name(u: LengthUnit) -> (&'static str, f64) {
    let name = match u {
        LengthUnit::In => "in",
        LengthUnit::Cm => "cm",
        LengthUnit::Mm => "mm",
        LengthUnit::Pt => "pt",
        LengthUnit::Pc => "pc",
        _ => "px",
    };
    (name, units::mm_per_unit(name).unwrap_or(1.0))
}

/// Control characters shown as escapes, so that a message stays on one line.
pub fn one_line(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

pub fn short(s: &str) -> String {
    if s.chars().count() > 40 {
        format!("{}…", s.chars().take(40).collect::<String>())
    } else {
        s.to_string()
    }
}

/// How errors and warnings name an element: `path#outline`, or `path at line 12`.
pub fn name_of(doc: &Document, n: Node) -> String {
    let tag = n.tag_name().name();
    match n.attribute("id") {
        Some(id) if !id.is_empty() => format!("{tag}#{id}"),
        _ => format!("{tag} at line {}", doc.text_pos_at(n.range().start).row),
    }
}

/// A length attribute in user units (absolute units converted as CSS does: 96 px per
/// inch); `None` where the attribute is absent.
pub fn length(doc: &Document, n: Node, key: &str) -> Result<Option<f64>, PartError> {
    let Some(s) = n.attribute(key) else {
        return Ok(None);
    };
    let s = s.trim();
    if s == "auto" && (key == "rx" || key == "ry") {
        return Ok(None);
    }
    let l = Length::from_str(s)
        .map_err(|e| PartError::new(name_of(doc, n), format!("bad {key} '{}': {e}", short(s))))?;
    let Some(mm) = absolute_mm(l.unit) else {
        return Err(PartError::new(
            name_of(doc, n),
            format!(
                "{key} '{}': lengths relative to the font or the viewport are not supported",
                short(s)
            ),
        ));
    };
    let v = l.number * mm * 96.0 / 25.4;
    if !v.is_finite() {
        return Err(PartError::new(
            name_of(doc, n),
            format!("{key} '{}' is not a finite number", short(s)),
        ));
    }
    Ok(Some(v))
}
