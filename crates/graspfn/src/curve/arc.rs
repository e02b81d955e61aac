//! The arcs that bound a part (paper §2.2, "Part Assumptions"), each over its parameter
//! `t ∈ [0, 1]`.
//!
//! Three representations cover every arc type of the part-file format:
//!
//! * [`Arc::Segment`], a straight segment;
//! * [`Arc::Bezier`], a rational Bézier curve in homogeneous control points
//!   `(w·x, w·y, w)`: the one representation of the file's `polynomial`, `rational` and
//!   `bezier` arcs (a power-basis polynomial converts to Bernstein form with one rounding
//!   per coefficient, `bernstein_from_power`);
//! * [`Arc::Circular`], a circular arc kept with its exact center and radius, so that
//!   ramps (constant diameter or radius) are recognised exactly; it converts to rational
//!   quadratic Bézier pieces where a Bézier form is needed.

use crate::geom::{dir, Point};

/// The largest degree of a Bézier or polynomial arc that graspfn accepts.
pub const MAX_DEGREE: usize = 10;

/// One arc of a boundary.
#[derive(Clone, Debug, PartialEq)]
pub enum Arc {
    /// A straight segment from `from` (t = 0) to `to` (t = 1).
    Segment {
        /// The start point.
        from: Point,
        /// The end point.
        to: Point,
    },
    /// A (rational) Bézier curve.
    Bezier(RationalBezier),
    /// A circular arc.
    Circular(CircularArc),
}

/// A rational Bézier curve of degree `n = ctrl.len() − 1` in homogeneous control points
/// `(w·x, w·y, w)`: `P(t) = Σ Bᵢⁿ(t)(wᵢxᵢ, wᵢyᵢ) / Σ Bᵢⁿ(t) wᵢ`.
#[derive(Clone, Debug, PartialEq)]
pub struct RationalBezier {
    /// Homogeneous control points.
    pub ctrl: Vec<[f64; 3]>,
}

/// A circular arc: center, radius, and the angles of its ends; it runs from `start` by
/// `sweep` radians (counterclockwise when `sweep > 0`, clockwise when reversed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircularArc {
    /// The center.
    pub center: Point,
    /// The radius, positive.
    pub radius: f64,
    /// Angle of the start point, radians.
    pub start: f64,
    /// Signed angular extent, radians, `0 < |sweep| ≤ 2π`.
    pub sweep: f64,
}

/// Where a loop's arc came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArcOrigin {
    /// Index of the arc (or polygon edge) in the file, in 32 bits: a part has at most
    /// two million arcs (the part's arc limit), and a 10⁶-gon's origins take 8 MB, not 16.
    index: u32,
    /// Whether the arc runs against the file's parameter.
    pub reversed: bool,
}

impl ArcOrigin {
    /// Arc `index` of the file (below the part's arc limit), run
    /// against its parameter if `reversed`.
    pub fn new(index: usize, reversed: bool) -> ArcOrigin {
        debug_assert!(index <= u32::MAX as usize);
        ArcOrigin {
            index: index.min(u32::MAX as usize) as u32,
            reversed,
        }
    }

    /// Index of the arc (or polygon edge) in the file.
    pub fn index(&self) -> usize {
        self.index as usize
    }

    /// The file's parameter of the loop arc's parameter `t`.
    pub fn file_param(&self, t: f64) -> f64 {
        if self.reversed {
            1.0 - t
        } else {
            t
        }
    }
}

impl Arc {
    /// Moves the start to `p` (an end within the join tolerance of its neighbour's):
    /// a segment's end point, a Bézier curve's first control point (weight kept); a
    /// circular arc is exact and stays.
    pub fn snap_start(&mut self, p: Point) {
        match self {
            Arc::Segment { from, .. } => *from = p,
            Arc::Bezier(b) => {
                if let Some(c) = b.ctrl.first_mut() {
                    *c = [p.x * c[2], p.y * c[2], c[2]];
                }
            }
            Arc::Circular(_) => {}
        }
    }

    /// Moves the end to `p`, as [`Arc::snap_start`] does the start.
    pub fn snap_end(&mut self, p: Point) {
        match self {
            Arc::Segment { to, .. } => *to = p,
            Arc::Bezier(b) => {
                if let Some(c) = b.ctrl.last_mut() {
                    *c = [p.x * c[2], p.y * c[2], c[2]];
                }
            }
            Arc::Circular(_) => {}
        }
    }

    /// The point at `t = 0`.
    pub fn start(&self) -> Point {
        match self {
            Arc::Segment { from, .. } => *from,
            Arc::Bezier(b) => b.point(0.0),
            Arc::Circular(c) => c.point(0.0),
        }
    }

    /// The point at `t = 1`.
    pub fn end(&self) -> Point {
        match self {
            Arc::Segment { to, .. } => *to,
            Arc::Bezier(b) => b.point(1.0),
            Arc::Circular(c) => c.point(1.0),
        }
    }

