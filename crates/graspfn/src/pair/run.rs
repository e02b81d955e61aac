//! Sign runs of a pair function over normal angles: the circular lists that the
//! extrema and the hull's bitangents are read from.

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
