//! The planner: optimal sensorless plans by Goldberg's algorithm ("Orienting polygonal parts without
//! sensors", Algorithmica 10, 1993), for squeeze and for push-grasp functions, with ramps
//! (Rao & Goldberg 1995).
//!
//! Let `F` be the lifted, non-decreasing transfer function with symmetry period `T`. An
//! interval `Θ = [a, b)` of orientations relative to the gripper goes to an image of
//! width `|F(Θ)| = F(b⁻) − F(a)`. Working backwards from the last action:
//!
//! * `Θ₁` is the widest step: any orientation in it ends at one angle;
//! * `Θᵢ₊₁` is the widest interval whose image is strictly narrower than `Θᵢ`, so that
//!   one action can put all of `Θᵢ₊₁`'s image inside `Θᵢ`;
//! * the plan is complete at the first `N` where the image of the whole circle (width
//!   `T` minus the largest jump of `F`) is narrower than `Θ_{N−1}`.
//!
//! Candidate intervals start and end at piece boundaries, where `F` jumps or a ramp
//! starts or ends; a stage is the widest of them under its limit, found as the scan of
//! [`crate::plan::widest`] finds it (for each start the widest end by a two-pointer sweep:
//! the image width grows with the end and shrinks with the start), by that scan or by the
//! search of [`crate::plan::pairs`] that follows only the pairs of starts and ends that
//! can be widest, with its proof and its cost. Goldberg proves the plan optimal in length.
//!
//! **Cost.** For `n` breakpoints and a plan of `L` actions: `O(n·L)` at worst (every stage
//! scanning), `O(n log n)` plus `O(n)` per stage the pairs cannot prove otherwise: on
//! points at random angles of a circle, 0.5 s for the 16 602 actions of 128 000 points,
//! about ×2.4 per doubling; on points at jittered angles every stage scans, ×4 per
//! doubling ([`crate::plan::pairs`] has the proof and the figures). An angle-error plan
//! ([`plan_for`]) runs the chain 42 times, for the bisection.
//!
//! The actions are then set forwards, the first at 0: each shifts the gripper so that
//! the previous image lands centred inside the next stage's interval. Every plan is
//! verified ([`crate::plan::propagate`]) and its margin, the error each action may make,
//! measured.

use crate::error::NoPlan;
use crate::geom::{angle_close, wrap_snap};
use crate::plan::pairs::Breaks;
use crate::plan::propagate::{margin, verify, FINAL_TOL, VERIFY_TOL};
use crate::transfer::function::{largest_jump, Transfer, TransferKind};

pub use crate::plan::widest::STRICT;

/// A squeeze plan or a push-grasp plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlanKind {
    /// Squeeze actions (orient up to the squeeze function's symmetry, at best 180°).
    Squeeze,
    /// Push-grasp actions.
    PushGrasp,
}

impl PlanKind {
    /// `"squeeze"` or `"push-grasp"`.
    pub fn name(self) -> &'static str {
        match self {
            PlanKind::Squeeze => "squeeze",
            PlanKind::PushGrasp => "push-grasp",
        }
    }
}

/// One stage of a plan: the interval of orientations (relative to the gripper, lifted)
/// that the stage's action accepts, and how it was used.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    /// World gripper angle of the action, radians.
    pub action: f64,
    /// The interval `[a, b)` the action accepts (lifted jaw angles).
    pub interval: (f64, f64),
    /// Where the orientations (relative to this action's gripper) actually are:
    /// the previous image, shifted (the whole circle for the first action).
    pub input: (f64, f64),
    /// The image of `input` under the transfer function.
    pub output: (f64, f64),
}

/// A plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Squeeze or push-grasp.
    pub kind: PlanKind,
    /// World gripper angles, radians, applied in order (in `[0, π)` for squeezes, whose
    /// jaws are symmetric, in `[0, 2π)` for push-grasps).
    pub actions: Vec<f64>,
    /// The jaw direction, in the part's frame, at which the part ends, in `[0, T)`.
    pub final_angle: f64,
    /// The symmetry period `T` up to which the part is oriented.
    pub symmetry: f64,
    /// The transfer function's period (π for squeezes, 2π for push-grasps).
    pub period: f64,
    /// The largest error of every action under which the plan still works, radians.
    pub margin: f64,
    /// The gripper angle error the plan was made for ([`plan_for`]), radians: its margin
    /// is at least this.
    pub angle_error: f64,
    /// The center-of-mass error the plan was made for
    /// (`plan::com::plan_for_com`): it holds for every center of
    /// mass within this distance of the nominal one (the part's units; 0 for the nominal
    /// center only).
    pub com_error: f64,
    /// The shape tolerance the plan was made for (`plan::shape`): it holds for every
    /// polygon whose vertices are each within this distance of the nominal ones (the
    /// part's units; 0 for the nominal shape only).
    pub shape_tolerance: f64,
    /// How far from [`Plan::final_angle`] a member of the class may end (radians): the
    /// half width of the final band, 0 where the last function does not vary over the
    /// class.
    pub final_spread: f64,
    /// Whether every initial orientation, propagated as intervals through the transfer
    /// function the plan was made from, ends at the final angle.
    pub propagated: bool,
    /// Whether the plan also passed the check that shares nothing with its transfer
    /// function: simulated on the part, whose extrema were checked against its arcs
    /// (`graspfn::verify`). False until that check has run.
    pub verified: bool,
    /// Stages, in the order of the actions.
    pub stages: Vec<Stage>,
}

