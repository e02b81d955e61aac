//! Path data (`M L H V C S Q T A Z`, absolute and relative) as subpaths of exact arcs:
//! lines stay segments, `Q`/`T` and `C`/`S` stay Bézier curves, elliptical arcs become
//! exact rational quadratic arcs.

use crate::curve::arc::{Arc, RationalBezier};
use crate::error::PartError;
use crate::geom::{Point, Vec2};
use crate::part::ARC_LIMIT;
use crate::read::drawing::Ellipse;
use std::f64::consts::TAU;
use svgtypes::{PathParser, PathSegment};

/// A piece of a subpath in the element's own coordinates.
#[derive(Clone, Debug)]
pub enum Local {
    Arc(Arc),
    Ellipse(Ellipse, Point, Point),
}

/// A subpath in the element's coordinates: its pieces and their names.
#[derive(Clone, Debug, Default)]
pub struct Sub {
    /// The pieces, each with the name of the command (or shape side) it came from.
    pub pieces: Vec<(Local, String)>,
    /// Where the subpath starts.
    pub start: Point,
    /// Where it ends.
    pub end: Point,
    /// Whether it was closed (`Z`, or a closed shape).
    pub closed: bool,
}

pub fn seg(from: Point, to: Point) -> Local {
    Local::Arc(Arc::Segment { from, to })
}

pub fn ellipse_piece(c: Point, rx: f64, ry: f64, t0: f64, dt: f64) -> Local {
    let e = Ellipse {
        c,
        u: Vec2::new(rx, 0.0),
        v: Vec2::new(0.0, ry),
        t0,
        dt,
    };
    Local::Ellipse(e, e.start(), e.end())
}

pub fn letter(s: &PathSegment) -> char {
    let (c, abs) = match *s {
        PathSegment::MoveTo { abs, .. } => ('M', abs),
        PathSegment::LineTo { abs, .. } => ('L', abs),
        PathSegment::HorizontalLineTo { abs, .. } => ('H', abs),
        PathSegment::VerticalLineTo { abs, .. } => ('V', abs),
        PathSegment::CurveTo { abs, .. } => ('C', abs),
        PathSegment::SmoothCurveTo { abs, .. } => ('S', abs),
        PathSegment::Quadratic { abs, .. } => ('Q', abs),
        PathSegment::SmoothQuadratic { abs, .. } => ('T', abs),
        PathSegment::EllipticalArc { abs, .. } => ('A', abs),
        PathSegment::ClosePath { abs } => ('Z', abs),
    };
    if abs {
        c
    } else {
        c.to_ascii_lowercase()
    }
}

