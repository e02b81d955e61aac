//! Curved parts against the paper's numbers and against a brute-force oracle written
//! here (dense samples of the curves refined by bisection, extrema by bisection on the
//! sign of d'): extrema to 1e-7°, Cauchy's identity, plans simulated from 10 000
//! orientations, mirror images, ramps, and the limit of polygons approaching a circle.

mod common;

use common::curves::{bezier_part, lobes, random_curved_part, BruteCurves, TPart};
use common::{angle_dist, simulate, spread, ORuns};
use graspfn::extrema::Kind;
use graspfn::geom::{Point, Vec2};
use graspfn::read::json::parse_part;
use graspfn::transfer::PieceKind;
use graspfn::{analyze, Analysis, Part, PlanKind};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

const DEG: f64 = PI / 180.0;

fn example(name: &str) -> (Part, Analysis) {
    let path = format!("{}/../../examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let part = graspfn::read::read_file(&path).expect("example reads");
    let a = analyze(&part).expect("example analyses");
    (part, a)
}

/// Newton's method on two equations with a finite-difference Jacobian.
fn newton2(f: impl Fn(f64, f64) -> (f64, f64), mut x: f64, mut y: f64) -> (f64, f64) {
    for _ in 0..60 {
        let (f0, g0) = f(x, y);
        let h = 1e-7;
        let (fx, gx) = f(x + h, y);
        let (fy, gy) = f(x, y + h);
        let (a, b, c, d) = ((fx - f0) / h, (fy - f0) / h, (gx - g0) / h, (gy - g0) / h);
        let det = a * d - b * c;
        let dx = (d * f0 - b * g0) / det;
        let dy = (a * g0 - c * f0) / det;
        x -= dx;
        y -= dy;
        if dx.abs() + dy.abs() < 1e-17 {
            break;
        }
    }
    (x, y)
}

#[test]
fn flint_stone_matches_the_paper() {
    let (_, a) = example("flint");
    // The paper's arcs (§3.3), evaluated here.
    let p = |u: f64| {
        (
            -3.0 * u + 3.0 * u * u + u * u * u,
            9.0 * u + 3.0 * u * u - 2.0 * u * u * u,
        )
    };
    let dp = |u: f64| (-3.0 + 6.0 * u + 3.0 * u * u, 9.0 + 6.0 * u - 6.0 * u * u);
    let q = |v: f64| {
        (
            1.0 + 6.0 * v - 3.0 * v.powi(3),
            10.0 - 6.0 * v - 9.0 * v * v + 5.0 * v.powi(3),
        )
    };
    let dq = |v: f64| (6.0 - 9.0 * v * v, -6.0 - 18.0 * v + 15.0 * v * v);
    let r = |u: f64| (6.0 * u - 3.0 * u * u + u.powi(3), -3.0 * u + 3.0 * u * u);
    let dr = |u: f64| (6.0 - 6.0 * u + 3.0 * u * u, -3.0 + 6.0 * u);
    // Equations (1) for arcs p, q from the paper's solution.
    let (u, v) = newton2(
        |u, v| {
            let (pu, qv, a, b) = (p(u), q(v), dp(u), dq(v));
            let (dx, dy) = (pu.0 - qv.0, pu.1 - qv.1);
            (dx * a.0 + dy * a.1, dx * b.0 + dy * b.1)
        },
        0.2475949490,
        0.7090134540,
    );
    assert!((u - 0.2475949490).abs() < 1e-10 && (v - 0.7090134540).abs() < 1e-10);
    let chord = (q(v).0 - p(u).0, q(v).1 - p(u).1);
    let min_angle = (chord.1.atan2(chord.0) + FRAC_PI_2).rem_euclid(PI);
    let min_value = chord.0.hypot(chord.1);
    // Equation (2) for arc r and vertex R(1, 10).
    let mut w = 0.593;
    for _ in 0..60 {
        let g = |w: f64| {
            let (rw, d) = (r(w), dr(w));
            d.0 * (rw.0 - 1.0) + d.1 * (rw.1 - 10.0)
        };
        let h = 1e-8;
        let step = g(w) / ((g(w + h) - g(w - h)) / (2.0 * h));
        w -= step;
        if step.abs() < 1e-16 {
            break;
        }
    }
    let rc = (1.0 - r(w).0, 10.0 - r(w).1);
    let max_angle = (rc.1.atan2(rc.0) + FRAC_PI_2).rem_euclid(PI);
    let max_value = rc.0.hypot(rc.1);

    let e = &a.diameter.extrema;
    assert_eq!(e.len(), 2, "one maximum and one minimum");
    let mx = e.iter().find(|x| x.kind == Kind::Max).unwrap();
    let mn = e.iter().find(|x| x.kind == Kind::Min).unwrap();
    // The paper: 9.0684730° and 97.4916138°, values 10.8597800 and 4.7692244.
    assert!(
        (mx.angle / DEG - 9.0684730).abs() < 5e-8,
        "{}",
        mx.angle / DEG
    );
    assert!(
        (mn.angle / DEG - 97.4916138).abs() < 5e-8,
        "{}",
        mn.angle / DEG
    );
    assert!((mx.value - 10.8597800).abs() < 5e-8 && (mn.value - 4.7692244).abs() < 5e-8);
    // Our own solution, independently computed, to 1e-9°.
    assert!(angle_dist(mx.angle, max_angle, PI) < 1e-9 * DEG);
    assert!(angle_dist(mn.angle, min_angle, PI) < 1e-9 * DEG);
    assert!((mx.value - max_value).abs() < 1e-12 && (mn.value - min_value).abs() < 1e-12);
    // Contact kinds and parameters on the file's own arcs.
    assert_eq!(mx.contact.kind.name(), "vertex-arc");
    assert_eq!(mn.contact.kind.name(), "arc-arc");
    let pr = mx.contact.params[1].unwrap();
    assert!((pr - w).abs() < 1e-9, "r at {pr}, expected {w}");
    let (pu, pv) = (mn.contact.params[0].unwrap(), mn.contact.params[1].unwrap());
    assert!(
        (pu - u).abs() < 1e-9 && (pv - v).abs() < 1e-9
            || (pu - v).abs() < 1e-9 && (pv - u).abs() < 1e-9,
        "({pu}, {pv}) vs ({u}, {v})"
    );
    // The squeeze function is a single step.
    assert_eq!(a.squeeze.pieces.len(), 1);
    assert!(matches!(a.squeeze.pieces[0].kind, PieceKind::Step { .. }));
    assert_eq!(a.plan(PlanKind::Squeeze).unwrap().actions.len(), 1);
}

#[test]
fn pie_has_two_steps_and_a_forty_degree_ramp_and_a_three_action_plan() {
    let (part, a) = example("pie");
    let ramps = &a.diameter.ramps;
    assert_eq!(ramps.len(), 1);
    assert!((ramps[0].from / DEG - 70.0).abs() < 1e-9 && (ramps[0].to / DEG - 110.0).abs() < 1e-9);
    assert!((ramps[0].value - 1.0).abs() < 1e-12);
    let steps = a
        .squeeze
        .pieces
        .iter()
        .filter(|p| matches!(p.kind, PieceKind::Step { .. }))
        .count();
    let ramp_pieces: Vec<_> = a
        .squeeze
        .pieces
        .iter()
        .filter(|p| matches!(p.kind, PieceKind::Ramp))
        .collect();
    assert_eq!(steps, 2);
    assert_eq!(ramp_pieces.len(), 1);
    assert!((ramp_pieces[0].width() / DEG - 40.0).abs() < 1e-9);
    // The ramp's ends are extrema: maxima (the plateau of d = 1 is its global maximum).
    for end in [70.0, 110.0] {
        assert!(a
            .diameter
            .extrema
            .iter()
            .any(|e| e.kind == Kind::Max && (e.angle / DEG - end).abs() < 1e-9));
    }
    let checked = graspfn::verify::check(&part, &a).expect("the independent check agrees");
    let plan = checked.plan(PlanKind::Squeeze).unwrap();
    assert_eq!(plan.actions.len(), 3, "{:?}", plan.actions);
    assert!(plan.verified);
    // Simulated with the pie's own squeeze function, written here: flush with an edge
    // at ±20°, a ramp on [70°, 110°].
    let runs = ORuns {
        period: PI,
        runs: vec![
            (0.0, -1),
            (20.0 * DEG, 1),
            (70.0 * DEG, 0),
            (110.0 * DEG, -1),
            (160.0 * DEG, 1),
        ],
    };
    let finals = simulate(&runs, None, &plan.actions, 10_000);
    assert!(spread(&finals, PI) < 1e-9);
}

#[test]
fn a_center_of_mass_outside_a_curved_edge_is_refused() {
    // Inside every supporting line at the features' ends, but beyond the arc's middle.
    let (part, _) = example("pie");
    let mut p = part.clone();
    p.center_of_mass = Some(Point::new(1.05, 0.0));
    let e = analyze(&p).unwrap_err();
    assert!(e.to_string().contains("center_of_mass"), "{e}");
    p.center_of_mass = Some(Point::new(0.95, 0.0));
    assert!(analyze(&p).is_ok());
}

#[test]
fn constant_width_parts_have_ramps_everywhere_and_no_plan() {
    for name in ["disc", "reuleaux"] {
        let (_, a) = example(name);
        assert!(a.diameter.extrema.is_empty(), "{name}");
        assert_eq!(a.diameter.ramps.len(), 1);
        assert!((a.diameter.ramps[0].to - a.diameter.ramps[0].from - PI).abs() < 1e-12);
        assert!(a.squeeze.is_identity());
        assert!(
            a.plan(PlanKind::Squeeze).is_err(),
            "{name} has no squeeze plan"
        );
    }
    // The disc's radius is constant too: no push-grasp plan either.
    let (_, disc) = example("disc");
    assert!(disc.plan(PlanKind::PushGrasp).is_err());
}

#[test]
fn polygons_approaching_a_circle_converge_to_the_disc() {
    let mut last_range = f64::INFINITY;
    for n in [8usize, 32, 128, 512, 2048] {
        let pts: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let t = k as f64 / n as f64 * TAU;
                [t.cos(), t.sin()]
            })
            .collect();
        let part = parse_part(&serde_json::json!({ "polygon": pts }).to_string()).unwrap();
        let a = analyze(&part).unwrap();
        let vals: Vec<f64> = a.diameter.extrema.iter().map(|e| e.value).collect();
        let (lo, hi) = vals
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        // Even n: from edge to opposite edge 2cos(π/n), vertex to opposite vertex 2.
        assert!((hi - 2.0).abs() < 1e-12 && (lo - 2.0 * (PI / n as f64).cos()).abs() < 1e-12);
        assert!(hi - lo < last_range);
        last_range = hi - lo;
        // An even regular n-gon repeats its diameter every 360°/n.
        assert!((a.squeeze.symmetry - TAU / n as f64).abs() < 1e-9);
    }
    assert!(last_range < 3e-6);
}

