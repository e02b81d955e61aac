//! Is a closed polygonal boundary simple? Shamos and Hoey's sweep, with exact
//! orientation predicates, in `O(n log n)`; first, for one loop, a linear test that it
//! is star-shaped about its vertex mean ([`star_simple`]), which every convex boundary
//! and most drawn outlines pass.
//!
//! A boundary that crosses or touches itself has no well-defined inside, so the reader
//! refuses it. The sweep visits segment ends in lexicographic order and keeps the
//! segments that the sweep line crosses in vertical order; a pair of segments can only
//! meet after they have been neighbours in that order, so only neighbours are tested
//! (Shamos & Hoey 1976). The order is kept in a two-level sorted list (sorted chunks of
//! at most [`CHUNK`] segments): simple, never quadratic, and no `Ord` implementation
//! that a degenerate input could make inconsistent.
//!
//! No crate fits: the geometry crates' validity checks either flatten to floating-point
//! arithmetic or pull in a large dependency for one test.

use crate::geom::{orient, Point};
use std::cmp::Ordering;

/// Two segments that meet although they should not, each as (loop, segment): segment
/// `i` of a loop runs from its vertex `i` to vertex `i + 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Crossing {
    /// The first segment.
    pub first: (usize, usize),
    /// The second segment.
    pub second: (usize, usize),
}

/// Maximum chunk length of the sweep status.
const CHUNK: usize = 128;

/// The segments of several closed polygons, numbered globally.
struct Segments<'a> {
    loops: &'a [&'a [Point]],
    /// Global index of each loop's first segment, and the total at the end.
    offsets: Vec<usize>,
}

impl<'a> Segments<'a> {
    fn new(loops: &'a [&'a [Point]]) -> Self {
        let mut offsets = Vec::with_capacity(loops.len() + 1);
        let mut total = 0;
        for l in loops {
            offsets.push(total);
            total += l.len();
        }
        offsets.push(total);
        Segments { loops, offsets }
    }

    fn len(&self) -> usize {
        *self.offsets.last().unwrap_or(&0)
    }

    /// (loop, index in loop) of a global segment number.
    fn local(&self, g: usize) -> (usize, usize) {
        let l = self.offsets.partition_point(|&o| o <= g) - 1;
        (l, g - self.offsets[l])
    }

    /// The ends of segment `g`, in loop order.
    fn ends(&self, g: usize) -> (Point, Point) {
        let (l, i) = self.local(g);
        let pts = self.loops[l];
        (pts[i], pts[(i + 1) % pts.len()])
    }

    /// The ends of segment `g`, lexicographically smaller first.
    fn sorted(&self, g: usize) -> (Point, Point) {
        let (a, b) = self.ends(g);
        if lex(a, b) == Ordering::Greater {
            (b, a)
        } else {
            (a, b)
        }
    }

    /// Do segments `g` and `h` meet in a way that simple, disjoint loops do not?
    fn meet(&self, g: usize, h: usize) -> bool {
        if g == h {
            return false;
        }
        let (lg, ig) = self.local(g);
        let (lh, ih) = self.local(h);
        let (a, b) = self.ends(g);
        let (c, d) = self.ends(h);
        if lg == lh {
            let n = self.loops[lg].len();
            if (ig + 1) % n == ih {
                // Consecutive, sharing b = c: they meet elsewhere only by doubling back.
                return folds_back(a, b, d);
            }
            if (ih + 1) % n == ig {
                return folds_back(c, d, b);
            }
        }
        segments_meet(a, b, c, d)
    }

    fn crossing(&self, g: usize, h: usize) -> Crossing {
        let (x, y) = (self.local(g.min(h)), self.local(g.max(h)));
        Crossing {
            first: x,
            second: y,
        }
    }
}

/// Finds a pair of segments of the closed polygon `pts` (vertex `i` to vertex `i+1`,
/// the last back to the first) that cross, touch or overlap, other than consecutive
/// segments meeting at their shared vertex. `None` when the boundary is simple.
pub fn find_crossing(pts: &[Point]) -> Option<Crossing> {
    find_crossing_in(&[pts])
}

/// Whether a closed polygon is certainly simple because it is strictly star-shaped about
/// the mean `c` of its vertices, by exact predicates in one pass: every edge turns the
/// same way about `c` (`orient(c, pᵢ, pᵢ₊₁)` of one strict sign) and the boundary crosses
/// the horizontal ray from `c` once. Then the angle about `c` moves strictly one way
/// along every edge, by less than `π` each, and its total is one turn (the ray is crossed
/// once), so every ray from `c` meets the boundary exactly once: the boundary is the graph
/// of a radius over the angle, which has no crossing and no touching. `false` says
/// nothing (the sweep decides).
pub fn star_simple(pts: &[Point]) -> bool {
    star_simple_by(pts.len(), |i| pts[i])
}

