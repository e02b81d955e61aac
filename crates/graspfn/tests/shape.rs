//! Plans certified for a shape tolerance (issue 13): every vertex anywhere in a disc of
//! radius `t`, the center of mass moving with the shape (and by `ρ` more). Each plan is
//! run by the independent brute-force oracle on 10⁴ random members (vertices moved
//! uniformly in their discs or onto their rims, the member's own area centroid plus a
//! center error, random starts and action errors): every member must end in the plan's
//! final band. Without tolerances the plans are today's, and parts outside the model are
//! refused. (A plan may shorten as the tolerance grows: its final band widens with it.)

mod common;

use common::class::{finals, parts, polygon};
use common::curves::polyline_centroid;
use common::{angle_dist, spread, Brute, Rng};
use graspfn::geom::Point;
use graspfn::part::clearance::crossing_distance;
use graspfn::plan::shape::plan_for_shape;
use graspfn::read::json::parse_part;
use graspfn::{analyze, PlanKind};
use std::f64::consts::TAU;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// A member: every vertex moved by up to `t` (onto the rim when `rim`), its center of
/// mass its own area centroid moved by up to `rho`.
fn member(pts: &[Point], t: f64, rho: f64, rim: bool, rng: &mut Rng) -> (Vec<Point>, Point) {
    let moved: Vec<Point> = pts
        .iter()
        .map(|p| {
            let r = if rim { t } else { t * rng.next().sqrt() };
            let a = rng.next() * TAU;
            Point::new(p.x + r * a.cos(), p.y + r * a.sin())
        })
        .collect();
    let c = polyline_centroid(&moved);
    let (r, a) = (rho * rng.next().sqrt(), rng.next() * TAU);
    (
        moved.clone(),
        Point::new(c.x + r * a.cos(), c.y + r * a.sin()),
    )
}

