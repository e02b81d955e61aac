//! Plans for a polygon made to a shape tolerance (issue 13): every vertex anywhere in the
//! disc of radius `t` about its nominal place, the center of mass moving with the shape
//! and, with `ρ`, anywhere within `ρ` of where it moves.
//!
//! **Which contacts a member can have.** Put the origin at the nominal center `c₀` and
//! let `w_k` be the outline's vertices, `f_k(φ) = w_k·u(φ)`, `g_k = f_k′ = w_k·u′(φ)`,
//! `h = max_k f_k` (the nominal support function, `u` the outward normal). A member has
//! vertices `w_k + e_k`, `|e_k| ≤ t`, and its support function `h_m = max_k (w_k + e_k)·u`
//! is touched at `φ` only by vertices with `f_k(φ) ≥ h(φ) − 2t` (each term moves by at most
//! `t`): the *candidates* `C(φ)`, non-hull vertices included. Every slope of `h_m` at `φ`
//! (one-sided, or between them at a corner) is then in
//! `H′(φ) = [min_C g_k − t, max_C g_k + t]`.
//!
//! **Slopes of the member's functions.** `d_m(φ) = h_m(φ) + h_m(φ + π)`, so
//! `d_m′ ∈ H′(φ) + H′(φ + π)`; `r_m(φ) = h_m(φ) − c_m·u(φ)` with `|c_m| ≤ ρ_s + ρ`, so
//! `r_m′ ∈ H′(φ) ± (ρ_s + ρ)`. The center's movement `ρ_s` (for a uniform density): every
//! point of a member's edge is within `t` of the nominal edge's, so the straight homotopy
//! between the boundaries stays in the tube of radius `t` about the nominal boundary, and
//! the regions differ only inside it, of area at most `τ = Σ (2t·len + πt²)` over every
//! edge of every loop; with the origin at `c₀` the nominal first moment is zero, so
//! `|c_m| ≤ τ (R + t) / (A − τ)`, `R` the farthest vertex and `A` the area.
//!
//! **Certified stretches.** On an interval `I` of normals with midpoint `m` and half width
//! `δ`, Taylor's bound with `|f_k″| = |g_k′| ≤ |w_k|` encloses `f_k` in
//! `f_k(m) ± (|g_k(m)| δ + |w_k| δ²/2)` and `g_k` in `g_k(m) ± (|f_k(m)| δ + |w_k| δ²/2)`,
//! widened by the rounding of the products; the candidates over `I` are those whose upper
//! end reaches the largest lower end less `2t`, a superset of every `C(φ)` there. Where the
//! slope enclosure is below zero every member turns forwards, above zero back; else `I`
//! is halved (the children filter their parent's candidates) down to [`RESOLUTION`], or
//! kept as a band when its point bounds straddle zero by more than the enclosure's slack.
//! What is left is a band: a superset of where a member may rest. A band with one
//! candidate on each side throughout is a crest when it lies between a backwards and a
//! forwards stretch: each member's function there is one sinusoid, concave where positive.
//! Nothing is sampled: every stretch is proved.
//!
//! **Plans** are Goldberg's chain on the envelope of these stretches
//! ([`crate::plan::envelope`]): the squeeze's, and for push-grasps the push's with the
//! squeeze's envelope after it. A member's last rest varies with the member, so a plan
//! ends when its image lies in one band of the last squeeze: it orients every member to
//! within that band, whose half width is the plan's `final_spread`. Members are assumed
//! simple (real parts); the verification stage refuses a plan whose members it
//! finds crossing themselves. Curved parts and parts with a rotational symmetry are
//! refused.

use crate::error::NoPlan;
use crate::geom::{Point, HALF_TURN, TURN};
use crate::hull::Hull;
use crate::part::boundary::Part;
use crate::part::clearance::crossing_distance;
use crate::plan::envelope::{plan_on, Envelope, Stretch, Turn};
use crate::plan::goldberg::{Plan, PlanKind};

/// Intervals of normals are not halved below this (radians): a band's ends are known to
/// within it, outwards.
pub const RESOLUTION: f64 = 1e-10;

/// At most this many intervals are examined for one envelope.
pub const BUDGET: usize = 20_000_000;

