//! The part's support function computed from its own arcs, for the independent check:
//! nothing here comes from the hull, the feature pairs or the extrema.
//!
//! For a polygon, the support point in a direction is a vertex of the convex hull of all
//! its vertices, which this module builds with Andrew's monotone chain (the analysis uses
//! Melkman's algorithm on the boundary order instead) and queries by binary search over
//! the edges' directions. For a curved part, every arc is a candidate: its control
//! points bound it (positive weights), a tree of those boxes in boundary order prunes the
//! arcs that cannot reach the best value found so far, and on the others the maximum of
//! `P(t)·u` is at an end or where `N(t)·u = 0` (`N` the hodograph numerator), whose roots
//! the certified Bernstein isolation of the curve stage finds.
//!
//! Slopes `d'(φ) = (A − B)·u'(φ)` and `r'(φ) = (A − c)·u'(φ)` are then given a sign only
//! where they exceed a bound on their rounding ([`Oracle::slope_sign`]).

use crate::curve::arc::{Arc, RationalBezier};
use crate::curve::bernstein::{error_bound, Bernstein, Roots};
use crate::curve::piece::positive_weights;
use crate::curve::rect::Rect;
use crate::geom::{dir, dir_deriv, orient, Point, Vec2, HALF_TURN};
use std::f64::consts::TAU;

/// Arcs per leaf of the tree of a curved part.
const LEAF: usize = 4;

/// The support function of one part.
pub struct Oracle {
    shape: Shape,
    /// The part's size (the diagonal of its bounding box).
    pub size: f64,
    /// Slopes within this of zero have no certain sign.
    pub slope_err: f64,
}

enum Shape {
    /// The convex hull's vertices, counterclockwise, and the angles of its edges'
    /// outward normals, increasing from the first.
    Polygon { hull: Vec<Point>, normals: Vec<f64> },
    /// Arcs (Bézier pieces with positive weights, circular arcs, segments) and a tree of
    /// their boxes: node `k` covers arcs `range[k]`, children `2k + 1`, `2k + 2`.
    Curved { arcs: Vec<Arc>, nodes: Vec<Node> },
}

#[derive(Clone, Copy)]
struct Node {
    lo: usize,
    hi: usize,
    bbox: Rect,
}

impl Oracle {
    /// The oracle of a boundary given by its arcs (the outline: holes never support).
    pub fn new(arcs: &[Arc]) -> Oracle {
        let polygon = arcs.iter().all(|a| matches!(a, Arc::Segment { .. }));
        let pts: Vec<Point> = arcs.iter().map(Arc::start).collect();
        let bbox = arcs
            .iter()
            .map(arc_box)
            .reduce(Rect::union)
            .unwrap_or(Rect::point(Point::ZERO));
        let size = (bbox.hi.x - bbox.lo.x)
            .hypot(bbox.hi.y - bbox.lo.y)
            .max(f64::MIN_POSITIVE);
        if polygon {
            let hull = monotone_chain(pts);
            let n = hull.len();
            let mut normals = Vec::with_capacity(n);
            for i in 0..n {
                let e = hull[(i + 1) % n] - hull[i];
                let mut a = e.y.atan2(e.x) - 0.5 * HALF_TURN;
                if let Some(&prev) = normals.last() {
                    while a < prev {
                        a += TAU;
                    }
                }
                normals.push(a);
            }
            return Oracle {
                shape: Shape::Polygon { hull, normals },
                size,
                slope_err: 64.0 * f64::EPSILON * size,
            };
        }
        // Bézier arcs with positive weights (so their control points hold them).
        let mut parts: Vec<Arc> = Vec::with_capacity(arcs.len());
        for a in arcs {
            match a {
                Arc::Bezier(b) => match positive_weights(b) {
                    Ok(ps) => parts.extend(ps.into_iter().map(|(p, _, _)| Arc::Bezier(p))),
                    Err(_) => parts.push(a.clone()),
                },
                _ => parts.push(a.clone()),
            }
        }
        let mut nodes = vec![
            Node {
                lo: 0,
                hi: 0,
                bbox: Rect::point(Point::ZERO)
            };
            1
        ];
        build(&parts, 0, 0, parts.len(), &mut nodes);
        Oracle {
            shape: Shape::Curved { arcs: parts, nodes },
            size,
            slope_err: 1e-12 * size,
        }
    }

    /// The support point in the direction of the outward normal `u(φ)`.
    pub fn support(&self, phi: f64) -> Point {
        let u = dir(phi);
        match &self.shape {
            Shape::Polygon { hull, normals } => {
                // The vertex between the edges whose normals bracket φ.
                let base = normals[0];
                let p = base + (phi - base).rem_euclid(TAU);
                let k = normals.partition_point(|&a| a < p);
                hull[k % hull.len()]
            }
            Shape::Curved { arcs, nodes } => {
                let mut best = (f64::NEG_INFINITY, Point::ZERO);
                visit(arcs, nodes, 0, u, &mut best);
                best.1
            }
        }
    }

    /// The certified sign of the slope at normal `phi`: `d'` where `center` is `None`,
    /// `r'` about `center` otherwise; 0 where rounding hides it.
    pub fn slope_sign(&self, phi: f64, center: Option<Point>) -> i8 {
        let v = self.slope(phi, center);
        if v > self.slope_err {
            1
        } else if v < -self.slope_err {
            -1
        } else {
            0
        }
    }

