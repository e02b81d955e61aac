//! The convex hull of a curved boundary (paper §2.2): concave pieces drop out, and
//! bitangent segments (tangent to two arcs, or through a vertex and tangent to an arc,
//! or through two vertices) become new features.
//!
//! The hull is computed in the language of support functions. Its support function is
//! the upper envelope `h = max(h_A, h_B)` of those of any two convex sets `A`, `B` that
//! cover the boundary's extreme points, and merging two convex hulls is a sweep of the
//! normal angle over both feature lists at once: on each sub-interval the sign of
//! `h_A − h_B` is the Value relation of [`crate::pair`] (certified), the winner's features
//! are kept, and where the sign changes a bitangent segment joins the two.
//!
//! The leaves are the boundary's *convex runs*: maximal chains of straight and convex
//! pieces, turning left at every corner, that close with their chord into a convex
//! curve (total turning `2π`, every turn non-negative). A corner that turns back by a
//! hair between two convex pieces (a near-G1 joint, as rounded coordinates leave at every
//! joint of a smooth curve) does not end a run: it is bridged in place by its bitangent
//! ([`crate::hull::bridge`]), so that a smooth convex curve drawn with rounded coordinates
//! is still one run. Concave pieces never touch the
//! hull (a smooth point of a right-turning arc is crossed by its own tangent), so they
//! only contribute their end points, which the neighbouring runs already hold; a
//! left-turning corner between two concave pieces is a leaf of its own. Leaves are merged
//! pairwise (divide and conquer). A boundary that is one convex run, the common case of
//! a convex curved part, is its own hull and costs one linear pass.

use crate::curve::convex::ConvexArc;
use crate::curve::piece::{Bend, Piece};
use crate::curve::rect::Rect;
use crate::geom::{dir_deriv, lift_into, orient, Point, Vec2, TURN};
use crate::hull::bridge::{near_g1_bridge, Bridge, NEAR_G1};
use crate::hull::feature::{Edge, Hull, Normals};
use crate::pair::{
    drop_slivers, pair_runs, push_run, quick_sign, run_end, Relation, Run, Span, Support,
};
use crate::tolerance::Tolerance;
use std::f64::consts::FRAC_PI_2;

/// An edge of a convex chain under construction.
#[derive(Clone, Debug)]
pub enum HEdge {
    /// A straight edge.
    Seg(Point, Point),
    /// A convex arc (boxed: a chain is mostly segments).
    Arc(Box<ConvexArc>),
}

impl HEdge {
    fn start(&self) -> Point {
        match self {
            HEdge::Seg(a, _) => *a,
            HEdge::Arc(c) => c.bez.point(0.0),
        }
    }

    fn end(&self) -> Point {
        match self {
            HEdge::Seg(_, b) => *b,
            HEdge::Arc(c) => c.bez.point(1.0),
        }
    }

    /// Unit tangents at the start and the end.
    fn tangents(&self) -> (Vec2, Vec2) {
        match self {
            HEdge::Seg(a, b) => {
                let t = (*b - *a).normalize();
                (t, t)
            }
            HEdge::Arc(c) => c.end_tangents(),
        }
    }
}

/// A closed convex chain of edges, or a single point.
#[derive(Clone, Debug)]
struct Chain {
    edges: Vec<HEdge>,
    point: Point,
}

/// What supports a chain over a range of normals.
#[derive(Clone, Copy, Debug)]
enum FK {
    Vertex(Point),
    Seg(Point, Point),
    Arc(usize),
}

#[derive(Clone, Copy, Debug)]
struct Feat {
    lo: f64,
    hi: f64,
    lo_t: Vec2,
    hi_t: Vec2,
    kind: FK,
}

