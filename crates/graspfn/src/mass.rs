//! Area and center of mass of the part's real region (the outline minus its holes),
//! by Green's theorem over the boundary arcs.
//!
//! `A = ½∮(x dy − y dx)`, `A·c̄ = ⅓∮(x, y)(x dy − y dx)` summed over the outline and
//! subtracted for the holes. For a straight segment `p → q` (taken about an origin `o`
//! near the part, to limit cancellation) the integrals are exact:
//! `½ p×q` and `⅙ (p + q)(p×q)`. The center of mass is the region's, never the hull's:
//! for a non-convex part the two differ.
//!
//! For a curved arc the integrands are those of its parametrisation. A polynomial arc of
//! degree `n ≤ 10` gives polynomial integrands of degree at most `3n − 1 ≤ 29`, which
//! 16-point Gauss–Legendre integrates exactly (it is exact to degree 31). Rational arcs
//! and circular arcs (integrated in their angle) are integrated adaptively, halving
//! until two levels agree to `1e-13` of the integral, or to the rounding noise of the
//! integrand ([`NOISE`] times the arc's distance from the origin to the integrand's
//! power): that is the stated accuracy.

use crate::arc::Arc;
use crate::geom::{Point, Vec2};
use crate::part::{Loop, Part};

/// Area and first moment of a region.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Moments {
    /// Signed area.
    pub area: f64,
    /// First moment `∫ (x, y) dA` about the origin used.
    pub moment: Vec2,
}

impl Moments {
    /// The centroid, relative to the origin used.
    pub fn centroid(&self) -> Vec2 {
        self.moment / self.area
    }
}

/// Moments of one closed loop about `o` (positive when counterclockwise).
pub fn loop_moments(l: &Loop, o: Point) -> Moments {
    let mut m = Moments::default();
    for a in &l.arcs {
        let (da, dm) = arc_moments(a, o);
        m.area += da;
        m.moment += dm;
    }
    m
}

/// Green's-theorem contributions of one arc about `o`: `(½∫x dy − y dx, ⅓∫(x,y)(x dy − y dx))`.
pub fn arc_moments(a: &Arc, o: Point) -> (f64, Vec2) {
    let f = |p: Point, d: Vec2| -> [f64; 3] {
        let q = p - o;
        let c = q.x * d.y - q.y * d.x;
        [0.5 * c, q.x * c / 3.0, q.y * c / 3.0]
    };
    let r = match a {
        Arc::Segment { from, to } => return segment_moments(*from - o, *to - o),
        Arc::Bezier(b) => {
            let scale = b.scale();
            let polynomial = b.is_polynomial();
            let g = |t: f64| {
                let (p, n) = b.point_tangent(t);
                let w = b.homogeneous(t)[2];
                f(p, n / (w * w))
            };
            if polynomial {
                gauss_legendre(&g, 0.0, 1.0)
            } else {
                adaptive(&g, 0.0, 1.0, NOISE * scale.powi(3), 0)
            }
        }
        Arc::Circular(c) => {
            let g = |t: f64| {
                let th = c.start + t * c.sweep;
                let p = c.center + c.radius * crate::geom::dir(th);
                let d = c.radius * c.sweep * crate::geom::dir_deriv(th);
                f(p, d)
            };
            let scale = (c.center - o).hypot() + c.radius;
            adaptive(&g, 0.0, 1.0, NOISE * scale.powi(3), 0)
        }
    };
    (r[0], Vec2::new(r[1], r[2]))
}

/// The length of a Bézier arc, `∫|P'(t)| dt`, adaptively (see the module notes).
pub fn arc_length(b: &crate::arc::RationalBezier) -> f64 {
    let g = |t: f64| [b.deriv(t).hypot()];
    adaptive(&g, 0.0, 1.0, NOISE * b.scale(), 0)[0]
}

/// The rounding noise of an integrand computed from coordinates of size 1: its
/// derivatives are differences of such coordinates, so an arc much smaller than its
/// distance from the origin cannot be integrated to better than this times that
/// distance (to the integrand's power). Refining below it is futile.
pub const NOISE: f64 = 64.0 * f64::EPSILON;

