//! NURBS curves split into rational Bézier pieces by knot insertion, exactly up to
//! rounding: Boehm's algorithm clamps the ends, and Piegl and Tiller's decomposition
//! (*The NURBS Book*, A5.6) raises every interior knot to the multiplicity of the degree.
//! Everything runs on homogeneous control points `(w·x, w·y, w)`, where knot insertion
//! is linear.

/// A homogeneous control point `(w·x, w·y, w)`.
pub type H = [f64; 3];

fn lerp(a: H, b: H, t: f64) -> H {
    [
        (1.0 - t) * a[0] + t * b[0],
        (1.0 - t) * a[1] + t * b[1],
        (1.0 - t) * a[2] + t * b[2],
    ]
}

/// Checks a NURBS curve of degree `p`: enough control points, `len + p + 1` knots, all
/// finite, non-decreasing, a domain `[u_p, u_{n+1}]` of positive length, and no interior
/// knot of multiplicity above `p` (the curve would break there).
fn check(p: usize, knots: &[f64], n_ctrl: usize) -> Result<(), String> {
    if p == 0 {
        return Err("degree 0 (a spline must have degree 1 or more)".into());
    }
    if n_ctrl < p + 1 {
        return Err(format!(
            "{n_ctrl} control points: a spline of degree {p} needs at least {}",
            p + 1
        ));
    }
    if knots.len() != n_ctrl + p + 1 {
        return Err(format!(
            "{} knots for {n_ctrl} control points of degree {p} (there must be {})",
            knots.len(),
            n_ctrl + p + 1
        ));
    }
    if let Some(i) = knots.iter().position(|k| !k.is_finite()) {
        return Err(format!("knot {i} is not a finite number"));
    }
    if let Some(i) = knots.windows(2).position(|w| w[1] < w[0]) {
        return Err(format!("knot {} is smaller than knot {i}", i + 1));
    }
    let (a, b) = (knots[p], knots[n_ctrl]);
    if a >= b {
        return Err("the knots leave the spline an empty domain".into());
    }
    let mut i = p + 1;
    while i < n_ctrl {
        let mut j = i;
        while j + 1 < knots.len() && knots[j + 1] == knots[i] {
            j += 1;
        }
        if knots[i] > a && knots[i] < b && j - i + 1 > p {
            return Err(format!(
                "knot {} has multiplicity {}, above the degree {p}: the spline breaks there",
                knots[i],
                j - i + 1
            ));
        }
        i = j + 1;
    }
    Ok(())
}

/// Inserts the knot `u` (with `knots[p] ≤ u < knots[n+1]`) once (Boehm).
fn insert(p: usize, knots: &mut Vec<f64>, ctrl: &mut Vec<H>, u: f64) {
    // The span: the last k with knots[k] ≤ u.
    let k = knots.partition_point(|&x| x <= u) - 1;
    let s = knots.iter().filter(|&&x| x == u).count();
    let mut q = Vec::with_capacity(ctrl.len() + 1);
    q.extend_from_slice(&ctrl[..=k - p]);
    for i in k - p + 1..=k - s {
        let alpha = (u - knots[i]) / (knots[i + p] - knots[i]);
        q.push(lerp(ctrl[i - 1], ctrl[i], alpha));
    }
    q.extend_from_slice(&ctrl[k - s..]);
    *ctrl = q;
    knots.insert(k + 1, u);
}

/// Makes the knot vector start with `p + 1` equal knots without changing the curve on
/// its domain.
fn clamp_start(p: usize, knots: &mut Vec<f64>, ctrl: &mut Vec<H>) {
    let a = knots[p];
    let mut s = knots.iter().filter(|&&x| x == a).count();
    while s < p {
        insert(p, knots, ctrl, a);
        s += 1;
    }
    let last = knots.iter().rposition(|&x| x == a).unwrap_or(p);
    let drop = last - p;
    knots.drain(..drop);
    ctrl.drain(..drop);
    for k in knots.iter_mut().take(p + 1) {
        *k = a;
    }
}

fn reverse(knots: &mut [f64], ctrl: &mut [H]) {
    knots.reverse();
    for k in knots.iter_mut() {
        *k = -*k;
    }
    ctrl.reverse();
}