/// The features of a chain with their normal ranges, unwrapped over one turn from the
/// first edge's start normal.
fn feats(c: &Chain) -> Vec<Feat> {
    if c.edges.is_empty() {
        let t = Vec2::new(1.0, 0.0);
        return vec![Feat {
            lo: -FRAC_PI_2,
            hi: -FRAC_PI_2 + TURN,
            lo_t: t,
            hi_t: t,
            kind: FK::Vertex(c.point),
        }];
    }
    let n = c.edges.len();
    let mut out = Vec::with_capacity(2 * n);
    let mut normals = Normals::default();
    let mut ends = Vec::with_capacity(n);
    for e in &c.edges {
        let (t0, t1) = e.tangents();
        let a0 = normals.next(t0);
        let a1 = normals.next(t1);
        ends.push((a0, a1, t0, t1));
    }
    let first = ends[0].0;
    for (i, e) in c.edges.iter().enumerate() {
        let (a0, a1, t0, t1) = ends[i];
        out.push(Feat {
            lo: a0,
            hi: a1,
            lo_t: t0,
            hi_t: t1,
            kind: match e {
                HEdge::Seg(p, q) => FK::Seg(*p, *q),
                HEdge::Arc(_) => FK::Arc(i),
            },
        });
        let (b0, bt) = if i + 1 < n {
            (ends[i + 1].0, ends[i + 1].2)
        } else {
            (first + TURN, ends[0].2)
        };
        out.push(Feat {
            lo: a1,
            hi: b0.max(a1),
            lo_t: t1,
            hi_t: bt,
            kind: FK::Vertex(e.end()),
        });
    }
    out
}

/// A box holding a feature.
fn feat_box(c: &Chain, f: &Feat) -> Rect {
    match f.kind {
        FK::Vertex(p) | FK::Seg(p, _) => Rect::point(p),
        FK::Arc(i) => match &c.edges[i] {
            HEdge::Arc(a) => a.bbox,
            HEdge::Seg(p, _) => Rect::point(*p),
        },
    }
}

/// The chain's support as a pair-function feature over `[lo, hi]` of normals.
fn support<'a>(c: &'a Chain, f: &Feat, lo_t: Vec2, hi_t: Vec2) -> Support<'a> {
    match f.kind {
        FK::Vertex(p) => Support::Point(p),
        FK::Seg(p, _) => Support::Point(p),
        FK::Arc(i) => {
            let HEdge::Arc(a) = &c.edges[i] else {
                unreachable!("feature kinds follow the edges")
            };
            let t0 = if lo_t == f.lo_t { 0.0 } else { a.t_at(lo_t) };
            let t1 = if hi_t == f.hi_t { 1.0 } else { a.t_at(hi_t) };
            Support::Arc { arc: a, t0, t1 }
        }
    }
}

/// Iterates a feature list lifted by whole turns: the feature holding `phi` and then the
/// following ones; yields `(index, offset)`.
fn locate(fs: &[Feat], phi: f64) -> (usize, f64) {
    let base = fs[0].lo;
    let lifted = lift_into(phi, base, TURN);
    let off = phi - lifted;
    let i = fs
        .partition_point(|f| f.lo <= lifted)
        .saturating_sub(1)
        .min(fs.len() - 1);
    (i, off)
}

/// The support set of a chain at normal `phi`: its first and last points in
/// counterclockwise order (equal unless an edge lies flush).
fn support_ends(c: &Chain, fs: &[Feat], phi: f64, tol: f64) -> (Point, Point) {
    let (i, off) = locate(fs, phi);
    let n = fs.len();
    // A segment lying flush within the tolerance, at or next to the located feature.
    let candidates = [
        ((i + n - 1) % n, if i == 0 { off - TURN } else { off }),
        (i, off),
        ((i + 1) % n, if i + 1 == n { off + TURN } else { off }),
    ];
    for (j, o) in candidates {
        if let FK::Seg(p, q) = fs[j].kind {
            if (fs[j].lo + o - phi).abs() <= tol {
                return (p, q);
            }
        }
    }
    let p = point_at(c, &fs[i], phi - off);
    (p, p)
}

fn point_at(c: &Chain, f: &Feat, phi: f64) -> Point {
    match f.kind {
        FK::Vertex(p) => p,
        FK::Seg(p, _) => p,
        FK::Arc(i) => {
            let HEdge::Arc(a) = &c.edges[i] else {
                unreachable!("feature kinds follow the edges")
            };
            let t = if phi <= f.lo {
                0.0
            } else if phi >= f.hi {
                1.0
            } else {
                a.t_at(dir_deriv(phi))
            };
            a.bez.point(t)
        }
    }
}

