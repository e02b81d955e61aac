//! The planner's stages (`plan::pairs`, `plan::widest`) against Goldberg's chain written
//! out plainly in `tests/common/chain.rs` (every candidate of every stage listed and
//! judged by the planner's rule): on random polygons, points of a circle at jittered and
//! at random angles, parts with ramps (parallel edges, arcs), step functions built with
//! exact ties, with and without gripper angle errors. Every interval, action and margin
//! is the same to 1e-12, and the pair search proves most stages where it should.

mod common;

use common::{chain, random_polygon, Rng};
use graspfn::geom::Point;
use graspfn::part::LoopInput;
use graspfn::plan::pairs::Breaks;
use graspfn::plan::widest::scan;
use graspfn::plan::{plan_for, STRICT};
use graspfn::read::json::parse_part;
use graspfn::transfer::{PieceKind, Transfer, TransferKind, TransferPiece};
use graspfn::{analyze, Part, PlanKind};
use std::f64::consts::TAU;

const DEG: f64 = std::f64::consts::PI / 180.0;

fn polygon(name: &str, pts: Vec<Point>) -> Option<Part> {
    Part::new(name, None, LoopInput::Polygon(pts), vec![], None).ok()
}

/// Points of a circle at `n` angles, each jittered by up to ±0.3 of their spacing (the
/// slow part of the server's tests, smaller).
fn jittered_circle(n: usize, seed: u64) -> Part {
    let mut r = Rng(seed);
    let pts = (0..n)
        .map(|k| {
            let t = TAU * (k as f64 + 0.6 * (r.next() - 0.5)) / n as f64;
            Point::new(100.0 * t.cos(), 100.0 * t.sin())
        })
        .collect();
    polygon("jittered circle", pts).expect("valid polygon")
}

/// Points of a circle at `n` random angles.
fn random_circle(n: usize, seed: u64) -> Part {
    let mut r = Rng(seed);
    let mut t: Vec<f64> = (0..n).map(|_| r.next() * TAU).collect();
    t.sort_by(f64::total_cmp);
    t.dedup();
    let pts = t
        .iter()
        .map(|&a| Point::new(100.0 * a.cos(), 100.0 * a.sin()))
        .collect();
    polygon("random circle", pts).expect("valid polygon")
}

/// The planner's plan for `eps` against the chain's: the same stages, actions and margin;
/// where the planner finds none, neither does the chain (or the planner's own check of
/// the margin refused it). Returns the plan's length.
fn same_plan(f: &Transfer, eps: f64, what: &str) -> usize {
    let reference = chain::plan(f, eps);
    match plan_for(f, eps) {
        Ok(p) => {
            let (stages, actions) = reference.unwrap_or_else(|| panic!("{what}: the chain fails"));
            assert_eq!(stages.len(), p.stages.len(), "{what}: plan length");
            for (k, (s, r)) in p.stages.iter().zip(&stages).enumerate() {
                let d = (s.interval.0 - r.0).abs().max((s.interval.1 - r.1).abs());
                assert!(
                    d <= 1e-12,
                    "{what}: stage {k}: {:?} against {r:?}",
                    s.interval
                );
            }
            for (k, (a, r)) in p.actions.iter().zip(&actions).enumerate() {
                let d = (a - r).rem_euclid(f.period);
                assert!(
                    d.min(f.period - d) <= 1e-12,
                    "{what}: action {k}: {a} against {r}"
                );
            }
            let m = (chain::margin(f, &p.actions) - f.symmetry_error).max(0.0);
            assert!(
                (p.margin - m).abs() <= 1e-12,
                "{what}: margin {} against {m}",
                p.margin
            );
            p.actions.len()
        }
        Err(e) => {
            assert!(
                reference.is_none() || e.reason.contains("tolerates only"),
                "{what}: the chain has a plan, the planner says {}",
                e.reason
            );
            0
        }
    }
}

/// Both functions of a part, without and with angle errors.
fn same_plans(part: &Part, errors: &[f64], what: &str) {
    let Ok(a) = analyze(part) else {
        return;
    };
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let f = a.transfer(kind);
        if f.is_identity() {
            continue;
        }
        for &eps in errors {
            same_plan(
                f,
                eps,
                &format!("{what}, {}, ±{:.3}°", kind.name(), eps / DEG),
            );
        }
    }
}

