//! Near-G1 joints of the boundary bridged in place: the bitangent of two convex pieces
//! that meet at a point `J` and turn back there by a tiny angle (paper §2.2: the part is
//! its convex hull, computed in `O(n)` given the arcs in order; the hull of a curved
//! boundary keeps the convex pieces and adds bitangent segments).
//!
//! A smooth curve drawn with tangent-continuous Bézier arcs is no longer quite
//! tangent-continuous once its coordinates are written to a few decimals, as drawing
//! programs write them: at every joint the end tangent of one arc and the start tangent of
//! the next differ by about the rounding over the control arm's length (six decimals on
//! arms of a few units: `10⁻⁷` rad), and about half of these kinks turn right. Each such
//! *reflex* joint used to end a convex run of the hull (the curved hull's), so that
//! the runs on either side became leaves of the divide-and-conquer merge, and the merge
//! compared the two pieces' support functions over the normals where both support with
//! the certified pair solver, in absolute coordinates: milliseconds a joint (issue 15).
//!
//! **The geometry.** Let `A` end at `J` with outward normal `φ_A` and `B` start there with
//! normal `φ_B = φ_A − δ`, `δ > 0` the reflex turn, both pieces strictly convex. Over
//! `[φ_B, φ_A]` both support, and `Δ = h_A − h_B` is all that decides the hull. A support
//! point moves along its tangent, `A'(φ) = ρ_A u'(φ)` (`ρ` the radius of curvature), so
//! with `J = A(φ_A) = B(φ_B)` and `ρ̂` the largest radius of curvature there
//!
//! ```text
//! h_A(φ) − J·u(φ) = ∫_φ^{φ_A} ρ_A(ψ) sin(ψ − φ) dψ ∈ [0, ρ̂_A (φ_A − φ)²/2]
//! h_B(φ) − J·u(φ) = ∫_{φ_B}^φ ρ_B(ψ) sin(φ − ψ) dψ ∈ [0, ρ̂_B (φ − φ_B)²/2]
//! Δ'(φ) = (A(φ) − B(φ))·u'(φ) ≤ −(|J − A(φ)| + |B(φ) − J|) cos δ < 0
//! ```
//!
//! (the chord from `A(φ)` to `J` points within `A`'s tangents over `[φ, φ_A]`, the one
//! from `J` to `B(φ)` within `B`'s over `[φ_B, φ]`, both within `δ` of `u'(φ)`). So `Δ`
//! falls strictly from `Δ(φ_B) > 0` to `Δ(φ_A) < 0`: exactly one bitangent, at a normal
//! `φ* ∈ (φ_B, φ_A)`, touching `A` and `B` themselves when `δ` is less than either piece's
//! turning. The hull there is `A` up to `φ*`, the bitangent, and `B` from `φ*`; the bits cut
//! off lie under the bitangent line, which supports both pieces. Nothing else is needed,
//! and the run goes on through the joint.
//!
//! **Why the merge was slow.** `|Δ| ≤ ρ̂ δ² / 2` over the whole overlap: `5·10⁻¹²` for
//! `ρ = 1000`, `δ = 10⁻⁷`, under the rounding of support values in coordinates of `10³`
//! (`10⁻¹³` and more); and the pair solver bounds a support value by the box of the points
//! its parameter bracket holds, which is as wide as the bracket times the speed. Its nodes
//! fell back to brackets narrowed to the last ulp and to support points in double-double:
//! some forty nodes a joint, thirty of them in double-double (measured on the three-lobed
//! curve of 3000 arcs written to six decimals: 1148 such joints, 0.54 s of a 0.68 s hull).
//!
//! **The local frame.** `Δ` is unchanged by a translation, so the root is found on the two
//! pieces moved so that `J` is the origin (`X − J_x W` by a fused multiply-add: rounded
//! once, relative to the result, and exactly zero at `J` where `W = 1`), cut to stretches
//! that support over a few `δ` on either side of the overlap. De Casteljau's split of a
//! curve whose end is the origin rounds relative to the size of what it computes (each
//! control point of the stretch is a combination weighted by powers of the stretch's
//! parameter length), so the stretches' control points are of the size `ρδ` and correct to
//! a few ulps of it. There a support value is enclosed to the rounding of one point of the
//! stretch, `ε·ρδ`, from a parameter bracket only `10⁻⁶` wide, because it is stationary in
//! the parameter ([`ConvexArc::support_range`]); and `Δ` is nearly affine in the normal
//! (`ρδ(δ/2 − θ)` for equal radii, `θ` measured from `φ_B`), so a secant step lands next to
//! the root. The root is certified by two probes of opposite certain signs
//! [`ROOT_WIDTH`] apart (or a band of hidden signs narrower than [`ANGLE_PRECISION`]): about
//! five probes a joint, each two Newton steps, all in doubles. Where that fails (a
//! certified sign missing, pieces that do not meet exactly), the joint is not bridged and
//! the run ends there, as before.

