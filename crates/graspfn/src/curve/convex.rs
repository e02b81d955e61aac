//! A convex arc of the hull: a small, strictly convex piece, counterclockwise, and the
//! certified questions the feature pairs ask of it (paper §2.2, §3.1).
//!
//! Along the arc the tangent turns counterclockwise, monotonically and by less than a
//! quarter turn, so every tangent direction `τ` in its range is taken at exactly one
//! parameter. With `N = (X'W − XW', Y'W − YW')` the hodograph numerator (the tangent's
//! direction), `s(t) = τ × N(t)` is negative before that parameter and positive after;
//! a sign of `s` is trusted only when it exceeds a bound on the rounding of `N`
//! ([`ConvexArc::turn_sign`]), so [`ConvexArc::tangent_bracket`] returns an interval
//! that certainly holds the parameter.
//!
//! Over a parameter interval the arc lies in the box of its sub-curve's control points
//! ([`ConvexArc::box_over`]), and its radius of curvature
//! `ρ = |P'|³ / (P' × P'') = |N|³ / (W³ · det(H, H', H''))` lies in the range that the
//! Bernstein coefficients of `N`, `W³` and `det(H, H', H'')` bound
//! ([`ConvexArc::radius_range`]): `ρ = ds/dφ` is how fast the support point runs along
//! the arc as the normal turns, which is what the derivative of a pair function needs.

use crate::curve::bernstein::{error_bound, Bernstein};
use crate::curve::dd::{Dd, DD_EPSILON};
use crate::curve::piece::{Circle, Source};
use crate::curve::rect::Rect;
use crate::curve::RationalBezier;
use crate::geom::{Point, Vec2};
use crate::tolerance::POINT_REL;

/// The polynomials of the radius of curvature `ρ = |N|³ / (W³ · det(H, H', H''))`.
#[derive(Clone, Debug)]
struct Curvature {
    /// `det(H, H', H'')`, positive inside the arc (strictly convex).
    curv: Bernstein,
    /// `W³`.
    w3: Bernstein,
    /// `|N|² = N_x² + N_y²`, whose Bernstein range over a short interval is tight to the
    /// square of its length (a box of `N` is tight only to its length).
    speed2: Bernstein,
}

impl Curvature {
    fn of(arc: &ConvexArc) -> Curvature {
        let [_, _, w] = arc.bez.coordinates();
        let h = &arc.hodo;
        Curvature {
            curv: arc.bez.rational_curvature_polynomial(),
            w3: w.mul(&w).mul(&w),
            speed2: h[0].mul(&h[0]).add(&h[1].mul(&h[1])),
        }
    }
}

/// A convex curved edge of the hull, with the polynomials its certified queries use.
/// Two are equal when their curves, circles and sources are: the rest follows from the
/// curve (and the curvature cache is made on demand).
#[derive(Clone, Debug)]
pub struct ConvexArc {
    /// The curve.
    pub bez: RationalBezier,
    /// `N = (X'W − XW', Y'W − YW')`.
    pub hodo: [Bernstein; 2],
    /// The circle it lies on, when known exactly.
    pub circle: Option<Circle>,
    /// Where it came from.
    pub source: Source,
    /// A box that holds the arc (its control points').
    pub bbox: Rect,
    /// `N'`, for Newton's method on the tangent's direction.
    dhodo: [Bernstein; 2],
    /// The polynomials of the radius of curvature, made when first asked for (most arcs
    /// of a long boundary never are).
    curvature: std::sync::OnceLock<Curvature>,
    /// A bound on the absolute error of `N(t)` evaluated from [`ConvexArc::hodo`].
    hodo_err: f64,
    /// A bound on the rounding of the curve's points and sub-curves.
    point_err: f64,
    /// A bound on the speed `|P'| = |N| / W²` over the whole arc: the hodograph's
    /// coefficients (and its rounding) over the smallest weight squared (Bernstein
    /// coefficients bound the polynomial; the weights are positive).
    speed_max: f64,
}

