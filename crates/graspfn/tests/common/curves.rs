//! Curved test parts and a brute-force oracle for them, independent of the library: the
//! curves are evaluated here (own de Casteljau), the support function is the maximum over
//! dense samples of every arc refined by bisection on the tangent condition, and the
//! extrema of `d` and `r` are the sign changes of `d'` found on a fine grid of angles and
//! refined by bisection.
#![allow(dead_code)]

use super::Rng;
use graspfn::geom::{Point, Vec2};
use serde_json::{json, Value};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// A test curve over `t ∈ [0, 1]`.
#[derive(Clone, Debug)]
pub enum TCurve {
    /// A straight segment.
    Seg(Point, Point),
    /// A rational Bézier curve (weights all 1 for a polynomial one).
    Bez(Vec<Point>, Vec<f64>),
    /// A circular arc: center, radius, start angle, signed sweep (radians).
    Circle(Point, f64, f64, f64),
}

impl TCurve {
    /// Point and derivative at `t`.
    pub fn eval(&self, t: f64) -> (Point, Vec2) {
        match self {
            TCurve::Seg(a, b) => (a.lerp(*b, t), *b - *a),
            TCurve::Circle(c, r, a0, sw) => {
                let a = a0 + sw * t;
                (
                    Point::new(c.x + r * a.cos(), c.y + r * a.sin()),
                    Vec2::new(-r * sw * a.sin(), r * sw * a.cos()),
                )
            }
            TCurve::Bez(p, w) => {
                // Homogeneous de Casteljau, keeping the last two levels for H'.
                let n = p.len();
                let mut h: Vec<[f64; 3]> = p
                    .iter()
                    .zip(w)
                    .map(|(q, &wi)| [wi * q.x, wi * q.y, wi])
                    .collect();
                let s = 1.0 - t;
                for r in 1..n - 1 {
                    for i in 0..n - r {
                        let next = h[i + 1];
                        for (x, y) in h[i].iter_mut().zip(next) {
                            *x = s * *x + t * y;
                        }
                    }
                }
                let d = (n - 1) as f64;
                let hd: Vec<f64> = (0..3).map(|k| d * (h[1][k] - h[0][k])).collect();
                let hv: Vec<f64> = (0..3).map(|k| s * h[0][k] + t * h[1][k]).collect();
                let pt = Point::new(hv[0] / hv[2], hv[1] / hv[2]);
                let w2 = hv[2] * hv[2];
                let der = Vec2::new(
                    (hd[0] * hv[2] - hv[0] * hd[2]) / w2,
                    (hd[1] * hv[2] - hv[1] * hd[2]) / w2,
                );
                (pt, der)
            }
        }
    }

    pub fn point(&self, t: f64) -> Point {
        self.eval(t).0
    }

    /// The part-file JSON of the arc.
    pub fn to_json(&self) -> Value {
        match self {
            TCurve::Seg(a, b) => json!({"type": "segment", "from": [a.x, a.y], "to": [b.x, b.y]}),
            TCurve::Bez(p, w) => {
                let pts: Vec<[f64; 2]> = p.iter().map(|q| [q.x, q.y]).collect();
                if w.iter().all(|&x| x == 1.0) {
                    json!({"type": "bezier", "points": pts})
                } else {
                    json!({"type": "bezier", "points": pts, "weights": w})
                }
            }
            TCurve::Circle(c, r, a0, sw) => {
                // The file's circular arcs run counterclockwise: a clockwise arc is
                // written from its other end.
                let (s, e) = if *sw >= 0.0 {
                    (*a0, a0 + sw)
                } else {
                    (a0 + sw, *a0)
                };
                json!({"type": "circular_arc", "center": [c.x, c.y], "radius": r,
                       "start_deg": s.to_degrees(), "end_deg": e.to_degrees()})
            }
        }
    }
}

/// A part made of test curves (in boundary order, counterclockwise or not).
#[derive(Clone, Debug)]
pub struct TPart {
    pub curves: Vec<TCurve>,
}

