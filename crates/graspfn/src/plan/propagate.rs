//! The plan's own check: the whole circle of initial orientations propagated through
//! the actions as intervals of the transfer function, exactly. (The check that shares
//! nothing with the transfer function is the `verify` stage's.)
//!
//! Because the lifted transfer function `F` is non-decreasing, the image of an interval
//! `[x, y]` is the interval `[F(x), F(y)]`; the first action, which meets the part in
//! every orientation, sends the whole circle to `T` minus `F`'s largest jump. Each later
//! action shifts that image by the change of gripper angle. The plan is correct when the
//! last image is a single orientation (modulo the symmetry period `T`). Interval ends
//! within [`VERIFY_TOL`] of a piece boundary are sent to both sides, so a plan passes
//! only with room to spare.
//!
//! The **margin** is the largest error `ε` that every action may make (each gripper
//! angle off by up to `±ε`, independently) with the plan still correct. An error in
//! action `k` moves the part's world orientation after it, so the orientation seen by
//! action `k + 1` moves by the difference of two errors: each stage's input is widened
//! by `±2ε`, and `ε` is found by bisection on this exact check. A single-action plan
//! tolerates any error; its margin is reported as 180°.

use crate::geom::wrap;
use crate::transfer::function::{largest_jump, Lookup, Transfer};

/// Interval ends this close to a piece boundary count on both sides (radians).
pub const VERIFY_TOL: f64 = 1e-12;
/// The final image is one orientation when narrower than this (radians).
pub const FINAL_TOL: f64 = 1e-9;

/// Propagates every orientation through the actions (world gripper angles), with each
/// stage's input widened by `±2·eps`. Returns the final jaw direction (in `[0, T)`), or
/// why the plan fails.
pub fn verify(f: &Transfer, actions: &[f64], tol: f64, eps: f64) -> Result<f64, String> {
    Propagation::new(f).run(actions, tol, eps)
}

/// What every propagation through one function starts from: the image of the whole
/// circle, and the function's [`Lookup`].
struct Propagation<'a> {
    f: Lookup<'a>,
    t: f64,
    first: (f64, f64),
}

impl<'a> Propagation<'a> {
    fn new(f: &'a Transfer) -> Propagation<'a> {
        let t = f.symmetry;
        let start = f.pieces[0].from;
        let bps = f.breakpoints(start, t);
        let count = bps.iter().filter(|b| b.at < start + t).count().max(1);
        let cut = largest_jump(&bps[..count]);
        Propagation {
            f: Lookup::new(f),
            t,
            first: (cut.right, cut.left + t),
        }
    }

    /// [`verify`].
    fn run(&self, actions: &[f64], tol: f64, eps: f64) -> Result<f64, String> {
        let t = self.t;
        if actions.is_empty() {
            return Err("the plan has no action".into());
        }
        let mut image = self.first;
        for k in 1..actions.len() {
            let shift = actions[k] - actions[k - 1];
            let input = (image.0 + shift - 2.0 * eps, image.1 + shift + 2.0 * eps);
            if input.1 - input.0 >= t {
                return Err(format!(
                    "before action {}, the orientations cover a whole period",
                    k + 1
                ));
            }
            image = (self.f.eval(input.0 - tol), self.f.eval(input.1 + tol));
        }
        let w = image.1 - image.0;
        if w > FINAL_TOL {
            return Err(format!(
                "after the last action the part may still be anywhere in {:.6}°",
                w.to_degrees()
            ));
        }
        Ok(wrap(image.0, t))
    }
}

/// The plan's margin: the largest per-action error it tolerates (radians).
pub fn margin(f: &Transfer, actions: &[f64]) -> f64 {
    if actions.len() == 1 {
        return std::f64::consts::PI;
    }
    let p = Propagation::new(f);
    if p.run(actions, VERIFY_TOL, 0.0).is_err() {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0, f.symmetry);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if p.run(actions, VERIFY_TOL, mid).is_ok() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}