/// The optimal plan for a transfer function.
pub fn plan(f: &Transfer) -> Result<Plan, NoPlan> {
    plan_for(f, 0.0)
}

/// The shortest plan that orients the part when every action's gripper angle is off by
/// up to `±eps` (radians), independently, and among the shortest the most robust.
///
/// **The error model** is the conventions': an error in action `k` turns the part's world
/// orientation after it, so the orientation that action `k + 1` meets moves by the
/// difference of two errors, anywhere in `[−2ε, 2ε]`. An image of width `w` therefore
/// lands, over all errors, in an interval of width `w + 4ε`.
///
/// **Construction.** Goldberg's backward chain ([`plan`]) with the next interval the
/// widest whose image is narrower than the last by more than `4ε`; then, among the
/// chains of that length, the one of the largest such room (a bisection on it), the
/// actions set forwards so that each image lies centred in the next interval.
///
/// **Why it is shortest.** Let a plan of `N` actions be correct under every error
/// pattern, and `Rᵢ` the set of orientations action `N − i + 1` may meet, over all starts
/// and patterns (so `R_N` is the whole circle). `R₁` must lie in one step's preimage,
/// so `|R₁| ≤ |Θ₁|`. If `|Rᵢ| ≤ |Θᵢ|`, then `Rᵢ₊₁`'s image has width at most `|Rᵢ| − 4ε`
/// (the turn errors spread it by `4ε` inside `Rᵢ`), so `Rᵢ₊₁` is an interval whose image is
/// narrower than `|Θᵢ| − 4ε`, and `|Rᵢ₊₁| ≤ |Θᵢ₊₁|` since `Θᵢ₊₁` is the widest such (image
/// widths only grow with the interval). The circle fits in `Θ_N` at the first stage where
/// its image (`T` minus the largest jump) is narrow enough, which Goldberg's chain reaches
/// first: no correct plan is shorter. The spread `4ε` is exact where the images are steps
/// (the rest angle does not move with the input); on a ramp the real spread is smaller,
/// so there the bound is safe, and the plan may be longer than the shortest possible.
///
/// Every plan is checked by propagation with each stage's input widened by `±2ε`
/// ([`crate::plan::propagate`]); its margin must be at least `eps`, else no plan.
pub fn plan_for(f: &Transfer, eps: f64) -> Result<Plan, NoPlan> {
    let kind = match f.kind {
        TransferKind::Squeeze => PlanKind::Squeeze,
        TransferKind::PushGrasp => PlanKind::PushGrasp,
        TransferKind::Push => PlanKind::PushGrasp,
    };
    if f.is_identity() {
        return Err(NoPlan {
            reason: "the part's diameter (or radius) is constant: every orientation is stable, \
                     so no action turns the part (a disc, a curve of constant width)"
                .into(),
        });
    }
    let t = f.symmetry;
    let start = f.pieces[0].from;
    // Breakpoints over one period plus one symmetry period: every interval of width up
    // to T that starts in the first period is spanned.
    let bps = f.breakpoints(start, f.period + t);
    let k = f.pieces.len();
    let breaks = Breaks::new(&bps, k, t);

    // Θ₁: the widest step.
    let Some(step) = f.widest_step(STRICT) else {
        return Err(NoPlan {
            reason: "the transfer function has no step: nothing ever collapses".into(),
        });
    };
    let cut = largest_jump(&bps[..k]);
    let whole_image = t - (cut.right - cut.left);
    let chain = |slack: f64| chain(&breaks, t, &step, whole_image, slack);
    let need = 4.0 * eps + STRICT;
    let (mut intervals, ramps) = chain(need).map_err(|e| {
        if eps > 0.0 {
            NoPlan {
                reason: format!(
                    "no plan tolerates gripper angle errors of ±{:.4}° ({})",
                    eps.to_degrees(),
                    e.reason
                ),
            }
        } else {
            e
        }
    })?;
    if ramps || eps > 0.0 {
        // An interval that ends inside a ramp has an image exactly as wide as the slack
        // allows, so the plan above has no margin at that stage. The largest slack that
        // keeps the plan as short spreads the room over every stage.
        let n = intervals.len();
        let (mut lo, mut hi) = (need, t);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            match chain(mid) {
                Ok((c, _)) if c.len() <= n => lo = mid,
                _ => hi = mid,
            }
        }
        if let Ok((c, _)) = chain(lo) {
            intervals = c;
        }
    }

    // Forwards: the first action at 0 takes the whole circle.
    let first_in = (cut.at, cut.at + t);
    let first = (first_in, (cut.right, cut.left + t));
    let chain = if step.width() < t - STRICT {
        &intervals[..]
    } else {
        &[]
    };
    let stages = place_forwards(first, chain, |a, b| (f.eval(a), f.eval(b)));
    let image = stages[stages.len() - 1].output;
    // Actions in [0, period): [0°, 180°) for squeezes (the jaws are symmetric),
    // [0°, 360°) for push-grasps.
    let actions: Vec<f64> = stages
        .iter()
        .map(|s| wrap_snap(s.action, f.period, 1e-12))
        .collect();
    let final_angle = wrap_snap(image.0, t, 1e-9);
    // Verified: every orientation, propagated as intervals, ends at the final angle that
    // the plan states.
    let propagated = verify(f, &actions, VERIFY_TOL, 0.0)
        .is_ok_and(|fin| angle_close(fin, final_angle, t, FINAL_TOL));
    // Under a symmetry that holds to `symmetry_error`, the other windows of the circle
    // see the stages' intervals moved by as much: the margin loses it.
    let margin = (margin(f, &actions) - f.symmetry_error).max(0.0);
    if margin < eps {
        return Err(NoPlan {
            reason: format!(
                "the shortest plan for gripper angle errors of ±{:.4}° tolerates only ±{:.4}° \
                 when checked",
                eps.to_degrees(),
                margin.to_degrees()
            ),
        });
    }
    Ok(Plan {
        angle_error: eps,
        com_error: 0.0,
        shape_tolerance: 0.0,
        final_spread: 0.0,
        kind,
        final_angle,
        actions,
        symmetry: t,
        period: f.period,
        margin,
        propagated,
        verified: false,
        stages,
    })
}