impl TPart {
    pub fn to_json(&self) -> String {
        json!({"name": "random curved", "boundary": self.curves.iter().map(TCurve::to_json).collect::<Vec<_>>()})
            .to_string()
    }

    /// The part mirrored in the y axis.
    pub fn mirrored(&self) -> TPart {
        let m = |p: &Point| Point::new(-p.x, p.y);
        TPart {
            curves: self
                .curves
                .iter()
                .map(|c| match c {
                    TCurve::Seg(a, b) => TCurve::Seg(m(a), m(b)),
                    TCurve::Bez(p, w) => TCurve::Bez(p.iter().map(m).collect(), w.clone()),
                    TCurve::Circle(c0, r, a0, sw) => TCurve::Circle(m(c0), *r, PI - a0, -sw),
                })
                .collect(),
        }
    }

    /// Dense points of the boundary (for centroids and lengths).
    pub fn polyline(&self, per_curve: usize) -> Vec<Point> {
        let mut out = Vec::new();
        for c in &self.curves {
            for k in 0..per_curve {
                out.push(c.point(k as f64 / per_curve as f64));
            }
        }
        out
    }
}

/// The area centroid of a closed polyline by the shoelace formula (about its first point,
/// so that offsets do not cost digits).
pub fn polyline_centroid(pts: &[Point]) -> Point {
    let n = pts.len();
    let o = pts[0];
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let p: Vec2 = pts[i] - o;
        let q: Vec2 = pts[(i + 1) % n] - o;
        let c = p.x * q.y - q.x * p.y;
        a += c;
        cx += (p.x + q.x) * c;
        cy += (p.y + q.y) * c;
    }
    Point::new(o.x + cx / (3.0 * a), o.y + cy / (3.0 * a))
}

/// Outward bulge of an edge `a → b`: the kind and a signed height (positive: out of a
/// counterclockwise polygon, i.e. to the right of `a → b`).
fn bulge_edge(a: Point, b: Point, kind: u8, h: f64, w: f64) -> TCurve {
    let ab = b - a;
    let l = ab.hypot();
    let right = Vec2::new(ab.y, -ab.x) / l;
    match kind {
        0 => TCurve::Seg(a, b),
        1 => {
            // Cubic with its inner control points pushed by h.
            let p1 = a + ab / 3.0 + right * h;
            let p2 = a + ab * (2.0 / 3.0) + right * h;
            TCurve::Bez(vec![a, p1, p2, b], vec![1.0; 4])
        }
        2 => {
            // Rational quadratic with apex pushed by h and weight w.
            let p1 = a + ab * 0.5 + right * h;
            TCurve::Bez(vec![a, p1, b], vec![1.0, w, 1.0])
        }
        _ => {
            // A circular arc through a and b with sagitta |h| on the side of h.
            let s = h.abs().max(1e-3 * l);
            let r = (l * l / 4.0 + s * s) / (2.0 * s);
            let mid = a + ab * 0.5;
            // Center on the other side from the bulge.
            let side = if h >= 0.0 { -1.0 } else { 1.0 };
            let c = mid + right * (side * (r - s));
            let aa = (a - c).y.atan2((a - c).x);
            let ba = (b - c).y.atan2((b - c).x);
            // The short way from a to b through the bulge.
            let mut sw = ba - aa;
            while sw > PI {
                sw -= TAU;
            }
            while sw < -PI {
                sw += TAU;
            }
            TCurve::Circle(c, r, aa, sw)
        }
    }
}

