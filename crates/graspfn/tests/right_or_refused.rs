//! Right or refused (issue 11): the parts that gave wrong answers with `verified: yes`,
//! each checked against an oracle written here (the tests' own curve evaluation and
//! support function, an exact rational oracle for polygons, a simulation of the plans),
//! and the property tests of the issue: parts far from the origin and at every scale,
//! thin parts, weights, circles of Bézier arcs, ramps.

mod common;

use common::curves::{polyline_centroid, BruteCurves, TCurve, TPart};
use common::exact::{Exact, XExt};
use common::{angle_dist, simulate, spread, ORuns, Rng};
use graspfn::curve::Arc;
use graspfn::extrema::Kind;
use graspfn::geom::{Point, Vec2};
use graspfn::part::LoopInput;
use graspfn::read::json::parse_part;
use graspfn::{analyze, Analysis, Extrema, Part, PlanKind};
use proptest::prelude::*;
use std::collections::HashSet;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

const DEG: f64 = PI / 180.0;

fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The tests' own curves of a part's outline (evaluated by the tests' de Casteljau).
/// graspfn's center of mass, after checking it against the shoelace centroid of a dense
/// polyline of the boundary (4000 points per arc: off by about 1e-8 of the size), so that
/// the brute-force radius function is about a center found independently.
fn checked_center(part: &Part, a: &Analysis, what: &str) -> Point {
    assert!(
        part.holes.is_empty() && part.center_of_mass.is_none(),
        "{what}"
    );
    let pts = TPart {
        curves: curves_of(part),
    }
    .polyline(4000);
    let c = polyline_centroid(&pts);
    let (lo, hi) = pts.iter().fold((pts[0], pts[0]), |(lo, hi), p| {
        (
            Point::new(lo.x.min(p.x), lo.y.min(p.y)),
            Point::new(hi.x.max(p.x), hi.y.max(p.y)),
        )
    });
    let size = (hi - lo).hypot();
    assert!(
        (a.center_of_mass - c).hypot() < 1e-6 * size,
        "{what}: center of mass {:?}, the dense polyline's {c:?}",
        a.center_of_mass
    );
    a.center_of_mass
}

fn curves_of(part: &Part) -> Vec<TCurve> {
    part.outline
        .arcs
        .iter()
        .map(|a| match a {
            Arc::Segment { from, to } => TCurve::Seg(*from, *to),
            Arc::Bezier(b) => TCurve::Bez(
                b.ctrl
                    .iter()
                    .map(|c| Point::new(c[0] / c[2], c[1] / c[2]))
                    .collect(),
                b.ctrl.iter().map(|c| c[2]).collect(),
            ),
            Arc::Circular(c) => TCurve::Circle(c.center, c.radius, c.start, c.sweep),
        })
        .collect()
}

/// The oracle's extrema of `d` (or `r`) against graspfn's: the same count, kinds and
/// angles to `tol` radians.
fn same_extrema(ours: &Extrema, oracle: &[(f64, bool)], tol: f64, what: &str) {
    assert_eq!(
        ours.extrema.len(),
        oracle.len(),
        "{what}: {:?} vs {:?}",
        ours.extrema
            .iter()
            .map(|e| (e.angle / DEG, e.kind))
            .collect::<Vec<_>>(),
        oracle
            .iter()
            .map(|(a, m)| (a / DEG, *m))
            .collect::<Vec<_>>()
    );
    for &(t, is_max) in oracle {
        let e = ours
            .extrema
            .iter()
            .min_by(|a, b| {
                angle_dist(a.angle, t, ours.period).total_cmp(&angle_dist(b.angle, t, ours.period))
            })
            .expect("extrema");
        assert!(
            angle_dist(e.angle, t, ours.period) <= tol,
            "{what}: oracle's extremum at {}° is graspfn's at {}°",
            t / DEG,
            e.angle / DEG
        );
        assert_eq!(e.kind == Kind::Max, is_max, "{what}: kind at {}°", t / DEG);
    }
}

/// Both plans through the independent check, simulated again with the oracle's runs.
fn plans_orient(part: &Part, a: &Analysis, d: &ORuns, r: &ORuns, what: &str) {
    let checked = graspfn::verify::check(part, a).expect("the independent check agrees");
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let plan = checked
            .plan(kind)
            .unwrap_or_else(|e| panic!("{what}: {kind:?}: {e}"));
        assert!(plan.verified, "{what}: {kind:?} not verified");
        let push = (kind == PlanKind::PushGrasp).then_some(r);
        let finals = simulate(d, push, &plan.actions, 5000);
        assert!(
            spread(&finals, plan.symmetry) < 1e-7,
            "{what}: the {kind:?} plan leaves a spread of {}°",
            spread(&finals, plan.symmetry) / DEG
        );
    }
}

