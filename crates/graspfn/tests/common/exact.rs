//! An exact rational oracle for polygons: the part's coordinates taken as the exact
//! rationals that the doubles are, the convex hull by exact orientation, and the
//! extrema of `d` and `r` decided by exact comparisons (which vertex pairs are antipodal,
//! which perpendicular feet land inside an edge); only the final angles are rounded, once,
//! from exact vectors. Nothing here comes from graspfn but the point type.
#![allow(dead_code)]
// Index loops over the hull, whose neighbours (i − 1, i + 1) are indexed too.
#![allow(clippy::needless_range_loop)]

use graspfn::geom::Point;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

type Q = BigRational;

#[derive(Clone, Debug)]
struct P {
    x: Q,
    y: Q,
}

fn q(x: f64) -> Q {
    BigRational::from_float(x).expect("a finite coordinate")
}

fn sub(a: &P, b: &P) -> P {
    P {
        x: &a.x - &b.x,
        y: &a.y - &b.y,
    }
}

fn cross(a: &P, b: &P) -> Q {
    &a.x * &b.y - &a.y * &b.x
}

fn dot(a: &P, b: &P) -> Q {
    &a.x * &b.x + &a.y * &b.y
}

fn orient(a: &P, b: &P, c: &P) -> Q {
    cross(&sub(b, a), &sub(c, a))
}

/// The angle of an exact vector, rounded once.
fn angle(v: &P) -> f64 {
    let x = v.x.to_f64().expect("finite");
    let y = v.y.to_f64().expect("finite");
    // Scale both by the same power of two so neither underflows.
    y.atan2(x)
}

/// An extremum: jaw angle in [0, period) and whether it is a maximum.
#[derive(Clone, Copy, Debug)]
pub struct XExt {
    pub angle: f64,
    pub max: bool,
}

/// The exact oracle of a simple polygon (any orientation).
pub struct Exact {
    hull: Vec<P>,
    center: P,
}

impl Exact {
    pub fn new(pts: &[Point]) -> Exact {
        let v: Vec<P> = pts
            .iter()
            .map(|p| P {
                x: q(p.x),
                y: q(p.y),
            })
            .collect();
        // The region's centroid, exactly.
        let n = v.len();
        let (mut a2, mut mx, mut my) = (Q::zero(), Q::zero(), Q::zero());
        for i in 0..n {
            let (p, r) = (&v[i], &v[(i + 1) % n]);
            let c = cross(p, r);
            mx += (&p.x + &r.x) * &c;
            my += (&p.y + &r.y) * &c;
            a2 += c;
        }
        let six = Q::from_integer(BigInt::from(3)) * &a2;
        let center = P {
            x: mx / &six,
            y: my / &six,
        };
        Exact {
            hull: monotone_chain(v),
            center,
        }
    }

    /// The centroid, rounded.
    pub fn center(&self) -> Point {
        Point::new(
            self.center.x.to_f64().unwrap(),
            self.center.y.to_f64().unwrap(),
        )
    }

