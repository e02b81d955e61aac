//! Certified robust planning (issue 13): the shortest plan for a gripper angle error, for
//! a center-of-mass error and for a shape tolerance, on a 1000-gon and on the flint stone
//! (as a polygon, for the shape), and the robustness table of the flint stone.

#[path = "../tests/common/mod.rs"]
mod common;

use common::{ellipse_polygon, random_polygon};
use criterion::{criterion_group, criterion_main, Criterion};
use graspfn::part::LoopInput;
use graspfn::plan::{largest_angle_error, plan_for, robustness::robustness};
use graspfn::{analyze, Part, PlanKind};
use std::hint::black_box;

fn robust(c: &mut Criterion) {
    let gon = analyze(&ellipse_polygon(1000, 11)).unwrap();
    let flint_text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/flint.json"
    ))
    .unwrap();
    let flint_part = graspfn::read::json::parse_part(&flint_text).unwrap();
    let flint = analyze(&flint_part).unwrap();
    for (name, a) in [("1000-gon", &gon), ("flint", &flint)] {
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let f = a.transfer(kind);
            let eps = 0.5 * largest_angle_error(f).unwrap().min(0.2);
            c.bench_function(
                &format!("plan_for angle error, {name}, {}", kind.name()),
                |b| b.iter(|| plan_for(black_box(f), eps).unwrap()),
            );
        }
    }
    c.bench_function("robustness table, flint", |b| {
        b.iter(|| robustness(black_box(flint.transfer(PlanKind::PushGrasp))))
    });
    let checked = graspfn::verify::check(&flint_part, &flint).unwrap();
    c.bench_function(
        "verified plan_for (plan + simulation), flint push-grasp",
        |b| b.iter(|| checked.plan_for(PlanKind::PushGrasp, 0.01).unwrap()),
    );
    // A center-of-mass class on a random 1000-gon (no symmetry): the envelope plan, and
    // the verified one (25 members analysed and simulated).
    let pts = random_polygon(0, 1000, 5);
    let part = Part::new("p", None, LoopInput::Polygon(pts), vec![], None).unwrap();
    let a = analyze(&part).unwrap();
    let rho = 0.5 * a.largest_com_error(0.0).unwrap();
    c.bench_function("plan_for_com, random 1000-gon", |b| {
        b.iter(|| graspfn::plan::com::plan_for_com(black_box(&a).com_part(), rho, 0.0).unwrap())
    });
    let checked = graspfn::verify::check(&part, &a).unwrap();
    let mut g = c.benchmark_group("verified");
    g.sample_size(10);
    g.bench_function("plan_for_class com, random 1000-gon", |b| {
        b.iter(|| {
            checked
                .plan_for_class(PlanKind::PushGrasp, 0.0, rho)
                .unwrap()
        })
    });
    // A shape class on the random 1000-gon and on the flint stone as a 64-gon (its file's
    // curves are refused): the envelope plan, and the verified one (23 members).
    let flint_gon = Part::new(
        "flint as a polygon",
        None,
        LoopInput::Polygon(common::class::flint_polygon()),
        vec![],
        None,
    )
    .unwrap();
    let fa = analyze(&flint_gon).unwrap();
    for (name, part, a) in [
        ("random 1000-gon", &part, &a),
        ("flint 64-gon", &flint_gon, &fa),
    ] {
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let t = 0.5 * a.largest_shape_tolerance(part, kind, 0.0, 0.0).unwrap();
            g.bench_function(format!("plan_for_shape, {name}, {}", kind.name()), |b| {
                b.iter(|| {
                    graspfn::plan::shape::plan_for_shape(&a.shape_part(part), kind, t, 0.0, 0.0)
                        .unwrap()
                })
            });
            let checked = graspfn::verify::check(part, a).unwrap();
            g.bench_function(
                format!(
                    "verified plan_for_tolerances shape, {name}, {}",
                    kind.name()
                ),
                |b| b.iter(|| checked.plan_for_tolerances(kind, 0.0, 0.0, t).unwrap()),
            );
        }
    }
    g.finish();
}

criterion_group!(benches, robust);
criterion_main!(benches);
