//! Axis-aligned boxes: the enclosures of curves and of their hodographs over parameter
//! intervals, and the interval products of their coordinates, each widened by a bound on
//! its rounding, so that a sign they show is certain.

use crate::geom::Point;

/// An axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Lower corner.
    pub lo: Point,
    /// Upper corner.
    pub hi: Point,
}

impl Rect {
    /// The box of one point.
    pub fn point(p: Point) -> Rect {
        Rect { lo: p, hi: p }
    }

    /// The smallest box holding both.
    pub fn union(self, other: Rect) -> Rect {
        Rect {
            lo: Point::new(self.lo.x.min(other.lo.x), self.lo.y.min(other.lo.y)),
            hi: Point::new(self.hi.x.max(other.hi.x), self.hi.y.max(other.hi.y)),
        }
    }

    /// Grows the box by `e` on every side.
    pub fn inflate(self, e: f64) -> Rect {
        Rect {
            lo: Point::new(self.lo.x - e, self.lo.y - e),
            hi: Point::new(self.hi.x + e, self.hi.y + e),
        }
    }

    /// `{a − b}` for `a ∈ self`, `b ∈ other`, as a box of vectors.
    pub fn minus(self, other: Rect) -> Rect {
        Rect {
            lo: Point::new(self.lo.x - other.hi.x, self.lo.y - other.hi.y),
            hi: Point::new(self.hi.x - other.lo.x, self.hi.y - other.lo.y),
        }
    }

    /// The range of `v·w` for `v ∈ self`, `w ∈ other` (both read as vectors),
    /// widened by a relative rounding allowance.
    pub fn dot(self, other: Rect) -> (f64, f64) {
        let (x0, x1) = mul_range(self.lo.x, self.hi.x, other.lo.x, other.hi.x);
        let (y0, y1) = mul_range(self.lo.y, self.hi.y, other.lo.y, other.hi.y);
        let (lo, hi) = (x0 + y0, x1 + y1);
        let e = 8.0 * f64::EPSILON * (lo.abs().max(hi.abs()));
        (lo - e, hi + e)
    }
}

/// The range of `a·b` over `a ∈ [a0, a1]`, `b ∈ [b0, b1]` (not widened for rounding);
/// the whole line where a product is `0 · ∞`, which bounds nothing.
pub fn mul_range(a0: f64, a1: f64, b0: f64, b1: f64) -> (f64, f64) {
    let p = [a0 * b0, a0 * b1, a1 * b0, a1 * b1];
    if p.iter().any(|x| x.is_nan()) {
        return (f64::NEG_INFINITY, f64::INFINITY);
    }
    (
        p.iter().copied().fold(f64::INFINITY, f64::min),
        p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    )
}

/// The sign that every number of a range `[lo, hi]` has, if they all have one.
pub fn sign_of((lo, hi): (f64, f64)) -> Option<i8> {
    if lo > 0.0 {
        Some(1)
    } else if hi < 0.0 {
        Some(-1)
    } else {
        None
    }
}
