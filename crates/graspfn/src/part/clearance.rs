//! How far a polygon's boundary is from crossing itself: the least distance between two
//! of its edges that share no vertex (and from each edge to the far end of the next), so
//! that moving every vertex by less than half of it keeps the polygon simple (the shape
//! tolerance of issue 13).

use crate::geom::Point;

/// The distance `σ` below which members may cross themselves: the least distance between
/// two edges that share no vertex, and from each edge to the far end of the next. While
/// `2t < σ` no member crosses itself: every point of a member's edge is within `t` of the
/// nominal edge's, so two edges that share no vertex stay `σ − 2t` apart; two that share
/// one can meet elsewhere only lying on one line, one's far end on the other, which is
/// `σ − 2t` away. The pairs are found by a sweep in `x`, pruned by the best so far.
pub fn crossing_distance(loops: &[Vec<Point>]) -> f64 {
    let mut edges: Vec<(usize, usize, Point, Point)> = Vec::new();
    let mut best = f64::INFINITY;
    for (l, pts) in loops.iter().enumerate() {
        let n = pts.len();
        for i in 0..n {
            let (p, v, q) = (pts[i], pts[(i + 1) % n], pts[(i + 2) % n]);
            edges.push((l, i, p, v));
            if n > 2 || i == 0 {
                best = best.min(segment_point(v, q, p)).min(segment_point(p, v, q));
            }
        }
    }
    edges.sort_by(|a, b| a.2.x.min(a.3.x).total_cmp(&b.2.x.min(b.3.x)));
    for i in 0..edges.len() {
        crate::cancel::checkpoint();
        let (l, k, p, q) = edges[i];
        let n = loops[l].len();
        let xmax = p.x.max(q.x);
        let (ylo, yhi) = (p.y.min(q.y), p.y.max(q.y));
        for &(m, j, r, s) in &edges[i + 1..] {
            if r.x.min(s.x) > xmax + best {
                break;
            }
            if r.y.min(s.y) > yhi + best || r.y.max(s.y) < ylo - best {
                continue;
            }
            if m == l && (j == (k + 1) % n || k == (j + 1) % n) {
                continue;
            }
            best = best.min(segment_segment(p, q, r, s));
        }
    }
    best
}

/// The distance from `x` to the segment `[a, b]`.
fn segment_point(a: Point, b: Point, x: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.hypot2();
    let s = if len2 > 0.0 {
        ((x - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (x - (a + ab * s)).hypot()
}

/// The distance between the segments `[a, b]` and `[c, d]` (zero where they cross).
fn segment_segment(a: Point, b: Point, c: Point, d: Point) -> f64 {
    let side = |p: Point, q: Point, x: Point| (q - p).cross(x - p);
    let (s1, s2) = (side(a, b, c), side(a, b, d));
    let (s3, s4) = (side(c, d, a), side(c, d, b));
    if s1 * s2 < 0.0 && s3 * s4 < 0.0 {
        return 0.0;
    }
    segment_point(a, b, c)
        .min(segment_point(a, b, d))
        .min(segment_point(c, d, a))
        .min(segment_point(c, d, b))
}