/// The rational Bézier pieces (control points, `p + 1` each) of a NURBS curve of degree
/// `p` over its domain, in order. The curve must pass [`check`].
pub fn to_beziers(p: usize, knots: &[f64], ctrl: &[H]) -> Result<Vec<Vec<H>>, String> {
    check(p, knots, ctrl.len())?;
    let mut knots = knots.to_vec();
    let mut ctrl = ctrl.to_vec();
    clamp_start(p, &mut knots, &mut ctrl);
    reverse(&mut knots, &mut ctrl);
    clamp_start(p, &mut knots, &mut ctrl);
    reverse(&mut knots, &mut ctrl);
    // A5.6, DecomposeCurve.
    let n = ctrl.len() - 1;
    let m = n + p + 1;
    if knots.len() != m + 1 {
        return Err("the knots do not fit the control points".into());
    }
    let mut pieces = Vec::new();
    let mut q: Vec<H> = ctrl[..=p].to_vec();
    let mut next: Vec<H> = vec![[0.0; 3]; p + 1];
    let mut alphas = vec![0.0; p];
    let (mut a, mut b) = (p, p + 1);
    while b < m {
        let i = b;
        while b < m && knots[b + 1] == knots[b] {
            b += 1;
        }
        let mult = b - i + 1;
        if mult < p {
            let numer = knots[b] - knots[a];
            for j in (mult + 1..=p).rev() {
                alphas[j - mult - 1] = numer / (knots[a + j] - knots[a]);
            }
            let r = p - mult;
            for j in 1..=r {
                let save = r - j;
                let s = mult + j;
                for k in (s..=p).rev() {
                    q[k] = lerp(q[k - 1], q[k], alphas[k - s]);
                }
                if b < m {
                    next[save] = q[p];
                }
            }
        }
        pieces.push(q.clone());
        if b < m {
            for i in p.saturating_sub(mult)..=p {
                next[i] = ctrl[b - p + i];
            }
            q.clone_from(&next);
            a = b;
            b += 1;
        }
    }
    Ok(pieces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::arc::RationalBezier;

    /// de Boor's algorithm in homogeneous coordinates: the curve's point at `u`.
    fn de_boor(p: usize, knots: &[f64], ctrl: &[H], u: f64) -> (f64, f64) {
        let n = ctrl.len() - 1;
        let mut k = p;
        while k < n && knots[k + 1] <= u {
            k += 1;
        }
        let mut d: Vec<H> = (0..=p).map(|j| ctrl[j + k - p]).collect();
        for r in 1..=p {
            for j in (r..=p).rev() {
                let i = j + k - p;
                let alpha = (u - knots[i]) / (knots[i + 1 + p - r] - knots[i]);
                d[j] = lerp(d[j - 1], d[j], alpha);
            }
        }
        (d[p][0] / d[p][2], d[p][1] / d[p][2])
    }

    fn agree(p: usize, knots: &[f64], ctrl: &[H]) -> usize {
        let pieces = to_beziers(p, knots, ctrl).unwrap();
        // The pieces tile the domain; compare each with de Boor at matching parameters.
        let (a, b) = (knots[p], knots[ctrl.len()]);
        let mut breaks: Vec<f64> = knots
            .iter()
            .copied()
            .filter(|&k| k >= a && k <= b)
            .collect();
        breaks.dedup();
        assert_eq!(pieces.len(), breaks.len() - 1);
        for (piece, w) in pieces.iter().zip(breaks.windows(2)) {
            let bz = RationalBezier {
                ctrl: piece.clone(),
            };
            for i in 0..=10 {
                let t = i as f64 / 10.0;
                let u = w[0] + t * (w[1] - w[0]);
                let (x, y) = de_boor(p, knots, ctrl, u.min(b - 1e-15 * (b - a).max(1.0)));
                let q = bz.point(t);
                assert!(
                    (q.x - x).abs() < 1e-12 && (q.y - y).abs() < 1e-12,
                    "{u}: {q:?} vs {x},{y}"
                );
            }
        }
        pieces.len()
    }

    fn h(pts: &[(f64, f64)], w: &[f64]) -> Vec<H> {
        pts.iter()
            .zip(w)
            .map(|(&(x, y), &w)| [w * x, w * y, w])
            .collect()
    }

    #[test]
    fn clamped_cubic_with_interior_knots() {
        let pts = [(0., 0.), (1., 2.), (3., 3.), (4., 0.), (6., 1.), (7., 4.)];
        let knots = [0., 0., 0., 0., 0.3, 0.5, 1., 1., 1., 1.];
        assert_eq!(agree(3, &knots, &h(&pts, &[1.0; 6])), 3);
    }

    #[test]
    fn unclamped_uniform_and_rational_splines() {
        let pts = [(0., 0.), (1., 2.), (3., 3.), (4., 0.), (6., 1.), (7., 4.)];
        let knots: Vec<f64> = (0..10).map(|i| i as f64).collect();
        assert_eq!(agree(3, &knots, &h(&pts, &[1.0; 6])), 3);
        let w = [1.0, 0.5, 2.0, 1.5, 0.7, 1.0];
        assert_eq!(agree(3, &knots, &h(&pts, &w)), 3);
        let knots = [0., 0., 1., 2., 2., 3., 4., 5., 5.];
        assert_eq!(agree(2, &knots, &h(&pts, &w)), 3);
    }

    #[test]
    fn the_nurbs_circle_is_a_circle() {
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let pts = [
            (1., 0.),
            (1., 1.),
            (0., 1.),
            (-1., 1.),
            (-1., 0.),
            (-1., -1.),
            (0., -1.),
            (1., -1.),
            (1., 0.),
        ];
        let w = [1., s, 1., s, 1., s, 1., s, 1.];
        let knots = [0., 0., 0., 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1., 1., 1.];
        let pieces = to_beziers(2, &knots, &h(&pts, &w)).unwrap();
        assert_eq!(pieces.len(), 4);
        for p in pieces {
            let b = RationalBezier { ctrl: p };
            for i in 0..=8 {
                let q = b.point(i as f64 / 8.0);
                assert!((q.to_vec2().hypot() - 1.0).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn bad_knot_vectors_are_refused() {
        let c = [[0.0, 0.0, 1.0]; 4];
        assert!(check(3, &[0., 0., 0., 0., 1., 1., 1.], 4)
            .unwrap_err()
            .contains("knots"));
        assert!(check(3, &[0., 0., 0., 0., 1., 1., 1., 0.5], 4)
            .unwrap_err()
            .contains("smaller"));
        assert!(check(0, &[0., 1.], 1).is_err());
        assert!(to_beziers(1, &[0., 0., 1., f64::NAN, 1.], &c[..3]).is_err());
        let e = check(1, &[0., 0., 0.5, 0.5, 0.5, 1., 1., 1.], 6);
        assert!(e.is_err());
    }
}
