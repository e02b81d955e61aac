//! The verification stage: the analysis and its plans checked by a second path that
//! shares nothing with the extrema and transfer stages that made them.
//!
//! Takes the part itself and what was reported of it, and gives a certificate or a
//! [`Disagreement`]. The support function is computed directly from the part's arcs
//! ([`support`]); every reported extremum must be where the slope changes sign as its
//! kind says, with the slope's certified sign checked beside it on both sides, within
//! every run and on a grid ([`extrema`]); and every plan is simulated from a dense set of
//! initial orientations and every critical one, with and without action errors up to its
//! margin, the part coming to rest at the checked extrema ([`simulate`]). Only a plan that
//! passes both its own propagation and this check is `verified`.
//!
//! | module | what |
//! |---|---|
//! | [`support`] | the support function from the arcs, and certified slopes |
//! | [`extrema`] | the reported extrema checked against the part |
//! | [`symmetry`] | the symmetry a plan claims, checked on the part's extrema |
//! | [`simulate`] | plans simulated on the part |
//! | [`interval`] | plans proved on every start at once, by interval propagation |
//! | [`members`] | plans for a center-of-mass class simulated on members of it |

pub mod extrema;
pub mod interval;
pub mod members;
pub mod simulate;
pub mod support;
pub mod symmetry;

use crate::analysis::Analysis;
use crate::curve::arc::Arc;
use crate::error::NoPlan;
use crate::extrema::{Extrema, Which};
use crate::part::boundary::Part;
use crate::part::frame::Frame;
use crate::plan::{Plan, PlanKind};
use std::borrow::Cow;
use std::f64::consts::{PI, TAU};
use support::Oracle;

pub use crate::error::Disagreement;

/// What the check of an analysis did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Certificate {
    /// Slopes evaluated on the part.
    pub probes: usize,
}

/// Why a checked analysis gives no plan: none exists, or the simulation disagrees.
#[derive(Clone, Debug, thiserror::Error, PartialEq, Eq)]
pub enum Refusal {
    /// The part has no plan.
    #[error(transparent)]
    NoPlan(#[from] NoPlan),
    /// The plan and the part disagree.
    #[error(transparent)]
    Disagreement(#[from] Disagreement),
}

impl From<Refusal> for NoPlan {
    /// A plan that its check refuses is no plan (for the report's panels).
    fn from(r: Refusal) -> NoPlan {
        match r {
            Refusal::NoPlan(n) => n,
            Refusal::Disagreement(d) => NoPlan {
                reason: d.to_string(),
            },
        }
    }
}

/// An analysis whose extrema have been checked against the part: the only way to
/// [`Checked::plan`], so that no plan is called verified on unchecked extrema.
#[derive(Clone, Copy, Debug)]
pub struct Checked<'a> {
    part: &'a Part,
    analysis: &'a Analysis,
    certificate: Certificate,
}

/// Checks the analysis of `part` ([`check_analysis`]).
pub fn check<'a>(part: &'a Part, a: &'a Analysis) -> Result<Checked<'a>, Disagreement> {
    Ok(Checked {
        part,
        analysis: a,
        certificate: check_analysis(part, a)?,
    })
}

impl Checked<'_> {
    /// The analysis that was checked.
    pub fn analysis(&self) -> &Analysis {
        self.analysis
    }

    /// What its check did.
    pub fn certificate(&self) -> Certificate {
        self.certificate
    }

    /// The optimal plan, simulated on the part: `verified` when both its own
    /// propagation and the simulation pass; a disagreement refuses it.
    pub fn plan(&self, kind: PlanKind) -> Result<Plan, Refusal> {
        self.plan_for(kind, 0.0)
    }

    /// The plan for gripper angle errors up to `±eps` radians
    /// ([`Analysis::plan_for`]), simulated on the part with action errors up to its margin
    /// (at least `eps`), as [`Checked::plan`].
    pub fn plan_for(&self, kind: PlanKind, eps: f64) -> Result<Plan, Refusal> {
        self.plan_for_class(kind, eps, 0.0)
    }

    /// The plan for gripper angle errors up to `±eps` radians and a center of mass
    /// anywhere within `rho` of the analysis's ([`Analysis::plan_for_class`]), simulated
    /// on the part, and for `rho > 0` also on members of the class
    /// ([`members::check_members`]).
    pub fn plan_for_class(&self, kind: PlanKind, eps: f64, rho: f64) -> Result<Plan, Refusal> {
        self.plan_for_tolerances(kind, eps, rho, 0.0)
    }

    /// The plan for gripper angle errors up to `±eps` radians, a center-of-mass error
    /// `rho` and a shape tolerance `t` ([`Analysis::plan_for_tolerances`]), simulated on
    /// the part, and on members of its class where it has one
    /// ([`members::check_members`], [`members::check_shape_members`]).
    pub fn plan_for_tolerances(
        &self,
        kind: PlanKind,
        eps: f64,
        rho: f64,
        t: f64,
    ) -> Result<Plan, Refusal> {
        let mut plan = self
            .analysis
            .plan_for_tolerances(self.part, kind, eps, rho, t)?;
        check_plan(self.analysis, &plan)?;
        let check = |p: &Part, a: &Analysis| check_analysis(p, a).map(|_| ());
        if t > 0.0 {
            members::check_shape_members(self.part, &plan, t, rho, check, check_plan)?;
        } else if rho > 0.0 && kind == PlanKind::PushGrasp {
            members::check_members(
                self.part,
                self.analysis.center_of_mass,
                &plan,
                rho,
                check,
                check_plan,
            )?;
        }
        plan.verified = plan.propagated;
        Ok(plan)
    }
}