/// A long smooth non-convex boundary: the five-petal flower as 10⁴ and 10⁵ cubics. Its
/// hull is five petals joined by five bitangents, every sampled boundary point lies
/// inside it, and by the pentagon's symmetry the diameter has exactly five maxima and
/// five minima, 18° apart, the radius five of each, 36° apart. (At 10⁵ arcs, pieces
/// turning by 6·10⁻⁵ rad once let rounding flip signs within 10⁻¹¹ rad of a crossing:
/// a wrong hull, and a maximum, minimum and maximum at one angle.)
#[test]
fn a_flower_of_a_hundred_thousand_cubics_keeps_its_symmetry() {
    for n in [10_000, 100_000] {
        let part = common::curves::flower(n);
        let a = analyze(&part).expect("analysis");
        // Every arc end is inside the hull: its support is never exceeded.
        let pts: Vec<Point> = part.outline.arcs.iter().map(|arc| arc.start()).collect();
        for k in 0..3600 {
            let phi = k as f64 / 3600.0 * TAU;
            let u = Vec2::new(phi.cos(), phi.sin());
            let brute = pts
                .iter()
                .map(|p| p.to_vec2().dot(u))
                .fold(f64::MIN, f64::max);
            assert!(brute <= a.hull.support_value(phi) + 1e-12, "n {n}: φ {phi}");
        }
        let segments = (0..a.hull.len())
            .filter(|&i| matches!(a.hull.edges[i], graspfn::hull::Edge::Segment))
            .count();
        assert_eq!(segments, 5, "n {n}: five bitangents");
        for (ex, count, step) in [(&a.diameter, 10, PI / 10.0), (&a.radius, 10, TAU / 10.0)] {
            assert_eq!(ex.extrema.len(), count, "n {n}: {:?}", ex.extrema);
            for (i, e) in ex.extrema.iter().enumerate() {
                let off = angle_dist(e.angle - ex.extrema[0].angle, i as f64 * step, ex.period);
                assert!(off < 1e-9, "n {n}: extremum {i} at {}", e.angle);
                let twin = &ex.extrema[i % 2];
                assert_eq!(e.kind, twin.kind);
                assert!((e.value - twin.value).abs() < 1e-9);
            }
        }
        assert!((a.squeeze.symmetry - PI / 5.0).abs() < 1e-9);
    }
}