use crate::curve::convex::ConvexArc;
use crate::curve::piece::CurvePiece;
use crate::curve::RationalBezier;
use crate::geom::{angle_of, Point, Vec2};
use crate::pair::arc_arc::{ANGLE_PRECISION, ROOT_WIDTH};
use std::f64::consts::FRAC_PI_2;

/// The largest reflex turn (radians) at a joint bridged in place: a near-G1 joint.
/// Coordinates rounded to `k` decimals on control arms of length `ℓ` leave kinks of about
/// `10⁻ᵏ/ℓ` (six decimals on arms of a hundredth of a unit: `10⁻⁴`). Larger reflex corners
/// end their runs and are merged, as before (their support functions differ far above
/// rounding, and the merge's certified nodes decide them in doubles).
pub const NEAR_G1: f64 = 1e-4;

/// A near-G1 joint bridged: the bitangent touches the piece before the joint at parameter
/// `ta` and the piece after it at `tb`, at the normal angle `at`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bridge {
    /// The parameter of the piece before the joint where the bitangent touches it.
    pub ta: f64,
    /// The parameter of the piece after the joint.
    pub tb: f64,
    /// The bitangent's outward normal angle (radians, `φ_B` lifted by whole turns).
    pub at: f64,
}

/// The bridge of the joint where the convex piece `a` ends and the convex piece `b`
/// starts, if it is a near-G1 reflex joint (the pieces meet exactly and turn back by a
/// positive angle up to [`NEAR_G1`], less than half of either piece's own turning) and the
/// bitangent is certified to [`ANGLE_PRECISION`]; `None` otherwise.
pub fn near_g1_bridge(a: &CurvePiece, b: &CurvePiece) -> Option<Bridge> {
    let j = a.bez.point(1.0);
    if j != b.bez.point(0.0) || !(j.x.is_finite() && j.y.is_finite()) {
        return None;
    }
    let unit = |v: Vec2| v / v.hypot();
    let turn = |p: Vec2, q: Vec2| p.cross(q).atan2(p.dot(q));
    let (a0, ua) = (
        unit(a.bez.end_tangent(false)),
        unit(a.bez.end_tangent(true)),
    );
    let (ub, b1) = (
        unit(b.bez.end_tangent(false)),
        unit(b.bez.end_tangent(true)),
    );
    let delta = -turn(ua, ub);
    // Each cut stays within half of its piece's normals, so that a piece bridged at both
    // ends keeps its middle.
    if !(delta > 0.0
        && delta <= NEAR_G1
        && 2.0 * delta < turn(a0, ua)
        && 2.0 * delta < turn(ub, b1))
    {
        return None;
    }
    let (ta, tb, theta) = if delta <= ANGLE_PRECISION {
        // The root is in `(0, δ)`, proved: nothing to compute.
        let tangent = rotated(ub, 0.5 * delta);
        (
            a.bez.t_at_tangent(tangent),
            b.bez.t_at_tangent(tangent),
            0.5 * delta,
        )
    } else {
        // The stretches of the two pieces, moved to `J`, that support over about
        // `[φ_B − 2δ, φ_A]` and `[φ_B, φ_A + 2δ]` (where they are cut matters little:
        // only that they hold the overlap, which is checked).
        let (la, lb) = (moved(&a.bez, j), moved(&b.bez, j));
        let s0 = near_end(&la, 3.0 * delta, true)
            .unwrap_or_else(|| la.t_at_tangent(rotated(ub, -2.0 * delta)));
        let s1 = near_end(&lb, 3.0 * delta, false)
            .unwrap_or_else(|| lb.t_at_tangent(rotated(ua, 2.0 * delta)));
        let joint = Joint::new((&la, s0), (&lb, s1), (ua, ub), delta, (a, b))?;
        let (theta, lo, hi) = joint.falling_root()?;
        let (ta, tb) = joint.cuts(theta, &lo, &hi);
        (ta, tb, theta)
    };
    let at = angle_of(ub) - FRAC_PI_2 + theta;
    (ta > 0.0 && ta < 1.0 && tb > 0.0 && tb < 1.0).then_some(Bridge { ta, tb, at })
}

