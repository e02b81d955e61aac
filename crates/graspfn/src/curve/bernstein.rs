//! Polynomials in Bernstein form on `[0, 1]`, and certified isolation of their real
//! roots by Bernstein subdivision with Descartes' rule of signs.
//!
//! A polynomial `p(t) = Σ cᵢ Bᵢⁿ(t)` lies within the convex hull of its coefficients,
//! and the number of its roots in `(0, 1)` is at most the number `V` of sign changes of
//! `c₀ … cₙ`, and of the same parity (Descartes' rule in the Bernstein basis). So
//! `V = 0` proves that there is no root and `V = 1` that there is exactly one; otherwise
//! de Casteljau's algorithm splits the interval in two and both halves are examined.
//!
//! Coefficients carry an absolute error bound `eps`, which the caller derives from the
//! sizes of the terms that produced them: a coefficient within `eps` of zero has no
//! trusted sign, so it never proves anything and the interval is split further. An
//! interval narrower than [`MIN_WIDTH`] that still cannot be decided is reported as a
//! root (a cluster of roots closer together than floating point can separate). A
//! polynomial whose every coefficient is within `eps` of zero is reported as
//! identically zero: that is how ramps (a circle centered at a vertex) are recognised.

/// Intervals narrower than this are not split further.
pub const MIN_WIDTH: f64 = 1e-14;

/// A polynomial in Bernstein form of degree `c.len() − 1` on `[0, 1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Bernstein {
    /// The Bernstein coefficients.
    pub c: Vec<f64>,
}

/// The outcome of root isolation.
#[derive(Clone, Debug, PartialEq)]
pub enum Roots {
    /// Identically zero within the error bound.
    Zero,
    /// The roots in the open interval, increasing (clusters reported once).
    Some(Vec<f64>),
}

impl Bernstein {
    /// A polynomial from its coefficients.
    pub fn new(c: Vec<f64>) -> Self {
        Bernstein { c }
    }

    /// The constant polynomial.
    pub fn constant(x: f64) -> Self {
        Bernstein { c: vec![x] }
    }

    /// The degree.
    pub fn degree(&self) -> usize {
        self.c.len().saturating_sub(1)
    }

    /// `p(t)` by de Casteljau's algorithm ([`eval_coefficients`]).
    pub fn eval(&self, t: f64) -> f64 {
        eval_coefficients(&self.c, t)
    }

    /// The two halves at `t`, each reparametrised to `[0, 1]`.
    pub fn split(&self, t: f64) -> (Bernstein, Bernstein) {
        let n = self.c.len();
        let mut left = vec![0.0; n];
        let mut right = vec![0.0; n];
        split_coefficients(&mut self.c.clone(), t, &mut left, &mut right);
        (Bernstein { c: left }, Bernstein { c: right })
    }

    /// The polynomial on `[a, b] ⊂ [0, 1]`, reparametrised to `[0, 1]`.
    pub fn restrict(&self, a: f64, b: f64) -> Bernstein {
        if a <= 0.0 && b >= 1.0 {
            return self.clone();
        }
        let (left, _) = if b < 1.0 {
            self.split(b)
        } else {
            (self.clone(), self.clone())
        };
        if a <= 0.0 {
            return left;
        }
        let r = if b > 0.0 { a / b } else { 0.0 };
        left.split(r).1
    }

    /// The derivative, of degree `n − 1` ([`derivative_into`]).
    pub fn derivative(&self) -> Bernstein {
        let mut c = vec![0.0; self.degree().max(1)];
        derivative_into(&self.c, &mut c);
        Bernstein { c }
    }

    /// The same polynomial in degree `self.degree() + k`.
    pub fn elevate(&self, k: usize) -> Bernstein {
        let mut p = self.clone();
        for _ in 0..k {
            let n = p.degree();
            let mut c = Vec::with_capacity(n + 2);
            c.push(p.c[0]);
            for i in 1..=n {
                let a = i as f64 / (n + 1) as f64;
                c.push(a * p.c[i - 1] + (1.0 - a) * p.c[i]);
            }
            c.push(p.c[n]);
            p = Bernstein { c };
        }
        p
    }