/// Issue 15: a smooth curve as drawing programs write it, the three-lobed curve
/// `r = 1000 (1 + 0.05 cos 3t)` of 500 to 3000 tangent-continuous cubics with its
/// coordinates written to 6 or 9 decimals (kinks of `10⁻¹⁰` to `10⁻⁶` rad at every joint,
/// half of them reflex, bridged in place by `hull::bridge`), against the oracle of the
/// rounded curve itself: as many extrema, each where the oracle's `d'` (or `r'`) changes
/// sign within `1e-7°` of it, the right way for its kind, each within `1e-7°` of one of
/// the oracle's, and with the oracle's value; and the independent check passes.
#[test]
fn a_smooth_curve_with_rounded_coordinates_matches_the_oracle() {
    let eps = 1e-7 * DEG;
    for n in [500, 1000, 3000] {
        for digits in [6, 9] {
            let tp = lobes(n, Some(digits));
            let part = bezier_part(&tp);
            let a = analyze(&part).expect("analysis");
            assert!(
                graspfn::verify::check(&part, &a).is_ok(),
                "n {n}, {digits} decimals"
            );
            let brute = BruteCurves::new(tp.curves.clone(), a.center_of_mass, 8);
            for (radius, lib) in [(false, &a.diameter), (true, &a.radius)] {
                let what = format!("n {n}, {digits} decimals, radius {radius}");
                let oracle = brute.extrema(radius, 720);
                assert_eq!(lib.extrema.len(), oracle.len(), "{what}: {:?}", lib.extrema);
                for &(t, is_max) in &oracle {
                    let e = lib
                        .extrema
                        .iter()
                        .min_by(|x, y| {
                            angle_dist(x.angle, t, lib.period)
                                .total_cmp(&angle_dist(y.angle, t, lib.period))
                        })
                        .expect("extrema");
                    assert!(angle_dist(e.angle, t, lib.period) < eps, "{what}: {t}");
                    assert_eq!(e.kind == Kind::Max, is_max, "{what}: {t}");
                }
                for e in &lib.extrema {
                    let (before, after) = (
                        brute.slope(radius, e.angle - eps),
                        brute.slope(radius, e.angle + eps),
                    );
                    assert!(
                        (before > 0.0) != (after > 0.0) && (before > 0.0) == (e.kind == Kind::Max),
                        "{what}: extremum at {:.9}° ({before:e}, {after:e})",
                        e.angle / DEG
                    );
                    let v = if radius {
                        brute.r(e.angle)
                    } else {
                        brute.d(e.angle)
                    };
                    assert!((e.value - v).abs() < part.tolerance.value, "{what}: value");
                }
            }
        }
    }
}

