//! Two arcs: the paper's equations (1), solved in the normal angle `φ` with certified
//! enclosures.
//!
//! With `A(φ)` the point of the first arc whose outward normal is `u(φ)` and `B(φ)` the
//! second arc's point at the opposite normal (the slope, `d'`) or at the same normal (the
//! value, `h_A − h_B`), the pair function is
//!
//! ```text
//! slope:  f(φ) = (A − B)·u'(φ),   f'(φ) = ρ_A + ρ_B − (A − B)·u(φ)
//! value:  f(φ) = (A − B)·u(φ),    f'(φ) = (A − B)·u'(φ)
//! ```
//!
//! because a support point moves along its tangent at the speed `ρ = ds/dφ`, the radius
//! of curvature (`A' = ρ_A u'`, `B' = −ρ_B u'` on the opposite side). Its zeros with both
//! tangents antiparallel are exactly the solutions of equations (1) (the chord `AB` on
//! both normals), so nothing is lost by tying both arcs to `φ`; and no root is invented,
//! because every support point is enclosed by a certified bracket of its parameter
//! ([`ConvexArc::tangent_bracket`]), never found by an unchecked inversion.
//!
//! Over an interval `Φ` of normals `f` is bounded two ways: directly, by boxes of the two
//! sub-arcs and of the directions; and by the mean-value form
//! `f(Φ) ⊂ f(m) + f'(Φ)·(Φ − m)`, whose width shrinks with the square of `Φ`'s when `f`
//! is nearly flat (a circle drawn with cubic Béziers, whose `d'` is `1e-7` of its size),
//! where direct bounds shrink only linearly. An interval is excluded when either bound
//! keeps one sign; where `f'(Φ)` keeps one sign, `f` is monotone there and certified signs
//! at the two ends decide whether it holds exactly one root, which bisection on certified
//! signs then locates; otherwise the interval is halved. Roots are located until the
//! signs at the two ends of the interval are certain and the interval narrower than
//! [`ROOT_WIDTH`]; an interval that rounding leaves wider than [`ANGLE_PRECISION`], or a
//! pair that exhausts [`ARC_PAIR_BUDGET`], is an [`Unresolved`] error: the part is refused
//! rather than answered to less than the promised precision.

use crate::curve::convex::ConvexArc;
use crate::curve::dd::DD_EPSILON;
use crate::curve::rect::{mul_range, sign_of, Rect};
use crate::geom::{angle_of, dir, Vec2};
use crate::pair::run::{push_run, Run};
use crate::pair::span::{Relation, Span};
use crate::tolerance::Tolerance;

/// The most intervals examined for one pair of arcs.
pub const ARC_PAIR_BUDGET: usize = 20_000;

/// Roots are located to this width of the normal angle (radians), where rounding allows.
pub const ROOT_WIDTH: f64 = 1e-13;

/// Every root is certified to lie within this of the angle reported (radians): where
/// rounding leaves a wider interval, the pair is unresolved.
pub const ANGLE_PRECISION: f64 = 1e-10;

/// Parameter brackets are first narrowed to this width: enough to settle the sign of the
/// pair function wherever it is not within about this of zero.
const COARSE: f64 = 1e-9;

/// Intervals of normals narrower than this are not halved further (radians): a band
/// where rounding hides the sign is covered by a few of them.
const MIN_WIDTH: f64 = ANGLE_PRECISION / 8.0;

/// A pair function that rounding keeps from being resolved to the promised precision.
#[derive(Clone, Debug, PartialEq)]
pub struct Unresolved {
    /// The normal angle where it happened (radians, the span's lifted angles).
    pub at: f64,
    /// The width of the interval that could not be decided (radians).
    pub width: f64,
}

/// One direction of the normal at which both arcs' support points are enclosed.
#[derive(Clone, Copy, Debug)]
struct Node {
    /// The unit outward normal of the first arc.
    n: Vec2,
    /// Its angle, lifted into the span.
    phi: f64,
    /// Brackets of the two arcs' parameters there.
    ta: (f64, f64),
    tb: (f64, f64),
    /// An enclosure of the pair function there.
    f: (f64, f64),
    /// For the slope, an enclosure of `d = (A − B)·u` there (unused for the value).
    d: (f64, f64),
}

