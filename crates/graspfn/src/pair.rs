//! Feature pairs (paper §3.1): the sign of a function of two supporting features over
//! an interval of normal angles, with its roots certified.
//!
//! Two relations occur, with `A(φ)` the support point of the first feature at normal
//! `φ` and `B` that of the second:
//!
//! * **Slope**, `B` at the opposite normal `φ + π` (or a fixed point, the center of mass):
//!   `d'(φ) = (A − B)·u'(φ)`, whose zeros are the extrema of the diameter (or radius).
//!   For an arc and a vertex `W` it vanishes where the arc's normal passes through `W`,
//!   the paper's equation (2): `P'(t)·(P(t) − W) = 0`; for two arcs where both normals
//!   lie on the chord, equations (1).
//! * **Value**, `B` at the same normal: `Δ(φ) = (A − B)·u(φ) = h_A(φ) − h_B(φ)`, whose zeros
//!   are common tangent lines: the bitangents of the convex hull.
//!
//! Vertex pairs are solved in closed form. An arc against a point gives one polynomial in
//! the arc's parameter (its homogeneous numerator, sign-preserving since weights are
//! positive), isolated by Bernstein subdivision. Two arcs are parametrised by the first
//! arc's parameter `u`, the second's `v(u)` tied to it by the parallel-tangent condition
//! (monotone, computed by safeguarded inversion); the function is bounded over every
//! parameter interval by boxes of the sub-curves' control points, intervals whose bound
//! keeps its sign are excluded, and the rest are bisected down to `1e-14` in `u`.
//!
//! Whatever finds the roots, signs are then taken at points between them, so each run's
//! sign is decided where the function is far from zero; roots closer than the angle
//! tolerance are one.

use crate::bernstein::{error_bound, Roots};
use crate::curve::{bernstein_box, Rect};
use crate::geom::{angle_of, dir, dir_deriv, lift_into, Point, Vec2, HALF_TURN, TURN};
use crate::piece::ConvexArc;
use crate::tolerance::Tolerance;
use std::f64::consts::FRAC_PI_2;

/// A run of constant sign of a pair function: from `start` to the next run's start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Run {
    /// Angle where the run starts.
    pub start: f64,
    /// `+1`, `−1`, or `0` where the function vanishes identically (a ramp).
    pub sign: i8,
}

/// Appends a run, merging it into the previous one when the sign is the same.
pub fn push_run(out: &mut Vec<Run>, start: f64, sign: i8) {
    match out.last() {
        Some(r) if r.sign == sign => {}
        _ => out.push(Run { start, sign }),
    }
}

/// Where run `i` of a circular run list over one `period` ends: the next run's start,
/// or, for the last run, the first run's start a period on.
pub fn run_end(runs: &[Run], i: usize, period: f64) -> f64 {
    match runs.get(i + 1) {
        Some(r) => r.start,
        None => runs[0].start + period,
    }
}

