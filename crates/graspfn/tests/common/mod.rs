//! Independent oracles for the tests: a brute-force diameter and radius function over
//! all boundary points (no hull, no rotating calipers, no tolerance merging), its
//! extrema by dense sampling refined by bisection, and a simulation of squeezes and
//! push-grasps from many initial orientations.
#![allow(dead_code)]

pub mod chain;
pub mod class;
pub mod curves;
pub mod exact;

use graspfn::geom::{dir, dir_deriv, lift_into, wrap, Point, Vec2};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// A brute-force model of a part: every boundary point, and the center of mass.
pub struct Brute {
    pub pts: Vec<Point>,
    pub center: Point,
}

/// An extremum found by the oracle.
#[derive(Clone, Copy, Debug)]
pub struct OExt {
    /// Jaw direction θ in [0, period).
    pub angle: f64,
    pub max: bool,
    pub value: f64,
}

/// Sign runs of the derivative (jaw angles), as the oracle sees them.
#[derive(Clone, Debug)]
pub struct ORuns {
    pub period: f64,
    /// (start, sign), circular, adjacent signs differ.
    pub runs: Vec<(f64, i8)>,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Fun {
    Diameter,
    Radius,
}

impl Brute {
    pub fn new(pts: Vec<Point>, center: Point) -> Self {
        Brute { pts, center }
    }

    /// Index of the point farthest along u(φ) (the first of ties).
    pub fn argmax(&self, phi: f64) -> usize {
        let u = dir(phi);
        let mut best = 0;
        let mut bv = f64::NEG_INFINITY;
        for (i, p) in self.pts.iter().enumerate() {
            let v = p.to_vec2().dot(u);
            if v > bv {
                bv = v;
                best = i;
            }
        }
        best
    }