/// The stages of a chain run by the pair search and by the scan, stage by stage, and how
/// many stages the pairs proved.
fn same_stages(f: &Transfer) -> (usize, usize) {
    let t = f.symmetry;
    let bps = f.breakpoints(f.pieces[0].from, f.period + t);
    let k = f.pieces.len();
    let breaks = Breaks::new(&bps, k, t);
    let mut search = breaks.search();
    let ramps = bps.iter().any(|b| b.ramp_after);
    let mut w = f.widest_step(STRICT).map_or(0.0, |s| s.width());
    for _ in 0..4 * k + 8 {
        let got = search.widest_under(w);
        assert_eq!(got, scan(&bps, k, w, t, ramps), "limit {w}");
        assert_eq!(got, chain::widest(&bps, k, w, t), "limit {w}");
        match got {
            Some((iv, _)) if iv.1 - iv.0 > w + STRICT && iv.1 - iv.0 < t => w = iv.1 - iv.0,
            _ => break,
        }
    }
    search.proved()
}

#[test]
fn random_polygons_get_the_chains_plans() {
    for family in 0..3u8 {
        for seed in 1..=30u64 {
            let n = 4 + (seed as usize * 7) % 60;
            let Some(part) = polygon("random", random_polygon(family, n, seed)) else {
                continue;
            };
            same_plans(
                &part,
                &[0.0, 0.05 * DEG, 0.5 * DEG],
                &format!("family {family}, seed {seed}, {n} vertices"),
            );
        }
    }
}

#[test]
fn the_examples_with_ramps_get_the_chains_plans() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut ramps = 0;
    for entry in std::fs::read_dir(&root).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let part = parse_part(&text).unwrap();
        let a = analyze(&part).unwrap();
        for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
            let f = a.transfer(kind);
            ramps += f.pieces.iter().any(|p| p.kind == PieceKind::Ramp) as usize;
        }
        same_plans(
            &part,
            &[0.0, 0.1 * DEG, 1.0 * DEG],
            &path.display().to_string(),
        );
    }
    assert!(ramps >= 4, "only {ramps} functions with ramps");
}

#[test]
fn circles_get_the_chains_plans_and_the_pairs_prove_random_ones() {
    for (n, seed) in [(2000, 3u64), (3000, 5)] {
        let part = jittered_circle(n, seed);
        let a = analyze(&part).unwrap();
        let f = a.transfer(PlanKind::PushGrasp);
        let len = same_plan(f, 0.0, &format!("jittered circle of {n}"));
        assert!(len > n / 2, "{len} actions");
        same_stages(f);
    }
    let part = random_circle(3000, 9);
    same_plans(&part, &[0.0, 0.001 * DEG], "random circle of 3000");
    let a = analyze(&part).unwrap();
    for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
        let (stages, proved) = same_stages(a.transfer(kind));
        assert!(
            stages > 200 && proved * 10 >= stages * 9,
            "{}: {proved} of {stages} stages proved",
            kind.name()
        );
    }
}

/// A step function of `k` steps whose ends and rest points are multiples of `1/q` of a
/// turn, each moved by up to `wobble · STRICT / 2`: many intervals exactly as wide as
/// others (no wobble), or as wide within `STRICT`, or just beyond it.
fn grid_steps(k: usize, q: u32, seed: u64, wobble: f64) -> Transfer {
    let mut r = Rng(seed);
    let unit = TAU / q as f64;
    let mut widths: Vec<u32> = (0..k).map(|_| 1 + (r.next() * 3.0) as u32).collect();
    let total: u32 = widths.iter().sum();
    widths[k - 1] += q.saturating_sub(total);
    let mut from = 0u32;
    let mut pieces: Vec<TransferPiece> = Vec::new();
    for &w in &widths {
        let rest = (from as f64 + (r.next() * w as f64).floor()) * unit;
        let mut jiggle = || wobble * (r.next() - 0.5) * STRICT;
        let start = if from == 0 {
            0.0
        } else {
            from as f64 * unit + jiggle()
        };
        if let Some(last) = pieces.last_mut() {
            last.to = start;
        }
        pieces.push(TransferPiece {
            from: start,
            to: 0.0,
            kind: PieceKind::Step {
                to: rest + jiggle(),
            },
        });
        from += w;
    }
    let period = from as f64 * unit;
    pieces.last_mut().unwrap().to = period;
    Transfer {
        kind: TransferKind::PushGrasp,
        period,
        pieces,
        symmetry: period,
        symmetry_error: 0.0,
    }
}

#[test]
fn ties_within_strict_go_as_the_chain_sends_them() {
    let mut proved = 0;
    for seed in 1..=40u64 {
        let k = 20 + (seed as usize * 13) % 200;
        let q = 2 * k as u32 + (seed as u32 % 5) * 17;
        // Exact ties, then ties within STRICT (and just beyond it).
        for wobble in [0.0, 0.9, 2.5] {
            let f = grid_steps(k, q, seed, wobble);
            proved += same_stages(&f).1;
            let what = format!("grid steps, seed {seed}, wobble {wobble}");
            same_plan(&f, 0.0, &what);
            same_plan(&f, 0.2 * DEG, &what);
        }
    }
    assert!(proved > 100, "the pairs proved {proved} stages");
}
