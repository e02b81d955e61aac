//! `plan-squeeze.svg` and `plan-push-grasp.svg`: traces of a plan from several initial
//! orientations, one column per start, one row per action (Figs. 4, 12, 13, 17).

use crate::analysis::Analysis;
use crate::error::NoPlan;
use crate::geom::{deg, dir, wrap, Point, Vec2, HALF_TURN};
use crate::part::Part;
use crate::plan::{Plan, PlanKind};
use crate::report::json::symmetry_deg;
use crate::report::plot::{colour, legend, n1, num, plural, poly_d, wrap_text, Key, Svg};
use crate::report::svg::common::{
    ang, full, loops_d, max_radius, no_plan_svg, part_loops, part_px,
};
use crate::report::trace::{plan_traces, TraceStep};
use std::fmt::Write;

/// The distance from `c` along `u` to the first crossing of the closed polyline `pts`
/// (the part's outline sampled), if any.
fn ray_hit(pts: &[Point], c: Point, u: Vec2) -> Option<f64> {
    let n = pts.len();
    let mut best: Option<f64> = None;
    for i in 0..n {
        let p = pts[i];
        let q = pts[(i + 1) % n];
        let e = q - p;
        let den = u.cross(e);
        if den.abs() < 1e-300 {
            continue;
        }
        let w = p - c;
        let t = w.cross(e) / den;
        let s = w.cross(u) / den;
        if t > 0.0 && (0.0..=1.0).contains(&s) && best.is_none_or(|b| t < b) {
            best = Some(t);
        }
    }
    best
}

