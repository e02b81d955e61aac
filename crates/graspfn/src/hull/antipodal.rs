//! Antipodal feature pairs (paper §3.2), found by rotating calipers in `O(n)`.
//!
//! The jaws with outward normal `φ` touch the hull at the feature whose normal range
//! holds `φ` and at the feature whose range holds `φ + π`. Sweeping `φ` once over half a
//! turn and merging the two sorted lists of feature boundaries yields every *contact
//! feature pair* `(S, T)`, each with the interval of normals over which it is the pair
//! in contact: the lists `β(S)` of Lemma 3, all of them, in one linear pass (Lemma 4
//! bounds their total length by `O(n)`).
//!
//! The radius function needs the same with a single point, the center of mass, on the
//! far side: there every feature is a pair with it, over its own normal range.

use crate::geom::{Vec2, HALF_TURN};
use crate::hull::feature::Hull;

/// What touches the far jaw (normal `φ + π`) during a piece.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Opposite {
    /// A feature of the hull itself (the diameter function).
    Feature(usize),
    /// The center of mass (the radius function): `r(φ) = h(φ) − c·u(φ)`, as if a
    /// point body sat on the far side.
    Center,
}

/// A contact feature pair and the normals `[lo, hi]` over which it is in contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// Start normal angle (unwrapped, in the hull's range).
    pub lo: f64,
    /// End normal angle.
    pub hi: f64,
    /// `u'(lo)`, from the hull's tangents.
    pub lo_tangent: Vec2,
    /// `u'(hi)`.
    pub hi_tangent: Vec2,
    /// The feature touched by the jaw with normal `φ`.
    pub near: usize,
    /// What the opposite jaw touches.
    pub far: Opposite,
}

/// The antipodal feature pairs over the normals `[φ₀, φ₀ + π)`, `φ₀` the hull's first
/// normal. Boundaries of the two sides closer than `tol` are taken as one (parallel
/// edges), and pieces narrower than `tol` are dropped.
pub fn antipodal_pieces(hull: &Hull, tol: f64) -> Vec<Piece> {
    let mut out = Vec::with_capacity(hull.feature_count() + 2);
    for_each_antipodal_piece(hull, tol, |p| out.push(p));
    out
}

/// The antipodal pieces, one at a time (no list is built).
pub fn for_each_antipodal_piece(hull: &Hull, tol: f64, mut visit: impl FnMut(Piece)) {
    let m = hull.feature_count();
    let b = &hull.breaks;
    let tg = |k: usize| hull.tangent(k);
    let phi0 = b[0];
    let end = phi0 + HALF_TURN;
    // The far side is the hull turned by π: its boundaries are b[k] − π, continued by
    // whole turns past the end of the list.
    let far_end = |k: usize| -> f64 {
        let turns = (k / m) as f64;
        b[k % m + 1] + turns * crate::geom::TURN - HALF_TURN
    };
    let mut near = 0usize;
    let mut far = hull.locate(phi0 + HALF_TURN);
    let mut cur = phi0;
    let mut cur_t = tg(0);
    // Each step passes at least one boundary, and there are 2m of them in half a turn
    // on both sides together: a bound that also guards against a malformed hull.
    for _ in 0..(4 * m + 4) {
        if cur >= end - tol {
            break;
        }
        let na = b[near + 1];
        let nb = far_end(far);
        let next = na.min(nb).min(end);
        let next_t = if end < na.min(nb) {
            -tg(0)
        } else if na <= nb {
            tg(near + 1)
        } else {
            -tg(far % m + 1)
        };
        if next - cur > tol {
            visit(Piece {
                lo: cur,
                hi: next,
                lo_tangent: cur_t,
                hi_tangent: next_t,
                near,
                far: Opposite::Feature(far % m),
            });
        }
        if next > cur {
            cur = next;
            cur_t = next_t;
        }
        if na <= next + tol && near + 1 < m {
            near += 1;
        }
        if nb <= next + tol {
            far += 1;
        }
    }
}

/// The pieces of the radius function over the normals `[φ₀, φ₀ + 2π)`: every feature of
/// positive normal range, paired with the center of mass.
pub fn central_pieces(hull: &Hull, tol: f64) -> impl Iterator<Item = Piece> + '_ {
    let m = hull.feature_count();
    let b = &hull.breaks;
    (0..m)
        .filter(move |&f| b[f + 1] - b[f] > tol)
        .map(|f| Piece {
            lo: b[f],
            hi: b[f + 1],
            lo_tangent: hull.tangent(f),
            hi_tangent: hull.tangent(f + 1),
            near: f,
            far: Opposite::Center,
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;
    use crate::hull::feature::Feature;

    #[test]
    fn rectangle_pairs_opposite_vertices() {
        let h = Hull::of_polygon(&[
            Point::new(0., 0.),
            Point::new(3., 0.),
            Point::new(3., 2.),
            Point::new(0., 2.),
        ]);
        let ps = antipodal_pieces(&h, 1e-12);
        // Two quarter-turn pieces, each pairing a vertex with the opposite vertex.
        assert_eq!(ps.len(), 2);
        for p in &ps {
            assert!((p.hi - p.lo - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
            let (Feature::Vertex(a), Opposite::Feature(fb)) = (h.feature(p.near), p.far) else {
                panic!("not a vertex pair: {p:?}");
            };
            let Feature::Vertex(b) = h.feature(fb) else {
                panic!("far side is not a vertex: {p:?}");
            };
            assert_eq!((a + 2) % 4, b);
        }
    }

    #[test]
    fn pieces_tile_half_a_turn_and_stay_linear() {
        let n = 1001;
        let pts: Vec<Point> = (0..n)
            .map(|i| {
                let a = i as f64 / n as f64 * crate::geom::TURN;
                Point::new(3.0 * a.cos(), a.sin())
            })
            .collect();
        let h = Hull::of_polygon(&pts);
        let ps = antipodal_pieces(&h, 1e-12);
        assert!(ps.len() <= 2 * n);
        assert!((ps[0].lo - h.breaks[0]).abs() < 1e-15);
        for w in ps.windows(2) {
            assert!((w[1].lo - w[0].hi).abs() < 1e-12);
        }
        assert!((ps.last().unwrap().hi - h.breaks[0] - HALF_TURN).abs() < 1e-12);
    }
}
