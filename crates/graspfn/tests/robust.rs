//! Plans certified for gripper angle errors (issue 13): the shortest plan for `±ε`,
//! simulated by the independent brute-force oracle on 10⁴ random error patterns, never
//! fails; with no error it is today's plan; plan length only grows with ε, and beyond
//! the largest error reported no plan exists.

mod common;

use common::class::{finals, parts, polygon};
use common::curves::polyline_centroid;
use common::{random_polygon, spread, Brute, Rng};
use graspfn::geom::Point;
use graspfn::plan::robustness::robustness;
use graspfn::plan::{largest_angle_error, plan_for};
use graspfn::read::json::parse_part;
use graspfn::{analyze, PlanKind};
use std::f64::consts::TAU;

const DEG: f64 = std::f64::consts::PI / 180.0;

#[test]
fn plans_for_an_angle_error_survive_ten_thousand_random_errors() {
    for (name, pts) in parts() {
        let part = polygon(&pts);
        let a = analyze(&part).unwrap();
        let checked = graspfn::verify::check(&part, &a).unwrap();
        let c = polyline_centroid(&pts);
        assert!(
            (c - a.center_of_mass).hypot() < 1e-9 * (pts[0] - c).hypot().max(1.0),
            "{name}"
        );
        let brute = Brute::new(pts.clone(), c);
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let f = a.transfer(kind);
            let plain = graspfn::plan::plan(f).unwrap();
            // No error: today's plan, exactly.
            assert_eq!(plan_for(f, 0.0).unwrap(), plain, "{name} {kind:?}");
            let top = largest_angle_error(f).unwrap();
            // Today's plan tolerates its margin, so a plan for that error exists.
            assert!(
                plain.actions.len() == 1 || top >= 0.999 * plain.margin,
                "{name} {kind:?}: largest {top}, today's margin {}",
                plain.margin
            );
            let mut last_len = plain.actions.len();
            for frac in [0.2, 0.5, 0.8, 0.98] {
                let eps = frac * top;
                let plan = checked
                    .plan_for(kind, eps)
                    .unwrap_or_else(|e| panic!("{name} {kind:?} ±{}°: {e}", eps / DEG));
                assert!(
                    plan.verified && plan.margin >= eps,
                    "{name} {kind:?}: margin {} < {eps}",
                    plan.margin
                );
                assert!(
                    plan.actions.len() >= last_len,
                    "{name} {kind:?}: length fell"
                );
                last_len = plan.actions.len();
                let fin = finals(&brute, kind, &plan.actions, eps, 10_000, 7);
                let s = spread(&fin, plan.symmetry);
                assert!(
                    s < 1e-7,
                    "{name} {kind:?} ±{:.4}° ({} actions): the oracle's finals spread over {:.6}°",
                    eps / DEG,
                    plan.actions.len(),
                    s / DEG
                );
            }
            // Beyond the largest error, no plan (within the bisection's resolution).
            if top < 0.25 * f.symmetry - 1e-6 {
                assert!(plan_for(f, top + 1e-6).is_err(), "{name} {kind:?}");
            }
        }
    }
}

#[test]
fn the_robustness_table_grows_with_the_error_and_ends_at_the_largest() {
    let pie = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/pie.json"),
    )
    .unwrap();
    let part = parse_part(&pie).unwrap();
    let a = analyze(&part).unwrap();
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let f = a.transfer(kind);
        let rows = robustness(f);
        assert!(!rows.is_empty());
        assert_eq!(
            rows[0].length,
            graspfn::plan::plan(f).unwrap().actions.len()
        );
        for w in rows.windows(2) {
            assert!(
                w[1].length > w[0].length && w[1].up_to > w[0].up_to,
                "{rows:?}"
            );
        }
        let top = largest_angle_error(f).unwrap();
        assert!(
            (rows[rows.len() - 1].up_to - top).abs() < 1e-8,
            "{rows:?} vs {top}"
        );
        // Each row's length is the shortest at its error, and just beyond it the plan is longer.
        for r in &rows {
            assert_eq!(plan_for(f, r.up_to).unwrap().actions.len(), r.length);
            if r.up_to < top - 1e-8 {
                assert!(plan_for(f, r.up_to + 1e-8).unwrap().actions.len() > r.length);
            }
        }
    }
}

#[test]
fn a_random_curved_part_has_margins_at_least_its_class() {
    // Curved parts take the same planner; the plan's own simulation on the part's checked
    // extrema (graspfn::verify) runs with errors up to the margin.
    let part = common::curves::flower(40);
    let a = analyze(&part).unwrap();
    let checked = graspfn::verify::check(&part, &a).unwrap();
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let top = largest_angle_error(a.transfer(kind)).unwrap();
        let plan = checked.plan_for(kind, 0.5 * top).unwrap();
        assert!(plan.verified && plan.margin >= 0.5 * top);
    }
}

