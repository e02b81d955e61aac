//! The hull of a polygonal outline by Melkman's algorithm, linear in the number of
//! vertices because the boundary is a simple polygon given in order (the paper cites the
//! linear-time hull of [35] for the same reason). Every turn is decided by the exact
//! orientation predicate, so nearly collinear vertices never flip the answer, and exactly
//! collinear hull vertices are merged away.

use crate::geom::{orient, Point};
use crate::hull::feature::Hull;
use std::collections::VecDeque;

impl Hull {
    /// The hull of a simple polygon given counterclockwise (Melkman 1987).
    pub fn of_polygon(pts: &[Point]) -> Hull {
        Hull::from_convex_polygon(melkman(pts))
    }
}

/// Melkman's convex hull of a simple polygon, counterclockwise, without collinear
/// vertices.
pub fn melkman(pts: &[Point]) -> Vec<Point> {
    melkman_by(pts.len(), |i| pts[i])
}

/// [`melkman`] over the vertices `vertex(0) … vertex(n − 1)`.
pub fn melkman_by(n: usize, vertex: impl Fn(usize) -> Point) -> Vec<Point> {
    if n < 3 {
        return (0..n).map(vertex).collect();
    }
    // Start at the lexicographically smallest vertex: it is a strict hull vertex.
    let s = (0..n)
        .map(|i| (i, vertex(i)))
        .min_by(|(_, a), (_, b)| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)))
        .map_or(0, |(i, _)| i);
    let at = |i: usize| vertex(if s + i >= n { s + i - n } else { s + i });
    // The first vertex off the line through the start and its successors.
    let mut k = 2;
    while k < n && orient(at(0), at(k - 1), at(k)) == 0.0 {
        k += 1;
    }
    if k == n {
        return vec![at(0), at(n - 1)];
    }
    let (p0, p1, p2) = (at(0), at(k - 1), at(k));
    let mut d: VecDeque<Point> = VecDeque::with_capacity(n + 1);
    if orient(p0, p1, p2) > 0.0 {
        d.extend([p2, p0, p1, p2]);
    } else {
        d.extend([p2, p1, p0, p2]);
    }
    for i in k + 1..n {
        let v = at(i);
        let m = d.len();
        if orient(d[0], d[1], v) > 0.0 && orient(d[m - 2], d[m - 1], v) > 0.0 {
            continue;
        }
        while d.len() >= 2 && orient(d[d.len() - 2], d[d.len() - 1], v) <= 0.0 {
            d.pop_back();
        }
        d.push_back(v);
        while d.len() >= 2 && orient(v, d[0], d[1]) <= 0.0 {
            d.pop_front();
        }
        d.push_front(v);
    }
    d.pop_back();
    // The deque's own buffer becomes the hull: no copy of a large boundary.
    let mut hull = Vec::from(d);
    drop_collinear(&mut hull);
    // Start the hull at the lexicographically smallest vertex, for stable numbering.
    if let Some(m) = (0..hull.len()).min_by(|&a, &b| {
        hull[a]
            .x
            .total_cmp(&hull[b].x)
            .then(hull[a].y.total_cmp(&hull[b].y))
    }) {
        hull.rotate_left(m);
    }
    hull
}

/// Removes vertices collinear with their neighbours (the seam where Melkman's deque
/// closes can leave one), exactly, in place.
fn drop_collinear(pts: &mut Vec<Point>) {
    // `pts[..kept]` is the chain so far; each vertex is read before its slot is written.
    let mut kept = 0;
    for i in 0..pts.len() {
        let p = pts[i];
        while kept >= 2 && orient(pts[kept - 2], pts[kept - 1], p) <= 0.0 {
            kept -= 1;
        }
        pts[kept] = p;
        kept += 1;
    }
    pts.truncate(kept);
    // Close the loop: the first and last vertices may be collinear with their wrap-around
    // neighbours.
    let mut first = 0;
    loop {
        let n = pts.len();
        if n - first < 3 {
            break;
        }
        if orient(pts[n - 2], pts[n - 1], pts[first]) <= 0.0 {
            pts.pop();
        } else if orient(pts[n - 1], pts[first], pts[first + 1]) <= 0.0 {
            first += 1;
        } else {
            break;
        }
    }
    pts.drain(..first);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::TURN;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn l_shape_hull_drops_the_reflex_vertex_and_collinear_points() {
        let l = [
            p(0., 0.),
            p(1., 0.),
            p(2., 0.),
            p(2., 1.),
            p(1., 1.),
            p(1., 2.),
            p(0., 2.),
            p(0., 1.),
        ];
        let h = melkman(&l);
        assert_eq!(
            h,
            vec![p(0., 0.), p(2., 0.), p(2., 1.), p(1., 2.), p(0., 2.)]
        );
    }

    #[test]
    fn hull_matches_a_brute_force_hull_on_star_polygons() {
        let mut s: u64 = 3;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64) / (1u64 << 53) as f64
        };
        for case in 0..200 {
            let n = 3 + case % 40;
            let mut angles: Vec<f64> = (0..n).map(|_| rnd() * TURN).collect();
            angles.sort_by(f64::total_cmp);
            let pts: Vec<Point> = angles
                .iter()
                .map(|&a| {
                    let r = 0.2 + rnd();
                    p(r * a.cos(), r * a.sin())
                })
                .collect();
            if crate::geom::polygon_area(&pts) <= 0.0
                || crate::part::simple::find_crossing(&pts).is_some()
            {
                continue;
            }
            let h = melkman(&pts);
            // Brute force: a point is a hull vertex iff some line through it has all
            // other points strictly on one side; check the hull's edges instead.
            for i in 0..h.len() {
                let (a, b) = (h[i], h[(i + 1) % h.len()]);
                for &q in &pts {
                    assert!(
                        orient(a, b, q) >= 0.0,
                        "case {case}: point outside hull edge"
                    );
                }
                assert!(orient(h[i], h[(i + 1) % h.len()], h[(i + 2) % h.len()]) > 0.0);
            }
            for &q in &pts {
                let on_hull = h.contains(&q);
                let strictly_extreme = (0..64).any(|k| {
                    let d = crate::geom::dir(k as f64 / 64.0 * TURN);
                    pts.iter().all(|&r| r == q || (r - q).dot(d) < -1e-12)
                });
                if strictly_extreme {
                    assert!(on_hull, "case {case}: extreme point missing from hull");
                }
            }
        }
    }
}
