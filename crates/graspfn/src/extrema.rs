//! Extrema of the diameter and radius functions (paper §3.1 and the appendix), from the
//! contact feature pairs of [`crate::antipodal`].
//!
//! In normal angles the diameter is `d(φ) = h(φ) + h(φ + π)` and the radius
//! `r(φ) = h(φ) − c·u(φ)`, with `h` the hull's support function. Over a piece whose
//! contact features are fixed, with support points `A(φ)` and `B(φ)`,
//!
//! ```text
//! d'(φ) = (A − B) · u'(φ)
//! ```
//!
//! (the support points move along their features' tangents, which are perpendicular to
//! `u`, so they drop out of the derivative). `d' = 0` says that the chord `AB` is
//! perpendicular to the jaws: for two vertices it is the closed-form direction of `A − B`
//! (always a maximum, since `d = |A − B| cos(φ − ψ)` there); for an arc it is the
//! paper's equation (2), and for two arcs its equations (1). Where a straight edge lies
//! flush with a jaw, `d'` jumps upward by the edge's length: a kink, which is a minimum
//! exactly when `d'` changes sign across it, the paper's grasp condition that the
//! perpendicular from the opposite contact lands inside the edge.
//!
//! The function is therefore classified without sampling `d`: each piece yields the sign
//! of `d'` on the sub-intervals between its (certified) roots, signs are taken at points
//! well inside those sub-intervals, and the extrema are exactly the places where the
//! sign changes: `+ → −` a maximum, `− → +` a minimum. A sub-interval where `d' ≡ 0`
//! (sign `0`) is a ramp; its ends are extrema of the kind their outer neighbours make them.

use crate::antipodal::{central_pieces, for_each_antipodal_piece, Opposite, Piece};
use crate::curve::Rect;
use crate::feature::Feature;
use crate::geom::{
    angle_close, cyclic_symmetry, dir, dir_deriv, jaw_of_normal, normal_of_jaw, wrap, Point, Vec2,
    HALF_TURN, TURN,
};
use crate::hull::{Edge, Hull};
use crate::pair::{
    drop_slivers, pair_runs, push_run, quick_sign, run_end, Relation, Span, Support,
};
use crate::tolerance::Tolerance;

/// A local maximum or minimum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Local maximum.
    Max,
    /// Local minimum.
    Min,
}

impl Kind {
    /// `"max"` or `"min"`.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Max => "max",
            Kind::Min => "min",
        }
    }
}

/// Which features touch the jaws at an extremum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ContactKind {
    /// Two vertices (diameter).
    VertexVertex,
    /// A vertex and an arc or a straight edge lying flush (diameter).
    VertexArc,
    /// Two arcs or edges (diameter).
    ArcArc,
    /// A vertex (radius).
    Vertex,
    /// An arc or a flush edge (radius).
    Arc,
}

impl ContactKind {
    /// The spec's name: `vertex-vertex`, `vertex-arc`, `arc-arc`, `vertex`, `arc`.
    pub fn name(self) -> &'static str {
        match self {
            ContactKind::VertexVertex => "vertex-vertex",
            ContactKind::VertexArc => "vertex-arc",
            ContactKind::ArcArc => "arc-arc",
            ContactKind::Vertex => "vertex",
            ContactKind::Arc => "arc",
        }
    }
}

/// The features touching a jaw, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// The kind of contact.
    pub kind: ContactKind,
    /// The contact points: a vertex before an arc; otherwise the `+n` jaw's first.
    pub points: Vec<Point>,
    /// The features, in the order of `points`.
    pub features: Vec<Feature>,
    /// The curve parameter of each point on an arc (`None` for vertices and segments).
    pub params: Vec<Option<f64>>,
}

/// An extremum of the diameter or radius function.
#[derive(Clone, Debug, PartialEq)]
pub struct Extremum {
    /// Maximum or minimum.
    pub kind: Kind,
    /// Jaw direction `θ`, radians, in `[0, period)`.
    pub angle: f64,
    /// The diameter or radius there.
    pub value: f64,
    /// What touches the jaws.
    pub contact: Contact,
}