/// Runs of the slope from the oracle: signs on a grid, each change refined by
/// bisection; slopes within `flat` of zero are a ramp.
fn oracle_runs(o: &BruteCurves, radius: bool, steps: usize, flat: f64) -> ORuns {
    let period = if radius { TAU } else { PI };
    let sign = |t: f64| {
        let s = o.slope(radius, t);
        if s > flat {
            1i8
        } else if s < -flat {
            -1
        } else {
            0
        }
    };
    let h = period / steps as f64;
    let mut runs: Vec<(f64, i8)> = Vec::new();
    let mut prev = sign(0.0);
    runs.push((0.0, prev));
    for i in 1..=steps {
        let t = i as f64 * h;
        let cur = sign(t);
        if cur != prev {
            let (mut a, mut b) = (t - h, t);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if sign(m) == prev {
                    a = m;
                } else {
                    b = m;
                }
            }
            if i < steps {
                runs.push((0.5 * (a + b), cur));
            }
            prev = cur;
        }
    }
    // A zero run narrower than the grid is a root that a grid point hit (a maximum at
    // exactly 45°, say), not a ramp.
    let mut k = 0;
    while k < runs.len() {
        let end = runs.get(k + 1).map_or(period, |r| r.0);
        if runs[k].1 == 0 && end - runs[k].0 < h && k + 1 < runs.len() {
            let mid = 0.5 * (runs[k].0 + end);
            runs.remove(k);
            runs[k].0 = mid;
            if k > 0 && runs[k - 1].1 == runs[k].1 {
                runs.remove(k);
            }
            continue;
        }
        k += 1;
    }
    if runs.len() > 1 && runs[0].1 == runs[runs.len() - 1].1 {
        runs.remove(0);
    }
    ORuns { period, runs }
}

#[test]
fn a_kink_with_doubled_control_points_keeps_the_hull_on_the_part() {
    // The issue's part: two Béziers meeting at a kink, each with a control point on the
    // shared end. graspfn put (0, 0) in its hull and a maximum of 162.79 there.
    let part = parse_part(
        r#"{"name":"kink","boundary":[{"type":"bezier","points":[[100,100],[105,100],[110,105],[110,105]]},
         {"type":"bezier","points":[[110,105],[110,105],[115,111],[120,110]]},
         {"type":"segment","from":[120,110],"to":[120,100]},{"type":"segment","from":[120,100],"to":[100,100]}]}"#,
    )
    .expect("the part reads");
    let a = analyze(&part).expect("analysis");
    for v in &a.hull.vertices {
        assert!(
            v.x >= 100.0 - 1e-9 && v.x <= 120.0 + 1e-9 && v.y >= 100.0 - 1e-9 && v.y <= 111.0,
            "hull vertex {v:?} is off the part"
        );
    }
    let o = BruteCurves::new(curves_of(&part), checked_center(&part, &a, "kink"), 400);
    same_extrema(&a.diameter, &o.extrema(false, 20_000), 1e-7, "kink d");
    same_extrema(&a.radius, &o.extrema(true, 40_000), 1e-7, "kink r");
    let max = a
        .diameter
        .extrema
        .iter()
        .map(|e| e.value)
        .fold(0.0, f64::max);
    assert!((max - 500f64.sqrt()).abs() < 1e-9, "largest diameter {max}");
    let d = oracle_runs(&o, false, 20_000, 1e-12);
    let r = oracle_runs(&o, true, 40_000, 1e-12);
    plans_orient(&part, &a, &d, &r, "kink");
}