/// Issue 15: rounding moves the three-lobed curve's extrema by no more than the rounding
/// does. A coordinate moves by at most `½·10⁻ᵈ`, a point by at most `e = 10⁻ᵈ/√2`, so `d`
/// by at most `2e`, and `r` by as much (the center of mass moves by at most `e` too). A
/// control arm, at least `950·(2π/n)/3 ≈ 1990/n` long, turns by at most `n·10⁻ᵈ/1990`, a
/// support point moves along its tangent by the radius of curvature (at most 1805) times
/// that, `d'` by twice that, and an extremum by that over `|d''|` (at least 289 here, `r''`
/// at least 315): at most `n·10⁻ᵈ/150`, and each analysis certifies its angles to `1e-10`.
/// The extrema are as many and of the same kinds: no joint sits at an extremum's contact
/// (see `lobes`).
#[test]
fn rounding_moves_a_smooth_curves_extrema_no_more_than_the_rounding_does() {
    for n in [500, 1000, 3000, 10_000] {
        let full = analyze(&bezier_part(&lobes(n, None))).expect("analysis");
        for digits in [6, 9] {
            let a = analyze(&bezier_part(&lobes(n, Some(digits)))).expect("analysis");
            let unit = 10f64.powi(-(digits as i32));
            let (angle, value) = (n as f64 * unit / 150.0 + 2e-10, 2.0 * unit);
            for (x, y) in [(&full.diameter, &a.diameter), (&full.radius, &a.radius)] {
                let what = format!("n {n}, {digits} decimals");
                assert_eq!(x.extrema.len(), y.extrema.len(), "{what}");
                for e in &x.extrema {
                    // The lists are circular: one at 0 may be sorted last in the other.
                    let f = nearest(y, e.angle);
                    assert_eq!(e.kind, f.kind, "{what}");
                    assert!(
                        angle_dist(e.angle, f.angle, x.period) <= angle,
                        "{what}: {e:?} {f:?}"
                    );
                    assert!((e.value - f.value).abs() <= value, "{what}: {e:?} {f:?}");
                }
            }
        }
    }
}