/// [`star_simple`] on the polygon `vertex(0) … vertex(n − 1)` (a loop's segments read
/// in place, with no list of its points made).
pub fn star_simple_by(n: usize, vertex: impl Fn(usize) -> Point) -> bool {
    if n < 3 {
        return false;
    }
    let (sx, sy) = (0..n).fold((0.0, 0.0), |(x, y), i| {
        let p = vertex(i);
        (x + p.x, y + p.y)
    });
    let c = Point::new(sx / n as f64, sy / n as f64);
    if !(c.x.is_finite() && c.y.is_finite()) {
        return false;
    }
    let sign = orient(c, vertex(n - 1), vertex(0));
    if sign == 0.0 {
        return false;
    }
    let mut crossings = 0usize;
    let mut b = vertex(0);
    for i in 0..n {
        let a = b;
        b = vertex(if i + 1 == n { 0 } else { i + 1 });
        if orient(c, a, b) * sign <= 0.0 {
            return false;
        }
        // Counterclockwise about c, the ray y = c.y, x > c.x is crossed upwards (and only
        // there: an edge sweeps less than π); clockwise, downwards.
        let crossed = if sign > 0.0 {
            a.y < c.y && b.y >= c.y
        } else {
            a.y >= c.y && b.y < c.y
        };
        crossings += usize::from(crossed);
    }
    crossings == 1
}

/// Like [`find_crossing`] for several closed polygons at once: `None` when each is
/// simple and no two of them meet.
pub fn find_crossing_in(loops: &[&[Point]]) -> Option<Crossing> {
    if let [one] = loops {
        if star_simple(one) {
            return None;
        }
    }
    sweep(loops)
}

/// Shamos and Hoey's sweep over every loop's segments.
fn sweep(loops: &[&[Point]]) -> Option<Crossing> {
    let segs = Segments::new(loops);
    let n = segs.len();
    if loops.iter().any(|l| l.len() < 2) {
        return None;
    }
    if let Some(c) = repeated_vertex(&segs) {
        return Some(c);
    }
    // Events: (point, is_removal, segment). Insertions come before removals at the same
    // point so that segments touching there are neighbours at least once.
    let mut events: Vec<(Point, bool, u32)> = Vec::with_capacity(2 * n);
    for g in 0..n {
        let (l, r) = segs.sorted(g);
        events.push((l, false, g as u32));
        events.push((r, true, g as u32));
    }
    events.sort_unstable_by(|a, b| lex(a.0, b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));

    let below =
        |s: u32, t: u32| -> Ordering { compare(segs.sorted(s as usize), segs.sorted(t as usize)) };
    let test = |s: u32, t: u32| -> Option<Crossing> {
        let (g, h) = (s as usize, t as usize);
        segs.meet(g, h).then(|| segs.crossing(g, h))
    };
    let mut status = Status::default();
    for &(_, removal, s) in &events {
        if !removal {
            let (lo, hi) = status.insert(s, &below);
            for t in [lo, hi].into_iter().flatten() {
                if let Some(c) = test(s, t) {
                    return Some(c);
                }
            }
        } else {
            match status.remove(s, &below) {
                Some((Some(lo), Some(hi))) => {
                    if let Some(c) = test(lo, hi) {
                        return Some(c);
                    }
                }
                Some(_) => {}
                // The order was inconsistent, which only an undetected meeting can cause.
                None => return brute_force(&segs),
            }
        }
    }
    None
}

/// Two vertices at the same place (in one loop or two).
fn repeated_vertex(segs: &Segments) -> Option<Crossing> {
    let n = segs.len();
    let mut idx: Vec<usize> = (0..n).collect();
    idx.sort_unstable_by(|&a, &b| lex(segs.ends(a).0, segs.ends(b).0));
    for w in idx.windows(2) {
        if segs.ends(w[0]).0 == segs.ends(w[1]).0 {
            return Some(segs.crossing(w[0], w[1]));
        }
    }
    None
}

fn lex(a: Point, b: Point) -> Ordering {
    a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y))
}

/// Vertical order of two segments (each with its lexicographically smaller end first),
/// compared where the later of their left ends is.
fn compare(s: (Point, Point), t: (Point, Point)) -> Ordering {
    if s == t {
        return Ordering::Equal;
    }
    if lex(s.0, t.0) != Ordering::Greater {
        // t starts later: where is t relative to the line of s?
        let o = side(s, t);
        if o > 0.0 {
            Ordering::Less
        } else if o < 0.0 {
            Ordering::Greater
        } else {
            Ordering::Equal
        }
    } else {
        compare(t, s).reverse()
    }
}

