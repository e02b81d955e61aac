//! Plans simulated on the part: every action applied to many initial orientations, the
//! part turned down its diameter (or radius, then diameter) to rest, as Facts 1 to 3
//! say, with the rest angles those of the extrema that [`crate::verify::extrema`] has
//! checked against the part itself; nothing here comes from the transfer functions or
//! their planner.
//!
//! The orientations follow the conventions' bookkeeping: a part at world rotation `φ`
//! meets an action at gripper angle `α` with jaw direction `θ = α − φ`, comes to rest at
//! `θ'`, and is then at `φ' = α − θ'`. Starts are a dense grid of world rotations and
//! every rotation that puts the first action within a hair of a reported extremum; each
//! is run with exact actions and with several patterns of action errors up to the
//! plan's margin.

use crate::error::Disagreement;
use crate::extrema::Extrema;
use crate::plan::{Plan, PlanKind};
use crate::verify::extrema::{claimed_runs, ClaimedRun};
use std::f64::consts::{PI, TAU};

/// Initial world rotations on the grid, over a whole turn.
pub const STARTS: usize = 1440;

/// The fewest runs of a sampled simulation (see [`check_plan`]).
pub const MIN_SAMPLED: usize = 8;

/// Final orientations agree when they are this close, modulo the plan's symmetry
/// (radians), beside the symmetry's own error.
pub const AGREE: f64 = 1e-7;

/// Where a part comes to rest from jaw direction `θ`, descending one function: the end
/// of a falling run, the start of a rising one, `θ` itself on a ramp (lifted: the result
/// is the real rotation's end, within a period of `θ`).
pub struct Rest {
    runs: Vec<ClaimedRun>,
    period: f64,
    /// `buckets[j]`: the runs that start at or before `from₀ + j·P/B`, for the `B + 1`
    /// points of a uniform grid over the period, so that a lookup searches a few runs
    /// near its angle, not all of them (a 10⁵-gon's binary search missed the cache at
    /// every level).
    buckets: Vec<usize>,
}

impl Rest {
    /// The rest map of the checked extrema.
    pub fn new(e: &Extrema) -> Rest {
        let runs = claimed_runs(e);
        let b = runs.len().max(1);
        let buckets = match runs.first() {
            Some(first) => (0..=b)
                .map(|j| {
                    let x = first.from + e.period * j as f64 / b as f64;
                    runs.partition_point(|r| r.from <= x)
                })
                .collect(),
            None => vec![],
        };
        Rest {
            runs,
            period: e.period,
            buckets,
        }
    }

    /// `runs.partition_point(|r| r.from <= x)` for `x` in `[from₀, from₀ + P)`, searched
    /// between the grid points a bucket either side of `x`'s (rounding of the bucket's
    /// index moves it by less than one), so the same index.
    fn first_after(&self, x: f64) -> usize {
        let b = self.buckets.len() - 1;
        let f = (x - self.runs[0].from) / self.period * b as f64;
        let j = if f >= 0.0 { (f as usize).min(b) } else { 0 };
        let lo = self.buckets[j.saturating_sub(1)];
        let hi = self.buckets[(j + 2).min(b)].max(lo);
        if (lo == 0 || self.runs[lo - 1].from <= x)
            && (hi == self.runs.len() || self.runs[hi].from > x)
        {
            lo + self.runs[lo..hi].partition_point(|r| r.from <= x)
        } else {
            self.runs.partition_point(|r| r.from <= x)
        }
    }

    /// The rest angle from `theta` (lifted).
    pub fn rest(&self, theta: f64) -> f64 {
        let Some(first) = self.runs.first() else {
            return theta;
        };
        let d = theta - first.from;
        // `rem_euclid` (a division in software) only where `d` is not already in range.
        let x = first.from
            + if (0.0..self.period).contains(&d) {
                d
            } else {
                d.rem_euclid(self.period)
            };
        let off = theta - x;
        let i = self.first_after(x).max(1) - 1;
        let r = self.runs[i];
        match r.sign {
            s if s < 0 => r.to + off,
            s if s > 0 => r.from + off,
            _ => theta,
        }
    }
}

impl Rest {
    /// Where each run comes to rest, over one period: the end of a falling run, the start
    /// of a rising one (as intervals of no width), a ramp's whole interval.
    pub fn images(&self) -> Vec<(f64, f64)> {
        self.runs
            .iter()
            .map(|r| match r.sign {
                s if s < 0 => (r.to, r.to),
                s if s > 0 => (r.from, r.from),
                _ => (r.from, r.to),
            })
            .collect()
    }
}

