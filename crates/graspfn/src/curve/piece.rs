//! Boundary pieces: every arc of a loop cut into *small* pieces (paper §2.2: no two
//! points with parallel tangents), each straight, convex or concave.
//!
//! A Bézier arc is cut where its tangent is horizontal or vertical (roots of the
//! hodograph's components) and where its curvature changes sign (roots of the curvature
//! polynomial), all found by certified Bernstein root isolation. Each piece then turns
//! through less than a quarter turn, monotonically, with a curvature of one sign:
//! positive (convex, bulging out of the counterclockwise boundary), negative (concave)
//! or zero (a straight piece, kept as a segment). A circular arc becomes exact rational
//! quadratic pieces of at most a quarter turn that remember their circle, so that
//! ramps are recognised exactly.
//!
//! Each piece remembers where it came from, so that contact points are reported in the
//! file's own arcs and parameters.

use crate::curve::arc::{point_of, Arc, ArcOrigin, RationalBezier, MAX_DEGREE};
use crate::curve::bernstein::{
    certainly_no_sign_change, derivative_into, error_bound, eval_coefficients, mul_into, Bernstein,
    Roots,
};
use crate::error::PartError;
use crate::geom::{Point, Vec2};

/// A circle: center and radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Center.
    pub center: Point,
    /// Radius.
    pub radius: f64,
}

/// Where a piece came from: the loop's arc, its origin in the file, and how the
/// piece's parameter maps to the loop arc's parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Source {
    /// Index of the arc in its loop.
    pub arc: usize,
    /// The arc's place in the file.
    pub origin: ArcOrigin,
    /// The loop arc's parameter at the piece's start and end (the piece's parameter maps
    /// affinely), or the angular map of a circular arc.
    pub map: ParamMap,
}

/// How a piece's parameter maps to its loop arc's parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamMap {
    /// `s = s0 + (s1 − s0)·t`.
    Affine {
        /// Loop-arc parameter at the piece's start.
        s0: f64,
        /// At its end.
        s1: f64,
    },
    /// A circular loop arc: the parameter of a point is its angle about the center,
    /// from `start`, over `sweep`.
    Angle {
        /// Center of the arc.
        center: Point,
        /// Start angle of the loop arc.
        start: f64,
        /// Signed sweep of the loop arc.
        sweep: f64,
    },
}

impl Source {
    /// The source of the piece's part over its parameters `[a, b]`, reparametrised to
    /// `[0, 1]` (a circular loop arc's angular map is the same for every part).
    pub fn over(&self, a: f64, b: f64) -> Source {
        match self.map {
            ParamMap::Affine { s0, s1 } => Source {
                map: ParamMap::Affine {
                    s0: s0 + (s1 - s0) * a,
                    s1: s0 + (s1 - s0) * b,
                },
                ..*self
            },
            ParamMap::Angle { .. } => *self,
        }
    }

    /// The file's parameter for the piece's parameter `t` at point `p`.
    pub fn file_param(&self, t: f64, p: Point) -> f64 {
        let s = match self.map {
            ParamMap::Affine { s0, s1 } => s0 + (s1 - s0) * t,
            ParamMap::Angle {
                center,
                start,
                sweep,
            } => {
                let a = (p - center).atan2();
                let d = if sweep >= 0.0 {
                    crate::geom::wrap(a - start, crate::geom::TURN)
                } else {
                    -crate::geom::wrap(start - a, crate::geom::TURN)
                };
                (d / sweep).clamp(0.0, 1.0)
            }
        };
        self.origin.file_param(s)
    }
}

/// Which way a curved piece bends, seen along the counterclockwise boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bend {
    /// Turning left: bulging outwards; it may lie on the convex hull.
    Convex,
    /// Turning right: it never lies on the convex hull.
    Concave,
}

/// A small curved piece.
#[derive(Clone, Debug, PartialEq)]
pub struct CurvePiece {
    /// The curve, positive weights, parameter along the boundary.
    pub bez: RationalBezier,
    /// The circle it lies on, when known exactly.
    pub circle: Option<Circle>,
    /// Convex or concave.
    pub bend: Bend,
    /// Where it came from.
    pub source: Source,
}