    /// The point at parameter `t`.
    pub fn point(&self, t: f64) -> Point {
        match self {
            Arc::Segment { from, to } => from.lerp(*to, t),
            Arc::Bezier(b) => b.point(t),
            Arc::Circular(c) => c.point(t),
        }
    }

    /// The same arc run the other way (`t ↦ 1 − t`).
    pub fn reversed(&self) -> Arc {
        match self {
            Arc::Segment { from, to } => Arc::Segment {
                from: *to,
                to: *from,
            },
            Arc::Bezier(b) => Arc::Bezier(b.reversed()),
            Arc::Circular(c) => Arc::Circular(c.reversed()),
        }
    }

    /// The name of the arc's type, as in the part-file format.
    pub fn type_name(&self) -> &'static str {
        match self {
            Arc::Segment { .. } => "segment",
            Arc::Bezier(_) => "bezier",
            Arc::Circular(_) => "circular_arc",
        }
    }

    /// Every number that defines the arc (for finiteness and range checks).
    pub fn coordinates(&self) -> Vec<f64> {
        match self {
            Arc::Segment { from, to } => vec![from.x, from.y, to.x, to.y],
            Arc::Bezier(b) => b.ctrl.iter().flatten().copied().collect(),
            Arc::Circular(c) => vec![c.center.x, c.center.y, c.radius, c.start, c.sweep],
        }
    }

    /// Points on the arc, `k + 1` of them at equal parameter steps (for sizes, pictures
    /// and tests; never used to find extrema).
    pub fn sample(&self, k: usize) -> Vec<Point> {
        let k = k.max(1);
        (0..=k).map(|i| self.point(i as f64 / k as f64)).collect()
    }
}

impl RationalBezier {
    /// A polynomial Bézier curve from its control points.
    pub fn from_points(points: &[Point]) -> Self {
        RationalBezier {
            ctrl: points.iter().map(|p| [p.x, p.y, 1.0]).collect(),
        }
    }

    /// The unit quarter circle from `(1, 0)` to `(0, 1)`, a rational quadratic (for
    /// tests of what only polynomial curves may take).
    #[cfg(test)]
    pub(crate) fn quarter_circle() -> Self {
        let w = std::f64::consts::FRAC_1_SQRT_2;
        let p = [
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        Self::from_weighted(&p, &[1.0, w, 1.0])
    }

    /// A rational Bézier curve from control points and weights.
    pub fn from_weighted(points: &[Point], weights: &[f64]) -> Self {
        RationalBezier {
            ctrl: points
                .iter()
                .zip(weights)
                .map(|(p, &w)| [w * p.x, w * p.y, w])
                .collect(),
        }
    }

    /// The curve `X(t) = Σaᵢtⁱ / Σwᵢtⁱ`, `Y(t) = Σbᵢtⁱ / Σwᵢtⁱ` given in the power basis,
    /// converted to Bernstein form of degree `max(len) − 1`.
    pub fn from_power(x: &[f64], y: &[f64], w: &[f64]) -> Self {
        let n = x.len().max(y.len()).max(w.len()).max(1) - 1;
        let bx = bernstein_from_power(x, n);
        let by = bernstein_from_power(y, n);
        let bw = bernstein_from_power(w, n);
        RationalBezier {
            ctrl: (0..=n).map(|i| [bx[i], by[i], bw[i]]).collect(),
        }
    }

    /// The degree.
    pub fn degree(&self) -> usize {
        self.ctrl.len().saturating_sub(1)
    }

    /// Homogeneous point at `t` by de Casteljau's algorithm (on a stack copy of the
    /// control points sized to the degree: the same operations in the same order for
    /// every degree, unrolled for the low ones).
    pub fn homogeneous(&self, t: f64) -> [f64; 3] {
        homogeneous_of(&self.ctrl, t)
    }

    /// The point at `t`.
    pub fn point(&self, t: f64) -> Point {
        point_of(&self.ctrl, t)
    }

    /// The curve run backwards.
    pub fn reversed(&self) -> Self {
        let mut ctrl = self.ctrl.clone();
        ctrl.reverse();
        RationalBezier { ctrl }
    }

    /// The weights (third homogeneous coordinates).
    pub fn weights(&self) -> impl Iterator<Item = f64> + '_ {
        self.ctrl.iter().map(|c| c[2])
    }
}

/// [`RationalBezier::homogeneous`] of the curve with control points `ctrl`.
pub fn homogeneous_of(ctrl: &[[f64; 3]], t: f64) -> [f64; 3] {
    fn fixed<const N: usize>(c: &[[f64; 3]], t: f64) -> [f64; 3] {
        let mut b: [[f64; 3]; N] = c.try_into().expect("N control points");
        de_casteljau(&mut b, t)
    }
    match ctrl.len() {
        2 => fixed::<2>(ctrl, t),
        3 => fixed::<3>(ctrl, t),
        4 => fixed::<4>(ctrl, t),
        5 => fixed::<5>(ctrl, t),
        6 => fixed::<6>(ctrl, t),
        n if n <= MAX_DEGREE + 1 => {
            let mut buf = [[0.0; 3]; MAX_DEGREE + 1];
            buf[..n].copy_from_slice(ctrl);
            de_casteljau(&mut buf[..n], t)
        }
        _ => de_casteljau(&mut ctrl.to_vec(), t),
    }
}