/// The hull of two convex chains.
fn merge(a: &Chain, b: &Chain, tol: &Tolerance) -> Chain {
    crate::cancel::checkpoint();
    let fa = feats(a);
    let fb = feats(b);
    let start = fa[0].lo;
    let end = start + TURN;
    let (mut ib, mut off_b) = locate(&fb, start);
    let mut ia = 0usize;
    let mut cur = start;
    let mut cur_t = fa[0].lo_t;
    let mut runs: Vec<Run> = Vec::new();
    let nb = fb.len();
    for _ in 0..(2 * (fa.len() + nb) + 8) {
        if cur >= end - tol.angle {
            break;
        }
        let na = fa[ia].hi;
        let nbh = fb[ib].hi + off_b;
        let next = na.min(nbh).min(end);
        let next_t = if end < na.min(nbh) {
            fa[0].lo_t
        } else if na <= nbh {
            fa[ia].hi_t
        } else {
            fb[ib].hi_t
        };
        if next - cur > tol.angle {
            let span = Span {
                lo: cur,
                hi: next,
                lo_t: cur_t,
                hi_t: next_t,
            };
            let decided = quick_sign(
                feat_box(a, &fa[ia]),
                feat_box(b, &fb[ib]),
                &span,
                Relation::Value,
            );
            if let Some(s) = decided {
                push_run(&mut runs, cur, s);
            } else {
                let sa = support(a, &fa[ia], cur_t, next_t);
                let sb = support(b, &fb[ib], cur_t, next_t);
                // Where the two support functions agree to rounding over a stretch (one
                // arc given twice), either is the hull's: the tie goes to the first.
                if let Err(u) = pair_runs(sa, sb, Relation::Value, &span, tol, &mut runs) {
                    push_run(&mut runs, u.at, 1);
                }
            }
        }
        if next > cur {
            cur = next;
            cur_t = next_t;
        }
        if na <= next + tol.angle && ia + 1 < fa.len() {
            ia += 1;
        }
        if nbh <= next + tol.angle {
            ib += 1;
            if ib == nb {
                ib = 0;
                off_b += TURN;
            }
        }
    }
    for r in &mut runs {
        if r.sign == 0 {
            r.sign = 1;
        }
    }
    // Merge equal neighbours, around the circle, without slivers: where the chains cross
    // at a bitangent, rounding may flip the sign back and forth within a few ulps, and
    // a sliver would emit a segment there and back.
    let mut m: Vec<Run> = Vec::with_capacity(runs.len());
    for r in runs {
        push_run(&mut m, r.start, r.sign);
    }
    let m = drop_slivers(&m, TURN, tol.sliver);
    if m.len() <= 1 {
        return if m.first().is_none_or(|r| r.sign > 0) {
            a.clone()
        } else {
            b.clone()
        };
    }
    let k = m.len();
    let mut edges: Vec<HEdge> = Vec::new();
    for i in 0..k {
        let (c, fs) = if m[i].sign > 0 { (a, &fa) } else { (b, &fb) };
        let (oc, ofs) = if m[i].sign > 0 { (b, &fb) } else { (a, &fa) };
        let lo = m[i].start;
        let hi = run_end(&m, i, TURN);
        emit_range(c, fs, lo, hi, tol, &mut edges);
        let (p, _) = support_ends(c, fs, hi, tol.angle);
        let (_, q) = support_ends(oc, ofs, hi, tol.angle);
        edges.push(HEdge::Seg(p, q));
    }
    clean(edges, tol)
}

