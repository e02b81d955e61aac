//! The hull as the paper's circular list of *features* (§3): its vertices and its edges
//! (arcs of any degree, straight segments among them), each with the range of outward
//! normal angles at which it touches a supporting line.
//!
//! The features form the circular list `E₀, V₁, E₁, V₂, …, Eₙ₋₁, V₀` in counterclockwise
//! order; feature `2i` is edge `i`, feature `2i + 1` is vertex `i + 1`. By convexity the
//! normal ranges `λ(S)` of the features partition the circle of directions (§3.2), so
//! the support point of the hull in every direction belongs to exactly one feature, or to
//! two where a range has zero width (a straight edge, or a vertex where arcs meet
//! tangentially).

use crate::curve::convex::ConvexArc;
use crate::curve::quadrature::arc_length;
use crate::geom::{angle_of, lift_into, Point, Vec2, TURN};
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
    /// `breaks[2n] = breaks[0] + 2π`. Feature `f` (see [`Feature`]) holds the
    /// normals `[breaks[f], breaks[f + 1]]`.
    pub breaks: Vec<f64>,
    /// `u'(breaks[k])` for a hull with curved edges (see [`Hull::tangent`]); empty for a
    /// polygon's hull, whose tangents are its edges' directions, computed where asked
    /// (32 bytes a vertex that a 10⁶-gon need not hold).
    pub(crate) tangents: Vec<Vec2>,
}

impl Hull {
    /// A hull from the vertices of a convex polygon, counterclockwise, no three collinear.
    pub fn from_convex_polygon(vertices: Vec<Point>) -> Hull {
        let n = vertices.len();
        let mut breaks = Vec::with_capacity(2 * n + 1);
        let mut normals = Normals::default();
        for i in 0..n {
            let a = normals.next(vertices[(i + 1) % n] - vertices[i]);
            breaks.push(a);
            breaks.push(a);
        }
        breaks.push(breaks[0] + TURN);
        Hull {
            vertices,
            edges: vec![Edge::Segment; n],
            breaks,
            tangents: Vec::new(),
        }
    }

    /// `u'(breaks[k])`, `0 ≤ k ≤ 2n`, the counterclockwise unit tangent of the hull where
    /// the normal is `breaks[k]`: for a straight edge its direction, exactly as the
    /// vertices give it (the same bits each time), so that signs of `d'` at piece ends
    /// need no trigonometry.
    #[inline]
    pub fn tangent(&self, k: usize) -> Vec2 {
        if let Some(t) = self.tangents.get(k) {
            return *t;
        }
        let n = self.len();
        let i = (k / 2) % n;
        let e = self.vertices[(i + 1) % n] - self.vertices[i];
        e / e.hypot()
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
                Edge::Arc(a) => arc_length(&a.bez),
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
    let d = raw - prev_raw;
    // `d.rem_euclid(TURN)` without the division where `|d| < 2π` (always, for raw
    // angles from `atan2`): there `d % TURN` is `d` exactly, so this is the same number.
    let mut turn = if d.abs() < TURN {
        if d < 0.0 {
            d + TURN
        } else {
            d
        }
    } else {
        d.rem_euclid(TURN)
    };
    if turn > 1.5 * PI {
        turn = 0.0;
    }
    let k = ((prev + turn - raw) / TURN).round();
    raw + k * TURN
}

/// A feature of the hull.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Feature {
    /// Vertex `i` of the hull.
    Vertex(usize),
    /// Edge `i` of the hull (from vertex `i` to vertex `i + 1`).
    Edge(usize),
}

impl Hull {
    /// Number of features (twice the number of vertices).
    pub fn feature_count(&self) -> usize {
        2 * self.len()
    }

    /// Feature number `f` (taken modulo the count).
    pub fn feature(&self, f: usize) -> Feature {
        let n = self.len();
        let f = f % (2 * n);
        if f % 2 == 0 {
            Feature::Edge(f / 2)
        } else {
            Feature::Vertex((f / 2 + 1) % n)
        }
    }

    /// The normal range `[lo, hi]` of feature `f`, `0 ≤ f < 2n`, in the hull's unwrapped
    /// angles.
    pub fn normal_range(&self, f: usize) -> (f64, f64) {
        (self.breaks[f], self.breaks[f + 1])
    }

    /// The feature whose normal range holds `phi` (any angle; lifted into the hull's
    /// range first). Where ranges meet, the later feature is returned.
    pub fn locate(&self, phi: f64) -> usize {
        let phi = crate::geom::lift_into(phi, self.breaks[0], TURN);
        let last = self.feature_count() - 1;
        let f = self.breaks.partition_point(|&b| b <= phi);
        f.saturating_sub(1).min(last)
    }

