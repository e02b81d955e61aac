//! The part's support function computed from its own arcs, for the independent check:
//! nothing here comes from the hull, the feature pairs or the extrema.
//!
//! For a polygon, the support point in a direction is a vertex of the convex hull of all
//! its vertices, which this module builds with Andrew's monotone chain (the analysis uses
//! Melkman's algorithm on the boundary order instead) and queries by binary search over
//! the edges' directions. A boundary that is itself strictly convex is its own hull
//! ([`convex_outline`]: every turn strictly left by the exact predicate, and one
//! lexicographically least vertex, so it winds once), used in place without the sort. For a curved part, every arc is a candidate: its control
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
pub struct Oracle<'a> {
    shape: Shape<'a>,
    /// The part's size (the diagonal of its bounding box).
    pub size: f64,
    /// Slopes within this of zero have no certain sign.
    pub slope_err: f64,
}

enum Shape<'a> {
    /// The convex hull's vertices, counterclockwise, and the angles of its edges'
    /// outward normals, increasing from the first.
    Polygon { hull: Vec<Point>, normals: Vec<f64> },
    /// A strictly convex boundary, its own hull (the vertices are its segments' starts),
    /// and the normals as for [`Shape::Polygon`].
    Convex { arcs: &'a [Arc], normals: Vec<f64> },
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

impl<'a> Oracle<'a> {
    /// The oracle of a boundary given by its arcs (the outline: holes never support).
    pub fn new(arcs: &'a [Arc]) -> Oracle<'a> {
        let polygon = arcs.iter().all(|a| matches!(a, Arc::Segment { .. }));
        let bbox = arcs
            .iter()
            .map(arc_box)
            .reduce(Rect::union)
            .unwrap_or(Rect::point(Point::ZERO));
        let size = (bbox.hi.x - bbox.lo.x)
            .hypot(bbox.hi.y - bbox.lo.y)
            .max(f64::MIN_POSITIVE);
        if polygon {
            let slope_err = 64.0 * f64::EPSILON * size;
            let start = |i: usize| arcs[i].start();
            if convex_outline(arcs.len(), start) {
                return Oracle {
                    shape: Shape::Convex {
                        arcs,
                        normals: edge_normals(arcs.len(), start),
                    },
                    size,
                    slope_err,
                };
            }
            let hull = monotone_chain(arcs.iter().map(Arc::start).collect());
            let normals = edge_normals(hull.len(), |i| hull[i]);
            return Oracle {
                shape: Shape::Polygon { hull, normals },
                size,
                slope_err,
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
            Shape::Polygon { hull, normals } => hull[bracket(normals, phi) % hull.len()],
            Shape::Convex { arcs, normals } => arcs[bracket(normals, phi) % arcs.len()].start(),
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

/// The vertex between the edges whose normals (increasing, from the first) bracket `φ`.
fn bracket(normals: &[f64], phi: f64) -> usize {
    let base = normals[0];
    let p = base + (phi - base).rem_euclid(TAU);
    normals.partition_point(|&a| a < p)
}

/// The outward normal angles of the edges of a convex polygon `vertex(0) … vertex(n − 1)`,
/// counterclockwise, unwrapped to increase from the first.
fn edge_normals(n: usize, vertex: impl Fn(usize) -> Point) -> Vec<f64> {
    let mut normals: Vec<f64> = Vec::with_capacity(n);
    for i in 0..n {
        let e = vertex(if i + 1 == n { 0 } else { i + 1 }) - vertex(i);
        let mut a = e.y.atan2(e.x) - 0.5 * HALF_TURN;
        if let Some(&prev) = normals.last() {
            while a < prev {
                a += TAU;
            }
        }
        normals.push(a);
    }
    normals
}

/// Whether the closed polygon `vertex(0) … vertex(n − 1)` is strictly convex and
/// counterclockwise: every corner turns strictly left (exact orientation, so no two
/// consecutive vertices coincide and none is collinear with its neighbours), and exactly
/// one vertex is lexicographically below both its neighbours. A closed polygon turning
/// left at every corner has its edge directions turning counterclockwise all the way
/// round, by a whole number `k ≥ 1` of turns; each turn passes the direction that leaves
/// a lexicographic minimum once, so one minimum means `k = 1`: the polygon is convex and
/// its own hull.
fn convex_outline(n: usize, vertex: impl Fn(usize) -> Point) -> bool {
    if n < 3 {
        return false;
    }
    let less = |a: Point, b: Point| a.x < b.x || (a.x == b.x && a.y < b.y);
    let mut minima = 0usize;
    let (mut prev, mut cur) = (vertex(n - 1), vertex(0));
    for i in 0..n {
        let next = vertex(if i + 1 == n { 0 } else { i + 1 });
        if orient(prev, cur, next) <= 0.0 {
            return false;
        }
        if less(cur, prev) && less(cur, next) {
            minima += 1;
        }
        (prev, cur) = (cur, next);
    }
    minima == 1
}

/// Andrew's monotone chain: the convex hull of points, counterclockwise, without
/// collinear vertices (exact orientation).
fn monotone_chain(mut pts: Vec<Point>) -> Vec<Point> {
    pts.sort_unstable_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn segments(pts: &[Point]) -> Vec<Arc> {
        (0..pts.len())
            .map(|i| Arc::Segment {
                from: pts[i],
                to: pts[(i + 1) % pts.len()],
            })
            .collect()
    }

    /// `n` points at angles `2πk·w/n` (winding `w` times) on an ellipse, turned by `s`.
    fn wound(n: usize, w: usize, s: f64) -> Vec<Point> {
        (0..n)
            .map(|k| {
                let t = s + 2.0 * PI * (k * w) as f64 / n as f64;
                Point::new(3.0 * t.cos() + 0.25, 2.0 * t.sin() - 7.0)
            })
            .collect()
    }

    #[test]
    fn a_convex_outline_is_told_from_one_that_winds_twice_or_bends_back() {
        for s in [0.0, 0.3, PI / 2.0, PI, 1.5 * PI, 2.0] {
            let at = |p: &Vec<Point>| convex_outline(p.len(), |i| p[i]);
            assert!(at(&wound(7, 1, s)), "convex heptagon, start {s}");
            assert!(!at(&wound(7, 2, s)), "heptagram, start {s}");
            assert!(!at(&wound(9, 4, s)), "nonagram, start {s}");
            let mut bent = wound(12, 1, s);
            bent[5] = Point::new(0.25, -7.0);
            assert!(!at(&bent), "a reflex vertex, start {s}");
            let mut flat = wound(12, 1, s);
            flat[5] = flat[4].midpoint(flat[6]);
            // Not necessarily exactly collinear; when it is, the outline is refused.
            if orient(flat[4], flat[5], flat[6]) == 0.0 {
                assert!(!at(&flat));
            }
        }
        // Clockwise.
        let mut cw = wound(8, 1, 0.1);
        cw.reverse();
        assert!(!convex_outline(cw.len(), |i| cw[i]));
    }

    #[test]
    fn both_polygon_paths_give_the_brute_force_support() {
        let mut seed = 7u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for n in [3usize, 5, 40, 301] {
            // Random angles on an ellipse: a convex polygon with uneven edges.
            let mut t: Vec<f64> = (0..n).map(|_| 2.0 * PI * next()).collect();
            t.sort_by(f64::total_cmp);
            let pts: Vec<Point> = t
                .iter()
                .map(|t| Point::new(1e3 + 5.0 * t.cos(), -2e3 + 3.0 * t.sin()))
                .collect();
            let arcs = segments(&pts);
            let fast = Oracle::new(&arcs);
            assert!(matches!(fast.shape, Shape::Convex { .. }), "n {n}");
            // The same polygon with a vertex moved off it (a dent, or a bump when the
            // polygon misses the center), which the monotone chain handles.
            let mut dented = pts.clone();
            dented.insert(1, pts[0].midpoint(pts[1]).midpoint(Point::new(1e3, -2e3)));
            let dented_arcs = segments(&dented);
            let slow = Oracle::new(&dented_arcs);
            assert!(matches!(slow.shape, Shape::Polygon { .. }), "n {n}");
            for k in 0..997 {
                let phi = -7.0 + 14.0 * k as f64 / 997.0;
                let u = dir(phi);
                for (o, pts) in [(&fast, &pts), (&slow, &dented)] {
                    let best = pts
                        .iter()
                        .map(|p| p.to_vec2().dot(u))
                        .fold(f64::MIN, f64::max);
                    let got = o.support(phi).to_vec2().dot(u);
                    assert!((got - best).abs() <= 1e-9 * 2e3, "n {n}, φ {phi}");
                }
            }
        }
    }
}