/// Appends a chain's edges over the normals `(lo, hi)`: segments with their normal
/// strictly inside, arcs cut to the range.
fn emit_range(c: &Chain, fs: &[Feat], lo: f64, hi: f64, tol: &Tolerance, out: &mut Vec<HEdge>) {
    let (mut i, mut off) = locate(fs, lo);
    let n = fs.len();
    for _ in 0..=n + 1 {
        let f = fs[i];
        let (flo, fhi) = (f.lo + off, f.hi + off);
        if flo >= hi - tol.angle {
            break;
        }
        match f.kind {
            FK::Seg(p, q) => {
                if flo > lo + tol.angle && flo < hi - tol.angle {
                    out.push(HEdge::Seg(p, q));
                }
            }
            FK::Arc(j) => {
                let (x, y) = (flo.max(lo), fhi.min(hi));
                if y - x > tol.angle {
                    let HEdge::Arc(a) = &c.edges[j] else {
                        unreachable!("feature kinds follow the edges")
                    };
                    let t0 = if x <= flo { 0.0 } else { a.t_at(dir_deriv(x)) };
                    let t1 = if y >= fhi { 1.0 } else { a.t_at(dir_deriv(y)) };
                    if t1 > t0 {
                        out.push(HEdge::Arc(Box::new(a.sub(t0, t1))));
                    }
                }
            }
            FK::Vertex(_) => {}
        }
        i += 1;
        if i == n {
            i = 0;
            off += TURN;
        }
    }
}

/// Drops zero-length segments, merges collinear ones, snaps segment ends to their
/// neighbours.
fn clean(edges: Vec<HEdge>, tol: &Tolerance) -> Chain {
    // Where the chain is, even if every edge is too short to keep (a run of slivers
    // between two concave arcs is then a point of the hull, never the origin).
    let at = edges.first().map(HEdge::start);
    let mut out: Vec<HEdge> = Vec::with_capacity(edges.len());
    for e in edges {
        if let HEdge::Seg(a, b) = e {
            // Only segments within rounding of nothing: a thin part's width (1e-9 of its
            // length) is a real edge.
            if (b - a).hypot() <= tol.point {
                continue;
            }
            if let Some(HEdge::Seg(p, q)) = out.last_mut() {
                if orient(*p, *q, b) == 0.0 && (*q - *p).dot(b - a) > 0.0 {
                    *q = b;
                    continue;
                }
            }
        }
        out.push(e);
    }
    // The last and first segments may be collinear too.
    while out.len() > 2 {
        let (HEdge::Seg(p, q), HEdge::Seg(a, b)) = (&out[out.len() - 1], &out[0]) else {
            break;
        };
        if orient(*p, *q, *b) == 0.0 && (*q - *p).dot(*b - *a) > 0.0 {
            let p = *p;
            let b = *b;
            out.pop();
            out[0] = HEdge::Seg(p, b);
        } else {
            break;
        }
    }
    let point = out.first().map(HEdge::start).or(at).unwrap_or(Point::ZERO);
    let n = out.len();
    for i in 0..n {
        let prev_end = out[(i + n - 1) % n].end();
        if let HEdge::Seg(a, _) = &mut out[i] {
            *a = prev_end;
        }
    }
    if n == 1 {
        // A lone segment's chain goes there and back.
        if let HEdge::Seg(a, b) = out[0] {
            out.push(HEdge::Seg(b, a));
        }
    }
    Chain { edges: out, point }
}

/// The turn from direction `a` to direction `b`, in `(−π, π]`.
fn turn(a: Vec2, b: Vec2) -> f64 {
    a.cross(b).atan2(a.dot(b))
}

/// Corner turns below this (radians) count as smooth, not reflex.
const SMOOTH: f64 = 1e-9;

/// The convex hull of a closed counterclockwise boundary of pieces.
pub fn curved_hull(pieces: &[Piece], tol: &Tolerance) -> Hull {
    let mut leaves = leaves(pieces, tol);
    let chain = if leaves.len() == 1 {
        leaves.pop().expect("one leaf")
    } else {
        merge_all(&leaves, tol)
    };
    hull_of_chain(chain)
}

