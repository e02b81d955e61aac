//! A plan proved on every start at once: the set of the part's possible orientations
//! carried through the plan as one interval, with the rest maps of the checked extrema
//! ([`crate::verify::simulate::Rest`]), in `O(K log K + L log K)` for `K` extrema and `L`
//! actions, where simulating every critical start costs `O(K · L)` (hours for a
//! 10⁵-gon's plan of 10⁴ actions).
//!
//! **Why an interval suffices.** A rest map descends one function from the jaw direction
//! `θ`: to the end of a falling run, the start of a rising one, `θ` itself on a ramp. It
//! is non-decreasing in `θ` (lifted: `R(θ + P) = R(θ) + P`), and so is a push-grasp's
//! `R_d ∘ R_r`. An action at gripper angle `α + e` (`|e| ≤ m`, the error it is checked
//! for) takes world rotation `φ` to `φ' = α + e − R(α + e − φ)`. For `φ ∈ [lo, hi]` the
//! jaw direction `x = α + e − φ` lies in `X = [α − m − hi, α + m − lo]`, so `R(x)` lies in
//! `[R(X.lo), R(X.hi)]` and `φ'` in `[α − m − R(X.hi), α + m − R(X.lo)]`: again an
//! interval, whatever the error of each action.
//!
//! **The first action.** From every start the first action ends at one of the map's
//! rest values `V` (each falling or rising run's rest, each ramp's interval), whatever
//! its angle. Modulo the plan's symmetry `t`, those values lie on a circle of length
//! `t`; the complement of their largest gap is an arc, and every start ends, modulo `t`,
//! in it. From there on the interval is carried as above, orientations known only
//! modulo `t`: so each end is taken over every copy, `min_j R(x_lo + jt) − jt` and
//! `max_j R(x_hi + jt) − jt` for the `turn / t` copies `j` (each lift is monotone). No
//! equivariance is assumed (the symmetry's probes look inside runs, and a step of one
//! copy a hair from its twin's would slip between them). After the last action the
//! rest angles it allows must all lie within the tolerance of the plan's final angle,
//! modulo `t`. Ends are widened by a rounding pad at every step, so that an end on a
//! discontinuity counts both ways.
//!
//! This is a proof for the rest maps; the simulation ([`crate::verify::simulate`]) still
//! runs beside it on sampled starts, as a check of those maps' own bookkeeping.

use crate::plan::{Plan, PlanKind};
use crate::verify::simulate::{act, Rest};
use std::f64::consts::{PI, TAU};

/// Radians by which every interval end is widened (rounding of the lifted angles).
const PAD: f64 = 1e-12;

/// Whether every start, with every action's error within `m`, ends within `tol` of the
/// plan's final angle modulo its symmetry: `Err` says where the proof failed (which
/// proves nothing either way). First with one interval, the arc covering the first
/// action's rest values; if that is too coarse (rest values far apart, each led by the
/// plan to the same end through different steps), with one interval per rest value,
/// merged where they meet, while their number times the plan's length stays within
/// [`PIECES_BUDGET`].
pub fn prove(plan: &Plan, squeeze: &Rest, push: &Rest, m: f64, tol: f64) -> Result<(), String> {
    let t = plan.symmetry;
    if plan.actions.is_empty() {
        return Err("the plan has no action".into());
    }
    let turn = match plan.kind {
        PlanKind::Squeeze => PI,
        PlanKind::PushGrasp => TAU,
    };
    let copies = (turn / t).round();
    if !(copies >= 1.0 && (copies * t - turn).abs() <= 1e-9 * turn) {
        return Err("the symmetry is not a whole fraction of a turn".into());
    }
    let copies = copies as usize;
    let values = match plan.kind {
        PlanKind::Squeeze => squeeze.images(),
        PlanKind::PushGrasp => push
            .images()
            .into_iter()
            .map(|(lo, hi)| (squeeze.rest(lo), squeeze.rest(hi)))
            .collect(),
    };
    let Some(arc) = covering_arc(&values, t) else {
        return Err("the first action's rest values leave no gap".into());
    };
    let carry = |pieces: Vec<(f64, f64)>| carry(plan, squeeze, push, m, copies, pieces);
    let one = carry(vec![arc]);
    if one.as_ref().is_ok_and(|ends| ends_agree(plan, ends, tol)) {
        return Ok(());
    }
    let ends = match one {
        Err(Stop::Budget) => return Err(Stop::Budget.into()),
        _ if values.len() > 1 => carry(merged(values, t, 0.0))?,
        one => one?,
    };
    if ends_agree(plan, &ends, tol) {
        return Ok(());
    }
    let (lo, hi) = ends
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.0), b.max(p.1))
        });
    Err(format!(
        "the part ends somewhere in {:.6}° to {:.6}°, not within {:.2e}° of {:.6}°",
        lo.to_degrees(),
        hi.to_degrees(),
        tol.to_degrees(),
        plan.final_angle.to_degrees()
    ))
}

