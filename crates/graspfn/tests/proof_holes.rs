//! The holes an adversarial review found in the first proof by intervals
//! (`verify::interval`), each kept as a test that it is closed: a piece wrapping past the
//! symmetry, a step of one symmetric copy a hair from its twin's, a final band wider
//! than a quarter of the symmetry, extrema out of order. Each builds the rest maps by
//! hand (a square's analysis as the template) and checks the verdict against a
//! simulation of the start that breaks the plan.
use graspfn::extrema::extremum::{Extremum, Kind};
use graspfn::geom::Point;
use graspfn::part::LoopInput;
use graspfn::plan::Plan;
use graspfn::verify::interval::{covering_arc, prove};
use graspfn::verify::simulate::{self, act, agreement, checked_error, Rest};
use graspfn::verify::symmetry::equivariance_error;
use graspfn::{analyze, Analysis, Extrema, Part, PlanKind};
use std::f64::consts::{FRAC_PI_2 as Q, PI};

fn square() -> (Part, Analysis) {
    let pts = vec![
        Point::new(0.0, 0.0),
        Point::new(2.0, 0.0),
        Point::new(2.0, 2.0),
        Point::new(0.0, 2.0),
    ];
    let part = Part::new("sq", None, LoopInput::Polygon(pts), vec![], None).unwrap();
    let a = analyze(&part).unwrap();
    (part, a)
}

/// Diameter extrema over [0, π) from one quarter's (kind, angle) list, repeated at +Q,
/// with `tweak` applied to the second copy's angles.
fn extrema(a: &Analysis, quarter: &[(Kind, f64)], tweak: impl Fn(usize, f64) -> f64) -> Extrema {
    let mut e = a.diameter.clone();
    let tmpl = e.extrema[0].clone();
    e.extrema = Vec::new();
    for copy in 0..2 {
        for (i, &(k, x)) in quarter.iter().enumerate() {
            let mut ex: Extremum = tmpl.clone();
            ex.kind = k;
            ex.angle = if copy == 0 { x } else { tweak(i, x + Q) };
            e.extrema.push(ex);
        }
    }
    e.ramps = vec![];
    e
}

fn base_plan(a: &Analysis, part: &Part) -> Plan {
    let checked = graspfn::verify::check(part, a).unwrap();
    checked.plan(PlanKind::Squeeze).unwrap()
}

/// Lifted simulation with given per-action errors.
fn run(plan: &Plan, sq: &Rest, push: &Rest, phi0: f64, errs: &[f64]) -> f64 {
    let mut phi = phi0;
    let mut last = 0.0;
    for (i, &alpha) in plan.actions.iter().enumerate() {
        let a = alpha + errs.get(i).copied().unwrap_or(0.0);
        last = act(plan.kind, sq, push, a - phi);
        phi = a - last;
    }
    last
}

fn off(plan: &Plan, r: f64) -> f64 {
    let d = (r - plan.final_angle).rem_euclid(plan.symmetry);
    d.min(plan.symmetry - d)
}

#[test]
fn the_covering_arc_holds_a_piece_that_wraps_past_the_symmetry() {
    // (4, 10) on a circle of 7 covers 4..7 and 0..3; the points 0.2 and 3 lie in it.
    // The least covering arc is [4, 10]; it was [3, 7.2], which misses 7.2..10.
    let got = covering_arc(&[(0.2, 0.2), (3.0, 3.0), (4.0, 10.0)], 7.0);
    let (a, b) = got.unwrap();
    let piece_in = |lo: f64, hi: f64| {
        let l = a + (lo - a).rem_euclid(7.0);
        l + (hi - lo) <= b + 1e-12
    };
    assert!(piece_in(4.0, 10.0) && piece_in(0.2, 0.2) && piece_in(3.0, 3.0));
    assert_eq!((a, b), (4.0, 10.0));
}

