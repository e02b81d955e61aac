//! Quadrature over an arc's parameter: 16-point Gauss–Legendre, exact for polynomials of
//! degree up to 31, and an adaptive form that halves until two levels agree (to
//! [`REL_ACCURACY`] of the integral, or to the rounding noise of the integrand, [`NOISE`]),
//! for the moments of rational and circular arcs and for arc length.

use crate::curve::arc::{RationalBezier, MAX_DEGREE};

/// The length of a Bézier arc, `∫|P'(t)| dt`, adaptively (see the module notes).
///
/// A polynomial arc (all weights `w` equal) integrates the speed from its hodograph
/// `P'(t) = Σ Bᵢⁿ⁻¹(t) Dᵢ`, `Dᵢ = n (Pᵢ₊₁ − Pᵢ)`, formed once ([`Hodograph`]) rather
/// than from the rational derivative at every node: the same integrand to rounding,
/// integrated to the same accuracy; its rounding noise is [`NOISE`] times the size of
/// its coordinates (the homogeneous size of [`RationalBezier::scale`] would count a
/// weight of 1 as the size of a part of 10⁻³⁰⁰, and stop refining at once).
pub fn arc_length(b: &RationalBezier) -> f64 {
    if let Some(h) = Hodograph::of(b) {
        let g = |t: f64| [h.speed(t)];
        return adaptive(&g, NOISE * h.reach * h.up)[0] / h.up;
    }
    rational_arc_length(b)
}

/// [`arc_length`] from the rational derivative `P' = (H'W − HW')/W²` at every node, for
/// every arc (the only way for rational ones).
pub fn rational_arc_length(b: &RationalBezier) -> f64 {
    let g = |t: f64| [b.deriv(t).hypot()];
    adaptive(&g, NOISE * b.scale())[0]
}

/// The hodograph of a polynomial arc of degree `n ≥ 1`, its control points `Dᵢ`
/// multiplied by the power of two `up` that brings the largest to about 1 (exact), so
/// that the speed `|P'|/up`, taken as `√(x² + y²)`, neither overflows nor underflows.
pub struct Hodograph {
    /// `up · Dᵢ`, `i < n`.
    d: [[f64; 2]; MAX_DEGREE],
    /// `n`.
    n: usize,
    /// The scale factor, a power of two.
    pub up: f64,
    /// The size of the control points' coordinates, `max |Pᵢ|∞`.
    pub reach: f64,
}

impl Hodograph {
    /// The scaled hodograph of a polynomial arc; `None` for a rational one (weights not
    /// all equal), a point, or a degree above [`MAX_DEGREE`].
    pub fn of(b: &RationalBezier) -> Option<Hodograph> {
        let n = b.degree();
        let w = b.ctrl[0][2];
        if n == 0 || n > MAX_DEGREE || !b.is_polynomial() || !(w != 0.0 && w.is_finite()) {
            return None;
        }
        let mut d = [[0.0; 2]; MAX_DEGREE];
        let mut big: f64 = 0.0;
        let reach = b
            .ctrl
            .iter()
            .map(|c| (c[0] / w).abs().max((c[1] / w).abs()))
            .fold(0.0, f64::max);
        for (i, di) in d.iter_mut().enumerate().take(n) {
            let (p, q) = (b.ctrl[i], b.ctrl[i + 1]);
            *di = [
                n as f64 * (q[0] / w - p[0] / w),
                n as f64 * (q[1] / w - p[1] / w),
            ];
            big = big.max(di[0].abs()).max(di[1].abs());
        }
        if !(big > 0.0 && big.is_finite()) {
            return None;
        }
        let k = big.log2().round().clamp(-1000.0, 1000.0) as i32;
        // 2^-k in two exact halves, so that neither overflows nor goes subnormal.
        let (h1, h2) = (2f64.powi(-(k / 2)), 2f64.powi(-(k - k / 2)));
        for di in d.iter_mut().take(n) {
            *di = [di[0] * h1 * h2, di[1] * h1 * h2];
        }
        let up = h1 * h2;
        if !(up > 0.0 && up.is_finite()) {
            return None;
        }
        Some(Hodograph { d, n, up, reach })
    }

    /// `up · |P'(t)|`, by de Casteljau's algorithm on the hodograph.
    pub fn speed(&self, t: f64) -> f64 {
        #[inline(always)]
        fn casteljau(b: &mut [[f64; 2]], t: f64) -> f64 {
            let n = b.len();
            let s = 1.0 - t;
            for r in 1..n {
                for i in 0..n - r {
                    b[i] = [s * b[i][0] + t * b[i + 1][0], s * b[i][1] + t * b[i + 1][1]];
                }
            }
            (b[0][0] * b[0][0] + b[0][1] * b[0][1]).sqrt()
        }
        let d = &self.d;
        match self.n {
            1 => casteljau(&mut [d[0]], t),
            2 => casteljau(&mut [d[0], d[1]], t),
            3 => casteljau(&mut [d[0], d[1], d[2]], t),
            n => {
                let mut b = *d;
                casteljau(&mut b[..n], t)
            }
        }
    }
}

/// The rounding noise of an integrand computed from coordinates of size 1: its
/// derivatives are differences of such coordinates, so an arc much smaller than its
/// distance from the origin cannot be integrated to better than this times that
/// distance (to the integrand's power). Refining below it is futile.
pub const NOISE: f64 = 64.0 * f64::EPSILON;

/// Nodes and weights of `n`-point Gauss–Legendre on `[0, 1]`, by Newton's method on the
/// Legendre polynomial.
fn gl_nodes(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-17 {
                    break;
                }
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            (0.5 * (1.0 - x), 0.5 * w)
        })
        .collect()
}