/// What the shape planner takes of a part and its analysis.
#[derive(Clone, Debug)]
pub struct ShapePart<'a> {
    /// The outline's vertices.
    pub outline: Vec<Point>,
    /// Every loop's vertices (the outline first).
    pub loops: Vec<Vec<Point>>,
    /// The length of every loop (outline and holes) and their number of edges.
    pub perimeter: f64,
    /// The edges of every loop.
    pub edges: usize,
    /// The region's area.
    pub area: f64,
    /// Whether every loop is a polygon.
    pub polygon: bool,
    /// The nominal hull.
    pub hull: &'a Hull,
    /// The nominal center of mass.
    pub center_of_mass: Point,
    /// Whether the file gives the center of mass (a non-uniform density, whose center's
    /// movement with the shape is not known).
    pub center_given: bool,
    /// The symmetry periods of the squeeze and push-grasp functions.
    pub symmetry: (f64, f64),
}

impl<'a> ShapePart<'a> {
    /// The part's loops with the analysis's hull, center, area and symmetries.
    pub fn new(
        part: &Part,
        hull: &'a Hull,
        center_of_mass: Point,
        area: f64,
        symmetry: (f64, f64),
    ) -> ShapePart<'a> {
        let mut perimeter = 0.0;
        let mut edges = 0;
        for l in part.loops() {
            for a in &l.arcs {
                perimeter += (a.end() - a.start()).hypot();
                edges += 1;
            }
        }
        ShapePart {
            outline: part.outline.vertices(),
            loops: part.loops().map(|l| l.vertices()).collect(),
            perimeter,
            edges,
            area,
            polygon: part.loops().all(|l| l.polygonal),
            hull,
            center_of_mass,
            center_given: part.center_of_mass.is_some(),
            symmetry,
        }
    }

    /// The farthest vertex from the nominal center.
    fn reach(&self) -> f64 {
        self.outline
            .iter()
            .map(|v| (*v - self.center_of_mass).hypot())
            .fold(0.0, f64::max)
    }

    /// How far the center of mass of a uniform member may be from the nominal one (see
    /// the module); `None` when the tube about the boundary may hold the whole area.
    pub fn center_shift(&self, t: f64) -> Option<f64> {
        let tube = 2.0 * t * self.perimeter + self.edges as f64 * HALF_TURN * t * t;
        (tube < self.area).then(|| tube * (self.reach() + t) / (self.area - tube))
    }
}

/// The function whose stretches are found.
#[derive(Clone, Copy, Debug)]
enum Fun {
    /// `d`: contacts at `φ` and `φ + π`.
    Diameter,
    /// `r` about any center within this of the nominal one.
    Radius(f64),
}

/// One proved piece of the period: how every member turns, and for a band its single
/// candidates (one each side), if it has them.
struct Leaf {
    from: f64,
    to: f64,
    turn: Turn,
    single: Option<(u32, u32)>,
}

/// The candidates' slopes over an interval, and the candidates kept.
struct Sweep<'a> {
    w: &'a [Point],
    norm: &'a [f64],
    t: f64,
    round: f64,
    fun: Fun,
    nodes: usize,
}

