//! The extrema stage: extrema of the diameter and radius functions (paper §3.1 and the
//! appendix), from the contact feature pairs of [`crate::hull::antipodal`].
//!
//! In normal angles the diameter is `d(φ) = h(φ) + h(φ + π)` and the radius
//! `r(φ) = h(φ) − c·u(φ)`, with `h` the hull's support function. Over a piece whose
//! contact features are fixed, with support points `A(φ)` and `B(φ)`,
//!
//! ```text
//! d'(φ) = (A − B) · u'(φ)
//! ```
//!
//! (the support points move along their features' tangents, which are perpendicular to
//! `u`, so they drop out of the derivative). `d' = 0` says that the chord `AB` is
//! perpendicular to the jaws: for two vertices it is the closed-form direction of `A − B`
//! (always a maximum, since `d = |A − B| cos(φ − ψ)` there); for an arc it is the
//! paper's equation (2), and for two arcs its equations (1). Where a straight edge lies
//! flush with a jaw, `d'` jumps upward by the edge's length: a kink, which is a minimum
//! exactly when `d'` changes sign across it, the paper's grasp condition that the
//! perpendicular from the opposite contact lands inside the edge.
//!
//! The function is therefore classified without sampling `d`: each piece yields the sign
//! of `d'` on the sub-intervals between its (certified) roots, signs are taken at points
//! well inside those sub-intervals, and the extrema are exactly the places where the
//! sign changes: `+ → −` a maximum, `− → +` a minimum. A sub-interval where `d' ≡ 0`
//! (sign `0`) is a ramp; its ends are extrema of the kind their outer neighbours make them.
//!
//! Takes the hull (and the center of mass) and gives [`Extrema`]: the maxima, minima and
//! ramps of `d` (period π) or `r` (period 2π), each with its contact, the sign runs of
//! the derivative, and the symmetry period.
//!
//! | module | what |
//! |---|---|
//! | [`extremum`] | the stage's types |
//! | [`sign`] | the sign of the derivative over one antipodal piece |
//! | [`contact`] | the features and points that touch the jaws |
//! | [`symmetry`] | the symmetry period of the extrema |

pub mod contact;
pub mod extremum;
pub mod sign;
pub mod symmetry;

use crate::geom::{dir, jaw_of_normal, normal_of_jaw, wrap, Point, HALF_TURN, TURN};
use crate::hull::antipodal::{central_pieces, for_each_antipodal_piece};
use crate::hull::feature::Hull;
use crate::pair::arc_arc::ANGLE_PRECISION;
pub use crate::pair::run::Run;
use crate::pair::run::{drop_slivers, run_end};
use crate::pair::Unresolved;
use crate::tolerance::Tolerance;
use contact::contact_at;
pub use extremum::{AnalysisError, Contact, ContactKind, Extrema, Extremum, Kind, Ramp, Which};
use sign::piece_runs;
use symmetry::symmetry_of;

/// The extrema of the diameter function of `hull`.
pub fn diameter_extrema(hull: &Hull, tol: &Tolerance) -> Result<Extrema, AnalysisError> {
    let mut runs = Vec::with_capacity(64);
    let mut failed = None;
    for_each_antipodal_piece(hull, tol.angle, |p| {
        if failed.is_none() {
            failed = piece_runs(hull, Which::Diameter, &p, tol, &mut runs).err();
        }
    });
    if let Some(u) = failed {
        return Err(unresolved(Which::Diameter, &u));
    }
    extrema_of(hull, Which::Diameter, runs, tol)
}

/// The extrema of the radius function of `hull` about `center`.
pub fn radius_extrema(
    hull: &Hull,
    center: Point,
    tol: &Tolerance,
) -> Result<Extrema, AnalysisError> {
    let which = Which::Radius(center);
    let mut runs = Vec::with_capacity(64);
    for p in central_pieces(hull, tol.angle) {
        piece_runs(hull, which, &p, tol, &mut runs).map_err(|u| unresolved(which, &u))?;
    }
    extrema_of(hull, which, runs, tol)
}

/// The refusal of a part whose function rounding keeps from being resolved.
fn unresolved(which: Which, u: &Unresolved) -> AnalysisError {
    let name = match which {
        Which::Diameter => "diameter",
        Which::Radius(_) => "radius",
    };
    let period = match which {
        Which::Diameter => HALF_TURN,
        Which::Radius(_) => TURN,
    };
    AnalysisError(format!(
        "the {name} function is flat to rounding near θ = {:.6}°: double precision cannot \
         locate its extremum there to {:.0e}° (the interval it leaves is {:.1e}° wide)",
        wrap(jaw_of_normal(u.at), period).to_degrees(),
        ANGLE_PRECISION.to_degrees(),
        u.width.to_degrees()
    ))
}

/// `d(θ)` by the support function.
pub fn diameter_at(hull: &Hull, theta: f64) -> f64 {
    let phi = normal_of_jaw(theta);
    hull.support_value(phi) + hull.support_value(phi + HALF_TURN)
}