#[test]
fn push_grasp_plans_for_a_center_of_mass_in_a_disc_hold_for_ten_thousand_members() {
    use graspfn::plan::com::plan_for_com;
    let (mut checked_parts, mut equal, mut asymmetric) = (0, 0, 0);
    for (name, pts) in parts() {
        let part = polygon(&pts);
        let a = analyze(&part).unwrap();
        let c0 = a.center_of_mass;
        let size = pts.iter().map(|p| (*p - c0).hypot()).fold(0.0, f64::max);
        let plain = graspfn::plan::plan(a.transfer(PlanKind::PushGrasp)).unwrap();
        if plain.symmetry < TAU - 1e-9 {
            // Symmetric parts: the planner orients modulo the full turn only; refused.
            assert!(
                plan_for_com(a.com_part(), 1e-3 * size, 0.0).is_err(),
                "{name}"
            );
            continue;
        }
        asymmetric += 1;
        // No error at all: as long as today's plan, or longer where the center of mass
        // projects onto a vertex (the L-shape's), whose padded band the envelope must
        // count as a possible rest.
        let zero = plan_for_com(a.com_part(), 0.0, 0.0).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(zero.actions.len() >= plain.actions.len(), "{name}");
        equal += usize::from(zero.actions.len() == plain.actions.len());
        let mut rng = Rng(99);
        for (rho_rel, eps) in [(1e-3, 0.0), (1e-2, 0.0), (3e-2, 0.2 * DEG)] {
            let rho = rho_rel * size;
            let Ok(plan) = plan_for_com(a.com_part(), rho, eps) else {
                continue;
            };
            assert!(plan.margin >= eps);
            checked_parts += 1;
            // 10⁴ members: a center in the disc (uniform), a start, action errors.
            let mut finals = Vec::new();
            for m in 0..100 {
                let (r, t) = (rho * rng.next().sqrt(), rng.next() * TAU);
                let c = if m == 0 {
                    c0
                } else {
                    Point::new(c0.x + r * t.cos(), c0.y + r * t.sin())
                };
                let brute = Brute::new(pts.clone(), c);
                finals.extend(self::finals(
                    &brute,
                    PlanKind::PushGrasp,
                    &plan.actions,
                    eps,
                    100,
                    m as u64 + 1,
                ));
            }
            let s = spread(&finals, TAU);
            assert!(
                s < 1e-7,
                "{name}: ρ = {rho_rel}·size, ±{:.2}°: finals spread over {:.6}° ({} actions)",
                eps / DEG,
                s / DEG,
                plan.actions.len()
            );
        }
    }
    assert!(checked_parts >= 6, "{checked_parts}");
    assert!(
        equal + 1 >= asymmetric,
        "{equal} of {asymmetric} as long as today's"
    );
}

#[test]
fn class_plans_are_verified_on_members_and_refused_where_they_cannot_be() {
    let pts = random_polygon(1, 9, 3);
    let part = polygon(&pts);
    let a = analyze(&part).unwrap();
    let checked = graspfn::verify::check(&part, &a).unwrap();
    let top = a.largest_com_error(0.0).unwrap();
    assert!(top > 0.0);
    let plan = checked
        .plan_for_class(PlanKind::PushGrasp, 0.1 * DEG, 0.5 * top)
        .unwrap();
    assert!(plan.verified && plan.com_error == 0.5 * top && plan.margin >= 0.1 * DEG);
    // A squeeze does not depend on the center of mass: the plan for the angle error.
    let sq = checked
        .plan_for_class(PlanKind::Squeeze, 0.1 * DEG, 0.5 * top)
        .unwrap();
    assert_eq!(
        sq.actions,
        checked
            .plan_for(PlanKind::Squeeze, 0.1 * DEG)
            .unwrap()
            .actions
    );
    // Past the largest: no plan.
    assert!(checked
        .plan_for_class(PlanKind::PushGrasp, 0.0, 1.01 * top + 1e-9)
        .is_err());
    // A disc that leaves the hull, a symmetric part, a curved part: refused, saying why.
    let e = a.plan_for_class(PlanKind::PushGrasp, 0.0, 1e3).unwrap_err();
    assert!(e.reason.contains("outside the part's hull"), "{e}");
    let square = polygon(&[
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(1.0, 1.0),
        Point::new(0.0, 1.0),
    ]);
    let e = analyze(&square)
        .unwrap()
        .plan_for_class(PlanKind::PushGrasp, 0.0, 0.01)
        .unwrap_err();
    assert!(e.reason.contains("symmetry"), "{e}");
    let flower = common::curves::flower(12);
    let e = analyze(&flower)
        .unwrap()
        .plan_for_class(PlanKind::PushGrasp, 0.0, 0.01)
        .unwrap_err();
    assert!(e.reason.contains("polygons only"), "{e}");
}

/// The note's figures: for each part, the certified margin of the plan made for half
/// the largest angle error, against the smallest error amplitude at which the oracle's
/// simulation of random members (and the ±a patterns) breaks it.
/// `cargo test --release -p graspfn --test robust -- --ignored --nocapture`
#[test]
#[ignore = "prints the note's table of certified against empirical tolerances (a minute); run with --ignored --nocapture"]
fn certified_against_empirical_tolerances() {
    for (name, pts) in parts() {
        let part = polygon(&pts);
        let a = analyze(&part).unwrap();
        let c = polyline_centroid(&pts);
        let brute = Brute::new(pts.clone(), c);
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let f = a.transfer(kind);
            let top = largest_angle_error(f).unwrap();
            if top >= std::f64::consts::PI - 1e-9 {
                println!("{name:>10} {kind:?}: one action, any error");
                continue;
            }
            let plan = plan_for(f, 0.5 * top).unwrap();
            let breaks = |amp: f64| {
                spread(
                    &finals(&brute, kind, &plan.actions, amp, 4000, 11),
                    plan.symmetry,
                ) > 1e-7
            };
            let (mut lo, mut hi) = (plan.margin, 0.25 * plan.symmetry);
            if !breaks(hi) {
                println!(
                    "{name:>10} {kind:?}: certified {:.4}°, unbroken up to {:.4}°",
                    plan.margin / DEG,
                    hi / DEG
                );
                continue;
            }
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if breaks(mid) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            println!(
                "{name:>10} {kind:?}: {} actions, certified {:.4}°, breaks at {:.4}°, ratio {:.3}",
                plan.actions.len(),
                plan.margin / DEG,
                hi / DEG,
                plan.margin / hi
            );
        }
    }
}
