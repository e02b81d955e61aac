//! Double-double arithmetic: a number as the unevaluated sum `hi + lo` of two doubles,
//! about 106 bits of precision, for the few evaluations where double precision cannot
//! decide a sign (the pair function of a circle drawn with 64 cubic Béziers, whose second
//! derivative is `1e-7` of its size, leaves a band of `1e-7` rad undecided in doubles).
//!
//! The error-free transformations are Knuth's `two_sum` and Dekker's `two_prod` (with
//! Veltkamp's split, so that no fused multiply-add is needed); every operation below is
//! accurate to a few units of `2⁻¹⁰⁶` of its operands' size (Hida, Li and Bailey's
//! algorithms). No crate fits: the double-double crates on crates.io either need a
//! nightly compiler or wrap a C library, and what graspfn needs is a dozen lines.

use std::ops::{Add, Mul, Neg, Sub};

/// `hi + lo`, with `|lo| ≤ ulp(hi)/2`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dd {
    /// The leading double.
    pub hi: f64,
    /// The trailing double.
    pub lo: f64,
}

/// The relative precision of double-double arithmetic (a generous `2⁻¹⁰⁴`).
pub const DD_EPSILON: f64 = 4.930380657631324e-32;

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

#[inline]
fn split(a: f64) -> (f64, f64) {
    // Veltkamp: 2²⁷ + 1. Safe for |a| below 2⁹⁹⁶, far beyond any coordinate here.
    let t = 134_217_729.0 * a;
    let hi = t - (t - a);
    (hi, a - hi)
}

#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

impl Dd {
    /// A double, exactly.
    #[inline]
    pub fn from(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// The nearest double.
    #[inline]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// `self · x` for a double `x`.
    #[inline]
    pub fn scale(self, x: f64) -> Dd {
        let (p, e) = two_prod(self.hi, x);
        let (hi, lo) = quick_two_sum(p, e + self.lo * x);
        Dd { hi, lo }
    }

    /// `self / other`.
    pub fn quotient(self, other: Dd) -> Dd {
        let q1 = self.hi / other.hi;
        let r = self - other.scale(q1);
        let q2 = r.hi / other.hi;
        let r = r - other.scale(q2);
        let q3 = r.hi / other.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo } + Dd::from(q3)
    }
}

impl Add for Dd {
    type Output = Dd;
    #[inline]
    fn add(self, b: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Dd { hi, lo }
    }
}

impl Neg for Dd {
    type Output = Dd;
    #[inline]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for Dd {
    type Output = Dd;
    #[inline]
    fn sub(self, b: Dd) -> Dd {
        self + (-b)
    }
}

impl Mul for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, b: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, b.hi);
        let e = e + (self.hi * b.lo + self.lo * b.hi);
        let (hi, lo) = quick_two_sum(p, e);
        Dd { hi, lo }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_and_sums_keep_what_doubles_lose() {
        // (1 + 2⁻³⁰)² − 1 − 2⁻²⁹ = 2⁻⁶⁰, lost entirely in doubles.
        let x = Dd::from(1.0) + Dd::from(2f64.powi(-30));
        let y = x * x - Dd::from(1.0) - Dd::from(2f64.powi(-29));
        assert!((y.to_f64() - 2f64.powi(-60)).abs() < 1e-40, "{y:?}");
        let lost = (1.0 + 2f64.powi(-30)).powi(2) - 1.0 - 2f64.powi(-29);
        assert_eq!(lost, 0.0);
        let third = Dd::from(1.0).quotient(Dd::from(3.0));
        let back = third.scale(3.0) - Dd::from(1.0);
        assert!(back.to_f64().abs() < 1e-31, "{back:?}");
    }
}
