//! What touches the jaws at an extremum: vertices, points of arcs, or straight edges
//! lying flush, with the contact points the report prints.

use crate::extrema::extremum::{Contact, ContactKind, Which};
use crate::geom::{dir_deriv, normal_of_jaw, Point, HALF_TURN};
use crate::hull::feature::{Edge, Feature, Hull};
use crate::tolerance::Tolerance;

/// What touches a jaw with outward normal `phi`: a flush straight edge, a point of an
/// arc (edge, parameter), or the supporting vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Touch {
    Vertex(usize),
    Flush(usize),
    Arc(usize, f64),
}

fn touch(hull: &Hull, phi: f64, tol: &Tolerance) -> Touch {
    if let Some(e) = hull.flush_edge(phi, tol.angle) {
        return Touch::Flush(e);
    }
    let f = hull.locate(phi);
    match hull.feature(f) {
        Feature::Vertex(v) => Touch::Vertex(v),
        Feature::Edge(e) => match &hull.edges[e] {
            Edge::Segment => Touch::Vertex(e),
            Edge::Arc(_) => Touch::Arc(e, hull.arc_param(f, phi)),
        },
    }
}

/// The foot of the perpendicular from `p` onto segment `ab`, clamped into it.
fn foot(a: Point, b: Point, p: Point) -> Point {
    let d = b - a;
    let t = ((p - a).dot(d) / d.hypot2()).clamp(0.0, 1.0);
    a.lerp(b, t)
}

/// One side's contact: its point (given where the other side touches, for a flush
/// edge), feature, file parameter, and whether it is an arc (curved or flush).
fn side_contact(hull: &Hull, t: Touch, other: Point) -> (Point, Feature, Option<f64>, bool) {
    match t {
        Touch::Vertex(v) => (hull.vertices[v], Feature::Vertex(v), None, false),
        Touch::Flush(e) => {
            let (a, b) = hull.edge_ends(e);
            (foot(a, b, other), Feature::Edge(e), None, true)
        }
        Touch::Arc(e, s) => {
            let Edge::Arc(a) = &hull.edges[e] else {
                unreachable!("Touch::Arc is made for arc edges")
            };
            (
                a.bez.point(s),
                Feature::Edge(e),
                Some(a.file_param(s)),
                true,
            )
        }
    }
}

/// A representative point of a touch, for the other side's flush foot.
fn touch_point(hull: &Hull, t: Touch) -> Option<Point> {
    match t {
        Touch::Vertex(v) => Some(hull.vertices[v]),
        Touch::Flush(_) => None,
        Touch::Arc(e, s) => match &hull.edges[e] {
            Edge::Arc(a) => Some(a.bez.point(s)),
            Edge::Segment => None,
        },
    }
}

pub fn contact_at(hull: &Hull, which: Which, theta: f64, tol: &Tolerance) -> Contact {
    let phi = normal_of_jaw(theta);
    let near = touch(hull, phi, tol);
    match which {
        Which::Radius(c) => {
            let (p, f, param, arc) = side_contact(hull, near, c);
            Contact {
                kind: if arc {
                    ContactKind::Arc
                } else {
                    ContactKind::Vertex
                },
                points: vec![p],
                features: vec![f],
                params: vec![param],
            }
        }
        Which::Diameter => {
            let far = touch(hull, phi + HALF_TURN, tol);
            if let (Touch::Flush(e), Touch::Flush(f)) = (near, far) {
                return parallel_contact(hull, phi, e, f);
            }
            // A flush edge's contact is the foot from the other side's point.
            let np = touch_point(hull, near);
            let fp = touch_point(hull, far);
            let (a, fa, pa, arc_a) = side_contact(hull, near, fp.unwrap_or(Point::ZERO));
            let (b, fb, pb, arc_b) = side_contact(hull, far, np.unwrap_or(a));
            let (a, fa, pa, arc_a) = if np.is_none() {
                side_contact(hull, near, b)
            } else {
                (a, fa, pa, arc_a)
            };
            let kind = match (arc_a, arc_b) {
                (false, false) => ContactKind::VertexVertex,
                (true, true) => ContactKind::ArcArc,
                _ => ContactKind::VertexArc,
            };
            // A vertex before an arc.
            let (a, b) = if arc_a && !arc_b {
                ((b, fb, pb), (a, fa, pa))
            } else {
                ((a, fa, pa), (b, fb, pb))
            };
            Contact {
                kind,
                points: vec![a.0, b.0],
                features: vec![a.1, b.1],
                params: vec![a.2, b.2],
            }
        }
    }
}

/// Parallel flush edges: the middle of the overlap of their projections.
fn parallel_contact(hull: &Hull, phi: f64, e: usize, f: usize) -> Contact {
    let (a, b) = hull.edge_ends(e);
    let (c, d) = hull.edge_ends(f);
    let t = dir_deriv(phi);
    let (s0, s1) = sorted(a.to_vec2().dot(t), b.to_vec2().dot(t));
    let (r0, r1) = sorted(c.to_vec2().dot(t), d.to_vec2().dot(t));
    let m = 0.5 * (s0.max(r0) + s1.min(r1));
    let on = |p: Point, q: Point| {
        let (pp, qq) = (p.to_vec2().dot(t), q.to_vec2().dot(t));
        let s = if (qq - pp).abs() > 0.0 {
            ((m - pp) / (qq - pp)).clamp(0.0, 1.0)
        } else {
            0.5
        };
        p.lerp(q, s)
    };
    Contact {
        kind: ContactKind::ArcArc,
        points: vec![on(a, b), on(c, d)],
        features: vec![Feature::Edge(e), Feature::Edge(f)],
        params: vec![None, None],
    }
}

fn sorted(a: f64, b: f64) -> (f64, f64) {
    if a <= b {
        (a, b)
    } else {
        (b, a)
    }
}
