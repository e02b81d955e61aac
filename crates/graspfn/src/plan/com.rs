//! Push-grasp plans for a center of mass anywhere in a disc of radius `ρ` about the
//! nominal one (issue 13: non-uniform density, inserts), for polygons.
//!
//! **Where a push may stop.** The radius function about `c` is `r_c(φ) = (A(φ) − c)·u(φ)`
//! (`A` the support point in normal direction `φ`), so `r_c′ = r₀′ − (c − c₀)·u′` and,
//! with `|u′| = 1`, `|r_c′ − r₀′| ≤ ρ`. Where `r₀′ < −ρ` every `r_c` falls and the part
//! turns forwards; where `r₀′ > ρ` it turns back; only in the *bands* `|r₀′| ≤ ρ` may it
//! stop. For a polygon, vertex `v` supports an interval of normals on which
//! `r₀′(φ) = |v − c₀| sin(ψ − φ)` (`ψ` the direction of `v − c₀`), so its band is
//! `|φ − ψ| ≤ asin(ρ / |v − c₀|)` in closed form; at an edge's normal `r₀′` jumps up by the
//! edge's length, and a jump from below `−ρ` to above `ρ` is a band of width zero (the part
//! rests on that edge whatever `c`).
//!
//! A part that turns forwards enters the next band and may leave it forwards only into
//! a region where it turns forwards again; so it stops at the latest in the first band
//! after which it turns back. Likewise backwards; and from inside a band it may go
//! either way. The outcomes of a push from `θ` lie in `[P⁻(θ), P⁺(θ)]`, both
//! non-decreasing step functions: the envelope of every member of the class. The squeeze
//! that follows does not depend on `c`: the push-grasp's envelope is
//! `[S(P⁻(θ)), S(P⁺(θ))]`.
//!
//! **Plans.** Goldberg's backward chain on the envelope: the image of an interval
//! `[a, b)` is `[G⁻(a), G⁺(b⁻))`, of width `G⁺(b⁻) − G⁻(a)`; the last interval is the
//! widest whose image is one orientation, each earlier one the widest whose image is
//! narrower than the next by `4ε` (the turn error, [`crate::plan::plan_for`]), until the
//! whole circle's is. The argument of [`crate::plan::plan_for`] carries over with the
//! envelope's image in place of the function's: the plan is the shortest valid for
//! every center in the disc *that this envelope can certify*: the envelope is a superset
//! of the real outcomes (exact where bands do not chain), so a shorter plan may exist.
//! Bands are widened by [`BAND_PAD`] against rounding. Curved parts are refused.

use crate::error::NoPlan;
use crate::geom::{wrap, Point, HALF_TURN, TURN};
use crate::hull::Hull;
use crate::plan::goldberg::{place_forwards, Plan, PlanKind, STRICT};
use crate::plan::propagate::FINAL_TOL;
use crate::transfer::Transfer;

/// What the planner takes of a part's analysis (`Analysis::com_part`): its hull and
/// center of mass (in the file's units), its squeeze function, and its push-grasp
/// function's symmetry.
#[derive(Clone, Copy, Debug)]
pub struct ComPart<'a> {
    /// The convex hull.
    pub hull: &'a Hull,
    /// The nominal center of mass.
    pub center_of_mass: Point,
    /// The squeeze function, which does not depend on the center of mass.
    pub squeeze: &'a Transfer,
    /// The symmetry period of the push-grasp function.
    pub push_grasp_symmetry: f64,
}

/// Bands are widened by this on each side (radians), against the rounding of `asin`.
pub const BAND_PAD: f64 = 1e-9;

/// How the part turns in a stretch of normal angles, for every center in the disc.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Turn {
    /// `r₀′ < −ρ`: forwards.
    Forwards,
    /// `r₀′ > ρ`: backwards.
    Backwards,
    /// `|r₀′| ≤ ρ`: it may stop here.
    Band,
}

/// A stretch `[from, to)` of jaw angles (lifted) and how the part turns there.
#[derive(Clone, Copy, Debug)]
struct Stretch {
    from: f64,
    to: f64,
    turn: Turn,
    /// A band that holds an edge's normal inside: `r_c′` may jump over zero there.
    inner_edge: bool,
}

