//! The symmetry a plan claims, checked on the rest maps of the extrema that
//! [`crate::verify::extrema`] has checked against the part. A plan orients the part only
//! up to the symmetry period `T` of its action, the smallest `T` with
//! `F(θ + T) = F(θ) + T` (conventions, *Symmetry period*); a `T` that `F` does not have
//! would let a plan that leaves the part in orientations `T` cannot tell apart pass the
//! simulation, which reads final orientations modulo `T`. Nothing here comes from the
//! transfer functions' own judgement of their symmetry (`Transfer::symmetry`,
//! `Transfer::symmetry_error`).
//!
//! `F` is a step function with ramps, and its steps fall where the first function
//! descended (`d` for a squeeze, `r` for a push-grasp) has its maxima. So `F` is compared
//! with itself turned by `T` at points of every run of that function (a quarter, a half
//! and three quarters of the way, and just inside both ends), which covers every step
//! and every ramp; turned by `T` the points land inside the turned runs, where `F` is one
//! value or the identity. A larger `T` than `F` has needs no test here: the simulation
//! then finds two final orientations a smaller turn apart.

use crate::extrema::Extrema;
use crate::geom::wrap;
use crate::tolerance::SYMMETRY;
use crate::verify::extrema::claimed_runs;

/// Points this close to the ends of a run (radians), or a hundredth of the run if less,
/// stay clear of a step turned by a symmetry that holds to [`SYMMETRY`].
pub const INSIDE: f64 = 1e-6;

/// How far the action `f` (lifted, of a whole `turn`: 180° for a squeeze, 360° for a
/// push-grasp) misses `f(θ + t) = f(θ) + t` over the runs of `first` (whose period is `turn`): `Ok` with the
/// largest miss, at most `2·SYMMETRY`, or where it fails.
pub fn equivariance_error(
    f: impl Fn(f64) -> f64,
    first: &Extrema,
    t: f64,
    turn: f64,
) -> Result<f64, String> {
    // A whole turn is every lifted rest map's own period: nothing to measure (the probes
    // would only see the rounding of the lift, at the cost of five rests per run).
    if t == turn {
        return Ok(0.0);
    }
    let runs = claimed_runs(first);
    let miss = |theta: f64| {
        let d = wrap(f(theta + t) - f(theta) - t, turn);
        d.min(turn - d)
    };
    let mut worst = 0.0f64;
    let mut probe = |theta: f64| {
        let m = miss(theta);
        worst = worst.max(m);
        if m > 2.0 * SYMMETRY {
            Err(format!(
                "from jaw direction θ = {:.6}° the part comes to rest at {:.6}°, and from \
                 {:.6}° at {:.6}°: not the same orientation turned by {:.6}°",
                theta.to_degrees(),
                f(theta).to_degrees(),
                (theta + t).to_degrees(),
                f(theta + t).to_degrees(),
                t.to_degrees()
            ))
        } else {
            Ok(())
        }
    };
    if runs.is_empty() {
        for i in 0..8 {
            probe(turn * i as f64 / 8.0)?;
        }
    }
    for r in &runs {
        let w = r.to - r.from;
        let e = INSIDE.min(0.01 * w);
        for theta in [
            r.from + e,
            r.from + 0.25 * w,
            r.from + 0.5 * w,
            r.from + 0.75 * w,
            r.to - e,
        ] {
            probe(theta)?;
        }
    }
    Ok(worst)
}
