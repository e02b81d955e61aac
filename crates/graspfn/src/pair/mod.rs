//! The feature-pair stage (paper §3.1): the sign of a function of two supporting features over
//! an interval of normal angles, with its roots certified.
//!
//! Two relations occur, with `A(φ)` the support point of the first feature at normal
//! `φ` and `B` that of the second:
//!
//! * **Slope**, `B` at the opposite normal `φ + π` (or a fixed point, the center of mass):
//!   `d'(φ) = (A − B)·u'(φ)`, whose zeros are the extrema of the diameter (or radius).
//!   For an arc and a vertex `W` it vanishes where the arc's normal passes through `W`,
//!   the paper's equation (2): `P'(t)·(P(t) − W) = 0`; for two arcs where both normals
//!   lie on the chord, equations (1).
//! * **Value**, `B` at the same normal: `Δ(φ) = (A − B)·u(φ) = h_A(φ) − h_B(φ)`, whose zeros
//!   are common tangent lines: the bitangents of the convex hull.
//!
//! Vertex pairs are solved in closed form. An arc against a point gives one polynomial in
//! the arc's parameter (its homogeneous numerator, sign-preserving since weights are
//! positive), isolated by Bernstein subdivision. Two arcs are parametrised by the first
//! arc's parameter `u`, the second's `v(u)` tied to it by the parallel-tangent condition
//! (monotone, computed by safeguarded inversion); the function is bounded over every
//! parameter interval by boxes of the sub-curves' control points, intervals whose bound
//! keeps its sign are excluded, and the rest are bisected down to `1e-14` in `u`.
//!
//! Whatever finds the roots, signs are then taken at points between them, so each run's
//! sign is decided where the function is far from zero; roots closer than the angle
//! tolerance are one.
//!
//! Takes two supporting features (points, or convex arcs over a parameter range) and an
//! interval of normals, and gives the sign runs of the pair function there. The
//! extrema stage uses the slope on antipodal pairs; the curved hull uses the value.
//!
//! | module | what |
//! |---|---|
//! | [`span`] | supports, relations, spans and the box test |
//! | [`run`] | sign runs and their circular lists |
//! | [`vertex`] | vertex pairs in closed form |
//! | [`arc_vertex`] | an arc against a point: equation (2) |
//! | [`arc_arc`] | two arcs: equations (1) |

pub mod arc_arc;
pub mod arc_vertex;
pub mod run;
pub mod span;
pub mod vertex;

use crate::tolerance::Tolerance;
pub use arc_arc::Unresolved;
pub use run::{drop_slivers, push_run, run_end, Run};
pub use span::{quick_sign, Relation, Span, Support};

/// Appends the sign runs of the pair function over the span; refuses (an
/// [`Unresolved`] error) where rounding keeps a root from its promised precision.
pub fn pair_runs(
    a: Support,
    b: Support,
    rel: Relation,
    span: &Span,
    tol: &Tolerance,
    out: &mut Vec<Run>,
) -> Result<(), Unresolved> {
    crate::cancel::checkpoint();
    match (a, b) {
        (Support::Point(p), Support::Point(q)) => {
            match rel {
                Relation::Slope => vertex::point_slope(p - q, span, tol.angle, out),
                Relation::Value => vertex::point_value(p - q, span, tol.angle, out),
            }
            Ok(())
        }
        (Support::Arc { arc, t0, t1 }, Support::Point(q)) => {
            arc_vertex::arc_point(arc, t0, t1, q, rel, true, span, tol, out);
            Ok(())
        }
        (Support::Point(p), Support::Arc { arc, t0, t1 }) => {
            arc_vertex::arc_point(arc, t0, t1, p, rel, false, span, tol, out);
            Ok(())
        }
        (
            Support::Arc {
                arc: aa,
                t0: u0,
                t1: u1,
            },
            Support::Arc {
                arc: bb,
                t0: v0,
                t1: v1,
            },
        ) => arc_arc::arc_arc(aa, (u0, u1), bb, (v0, v1), rel, span, tol, out),
    }
}