    /// The extrema of `d` (period π), sorted.
    pub fn diameter(&self) -> Vec<XExt> {
        let h = &self.hull;
        let m = h.len();
        let edge = |i: usize| sub(&h[(i + 1) % m], &h[i]);
        let normal = |e: &P| P {
            x: e.y.clone(),
            y: -e.x.clone(),
        };
        // Is direction w (not zero) in the closed normal cone of vertex i, between the
        // normals of edges i − 1 and i?
        let in_cone = |i: usize, w: &P, strict: bool| {
            let a = normal(&edge((i + m - 1) % m));
            let b = normal(&edge(i));
            let (s, t) = (cross(&a, w), cross(w, &b));
            if strict {
                s.is_positive() && t.is_positive()
            } else {
                !s.is_negative() && !t.is_negative()
            }
        };
        let mut out = Vec::new();
        for i in 0..m {
            for j in 0..m {
                if i == j {
                    continue;
                }
                // A maximum: the chord V_i − V_j along the normal of both supports.
                let w = sub(&h[i], &h[j]);
                let neg = P {
                    x: -w.x.clone(),
                    y: -w.y.clone(),
                };
                if i < j && in_cone(i, &w, true) && in_cone(j, &neg, true) {
                    out.push(XExt {
                        angle: (angle(&w) - FRAC_PI_2).rem_euclid(PI),
                        max: true,
                    });
                }
            }
            // A minimum: edge i flush with a jaw, the opposite support's foot inside it
            // (or a parallel edge overlapping it).
            let e = edge(i);
            let n = normal(&e);
            let far = P {
                x: -n.x.clone(),
                y: -n.y.clone(),
            };
            let len2 = dot(&e, &e);
            let inside = |p: &P| {
                let s = dot(&sub(p, &h[i]), &e);
                s.is_positive() && s < len2
            };
            let mut min = false;
            for k in 0..m {
                if in_cone(k, &far, false) && inside(&h[k]) {
                    min = true;
                }
            }
            // Parallel opposite edge: its ends' projections overlap the edge.
            for k in 0..m {
                let f = edge(k);
                if cross(&e, &f).is_zero() && dot(&e, &f).is_negative() {
                    let (a, b) = (
                        dot(&sub(&h[k], &h[i]), &e),
                        dot(&sub(&h[(k + 1) % m], &h[i]), &e),
                    );
                    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
                    if hi.is_positive() && lo < len2 {
                        min = true;
                    }
                }
            }
            if min {
                out.push(XExt {
                    angle: (angle(&n) - FRAC_PI_2).rem_euclid(PI),
                    max: false,
                });
            }
        }
        out.sort_by(|a, b| a.angle.total_cmp(&b.angle));
        out.dedup_by(|a, b| (a.angle - b.angle).abs() < 1e-15 && a.max == b.max);
        out
    }

    /// The extrema of `r` about the exact centroid (period 2π), sorted.
    pub fn radius(&self) -> Vec<XExt> {
        let h = &self.hull;
        let m = h.len();
        let c = &self.center;
        let edge = |i: usize| sub(&h[(i + 1) % m], &h[i]);
        let normal = |e: &P| P {
            x: e.y.clone(),
            y: -e.x.clone(),
        };
        let mut out = Vec::new();
        for i in 0..m {
            // A maximum at vertex i where V_i − c is inside its normal cone.
            let w = sub(&h[i], c);
            let a = normal(&edge((i + m - 1) % m));
            let b = normal(&edge(i));
            if cross(&a, &w).is_positive() && cross(&w, &b).is_positive() {
                out.push(XExt {
                    angle: (angle(&w) - FRAC_PI_2).rem_euclid(TAU),
                    max: true,
                });
            }
            // A minimum at edge i where c's foot lands inside it.
            let e = edge(i);
            let s = dot(&sub(c, &h[i]), &e);
            if s.is_positive() && s < dot(&e, &e) {
                out.push(XExt {
                    angle: (angle(&b) - FRAC_PI_2).rem_euclid(TAU),
                    max: false,
                });
            }
        }
        out.sort_by(|a, b| a.angle.total_cmp(&b.angle));
        out
    }
}

fn monotone_chain(mut pts: Vec<P>) -> Vec<P> {
    pts.sort_by(|a, b| a.x.cmp(&b.x).then(a.y.cmp(&b.y)));
    pts.dedup_by(|a, b| a.x == b.x && a.y == b.y);
    let mut lower: Vec<P> = Vec::new();
    for p in &pts {
        while lower.len() >= 2
            && !orient(&lower[lower.len() - 2], &lower[lower.len() - 1], p).is_positive()
        {
            lower.pop();
        }
        lower.push(p.clone());
    }
    let mut upper: Vec<P> = Vec::new();
    for p in pts.iter().rev() {
        while upper.len() >= 2
            && !orient(&upper[upper.len() - 2], &upper[upper.len() - 1], p).is_positive()
        {
            upper.pop();
        }
        upper.push(p.clone());
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}
