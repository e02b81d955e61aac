//! Quadrature over an arc's parameter: 16-point Gauss–Legendre, exact for polynomials of
//! degree up to 31, and an adaptive form that halves until two levels agree (to
//! [`REL_ACCURACY`] of the integral, or to the rounding noise of the integrand, [`NOISE`]),
//! for the moments of rational and circular arcs and for arc length.

use crate::curve::arc::RationalBezier;

/// The length of a Bézier arc, `∫|P'(t)| dt`, adaptively (see the module notes).
pub fn arc_length(b: &RationalBezier) -> f64 {
    let g = |t: f64| [b.deriv(t).hypot()];
    adaptive(&g, NOISE * b.scale())[0]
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
pub fn gauss_legendre_k<const K: usize>(
    f: &dyn Fn(f64) -> [f64; K],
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
pub fn gauss_legendre<const K: usize>(f: &dyn Fn(f64) -> [f64; K], a: f64, b: f64) -> [f64; K] {
    gauss_legendre_k(f, a, b, 16)
}

/// Adaptive Gauss–Legendre over `[0, 1]`: halves until two levels agree to
/// [`REL_ACCURACY`] of the integral's size (or to `abs`), at most [`MAX_DEPTH`] times.
pub fn adaptive<const K: usize>(f: &dyn Fn(f64) -> [f64; K], abs: f64) -> [f64; K] {
    let whole = gauss_legendre(f, 0.0, 1.0);
    adaptive_from(f, 0.0, 1.0, whole, abs, 0)
}

/// The most halvings of one integral (so at most `2^MAX_DEPTH` panels).
pub const MAX_DEPTH: u32 = 12;

/// Relative accuracy of the adaptive integrals.
pub const REL_ACCURACY: f64 = 1e-13;

fn adaptive_from<const K: usize>(
    f: &dyn Fn(f64) -> [f64; K],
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
