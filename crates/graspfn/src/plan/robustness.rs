//! Plan length against gripper angle error: for each length, the largest error under
//! which a plan of that length (or shorter) exists ([`crate::plan::plan_for`]).
//!
//! The shortest plan's length is a non-decreasing step function of the error (a plan
//! that tolerates an error tolerates any smaller one), so its steps are found by
//! bisection, one per length, up to the largest error any plan tolerates
//! ([`crate::plan::largest_angle_error`]).

use crate::plan::goldberg::{largest_angle_error, plan_for};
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