/// The worst distance (radians, beyond the plan's final band) at which 10⁴ members of the
/// class `(t, rho, eps)` end from the plan's final angle: 200 members × 50 starts.
fn worst_beyond(
    pts: &[Point],
    kind: PlanKind,
    plan: &graspfn::Plan,
    (t, rho, eps): (f64, f64, f64),
    seed: u64,
) -> f64 {
    let mut rng = Rng(seed | 1);
    let mut worst: f64 = 0.0;
    for m in 0..200 {
        let (moved, c) = member(pts, t, rho, m % 4 == 0, &mut rng);
        let brute = Brute::new(moved, c);
        for f in finals(&brute, kind, &plan.actions, eps, 50, seed + m as u64) {
            let d = angle_dist(f, plan.final_angle, plan.symmetry) - plan.final_spread;
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn shape_plans_hold_for_ten_thousand_random_members() {
    let mut plans = 0;
    for (name, pts) in parts() {
        let part = polygon(&pts);
        let a = analyze(&part).unwrap();
        let checked = graspfn::verify::check(&part, &a).unwrap();
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let Some(top) = a.largest_shape_tolerance(&part, kind, 0.0, 0.0) else {
                let e = a
                    .plan_for_tolerances(&part, kind, 0.0, 0.0, 1e-6)
                    .unwrap_err();
                assert!(e.reason.contains("symmetry"), "{name} {kind:?}: {e}");
                continue;
            };
            for (frac, rho_frac, eps) in [(0.3, 0.0, 0.0), (0.6, 0.2, 0.1 * DEG), (0.95, 0.0, 0.0)]
            {
                let (t, rho) = (frac * top, rho_frac * top);
                let plan = match checked.plan_for_tolerances(kind, eps, rho, t) {
                    Ok(p) => p,
                    // A center error and an angle error on top may leave no plan.
                    Err(_) if rho > 0.0 => continue,
                    Err(e) => panic!("{name} {kind:?} t = {t}: {e}"),
                };
                assert!(plan.verified && plan.margin >= eps, "{name} {kind:?}");
                assert_eq!(plan.shape_tolerance, t);
                let worst = worst_beyond(&pts, kind, &plan, (t, rho, eps), 11);
                assert!(
                    worst < 1e-7,
                    "{name} {kind:?} t = {t} ({frac} of the largest), ρ = {rho}, ±{:.2}°: a \
                     member ends {:.6}° outside the final band ±{:.4}° ({} actions)",
                    eps / DEG,
                    worst / DEG,
                    plan.final_spread / DEG,
                    plan.actions.len()
                );
                plans += 1;
            }
        }
    }
    assert!(plans >= 20, "{plans} plans checked");
}

#[test]
fn without_tolerance_the_plans_are_todays_and_a_tiny_one_changes_little() {
    let mut equal = 0;
    let mut total = 0;
    for (name, pts) in parts() {
        let part = polygon(&pts);
        let a = analyze(&part).unwrap();
        let size = pts
            .iter()
            .map(|p| (*p - a.center_of_mass).hypot())
            .fold(0.0, f64::max);
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let today = a.plan(kind).unwrap();
            assert_eq!(
                a.plan_for_tolerances(&part, kind, 0.0, 0.0, 0.0).unwrap(),
                today,
                "{name} {kind:?}"
            );
            if let Ok(tiny) = plan_for_shape(&a.shape_part(&part), kind, 1e-9 * size, 0.0, 0.0) {
                total += 1;
                // Longer only where the nominal part is degenerate (the L-shape's center
                // of mass projects onto a vertex: any error lets it rest there).
                assert!(tiny.actions.len() >= today.actions.len(), "{name} {kind:?}");
                equal += usize::from(tiny.actions.len() == today.actions.len());
                assert!(
                    tiny.final_spread < 1e-6,
                    "{name} {kind:?}: {}",
                    tiny.final_spread
                );
            }
        }
    }
    assert!(
        total >= 14 && equal + 1 >= total,
        "{equal} of {total} as long as today's"
    );
}

#[test]
fn todays_plan_breaks_on_members_that_the_class_plan_orients() {
    // The mutation the oracle must catch: a plan made without the tolerance.
    let mut broke = 0;
    for (name, pts) in parts() {
        let part = polygon(&pts);
        let a = analyze(&part).unwrap();
        let kind = PlanKind::PushGrasp;
        let Some(top) = a.largest_shape_tolerance(&part, kind, 0.0, 0.0) else {
            continue;
        };
        let mut today = a.plan(kind).unwrap();
        let class = plan_for_shape(&a.shape_part(&part), kind, 0.9 * top, 0.0, 0.0).unwrap();
        today.final_spread = class.final_spread;
        let worst = worst_beyond(&pts, kind, &today, (0.9 * top, 0.0, 0.0), 5);
        if worst > 1e-3 {
            broke += 1;
        } else {
            eprintln!("{name}: today's plan also holds");
        }
    }
    assert!(broke >= 2, "today's plan broke on {broke} parts");
}

#[test]
fn parts_outside_the_model_are_refused() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let load = |n: &str| parse_part(&std::fs::read_to_string(root.join(n)).unwrap()).unwrap();
    // Curved.
    let flint = load("flint.json");
    let a = analyze(&flint).unwrap();
    let e = a
        .plan_for_tolerances(&flint, PlanKind::Squeeze, 0.0, 0.0, 1e-3)
        .unwrap_err();
    assert!(e.reason.contains("polygons only"), "{e}");
    // Symmetric.
    let hex = load("hexagon.json");
    let a = analyze(&hex).unwrap();
    let e = a
        .plan_for_tolerances(&hex, PlanKind::Squeeze, 0.0, 0.0, 1e-3)
        .unwrap_err();
    assert!(e.reason.contains("rotational symmetry"), "{e}");
    // Members that may cross themselves.
    let l = load("lshape.json");
    let sigma = crossing_distance(&[l.outline.vertices()]);
    assert!((sigma - 1.0).abs() < 1e-12, "{sigma}");
    let a = analyze(&l).unwrap();
    let e = a
        .plan_for_tolerances(&l, PlanKind::Squeeze, 0.0, 0.0, 0.6)
        .unwrap_err();
    assert!(e.reason.contains("cross themselves"), "{e}");
    // Beyond the largest tolerance: no plan.
    let top = a
        .largest_shape_tolerance(&l, PlanKind::Squeeze, 0.0, 0.0)
        .unwrap();
    assert!(a
        .plan_for_tolerances(&l, PlanKind::Squeeze, 0.0, 0.0, 1.001 * top)
        .is_err());
    assert!(a
        .plan_for_tolerances(&l, PlanKind::Squeeze, 0.0, 0.0, 0.999 * top)
        .is_ok());
}

/// The certified tolerance against the empirical one: for each part, the plan made for
/// the largest certified tolerance, and the smallest amplitude (in steps of 1%) at which
/// the oracle's members (2 000 per amplitude, vertices on their rims) end outside its
/// final band. `cargo test --release -p graspfn --test shape -- --ignored --nocapture`
#[test]
#[ignore = "prints the note's table of certified against empirical shape tolerances (45 s); run with --ignored --nocapture"]
fn certified_against_empirical_shape_tolerances() {
    for (name, pts) in parts() {
        let part = polygon(&pts);
        let a = analyze(&part).unwrap();
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let Some(top) = a.largest_shape_tolerance(&part, kind, 0.0, 0.0) else {
                continue;
            };
            let plan = plan_for_shape(&a.shape_part(&part), kind, top, 0.0, 0.0).unwrap();
            // Two amplitudes: where a member first ends outside the final band, and
            // where a member's own finals first spread wider than the band (the plan no
            // longer orients it to the band's precision).
            let (mut leaves, mut breaks) = (None, None);
            for k in 1..=400 {
                let amp = top * (1.0 + 0.01 * k as f64);
                let mut rng = Rng(k as u64 * 7 + 1);
                for m in 0..200 {
                    let (moved, c) = member(&pts, amp, 0.0, true, &mut rng);
                    let brute = Brute::new(moved, c);
                    let f = finals(&brute, kind, &plan.actions, 0.0, 20, m);
                    if leaves.is_none()
                        && f.iter().any(|&f| {
                            angle_dist(f, plan.final_angle, plan.symmetry)
                                > plan.final_spread + 1e-7
                        })
                    {
                        leaves = Some(amp);
                    }
                    if breaks.is_none()
                        && spread(&f, plan.symmetry) > 2.0 * plan.final_spread + 1e-7
                    {
                        breaks = Some(amp);
                    }
                }
                if breaks.is_some() {
                    break;
                }
            }
            let show =
                |x: Option<f64>| x.map_or("> 5×".into(), |b| format!("{b:.6} ({:.3})", top / b));
            println!(
                "{name:12} {kind:?}: {} actions, certified t = {top:.6}, band ±{:.3}°, leaves the \
                 band at {}, breaks at {}",
                plan.actions.len(),
                plan.final_spread / DEG,
                show(leaves),
                show(breaks),
            );
        }
    }
}