/// Rest evaluations (pieces, times copies, times actions) that a proof may spend.
pub const PIECES_BUDGET: usize = 20_000_000;

/// Why carrying the orientations through a plan stopped short.
enum Stop {
    /// At [`PIECES_BUDGET`].
    Budget,
    /// Where the orientations spread over a whole symmetry: what, in words.
    Spread(String),
}

impl From<Stop> for String {
    fn from(s: Stop) -> String {
        match s {
            Stop::Budget => "too many separate orientations to carry".into(),
            Stop::Spread(why) => why,
        }
    }
}

/// The rest angles after the plan's last action, from `pieces`, the rest angles after
/// its first (lifted intervals, modulo the symmetry): each carried through the later
/// actions, and the images merged where they meet.
fn carry(
    plan: &Plan,
    squeeze: &Rest,
    push: &Rest,
    m: f64,
    copies: usize,
    mut pieces: Vec<(f64, f64)>,
) -> Result<Vec<(f64, f64)>, Stop> {
    let t = plan.symmetry;
    let map = |x: f64| act(plan.kind, squeeze, push, x);
    // The rests from every copy of a jaw direction, each brought back by its copy's turn.
    let rests = |x: f64| (0..copies).map(move |j| map(x + j as f64 * t) - j as f64 * t);
    let mut spent = 0usize;
    for w in plan.actions.windows(2) {
        let (alpha, a) = (w[0], w[1]);
        spent = spent.saturating_add(pieces.len().saturating_mul(2 * copies));
        if spent > PIECES_BUDGET {
            return Err(Stop::Budget);
        }
        for p in &mut pieces {
            // World rotations after the previous action, then this action's jaw
            // directions.
            let (lo, hi) = (alpha - m - p.1 - PAD, alpha + m - p.0 + PAD);
            let (x_lo, x_hi) = (a - m - hi, a + m - lo);
            if x_hi - x_lo >= t {
                return Err(Stop::Spread(format!(
                    "the orientations before the action at {:.6}° span {:.6}°, a whole \
                     symmetry or more",
                    a.to_degrees(),
                    (x_hi - x_lo).to_degrees()
                )));
            }
            let low = rests(x_lo).fold(f64::INFINITY, f64::min);
            let high = rests(x_hi).fold(f64::NEG_INFINITY, f64::max);
            *p = (low, high);
        }
        pieces = merged(pieces, t, PAD);
    }
    Ok(pieces)
}

/// Whether every rest angle the pieces allow lies within `tol` of the final angle,
/// modulo the symmetry.
fn ends_agree(plan: &Plan, ends: &[(f64, f64)], tol: f64) -> bool {
    let t = plan.symmetry;
    ends.iter().all(|&(lo, hi)| {
        // Where the piece starts past the final angle's nearest copy (signed), and then
        // the whole piece from there within the tolerance.
        let s = (lo - plan.final_angle + 0.5 * t).rem_euclid(t) - 0.5 * t;
        s >= -tol && s + (hi - lo) <= tol
    })
}

