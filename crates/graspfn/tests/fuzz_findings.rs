//! Inputs that fuzzing found (`fuzz/artifacts-found/`): each is read, and where it is a
//! valid part analysed and planned, without a panic and with a sound answer. They took
//! from 0.5 s to 98 s before the fixes; their cost is watched by the `findings`
//! benchmark (`cargo bench -p graspfn --bench findings`), not timed here.

use graspfn::read::{self, ReadOptions};

#[test]
fn fuzz_findings_are_read_and_analysed() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fuzz/artifacts-found");
    let (mut files, mut analysed) = (0, 0);
    for e in std::fs::read_dir(dir).unwrap() {
        let path = e.unwrap().path();
        let p = path.to_str().unwrap();
        files += 1;
        let Ok(l) = read::read_file_with(p, &ReadOptions::default()) else {
            continue;
        };
        let Ok(a) = graspfn::analyze(&l.part) else {
            continue;
        };
        analysed += 1;
        // A sound answer: a positive area, the center of mass strictly inside the hull
        // (every radius minimum positive), and d between its extrema.
        assert!(a.area > 0.0, "{p}");
        assert!(a.radius.extrema.iter().all(|e| e.value > 0.0), "{p}");
        let (lo, hi) = a
            .diameter
            .extrema
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), e| {
                (l.min(e.value), h.max(e.value))
            });
        for k in 0..64 {
            let d = a.diameter_at(k as f64 / 64.0 * std::f64::consts::PI);
            assert!(
                a.diameter.extrema.is_empty()
                    || (d >= lo - a.tolerance.value && d <= hi + a.tolerance.value),
                "{p}: d = {d} outside [{lo}, {hi}]"
            );
        }
        let _ = a.plan(graspfn::PlanKind::Squeeze);
        let _ = a.plan(graspfn::PlanKind::PushGrasp);
    }
    // Every finding is a valid part: a reader that refused them all would pass the loop.
    assert!(files >= 6);
    assert_eq!(analysed, files);
}