/// Random curved parts. `convex`: a convex polygon on an ellipse with every edge bulged
/// outward within its corners' turns (so the part stays convex); otherwise a star-shaped
/// polygon whose edges bulge in or out.
pub fn random_curved_part(convex: bool, n: usize, seed: u64) -> TPart {
    let mut r = Rng(seed.wrapping_mul(0x9E3779B97F4A7C15).max(1));
    let n = n.max(3);
    let scale = r.range(1.0, 20.0);
    let (cx, cy) = (r.range(-10.0, 10.0), r.range(-10.0, 10.0));
    let mut ang: Vec<f64> = (0..n).map(|_| r.range(0.0, TAU)).collect();
    ang.sort_by(f64::total_cmp);
    // Keep gaps below π/2 so that corners exist everywhere.
    for (i, a) in ang.iter_mut().enumerate() {
        *a = *a * 0.7 + 0.3 * i as f64 / n as f64 * TAU;
    }
    ang.sort_by(f64::total_cmp);
    let (ea, eb) = (r.range(1.0, 2.0), r.range(0.5, 1.0));
    let pts: Vec<Point> = ang
        .iter()
        .map(|&t| {
            let rad = if convex { 1.0 } else { r.range(0.55, 1.0) };
            Point::new(
                cx + scale * rad * ea * t.cos(),
                cy + scale * rad * eb * t.sin(),
            )
        })
        .collect();
    let turn = |i: usize| -> f64 {
        let a = pts[(i + n - 1) % n];
        let b = pts[i];
        let c = pts[(i + 1) % n];
        let (u, v) = (b - a, c - b);
        u.cross(v).atan2(u.dot(v)).abs()
    };
    let curves = (0..n)
        .map(|i| {
            let a = pts[i];
            let b = pts[(i + 1) % n];
            let l = (b - a).hypot();
            let kind = (r.next() * 4.0) as u8;
            let w = r.range(0.5, 2.0);
            // The end tangents must turn by less than the corners do.
            let room = 0.45 * turn(i).min(turn((i + 1) % n));
            let max_angle = if convex { room } else { 0.6 };
            let frac = r.range(0.1, 1.0);
            let ang = max_angle * frac;
            let h = match kind {
                1 => (l / 3.0) * ang.tan(),
                2 => (l / 2.0) * ang.tan(),
                _ => {
                    // Sagitta of a circular arc whose half-angle is `ang`.
                    let r0 = l / (2.0 * ang.sin().max(1e-6));
                    r0 * (1.0 - ang.cos())
                }
            };
            let sign = if convex || r.next() < 0.6 { 1.0 } else { -1.0 };
            bulge_edge(a, b, kind, sign * h, w)
        })
        .collect();
    TPart { curves }
}

/// The brute-force oracle of a curved part.
pub struct BruteCurves {
    pub curves: Vec<TCurve>,
    pub center: Point,
    samples: Vec<Vec<(f64, Point)>>,
    size: f64,
}

impl BruteCurves {
    pub fn new(curves: Vec<TCurve>, center: Point, per_curve: usize) -> Self {
        let samples: Vec<Vec<(f64, Point)>> = curves
            .iter()
            .map(|c| {
                (0..=per_curve)
                    .map(|k| {
                        let t = k as f64 / per_curve as f64;
                        (t, c.point(t))
                    })
                    .collect()
            })
            .collect();
        let all: Vec<Point> = samples
            .iter()
            .flatten()
            .map(|s: &(f64, Point)| s.1)
            .collect();
        let (lo, hi) = graspfn::geom::bounding_box(all);
        let size = (hi - lo).hypot();
        BruteCurves {
            curves,
            center,
            samples,
            size,
        }
    }

