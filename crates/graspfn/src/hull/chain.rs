//! The convex chains of the curved hull's merge (`hull::curved`): closed chains of
//! straight and convex edges, their features with the normal ranges where each
//! supports the chain, the support point and set at a normal, and the edges over a
//! range of normals, cleaned of slivers.

use crate::curve::convex::ConvexArc;
use crate::curve::rect::Rect;
use crate::geom::{dir_deriv, lift_into, orient, Point, Vec2, TURN};
use crate::hull::feature::Normals;
use crate::pair::Support;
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
    pub(crate) fn start(&self) -> Point {
        match self {
            HEdge::Seg(a, _) => *a,
            HEdge::Arc(c) => c.bez.point(0.0),
        }
    }

    pub(crate) fn end(&self) -> Point {
        match self {
            HEdge::Seg(_, b) => *b,
            HEdge::Arc(c) => c.bez.point(1.0),
        }
    }

    /// Unit tangents at the start and the end.
    pub(crate) fn tangents(&self) -> (Vec2, Vec2) {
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
pub(crate) struct Chain {
    pub(crate) edges: Vec<HEdge>,
    pub(crate) point: Point,
}

/// What supports a chain over a range of normals.
#[derive(Clone, Copy, Debug)]
pub(crate) enum FK {
    Vertex(Point),
    Seg(Point, Point),
    Arc(usize),
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Feat {
    pub(crate) lo: f64,
    pub(crate) hi: f64,
    pub(crate) lo_t: Vec2,
    pub(crate) hi_t: Vec2,
    pub(crate) kind: FK,
}

/// The features of a chain with their normal ranges, unwrapped over one turn from the
/// first edge's start normal.
pub(crate) fn feats(c: &Chain) -> Vec<Feat> {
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
pub(crate) fn feat_box(c: &Chain, f: &Feat) -> Rect {
    match f.kind {
        FK::Vertex(p) | FK::Seg(p, _) => Rect::point(p),
        FK::Arc(i) => match &c.edges[i] {
            HEdge::Arc(a) => a.bbox,
            HEdge::Seg(p, _) => Rect::point(*p),
        },
    }
}

/// The chain's support as a pair-function feature over `[lo, hi]` of normals.
pub(crate) fn support<'a>(c: &'a Chain, f: &Feat, lo_t: Vec2, hi_t: Vec2) -> Support<'a> {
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
pub(crate) fn locate(fs: &[Feat], phi: f64) -> (usize, f64) {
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
pub(crate) fn support_ends(c: &Chain, fs: &[Feat], phi: f64, tol: f64) -> (Point, Point) {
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

pub(crate) fn point_at(c: &Chain, f: &Feat, phi: f64) -> Point {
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

/// Appends a chain's edges over the normals `(lo, hi)`: segments with their normal
/// strictly inside, arcs cut to the range.
pub(crate) fn emit_range(
    c: &Chain,
    fs: &[Feat],
    lo: f64,
    hi: f64,
    tol: &Tolerance,
    out: &mut Vec<HEdge>,
) {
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
pub(crate) fn clean(edges: Vec<HEdge>, tol: &Tolerance) -> Chain {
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