#[test]
fn icons_whose_kinks_and_arc_pairs_were_wrong() {
    // Li-Ning: smallest diameter 4.7272 at 0.45°, largest 22.803 (graspfn said 8.55 at
    // 26.44° and 26.83 to (0, 0)). Game Science: largest 27.1184 at 118.80° (graspfn said
    // 26.3073 at 133.50°, a chord not along the jaw normal).
    for (file, min, max) in [
        ("lining.svg", Some((4.7272, 0.45)), (22.803, None)),
        ("gamescience.svg", None, (27.1184, Some(118.80))),
    ] {
        let loaded = graspfn::read::read_file_with(
            &data(&format!("icons/{file}")),
            &graspfn::read::ReadOptions::default(),
        )
        .expect("the icon reads");
        let part = loaded.part;
        let a = analyze(&part).expect("analysis");
        let smallest = a
            .diameter
            .extrema
            .iter()
            .min_by(|x, y| x.value.total_cmp(&y.value))
            .unwrap();
        let largest = a
            .diameter
            .extrema
            .iter()
            .max_by(|x, y| x.value.total_cmp(&y.value))
            .unwrap();
        if let Some((v, t)) = min {
            assert!(
                (smallest.value - v).abs() < 1e-4,
                "{file}: {}",
                smallest.value
            );
            assert!(
                (smallest.angle / DEG - t).abs() < 5e-3,
                "{file}: {}",
                smallest.angle / DEG
            );
        }
        assert!(
            (largest.value - max.0).abs() < 1e-3,
            "{file}: {}",
            largest.value
        );
        if let Some(t) = max.1 {
            assert!(
                (largest.angle / DEG - t).abs() < 5e-3,
                "{file}: {}",
                largest.angle / DEG
            );
        }
        // Every contact chord of an extremum is along the jaw normal.
        for e in &a.diameter.extrema {
            if e.contact.points.len() == 2
                && e.contact.kind != graspfn::extrema::ContactKind::ArcArc
            {
                continue;
            }
            let v = e.contact.points[1] - e.contact.points[0];
            let n = Vec2::new(-e.angle.sin(), e.angle.cos());
            assert!(
                v.cross(n).abs() < 1e-7 * v.hypot(),
                "{file}: chord off the normal at {}°",
                e.angle / DEG
            );
        }
        let o = BruteCurves::new(curves_of(&part), checked_center(&part, &a, file), 200);
        same_extrema(&a.diameter, &o.extrema(false, 40_000), 1e-7, file);
        graspfn::verify::check(&part, &a).expect("the independent check agrees");
    }
}

/// A circle of `n` cubic Bézier arcs (`n` a multiple of 8) built exactly mirror-symmetric:
/// the arcs of the first octant are computed, the others are exact reflections (x ↔ y,
/// sign changes), so its diameter function is exactly symmetric about 0°, 45°, 90°, 135°.
fn exact_circle(n: usize) -> Part {
    let k = n / 8;
    let mut octant: Vec<[Point; 4]> = Vec::new();
    for i in 0..k {
        let (a0, a1) = (TAU * i as f64 / n as f64, TAU * (i + 1) as f64 / n as f64);
        let h = 4.0 / 3.0 * ((a1 - a0) / 4.0).tan();
        let p0 = Point::new(a0.cos(), a0.sin());
        let p3 = Point::new(a1.cos(), a1.sin());
        let t0 = Vec2::new(-a0.sin(), a0.cos());
        let t1 = Vec2::new(-a1.sin(), a1.cos());
        octant.push([p0, p0 + h * t0, p3 - h * t1, p3]);
    }
    // The octant's end is (√½, √½): make it exactly symmetric under x ↔ y.
    let last = octant.last_mut().unwrap();
    let s = std::f64::consts::FRAC_1_SQRT_2;
    last[3] = Point::new(s, s);
    let swap = |p: Point| Point::new(p.y, p.x);
    let mut quarter: Vec<[Point; 4]> = octant.clone();
    for arc in octant.iter().rev() {
        quarter.push([swap(arc[3]), swap(arc[2]), swap(arc[1]), swap(arc[0])]);
    }
    let rot = |p: Point, q: usize| match q {
        0 => p,
        1 => Point::new(-p.y, p.x),
        2 => Point::new(-p.x, -p.y),
        _ => Point::new(p.y, -p.x),
    };
    let arcs: Vec<Arc> = (0..4)
        .flat_map(|q| {
            quarter.iter().map(move |a| {
                Arc::Bezier(graspfn::curve::RationalBezier::from_points(
                    &a.map(|p| rot(p, q)),
                ))
            })
        })
        .collect();
    Part::new("circle", None, LoopInput::Arcs(arcs), vec![], None).expect("a circle")
}

