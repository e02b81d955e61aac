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
//!
//! The chains and their features are in [`crate::hull::chain`], the leaves in
//! [`crate::hull::runs`]; this module merges them.

use crate::curve::piece::Piece;
use crate::geom::{Point, TURN};
use crate::hull::chain::{
    clean, emit_range, feat_box, feats, locate, support, support_ends, Chain, HEdge,
};
use crate::hull::feature::{Edge, Hull, Normals};
use crate::hull::runs::leaves;
use crate::pair::{drop_slivers, pair_runs, push_run, quick_sign, run_end, Relation, Run, Span};
use crate::tolerance::Tolerance;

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
    use crate::hull::runs::{turn, SMOOTH};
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