/// The parameter near an end of a polynomial piece (its end if `at_end`, else its start)
/// where its tangent has turned by about `angle` from that end's: the end's rate of
/// turning `P' × P'' / |P'|²` from its last three control points. `None` for a rational
/// piece or a degenerate end (the caller then inverts the tangent).
fn near_end(bez: &RationalBezier, angle: f64, at_end: bool) -> Option<f64> {
    let c = &bez.ctrl;
    let n = c.len();
    if n < 3 || !bez.is_polynomial() {
        return None;
    }
    let p = |i: usize| {
        let h = if at_end { c[n - 1 - i] } else { c[i] };
        Vec2::new(h[0] / h[2], h[1] / h[2])
    };
    // From the end inwards (only the size of the turn matters, not its sense).
    let d1 = p(1) - p(0);
    let d2 = p(2) - p(1) * 2.0 + p(0);
    let degree = (n - 1) as f64;
    let rate = (degree - 1.0) * d1.cross(d2).abs() / d1.hypot2();
    let s = angle / rate;
    (s.is_finite() && s > 0.0 && s < 1.0).then_some(if at_end { 1.0 - s } else { s })
}

/// Parameter brackets of the support points are narrowed to this width: the support
/// value's excess over its middle ([`ConvexArc::support_range`]) is then of the order of
/// the stretch's size times `δ·10⁻¹²`, below a tenth of what [`ROOT_WIDTH`] asks.
const BRACKET: f64 = 1e-6;

/// The two stretches of a near-G1 joint in its local frame, where on the pieces they
/// start and end, and the directions of their tangents: `θ` is measured from `ub`, the
/// first tangent of the second piece; `A`'s stretch turns from `θ = alpha` to `δ`, `B`'s
/// from `0` to `beta`.
struct Joint {
    a: ConvexArc,
    b: ConvexArc,
    s0: f64,
    s1: f64,
    ub: Vec2,
    delta: f64,
    alpha: f64,
    beta: f64,
    /// Whether the stretches meet exactly at `J`, the origin.
    meet: bool,
}

/// What the root search knows at a direction `θ`: an enclosure of `Δ` there, and
/// brackets of the two stretches' parameters, which bound those of every direction
/// beyond it (both parameters grow with `θ`).
#[derive(Clone, Copy, Debug)]
struct Probe {
    f: (f64, f64),
    ta: (f64, f64),
    tb: (f64, f64),
}

impl Probe {
    /// At an end of `(0, δ)`: only the stretches' whole ranges of parameters.
    const WHOLE: Probe = Probe {
        f: (f64::NEG_INFINITY, f64::INFINITY),
        ta: (0.0, 1.0),
        tb: (0.0, 1.0),
    };

    fn positive(&self) -> bool {
        self.f.0 > 0.0
    }

    fn negative(&self) -> bool {
        self.f.1 < 0.0
    }

    fn middle(&self) -> f64 {
        0.5 * (self.f.0 + self.f.1)
    }
}