#[test]
fn circles_of_cubic_beziers_have_the_extrema_their_symmetry_forces() {
    // The usual 4-arc circle: d has extrema at exactly 0°, 45°, 90°, 135° (mirror
    // symmetry), maxima at 19.4385539° and 70.5614461° (40 digits: the issue), symmetry
    // 90°. graspfn said 45.3415°, 19.757°, 70.5965°.
    let k = 0.5522847498;
    let four = parse_part(&format!(
        r#"{{"boundary": [{{"type":"bezier","points":[[1,0],[1,{k}],[{k},1],[0,1]]}},
          {{"type":"bezier","points":[[0,1],[-{k},1],[-1,{k}],[-1,0]]}},
          {{"type":"bezier","points":[[-1,0],[-1,-{k}],[-{k},-1],[0,-1]]}},
          {{"type":"bezier","points":[[0,-1],[{k},-1],[1,-{k}],[1,0]]}}]}}"#
    ))
    .unwrap();
    let a = analyze(&four).expect("analysis");
    let want = [
        0.0,
        19.4385539,
        45.0,
        70.5614461,
        90.0,
        109.4385539,
        135.0,
        160.5614461,
    ];
    assert_eq!(a.diameter.extrema.len(), 8);
    for (e, w) in a.diameter.extrema.iter().zip(want) {
        assert!(
            angle_dist(e.angle, w * DEG, PI) < 1e-7 * DEG,
            "{} vs {w}",
            e.angle / DEG
        );
    }
    assert!((a.diameter.symmetry / DEG - 90.0).abs() < 1e-9);
    graspfn::verify::check(&four, &a).expect("the independent check agrees");

    for n in [8usize, 16, 32, 64] {
        let part = exact_circle(n);
        let a = analyze(&part).unwrap_or_else(|e| panic!("{n} arcs: {e}"));
        for axis in [0.0, 45.0, 90.0, 135.0] {
            assert!(
                a.diameter
                    .extrema
                    .iter()
                    .any(|e| angle_dist(e.angle, axis * DEG, PI) < 1e-9),
                "{n} arcs: no extremum at {axis}° among {:?}",
                a.diameter
                    .extrema
                    .iter()
                    .map(|e| e.angle / DEG)
                    .collect::<Vec<_>>()
            );
        }
        // Mirror images of every extremum about the 45° axis.
        for e in &a.diameter.extrema {
            let m = FRAC_PI_2 - e.angle;
            assert!(
                a.diameter
                    .extrema
                    .iter()
                    .any(|f| f.kind == e.kind && angle_dist(f.angle, m, PI) < 1e-9),
                "{n} arcs: the mirror of {}° is missing",
                e.angle / DEG
            );
        }
        let t = a.diameter.symmetry / DEG;
        assert!(
            (90.0 / t - (90.0 / t).round()).abs() < 1e-9,
            "{n} arcs: symmetry {t}°"
        );
        if n <= 32 {
            // Rounded rotations repeat to far below the symmetry tolerance here.
            assert!(
                (t - 360.0 / n as f64).abs() < 1e-9,
                "{n} arcs: symmetry {t}°"
            );
        }
        graspfn::verify::check(&part, &a).unwrap_or_else(|e| panic!("{n} arcs: {e}"));
    }
}

#[test]
fn the_eight_arc_circle_push_grasp_plan_survives_errors_within_its_margin() {
    // Its plan failed at 0.9 of its own margin.
    let part = exact_circle(8);
    let a = analyze(&part).expect("analysis");
    let checked = graspfn::verify::check(&part, &a).expect("the check agrees");
    let plan = checked.plan(PlanKind::PushGrasp).expect("a plan");
    assert!(plan.verified);
    let o = BruteCurves::new(curves_of(&part), checked_center(&part, &a, "circle"), 400);
    let d = oracle_runs(&o, false, 40_000, 1e-13);
    let r = oracle_runs(&o, true, 80_000, 1e-13);
    for sign in [1.0, -1.0] {
        let actions: Vec<f64> = plan
            .actions
            .iter()
            .enumerate()
            .map(|(i, x)| x + sign * if i % 2 == 0 { 0.9 } else { -0.9 } * plan.margin.min(0.3))
            .collect();
        let finals = simulate(&d, Some(&r), &actions, 4000);
        assert!(
            spread(&finals, plan.symmetry) < 1e-7,
            "spread {}",
            spread(&finals, plan.symmetry)
        );
    }
}

#[test]
fn rational_arcs_with_large_weights_have_their_true_center_of_mass() {
    // (0,0), (1,2), (2,0) with weights 1, w, 1, closed by the segment back: the center of
    // mass lies on x = 1 (mirror symmetry), y by 30-digit quadrature (mpmath: 1000 gives
    // 0.666658532050287725662847950577, 9000 gives 0.666_666_530_071_962_8).
    for (w, y) in [
        (1000.0, 0.666_658_532_050_287_7),
        (8000.0, 0.666_666_496_242_801_8),
        (9000.0, 0.666_666_530_071_962_8),
        (1e6, 0.666_666_666_649_321_8),
    ] {
        let part = parse_part(&format!(
            r#"{{"boundary":[{{"type":"bezier","points":[[0,0],[1,2],[2,0]],"weights":[1,{w},1]}},
              {{"type":"segment","from":[2,0],"to":[0,0]}}]}}"#
        ))
        .unwrap();
        let a = analyze(&part).expect("analysis");
        assert!(
            (a.center_of_mass.x - 1.0).abs() < 1e-12,
            "w {w}: {:?}",
            a.center_of_mass
        );
        assert!(
            (a.center_of_mass.y - y).abs() < 1e-12,
            "w {w}: {:?}",
            a.center_of_mass
        );
    }
}

fn polygon(pts: &[Point]) -> Option<Part> {
    Part::new("p", None, LoopInput::Polygon(pts.to_vec()), vec![], None).ok()
}

