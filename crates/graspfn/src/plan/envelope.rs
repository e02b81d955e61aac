//! The envelope of a tolerance class (issue 13) and Goldberg's planner on it: for every
//! member of the class (a center of mass in a disc, vertices in discs), the outcomes of
//! one action from jaw direction `θ` lie in `[F⁻(θ), F⁺(θ)]`, both non-decreasing step
//! functions.
//!
//! **From stretches.** The class's derivative bounds cut one period of jaw angles into
//! stretches where every member turns forwards (the function falls), where every member
//! turns back (it rises), and *bands* where a member may stop ([`Turn`]). A part that turns
//! forwards enters the next band and may leave it forwards only into a region where it
//! turns forwards again; so it stops at the latest in the first band after which it turns
//! back, and at the earliest in the first band it meets. Likewise backwards; from inside a
//! band it may go either way. A band between a backwards and a forwards stretch in which
//! every member's function is one sinusoid (one contact each side: concave, `f″ = −f`) is a
//! crest: nothing rests there. Each rest is then mapped through what follows it in the
//! action (the squeeze after a push), given as an interval map.
//!
//! **Plans.** Goldberg's backward chain on the envelope: the image of an interval
//! `[a, b)` is `[F⁻(a), F⁺(b⁻)]`; the last interval is the widest whose image lies in one
//! final band (one orientation when the last function does not vary over the class), each
//! earlier one the widest whose image is narrower than the next by `4ε` (the turn error,
//! [`crate::plan::plan_for`]), until the whole circle's is. The argument of
//! [`crate::plan::plan_for`] carries over with the envelope's image in place of the
//! function's: the plan is the shortest valid for every member *that this envelope can
//! certify*; the envelope is a superset of the real outcomes, so a shorter plan may exist.

use crate::error::NoPlan;
use crate::geom::{wrap, HALF_TURN};
use crate::plan::goldberg::{place_forwards, Plan, PlanKind, STRICT};
use crate::plan::propagate::FINAL_TOL;

/// How the part turns in a stretch of jaw angles, for every member of the class.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Turn {
    /// Every member's function falls: the part turns forwards.
    Forwards,
    /// Every member's function rises: it turns back.
    Backwards,
    /// A member may stop here.
    Band,
}

/// A stretch `[from, to)` of jaw angles (lifted) and how the part turns there.
#[derive(Clone, Copy, Debug)]
pub struct Stretch {
    /// Its start.
    pub from: f64,
    /// Its end.
    pub to: f64,
    /// How every member turns.
    pub turn: Turn,
    /// A band where some member's contact may change (an edge's normal inside, or more
    /// than one candidate contact): a member's slope may jump over zero there, so it may
    /// rest there even between a backwards and a forwards stretch.
    pub inner_edge: bool,
}

/// The envelope: on cell `i`, `[at[i], at[i + 1])`, the outcomes lie in
/// `[lo[i], hi[i]]` (lifted jaw angles); one period, extended by periodicity. `stops` are
/// the outcomes of the bands where the part may come to rest, in order: every outcome
/// of every start lies in one of them. `finals` are the bands of the last function in the
/// action, lifted over one period: a plan ends when its image lies in one of them.
#[derive(Clone, Debug)]
pub struct Envelope {
    period: f64,
    at: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    stops: Vec<(f64, f64)>,
    finals: Vec<(f64, f64)>,
}