impl Joint {
    /// The stretches of the moved pieces `la` over `[s0, 1]` and `lb` over `[0, s1]`
    /// (cut further from the joint where the estimates fall short), if they hold the
    /// overlap: `a` starts before turning to `B`'s first tangent `ub`, `b` ends after
    /// `A`'s last `ua`, certainly.
    fn new(
        (la, s0): (&RationalBezier, f64),
        (lb, s1): (&RationalBezier, f64),
        (ua, ub): (Vec2, Vec2),
        delta: f64,
        (pa, pb): (&CurvePiece, &CurvePiece),
    ) -> Option<Joint> {
        let turn = |p: Vec2, q: Vec2| p.cross(q).atan2(p.dot(q));
        let (mut s0, mut s1) = (s0.clamp(0.0, 1.0), s1.clamp(0.0, 1.0));
        for _ in 0..4 {
            if !(s0 < 1.0 && s1 > 0.0) {
                return None;
            }
            let a = ConvexArc::new(la.sub(s0, 1.0), None, pa.source);
            let b = ConvexArc::new(lb.sub(0.0, s1), None, pb.source);
            let (ok_a, ok_b) = (a.turn_sign(ub, 0.0) == -1, b.turn_sign(ua, 1.0) == 1);
            if ok_a && ok_b {
                let (alpha, beta) = (
                    turn(ub, a.bez.end_tangent(false)),
                    turn(ub, b.bez.end_tangent(true)),
                );
                let at_j = |h: &[f64; 3]| h[0] == 0.0 && h[1] == 0.0;
                let meet = at_j(&a.bez.ctrl[a.bez.ctrl.len() - 1]) && at_j(&b.bez.ctrl[0]);
                return Some(Joint {
                    a,
                    b,
                    s0,
                    s1,
                    ub,
                    delta,
                    alpha,
                    beta,
                    meet,
                });
            }
            if !ok_a {
                s0 = (1.0 - 4.0 * (1.0 - s0)).max(0.0);
            }
            if !ok_b {
                s1 = (4.0 * s1).min(1.0);
            }
        }
        None
    }

    /// Where the stretches' tangents point along `ub` turned by `θ`, guessed from their
    /// ends' directions (the angle nearly affine in the parameter along a stretch).
    fn guesses(&self, theta: f64) -> (f64, f64) {
        (
            (theta - self.alpha) / (self.delta - self.alpha),
            theta / self.beta,
        )
    }

    /// `Δ` where the tangent is `ub` turned by `θ`, enclosed, for a `θ` between the
    /// directions of the probes `lo` and `hi`.
    fn probe(&self, theta: f64, lo: &Probe, hi: &Probe) -> Probe {
        let tau = rotated(self.ub, theta);
        let (ga, gb) = self.guesses(theta);
        let enough = 0.125 * BRACKET;
        let ta = self
            .a
            .tangent_bracket_from(tau, lo.ta.0, hi.ta.1, ga, BRACKET, enough);
        let tb = self
            .b
            .tangent_bracket_from(tau, lo.tb.0, hi.tb.1, gb, BRACKET, enough);
        let ha = self.a.support_range(tau, ta);
        let hb = self.b.support_range(tau, tb);
        let (l, h) = (ha.0 - hb.1, ha.1 - hb.0);
        let e = 2.0 * f64::EPSILON * l.abs().max(h.abs());
        Probe {
            f: (l - e, h + e),
            ta,
            tb,
        }
    }

    /// Where the bitangent at `θ` touches the two pieces, from the brackets of the probes
    /// around it (the stretches are the pieces over `[s0, 1]` and `[0, s1]`).
    fn cuts(&self, theta: f64, lo: &Probe, hi: &Probe) -> (f64, f64) {
        let tau = rotated(self.ub, theta);
        let (ga, gb) = self.guesses(theta);
        let sa = self.a.tangent_param(tau, lo.ta.0, hi.ta.1, ga);
        let sb = self.b.tangent_param(tau, lo.tb.0, hi.tb.1, gb);
        (self.s0 + (1.0 - self.s0) * sa, self.s1 * sb)
    }

    /// The root of `Δ` on `(0, δ)`, and the probes on either side of it: the bracket
    /// [`Joint::bracket_root`] closes, with an end of `(0, δ)` that no probe moved taking
    /// its sign from the proof, which holds where the stretches meet exactly at `J` (their
    /// end tangents are the pieces', each the direction of a control point rounded once
    /// relative to itself), and is probed otherwise.
    fn falling_root(&self) -> Option<(f64, Probe, Probe)> {
        let ((a, pa), (b, pb)) = self.bracket_root()?;
        let whole = Probe::WHOLE;
        if a == 0.0 && !(self.meet || self.probe(0.0, &whole, &whole).positive()) {
            return None;
        }
        if b == self.delta && !(self.meet || self.probe(b, &whole, &whole).negative()) {
            return None;
        }
        Some((0.5 * (a + b), pa, pb))
    }

