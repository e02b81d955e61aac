//! The tolerance classes' test parts (the polygon examples and random polygons) and the
//! oracle's run of a plan under random action errors, shared by the tests of robust plans.

use super::{random_polygon, Brute, Fun, Rng};
use graspfn::geom::Point;
use graspfn::part::LoopInput;
use graspfn::read::json::parse_part;
use graspfn::{Part, PlanKind};
use std::f64::consts::TAU;

pub fn polygon(pts: &[Point]) -> Part {
    Part::new("p", None, LoopInput::Polygon(pts.to_vec()), vec![], None).unwrap()
}

/// The polygon examples and random polygons of both families.
pub fn parts() -> Vec<(String, Vec<Point>)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut out = Vec::new();
    for name in [
        "flint",
        "lshape",
        "triangle",
        "rectangle",
        "hexagon",
        "star",
        "random12",
    ] {
        let text = std::fs::read_to_string(root.join(format!("{name}.json"))).unwrap();
        let part = parse_part(&text).unwrap();
        let pts = part.outline.arcs.iter().map(|a| a.start()).collect();
        out.push((name.to_string(), pts));
    }
    for seed in 0..6u64 {
        out.push((
            format!("random {seed}"),
            random_polygon((seed % 2) as u8, 5 + 2 * seed as usize, seed),
        ));
    }
    out
}

/// Runs the plan from random starts with random action errors in `[−eps, eps]` (and
/// the all-`+eps`, all-`−eps` and alternating patterns), by the oracle's rest maps;
/// returns the final jaw directions in the part's frame.
pub fn finals(
    b: &Brute,
    kind: PlanKind,
    actions: &[f64],
    eps: f64,
    trials: usize,
    seed: u64,
) -> Vec<f64> {
    let d = b.runs(Fun::Diameter, 64);
    let r = b.runs(Fun::Radius, 64);
    let mut rng = Rng(seed | 1);
    (0..trials)
        .map(|k| {
            let mut phi = rng.next() * TAU;
            let mut last = 0.0;
            for (i, &a) in actions.iter().enumerate() {
                let e = match k % 8 {
                    0 => eps,
                    1 => -eps,
                    2 => {
                        if i % 2 == 0 {
                            eps
                        } else {
                            -eps
                        }
                    }
                    _ => rng.range(-eps, eps),
                };
                let theta = a + e - phi;
                last = match kind {
                    PlanKind::Squeeze => d.descend(theta),
                    PlanKind::PushGrasp => d.descend(r.descend(theta)),
                };
                phi = a + e - last;
            }
            last
        })
        .collect()
}

/// The flint stone as the polygon of its arcs' ends (its file's curves are not polygons).
pub fn flint_polygon() -> Vec<Point> {
    parts()
        .into_iter()
        .find(|(n, _)| n == "flint")
        .map(|(_, p)| p)
        .expect("the flint example")
}