/// Homogeneous control points scaled by one factor are the same curve: weights given
/// unnormalised (all 10⁴, all 10⁻⁴) change neither the pieces nor the extrema.
#[test]
fn unnormalised_weights_give_the_same_part() {
    let base = common::curves::flower(10_000);
    let a = analyze(&base).expect("analysis");
    for w in [1e4, 37.0, 1e-4] {
        let arcs = base
            .outline
            .arcs
            .iter()
            .map(|arc| match arc {
                graspfn::curve::Arc::Bezier(b) => {
                    graspfn::curve::Arc::Bezier(graspfn::curve::RationalBezier {
                        ctrl: b
                            .ctrl
                            .iter()
                            .map(|c| [c[0] * w, c[1] * w, c[2] * w])
                            .collect(),
                    })
                }
                other => other.clone(),
            })
            .collect();
        let part = Part::new(
            "weighted",
            None,
            graspfn::part::LoopInput::Arcs(arcs),
            vec![],
            None,
        )
        .expect("valid");
        let b = analyze(&part).expect("analysis");
        for (x, y) in [(&a.diameter, &b.diameter), (&a.radius, &b.radius)] {
            assert_eq!(x.extrema.len(), y.extrema.len(), "w {w}");
            // The lists are circular: an extremum at 0 may come out a rounding error
            // below the period, and be sorted last.
            for e in &x.extrema {
                let f = nearest(y, e.angle);
                assert_eq!(e.kind, f.kind, "w {w}");
                assert!(
                    angle_dist(e.angle, f.angle, x.period) < 1e-9,
                    "w {w}: {} vs {}",
                    e.angle,
                    f.angle
                );
                assert!((e.value - f.value).abs() < 1e-9, "w {w}");
            }
        }
    }
}

/// The oracle's extrema of d and r.
struct OracleExtrema {
    d: Vec<(f64, bool)>,
    r: Vec<(f64, bool)>,
}

fn oracle_extrema(tp: &TPart, a: &Analysis) -> (BruteCurves, OracleExtrema) {
    let brute = BruteCurves::new(tp.curves.clone(), a.center_of_mass, 96);
    let ex = OracleExtrema {
        d: brute.extrema(false, 4000),
        r: brute.extrema(true, 4000),
    };
    (brute, ex)
}

