//! Geometry of rational Bézier curves in homogeneous form: points and derivatives,
//! subdivision, the hodograph and curvature polynomials, enclosures, and the inverse
//! of the tangent direction.
//!
//! With `H(t) = (X, Y, W)(t)` the homogeneous curve and `P = (X, Y)/W`:
//!
//! * `P' = N / W²` with the **hodograph numerator** `N = (X'W − XW', Y'W − YW')`, a
//!   polynomial of degree `2n − 1` (in fact `2n − 2`); its direction is the tangent's;
//! * `P' × P'' = det(H, H', H'') / W³`, so the sign of the **curvature polynomial**
//!   `det(H, H', H'')` is the sign of the curvature (positive: the curve turns left);
//! * with positive weights the curve lies in the convex hull of its projected control
//!   points, so their bounding box encloses it, and the same holds on any sub-interval
//!   after de Casteljau subdivision. These boxes are the enclosures of the certified
//!   root isolation.

use crate::curve::arc::RationalBezier;
use crate::curve::bernstein::{de_casteljau_split, Bernstein};
use crate::curve::rect::Rect;
use crate::geom::{Point, Vec2};

/// `s·a + t·b` per homogeneous coordinate.
#[inline]
fn lerp3(a: [f64; 3], b: [f64; 3], s: f64, t: f64) -> [f64; 3] {
    [
        s * a[0] + t * b[0],
        s * a[1] + t * b[1],
        s * a[2] + t * b[2],
    ]
}

/// Runs `f` on a copy of the control points, on the stack (a copy on the heap per
/// evaluation cost a tenth of a 10⁵-arc part's analysis), sized to the degree for the
/// low degrees so that `f`'s loops unroll; a longer curve than any the reader takes
/// falls back to the heap. `f` does the same operations in the same order whatever the
/// copy's storage.
#[inline(always)]
fn with_scratch<R>(ctrl: &[[f64; 3]], f: impl FnOnce(&mut [[f64; 3]]) -> R) -> R {
    macro_rules! fixed {
        ($n:literal) => {{
            let mut b: [[f64; 3]; $n] = ctrl.try_into().expect("control points");
            f(&mut b)
        }};
    }
    match ctrl.len() {
        2 => fixed!(2),
        3 => fixed!(3),
        4 => fixed!(4),
        n if n <= crate::curve::arc::MAX_DEGREE + 1 => {
            let mut stack = [[0.0; 3]; crate::curve::arc::MAX_DEGREE + 1];
            let b = &mut stack[..n];
            b.copy_from_slice(ctrl);
            f(b)
        }
        _ => f(&mut ctrl.to_vec()),
    }
}

/// `H(t)` and `H'(t)` of the control points `b` (overwritten) by de Casteljau's
/// algorithm: `H'(t) = n·(b₁ − b₀)` after `n − 1` levels.
#[inline(always)]
fn eval_deriv_in(b: &mut [[f64; 3]], t: f64) -> ([f64; 3], [f64; 3]) {
    let n = b.len();
    let s = 1.0 - t;
    for r in 1..n - 1 {
        for i in 0..n - r {
            b[i] = lerp3(b[i], b[i + 1], s, t);
        }
    }
    let d = (n - 1) as f64;
    let h1 = [
        d * (b[1][0] - b[0][0]),
        d * (b[1][1] - b[0][1]),
        d * (b[1][2] - b[0][2]),
    ];
    (lerp3(b[0], b[1], s, t), h1)
}

/// The control points of the two halves at `t` of the control points `b` (overwritten).
#[inline(always)]
fn split_in(b: &mut [[f64; 3]], t: f64, left: &mut [[f64; 3]], right: &mut [[f64; 3]]) {
    let s = 1.0 - t;
    de_casteljau_split(b, left, right, |x, y| lerp3(x, y, s, t));
}