/// A piece of the boundary.
#[derive(Clone, Debug, PartialEq)]
pub enum Piece {
    /// A straight piece.
    Segment {
        /// Start.
        from: Point,
        /// End.
        to: Point,
        /// Where it came from.
        source: Source,
    },
    /// A small curved piece.
    Curve(CurvePiece),
}

impl Piece {
    /// Start point.
    pub fn start(&self) -> Point {
        match self {
            Piece::Segment { from, .. } => *from,
            Piece::Curve(c) => c.bez.point(0.0),
        }
    }

    /// End point.
    pub fn end(&self) -> Point {
        match self {
            Piece::Segment { to, .. } => *to,
            Piece::Curve(c) => c.bez.point(1.0),
        }
    }

    /// Tangent direction at the start.
    pub fn start_tangent(&self) -> Vec2 {
        match self {
            Piece::Segment { from, to, .. } => *to - *from,
            Piece::Curve(c) => c.bez.end_tangent(false),
        }
    }

    /// Tangent direction at the end.
    pub fn end_tangent(&self) -> Vec2 {
        match self {
            Piece::Segment { from, to, .. } => *to - *from,
            Piece::Curve(c) => c.bez.end_tangent(true),
        }
    }
}

/// A rational Bézier arc with positive weights: negates the homogeneous coordinates of a
/// curve whose weights are all negative, and cuts it where a weight is not positive.
/// Errors where the denominator vanishes on `[0, 1]`.
///
/// The pieces' weights are normalised ([`RationalBezier::normalized`]): every later error
/// bound is taken from control points of the size of the curve, whatever the file's scale
/// of its weights.
pub fn positive_weights(b: &RationalBezier) -> Result<Vec<(RationalBezier, f64, f64)>, String> {
    if b.weights().all(|w| w > 0.0) {
        // What the general path below returns for positive weights, without its copies.
        return Ok(vec![(b.normalized(), 0.0, 1.0)]);
    }
    let mut b = b.normalized();
    // Negated homogeneous coordinates are the same curve: make W positive at the start
    // (every later test is on W's sign pattern, which this only flips).
    if b.ctrl[0][2] < 0.0 {
        for c in &mut b.ctrl {
            for v in c.iter_mut() {
                *v = -*v;
            }
        }
    }
    let w = Bernstein::new(b.weights().collect());
    if w.c.iter().all(|&x| x > 0.0) {
        return Ok(vec![(b, 0.0, 1.0)]);
    }
    let eps = error_bound(w.max_abs(), w.degree());
    let (w0, w1) = (w.c[0], w.c[w.c.len() - 1]);
    match w.roots(eps) {
        Roots::Zero => return Err("the weights are all zero".into()),
        Roots::Some(r) if !r.is_empty() => {
            return Err(format!(
                "the denominator (weight function) vanishes at t ≈ {:.6}",
                r[0]
            ))
        }
        _ => {}
    }
    if w0.abs() <= eps || w1.abs() <= eps || (w0 > 0.0) != (w1 > 0.0) {
        return Err("the denominator (weight function) vanishes at an end".into());
    }
    // W > 0 on [0, 1]: subdivision makes every Bernstein coefficient positive.
    let mut out = Vec::new();
    let mut stack = vec![(b, 0.0, 1.0, 0u32)];
    while let Some((c, a, z, depth)) = stack.pop() {
        if c.weights().all(|x| x > 0.0) || depth > 40 {
            out.push((c, a, z));
        } else {
            let (l, r) = c.split(0.5);
            let m = 0.5 * (a + z);
            stack.push((r, m, z, depth + 1));
            stack.push((l, a, m, depth + 1));
        }
    }
    Ok(out)
}

