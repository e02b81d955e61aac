//! The stages of one chain of Goldberg's planner (`plan::goldberg`) by the pairs
//! of starts and ends that can be widest, each stage proved to give what the scan of
//! [`crate::plan::widest`] gives, and that scan where the proof fails.
//!
//! **Pairs.** On a non-decreasing function the width of a candidate splits exactly as
//! `|[Bᵢ, B_j)| = |F| + αᵢ + v_j`, with `αᵢ = F(Bᵢ) − Bᵢ` (where the start's image sits in
//! its piece) and `v_j = B_j − F(B_j⁻)` (where the end's sits), and `|F| < λ`. So a pair
//! `(i, j)` with `αᵢ + v_j < τ` is narrower than `λ + τ`, at every stage. [`Search`] picks
//! `τ` once, so that about [`BUDGET`]` · n₁` pairs have `αᵢ + v_j ≥ τ` (the *qualifying*
//! pairs), and follows, as `λ` grows, each start's end pointer only where its end
//! qualifies: a start waits for its next qualifying end (found in a max-tree over `v`, in
//! `O(log n)`) and is woken when `λ` passes the image of that end; while its pointer is at
//! a qualifying end the pair is *live*, in a heap by width, until `λ` passes the image
//! of the next end. A stage then pops the widest live pair, `W`.
//!
//! **Why it is the scan's answer.** (1) If `W − 4·STRICT ≥ λ + τ`, every accepted
//! candidate at least `θ = W − 4·STRICT` wide is live (a candidate that is not live has a
//! non-qualifying pair, and is narrower than `λ + τ`). (2) Replaying the scan's rule on
//! just those candidates, in the order of their starts, gives the scan's result provided
//! every best the replay holds is wider than `θ + STRICT`: before the first of them the
//! scan holds nothing or a candidate narrower than `θ`, which the first replaces (it is
//! wider by more than `STRICT`); and while both hold the same best `b`, a skipped
//! candidate `c` (narrower than `θ`) neither is wider than `b` nor within `STRICT` of it,
//! so it replaces nothing, and the candidates both see are judged alike. By induction
//! both end with the same best. Where (1) or (2) fails, the stage runs the scan.
//! Rounding: the identity holds exactly for the reals the floats stand for, and every
//! test is made on the computed values with [`TINY`] of room, far above the rounding of
//! sums of a few angles below 64 rad. The search runs only where the breakpoints, their
//! values and their values' limits are finite and non-decreasing (what the proofs use:
//! then `J(i)` is the first false of a predicate true on a prefix, the same for the scan's
//! carried pointer and for a search from any point below it) and no piece is a ramp.
//!
//! **Cost.** Setting up costs `O(n log n)` per plan (sorting `α` and `v` for `τ`). A stage
//! costs `O(log n)` per start woken (a gallop of its pointer, a search of [`Firsts`], a
//! bucket of [`Wakes`]) plus the live heap, and `O(n)` where it scans. A start is woken at
//! most three times per qualifying pair it passes (reaching its end, its image coming under
//! the limit, leaving it), and passes each at most once in a chain, so a chain costs
//! `O(BUDGET · n log n)` for its wakes plus `O(n)` per stage that scans: `O(n (log n + S))`
//! for `S` scanning stages, never more than `O(n · L)`, the scan's own cost (a search whose
//! stages mostly scan stops trying: [`Search::widest_under`]).
//!
//! How many stages scan depends on the part (a part with a ramp always scans, both sweeps,
//! as before). Where the widest intervals are those whose ends sit far into their pieces
//! (steps of uneven widths: points at random angles of a circle, the parts),
//! `W − λ` stays above `τ` and almost no stage scans (1 of 16 601 at 128 000 points):
//! `plan::plan` of that push-grasp function takes 46, 85, 208 and 506 ms at 16 000,
//! 32 000, 64 000 and 128 000 points, ×1.8, ×2.4, ×2.4 per doubling while the plan's length
//! doubles too (`cargo bench -p graspfn --bench planner`, criterion, on this shared 2-core
//! machine), where the scan took 1.5, 5.3, 17.5 and 69 s. Where every start is about as
//! good as any (near-uniform steps: points of a circle at angles jittered by ±0.3 of their
//! spacing, the server tests' slow part), the widest interval is decided by where each
//! start's image lands among the ends, which no bound on `α + v` sees: nearly half of all
//! pairs would qualify, so every stage scans and the chain is the scan's `O(n · L)` with
//! `L ≈ 0.75·n`: 1.27, 4.50, 17.7 and 68 s, ×3.6, ×3.9, ×3.9 per doubling (the scan without
//! its second sweep, which only ramps use, on the fields apart: 3.2 to 3.6 times faster
//! than before, 4.1, 16.8, 57 and 245 s).