/// [`RationalBezier::split`] of the control points `ctrl` into `left` and `right` (each
/// as long as `ctrl`), wherever they are kept.
pub fn split_ctrl(ctrl: &[[f64; 3]], t: f64, left: &mut [[f64; 3]], right: &mut [[f64; 3]]) {
    with_scratch(ctrl, |b| split_in(b, t, left, right));
}

impl RationalBezier {
    /// `H(t)` and `H'(t)` by de Casteljau's algorithm.
    pub fn eval_deriv(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let n = self.ctrl.len();
        if n == 1 {
            return (self.ctrl[0], [0.0; 3]);
        }
        with_scratch(&self.ctrl, |b| eval_deriv_in(b, t))
    }

    /// The point and the (unnormalised) tangent direction `N(t) = P'(t)·W(t)²`.
    pub fn point_tangent(&self, t: f64) -> (Point, Vec2) {
        let (h, d) = self.eval_deriv(t);
        let p = Point::new(h[0] / h[2], h[1] / h[2]);
        let n = Vec2::new(d[0] * h[2] - h[0] * d[2], d[1] * h[2] - h[1] * d[2]);
        (p, n)
    }

    /// The derivative `P'(t)`.
    pub fn deriv(&self, t: f64) -> Vec2 {
        let (h, d) = self.eval_deriv(t);
        let w2 = h[2] * h[2];
        Vec2::new(
            (d[0] * h[2] - h[0] * d[2]) / w2,
            (d[1] * h[2] - h[1] * d[2]) / w2,
        )
    }

    /// The two halves at `t`, each over `[0, 1]`.
    pub fn split(&self, t: f64) -> (RationalBezier, RationalBezier) {
        let n = self.ctrl.len();
        let mut left = vec![[0.0; 3]; n];
        let mut right = vec![[0.0; 3]; n];
        split_ctrl(&self.ctrl, t, &mut left, &mut right);
        (
            RationalBezier { ctrl: left },
            RationalBezier { ctrl: right },
        )
    }

    /// The curve over `[a, b] ⊂ [0, 1]`, reparametrised to `[0, 1]`.
    pub fn sub(&self, a: f64, b: f64) -> RationalBezier {
        if a <= 0.0 && b >= 1.0 {
            return self.clone();
        }
        let left = if b < 1.0 {
            self.split(b).0
        } else {
            self.clone()
        };
        if a <= 0.0 {
            return left;
        }
        left.split(if b > 0.0 { a / b } else { 0.0 }).1
    }

    /// The bounding box of the projected control points: it holds the curve when all
    /// weights are positive.
    pub fn control_box(&self) -> Rect {
        let (lo, hi) = crate::geom::bounding_box(
            self.ctrl
                .iter()
                .map(|c| Point::new(c[0] / c[2], c[1] / c[2])),
        );
        let e = 4.0 * f64::EPSILON * lo.x.abs().max(lo.y.abs()).max(hi.x.abs()).max(hi.y.abs());
        Rect { lo, hi }.inflate(e)
    }

    /// `X`, `Y`, `W` as Bernstein polynomials.
    pub fn coordinates(&self) -> [Bernstein; 3] {
        [0, 1, 2].map(|k| self.coordinate(k))
    }

    /// One of [`Self::coordinates`]: `X`, `Y` or `W` for `k` = 0, 1, 2.
    pub fn coordinate(&self, k: usize) -> Bernstein {
        Bernstein::new(self.ctrl.iter().map(|c| c[k]).collect())
    }

    /// Whether all weights are equal: a polynomial curve, for which the hodograph is the
    /// plain derivative and the curvature polynomial `X'Y'' − Y'X''`, of lower degree.
    pub fn is_polynomial(&self) -> bool {
        let w0 = self.ctrl[0][2];
        self.ctrl.iter().all(|c| c[2] == w0)
    }