fn ngon(n: usize, c: Point) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let a = 0.3 + TAU * i as f64 / n as f64;
            Point::new(c.x + a.cos(), c.y + a.sin())
        })
        .collect()
}

/// graspfn's extrema against the exact oracle's: count, kinds, angles to `tol`.
fn same_as_exact(ours: &Extrema, exact: &[XExt], tol: f64, what: &str) {
    let oracle: Vec<(f64, bool)> = exact.iter().map(|x| (x.angle, x.max)).collect();
    same_extrema(ours, &oracle, tol, what);
}

#[test]
fn polygons_far_from_the_origin_have_the_extrema_and_plans_of_their_numbers() {
    // A unit heptagon at (1e9, 1e9): extrema off by 1e-5°, a 7-action plan leaving a 129°
    // spread. A pentagon at 1e7: a plan that oriented it only up to 36° while claiming
    // 180°.
    for (n, at) in [(7usize, 1e9), (5, 1e7), (7, 0.0)] {
        let pts = ngon(n, Point::new(at, at));
        let part = polygon(&pts).expect("a valid polygon");
        let a = analyze(&part).expect("analysis");
        let exact = Exact::new(&pts);
        same_as_exact(
            &a.diameter,
            &exact.diameter(),
            1e-7 * DEG,
            &format!("{n}-gon at {at}: d"),
        );
        // The plans, simulated with the exact oracle's functions.
        let runs = |x: &[XExt], period: f64| ORuns {
            period,
            runs: x
                .iter()
                .map(|e| (e.angle, if e.max { -1 } else { 1 }))
                .collect(),
        };
        let d = runs(&exact.diameter(), PI);
        let r = runs(&exact.radius(), TAU);
        same_as_exact(
            &a.radius,
            &exact.radius(),
            1e-7 * DEG,
            &format!("{n}-gon at {at}: r"),
        );
        plans_orient(&part, &a, &d, &r, &format!("{n}-gon at {at}"));
    }
}

#[test]
fn thin_rectangles_are_analysed_and_planned() {
    // A 1e6 × 2e-3 and a 1 × 1e-9 rectangle: "center_of_mass … is not inside the hull",
    // though it is their exact center; even the squeeze plan was refused.
    for (w, h) in [(1e6, 2e-3), (1.0, 1e-9)] {
        let pts = [
            Point::new(0.0, 0.0),
            Point::new(w, 0.0),
            Point::new(w, h),
            Point::new(0.0, h),
        ];
        let part = polygon(&pts).expect("a valid rectangle");
        let a = analyze(&part).unwrap_or_else(|e| panic!("{w} × {h}: {e}"));
        assert!((a.center_of_mass.x - w / 2.0).abs() <= 1e-12 * w);
        assert!((a.center_of_mass.y - h / 2.0).abs() <= 1e-12 * h);
        let exact = Exact::new(&pts);
        same_as_exact(&a.diameter, &exact.diameter(), 1e-7 * DEG, "thin d");
        let checked = graspfn::verify::check(&part, &a).expect("the check agrees");
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            assert!(checked.plan(kind).expect("a plan").verified);
        }
    }
}

/// Parts with ramps, as the issue lists them.
fn ramp_parts() -> Vec<(&'static str, String)> {
    let sector = |deg: f64| {
        let (c, s) = (deg.to_radians().cos(), deg.to_radians().sin());
        format!(
            r#"{{"boundary":[{{"type":"segment","from":[0,0],"to":[1,0]}},
              {{"type":"circular_arc","center":[0,0],"radius":1,"start_deg":0,"end_deg":{deg}}},
              {{"type":"segment","from":[{c},{s}],"to":[0,0]}}]}}"#
        )
    };
    let a0 = (-0.5f64).asin().to_degrees();
    let x = a0.to_radians().cos();
    let (c120, s120) = (120f64.to_radians().cos(), 120f64.to_radians().sin());
    vec![
        ("quarter disc", sector(90.0)),
        ("sector 60", sector(60.0)),
        ("sector 100", sector(100.0)),
        ("sector 270", sector(270.0)),
        (
            "disc with a flat cut",
            format!(
                r#"{{"boundary":[{{"type":"circular_arc","center":[0,0],"radius":1,"start_deg":{a0},"end_deg":{}}},
                  {{"type":"segment","from":[{},-0.5],"to":[{x},-0.5]}}]}}"#,
                180.0 - a0,
                -x
            ),
        ),
        (
            "two concentric arcs",
            format!(
                r#"{{"boundary":[{{"type":"circular_arc","center":[0,0],"radius":2,"start_deg":0,"end_deg":120}},
                  {{"type":"segment","from":[{},{}],"to":[{c120},{s120}]}},
                  {{"type":"circular_arc","center":[0,0],"radius":1,"start_deg":120,"end_deg":0}},
                  {{"type":"segment","from":[1,0],"to":[2,0]}}]}}"#,
                2.0 * c120,
                2.0 * s120
            ),
        ),
    ]
}