/// The pieces modulo `t`, sorted, those within `pad` of each other merged.
fn merged(pieces: Vec<(f64, f64)>, t: f64, pad: f64) -> Vec<(f64, f64)> {
    let mut ps = reduced(&pieces, t);
    ps.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(ps.len());
    for p in ps {
        match out.last_mut() {
            Some(q) if p.0 <= q.1 + pad => q.1 = q.1.max(p.1),
            _ => out.push(p),
        }
    }
    out
}

/// Each piece moved by whole turns of `t` to start in `[0, t)` (no width below zero).
fn reduced(pieces: &[(f64, f64)], t: f64) -> Vec<(f64, f64)> {
    pieces
        .iter()
        .map(|&(lo, hi)| {
            let l = lo.rem_euclid(t);
            (l, l + (hi - lo).max(0.0))
        })
        .collect()
}

/// The least arc holding every piece `[lo, hi]` modulo `t`, as lifted ends `(a, b)`,
/// `b − a < t`; `None` if the pieces cover the whole circle.
pub fn covering_arc(pieces: &[(f64, f64)], t: f64) -> Option<(f64, f64)> {
    let reduced = reduced(pieces, t);
    // On the circle `[0, t)`: a piece reaching past `t` also covers the start.
    let mut ps = Vec::with_capacity(reduced.len() + 1);
    for &(lo, hi) in &reduced {
        if hi - lo >= t {
            return None;
        }
        ps.push((lo, hi.min(t)));
        if hi > t {
            ps.push((0.0, hi - t));
        }
    }
    ps.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (&(first, _), _) = ps.split_first()?;
    // The widest gap between the end reached so far and the next piece's start, and the
    // one that wraps round from the last end to the first start.
    let mut reach = f64::NEG_INFINITY;
    let mut best: Option<(f64, f64, f64)> = None;
    for &(lo, hi) in &ps {
        if reach > f64::NEG_INFINITY && lo - reach > best.map_or(0.0, |b| b.0) {
            best = Some((lo - reach, lo, reach + t));
        }
        reach = reach.max(hi);
    }
    let wrap = first + t - reach;
    if wrap > best.map_or(0.0, |b| b.0) {
        best = Some((wrap, first, reach));
    }
    let (gap, a, mut b) = best?;
    // Every piece whole from the arc's start (the rounding of the reduction aside, the
    // end it already has).
    for &(lo, hi) in &reduced {
        b = b.max(a + (lo - a).rem_euclid(t) + (hi - lo));
    }
    (gap > 0.0 && b - a < t).then_some((a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_covering_arc_is_the_complement_of_the_widest_gap() {
        // Points at 1, 2 and 6 (of 7): the widest gap is 2 → 6, so the arc runs 6 → 2 + 7.
        let pts = [(1.0, 1.0), (2.0, 2.0), (6.0, 6.0)];
        assert_eq!(covering_arc(&pts, 7.0), Some((6.0, 9.0)));
        // The gap that wraps: 0.5 and 1.5 on a circle of 7.
        assert_eq!(
            covering_arc(&[(1.5, 1.5), (0.5, 0.5)], 7.0),
            Some((0.5, 1.5))
        );
        // Lifted inputs and an interval: the same as reduced.
        let a = covering_arc(&[(1.0 + TAU, 1.2 + TAU), (3.0 - TAU, 3.0 - TAU)], TAU).unwrap();
        assert!(
            (a.0 - 1.0).abs() < 1e-12 && (a.1 - 3.0).abs() < 1e-12,
            "{a:?}"
        );
        // An interval over the whole circle, or pieces that cover it.
        assert_eq!(covering_arc(&[(0.0, 7.0)], 7.0), None);
        assert_eq!(covering_arc(&[(0.0, 4.0), (3.5, 7.5)], 7.0), None);
        // A piece that wraps past the end covers the start of the circle: the arc holds
        // it whole.
        let a = covering_arc(&[(0.2, 0.2), (3.0, 3.0), (4.0, 10.0)], 7.0).unwrap();
        assert_eq!(a, (4.0, 10.0));
        // One point: an arc of no width.
        assert_eq!(covering_arc(&[(3.0, 3.0)], 7.0), Some((3.0, 3.0)));
    }
}
