//! Sign runs of a pair function over normal angles: the circular lists that the
//! extrema and the hull's bitangents are read from.

use crate::pair::span::Span;

/// A run of constant sign of a pair function: from `start` to the next run's start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Run {
    /// Angle where the run starts.
    pub start: f64,
    /// `+1`, `−1`, or `0` where the function vanishes identically (a ramp).
    pub sign: i8,
}

/// Appends a run, merging it into the previous one when the sign is the same.
pub fn push_run(out: &mut Vec<Run>, start: f64, sign: i8) {
    match out.last() {
        Some(r) if r.sign == sign => {}
        _ => out.push(Run { start, sign }),
    }
}

/// Where run `i` of a circular run list over one `period` ends: the next run's start,
/// or, for the last run, the first run's start a period on.
pub fn run_end(runs: &[Run], i: usize, period: f64) -> f64 {
    match runs.get(i + 1) {
        Some(r) => r.start,
        None => runs[0].start + period,
    }
}

/// The circular run list `runs` over one `period`, without the runs narrower than `eps`
/// (see [`Tolerance::sliver`](crate::tolerance::Tolerance::sliver)): each such run is absorbed by the run before it, and
/// neighbours of one sign are merged, around the circle too. Linear in the number of
/// runs. If every run is a sliver, the widest is kept.
pub fn drop_slivers(runs: &[Run], period: f64, eps: f64) -> Vec<Run> {
    let k = runs.len();
    let width = |i: usize| run_end(runs, i, period) - runs[i].start;
    let mut out: Vec<Run> = Vec::with_capacity(k);
    for (i, r) in runs.iter().enumerate() {
        if width(i) > eps {
            push_run(&mut out, r.start, r.sign);
        }
    }
    if out.is_empty() {
        if let Some(i) = (0..k).max_by(|&i, &j| width(i).total_cmp(&width(j))) {
            out.push(runs[i]);
        }
    }
    if out.len() > 1 && out[0].sign == out[out.len() - 1].sign {
        out.remove(0);
    }
    out
}

/// Runs from roots in a parameter: boundaries at the roots' angles, signs at the
/// parameter midpoints between them. Roots whose angles are within `tol` of each other
/// or of the span's ends are merged away.
#[allow(clippy::too_many_arguments)]
pub fn emit(
    roots: Vec<f64>,
    t0: f64,
    t1: f64,
    phi_of: &dyn Fn(f64) -> f64,
    sign_at: &dyn Fn(f64) -> i8,
    span: &Span,
    tol: f64,
    out: &mut Vec<Run>,
) {
    let mut cuts: Vec<(f64, f64)> = Vec::with_capacity(roots.len() + 2);
    cuts.push((t0, span.lo));
    for r in roots {
        let phi = phi_of(r).max(span.lo).min(span.hi);
        let last = cuts[cuts.len() - 1].1;
        if phi > last + tol && phi < span.hi - tol {
            cuts.push((r, phi));
        }
    }
    cuts.push((t1, span.hi));
    for w in cuts.windows(2) {
        let mut s = sign_at(0.5 * (w[0].0 + w[1].0));
        if s == 0 {
            // A root exactly at the midpoint of a run without sign change: look aside.
            s = sign_at(0.75 * w[0].0 + 0.25 * w[1].0);
        }
        push_run(out, w[0].1, if s == 0 { 1 } else { s });
    }
}