    /// A bracket of the root of `Δ`, which falls through zero once on `(0, δ)` (positive
    /// at `0`, negative at `δ`: proved, and not probed): Illinois steps on the
    /// enclosures' middles, each accepted only on a certain sign (`Δ` is nearly linear
    /// there, `ρδ(δ/2 − θ)` for equal radii of curvature, so the first secant step lands
    /// next to the root, and a step kept away from the ends would be a bisection). Once a
    /// step lands within a quarter of [`ROOT_WIDTH`] of the root (its value below the
    /// secant's slope times that) or where rounding hides the sign, certain signs half a
    /// [`ROOT_WIDTH`] on either side close the bracket; a band of hidden signs wider than
    /// that is bisected to its edges from both sides and must be narrower than
    /// [`ANGLE_PRECISION`]. `None` where it is not.
    #[allow(clippy::type_complexity)]
    fn bracket_root(&self) -> Option<((f64, Probe), (f64, Probe))> {
        let delta = self.delta;
        // The ends' values from the proof's bounds, for the secant (their signs are
        // certain): `Δ(0) ≈ ρ_A δ²/2` and `Δ(δ) ≈ −ρ_B δ²/2`, `ρ` about the stretch's
        // length over its turning `3δ`; no probe is spent on them.
        let (mut a, mut b) = (0.0, delta);
        let reach = |p: &[f64; 3]| (p[0] / p[2]).hypot(p[1] / p[2]);
        let mut fa = reach(&self.a.bez.ctrl[0]) * delta / 6.0;
        let mut fb = -reach(&self.b.bez.ctrl[self.b.bez.ctrl.len() - 1]) * delta / 6.0;
        let (mut pa, mut pb) = (Probe::WHOLE, Probe::WHOLE);
        let mut side = 0i8;
        let h = 0.49 * ROOT_WIDTH;
        for _ in 0..100 {
            let w = b - a;
            if w <= ROOT_WIDTH {
                return Some(((a, pa), (b, pb)));
            }
            let mut m = if fa - fb > 0.0 {
                a + w * (fa / (fa - fb))
            } else {
                0.5 * (a + b)
            };
            if !(m > a && m < b) {
                m = 0.5 * (a + b);
            }
            let pm = self.probe(m, &pa, &pb);
            let slope = (fa - fb) / w;
            let hidden = !(pm.positive() || pm.negative());
            if pm.positive() {
                (a, pa, fa) = (m, pm, pm.middle());
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            } else if pm.negative() {
                (b, pb, fb) = (m, pm, pm.middle());
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            }
            if hidden || pm.middle().abs() <= 0.25 * slope * ROOT_WIDTH {
                if m - h > a {
                    let p = self.probe(m - h, &pa, &pm);
                    if p.positive() {
                        (a, pa) = (m - h, p);
                    }
                }
                if m + h < b {
                    let p = self.probe(m + h, &pm, &pb);
                    if p.negative() {
                        (b, pb) = (m + h, p);
                    }
                }
                if b - a <= ROOT_WIDTH {
                    return Some(((a, pa), (b, pb)));
                }
                if hidden {
                    // A band of hidden signs around `m`: bisection to its edges.
                    let l = self.narrow((a, pa), (m, pm), Probe::positive).0;
                    let r = self.narrow((m, pm), (b, pb), |p| !p.negative()).1;
                    return (r.0 - l.0 <= ANGLE_PRECISION).then_some((l, r));
                }
            }
        }
        (b - a <= ANGLE_PRECISION).then_some(((a, pa), (b, pb)))
    }

    /// Bisection of the directions between `lo` and `hi` to the boundary of a predicate
    /// that holds at `lo` and not at `hi`, down to [`ROOT_WIDTH`]: the last direction
    /// where it holds and the first where it does not, with their probes.
    #[allow(clippy::type_complexity)]
    fn narrow(
        &self,
        mut lo: (f64, Probe),
        mut hi: (f64, Probe),
        holds: impl Fn(&Probe) -> bool,
    ) -> ((f64, Probe), (f64, Probe)) {
        while hi.0 - lo.0 > ROOT_WIDTH {
            let c = 0.5 * (lo.0 + hi.0);
            if c <= lo.0 || c >= hi.0 {
                break;
            }
            let p = self.probe(c, &lo.1, &hi.1);
            if holds(&p) {
                lo = (c, p);
            } else {
                hi = (c, p);
            }
        }
        (lo, hi)
    }
}