impl PartialEq for ConvexArc {
    fn eq(&self, other: &ConvexArc) -> bool {
        self.bez == other.bez && self.circle == other.circle && self.source == other.source
    }
}

impl ConvexArc {
    /// A convex arc from a convex piece.
    pub fn new(bez: RationalBezier, circle: Option<Circle>, source: Source) -> Self {
        let hodo = bez.hodograph();
        let scale = bez.scale();
        let bbox = bez.control_box().inflate(POINT_REL * scale);
        let dhodo = [hodo[0].derivative(), hodo[1].derivative()];
        let hmax = hodo[0].max_abs().max(hodo[1].max_abs());
        let n = bez.degree();
        let m = hodo[0].degree().max(hodo[1].degree()) as f64;
        let eps = f64::EPSILON;
        // De Casteljau's rounding: one per level, each a convex combination, so at most
        // 2(m + 1) ulps of the largest coefficient.
        let evaluation = 2.0 * (m + 1.0) * eps * hmax;
        // The coefficients' own rounding. A polynomial curve's are differences of control
        // points times the degree and the (power of two) weight: a few ulps each. A
        // rational curve's are sums of products `X'W − XW'`, whose terms can be far larger
        // than their difference: ulps of the terms' size.
        let (xy, wmax) = bez.ctrl.iter().fold((0.0f64, 0.0f64), |(a, b), c| {
            (a.max(c[0].abs()).max(c[1].abs()), b.max(c[2].abs()))
        });
        let coefficients = if bez.is_polynomial() {
            4.0 * eps * hmax
        } else {
            16.0 * (2.0 * n as f64 + 2.0) * n as f64 * eps * xy * wmax
        };
        let hodo_err = evaluation + coefficients;
        let wmin = bez
            .ctrl
            .iter()
            .map(|c| c[2].abs())
            .fold(f64::INFINITY, f64::min);
        // Points and sub-curves by de Casteljau (convex combinations, one rounding per
        // level), projected: `control_box` adds its own ulps.
        let point_err = 2.0 * (n as f64 + 1.0) * eps * (xy / wmin.max(f64::MIN_POSITIVE));
        let speed_max = std::f64::consts::SQRT_2 * (hmax + hodo_err) * (1.0 + 8.0 * eps)
            / (wmin * wmin).max(f64::MIN_POSITIVE);
        ConvexArc {
            bez,
            hodo,
            circle,
            source,
            bbox,
            dhodo,
            curvature: std::sync::OnceLock::new(),
            hodo_err,
            point_err,
            speed_max,
        }
    }

    /// The arc over `[a, b]` of its parameter.
    pub fn sub(&self, a: f64, b: f64) -> ConvexArc {
        ConvexArc::new(self.bez.sub(a, b), self.circle, self.source.over(a, b))
    }

    /// The point and tangent direction at `t`.
    pub fn point_tangent(&self, t: f64) -> (Point, Vec2) {
        self.bez.point_tangent(t)
    }

    /// The parameter where the tangent points along `dir` (clamped to the ends).
    pub fn t_at(&self, dir: Vec2) -> f64 {
        self.bez.t_at_tangent(dir)
    }

    /// The unit tangent at the start and at the end.
    pub fn end_tangents(&self) -> (Vec2, Vec2) {
        let a = self.bez.end_tangent(false);
        let b = self.bez.end_tangent(true);
        (a / a.hypot(), b / b.hypot())
    }

    /// The file's parameter at `t`.
    pub fn file_param(&self, t: f64) -> f64 {
        let p = self.bez.point(t);
        self.source.file_param(t, p)
    }

    /// `N(t)`, the tangent's direction (not normalised).
    pub fn tangent(&self, t: f64) -> Vec2 {
        Vec2::new(self.hodo[0].eval(t), self.hodo[1].eval(t))
    }