/// The tables of 1- to 16-point Gauss–Legendre.
fn gl(n: usize) -> &'static [(f64, f64)] {
    static TABLES: std::sync::OnceLock<Vec<Vec<(f64, f64)>>> = std::sync::OnceLock::new();
    &TABLES.get_or_init(|| (0..=16).map(gl_nodes).collect())[n.clamp(1, 16)]
}

/// `k`-point Gauss–Legendre of `f` over `[a, b]` (`k ≤ 16`), exact for polynomials of
/// degree up to `2k − 1`: a polynomial integrand needs no more points than that.
pub fn gauss_legendre_k<const K: usize, F: Fn(f64) -> [f64; K] + ?Sized>(
    f: &F,
    a: f64,
    b: f64,
    k: usize,
) -> [f64; K] {
    let mut s = [0.0; K];
    let h = b - a;
    for &(x, w) in gl(k) {
        let v = f(a + h * x);
        for j in 0..K {
            s[j] += w * h * v[j];
        }
    }
    s
}

/// 16-point Gauss–Legendre of `f` over `[a, b]`, exact for polynomials of degree up to 31.
pub fn gauss_legendre<const K: usize, F: Fn(f64) -> [f64; K] + ?Sized>(
    f: &F,
    a: f64,
    b: f64,
) -> [f64; K] {
    gauss_legendre_k(f, a, b, 16)
}

/// Adaptive Gauss–Legendre over `[0, 1]`: halves until two levels agree to
/// [`REL_ACCURACY`] of the integral's size (or to `abs`), at most [`MAX_DEPTH`] times.
pub fn adaptive<const K: usize, F: Fn(f64) -> [f64; K] + ?Sized>(f: &F, abs: f64) -> [f64; K] {
    let whole = gauss_legendre(f, 0.0, 1.0);
    adaptive_from(f, 0.0, 1.0, whole, abs, 0)
}

/// The most halvings of one integral (so at most `2^MAX_DEPTH` panels).
pub const MAX_DEPTH: u32 = 12;

/// Relative accuracy of the adaptive integrals.
pub const REL_ACCURACY: f64 = 1e-13;

fn adaptive_from<const K: usize, F: Fn(f64) -> [f64; K] + ?Sized>(
    f: &F,
    a: f64,
    b: f64,
    whole: [f64; K],
    abs: f64,
    depth: u32,
) -> [f64; K] {
    let m = 0.5 * (a + b);
    let l = gauss_legendre(f, a, m);
    let r = gauss_legendre(f, m, b);
    let mut halves = [0.0; K];
    let mut err: f64 = 0.0;
    let mut size: f64 = 0.0;
    for k in 0..K {
        halves[k] = l[k] + r[k];
        err = err.max((halves[k] - whole[k]).abs());
        size = size.max(l[k].abs() + r[k].abs());
    }
    if err <= abs.max(REL_ACCURACY * size) || depth >= MAX_DEPTH {
        return halves;
    }
    let l = adaptive_from(f, a, m, l, 0.5 * abs, depth + 1);
    let r = adaptive_from(f, m, b, r, 0.5 * abs, depth + 1);
    let mut out = [0.0; K];
    for k in 0..K {
        out[k] = l[k] + r[k];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;

    /// The polynomial fast path agrees with the rational derivative's, from tiny to
    /// huge coordinates (scaled from its length at scale 1) and from straight to looping
    /// cubics, and for weights not 1.
    #[test]
    fn polynomial_arc_length_agrees_with_the_rational_path() {
        let shapes: [[(f64, f64); 4]; 4] = [
            [(0.0, 0.0), (1.0, 2.0), (3.0, -1.0), (4.0, 1.0)],
            [(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (3.0, 3.0)],
            [(0.0, 0.0), (5.0, 4.0), (-1.0, 4.0), (4.0, 0.0)],
            [
                (1050.0, 0.0),
                (1050.0, 0.022),
                (1049.999999, 0.044),
                (1049.999997, 0.066),
            ],
        ];
        for pts in shapes {
            for scale in [1e-300, 1e-9, 1.0, 1e6, 1e15] {
                for w in [1.0, 3.0, 1e-3] {
                    let p: Vec<Point> = pts
                        .iter()
                        .map(|&(x, y)| Point::new(x * scale, y * scale))
                        .collect();
                    let b = RationalBezier::from_weighted(&p, &[w; 4]);
                    let fast = arc_length(&b);
                    // The rational path at scale 1 (below, its absolute noise bound, from
                    // the weights' size, stops it early; at 1e-300 |P'|² underflows).
                    let unit: Vec<Point> = pts.iter().map(|&(x, y)| Point::new(x, y)).collect();
                    let slow =
                        scale * rational_arc_length(&RationalBezier::from_weighted(&unit, &[w; 4]));
                    assert!(Hodograph::of(&b).is_some());
                    assert!(
                        (fast - slow).abs() <= 1e-13 * slow,
                        "{pts:?} × {scale:e}, w {w}: {fast:e} vs {slow:e}"
                    );
                }
            }
            let q = RationalBezier::from_points(&[
                Point::new(pts[0].0, pts[0].1),
                Point::new(pts[3].0, pts[3].1),
            ]);
            let want = (Point::new(pts[3].0, pts[3].1) - Point::new(pts[0].0, pts[0].1)).hypot();
            assert!((arc_length(&q) - want).abs() <= 1e-14 * want);
        }
        let quarter = RationalBezier::quarter_circle();
        assert!(Hodograph::of(&quarter).is_none());
        let want = std::f64::consts::FRAC_PI_2;
        assert!((arc_length(&quarter) - want).abs() < 1e-13);
    }
}
