//! The reported extrema checked against the part itself: between two neighbouring
//! extrema the slope must keep the sign that their kinds say (negative after a maximum,
//! positive after a minimum, zero on a ramp), and it is evaluated, with the support
//! function of [`crate::verify::support`], just beside each extremum on both sides, in
//! the middle of every run and on a grid of the whole period. A certain sign that
//! contradicts the report, or a value that differs from the part's, is a disagreement.

use crate::error::Disagreement;
use crate::extrema::{Extrema, Kind, Which};
use crate::geom::{normal_of_jaw, Point};
use crate::verify::support::Oracle;

/// Grid probes per period, beside those of every run.
pub const GRID: usize = 512;

/// Probes this close to an extremum (or a quarter of the way to the next one, if nearer).
pub const BESIDE: f64 = 1e-7;

/// A run of the slope as the report claims it: `[from, to)` (jaw angles, lifted) and its
/// sign.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClaimedRun {
    /// Start (an extremum).
    pub from: f64,
    /// End (the next extremum).
    pub to: f64,
    /// `−1`, `0` (a ramp) or `+1`.
    pub sign: i8,
}

/// The runs of the slope that the reported extrema and ramps claim, over one period from
/// the first extremum; empty where there is no extremum (a constant function).
pub fn claimed_runs(e: &Extrema) -> Vec<ClaimedRun> {
    let k = e.extrema.len();
    let p = e.period;
    let in_ramp = |x: f64| {
        e.ramps.iter().any(|r| {
            let y = r.from + (x - r.from).rem_euclid(p);
            y > r.from && y < r.to
        })
    };
    (0..k)
        .map(|i| {
            let from = e.extrema[i].angle;
            let to = if i + 1 < k {
                e.extrema[i + 1].angle
            } else {
                e.extrema[0].angle + p
            };
            let sign = if in_ramp(0.5 * (from + to)) {
                0
            } else if e.extrema[i].kind == Kind::Max {
                -1
            } else {
                1
            };
            ClaimedRun { from, to, sign }
        })
        .collect()
}

/// The name of the function, for messages.
fn name(e: &Extrema) -> &'static str {
    match e.which {
        Which::Diameter => "diameter",
        Which::Radius(_) => "radius",
    }
}

/// Checks the reported extrema of `d` or `r` (in the part's own frame: `e`'s center of
/// mass and values mapped into it by the caller) against the part.
pub fn check(oracle: &Oracle, e: &Extrema, center: Option<Point>) -> Result<usize, Disagreement> {
    let p = e.period;
    let runs = claimed_runs(e);
    let sign_at = |theta: f64| oracle.slope_sign(normal_of_jaw(theta), center);
    let mut probes = 0usize;
    if runs.is_empty() {
        // A constant function: every slope within rounding of zero.
        for i in 0..GRID {
            let theta = p * i as f64 / GRID as f64;
            probes += 1;
            if sign_at(theta) != 0 {
                return Err(Disagreement(format!(
                    "the {} function is reported constant, but its slope at θ = {:.6}° is not zero",
                    name(e),
                    theta.to_degrees()
                )));
            }
        }
        return Ok(probes);
    }
    let contradiction = |run: &ClaimedRun, theta: f64, got: i8| {
        let said = match run.sign {
            1 => "rises",
            -1 => "falls",
            _ => "is constant",
        };
        let found = if got > 0 { "rising" } else { "falling" };
        Disagreement(format!(
            "the {} function {said} between its reported extrema at θ = {:.6}° and {:.6}°, \
             but the part itself is {found} at θ = {:.6}°",
            name(e),
            run.from.to_degrees(),
            (run.to % p).to_degrees(),
            (theta % p).to_degrees()
        ))
    };
    let h = p / GRID as f64;
    for run in &runs {
        crate::cancel::checkpoint();
        let w = run.to - run.from;
        let beside = BESIDE.min(0.25 * w);
        let mut points = vec![
            run.from + beside,
            0.5 * (run.from + run.to),
            run.to - beside,
        ];
        let mut x = (run.from / h).ceil() * h;
        while x < run.to {
            if x > run.from + beside && x < run.to - beside {
                points.push(x);
            }
            x += h;
        }
        for theta in points {
            probes += 1;
            let s = sign_at(theta);
            if s != 0 && run.sign != 0 && s != run.sign {
                return Err(contradiction(run, theta, s));
            }
            if s != 0 && run.sign == 0 {
                // A ramp: the slope may be no more than the ramps' own tolerance.
                if oracle.slope(normal_of_jaw(theta), center).abs() > RAMP * oracle.size {
                    return Err(contradiction(run, theta, s));
                }
            }
        }
    }
    // The values.
    for x in &e.extrema {
        let v = oracle.value(normal_of_jaw(x.angle), center);
        if (v - x.value).abs() > VALUE * oracle.size {
            return Err(Disagreement(format!(
                "the {} function's {} at θ = {:.6}° is reported as {}, but the part's is {}",
                name(e),
                x.kind.name(),
                x.angle.to_degrees(),
                x.value,
                v
            )));
        }
    }
    Ok(probes)
}

/// A ramp's slope may be this much of the part's size (ramps are circles recognised to
/// 1e-9 of it).
pub const RAMP: f64 = 1e-8;

/// Reported values agree with the part's to this much of its size.
pub const VALUE: f64 = 1e-9;