impl Node {
    fn sign(&self) -> i8 {
        sign_of(self.f).unwrap_or(0)
    }
}

/// The pair of arcs and what the function is.
struct Pair<'a> {
    a: &'a ConvexArc,
    b: &'a ConvexArc,
    rel: Relation,
}

/// The angle from `a` to `b` (both unit), counterclockwise, in `[0, π)`; slightly
/// widened for its rounding.
fn angle_between(a: Vec2, b: Vec2) -> f64 {
    a.cross(b).atan2(a.dot(b)).max(0.0) * (1.0 + 1e-12) + 1e-300
}

/// `[a.0, a.1] · [b.0, b.1]`, widened for its rounding.
fn times(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (lo, hi) = mul_range(a.0, a.1, b.0, b.1);
    let e = 2.0 * f64::EPSILON * lo.abs().max(hi.abs());
    (lo - e, hi + e)
}

fn plus(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (lo, hi) = (a.0 + b.0, a.1 + b.1);
    let e = 2.0 * f64::EPSILON * lo.abs().max(hi.abs());
    (lo - e, hi + e)
}

impl Pair<'_> {
    /// The direction `e` the function projects on, at normal `n`: `u'` or `u`.
    fn projection(&self, n: Vec2) -> Vec2 {
        match self.rel {
            Relation::Slope => n.turn_90(),
            Relation::Value => n,
        }
    }

    /// The second arc's tangent at the normal `n` of the first.
    fn far_tangent(&self, n: Vec2) -> Vec2 {
        match self.rel {
            Relation::Slope => -n.turn_90(),
            Relation::Value => n.turn_90(),
        }
    }

    /// The node at normal `n` (angle `phi`), the parameters searched within the hints:
    /// brackets to [`COARSE`] first, narrowed to rounding only where the function's sign
    /// is not yet certain, and double-double support points where even that is not.
    fn node(&self, n: Vec2, phi: f64, ha: (f64, f64), hb: (f64, f64)) -> Node {
        let coarse = self.node_to(n, phi, ha, hb, COARSE);
        if coarse.sign() != 0 {
            return coarse;
        }
        let mut node = self.node_to(n, phi, coarse.ta, coarse.tb, 0.0);
        if node.sign() == 0 {
            // Doubles cannot tell the sign here: the support points in double-double.
            let e = self.projection(n);
            let (pa, ea) = self.a.precise_support(n.turn_90(), node.ta);
            let (pb, eb) = self.b.precise_support(self.far_tangent(n), node.tb);
            // e is a double vector, so the projection is exact up to the arithmetic's
            // rounding; `n` and `e` are unit to a few ulps, which scales `f` by as little.
            let v = (pa[0] - pb[0]).scale(e.x) + (pa[1] - pb[1]).scale(e.y);
            let size = pa[0].to_f64().abs()
                + pa[1].to_f64().abs()
                + pb[0].to_f64().abs()
                + pb[1].to_f64().abs();
            let err = (ea + eb) * (e.x.abs() + e.y.abs()) + 8.0 * DD_EPSILON * size;
            let c = v.to_f64();
            node.f = (node.f.0.max(c - err), node.f.1.min(c + err));
        }
        node
    }

    /// The node with brackets narrowed to `width`.
    fn node_to(&self, n: Vec2, phi: f64, ha: (f64, f64), hb: (f64, f64), width: f64) -> Node {
        let ta = if ha.0 == ha.1 {
            ha
        } else {
            self.a.tangent_bracket_to(n.turn_90(), ha.0, ha.1, width)
        };
        let tb = if hb.0 == hb.1 {
            hb
        } else {
            self.b
                .tangent_bracket_to(self.far_tangent(n), hb.0, hb.1, width)
        };
        let e = self.projection(n);
        let eb = Rect::point(e.to_point()).inflate(4.0 * f64::EPSILON);
        let chord = self
            .a
            .box_over(ta.0, ta.1)
            .minus(self.b.box_over(tb.0, tb.1));
        let f = chord.dot(eb);
        let d = match self.rel {
            Relation::Slope => chord.dot(Rect::point(n.to_point()).inflate(4.0 * f64::EPSILON)),
            Relation::Value => (0.0, 0.0),
        };
        Node {
            n,
            phi,
            ta,
            tb,
            f,
            d,
        }
    }

    /// The node halfway (in direction) between `l` and `r`.
    fn middle(&self, l: &Node, r: &Node, span: &Span) -> Node {
        let m = l.n + r.n;
        self.node_between(m / m.hypot(), l, r, span)
    }

    /// The node at normal `n`, which lies between `l` and `r`.
    fn node_between(&self, n: Vec2, l: &Node, r: &Node, span: &Span) -> Node {
        let phi = span.lift(angle_of(n)).clamp(l.phi, r.phi);
        self.node(n, phi, (l.ta.0, r.ta.1), (l.tb.0, r.tb.1))
    }

    /// The boxes of the two sub-arcs between nodes `l` and `r`.
    fn boxes(&self, l: &Node, r: &Node) -> (Rect, Rect) {
        (
            self.a.box_over(l.ta.0, r.ta.1),
            self.b.box_over(l.tb.0, r.tb.1),
        )
    }

    /// Direct bounds of `f` over the sub-span between two nodes, given the boxes of the
    /// two sub-arcs there.
    fn direct(&self, (ab, bb): (Rect, Rect), sub: &Span) -> (f64, f64) {
        ab.minus(bb).dot(sub.direction_box(self.rel))
    }

    /// Bounds of `f'` between `l` and `r`, given the boxes of the sub-arcs and the direct
    /// bounds `f` of `f` there, and the middle node `m`. For the slope
    /// `f' = ρ_A + ρ_B − d` with `d' = f`, so `d` is bounded by its own mean-value form
    /// `d(m) + f·(Φ − m)`: the cancellation of `ρ_A + ρ_B` against `d` (a near-circle) is
    /// then kept to second order.
    #[allow(clippy::too_many_arguments)]
    fn derivative(
        &self,
        l: &Node,
        r: &Node,
        m: &Node,
        (ab, bb): (Rect, Rect),
        sub: &Span,
        f: (f64, f64),
        w: (f64, f64),
    ) -> (f64, f64) {
        match self.rel {
            Relation::Slope => {
                let (ra0, ra1) = self.a.radius_range(l.ta.0, r.ta.1);
                let (rb0, rb1) = self.b.radius_range(l.tb.0, r.tb.1);
                let d = plus(m.d, times(f, (-w.0, w.1)));
                plus((ra0 + rb0, ra1 + rb1), (-d.1, -d.0))
            }
            Relation::Value => ab.minus(bb).dot(sub.direction_box(Relation::Slope)),
        }
    }
}