    /// The point of feature `f` that supports the hull in direction `phi`, for `phi`
    /// in (or at the ends of) the feature's normal range. A straight edge supports along
    /// its whole length; its start vertex is returned.
    pub fn support_point(&self, f: usize, phi: f64) -> Point {
        match self.feature(f) {
            Feature::Vertex(v) => self.vertices[v],
            Feature::Edge(e) => match &self.edges[e] {
                Edge::Segment => self.vertices[e],
                Edge::Arc(a) => a.bez.point(self.arc_param(f, phi)),
            },
        }
    }

    /// For an arc feature `f`, the parameter of its point with outward normal `phi`
    /// (lifted to the arc's range; clamped to the ends outside it).
    pub fn arc_param(&self, f: usize, phi: f64) -> f64 {
        let Feature::Edge(e) = self.feature(f) else {
            return 0.0;
        };
        let Edge::Arc(a) = &self.edges[e] else {
            return 0.0;
        };
        let (lo, hi) = self.normal_range(f);
        let phi = lift_into(phi, lo - 0.5 * (TURN - (hi - lo)), TURN);
        if phi <= lo {
            0.0
        } else if phi >= hi {
            1.0
        } else {
            a.t_at(crate::geom::dir_deriv(phi))
        }
    }

    /// The support point of the hull in direction `phi`.
    pub fn support(&self, phi: f64) -> Point {
        let f = self.locate(phi);
        self.support_point(f, phi)
    }

    /// The support function `h(φ) = max_P P·u(φ)`.
    pub fn support_value(&self, phi: f64) -> f64 {
        self.support(phi).to_vec2().dot(crate::geom::dir(phi))
    }

    /// The straight edge whose normal is within `tol` of `phi`, if any: the edge that
    /// lies flush against a jaw with that normal.
    pub fn flush_edge(&self, phi: f64, tol: f64) -> Option<usize> {
        let n = self.len();
        let f = self.locate(phi);
        let mut best: Option<(f64, usize)> = None;
        for df in [2 * n - 2, 2 * n - 1, 0, 1, 2] {
            let g = (f + df) % (2 * n);
            if let Feature::Edge(e) = self.feature(g) {
                if matches!(self.edges[e], Edge::Segment) {
                    let a = self.breaks[g];
                    let d = (crate::geom::lift_into(phi, a - 0.5 * TURN, TURN) - a).abs();
                    if d <= tol && best.is_none_or(|(bd, _)| d < bd) {
                        best = Some((d, e));
                    }
                }
            }
        }
        best.map(|(_, e)| e)
    }

    /// The two ends of edge `e`.
    pub fn edge_ends(&self, e: usize) -> (Point, Point) {
        (self.vertices[e], self.vertices[(e + 1) % self.len()])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::dir;

    #[test]
    fn support_is_the_farthest_vertex() {
        let pts = [
            Point::new(0., 0.),
            Point::new(4., 0.),
            Point::new(5., 2.),
            Point::new(1., 3.),
        ];
        let h = Hull::of_polygon(&pts);
        for k in 0..720 {
            let phi = k as f64 / 720.0 * TURN - 3.0;
            let best = pts
                .iter()
                .map(|p| p.to_vec2().dot(dir(phi)))
                .fold(f64::NEG_INFINITY, f64::max);
            assert!((h.support_value(phi) - best).abs() < 1e-12, "phi {phi}");
        }
    }

    #[test]
    fn flush_edges_are_found_at_their_normals() {
        let h = Hull::of_polygon(&[
            Point::new(0., 0.),
            Point::new(2., 0.),
            Point::new(2., 1.),
            Point::new(0., 1.),
        ]);
        // Bottom edge has outward normal −π/2.
        assert_eq!(h.flush_edge(-std::f64::consts::FRAC_PI_2, 1e-12), Some(0));
        assert_eq!(h.flush_edge(-1.0, 1e-12), None);
    }

    #[test]
    fn normals_increase_by_one_turn() {
        let p = Point::new;
        let h = Hull::of_polygon(&[p(0., 0.), p(3., 0.), p(3., 2.), p(0., 2.)]);
        assert_eq!(h.breaks.len(), 9);
        for w in h.breaks.windows(2) {
            assert!(w[1] >= w[0]);
        }
        assert!((h.breaks[8] - h.breaks[0] - TURN).abs() < 1e-15);
        assert!((h.perimeter() - 10.0).abs() < 1e-14);
    }
}