/// The push-grasp envelope: on cell `i`, `[at[i], at[i + 1])`, the outcomes lie in
/// `[lo[i], hi[i]]` (lifted jaw angles); one period of `2π`, extended by periodicity.
/// `stops` are the outcomes of the bands where the part may come to rest, in order: every
/// outcome of every start lies in one of them.
#[derive(Clone, Debug)]
pub struct Envelope {
    at: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    stops: Vec<(f64, f64)>,
}

/// The stretches of one turn of normals, as jaw angles from `hull`'s first break.
fn stretches(vertices: &[Point], breaks: &[f64], c: Point, rho: f64) -> Vec<Stretch> {
    let n = vertices.len();
    let mut out: Vec<Stretch> = Vec::new();
    let mut push = |from: f64, to: f64, turn: Turn| {
        if to < from || (to == from && turn != Turn::Band) {
            return;
        }
        if let Some(last) = out.last_mut() {
            if last.turn == turn {
                // Across a vertex boundary, that is an edge's normal.
                last.inner_edge |= turn == Turn::Band && from > last.from;
                last.to = to;
                return;
            }
            if last.turn == Turn::Forwards && turn == Turn::Backwards {
                // A jump over the band at an edge's normal: a band of width zero.
                out.push(Stretch {
                    from,
                    to: from,
                    turn: Turn::Band,
                    inner_edge: true,
                });
            }
        }
        out.push(Stretch {
            from,
            to,
            turn,
            inner_edge: false,
        });
    };
    for i in 0..n {
        // Vertex i + 1 supports the normals from edge i's to edge i + 1's.
        let v = vertices[(i + 1) % n];
        let (a, b) = (breaks[2 * i + 1], breaks[2 * i + 2]);
        let w = v - c;
        let psi = a + wrap(w.y.atan2(w.x) - a + HALF_TURN, TURN) - HALF_TURN;
        let s = rho / w.hypot();
        let half = if s >= 1.0 { TURN } else { s.asin() + BAND_PAD };
        let (blo, bhi) = ((psi - half).max(a), (psi + half).min(b));
        if blo > bhi {
            // No band on this vertex: one sign, that of sin(ψ − φ) at the middle.
            let m = 0.5 * (a + b);
            let turn = if (psi - m).sin() > 0.0 {
                Turn::Backwards
            } else {
                Turn::Forwards
            };
            push(a, b, turn);
        } else {
            push(a, blo, Turn::Backwards);
            push(blo, bhi, Turn::Band);
            push(bhi, b, Turn::Forwards);
        }
    }
    // The jump at the first edge's normal, where the turn closes.
    if let (Some(first), Some(last)) = (out.first().copied(), out.last()) {
        if last.turn == Turn::Forwards && first.turn == Turn::Backwards {
            out.insert(
                0,
                Stretch {
                    from: first.from,
                    to: first.from,
                    turn: Turn::Band,
                    inner_edge: true,
                },
            );
        }
    }
    // Normal angles φ to jaw angles θ = φ − π/2.
    for s in &mut out {
        s.from -= 0.5 * HALF_TURN;
        s.to -= 0.5 * HALF_TURN;
    }
    out
}

