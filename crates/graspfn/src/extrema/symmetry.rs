//! The symmetry period of a diameter or radius function, judged from its extrema and
//! ramps.

use crate::extrema::extremum::{Extremum, Ramp};
use crate::geom::{angle_close, cyclic_symmetry};
use crate::tolerance::{Tolerance, SYMMETRY, VALUE_REL};

/// The smallest `T = period/m` under which the extrema and ramps repeat.
pub fn symmetry_of(extrema: &[Extremum], ramps: &[Ramp], period: f64, tol: &Tolerance) -> f64 {
    let k = extrema.len();
    if k == 0 {
        return period;
    }
    // Values agree to their rounding and to 1e-9 of themselves (a thin part's widths,
    // 1e-9 of its length, are told apart).
    let same = |a: f64, b: f64| (a - b).abs() <= 8.0 * tol.point + VALUE_REL * a.abs().max(b.abs());
    cyclic_symmetry(k, period, |shift, t| {
        (0..k).all(|i| {
            let a = &extrema[i];
            let b = &extrema[(i + shift) % k];
            a.kind == b.kind
                && same(a.value, b.value)
                && angle_close(b.angle, a.angle + t, period, SYMMETRY)
        }) && ramps_repeat(ramps, t, period)
    })
}

fn ramps_repeat(ramps: &[Ramp], t: f64, period: f64) -> bool {
    ramps.iter().all(|r| {
        ramps.iter().any(|s| {
            angle_close(s.from, r.from + t, period, SYMMETRY)
                && angle_close(s.to, r.to + t, period, SYMMETRY)
        })
    })
}
