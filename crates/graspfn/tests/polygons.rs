//! The polygon pipeline against independent oracles: brute-force diameter and radius
//! functions (extrema to 1e-9 of the part's size and 1e-7°), Cauchy's identity, plans
//! simulated from 10 000 initial orientations, and invariance under rotation and scale.

mod common;

use common::{angle_dist, random_polygon, rotate, simulate, spread, Brute, Fun, OExt};
use graspfn::geom::{polygon_area, Point};
use graspfn::part::{LoopInput, Part};
use graspfn::{analyze, Analysis, Extrema, PlanKind};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use std::f64::consts::{PI, TAU};

const ANGLE_TOL: f64 = 1e-7 * PI / 180.0;

fn part(pts: &[Point]) -> Option<Part> {
    Part::new(
        "random",
        None,
        LoopInput::Polygon(pts.to_vec()),
        vec![],
        None,
    )
    .ok()
}

/// The area centroid, written here independently (shoelace about the origin).
fn centroid(pts: &[Point]) -> Point {
    let n = pts.len();
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    let o = pts[0];
    for i in 0..n {
        let p = pts[i] - o;
        let q = pts[(i + 1) % n] - o;
        let c = p.x * q.y - q.x * p.y;
        a += c;
        cx += (p.x + q.x) * c;
        cy += (p.y + q.y) * c;
    }
    Point::new(o.x + cx / (3.0 * a), o.y + cy / (3.0 * a))
}

fn size(pts: &[Point]) -> f64 {
    let (lo, hi) = graspfn::geom::bounding_box(pts.iter().copied());
    (hi - lo).hypot()
}

/// Every oracle extremum has a library extremum of the same kind at the same angle
/// with the same value, and the counts agree.
fn assert_extrema_match(lib: &Extrema, oracle: &[OExt], size: f64, what: &str) {
    let period = lib.period;
    assert_eq!(
        lib.extrema.len(),
        oracle.len(),
        "{what}: {} extrema, oracle finds {}\nlib: {:?}\noracle: {:?}",
        lib.extrema.len(),
        oracle.len(),
        lib.extrema
            .iter()
            .map(|e| (e.kind, e.angle.to_degrees()))
            .collect::<Vec<_>>(),
        oracle
            .iter()
            .map(|e| (e.max, e.angle.to_degrees()))
            .collect::<Vec<_>>()
    );
    for o in oracle {
        let best = lib
            .extrema
            .iter()
            .min_by(|a, b| {
                angle_dist(a.angle, o.angle, period)
                    .total_cmp(&angle_dist(b.angle, o.angle, period))
            })
            .expect("some extremum");
        let da = angle_dist(best.angle, o.angle, period);
        assert!(
            da <= ANGLE_TOL,
            "{what}: oracle extremum at {:.10}° is {:.3e}° from the nearest ({:.10}°)",
            o.angle.to_degrees(),
            da.to_degrees(),
            best.angle.to_degrees()
        );
        assert_eq!(
            best.kind == graspfn::extrema::Kind::Max,
            o.max,
            "{what}: kind at {:.6}°",
            o.angle.to_degrees()
        );
        assert!(
            (best.value - o.value).abs() <= 1e-9 * size,
            "{what}: value {} vs oracle {} at {:.6}°",
            best.value,
            o.value,
            o.angle.to_degrees()
        );
    }
}