/// The length of the shortest plan a brute-force search finds with actions on a grid of
/// `step` (radians), up to `limit` actions: breadth first over the images of the whole
/// circle (intervals of the lifted function `f`), or `None` past the limit. A plan's last
/// image must be one orientation up to 1e-9 rad.
fn shortest_plan(f: &ORuns, period: f64, step: f64, limit: usize, t: f64) -> Option<usize> {
    // Every interval is closed (its ends are orientations a part can have), and a plan
    // must work with a little room: each input is widened by 1e-6 rad on both sides.
    let image = |lo: f64, hi: f64| (f.descend(lo - 1e-6), f.descend(hi + 1e-6));
    // The first action meets the whole circle: its image from the largest gap.
    let mut first = (0.0, 0.0);
    let mut best_w = f64::INFINITY;
    // (The whole circle [a, a + T) is half open: a and a + T are one orientation.)
    for k in 0..3600 {
        let a = period * k as f64 / 3600.0;
        let (lo, hi) = (f.descend(a), f.descend(a + t - 1e-12));
        if hi - lo < best_w {
            best_w = hi - lo;
            first = (lo, hi);
        }
    }
    let mut frontier = vec![first];
    let key = |iv: (f64, f64)| {
        (
            (iv.0.rem_euclid(t) * 1e9) as i64,
            ((iv.1 - iv.0) * 1e9) as i64,
        )
    };
    let mut seen: HashSet<(i64, i64)> = HashSet::new();
    for depth in 1..=limit {
        if frontier.iter().any(|iv| iv.1 - iv.0 < 1e-9) {
            return Some(depth);
        }
        let mut next = Vec::new();
        for &(lo, hi) in &frontier {
            let shifts = (period / step).round() as usize;
            for s in 0..shifts {
                let sh = s as f64 * step;
                if hi - lo >= t {
                    continue;
                }
                let iv = image(lo + sh, hi + sh);
                if seen.insert(key(iv)) {
                    next.push(iv);
                }
            }
        }
        frontier = next;
    }
    None
}

#[test]
fn parts_with_ramps_get_their_shortest_plans() {
    // All refused with "no plan" (intervals ended only at piece boundaries); the quarter
    // disc is oriented by 0°, 43°, 86°, 96°.
    for (name, json) in ramp_parts() {
        let part = parse_part(&json).unwrap_or_else(|e| panic!("{name}: {e}"));
        let a = analyze(&part).unwrap_or_else(|e| panic!("{name}: {e}"));
        let o = BruteCurves::new(curves_of(&part), checked_center(&part, &a, name), 400);
        // Slopes on a ramp are rounding, 1e-16 of the size; a wider band would be a false
        // ramp around every simple root.
        let d = oracle_runs(&o, false, 20_000, 1e-13);
        let r = oracle_runs(&o, true, 40_000, 1e-13);
        plans_orient(&part, &a, &d, &r, name);
        let plan = a.plan(PlanKind::Squeeze).expect("a plan");
        if name == "quarter disc" {
            assert_eq!(plan.actions.len(), 4, "{:?}", plan.actions);
        }
        // The shortest squeeze plan among actions on a 0.5° grid, each input with 1e-6 rad
        // of room, is as long as graspfn's: none shorter (the search returns the first
        // length that works), and one as short (the search can fail).
        let shortest = shortest_plan(&d, PI, 0.5 * DEG, plan.actions.len(), plan.symmetry);
        assert_eq!(shortest, Some(plan.actions.len()), "{name}");
    }
}