/// The sub-span between two nodes, for its direction boxes.
fn sub_span(l: &Node, r: &Node) -> Span {
    Span {
        lo: l.phi,
        hi: r.phi,
        lo_t: l.n.turn_90(),
        hi_t: r.n.turn_90(),
    }
}

/// Two arcs over the span: `(u0, u1)` and `(v0, v1)` the parameters of the first and
/// second arc at the span's ends (an end exactly at 0 or 1 is taken as exact; others
/// are re-bracketed). Appends the sign runs; ramps are concentric circles.
#[allow(clippy::too_many_arguments)]
pub fn arc_arc(
    a: &ConvexArc,
    (u0, u1): (f64, f64),
    b: &ConvexArc,
    (v0, v1): (f64, f64),
    rel: Relation,
    span: &Span,
    tol: &Tolerance,
    out: &mut Vec<Run>,
) -> Result<(), Unresolved> {
    if rel == Relation::Slope {
        if let (Some(c), Some(d)) = (a.circle, b.circle) {
            if (c.center - d.center).hypot() <= tol.value {
                push_run(out, span.lo, 0);
                return Ok(());
            }
        }
    }
    let pair = Pair { a, b, rel };
    let hint = |t: f64, lo: f64, hi: f64| {
        if t == 0.0 || t == 1.0 {
            (t, t)
        } else {
            (lo, hi)
        }
    };
    let normal = |t: Vec2| -t.turn_90() / t.hypot();
    let n0 = normal(span.lo_t);
    let n1 = normal(span.hi_t);
    let l0 = pair.node(n0, span.lo, hint(u0, 0.0, 1.0), hint(v0, 0.0, 1.0));
    let r0 = pair.node(n1, span.hi, hint(u1, l0.ta.0, 1.0), hint(v1, l0.tb.0, 1.0));
    let mut stack = vec![(l0, r0, 0u32)];
    let mut budget = ARC_PAIR_BUDGET;
    let mut runs = Emitter { out, band: None };
    while let Some((l, r, depth)) = stack.pop() {
        if budget == 0 {
            return Err(Unresolved {
                at: l.phi,
                width: r.phi - l.phi,
            });
        }
        budget -= 1;
        let sub = sub_span(&l, &r);
        let boxes = pair.boxes(&l, &r);
        let direct = pair.direct(boxes, &sub);
        if let Some(s) = sign_of(direct) {
            runs.emit(l.phi, s)?;
            continue;
        }
        let w = angle_between(l.n, r.n);
        if w <= MIN_WIDTH || depth > 64 {
            runs.undecided(&l, &r)?;
            continue;
        }
        let m = pair.middle(&l, &r, span);
        let (wl, wr) = (angle_between(l.n, m.n), angle_between(m.n, r.n));
        let df = pair.derivative(&l, &r, &m, boxes, &sub, direct, (wl, wr));
        let mean = plus(m.f, times(df, (-wl, wr)));
        if let Some(s) = sign_of(mean) {
            runs.emit(l.phi, s)?;
            continue;
        }
        if sign_of(df).is_some() {
            // Monotone: the certain signs at the ends decide.
            match (l.sign(), r.sign()) {
                (sl, sr) if sl != 0 && sl == sr => {
                    runs.emit(l.phi, sl)?;
                    continue;
                }
                (sl, sr) if sl != 0 && sr != 0 => {
                    let (root, width) = refine(&pair, l, r, span);
                    if width > ANGLE_PRECISION {
                        return Err(Unresolved { at: root, width });
                    }
                    runs.emit(l.phi, sl)?;
                    runs.emit(root, sr)?;
                    continue;
                }
                _ => {}
            }
        }
        stack.push((m, r, depth + 1));
        stack.push((l, m, depth + 1));
    }
    runs.finish()
}

