//! Push-grasp plans for a center of mass anywhere in a disc of radius `ρ` about the
//! nominal one (issue 13: non-uniform density, inserts), for polygons.
//!
//! **Where a push may stop.** The radius function about `c` is `r_c(φ) = (A(φ) − c)·u(φ)`
//! (`A` the support point in normal direction `φ`), so `r_c′ = r₀′ − (c − c₀)·u′` and,
//! with `|u′| = 1`, `|r_c′ − r₀′| ≤ ρ`. Where `r₀′ < −ρ` every `r_c` falls and the part
//! turns forwards; where `r₀′ > ρ` it turns back; only in the *bands* `|r₀′| ≤ ρ` may it
//! stop. For a polygon, vertex `v` supports an interval of normals on which
//! `r₀′(φ) = |v − c₀| sin(ψ − φ)` (`ψ` the direction of `v − c₀`), so its band is
//! `|φ − ψ| ≤ asin(ρ / |v − c₀|)` in closed form; at an edge's normal `r₀′` jumps up by the
//! edge's length, and a jump from below `−ρ` to above `ρ` is a band of width zero (the part
//! rests on that edge whatever `c`).
//!
//! Where `r₀′` is below `−ρ`, above `ρ` or in the band, every member turns forwards, back
//! or may stop: the stretches of [`crate::plan::envelope`], whose envelope
//! `[P⁻(θ), P⁺(θ)]` holds the outcomes of a push for every member. The squeeze that
//! follows does not depend on `c`: the push-grasp's envelope is `[S(P⁻(θ)), S(P⁺(θ))]`.
//!
//! **Plans** are Goldberg's backward chain on that envelope ([`crate::plan::envelope`]).
//! Bands are widened by [`BAND_PAD`] against rounding. Curved parts are refused.

use crate::error::NoPlan;
use crate::geom::{wrap, Point, HALF_TURN, TURN};
use crate::hull::Hull;
use crate::plan::envelope::{plan_on, Envelope, Stretch, Turn};
use crate::plan::goldberg::{Plan, PlanKind};
use crate::transfer::Transfer;

/// What the planner takes of a part's analysis (`Analysis::com_part`): its hull and
/// center of mass (in the file's units), its squeeze function, and its push-grasp
/// function's symmetry.
#[derive(Clone, Copy, Debug)]
pub struct ComPart<'a> {
    /// The convex hull.
    pub hull: &'a Hull,
    /// The nominal center of mass.
    pub center_of_mass: Point,
    /// The squeeze function, which does not depend on the center of mass.
    pub squeeze: &'a Transfer,
    /// The symmetry period of the push-grasp function.
    pub push_grasp_symmetry: f64,
}

