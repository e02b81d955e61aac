//! The curve stage: the arcs that bound a part and everything graspfn computes on one
//! arc alone (paper §2.2, "Part Assumptions").
//!
//! Takes the arcs of a part file (segments, polynomial, rational and Bézier arcs,
//! circular arcs) and gives their exact rational Bézier form, their geometry
//! (points, hodographs, curvature polynomials, enclosures), certified real roots of
//! polynomials in Bernstein form, quadrature over a parameter, and the cut of every arc
//! into *small* pieces (no two points with parallel tangents), each straight, convex or
//! concave: the pieces that the hull and the feature pairs work on.
//!
//! | module | what |
//! |---|---|
//! | [`arc`] | the arc types of the part file, and where each arc came from |
//! | [`bezier`] | rational Bézier geometry in homogeneous form |
//! | [`rect`] | boxes that enclose curves, with certified products |
//! | [`bernstein`] | polynomials in Bernstein form and their certified real roots |
//! | [`dd`] | double-double arithmetic for the evaluations doubles cannot decide |
//! | [`quadrature`] | Gauss–Legendre and adaptive quadrature over a parameter |
//! | [`piece`] | arcs cut into small convex or concave pieces |
//! | [`convex`] | a convex arc of the hull and its certified support queries |

pub mod arc;
pub mod bernstein;
pub mod bezier;
pub mod convex;
pub mod dd;
pub mod piece;
pub mod quadrature;
pub mod rect;

pub use arc::{Arc, ArcOrigin, CircularArc, RationalBezier, MAX_DEGREE};
pub use bernstein::{Bernstein, Roots};
pub use rect::Rect;