/// The part's extrema against the oracle's. Library extrema that the oracle's grid
/// missed but that it confirms one by one are added to the oracle's lists.
fn check_curved(tp: &TPart, a: &Analysis, brute: &BruteCurves, ox: &mut OracleExtrema) {
    let size = {
        let pts = tp.polyline(64);
        let (lo, hi) = graspfn::geom::bounding_box(pts);
        (hi - lo).hypot()
    };
    for (which, lib) in [(false, &a.diameter), (true, &a.radius)] {
        let period = if which { TAU } else { PI };
        let oracle = if which { ox.r.clone() } else { ox.d.clone() };
        let mut confirmed = Vec::new();
        // Every oracle extremum is found by the library.
        for &(t, is_max) in &oracle {
            let best = lib
                .extrema
                .iter()
                .min_by(|x, y| {
                    angle_dist(x.angle, t, period).total_cmp(&angle_dist(y.angle, t, period))
                })
                .unwrap_or_else(|| panic!("no extrema, oracle has {:.6}°", t / DEG));
            assert!(
                angle_dist(best.angle, t, period) < 1e-7 * DEG,
                "{}: oracle extremum at {:.9}° vs library {:.9}°\n{}",
                if which { "radius" } else { "diameter" },
                t / DEG,
                best.angle / DEG,
                tp.to_json()
            );
            assert_eq!(best.kind == Kind::Max, is_max);
        }
        // Every library extremum is one (the oracle's grid may miss close pairs, so
        // each is also checked on its own: the slope changes sign across it).
        for e in &lib.extrema {
            let found = oracle
                .iter()
                .any(|&(t, _)| angle_dist(e.angle, t, period) < 1e-7 * DEG);
            if !found {
                let before = brute.slope(which, e.angle - 1e-7);
                let after = brute.slope(which, e.angle + 1e-7);
                assert!(
                    (before > 0.0) != (after > 0.0) && (before > 0.0) == (e.kind == Kind::Max),
                    "library extremum at {:.9}° is not one\n{}",
                    e.angle / DEG,
                    tp.to_json()
                );
                confirmed.push((e.angle, e.kind == Kind::Max));
            }
            let v = if which {
                brute.r(e.angle)
            } else {
                brute.d(e.angle)
            };
            assert!(
                (e.value - v).abs() < 1e-9 * size,
                "value at {:.6}°",
                e.angle / DEG
            );
        }
        let list = if which { &mut ox.r } else { &mut ox.d };
        list.extend(confirmed);
    }
    // The library's d is the true d.
    for k in 0..200 {
        let t = (k as f64 + 0.37) / 200.0 * PI;
        assert!(
            (a.diameter_at(t) - brute.d(t)).abs() < 1e-9 * size,
            "d at {t}"
        );
    }
    // Cauchy: ∫₀^π d = perimeter of the hull, integrated between the kinks of d.
    let integral = integrate_d(a);
    let perimeter = a.hull.perimeter();
    assert!(
        (integral - perimeter).abs() < 1e-9 * perimeter,
        "∫d = {integral}, perimeter {perimeter}"
    );
}

/// ∫₀^π d(θ) dθ by 16-point Gauss–Legendre between the normals of the hull's straight
/// edges (where d has kinks), and their opposites.
fn integrate_d(a: &Analysis) -> f64 {
    let mut cuts: Vec<f64> = a
        .hull
        .breaks
        .iter()
        .flat_map(|&phi| [phi - FRAC_PI_2, phi + FRAC_PI_2])
        .map(|t| t.rem_euclid(PI))
        .collect();
    cuts.push(0.0);
    cuts.push(PI);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup_by(|x, y| (*x - *y).abs() < 1e-15);
    let (xs, ws) = gauss16();
    let mut s = 0.0;
    for w in cuts.windows(2) {
        let (lo, hi) = (w[0], w[1]);
        let sub = 8;
        for j in 0..sub {
            let a0 = lo + (hi - lo) * j as f64 / sub as f64;
            let a1 = lo + (hi - lo) * (j + 1) as f64 / sub as f64;
            for (x, wt) in xs.iter().zip(&ws) {
                s += wt * (a1 - a0) * a.diameter_at(a0 + (a1 - a0) * x);
            }
        }
    }
    s
}

