//! The convex hull of the part's outline (paper §2.2): the diameter and radius
//! functions of a part are those of its hull.
//!
//! For a polygonal outline the hull is found by Melkman's algorithm, linear in the number
//! of vertices because the boundary is a simple polygon given in order (the paper cites
//! the linear-time hull of [35] for the same reason). Every turn is decided by the exact
//! orientation predicate, so nearly collinear vertices never flip the answer, and exactly
//! collinear hull vertices are merged away.
//!
//! The hull is stored as the paper's circular list of *features*, vertices and edges
//! (see [`crate::feature`]), with the outward normal angles at which each edge starts and
//! ends.

use crate::geom::{angle_of, orient, Point, Vec2, TURN};
use crate::part::Part;
use crate::piece::ConvexArc;
use std::collections::VecDeque;
use std::f64::consts::{FRAC_PI_2, PI};

/// One edge of the hull: a straight segment (its normal is one angle), or a convex
/// curved arc (issue: curved parts).
#[derive(Clone, Debug, PartialEq)]
pub enum Edge {
    /// A straight segment from its start vertex to its end vertex.
    Segment,
    /// A strictly convex arc from its start vertex to its end vertex (boxed, so that a
    /// polygon's edges cost one word each).
    Arc(Box<ConvexArc>),
}

/// A convex hull as a circular list of features, counterclockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Hull {
    /// The vertices, counterclockwise; vertex `i` is where edge `i − 1` ends and edge `i`
    /// starts.
    pub vertices: Vec<Point>,
    /// The edges: edge `i` runs from vertex `i` to vertex `i + 1`.
    pub edges: Vec<Edge>,
    /// Normal angles of the feature boundaries, increasing: `breaks[2i]` where edge `i`
    /// starts and `breaks[2i + 1]` where it ends (equal for a segment), and
    /// `breaks[2n] = breaks[0] + 2π`. Feature `f` (see [`crate::feature`]) holds the
    /// normals `[breaks[f], breaks[f + 1]]`.
    pub breaks: Vec<f64>,
    /// `u'(breaks[k])`, the counterclockwise unit tangent of the hull where the normal is
    /// `breaks[k]`: for a straight edge its direction, exactly as the vertices give it,
    /// so that signs of `d'` at piece ends need no trigonometry.
    pub tangents: Vec<Vec2>,
}

impl Hull {
    /// The hull of a part's outline: Melkman's algorithm for a polygon, the curved hull
    /// ([`crate::curved_hull`]) otherwise.
    pub fn of_part(part: &Part) -> Result<Hull, crate::error::PartError> {
        let arcs = &part.outline.arcs;
        if part.outline.polygonal {
            return Ok(Hull::from_convex_polygon(melkman_by(arcs.len(), |i| {
                arcs[i].start()
            })));
        }
        let pieces = crate::piece::pieces_of_loop(&part.outline, "boundary")?;
        Ok(crate::curved_hull::curved_hull(&pieces, &part.tolerance))
    }

    /// The hull of a simple polygon given counterclockwise (Melkman 1987).
    pub fn of_polygon(pts: &[Point]) -> Hull {
        Hull::from_convex_polygon(melkman(pts))
    }

    /// A hull from the vertices of a convex polygon, counterclockwise, no three collinear.
    pub fn from_convex_polygon(vertices: Vec<Point>) -> Hull {
        let n = vertices.len();
        let mut breaks = Vec::with_capacity(2 * n + 1);
        let mut tangents = Vec::with_capacity(2 * n + 1);
        let mut normals = Normals::default();
        for i in 0..n {
            let e = vertices[(i + 1) % n] - vertices[i];
            let a = normals.next(e);
            let t = e / e.hypot();
            breaks.push(a);
            breaks.push(a);
            tangents.push(t);
            tangents.push(t);
        }
        breaks.push(breaks[0] + TURN);
        tangents.push(tangents[0]);
        Hull {
            vertices,
            edges: vec![Edge::Segment; n],
            breaks,
            tangents,
        }
    }

