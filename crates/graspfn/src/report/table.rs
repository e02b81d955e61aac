//! Tables for people: extrema, pieces and plans, angles to 0.01°, lengths with units.

use crate::analysis::Analysis;
use crate::extrema::Extrema;
use crate::geom::{deg, wrap, wrap_snap};
use crate::plan::Plan;
use crate::report::json::symmetry_deg;
use crate::report::json::STEP_SNAP;
use crate::report::plot::{plural, unit};
use crate::transfer::{PieceKind, Transfer};
use std::fmt::Write;

/// A length for people: four decimals, or five significant digits where four decimals
/// would show nothing (a part of 1e-120 is as much a part as one of 1).
fn num(x: f64) -> String {
    if x != 0.0 && x.is_finite() && x.abs() < 1e-3 {
        return format!("{x:.4e}");
    }
    let s = format!("{x:.4}");
    if s == "-0.0000" {
        "0.0000".into()
    } else {
        s
    }
}

/// The table of `graspfn analyze`.
pub fn analysis_table(a: &Analysis) -> String {
    let u = unit(a);
    let mut s = String::new();
    let _ = writeln!(s, "{}", a.name);
    let _ = writeln!(
        s,
        "  convex hull: {} vertices, perimeter {}{u}",
        a.hull.len(),
        num(a.perimeter())
    );
    let _ = writeln!(
        s,
        "  center of mass: ({}, {}){u}, area {}{}",
        num(a.center_of_mass.x),
        num(a.center_of_mass.y),
        num(a.area),
        a.units
            .clone()
            .map(|u| format!(" {u}²"))
            .unwrap_or_default()
    );
    s.push('\n');
    function_table(&mut s, "Diameter function d(θ)", &a.diameter, &u);
    s.push('\n');
    function_table(
        &mut s,
        "Radius function r(θ) about the center of mass",
        &a.radius,
        &u,
    );
    s.push('\n');
    transfer_table(&mut s, "Squeeze function S", &a.squeeze);
    s.push('\n');
    transfer_table(&mut s, "Push function P", &a.push);
    s.push('\n');
    transfer_table(&mut s, "Push-grasp function G", &a.push_grasp);
    s
}

fn function_table(s: &mut String, title: &str, e: &Extrema, u: &str) {
    let period = deg(e.period).round();
    let _ = writeln!(
        s,
        "{title}: period {period}°, symmetry {:.2}°, {} extrema, {} ramps",
        symmetry_deg(e.period, e.symmetry),
        e.extrema.len(),
        e.ramps.len()
    );
    let _ = writeln!(
        s,
        "  {:<4} {:>10} {:>14}  {:<14} contact points",
        "kind", "θ (°)", "value", "contact"
    );
    for x in &e.extrema {
        let pts: Vec<String> = x
            .contact
            .points
            .iter()
            .map(|p| format!("({}, {})", num(p.x), num(p.y)))
            .collect();
        let _ = writeln!(
            s,
            "  {:<4} {:>10.2} {:>14}  {:<14} {}",
            x.kind.name(),
            wrap(deg(x.angle), period),
            format!("{}{u}", num(x.value)),
            x.contact.kind.name(),
            pts.join(" ")
        );
    }
    for r in &e.ramps {
        let _ = writeln!(
            s,
            "  ramp [{:.2}°, {:.2}°) constant {}{u}",
            deg(r.from),
            deg(r.to),
            num(r.value)
        );
    }
}

fn transfer_table(s: &mut String, title: &str, t: &Transfer) {
    let period = deg(t.period).round();
    let _ = writeln!(
        s,
        "{title}: period {period}°, symmetry {:.2}°, {} pieces",
        symmetry_deg(t.period, t.symmetry),
        t.pieces.len()
    );
    for p in &t.pieces {
        let from = wrap(deg(p.from), period);
        let to = from + deg(p.width());
        match p.kind {
            PieceKind::Step { to: v } => {
                let _ = writeln!(
                    s,
                    "  step [{from:>7.2}°, {to:>7.2}°) → {:.2}°",
                    wrap_snap(deg(v), period, deg(STEP_SNAP))
                );
            }
            PieceKind::Ramp => {
                let _ = writeln!(s, "  ramp [{from:>7.2}°, {to:>7.2}°)  θ ↦ θ");
            }
        }
    }
}

