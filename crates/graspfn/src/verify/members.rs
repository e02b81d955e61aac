//! A plan made for a tolerance class, checked on members of the class: for a center of
//! mass anywhere in a disc, the part with its center of mass moved to points of the disc
//! (its rim at 16 angles, half its radius at 8, and the nominal center); for a shape
//! tolerance, polygons with every vertex moved to the rim of its disc (all outwards, all
//! inwards, alternately, and 20 random patterns), the center of mass theirs and, with a
//! center-of-mass error, moved by it. Each is analysed from scratch, checked against
//! itself (`verify::check_analysis`) and the plan simulated on it (`verify::check_plan`),
//! both handed in by the caller. The envelope the plan was made on
//! ([`crate::plan::envelope`]) plays no part here.

use crate::analysis::analyze;
use crate::error::Disagreement;
use crate::geom::Point;
use crate::part::boundary::{LoopInput, Part};
use crate::plan::Plan;
use std::f64::consts::TAU;

/// The centers tried: the nominal one, 8 at half the radius, 16 on the rim.
pub fn centers(c: Point, rho: f64) -> Vec<Point> {
    let mut out = vec![c];
    for (k, r) in [(8, 0.5 * rho), (16, rho)] {
        for i in 0..k {
            let t = TAU * (i as f64 + 0.5 * (k == 8) as u8 as f64) / k as f64;
            out.push(Point::new(c.x + r * t.cos(), c.y + r * t.sin()));
        }
    }
    out
}

/// Simulates `plan` on the part with each center of [`centers`] about `c`: `check`
/// checks a member's analysis against it, `simulate` runs the plan on it.
pub fn check_members(
    part: &Part,
    c: Point,
    plan: &Plan,
    rho: f64,
    check: impl Fn(&Part, &crate::analysis::Analysis) -> Result<(), Disagreement>,
    simulate: impl Fn(&crate::analysis::Analysis, &Plan) -> Result<usize, Disagreement>,
) -> Result<usize, Disagreement> {
    let mut runs = 0;
    for m in centers(c, rho) {
        let mut member = part.clone();
        member.center_of_mass = Some(m);
        let a = analyze(&member).map_err(|e| {
            Disagreement(format!(
                "the part with its center of mass at ({}, {}), within the class, cannot be analysed: {e}",
                m.x, m.y
            ))
        })?;
        check(&member, &a)?;
        runs += simulate(&a, plan).map_err(|d| {
            Disagreement(format!(
                "with its center of mass at ({}, {}), within {rho} of the nominal one: {}",
                m.x, m.y, d.0
            ))
        })?;
    }
    Ok(runs)
}

/// The vertices of `pts` (a closed polygon) moved by `t`: along their bisector normal
/// with the signs `sign(k)`, or (`random`) in directions drawn from `seed`.
fn moved(pts: &[Point], t: f64, pattern: usize, seed: &mut u64) -> Vec<Point> {
    let n = pts.len();
    (0..n)
        .map(|k| {
            let (p, v, q) = (pts[(k + n - 1) % n], pts[k], pts[(k + 1) % n]);
            let a = (v - p) * (1.0 / (v - p).hypot().max(f64::MIN_POSITIVE));
            let b = (q - v) * (1.0 / (q - v).hypot().max(f64::MIN_POSITIVE));
            let dir = match pattern {
                0 => 1.0,
                1 => -1.0,
                2 => [1.0, -1.0][k % 2],
                _ => {
                    *seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    let ang = TAU * (*seed >> 11) as f64 / (1u64 << 53) as f64;
                    let (s, c) = ang.sin_cos();
                    return Point::new(v.x + t * c, v.y + t * s);
                }
            };
            // The outward normal of the bisector (counterclockwise loops).
            let m = Point::new(a.y + b.y, -(a.x + b.x));
            let len = m.x.hypot(m.y);
            if len == 0.0 {
                return v;
            }
            Point::new(v.x + dir * t * m.x / len, v.y + dir * t * m.y / len)
        })
        .collect()
}

/// Simulates `plan` on members of the shape class of `part` (vertices within `t`, the
/// center within `rho` of the member's own), as [`check_members`] does.
pub fn check_shape_members(
    part: &Part,
    plan: &Plan,
    t: f64,
    rho: f64,
    check: impl Fn(&Part, &crate::analysis::Analysis) -> Result<(), Disagreement>,
    simulate: impl Fn(&crate::analysis::Analysis, &Plan) -> Result<usize, Disagreement>,
) -> Result<usize, Disagreement> {
    let mut runs = 0;
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    for pattern in 0..23 {
        crate::cancel::checkpoint();
        let what = match pattern {
            0 => "every vertex moved outwards".to_string(),
            1 => "every vertex moved inwards".to_string(),
            2 => "its vertices moved out and in by turns".to_string(),
            k => format!(
                "its vertices moved in random directions (pattern {})",
                k - 2
            ),
        };
        let mut one = |pts: &[Point]| moved(pts, t, pattern, &mut seed);
        let outline = one(&part.outline.vertices());
        let holes: Vec<LoopInput> = part
            .holes
            .iter()
            .map(|h| LoopInput::Polygon(one(&h.vertices())))
            .collect();
        let fail = |e: String| {
            Disagreement(format!(
                "a member of the shape class ({what} by {t}) {e}: the tolerance may be too \
                 large for this part"
            ))
        };
        let mut member = Part::new(
            part.name.clone(),
            part.units.clone(),
            LoopInput::Polygon(outline),
            holes,
            None,
        )
        .map_err(|e| fail(format!("is not a valid part ({e})")))?;
        let mut a = analyze(&member).map_err(|e| fail(format!("cannot be analysed ({e})")))?;
        // A squeeze does not depend on the center of mass.
        if rho > 0.0 && plan.kind == crate::plan::PlanKind::PushGrasp {
            let ang = TAU * pattern as f64 / 23.0;
            let c = a.center_of_mass;
            member.center_of_mass = Some(Point::new(c.x + rho * ang.cos(), c.y + rho * ang.sin()));
            a = analyze(&member).map_err(|e| fail(format!("cannot be analysed ({e})")))?;
        }
        check(&member, &a)?;
        runs += simulate(&a, plan).map_err(|d| {
            Disagreement(format!(
                "on a member of the shape class ({what} by {t}{}): {}",
                if rho > 0.0 && plan.kind == crate::plan::PlanKind::PushGrasp {
                    format!(", its center of mass moved by {rho}")
                } else {
                    String::new()
                },
                d.0
            ))
        })?;
    }
    Ok(runs)
}
