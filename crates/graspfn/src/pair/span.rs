//! What a pair function is evaluated on: the supporting features, the relation, and the
//! interval of normal angles, with the box test that settles most pairs at once.

use crate::curve::convex::ConvexArc;
use crate::curve::rect::{sign_of, Rect};
use crate::geom::{dir, lift_into, Point, Vec2, TURN};
use std::f64::consts::FRAC_PI_2;

/// A supporting feature over an interval: a point, or an arc over a parameter range.
#[derive(Clone, Copy, Debug)]
pub enum Support<'a> {
    /// A vertex (or the center of mass).
    Point(Point),
    /// An arc, supporting over `[t0, t1]` of its parameter during the interval.
    Arc {
        /// The arc.
        arc: &'a ConvexArc,
        /// Parameter at the interval's start.
        t0: f64,
        /// Parameter at its end.
        t1: f64,
    },
}

/// Which function of the pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// `(A − B)·u'(φ)`, `B` at the opposite normal or fixed.
    Slope,
    /// `(A − B)·u(φ)`, `B` at the same normal.
    Value,
}

/// An interval of normal angles with the unit tangents `u'` at its ends.
#[derive(Clone, Copy, Debug)]
pub struct Span {
    /// Start.
    pub lo: f64,
    /// End.
    pub hi: f64,
    /// `u'(lo)`.
    pub lo_t: Vec2,
    /// `u'(hi)`.
    pub hi_t: Vec2,
}

impl Span {
    /// An angle lifted by whole turns into the span (from just below its start).
    pub fn lift(&self, angle: f64) -> f64 {
        lift_into(angle, self.lo - 1e-9, TURN)
    }

    /// A box holding `u(φ)` (for the value) or `u'(φ)` (for the slope) over the span:
    /// the ends' directions and every axis direction crossed between them.
    pub fn direction_box(&self, rel: Relation) -> Rect {
        let quarter = FRAC_PI_2;
        let v = |t: Vec2| match rel {
            Relation::Slope => t,
            Relation::Value => -t.turn_90(),
        };
        let (a, b) = (v(self.lo_t), v(self.hi_t));
        let mut r = Rect {
            lo: Point::new(a.x.min(b.x), a.y.min(b.y)),
            hi: Point::new(a.x.max(b.x), a.y.max(b.y)),
        };
        // u'(φ) points at angle φ + π/2, u(φ) at φ.
        let shift = match rel {
            Relation::Slope => quarter,
            Relation::Value => 0.0,
        };
        let (lo, hi) = (self.lo + shift, self.hi + shift);
        let mut k = (lo / quarter).ceil();
        while k * quarter < hi && k * quarter - lo < TURN {
            let d = dir(k * quarter);
            r.lo.x = r.lo.x.min(d.x);
            r.lo.y = r.lo.y.min(d.y);
            r.hi.x = r.hi.x.max(d.x);
            r.hi.y = r.hi.y.max(d.y);
            k += 1.0;
        }
        r.inflate(4.0 * f64::EPSILON)
    }
}

/// The sign of the pair function over the whole span when boxes that hold the two
/// features decide it: `(A − B)·w` over `A ∈ a`, `B ∈ b`, `w` in the span's direction
/// box. Most pairs far from an extremum or a bitangent are settled so, without any
/// parameter inversion.
pub fn quick_sign(a: Rect, b: Rect, span: &Span, rel: Relation) -> Option<i8> {
    sign_of(a.minus(b).dot(span.direction_box(rel)))
}
