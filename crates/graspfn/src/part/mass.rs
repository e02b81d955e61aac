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
//! `⌈3n/2⌉`-point Gauss–Legendre integrates exactly (16 points for degree 10: exact to 31). Rational arcs
//! and circular arcs (integrated in their angle) are integrated adaptively, halving
//! until two levels agree to `1e-13` of the integral, or to the rounding noise of the
//! integrand ([`NOISE`](crate::curve::quadrature::NOISE) times the arc's distance from the origin to the integrand's
//! power): that is the stated accuracy.

use crate::curve::arc::{Arc, RationalBezier};
use crate::curve::quadrature::{adaptive, gauss_legendre_k, NOISE};
use crate::geom::{Point, Vec2};
use crate::part::boundary::{Loop, Part};
use crate::part::frame::Frame;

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

/// Rational arcs are integrated in pieces whose weights differ by at most this factor.
pub const BALANCE: f64 = 2.0;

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
            let g = |b: &RationalBezier, t: f64| {
                // One de Casteljau pass for the point, the hodograph and the weight.
                let (h, d) = b.eval_deriv(t);
                let w = h[2];
                let p = Point::new(h[0] / w, h[1] / w);
                let n = Vec2::new(d[0] * w - h[0] * d[2], d[1] * w - h[1] * d[2]);
                f(p, n / (w * w))
            };
            if b.is_polynomial() {
                // Degree n: the integrands have degree at most 3n − 1, which ⌈3n/2⌉
                // points integrate exactly (5 for a cubic, not 16).
                let n = b.ctrl.len() - 1;
                gauss_legendre_k(&|t| g(b, t), 0.0, 1.0, (3 * n).div_ceil(2).max(1))
            } else {
                // Balanced pieces, each integrated to the rounding of its own coordinates
                // (about `o`): the tolerance is the integrand's, whatever the weights.
                let mut total = [0.0; 3];
                for piece in b.balanced_pieces(BALANCE, 40) {
                    let s = piece
                        .ctrl
                        .iter()
                        .map(|c| (Point::new(c[0] / c[2], c[1] / c[2]) - o).hypot())
                        .fold(0.0, f64::max);
                    let r = adaptive(&|t| g(&piece, t), NOISE * s.powi(3));
                    for k in 0..3 {
                        total[k] += r[k];
                    }
                }
                total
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
            adaptive(&g, NOISE * scale.powi(3))
        }
    };
    (r[0], Vec2::new(r[1], r[2]))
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

/// [`region_moments`] of the part moved into `frame`, each arc moved as it is
/// integrated (the same numbers as on the moved part, without a copy of it).
pub fn region_moments_in(part: &Part, frame: &Frame) -> (f64, Point) {
    let o = frame.to_local(part.outline.arcs[0].start());
    let moments = |l: &Loop| {
        l.arcs.iter().fold(Moments::default(), |mut m, a| {
            let (da, dm) = arc_moments(&frame.arc_to_local(a), o);
            m.area += da;
            m.moment += dm;
            m
        })
    };
    let mut m = moments(&part.outline);
    for h in &part.holes {
        let mh = moments(h);
        m.area -= mh.area;
        m.moment -= mh.moment;
    }
    (m.area, o + m.centroid())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::quadrature::gauss_legendre;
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
        let c = crate::curve::arc::CircularArc {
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