impl Envelope {
    /// The envelope of one period of `stretches` (`period` wide, from the first's start),
    /// each rest interval mapped by `after` (the identity for the last function of an
    /// action); `finals` are the final bands (empty: the last function is the nominal
    /// one, whose rests are points).
    pub fn from_stretches(
        st: &[Stretch],
        period: f64,
        after: impl Fn(f64, f64) -> (f64, f64),
        finals: Vec<(f64, f64)>,
    ) -> Envelope {
        let k = st.len();
        // Every walk below ends at a turn of each kind; without one (bands merged round
        // the circle) the part may rest anywhere.
        if [Turn::Forwards, Turn::Backwards, Turn::Band]
            .iter()
            .any(|t| !st.iter().any(|s| s.turn == *t))
        {
            let from = st.first().map_or(0.0, |s| s.from);
            return Envelope {
                period,
                at: vec![from, from + period],
                lo: vec![f64::NEG_INFINITY],
                hi: vec![f64::INFINITY],
                stops: Vec::new(),
                finals,
            };
        }
        let idx = |j: isize| j.rem_euclid(k as isize) as usize;
        let lift = |j: isize| (j.div_euclid(k as isize)) as f64 * period;
        // Where a forwards turn starting at stretch j may stop first, and at the latest.
        let forwards = |j: isize| -> (f64, f64) {
            let mut m = j;
            while st[idx(m)].turn != Turn::Band {
                m += 1;
            }
            let first = st[idx(m)].from + lift(m);
            while st[idx(m + 1)].turn != Turn::Backwards {
                m += 1;
            }
            // m is the last stretch before a backwards turn: a band.
            (first, st[idx(m)].to + lift(m))
        };
        let backwards = |j: isize| -> (f64, f64) {
            let mut m = j;
            while st[idx(m)].turn != Turn::Band {
                m -= 1;
            }
            let first = st[idx(m)].to + lift(m);
            while st[idx(m - 1)].turn != Turn::Forwards {
                m -= 1;
            }
            (st[idx(m)].from + lift(m), first)
        };
        let mut env = Envelope {
            period,
            at: Vec::with_capacity(k + 1),
            lo: Vec::with_capacity(k),
            hi: Vec::with_capacity(k),
            stops: Vec::new(),
            finals,
        };
        for j in 0..k as isize {
            let s = st[j as usize];
            let (plo, phi) = match s.turn {
                Turn::Forwards => forwards(j),
                Turn::Backwards => backwards(j),
                Turn::Band => (backwards(j).0, forwards(j).1),
            };
            env.at.push(s.from);
            let (lo, hi) = after(plo, phi);
            env.lo.push(lo);
            env.hi.push(hi);
            // A band between a backwards and a forwards turn, with one contact each
            // side throughout, is a maximum of every member: nothing rests there (but on
            // its unstable crest).
            let crest = st[idx(j - 1)].turn == Turn::Backwards
                && st[idx(j + 1)].turn == Turn::Forwards
                && !s.inner_edge;
            if s.turn == Turn::Band && !crest {
                env.stops.push(after(s.from, s.to));
            }
        }
        env.at.push(st[0].from + period);
        env
    }

    /// The same envelope with these final bands (lifted over one period).
    pub fn with_finals(mut self, finals: Vec<(f64, f64)>) -> Envelope {
        self.finals = finals;
        self
    }

    /// The period.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The bands where the part may rest, in order over one period (before `after`).
    pub fn stops(&self) -> &[(f64, f64)] {
        &self.stops
    }

    fn cells(&self) -> usize {
        self.lo.len()
    }

    /// Whether an image `[lo, hi]` is one final orientation: a point, or inside one
    /// final band (lifted by whole periods).
    pub fn is_final(&self, lo: f64, hi: f64) -> bool {
        if hi - lo <= FINAL_TOL {
            return true;
        }
        let p = self.period;
        self.finals.iter().any(|&(a, b)| {
            let off = ((lo - a) / p).floor() * p;
            [off, off + p, off - p]
                .iter()
                .any(|o| a + o - FINAL_TOL <= lo && hi <= b + o + FINAL_TOL)
        })
    }

    /// The image of the whole circle: every rest is in one of the stops, so it is the
    /// circle less the widest gap between them (the stops' images in order, lifted).
    pub fn whole_image(&self) -> Option<(f64, f64)> {
        let m = self.stops.len();
        let mut best: Option<(f64, (f64, f64))> = None;
        for i in 0..m {
            let (_, hi) = self.stops[i];
            let lo = if i + 1 < m {
                self.stops[i + 1].0
            } else {
                self.stops[0].0 + self.period
            };
            let gap = lo - hi;
            if best.is_none_or(|(g, _)| gap > g) {
                best = Some((gap, (lo, hi + self.period)));
            }
        }
        best.map(|(_, iv)| iv)
    }

    /// Cell `i` (any integer: lifted by whole periods): its start, end, lowest and
    /// highest outcome.
    fn cell(&self, i: isize) -> (f64, f64, f64, f64) {
        let k = self.cells() as isize;
        let j = i.rem_euclid(k) as usize;
        let off = i.div_euclid(k) as f64 * self.period;
        (
            self.at[j] + off,
            self.at[j + 1] + off,
            self.lo[j] + off,
            self.hi[j] + off,
        )
    }

    /// The cell that holds `x` (the one starting at `x` if it is a boundary).
    fn locate(&self, x: f64) -> isize {
        let k = self.cells() as isize;
        let turns = ((x - self.at[0]) / self.period).floor();
        let y = x - turns * self.period;
        let j = self.at.partition_point(|&a| a <= y).clamp(1, k as usize) - 1;
        j as isize + turns as isize * k
    }

    /// The image of the interval `[x, y]` of jaw angles: every outcome of every member.
    pub fn image(&self, x: f64, y: f64) -> (f64, f64) {
        // A hair outside, so that an end on a cell boundary counts on both sides.
        let a = self.cell(self.locate(x - 1e-12)).2;
        let b = self.cell(self.locate(y + 1e-12)).3;
        (a, b)
    }
}