    /// Number of vertices (and of edges).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Whether the hull is empty (never, for a validated part).
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// The hull's perimeter.
    pub fn perimeter(&self) -> f64 {
        let n = self.len();
        (0..n)
            .map(|i| match &self.edges[i] {
                Edge::Segment => (self.vertices[(i + 1) % n] - self.vertices[i]).hypot(),
                Edge::Arc(a) => crate::mass::arc_length(&a.bez),
            })
            .sum()
    }

    /// The vertices as a closed polygon (curved edges sampled), for pictures and tests.
    pub fn outline_points(&self, per_arc: usize) -> Vec<Point> {
        self.outline_points_by(|_| per_arc)
    }

    /// [`Hull::outline_points`] with `per_arc(arc)` samples on each curved edge.
    pub fn outline_points_by(&self, per_arc: impl Fn(&ConvexArc) -> usize) -> Vec<Point> {
        let mut out = Vec::new();
        for (i, e) in self.edges.iter().enumerate() {
            match e {
                Edge::Segment => out.push(self.vertices[i]),
                Edge::Arc(a) => {
                    let k = per_arc(a).max(1);
                    out.extend((0..k).map(|j| a.bez.point(j as f64 / k as f64)));
                }
            }
        }
        out
    }
}

/// The outward normal angles of the successive tangent directions of a convex chain,
/// unwrapped into one increasing sequence (each by [`unwrap_next`] from the one before).
#[derive(Clone, Copy, Debug, Default)]
pub struct Normals {
    /// The last tangent's raw normal angle and its unwrapped value.
    prev: Option<(f64, f64)>,
}

impl Normals {
    /// The unwrapped outward normal angle of the next tangent direction `t`.
    pub fn next(&mut self, t: Vec2) -> f64 {
        let raw = angle_of(t) - FRAC_PI_2;
        let a = match self.prev {
            None => raw,
            Some((pr, pa)) => unwrap_next(pr, pa, raw),
        };
        self.prev = Some((raw, a));
        a
    }
}

/// The next unwrapped angle: `raw + 2πk` a turn in `[0, π]` past `prev` (whose raw value
/// was `prev_raw`). Turns of a convex chain lie in `[0, π]` (exactly π where a chain
/// folds back on itself, as a lone segment does); a difference close to a whole turn is
/// a turn a rounding error below zero.
#[inline]
pub fn unwrap_next(prev_raw: f64, prev: f64, raw: f64) -> f64 {
    let mut turn = (raw - prev_raw).rem_euclid(TURN);
    if turn > 1.5 * PI {
        turn = 0.0;
    }
    let k = ((prev + turn - raw) / TURN).round();
    raw + k * TURN
}

/// Melkman's convex hull of a simple polygon, counterclockwise, without collinear
/// vertices.
pub fn melkman(pts: &[Point]) -> Vec<Point> {
    melkman_by(pts.len(), |i| pts[i])
}

/// [`melkman`] over the vertices `vertex(0) … vertex(n − 1)`.
pub fn melkman_by(n: usize, vertex: impl Fn(usize) -> Point) -> Vec<Point> {
    if n < 3 {
        return (0..n).map(vertex).collect();
    }
    // Start at the lexicographically smallest vertex: it is a strict hull vertex.
    let s = (0..n)
        .map(|i| (i, vertex(i)))
        .min_by(|(_, a), (_, b)| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)))
        .map_or(0, |(i, _)| i);
    let at = |i: usize| vertex(if s + i >= n { s + i - n } else { s + i });
    // The first vertex off the line through the start and its successors.
    let mut k = 2;
    while k < n && orient(at(0), at(k - 1), at(k)) == 0.0 {
        k += 1;
    }
    if k == n {
        return vec![at(0), at(n - 1)];
    }
    let (p0, p1, p2) = (at(0), at(k - 1), at(k));
    let mut d: VecDeque<Point> = VecDeque::with_capacity(n + 1);
    if orient(p0, p1, p2) > 0.0 {
        d.extend([p2, p0, p1, p2]);
    } else {
        d.extend([p2, p1, p0, p2]);
    }
    for i in k + 1..n {
        let v = at(i);
        let m = d.len();
        if orient(d[0], d[1], v) > 0.0 && orient(d[m - 2], d[m - 1], v) > 0.0 {
            continue;
        }
        while d.len() >= 2 && orient(d[d.len() - 2], d[d.len() - 1], v) <= 0.0 {
            d.pop_back();
        }
        d.push_back(v);
        while d.len() >= 2 && orient(v, d[0], d[1]) <= 0.0 {
            d.pop_front();
        }
        d.push_front(v);
    }
    d.pop_back();
    let mut hull = drop_collinear(d.into_iter().collect());
    // Start the hull at the lexicographically smallest vertex, for stable numbering.
    if let Some(m) = (0..hull.len()).min_by(|&a, &b| {
        hull[a]
            .x
            .total_cmp(&hull[b].x)
            .then(hull[a].y.total_cmp(&hull[b].y))
    }) {
        hull.rotate_left(m);
    }
    hull
}