    /// The certified sign of `τ × N(t)`: `−1` where the tangent at `t` has not yet turned
    /// to `τ`, `+1` where it has passed it, `0` where rounding hides which.
    pub fn turn_sign(&self, tau: Vec2, t: f64) -> i8 {
        let n = self.tangent(t);
        let v = tau.cross(n);
        let err = (tau.x.abs() + tau.y.abs()) * self.hodo_err
            + 4.0 * f64::EPSILON * (tau.x.abs() + tau.y.abs()) * (n.x.abs() + n.y.abs());
        if v > err {
            1
        } else if v < -err {
            -1
        } else {
            0
        }
    }

    /// An interval of parameters within `[lo, hi]` that certainly holds the point whose
    /// tangent points along `τ`, given that it lies in `[lo, hi]`: regula falsi (Illinois)
    /// on `τ × N(t)` while its sign is certain, then bisection down to the band where
    /// rounding hides the sign, from both sides.
    pub fn tangent_bracket(&self, tau: Vec2, lo: f64, hi: f64) -> (f64, f64) {
        self.tangent_bracket_to(tau, lo, hi, 0.0)
    }

    /// [`ConvexArc::tangent_bracket`], stopping once the interval is narrower than
    /// `width` (a coarse bracket is enough where the pair function is far from zero).
    pub fn tangent_bracket_to(&self, tau: Vec2, lo: f64, hi: f64, width: f64) -> (f64, f64) {
        self.tangent_bracket_from(tau, lo, hi, 0.5 * (lo + hi), width, 0.0)
    }

    /// [`ConvexArc::tangent_bracket_to`] with Newton's method started at `start` in
    /// `[lo, hi]` (a good guess saves most of its steps: along a stretch of an arc the
    /// tangent's angle is nearly affine in the parameter) and stopped once a step is below
    /// `enough`; at most an eighth of `width`, that changes nothing but the bracket's
    /// middle, since the bracket reaches half of `width` on either side of it anyway.
    pub fn tangent_bracket_from(
        &self,
        tau: Vec2,
        lo: f64,
        hi: f64,
        start: f64,
        width: f64,
        enough: f64,
    ) -> (f64, f64) {
        // Newton's method on τ × N(t), then a bracket of certain signs around its
        // estimate: a few evaluations where the safeguarded search below takes dozens.
        // Where it fails (near an end, a flat stretch), the search decides.
        if hi > lo {
            let (t, step) = self.newton_tangent(tau, lo, hi, start.clamp(lo, hi), enough);
            let mut h = (4.0 * step)
                .max(8.0 * f64::EPSILON * t.abs().max(f64::MIN_POSITIVE))
                .max(0.5 * width);
            for _ in 0..4 {
                let (a, b) = ((t - h).max(lo), (t + h).min(hi));
                let sa = if a == lo { -1 } else { self.turn_sign(tau, a) };
                let sb = if b == hi { 1 } else { self.turn_sign(tau, b) };
                if sa == -1 && sb == 1 {
                    return (a, b);
                }
                if sa == 1 || sb == -1 {
                    break;
                }
                h *= 16.0;
            }
        }
        let (mut a, mut b) = (lo, hi);
        let f = |t: f64| tau.cross(self.tangent(t));
        let (mut fa, mut fb) = (f(a).min(0.0), f(b).max(0.0));
        let mut side = 0i8;
        // Illinois steps, each accepted only where the sign is certain.
        for _ in 0..64 {
            if b - a <= 4.0 * f64::EPSILON * b.abs().max(1e-300) || b - a <= width {
                return (a, b);
            }
            let mut t = if fb - fa > 0.0 {
                (a * fb - b * fa) / (fb - fa)
            } else {
                0.5 * (a + b)
            };
            // Keep the step inside, and away from the ends by a little, so that the
            // interval shrinks from both sides.
            let margin = 1e-3 * (b - a);
            if !(t > a + margin && t < b - margin) {
                t = 0.5 * (a + b);
            }
            match self.turn_sign(tau, t) {
                -1 => {
                    a = t;
                    fa = f(t);
                    if side == -1 {
                        fb *= 0.5;
                    }
                    side = -1;
                }
                1 => {
                    b = t;
                    fb = f(t);
                    if side == 1 {
                        fa *= 0.5;
                    }
                    side = 1;
                }
                _ => {
                    // In the band. A bracket already narrow is enough (a support point
                    // still in doubt is then computed in double-double); otherwise shrink
                    // the band from both sides by bisection.
                    if b - a <= 1e-12 {
                        return (a, b);
                    }
                    let l = narrow(a, t, |c| self.turn_sign(tau, c) == -1).0;
                    let r = narrow(t, b, |c| self.turn_sign(tau, c) != 1).1;
                    return (l, r);
                }
            }
        }
        (a, b)
    }