#[test]
fn edge_cases_are_answered_or_refused_clearly() {
    // A 720° arc was accepted as a disc.
    let e = parse_part(
        r#"{"boundary":[{"type":"circular_arc","center":[0,0],"radius":1,"start_deg":0,"end_deg":720}]}"#,
    )
    .unwrap_err();
    assert!(e.to_string().contains("more than a whole turn"), "{e}");
    // 360° to 0° is a whole circle, not "start_deg = end_deg".
    let disc = parse_part(
        r#"{"boundary":[{"type":"circular_arc","center":[0,0],"radius":1,"start_deg":360,"end_deg":0}]}"#,
    )
    .expect("a whole circle");
    let a = analyze(&disc).expect("analysis");
    assert!((a.area - PI).abs() < 1e-12);
    // A ramp over a whole period is one piece from 0.
    assert_eq!(a.squeeze.pieces.len(), 1);
    assert_eq!(
        (a.squeeze.pieces[0].from, a.squeeze.pieces[0].to),
        (0.0, PI)
    );
    // Triangles of 1e-120 and 1e-300 (a false "not inside", and "collinear"): the same
    // extrema as the unit triangle's.
    let unit = [
        Point::new(0.0, 0.0),
        Point::new(3.0, 0.0),
        Point::new(1.0, 2.0),
    ];
    let ua = analyze(&polygon(&unit).unwrap()).unwrap();
    for s in [1e-120, 1e-300, 1e11] {
        let pts: Vec<Point> = unit.iter().map(|p| Point::new(p.x * s, p.y * s)).collect();
        let part = polygon(&pts).unwrap_or_else(|| panic!("scale {s}: refused"));
        let a = analyze(&part).unwrap_or_else(|e| panic!("scale {s}: {e}"));
        assert_eq!(a.diameter.extrema.len(), ua.diameter.extrema.len());
        for (x, y) in a.diameter.extrema.iter().zip(&ua.diameter.extrema) {
            assert!(angle_dist(x.angle, y.angle, PI) < 1e-12, "scale {s}");
            assert!((x.value / s - y.value).abs() < 1e-12 * y.value, "scale {s}");
        }
        // The perimeter too (measured in the file's frame, 1e-300's lengths underflowed
        // to zero).
        let p = ua.perimeter();
        assert!(
            (a.perimeter() / s - p).abs() < 1e-12 * p,
            "scale {s}: {}",
            a.perimeter()
        );
        graspfn::verify::check(&part, &a).unwrap_or_else(|e| panic!("scale {s}: {e}"));
    }
    // A half disc of radius 1e-300: its perimeter (π + 2)·r, not 0.
    for r in [1e-300, 1e-200, 1.0] {
        let text = format!(
            r#"{{"boundary": [{{"type": "circular_arc", "center": [0, 0], "radius": {r:e}, "start_deg": 0, "end_deg": 180}}, {{"type": "segment", "from": [{m:e}, 0], "to": [{r:e}, 0]}}]}}"#,
            m = -r
        );
        let a = analyze(&parse_part(&text).unwrap()).unwrap();
        let want = (PI + 2.0) * r;
        assert!(
            (a.perimeter() - want).abs() < 1e-12 * want,
            "r {r}: {}",
            a.perimeter()
        );
    }
}