/// Appends the runs in order, keeping a *band* of normals where rounding hides the sign
/// (an interval left undecided at the narrowest width): where the sign differs on the two
/// sides of a band, the root is in it and is placed at its middle, and a band wider than
/// [`ANGLE_PRECISION`] holding a root is [`Unresolved`].
struct Emitter<'a> {
    out: &'a mut Vec<Run>,
    band: Option<(f64, f64)>,
}

impl Emitter<'_> {
    fn emit(&mut self, phi: f64, s: i8) -> Result<(), Unresolved> {
        match self.band.take() {
            None => push_run(self.out, phi, s),
            Some((lo, hi)) => match self.out.last() {
                Some(last) if last.sign == s => {}
                Some(_) => {
                    if hi - lo > ANGLE_PRECISION {
                        return Err(Unresolved {
                            at: 0.5 * (lo + hi),
                            width: hi - lo,
                        });
                    }
                    push_run(self.out, 0.5 * (lo + hi), s);
                }
                None => push_run(self.out, lo, s),
            },
        }
        Ok(())
    }

    /// An interval too narrow to halve: its ends' signs, where certain, bound a band.
    fn undecided(&mut self, l: &Node, r: &Node) -> Result<(), Unresolved> {
        if l.sign() != 0 {
            self.emit(l.phi, l.sign())?;
        }
        self.band = Some(match self.band {
            Some((lo, _)) => (lo, r.phi),
            None => (l.phi, r.phi),
        });
        if r.sign() != 0 {
            self.emit(r.phi, r.sign())?;
        }
        Ok(())
    }

    /// The span's end: a band left open must be narrow enough for the next span to
    /// place its root.
    fn finish(self) -> Result<(), Unresolved> {
        match self.band {
            Some((lo, hi)) if hi - lo > ANGLE_PRECISION => Err(Unresolved {
                at: 0.5 * (lo + hi),
                width: hi - lo,
            }),
            _ => Ok(()),
        }
    }
}