/// An interval of constant value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ramp {
    /// Start jaw direction, in `[0, period)`.
    pub from: f64,
    /// End jaw direction, `from < to ≤ from + period`.
    pub to: f64,
    /// The constant value.
    pub value: f64,
}

pub use crate::pair::Run;

/// Which function: the diameter (period π) or the radius about a center (period 2π).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Which {
    /// `d(θ)`.
    Diameter,
    /// `r(θ)` about this center of mass.
    Radius(Point),
}

/// The extrema of one function, with the sign runs that the transfer functions are made
/// of.
#[derive(Clone, Debug, PartialEq)]
pub struct Extrema {
    /// Which function.
    pub which: Which,
    /// π for the diameter, 2π for the radius.
    pub period: f64,
    /// Extrema sorted by angle, in `[0, period)`.
    pub extrema: Vec<Extremum>,
    /// Intervals of constant value.
    pub ramps: Vec<Ramp>,
    /// Sign runs of the derivative over one period (circular: the last run continues
    /// to the first run's start plus the period). Adjacent runs differ in sign.
    pub runs: Vec<Run>,
    /// The smallest `T` dividing the period with `f(θ + T) = f(θ)`, judged from the
    /// extrema and ramps.
    pub symmetry: f64,
}

/// Failure of the analysis that only a numerical breakdown could cause.
#[derive(Clone, Debug, thiserror::Error, PartialEq, Eq)]
#[error("{0}")]
pub struct AnalysisError(pub String);

/// The extrema of the diameter function of `hull`.
pub fn diameter_extrema(hull: &Hull, tol: &Tolerance) -> Result<Extrema, AnalysisError> {
    let mut runs = Vec::with_capacity(64);
    for_each_antipodal_piece(hull, tol.angle, |p| {
        piece_runs(hull, Which::Diameter, &p, tol, &mut runs)
    });
    extrema_of(hull, Which::Diameter, runs, tol)
}

/// The extrema of the radius function of `hull` about `center`.
pub fn radius_extrema(
    hull: &Hull,
    center: Point,
    tol: &Tolerance,
) -> Result<Extrema, AnalysisError> {
    let which = Which::Radius(center);
    let mut runs = Vec::with_capacity(64);
    for p in central_pieces(hull, tol.angle) {
        piece_runs(hull, which, &p, tol, &mut runs);
    }
    extrema_of(hull, which, runs, tol)
}

/// `d(θ)` by the support function.
pub fn diameter_at(hull: &Hull, theta: f64) -> f64 {
    let phi = normal_of_jaw(theta);
    hull.support_value(phi) + hull.support_value(phi + HALF_TURN)
}

/// `r(θ)` about `center` by the support function.
pub fn radius_at(hull: &Hull, center: Point, theta: f64) -> f64 {
    let phi = normal_of_jaw(theta);
    hull.support_value(phi) - center.to_vec2().dot(dir(phi))
}

fn extrema_of(
    hull: &Hull,
    which: Which,
    runs: Vec<Run>,
    tol: &Tolerance,
) -> Result<Extrema, AnalysisError> {
    let period = match which {
        Which::Diameter => HALF_TURN,
        Which::Radius(_) => TURN,
    };
    // Runs are in normal angles so far; the circle closes on itself. Neighbouring
    // pieces may disagree about a shared root by rounding: slivers go.
    let mut runs = drop_slivers(&runs, period, tol.sliver);
    for r in &mut runs {
        r.start = jaw_of_normal(r.start);
    }
    let k = runs.len();
    let mut extrema = Vec::new();
    let mut ramps = Vec::new();
    if k == 1 {
        if runs[0].sign != 0 {
            return Err(AnalysisError(
                "the derivative never changes sign (numerical breakdown)".into(),
            ));
        }
        let value = value_at(hull, which, runs[0].start + 0.5 * period);
        ramps.push(Ramp {
            from: 0.0,
            to: period,
            value,
        });
    } else {
        for i in 0..k {
            let prev = runs[(i + k - 1) % k].sign;
            let cur = runs[i].sign;
            let kind = match (prev, cur) {
                (1, -1) | (1, 0) | (0, -1) => Kind::Max,
                _ => Kind::Min,
            };
            let angle = wrap(runs[i].start, period);
            extrema.push(Extremum {
                kind,
                angle,
                value: value_at(hull, which, angle),
                contact: contact_at(hull, which, angle, tol),
            });
            if cur == 0 {
                let end = run_end(&runs, i, period);
                let from = wrap(runs[i].start, period);
                let to = from + (end - runs[i].start);
                ramps.push(Ramp {
                    from,
                    to,
                    value: value_at(hull, which, 0.5 * (from + to)),
                });
            }
        }
    }
    extrema.sort_by(|a, b| a.angle.total_cmp(&b.angle));
    ramps.sort_by(|a, b| a.from.total_cmp(&b.from));
    let symmetry = symmetry_of(&extrema, &ramps, period, tol);
    Ok(Extrema {
        which,
        period,
        extrema,
        ramps,
        runs,
        symmetry,
    })
}