/// The outline's arcs in the analysis's own frame (borrowed where that is the file's:
/// holes never support, and a large part is not copied), and the analysis's extrema
/// mapped into it.
fn local<'a>(
    part: &'a Part,
    a: &'a Analysis,
) -> (Cow<'a, [Arc]>, Cow<'a, Extrema>, Cow<'a, Extrema>) {
    let frame = a.frame;
    if frame == Frame::IDENTITY {
        // The file's frame is the part's own: nothing to map (a 10⁵-gon's extrema, each
        // with its contact points, are not copied).
        return (
            Cow::Borrowed(part.outline.arcs.as_slice()),
            Cow::Borrowed(&a.diameter),
            Cow::Borrowed(&a.radius),
        );
    }
    let arcs = Cow::Owned(frame.arcs_to_local(&part.outline.arcs));
    let into = |e: &Extrema| {
        let mut e = e.clone();
        if let Which::Radius(_) = e.which {
            e.which = Which::Radius(a.center_in_own_frame());
        }
        for x in &mut e.extrema {
            x.value *= frame.scale;
        }
        for r in &mut e.ramps {
            r.value *= frame.scale;
        }
        Cow::Owned(e)
    };
    (arcs, into(&a.diameter), into(&a.radius))
}

/// Checks the analysis's extrema of `d` and `r` against the part itself.
pub fn check_analysis(part: &Part, a: &Analysis) -> Result<Certificate, Disagreement> {
    let (arcs, d, r) = local(part, a);
    let oracle = Oracle::new(&arcs);
    let center = match r.which {
        Which::Radius(c) => c,
        Which::Diameter => unreachable!("the radius function has a center"),
    };
    let probes = extrema::check(&oracle, &d, None)? + extrema::check(&oracle, &r, Some(center))?;
    Ok(Certificate { probes })
}

/// Simulates the plan on the part, with the rest angles of the analysis's extrema
/// (which [`check_analysis`] checks), after checking on those extrema the symmetry up to
/// which the plan claims to orient the part ([`symmetry`]). Returns how many runs were
/// made.
pub fn check_plan(a: &Analysis, plan: &Plan) -> Result<usize, Disagreement> {
    // The rest maps are monotone, and periodic by a whole turn of the action, only for
    // extrema in increasing order over one period of the function they claim.
    in_order(&a.diameter, PI)?;
    in_order(&a.radius, TAU)?;
    let squeeze = simulate::Rest::new(&a.diameter);
    let push = simulate::Rest::new(&a.radius);
    let t = plan.symmetry;
    let (first, turn) = match plan.kind {
        PlanKind::Squeeze => (&a.diameter, PI),
        PlanKind::PushGrasp => (&a.radius, TAU),
    };
    let m = turn / t;
    if !(t > 0.0 && m.is_finite() && (m - m.round()).abs() <= 1e-9 * m) {
        return Err(Disagreement(format!(
            "the {} plan claims a symmetry of {:.6}°, which is not a whole fraction of {}°",
            plan.kind.name(),
            t.to_degrees(),
            turn.to_degrees()
        )));
    }
    let act = |theta: f64| simulate::act(plan.kind, &squeeze, &push, theta);
    let error = symmetry::equivariance_error(act, first, t, turn).map_err(|why| {
        Disagreement(format!(
            "the {} plan claims to orient the part up to a turn of {:.6}°, but {why}",
            plan.kind.name(),
            t.to_degrees()
        ))
    })?;
    // Proved on every start, the simulation needs only a sample of them, within a
    // budget of action evaluations; else it runs on every start, as it always has.
    let m = simulate::checked_error(plan);
    let tol = simulate::agreement(plan, error);
    let proved = interval::prove(plan, &squeeze, &push, m, tol).is_ok();
    let budget = proved.then_some(SAMPLED_BUDGET);
    simulate::check_plan(plan, &squeeze, &push, first, error, budget)
}

/// Refuses extrema of `e` not strictly increasing over one period `period`, or of
/// another period.
fn in_order(e: &Extrema, period: f64) -> Result<(), Disagreement> {
    let name = match e.which {
        Which::Diameter => "diameter",
        Which::Radius(_) => "radius",
    };
    if e.period != period {
        return Err(Disagreement(format!(
            "the {name} function is reported with a period of {:.6}°, not {:.0}°",
            e.period.to_degrees(),
            period.to_degrees()
        )));
    }
    let x = &e.extrema;
    let ordered = x.windows(2).all(|w| w[0].angle < w[1].angle)
        && x.first()
            .zip(x.last())
            .is_none_or(|(f, l)| l.angle < f.angle + period);
    if !ordered {
        return Err(Disagreement(format!(
            "the extrema of the {name} function are not in increasing order over one period"
        )));
    }
    Ok(())
}

/// Action evaluations that the simulation of a plan proved by [`interval`] may spend
/// (well under a second): every start of a plan on a part of a few hundred extrema, a
/// sample of them (at least `simulate::MIN_SAMPLED`) on a 10⁵-gon's plan of 10⁴ actions.
pub const SAMPLED_BUDGET: usize = 250_000;