fn check_against_oracle(pts: &[Point], a: &Analysis) {
    let s = size(pts);
    let c = centroid(pts);
    assert!(
        (a.center_of_mass - c).hypot() <= 1e-12 * s,
        "center of mass {:?} vs {:?}",
        a.center_of_mass,
        c
    );
    let brute = Brute::new(pts.to_vec(), c);
    let samples = (20 * pts.len()).max(2000);
    let od = brute.extrema(Fun::Diameter, samples);
    let or = brute.extrema(Fun::Radius, samples);
    assert_extrema_match(&a.diameter, &od, s, "diameter");
    assert_extrema_match(&a.radius, &or, s, "radius");

    // The library's d agrees with the brute-force d everywhere.
    for k in 0..1000 {
        let t = k as f64 / 1000.0 * PI;
        assert!((a.diameter_at(t) - brute.d(t)).abs() <= 1e-12 * s);
        assert!((a.radius_at(2.0 * t) - brute.r(2.0 * t)).abs() <= 1e-12 * s);
    }

    // Cauchy: ∫₀^π d = perimeter of the hull.
    let integral = brute.diameter_integral(samples);
    let perimeter = a.hull.perimeter();
    assert!(
        (integral - perimeter).abs() <= 1e-9 * perimeter,
        "Cauchy: ∫d = {integral}, perimeter {perimeter}"
    );

    // The symmetry claimed is real: the oracle's extrema repeat under it.
    for (t, o, period) in [(a.squeeze.symmetry, &od, PI), (a.push.symmetry, &or, TAU)] {
        for x in o.iter() {
            if t < period - 1e-9 {
                assert!(
                    o.iter().any(|y| y.max == x.max
                        && angle_dist(y.angle, x.angle + t, period) <= 1e-7),
                    "symmetry {}° is not a symmetry of the extrema",
                    t.to_degrees()
                );
            }
        }
    }

    // Plans, simulated from 10 000 initial orientations with the oracle's functions.
    let d_runs = brute.runs(Fun::Diameter, samples);
    let r_runs = brute.runs(Fun::Radius, samples);
    let p = part(pts).expect("a valid part");
    let checked = graspfn::verify::check(&p, a).expect("the independent check agrees");
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let plan = checked.plan(kind).expect("polygons always have a plan");
        assert!(plan.verified, "{kind:?} plan not verified");
        let push = (kind == PlanKind::PushGrasp).then_some(&r_runs);
        let finals = simulate(&d_runs, push, &plan.actions, 10_000);
        let sp = spread(&finals, plan.symmetry);
        assert!(
            sp <= 1e-7,
            "{kind:?} plan {:?} leaves the part spread over {:.3e}° (mod {}°)",
            plan.actions
                .iter()
                .map(|x| x.to_degrees())
                .collect::<Vec<_>>(),
            sp.to_degrees(),
            plan.symmetry.to_degrees()
        );
        // Robustness: every action off by just under the margin, alternating in sign
        // (the worst case for two consecutive actions), still works.
        if plan.actions.len() > 1 {
            let e = 0.999 * plan.margin;
            let off: Vec<f64> = plan
                .actions
                .iter()
                .enumerate()
                .map(|(i, &x)| x + if i % 2 == 0 { e } else { -e })
                .collect();
            let finals = simulate(&d_runs, push, &off, 2_000);
            let shifted: Vec<f64> = finals.iter().map(|f| f - off[off.len() - 1]).collect();
            assert!(
                spread(&shifted, plan.symmetry) <= 1e-7,
                "{kind:?} plan fails with errors below its margin"
            );
        }
    }
}

