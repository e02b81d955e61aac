//! The leaves of the curved hull's merge (`hull::curved`): a boundary's convex runs,
//! maximal chains of straight and convex pieces turning left at every corner (near-G1
//! reflex joints bridged in place, `hull::bridge`) that close with their chord into a
//! convex curve, and left-turning corners between concave pieces; or the whole boundary
//! as one closed chain where it is one convex run.

use crate::curve::convex::ConvexArc;
use crate::curve::piece::{Bend, Piece};
use crate::geom::{Point, Vec2, TURN};
use crate::hull::bridge::{near_g1_bridge, Bridge, NEAR_G1};
use crate::hull::chain::{clean, Chain, HEdge};
use crate::tolerance::Tolerance;

/// The turn from direction `a` to direction `b`, in `(−π, π]`.
pub(crate) fn turn(a: Vec2, b: Vec2) -> f64 {
    a.cross(b).atan2(a.dot(b))
}

/// Corner turns below this (radians) count as smooth, not reflex.
pub(crate) const SMOOTH: f64 = 1e-9;

/// The leaves of the divide-and-conquer merge: the whole boundary as one closed convex
/// chain where it is one convex run (every joint turning left, smooth to rounding, or
/// bridged, and one turn in all: one linear pass), else its convex runs.
pub(crate) fn leaves(pieces: &[Piece], tol: &Tolerance) -> Vec<Chain> {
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
pub(crate) struct Joints<'a> {
    corners: &'a [f64],
    bridges: &'a [Option<Bridge>],
}

impl Joints<'_> {
    /// Whether a run may go on through joint `i`: it turns left, is smooth to rounding, or
    /// is bridged.
    pub(crate) fn left(&self, i: usize) -> bool {
        self.corners[i] >= -SMOOTH || self.bridges[i].is_some()
    }

    /// The turn that joint `i` adds to a run's turning: its own where bridged (the
    /// bridged chain turns back by the joint's `δ` along the cut-off stretches), none
    /// where it turns right within rounding.
    pub(crate) fn turning(&self, i: usize) -> f64 {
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
pub(crate) fn run_edges(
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
pub(crate) fn convex_runs(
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
pub(crate) fn in_convex_position(s: Point, ts: Vec2, e: Point, te: Vec2, turning: f64) -> bool {
    let c = s - e;
    if c.hypot2() == 0.0 {
        return false;
    }
    let ccw = |a: Vec2, b: Vec2| turn(a, b).rem_euclid(TURN);
    (turning + ccw(te, c) + ccw(c, ts) - TURN).abs() < 1e-6
}