fn value_at(hull: &Hull, which: Which, theta: f64) -> f64 {
    match which {
        Which::Diameter => diameter_at(hull, theta),
        Which::Radius(c) => radius_at(hull, c, theta),
    }
}

/// The support of feature `f` over a piece whose ends have the tangents `lo_t`, `hi_t`
/// (for the far side, those of the normals `φ + π`, already turned round).
fn support_of(hull: &Hull, f: usize, lo_t: Vec2, hi_t: Vec2) -> Support<'_> {
    match hull.feature(f) {
        Feature::Vertex(v) => Support::Point(hull.vertices[v]),
        Feature::Edge(e) => match &hull.edges[e] {
            Edge::Segment => Support::Point(hull.vertices[e]),
            Edge::Arc(a) => {
                // At the feature's own ends the parameter is exact; elsewhere invert.
                let t0 = if lo_t == hull.tangents[f] {
                    0.0
                } else {
                    a.t_at(lo_t)
                };
                let t1 = if hi_t == hull.tangents[f + 1] {
                    1.0
                } else {
                    a.t_at(hi_t)
                };
                Support::Arc { arc: a, t0, t1 }
            }
        },
    }
}

/// A box holding feature `f`, and whether it is curved.
fn feature_box(hull: &Hull, f: usize) -> (Rect, bool) {
    match hull.feature(f) {
        Feature::Vertex(v) => (Rect::point(hull.vertices[v]), false),
        Feature::Edge(e) => match &hull.edges[e] {
            Edge::Segment => (Rect::point(hull.vertices[e]), false),
            Edge::Arc(a) => (a.bbox, true),
        },
    }
}

/// The sign runs of the derivative over one piece.
fn piece_runs(hull: &Hull, which: Which, p: &Piece, tol: &Tolerance, out: &mut Vec<Run>) {
    let span = Span {
        lo: p.lo,
        hi: p.hi,
        lo_t: p.lo_tangent,
        hi_t: p.hi_tangent,
    };
    // Far from any extremum, boxes of the two curved features settle the sign at once
    // (a polygon's pieces go straight to the closed form).
    let (nb, near_curved) = feature_box(hull, p.near);
    let (fb, far_curved) = match (which, p.far) {
        (Which::Radius(c), _) => (Rect::point(c), false),
        (Which::Diameter, Opposite::Feature(f)) => feature_box(hull, f),
        (Which::Diameter, Opposite::Center) => (Rect::point(Point::ZERO), false),
    };
    if !near_curved && !far_curved {
        let (a, b) = (nb.lo, fb.lo);
        pair_runs(
            Support::Point(a),
            Support::Point(b),
            Relation::Slope,
            &span,
            tol,
            out,
        );
        return;
    }
    if let Some(s) = quick_sign(nb, fb, &span, Relation::Slope) {
        push_run(out, p.lo, s);
        return;
    }
    let near = support_of(hull, p.near, p.lo_tangent, p.hi_tangent);
    let far = match (which, p.far) {
        (Which::Radius(c), _) => Support::Point(c),
        (Which::Diameter, Opposite::Feature(f)) => {
            support_of(hull, f, -p.lo_tangent, -p.hi_tangent)
        }
        (Which::Diameter, Opposite::Center) => Support::Point(Point::ZERO),
    };
    pair_runs(near, far, Relation::Slope, &span, tol, out);
}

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