/// The widest union of cells `i..=j` (`i` in the first period) whose image is narrower
/// than `limit` (or, with `last`, is final), at most `cap` wide: two pointers, since the
/// image's lower end only grows with `i` and its upper end with `j`.
fn widest(env: &Envelope, limit: f64, cap: f64, last: bool) -> Option<(f64, f64)> {
    let k = env.cells() as isize;
    let mut best: Option<(f64, f64)> = None;
    let mut j = 0isize;
    for i in 0..k {
        crate::cancel::checkpoint();
        j = j.max(i);
        let (from, _, lo, _) = env.cell(i);
        let fits = |j: isize| {
            let (_, to, _, hi) = env.cell(j);
            (if last {
                env.is_final(lo, hi)
            } else {
                hi - lo < limit
            }) && to - from <= cap
        };
        if !fits(i) {
            continue;
        }
        while j + 1 < i + 2 * k && fits(j + 1) {
            j += 1;
        }
        let to = env.cell(j).1;
        if best.is_none_or(|(a, b)| to - from > b - a + STRICT) {
            best = Some((from, to));
        }
    }
    best
}

/// The shortest plan of `kind` on the envelope for gripper angle errors up to `±eps`
/// (see the module), oriented modulo the envelope's period; `refuse` words why there is
/// none. The plan's class fields (center of mass, shape) are the caller's to fill in.
pub fn plan_on(
    env: &Envelope,
    kind: PlanKind,
    eps: f64,
    refuse: impl Fn(String) -> NoPlan,
) -> Result<Plan, NoPlan> {
    let t = env.period;
    let k = env.cells() as isize;
    let whole_iv = env.whole_image().ok_or_else(|| {
        refuse("the bands where the part may come to rest cover the whole circle".into())
    })?;
    let whole = whole_iv.1 - whole_iv.0;
    let slack = 4.0 * eps + STRICT;
    let first =
        widest(env, 0.0, t, true).ok_or_else(|| refuse("no interval has one outcome".into()))?;
    let mut intervals = vec![first];
    let single = env.is_final(whole_iv.0, whole_iv.1);
    while !single
        && whole >= (intervals[intervals.len() - 1].1 - intervals[intervals.len() - 1].0) - slack
    {
        let w = intervals[intervals.len() - 1].1 - intervals[intervals.len() - 1].0;
        match widest(env, w - slack, t, false) {
            Some(iv) if iv.1 - iv.0 > w + STRICT => intervals.push(iv),
            _ => {
                return Err(refuse(format!(
                    "no interval wider than {:.4}° has an image narrow enough",
                    w.to_degrees()
                )))
            }
        }
        if intervals.len() > 4 * k as usize + 8 {
            return Err(refuse("the plan does not converge".into()));
        }
    }
    if single {
        intervals.clear();
    }
    // Forwards, as Goldberg's: each image centred in the next interval.
    let stages = place_forwards(((0.0, t), whole_iv), &intervals, |x, y| env.image(x, y));
    let image = stages[stages.len() - 1].output;
    let actions: Vec<f64> = stages.iter().map(|s| wrap(s.action, t)).collect();
    let margin = margin_on(env, &actions);
    let ok = propagate_on(env, &actions, 0.0).is_some();
    if !ok || margin < eps {
        return Err(refuse(format!(
            "the plan made for it tolerates only ±{:.4}° when propagated",
            margin.to_degrees()
        )));
    }
    Ok(Plan {
        kind,
        final_angle: wrap(0.5 * (image.0 + image.1), t),
        final_spread: 0.5 * (image.1 - image.0),
        actions,
        symmetry: t,
        period: t,
        margin,
        angle_error: eps,
        com_error: 0.0,
        shape_tolerance: 0.0,
        propagated: ok,
        verified: false,
        stages,
    })
}

/// Every orientation and every member propagated through the envelope, each stage's
/// input widened by `±2ε`: the final image, if it is final.
pub fn propagate_on(env: &Envelope, actions: &[f64], eps: f64) -> Option<(f64, f64)> {
    let mut image = env.whole_image()?;
    for w in actions.windows(2) {
        let shift = w[1] - w[0];
        let input = (image.0 + shift - 2.0 * eps, image.1 + shift + 2.0 * eps);
        if input.1 - input.0 >= env.period {
            return None;
        }
        image = env.image(input.0, input.1);
    }
    env.is_final(image.0, image.1).then_some(image)
}

/// The largest per-action error under which the plan still holds for the whole class.
pub fn margin_on(env: &Envelope, actions: &[f64]) -> f64 {
    if actions.len() == 1 {
        return HALF_TURN;
    }
    if propagate_on(env, actions, 0.0).is_none() {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0, 0.25 * env.period);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if propagate_on(env, actions, mid).is_some() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}
