//! Vertex pairs in closed form: two points, or a point and the center of mass.

use crate::geom::{angle_of, dir, dir_deriv, lift_into, Vec2, HALF_TURN, TURN};
use crate::pair::run::{push_run, Run};
use crate::pair::span::Span;
use std::f64::consts::FRAC_PI_2;

/// `d'(φ) = v·u'(φ) = |v| sin(ψ − φ)`, `ψ` the direction of `v`: positive before `ψ`,
/// negative after (a maximum). End signs come from the exact tangents; only a span that
/// holds a root, or ends within the tolerance of one, needs `ψ`.
pub fn point_slope(v: Vec2, s: &Span, tol: f64, out: &mut Vec<Run>) {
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
pub fn point_value(v: Vec2, s: &Span, tol: f64, out: &mut Vec<Run>) {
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