/// Plan traces (Figs. 12 and 17): one column per start (world rotations in degrees),
/// a first row with the part at its start, then one row per action with the jaws at
/// the action's angle, the part before (dashed ghost) and after (filled), its
/// registration mark (an arrow fixed in the part), its turn, and in push-grasps
/// the pushing jaw. A part without a plan gets a "no plan" panel instead.
pub fn plan_svg(
    part: &Part,
    a: &Analysis,
    kind: PlanKind,
    plan: &Result<Plan, NoPlan>,
    starts_deg: &[f64],
) -> String {
    let (name, fname) = match kind {
        PlanKind::Squeeze => ("Squeeze plan", "squeeze"),
        PlanKind::PushGrasp => ("Push-grasp plan", "push-grasp"),
    };
    let title = format!("{name} for {}", a.name);
    let p = match plan {
        Ok(p) => p,
        Err(e) => return no_plan_svg(a, &title, fname, &e.reason),
    };
    let f = a.transfer(kind);
    let pd = deg(f.period).round();
    let starts: Vec<f64> = starts_deg.iter().map(|d| d.to_radians()).collect();
    let traces = plan_traces(f, p, &starts);

    // Each cell: a square drawing and a strip of text under it.
    let cell = 176.0;
    let strip = 30.0;
    let row_h = cell + strip;
    let label_w = 150.0;
    let head = 92.0;
    let cols = starts.len().max(1);
    let rows = p.actions.len() + 1;
    let w = (label_w + cell * cols as f64 + 20.0).max(760.0);
    let grid_bottom = head + row_h * rows as f64;
    let mut svg = Svg::new(
        w,
        grid_bottom + 150.0,
        &format!("plan-picture {fname}"),
        &title,
        &format!(
            "Traces of the {fname} plan: one column per initial orientation, one row per action; \
             the jaws at the action's world angle, the part before (dashed) and after (filled), \
             with a registration mark fixed in the part."
        ),
    );
    svg.heading(&title);
    let acts: Vec<String> = p
        .actions
        .iter()
        .map(|&x| format!("{}°", crate::report::plot::deg2(deg(x))))
        .collect();
    svg.note(
        (20.0, 46.0),
        &format!(
            "{} at world angles {}; oriented up to {}°, margin ±{}° per action, {}",
            plural(p.actions.len(), "action"),
            acts.join(", "),
            num(symmetry_deg(p.period, p.symmetry), 4),
            crate::report::plot::deg2(deg(p.margin)),
            if p.verified {
                "verified"
            } else {
                "NOT verified"
            }
        ),
    );

    // The part, drawn once in the defs at the cells' scale, about its center of mass:
    // its largest radius, a jaw and the arrow pushing it fit in half a cell.
    let r_max = max_radius(a);
    let scale = (0.5 * cell - 30.0) / r_max;
    let c = a.center_of_mass;
    let loops = part_loops(part, scale);
    let local = |q: Point| (scale * (q.x - c.x), -scale * (q.y - c.y));
    let d = loops_d(&part_px(&loops, local));
    // The registration mark: an arrow from the center of mass, fixed in the part, along
    // the direction (of 24, the x axis first) in which the part reaches farthest, so
    // that it stays on the part.
    let (psi, reach) = (0..24)
        .map(|k| {
            let psi = TAU_24 * k as f64;
            let r = ray_hit(&loops[0], c, dir(psi)).unwrap_or(0.0);
            (psi, r)
        })
        .fold((0.0, f64::NEG_INFINITY), |best, x| {
            if x.1 > 1.05 * best.1 {
                x
            } else {
                best
            }
        });
    let reach = if reach > 0.0 { reach } else { 0.5 * r_max };
    let mark = ((0.75 * reach).min(0.9 * r_max) * scale).max(8.0);
    let (mx, my) = (mark * psi.cos(), -mark * psi.sin());
    let id = format!("{fname}-");
    let _ = write!(
        svg,
        "<defs>\n<marker id=\"{id}arrow\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"6\" markerHeight=\"6\" orient=\"auto-start-reverse\"><path d=\"M0 0L10 5L0 10z\" fill=\"{ink}\"/></marker>\n\
         <marker id=\"{id}arrow-turn\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"5\" markerHeight=\"5\" orient=\"auto-start-reverse\"><path d=\"M0 0L10 5L0 10z\" fill=\"{turn}\"/></marker>\n\
         <marker id=\"{id}arrow-muted\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"6\" markerHeight=\"6\" orient=\"auto-start-reverse\"><path d=\"M0 0L10 5L0 10z\" fill=\"{muted}\"/></marker>\n\
         <g id=\"{id}part\"><path d=\"{d}\" fill=\"{fill}\" fill-rule=\"evenodd\" stroke=\"{line}\" stroke-width=\"1.2\" stroke-linejoin=\"round\"/>\
         <path d=\"M0 0L{mx} {my}\" stroke=\"{ink}\" stroke-width=\"2.2\" marker-end=\"url(#{id}arrow)\"/><circle r=\"2.2\" fill=\"{ink}\"/></g>\n\
         <g id=\"{id}ghost\"><path d=\"{d}\" fill=\"none\" stroke=\"{muted}\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\
         <path d=\"M0 0L{mx} {my}\" stroke=\"{muted}\" stroke-width=\"1.4\" stroke-dasharray=\"3 2\" marker-end=\"url(#{id}arrow-muted)\"/></g>\n",
        ink = colour::INK,
        muted = GHOST,
        turn = colour::PLAN_TEXT,
        fill = colour::PART_FILL,
        line = colour::PART_LINE,
        mx = n1(mx),
        my = n1(my),
    );
    // One clip rectangle per cell: long jaws stay inside their cell.
    for j in 0..cols {
        for r in 0..rows {
            let _ = writeln!(
                svg,
                "<clipPath id=\"{id}c{j}-{r}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
                n1(label_w + cell * j as f64 + 2.0),
                n1(head + row_h * r as f64 + 2.0),
                n1(cell - 4.0),
                n1(cell - 4.0)
            );
        }
    }
    svg.raw("</defs>\n");

    // Column heads and row labels.
    for (j, s) in starts_deg.iter().enumerate() {
        let x = label_w + cell * (j as f64 + 0.5);
        svg.text(
            (x, head - 24.0),
            &format!("trace {}", j + 1),
            "text-anchor=\"middle\" font-weight=\"bold\"",
        );
        svg.text(
            (x, head - 8.0),
            &format!("start φ₀ = {}°", num(*s, 4)),
            "text-anchor=\"middle\" font-size=\"12\"",
        );
    }
    for r in 0..rows {
        let y = head + row_h * r as f64 + 0.5 * cell;
        if r == 0 {
            svg.text((20.0, y - 6.0), "start", "font-weight=\"bold\"");
            svg.note((20.0, y + 12.0), "the part at φ₀");
        } else {
            svg.text(
                (20.0, y - 6.0),
                &format!("{} {r}", kind.name()),
                "font-weight=\"bold\"",
            );
            svg.text(
                (20.0, y + 12.0),
                &format!(
                    "gripper α = {}°",
                    crate::report::plot::deg2(deg(p.actions[r - 1]))
                ),
                "font-size=\"12\"",
            );
        }
    }

    let use_part = |svg: &mut Svg, what: &str, cx: f64, cy: f64, phi: f64| {
        let _ = writeln!(
            svg,
            "<use xlink:href=\"#{id}{what}\" transform=\"translate({} {}) rotate({})\"/>",
            n1(cx),
            n1(cy),
            num(-deg(phi), 3)
        );
    };
    let cell_text = |svg: &mut Svg, x: f64, y: f64, s: &str| {
        svg.text(
            (x, y),
            s,
            &format!(
                "font-size=\"11\" text-anchor=\"middle\" fill=\"{}\"",
                colour::MUTED
            ),
        );
    };
    for (j, tr) in traces.iter().enumerate() {
        let x0 = label_w + cell * j as f64;
        let cx = x0 + 0.5 * cell;
        // Start row.
        svg.open(&format!(
            "class=\"trace-start\" data-start-deg=\"{}\"",
            starts_deg[j]
        ));
        svg.rect(
            x0 + 2.0,
            head + 2.0,
            cell - 4.0,
            cell - 4.0,
            "fill=\"#fafafa\" stroke=\"#e2e2e2\"",
        );
        use_part(&mut svg, "part", cx, head + 0.5 * cell, starts[j]);
        cell_text(
            &mut svg,
            cx,
            head + cell + 12.0,
            &format!("φ = {}°", ang(starts[j], 360.0)),
        );
        svg.close();
        for (i, st) in tr.iter().enumerate() {
            let y0 = head + row_h * (i + 1) as f64;
            let cy = y0 + 0.5 * cell;
            svg.open(&format!(
                "class=\"trace-cell\" data-start-deg=\"{}\" data-action=\"{}\" data-alpha-deg=\"{}\" \
                 data-theta-deg=\"{}\" data-theta-after-deg=\"{}\" data-phi-before-deg=\"{}\" data-phi-after-deg=\"{}\"",
                starts_deg[j],
                i + 1,
                full(st.action),
                full(st.theta_before),
                full(st.theta_after),
                wrap(deg(st.phi_before), 360.0),
                wrap(deg(st.phi_after), 360.0),
            ));
            svg.rect(
                x0 + 2.0,
                y0 + 2.0,
                cell - 4.0,
                cell - 4.0,
                "fill=\"#ffffff\" stroke=\"#e2e2e2\"",
            );
            svg.open(&format!("clip-path=\"url(#{id}c{j}-{})\"", i + 1));
            use_part(&mut svg, "ghost", cx, cy, st.phi_before);
            use_part(&mut svg, "part", cx, cy, st.phi_after);
            draw_cell_jaws(&mut svg, a, st, kind, (cx, cy), scale, r_max, &id);
            // The turn: an arc about the center of mass from the mark before to after.
            let turn = st.turn();
            if turn.abs() > 0.5f64.to_radians() {
                let rho = (0.6 * mark).max(0.3 * r_max * scale);
                let (b, e) = (st.phi_before + psi, st.phi_after + psi);
                let p0 = (cx + rho * b.cos(), cy - rho * b.sin());
                let p1 = (cx + rho * e.cos(), cy - rho * e.sin());
                let large = u8::from(turn.abs() > std::f64::consts::PI);
                let sweep = u8::from(turn < 0.0);
                svg.path(
                    &format!(
                        "M{} {}A{r} {r} 0 {large} {sweep} {} {}",
                        n1(p0.0),
                        n1(p0.1),
                        n1(p1.0),
                        n1(p1.1),
                        r = n1(rho)
                    ),
                    &format!(
                        "class=\"turn\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\" marker-end=\"url(#{id}arrow-turn)\"",
                        colour::PLAN_TEXT
                    ),
                );
            }
            svg.close();
            cell_text(
                &mut svg,
                cx,
                y0 + cell + 12.0,
                &format!(
                    "θ {}° → {}°",
                    ang(st.theta_before, pd),
                    ang(st.theta_after, pd)
                ),
            );
            cell_text(
                &mut svg,
                cx,
                y0 + cell + 25.0,
                &format!(
                    "turn {}{}°",
                    if turn > 0.0 { "+" } else { "" },
                    num(deg(turn), 1)
                ),
            );
            svg.close();
        }
        if let Some(last) = tr.last() {
            svg.text(
                (cx, grid_bottom + 16.0),
                &format!("ends at φ = {}°", ang(last.phi_after, 360.0)),
                "text-anchor=\"middle\" font-size=\"12\" font-weight=\"bold\" class=\"trace-final\"",
            );
        }
    }
    let t = symmetry_deg(p.period, p.symmetry);
    svg.text(
        (20.0, grid_bottom + 42.0),
        &format!(
            "Every trace ends with the jaws at θ = {}° in the part's frame{}.",
            crate::report::plot::deg2(deg(p.final_angle)),
            if t < 359.999 {
                format!(
                    ", so the part ends oriented up to its symmetry of {}°",
                    num(t, 4)
                )
            } else {
                ", so the part ends in one orientation".to_string()
            }
        ),
        "font-size=\"12\"",
    );
    let mut entries = vec![
        (
            Key::Fill(colour::PART_FILL, colour::PART_LINE),
            "part after the action",
        ),
        (Key::Line(GHOST, 1.0, "4 3"), "part before"),
        (
            Key::Line(colour::INK, 2.2, ""),
            "registration mark (fixed in the part)",
        ),
        (Key::Line(colour::PLAN_TEXT, 1.8, ""), "the part's turn"),
        (Key::Fill("#555555", colour::INK), "jaw"),
    ];
    if kind == PlanKind::PushGrasp {
        entries.push((Key::Fill(colour::PUSH, colour::INK), "pushing jaw"));
    }
    let y = legend(&mut svg, 20.0, grid_bottom + 70.0, w - 20.0, &entries);
    for (k, line) in wrap_text(
        "World angles, counterclockwise. The part turns about its center of mass; θ = α − φ is the \
         jaw direction in the part's frame, before and after the action (the transfer function's θ and θ').",
        130,
    )
    .iter()
    .enumerate()
    {
        svg.text(
            (20.0, y + 24.0 + 15.0 * k as f64),
            line,
            &format!("font-size=\"11\" fill=\"{}\"", colour::MUTED),
        );
    }
    svg.h = y + 60.0;
    svg.finish()
}

