//! The inputs that fuzzing found slow (`fuzz/artifacts-found/`), each read, analysed and
//! planned: they took from 0.5 s to 98 s before the fixes (quadrature refining below the
//! rounding of far-away coordinates, a quadratic fallback of the simplicity sweep).
//!
//! `cargo bench -p graspfn --bench findings`.

use criterion::{criterion_group, criterion_main, Criterion};
use graspfn::read::{self, ReadOptions};
use std::time::Duration;

fn findings(c: &mut Criterion) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fuzz/artifacts-found");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("fuzz/artifacts-found")
        .map(|e| e.expect("entry").path())
        .collect();
    files.sort();
    let mut g = c.benchmark_group("fuzz findings");
    g.measurement_time(Duration::from_secs(3)).sample_size(10);
    for path in files {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("?")
            .to_string();
        let p = path.to_str().expect("UTF-8 path").to_string();
        g.bench_function(name, |b| {
            b.iter(|| {
                if let Ok(l) = read::read_file_with(&p, &ReadOptions::default()) {
                    if let Ok(a) = graspfn::analyze(&l.part) {
                        let _ = a.plan(graspfn::PlanKind::Squeeze);
                        let _ = a.plan(graspfn::PlanKind::PushGrasp);
                    }
                }
            })
        });
    }
    g.finish();
}

criterion_group!(benches, findings);
criterion_main!(benches);