/// The leaves of the divide-and-conquer merge: the whole boundary as one closed convex
/// chain where it is one convex run (every joint turning left, smooth to rounding, or
/// bridged, and one turn in all: one linear pass), else its convex runs.
fn leaves(pieces: &[Piece], tol: &Tolerance) -> Vec<Chain> {
    let n = pieces.len();
    let eligible = |p: &Piece| match p {
        Piece::Segment { .. } => true,
        Piece::Curve(c) => c.bend == Bend::Convex,
    };
    // The turn at every joint, once (joint `i` ends piece `i`).
    let corners: Vec<f64> = (0..n)
        .map(|i| turn(pieces[i].end_tangent(), pieces[(i + 1) % n].start_tangent()))
        .collect();
    let piece_turn = |p: &Piece| -> f64 {
        match p {
            Piece::Segment { .. } => 0.0,
            Piece::Curve(c) => turn(c.bez.end_tangent(false), c.bez.end_tangent(true)),
        }
    };
    // Near-G1 reflex joints between convex pieces, bridged in place (see
    // [`near_g1_bridge`]): a run goes on through them.
    let bridges: Vec<Option<Bridge>> = (0..n)
        .map(|i| {
            let c = corners[i];
            if n < 3 || !(-NEAR_G1..-SMOOTH).contains(&c) {
                return None;
            }
            match (&pieces[i], &pieces[(i + 1) % n]) {
                (Piece::Curve(a), Piece::Curve(b))
                    if a.bend == Bend::Convex && b.bend == Bend::Convex =>
                {
                    near_g1_bridge(a, b)
                }
                _ => None,
            }
        })
        .collect();
    let joints = Joints {
        corners: &corners,
        bridges: &bridges,
    };
    // One convex run around the whole boundary: the boundary is its own hull.
    if pieces.iter().all(eligible) && (0..n).all(|i| joints.left(i)) {
        let total: f64 = pieces.iter().map(piece_turn).sum::<f64>()
            + (0..n).map(|i| joints.turning(i)).sum::<f64>();
        if (total - TURN).abs() < 1e-6 {
            let all: Vec<usize> = (0..n).collect();
            return vec![clean(run_edges(pieces, &all, &bridges, true), tol)];
        }
    }
    convex_runs(pieces, &eligible, &joints, &piece_turn, tol)
}

/// The joints of a boundary: the turn at each (joint `i` ends piece `i`), and the
/// near-G1 reflex joints bridged in place.
struct Joints<'a> {
    corners: &'a [f64],
    bridges: &'a [Option<Bridge>],
}

impl Joints<'_> {
    /// Whether a run may go on through joint `i`: it turns left, is smooth to rounding, or
    /// is bridged.
    fn left(&self, i: usize) -> bool {
        self.corners[i] >= -SMOOTH || self.bridges[i].is_some()
    }

    /// The turn that joint `i` adds to a run's turning: its own where bridged (the
    /// bridged chain turns back by the joint's `δ` along the cut-off stretches), none
    /// where it turns right within rounding.
    fn turning(&self, i: usize) -> f64 {
        let c = self.corners[i];
        if self.bridges[i].is_some() {
            c
        } else {
            c.max(0.0)
        }
    }
}

/// The edges of the consecutive pieces `run` (indices in boundary order), with every
/// bridged joint between two of them cut to its bitangent; `closed`: the run is the whole
/// boundary, and its last joint, back to the first piece, is inside it too.
fn run_edges(
    pieces: &[Piece],
    run: &[usize],
    bridges: &[Option<Bridge>],
    closed: bool,
) -> Vec<HEdge> {
    let n = pieces.len();
    let k = run.len();
    let mut edges: Vec<HEdge> = Vec::with_capacity(k + 8);
    let mut first_start: Option<Point> = None;
    for (j, &i) in run.iter().enumerate() {
        let before = if j > 0 || closed {
            bridges[(i + n - 1) % n]
        } else {
            None
        };
        let after = if j + 1 < k || closed {
            bridges[i]
        } else {
            None
        };
        let e = match &pieces[i] {
            Piece::Segment { from, to, .. } => HEdge::Seg(*from, *to),
            Piece::Curve(c) => {
                let (t0, t1) = (before.map_or(0.0, |b| b.tb), after.map_or(1.0, |b| b.ta));
                let source = if t0 > 0.0 || t1 < 1.0 {
                    c.source.over(t0, t1)
                } else {
                    c.source
                };
                HEdge::Arc(Box::new(ConvexArc::new(
                    c.bez.sub(t0, t1),
                    c.circle,
                    source,
                )))
            }
        };
        if before.is_some() {
            match edges.last() {
                // The bitangent, from where the piece before was cut to where this one is.
                Some(prev) => edges.push(HEdge::Seg(prev.end(), e.start())),
                None => first_start = Some(e.start()),
            }
        }
        edges.push(e);
    }
    if let (Some(start), Some(last)) = (first_start, edges.last()) {
        // The closed run's last joint, back to the first piece.
        edges.push(HEdge::Seg(last.end(), start));
    }
    edges
}

