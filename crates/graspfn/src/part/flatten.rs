//! Curved boundaries flattened for the simplicity test: polylines whose every chord
//! stays within a given distance of the arc it replaces (never used to find extrema).

use crate::curve::arc::{point_of, Arc, RationalBezier, MAX_DEGREE};
use crate::curve::bezier::split_ctrl;
use crate::curve::piece::positive_weights;
use crate::geom::{orient, Point};
use crate::part::boundary::Loop;

/// Curved arcs are flattened within this fraction of the part's size to test that the
/// boundary is simple (two parts of a boundary closer than that count as touching).
pub const FLATNESS: f64 = 1e-7;

/// The most points a flattened boundary may have.
pub const FLAT_LIMIT: usize = 20_000_000;

/// A loop's points for the simplicity test: its vertices, with curved arcs flattened so
/// that every chord stays within `flat` of the arc; and for each segment, the arc it
/// belongs to.
pub fn flatten_loop(l: &Loop, flat: f64) -> (Vec<Point>, Vec<usize>) {
    let mut pts = Vec::with_capacity(l.arcs.len());
    let mut owner = Vec::with_capacity(l.arcs.len());
    for (i, a) in l.arcs.iter().enumerate() {
        match a {
            Arc::Segment { from, .. } => {
                pts.push(*from);
                owner.push(i);
            }
            _ => {
                let start = pts.len();
                flatten_arc(a, flat, &mut pts);
                owner.resize(pts.len(), i);
                if pts.len() == start {
                    pts.push(a.start());
                    owner.push(i);
                }
            }
        }
        if pts.len() > FLAT_LIMIT {
            break;
        }
    }
    // Consecutive duplicates (a flattened arc's end is the next arc's start), dropped in
    // place: no second copy of a large boundary.
    let mut kept = 0;
    for k in 0..pts.len() {
        if kept == 0 || pts[kept - 1] != pts[k] {
            pts[kept] = pts[k];
            owner[kept] = owner[k];
            kept += 1;
        }
    }
    pts.truncate(kept);
    owner.truncate(kept);
    while pts.len() > 1 && pts.first() == pts.last() {
        pts.pop();
        owner.pop();
    }
    (pts, owner)
}

/// Points along a curved arc from its start (its end excluded), each chord within
/// `flat` of the curve: Bézier pieces are split until their control points lie within
/// `flat` of their chord (the curve lies in their convex hull); circular arcs by angle.
fn flatten_arc(a: &Arc, flat: f64, out: &mut Vec<Point>) {
    match a {
        Arc::Segment { from, .. } => out.push(*from),
        Arc::Circular(c) => {
            // Sagitta r(1 − cos(δ/2)) ≤ flat.
            let d = 2.0 * (1.0 - (flat / c.radius).min(1.0)).acos();
            let k = ((c.sweep.abs() / d.max(1e-6)).ceil() as usize).clamp(2, 1 << 16);
            for j in 0..k {
                out.push(c.point(j as f64 / k as f64));
            }
        }
        Arc::Bezier(b) => {
            let Ok(parts) = positive_weights(b) else {
                out.push(b.point(0.0));
                return;
            };
            for (p, _, _) in parts {
                flatten_bezier(&p, flat, 0, out);
            }
        }
    }
}

fn flatten_bezier(b: &RationalBezier, flat: f64, depth: u32, out: &mut Vec<Point>) {
    flatten_ctrl(&b.ctrl, flat, depth, out)
}

/// [`flatten_bezier`] on control points: the halves on the stack for the degrees the
/// reader takes (the same points as split into curves on the heap).
fn flatten_ctrl(c: &[[f64; 3]], flat: f64, depth: u32, out: &mut Vec<Point>) {
    let p0 = point_of(c, 0.0);
    let p1 = point_of(c, 1.0);
    let chord = p1 - p0;
    let len = chord.hypot();
    let far = c
        .iter()
        .map(|c| {
            let q = Point::new(c[0] / c[2], c[1] / c[2]) - p0;
            if len > 0.0 {
                (q.cross(chord) / len).abs()
            } else {
                q.hypot()
            }
        })
        .fold(0.0, f64::max);
    if (far <= flat && depth >= 1) || depth >= 24 || out.len() > FLAT_LIMIT {
        out.push(p0);
        return;
    }
    let n = c.len();
    if n > MAX_DEGREE + 1 {
        let (l, r) = RationalBezier { ctrl: c.to_vec() }.split(0.5);
        flatten_ctrl(&l.ctrl, flat, depth + 1, out);
        flatten_ctrl(&r.ctrl, flat, depth + 1, out);
        return;
    }
    let mut l = [[0.0; 3]; MAX_DEGREE + 1];
    let mut r = [[0.0; 3]; MAX_DEGREE + 1];
    split_ctrl(c, 0.5, &mut l[..n], &mut r[..n]);
    flatten_ctrl(&l[..n], flat, depth + 1, out);
    flatten_ctrl(&r[..n], flat, depth + 1, out);
}

/// Is `p` strictly inside the simple polygon (crossing number)?
pub fn inside_polygon(poly: &[Point], p: Point) -> bool {
    let n = poly.len();
    let mut inside = false;
    for i in 0..n {
        let a = poly[i];
        let b = poly[(i + 1) % n];
        if (a.y > p.y) != (b.y > p.y) {
            // Sign of the crossing, exactly: is p left of the upward edge?
            let o = orient(a, b, p);
            if (o > 0.0) == (b.y > a.y) {
                inside = !inside;
            }
        }
    }
    inside
}