    /// The product: `cₖ = Σ_{i+j=k} C(m,i) C(n,j) / C(m+n,k) · aᵢ bⱼ`.
    pub fn mul(&self, other: &Bernstein) -> Bernstein {
        let mut c = vec![0.0; self.degree() + other.degree() + 1];
        mul_into(&self.c, &other.c, &mut c);
        Bernstein { c }
    }

    /// `self + other` (raising the lower degree).
    pub fn add(&self, other: &Bernstein) -> Bernstein {
        if self.c.len() == other.c.len() {
            return Bernstein {
                c: self.c.iter().zip(&other.c).map(|(x, y)| x + y).collect(),
            };
        }
        let (a, b) = same_degree(self, other);
        Bernstein {
            c: a.c.iter().zip(&b.c).map(|(x, y)| x + y).collect(),
        }
    }

    /// `self − other`.
    pub fn sub(&self, other: &Bernstein) -> Bernstein {
        if self.c.len() == other.c.len() {
            return Bernstein {
                c: self.c.iter().zip(&other.c).map(|(x, y)| x - y).collect(),
            };
        }
        let (a, b) = same_degree(self, other);
        Bernstein {
            c: a.c.iter().zip(&b.c).map(|(x, y)| x - y).collect(),
        }
    }

    /// `x · self`.
    pub fn scale(&self, x: f64) -> Bernstein {
        Bernstein {
            c: self.c.iter().map(|v| v * x).collect(),
        }
    }

    /// `x · self`, in place.
    pub fn scaled(mut self, x: f64) -> Bernstein {
        for v in &mut self.c {
            *v *= x;
        }
        self
    }

    /// The largest coefficient magnitude: a bound on `|p|` over `[0, 1]`.
    pub fn max_abs(&self) -> f64 {
        self.c.iter().fold(0.0, |m, x| m.max(x.abs()))
    }

    /// The range `[min cᵢ, max cᵢ]`, which holds `p([0, 1])`.
    pub fn range(&self) -> (f64, f64) {
        self.c
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                (lo.min(x), hi.max(x))
            })
    }

    /// The real roots in `(0, 1)`, certified as described in the module notes.
    /// `eps` bounds the absolute error of the coefficients.
    pub fn roots(&self, eps: f64) -> Roots {
        if self.c.iter().all(|x| x.abs() <= eps) {
            return Roots::Zero;
        }
        // No coefficient near zero and no sign change: no root, proved at once (what
        // `isolate` finds first, without its lists).
        if variations(&self.c, eps) == Some(0) {
            return Roots::Some(Vec::new());
        }
        let mut found = Found::default();
        isolate(&self.c, 0.0, 1.0, eps, 0, &mut found);
        // Clusters: stretches where the polynomial is zero to within its error, merged
        // when they touch, one root each.
        found.clusters.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut merged: Vec<(f64, f64)> = Vec::new();
        for (a, b) in found.clusters {
            match merged.last_mut() {
                Some(last) if a <= last.1 + 2.0 * MIN_WIDTH => last.1 = last.1.max(b),
                _ => merged.push((a, b)),
            }
        }
        let mut all = found.roots;
        all.extend(merged.iter().map(|(a, b)| 0.5 * (a + b)));
        all.sort_by(f64::total_cmp);
        all.dedup_by(|a, b| (*a - *b).abs() <= 16.0 * MIN_WIDTH);
        // Roots with the polynomial zero to within its error between them are one
        // cluster: floating point cannot tell them apart.
        let mut out: Vec<f64> = Vec::with_capacity(all.len());
        let mut first = f64::NAN;
        for r in all {
            match out.last_mut() {
                Some(last) if self.eval(0.5 * (*last + r)).abs() <= eps => {
                    *last = 0.5 * (first + r);
                }
                _ => {
                    first = r;
                    out.push(r);
                }
            }
        }
        out.retain(|&t| t > 0.0 && t < 1.0);
        Roots::Some(out)
    }
}

