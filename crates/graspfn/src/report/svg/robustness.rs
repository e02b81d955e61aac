//! `robustness.svg`: plan length against gripper angle error, for squeeze and push-grasp
//! plans (issue 13): each length held up to the largest error a plan of that length
//! tolerates ([`crate::plan::robustness`]), ending where no plan tolerates more; and below
//! it, plan length against shape tolerance at tolerances evenly up to the largest with a
//! plan, or why a part has none.

use crate::analysis::Analysis;
use crate::geom::deg;
use crate::part::boundary::Part;
use crate::plan::robustness::{robustness, shape_robustness, Row};
use crate::plan::PlanKind;
use crate::report::plot::{colour, legend, nice_ticks, num, Axes, Key, Svg};
use std::f64::consts::PI;

/// The picture.
pub fn robustness_svg(a: &Analysis, part: &Part) -> String {
    let sq = robustness(a.transfer(PlanKind::Squeeze));
    let pg = robustness(a.transfer(PlanKind::PushGrasp));
    let finite = |r: &[Row]| {
        r.last()
            .filter(|x| x.up_to < PI - 1e-9)
            .map(|x| deg(x.up_to))
    };
    let top = [finite(&sq), finite(&pg)]
        .into_iter()
        .flatten()
        .fold(0.0, f64::max);
    let x_hi = if top > 0.0 {
        nice_ticks(0.0, 1.1 * top, 6).1
    } else {
        10.0
    };
    let y_hi = sq.iter().chain(&pg).map(|r| r.length).max().unwrap_or(1) as f64 + 1.0;
    let (w, h) = (720.0, 700.0);
    let mut svg = Svg::new(
        w,
        h,
        "graspfn-robustness",
        &format!("Plan length against gripper angle error: {}", a.name),
        "For each plan length, the largest gripper angle error (every action off by up to that \
         much, independently) under which a squeeze or push-grasp plan of that length orients the \
         part; below, the length of the shortest plan for every part whose vertices are each within \
         a shape tolerance of their places",
    );
    svg.heading(&format!(
        "Plan length against gripper angle error — {}",
        a.name
    ));
    let ax = panel(60.0, w, 240.0, x_hi, y_hi);
    let (_, _, step) = nice_ticks(0.0, x_hi, 6);
    ax.draw(
        &mut svg,
        "gripper angle error (±°)",
        "plan length (actions)",
        (step, 0.5 * step),
        None,
    );
    // Push-grasp dashed and 4 px lower, so that equal lengths show both.
    for (kind, rows, c, dy, dash) in [
        ("squeeze", &sq, colour::MIN, 0.0, ""),
        (
            "push-grasp",
            &pg,
            colour::PUSH,
            4.0,
            " stroke-dasharray=\"8 5\"",
        ),
    ] {
        if rows.is_empty() {
            continue;
        }
        let mut d = String::new();
        let mut from = 0.0;
        for r in rows.iter() {
            let to = deg(r.up_to).min(x_hi);
            let y = ax.py(r.length as f64) + dy;
            d.push_str(&format!(
                "M{} {}H{}",
                num(ax.px(from), 1),
                num(y, 1),
                num(ax.px(to), 1)
            ));
            from = to;
        }
        svg.open(&format!("class=\"robustness\" data-kind=\"{kind}\""));
        svg.path(
            &d,
            &format!("stroke=\"{c}\" stroke-width=\"3\" fill=\"none\"{dash}"),
        );
        let last = rows[rows.len() - 1];
        if last.up_to < PI - 1e-9 {
            let p = ax.p(deg(last.up_to), last.length as f64);
            let p = (p.0, p.1 + dy);
            svg.circle(p, 4.0, &format!("fill=\"{c}\""));
            svg.note(
                (p.0 + 6.0, p.1 - 6.0),
                &format!("no plan beyond ±{}°", num(deg(last.up_to), 3)),
            );
        } else {
            svg.note(
                (ax.left + 8.0, ax.py(1.0) - 6.0),
                &format!("{kind}: one action, any error"),
            );
        }
        svg.close();
    }
    shape_panel(&mut svg, a, part, 400.0, w);
    legend(
        &mut svg,
        ax.left,
        h - 22.0,
        w - 20.0,
        &[
            (Key::Line(colour::MIN, 3.0, ""), "squeeze"),
            (Key::Line(colour::PUSH, 3.0, ""), "push-grasp"),
        ],
    );
    svg.finish()
}

/// The panel of plan length against shape tolerance, its top at `top`.
fn shape_panel(svg: &mut Svg, a: &Analysis, part: &Part, top: f64, w: f64) {
    let sp = a.shape_part(part);
    let sq = shape_robustness(&sp, PlanKind::Squeeze);
    let pg = shape_robustness(&sp, PlanKind::PushGrasp);
    let x_top = [&sq, &pg]
        .iter()
        .filter_map(|r| r.as_ref().ok().map(|t| t.largest))
        .fold(0.0, f64::max);
    let y_hi = [&sq, &pg]
        .iter()
        .filter_map(|r| r.as_ref().ok())
        .flat_map(|t| t.rows.iter().map(|r| r.length))
        .max()
        .unwrap_or(1) as f64
        + 1.0;
    let x_hi = if x_top > 0.0 {
        nice_ticks(0.0, 1.1 * x_top, 6).1
    } else {
        1.0
    };
    svg.text(
        (80.0, top - 12.0),
        "Plan length against shape tolerance (every vertex within it of its place)",
        "font-size=\"14\" font-weight=\"600\"",
    );
    let ax = panel(top, w, 200.0, x_hi, y_hi);
    let (_, _, step) = nice_ticks(0.0, x_hi, 6);
    ax.draw(
        svg,
        &format!(
            "shape tolerance ({})",
            a.units.as_deref().unwrap_or("the part's units")
        ),
        "plan length (actions)",
        (step, 0.5 * step),
        None,
    );
    let mut line = 0.0;
    for (kind, table, c, dy) in [
        ("squeeze", &sq, colour::MIN, 0.0),
        ("push-grasp", &pg, colour::PUSH, 4.0),
    ] {
        let t = match table {
            Ok(t) => t,
            Err(e) => {
                svg.note(
                    (ax.left + 8.0, ax.top + 16.0 + line),
                    &format!("{kind}: {}", e.reason),
                );
                line += 16.0;
                continue;
            }
        };
        svg.open(&format!("class=\"shape-robustness\" data-kind=\"{kind}\""));
        for r in &t.rows {
            let p = ax.p(r.tolerance, r.length as f64);
            svg.circle((p.0, p.1 + dy), 4.0, &format!("fill=\"{c}\""));
        }
        if let Some(r) = t.rows.last() {
            let p = ax.p(r.tolerance, r.length as f64);
            svg.note(
                (p.0 - 120.0, p.1 + dy - 8.0),
                &format!("{kind}: no plan beyond {}", num(t.largest, 4)),
            );
        }
        svg.close();
    }
}

/// The axes of a panel `height` high, its top at `top`, in a picture `w` wide.
fn panel(top: f64, w: f64, height: f64, x_hi: f64, y_hi: f64) -> Axes {
    Axes {
        left: 80.0,
        top,
        width: w - 120.0,
        height,
        x_lo: 0.0,
        x_hi,
        y_lo: 0.0,
        y_hi,
    }
}
