//! Plans certified for gripper angle errors (issue 13): the shortest plan for `±ε`,
//! simulated by the independent brute-force oracle on 10⁴ random error patterns, never
//! fails; with no error it is today's plan; plan length only grows with ε, and beyond
//! the largest error reported no plan exists.

mod common;

use common::curves::polyline_centroid;
use common::{random_polygon, spread, Brute, Fun, Rng};
use graspfn::geom::Point;
use graspfn::part::LoopInput;
use graspfn::plan::robustness::robustness;
use graspfn::plan::{largest_angle_error, plan_for};
use graspfn::read::json::parse_part;
use graspfn::{analyze, Part, PlanKind};
use std::f64::consts::TAU;

const DEG: f64 = std::f64::consts::PI / 180.0;

fn polygon(pts: &[Point]) -> Part {
    Part::new("p", None, LoopInput::Polygon(pts.to_vec()), vec![], None).unwrap()
}

/// The polygon examples and random polygons of both families.
fn parts() -> Vec<(String, Vec<Point>)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut out = Vec::new();
    for name in [
        "flint",
        "lshape",
        "triangle",
        "rectangle",
        "hexagon",
        "star",
        "random12",
    ] {
        let text = std::fs::read_to_string(root.join(format!("{name}.json"))).unwrap();
        let part = parse_part(&text).unwrap();
        let pts = part.outline.arcs.iter().map(|a| a.start()).collect();
        out.push((name.to_string(), pts));
    }
    for seed in 0..6u64 {
        out.push((
            format!("random {seed}"),
            random_polygon((seed % 2) as u8, 5 + 2 * seed as usize, seed),
        ));
    }
    out
}

/// Runs the plan from random starts with random action errors in `[−eps, eps]` (and
/// the all-`+eps`, all-`−eps` and alternating patterns), by the oracle's rest maps;
/// returns the final jaw directions in the part's frame.
fn finals(
    b: &Brute,
    kind: PlanKind,
    actions: &[f64],
    eps: f64,
    trials: usize,
    seed: u64,
) -> Vec<f64> {
    let d = b.runs(Fun::Diameter, 64);
    let r = b.runs(Fun::Radius, 64);
    let mut rng = Rng(seed | 1);
    (0..trials)
        .map(|k| {
            let mut phi = rng.next() * TAU;
            let mut last = 0.0;
            for (i, &a) in actions.iter().enumerate() {
                let e = match k % 8 {
                    0 => eps,
                    1 => -eps,
                    2 => {
                        if i % 2 == 0 {
                            eps
                        } else {
                            -eps
                        }
                    }
                    _ => rng.range(-eps, eps),
                };
                let theta = a + e - phi;
                last = match kind {
                    PlanKind::Squeeze => d.descend(theta),
                    PlanKind::PushGrasp => d.descend(r.descend(theta)),
                };
                phi = a + e - last;
            }
            last
        })
        .collect()
}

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