    pub fn h(&self, phi: f64) -> f64 {
        let u = dir(phi);
        self.pts
            .iter()
            .map(|p| p.to_vec2().dot(u))
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// d(θ) = max P·n − min P·n.
    pub fn d(&self, theta: f64) -> f64 {
        let phi = theta + FRAC_PI_2;
        self.h(phi) + self.h(phi + PI)
    }

    /// r(θ) = max (P − c)·n.
    pub fn r(&self, theta: f64) -> f64 {
        let phi = theta + FRAC_PI_2;
        self.h(phi) - self.center.to_vec2().dot(dir(phi))
    }

    fn key(&self, f: Fun, phi: f64) -> (usize, usize) {
        match f {
            Fun::Diameter => (self.argmax(phi), self.argmax(phi + PI)),
            Fun::Radius => (self.argmax(phi), usize::MAX),
        }
    }

    fn far(&self, f: Fun, k: (usize, usize)) -> Vec2 {
        match f {
            Fun::Diameter => self.pts[k.1].to_vec2(),
            Fun::Radius => self.center.to_vec2(),
        }
    }

    /// Normal angles where the support points change, found from `samples` equally
    /// spaced angles refined by bisection to 1e-13; with the constant-support intervals
    /// between them.
    pub fn support_intervals(&self, f: Fun, samples: usize) -> Vec<(f64, f64, (usize, usize))> {
        let period = match f {
            Fun::Diameter => PI,
            Fun::Radius => TAU,
        };
        let mut cuts: Vec<(f64, f64)> = Vec::new();
        let step = period / samples as f64;
        let mut ka = self.key(f, 0.0);
        for i in 0..samples {
            let a = i as f64 * step;
            let b = (i + 1) as f64 * step;
            let kb = self.key(f, b);
            self.refine(f, a, b, ka, kb, &mut cuts);
            ka = kb;
        }
        // Intervals between cuts.
        let mut out = Vec::new();
        let mut start = 0.0;
        for &(a, b) in &cuts {
            if a > start {
                let m = 0.5 * (start + a);
                out.push((start, a, self.key(f, m)));
            }
            start = b;
        }
        if start < period {
            let m = 0.5 * (start + period);
            out.push((start, period, self.key(f, m)));
        }
        out
    }

    fn refine(
        &self,
        f: Fun,
        a: f64,
        b: f64,
        ka: (usize, usize),
        kb: (usize, usize),
        cuts: &mut Vec<(f64, f64)>,
    ) {
        if ka == kb {
            return;
        }
        if b - a < 1e-13 {
            cuts.push((a, b));
            return;
        }
        let m = 0.5 * (a + b);
        let km = self.key(f, m);
        self.refine(f, a, m, ka, km, cuts);
        self.refine(f, m, b, km, kb, cuts);
    }

    /// The derivative's sign runs, in jaw angles.
    pub fn runs(&self, f: Fun, samples: usize) -> ORuns {
        let period = match f {
            Fun::Diameter => PI,
            Fun::Radius => TAU,
        };
        let mut runs: Vec<(f64, i8)> = Vec::new();
        let mut push = |s: f64, sign: i8| {
            if runs.last().map(|r| r.1) != Some(sign) {
                runs.push((s, sign));
            }
        };
        for (a, b, k) in self.support_intervals(f, samples) {
            let v = self.pts[k.0].to_vec2() - self.far(f, k);
            let mid = 0.5 * (a + b);
            let psi = lift_into(v.y.atan2(v.x), mid - PI, TAU);
            // A root within 1e-12 rad of a support change is at the change (rounding of
            // atan2 cannot place it on the right side).
            if psi > a + 1e-12 && psi < b - 1e-12 {
                push(a, 1);
                push(psi, -1);
            } else {
                push(a, if v.dot(dir_deriv(mid)) > 0.0 { 1 } else { -1 });
            }
        }
        if runs.len() > 1 && runs[0].1 == runs[runs.len() - 1].1 {
            runs.remove(0);
        }
        for r in &mut runs {
            r.0 -= FRAC_PI_2;
        }
        ORuns { period, runs }
    }

    /// Extrema from the runs.
    pub fn extrema(&self, f: Fun, samples: usize) -> Vec<OExt> {
        let r = self.runs(f, samples);
        let k = r.runs.len();
        let mut out: Vec<OExt> = (0..k)
            .map(|i| {
                let prev = r.runs[(i + k - 1) % k].1;
                let cur = r.runs[i].1;
                let angle = wrap(r.runs[i].0, r.period);
                OExt {
                    angle,
                    max: matches!((prev, cur), (1, -1) | (1, 0) | (0, -1)),
                    value: match f {
                        Fun::Diameter => self.d(angle),
                        Fun::Radius => self.r(angle),
                    },
                }
            })
            .collect();
        out.sort_by(|a, b| a.angle.total_cmp(&b.angle));
        out
    }

    /// ∫₀^π d(θ) dθ, exactly on each constant-support interval.
    pub fn diameter_integral(&self, samples: usize) -> f64 {
        self.support_intervals(Fun::Diameter, samples)
            .iter()
            .map(|&(a, b, k)| {
                let v = self.pts[k.0].to_vec2() - self.pts[k.1].to_vec2();
                // ∫ v·u(φ) dφ = v·(sin b − sin a, cos a − cos b)
                v.x * (b.sin() - a.sin()) + v.y * (a.cos() - b.cos())
            })
            .sum()
    }
}

impl ORuns {
    /// Where a part at jaw direction `theta` comes to rest, descending the potential:
    /// lifted, so that the result is within one period of `theta`.
    pub fn descend(&self, theta: f64) -> f64 {
        let k = self.runs.len();
        let start = self.runs[0].0;
        let x = lift_into(theta, start, self.period);
        let off = theta - x;
        let i = self.runs.partition_point(|r| r.0 <= x).saturating_sub(1);
        let end = if i + 1 < k {
            self.runs[i + 1].0
        } else {
            start + self.period
        };
        let to = match self.runs[i].1 {
            0 => x,
            s if s < 0 => end,
            _ => self.runs[i].0,
        };
        to + off
    }
}

/// Runs a plan (world gripper angles) from `count` initial world orientations; returns
/// the final world orientations.
pub fn simulate(squeeze: &ORuns, push: Option<&ORuns>, actions: &[f64], count: usize) -> Vec<f64> {
    (0..count)
        .map(|k| {
            let mut phi = k as f64 / count as f64 * TAU;
            for &a in actions {
                let theta = a - phi;
                let after = match push {
                    None => squeeze.descend(theta),
                    Some(p) => squeeze.descend(p.descend(theta)),
                };
                phi = a - after;
            }
            phi
        })
        .collect()
}

/// The largest circular distance between the angles modulo `t`.
pub fn spread(angles: &[f64], t: f64) -> f64 {
    let mut v: Vec<f64> = angles.iter().map(|&a| wrap(a, t)).collect();
    v.sort_by(f64::total_cmp);
    if v.len() < 2 {
        return 0.0;
    }
    let mut gap = v[0] + t - v[v.len() - 1];
    for w in v.windows(2) {
        gap = gap.max(w[1] - w[0]);
    }
    t - gap
}

/// A tiny deterministic generator for test shapes.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// A convex part: `n` points at random angles on an ellipse with axes 3 and 1 (the
/// scaling benchmark's parts, which include this file).
pub fn ellipse_polygon(n: usize, seed: u64) -> graspfn::Part {
    let mut r = Rng(seed.max(1));
    let mut t: Vec<f64> = (0..n).map(|_| r.next() * TAU).collect();
    t.sort_by(f64::total_cmp);
    t.dedup();
    let pts = t
        .iter()
        .map(|&a| Point::new(3.0 * a.cos(), a.sin()))
        .collect();
    graspfn::Part::new(
        "ellipse",
        None,
        graspfn::part::LoopInput::Polygon(pts),
        vec![],
        None,
    )
    .expect("valid polygon")
}

/// Random polygons: `family` 0 convex (on an ellipse), 1 star-shaped (non-convex),
/// 2 small integer coordinates (collinear points and parallel edges).
pub fn random_polygon(family: u8, n: usize, seed: u64) -> Vec<Point> {
    let mut r = Rng(seed.wrapping_mul(2685821657736338717).max(1));
    let scale = r.range(0.5, 50.0);
    let (cx, cy) = (r.range(-20.0, 20.0), r.range(-20.0, 20.0));
    match family {
        0 => {
            let (a, b) = (r.range(1.0, 3.0), r.range(0.3, 1.0));
            let rot = r.range(0.0, TAU);
            let mut t: Vec<f64> = (0..n).map(|_| r.range(0.0, TAU)).collect();
            t.sort_by(f64::total_cmp);
            t.dedup();
            t.iter()
                .map(|&t| {
                    let (x, y) = (a * t.cos(), b * t.sin());
                    let (s, c) = rot.sin_cos();
                    Point::new(cx + scale * (c * x - s * y), cy + scale * (s * x + c * y))
                })
                .collect()
        }
        1 => {
            // Gaps below π so that the polygon is star-shaped about its center.
            let mut gaps: Vec<f64> = (0..n).map(|_| r.range(0.2, 1.0)).collect();
            let total: f64 = gaps.iter().sum();
            for g in &mut gaps {
                *g *= TAU / total;
            }
            if gaps.iter().any(|&g| g >= 0.95 * PI) {
                gaps = vec![TAU / n as f64; n];
            }
            let mut a = r.range(0.0, TAU);
            gaps.iter()
                .map(|&g| {
                    a += g;
                    let rad = r.range(0.3, 1.0);
                    Point::new(cx + scale * rad * a.cos(), cy + scale * rad * a.sin())
                })
                .collect()
        }
        _ => {
            // Integer points sorted by angle about a fractional center: star-shaped.
            let m = n.min(40);
            let g = 6.0 + (m as f64).sqrt() * 2.0;
            let center = (g / 2.0 + 0.123, g / 2.0 + 0.377);
            let mut pts: Vec<Point> = (0..m)
                .map(|_| Point::new(r.range(0.0, g).floor(), r.range(0.0, g).floor()))
                .collect();
            pts.sort_by(|p, q| {
                let ap = (p.y - center.1).atan2(p.x - center.0);
                let aq = (q.y - center.1).atan2(q.x - center.0);
                ap.total_cmp(&aq).then(
                    (p.x - center.0)
                        .hypot(p.y - center.1)
                        .total_cmp(&(q.x - center.0).hypot(q.y - center.1)),
                )
            });
            pts.dedup();
            pts
        }
    }
}

/// Rotates points about the origin.
pub fn rotate(pts: &[Point], beta: f64) -> Vec<Point> {
    let (s, c) = beta.sin_cos();
    pts.iter()
        .map(|p| Point::new(c * p.x - s * p.y, s * p.x + c * p.y))
        .collect()
}

/// The circular distance between two angles modulo `period`.
pub fn angle_dist(a: f64, b: f64, period: f64) -> f64 {
    let d = wrap(a - b, period);
    d.min(period - d)
}