fn gauss16() -> (Vec<f64>, Vec<f64>) {
    let n = 16;
    let mut xs = Vec::new();
    let mut ws = Vec::new();
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        xs.push(0.5 * (1.0 - x));
        ws.push(1.0 / ((1.0 - x * x) * dp * dp));
    }
    (xs, ws)
}

/// Runs of the slope's sign from the oracle's extrema: after a maximum it falls.
fn oracle_runs(ex: &[(f64, bool)], period: f64) -> ORuns {
    let mut runs: Vec<(f64, i8)> = ex
        .iter()
        .map(|&(t, is_max)| (t, if is_max { -1 } else { 1 }))
        .collect();
    runs.sort_by(|a, b| a.0.total_cmp(&b.0));
    ORuns { period, runs }
}

fn check_plans(tp: &TPart, part: &Part, a: &Analysis, ox: &OracleExtrema) {
    let d_runs = oracle_runs(&ox.d, PI);
    let r_runs = oracle_runs(&ox.r, TAU);
    let checked = graspfn::verify::check(part, a).expect("the independent check agrees");
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let plan = checked.plan(kind).expect("a plan");
        assert!(plan.verified);
        let push = (kind == PlanKind::PushGrasp).then_some(&r_runs);
        let finals = simulate(&d_runs, push, &plan.actions, 10_000);
        assert!(
            spread(&finals, plan.symmetry) < 1e-6,
            "{kind:?} plan spreads the part over {:.3e}°\n{}",
            spread(&finals, plan.symmetry) / DEG,
            tp.to_json()
        );
    }
}

fn check_mirror(tp: &TPart, a: &Analysis) {
    let m = tp.mirrored();
    let ma = analyze(&parse_part(&m.to_json()).expect("mirror reads")).expect("mirror analyses");
    for (e, f) in [(&a.diameter, &ma.diameter), (&a.radius, &ma.radius)] {
        assert_eq!(
            e.extrema.len(),
            f.extrema.len(),
            "mirror changes the extrema count"
        );
        for x in &e.extrema {
            assert!(
                f.extrema.iter().any(|y| y.kind == x.kind
                    && angle_dist(y.angle, -x.angle, e.period) < 1e-9
                    && (y.value - x.value).abs() < 1e-9 * x.value.abs().max(1.0)),
                "no mirrored extremum for {:.6}°",
                x.angle / DEG
            );
        }
    }
}

/// The area centroid by the shoelace formula over a dense polyline of the boundary.
fn dense_centroid(tp: &TPart) -> Point {
    common::curves::polyline_centroid(&tp.polyline(4000))
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("GRASPFN_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(24),
        rng_seed: std::env::var("GRASPFN_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
            .map_or(RngSeed::Fixed(0xc0e7), RngSeed::Fixed),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_curved_parts_match_the_oracle(convex in any::<bool>(), n in 3usize..10, seed in any::<u64>()) {
        let tp = random_curved_part(convex, n, seed);
        let Ok(part) = parse_part(&tp.to_json()) else {
            return Err(TestCaseError::reject("not a valid part"));
        };
        let a = analyze(&part).expect("analysis");
        // The center of mass of the curved region.
        let c = dense_centroid(&tp);
        let size = a.hull.perimeter();
        prop_assert!((a.center_of_mass - c).hypot() < 1e-6 * size, "center {:?} vs {:?}", a.center_of_mass, c);
        let (brute, mut ox) = oracle_extrema(&tp, &a);
        check_curved(&tp, &a, &brute, &mut ox);
        check_plans(&tp, &part, &a, &ox);
        check_mirror(&tp, &a);
    }
}

/// The extremum of `y` nearest `angle` (the lists are circular: one at 0 may be sorted
/// last in the other).
fn nearest(y: &graspfn::extrema::Extrema, angle: f64) -> &graspfn::extrema::Extremum {
    y.extrema
        .iter()
        .min_by(|f, g| {
            angle_dist(angle, f.angle, y.period).total_cmp(&angle_dist(angle, g.angle, y.period))
        })
        .expect("extrema")
}