    /// Newton's method on `τ × N(t)` from `start`, kept inside `[lo, hi]`, until a step is
    /// below `enough` or rounding: the estimate of the parameter whose tangent points along
    /// `τ`, and the last step (not a certified bracket: [`ConvexArc::tangent_bracket_to`]
    /// makes one around it).
    fn newton_tangent(&self, tau: Vec2, lo: f64, hi: f64, start: f64, enough: f64) -> (f64, f64) {
        let mut t = start;
        let mut step = hi - lo;
        for _ in 0..6 {
            let n = self.tangent(t);
            let dn = Vec2::new(self.dhodo[0].eval(t), self.dhodo[1].eval(t));
            let g = tau.cross(n);
            let dg = tau.cross(dn);
            if dg.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                break;
            }
            let next = (t - g / dg).clamp(lo, hi);
            step = (next - t).abs();
            t = next;
            if step <= 4.0 * f64::EPSILON * t.abs().max(1e-300) || step <= enough {
                break;
            }
        }
        (t, step)
    }

    /// The parameter within `[lo, hi]` (which holds it) where the tangent points along
    /// `τ`, by Newton's method from `start`: where an arc is cut, not a certified bracket.
    pub fn tangent_param(&self, tau: Vec2, lo: f64, hi: f64, start: f64) -> f64 {
        if hi > lo {
            self.newton_tangent(tau, lo, hi, start.clamp(lo, hi), 0.0).0
        } else {
            lo
        }
    }

    /// A certified enclosure of the support value `h(u) = max_t P(t)·u` over the arc in
    /// the direction `u = (τ_y, −τ_x)` (the outward normal where the tangent points along
    /// `τ`), given a bracket `[t0, t1]` that holds the parameter of that tangent
    /// ([`ConvexArc::tangent_bracket`]).
    ///
    /// A support value is stationary in the parameter, and this enclosure uses it: with
    /// `t_m` the bracket's middle, `P(t_m)·u ≤ h(u)` because `h` is a maximum; and the
    /// chord from `P(t_m)` to the support point points within the arc's tangents over the
    /// bracket (a convex arc turning by less than a half turn), each within the angle `θ`
    /// of `τ` that the tangents at the bracket's ends bound (the tangent turns monotonically
    /// through `τ`), so `h(u) − P(t_m)·u ≤ |chord| sin θ`, the chord no longer than half the
    /// bracket's width times the largest speed. The excess is quadratic in the bracket's
    /// width (`θ` shrinks with it too), where the box of the bracket's points dotted with
    /// `u` is linear in it: a bracket to `10⁻⁶` of the parameter gives the support value
    /// to the rounding of one point.
    pub fn support_range(&self, tau: Vec2, (t0, t1): (f64, f64)) -> (f64, f64) {
        let eps = f64::EPSILON;
        let u = Vec2::new(tau.y, -tau.x);
        let (ux, uy) = (u.x.abs(), u.y.abs());
        let p = self.bez.point(0.5 * (t0 + t1));
        let v = p.x * u.x + p.y * u.y;
        // The point's rounding (de Casteljau and the projection), then two products and
        // a sum.
        let eval = (self.point_err + 2.0 * eps * p.x.abs().max(p.y.abs())) * (ux + uy)
            + 3.0 * eps * ((p.x * u.x).abs() + (p.y * u.y).abs());
        let excess = if t0 < t1 {
            let chord = 0.5 * (t1 - t0) * self.speed_max;
            let tau1 = tau.x.abs() + tau.y.abs();
            let tau_len = tau.hypot() * (1.0 - 4.0 * eps);
            let sin_at = |t: f64| -> f64 {
                let n = self.tangent(t);
                let cross = tau1 * self.hodo_err + 4.0 * eps * tau1 * (n.x.abs() + n.y.abs());
                let len = n.hypot() * (1.0 - 4.0 * eps) - std::f64::consts::SQRT_2 * self.hodo_err;
                if len > 0.0 {
                    ((tau.cross(n).abs() + cross) / (len * tau_len)).min(1.0)
                } else {
                    1.0
                }
            };
            chord * (1.0 + 4.0 * eps) * sin_at(t0).max(sin_at(t1))
        } else {
            0.0
        };
        let e = eval * (1.0 + 8.0 * eps) + 4.0 * eps * v.abs();
        (v - e, v + e + excess * (1.0 + 8.0 * eps))
    }

    /// A box that holds the arc over the parameters `[a, b]`.
    pub fn box_over(&self, a: f64, b: f64) -> Rect {
        if a <= 0.0 && b >= 1.0 {
            return self.bbox;
        }
        if a == b {
            let p = self.bez.point(a);
            return Rect::point(p).inflate(self.point_err);
        }
        self.bez.sub(a, b).control_box().inflate(self.point_err)
    }

    /// The range of the radius of curvature over the parameters `[a, b]` (the upper
    /// end infinite where the curvature may vanish there).
    pub fn radius_range(&self, a: f64, b: f64) -> (f64, f64) {
        let c = self.curvature.get_or_init(|| Curvature::of(self));
        let (s0, s1) = range_with_error(&c.speed2.restrict(a, b));
        let (k0, k1) = range_with_error(&c.curv.restrict(a, b));
        let (w0, w1) = range_with_error(&c.w3.restrict(a, b));
        // |N|² from the hodograph's own rounding too.
        let hmax = self.hodo[0].max_abs().max(self.hodo[1].max_abs());
        let e = 4.0 * hmax * self.hodo_err;
        let (s0, s1) = ((s0 - e).max(0.0), s1 + e);
        let lo = if k1 > 0.0 && w1 > 0.0 {
            s0 * s0.sqrt() / (w1 * k1) * (1.0 - 1e-12)
        } else {
            0.0
        };
        let hi = if k0 > 0.0 && w0 > 0.0 {
            s1 * s1.sqrt() / (w0 * k0) * (1.0 + 1e-12)
        } else {
            f64::INFINITY
        };
        (lo, hi)
    }
}

