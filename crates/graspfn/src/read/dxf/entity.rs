//! One DXF entity as graspfn arcs, exactly: `LINE` a segment; `ARC`, `CIRCLE` and the
//! bulges of `LWPOLYLINE` and 2D `POLYLINE` vertices circular arcs; `ELLIPSE` exact
//! rational quadratic arcs; `SPLINE` rational Bézier pieces ([`super::spline`]).
//!
//! Entities in an object coordinate system with extrusion `(0, 0, −1)` are mirrored into
//! the world's; other extrusions (entities not parallel to the XY plane) are refused.

use crate::curve::arc::{Arc, CircularArc};
use crate::error::PartError;
use crate::geom::{Point, Vec2};
use crate::read::drawing::{is_degenerate, transform_arc, Curve, Ellipse};
use dxf::entities::{Entity, EntityType};
use kurbo::Affine;
use std::f64::consts::TAU;

pub use super::piece::{finite, Piece, ENTITY_LIMIT};

/// The DXF name of an entity's type (`LWPOLYLINE`), as the file writes it after `0`.
pub fn dxf_type(e: &EntityType) -> String {
    let known = match e {
        EntityType::Line(_) => "LINE",
        EntityType::Arc(_) => "ARC",
        EntityType::Circle(_) => "CIRCLE",
        EntityType::Ellipse(_) => "ELLIPSE",
        EntityType::LwPolyline(_) => "LWPOLYLINE",
        EntityType::Polyline(_) => "POLYLINE",
        EntityType::Spline(_) => "SPLINE",
        EntityType::Insert(_) => "INSERT",
        EntityType::ModelPoint(_) => "POINT",
        other => {
            let s = format!("{other:?}");
            let s = s.split(['(', ' ', '{']).next().unwrap_or("entity");
            // The crate's RotatedDimension, RadialDimension, … are all DIMENSION.
            return if s.ends_with("Dimension") {
                "DIMENSION".to_string()
            } else {
                s.to_uppercase()
            };
        }
    };
    known.to_string()
}

/// How messages name an entity: its type and handle (`ARC 2F`) where the file gives one,
/// else the line of the file where it begins (`ARC at line 120`), else its position
/// (`ARC (entity 3)`). `scanned` is what [`super::syntax::Layout`] found of it: its
/// line, and whether the file writes its handle (the `dxf` crate makes one up where it
/// does not, which the user would look for in vain).
pub fn entity_name(kind: &str, e: &Entity, scanned: Option<(usize, bool)>, index: usize) -> String {
    match scanned {
        Some((l, false)) => format!("{kind} at line {l}"),
        _ if e.common.handle.0 != 0 => format!("{kind} {:X}", e.common.handle.0),
        _ => format!("{kind} (entity {index})"),
    }
}

