//! `squeeze.svg`, `push.svg`, `push_grasp.svg`: a transfer function as steps and
//! ramps, with the planner's intervals shaded (Fig. 2 bottom, Figs. 11, 15, 16).

use crate::analysis::Analysis;
use crate::error::NoPlan;
use crate::geom::{deg, wrap};
use crate::plan::Plan;
use crate::report::json::symmetry_deg;
use crate::report::plot::{
    colour, legend, n1, num, plural, poly_d, simplify, wrap_text, Anchor, Axes, Key, Labels, Svg,
};
use crate::report::svg::common::{ang, degree_ticks, full, snap, windows, Px, PIXEL_TOL};
use crate::transfer::{PieceKind, Transfer, TransferKind, TransferPiece};
use std::fmt::Write;

fn transfer_of(a: &Analysis, kind: TransferKind) -> &Transfer {
    match kind {
        TransferKind::Squeeze => &a.squeeze,
        TransferKind::Push => &a.push,
        TransferKind::PushGrasp => &a.push_grasp,
    }
}

/// More pieces than this and the end dots and step labels are left off.
const PIECE_DOT_LIMIT: usize = 80;

const PIECE_LABEL_LIMIT: usize = 16;

/// More pieces than this (about one per two pixels) and they are drawn as one
/// staircase simplified to the picture's resolution, not one by one.
const PIECE_LIMIT: usize = 270;

/// A piece's graph in the picture, one segment a window of [`windows`]: the window
/// `(x0, x1, shift)` (radians) and its ends in pixels.
fn segments(piece: &TransferPiece, period: f64, ax: &Axes) -> Vec<((f64, f64, f64), Px, Px)> {
    windows(piece.from, piece.to, period)
        .into_iter()
        .map(|(x0, x1, s)| {
            let (y0, y1) = match piece.kind {
                PieceKind::Step { to } => (snap(to, period), snap(to, period)),
                PieceKind::Ramp => (x0, x1),
            };
            ((x0, x1, s), ax.p(deg(x0), deg(y0)), ax.p(deg(x1), deg(y1)))
        })
        .collect()
}

/// Pieces too dense to draw one by one: the graph as polylines (steps joined by their
/// jumps where these are under 12 px, broken elsewhere), simplified to the picture.
fn dense_pieces(svg: &mut Svg, f: &Transfer, ax: &Axes) {
    let period = f.period;
    let steps = f
        .pieces
        .iter()
        .filter(|p| matches!(p.kind, PieceKind::Step { .. }))
        .count();
    let _ = writeln!(
        svg,
        "<g class=\"pieces-dense\" data-count=\"{}\" data-steps=\"{steps}\" data-ramps=\"{}\">",
        f.pieces.len(),
        f.pieces.len() - steps
    );
    let mut lines: Vec<Vec<Px>> = Vec::new();
    let mut cur: Vec<Px> = Vec::new();
    for piece in &f.pieces {
        for (_, p0, p1) in segments(piece, period, ax) {
            if let Some(&last) = cur.last() {
                let (dx, dy): (f64, f64) = (p0.0 - last.0, p0.1 - last.1);
                if dx.abs() > 0.5 || dy.abs() > 12.0 {
                    lines.push(std::mem::take(&mut cur));
                }
            }
            cur.push(p0);
            cur.push(p1);
        }
    }
    lines.push(cur);
    let mut d = String::new();
    for l in &lines {
        d.push_str(&poly_d(&simplify(l, PIXEL_TOL), false));
    }
    svg.path(
        &d,
        &format!(
            "fill=\"none\" stroke=\"{}\" stroke-width=\"2\" stroke-linejoin=\"round\"",
            colour::CURVE
        ),
    );
    svg.close();
    svg.note(
        (ax.left + 8.0, ax.bottom() - 10.0),
        &format!(
            "{} pieces, too dense to draw one by one: the staircase at the picture's resolution",
            f.pieces.len()
        ),
    );
}