/// [`RationalBezier::point`] of the curve with control points `ctrl`.
pub fn point_of(ctrl: &[[f64; 3]], t: f64) -> Point {
    let [x, y, w] = homogeneous_of(ctrl, t);
    Point::new(x / w, y / w)
}

#[inline(always)]
fn de_casteljau(b: &mut [[f64; 3]], t: f64) -> [f64; 3] {
    let n = b.len();
    let s = 1.0 - t;
    for r in 1..n {
        for i in 0..n - r {
            let next = b[i + 1];
            for (x, y) in b[i].iter_mut().zip(next) {
                *x = s * *x + t * y;
            }
        }
    }
    b[0]
}

/// Bernstein coefficients of degree `n` of the polynomial `Σ aᵢ tⁱ` (`a.len() ≤ n + 1`):
/// `bⱼ = Σ_{i ≤ j} C(j, i) / C(n, i) · aᵢ`.
pub fn bernstein_from_power(a: &[f64], n: usize) -> Vec<f64> {
    (0..=n)
        .map(|j| {
            let mut s = 0.0;
            for (i, &ai) in a.iter().enumerate().take(j + 1) {
                s += binomial(j, i) / binomial(n, i) * ai;
            }
            s
        })
        .collect()
}

/// The binomial coefficient `C(n, k)` as a float (exact for the degrees used here).
pub fn binomial(n: usize, k: usize) -> f64 {
    if k > n {
        return 0.0;
    }
    let k = k.min(n - k);
    let mut r = 1.0;
    for i in 0..k {
        r = r * (n - i) as f64 / (i + 1) as f64;
    }
    r.round()
}

impl CircularArc {
    /// The point at parameter `t` (angle `start + t·sweep`).
    pub fn point(&self, t: f64) -> Point {
        self.center + self.radius * dir(self.start + t * self.sweep)
    }

    /// The arc run backwards.
    pub fn reversed(&self) -> Self {
        CircularArc {
            start: self.start + self.sweep,
            sweep: -self.sweep,
            ..*self
        }
    }

    /// Exact rational quadratic Bézier pieces, each spanning at most a quarter turn,
    /// in the arc's own direction: `P₀ = C + r·u(a)`, `P₂ = C + r·u(b)`, `P₁` where the
    /// end tangents meet, weight `cos((b − a)/2)` on `P₁`.
    pub fn to_beziers(&self) -> Vec<RationalBezier> {
        let k = ((self.sweep.abs() / std::f64::consts::FRAC_PI_2).ceil() as usize).max(1);
        let step = self.sweep / k as f64;
        (0..k)
            .map(|i| {
                let a = self.start + i as f64 * step;
                let half = 0.5 * step;
                let w = half.cos();
                let mid = a + half;
                let p0 = self.center + self.radius * dir(a);
                let p2 = self.center + self.radius * dir(a + step);
                let p1 = self.center + (self.radius / w) * dir(mid);
                RationalBezier::from_weighted(&[p0, p1, p2], &[1.0, w, 1.0])
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_to_bernstein_reproduces_the_flint_arc() {
        // X_p(u) = −3u + 3u² + u³, Y_p(u) = 9u + 3u² − 2u³ (paper §3.3).
        let b = RationalBezier::from_power(&[0.0, -3.0, 3.0, 1.0], &[0.0, 9.0, 3.0, -2.0], &[1.0]);
        for i in 0..=10 {
            let u = i as f64 / 10.0;
            let p = b.point(u);
            let x = -3.0 * u + 3.0 * u * u + u * u * u;
            let y = 9.0 * u + 3.0 * u * u - 2.0 * u * u * u;
            assert!((p.x - x).abs() < 1e-14 && (p.y - y).abs() < 1e-14);
        }
    }

    #[test]
    fn circular_pieces_lie_on_the_circle() {
        let c = CircularArc {
            center: Point::new(1.0, 2.0),
            radius: 3.0,
            start: 0.3,
            sweep: 4.0,
        };
        let pieces = c.to_beziers();
        assert_eq!(pieces.len(), 3);
        for p in &pieces {
            for i in 0..=8 {
                let q = p.point(i as f64 / 8.0);
                assert!(((q - c.center).hypot() - 3.0).abs() < 1e-13);
            }
        }
        assert!((pieces[0].point(0.0) - c.point(0.0)).hypot() < 1e-14);
        assert!((pieces[2].point(1.0) - c.point(1.0)).hypot() < 1e-13);
    }
}