/// Which side of `s` the segment `t` leaves from: the side of its left end, or of its
/// right end where the left end lies on the line of `s`.
fn side(s: (Point, Point), t: (Point, Point)) -> f64 {
    let o = orient(s.0, s.1, t.0);
    if o != 0.0 {
        o
    } else {
        orient(s.0, s.1, t.1)
    }
}

/// Consecutive segments `a → b → c` overlap beyond `b` when collinear and turning back.
fn folds_back(a: Point, b: Point, c: Point) -> bool {
    orient(a, b, c) == 0.0 && (a - b).dot(c - b) > 0.0
}

/// Do the closed segments `ab` and `cd` have a point in common? Exact.
fn segments_meet(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o1 = orient(a, b, c);
    let o2 = orient(a, b, d);
    let o3 = orient(c, d, a);
    let o4 = orient(c, d, b);
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        return true;
    }
    (o1 == 0.0 && on_segment(a, b, c))
        || (o2 == 0.0 && on_segment(a, b, d))
        || (o3 == 0.0 && on_segment(c, d, a))
        || (o4 == 0.0 && on_segment(c, d, b))
}

/// For `p` collinear with `ab`: does it lie on the closed segment?
fn on_segment(a: Point, b: Point, p: Point) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// The quadratic check, only reached if the sweep's order was ever inconsistent.
fn brute_force(segs: &Segments) -> Option<Crossing> {
    let n = segs.len();
    for g in 0..n {
        for h in g + 1..n {
            if segs.meet(g, h) {
                return Some(segs.crossing(g, h));
            }
        }
    }
    None
}

/// The sweep status: segments in vertical order, as sorted chunks.
#[derive(Default)]
struct Status {
    chunks: Vec<Vec<u32>>,
}

impl Status {
    /// Position of the first element not below `s`: (chunk, index).
    fn lower_bound(&self, s: u32, below: &impl Fn(u32, u32) -> Ordering) -> (usize, usize) {
        // First chunk whose last element is not below s.
        let c = self
            .chunks
            .partition_point(|ch| ch.last().is_some_and(|&l| below(l, s) == Ordering::Less));
        if c == self.chunks.len() {
            return (c, 0);
        }
        let i = self.chunks[c].partition_point(|&x| below(x, s) == Ordering::Less);
        (c, i)
    }

    fn prev(&self, c: usize, i: usize) -> Option<u32> {
        if i > 0 {
            return self.chunks.get(c).and_then(|ch| ch.get(i - 1)).copied();
        }
        let mut c = c;
        while c > 0 {
            c -= 1;
            if let Some(&x) = self.chunks[c].last() {
                return Some(x);
            }
        }
        None
    }

    fn at_or_next(&self, c: usize, i: usize) -> Option<u32> {
        let mut c = c;
        let mut i = i;
        while c < self.chunks.len() {
            if let Some(&x) = self.chunks[c].get(i) {
                return Some(x);
            }
            c += 1;
            i = 0;
        }
        None
    }

    /// Inserts `s`; returns its neighbours below and above.
    fn insert(
        &mut self,
        s: u32,
        below: &impl Fn(u32, u32) -> Ordering,
    ) -> (Option<u32>, Option<u32>) {
        let (mut c, mut i) = self.lower_bound(s, below);
        let lo = self.prev(c, i);
        let hi = self.at_or_next(c, i);
        if self.chunks.is_empty() {
            self.chunks.push(Vec::with_capacity(CHUNK));
            c = 0;
            i = 0;
        } else if c == self.chunks.len() {
            c -= 1;
            i = self.chunks[c].len();
        }
        self.chunks[c].insert(i, s);
        if self.chunks[c].len() > CHUNK {
            let tail = self.chunks[c].split_off(CHUNK / 2);
            self.chunks.insert(c + 1, tail);
        }
        (lo, hi)
    }