impl Bernstein {
    /// The roots in `(0, 1)` where the polynomial changes sign, certified: the
    /// polynomial, its coefficients known to within `eps`, has opposite signs beyond its
    /// error on either side of each root returned. A root of even multiplicity, or a
    /// cluster of roots that leaves the sign as it was (a double root of the curvature
    /// where two control points coincide, say), is not a sign change and is not returned.
    pub fn sign_changes(&self, eps: f64) -> Vec<f64> {
        let Roots::Some(roots) = self.roots(eps) else {
            return Vec::new();
        };
        // What an evaluation may be off by: the coefficients' error, and de Casteljau's
        // rounding (each level a convex combination).
        let err = eps + error_bound(self.max_abs(), self.degree());
        let sign = |t: f64| {
            let v = self.eval(t);
            if v > err {
                1
            } else if v < -err {
                -1
            } else {
                0
            }
        };
        let mut out = Vec::with_capacity(roots.len());
        for (i, &r) in roots.iter().enumerate() {
            // Look aside, never past half the way to a neighbouring root or an end.
            let left_room = 0.5 * (r - if i > 0 { roots[i - 1] } else { 0.0 });
            let right_room = 0.5
                * (if i + 1 < roots.len() {
                    roots[i + 1]
                } else {
                    1.0
                } - r);
            let mut d = 1e-12f64;
            let (mut sl, mut sr) = (0, 0);
            while d <= left_room.max(right_room) {
                if sl == 0 && d <= left_room {
                    sl = sign(r - d);
                }
                if sr == 0 && d <= right_room {
                    sr = sign(r + d);
                }
                if sl != 0 && sr != 0 {
                    break;
                }
                d *= 4.0;
            }
            if sl != 0 && sr != 0 && sl != sr {
                out.push(r);
            }
        }
        out
    }
}

/// `p(t)` of the polynomial with Bernstein coefficients `c`, by de Casteljau's algorithm
/// (on the stack for the degrees graspfn uses, in a copy sized to the degree for the low
/// ones, so that the loops unroll; the same operations in the same order for every size).
pub fn eval_coefficients(c: &[f64], t: f64) -> f64 {
    #[inline(always)]
    fn casteljau(b: &mut [f64], t: f64) -> f64 {
        let n = b.len();
        let s = 1.0 - t;
        for r in 1..n {
            for i in 0..n - r {
                b[i] = s * b[i] + t * b[i + 1];
            }
        }
        b.first().copied().unwrap_or(0.0)
    }
    macro_rules! fixed {
        ($n:literal) => {{
            let mut b: [f64; $n] = c[..].try_into().expect("coefficients");
            casteljau(&mut b, t)
        }};
    }
    match c.len() {
        2 => fixed!(2),
        3 => fixed!(3),
        4 => fixed!(4),
        5 => fixed!(5),
        6 => fixed!(6),
        7 => fixed!(7),
        n if n <= 48 => {
            let mut buf = [0.0f64; 48];
            buf[..n].copy_from_slice(c);
            casteljau(&mut buf[..n], t)
        }
        _ => casteljau(&mut c.to_vec(), t),
    }
}

/// The coefficients of the derivative of the polynomial with coefficients `c` (degree
/// `n ≥ 1`: `n·(cᵢ₊₁ − cᵢ)`; degree 0: the constant 0) into `out`; returns how many.
pub fn derivative_into(c: &[f64], out: &mut [f64]) -> usize {
    let n = c.len().saturating_sub(1);
    if n == 0 {
        out[0] = 0.0;
        return 1;
    }
    for i in 0..n {
        out[i] = n as f64 * (c[i + 1] - c[i]);
    }
    n
}

/// The coefficients of the product of the polynomials with coefficients `a` and `b`
/// (degrees `m`, `n`) into `out`, `m + n + 1` of them, zero on entry:
/// `cₖ = Σ_{i+j=k} C(m,i) C(n,j) / C(m+n,k) · aᵢ bⱼ`.
pub fn mul_into(a: &[f64], b: &[f64], out: &mut [f64]) {
    let m = a.len().saturating_sub(1);
    let n = b.len().saturating_sub(1);
    let c = &mut out[..m + n + 1];
    for (i, &x) in a.iter().enumerate() {
        if x == 0.0 {
            continue;
        }
        let ci = binom(m, i);
        for (j, &y) in b.iter().enumerate() {
            c[i + j] += ci * binom(n, j) * x * y;
        }
    }
    for (k, x) in c.iter_mut().enumerate() {
        *x /= binom(m + n, k);
    }
}