/// How deep `c` lies inside a polygonal hull: its least distance to an edge's line
/// (negative outside).
pub fn depth(hull: &Hull, c: Point) -> f64 {
    let n = hull.vertices.len();
    (0..n)
        .map(|i| {
            let (p, q) = (hull.vertices[i], hull.vertices[(i + 1) % n]);
            (q - p).cross(c - p) / (q - p).hypot()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Bands are widened by this on each side (radians), against the rounding of `asin`.
pub const BAND_PAD: f64 = 1e-9;

/// The stretches of one turn of normals, as jaw angles from `hull`'s first break.
fn stretches(vertices: &[Point], breaks: &[f64], c: Point, rho: f64) -> Vec<Stretch> {
    let n = vertices.len();
    let mut out: Vec<Stretch> = Vec::new();
    let mut push = |from: f64, to: f64, turn: Turn| {
        if to < from || (to == from && turn != Turn::Band) {
            return;
        }
        if let Some(last) = out.last_mut() {
            if last.turn == turn {
                // Across a vertex boundary, that is an edge's normal.
                last.inner_edge |= turn == Turn::Band && from > last.from;
                last.to = to;
                return;
            }
            if last.turn == Turn::Forwards && turn == Turn::Backwards {
                // A jump over the band at an edge's normal: a band of width zero.
                out.push(Stretch {
                    from,
                    to: from,
                    turn: Turn::Band,
                    inner_edge: true,
                });
            }
        }
        out.push(Stretch {
            from,
            to,
            turn,
            inner_edge: false,
        });
    };
    for i in 0..n {
        // Vertex i + 1 supports the normals from edge i's to edge i + 1's.
        let v = vertices[(i + 1) % n];
        let (a, b) = (breaks[2 * i + 1], breaks[2 * i + 2]);
        let w = v - c;
        let psi = a + wrap(w.y.atan2(w.x) - a + HALF_TURN, TURN) - HALF_TURN;
        let s = rho / w.hypot();
        let half = if s >= 1.0 { TURN } else { s.asin() + BAND_PAD };
        let (blo, bhi) = ((psi - half).max(a), (psi + half).min(b));
        if blo > bhi {
            // No band on this vertex: one sign, that of sin(ψ − φ) at the middle.
            let m = 0.5 * (a + b);
            let turn = if (psi - m).sin() > 0.0 {
                Turn::Backwards
            } else {
                Turn::Forwards
            };
            push(a, b, turn);
        } else {
            push(a, blo, Turn::Backwards);
            push(blo, bhi, Turn::Band);
            push(bhi, b, Turn::Forwards);
        }
    }
    // The jump at the first edge's normal, where the turn closes.
    if let (Some(first), Some(last)) = (out.first().copied(), out.last()) {
        if last.turn == Turn::Forwards && first.turn == Turn::Backwards {
            out.insert(
                0,
                Stretch {
                    from: first.from,
                    to: first.from,
                    turn: Turn::Band,
                    inner_edge: true,
                },
            );
        }
    }
    // Normal angles φ to jaw angles θ = φ − π/2.
    for s in &mut out {
        s.from -= 0.5 * HALF_TURN;
        s.to -= 0.5 * HALF_TURN;
    }
    out
}

/// The push-grasp envelope of a polygon's analysis for centers within `rho` of its
/// center of mass ([`crate::plan::envelope`]); `None` for a curved part. The squeeze
/// after the push does not depend on the center: each push's rests `[lo, hi]` become
/// `[S(lo⁻), S(hi⁺)]` (a hair outside, so that a jump of `S` at an end counts both ways).
pub fn com_envelope(a: ComPart, rho: f64) -> Option<Envelope> {
    let hull = a.hull;
    if hull
        .edges
        .iter()
        .any(|e| matches!(e, crate::hull::Edge::Arc(_)))
    {
        return None;
    }
    let st = stretches(&hull.vertices, &hull.breaks, a.center_of_mass, rho);
    let squeeze = |lo: f64, hi: f64| (a.squeeze.eval_left(lo - 1e-12), a.squeeze.eval(hi + 1e-12));
    Some(Envelope::from_stretches(&st, TURN, squeeze, Vec::new()))
}

/// The shortest push-grasp plan for a polygon whose center of mass is anywhere within
/// `rho` of the nominal one, with every action's gripper angle off by up to `±eps`
/// (see the module). Oriented modulo the full turn.
pub fn plan_for_com(a: ComPart, rho: f64, eps: f64) -> Result<Plan, NoPlan> {
    let env = com_envelope(a, rho).ok_or_else(|| NoPlan {
        reason: "plans for a center-of-mass error are certified for polygons only".into(),
    })?;
    // The disc of centers must stay inside the hull, where every r_c is positive.
    let inside = depth(a.hull, a.center_of_mass);
    if rho >= inside {
        return Err(NoPlan {
            reason: format!(
                "a center of mass {rho} from the nominal one may lie outside the part's hull \
                 ({inside} from its nearest edge)"
            ),
        });
    }
    if a.push_grasp_symmetry < TURN - 1e-9 {
        return Err(NoPlan {
            reason: "plans for a center-of-mass error orient modulo the full turn: a part with \
                     a rotational symmetry is refused"
                .into(),
        });
    }
    let refuse = |why: String| {
        NoPlan {
        reason: format!(
            "no push-grasp plan holds for every center of mass within {rho} of the nominal one{}: {why}",
            if eps > 0.0 {
                format!(" and gripper angle errors of ±{:.4}°", eps.to_degrees())
            } else {
                String::new()
            }
        ),
    }
    };
    let mut plan = plan_on(&env, PlanKind::PushGrasp, eps, refuse)?;
    plan.com_error = rho;
    Ok(plan)
}

/// The largest center-of-mass error (the part's units) for which [`plan_for_com`] finds
/// a plan under gripper angle errors of `±eps`, to `1e-6` of it by bisection (a plan
/// for a disc holds for every smaller disc); `None` if there is none even for `0`.
pub fn largest_com_error(a: ComPart, eps: f64) -> Option<f64> {
    plan_for_com(a, 0.0, eps).ok()?;
    let size = a
        .hull
        .vertices
        .iter()
        .map(|v| (*v - a.center_of_mass).hypot())
        .fold(0.0, f64::max);
    let (mut lo, mut hi) = (0.0, size);
    while hi - lo > 1e-6 * size {
        let mid = 0.5 * (lo + hi);
        if plan_for_com(a, mid, eps).is_ok() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}
