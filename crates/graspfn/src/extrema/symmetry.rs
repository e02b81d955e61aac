//! The symmetry period of a diameter or radius function, judged from its extrema and
//! ramps.

use crate::extrema::extremum::{Extremum, Ramp};
use crate::geom::{angle_close, cyclic_symmetry};
use crate::tolerance::Tolerance;

/// Angles closer than this are the same when symmetry is judged (radians).
pub const SYMMETRY_ANGLE: f64 = 1e-9;

/// The smallest `T = period/m` under which the extrema and ramps repeat.
pub fn symmetry_of(extrema: &[Extremum], ramps: &[Ramp], period: f64, tol: &Tolerance) -> f64 {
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