/// Whether the polynomial with coefficients `c` (each to within `eps`) certainly has no
/// root [`Bernstein::sign_changes`] would return: it is zero within `eps`, or no
/// coefficient is within `eps` of zero and none changes sign (the first tests of
/// [`Bernstein::roots`]).
pub fn certainly_no_sign_change(c: &[f64], eps: f64) -> bool {
    c.iter().all(|x| x.abs() <= eps) || variations(c, eps) == Some(0)
}

#[derive(Default)]
struct Found {
    roots: Vec<f64>,
    clusters: Vec<(f64, f64)>,
}

/// `C(n, k)`, from a table of [`crate::curve::arc::binomial`]'s values for the degrees
/// of products graspfn forms (the same numbers, without a loop per coefficient).
fn binom(n: usize, k: usize) -> f64 {
    const ROWS: usize = 64;
    static TABLE: std::sync::OnceLock<Vec<f64>> = std::sync::OnceLock::new();
    if n >= ROWS || k > n {
        return crate::curve::arc::binomial(n, k);
    }
    let table = TABLE.get_or_init(|| {
        (0..ROWS)
            .flat_map(|n| (0..ROWS).map(move |k| crate::curve::arc::binomial(n, k)))
            .collect()
    });
    table[n * ROWS + k]
}

fn same_degree(a: &Bernstein, b: &Bernstein) -> (Bernstein, Bernstein) {
    let (m, n) = (a.degree(), b.degree());
    if m < n {
        (a.elevate(n - m), b.clone())
    } else {
        (a.clone(), b.elevate(m - n))
    }
}

/// Sign changes of the coefficients; `None` when a coefficient's sign is not trusted.
fn variations(c: &[f64], eps: f64) -> Option<usize> {
    let mut v = 0;
    let mut last = 0i8;
    for &x in c {
        if x.abs() <= eps {
            return None;
        }
        let s = if x > 0.0 { 1 } else { -1 };
        if last != 0 && s != last {
            v += 1;
        }
        last = s;
    }
    Some(v)
}

fn isolate(c: &[f64], lo: f64, hi: f64, eps: f64, depth: u32, out: &mut Found) {
    let n = c.len();
    if c.iter().all(|x| x.abs() <= eps) {
        out.clusters.push((lo, hi));
        return;
    }
    // A coefficient at an end within the error is a root at that end; the others then
    // count the roots inside (p = t·q with q's coefficients of the same signs).
    let z0 = c[0].abs() <= eps;
    let zn = c[n - 1].abs() <= eps;
    if z0 {
        out.roots.push(lo);
    }
    if zn {
        out.roots.push(hi);
    }
    let inner = &c[z0 as usize..n - zn as usize];
    match variations(inner, eps) {
        Some(0) => return,
        Some(1) => {
            out.roots.push(refine(c, inner[0] > 0.0, lo, hi));
            return;
        }
        _ => {}
    }
    if hi - lo <= MIN_WIDTH || depth > 80 {
        out.clusters.push((lo, hi));
        return;
    }
    let mid = 0.5 * (lo + hi);
    if n <= STACK {
        // The halves on the stack (those of `Bernstein::split`).
        let (mut b, mut l, mut r) = ([0.0; STACK], [0.0; STACK], [0.0; STACK]);
        b[..n].copy_from_slice(c);
        split_coefficients(&mut b[..n], 0.5, &mut l[..n], &mut r[..n]);
        isolate(&l[..n], lo, mid, eps, depth + 1, out);
        isolate(&r[..n], mid, hi, eps, depth + 1, out);
        return;
    }
    let (l, r) = Bernstein { c: c.to_vec() }.split(0.5);
    isolate(&l.c, lo, mid, eps, depth + 1, out);
    isolate(&r.c, mid, hi, eps, depth + 1, out);
}

/// Polynomials of up to this many coefficients are split on the stack.
const STACK: usize = 24;

/// De Casteljau's split at `t` of the coefficients `b` (overwritten) into `left` and
/// `right`, each as long as `b`.
fn split_coefficients(b: &mut [f64], t: f64, left: &mut [f64], right: &mut [f64]) {
    let s = 1.0 - t;
    de_casteljau_split(b, left, right, |x, y| s * x + t * y);
}