    /// Removes `s`; returns its former neighbours below and above, or `None` when `s`
    /// was not where the order says it is.
    fn remove(
        &mut self,
        s: u32,
        below: &impl Fn(u32, u32) -> Ordering,
    ) -> Option<(Option<u32>, Option<u32>)> {
        // `s` is at the lower bound, or further on among the segments that compare equal
        // to it (collinear ones, such as consecutive edges on one line, which meet only
        // at their shared vertex); empty chunks are skipped.
        let (mut c, mut i) = self.lower_bound(s, below);
        loop {
            while c < self.chunks.len() && i >= self.chunks[c].len() {
                c += 1;
                i = 0;
            }
            let x = *self.chunks.get(c)?.get(i)?;
            if x == s {
                break;
            }
            if below(x, s) != Ordering::Equal {
                return None;
            }
            i += 1;
        }
        let lo = self.prev(c, i);
        self.chunks[c].remove(i);
        let hi = self.at_or_next(c, i);
        if self.chunks[c].is_empty() {
            self.chunks.remove(c);
        }
        Some((lo, hi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Polygons about the origin at jittered angles and radii, some winding twice, some
    /// with spikes through the center: wherever the linear test says simple, the sweep
    /// agrees; and it says simple for every convex one.
    #[test]
    fn the_star_test_never_passes_what_the_sweep_refuses() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut passed, mut convex) = (0, 0);
        for case in 0..3000 {
            let n = 3 + case % 40;
            let turns = if case % 5 == 0 { 2.0 } else { 1.0 };
            let wild = case % 3 == 0;
            let pts: Vec<Point> = (0..n)
                .map(|k| {
                    let t = std::f64::consts::TAU * turns * (k as f64 + 0.8 * next()) / n as f64;
                    let r = if wild {
                        0.05 + 2.0 * next()
                    } else {
                        1.0 + 0.1 * next()
                    };
                    Point::new(r * t.cos() + 0.3, r * t.sin() - 0.2)
                })
                .collect();
            let reversed: Vec<Point> = pts.iter().rev().copied().collect();
            for p in [&pts, &reversed] {
                if star_simple(p) {
                    passed += 1;
                    assert!(sweep(&[p]).is_none(), "{p:?}");
                }
            }
            let hull = crate::hull::polygon::melkman_by(pts.len(), |i| pts[i]);
            if hull.len() >= 3 {
                convex += 1;
                assert!(star_simple(&hull), "{hull:?}");
            }
        }
        assert!(passed > 1000 && convex > 2000, "{passed} {convex}");
    }

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn square_is_simple_and_bowtie_is_not() {
        let sq = [p(0., 0.), p(1., 0.), p(1., 1.), p(0., 1.)];
        assert_eq!(find_crossing(&sq), None);
        let bow = [p(0., 0.), p(1., 1.), p(1., 0.), p(0., 1.)];
        assert!(find_crossing(&bow).is_some());
    }

    #[test]
    fn touching_and_folding_back_are_caught() {
        // Vertex 4 touches the interior of segment 0.
        let touch = [
            p(0., 0.),
            p(4., 0.),
            p(4., 3.),
            p(2., 3.),
            p(2., 0.),
            p(0., 3.),
        ];
        assert!(find_crossing(&touch).is_some());
        // A spike doubling back on itself.
        let spike = [p(0., 0.), p(2., 0.), p(1., 0.), p(1., 1.)];
        assert!(find_crossing(&spike).is_some());
        // Two vertices at the same place.
        let eight = [
            p(0., 0.),
            p(1., 1.),
            p(2., 0.),
            p(2., 2.),
            p(1., 1.),
            p(0., 2.),
        ];
        assert!(find_crossing(&eight).is_some());
    }

    #[test]
    fn a_segment_is_found_among_collinear_ones_on_removal() {
        // Consecutive edges on one line compare equal; removing the first must find it
        // behind the second instead of giving up (and falling back to brute force).
        let pts = [p(0., 0.), p(1., 0.), p(2., 0.), p(1., 1.)];
        let loops = [&pts[..]];
        let segs = Segments::new(&loops);
        let below = |s: u32, t: u32| compare(segs.sorted(s as usize), segs.sorted(t as usize));
        assert_eq!(below(0, 1), Ordering::Equal);
        let mut status = Status::default();
        status.insert(0, &below);
        status.insert(1, &below);
        assert!(status.remove(0, &below).is_some());
        assert!(status.remove(1, &below).is_some());
        assert_eq!(find_crossing(&pts), None);
    }

    #[test]
    fn sweep_agrees_with_brute_force_on_random_polygons() {
        // A deterministic little generator: random points, some simple, most not.
        let mut s: u64 = 7;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 33) as f64) / (1u64 << 31) as f64
        };
        for case in 0..400 {
            let n = 3 + case % 9;
            let pts: Vec<Point> = (0..n)
                .map(|_| p((rnd() * 6.0).round(), (rnd() * 6.0).round()))
                .collect();
            let sweep = find_crossing(&pts).is_some();
            let loops = [&pts[..]];
            let segs = Segments::new(&loops);
            let brute = repeated_vertex(&segs).is_some() || brute_force(&segs).is_some();
            assert_eq!(sweep, brute, "case {case}: {pts:?}");
        }
    }
}
