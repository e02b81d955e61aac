//! What the HEADER section says about lengths: `$INSUNITS` names the drawing's unit.
//! (`$MEASUREMENT`, imperial or metric, chooses hatch patterns and line types, not a
//! unit, so it is not read.)

use dxf::enums::Units;

/// `$INSUNITS`: the unit's name and its length in millimetres; `None` for a unitless
/// drawing.
pub fn units(u: Units) -> Option<(&'static str, f64)> {
    Some(match u {
        Units::Unitless => return None,
        Units::Inches => ("in", 25.4),
        Units::Feet => ("ft", 304.8),
        Units::Miles => ("mi", 1_609_344.0),
        Units::Millimeters => ("mm", 1.0),
        Units::Centimeters => ("cm", 10.0),
        Units::Meters => ("m", 1000.0),
        Units::Kilometers => ("km", 1e6),
        Units::Microinches => ("microinch", 25.4e-6),
        Units::Mils => ("mil", 0.0254),
        Units::Yards => ("yd", 914.4),
        Units::Angstroms => ("angstrom", 1e-7),
        Units::Nanometers => ("nm", 1e-6),
        Units::Microns => ("um", 1e-3),
        Units::Decimeters => ("dm", 100.0),
        Units::Decameters => ("dam", 1e4),
        Units::Hectometers => ("hm", 1e5),
        Units::Gigameters => ("Gm", 1e12),
        Units::AstronomicalUnits => ("au", 1.495_978_707e14),
        Units::LightYears => ("ly", 9.460_730_472_580_8e18),
        Units::Parsecs => ("pc (parsec)", 3.085_677_581_491_367e19),
        Units::USSurveyFeet => ("US survey ft", 1200.0 / 3937.0 * 1000.0),
        Units::USSurveyInch => ("US survey in", 1000.0 / 39.37),
        Units::USSurveyYard => ("US survey yd", 3600.0 / 3937.0 * 1000.0),
        Units::USSurveyMile => ("US survey mi", 6_336_000.0 / 3937.0 * 1000.0),
    })
}
