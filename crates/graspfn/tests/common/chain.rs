//! Goldberg's backward chain written out plainly, for the planner's tests: every stage
//! lists every candidate interval under its limit, in the order of their starts, and
//! keeps the widest by the planner's rule (ties within `STRICT` to the narrower image,
//! then to the first); the angle-error plan's bisection and the forward placement as
//! `plan::plan_for` states them. `O(n)` per stage, no search structure.

use graspfn::geom::wrap_snap;
use graspfn::plan::STRICT;
use graspfn::transfer::{largest_jump, Breakpoint, Transfer};

/// One candidate: the interval, its image width, whether an end lies inside a ramp.
type Cand = ((f64, f64), f64, bool);

/// Every candidate interval under `limit`, starts among the first `k` breakpoints (or
/// inside the ramp before one), at most `cap` wide: the intervals ending at the last
/// breakpoint each start's image reaches, then those carried into a ramp after that end,
/// then those whose start is carried back into a ramp before the first start an end
/// reaches.
fn candidates(bps: &[Breakpoint], k: usize, limit: f64, cap: f64) -> Vec<Cand> {
    let n = bps.len();
    let mut out = Vec::new();
    let hair = STRICT * 1e-3;
    // The furthest end of start i: advance while the next end's image fits.
    let mut j = 1;
    for i in 0..k.min(n) {
        if i + 1 >= n {
            break;
        }
        j = j.max(i + 1);
        let b = bps[i].right;
        loop {
            let fits = j + 1 < n && bps[j + 1].left - b < limit && bps[j].at - bps[i].at < cap;
            if !fits {
                break;
            }
            j += 1;
        }
        out.push(((bps[i].at, bps[j].at), bps[j].left - b, false));
        if bps[j].ramp_after && bps[j].right - b < limit {
            let next = if j + 1 < n {
                bps[j + 1].at
            } else {
                f64::INFINITY
            };
            let end = ((b + limit).min(next) - hair).min(bps[i].at + cap);
            if end > bps[j].at {
                out.push(((bps[i].at, end), end - b, true));
            }
        }
    }
    // The first start whose image the end j reaches.
    let mut i = 0;
    for j in 1..n {
        while i < j && bps[j].left - bps[i].right >= limit {
            i += 1;
        }
        if i == 0 || i >= j || i > k || !bps[i - 1].ramp_after {
            continue;
        }
        let start = (bps[j].left - limit + hair).max(bps[i - 1].at);
        if start < bps[i].at && bps[j].at - start <= cap {
            out.push(((start, bps[j].at), bps[j].left - start, true));
        }
    }
    out
}

/// The widest candidate by the planner's rule, and whether it has an end in a ramp.
pub fn widest(bps: &[Breakpoint], k: usize, limit: f64, cap: f64) -> Option<((f64, f64), bool)> {
    let w = |iv: (f64, f64)| iv.1 - iv.0;
    let mut best: Option<Cand> = None;
    for c in candidates(bps, k, limit, cap) {
        let (iv, img, _) = c;
        if img >= limit || w(iv) > cap + STRICT || iv.1 <= iv.0 {
            continue;
        }
        let replace = match best {
            None => true,
            Some((b, bimg, _)) => {
                w(iv) > w(b) + STRICT || ((w(iv) - w(b)).abs() <= STRICT && img < bimg - STRICT)
            }
        };
        if replace {
            best = Some(c);
        }
    }
    best.map(|(iv, _, r)| (iv, r))
}

/// The chain (last action first) with slack `slack`, and whether an end lies in a ramp;
/// `None` where it does not converge.
pub fn chain(f: &Transfer, slack: f64) -> Option<(Vec<(f64, f64)>, bool)> {
    let t = f.symmetry;
    let bps = f.breakpoints(f.pieces[0].from, f.period + t);
    let k = f.pieces.len();
    let step = f.widest_step(STRICT)?;
    let cut = largest_jump(&bps[..k]);
    let whole = t - (cut.right - cut.left);
    let mut out = vec![(step.from, step.to)];
    let mut ramps = false;
    if step.width() >= t - STRICT {
        return Some((out, ramps));
    }
    loop {
        let w = out[out.len() - 1].1 - out[out.len() - 1].0;
        if whole < w - slack {
            return Some((out, ramps));
        }
        let (iv, r) = widest(&bps, k, w - slack, t)?;
        if iv.1 - iv.0 <= w + STRICT || out.len() > 4 * k + 8 {
            return None;
        }
        out.push(iv);
        ramps |= r;
    }
}

/// A plan: the intervals of its stages (the first the whole circle), and its actions.
pub type Plan = (Vec<(f64, f64)>, Vec<f64>);

/// The plan for gripper angle errors `eps`; `None` where the chain fails.
pub fn plan(f: &Transfer, eps: f64) -> Option<Plan> {
    let t = f.symmetry;
    let need = 4.0 * eps + STRICT;
    let (mut intervals, ramps) = chain(f, need)?;
    if ramps || eps > 0.0 {
        let n = intervals.len();
        let (mut lo, mut hi) = (need, t);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            match chain(f, mid) {
                Some((c, _)) if c.len() <= n => lo = mid,
                _ => hi = mid,
            }
        }
        if let Some((c, _)) = chain(f, lo) {
            intervals = c;
        }
    }
    let bps = f.breakpoints(f.pieces[0].from, f.period + t);
    let cut = largest_jump(&bps[..f.pieces.len()]);
    let step = f.widest_step(STRICT)?;
    let mut stages = vec![(cut.at, cut.at + t)];
    let mut image = (cut.right, cut.left + t);
    let mut action = 0.0;
    let mut actions = vec![0.0];
    if step.width() < t - STRICT {
        for &(a, b) in intervals.iter().rev() {
            let shift = 0.5 * (a + b) - 0.5 * (image.0 + image.1);
            action += shift;
            image = (f.eval(image.0 + shift), f.eval(image.1 + shift));
            stages.push((a, b));
            actions.push(action);
        }
    }
    let actions = actions
        .iter()
        .map(|&a| wrap_snap(a, f.period, 1e-12))
        .collect();
    Some((stages, actions))
}

/// The plan's propagation (`plan::propagate::verify`) by `Transfer::eval`: every
/// orientation through the actions as intervals, each input widened by `±2·eps`; the
/// final image's width.
fn propagated(f: &Transfer, actions: &[f64], tol: f64, eps: f64) -> Option<f64> {
    let t = f.symmetry;
    let start = f.pieces[0].from;
    let bps = f.breakpoints(start, t);
    let count = bps.iter().filter(|b| b.at < start + t).count().max(1);
    let cut = largest_jump(&bps[..count]);
    let mut image = (cut.right, cut.left + t);
    for k in 1..actions.len() {
        let shift = actions[k] - actions[k - 1];
        let input = (image.0 + shift - 2.0 * eps, image.1 + shift + 2.0 * eps);
        if input.1 - input.0 >= t {
            return None;
        }
        image = (f.eval(input.0 - tol), f.eval(input.1 + tol));
    }
    Some(image.1 - image.0)
}

/// The plan's margin as `plan::propagate::margin` states it: the bisection, 60 times, on
/// the propagation with every input widened.
pub fn margin(f: &Transfer, actions: &[f64]) -> f64 {
    let ok = |eps: f64| propagated(f, actions, 1e-12, eps).is_some_and(|w| w <= 1e-9);
    if actions.len() == 1 {
        return std::f64::consts::PI;
    }
    if !ok(0.0) {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0, f.symmetry);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}