/// De Casteljau's triangle on `b` (overwritten): `left` and `right` (each as long as
/// `b`) get the control values of the two halves, `lerp(x, y)` the point of the split
/// between two neighbours (`(1 − t)·x + t·y`, in whatever space they live).
#[inline(always)]
pub fn de_casteljau_split<T: Copy>(
    b: &mut [T],
    left: &mut [T],
    right: &mut [T],
    lerp: impl Fn(T, T) -> T,
) {
    let n = b.len();
    for r in 0..n {
        left[r] = b[0];
        right[n - 1 - r] = b[n - 1 - r];
        for i in 0..n - 1 - r {
            b[i] = lerp(b[i], b[i + 1]);
        }
    }
}

/// The single root inside `[lo, hi]` of a polynomial (local coefficients `c`) with one
/// sign change, starting with sign `s0` near `lo`: bisection on its sign to full
/// precision.
fn refine(c: &[f64], s0: bool, lo: f64, hi: f64) -> f64 {
    let p = Bernstein { c: c.to_vec() };
    let (mut a, mut b) = (0.0f64, 1.0f64);
    for _ in 0..64 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let v = p.eval(m);
        if v == 0.0 {
            a = m;
            b = m;
            break;
        }
        if (v > 0.0) == s0 {
            a = m;
        } else {
            b = m;
        }
        if (b - a) * (hi - lo) < 1e-17 {
            break;
        }
    }
    lo + 0.5 * (a + b) * (hi - lo)
}

/// An error bound for coefficients computed as sums of products of inputs of size
/// about `scale`: a generous multiple of the unit roundoff.
pub fn error_bound(scale: f64, degree: usize) -> f64 {
    64.0 * (degree as f64 + 4.0) * f64::EPSILON * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (t − 0.2)(t − 0.5)(t − 0.7) in Bernstein form, by products.
    fn cubic() -> Bernstein {
        let lin = |r: f64| Bernstein::new(vec![-r, 1.0 - r]);
        lin(0.2).mul(&lin(0.5)).mul(&lin(0.7))
    }

    #[test]
    fn products_evaluate_like_the_polynomial() {
        let p = cubic();
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            let want = (t - 0.2) * (t - 0.5) * (t - 0.7);
            assert!((p.eval(t) - want).abs() < 1e-15);
        }
    }

    #[test]
    fn roots_are_isolated_exactly() {
        let Roots::Some(r) = cubic().roots(1e-15) else {
            panic!("not zero")
        };
        assert_eq!(r.len(), 3);
        for (x, want) in r.iter().zip([0.2, 0.5, 0.7]) {
            assert!((x - want).abs() < 1e-14, "{x}");
        }
    }

    #[test]
    fn close_roots_are_separated_and_double_roots_found() {
        let lin = |r: f64| Bernstein::new(vec![-r, 1.0 - r]);
        let p = lin(0.3).mul(&lin(0.3 + 1e-9)).mul(&lin(0.8));
        let Roots::Some(r) = p.roots(1e-20) else {
            panic!()
        };
        assert_eq!(r.len(), 3, "{r:?}");
        // With a coarser error bound the two close roots are one cluster.
        let Roots::Some(r) = p.roots(1e-17) else {
            panic!()
        };
        assert!(r.len() <= 3 && (r[0] - 0.3).abs() < 1e-8, "{r:?}");
        let q = lin(0.4).mul(&lin(0.4));
        let Roots::Some(r) = q.roots(1e-17) else {
            panic!()
        };
        // A double root changes no sign: it may be reported once, or not at all.
        assert!(
            r.len() <= 1 && r.iter().all(|x| (x - 0.4).abs() < 1e-7),
            "{r:?}"
        );
    }

    #[test]
    fn zero_is_recognised_and_restrict_reparametrises() {
        assert_eq!(
            Bernstein::new(vec![1e-20, -1e-20, 0.0]).roots(1e-15),
            Roots::Zero
        );
        let p = cubic();
        let q = p.restrict(0.25, 0.75);
        for i in 0..=4 {
            let s = i as f64 / 4.0;
            assert!((q.eval(s) - p.eval(0.25 + 0.5 * s)).abs() < 1e-15);
        }
        let d = p.derivative();
        let h = 1e-6;
        assert!((d.eval(0.3) - (p.eval(0.3 + h) - p.eval(0.3 - h)) / (2.0 * h)).abs() < 1e-8);
    }
}
