//! A `SPLINE` entity (a NURBS curve: degree, knots, control points, weights) as rational
//! Bézier pieces by knot insertion ([`crate::read::nurbs`]), exact up to rounding. A
//! spline given by fit points alone is refused: its curve is the CAD program's fitting,
//! which the file does not state.

use super::piece::{finite, Piece, ENTITY_LIMIT};
use crate::curve::arc::{Arc, RationalBezier, MAX_DEGREE};
use crate::error::PartError;
use crate::read::drawing::{is_degenerate, Curve};
use crate::read::nurbs;

/// The spline's pieces, `None` where every one is a single point.
pub fn piece(name: &str, s: &dxf::entities::Spline) -> Result<Option<Piece>, PartError> {
    if s.control_points.is_empty() {
        return Err(PartError::new(
            name,
            if s.fit_points.is_empty() {
                "the spline has no control points"
            } else {
                "a spline given by fit points alone is not supported (its curve depends on the CAD program's fitting): save it with control points"
            },
        ));
    }
    let n = s.control_points.len();
    if n > ENTITY_LIMIT || s.knot_values.len() > ENTITY_LIMIT + MAX_DEGREE + 1 {
        return Err(PartError::new(
            name,
            format!("{n} control points, more than the limit of {ENTITY_LIMIT}"),
        ));
    }
    if s.degree_of_curve < 1 {
        return Err(PartError::new(
            name,
            format!(
                "degree {}: a spline has degree 1 or more",
                s.degree_of_curve
            ),
        ));
    }
    if s.degree_of_curve as usize > MAX_DEGREE {
        return Err(PartError::new(
            name,
            format!(
                "degree {} is above the limit of {MAX_DEGREE}",
                s.degree_of_curve
            ),
        ));
    }
    let p = s.degree_of_curve as usize;
    let weights: Vec<f64> = if s.weight_values.is_empty() {
        vec![1.0; n]
    } else if s.weight_values.len() == n {
        s.weight_values.clone()
    } else {
        return Err(PartError::new(
            name,
            format!("{} weights for {n} control points", s.weight_values.len()),
        ));
    };
    if let Some(i) = weights.iter().position(|w| !(w.is_finite() && *w > 0.0)) {
        return Err(PartError::new(
            name,
            format!("weight {i} is {}: weights must be positive", weights[i]),
        ));
    }
    let ctrl: Vec<[f64; 3]> = s
        .control_points
        .iter()
        .zip(&weights)
        .map(|(c, &w)| [w * c.x, w * c.y, w])
        .collect();
    finite(name, &ctrl.iter().flatten().copied().collect::<Vec<_>>())?;
    let pieces = nurbs::to_beziers(p, &s.knot_values, &ctrl)
        .map_err(|m| PartError::new(name, format!("bad spline: {m}")))?;
    let mut curves = Vec::new();
    for (k, b) in pieces.into_iter().enumerate() {
        let arc = Arc::Bezier(RationalBezier { ctrl: b });
        let place = format!("{name} piece {k}");
        if !is_degenerate(&arc) {
            curves.push(Curve { arc, place });
        }
    }
    Ok(Piece::new(name, curves, false))
}