    /// The support point in direction `u(phi)`: on every curve its best sample, refined
    /// by bisection on `P'(t)·u = 0` between its neighbours where that bracket holds a
    /// maximum; then the best of all curves.
    pub fn support(&self, phi: f64) -> Point {
        let u = Vec2::new(phi.cos(), phi.sin());
        // Each curve's best sample; only curves whose best sample is near the overall
        // best can hold the maximum (samples are far denser than that margin).
        let best: Vec<(usize, f64)> = self
            .samples
            .iter()
            .map(|s| {
                s.iter()
                    .enumerate()
                    .map(|(i, (_, p))| (i, p.to_vec2().dot(u)))
                    .max_by(|a, b| a.1.total_cmp(&b.1))
                    .expect("samples")
            })
            .collect();
        let top = best.iter().map(|b| b.1).fold(f64::NEG_INFINITY, f64::max);
        let margin = 1e-2 * self.size;
        let mut cand: Vec<Point> = Vec::with_capacity(3 * self.curves.len());
        for ((c, s), &(k, v)) in self.curves.iter().zip(&self.samples).zip(&best) {
            if v < top - margin {
                continue;
            }
            // The best sample stands for the curve's maximum only where no bracket beside
            // it holds one: a refined maximum ties with a sample near it to rounding where
            // the support is flat, and the sample's place along the tangent, up to a
            // sample's spacing off, would spoil the slope.
            let mut refined = false;
            let g = |t: f64| c.eval(t).1.dot(u);
            for (lo, hi) in [(k.saturating_sub(1), k), (k, (k + 1).min(s.len() - 1))] {
                let (mut a, mut b) = (s[lo].0, s[hi].0);
                if a >= b {
                    continue;
                }
                // A maximum of P·u: P'·u goes from positive to negative.
                if g(a) > 0.0 && g(b) < 0.0 {
                    for _ in 0..64 {
                        let m = 0.5 * (a + b);
                        if m <= a || m >= b {
                            break;
                        }
                        if g(m) > 0.0 {
                            a = m;
                        } else {
                            b = m;
                        }
                    }
                    cand.push(c.point(0.5 * (a + b)));
                    refined = true;
                }
            }
            if !refined {
                cand.push(s[k].1);
            }
        }
        cand.into_iter()
            .max_by(|p, q| p.to_vec2().dot(u).total_cmp(&q.to_vec2().dot(u)))
            .expect("a candidate")
    }

    pub fn h(&self, phi: f64) -> f64 {
        self.support(phi)
            .to_vec2()
            .dot(Vec2::new(phi.cos(), phi.sin()))
    }

    pub fn d(&self, theta: f64) -> f64 {
        let phi = theta + FRAC_PI_2;
        self.h(phi) + self.h(phi + PI)
    }

    pub fn r(&self, theta: f64) -> f64 {
        let phi = theta + FRAC_PI_2;
        self.h(phi) - self.center.to_vec2().dot(Vec2::new(phi.cos(), phi.sin()))
    }

    /// `d'(θ)` (or `r'`): `(A − B)·u'(φ)`.
    pub fn slope(&self, radius: bool, theta: f64) -> f64 {
        let phi = theta + FRAC_PI_2;
        let a = self.support(phi);
        let b = if radius {
            self.center
        } else {
            self.support(phi + PI)
        };
        (a - b).dot(Vec2::new(-phi.sin(), phi.cos()))
    }