#[test]
fn a_step_of_one_copy_a_hair_from_its_twins_is_not_proved_across() {
    let (part, a) = square();
    let delta = 1e-8; // copy 1's max at Q + 0.8 comes δ early: the probes (1e-6 inside) miss it
    let quarter = [
        (Kind::Max, 0.0),
        (Kind::Min, 0.3),
        (Kind::Max, 0.8),
        (Kind::Min, 0.80005),
        (Kind::Max, 0.8001),
        (Kind::Min, 1.2),
    ];
    let e = extrema(&a, &quarter, |i, x| if i == 2 { x - delta } else { x });
    let sq = Rest::new(&e);
    let push = Rest::new(&a.radius);
    let map = |x: f64| act(PlanKind::Squeeze, &sq, &push, x);
    let err = equivariance_error(map, &e, Q, PI).expect("symmetry probes pass");
    let eta = 1e-10;
    let a2 = 0.8 - eta - 0.80005;
    let a3 = a2 + (Q + 0.05 - 1.2);
    let mut plan = base_plan(&a, &part);
    plan.actions = vec![0.0, a2, a3];
    // a long tail of repeated actions (the orientation stays), so that the simulation
    // is thinned when the proof passes
    plan.actions.extend(std::iter::repeat_n(a3, 2000));
    plan.final_angle = 0.3;
    plan.symmetry = Q;
    plan.margin = 0.0;
    plan.final_spread = 0.0;
    let tol = agreement(&plan, err);
    let m = checked_error(&plan);
    let proof = prove(&plan, &sq, &push, m, tol);
    // A start in copy 1's narrow valley: x0 = Q + 0.80005.
    let phi0 = -(Q + 0.80005);
    let end = run(&plan, &sq, &push, phi0, &[]);
    assert!(off(&plan, end) > tol);
    // Full simulation (the old behaviour) refutes; the thinned one after the proof?
    let full = simulate::check_plan(&plan, &sq, &push, &e, err, None);
    let thinned = simulate::check_plan(
        &plan,
        &sq,
        &push,
        &e,
        err,
        Some(graspfn::verify::SAMPLED_BUDGET),
    );
    // And end to end through verify::check_plan on an analysis carrying these extrema.
    let mut a_bad = a.clone();
    a_bad.diameter = e.clone();
    let verdict = graspfn::verify::check_plan(&a_bad, &plan);
    assert!(proof.is_err(), "proved, but a start ends elsewhere");
    // The thinned simulation alone misses that start (it passed): unproved, the plan
    // gets the full one, which refutes it.
    assert!(thinned.is_ok() && full.is_err() && verdict.is_err());
}

#[test]
fn a_final_band_is_checked_whole_not_at_its_ends() {
    let (part, a) = square();
    let quarter = [
        (Kind::Max, 0.0),
        (Kind::Min, 0.3),
        (Kind::Max, 0.5),
        (Kind::Min, 0.6),
        (Kind::Max, 0.8),
        (Kind::Min, 1.2),
    ];
    let e = extrema(&a, &quarter, |_, x| x);
    let sq = Rest::new(&e);
    let push = Rest::new(&a.radius);
    let map = |x: f64| act(PlanKind::Squeeze, &sq, &push, x);
    let err = equivariance_error(map, &e, Q, PI).unwrap();
    let mut plan = base_plan(&a, &part);
    plan.actions = vec![0.0];
    plan.final_angle = 1.535;
    plan.symmetry = Q;
    plan.margin = 0.0;
    plan.final_spread = 0.45; // > Q/4
    let tol = agreement(&plan, err);
    let proof = prove(&plan, &sq, &push, checked_error(&plan), tol);
    let phi0 = -0.55; // x0 = 0.55: valley of 0.6
    let end = run(&plan, &sq, &push, phi0, &[]);
    assert!(off(&plan, end) > tol);
    assert!(
        proof.is_err(),
        "proved, but a start ends in the band's far middle"
    );
}

#[test]
fn extrema_out_of_order_are_refused_before_any_plan_is_checked() {
    // Extrema out of order make the rest maps non-monotone, the proof's premise: the
    // check of a plan refuses them (whatever the check of the analysis says).
    let pts: Vec<Point> = vec![
        Point::new(0.0, 0.0),
        Point::new(5.0, 0.3),
        Point::new(6.0, 2.5),
        Point::new(2.5, 4.0),
        Point::new(-0.7, 2.0),
    ];
    let part = Part::new("p", None, LoopInput::Polygon(pts), vec![], None).unwrap();
    let a = analyze(&part).unwrap();
    let n = a.diameter.extrema.len();
    for i in 0..n {
        let mut b = a.clone();
        let j = (i + 1) % n;
        let (x, y) = (b.diameter.extrema[i].angle, b.diameter.extrema[j].angle);
        // swap the angles only: kinds stay in place, so the list alternates but is unsorted
        b.diameter.extrema[i].angle = y;
        b.diameter.extrema[j].angle = x;
        let plan = base_plan(&a, &part);
        let e = graspfn::verify::check_plan(&b, &plan).unwrap_err();
        assert!(e.to_string().contains("increasing order"), "{e}");
    }
}