impl ConvexArc {
    /// The point whose tangent points along `τ`, in double-double, from a bracket of its
    /// parameter (an exact end where the bracket is one parameter): Newton's method on
    /// `τ × N(t)` in double-double, `N` computed from the control points themselves.
    /// Returns the point and a bound on the error of each coordinate (the first-order
    /// distance to the root along the tangent, and the arithmetic's rounding).
    pub fn precise_support(&self, tau: Vec2, bracket: (f64, f64)) -> ([Dd; 2], f64) {
        let n = self.bez.degree();
        let rounding = 64.0 * (n as f64 + 2.0) * DD_EPSILON * self.bez.scale().powi(2);
        if bracket.0 == bracket.1 {
            let (h, _) = homogeneous_dd(&self.bez, Dd::from(bracket.0));
            return ([h[0].quotient(h[2]), h[1].quotient(h[2])], rounding);
        }
        let dn = &self.dhodo;
        let mut t = Dd::from(0.5 * (bracket.0 + bracket.1));
        let mut step = 0.0f64;
        for _ in 0..4 {
            let (h, d) = homogeneous_dd(&self.bez, t);
            let nx = d[0] * h[2] - h[0] * d[2];
            let ny = d[1] * h[2] - h[1] * d[2];
            let g = ny.scale(tau.x) - nx.scale(tau.y);
            let tf = t.to_f64();
            let gd = tau.cross(Vec2::new(dn[0].eval(tf), dn[1].eval(tf)));
            if gd == 0.0 {
                break;
            }
            step = g.to_f64() / gd;
            t = t - Dd::from(step);
        }
        let (h, d) = homogeneous_dd(&self.bez, t);
        let w = h[2];
        let speed = {
            let dx = (d[0] * w - h[0] * d[2]).to_f64();
            let dy = (d[1] * w - h[1] * d[2]).to_f64();
            let w2 = w.to_f64() * w.to_f64();
            dx.hypot(dy) / w2
        };
        let err = 4.0 * speed * step.abs() + rounding;
        ([h[0].quotient(w), h[1].quotient(w)], err)
    }
}