/// The leaves: convex runs closed by their chords, and left-turning corners between
/// concave pieces.
fn convex_runs(
    pieces: &[Piece],
    eligible: &dyn Fn(&Piece) -> bool,
    joints: &Joints,
    piece_turn: &dyn Fn(&Piece) -> f64,
    tol: &Tolerance,
) -> Vec<Chain> {
    let n = pieces.len();
    let corner = |i: usize| joints.corners[i];
    // Start where a run must break: after an ineligible piece or a reflex corner.
    let s = (0..n)
        .find(|&i| {
            let prev = (i + n - 1) % n;
            !eligible(&pieces[prev]) || !eligible(&pieces[i]) || !joints.left(prev)
        })
        .unwrap_or(0);
    let mut leaves = Vec::new();
    let mut run: Vec<usize> = Vec::new();
    let mut turning = 0.0;
    let close = |run: &[usize], leaves: &mut Vec<Chain>| {
        if run.is_empty() {
            return;
        }
        let mut edges = run_edges(pieces, run, joints.bridges, false);
        let (a, b) = (pieces[run[0]].start(), pieces[run[run.len() - 1]].end());
        edges.push(HEdge::Seg(b, a));
        leaves.push(clean(edges, tol));
    };
    for k in 0..n {
        let i = (s + k) % n;
        let prev = (i + n - 1) % n;
        let p = &pieces[i];
        if !eligible(p) {
            close(&run, &mut leaves);
            run.clear();
            // A left-turning corner between two concave pieces is a point of the hull.
            if !eligible(&pieces[prev]) && corner(prev) > SMOOTH {
                leaves.push(Chain {
                    edges: vec![],
                    point: p.start(),
                });
            }
            continue;
        }
        let extend = !run.is_empty() && joints.left(prev) && {
            let t = turning + joints.turning(prev) + piece_turn(p);
            in_convex_position(
                pieces[run[0]].start(),
                pieces[run[0]].start_tangent(),
                p.end(),
                p.end_tangent(),
                t,
            )
        };
        if extend {
            turning += joints.turning(prev) + piece_turn(p);
            run.push(i);
        } else {
            close(&run, &mut leaves);
            run.clear();
            run.push(i);
            turning = piece_turn(p);
        }
    }
    close(&run, &mut leaves);
    leaves
}

/// Does a locally convex chain from `s` (tangent `ts`) to `e` (tangent `te`) that turns
/// by `turning` close with its chord into a convex curve? The two turns onto and off the
/// chord are measured counterclockwise in `[0, 2π)` (a nearly straight chain turns by
/// nearly π at both ends, where a turn in `(−π, π]` would flip sign with rounding); the
/// closed curve is convex when the turns add up to one turn.
fn in_convex_position(s: Point, ts: Vec2, e: Point, te: Vec2, turning: f64) -> bool {
    let c = s - e;
    if c.hypot2() == 0.0 {
        return false;
    }
    let ccw = |a: Vec2, b: Vec2| turn(a, b).rem_euclid(TURN);
    (turning + ccw(te, c) + ccw(c, ts) - TURN).abs() < 1e-6
}

fn merge_all(leaves: &[Chain], tol: &Tolerance) -> Chain {
    match leaves.len() {
        0 => Chain {
            edges: vec![],
            point: Point::ZERO,
        },
        1 => leaves[0].clone(),
        n => {
            let (l, r) = leaves.split_at(n / 2);
            merge(&merge_all(l, tol), &merge_all(r, tol), tol)
        }
    }
}