/// One action's rest from jaw direction `theta` (lifted): a squeeze descends `d`; a
/// push-grasp descends `r`, then `d` (Fact 3).
pub fn act(kind: PlanKind, squeeze: &Rest, push: &Rest, theta: f64) -> f64 {
    match kind {
        PlanKind::Squeeze => squeeze.rest(theta),
        PlanKind::PushGrasp => squeeze.rest(push.rest(theta)),
    }
}

/// The action error every plan is checked with: just inside its margin, at most π/8.
pub fn checked_error(plan: &Plan) -> f64 {
    0.99 * plan.margin.min(PI / 8.0)
}

/// How close the final orientations must come to the plan's final angle, modulo its
/// symmetry: [`AGREE`], twice the symmetry's error, and the plan's final band (a member
/// of a shape class ends anywhere in it).
pub fn agreement(plan: &Plan, symmetry_error: f64) -> f64 {
    AGREE + 2.0 * symmetry_error + plan.final_spread
}

/// Runs the plan from every start and error pattern, or, given a `budget` of action
/// evaluations (for a plan already proved on every start by interval propagation),
/// from an even share of them within it (at least [`MIN_SAMPLED`] runs). The final jaw
/// directions must agree with the plan's final angle modulo its symmetry, within
/// [`agreement`]. Returns how many runs were made.
pub fn check_plan(
    plan: &Plan,
    squeeze: &Rest,
    push: &Rest,
    first: &Extrema,
    symmetry_error: f64,
    budget: Option<usize>,
) -> Result<usize, Disagreement> {
    let action = |theta: f64| act(plan.kind, squeeze, push, theta);
    let a0 = plan.actions[0];
    let mut starts: Vec<f64> = (0..STARTS)
        .map(|i| TAU * i as f64 / STARTS as f64)
        .collect();
    for x in &first.extrema {
        for k in [-1.0, 1.0] {
            for turn in [0.0, PI] {
                starts.push(a0 - (x.angle + turn) - k * 1e-6);
            }
        }
    }
    let n = plan.actions.len();
    let m = checked_error(plan);
    let mut patterns: Vec<Vec<f64>> = vec![vec![0.0; n], vec![m; n], vec![-m; n]];
    patterns.push((0..n).map(|i| if i % 2 == 0 { m } else { -m }).collect());
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    for _ in 0..4 {
        patterns.push(
            (0..n)
                .map(|_| {
                    seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    if seed >> 63 == 0 {
                        m
                    } else {
                        -m
                    }
                })
                .collect(),
        );
    }
    let t = plan.symmetry;
    let tol = agreement(plan, symmetry_error);
    // Within a budget of action evaluations, every `stride`-th start of each pattern
    // (the grid and the critical starts alike thinned), the first patterns first.
    let runs = budget.map_or(usize::MAX, |b| (b / n.max(1)).max(MIN_SAMPLED));
    let stride = (patterns.len() * starts.len()).div_ceil(runs).max(1);
    let mut count = 0;
    for (k, errors) in patterns.iter().enumerate() {
        // Each pattern its own share of the starts (with no margin, all are alike).
        for &phi0 in starts.iter().skip(k % stride).step_by(stride) {
            crate::cancel::checkpoint();
            let mut phi = phi0;
            let mut last = 0.0;
            for (alpha, e) in plan.actions.iter().zip(errors) {
                let a = alpha + e;
                last = action(a - phi);
                phi = a - last;
            }
            count += 1;
            let d = (last - plan.final_angle).rem_euclid(t);
            if d.min(t - d) > tol {
                return Err(Disagreement(format!(
                    "the {} plan does not orient the part as it says: started at world \
                     rotation {:.6}°{}, the part ends at jaw direction {:.6}°, not {:.6}° \
                     (modulo {:.2}°)",
                    plan.kind.name(),
                    phi0.to_degrees(),
                    if errors.iter().any(|&e| e != 0.0) {
                        format!(" with action errors of ±{:.4}°", m.to_degrees())
                    } else {
                        String::new()
                    },
                    last.rem_euclid(t).to_degrees(),
                    plan.final_angle.to_degrees(),
                    t.to_degrees()
                )));
            }
        }
    }
    Ok(count)
}