/// The subpaths of path data. Commands are counted from 0 as they are written, an
/// implicit repetition (`L 1 2 3 4`) counting as a command of its own.
pub fn path(name: &str, d: &str) -> Result<Vec<Sub>, PartError> {
    let mut subs: Vec<Sub> = Vec::new();
    let mut cur: Option<Sub> = None;
    let mut pos = Point::ZERO;
    let mut started = false;
    // The reflected control points of S and T.
    let mut last_cubic: Option<Point> = None;
    let mut last_quad: Option<Point> = None;
    let mut count = 0usize;
    for (k, s) in PathParser::from(d).enumerate() {
        let s = s.map_err(|e| PartError::new(name, format!("bad path data: {e}")))?;
        count += 1;
        if count > ARC_LIMIT {
            return Err(PartError::new(
                name,
                format!("more than {ARC_LIMIT} path commands, the limit"),
            ));
        }
        let place = format!("{name} command {k} ({})", letter(&s));
        let at = |abs: bool, x: f64, y: f64| {
            if abs {
                Point::new(x, y)
            } else {
                Point::new(pos.x + x, pos.y + y)
            }
        };
        if let PathSegment::MoveTo { abs, x, y } = s {
            if let Some(sub) = cur.take() {
                subs.push(sub);
            }
            pos = at(abs, x, y);
            started = true;
            cur = Some(Sub {
                start: pos,
                end: pos,
                ..Sub::default()
            });
            last_cubic = None;
            last_quad = None;
            continue;
        }
        if !started {
            return Err(PartError::new(
                &place,
                "path data must begin with a moveto (M or m)",
            ));
        }
        let sub = cur.get_or_insert_with(|| Sub {
            start: pos,
            end: pos,
            ..Sub::default()
        });
        let (mut cubic, mut quad) = (None, None);
        let (piece, to) = match s {
            PathSegment::MoveTo { .. } => unreachable!("handled above"),
            PathSegment::LineTo { abs, x, y } => {
                let to = at(abs, x, y);
                (seg(pos, to), to)
            }
            PathSegment::HorizontalLineTo { abs, x } => {
                let to = Point::new(if abs { x } else { pos.x + x }, pos.y);
                (seg(pos, to), to)
            }
            PathSegment::VerticalLineTo { abs, y } => {
                let to = Point::new(pos.x, if abs { y } else { pos.y + y });
                (seg(pos, to), to)
            }
            PathSegment::CurveTo {
                abs,
                x1,
                y1,
                x2,
                y2,
                x,
                y,
            } => {
                let (p1, p2, to) = (at(abs, x1, y1), at(abs, x2, y2), at(abs, x, y));
                cubic = Some(p2);
                (bezier(&[pos, p1, p2, to]), to)
            }
            PathSegment::SmoothCurveTo { abs, x2, y2, x, y } => {
                let p1 = last_cubic.map_or(pos, |c| reflect(c, pos));
                let (p2, to) = (at(abs, x2, y2), at(abs, x, y));
                cubic = Some(p2);
                (bezier(&[pos, p1, p2, to]), to)
            }
            PathSegment::Quadratic { abs, x1, y1, x, y } => {
                let (p1, to) = (at(abs, x1, y1), at(abs, x, y));
                quad = Some(p1);
                (bezier(&[pos, p1, to]), to)
            }
            PathSegment::SmoothQuadratic { abs, x, y } => {
                let p1 = last_quad.map_or(pos, |c| reflect(c, pos));
                let to = at(abs, x, y);
                quad = Some(p1);
                (bezier(&[pos, p1, to]), to)
            }
            PathSegment::EllipticalArc {
                abs,
                rx,
                ry,
                x_axis_rotation,
                large_arc,
                sweep,
                x,
                y,
            } => {
                let to = at(abs, x, y);
                (
                    svg_arc(pos, to, rx, ry, x_axis_rotation, large_arc, sweep),
                    to,
                )
            }
            PathSegment::ClosePath { .. } => {
                let from = pos;
                sub.pieces.push((seg(from, sub.start), place));
                sub.closed = true;
                sub.end = sub.start;
                pos = sub.start;
                if let Some(done) = cur.take() {
                    subs.push(done);
                }
                last_cubic = None;
                last_quad = None;
                continue;
            }
        };
        sub.pieces.push((piece, place));
        pos = to;
        sub.end = to;
        last_cubic = cubic;
        last_quad = quad;
    }
    if let Some(sub) = cur.take() {
        subs.push(sub);
    }
    Ok(subs)
}

pub fn reflect(c: Point, about: Point) -> Point {
    Point::new(2.0 * about.x - c.x, 2.0 * about.y - c.y)
}

pub fn bezier(p: &[Point]) -> Local {
    Local::Arc(Arc::Bezier(RationalBezier::from_points(p)))
}