use crate::plan::queues::{Firsts, Wakes, NONE};
use crate::plan::widest::{better, scan, width, STRICT, TINY};
use crate::transfer::function::Breakpoint;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// The qualifying pairs aimed at, per start.
pub const BUDGET: usize = 48;

/// How far below the widest live pair the scan is replayed.
const REPLAY: f64 = 4.0 * STRICT;

/// The breakpoints of one plan, and what the search keeps of them across its chains.
pub struct Breaks<'a> {
    bps: &'a [Breakpoint],
    k: usize,
    cap: f64,
    ramps: bool,
    pairs: Option<Pairs>,
}

impl<'a> Breaks<'a> {
    /// The breakpoints `bps` (the starts among the first `k`), intervals at most `cap`
    /// wide (the symmetry period).
    pub fn new(bps: &'a [Breakpoint], k: usize, cap: f64) -> Breaks<'a> {
        let ramps = bps.iter().any(|b| b.ramp_after);
        let pairs = if ramps { None } else { Pairs::new(bps, k, cap) };
        Breaks {
            bps,
            k,
            cap,
            ramps,
            pairs,
        }
    }

    /// The number of starts' breakpoints (the transfer function's pieces).
    pub fn pieces(&self) -> usize {
        self.k
    }

    /// A search for one chain (limits that only grow).
    pub fn search(&self) -> Search<'_> {
        Search {
            b: self,
            live: None,
            on: self.pairs.is_some(),
            stages: 0,
            tried: 0,
            scans: 0,
        }
    }
}

/// The fixed part of the pair search: the breakpoints by field, `v` (with [`Firsts`] over
/// it), and each start's threshold `τ − αᵢ`.
struct Pairs {
    at: Vec<f64>,
    left: Vec<f64>,
    right: Vec<f64>,
    v: Firsts,
    thr: Vec<f64>,
    tau: f64,
    n1: usize,
}

impl Pairs {
    /// `None` where the proofs do not hold (see the module) or there is nothing to search.
    fn new(bps: &[Breakpoint], k: usize, cap: f64) -> Option<Pairs> {
        let n = bps.len();
        let n1 = k.min(n.saturating_sub(1));
        let ok = |x: f64| x.is_finite() && x.abs() < 64.0;
        if n1 == 0 || n >= NONE as usize || !(cap.is_finite() && cap > 0.0) {
            return None;
        }
        let sorted = bps
            .windows(2)
            .all(|w| w[0].at <= w[1].at && w[0].left <= w[1].left && w[0].right <= w[1].right);
        if !sorted || !bps.iter().all(|b| ok(b.at) && ok(b.left) && ok(b.right)) {
            return None;
        }
        let at: Vec<f64> = bps.iter().map(|b| b.at).collect();
        let left: Vec<f64> = bps.iter().map(|b| b.left).collect();
        let right: Vec<f64> = bps.iter().map(|b| b.right).collect();
        let alpha: Vec<f64> = (0..n1).map(|i| right[i] - at[i]).collect();
        let v: Vec<f64> = (0..n).map(|j| at[j] - left[j]).collect();
        let tau = budget_tau(&alpha, &v[1..], BUDGET.saturating_mul(n1));
        let thr = alpha.iter().map(|a| tau - a).collect();
        Some(Pairs {
            v: Firsts::new(&v),
            at,
            left,
            right,
            thr,
            tau,
            n1,
        })
    }

    /// [`scan`] where no piece is a ramp (its first sweep only), on the fields apart: the
    /// same candidates in the same order, judged by the same rule, a candidate narrower
    /// than the best by more than [`STRICT`] (and [`TINY`]) skipped before the rule (it
    /// cannot win).
    fn scan(&self, limit: f64, cap: f64) -> Option<((f64, f64), bool)> {
        let (at, left, right) = (&self.at[..], &self.left[..], &self.right[..self.n1]);
        // The pointer advances from j < m while next[j] (the image before B_{j+1}) fits.
        let m = at.len() - 1;
        let (here, next) = (&at[..m], &left[1..]);
        let mut best: Option<((f64, f64), f64)> = None;
        let mut low = f64::NEG_INFINITY;
        let mut j = 1;
        for (i, &base) in right.iter().enumerate() {
            j = j.max(i + 1);
            let a = at[i];
            while j < m && next[j] - base < limit && here[j] - a < cap {
                j += 1;
            }
            let iv = (a, at[j]);
            let img = left[j] - base;
            if width(iv) < low || img >= limit || width(iv) > cap + STRICT || iv.1 <= iv.0 {
                continue;
            }
            if better(iv, img, best) {
                best = Some((iv, img));
                low = (width(iv) - STRICT) - TINY;
            }
        }
        best.map(|(iv, _)| (iv, false))
    }