/// The table of `graspfn plan`.
pub fn plan_table(name: &str, p: &Plan) -> String {
    let mut s = String::new();
    let n = p.actions.len();
    let _ = writeln!(
        s,
        "{} plan for {name}: {}, orienting the part up to {:.2}°",
        match p.kind {
            crate::plan::PlanKind::Squeeze => "Squeeze",
            crate::plan::PlanKind::PushGrasp => "Push-grasp",
        },
        plural(n, "action"),
        symmetry_deg(p.period, p.symmetry),
    );
    for (i, (a, st)) in p.actions.iter().zip(&p.stages).enumerate() {
        let _ = writeln!(
            s,
            "  {:>2}. gripper at {:>7.2}°   (part's jaw directions before: {:.2}° wide, after: {:.2}° wide)",
            i + 1,
            deg(*a),
            deg(st.input.1 - st.input.0).max(0.0),
            deg(st.output.1 - st.output.0).max(0.0),
        );
    }
    let _ = writeln!(
        s,
        "  final jaw direction in the part's frame: {:.2}°",
        deg(p.final_angle)
    );
    let _ = writeln!(s, "  margin: ±{:.2}° per action", deg(p.margin));
    if p.shape_tolerance > 0.0 {
        let _ = writeln!(
            s,
            "  made for every vertex within {} of its place: every such part ends within ±{:.4}° of the final direction",
            p.shape_tolerance,
            deg(p.final_spread)
        );
    }
    if p.com_error > 0.0 {
        let _ = writeln!(
            s,
            "  made for every center of mass within {} of {}",
            p.com_error,
            if p.shape_tolerance > 0.0 {
                "where the shape moves it"
            } else {
                "the nominal one"
            }
        );
    }
    if p.angle_error > 0.0 {
        let _ = writeln!(
            s,
            "  made for gripper angle errors up to ±{:.2}° ({:.2}° beyond them)",
            deg(p.angle_error),
            deg(p.margin - p.angle_error)
        );
    }
    let _ = writeln!(
        s,
        "  verified: {}",
        if p.verified {
            "yes (propagated through its transfer function, and simulated on the part by the independent check)"
        } else {
            "NO"
        }
    );
    s
}

/// `graspfn robustness`: plan length against gripper angle error.
pub fn robustness_table(name: &str, r: &crate::report::json::RobustnessReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Robustness of {name}: plan length against gripper angle error"
    );
    for (kind, rows) in [("squeeze", &r.squeeze), ("push-grasp", &r.push_grasp)] {
        if rows.is_empty() {
            let _ = writeln!(s, "  {kind}: no plan");
            continue;
        }
        let _ = writeln!(s, "  {kind}:");
        if rows.len() == 1 && rows[0].length == 1 {
            let _ = writeln!(s, "      1 action   for any error");
            continue;
        }
        for row in rows.iter() {
            let _ = writeln!(
                s,
                "    {:>3} {:<8} for errors up to ±{:.4}°",
                row.length,
                if row.length == 1 { "action" } else { "actions" },
                row.up_to_angle_error_deg
            );
        }
        let last = rows[rows.len() - 1].up_to_angle_error_deg;
        let _ = writeln!(s, "    no plan beyond ±{last:.4}°");
    }
    let _ = writeln!(
        s,
        "Plan length against shape tolerance (every vertex within it of its place)"
    );
    for (kind, t) in [
        ("squeeze", &r.squeeze_shape),
        ("push-grasp", &r.push_grasp_shape),
    ] {
        let Some(top) = t.largest_shape_tolerance else {
            let _ = writeln!(s, "  {kind}: {}", t.refused.as_deref().unwrap_or("no plan"));
            continue;
        };
        let _ = writeln!(s, "  {kind}:");
        for row in &t.rows {
            let _ = writeln!(
                s,
                "    tolerance {:<12.6} {:>3} {:<8} ending within ±{:.4}°",
                row.shape_tolerance,
                row.length,
                if row.length == 1 { "action" } else { "actions" },
                row.final_within_deg
            );
        }
        let _ = writeln!(s, "    no plan beyond a tolerance of {top:.6}");
    }
    s
}