/// A transfer function as steps and ramps (Fig. 2 bottom, Figs. 11, 15, 16), with the
/// intervals that `plan` chose shaded. For the push function the plan is the
/// push-grasp plan, whose first phase it is.
pub fn transfer_svg(
    a: &Analysis,
    kind: TransferKind,
    plan: Option<&Result<Plan, NoPlan>>,
) -> String {
    let f = transfer_of(a, kind);
    let (name, sym, fname) = match kind {
        TransferKind::Squeeze => ("Squeeze function", "S", "squeeze"),
        TransferKind::Push => ("Push function", "P", "push"),
        TransferKind::PushGrasp => ("Push-grasp function", "G", "push-grasp"),
    };
    let period = f.period;
    let pd = deg(period).round();
    let (w, h) = (700.0, 760.0);
    let title = format!("{name} {sym} of {}", a.name);
    let mut svg = Svg::new(
        w,
        h,
        &format!("transfer-picture {fname}"),
        &title,
        &format!(
            "{name}: the jaw direction after the action against the jaw direction before it, \
             over [0°, {pd}°), as steps (left-closed, right-open) and ramps, with the intervals \
             that the planner chose shaded."
        ),
    );
    svg.heading(&title);
    svg.note(
        (20.0, 45.0),
        &format!(
            "{}; symmetry period {}°",
            plural(f.pieces.len(), "piece"),
            num(symmetry_deg(f.period, f.symmetry), 4)
        ),
    );
    // The planner's intervals: the stages whose interval is narrower than the
    // symmetry period (the first action takes every orientation).
    let mut notes: Vec<String> = Vec::new();
    let mut shaded: Vec<(usize, f64, f64, f64, &'static str)> = Vec::new();
    if let Some(res) = plan {
        match res {
            Ok(p) => {
                for (i, st) in p.stages.iter().enumerate() {
                    let (lo, hi) = st.interval;
                    if hi - lo < p.symmetry - 1e-9 {
                        shaded.push((i + 1, lo, hi, p.symmetry, p.kind.name()));
                    }
                }
                let what = if kind == TransferKind::Push {
                    "the push-grasp plan's intervals (the push is its first phase)"
                } else {
                    "the plan's intervals"
                };
                if shaded.is_empty() {
                    notes.push(format!(
                        "{} plan of {}: the first action takes every orientation, nothing to shade",
                        p.kind.name(),
                        plural(p.actions.len(), "action"),
                    ));
                } else {
                    notes.push(format!("shaded: {what}; action 1 takes every orientation"));
                }
            }
            Err(e) => notes.push(format!("no plan: {}", e.reason)),
        }
    }
    let bar_h = 15.0;
    let ax = Axes {
        left: 90.0,
        top: 64.0 + bar_h * shaded.len() as f64 + if shaded.is_empty() { 0.0 } else { 6.0 },
        width: 540.0,
        height: 540.0,
        x_lo: 0.0,
        x_hi: pd,
        y_lo: 0.0,
        y_hi: pd,
    };
    for (k, &(action, lo, hi, t, plan_kind)) in shaded.iter().enumerate() {
        let copies = ((period / t).round() as usize).max(1);
        let end = crate::report::plot::deg2(deg(lo).rem_euclid(pd) + deg(hi - lo));
        svg.open(&format!(
            "class=\"plan-interval\" data-plan=\"{plan_kind}\" data-action=\"{action}\" data-from-deg=\"{}\" data-to-deg=\"{}\"",
            full(lo),
            full(hi)
        ));
        let _ = writeln!(
            svg,
            "<title>action {action} accepts θ in [{}°, {end}°)</title>",
            ang(lo, pd)
        );
        let bar_y = 60.0 + bar_h * k as f64;
        for m in 0..copies {
            let s = m as f64 * t;
            for (x0, x1, _) in windows(lo + s, hi + s, period) {
                let (p0, p1) = (ax.px(deg(x0)), ax.px(deg(x1)));
                svg.rect(
                    p0,
                    ax.top,
                    p1 - p0,
                    ax.height,
                    &format!("fill=\"{}\" fill-opacity=\"0.12\"", colour::PLAN),
                );
                let mut edges = String::new();
                for (x, p) in [(x0, p0), (x1, p1)] {
                    if x > 0.0 && x < period {
                        let _ = write!(edges, "M{} {}V{}", n1(p), n1(ax.top), n1(ax.bottom()));
                    }
                }
                if !edges.is_empty() {
                    svg.path(
                        &edges,
                        &format!(
                            "stroke=\"{}\" stroke-width=\"1\" stroke-dasharray=\"5 3\" stroke-opacity=\"0.8\"",
                            colour::PLAN_TEXT
                        ),
                    );
                }
                svg.rect(
                    p0,
                    bar_y + 3.0,
                    p1 - p0,
                    bar_h - 6.0,
                    &format!("fill=\"{}\" fill-opacity=\"0.75\"", colour::PLAN),
                );
            }
        }
        svg.text(
            (ax.left - 8.0, bar_y + bar_h - 4.0),
            &format!("action {action}"),
            &format!(
                "font-size=\"11\" text-anchor=\"end\" fill=\"{}\"",
                colour::PLAN_TEXT
            ),
        );
        svg.close();
        notes.push(format!(
            "action {action} accepts θ ∈ [{}°, {end}°){}",
            ang(lo, pd),
            if copies > 1 {
                format!(" and its copies every {}°", num(deg(t), 4))
            } else {
                String::new()
            }
        ));
    }

    ax.draw(
        &mut svg,
        "jaw direction θ before the action (part frame)",
        &format!("θ' = {sym}(θ) after the action"),
        degree_ticks(pd),
        Some(degree_ticks(pd)),
    );
    // θ' = θ for reference.
    svg.line(
        ax.p(0.0, 0.0),
        ax.p(pd, pd),
        &format!(
            "stroke=\"{}\" stroke-width=\"1\" stroke-dasharray=\"3 4\"",
            colour::MUTED
        ),
    );

    let dots = f.pieces.len() <= PIECE_DOT_LIMIT;
    let label = f.pieces.len() <= PIECE_LABEL_LIMIT;
    let mut labels = Labels::within([ax.left, ax.top, ax.right(), ax.bottom()]);
    if label {
        for piece in &f.pieces {
            for (_, p0, p1) in segments(piece, period, &ax) {
                labels.block_line(&[p0, p1], false);
                labels.block([p0.0 - 4.0, p0.1 - 4.0, p0.0 + 4.0, p0.1 + 4.0]);
                labels.block([p1.0 - 4.0, p1.1 - 4.0, p1.0 + 4.0, p1.1 + 4.0]);
            }
        }
    }
    // Where F jumps (in the picture, wrapped): a step's ends get dots only there.
    let k = f.pieces.len();
    let jumps: Vec<bool> = f
        .pieces
        .iter()
        .map(|p| {
            let d = wrap(f.eval(p.from) - f.eval_left(p.from), period);
            d.min(period - d) > 1e-9
        })
        .collect();
    if f.pieces.len() > PIECE_LIMIT {
        dense_pieces(&mut svg, f, &ax);
    } else {
        for (i, piece) in f.pieces.iter().enumerate() {
            let (class, extra) = match piece.kind {
                PieceKind::Step { to } => (
                    "piece step",
                    format!(" data-to-angle-deg=\"{}\"", deg(snap(to, period))),
                ),
                PieceKind::Ramp => ("piece ramp", String::new()),
            };
            svg.open(&format!(
                "class=\"{class}\" data-from-deg=\"{}\" data-to-deg=\"{}\"{extra}",
                full(piece.from),
                full(piece.to)
            ));
            let segs = segments(piece, period, &ax);
            let mut d = String::new();
            let mut ends = Vec::new();
            for &((x0, x1, s), p0, p1) in &segs {
                let _ = write!(d, "M{} {}L{} {}", n1(p0.0), n1(p0.1), n1(p1.0), n1(p1.1));
                // End dots only at the piece's real ends, not where it wraps.
                if (x0 + s - piece.from).abs() < 1e-12 && jumps[i] {
                    ends.push((p0, true));
                }
                if (x1 + s - piece.to).abs() < 1e-12 && jumps[(i + 1) % k] {
                    ends.push((p1, false));
                }
            }
            let col = match piece.kind {
                PieceKind::Step { .. } => colour::CURVE,
                PieceKind::Ramp => colour::RAMP,
            };
            svg.path(
                &d,
                &format!(
                    "fill=\"none\" stroke=\"{col}\" stroke-width=\"3\" stroke-linecap=\"butt\""
                ),
            );
            if dots && matches!(piece.kind, PieceKind::Step { .. }) {
                for (p, closed) in ends {
                    svg.circle(
                        p,
                        3.6,
                        &if closed {
                            format!("fill=\"{col}\"")
                        } else {
                            format!("fill=\"#ffffff\" stroke=\"{col}\" stroke-width=\"1.6\"")
                        },
                    );
                }
            }
            if label {
                if let Some(&((x0, x1, _), _, _)) = segs
                    .iter()
                    .max_by(|p, q| (p.0 .1 - p.0 .0).total_cmp(&(q.0 .1 - q.0 .0)))
                {
                    let (text, y) = match piece.kind {
                        PieceKind::Step { to } => {
                            (format!("→ {}°", ang(to, pd)), deg(snap(to, period)))
                        }
                        PieceKind::Ramp => ("ramp θ' = θ".to_string(), deg(0.5 * (x0 + x1))),
                    };
                    let mid = ax.px(0.5 * deg(x0 + x1));
                    let py = ax.py(y);
                    let cand = [
                        ((mid, py - 8.0), Anchor::Middle),
                        ((mid, py + 18.0), Anchor::Middle),
                        ((mid + 10.0, py + 4.0), Anchor::Start),
                        ((mid - 10.0, py + 4.0), Anchor::End),
                        ((mid, py - 22.0), Anchor::Middle),
                        ((mid, py + 32.0), Anchor::Middle),
                        ((ax.px(deg(x0)) + 4.0, py - 8.0), Anchor::Start),
                        ((ax.px(deg(x1)) - 4.0, py - 8.0), Anchor::End),
                    ];
                    labels.place_text(&mut svg, &cand, &text, col);
                }
            }
            svg.close();
        }
    }
    let has_step = f
        .pieces
        .iter()
        .any(|p| matches!(p.kind, PieceKind::Step { .. }));
    let has_ramp = f.pieces.iter().any(|p| p.kind == PieceKind::Ramp);
    let entries: Vec<(Key, &str)> = [
        (has_step, Key::Line(colour::CURVE, 3.0, ""), "step"),
        (
            has_step && dots,
            Key::Dot(colour::CURVE, true),
            "included end",
        ),
        (
            has_step && dots,
            Key::Dot(colour::CURVE, false),
            "excluded end",
        ),
        (has_ramp, Key::Line(colour::RAMP, 3.0, ""), "ramp"),
        (true, Key::Line(colour::MUTED, 1.0, "3 4"), "θ' = θ"),
        (
            !shaded.is_empty(),
            Key::Band(colour::PLAN, 0.3),
            "the planner's interval",
        ),
    ]
    .into_iter()
    .filter_map(|(show, k, l)| show.then_some((k, l)))
    .collect();
    let y = legend(&mut svg, ax.left, ax.bottom() + 66.0, w - 20.0, &entries);
    let mut ny = y + 22.0;
    for note in notes.iter().take(8) {
        let is_no_plan = note.starts_with("no plan");
        for line in wrap_text(note, 95) {
            svg.text(
                (ax.left, ny),
                &line,
                &format!(
                    "font-size=\"12\" fill=\"{}\"{}",
                    if is_no_plan {
                        colour::MAX
                    } else {
                        colour::PLAN_TEXT
                    },
                    if is_no_plan { " class=\"no-plan\"" } else { "" }
                ),
            );
            ny += 16.0;
        }
    }
    svg.h = svg.h.max(ny + 4.0);
    svg.finish()
}