    /// Whether the scan's pointer at start `p` advances from `j` under `limit`.
    #[inline]
    fn adv(&self, p: usize, j: usize, limit: f64, cap: f64) -> bool {
        j + 1 < self.at.len()
            && self.left[j + 1] - self.right[p] < limit
            && self.at[j] - self.at[p] < cap
    }

    /// `J(p)` under `limit`, given that the pointer advances from every `j` in
    /// `[p + 1, from)`: the first `j ≥ from` from which it does not (a gallop, then a
    /// bisection).
    fn end(&self, p: usize, from: usize, limit: f64, cap: f64) -> usize {
        let from = from.max(p + 1);
        if !self.adv(p, from, limit, cap) {
            return from;
        }
        // The pointer advances from lo, not from hi.
        let (mut lo, mut hi) = (from, self.at.len() - 1);
        let mut step = 1;
        while lo + step < hi {
            if !self.adv(p, lo + step, limit, cap) {
                hi = lo + step;
                break;
            }
            lo += step;
            step *= 2;
        }
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            if self.adv(p, mid, limit, cap) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        hi
    }
}

/// The smallest `τ` (to a bisection's precision) for which at most `budget` pairs of an
/// `α` and a `v` have `α + v ≥ τ`.
fn budget_tau(alpha: &[f64], v: &[f64], budget: usize) -> f64 {
    let mut a = alpha.to_vec();
    let mut w = v.to_vec();
    a.sort_by(f64::total_cmp);
    w.sort_by(|x, y| y.total_cmp(x));
    // Pairs with α + v ≥ τ: α ascending, the v ≥ τ − α a growing prefix of w.
    let count = |tau: f64| {
        let (mut total, mut m) = (0usize, 0usize);
        for &x in &a {
            while m < w.len() && w[m] >= tau - x {
                m += 1;
            }
            total = total.saturating_add(m);
        }
        total
    };
    let (Some(&amax), Some(&vmax)) = (a.last(), w.first()) else {
        return f64::INFINITY;
    };
    let (mut lo, mut hi) = (a[0] + w[w.len() - 1] - 1.0, amax + vmax + 1.0);
    if count(lo) <= budget {
        return lo;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if count(mid) <= budget {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// A width, ordered by [`f64::total_cmp`].
#[derive(Clone, Copy, PartialEq)]
struct Key(f64);

impl Eq for Key {}

impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Key) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Key {
    fn cmp(&self, o: &Key) -> Ordering {
        self.0.total_cmp(&o.0)
    }
}

/// The live pairs, the starts' wake-ups, and each start's live end.
struct Live {
    /// `(width, start, end)`, the widest first; stale where `end` is not the start's.
    pairs: BinaryHeap<(Key, u32, u32)>,
    wakes: Wakes,
    ends: Vec<u32>,
    limit: f64,
    due: Vec<(usize, usize)>,
}

/// The stages of one chain: [`Search::widest_under`] for limits that only grow.
pub struct Search<'b> {
    b: &'b Breaks<'b>,
    live: Option<Live>,
    on: bool,
    /// Stages, stages tried by the pairs, and of those the ones that scanned.
    stages: usize,
    tried: usize,
    scans: usize,
}

impl Search<'_> {
    /// The scan's answer under `limit` ([`scan`]), by the pairs where they prove it and by
    /// the scan where not. A search that scans at more than a quarter of its stages (past
    /// the first 16) stops following pairs: its stages cost what the scan does.
    pub fn widest_under(&mut self, limit: f64) -> Option<((f64, f64), bool)> {
        crate::cancel::checkpoint();
        self.stages += 1;
        if self.on {
            self.tried += 1;
            if let Some(found) = self.by_pairs(limit) {
                return found;
            }
            self.scans += 1;
            if self.scans > 16 + self.tried / 4 {
                self.on = false;
                self.live = None;
            }
        }
        let b = self.b;
        match &b.pairs {
            Some(pr) => pr.scan(limit, b.cap),
            None => scan(b.bps, b.k, limit, b.cap, b.ramps),
        }
    }

    /// The stages so far, and how many of them the pairs proved.
    pub fn proved(&self) -> (usize, usize) {
        (self.stages, self.tried - self.scans)
    }

    /// The answer if the pairs prove it (see the module), `None` if the stage must scan.
    fn by_pairs(&mut self, limit: f64) -> Option<Option<((f64, f64), bool)>> {
        let pr = self.b.pairs.as_ref()?;
        let cap = self.b.cap;
        // Every value compared below is finite.
        if !limit.is_finite() {
            return None;
        }
        if self.live.as_ref().is_none_or(|l| limit < l.limit) {
            self.live = Some(start_live(pr, limit, cap));
        }
        let live = self.live.as_mut()?;
        live.limit = limit;
        let mut due = std::mem::take(&mut live.due);
        live.wakes.due(limit, &mut due);
        for &(p, from) in &due {
            live.ends[p] = NONE;
            let j = pr.end(p, from, limit, cap);
            settle(pr, live, p, j, limit, cap);
        }
        due.clear();
        live.due = due;
        if live.pairs.len() > 2 * pr.n1 + 64 {
            let ends = &live.ends;
            live.pairs.retain(|&(_, p, q)| ends[p as usize] == q);
        }
        while let Some(&(_, p, q)) = live.pairs.peek() {
            if live.ends[p as usize] == q {
                break;
            }
            live.pairs.pop();
        }
        let &(Key(top), ..) = live.pairs.peek()?;
        let theta = top - REPLAY;
        if theta < (limit + pr.tau) + 2.0 * TINY {
            return None;
        }
        // Every accepted candidate at least theta wide is live: replay the scan on them.
        let mut near = Vec::new();
        while let Some(&e) = live.pairs.peek() {
            if live.ends[e.1 as usize] != e.2 {
                live.pairs.pop();
                continue;
            }
            if e.0 .0 < theta {
                break;
            }
            near.push(live.pairs.pop()?);
        }
        live.pairs.extend(near.iter().copied());
        near.sort_by_key(|e| e.1);
        let mut best: Option<((f64, f64), f64)> = None;
        for &(_, p, q) in &near {
            let (p, q) = (p as usize, q as usize);
            let iv = (pr.at[p], pr.at[q]);
            let img = pr.left[q] - pr.right[p];
            if better(iv, img, best) {
                if width(iv) <= (theta + STRICT) + TINY {
                    return None;
                }
                best = Some((iv, img));
            }
        }
        Some(best.map(|(iv, _)| (iv, false)))
    }
}