/// The curve moved by `−j`: `X − j_x W` and `Y − j_y W`, each rounded once (a fused
/// multiply-add), so relative to its own size, and zero where the point is `j` with
/// `W = 1`.
fn moved(bez: &RationalBezier, j: Point) -> RationalBezier {
    RationalBezier {
        ctrl: bez
            .ctrl
            .iter()
            .map(|c| [(-j.x).mul_add(c[2], c[0]), (-j.y).mul_add(c[2], c[1]), c[2]])
            .collect(),
    }
}

/// `v` turned counterclockwise by `angle`.
fn rotated(v: Vec2, angle: f64) -> Vec2 {
    let (s, c) = angle.sin_cos();
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::piece::{Bend, ParamMap, Source};
    use crate::curve::ArcOrigin;
    use crate::geom::dir;

    fn piece(bez: RationalBezier) -> CurvePiece {
        CurvePiece {
            bez,
            circle: None,
            bend: Bend::Convex,
            source: Source {
                arc: 0,
                origin: ArcOrigin::new(0, false),
                map: ParamMap::Affine { s0: 0.0, s1: 1.0 },
            },
        }
    }

    /// A cubic on a circle of radius 1000 turning by `span`, ending at `J = (1000, 0)`
    /// with its tangent turned `turn/2` counterclockwise from the vertical, and its mirror
    /// image in the x axis run backwards: a joint that turns by `−turn` (reflex for a
    /// positive `turn`), whose bitangent is vertical, normal 0, by symmetry, exactly so for
    /// the doubles (a mirror image in an axis is exact).
    fn mirrored_joint(turn: f64, span: f64) -> (CurvePiece, CurvePiece) {
        let rho = 1000.0;
        let j = Point::new(1000.0, 0.0);
        let alpha = 0.5 * turn;
        let center = j - dir(alpha) * rho;
        let k = 4.0 / 3.0 * (span / 4.0).tan() * rho;
        let tangent = |a: f64| Vec2::new(-a.sin(), a.cos());
        let a0 = alpha - span;
        let p0 = center + dir(a0) * rho;
        let (p1, p2) = (p0 + tangent(a0) * k, j - tangent(alpha) * k);
        let m = |p: Point| Point::new(p.x, -p.y);
        (
            piece(RationalBezier::from_points(&[p0, p1, p2, j])),
            piece(RationalBezier::from_points(&[j, m(p2), m(p1), m(p0)])),
        )
    }

    #[test]
    fn a_symmetric_near_g1_joint_is_bridged_by_its_vertical_bitangent() {
        for delta in [1e-11, 1e-9, 3e-9, 1e-8, 1e-7, 1e-6, 1e-5, 9e-5] {
            let (a, b) = mirrored_joint(delta, 0.01);
            let bridge = near_g1_bridge(&a, &b).unwrap_or_else(|| panic!("δ {delta}: a bridge"));
            // The bitangent's normal is 0, to the root's certified width.
            assert!(
                bridge.at.abs() <= 1e-12,
                "δ {delta}: normal {:e}",
                bridge.at
            );
            // It touches the mirror images at mirror parameters.
            assert!(
                (bridge.ta + bridge.tb - 1.0).abs() <= 1e-9,
                "δ {delta}: {bridge:?}"
            );
            // It supports both pieces: no point of either beyond it.
            let u = dir(bridge.at);
            let top = a.bez.point(bridge.ta).to_vec2().dot(u);
            assert!((b.bez.point(bridge.tb).to_vec2().dot(u) - top).abs() <= 1e-10);
            for k in 0..=1000 {
                let t = k as f64 / 1000.0;
                for p in [a.bez.point(t), b.bez.point(t)] {
                    assert!(p.to_vec2().dot(u) <= top + 1e-10, "δ {delta}: t {t}");
                }
            }
        }
    }

    #[test]
    fn only_near_g1_reflex_joints_that_meet_exactly_are_bridged() {
        // Turning left, or back by more than NEAR_G1.
        for turn in [-1e-7, 2e-4] {
            let (a, b) = mirrored_joint(turn, 0.01);
            assert_eq!(near_g1_bridge(&a, &b), None, "turn {turn}");
        }
        // Back by more than half of a piece's own turning.
        let (a, b) = mirrored_joint(6e-5, 1e-4);
        assert_eq!(near_g1_bridge(&a, &b), None);
        // Ends a rounding error apart.
        let (a, mut b) = mirrored_joint(1e-7, 0.01);
        b.bez.ctrl[0][1] = 1e-12;
        assert_eq!(near_g1_bridge(&a, &b), None);
    }
}