/// Nodes and weights of 16-point Gauss–Legendre on `[0, 1]`, by Newton's method on the
/// Legendre polynomial.
fn gl16() -> &'static [(f64, f64); 16] {
    static TABLE: std::sync::OnceLock<[(f64, f64); 16]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let n = 16;
        let mut out = [(0.0, 0.0); 16];
        for (i, slot) in out.iter_mut().enumerate() {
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
            *slot = (0.5 * (1.0 - x), 0.5 * w);
        }
        out
    })
}

fn gauss_legendre<const K: usize>(f: &dyn Fn(f64) -> [f64; K], a: f64, b: f64) -> [f64; K] {
    let mut s = [0.0; K];
    let h = b - a;
    for &(x, w) in gl16() {
        let v = f(a + h * x);
        for k in 0..K {
            s[k] += w * h * v[k];
        }
    }
    s
}

/// Adaptive Gauss–Legendre: halves until two levels agree to `rel` of the integral's
/// size (or to `abs`), at most [`MAX_DEPTH`] times.
fn adaptive<const K: usize>(
    f: &dyn Fn(f64) -> [f64; K],
    a: f64,
    b: f64,
    abs: f64,
    depth: u32,
) -> [f64; K] {
    let whole = gauss_legendre(f, a, b);
    adaptive_from(f, a, b, whole, abs, depth)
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

fn segment_moments(p: Vec2, q: Vec2) -> (f64, Vec2) {
    let c = p.cross(q);
    (0.5 * c, (p + q) * (c / 6.0))
}

/// The area of the part's region and its center of mass (the area centroid of the
/// outline minus the holes).
pub fn region_moments(part: &Part) -> (f64, Point) {
    let o = part.outline.arcs[0].start();
    let mut m = loop_moments(&part.outline, o);
    for h in &part.holes {
        let mh = loop_moments(h, o);
        m.area -= mh.area;
        m.moment -= mh.moment;
    }
    (m.area, o + m.centroid())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::part::LoopInput;

    #[test]
    fn l_shape_centroid_is_the_region_s() {
        // L made of a 2×1 bar and a 1×1 block above its left end: centroid (5/6, 5/6).
        let pts = [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)];
        let part = Part::new(
            "L",
            None,
            LoopInput::Polygon(pts.iter().map(|&(x, y)| Point::new(x, y)).collect()),
            vec![],
            None,
        )
        .unwrap();
        let (area, c) = region_moments(&part);
        assert!((area - 3.0).abs() < 1e-14);
        assert!((c.x - 5.0 / 6.0).abs() < 1e-14 && (c.y - 5.0 / 6.0).abs() < 1e-14);
    }

    #[test]
    fn gauss_legendre_integrates_polynomials_and_circles() {
        let f = |t: f64| [t.powi(29), (3.0 * t).cos()];
        let r = gauss_legendre(&f, 0.0, 1.0);
        assert!((r[0] - 1.0 / 30.0).abs() < 1e-15);
        assert!((r[1] - 3f64.sin() / 3.0).abs() < 1e-15);
        // A unit disc as one circular arc: area π, centroid at its center.
        let c = crate::arc::CircularArc {
            center: Point::new(2.0, -1.0),
            radius: 1.0,
            start: 0.3,
            sweep: std::f64::consts::TAU,
        };
        let (a, m) = arc_moments(&Arc::Circular(c), Point::new(0.0, 0.0));
        assert!((a - std::f64::consts::PI).abs() < 1e-14);
        assert!((m.x / a - 2.0).abs() < 1e-14 && (m.y / a + 1.0).abs() < 1e-14);
    }

    #[test]
    fn holes_move_the_center_of_mass() {
        let sq = |x0: f64, y0: f64, s: f64| {
            LoopInput::Polygon(vec![
                Point::new(x0, y0),
                Point::new(x0 + s, y0),
                Point::new(x0 + s, y0 + s),
                Point::new(x0, y0 + s),
            ])
        };
        let part = Part::new("h", None, sq(0., 0., 4.), vec![sq(2., 1., 1.)], None).unwrap();
        let (area, c) = region_moments(&part);
        assert!((area - 15.0).abs() < 1e-13);
        // (16·(2,2) − 1·(2.5,1.5)) / 15
        assert!((c.x - (32.0 - 2.5) / 15.0).abs() < 1e-13);
        assert!((c.y - (32.0 - 1.5) / 15.0).abs() < 1e-13);
    }
}