/// The single root between `l` and `r` (certain, opposite signs; `f` monotone):
/// Illinois steps on the middle of `f`'s enclosures, each accepted only on a certain sign,
/// until the step is narrower than [`ROOT_WIDTH`]; then the bracket is closed around the
/// estimate by two nodes [`ROOT_WIDTH`] apart whose signs are certain, or, where rounding
/// hides them (a band), by bisection towards the band from both sides. Returns the root's
/// angle and the width of its interval.
fn refine(pair: &Pair, mut l: Node, mut r: Node, span: &Span) -> (f64, f64) {
    let sl = l.sign();
    let value = |n: &Node| 0.5 * (n.f.0 + n.f.1);
    let at = |phi: f64, l: &Node, r: &Node| pair.node_between(dir(phi), l, r, span);
    let (mut fl, mut fr) = (value(&l), value(&r));
    let mut side = 0i8;
    let mut estimate = 0.5 * (l.phi + r.phi);
    for _ in 0..40 {
        let w = r.phi - l.phi;
        if w <= ROOT_WIDTH {
            return (0.5 * (l.phi + r.phi), w);
        }
        let mut phi = if fr != fl {
            (l.phi * fr - r.phi * fl) / (fr - fl)
        } else {
            0.5 * (l.phi + r.phi)
        };
        if !(phi > l.phi + 1e-3 * w && phi < r.phi - 1e-3 * w) {
            phi = 0.5 * (l.phi + r.phi);
        }
        let step = (phi - estimate).abs();
        estimate = phi;
        let m = at(phi, &l, &r);
        match m.sign() {
            s if s == sl => {
                l = m;
                fl = value(&l);
                if side == -1 {
                    fr *= 0.5;
                }
                side = -1;
            }
            0 => break,
            _ => {
                r = m;
                fr = value(&r);
                if side == 1 {
                    fl *= 0.5;
                }
                side = 1;
            }
        }
        if step <= ROOT_WIDTH {
            break;
        }
    }
    // Close the bracket around the estimate.
    let h = 0.5 * ROOT_WIDTH;
    if estimate - h > l.phi && estimate + h < r.phi {
        let a = at(estimate - h, &l, &r);
        let b = at(estimate + h, &l, &r);
        if a.sign() == sl && b.sign() == -sl {
            return (estimate, b.phi - a.phi);
        }
        if a.sign() == sl {
            l = a;
        } else if a.sign() == -sl {
            r = a;
        }
        if b.sign() == -sl && b.phi < r.phi {
            r = b;
        } else if b.sign() == sl && b.phi > l.phi {
            l = b;
        }
    }
    band(pair, l, r, span)
}

/// Bisection between `l` and `r` (certain, opposite signs) to the band where rounding
/// hides the sign: its left edge is the last node of `l`'s sign, its right edge the first
/// of `r`'s, each found to [`ROOT_WIDTH`] (a simple root leaves no band: both edges meet).
fn band(pair: &Pair, l: Node, r: Node, span: &Span) -> (f64, f64) {
    let sl = l.sign();
    let a = narrow(pair, l, r, span, |n| n.sign() == sl).0;
    let d = narrow(pair, a, r, span, |n| n.sign() != -sl).1;
    (0.5 * (a.phi + d.phi), d.phi - a.phi)
}

/// Bisection of the normals between `l` and `r` to the boundary of a predicate that holds
/// at `l` and not at `r`, down to [`ROOT_WIDTH`].
fn narrow(
    pair: &Pair,
    mut l: Node,
    mut r: Node,
    span: &Span,
    holds: impl Fn(&Node) -> bool,
) -> (Node, Node) {
    for _ in 0..80 {
        if r.phi - l.phi <= ROOT_WIDTH {
            break;
        }
        let m = pair.middle(&l, &r, span);
        if m.phi <= l.phi || m.phi >= r.phi {
            break;
        }
        if holds(&m) {
            l = m;
        } else {
            r = m;
        }
    }
    (l, r)
}
