//! The proof of a plan by interval propagation (`verify::interval`) against a dense
//! simulation of the same rest maps: on random polygons, regular ones (a symmetry) and
//! the examples, every plan the planner makes is proved, and no plan (made or tampered
//! with: an action turned, one dropped, the final angle moved) is proved that leaves
//! some start elsewhere than its final angle.

mod common;
use graspfn::geom::Point;
use graspfn::part::LoopInput;
use graspfn::plan::Plan;
use graspfn::read::read_file;
use graspfn::verify::interval::prove;
use graspfn::verify::simulate::{act, agreement, checked_error, Rest};
use graspfn::verify::symmetry::equivariance_error;
use graspfn::{analyze, Analysis, Part, PlanKind};
use std::f64::consts::{PI, TAU};

/// Whether every start of a dense grid, and every start a hair either side of each
/// extremum of the first function descended, ends (exact actions) within `tol` of the
/// plan's final angle modulo its symmetry.
fn simulated(a: &Analysis, plan: &Plan, tol: f64) -> bool {
    let squeeze = Rest::new(&a.diameter);
    let push = Rest::new(&a.radius);
    let first = match plan.kind {
        PlanKind::Squeeze => &a.diameter,
        PlanKind::PushGrasp => &a.radius,
    };
    let a0 = plan.actions[0];
    let mut starts: Vec<f64> = (0..20_000).map(|i| TAU * i as f64 / 20_000.0).collect();
    for x in &first.extrema {
        for turn in [0.0, PI] {
            for k in [-1e-7, 1e-7] {
                starts.push(a0 - (x.angle + turn) + k);
            }
        }
    }
    let t = plan.symmetry;
    starts.iter().all(|&phi0| {
        let mut phi = phi0;
        let mut last = 0.0;
        for &alpha in &plan.actions {
            last = act(plan.kind, &squeeze, &push, alpha - phi);
            phi = alpha - last;
        }
        let d = (last - plan.final_angle).rem_euclid(t);
        d.min(t - d) <= tol
    })
}

/// The proof's verdict on `plan`, checked against the simulation where it says yes.
fn proved(a: &Analysis, plan: &Plan) -> bool {
    let squeeze = Rest::new(&a.diameter);
    let push = Rest::new(&a.radius);
    let (first, turn) = match plan.kind {
        PlanKind::Squeeze => (&a.diameter, PI),
        PlanKind::PushGrasp => (&a.radius, TAU),
    };
    let map = |x: f64| act(plan.kind, &squeeze, &push, x);
    let Ok(error) = equivariance_error(map, first, plan.symmetry, turn) else {
        return false;
    };
    let tol = agreement(plan, error);
    let ok = prove(plan, &squeeze, &push, checked_error(plan), tol).is_ok();
    if ok {
        assert!(
            simulated(a, plan, tol),
            "proved, but some start ends elsewhere: {} plan {:?}",
            plan.kind.name(),
            plan.actions
        );
    }
    ok
}

fn polygon(pts: Vec<Point>) -> Option<Part> {
    Part::new("p", None, LoopInput::Polygon(pts), vec![], None).ok()
}

/// Every made plan proved; tampered plans proved only where the simulation agrees.
/// Returns how many tampered plans were refused.
fn check_part(part: &Part, what: &str) -> usize {
    let a = analyze(part).unwrap_or_else(|e| panic!("{what}: {e}"));
    let checked = graspfn::verify::check(part, &a).unwrap_or_else(|e| panic!("{what}: {e}"));
    let mut refused = 0;
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let Ok(plan) = checked.plan(kind) else {
            continue;
        };
        assert!(
            proved(&a, &plan),
            "{what}: the {} plan is not proved",
            kind.name()
        );
        let mut variants = Vec::new();
        for k in 0..plan.actions.len() {
            for turn in [0.5f64, 7.0, 30.0, 95.0] {
                let mut p = plan.clone();
                p.actions[k] += turn.to_radians();
                variants.push(p);
            }
            if plan.actions.len() > 1 {
                let mut p = plan.clone();
                p.actions.remove(k);
                variants.push(p);
            }
        }
        for moved in [0.01, 1.0, 45.0] {
            let mut p = plan.clone();
            p.final_angle += f64::to_radians(moved);
            variants.push(p);
        }
        for p in &variants {
            if !proved(&a, p) {
                refused += 1;
            }
        }
    }
    refused
}

#[test]
fn random_polygons_plans_are_proved_and_tampered_ones_only_where_they_still_work() {
    let mut refused = 0;
    for family in 0..3u8 {
        for seed in 0..25u64 {
            let n = 3 + (seed as usize * 7) % 40;
            let Some(part) = polygon(common::random_polygon(family, n, seed)) else {
                continue;
            };
            refused += check_part(&part, &format!("family {family}, seed {seed}"));
        }
    }
    // Most tampering breaks a plan: the proof must have said so.
    assert!(refused > 1000, "{refused} tampered plans refused");
}

#[test]
fn regular_polygons_and_the_examples_are_proved() {
    for n in [3usize, 4, 5, 6, 7, 12] {
        let pts = (0..n)
            .map(|i| {
                let t = 0.4 + TAU * i as f64 / n as f64;
                Point::new(1e3 + 5.0 * t.cos(), -3.0 + 5.0 * t.sin())
            })
            .collect();
        check_part(&polygon(pts).unwrap(), &format!("regular {n}-gon"));
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    for e in std::fs::read_dir(root).unwrap() {
        let path = e.unwrap().path();
        if path.extension().is_some_and(|x| x == "json") {
            let p = path.to_str().unwrap();
            check_part(&read_file(p).unwrap(), p);
        }
    }
}

/// A long plan on points of a circle: proved in one interval, its cost independent of
/// the number of starts (the simulation of every start would take minutes).
#[test]
fn a_long_plan_on_points_of_a_circle_is_proved() {
    let mut r = common::Rng(11);
    let mut t: Vec<f64> = (0..3000).map(|_| r.range(0.0, TAU)).collect();
    t.sort_by(f64::total_cmp);
    let pts = t
        .iter()
        .map(|t| Point::new(100.0 * t.cos(), 100.0 * t.sin()))
        .collect();
    let part = polygon(pts).unwrap();
    let a = analyze(&part).unwrap();
    let checked = graspfn::verify::check(&part, &a).unwrap();
    let plan = checked.plan(PlanKind::PushGrasp).unwrap();
    assert!(plan.actions.len() > 300, "{}", plan.actions.len());
    assert!(plan.verified);
    assert!(proved(&a, &plan));
}