    /// The slope at normal `phi`: `d'(φ) = (A − B)·u'(φ)`, or `r'(φ) = (A − c)·u'(φ)`
    /// about `center`.
    pub fn slope(&self, phi: f64, center: Option<Point>) -> f64 {
        let a = self.support(phi);
        let b = center.unwrap_or_else(|| self.support(phi + HALF_TURN));
        (a - b).dot(dir_deriv(phi))
    }

    /// `d(φ)` or `r(φ)` (in normal angles).
    pub fn value(&self, phi: f64, center: Option<Point>) -> f64 {
        let a = self.support(phi);
        let b = center.unwrap_or_else(|| self.support(phi + HALF_TURN));
        (a - b).dot(dir(phi))
    }
}

/// Andrew's monotone chain: the convex hull of points, counterclockwise, without
/// collinear vertices (exact orientation).
fn monotone_chain(mut pts: Vec<Point>) -> Vec<Point> {
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    // Andrew's two chains in one vector, the upper appended to the lower (no second
    // copy of a large boundary).
    let mut hull: Vec<Point> = Vec::with_capacity(pts.len() + 1);
    for &p in &pts {
        while hull.len() >= 2 && orient(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0 {
            hull.pop();
        }
        hull.push(p);
    }
    let base = hull.len();
    for &p in pts.iter().rev().skip(1) {
        while hull.len() > base && orient(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0 {
            hull.pop();
        }
        hull.push(p);
    }
    // The last point is the first again.
    hull.pop();
    hull
}

fn arc_box(a: &Arc) -> Rect {
    match a {
        Arc::Segment { from, to } => Rect::point(*from).union(Rect::point(*to)),
        Arc::Bezier(b) => b.control_box(),
        Arc::Circular(c) => Rect {
            lo: c.center - Vec2::new(c.radius, c.radius),
            hi: c.center + Vec2::new(c.radius, c.radius),
        },
    }
}

fn build(arcs: &[Arc], k: usize, lo: usize, hi: usize, nodes: &mut Vec<Node>) -> Rect {
    if nodes.len() <= k {
        nodes.resize(
            k + 1,
            Node {
                lo: 0,
                hi: 0,
                bbox: Rect::point(Point::ZERO),
            },
        );
    }
    let bbox = if hi - lo <= LEAF {
        arcs[lo..hi]
            .iter()
            .map(arc_box)
            .reduce(Rect::union)
            .unwrap_or(Rect::point(Point::ZERO))
    } else {
        let mid = lo + (hi - lo) / 2;
        let l = build(arcs, 2 * k + 1, lo, mid, nodes);
        let r = build(arcs, 2 * k + 2, mid, hi, nodes);
        l.union(r)
    };
    nodes[k] = Node { lo, hi, bbox };
    bbox
}

/// The largest value of `p·u` over a box.
fn box_bound(b: &Rect, u: Vec2) -> f64 {
    let x = if u.x >= 0.0 { b.hi.x } else { b.lo.x };
    let y = if u.y >= 0.0 { b.hi.y } else { b.lo.y };
    x * u.x + y * u.y
}

fn visit(arcs: &[Arc], nodes: &[Node], k: usize, u: Vec2, best: &mut (f64, Point)) {
    let node = nodes[k];
    if box_bound(&node.bbox, u) < best.0 {
        return;
    }
    if node.hi - node.lo <= LEAF {
        for a in &arcs[node.lo..node.hi] {
            let (v, p) = arc_support(a, u);
            if v > best.0 {
                *best = (v, p);
            }
        }
        return;
    }
    let (l, r) = (2 * k + 1, 2 * k + 2);
    // The more promising child first, so that the other is more often pruned.
    let (first, second) = if box_bound(&nodes[l].bbox, u) >= box_bound(&nodes[r].bbox, u) {
        (l, r)
    } else {
        (r, l)
    };
    visit(arcs, nodes, first, u, best);
    visit(arcs, nodes, second, u, best);
}

/// The maximum of `P·u` over one arc, and where.
fn arc_support(a: &Arc, u: Vec2) -> (f64, Point) {
    let at = |p: Point| (p.to_vec2().dot(u), p);
    let better = |x: (f64, Point), y: (f64, Point)| if y.0 > x.0 { y } else { x };
    match a {
        Arc::Segment { from, to } => better(at(*from), at(*to)),
        Arc::Circular(c) => {
            let mut best = better(at(c.point(0.0)), at(c.point(1.0)));
            // Inside the arc's span, the point of the circle in direction u.
            let phi = u.y.atan2(u.x);
            let s = if c.sweep >= 0.0 {
                (phi - c.start).rem_euclid(TAU) / c.sweep
            } else {
                -(c.start - phi).rem_euclid(TAU) / c.sweep
            };
            if (0.0..=1.0).contains(&s) {
                best = better(best, at(c.center + c.radius * u));
            }
            best
        }
        Arc::Bezier(b) => bezier_support(b, u, at, better),
    }
}

fn bezier_support(
    b: &RationalBezier,
    u: Vec2,
    at: impl Fn(Point) -> (f64, Point),
    better: impl Fn((f64, Point), (f64, Point)) -> (f64, Point),
) -> (f64, Point) {
    let mut best = better(at(b.point(0.0)), at(b.point(1.0)));
    let [nx, ny] = b.hodograph();
    let g = Bernstein::new(
        nx.c.iter()
            .zip(&ny.c)
            .map(|(x, y)| x * u.x + y * u.y)
            .collect(),
    );
    let eps = error_bound(nx.max_abs().max(ny.max_abs()), g.degree());
    if let Roots::Some(ts) = g.roots(eps) {
        for t in ts {
            best = better(best, at(b.point(t)));
        }
    }
    best
}