    /// Extrema `(θ, is_max)` of `d` (or `r`) from sign changes of the slope on a grid
    /// of `steps` angles, each refined by bisection.
    pub fn extrema(&self, radius: bool, steps: usize) -> Vec<(f64, bool)> {
        let period = if radius { TAU } else { PI };
        let h = period / steps as f64;
        let sign = |x: f64| x > 0.0;
        let mut out = Vec::new();
        let mut prev = self.slope(radius, 0.0);
        for i in 1..=steps {
            let t = i as f64 * h;
            let cur = self.slope(radius, t);
            if sign(prev) != sign(cur) {
                let (mut a, mut b) = (t - h, t);
                let sa = sign(prev);
                for _ in 0..80 {
                    let m = 0.5 * (a + b);
                    if sign(self.slope(radius, m)) == sa {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                out.push((0.5 * (a + b) % period, sa));
            }
            prev = cur;
        }
        out
    }
}

/// A closed curve `c(t)` (point and derivative), `t ∈ [0, 2π)`, as `n` Hermite cubic
/// Bézier arcs.
pub fn hermite_loop(n: usize, c: impl Fn(f64) -> (Point, Vec2)) -> graspfn::Part {
    use graspfn::curve::{Arc, RationalBezier};
    use graspfn::part::LoopInput;
    let h = TAU / n as f64;
    let arcs = (0..n)
        .map(|i| {
            let (p0, d0) = c(i as f64 * h);
            let (p3, d3) = c((i + 1) as f64 * h);
            Arc::Bezier(RationalBezier::from_points(&[
                p0,
                p0 + d0 * (h / 3.0),
                p3 - d3 * (h / 3.0),
                p3,
            ]))
        })
        .collect();
    graspfn::Part::new("curve", None, LoopInput::Arcs(arcs), vec![], None).expect("valid curve")
}

/// The five-petal flower `r = 1 + 0.3 cos 5t`: its point and derivative at `t`.
pub fn flower_curve(t: f64) -> (Point, Vec2) {
    let r = 1.0 + 0.3 * (5.0 * t).cos();
    let dr = -1.5 * (5.0 * t).sin();
    (
        Point::new(r * t.cos(), r * t.sin()),
        Vec2::new(dr * t.cos() - r * t.sin(), dr * t.sin() + r * t.cos()),
    )
}

/// The flower as `n` Hermite cubic arcs: smooth, not convex, with the symmetry of the
/// regular pentagon.
pub fn flower(n: usize) -> graspfn::Part {
    hermite_loop(n, flower_curve)
}

/// The three-lobed curve `r = 1000 (1 + 0.05 cos 3t)` of issue 15: its point and
/// derivative at `t`. Convex, smooth, with the symmetry of the equilateral triangle.
pub fn lobes_curve(t: f64) -> (Point, Vec2) {
    let r = 1000.0 * (1.0 + 0.05 * (3.0 * t).cos());
    let dr = -150.0 * (3.0 * t).sin();
    (
        Point::new(r * t.cos(), r * t.sin()),
        Vec2::new(dr * t.cos() - r * t.sin(), dr * t.sin() + r * t.cos()),
    )
}

/// The three-lobed curve as `n` tangent-continuous Hermite cubic arcs, each arc's last
/// point the next one's first (the same double, the loop closed exactly too), and every
/// coordinate written to `digits` decimals where given, as a drawing program writes them
/// (through its decimal text, as a file carries it): kinks of about `10⁻ᵈⁱᵍⁱᵗˢ` over the
/// control arm's length at every joint, half of them turning right. The joints are at
/// `t = (i + ½)·2π/n`: for even `n` none sits where an extremum's contact does (a kink
/// there is a vertex whose normals hold the extremum, and splits it into a minimum, a
/// maximum and a minimum within the kink's width, as the rounded part really has).
pub fn lobes(n: usize, digits: Option<usize>) -> TPart {
    let h = TAU / n as f64;
    let write = |p: Point| match digits {
        Some(d) => {
            let w = |v: f64| format!("{v:.d$}").parse::<f64>().expect("a number");
            Point::new(w(p.x), w(p.y))
        }
        None => p,
    };
    let at = |i: usize| lobes_curve(((i % n) as f64 + 0.5) * h);
    TPart {
        curves: (0..n)
            .map(|i| {
                let ((p0, d0), (p3, d3)) = (at(i), at(i + 1));
                let points = [p0, p0 + d0 * (h / 3.0), p3 - d3 * (h / 3.0), p3];
                TCurve::Bez(points.map(write).to_vec(), vec![1.0; 4])
            })
            .collect(),
    }
}

/// The validated part of a part made of Bézier test curves.
pub fn bezier_part(tp: &TPart) -> graspfn::Part {
    use graspfn::curve::{Arc, RationalBezier};
    use graspfn::part::LoopInput;
    let arcs = tp
        .curves
        .iter()
        .map(|c| match c {
            TCurve::Bez(p, w) => Arc::Bezier(RationalBezier::from_weighted(p, w)),
            other => panic!("not a Bézier curve: {other:?}"),
        })
        .collect();
    graspfn::Part::new("curve", None, LoopInput::Arcs(arcs), vec![], None).expect("valid curve")
}