/// An SVG elliptical arc from endpoint to center parameterisation (SVG 2, "Elliptical
/// arc implementation notes"): radii scaled up where too small, a segment where a radius
/// is zero.
pub fn svg_arc(
    from: Point,
    to: Point,
    rx: f64,
    ry: f64,
    rotation_deg: f64,
    large: bool,
    sweep: bool,
) -> Local {
    let (mut rx, mut ry) = (rx.abs(), ry.abs());
    if from == to {
        return seg(from, to);
    }
    if rx == 0.0 || ry == 0.0 || !rx.is_finite() || !ry.is_finite() {
        return seg(from, to);
    }
    let phi = rotation_deg.to_radians();
    let (sp, cp) = phi.sin_cos();
    let hx = (from.x - to.x) / 2.0;
    let hy = (from.y - to.y) / 2.0;
    let x1 = cp * hx + sp * hy;
    let y1 = -sp * hx + cp * hy;
    let lambda = (x1 / rx).powi(2) + (y1 / ry).powi(2);
    if lambda > 1.0 {
        let s = lambda.sqrt();
        rx *= s;
        ry *= s;
    }
    let (rx2, ry2) = (rx * rx, ry * ry);
    let num = rx2 * ry2 - rx2 * y1 * y1 - ry2 * x1 * x1;
    let den = rx2 * y1 * y1 + ry2 * x1 * x1;
    let mut coef = if den > 0.0 {
        (num / den).max(0.0).sqrt()
    } else {
        0.0
    };
    if large == sweep {
        coef = -coef;
    }
    let cxp = coef * rx * y1 / ry;
    let cyp = -coef * ry * x1 / rx;
    let c = Point::new(
        cp * cxp - sp * cyp + (from.x + to.x) / 2.0,
        sp * cxp + cp * cyp + (from.y + to.y) / 2.0,
    );
    let ang = |ux: f64, uy: f64| uy.atan2(ux);
    let t0 = ang((x1 - cxp) / rx, (y1 - cyp) / ry);
    let t1 = ang((-x1 - cxp) / rx, (-y1 - cyp) / ry);
    let mut dt = t1 - t0;
    if sweep && dt < 0.0 {
        dt += TAU;
    } else if !sweep && dt > 0.0 {
        dt -= TAU;
    }
    let e = Ellipse {
        c,
        u: Vec2::new(rx * cp, rx * sp),
        v: Vec2::new(-ry * sp, ry * cp),
        t0,
        dt,
    };
    Local::Ellipse(e, from, to)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn subs(d: &str) -> Vec<Sub> {
        path("path#p", d).unwrap()
    }

    fn end_of(l: &Local) -> Point {
        match l {
            Local::Arc(a) => a.end(),
            Local::Ellipse(_, _, to) => *to,
        }
    }

    #[test]
    fn relative_and_absolute_commands_agree() {
        let a = subs("M 10 10 L 20 10 H 30 V 20 C 30 30 20 30 20 25 S 10 20 10 15 Q 5 10 10 10 Z");
        let b =
            subs("m 10 10 l 10 0 h 10 v 10 c 0 10 -10 10 -10 5 s -10 -5 -10 -10 q -5 -5 0 -5 z");
        assert_eq!(a.len(), 1);
        assert_eq!(b.len(), 1);
        assert!(a[0].closed && b[0].closed);
        assert_eq!(a[0].pieces.len(), b[0].pieces.len());
        for (p, q) in a[0].pieces.iter().zip(&b[0].pieces) {
            assert!((end_of(&p.0) - end_of(&q.0)).hypot() < 1e-12);
        }
        assert_eq!(a[0].pieces[4].1, "path#p command 5 (S)");
        assert_eq!(b[0].pieces[4].1, "path#p command 5 (s)");
    }

    #[test]
    fn smooth_commands_reflect_the_previous_control_point() {
        let s = subs("M 0 0 C 1 1 2 1 3 0 S 5 -1 6 0 T 8 0");
        let Local::Arc(Arc::Bezier(b)) = &s[0].pieces[1].0 else {
            panic!()
        };
        assert_eq!(b.ctrl[1], [4.0, -1.0, 1.0]);
        // T after a cubic: no quadratic control point to reflect, so the current point.
        let Local::Arc(Arc::Bezier(t)) = &s[0].pieces[2].0 else {
            panic!()
        };
        assert_eq!(t.ctrl[1], [6.0, 0.0, 1.0]);
    }

    #[test]
    fn an_arc_command_has_the_right_center_and_sweep() {
        // Quarter of a circle of radius 10 about (0, 0), clockwise in y-down terms
        // (sweep-flag 1 = positive angle direction).
        let Local::Ellipse(e, _, _) = svg_arc(
            Point::new(10.0, 0.0),
            Point::new(0.0, 10.0),
            10.0,
            10.0,
            0.0,
            false,
            true,
        ) else {
            panic!()
        };
        assert!(e.c.to_vec2().hypot() < 1e-12);
        assert!((e.dt - FRAC_PI_2).abs() < 1e-12);
        // The large arc the other way round, with radii too small (scaled up).
        let Local::Ellipse(e, _, _) = svg_arc(
            Point::new(-1.0, 0.0),
            Point::new(1.0, 0.0),
            0.5,
            0.5,
            0.0,
            true,
            false,
        ) else {
            panic!()
        };
        assert!((e.u.hypot() - 1.0).abs() < 1e-12 && e.c.to_vec2().hypot() < 1e-12);
        assert!((e.dt + std::f64::consts::PI).abs() < 1e-12);
    }

    #[test]
    fn a_path_that_does_not_start_with_moveto_is_refused() {
        let e = path("path#p", "L 1 2").unwrap_err();
        assert!(
            e.to_string().contains("moveto") || e.message.contains("path data"),
            "{e}"
        );
    }
}
