//! Axis-aligned boxes: the enclosures of curves and of their hodographs over parameter
//! intervals, and the interval products of their coordinates, each widened by a bound on
//! its rounding, so that a sign they show is certain.

use crate::curve::bernstein::Bernstein;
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

    /// The range of `v × w` (`v.x w.y − v.y w.x`).
    pub fn cross(self, other: Rect) -> (f64, f64) {
        let (a0, a1) = mul_range(self.lo.x, self.hi.x, other.lo.y, other.hi.y);
        let (b0, b1) = mul_range(self.lo.y, self.hi.y, other.lo.x, other.hi.x);
        let (lo, hi) = (a0 - b1, a1 - b0);
        let e = 8.0 * f64::EPSILON * (lo.abs().max(hi.abs()));
        (lo - e, hi + e)
    }
}

fn mul_range(a0: f64, a1: f64, b0: f64, b1: f64) -> (f64, f64) {
    let p = [a0 * b0, a0 * b1, a1 * b0, a1 * b1];
    (
        p.iter().copied().fold(f64::INFINITY, f64::min),
        p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    )
}

/// The range of a pair of Bernstein polynomials on `[0, 1]`, as a box.
pub fn bernstein_box(x: &Bernstein, y: &Bernstein) -> Rect {
    let (x0, x1) = x.range();
    let (y0, y1) = y.range();
    Rect {
        lo: Point::new(x0, y0),
        hi: Point::new(x1, y1),
    }
}