fn check_rotation_and_scale(pts: &[Point], a: &Analysis, beta: f64, scale: f64) {
    let rot = rotate(pts, beta);
    let ra = analyze(&part(&rot).expect("rotated copy valid")).expect("analysis");
    for (e, f) in [(&a.diameter, &ra.diameter), (&a.radius, &ra.radius)] {
        assert_eq!(
            e.extrema.len(),
            f.extrema.len(),
            "rotation changes the extrema count"
        );
        for x in &e.extrema {
            assert!(
                f.extrema.iter().any(|y| y.kind == x.kind
                    && angle_dist(y.angle, x.angle + beta, e.period) <= 1e-9
                    && (y.value - x.value).abs() <= 1e-9 * size(pts)),
                "rotated extremum missing for {:.6}°",
                x.angle.to_degrees()
            );
        }
    }
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        assert_eq!(
            a.plan(kind).unwrap().actions.len(),
            ra.plan(kind).unwrap().actions.len(),
            "rotation changes the {kind:?} plan length"
        );
    }
    let scaled: Vec<Point> = pts
        .iter()
        .map(|p| Point::new(p.x * scale, p.y * scale))
        .collect();
    let sa = analyze(&part(&scaled).expect("scaled copy valid")).expect("analysis");
    for (e, f) in [(&a.diameter, &sa.diameter), (&a.radius, &sa.radius)] {
        assert_eq!(e.extrema.len(), f.extrema.len());
        for (x, y) in e.extrema.iter().zip(&f.extrema) {
            assert!(angle_dist(x.angle, y.angle, e.period) <= 1e-9);
        }
    }
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let p = a.plan(kind).unwrap();
        let q = sa.plan(kind).unwrap();
        assert_eq!(p.actions.len(), q.actions.len());
        for (x, y) in p.actions.iter().zip(&q.actions) {
            assert!(angle_dist(*x, *y, TAU) <= 1e-9, "scaling changes the plan");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("GRASPFN_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(256),
        rng_seed: std::env::var("GRASPFN_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
            .map_or(RngSeed::Fixed(0x6a5f), RngSeed::Fixed),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_polygons_match_the_oracles(
        family in 0u8..3,
        n in 3usize..300,
        seed in any::<u64>(),
        beta in 0.0..TAU,
        scale_exp in -3i32..4,
    ) {
        let pts = random_polygon(family, n, seed);
        let Some(p) = part(&pts) else {
            return Err(TestCaseError::reject("invalid polygon"));
        };
        prop_assume!(polygon_area(&p.outline.vertices()).abs() > 0.0);
        let pts = p.outline.vertices();
        let a = analyze(&p).expect("analysis");
        check_against_oracle(&pts, &a);
        check_rotation_and_scale(&pts, &a, beta, 10f64.powi(scale_exp));
    }
}

fn example(name: &str) -> Analysis {
    let path = format!("{}/../../examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let part = graspfn::read::read_file(&path).expect("example reads");
    analyze(&part).expect("example analyses")
}

#[test]
fn examples_match_the_oracles() {
    for name in [
        "triangle",
        "rectangle",
        "square",
        "hexagon",
        "lshape",
        "star",
        "random12",
    ] {
        let a = example(name);
        let path = format!("{}/../../examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
        let part = graspfn::read::read_file(&path).unwrap();
        check_against_oracle(&part.outline.vertices(), &a);
    }
}

#[test]
fn known_symmetries_and_plan_lengths() {
    assert!((example("square").squeeze.symmetry.to_degrees() - 90.0).abs() < 1e-9);
    assert!((example("hexagon").squeeze.symmetry.to_degrees() - 60.0).abs() < 1e-9);
    assert!((example("hexagon").diameter.symmetry.to_degrees() - 60.0).abs() < 1e-9);
    let rect = example("rectangle");
    assert!((rect.squeeze.symmetry.to_degrees() - 180.0).abs() < 1e-9);
    assert_eq!(rect.plan(PlanKind::Squeeze).unwrap().actions.len(), 2);
    // The star's d repeats every 36° (five-fold symmetry and period 180°); its radius
    // about the center every 72°.
    let star = example("star");
    assert!((star.squeeze.symmetry.to_degrees() - 36.0).abs() < 1e-9);
    assert!((star.push_grasp.symmetry.to_degrees() - 72.0).abs() < 1e-9);
}

#[test]
fn l_shape_center_of_mass_is_the_region_s_not_the_hull_s() {
    let a = example("lshape");
    assert!((a.center_of_mass.x - 1.5).abs() < 1e-14);
    assert!((a.center_of_mass.y - 1.0).abs() < 1e-14);
    let hull_c = centroid(&a.hull.vertices);
    assert!((hull_c - a.center_of_mass).hypot() > 0.1);
}

#[test]
fn nearly_collinear_vertices_do_not_flip_the_hull() {
    // A vertex 1e-300 off the line, on either side: exact predicates keep it in or out.
    for off in [1e-300, -1e-300, 0.0] {
        let pts = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, off),
            Point::new(2.0, 0.0),
            Point::new(2.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        let p = part(&pts).unwrap();
        let a = analyze(&p).unwrap();
        let expect = if off < 0.0 { 5 } else { 4 };
        assert_eq!(a.hull.len(), expect, "offset {off}");
        check_against_oracle(&pts, &a);
    }
}

#[test]
fn parallel_edges_give_one_minimum_each() {
    // A parallelogram: both pairs of edges exactly parallel.
    let pts = vec![
        Point::new(0.0, 0.0),
        Point::new(4.0, 0.0),
        Point::new(5.0, 2.0),
        Point::new(1.0, 2.0),
    ];
    let a = analyze(&part(&pts).unwrap()).unwrap();
    let mins: Vec<_> = a
        .diameter
        .extrema
        .iter()
        .filter(|e| e.kind == graspfn::extrema::Kind::Min)
        .collect();
    assert_eq!(mins.len(), 2);
    assert!(mins
        .iter()
        .all(|m| m.contact.kind == graspfn::extrema::ContactKind::ArcArc));
    check_against_oracle(&pts, &a);
}

/// Rounding must not choose the plan. A grid polygon whose squeeze function has two
/// steps of one width (the widest step is a tie), and a triangle whose last squeeze
/// action falls a rounding error below 180°: their copies scaled by 10⁻³ must get the
/// same actions, printed the same way. (Found by 1500 proptest cases, seed 11: the
/// copies' plans were 90° apart, and 180.00° against 0.00°.)
#[test]
fn rounding_does_not_choose_the_plan() {
    for (family, n, seed) in [(2, 39, 4412816117968322331), (1, 3, 5183930735065811698)] {
        let pts = random_polygon(family, n, seed);
        let a = analyze(&part(&pts).expect("valid")).expect("analysis");
        let scaled: Vec<Point> = pts
            .iter()
            .map(|p| Point::new(p.x * 1e-3, p.y * 1e-3))
            .collect();
        let b = analyze(&part(&scaled).expect("valid")).expect("analysis");
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let (p, q) = (a.plan(kind).unwrap(), b.plan(kind).unwrap());
            assert_eq!(p.actions.len(), q.actions.len());
            for (x, y) in p.actions.iter().zip(&q.actions) {
                assert!((x - y).abs() <= 1e-9, "{kind:?}: {x} vs {y}");
            }
        }
    }
}