    /// The hodograph numerator `N = (X'W − XW', Y'W − YW')` (for a polynomial curve with
    /// weights `w`, `w²·P'`).
    pub fn hodograph(&self) -> [Bernstein; 2] {
        if self.is_polynomial() {
            // `x.derivative().scale(w)` of the coordinates, in one pass per coordinate.
            let w = self.ctrl[0][2];
            let n = self.degree();
            if n == 0 {
                return [Bernstein::constant(0.0 * w), Bernstein::constant(0.0 * w)];
            }
            let d = |k: usize| {
                let c = &self.ctrl;
                Bernstein::new(
                    (0..n)
                        .map(|i| n as f64 * (c[i + 1][k] - c[i][k]) * w)
                        .collect(),
                )
            };
            return [d(0), d(1)];
        }
        let [x, y, w] = self.coordinates();
        let (dx, dy, dw) = (x.derivative(), y.derivative(), w.derivative());
        [dx.mul(&w).sub(&x.mul(&dw)), dy.mul(&w).sub(&y.mul(&dw))]
    }

    /// The curvature polynomial `det(H, H', H'')`, whose sign is the curvature's (for a
    /// polynomial curve with weights `w`, `sign(w)·(X'Y'' − Y'X'')`, which has that sign).
    pub fn curvature_polynomial(&self) -> Bernstein {
        if self.is_polynomial() {
            let w = self.ctrl[0][2];
            let (x, y) = (self.coordinate(0), self.coordinate(1));
            let (x1, y1) = (x.derivative(), y.derivative());
            let (x2, y2) = (x1.derivative(), y1.derivative());
            return x1.mul(&y2).sub(&y1.mul(&x2)).scaled(w.signum());
        }
        self.rational_curvature_polynomial()
    }

    /// `det(H, H', H'') = W³ (P' × P'')` for every curve, polynomial or not: the
    /// curvature polynomial with its magnitude (which [`Self::curvature_polynomial`]
    /// gives up for polynomial curves, for a lower degree).
    pub fn rational_curvature_polynomial(&self) -> Bernstein {
        let [x, y, w] = self.coordinates();
        let (x1, y1, w1) = (x.derivative(), y.derivative(), w.derivative());
        let (x2, y2, w2) = (x1.derivative(), y1.derivative(), w1.derivative());
        let a = x.mul(&y1.mul(&w2).sub(&w1.mul(&y2)));
        let b = y.mul(&x1.mul(&w2).sub(&w1.mul(&x2)));
        let c = w.mul(&x1.mul(&y2).sub(&y1.mul(&x2)));
        a.sub(&b).add(&c)
    }

    /// The same curve moved by `v` (exact in exact arithmetic: `(X + vₓW, Y + v_yW, W)`).
    pub fn translated(&self, v: Vec2) -> RationalBezier {
        RationalBezier {
            ctrl: self
                .ctrl
                .iter()
                .map(|c| [c[0] + v.x * c[2], c[1] + v.y * c[2], c[2]])
                .collect(),
        }
    }

    /// The same curve with its homogeneous control points divided by the power of two
    /// nearest its largest weight: exact, and the curve, its tangents' directions and the
    /// roots of its hodograph and curvature polynomials are unchanged. Weights given
    /// unnormalised (all 10⁴, say) would otherwise scale every error bound derived from
    /// the control points away from the size of what it bounds.
    pub fn normalized(&self) -> RationalBezier {
        let Some((h1, h2)) = self.normalization() else {
            return self.clone();
        };
        RationalBezier {
            ctrl: self
                .ctrl
                .iter()
                .map(|c| [c[0] * h1 * h2, c[1] * h1 * h2, c[2] * h1 * h2])
                .collect(),
        }
    }

