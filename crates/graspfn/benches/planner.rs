//! The planner on long plans (issue 15): `plan::plan` of the push-grasp function of points
//! of a circle, 16 000 to 128 000 of them, written to 9 decimals as a part file would be.
//! At random angles (the parts, plans of about 0.15·n actions: the pair search of
//! `plan::pairs` proves nearly every stage) and at angles jittered by up to ±0.3 of their
//! spacing (the server tests' slow part, plans of about 0.75·n actions: every stage
//! scans). Each part is analysed once, outside the timed loop.
//!
//! Then the check of the random circles' plans (`-- check`).
//!
//! `cargo bench -p graspfn --bench planner` (`-- random` or `-- jittered` for one family;
//! the jittered 128 000 takes about a minute a plan); the figures are in the doc comment of
//! `plan::pairs`.

use criterion::measurement::WallTime;
use criterion::{
    criterion_group, criterion_main, BenchmarkGroup, BenchmarkId, Criterion, SamplingMode,
};
use graspfn::read::json::parse_part;
use graspfn::{analyze, plan, PlanKind};
use std::time::Duration;

/// The part file of `n` points of a circle of radius 100: at angles `2π (k + jitter) / n`
/// with the jitter uniform in ±0.3 (`jittered`, as the server tests' slow part makes it),
/// or at `n` uniformly random angles.
fn circle(n: usize, jittered: bool) -> String {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut t: Vec<f64> = if jittered {
        (0..n)
            .map(|k| std::f64::consts::TAU * (k as f64 + (next() - 0.5) * 0.6) / n as f64)
            .collect()
    } else {
        (0..n).map(|_| std::f64::consts::TAU * next()).collect()
    };
    if !jittered {
        t.sort_by(f64::total_cmp);
    }
    let pts: Vec<String> = t
        .iter()
        .map(|t| format!("[{:.9},{:.9}]", 100.0 * t.cos(), 100.0 * t.sin()))
        .collect();
    format!("{{\"name\": \"circle\", \"polygon\": [{}]}}", pts.join(","))
}

/// The circles' sizes.
const SIZES: [usize; 4] = [16_000, 32_000, 64_000, 128_000];

/// Ten flat samples with no warm-up: each run takes up to a minute.
fn few_long_samples(g: &mut BenchmarkGroup<'_, WallTime>) {
    g.sampling_mode(SamplingMode::Flat)
        .sample_size(10)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(5));
}

fn planner(c: &mut Criterion) {
    for (family, jittered) in [("random", false), ("jittered", true)] {
        let mut g = c.benchmark_group(format!("push-grasp plan, {family} circle"));
        few_long_samples(&mut g);
        for n in SIZES {
            let part = parse_part(&circle(n, jittered)).expect("part");
            let a = analyze(&part).expect("analysis");
            let f = a.transfer(PlanKind::PushGrasp);
            g.bench_with_input(BenchmarkId::from_parameter(n), f, |b, f| {
                b.iter(|| plan::plan(f).expect("plan"))
            });
        }
        g.finish();
    }
}

/// The check of a long plan (`verify::check_plan`: the interval proof of
/// `verify::interval`, then the simulation on a sample of starts within its budget), on
/// the random-angle circles' push-grasp plans.
fn check(c: &mut Criterion) {
    let mut g = c.benchmark_group("push-grasp plan check, random circle");
    few_long_samples(&mut g);
    for n in SIZES {
        let part = parse_part(&circle(n, false)).expect("part");
        let a = analyze(&part).expect("analysis");
        let p = plan::plan(a.transfer(PlanKind::PushGrasp)).expect("plan");
        g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
            b.iter(|| graspfn::verify::check_plan(&a, p).expect("a right plan"))
        });
    }
    g.finish();
}

criterion_group!(benches, planner, check);
criterion_main!(benches);