#[test]
fn the_independent_check_refuses_a_wrong_extremum_and_a_wrong_plan() {
    let pts = common::random_polygon(0, 9, 17);
    let part = polygon(&pts).unwrap();
    let a = analyze(&part).unwrap();
    // An extremum moved by a degree: the slope beside it has the wrong sign.
    let mut wrong = a.clone();
    wrong.diameter.extrema[1].angle += DEG;
    assert!(graspfn::verify::check(&part, &wrong).is_err());
    // A value off by 1e-6 of the size.
    let mut wrong = a.clone();
    wrong.radius.extrema[0].value += 2e-6;
    assert!(graspfn::verify::check(&part, &wrong).is_err());
    // A plan with an action turned by 30°: its simulation leaves the part spread.
    let checked = graspfn::verify::check(&part, &a).unwrap();
    let mut plan = checked.plan(PlanKind::PushGrasp).unwrap();
    assert!(plan.actions.len() > 1);
    plan.actions[1] += 30.0 * DEG;
    assert!(graspfn::verify::check_plan(&a, &plan).is_err());
    // A symmetry the part does not have: the plan would pass a simulation that reads the
    // final orientations modulo it. Refused by the check of the rest maps' symmetry, not
    // by the simulation.
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let mut plan = checked.plan(kind).unwrap();
        for t in [
            plan.symmetry / 2.0,
            plan.symmetry / 3.0,
            0.7 * plan.symmetry,
        ] {
            plan.symmetry = t;
            let e = graspfn::verify::check_plan(&a, &plan).unwrap_err();
            assert!(e.to_string().contains("plan claims"), "{e}");
        }
    }
    // The heptagon's real symmetry passes, and a seventh of it does not.
    let hept: Vec<Point> = (0..7)
        .map(|i| {
            let t = TAU * i as f64 / 7.0;
            Point::new(3.0 + t.cos(), -2.0 + t.sin())
        })
        .collect();
    let part = polygon(&hept).unwrap();
    let a = analyze(&part).unwrap();
    let checked = graspfn::verify::check(&part, &a).unwrap();
    let mut plan = checked.plan(PlanKind::PushGrasp).unwrap();
    assert!(
        (plan.symmetry - TAU / 7.0).abs() < 1e-9,
        "{}",
        plan.symmetry
    );
    graspfn::verify::check_plan(&a, &plan).unwrap();
    plan.symmetry /= 7.0;
    assert!(graspfn::verify::check_plan(&a, &plan).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(
        std::env::var("GRASPFN_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(24)
    ))]

    /// Translated by up to 1e9 and scaled by 1e-100 to 1e2 (in doubles, so the part is
    /// the rounded one; coordinates stay within the limit of ±1e12): the extrema of the numbers given, to 1e-7°, against the exact
    /// rational oracle.
    #[test]
    fn translated_and_scaled_polygons_match_the_exact_oracle(
        family in 0u8..2, n in 3usize..16, seed in any::<u64>(),
        shift in prop_oneof![Just(0.0), Just(1e3), Just(1e6), Just(1e9)],
        scale_exp in -100i32..3,
    ) {
        let base = common::random_polygon(family, n, seed);
        let s = 10f64.powi(scale_exp);
        let pts: Vec<Point> = base
            .iter()
            .map(|p| Point::new(p.x * s + shift * s, p.y * s - 0.7 * shift * s))
            .collect();
        let Some(part) = polygon(&pts) else {
            return Err(TestCaseError::reject("rounding made it invalid"));
        };
        let a = analyze(&part).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let exact = Exact::new(&pts);
        same_as_exact(&a.diameter, &exact.diameter(), 1e-7 * DEG, "d");
        same_as_exact(&a.radius, &exact.radius(), 1e-7 * DEG, "r");
        graspfn::verify::check(&part, &a).map_err(|e| TestCaseError::fail(e.to_string()))?;
    }

    /// Convex polygons squeezed to aspect ratios up to 1e9.
    #[test]
    fn thin_polygons_match_the_exact_oracle(n in 3usize..12, seed in any::<u64>(), aspect_exp in 0i32..10) {
        let base = common::random_polygon(0, n, seed);
        let squeeze = 10f64.powi(-aspect_exp);
        let pts: Vec<Point> = base.iter().map(|p| Point::new(p.x, p.y * squeeze)).collect();
        let Some(part) = polygon(&pts) else {
            return Err(TestCaseError::reject("degenerate"));
        };
        let a = analyze(&part).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let exact = Exact::new(&pts);
        same_as_exact(&a.diameter, &exact.diameter(), 1e-7 * DEG, "thin d");
        let checked = graspfn::verify::check(&part, &a).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(checked.plan(PlanKind::Squeeze).map_err(|e| TestCaseError::fail(e.to_string()))?.verified);
    }

    /// Homogeneous control points scaled by one factor (weights 1e-6 to 1e6), or a
    /// rational arc reparametrised by t ↦ λt / (1 − t + λt) (weights times λⁱ): the same
    /// curve, so the same part.
    #[test]
    fn weights_scaled_or_reparametrised_give_the_same_part(
        w_exp in -6i32..7, lambda_exp in -3i32..4, seed in any::<u64>(),
    ) {
        let mut rng = Rng(seed.max(1));
        let mid = 0.2 + 3.0 * rng.next();
        let base = |f: &dyn Fn(usize) -> f64| {
            let ws = [1.0, mid, 1.0];
            let pts = [(0.0, 0.0), (1.0, 1.5 + rng_free(seed)), (2.0, 0.0)];
            let ctrl: Vec<String> = (0..3)
                .map(|i| format!("[{},{}]", pts[i].0, pts[i].1))
                .collect();
            let weights: Vec<String> = (0..3).map(|i| format!("{}", ws[i] * f(i))).collect();
            format!(
                r#"{{"boundary":[{{"type":"bezier","points":[{}],"weights":[{}]}},{{"type":"segment","from":[2,0],"to":[0,0]}}]}}"#,
                ctrl.join(","),
                weights.join(",")
            )
        };
        let plain = analyze(&parse_part(&base(&|_| 1.0)).unwrap()).unwrap();
        let w = 10f64.powi(w_exp);
        let lambda = 2f64.powi(lambda_exp);
        for (what, f) in [
            ("scaled", Box::new(move |_| w) as Box<dyn Fn(usize) -> f64>),
            ("reparametrised", Box::new(move |i| lambda.powi(i as i32))),
        ] {
            let a = analyze(&parse_part(&base(&*f)).unwrap()).unwrap();
            prop_assert!((a.center_of_mass - plain.center_of_mass).hypot() < 1e-12, "{what}: {:?} vs {:?}", a.center_of_mass, plain.center_of_mass);
            prop_assert_eq!(a.diameter.extrema.len(), plain.diameter.extrema.len());
            for (x, y) in a.diameter.extrema.iter().zip(&plain.diameter.extrema) {
                prop_assert!(angle_dist(x.angle, y.angle, PI) < 1e-9, "{}: {} vs {}", what, x.angle, y.angle);
                prop_assert!((x.value - y.value).abs() < 1e-12);
            }
        }
    }
}

/// A second number from a seed, independent of the generator above.
fn rng_free(seed: u64) -> f64 {
    ((seed >> 17) % 1000) as f64 / 1000.0
}