/// The pairs' state at a first limit: every start's pointer (the scan's two pointers),
/// settled.
fn start_live(pr: &Pairs, limit: f64, cap: f64) -> Live {
    let mut live = Live {
        pairs: BinaryHeap::new(),
        wakes: Wakes::new(pr.n1, limit, limit.max(0.0) + cap, 2 * pr.n1),
        ends: vec![NONE; pr.n1],
        limit,
        due: Vec::new(),
    };
    let vmax = pr.v.max();
    let mut j = 1;
    for p in 0..pr.n1 {
        j = j.max(p + 1);
        while pr.adv(p, j, limit, cap) {
            j += 1;
        }
        if vmax >= pr.thr[p] {
            settle(pr, &mut live, p, j, limit, cap);
        }
    }
    live
}

/// Start `p` with its pointer at `j = J(p)` under `limit`: live if its end qualifies and
/// the candidate is accepted, and woken when that may change; else woken at its next
/// qualifying end. Every key set is at least `limit`: the pointer does not advance from
/// `j`, and the ends after `j` have images no smaller.
fn settle(pr: &Pairs, live: &mut Live, p: usize, j: usize, limit: f64, cap: f64) {
    let base = pr.right[p];
    // The pointer moves past j once the limit is above this.
    let past = if j + 1 < pr.at.len() && pr.at[j] - pr.at[p] < cap {
        pr.left[j + 1] - base
    } else {
        f64::INFINITY
    };
    if pr.v.value(j) >= pr.thr[p] {
        let w = pr.at[j] - pr.at[p];
        let img = pr.left[j] - base;
        let kept = w <= cap + STRICT && pr.at[j] > pr.at[p];
        if kept && img < limit {
            live.ends[p] = j as u32;
            live.pairs.push((Key(w), p as u32, j as u32));
            live.wakes.set(p, past, j);
        } else if kept {
            // Accepted once the limit is above its image (the pointer cannot move first).
            live.wakes.set(p, img, j);
        } else {
            live.wakes.set(p, past, j);
        }
    } else if let Some(q) = pr.v.first(j + 1, pr.thr[p]) {
        // The pointer reaches q once it advances from q − 1.
        let key = if pr.at[q - 1] - pr.at[p] < cap {
            pr.left[q] - base
        } else {
            f64::INFINITY
        };
        live.wakes.set(p, key, q);
    }
}