impl Sweep<'_> {
    /// The enclosure of `H′` over `[m − δ, m + δ]` on one side, and its candidates.
    fn side(&self, cand: &[u32], m: f64, delta: f64) -> (f64, f64, Vec<u32>) {
        let (s, c) = m.sin_cos();
        let mut hlo = f64::NEG_INFINITY;
        let mut vals = Vec::with_capacity(cand.len());
        for &k in cand {
            let (w, n) = (self.w[k as usize], self.norm[k as usize]);
            let f = w.x * c + w.y * s;
            let g = w.y * c - w.x * s;
            let q = 0.5 * n * delta * delta + self.round;
            let (ef, eg) = (g.abs() * delta + q, f.abs() * delta + q);
            hlo = hlo.max(f - ef);
            vals.push((k, f + ef, g - eg, g + eg));
        }
        let cut = hlo - 2.0 * self.t - self.round;
        let (mut glo, mut ghi) = (f64::INFINITY, f64::NEG_INFINITY);
        let mut kept = Vec::new();
        for (k, fhi, gl, gh) in vals {
            if fhi >= cut {
                kept.push(k);
                glo = glo.min(gl);
                ghi = ghi.max(gh);
            }
        }
        (glo - self.t, ghi + self.t, kept)
    }

    /// The enclosure of every member's slope over `[m − δ, m + δ]`, and the candidates
    /// kept on each side.
    fn slope(&self, ca: &[u32], cb: &[u32], m: f64, delta: f64) -> (f64, f64, Vec<u32>, Vec<u32>) {
        let (la, ua, na) = self.side(ca, m, delta);
        match self.fun {
            Fun::Diameter => {
                let (lb, ub, nb) = self.side(cb, m + HALF_TURN, delta);
                (la + lb, ua + ub, na, nb)
            }
            Fun::Radius(rho) => (la - rho, ua + rho, na, Vec::new()),
        }
    }

    /// The candidates that are candidates at every normal of `[m − δ, m + δ]` on one
    /// side (their lower end reaches the largest upper end less `2t`), and the largest
    /// lower and smallest upper end of their slopes: every member's slope bound there has
    /// its lower end below the first and its upper end above the second.
    fn sure(&self, cand: &[u32], m: f64, delta: f64) -> (f64, f64) {
        let (s, c) = m.sin_cos();
        let bounds: Vec<(f64, f64, f64, f64)> = cand
            .iter()
            .map(|&k| {
                let (w, n) = (self.w[k as usize], self.norm[k as usize]);
                let f = w.x * c + w.y * s;
                let g = w.y * c - w.x * s;
                let q = 0.5 * n * delta * delta + self.round;
                let (ef, eg) = (g.abs() * delta + q, f.abs() * delta + q);
                (f - ef, f + ef, g - eg, g + eg)
            })
            .collect();
        let hhi = bounds.iter().fold(f64::NEG_INFINITY, |a, b| a.max(b.1));
        let cut = hhi - 2.0 * self.t + self.round;
        let (mut lmax, mut umin) = (f64::INFINITY, f64::NEG_INFINITY);
        for &(flo, _, glo, ghi) in &bounds {
            if flo >= cut {
                lmax = lmax.min(ghi);
                umin = umin.max(glo);
            }
        }
        (lmax - self.t, umin + self.t)
    }

    /// Whether every member's slope bound straddles zero throughout the interval, so
    /// that halving it cannot prove a sign anywhere in it (a band either way; this only
    /// saves halvings).
    fn surely_band(&self, ca: &[u32], cb: &[u32], m: f64, delta: f64) -> bool {
        let (la, ua) = self.sure(ca, m, delta);
        let (l, u) = match self.fun {
            Fun::Diameter => {
                let (lb, ub) = self.sure(cb, m + HALF_TURN, delta);
                (la + lb, ua + ub)
            }
            Fun::Radius(rho) => (la - rho, ua + rho),
        };
        l <= 0.0 && u >= 0.0
    }

    /// Proves `[a, b]` piece by piece, in order, into `leaves`.
    fn node(&mut self, a: f64, b: f64, ca: &[u32], cb: &[u32], leaves: &mut Vec<Leaf>) -> bool {
        self.nodes += 1;
        if self.nodes > BUDGET {
            return false;
        }
        crate::cancel::checkpoint();
        let (m, delta) = (0.5 * (a + b), 0.5 * (b - a));
        let (lo, hi, na, nb) = self.slope(ca, cb, m, delta);
        let leaf = |turn| Leaf {
            from: a,
            to: b,
            turn,
            single: None,
        };
        if hi < 0.0 {
            leaves.push(leaf(Turn::Forwards));
            return true;
        }
        if lo > 0.0 {
            leaves.push(leaf(Turn::Backwards));
            return true;
        }
        let single = match self.fun {
            Fun::Diameter if na.len() == 1 && nb.len() == 1 => Some((na[0], nb[0])),
            Fun::Radius(_) if na.len() == 1 => Some((na[0], 0)),
            _ => None,
        };
        let band = || Leaf {
            from: a,
            to: b,
            turn: Turn::Band,
            single,
        };
        if b - a <= RESOLUTION || self.surely_band(&na, &nb, m, delta) {
            leaves.push(band());
            return true;
        }
        self.node(a, m, &na, &nb, leaves) && self.node(m, b, &na, &nb, leaves)
    }
}

/// The proved stretches of one period of jaw angles (normals less `π/2`) for `fun`, for
/// vertices within `t` of `sp`'s; `None` past the [`BUDGET`].
fn stretches(sp: &ShapePart, t: f64, fun: Fun) -> Option<Vec<Stretch>> {
    let c = sp.center_of_mass;
    let w: Vec<Point> = sp
        .outline
        .iter()
        .map(|v| Point::new(v.x - c.x, v.y - c.y))
        .collect();
    let norm: Vec<f64> = w.iter().map(|p| p.x.hypot(p.y)).collect();
    let big = norm.iter().fold(0.0, |a: f64, b| a.max(*b));
    // The rounding of w (from coordinates up to |c| + big) and of the products.
    let round = 1e-14 * (big + c.x.abs() + c.y.abs());
    let mut sweep = Sweep {
        w: &w,
        norm: &norm,
        t,
        round,
        fun,
        nodes: 0,
    };
    let period = match fun {
        Fun::Diameter => HALF_TURN,
        Fun::Radius(_) => TURN,
    };
    let all: Vec<u32> = (0..w.len() as u32).collect();
    let mut leaves = Vec::new();
    let pieces = 16;
    for i in 0..pieces {
        let a = period * i as f64 / pieces as f64;
        let b = period * (i + 1) as f64 / pieces as f64;
        if !sweep.node(a, b, &all, &all, &mut leaves) {
            return None;
        }
    }
    Some(merge(leaves, period, matches!(fun, Fun::Diameter)))
}