/// The stages set forwards: the first action at 0 meets `first.0` (the whole circle)
/// and gives the image `first.1`; each next action (the `chain`, last action first)
/// turns the gripper so that the last image lies centred in its interval, and `image_of`
/// gives what that interval's input becomes.
pub fn place_forwards(
    first: ((f64, f64), (f64, f64)),
    chain: &[(f64, f64)],
    image_of: impl Fn(f64, f64) -> (f64, f64),
) -> Vec<Stage> {
    let (first_in, mut image) = first;
    let mut action = 0.0;
    let mut stages = Vec::with_capacity(chain.len() + 1);
    stages.push(Stage {
        action,
        interval: first_in,
        input: first_in,
        output: image,
    });
    for &(a, b) in chain.iter().rev() {
        let shift = 0.5 * (a + b) - 0.5 * (image.0 + image.1);
        action += shift;
        let input = (image.0 + shift, image.1 + shift);
        let output = image_of(input.0, input.1);
        stages.push(Stage {
            action,
            interval: (a, b),
            input,
            output,
        });
        image = output;
    }
    stages
}

fn width(iv: (f64, f64)) -> f64 {
    iv.1 - iv.0
}

/// Goldberg's backward chain of intervals: `Θ₁` the widest step, each next interval the
/// widest whose image is narrower than the last by more than `slack`, until the image of
/// the whole circle is. Returns the chain (last action first) and whether an interval
/// ends or starts inside a ramp.
fn chain(
    breaks: &Breaks,
    t: f64,
    step: &crate::transfer::TransferPiece,
    whole_image: f64,
    slack: f64,
) -> Result<(Vec<(f64, f64)>, bool), NoPlan> {
    let k = breaks.pieces();
    let mut search = breaks.search();
    let mut intervals: Vec<(f64, f64)> = vec![(step.from, step.to)];
    let mut ramps = false;
    if step.width() >= t - STRICT {
        return Ok((intervals, ramps));
    }
    loop {
        let w = width(intervals[intervals.len() - 1]);
        if whole_image < w - slack {
            return Ok((intervals, ramps));
        }
        match search.widest_under(w - slack) {
            Some((iv, in_ramp)) if width(iv) > w + STRICT => {
                intervals.push(iv);
                ramps |= in_ramp;
            }
            _ => {
                return Err(NoPlan {
                    reason: format!(
                        "no interval wider than {:.4}° has an image narrower than that \
                         (ramps keep the orientations apart)",
                        w.to_degrees()
                    ),
                })
            }
        }
        if intervals.len() > 4 * k + 8 {
            return Err(NoPlan {
                reason: "the plan does not converge".into(),
            });
        }
    }
}

/// The largest gripper angle error (radians) for which a plan exists, to `1e-9` rad by
/// bisection ([`plan_for`] succeeds for every smaller error, since a plan tolerant of an
/// error tolerates any smaller one); `None` if there is no plan even without errors.
///
/// A plan of one action tolerates any error; as for its margin, that is reported as
/// 180° (π).
pub fn largest_angle_error(f: &Transfer) -> Option<f64> {
    if plan_for(f, 0.0).ok()?.actions.len() == 1 {
        return Some(std::f64::consts::PI);
    }
    let (mut lo, mut hi) = (0.0, 0.25 * f.symmetry);
    if plan_for(f, hi).is_ok() {
        return Some(hi);
    }
    while hi - lo > 1e-9 {
        let mid = 0.5 * (lo + hi);
        if plan_for(f, mid).is_ok() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}
