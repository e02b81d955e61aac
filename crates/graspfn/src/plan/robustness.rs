//! Plan length against gripper angle error: for each length, the largest error under
//! which a plan of that length (or shorter) exists ([`crate::plan::plan_for`]).
//!
//! The shortest plan's length is a non-decreasing step function of the error (a plan
//! that tolerates an error tolerates any smaller one), so its steps are found by
//! bisection, one per length, up to the largest error any plan tolerates
//! ([`crate::plan::largest_angle_error`]).
//!
//! Against shape tolerance ([`shape_robustness`]): the shortest certified plan at
//! tolerances evenly spaced up to the largest with a plan ([`crate::plan::shape`]).

use crate::error::NoPlan;
use crate::plan::goldberg::{largest_angle_error, plan_for, PlanKind};
use crate::plan::shape::{largest_shape_tolerance, plan_for_shape, ShapePart};
use crate::transfer::function::Transfer;

/// One row: plans of `length` actions exist for every error up to `up_to` (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// Actions.
    pub length: usize,
    /// The largest gripper angle error with a plan of this length or shorter, radians.
    pub up_to: f64,
}

/// Bisections are carried to this (radians).
pub const RESOLUTION: f64 = 1e-9;

/// The rows, shortest first; empty if there is no plan even without error.
pub fn robustness(f: &Transfer) -> Vec<Row> {
    let Some(top) = largest_angle_error(f) else {
        return Vec::new();
    };
    let len = |eps: f64| plan_for(f, eps).map(|p| p.actions.len()).ok();
    if len(0.0) == Some(1) {
        // One action tolerates any error.
        return vec![Row {
            length: 1,
            up_to: top,
        }];
    }
    let mut rows = Vec::new();
    let mut from = 0.0;
    while let Some(n) = len(from) {
        // The largest error in [from, top] whose plan has at most n actions.
        let (mut lo, mut hi) = (from, top);
        if len(hi).is_some_and(|m| m <= n) {
            lo = hi;
        }
        while hi - lo > RESOLUTION {
            let mid = 0.5 * (lo + hi);
            if len(mid).is_some_and(|m| m <= n) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        rows.push(Row {
            length: n,
            up_to: lo,
        });
        if lo >= top || rows.len() > 64 {
            break;
        }
        from = lo + RESOLUTION;
    }
    rows
}

/// One row against shape tolerance: the shortest certified plan for every vertex within
/// `tolerance` of its place ([`crate::plan::shape`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeRow {
    /// The shape tolerance (the part's units).
    pub tolerance: f64,
    /// Actions of the shortest plan for it.
    pub length: usize,
    /// How far from its final direction a member may end (radians).
    pub final_spread: f64,
}

/// Plan length against shape tolerance: the largest tolerance with a plan, and the plans
/// at [`SHAPE_ROWS`] tolerances evenly up to it. The shortest plan's length need not grow
/// with the tolerance (its final band widens with it, and with it what counts as one
/// orientation), so the rows are plans at given tolerances, not steps found by bisection.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeRobustness {
    /// The largest shape tolerance with a plan
    /// ([`crate::plan::shape::largest_shape_tolerance`]).
    pub largest: f64,
    /// The plans, smallest tolerance first.
    pub rows: Vec<ShapeRow>,
}

/// Rows of a [`ShapeRobustness`].
pub const SHAPE_ROWS: usize = 8;

/// Parts with more outline vertices than this get no shape table in a report (its
/// bisection plans some forty times): `graspfn plan --shape-tolerance` plans for one.
pub const SHAPE_VERTICES: usize = 20_000;

/// Plan length of `kind` against shape tolerance, or why there is none (curved, symmetric
/// or too large a part, or no plan even for the nominal shape).
pub fn shape_robustness(sp: &ShapePart, kind: PlanKind) -> Result<ShapeRobustness, NoPlan> {
    if sp.outline.len() > SHAPE_VERTICES {
        return Err(NoPlan {
            reason: format!(
                "not tabled for parts of more than {SHAPE_VERTICES} vertices: plan for one \
                 tolerance with graspfn plan --shape-tolerance"
            ),
        });
    }
    // The refusal for a tiny tolerance says why there is none (curved, symmetric).
    let Some(largest) = largest_shape_tolerance(sp, kind, 0.0, 0.0) else {
        return Err(plan_for_shape(sp, kind, f64::MIN_POSITIVE, 0.0, 0.0)
            .err()
            .unwrap_or_else(|| NoPlan {
                reason: "no plan for the nominal shape".into(),
            }));
    };
    let rows = (1..=SHAPE_ROWS)
        .filter_map(|k| {
            let t = largest * k as f64 / SHAPE_ROWS as f64;
            plan_for_shape(sp, kind, t, 0.0, 0.0)
                .ok()
                .map(|p| ShapeRow {
                    tolerance: t,
                    length: p.actions.len(),
                    final_spread: p.final_spread,
                })
        })
        .collect();
    Ok(ShapeRobustness { largest, rows })
}