/// Regressions found in review.
#[test]
fn review_findings_stay_fixed() {
    use common::{random_polygon, rotate};
    use graspfn::geom::Point as P;
    // A center of mass given by the file: its movement with the shape is unknown, so a
    // push-grasp plan for a shape tolerance is refused; a squeeze does not depend on it.
    let tri = vec![P::new(0.0, 0.0), P::new(3.0, 0.2), P::new(1.1, 1.7)];
    let part = graspfn::Part::new(
        "t",
        None,
        graspfn::part::LoopInput::Polygon(tri),
        vec![],
        Some(P::new(1.6, 0.5)),
    )
    .unwrap();
    let a = analyze(&part).unwrap();
    let checked = graspfn::verify::check(&part, &a).unwrap();
    let e = checked
        .plan_for_tolerances(PlanKind::PushGrasp, 0.0, 0.0, 0.01)
        .unwrap_err();
    assert!(e.to_string().contains("gives its center of mass"), "{e}");
    assert!(
        checked
            .plan_for_tolerances(PlanKind::Squeeze, 0.0, 0.0, 0.01)
            .unwrap()
            .verified
    );
    // Existence is not monotone in t: the largest reported is the end of the first run,
    // and every tolerance below it has a plan.
    for (family, n, seed) in [(2u8, 8usize, 300u64), (1, 11, 206)] {
        let part = polygon(&random_polygon(family, n, seed));
        let a = analyze(&part).unwrap();
        let top = a
            .largest_shape_tolerance(&part, PlanKind::Squeeze, 0.0, 0.0)
            .unwrap();
        for k in 1..=40 {
            let t = top * k as f64 / 40.0;
            assert!(
                a.plan_for_tolerances(&part, PlanKind::Squeeze, 0.0, 0.0, t)
                    .is_ok(),
                "family {family} seed {seed}: no plan at {t} below the largest {top}"
            );
        }
    }
    // A squeeze with a center-of-mass error deeper than the hull: the members' centers
    // are not moved for a squeeze (it does not depend on them).
    let part = polygon(&random_polygon(1, 9, 201));
    let a = analyze(&part).unwrap();
    let checked = graspfn::verify::check(&part, &a).unwrap();
    assert!(
        checked
            .plan_for_tolerances(PlanKind::Squeeze, 0.0, 17.87, 0.05)
            .unwrap()
            .verified
    );
    // Plan length does not depend on how the part is turned in its file (the diameter's
    // contacts trade sides across the half turn where the wrap is closed).
    let pent = vec![
        P::new(1.10766, -8.51958),
        P::new(1.59537, -7.98986),
        P::new(0.80748, -7.69820),
        P::new(0.57988, -7.70783),
        P::new(0.09589, -8.00479),
    ];
    for pts in [pent, random_polygon(0, 9, 4), random_polygon(1, 10, 8)] {
        let lengths: Vec<usize> = (0..12)
            .map(|k| {
                let part = polygon(&rotate(&pts, k as f64 * 0.2618));
                let a = analyze(&part).unwrap();
                let top = a
                    .largest_shape_tolerance(&part, PlanKind::Squeeze, 0.0, 0.0)
                    .unwrap();
                let t = 0.0493863f64.min(0.5 * top);
                plan_for_shape(&a.shape_part(&part), PlanKind::Squeeze, t, 0.0, 0.0)
                    .unwrap()
                    .actions
                    .len()
            })
            .collect();
        assert!(lengths.iter().all(|&l| l == lengths[0]), "{lengths:?}");
    }
    // Arguments that are not lengths are refused, not taken as zero.
    for bad in [f64::NAN, -1.0, f64::INFINITY] {
        let e = a
            .plan_for_tolerances(&part, PlanKind::Squeeze, 0.0, 0.0, bad)
            .unwrap_err();
        assert!(e.reason.contains("finite"), "{e}");
        let e = a
            .plan_for_tolerances(&part, PlanKind::PushGrasp, 0.0, bad, 0.0)
            .unwrap_err();
        assert!(e.reason.contains("finite"), "{e}");
    }
}