impl Envelope {
    /// The push-grasp envelope of a polygon's analysis for centers within `rho` of its
    /// center of mass; `None` for a curved part.
    pub fn of(a: ComPart, rho: f64) -> Option<Envelope> {
        let hull = a.hull;
        if hull
            .edges
            .iter()
            .any(|e| matches!(e, crate::hull::Edge::Arc(_)))
        {
            return None;
        }
        let st = stretches(&hull.vertices, &hull.breaks, a.center_of_mass, rho);
        let k = st.len();
        // Every walk below ends at a turn of each kind; without one (bands merged round
        // the circle) the part may rest anywhere.
        if [Turn::Forwards, Turn::Backwards, Turn::Band]
            .iter()
            .any(|t| !st.iter().any(|s| s.turn == *t))
        {
            return Some(Envelope {
                at: vec![st[0].from, st[0].from + TURN],
                lo: vec![f64::NEG_INFINITY],
                hi: vec![f64::INFINITY],
                stops: Vec::new(),
            });
        }
        let idx = |j: isize| ((j % k as isize + k as isize) % k as isize) as usize;
        let lift = |j: isize| (j.div_euclid(k as isize)) as f64 * TURN;
        // The band (index, lifted) where a forwards turn starting at stretch j stops at
        // the latest, and the band where it may stop first.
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
            at: Vec::with_capacity(k + 1),
            lo: Vec::with_capacity(k),
            hi: Vec::with_capacity(k),
            stops: Vec::new(),
        };
        // The squeeze after the push: the lowest and highest rest from the push's
        // outcomes (a hair outside, so that a jump of S at an end counts both ways).
        let squeeze =
            |lo: f64, hi: f64| (a.squeeze.eval_left(lo - 1e-12), a.squeeze.eval(hi + 1e-12));
        for j in 0..k as isize {
            let s = st[j as usize];
            let (plo, phi) = match s.turn {
                Turn::Forwards => forwards(j),
                Turn::Backwards => backwards(j),
                Turn::Band => (backwards(j).0, forwards(j).1),
            };
            env.at.push(s.from);
            let (lo, hi) = squeeze(plo, phi);
            env.lo.push(lo);
            env.hi.push(hi);
            // A band between a backwards and a forwards turn, with no edge inside, is a
            // maximum of every r_c: nothing rests there (but on its unstable crest).
            let crest = st[idx(j - 1)].turn == Turn::Backwards
                && st[idx(j + 1)].turn == Turn::Forwards
                && !s.inner_edge;
            if s.turn == Turn::Band && !crest {
                env.stops.push(squeeze(s.from, s.to));
            }
        }
        env.at.push(st[0].from + TURN);
        Some(env)
    }

    fn cells(&self) -> usize {
        self.lo.len()
    }

    /// The image of the whole circle: every rest is in one of the stops, so it is the
    /// circle less the widest gap between them (the stops' images in order, lifted).
    fn whole_image(&self) -> Option<(f64, f64)> {
        let m = self.stops.len();
        let mut best: Option<(f64, (f64, f64))> = None;
        for i in 0..m {
            let (_, hi) = self.stops[i];
            let (lo, _) = if i + 1 < m {
                self.stops[i + 1]
            } else {
                (self.stops[0].0 + TURN, 0.0)
            };
            let gap = lo - hi;
            if best.is_none_or(|(g, _)| gap > g) {
                best = Some((gap, (lo, hi + TURN)));
            }
        }
        best.map(|(_, iv)| iv)
    }

    /// Cell `i` (any integer: lifted by whole turns): its start, end, lowest and highest
    /// outcome.
    fn cell(&self, i: isize) -> (f64, f64, f64, f64) {
        let k = self.cells() as isize;
        let j = i.rem_euclid(k) as usize;
        let off = i.div_euclid(k) as f64 * TURN;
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
        let turns = ((x - self.at[0]) / TURN).floor();
        let y = x - turns * TURN;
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

/// The widest union of cells `i..=j` (`i` in the first turn) whose image is narrower
/// than `limit`, at most `cap` wide: two pointers, since the image's lower end only grows
/// with `i` and its upper end with `j`.
fn widest(env: &Envelope, limit: f64, cap: f64, zero: bool) -> Option<(f64, f64)> {
    let k = env.cells() as isize;
    let mut best: Option<(f64, f64)> = None;
    let mut j = 0isize;
    for i in 0..k {
        j = j.max(i);
        let (from, _, lo, _) = env.cell(i);
        let fits = |j: isize| {
            let (_, to, _, hi) = env.cell(j);
            let w = hi - lo;
            (if zero { w <= FINAL_TOL } else { w < limit }) && to - from <= cap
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

/// The shortest push-grasp plan for a polygon whose center of mass is anywhere within
/// `rho` of the nominal one, with every action's gripper angle off by up to `±eps`
/// (see the module). Oriented modulo the full turn.
pub fn plan_for_com(a: ComPart, rho: f64, eps: f64) -> Result<Plan, NoPlan> {
    let env = Envelope::of(a, rho).ok_or_else(|| NoPlan {
        reason: "plans for a center-of-mass error are certified for polygons only".into(),
    })?;
    let t = TURN;
    // The disc of centers must stay inside the hull, where every r_c is positive.
    let hull = a.hull;
    let n = hull.vertices.len();
    let inside = (0..n)
        .map(|i| {
            let (p, q) = (hull.vertices[i], hull.vertices[(i + 1) % n]);
            (q - p).cross(a.center_of_mass - p) / (q - p).hypot()
        })
        .fold(f64::INFINITY, f64::min);
    if rho >= inside {
        return Err(NoPlan {
            reason: format!(
                "a center of mass {rho} from the nominal one may lie outside the part's hull \
                 ({inside} from its nearest edge)"
            ),
        });
    }
    if a.push_grasp_symmetry < TURN - 1e-9 {
        return Err(NoPlan {
            reason: "plans for a center-of-mass error orient modulo the full turn: a part with \
                     a rotational symmetry is refused"
                .into(),
        });
    }
    let refuse = |why: String| {
        NoPlan {
        reason: format!(
            "no push-grasp plan holds for every center of mass within {rho} of the nominal one{}: {why}",
            if eps > 0.0 {
                format!(" and gripper angle errors of ±{:.4}°", eps.to_degrees())
            } else {
                String::new()
            }
        ),
    }
    };
    let k = env.cells() as isize;
    let whole_iv = env.whole_image().ok_or_else(|| {
        refuse("the bands where the part may come to rest cover the whole circle".into())
    })?;
    let whole = whole_iv.1 - whole_iv.0;
    let slack = 4.0 * eps + STRICT;
    let first =
        widest(&env, 0.0, t, true).ok_or_else(|| refuse("no interval has one outcome".into()))?;
    let mut intervals = vec![first];
    while whole >= (intervals[intervals.len() - 1].1 - intervals[intervals.len() - 1].0) - slack {
        let w = intervals[intervals.len() - 1].1 - intervals[intervals.len() - 1].0;
        match widest(&env, w - slack, t, false) {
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
    // Forwards, as Goldberg's: each image centred in the next interval.
    let stages = place_forwards(((0.0, t), whole_iv), &intervals, |x, y| env.image(x, y));
    let image = stages[stages.len() - 1].output;
    let actions: Vec<f64> = stages.iter().map(|s| wrap(s.action, t)).collect();
    let margin = com_margin(&env, &actions);
    let ok = propagate(&env, &actions, 0.0).is_some();
    if !ok || margin < eps {
        return Err(refuse(format!(
            "the plan made for it tolerates only ±{:.4}° when propagated",
            margin.to_degrees()
        )));
    }
    Ok(Plan {
        kind: PlanKind::PushGrasp,
        final_angle: wrap(image.0, t),
        actions,
        symmetry: t,
        period: t,
        margin,
        angle_error: eps,
        com_error: rho,
        propagated: ok,
        verified: false,
        stages,
    })
}

/// Every orientation and every member propagated through the envelope, each stage's
/// input widened by `±2ε`: the final orientation, if it is one.
fn propagate(env: &Envelope, actions: &[f64], eps: f64) -> Option<f64> {
    let mut image = env.whole_image()?;
    for w in actions.windows(2) {
        let shift = w[1] - w[0];
        let input = (image.0 + shift - 2.0 * eps, image.1 + shift + 2.0 * eps);
        if input.1 - input.0 >= TURN {
            return None;
        }
        image = env.image(input.0, input.1);
    }
    (image.1 - image.0 <= FINAL_TOL).then(|| wrap(image.0, TURN))
}

/// The largest per-action error under which the plan still holds for the whole class.
fn com_margin(env: &Envelope, actions: &[f64]) -> f64 {
    if actions.len() == 1 {
        return HALF_TURN;
    }
    if propagate(env, actions, 0.0).is_none() {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0, 0.25 * TURN);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if propagate(env, actions, mid).is_some() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The largest center-of-mass error (the part's units) for which [`plan_for_com`] finds
/// a plan under gripper angle errors of `±eps`, to `1e-6` of it by bisection (a plan
/// for a disc holds for every smaller disc); `None` if there is none even for `0`.
pub fn largest_com_error(a: ComPart, eps: f64) -> Option<f64> {
    plan_for_com(a, 0.0, eps).ok()?;
    let size = a
        .hull
        .vertices
        .iter()
        .map(|v| (*v - a.center_of_mass).hypot())
        .fold(0.0, f64::max);
    let (mut lo, mut hi) = (0.0, size);
    while hi - lo > 1e-6 * size {
        let mid = 0.5 * (lo + hi);
        if plan_for_com(a, mid, eps).is_ok() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}