/// A 24th of a turn.
const TAU_24: f64 = std::f64::consts::TAU / 24.0;

/// The colour of the part before an action.
const GHOST: &str = "#8c8c8c";

/// The jaws of one trace cell, at world angle `α`, touching the part after the action.
#[allow(clippy::too_many_arguments)]
fn draw_cell_jaws(
    svg: &mut Svg,
    a: &Analysis,
    st: &TraceStep,
    kind: PlanKind,
    (cx, cy): (f64, f64),
    scale: f64,
    r_max: f64,
    id: &str,
) {
    let al = st.action;
    // World directions in screen pixels (y down).
    let t = (al.cos(), -al.sin());
    let n = (-al.sin(), -al.cos());
    let d_plus = a.radius_at(st.theta_after) * scale;
    let d_minus = a.radius_at(st.theta_after + HALF_TURN) * scale;
    let half = 1.3 * r_max * scale;
    let thick = 6.0;
    let plate = |off: f64, out: f64| -> Vec<(f64, f64)> {
        let b = (cx + n.0 * off, cy + n.1 * off);
        vec![
            (b.0 - t.0 * half, b.1 - t.1 * half),
            (b.0 + t.0 * half, b.1 + t.1 * half),
            (b.0 + t.0 * half + n.0 * out, b.1 + t.1 * half + n.1 * out),
            (b.0 - t.0 * half + n.0 * out, b.1 - t.1 * half + n.1 * out),
        ]
    };
    let push = kind == PlanKind::PushGrasp;
    svg.open(&format!("class=\"jaws\" data-alpha-deg=\"{}\"", full(al)));
    svg.path(
        &poly_d(&plate(d_plus, thick), true),
        &format!(
            "class=\"{}\" fill=\"{}\" stroke=\"{}\" stroke-width=\"0.8\"",
            if push { "jaw pushing-jaw" } else { "jaw" },
            if push { colour::PUSH } else { "#555555" },
            colour::INK
        ),
    );
    svg.path(
        &poly_d(&plate(-d_minus, -thick), true),
        &format!(
            "class=\"jaw\" fill=\"#555555\" stroke=\"{}\" stroke-width=\"0.8\"",
            colour::INK
        ),
    );
    // Arrows: the jaws close; in a push-grasp the pushing jaw moves first, along −n.
    let along = 0.5 * r_max * scale;
    let mut arrow = |off: f64, sign: f64, len: f64| {
        let at = |k: f64| {
            (
                cx + n.0 * (off + sign * k) + t.0 * along,
                cy + n.1 * (off + sign * k) + t.1 * along,
            )
        };
        svg.line(
            at(thick + 3.0 + len),
            at(thick + 2.0),
            &format!(
                "stroke=\"{}\" stroke-width=\"1.5\" marker-end=\"url(#{id}arrow)\"",
                colour::INK
            ),
        );
    };
    arrow(d_plus, 1.0, if push { 16.0 } else { 10.0 });
    if !push {
        arrow(-d_minus, -1.0, 10.0);
    }
    svg.close();
}
