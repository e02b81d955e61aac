//! Two arcs: the paper's equations (1), with the second arc's parameter tied to the
//! first's by the parallel-tangent condition.

use crate::curve::piece::ConvexArc;
use crate::curve::rect::{bernstein_box, Rect};
use crate::geom::{angle_of, lift_into, TURN};
use crate::pair::run::{emit, push_run, Run};
use crate::pair::span::{Relation, Span};
use crate::tolerance::Tolerance;
use std::f64::consts::FRAC_PI_2;

/// The largest number of sub-intervals examined for one pair of arcs.
pub const ARC_PAIR_BUDGET: usize = 20_000;

/// Parameter intervals of an arc pair narrower than this are decided by the signs at
/// their ends (`1e-12` of the parameter is far below the angle tolerance's effect on
/// any extremum, and above the rounding of the enclosures).
pub const ARC_PAIR_WIDTH: f64 = 1e-12;

/// Two arcs: parametrised by the first arc's `u`, the second's `v(u)` tied by parallel
/// tangents (antiparallel for the slope, parallel for the value).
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