fn contact_at(hull: &Hull, which: Which, theta: f64, tol: &Tolerance) -> Contact {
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

/// Angles closer than this are the same when symmetry is judged (radians).
pub const SYMMETRY_ANGLE: f64 = 1e-9;

/// The smallest `T = period/m` under which the extrema and ramps repeat.
fn symmetry_of(extrema: &[Extremum], ramps: &[Ramp], period: f64, tol: &Tolerance) -> f64 {
    let k = extrema.len();
    if k == 0 {
        return period;
    }
    let vtol = tol
        .value
        .max(1e-12 * extrema.iter().map(|e| e.value.abs()).fold(0.0, f64::max));
    cyclic_symmetry(k, period, |shift, t| {
        (0..k).all(|i| {
            let a = &extrema[i];
            let b = &extrema[(i + shift) % k];
            a.kind == b.kind
                && (a.value - b.value).abs() <= vtol
                && angle_close(b.angle, a.angle + t, period, SYMMETRY_ANGLE)
        }) && ramps_repeat(ramps, t, period)
    })
}

fn ramps_repeat(ramps: &[Ramp], t: f64, period: f64) -> bool {
    ramps.iter().all(|r| {
        ramps.iter().any(|s| {
            angle_close(s.from, r.from + t, period, SYMMETRY_ANGLE)
                && angle_close(s.to, r.to + t, period, SYMMETRY_ANGLE)
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::deg;

    fn hull(v: &[(f64, f64)]) -> Hull {
        Hull::of_polygon(&v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>())
    }

    #[test]
    fn rectangle_has_two_minima_flush_and_two_maxima_on_diagonals() {
        let h = hull(&[(0., 0.), (3., 0.), (3., 2.), (0., 2.)]);
        let tol = Tolerance::for_size(13f64.sqrt());
        let e = diameter_extrema(&h, &tol).unwrap();
        let got: Vec<(Kind, f64, f64)> = e
            .extrema
            .iter()
            .map(|x| (x.kind, deg(x.angle), x.value))
            .collect();
        // Jaws along x (θ = 0): d = height 2, flush edges: min. Diagonal chord (3,2)
        // perpendicular to the jaws: θ = atan2(2,3) + 90°.
        assert_eq!(got.len(), 4);
        assert_eq!(got[0].0, Kind::Min);
        assert!(got[0].1.abs() < 1e-9 && (got[0].2 - 2.0).abs() < 1e-12);
        assert_eq!(e.extrema[0].contact.kind, ContactKind::ArcArc);
        assert_eq!(got[2].0, Kind::Min);
        assert!((got[2].1 - 90.0).abs() < 1e-9 && (got[2].2 - 3.0).abs() < 1e-12);
        let diag = deg((2f64).atan2(3.0));
        assert!(got
            .iter()
            .any(|g| g.0 == Kind::Max && (g.1 - (90.0 - diag)).abs() < 1e-9));
        assert!(got
            .iter()
            .any(|g| g.0 == Kind::Max && (g.1 - (90.0 + diag)).abs() < 1e-9));
        assert!((deg(e.symmetry) - 180.0).abs() < 1e-9);
    }

    #[test]
    fn square_has_symmetry_ninety() {
        let h = hull(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
        let e = diameter_extrema(&h, &Tolerance::for_size(2f64.sqrt())).unwrap();
        assert!((deg(e.symmetry) - 90.0).abs() < 1e-9);
        let r = radius_extrema(&h, Point::new(0.5, 0.5), &Tolerance::for_size(1.4)).unwrap();
        assert_eq!(r.extrema.len(), 8);
        assert!((deg(r.symmetry) - 90.0).abs() < 1e-9);
    }
}