    /// The factors `(h₁, h₂)` by which [`Self::normalized`] multiplies every homogeneous
    /// coordinate (`c·h₁·h₂`), or `None` where it leaves the curve as it is.
    pub fn normalization(&self) -> Option<(f64, f64)> {
        let wmax = self.ctrl.iter().map(|h| h[2].abs()).fold(0.0, f64::max);
        if !(wmax > 0.0 && wmax.is_finite()) {
            return None;
        }
        let k = wmax.log2().round().clamp(-1000.0, 1000.0) as i32;
        if k == 0 {
            return None;
        }
        // 2^-k in two exact halves, so that neither overflows nor goes subnormal.
        Some((2f64.powi(-(k / 2)), 2f64.powi(-(k - k / 2))))
    }

    /// The same curve reparametrised (`t ↦ λt / (1 − t + λt)`) so that its end weights
    /// are equal, and scaled so that they are 1: every homogeneous control point `i` is
    /// multiplied by `λⁱ / w₀` with `λ = (w₀ / wₙ)^(1/n)`. The curve and its line
    /// integrals are unchanged; only the speed along it is.
    pub fn with_unit_end_weights(&self) -> RationalBezier {
        let n = self.degree();
        let (w0, wn) = (self.ctrl[0][2], self.ctrl[n][2]);
        if n == 0 || !(w0 > 0.0 && wn > 0.0) {
            return self.clone();
        }
        let lambda = (w0 / wn).powf(1.0 / n as f64);
        let mut f = 1.0 / w0;
        let mut ctrl = Vec::with_capacity(n + 1);
        for c in &self.ctrl {
            ctrl.push([c[0] * f, c[1] * f, c[2] * f]);
            f *= lambda;
        }
        RationalBezier { ctrl }
    }

    /// The curve cut into pieces whose weights, after [`Self::with_unit_end_weights`],
    /// differ by at most the factor `ratio`: on each, the rational integrands of the
    /// moments are nearly polynomials, which Gauss–Legendre integrates as its error
    /// estimate expects (weights 1, 9000, 1 make a peak that both levels of the estimate
    /// miss). Positive weights are assumed; at most `2^depth` pieces.
    pub fn balanced_pieces(&self, ratio: f64, depth: u32) -> Vec<RationalBezier> {
        let mut out = Vec::new();
        let mut stack = vec![(self.with_unit_end_weights(), 0u32)];
        while let Some((c, d)) = stack.pop() {
            let (lo, hi) = c
                .weights()
                .fold((f64::INFINITY, 0.0f64), |(a, b), w| (a.min(w), b.max(w)));
            if hi <= ratio * lo || d >= depth || lo.is_nan() || lo <= 0.0 {
                out.push(c);
            } else {
                let (l, r) = c.split(0.5);
                stack.push((r.with_unit_end_weights(), d + 1));
                stack.push((l.with_unit_end_weights(), d + 1));
            }
        }
        out
    }

    /// The size of the control points, for error bounds.
    pub fn scale(&self) -> f64 {
        self.ctrl
            .iter()
            .map(|c| c[0].abs().max(c[1].abs()).max(c[2].abs()))
            .fold(0.0, f64::max)
    }

    /// The tangent direction at an end (`t = 0` or `1`), robust where the derivative
    /// vanishes: the first control point distinct from the end point. Distinct beyond
    /// rounding: a piece cut by de Casteljau from a curve whose control point coincides
    /// with its end (a kink drawn with a doubled control point) has that point a few ulps
    /// away, in a direction that is only the rounding's.
    pub fn end_tangent(&self, at_end: bool) -> Vec2 {
        let n = self.ctrl.len();
        let proj = |c: &[f64; 3]| Point::new(c[0] / c[2], c[1] / c[2]);
        // The control points' indices from the end in question.
        let idx = |k: usize| if at_end { n - 1 - k } else { k };
        let p0 = proj(&self.ctrl[idx(0)]);
        let mut fallback = None;
        for i in (1..n).map(idx) {
            let q = proj(&self.ctrl[i]);
            let v = q - p0;
            // Rounding of de Casteljau's splits: a few ulps per level of the coordinates.
            let noise = 16.0
                * n as f64
                * f64::EPSILON
                * p0.x.abs().max(p0.y.abs()).max(q.x.abs()).max(q.y.abs());
            if v.x.abs().max(v.y.abs()) > noise {
                return if at_end { -v } else { v };
            }
            if fallback.is_none() && v.hypot2() > 0.0 {
                fallback = Some(if at_end { -v } else { v });
            }
        }
        fallback.unwrap_or(Vec2::new(1.0, 0.0))
    }