/// A stretch being merged: for a band, its single candidates if every leaf had the same.
struct Run {
    s: Stretch,
    key: Option<(u32, u32)>,
}

impl Run {
    fn join(&mut self, key: Option<(u32, u32)>, inner: bool) {
        if self.key != key {
            self.key = None;
        }
        self.s.inner_edge |= inner;
    }
}

/// The leaves merged into stretches, the wrap closed, as jaw angles. A band is an inner
/// edge unless one pair of single candidates holds throughout. For the diameter
/// (`swap`), the period is half a turn and the two contacts trade sides across it: the
/// pair `(a, b)` just before the wrap is `(b, a)` just after.
fn merge(leaves: Vec<Leaf>, period: f64, swap: bool) -> Vec<Stretch> {
    let zero_band = |at: f64| Run {
        s: Stretch {
            from: at,
            to: at,
            turn: Turn::Band,
            inner_edge: true,
        },
        key: None,
    };
    let mut out: Vec<Run> = Vec::new();
    for l in leaves {
        if let Some(last) = out.last_mut() {
            if last.s.turn == l.turn {
                last.s.to = l.to;
                last.join(l.single, false);
                continue;
            }
            if last.s.turn == Turn::Forwards && l.turn == Turn::Backwards {
                // A jump over zero: a band of width zero.
                out.push(zero_band(l.from));
            }
        }
        out.push(Run {
            s: Stretch {
                from: l.from,
                to: l.to,
                turn: l.turn,
                inner_edge: false,
            },
            key: l.single,
        });
    }
    // Close the wrap: the last and the first stretch of one kind are one.
    let n = out.len();
    if n > 1 && out[0].s.turn == out[n - 1].s.turn {
        let first = out.remove(0);
        let last = out.last_mut().expect("two stretches or more");
        last.s.to = first.s.to + period;
        let key = if swap {
            first.key.map(|(a, b)| (b, a))
        } else {
            first.key
        };
        last.join(key, first.s.inner_edge);
    } else if n > 1 && out[n - 1].s.turn == Turn::Forwards && out[0].s.turn == Turn::Backwards {
        out.push(zero_band(out[0].s.from + period));
    }
    out.into_iter()
        .map(|r| {
            let mut s = r.s;
            s.inner_edge = s.turn == Turn::Band && (s.inner_edge || r.key.is_none());
            s.from -= 0.5 * HALF_TURN;
            s.to -= 0.5 * HALF_TURN;
            s
        })
        .collect()
}

/// The squeeze's envelope for vertices within `t`, its final bands its own rests.
pub fn squeeze_envelope(sp: &ShapePart, t: f64) -> Option<Envelope> {
    let st = stretches(sp, t, Fun::Diameter)?;
    let env = Envelope::from_stretches(&st, HALF_TURN, |a, b| (a, b), Vec::new());
    let finals = env.stops().to_vec();
    Some(env.with_finals(finals))
}

/// The push-grasp's envelope for vertices within `t` and centers within `rho` of where
/// the shape moves them, given the squeeze's.
pub fn push_grasp_envelope(
    sp: &ShapePart,
    t: f64,
    rho: f64,
    squeeze: &Envelope,
) -> Option<Envelope> {
    let shift = sp.center_shift(t)?;
    let st = stretches(sp, t, Fun::Radius(shift + rho))?;
    let finals: Vec<(f64, f64)> = squeeze
        .stops()
        .iter()
        .flat_map(|&(a, b)| [(a, b), (a + HALF_TURN, b + HALF_TURN)])
        .collect();
    Some(Envelope::from_stretches(
        &st,
        TURN,
        |a, b| squeeze.image(a, b),
        finals,
    ))
}

