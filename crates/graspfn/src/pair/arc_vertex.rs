//! An arc against a point (a vertex, or the center of mass): the paper's equation (2),
//! one polynomial in the arc's parameter, isolated by Bernstein subdivision.

use crate::curve::bernstein::{error_bound, Roots};
use crate::curve::convex::ConvexArc;
use crate::geom::{angle_of, Point, HALF_TURN};
use crate::pair::run::{push_run, Run};
use crate::pair::span::{Relation, Span};
use crate::tolerance::Tolerance;
use std::f64::consts::FRAC_PI_2;

/// Arc against a point. `arc_first`: the arc is the pair's first feature.
#[allow(clippy::too_many_arguments)]
pub fn arc_point(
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
        span.lift(a)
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