/// The hull's feature list from a convex chain (its arcs moved into the hull, not
/// copied).
fn hull_of_chain(c: Chain) -> Hull {
    let vertices: Vec<Point> = c.edges.iter().map(HEdge::start).collect();
    let mut breaks = Vec::with_capacity(2 * c.edges.len() + 1);
    let mut tangents = Vec::with_capacity(2 * c.edges.len() + 1);
    let mut normals = Normals::default();
    for e in &c.edges {
        let (t0, t1) = e.tangents();
        for t in [t0, t1] {
            breaks.push(normals.next(t));
            tangents.push(t);
        }
    }
    if let Some(&b0) = breaks.first() {
        breaks.push(b0 + TURN);
        tangents.push(tangents[0]);
    }
    let edges: Vec<Edge> = c
        .edges
        .into_iter()
        .map(|e| match e {
            HEdge::Seg(..) => Edge::Segment,
            HEdge::Arc(a) => Edge::Arc(a),
        })
        .collect();
    Hull {
        vertices,
        edges,
        breaks,
        tangents,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::piece::pieces_of_arcs;
    use crate::curve::{Arc, RationalBezier};
    use crate::geom::Vec2;
    use crate::part::boundary::Part;
    use crate::part::LoopInput;

    /// The three-lobed curve `r = 1000 (1 + 0.05 cos 3t)` as `n` Hermite cubics, its
    /// coordinates written to six decimals: kinks of about `10⁻⁷` rad at every joint, half
    /// of them turning right.
    fn rounded_lobes(n: usize) -> Part {
        let c = |t: f64| {
            let (r, dr) = (
                1000.0 * (1.0 + 0.05 * (3.0 * t).cos()),
                -150.0 * (3.0 * t).sin(),
            );
            let (s, co) = t.sin_cos();
            (
                Point::new(r * co, r * s),
                Vec2::new(dr * co - r * s, dr * s + r * co),
            )
        };
        let w = |p: Point| {
            let r = |v: f64| format!("{v:.6}").parse::<f64>().expect("a number");
            Point::new(r(p.x), r(p.y))
        };
        let h = TURN / n as f64;
        let arcs = (0..n)
            .map(|i| {
                let ((p0, d0), (p3, d3)) = (c(i as f64 * h), c(((i + 1) % n) as f64 * h));
                let ps = [p0, p0 + d0 * (h / 3.0), p3 - d3 * (h / 3.0), p3].map(w);
                Arc::Bezier(RationalBezier::from_points(&ps))
            })
            .collect();
        Part::new("lobes", None, LoopInput::Arcs(arcs), vec![], None).expect("valid")
    }

    /// Rounding leaves hundreds of reflex joints of `10⁻⁷` rad; bridged in place, the
    /// convex curve is still one convex run, its own hull in one pass, not hundreds of
    /// leaves merged pairwise over pairs of pieces whose support functions differ by
    /// `10⁻¹²` (issue 15).
    #[test]
    fn a_rounded_smooth_convex_curve_is_one_convex_run() {
        let part = rounded_lobes(600);
        let pieces =
            pieces_of_arcs(&part.outline.arcs, &part.outline.origin, "boundary").expect("pieces");
        let n = pieces.len();
        let reflex = (0..n)
            .filter(|&i| {
                turn(pieces[i].end_tangent(), pieces[(i + 1) % n].start_tangent()) < -SMOOTH
            })
            .count();
        assert!(reflex > 100, "{reflex} reflex joints");
        let leaves = leaves(&pieces, &part.tolerance);
        assert_eq!(leaves.len(), 1);
        // The chain is the hull: every boundary point within it, on its support lines.
        let hull = hull_of_chain(leaves[0].clone());
        let segments = hull
            .edges
            .iter()
            .filter(|e| matches!(e, Edge::Segment))
            .count();
        assert!(segments >= reflex, "{segments} bitangents");
        for k in 0..3600 {
            let phi = k as f64 / 3600.0 * TURN;
            let u = crate::geom::dir(phi);
            let brute = pieces
                .iter()
                .flat_map(|p| {
                    let Piece::Curve(c) = p else {
                        unreachable!("a curve")
                    };
                    (0..=8).map(move |j| c.bez.point(j as f64 / 8.0).to_vec2().dot(u))
                })
                .fold(f64::NEG_INFINITY, f64::max);
            assert!(brute <= hull.support_value(phi) + 1e-9, "φ {phi}");
        }
    }
}