/// The shortest plan of `kind` for every member of the class: vertices within `t`, the
/// center of mass within `rho` of where the shape moves it, gripper angle errors up to
/// `±eps` (see the module). Oriented modulo the function's period.
pub fn plan_for_shape(
    sp: &ShapePart,
    kind: PlanKind,
    t: f64,
    rho: f64,
    eps: f64,
) -> Result<Plan, NoPlan> {
    for (x, what) in [
        (t, "shape tolerance"),
        (rho, "center-of-mass error"),
        (eps, "angle error"),
    ] {
        if !(x.is_finite() && x >= 0.0) {
            return Err(NoPlan {
                reason: format!("the {what} must be a finite number, 0 or more, not {x}"),
            });
        }
    }
    let class = || {
        let mut s = format!("every vertex within {} of its place", length(t));
        if rho > 0.0 {
            s += &format!(", the center of mass within {} more", length(rho));
        }
        if eps > 0.0 {
            s += &format!(" and gripper angle errors of ±{:.4}°", eps.to_degrees());
        }
        s
    };
    let refuse = |why: String| NoPlan {
        reason: format!("no {} plan holds for {}: {why}", kind.name(), class()),
    };
    if !sp.polygon {
        return Err(NoPlan {
            reason: "plans for a shape tolerance are certified for polygons only".into(),
        });
    }
    let symmetric = match kind {
        PlanKind::Squeeze => sp.symmetry.0 < HALF_TURN - 1e-9,
        PlanKind::PushGrasp => sp.symmetry.1 < TURN - 1e-9,
    };
    if symmetric {
        return Err(NoPlan {
            reason: format!(
                "plans for a shape tolerance orient modulo the {} function's period: a part \
                 with a rotational symmetry is refused",
                kind.name()
            ),
        });
    }
    if sp.center_given && kind == PlanKind::PushGrasp {
        return Err(NoPlan {
            reason: "the part file gives its center of mass (a non-uniform density), whose \
                     movement with the shape is not known: push-grasp plans for a shape \
                     tolerance take the area's center; give how far the center may be from \
                     the file's with --com-error instead"
                .into(),
        });
    }
    let sigma = crossing_distance(&sp.loops);
    if 2.0 * t >= sigma {
        return Err(refuse(format!(
            "members may cross themselves: two edges of the part are {} apart, so the \
             tolerance must be below half that",
            length(sigma)
        )));
    }
    let too_big = || refuse("the class needs more than the budget of proved pieces".into());
    let squeeze = squeeze_envelope(sp, t).ok_or_else(too_big)?;
    let env = match kind {
        PlanKind::Squeeze => squeeze,
        PlanKind::PushGrasp => {
            let shift = sp.center_shift(t).ok_or_else(|| {
                refuse(
                    "the tube of the tolerance about the boundary may hold the whole area".into(),
                )
            })?;
            let inside = crate::plan::com::depth(sp.hull, sp.center_of_mass);
            if shift + rho + t >= inside {
                return Err(refuse(format!(
                    "the center of mass may move {} and the edges {t}, past the nominal \
                     one's distance {inside} from the hull's nearest edge",
                    shift + rho
                )));
            }
            push_grasp_envelope(sp, t, rho, &squeeze).ok_or_else(too_big)?
        }
    };
    let mut plan = plan_on(&env, kind, eps, refuse)?;
    plan.shape_tolerance = t;
    plan.com_error = rho;
    Ok(plan)
}

/// A length for a message: in full where that is short, else in exponent form.
fn length(x: f64) -> String {
    if x != 0.0 && !(1e-4..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Tolerances tried from 0 up by [`largest_shape_tolerance`] before its bisection.
pub const SCAN: usize = 32;

/// The largest shape tolerance up to which [`plan_for_shape`] finds a plan of `kind`
/// under a center-of-mass error `rho` and gripper angle errors of `±eps`: the end of the
/// run of tolerances with plans that starts at 0, on [`SCAN`] tolerances evenly up to the
/// least of the part's reach and half its crossing distance, refined to `1e-6` of the
/// reach by bisection after the last that has one; `None` if there is none even for `0`.
/// Existence is not monotone in the tolerance (as it grows, bands merge, and with them
/// what counts as one final orientation), so plans may exist again beyond it.
pub fn largest_shape_tolerance(sp: &ShapePart, kind: PlanKind, rho: f64, eps: f64) -> Option<f64> {
    plan_for_shape(sp, kind, 0.0, rho, eps).ok()?;
    let size = sp.reach();
    let cap = size.min(0.5 * crossing_distance(&sp.loops));
    let ok = |t: f64| plan_for_shape(sp, kind, t, rho, eps).is_ok();
    let mut lo = 0.0;
    let mut hi = cap;
    for k in 1..=SCAN {
        let t = cap * k as f64 / SCAN as f64;
        if !ok(t) {
            hi = t;
            break;
        }
        lo = t;
    }
    if lo >= cap {
        return Some(cap);
    }
    while hi - lo > 1e-6 * size {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}
