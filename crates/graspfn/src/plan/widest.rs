//! One stage of Goldberg's backward chain (`plan::goldberg`): the widest interval
//! whose image is narrower than a limit, by the scan that defines the answer.
//!
//! **The scan.** Breakpoints `B₀ < B₁ < … < B_{n−1}` over one period and one symmetry
//! period, `F(Bᵢ)` and `F(Bᵢ⁻)` at each ([`Breakpoint`]). For a start `Bᵢ` (`i < n₁`, the
//! first period) and a limit `λ`, the end pointer `J(i)` is the first `j ≥ i + 1` from
//! which the scan may not advance, where advancing from `j` needs
//! `F(B_{j+1}⁻) − F(Bᵢ) < λ` and `B_j − Bᵢ < T`. The candidate is `[Bᵢ, B_{J(i)})` with
//! image `F(B_{J(i)}⁻) − F(Bᵢ)`, accepted if that is below `λ` and the width at most `T`;
//! intervals with an end inside a ramp add more candidates ([`scan`]). Of the accepted
//! candidates, in the order of their starts, the scan keeps the widest, a tie within
//! [`STRICT`] going to the narrower image, then to the first: it compares each candidate
//! with the best so far, `c` replacing `b` when `|c| > |b| + STRICT`, or
//! `||c| − |b|| ≤ STRICT` and `|F(c)| < |F(b)| − STRICT`. That relation is not transitive,
//! so the result is the scan's and nothing else: it is what every stage must give.
//! The scan costs `O(n)` per stage, and a plan of `L` actions `O(n·L)`;
//! `plan::pairs` gives the same answers faster where it can prove them.

use crate::transfer::function::Breakpoint;

/// Images must be narrower than their target interval by at least this (radians).
pub const STRICT: f64 = 1e-9;

/// Room for rounding in the bounds (radians): a sum of a few angles below 64 rad rounds
/// by less than 1e-13.
pub const TINY: f64 = 1e-12;

/// The width of an interval.
pub fn width(iv: (f64, f64)) -> f64 {
    iv.1 - iv.0
}

/// The scan's rule: whether the candidate `iv` with image `img` replaces `best`.
pub fn better(iv: (f64, f64), img: f64, best: Option<((f64, f64), f64)>) -> bool {
    match best {
        None => true,
        Some((b, bimg)) => {
            width(iv) > width(b) + STRICT
                || ((width(iv) - width(b)).abs() <= STRICT && img < bimg - STRICT)
        }
    }
}

/// The widest interval, with a start among the first `k` breakpoints or inside the ramp
/// before one, whose image `F(b⁻) − F(a)` is narrower than `limit`; ties go to the
/// narrower image, then to the first (all within [`STRICT`], so that rounding never
/// changes the choice). Also says whether an end lies inside a ramp. `ramps`: whether any
/// piece is a ramp (without, the second sweep finds nothing and is skipped).
///
/// An optimal interval has an end at a breakpoint (moving both ends along ramps keeps
/// its width and its image), and where it has only one, the other lies inside a ramp,
/// where `F(x) = x`: there the image grows exactly as fast as the interval, so the end
/// goes as far as the limit allows. Two pointers over the starts (ends extended into the
/// ramp that follows), and over the ends (starts extended into the ramp before): linear
/// in `bps.len()`.
pub fn scan(
    bps: &[Breakpoint],
    k: usize,
    limit: f64,
    cap: f64,
    ramps: bool,
) -> Option<((f64, f64), bool)> {
    let mut best: Option<((f64, f64), f64, bool)> = None;
    let mut consider = |iv: (f64, f64), img: f64, in_ramp: bool| {
        if img >= limit || width(iv) > cap + STRICT || iv.1 <= iv.0 {
            return;
        }
        if better(iv, img, best.map(|(b, bimg, _)| (b, bimg))) {
            best = Some((iv, img, in_ramp));
        }
    };
    // A hair inside the limit, where an end goes as far as a ramp allows.
    let inside = |x: f64| x - STRICT * 1e-3;
    let mut j = 1;
    for i in 0..k.min(bps.len()) {
        j = j.max(i + 1);
        if j >= bps.len() {
            break;
        }
        let base = bps[i].right;
        while j + 1 < bps.len() && bps[j + 1].left - base < limit && bps[j].at - bps[i].at < cap {
            j += 1;
        }
        consider((bps[i].at, bps[j].at), bps[j].left - base, false);
        // The end carried on into a ramp that starts at B_j.
        if bps[j].ramp_after && bps[j].right - base < limit {
            let next = bps.get(j + 1).map_or(f64::INFINITY, |b| b.at);
            let end = inside((base + limit).min(next)).min(bps[i].at + cap);
            if end > bps[j].at {
                consider((bps[i].at, end), end - base, true);
            }
        }
    }
    if !ramps {
        return best.map(|(iv, _, in_ramp)| (iv, in_ramp));
    }
    // The ends at breakpoints, the starts carried back into a ramp that ends at B_i.
    let mut i = 0;
    for j in 1..bps.len() {
        while i < j && bps[j].left - bps[i].right >= limit {
            i += 1;
        }
        if i == 0 || i >= j || i > k {
            continue;
        }
        let before = &bps[i - 1];
        if before.ramp_after {
            let start = (bps[j].left - limit + STRICT * 1e-3).max(before.at);
            if start < bps[i].at && bps[j].at - start <= cap {
                consider((start, bps[j].at), bps[j].left - start, true);
            }
        }
    }
    best.map(|(iv, _, in_ramp)| (iv, in_ramp))
}