/// The map from an entity's object coordinate system to the world's, for an extrusion
/// direction along ±z; `None` for any other.
fn ocs(n: &dxf::Vector) -> Option<Affine> {
    let len = (n.x * n.x + n.y * n.y + n.z * n.z).sqrt();
    if !len.is_finite() || len == 0.0 {
        return None;
    }
    if n.x.abs() > 1e-9 * len || n.y.abs() > 1e-9 * len {
        return None;
    }
    Some(if n.z > 0.0 {
        Affine::IDENTITY
    } else {
        // The arbitrary axis algorithm for N = (0, 0, −1): x → −x, y → y.
        Affine::new([-1.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    })
}

fn p2(p: &dxf::Point) -> Point {
    Point::new(p.x, p.y)
}

/// A circular arc from `a` to `b` with the polyline bulge `tan(θ/4)` (θ the included
/// angle, counterclockwise where positive).
fn bulge_arc(a: Point, b: Point, bulge: f64) -> Arc {
    if bulge == 0.0 {
        return Arc::Segment { from: a, to: b };
    }
    let d = b - a;
    let mid = a.midpoint(b);
    let center = mid + Vec2::new(-d.y, d.x) * ((1.0 - bulge * bulge) / (4.0 * bulge));
    let radius = d.hypot() * (1.0 + bulge * bulge) / (4.0 * bulge.abs());
    let start = (a - center).atan2();
    Arc::Circular(CircularArc {
        center,
        radius,
        start,
        sweep: 4.0 * bulge.atan(),
    })
}

/// Curves from arcs in an entity's coordinates, mapped into the world's, degenerate
/// pieces dropped.
fn push(curves: &mut Vec<Curve>, arc: Arc, m: Affine, place: &str) {
    for a in transform_arc(&arc, m) {
        if !is_degenerate(&a) {
            curves.push(Curve {
                arc: a,
                place: place.to_string(),
            });
        }
    }
}

/// A polyline's pieces from `(point, bulge)` vertices.
fn polyline(
    name: &str,
    verts: &[(Point, f64)],
    closed: bool,
    m: Affine,
) -> Result<Option<Piece>, PartError> {
    if verts.len() > ENTITY_LIMIT {
        return Err(PartError::new(
            name,
            format!(
                "{} vertices, more than the limit of {ENTITY_LIMIT}",
                verts.len()
            ),
        ));
    }
    let mut curves = Vec::new();
    let n = verts.len();
    let edges = if closed { n } else { n.saturating_sub(1) };
    for i in 0..edges {
        let (a, bulge) = verts[i];
        let b = verts[(i + 1) % n].0;
        let place = format!("{name} vertex {i}");
        finite(&place, &[a.x, a.y, b.x, b.y, bulge])?;
        if a == b {
            continue;
        }
        push(&mut curves, bulge_arc(a, b, bulge), m, &place);
    }
    Ok(Piece::new(name, curves, closed))
}

fn off_plane(name: &str) -> PartError {
    PartError::new(
        name,
        "does not lie in the XY plane (its extrusion direction is not ±z)",
    )
}

/// The geometry of one entity named `name`, `None` for entities that bound nothing.
pub fn piece(e: &Entity, name: &str) -> Result<Option<Piece>, PartError> {
    let single = |arc: Arc, m: Affine, closed: bool| {
        let mut curves = vec![];
        push(&mut curves, arc, m, name);
        Piece::new(name, curves, closed)
    };
    Ok(match &e.specific {
        EntityType::Line(l) => {
            let (a, b) = (p2(&l.p1), p2(&l.p2));
            finite(name, &[a.x, a.y, b.x, b.y])?;
            single(Arc::Segment { from: a, to: b }, Affine::IDENTITY, false)
        }
        EntityType::Arc(a) => {
            let m = ocs(&a.normal).ok_or_else(|| off_plane(name))?;
            finite(
                name,
                &[a.center.x, a.center.y, a.radius, a.start_angle, a.end_angle],
            )?;
            if a.radius <= 0.0 {
                return Err(PartError::new(name, "the radius must be positive"));
            }
            let sweep = (a.end_angle - a.start_angle).rem_euclid(360.0);
            if sweep == 0.0 {
                return Err(PartError::new(
                    name,
                    "the arc has zero length (its start and end angles are equal)",
                ));
            }
            let arc = Arc::Circular(CircularArc {
                center: p2(&a.center),
                radius: a.radius,
                start: a.start_angle.to_radians(),
                sweep: sweep.to_radians(),
            });
            single(arc, m, false)
        }
        EntityType::Circle(c) => {
            let m = ocs(&c.normal).ok_or_else(|| off_plane(name))?;
            finite(name, &[c.center.x, c.center.y, c.radius])?;
            if c.radius <= 0.0 {
                return Err(PartError::new(name, "the radius must be positive"));
            }
            let arc = Arc::Circular(CircularArc {
                center: p2(&c.center),
                radius: c.radius,
                start: 0.0,
                sweep: TAU,
            });
            single(arc, m, true)
        }
        EntityType::Ellipse(el) => ellipse(el, name)?,
        EntityType::LwPolyline(p) => {
            let m = ocs(&p.extrusion_direction).ok_or_else(|| off_plane(name))?;
            let verts: Vec<(Point, f64)> = p
                .vertices
                .iter()
                .map(|v| (Point::new(v.x, v.y), v.bulge))
                .collect();
            polyline(name, &verts, p.flags & 1 != 0, m)?
        }
        EntityType::Polyline(p) => {
            if p.flags & (16 | 64) != 0 {
                return Err(PartError::new(
                    name,
                    "a polygon or polyface mesh is a surface, not an outline",
                ));
            }
            let three_d = p.flags & 8 != 0;
            let m = if three_d {
                Affine::IDENTITY
            } else {
                ocs(&p.normal).ok_or_else(|| off_plane(name))?
            };
            let verts: Vec<(Point, f64)> = p
                .vertices()
                .filter(|v| v.flags & 16 == 0)
                .map(|v| (p2(&v.location), if three_d { 0.0 } else { v.bulge }))
                .collect();
            polyline(name, &verts, p.flags & 1 != 0, m)?
        }
        EntityType::Spline(s) => super::spline::piece(name, s)?,
        _ => None,
    })
}

/// An `ELLIPSE`: its center, major axis (a vector from the center), the ratio of the
/// minor axis to it, and start and end parameters (radians; the whole ellipse where
/// they are `2π` apart).
fn ellipse(el: &dxf::entities::Ellipse, name: &str) -> Result<Option<Piece>, PartError> {
    let n = &el.normal;
    ocs(n).ok_or_else(|| off_plane(name))?;
    let u = Vec2::new(el.major_axis.x, el.major_axis.y);
    let r = el.minor_axis_ratio;
    finite(
        name,
        &[
            el.center.x,
            el.center.y,
            u.x,
            u.y,
            r,
            el.start_parameter,
            el.end_parameter,
        ],
    )?;
    if u.hypot() == 0.0 {
        return Err(PartError::new(name, "the major axis has zero length"));
    }
    if !(r > 0.0 && r <= 1.0 + 1e-9) {
        return Err(PartError::new(
            name,
            format!("the minor-to-major axis ratio {r} is not in (0, 1]"),
        ));
    }
    let s = if n.z > 0.0 { 1.0 } else { -1.0 };
    let v = Vec2::new(-u.y, u.x) * (s * r);
    let (t0, t1) = (el.start_parameter, el.end_parameter);
    let mut dt = (t1 - t0).rem_euclid(TAU);
    let full = dt == 0.0 || (TAU - dt) <= 1e-12 || (t1 - t0 - TAU).abs() <= 1e-12;
    if full {
        dt = TAU;
    }
    let ell = Ellipse {
        c: p2(&el.center),
        u,
        v,
        t0,
        dt,
    };
    let mut curves = vec![];
    for a in ell.to_arcs(None, if full { Some(ell.start()) } else { None }) {
        push(&mut curves, a, Affine::IDENTITY, name);
    }
    Ok(Piece::new(name, curves, full))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bulge_of_one_is_a_half_circle_to_the_left() {
        let Arc::Circular(c) = bulge_arc(Point::new(0.0, 0.0), Point::new(2.0, 0.0), 1.0) else {
            panic!()
        };
        assert!((c.center - Point::new(1.0, 0.0)).hypot() < 1e-15);
        assert!((c.radius - 1.0).abs() < 1e-15);
        assert!((c.sweep - std::f64::consts::PI).abs() < 1e-15);
        // Counterclockwise from (0, 0) to (2, 0) about (1, 0) passes below: (1, −1).
        assert!((c.point(0.5) - Point::new(1.0, -1.0)).hypot() < 1e-15);
        let Arc::Circular(c) = bulge_arc(Point::new(0.0, 0.0), Point::new(2.0, 0.0), -0.5) else {
            panic!()
        };
        assert!((Arc::Circular(c).end() - Point::new(2.0, 0.0)).hypot() < 1e-14);
        assert!(c.sweep < 0.0);
    }
}
