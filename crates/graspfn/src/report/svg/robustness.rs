//! `robustness.svg`: plan length against gripper angle error, for squeeze and push-grasp
//! plans (issue 13): each length held up to the largest error a plan of that length
//! tolerates ([`crate::plan::robustness`]), ending where no plan tolerates more.

use crate::analysis::Analysis;
use crate::geom::deg;
use crate::plan::robustness::{robustness, Row};
use crate::plan::PlanKind;
use crate::report::plot::{colour, legend, nice_ticks, num, Axes, Key, Svg};
use std::f64::consts::PI;

/// The picture.
pub fn robustness_svg(a: &Analysis) -> String {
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
    let (w, h) = (720.0, 380.0);
    let mut svg = Svg::new(
        w,
        h,
        "graspfn-robustness",
        &format!("Plan length against gripper angle error: {}", a.name),
        "For each plan length, the largest gripper angle error (every action off by up to that \
         much, independently) under which a squeeze or push-grasp plan of that length orients the part",
    );
    svg.heading(&format!(
        "Plan length against gripper angle error — {}",
        a.name
    ));
    let ax = Axes {
        left: 80.0,
        top: 60.0,
        width: w - 120.0,
        height: h - 140.0,
        x_lo: 0.0,
        x_hi,
        y_lo: 0.0,
        y_hi,
    };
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