/// `r(θ)` about `center` by the support function.
pub fn radius_at(hull: &Hull, center: Point, theta: f64) -> f64 {
    let phi = normal_of_jaw(theta);
    hull.support_value(phi) - center.to_vec2().dot(dir(phi))
}

fn extrema_of(
    hull: &Hull,
    which: Which,
    runs: Vec<Run>,
    tol: &Tolerance,
) -> Result<Extrema, AnalysisError> {
    let period = match which {
        Which::Diameter => HALF_TURN,
        Which::Radius(_) => TURN,
    };
    // Runs are in normal angles so far; the circle closes on itself. Neighbouring
    // pieces may disagree about a shared root by rounding: slivers go.
    let mut runs = drop_slivers(&runs, period, tol.sliver);
    for r in &mut runs {
        r.start = jaw_of_normal(r.start);
    }
    let k = runs.len();
    let mut extrema = Vec::new();
    let mut ramps = Vec::new();
    if k == 1 {
        if runs[0].sign != 0 {
            return Err(AnalysisError(
                "the derivative never changes sign (numerical breakdown)".into(),
            ));
        }
        let value = value_at(hull, which, runs[0].start + 0.5 * period);
        ramps.push(Ramp {
            from: 0.0,
            to: period,
            value,
        });
    } else {
        for i in 0..k {
            let prev = runs[(i + k - 1) % k].sign;
            let cur = runs[i].sign;
            let kind = match (prev, cur) {
                (1, -1) | (1, 0) | (0, -1) => Kind::Max,
                _ => Kind::Min,
            };
            let angle = wrap(runs[i].start, period);
            extrema.push(Extremum {
                kind,
                angle,
                value: value_at(hull, which, angle),
                contact: contact_at(hull, which, angle, tol),
            });
            if cur == 0 {
                let end = run_end(&runs, i, period);
                let from = wrap(runs[i].start, period);
                let to = from + (end - runs[i].start);
                ramps.push(Ramp {
                    from,
                    to,
                    value: value_at(hull, which, 0.5 * (from + to)),
                });
            }
        }
    }
    extrema.sort_by(|a, b| a.angle.total_cmp(&b.angle));
    ramps.sort_by(|a, b| a.from.total_cmp(&b.from));
    let symmetry = symmetry_of(&extrema, &ramps, period, tol);
    Ok(Extrema {
        which,
        period,
        extrema,
        ramps,
        runs,
        symmetry,
    })
}

fn value_at(hull: &Hull, which: Which, theta: f64) -> f64 {
    match which {
        Which::Diameter => diameter_at(hull, theta),
        Which::Radius(c) => radius_at(hull, c, theta),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::deg;

    fn hull(v: &[(f64, f64)]) -> Hull {
        Hull::of_polygon(&v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>())
    }

    #[test]
    fn rectangle_has_two_minima_flush_and_two_maxima_on_diagonals() {
        let h = hull(&[(0., 0.), (3., 0.), (3., 2.), (0., 2.)]);
        let tol = Tolerance::for_size(13f64.sqrt());
        let e = diameter_extrema(&h, &tol).unwrap();
        let got: Vec<(Kind, f64, f64)> = e
            .extrema
            .iter()
            .map(|x| (x.kind, deg(x.angle), x.value))
            .collect();
        // Jaws along x (θ = 0): d = height 2, flush edges: min. Diagonal chord (3,2)
        // perpendicular to the jaws: θ = atan2(2,3) + 90°.
        assert_eq!(got.len(), 4);
        assert_eq!(got[0].0, Kind::Min);
        assert!(got[0].1.abs() < 1e-9 && (got[0].2 - 2.0).abs() < 1e-12);
        assert_eq!(e.extrema[0].contact.kind, ContactKind::ArcArc);
        assert_eq!(got[2].0, Kind::Min);
        assert!((got[2].1 - 90.0).abs() < 1e-9 && (got[2].2 - 3.0).abs() < 1e-12);
        let diag = deg((2f64).atan2(3.0));
        assert!(got
            .iter()
            .any(|g| g.0 == Kind::Max && (g.1 - (90.0 - diag)).abs() < 1e-9));
        assert!(got
            .iter()
            .any(|g| g.0 == Kind::Max && (g.1 - (90.0 + diag)).abs() < 1e-9));
        assert!((deg(e.symmetry) - 180.0).abs() < 1e-9);
    }

    #[test]
    fn square_has_symmetry_ninety() {
        let h = hull(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
        let e = diameter_extrema(&h, &Tolerance::for_size(2f64.sqrt())).unwrap();
        assert!((deg(e.symmetry) - 90.0).abs() < 1e-9);
        let r = radius_extrema(&h, Point::new(0.5, 0.5), &Tolerance::for_size(1.4)).unwrap();
        assert_eq!(r.extrema.len(), 8);
        assert!((deg(r.symmetry) - 90.0).abs() < 1e-9);
    }
}
