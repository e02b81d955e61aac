//! Smooth curves as drawings round them (issue 15): the three-lobed curve
//! `r = 1000 (1 + 0.05 cos 3t)` of 500 to 10⁴ tangent-continuous cubic arcs, analysed end
//! to end with full-precision coordinates and with its coordinates written to 6 and to 9
//! decimals, which leaves a kink of `10⁻¹⁰` to `10⁻⁶` rad at every joint, half of them
//! turning right (near-G1 joints, bridged in place by `hull::bridge`). The rounded curve
//! must grow linearly, within 3× of the unrounded one.
//!
//! `cargo bench -p graspfn --bench rounded`; the figures are in the issue notes.

// The tests' part makers; here for the three-lobed curve.
#[path = "../tests/common/mod.rs"]
mod common;

use common::curves::{bezier_part, lobes};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use graspfn::analyze;
use std::time::Duration;

fn rounded(c: &mut Criterion) {
    for (name, digits) in [
        ("full", None),
        ("6-decimals", Some(6)),
        ("9-decimals", Some(9)),
    ] {
        let mut g = c.benchmark_group(format!("analyze-lobes-{name}"));
        for &n in &[500usize, 1_000, 3_000, 10_000] {
            let part = bezier_part(&lobes(n, digits));
            g.throughput(Throughput::Elements(n as u64));
            if n >= 3_000 {
                g.sample_size(10).measurement_time(Duration::from_secs(5));
            }
            g.bench_with_input(BenchmarkId::from_parameter(n), &part, |b, p| {
                b.iter(|| analyze(p).expect("analysis"))
            });
        }
        g.finish();
    }
}

criterion_group!(benches, rounded);
criterion_main!(benches);
