//! The sign of `d'` (or `r'`) over one antipodal piece: the piece's two supports handed
//! to the pair functions of [`crate::pair`].

use crate::curve::rect::Rect;
use crate::extrema::extremum::Which;
use crate::geom::{Point, Vec2};
use crate::hull::antipodal::{Opposite, Piece};
use crate::hull::feature::{Edge, Feature, Hull};
use crate::pair::run::{push_run, Run};
use crate::pair::span::{quick_sign, Relation, Span, Support};
use crate::pair::{pair_runs, Unresolved};
use crate::tolerance::Tolerance;

/// The support of feature `f` over a piece whose ends have the tangents `lo_t`, `hi_t`
/// (for the far side, those of the normals `φ + π`, already turned round).
fn support_of(hull: &Hull, f: usize, lo_t: Vec2, hi_t: Vec2) -> Support<'_> {
    match hull.feature(f) {
        Feature::Vertex(v) => Support::Point(hull.vertices[v]),
        Feature::Edge(e) => match &hull.edges[e] {
            Edge::Segment => Support::Point(hull.vertices[e]),
            Edge::Arc(a) => {
                // At the feature's own ends the parameter is exact; elsewhere invert.
                let t0 = if lo_t == hull.tangent(f) {
                    0.0
                } else {
                    a.t_at(lo_t)
                };
                let t1 = if hi_t == hull.tangent(f + 1) {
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
pub fn piece_runs(
    hull: &Hull,
    which: Which,
    p: &Piece,
    tol: &Tolerance,
    out: &mut Vec<Run>,
) -> Result<(), Unresolved> {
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
        return pair_runs(
            Support::Point(a),
            Support::Point(b),
            Relation::Slope,
            &span,
            tol,
            out,
        );
    }
    if let Some(s) = quick_sign(nb, fb, &span, Relation::Slope) {
        push_run(out, p.lo, s);
        return Ok(());
    }
    let near = support_of(hull, p.near, p.lo_tangent, p.hi_tangent);
    let far = match (which, p.far) {
        (Which::Radius(c), _) => Support::Point(c),
        (Which::Diameter, Opposite::Feature(f)) => {
            support_of(hull, f, -p.lo_tangent, -p.hi_tangent)
        }
        (Which::Diameter, Opposite::Center) => Support::Point(Point::ZERO),
    };
    pair_runs(near, far, Relation::Slope, &span, tol, out)
}