/// Removes vertices collinear with their neighbours (the seam where Melkman's deque
/// closes can leave one), exactly.
fn drop_collinear(pts: Vec<Point>) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::with_capacity(pts.len());
    for p in pts {
        while out.len() >= 2 && orient(out[out.len() - 2], out[out.len() - 1], p) <= 0.0 {
            out.pop();
        }
        out.push(p);
    }
    // Close the loop: the first and last vertices may be collinear with their wrap-around
    // neighbours.
    loop {
        let n = out.len();
        if n < 3 {
            break;
        }
        if orient(out[n - 2], out[n - 1], out[0]) <= 0.0 {
            out.pop();
        } else if orient(out[n - 1], out[0], out[1]) <= 0.0 {
            out.remove(0);
        } else {
            break;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn l_shape_hull_drops_the_reflex_vertex_and_collinear_points() {
        let l = [
            p(0., 0.),
            p(1., 0.),
            p(2., 0.),
            p(2., 1.),
            p(1., 1.),
            p(1., 2.),
            p(0., 2.),
            p(0., 1.),
        ];
        let h = melkman(&l);
        assert_eq!(
            h,
            vec![p(0., 0.), p(2., 0.), p(2., 1.), p(1., 2.), p(0., 2.)]
        );
    }

    #[test]
    fn hull_matches_a_brute_force_hull_on_star_polygons() {
        let mut s: u64 = 3;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64) / (1u64 << 53) as f64
        };
        for case in 0..200 {
            let n = 3 + case % 40;
            let mut angles: Vec<f64> = (0..n).map(|_| rnd() * TURN).collect();
            angles.sort_by(f64::total_cmp);
            let pts: Vec<Point> = angles
                .iter()
                .map(|&a| {
                    let r = 0.2 + rnd();
                    p(r * a.cos(), r * a.sin())
                })
                .collect();
            if crate::geom::polygon_area(&pts) <= 0.0
                || crate::simple::find_crossing(&pts).is_some()
            {
                continue;
            }
            let h = melkman(&pts);
            // Brute force: a point is a hull vertex iff some line through it has all
            // other points strictly on one side; check the hull's edges instead.
            for i in 0..h.len() {
                let (a, b) = (h[i], h[(i + 1) % h.len()]);
                for &q in &pts {
                    assert!(
                        orient(a, b, q) >= 0.0,
                        "case {case}: point outside hull edge"
                    );
                }
                assert!(orient(h[i], h[(i + 1) % h.len()], h[(i + 2) % h.len()]) > 0.0);
            }
            for &q in &pts {
                let on_hull = h.contains(&q);
                let strictly_extreme = (0..64).any(|k| {
                    let d = crate::geom::dir(k as f64 / 64.0 * TURN);
                    pts.iter().all(|&r| r == q || (r - q).dot(d) < -1e-12)
                });
                if strictly_extreme {
                    assert!(on_hull, "case {case}: extreme point missing from hull");
                }
            }
        }
    }

    #[test]
    fn normals_increase_by_one_turn() {
        let h = Hull::of_polygon(&[p(0., 0.), p(3., 0.), p(3., 2.), p(0., 2.)]);
        assert_eq!(h.breaks.len(), 9);
        for w in h.breaks.windows(2) {
            assert!(w[1] >= w[0]);
        }
        assert!((h.breaks[8] - h.breaks[0] - TURN).abs() < 1e-15);
        assert!((h.perimeter() - 10.0).abs() < 1e-14);
    }
}