/// The circular run list `runs` over one `period`, without the runs narrower than `eps`
/// (see [`Tolerance::sliver`]): each such run is absorbed by the run before it, and
/// neighbours of one sign are merged, around the circle too. Linear in the number of
/// runs. If every run is a sliver, the widest is kept.
pub fn drop_slivers(runs: &[Run], period: f64, eps: f64) -> Vec<Run> {
    let k = runs.len();
    let width = |i: usize| run_end(runs, i, period) - runs[i].start;
    let mut out: Vec<Run> = Vec::with_capacity(k);
    for (i, r) in runs.iter().enumerate() {
        if width(i) > eps {
            push_run(&mut out, r.start, r.sign);
        }
    }
    if out.is_empty() {
        if let Some(i) = (0..k).max_by(|&i, &j| width(i).total_cmp(&width(j))) {
            out.push(runs[i]);
        }
    }
    if out.len() > 1 && out[0].sign == out[out.len() - 1].sign {
        out.remove(0);
    }
    out
}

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
    /// A box holding `u(φ)` (for the value) or `u'(φ)` (for the slope) over the span:
    /// the ends' directions and every axis direction crossed between them.
    pub fn direction_box(&self, rel: Relation) -> Rect {
        let quarter = FRAC_PI_2;
        let v = |t: Vec2| match rel {
            Relation::Slope => t,
            Relation::Value => Vec2::new(t.y, -t.x),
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
    let (lo, hi) = a.minus(b).dot(span.direction_box(rel));
    if lo > 0.0 {
        Some(1)
    } else if hi < 0.0 {
        Some(-1)
    } else {
        None
    }
}

/// Appends the sign runs of the pair function over the span.
pub fn pair_runs(
    a: Support,
    b: Support,
    rel: Relation,
    span: &Span,
    tol: &Tolerance,
    out: &mut Vec<Run>,
) {
    match (a, b) {
        (Support::Point(p), Support::Point(q)) => match rel {
            Relation::Slope => point_slope(p - q, span, tol.angle, out),
            Relation::Value => point_value(p - q, span, tol.angle, out),
        },
        (Support::Arc { arc, t0, t1 }, Support::Point(q)) => {
            arc_point(arc, t0, t1, q, rel, true, span, tol, out)
        }
        (Support::Point(p), Support::Arc { arc, t0, t1 }) => {
            arc_point(arc, t0, t1, p, rel, false, span, tol, out)
        }
        (
            Support::Arc {
                arc: aa,
                t0: u0,
                t1: u1,
            },
            Support::Arc {
                arc: bb,
                t0: v0,
                t1: v1,
            },
        ) => arc_arc(aa, (u0, u1), bb, (v0, v1), rel, span, tol, out),
    }
}

/// `d'(φ) = v·u'(φ) = |v| sin(ψ − φ)`, `ψ` the direction of `v`: positive before `ψ`,
/// negative after (a maximum). End signs come from the exact tangents; only a span that
/// holds a root, or ends within the tolerance of one, needs `ψ`.
fn point_slope(v: Vec2, s: &Span, tol: f64, out: &mut Vec<Run>) {
    let band2 = tol * tol * v.hypot2();
    let s_lo = v.dot(s.lo_t);
    let s_hi = v.dot(s.hi_t);
    let clear = |x: f64| x * x > band2;
    if s_lo > 0.0 && s_hi > 0.0 && clear(s_lo) && clear(s_hi) {
        push_run(out, s.lo, 1);
    } else if s_lo < 0.0 && s_hi < 0.0 && clear(s_lo) && clear(s_hi) {
        push_run(out, s.lo, -1);
    } else {
        let mid = 0.5 * (s.lo + s.hi);
        let psi = lift_into(angle_of(v), mid - HALF_TURN, TURN);
        if psi > s.lo + tol && psi < s.hi - tol {
            push_run(out, s.lo, 1);
            push_run(out, psi, -1);
        } else {
            let g = v.dot(dir_deriv(mid));
            push_run(out, s.lo, if g > 0.0 { 1 } else { -1 });
        }
    }
}

/// `Δ(φ) = v·u(φ)`: zero where `u ⟂ v`.
fn point_value(v: Vec2, s: &Span, tol: f64, out: &mut Vec<Run>) {
    if v.hypot2() == 0.0 {
        // The same point on both sides: a tie, given to the first.
        push_run(out, s.lo, 1);
        return;
    }
    let psi = angle_of(v);
    let mut roots: Vec<f64> = [psi + FRAC_PI_2, psi - FRAC_PI_2]
        .iter()
        .map(|&r| lift_into(r, s.lo, TURN))
        .filter(|&r| r > s.lo + tol && r < s.hi - tol)
        .collect();
    roots.sort_by(f64::total_cmp);
    let mut bounds = vec![s.lo];
    bounds.extend(roots);
    bounds.push(s.hi);
    for w in bounds.windows(2) {
        let m = 0.5 * (w[0] + w[1]);
        push_run(out, w[0], if v.dot(dir(m)) >= 0.0 { 1 } else { -1 });
    }
}

/// Arc against a point. `arc_first`: the arc is the pair's first feature.
#[allow(clippy::too_many_arguments)]
fn arc_point(
    arc: &ConvexArc,
    t0: f64,
    t1: f64,
    q: Point,
    rel: Relation,
    arc_first: bool,
    span: &Span,
    tol: &Tolerance,
    out: &mut Vec<Run>,
) {
    if rel == Relation::Slope {
        if let Some(c) = arc.circle {
            if (c.center - q).hypot() <= tol.value {
                // A circle about the point: the normals all pass through it.
                push_run(out, span.lo, 0);
                return;
            }
        }
    }
    let [x, y, w] = arc.bez.coordinates();
    let dx = x.sub(&w.scale(q.x));
    let dy = y.sub(&w.scale(q.y));
    let [nx, ny] = &arc.hodo;
    let g = match rel {
        // N·(H − qW): the sign of d' for the arc on either side.
        Relation::Slope => nx.mul(&dx).add(&ny.mul(&dy)),
        // (H − qW) × N: the sign of h_arc − q·u.
        Relation::Value => dx.mul(ny).sub(&dy.mul(nx)),
    };
    let flip = rel == Relation::Value && !arc_first;
    let scale = nx.max_abs().max(ny.max_abs()) * dx.max_abs().max(dy.max_abs());
    let eps = error_bound(scale, g.degree());
    let local = g.restrict(t0, t1);
    let roots = match local.roots(eps) {
        Roots::Zero => {
            push_run(out, span.lo, if rel == Relation::Slope { 0 } else { 1 });
            return;
        }
        Roots::Some(r) => r,
    };
    let far = rel == Relation::Slope && !arc_first;
    let phi_of = |t: f64| -> f64 {
        let (_, n) = arc.point_tangent(t);
        let a = angle_of(n) - FRAC_PI_2 - if far { HALF_TURN } else { 0.0 };
        lift_into(a, span.lo - 1e-9, TURN)
    };
    let sign_at = |t: f64| -> i8 {
        let v = g.eval(t);
        let s = if v > 0.0 {
            1
        } else if v < 0.0 {
            -1
        } else {
            0
        };
        if flip {
            -s
        } else {
            s
        }
    };
    emit(
        roots.iter().map(|r| t0 + (t1 - t0) * r).collect(),
        t0,
        t1,
        &phi_of,
        &sign_at,
        span,
        tol.angle,
        out,
    );
}

/// Runs from roots in a parameter: boundaries at the roots' angles, signs at the
/// parameter midpoints between them. Roots whose angles are within `tol` of each other
/// or of the span's ends are merged away.
#[allow(clippy::too_many_arguments)]
fn emit(
    roots: Vec<f64>,
    t0: f64,
    t1: f64,
    phi_of: &dyn Fn(f64) -> f64,
    sign_at: &dyn Fn(f64) -> i8,
    span: &Span,
    tol: f64,
    out: &mut Vec<Run>,
) {
    let mut cuts: Vec<(f64, f64)> = Vec::with_capacity(roots.len() + 2);
    cuts.push((t0, span.lo));
    for r in roots {
        let phi = phi_of(r).max(span.lo).min(span.hi);
        let last = cuts[cuts.len() - 1].1;
        if phi > last + tol && phi < span.hi - tol {
            cuts.push((r, phi));
        }
    }
    cuts.push((t1, span.hi));
    for w in cuts.windows(2) {
        let mut s = sign_at(0.5 * (w[0].0 + w[1].0));
        if s == 0 {
            // A root exactly at the midpoint of a run without sign change: look aside.
            s = sign_at(0.75 * w[0].0 + 0.25 * w[1].0);
        }
        push_run(out, w[0].1, if s == 0 { 1 } else { s });
    }
}

/// The largest number of sub-intervals examined for one pair of arcs.
pub const ARC_PAIR_BUDGET: usize = 20_000;

/// Parameter intervals of an arc pair narrower than this are decided by the signs at
/// their ends (`1e-12` of the parameter is far below the angle tolerance's effect on
/// any extremum, and above the rounding of the enclosures).
pub const ARC_PAIR_WIDTH: f64 = 1e-12;

/// Two arcs: parametrised by the first arc's `u`, the second's `v(u)` tied by parallel
/// tangents (antiparallel for the slope, parallel for the value).
#[allow(clippy::too_many_arguments)]
fn arc_arc(
    a: &ConvexArc,
    (u0, u1): (f64, f64),
    b: &ConvexArc,
    (v0, v1): (f64, f64),
    rel: Relation,
    span: &Span,
    tol: &Tolerance,
    out: &mut Vec<Run>,
) {
    if rel == Relation::Slope {
        if let (Some(c), Some(d)) = (a.circle, b.circle) {
            if (c.center - d.center).hypot() <= tol.value {
                push_run(out, span.lo, 0);
                return;
            }
        }
    }
    let v_of = |u: f64| -> f64 {
        let (_, n) = a.point_tangent(u);
        match rel {
            Relation::Slope => b.t_at(-n),
            Relation::Value => b.t_at(n),
        }
    };
    let g = |u: f64, v: f64| -> f64 {
        let (p, n) = a.point_tangent(u);
        let q = b.bez.point(v);
        match rel {
            Relation::Slope => (p - q).dot(n),
            Relation::Value => (p - q).cross(n),
        }
    };
    // Subdivision rounds: the boxes are widened by a bound on its error, absolute and
    // relative to the curves' size, so that exclusion is never wrong.
    let ea = 256.0 * f64::EPSILON * a.bez.scale();
    let eb = 256.0 * f64::EPSILON * b.bez.scale();
    let en = 256.0 * f64::EPSILON * a.hodo[0].max_abs().max(a.hodo[1].max_abs());
    let bound = |u0: f64, u1: f64, v0: f64, v1: f64| -> (f64, f64) {
        let pb = a.bez.sub(u0, u1).control_box().inflate(ea);
        let qb = b.bez.sub(v0.min(v1), v0.max(v1)).control_box().inflate(eb);
        let nb: Rect =
            bernstein_box(&a.hodo[0].restrict(u0, u1), &a.hodo[1].restrict(u0, u1)).inflate(en);
        match rel {
            Relation::Slope => pb.minus(qb).dot(nb),
            Relation::Value => pb.minus(qb).cross(nb),
        }
    };
    let mut roots = Vec::new();
    let mut budget = ARC_PAIR_BUDGET;
    let mut stack = vec![(u0, u1, v0, v1, g(u0, v0), g(u1, v1), 0u32)];
    let mut exhausted = false;
    while let Some((ua, ub, va, vb, ga, gb, depth)) = stack.pop() {
        if budget == 0 {
            exhausted = true;
            break;
        }
        budget -= 1;
        let (lo, hi) = bound(ua, ub, va, vb);

        if lo > 0.0 || hi < 0.0 {
            continue;
        }
        if ub - ua <= ARC_PAIR_WIDTH || depth >= 60 {
            if ga == 0.0 || gb == 0.0 || (ga > 0.0) != (gb > 0.0) {
                roots.push(0.5 * (ua + ub));
            }
            continue;
        }
        let um = 0.5 * (ua + ub);
        let vm = v_of(um);
        let gm = g(um, vm);
        stack.push((um, ub, vm, vb, gm, gb, depth + 1));
        stack.push((ua, um, va, vm, ga, gm, depth + 1));
    }
    if exhausted {
        // The function is zero to rounding over much of the span (arcs of one circle
        // given without their center, say): judge by its size.
        let scale = {
            let bx = a.bez.control_box();
            let d = (bx.hi - bx.lo).hypot();
            let (_, n) = a.point_tangent(0.5 * (u0 + u1));
            d * n.hypot()
        };
        let k = 64;
        let small = (0..=k).all(|i| {
            let u = u0 + (u1 - u0) * i as f64 / k as f64;
            g(u, v_of(u)).abs() <= 1e-9 * scale
        });
        if small && rel == Relation::Slope {
            push_run(out, span.lo, 0);
            return;
        }
        roots.clear();
        let mut prev = g(u0, v0);
        for i in 1..=4 * k {
            let u = u0 + (u1 - u0) * i as f64 / (4 * k) as f64;
            let cur = g(u, v_of(u));
            if (prev > 0.0) != (cur > 0.0) {
                roots.push(u);
            }
            prev = cur;
        }
    }
    roots.sort_by(f64::total_cmp);
    let phi_of = |u: f64| -> f64 {
        let (_, n) = a.point_tangent(u);
        lift_into(angle_of(n) - FRAC_PI_2, span.lo - 1e-9, TURN)
    };
    let sign_at = |u: f64| -> i8 {
        let v = g(u, v_of(u));
        if v > 0.0 {
            1
        } else if v < 0.0 {
            -1
        } else {
            0
        }
    };
    emit(roots, u0, u1, &phi_of, &sign_at, span, tol.angle, out);
}