/// Bisection of `[lo, hi]` to the boundary of a predicate that holds at `lo` and not at
/// `hi` (assumed), down to adjacent doubles: the last point where it holds and the first
/// where it does not.
fn narrow(mut lo: f64, mut hi: f64, holds: impl Fn(f64) -> bool) -> (f64, f64) {
    for _ in 0..64 {
        let c = 0.5 * (lo + hi);
        if c <= lo || c >= hi {
            break;
        }
        if holds(c) {
            lo = c;
        } else {
            hi = c;
        }
    }
    (lo, hi)
}

/// `H(t)` and `H'(t)` of a rational Bézier curve in double-double (de Casteljau on the
/// exact control points).
fn homogeneous_dd(b: &RationalBezier, t: Dd) -> ([Dd; 3], [Dd; 3]) {
    let s = Dd::from(1.0) - t;
    let mut c: Vec<[Dd; 3]> = b
        .ctrl
        .iter()
        .map(|h| [Dd::from(h[0]), Dd::from(h[1]), Dd::from(h[2])])
        .collect();
    let n = c.len();
    if n == 1 {
        return (c[0], [Dd::default(); 3]);
    }
    for r in 1..n - 1 {
        for i in 0..n - r {
            let next = c[i + 1];
            for (x, y) in c[i].iter_mut().zip(next) {
                *x = s * *x + t * y;
            }
        }
    }
    let d = (n - 1) as f64;
    let mut h = [Dd::default(); 3];
    let mut dh = [Dd::default(); 3];
    for k in 0..3 {
        h[k] = s * c[0][k] + t * c[1][k];
        dh[k] = (c[1][k] - c[0][k]).scale(d);
    }
    (h, dh)
}

/// The range of a Bernstein polynomial's coefficients widened by the rounding that
/// computed them.
fn range_with_error(p: &Bernstein) -> (f64, f64) {
    let (lo, hi) = p.range();
    let e = error_bound(p.max_abs(), p.degree());
    (lo - e, hi + e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::piece::ParamMap;

    #[test]
    fn the_support_point_in_double_double_is_exact_where_doubles_round() {
        // The parabola (t, t²): its tangent is (1, 2t), so the direction (1, s) is taken
        // at t = s/2 exactly (a halving), at the point (t, t²), whose square doubles
        // round and double-double does not.
        let bez = RationalBezier::from_points(&[
            Point::new(0.0, 0.0),
            Point::new(0.5, 0.0),
            Point::new(1.0, 1.0),
        ]);
        let source = Source {
            arc: 0,
            origin: crate::curve::arc::ArcOrigin::new(0, false),
            map: ParamMap::Affine { s0: 0.0, s1: 1.0 },
        };
        let arc = ConvexArc::new(bez, None, source);
        let s = 0.6;
        let tau = Vec2::new(1.0, s);
        let t = s / 2.0;
        let bracket = arc.tangent_bracket(tau, 0.0, 1.0);
        assert!(bracket.0 <= t && t <= bracket.1, "{bracket:?}");
        let (p, err) = arc.precise_support(tau, bracket);
        let want = Dd::from(t) * Dd::from(t);
        assert!(
            (p[0] - Dd::from(t)).to_f64().abs() <= err.max(1e-30),
            "{p:?}"
        );
        assert!(
            (p[1] - want).to_f64().abs() <= err.max(1e-30),
            "{p:?} vs {want:?}"
        );
        assert!(err < 1e-28, "{err}");
    }
}