/// The curve moved so that its start is the origin, with the sizes that bound the
/// rounding of its hodograph and curvature polynomials: derivatives are differences of
/// control points, so their rounding is relative to where the curve is (`g`, the size of
/// its coordinates before the move) while their size is the curve's own (`s`). A tiny
/// arc far from the origin (one of 10⁵ arcs of a curve) has derivatives of its own
/// size, far below that of its coordinates.
///
/// The weights are first normalised ([`RationalBezier::normalized`]), so that weights
/// given unnormalised (all 100, say, or all 1e-3) neither inflate the bounds above the
/// polynomials' own size nor shrink them below rounding.
fn local_frame(b: &RationalBezier) -> (RationalBezier, Sizes) {
    let xy = |c: &RationalBezier| {
        c.ctrl
            .iter()
            .map(|h| h[0].abs().max(h[1].abs()))
            .fold(0.0, f64::max)
    };
    let mut local = b.normalized();
    let g = xy(&local);
    // `translated(−p₀)`, in place.
    let v = -local.point(0.0).to_vec2();
    for c in &mut local.ctrl {
        *c = [c[0] + v.x * c[2], c[1] + v.y * c[2], c[2]];
    }
    let sizes = Sizes {
        s: xy(&local),
        g,
        w: local.ctrl.iter().map(|h| h[2].abs()).fold(0.0, f64::max),
        n: local.degree() as f64 + 1.0,
    };
    (local, sizes)
}

/// Sizes of a curve in its local frame (see [`local_frame`]).
struct Sizes {
    s: f64,
    g: f64,
    w: f64,
    n: f64,
}

impl Sizes {
    /// Error bound of the hodograph's coefficients: `w²·n·(g + s)` ulps, generously.
    fn hodograph(&self) -> f64 {
        64.0 * f64::EPSILON * self.w * self.w * self.n * (self.g + self.s)
    }

    /// Error bound of the curvature polynomial's: `w³·n³·(g + s)·s` ulps, generously.
    fn curvature(&self) -> f64 {
        64.0 * f64::EPSILON * self.w.powi(3) * self.n.powi(3) * (self.g + self.s) * self.s
    }
}

/// The parameters in `(0, 1)` where a Bézier piece must be cut: where the tangent crosses
/// the horizontal or the vertical, and where the curvature changes sign. Only sign
/// changes count: where two control points coincide the hodograph vanishes at the end
/// and the curvature has a double root there, which bends nothing (cutting there made a
/// piece of 1e-11 of the part's size).
#[cfg(test)]
fn cut_parameters(b: &RationalBezier) -> Vec<f64> {
    cuts_and_bend(b).0
}

/// [`cut_parameters`], and [`bend_sign`] of the whole curve from the same curvature
/// polynomial (the bend of the one piece of a curve without cuts).
fn cuts_and_bend(b: &RationalBezier) -> (Vec<f64>, i8) {
    polynomial_cuts_and_bend(b).unwrap_or_else(|| general_cuts_and_bend(b))
}

