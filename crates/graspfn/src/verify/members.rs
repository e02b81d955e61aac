//! A plan made for a center of mass anywhere in a disc, checked on members of the class:
//! the part with its center of mass moved to points of the disc (its rim at 16 angles,
//! half its radius at 8, and the nominal center), each analysed from scratch, checked
//! against the part (`verify::check_analysis`) and the plan simulated on it
//! (`verify::check_plan`), both handed in by the caller. The envelope the plan was made on
//! ([`crate::plan::com`]) plays no part here.

use crate::analysis::analyze;
use crate::error::Disagreement;
use crate::geom::Point;
use crate::part::boundary::Part;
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