    /// The parameter in `[0, 1]` where the tangent points along `dir`, for a curve whose
    /// tangent turns monotonically counterclockwise by less than half a turn; clamped to
    /// an end where `dir` is outside the curve's range. Safeguarded secant on
    /// `N(t) × dir`... with the sign convention that the cross product rises through 0.
    pub fn t_at_tangent(&self, dir: Vec2) -> f64 {
        let f = |t: f64| -> f64 {
            let (_, n) = self.point_tangent(t);
            dir.cross(n)
        };
        let (mut a, mut b) = (0.0f64, 1.0f64);
        // At the ends, the tangent's direction from the control points: where a control
        // point doubles the end point, N vanishes there and its rounding points anywhere.
        let (mut fa, mut fb) = (
            dir.cross(self.end_tangent(false)),
            dir.cross(self.end_tangent(true)),
        );
        if fa >= 0.0 {
            return 0.0;
        }
        if fb <= 0.0 {
            return 1.0;
        }
        // Illinois false position, falling back to bisection.
        let mut side = 0i8;
        for _ in 0..100 {
            let mut t = (a * fb - b * fa) / (fb - fa);
            if !(t > a && t < b) {
                t = 0.5 * (a + b);
            }
            let ft = f(t);
            if ft == 0.0 {
                return t;
            }
            if ft < 0.0 {
                a = t;
                fa = ft;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            } else {
                b = t;
                fb = ft;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            }
            if b - a <= 4.0 * f64::EPSILON * b.max(1e-300) || b - a < 1e-17 {
                break;
            }
        }
        0.5 * (a + b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quarter_circle() -> RationalBezier {
        let w = std::f64::consts::FRAC_1_SQRT_2;
        RationalBezier::from_weighted(
            &[
                Point::new(1.0, 0.0),
                Point::new(1.0, 1.0),
                Point::new(0.0, 1.0),
            ],
            &[1.0, w, 1.0],
        )
    }

    #[test]
    fn derivative_matches_finite_differences() {
        let c = quarter_circle();
        for i in 1..10 {
            let t = i as f64 / 10.0;
            let h = 1e-6;
            let fd = (c.point(t + h) - c.point(t - h)) / (2.0 * h);
            assert!((c.deriv(t) - fd).hypot() < 1e-8);
            let (_, n) = c.point_tangent(t);
            assert!(n.cross(c.deriv(t)).abs() < 1e-12);
        }
    }

    #[test]
    fn circle_has_constant_positive_curvature_sign() {
        let k = quarter_circle().curvature_polynomial();
        for i in 0..=10 {
            assert!(k.eval(i as f64 / 10.0) > 0.0);
        }
    }

    #[test]
    fn split_and_sub_reproduce_the_curve() {
        let c = quarter_circle();
        let s = c.sub(0.2, 0.7);
        for i in 0..=5 {
            let u = i as f64 / 5.0;
            assert!((s.point(u) - c.point(0.2 + 0.5 * u)).hypot() < 1e-14);
        }
        let b = s.control_box();
        for i in 0..=20 {
            let p = s.point(i as f64 / 20.0);
            assert!(p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y);
        }
    }

    #[test]
    fn tangent_inversion() {
        let c = quarter_circle();
        for i in 0..=8 {
            let t = i as f64 / 8.0;
            let (_, n) = c.point_tangent(t);
            let back = c.t_at_tangent(n);
            assert!((back - t).abs() < 1e-12, "{t} → {back}");
        }
    }
}
