//! Scaling of the curved pipeline: smooth closed curves of 10² to 10⁵ cubic Bézier arcs
//! (a convex one, an ellipse, and a non-convex one, a five-petal flower), analysed end to
//! end; and the cost of one feature pair's certified root isolation for cubics.
//!
//! `cargo bench -p graspfn --bench curves`; the figures are in the issue notes.

// The tests' part makers; here for `hermite_loop` and the flower.
#[path = "../tests/common/mod.rs"]
mod common;

use common::curves::{flower, flower_curve, hermite_loop};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use graspfn::curve::convex::ConvexArc;
use graspfn::curve::piece::{ParamMap, Source};
use graspfn::curve::RationalBezier;
use graspfn::geom::{Point, Vec2};
use graspfn::pair::{pair_runs, Relation, Span, Support};
use graspfn::tolerance::Tolerance;
use graspfn::{analyze, PlanKind};
use std::f64::consts::{FRAC_PI_2, PI};
use std::time::Duration;

fn ellipse(t: f64) -> (Point, Vec2) {
    (
        Point::new(3.0 * t.cos(), t.sin()),
        Vec2::new(-3.0 * t.sin(), t.cos()),
    )
}

fn scaling(c: &mut Criterion) {
    for (name, f) in [
        ("ellipse", ellipse as fn(f64) -> _),
        ("flower", flower_curve),
    ] {
        let mut g = c.benchmark_group(format!("analyze-{name}"));
        for &n in &[100usize, 1_000, 10_000, 100_000] {
            let part = hermite_loop(n, f);
            g.throughput(Throughput::Elements(n as u64));
            if n >= 10_000 {
                g.sample_size(10).measurement_time(Duration::from_secs(10));
            }
            g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
                b.iter(|| analyze(p).expect("analysis"))
            });
        }
        g.finish();
    }
    let part = flower(1000);
    let a = analyze(&part).expect("analysis");
    c.bench_function(
        "verify analysis and both plans, flower of 1000 cubics",
        |b| {
            b.iter(|| {
                let checked = graspfn::verify::check(&part, &a).expect("agrees");
                (
                    checked.plan(PlanKind::Squeeze).expect("plan"),
                    checked.plan(PlanKind::PushGrasp).expect("plan"),
                )
            })
        },
    );
    c.bench_function("plan squeeze+push-grasp, flower of 1000 cubics", |b| {
        b.iter(|| {
            (
                a.plan(PlanKind::Squeeze).expect("plan"),
                a.plan(PlanKind::PushGrasp).expect("plan"),
            )
        })
    });
}

/// One pair of a cubic arc against a vertex (equation (2)), and two cubic arcs
/// (equations (1)) with and without a root.
fn pairs(c: &mut Criterion) {
    let src = Source {
        arc: 0,
        origin: graspfn::curve::ArcOrigin::new(0, false),
        map: ParamMap::Affine { s0: 0.0, s1: 1.0 },
    };
    let arc = |c: (Point, Vec2), d: (Point, Vec2), h: f64| {
        let (p0, d0) = c;
        let (p3, d3) = d;
        ConvexArc::new(
            RationalBezier::from_points(&[p0, p0 + d0 * (h / 3.0), p3 - d3 * (h / 3.0), p3]),
            None,
            src,
        )
    };
    let tol = Tolerance::for_size(6.0);
    // An arc of the ellipse over parameters [t0, t1] and the opposite arc, with the span
    // of the near arc's normals and the far arc's parameters over it.
    let antipodal = |t0: f64, t1: f64| {
        let near = arc(ellipse(t0), ellipse(t1), t1 - t0);
        let far = arc(ellipse(t0 + PI), ellipse(t1 + PI), t1 - t0);
        let (_, n0) = near.point_tangent(0.0);
        let (_, n1) = near.point_tangent(1.0);
        let lo = n0.y.atan2(n0.x) - FRAC_PI_2;
        let span = Span {
            lo,
            hi: lo + (n0.cross(n1)).atan2(n0.dot(n1)),
            lo_t: n0.normalize(),
            hi_t: n1.normalize(),
        };
        let v = (far.t_at(-n0), far.t_at(-n1));
        (near, far, span, v)
    };
    let bench = |c: &mut Criterion, name: &str, near: Support, far: Support, span: &Span| {
        c.bench_function(name, |b| {
            b.iter(|| {
                let mut out = Vec::new();
                pair_runs(near, far, Relation::Slope, span, &tol, &mut out).expect("resolved");
                out
            })
        });
    };
    // Near side: the ellipse's top around its minimum width (normal π/2 ± 0.2); far
    // side: the opposite arc.
    let (near, far, span, (v0, v1)) = antipodal(FRAC_PI_2 - 0.2, FRAC_PI_2 + 0.2);
    let whole = |a| Support::Arc {
        arc: a,
        t0: 0.0,
        t1: 1.0,
    };
    let far_part = |a, t0, t1| Support::Arc { arc: a, t0, t1 };
    bench(
        c,
        "pair arc-arc (cubics, one root)",
        whole(&near),
        far_part(&far, v0, v1),
        &span,
    );
    // A span away from any extremum: excluded at once.
    let (near2, far2, span2, (w0, w1)) = antipodal(1.0, 1.3);
    bench(
        c,
        "pair arc-arc (cubics, no root)",
        whole(&near2),
        far_part(&far2, w0, w1),
        &span2,
    );
    bench(
        c,
        "pair arc-vertex (cubic, equation (2))",
        whole(&near),
        Support::Point(Point::new(0.0, -1.0)),
        &span,
    );
}

criterion_group!(benches, scaling, pairs);
criterion_main!(benches);
