//! Plane geometry shared by every stage: points, directions, angles and the exact
//! orientation predicate.
//!
//! Angles inside the library are radians. Two angles matter (see the conventions):
//!
//! * the **jaw direction** `θ`, the direction of the jaw lines in the part's frame;
//! * the **normal angle** `φ = θ + π/2`, the direction `u(φ) = (cos φ, sin φ)` of the
//!   jaw normal `n(θ) = (−sin θ, cos θ)`.
//!
//! The support function `h(φ) = max_P P·u(φ)` is the natural language of the
//! diameter and radius functions, so the geometry is computed in normal angles and
//! turned into jaw directions only at the output.

pub use kurbo::{Point, Vec2};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Unit vector `u(φ) = (cos φ, sin φ)`.
#[inline]
pub fn dir(phi: f64) -> Vec2 {
    let (s, c) = phi.sin_cos();
    Vec2::new(c, s)
}

/// `u'(φ) = (−sin φ, cos φ)`: the counterclockwise tangent of the unit circle at `φ`.
#[inline]
pub fn dir_deriv(phi: f64) -> Vec2 {
    let (s, c) = phi.sin_cos();
    Vec2::new(-s, c)
}

/// The angle of a vector, in `(−π, π]`.
#[inline]
pub fn angle_of(v: Vec2) -> f64 {
    v.y.atan2(v.x)
}

/// `x` reduced into `[0, period)`.
#[inline]
pub fn wrap(x: f64, period: f64) -> f64 {
    let r = x.rem_euclid(period);
    // rem_euclid may round up to `period` itself for tiny negative x; `+ 0.0` turns −0
    // into +0.
    if r >= period {
        0.0
    } else {
        r + 0.0
    }
}

/// `x` reduced into `[0, period)`, a value less than `eps` below the period taken as 0:
/// a lifted angle that rounding left just under a whole period (a step target, an
/// action) is printed as 0°, never as 180.00° or 360.00°, so that a part and its scaled
/// copy print the same.
#[inline]
pub fn wrap_snap(x: f64, period: f64, eps: f64) -> f64 {
    let r = wrap(x, period);
    if period - r < eps {
        0.0
    } else {
        r
    }
}

/// Whether angles `a` and `b` are within `tol` of each other modulo `period`.
#[inline]
pub fn angle_close(a: f64, b: f64, period: f64, tol: f64) -> bool {
    let d = wrap(a - b, period);
    d.min(period - d) <= tol
}

/// The smallest symmetry `T = period / m` of a cyclic list of `k` features over one
/// `period`: the largest `m` dividing `k` for which `repeats(k / m, T)` says that
/// shifting the list by `k / m` places maps it onto itself turned by `T`; the period
/// when none does.
pub fn cyclic_symmetry(k: usize, period: f64, repeats: impl Fn(usize, f64) -> bool) -> f64 {
    (2..=k)
        .rev()
        .filter(|m| k % m == 0)
        .map(|m| (k / m, period / m as f64))
        .find(|&(shift, t)| repeats(shift, t))
        .map_or(period, |(_, t)| t)
}

/// `x` lifted by whole periods into `[lo, lo + period)`.
#[inline]
pub fn lift_into(x: f64, lo: f64, period: f64) -> f64 {
    lo + wrap(x - lo, period)
}

/// Jaw direction `θ` of the normal angle `φ`.
#[inline]
pub fn jaw_of_normal(phi: f64) -> f64 {
    phi - FRAC_PI_2
}

/// Normal angle `φ` of the jaw direction `θ`.
#[inline]
pub fn normal_of_jaw(theta: f64) -> f64 {
    theta + FRAC_PI_2
}

/// Radians to degrees.
#[inline]
pub fn deg(x: f64) -> f64 {
    x.to_degrees()
}

/// The sign of the exact orientation determinant of `a, b, c`: positive when they turn
/// counterclockwise, zero exactly when they are collinear (Shewchuk's adaptive predicate
/// from the `robust` crate; floating point alone can flip this sign).
///
/// Points of a tiny part (`10⁻³⁰⁰`) are first scaled by an exact power of two: the
/// predicate's products would underflow and call them collinear.
#[inline]
pub fn orient(a: Point, b: Point, c: Point) -> f64 {
    let m =
        a.x.abs()
            .max(a.y.abs())
            .max(b.x.abs())
            .max(b.y.abs())
            .max(c.x.abs())
            .max(c.y.abs());
    if m < TINY && m > 0.0 {
        let s = 2f64.powi(-m.log2().floor() as i32);
        let f = |p: Point| robust::Coord {
            x: p.x * s,
            y: p.y * s,
        };
        return robust::orient2d(f(a), f(b), f(c));
    }
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// Coordinates below this are scaled before the exact predicate (`2⁻⁴⁸⁰`: its products
/// stay far from underflow).
const TINY: f64 = 3.2e-145;

/// Half a turn, re-exported for readability at call sites.
pub const HALF_TURN: f64 = PI;
/// A whole turn.
pub const TURN: f64 = TAU;

/// The signed area of a closed polygon (positive when counterclockwise), computed about
/// its first vertex to limit cancellation.
pub fn polygon_area(pts: &[Point]) -> f64 {
    if pts.len() < 3 {
        return 0.0;
    }
    let o = pts[0];
    let mut s = 0.0;
    for w in pts.windows(2) {
        s += (w[0] - o).cross(w[1] - o);
    }
    0.5 * s
}

/// The smallest axis-aligned box holding the points: `(min, max)`.
pub fn bounding_box(pts: impl IntoIterator<Item = Point>) -> (Point, Point) {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in pts {
        lo.x = lo.x.min(p.x);
        lo.y = lo.y.min(p.y);
        hi.x = hi.x.max(p.x);
        hi.y = hi.y.max(p.y);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_stays_in_range() {
        assert_eq!(wrap(-1e-300, 1.0), 0.0);
        assert!((wrap(-0.25, 1.0) - 0.75).abs() < 1e-15);
        assert_eq!(wrap(3.0, 1.5), 0.0);
    }

    #[test]
    fn orient_is_exact_on_nearly_collinear_points() {
        // Floating point evaluation of this determinant gives the wrong sign.
        let a = Point::new(0.5, 0.5);
        let b = Point::new(12.0, 12.0);
        let c = Point::new(24.0, 24.0 + 2f64.powi(-48));
        assert!(orient(a, b, c) > 0.0);
        assert_eq!(orient(a, b, Point::new(24.0, 24.0)), 0.0);
        // A triangle of 10⁻³⁰⁰: its products underflow unless scaled.
        let t = 1e-300;
        assert!(
            orient(
                Point::ZERO,
                Point::new(3.0 * t, 0.0),
                Point::new(t, 2.0 * t)
            ) > 0.0
        );
    }
}
