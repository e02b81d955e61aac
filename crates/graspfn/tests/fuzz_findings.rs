//! Inputs that fuzzing found slow (`fuzz/artifacts-found/`): each reads and is analysed
//! in well under a second now (they took from 0.5 s to 98 s before the fixes).

use graspfn::read::{self, ReadOptions};
use std::time::{Duration, Instant};

#[test]
fn fuzz_findings_are_fast() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fuzz/artifacts-found");
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let path = e.unwrap().path();
        let p = path.to_str().unwrap();
        let t = Instant::now();
        if let Ok(l) = read::read_file_with(p, &ReadOptions::default()) {
            if let Ok(a) = graspfn::analyze(&l.part) {
                let _ = a.plan(graspfn::PlanKind::Squeeze);
                let _ = a.plan(graspfn::PlanKind::PushGrasp);
            }
        }
        assert!(
            t.elapsed() < Duration::from_secs(5),
            "{p}: {:?}",
            t.elapsed()
        );
        n += 1;
    }
    assert!(n >= 4);
}
