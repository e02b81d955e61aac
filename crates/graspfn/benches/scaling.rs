//! Scaling benchmarks: analysis (hull, antipodal pairs, extrema, transfer functions)
//! and planning of convex polygons of 10³ to 10⁶ vertices, and the 1000-vertex part
//! analysed and planned end to end.
//!
//! `cargo bench -p graspfn --bench scaling`; the figures are in the issue notes.

// The tests' oracles and part makers; here for `ellipse_polygon`.
#[path = "../tests/common/mod.rs"]
mod common;

use common::ellipse_polygon;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use graspfn::{analyze, PlanKind};
use std::time::Duration;

fn scaling(c: &mut Criterion) {
    let mut g = c.benchmark_group("analyze");
    for &n in &[1_000usize, 10_000, 100_000, 1_000_000] {
        let part = ellipse_polygon(n, 7);
        g.throughput(Throughput::Elements(n as u64));
        if n >= 100_000 {
            g.sample_size(10).measurement_time(Duration::from_secs(8));
        }
        g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
            b.iter(|| analyze(p).expect("analysis"))
        });
    }
    g.finish();

    let mut g = c.benchmark_group("plan");
    for &n in &[1_000usize, 10_000, 100_000, 1_000_000] {
        let a = analyze(&ellipse_polygon(n, 7)).expect("analysis");
        g.throughput(Throughput::Elements(n as u64));
        if n >= 100_000 {
            g.sample_size(10).measurement_time(Duration::from_secs(8));
        }
        g.bench_with_input(BenchmarkId::new("squeeze", n), &a, |b, a| {
            b.iter(|| a.plan(PlanKind::Squeeze).expect("plan"))
        });
        g.bench_with_input(BenchmarkId::new("push-grasp", n), &a, |b, a| {
            b.iter(|| a.plan(PlanKind::PushGrasp).expect("plan"))
        });
    }
    g.finish();

    // The independent check (graspfn::verify) of the analysis and of both plans: what
    // the command line adds to every part.
    let mut g = c.benchmark_group("verify");
    for &n in &[1_000usize, 100_000, 1_000_000] {
        let part = ellipse_polygon(n, 7);
        let a = analyze(&part).expect("analysis");
        if n >= 100_000 {
            g.sample_size(10).measurement_time(Duration::from_secs(8));
        }
        g.bench_with_input(BenchmarkId::from_parameter(n), &(part, a), |b, (p, a)| {
            b.iter(|| {
                let checked = graspfn::verify::check(p, a).expect("agrees");
                (
                    checked.plan(PlanKind::Squeeze).expect("plan"),
                    checked.plan(PlanKind::PushGrasp).expect("plan"),
                )
            })
        });
    }
    g.finish();

    let part = ellipse_polygon(1000, 11);
    c.bench_function("analyze+plan squeeze+push-grasp, 1000 vertices", |b| {
        b.iter(|| {
            let a = analyze(&part).expect("analysis");
            (
                a.plan(PlanKind::Squeeze).expect("plan"),
                a.plan(PlanKind::PushGrasp).expect("plan"),
            )
        })
    });
}

criterion_group!(benches, scaling);
criterion_main!(benches);