/// [`cuts_and_bend`] of any curve, with the polynomials of [`RationalBezier`].
fn general_cuts_and_bend(b: &RationalBezier) -> (Vec<f64>, i8) {
    let (b, sz) = local_frame(b);
    let [nx, ny] = b.hodograph();
    let k = b.curvature_polynomial();
    let (eh, ek) = (sz.hodograph(), sz.curvature());
    let mut cuts = Vec::new();
    for (p, eps) in [(&nx, eh), (&ny, eh), (&k, ek)] {
        cuts.extend(p.sign_changes(eps));
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    cuts.retain(|&t| t > 1e-12 && t < 1.0 - 1e-12);
    (cuts, curvature_sign(&k.c, ek))
}

/// Coefficients of a polynomial of up to [`SMALL`] of them, on the stack.
const SMALL: usize = 2 * MAX_DEGREE;

/// [`cuts_and_bend`] of a polynomial curve of degree 2 to [`MAX_DEGREE`] without the
/// heap: [`local_frame`], the hodograph and the curvature polynomial in arrays, by the
/// same operations in the same order as [`RationalBezier::hodograph`] and
/// [`RationalBezier::curvature_polynomial`] (the same numbers), and root isolation only
/// for a polynomial whose signs do not already rule out a sign change. `None` for any
/// other curve.
fn polynomial_cuts_and_bend(b: &RationalBezier) -> Option<(Vec<f64>, i8)> {
    let n = b.ctrl.len();
    if !(3..=MAX_DEGREE + 1).contains(&n) {
        return None;
    }
    let xy = |c: &[[f64; 3]]| {
        c.iter()
            .map(|h| h[0].abs().max(h[1].abs()))
            .fold(0.0, f64::max)
    };
    let mut buf = [[0.0; 3]; MAX_DEGREE + 1];
    let local = &mut buf[..n];
    local.copy_from_slice(&b.ctrl);
    if let Some((h1, h2)) = b.normalization() {
        for c in local.iter_mut() {
            *c = [c[0] * h1 * h2, c[1] * h1 * h2, c[2] * h1 * h2];
        }
    }
    let w = local[0][2];
    if local.iter().any(|c| c[2] != w) {
        return None;
    }
    let g = xy(local);
    let v = -point_of(local, 0.0).to_vec2();
    for c in local.iter_mut() {
        *c = [c[0] + v.x * c[2], c[1] + v.y * c[2], c[2]];
    }
    let sz = Sizes {
        s: xy(local),
        g,
        w: local.iter().map(|h| h[2].abs()).fold(0.0, f64::max),
        n: n as f64,
    };
    let (eh, ek) = (sz.hodograph(), sz.curvature());
    // The hodograph `x.derivative().scale(w)` and `(X'Y'' − Y'X'')·sign(w)`.
    let d = (n - 1) as f64;
    let mut nx = [0.0; SMALL];
    let mut ny = [0.0; SMALL];
    for i in 0..n - 1 {
        nx[i] = d * (local[i + 1][0] - local[i][0]) * w;
        ny[i] = d * (local[i + 1][1] - local[i][1]) * w;
    }
    let (mut x, mut y) = ([0.0; SMALL], [0.0; SMALL]);
    for (i, c) in local.iter().enumerate() {
        x[i] = c[0];
        y[i] = c[1];
    }
    let (mut x1, mut y1, mut x2, mut y2) = ([0.0; SMALL], [0.0; SMALL], [0.0; SMALL], [0.0; SMALL]);
    let l1 = derivative_into(&x[..n], &mut x1);
    derivative_into(&y[..n], &mut y1);
    let l2 = derivative_into(&x1[..l1], &mut x2);
    derivative_into(&y1[..l1], &mut y2);
    let (mut a, mut c) = ([0.0; SMALL], [0.0; SMALL]);
    mul_into(&x1[..l1], &y2[..l2], &mut a);
    mul_into(&y1[..l1], &x2[..l2], &mut c);
    let lk = l1 + l2 - 1;
    let sign = w.signum();
    let mut k = [0.0; SMALL];
    for i in 0..lk {
        k[i] = (a[i] - c[i]) * sign;
    }
    let mut cuts = Vec::new();
    for (p, eps) in [(&nx[..n - 1], eh), (&ny[..n - 1], eh), (&k[..lk], ek)] {
        if !certainly_no_sign_change(p, eps) {
            cuts.extend(Bernstein::new(p.to_vec()).sign_changes(eps));
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    cuts.retain(|&t| t > 1e-12 && t < 1.0 - 1e-12);
    Some((cuts, curvature_sign(&k[..lk], ek)))
}

/// The sign of the curvature over a piece: +1, −1, or 0 for a straight piece.
fn bend_sign(b: &RationalBezier) -> i8 {
    let (b, sz) = local_frame(b);
    curvature_sign(&b.curvature_polynomial().c, sz.curvature())
}

/// The sign of a piece's curvature polynomial, coefficients `k` (to within `eps`).
fn curvature_sign(k: &[f64], eps: f64) -> i8 {
    if k.iter().all(|x| x.abs() <= eps) {
        return 0;
    }
    let m = eval_coefficients(k, 0.5);
    if m.abs() > eps {
        return if m > 0.0 { 1 } else { -1 };
    }
    // The midpoint is a root of a piece without sign change: take the larger coefficient.
    let big = k
        .iter()
        .copied()
        .max_by(|a, b| a.abs().total_cmp(&b.abs()))
        .unwrap_or(0.0);
    if big > 0.0 {
        1
    } else {
        -1
    }
}

/// Pushes a Bézier piece of curvature sign `bend`: a curve, or where straight a segment
/// (none where its ends coincide).
fn push_curve(out: &mut Vec<Piece>, sub: RationalBezier, bend: i8, source: Source) {
    match bend {
        0 => {
            let (p, q) = (sub.point(0.0), sub.point(1.0));
            if p != q {
                out.push(Piece::Segment {
                    from: p,
                    to: q,
                    source,
                })
            }
        }
        s => out.push(Piece::Curve(CurvePiece {
            bez: sub,
            circle: None,
            bend: if s > 0 { Bend::Convex } else { Bend::Concave },
            source,
        })),
    }
}

/// The pieces of a validated loop: its arcs, joined end to end, and where each came from
/// in the file (`prefix` names the loop in errors: `boundary`, `holes[1]`).
pub fn pieces_of_arcs(
    arcs: &[Arc],
    origins: &[ArcOrigin],
    prefix: &str,
) -> Result<Vec<Piece>, PartError> {
    let mut out = Vec::with_capacity(arcs.len());
    for (i, a) in arcs.iter().enumerate() {
        let origin = origins[i];
        match a {
            Arc::Segment { from, to } => out.push(Piece::Segment {
                from: *from,
                to: *to,
                source: Source {
                    arc: i,
                    origin,
                    map: ParamMap::Affine { s0: 0.0, s1: 1.0 },
                },
            }),
            Arc::Circular(c) => {
                let circle = Circle {
                    center: c.center,
                    radius: c.radius,
                };
                let map = ParamMap::Angle {
                    center: c.center,
                    start: c.start,
                    sweep: c.sweep,
                };
                let bend = if c.sweep > 0.0 {
                    Bend::Convex
                } else {
                    Bend::Concave
                };
                for bez in c.to_beziers() {
                    out.push(Piece::Curve(CurvePiece {
                        bez,
                        circle: Some(circle),
                        bend,
                        source: Source {
                            arc: i,
                            origin,
                            map,
                        },
                    }));
                }
            }
            Arc::Bezier(b) => {
                let place = || format!("{prefix} arc {}", origin.index());
                let parts = positive_weights(b).map_err(|m| PartError::new(place(), m))?;
                for (pb, a0, a1) in parts {
                    let source = |t0: f64, t1: f64| Source {
                        arc: i,
                        origin,
                        map: ParamMap::Affine {
                            s0: a0 + (a1 - a0) * t0,
                            s1: a0 + (a1 - a0) * t1,
                        },
                    };
                    let (cuts, whole_bend) = cuts_and_bend(&pb);
                    if cuts.is_empty() {
                        // The one piece is the curve itself (`sub(0, 1)` is a copy), whose
                        // bend is known: moved, not copied and redone.
                        push_curve(&mut out, pb, whole_bend, source(0.0, 1.0));
                        continue;
                    }
                    let mut ts = Vec::with_capacity(cuts.len() + 2);
                    ts.push(0.0);
                    ts.extend(cuts);
                    ts.push(1.0);
                    for w in ts.windows(2) {
                        let sub = pb.sub(w[0], w[1]);
                        let bend = bend_sign(&sub);
                        push_curve(&mut out, sub, bend, source(w[0], w[1]));
                    }
                }
            }
        }
    }
    // Snap consecutive pieces' ends together exactly (they meet within the join
    // tolerance already).
    let n = out.len();
    for i in 0..n {
        let end = out[i].end();
        let next = (i + 1) % n;
        if let Piece::Segment { from, .. } = &mut out[next] {
            *from = end;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_s_curve_is_cut_at_its_inflection() {
        // A cubic S: turning right (concave), then left (convex).
        let b = RationalBezier::from_points(&[
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, -1.0),
            Point::new(3.0, 0.0),
        ]);
        let cuts = cut_parameters(&b);
        assert!(cuts.iter().any(|&t| (t - 0.5).abs() < 1e-12), "{cuts:?}");
        let (l, r) = b.split(0.5);
        assert_eq!(bend_sign(&l), -1);
        assert_eq!(bend_sign(&r), 1);
    }

    /// The heap-free polynomial path finds the same cuts and bends, to the bit, as the
    /// general one: S-curves, loops, cusps, straight and far-off cubics, quadratics and
    /// quintics, with weights 1 and not 1.
    #[test]
    fn the_polynomial_path_agrees_with_the_general_one() {
        let shapes: Vec<Vec<(f64, f64)>> = vec![
            vec![(0.0, 0.0), (1.0, 1.0), (2.0, -1.0), (3.0, 0.0)],
            vec![(0.0, 0.0), (5.0, 4.0), (-1.0, 4.0), (4.0, 0.0)],
            vec![(0.0, 0.0), (2.0, 2.0), (0.0, 2.0), (2.0, 0.0)],
            vec![(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (3.0, 3.0)],
            vec![(0.0, 0.0), (0.0, 0.0), (1.0, 1.0), (2.0, 0.0)],
            vec![
                (1050.0, 0.0),
                (1050.0, 0.022),
                (1049.999999, 0.044),
                (1049.999997, 0.066),
            ],
            vec![(0.0, 0.0), (1.0, 2.0), (3.0, 0.0)],
            vec![
                (0.0, 0.0),
                (1.0, 3.0),
                (2.0, -3.0),
                (3.0, 3.0),
                (4.0, -3.0),
                (5.0, 0.0),
            ],
        ];
        let mut cut = 0;
        for pts in &shapes {
            for w in [1.0, 3.0, 1e-3, -2.0] {
                let p: Vec<Point> = pts.iter().map(|&(x, y)| Point::new(x, y)).collect();
                let b = RationalBezier::from_weighted(&p, &vec![w; p.len()]);
                let fast = polynomial_cuts_and_bend(&b).expect("a polynomial curve");
                assert_eq!(fast, general_cuts_and_bend(&b), "{pts:?}, w {w}");
                cut += fast.0.len();
            }
        }
        assert!(cut > 8, "{cut} cuts: the curves must be cut somewhere");
        let quarter = RationalBezier::quarter_circle();
        assert!(polynomial_cuts_and_bend(&quarter).is_none());
    }

    #[test]
    fn a_straight_cubic_is_a_segment_and_negative_weights_are_turned() {
        let b = RationalBezier::from_points(&[
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 2.0),
            Point::new(3.0, 3.0),
        ]);
        assert_eq!(bend_sign(&b), 0);
        let neg = RationalBezier {
            ctrl: vec![[-1.0, 0.0, -1.0], [-1.0, -1.0, -0.5], [0.0, -1.0, -1.0]],
        };
        let p = positive_weights(&neg).unwrap();
        assert!(p[0].0.weights().all(|w| w > 0.0));
        let bad = RationalBezier {
            ctrl: vec![[0.0, 0.0, 1.0], [1.0, 1.0, -3.0], [2.0, 0.0, 1.0]],
        };
        assert!(positive_weights(&bad).is_err());
    }

    #[test]
    fn pieces_of_a_circle_remember_it() {
        let part = crate::read::json::parse_part(
            r#"{"boundary": [{"type": "circular_arc", "center": [1, 2], "radius": 3, "start_deg": 0, "end_deg": 360}]}"#,
        )
        .expect("a circle is a part");
        let ps = pieces_of_arcs(&part.outline.arcs, &part.outline.origin, "boundary").unwrap();
        assert_eq!(ps.len(), 4);
    }
}
