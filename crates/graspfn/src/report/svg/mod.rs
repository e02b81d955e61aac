//! The report's pictures, each an SVG document as a `String`:
//!
//! * [`part_svg`]: the part with its hull, center of mass, the contact chord of every
//!   diameter extremum and the jaws at the first minimum (Figs. 7, 10); beside it the
//!   radius extrema as lines from the center of mass (Fig. 14);
//! * [`function_svg`]: the diameter or radius function with its extrema and ramps
//!   (Fig. 2 top);
//! * [`transfer_svg`]: a squeeze, push or push-grasp function as steps and ramps, with
//!   the planner's intervals shaded (Fig. 2 bottom, Figs. 11, 15, 16);
//! * [`plan_svg`]: traces of a plan from several initial orientations (Figs. 12, 17).
//!
//! Every mark that a reader or a test may look for carries a `class` and `data-*`
//! attributes: `class="extremum max"` (or `min`) with `data-angle-deg`, `class="ramp"`,
//! `class="piece step"`, `class="plan-interval"`, `class="trace-cell"`,
//! `class="no-plan"`. Angles in `data-*` attributes are degrees in full precision.

use crate::analysis::Analysis;
use crate::error::NoPlan;
use crate::extrema::{Extrema, Extremum, Kind};
use crate::geom::{deg, dir, wrap, wrap_snap, Point, Vec2, HALF_TURN};
use crate::hull::feature::Edge;
use crate::part::Part;
use crate::plan::{Plan, PlanKind};
use crate::report::json::symmetry_deg;
use crate::report::json::STEP_SNAP;
use crate::report::plot::{
    colour, com_symbol, esc, legend, loop_points, n1, nice_ticks, num, plural, poly_d, simplify,
    simplify_closed, triangle_d, unit, wrap_text, Anchor, Axes, Frame, Key, Labels, Svg,
};
use crate::report::trace::{plan_traces, TraceStep};
use crate::transfer::{PieceKind, Transfer, TransferKind};
use std::f64::consts::FRAC_PI_2;
use std::fmt::Write;

/// A point in pixels.
type Px = (f64, f64);

/// Drawn curves are simplified to this distance, in pixels.
const PIXEL_TOL: f64 = 0.3;

/// More extrema than this and their labels are left off (the markers stay).
const LABEL_LIMIT: usize = 40;

/// More extrema than this (about one per two pixels of the plot) and they are marked
/// per pixel column, not one by one: finer marks could not be told apart.
const MARK_LIMIT: usize = 360;

/// More chords or lines than this in the part picture and an even sample is drawn.
const CHORD_LIMIT: usize = 48;

/// Extrema too dense to mark one by one (the envelope of the curve shows them): their
/// counts, and a note.
fn dense_extrema(svg: &mut Svg, e: &Extrema, fname: &str, ax: &Axes) {
    let maxima = e.extrema.iter().filter(|x| x.kind == Kind::Max).count();
    let _ = writeln!(
        svg,
        "<g class=\"extrema-dense\" data-function=\"{fname}\" data-count=\"{}\" data-max-count=\"{maxima}\" data-min-count=\"{}\"></g>",
        e.extrema.len(),
        e.extrema.len() - maxima
    );
    let note = format!(
        "{} extrema, one every {}° on average: too dense to mark one by one; the band is the \
         function's range in each pixel column",
        e.extrema.len(),
        num(deg(e.period) / e.extrema.len() as f64, 3)
    );
    for (k, line) in wrap_text(&note, 100).iter().enumerate() {
        svg.text(
            (ax.left + 8.0, ax.top + 16.0 + 15.0 * k as f64),
            line,
            &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
        );
    }
}

/// The band of a function's range over each pixel column: upper edge left to right,
/// lower edge back, from the samples `px` (pixels, increasing x) and the extrema.
fn envelope(px: &[Px], e: &Extrema, ax: &Axes) -> Vec<Px> {
    let cols = ax.width.ceil() as usize + 1;
    let mut lo = vec![f64::NEG_INFINITY; cols];
    let mut hi = vec![f64::INFINITY; cols];
    let mut put = |x: f64, y: f64| {
        let c = ((x - ax.left).floor().max(0.0) as usize).min(cols - 1);
        lo[c] = lo[c].max(y);
        hi[c] = hi[c].min(y);
    };
    for &(x, y) in px {
        put(x, y);
    }
    for x in &e.extrema {
        let (x, y) = ax.p(deg(x.angle), x.value);
        put(x, y);
    }
    let mut upper = Vec::with_capacity(cols);
    let mut lower = Vec::with_capacity(cols);
    for c in 0..cols {
        if hi[c].is_finite() {
            let x = (ax.left + c as f64 + 0.5).min(ax.right());
            upper.push((x, hi[c]));
            lower.push((x, lo[c]));
        }
    }
    let mut out = simplify(&upper, PIXEL_TOL);
    lower.reverse();
    out.extend(simplify(&lower, PIXEL_TOL));
    out
}

/// The first letter in upper case.
fn capital(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// `deg(x)` wrapped into `[0, period_deg)` and written with two decimals.
fn ang(x: f64, period_deg: f64) -> String {
    let mut v = wrap(deg(x), period_deg);
    if period_deg - v < 0.005 {
        v = 0.0;
    }
    crate::report::plot::deg2(v)
}

/// A step target in `[0, period)` (see [`wrap_snap`]).
fn snap(x: f64, period: f64) -> f64 {
    wrap_snap(x, period, STEP_SNAP)
}

/// A full-precision degree value for `data-*` attributes.
fn full(x: f64) -> String {
    let v = deg(x);
    if v == 0.0 {
        "0".into()
    } else {
        format!("{v}")
    }
}

/// The largest distance from the center of mass to a supporting line (the maximum of
/// `r`), from the hull's vertices: the part turns inside this circle.
pub fn max_radius(a: &Analysis) -> f64 {
    let c = a.center_of_mass;
    let mut r = a
        .hull
        .vertices
        .iter()
        .map(|&v| (v - c).hypot())
        .fold(0.0, f64::max);
    for e in &a.hull.edges {
        if let Edge::Arc(arc) = e {
            for k in 0..=16 {
                r = r.max((arc.bez.point(k as f64 / 16.0) - c).hypot());
            }
        }
    }
    r.max(1e-300)
}

/// The part's outline and holes, sampled for a picture at `scale` pixels per unit.
fn part_loops(part: &Part, scale: f64) -> Vec<Vec<Point>> {
    part.loops().map(|l| loop_points(&l.arcs, scale)).collect()
}

/// The hull's outline, sampled for a picture at `scale` pixels per unit.
fn hull_points(a: &Analysis, scale: f64) -> Vec<Point> {
    a.hull.outline_points_by(|arc| {
        let coarse: f64 = (0..16)
            .map(|k| {
                (arc.bez.point((k + 1) as f64 / 16.0) - arc.bez.point(k as f64 / 16.0)).hypot()
            })
            .sum();
        ((coarse * scale / 1.5).ceil() as usize).clamp(4, 2048)
    })
}

/// The part's loops in the pixels of `to_px`, simplified to the picture's resolution.
fn part_px(loops: &[Vec<Point>], to_px: impl Fn(Point) -> (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    loops
        .iter()
        .map(|l| {
            let px: Vec<(f64, f64)> = l.iter().map(|&p| to_px(p)).collect();
            simplify_closed(&px, PIXEL_TOL)
        })
        .collect()
}

/// Path data of loops (outline and holes, for `fill-rule="evenodd"`).
fn loops_d(loops: &[Vec<(f64, f64)>]) -> String {
    loops.iter().map(|l| poly_d(l, true)).collect()
}

/// The two jaw plates at jaw direction `theta` (part frame), touching the hull: each a
/// quadrilateral whose inner edge lies on a supporting line. Returned in part units:
/// `[+n plate, −n plate]`, each four corners.
fn jaw_plates(a: &Analysis, theta: f64, half_len: f64, thick: f64) -> [[Point; 4]; 2] {
    let phi = theta + FRAC_PI_2;
    let n = dir(phi);
    let t = dir(theta);
    let c = a.center_of_mass.to_vec2().dot(t);
    let h1 = a.hull.support_value(phi);
    let h2 = -a.hull.support_value(phi + HALF_TURN);
    let plate = |h: f64, out: f64| -> [Point; 4] {
        let base = n * h;
        let p = |along: f64, off: f64| (base + t * along + n * off).to_point();
        [
            p(c - half_len, 0.0),
            p(c + half_len, 0.0),
            p(c + half_len, out),
            p(c - half_len, out),
        ]
    };
    [plate(h1, thick), plate(h2, -thick)]
}

/// A nice length for a scale bar of about `target` units.
fn nice_length(target: f64) -> f64 {
    let (_, _, step) = nice_ticks(0.0, target, 1);
    if step > target * 1.5 {
        step / 2.0
    } else {
        step
    }
}

/// A small sign of the part's frame (x and y arrows) and a scale bar, at `(x, y)`.
fn frame_sign(svg: &mut Svg, x: f64, y: f64, f: &Frame, unit: &str) {
    svg.open("class=\"frame-sign\" font-size=\"11\"");
    let ink = colour::INK;
    svg.path(
        &format!(
            "M{x0} {y0}h26M{x0} {y0}v-26M{x1} {y0}l-5 -3v6zM{x0} {y1}l-3 5h6z",
            x0 = n1(x),
            y0 = n1(y),
            x1 = n1(x + 28.0),
            y1 = n1(y - 28.0)
        ),
        &format!("stroke=\"{ink}\" stroke-width=\"1.2\" fill=\"{ink}\""),
    );
    svg.text((x + 32.0, y + 4.0), "x", "font-style=\"italic\"");
    svg.text((x - 3.0, y - 33.0), "y", "font-style=\"italic\"");
    let len = nice_length(60.0 / f.scale);
    let px = len * f.scale;
    let bx = x + 52.0;
    svg.path(
        &format!("M{} {}v4h{}v-4", n1(bx), n1(y - 4.0), n1(px),),
        &format!("stroke=\"{ink}\" stroke-width=\"1.2\" fill=\"none\""),
    );
    svg.text(
        (bx + 0.5 * px, y - 8.0),
        &format!("{}{unit}", num(len, 6)),
        "text-anchor=\"middle\"",
    );
    svg.close();
}

/// Candidate label positions around a point, outward along `out` (a pixel direction)
/// first, then around.
fn around(p: (f64, f64), out: (f64, f64), gap: f64) -> Vec<((f64, f64), Anchor)> {
    let len = (out.0 * out.0 + out.1 * out.1).sqrt().max(1e-12);
    let (ux, uy) = (out.0 / len, out.1 / len);
    let mut c = Vec::new();
    for k in [1.0, 1.8, 2.8, 4.0] {
        let q = (p.0 + ux * gap * k, p.1 + uy * gap * k + 4.0);
        let anchor = if ux > 0.35 {
            Anchor::Start
        } else if ux < -0.35 {
            Anchor::End
        } else {
            Anchor::Middle
        };
        c.push((q, anchor));
        c.push(((q.0, q.1 + 14.0), anchor));
        c.push(((q.0, q.1 - 14.0), anchor));
    }
    c
}

/// The part picture: the diameter extrema on the left, the radius extrema on the right.
pub fn part_svg(part: &Part, a: &Analysis) -> String {
    let u = unit(a);
    let (w, h) = (960.0, 600.0);
    let panel = 440.0;
    let top = 62.0;
    let mut svg = Svg::new(
        w,
        h,
        "part-picture",
        &format!("{}: the part and its extrema", a.name),
        "Left: the part, its convex hull, center of mass and the contact chord of every \
         diameter extremum (minima solid, maxima dashed), with the jaws at the first minimum. \
         Right: the radius extrema as lines from the center of mass.",
    );
    svg.text(
        (20.0, 26.0),
        &format!("{}: the part and its extrema", a.name),
        "font-size=\"16\" font-weight=\"bold\"",
    );

    let r_max = max_radius(a);
    let jaw_half = 1.05 * r_max;
    let first_min = a.diameter.extrema.iter().find(|x| x.kind == Kind::Min);
    // One frame for both panels: the part and the jaws at the first minimum.
    let mut pts: Vec<Point> = part
        .outline
        .arcs
        .iter()
        .flat_map(|arc| match arc {
            crate::curve::arc::Arc::Segment { from, .. } => vec![*from],
            _ => arc.sample(16),
        })
        .chain(a.hull.vertices.iter().copied())
        .collect();
    if let Some(m) = first_min {
        for plate in jaw_plates(a, m.angle, jaw_half, 0.0) {
            pts.extend(plate);
        }
    }
    let (mut lo, mut hi) = crate::geom::bounding_box(pts);
    let pad = 0.07 * (hi - lo).hypot().max(1e-300);
    lo -= Vec2::new(pad, pad);
    hi += Vec2::new(pad, pad);
    let rects = [
        (20.0, top + 26.0, panel, panel - 60.0),
        (500.0, top + 26.0, panel, panel - 60.0),
    ];
    let frames = [Frame::fit(lo, hi, rects[0]), Frame::fit(lo, hi, rects[1])];
    let scale = frames[0].scale;
    let loops = part_loops(part, scale);
    let hull = hull_points(a, scale);
    let thick = 7.0 / scale;

    for (k, f) in frames.iter().enumerate() {
        let (x0, y0) = (rects[k].0, top);
        svg.rect(
            x0,
            y0 - 18.0,
            panel,
            panel + 8.0,
            "fill=\"none\" stroke=\"#dddddd\"",
        );
        svg.text(
            (x0 + 10.0, y0),
            if k == 0 {
                "Diameter extrema: contact chords"
            } else {
                "Radius extrema: lines from the center of mass"
            },
            "font-size=\"13\" font-weight=\"bold\"",
        );
        let sub = if k == 0 {
            match first_min {
                Some(m) => format!("jaws at the first minimum, θ = {}°", ang(m.angle, 180.0)),
                None => "no minimum: the diameter is constant".into(),
            }
        } else {
            "jaws at the minima; the jaw pushes along the line".into()
        };
        svg.text(
            (x0 + 10.0, y0 + 17.0),
            &sub,
            &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
        );
        let px = part_px(&loops, |p| f.px(p));
        let d = loops_d(&px);
        svg.path(
            &d,
            &format!(
                "class=\"part\" fill=\"{}\" stroke=\"none\" fill-rule=\"evenodd\"",
                colour::PART_FILL
            ),
        );
        let hull_px = simplify_closed(&f.pxs(&hull), PIXEL_TOL);
        svg.path(
            &poly_d(&hull_px, true),
            &format!(
                "class=\"hull\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.2\" stroke-dasharray=\"7 4\"",
                colour::HULL
            ),
        );
        svg.path(
            &d,
            &format!(
                "class=\"outline\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.3\" stroke-linejoin=\"round\"",
                colour::PART_LINE
            ),
        );
        let mut labels = Labels::within([x0 + 2.0, y0 + 22.0, x0 + panel - 2.0, y0 + panel - 48.0]);
        for l in &px {
            labels.block_line(l, true);
        }
        labels.block_line(&hull_px, true);
        let com = f.px(a.center_of_mass);
        labels.block([com.0 - 8.0, com.1 - 8.0, com.0 + 8.0, com.1 + 8.0]);
        // The frame sign's corner.
        labels.block([x0, y0 + panel - 70.0, x0 + 150.0, y0 + panel]);
        if k == 0 {
            draw_diameter_marks(&mut svg, a, f, &mut labels, first_min, jaw_half, thick);
        } else {
            draw_radius_marks(&mut svg, a, f, &mut labels, r_max, thick);
        }
        let (n, what) = if k == 0 {
            (a.diameter.extrema.len(), "chords")
        } else {
            (a.radius.extrema.len(), "lines")
        };
        if n > CHORD_LIMIT {
            svg.text(
                (x0 + 10.0, y0 + 33.0),
                &format!(
                    "{n} extrema: every {}th {} drawn, too dense to draw all",
                    n.div_ceil(CHORD_LIMIT),
                    &what[..what.len() - 1]
                ),
                &format!("font-size=\"12\" fill=\"{}\"", colour::MAX),
            );
        }
        com_symbol(&mut svg, com, 6.5, "com");
        frame_sign(&mut svg, x0 + 16.0, y0 + panel - 20.0, f, &u);
    }

    let legend_y = top + panel + 34.0;
    let y = legend(
        &mut svg,
        20.0,
        legend_y,
        w - 20.0,
        &[
            (Key::Fill(colour::PART_FILL, colour::PART_LINE), "part"),
            (Key::Line(colour::HULL, 2.2, "7 4"), "convex hull"),
            (Key::Com, "center of mass"),
            (Key::Line(colour::MIN, 2.0, ""), "minimum (solid)"),
            (Key::Line(colour::MAX, 2.0, "7 4"), "maximum (dashed)"),
            (Key::Line(colour::RAMP, 4.0, ""), "ramp (constant value)"),
            (Key::Fill("#555555", colour::INK), "jaws"),
        ]
        .into_iter()
        .filter(|(_, l)| {
            !l.starts_with("ramp") || !a.diameter.ramps.is_empty() || !a.radius.ramps.is_empty()
        })
        .collect::<Vec<_>>(),
    );
    svg.text(
        (20.0, y + 24.0),
        "Angles are jaw directions θ in the part's frame; each chord or line is perpendicular to the jaws of its extremum.",
        &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
    );
    svg.h = y + 40.0;
    svg.finish()
}

fn extremum_attrs(x: &Extremum, which: &str) -> String {
    extremum_attrs_as(x, which, "extremum")
}

/// The attributes of an extremum's mark, with its class (`extremum`, or
/// `extremum-sample` where only an even sample of the extrema is drawn).
fn extremum_attrs_as(x: &Extremum, which: &str, class: &str) -> String {
    format!(
        "class=\"{class} {k}\" data-function=\"{which}\" data-kind=\"{k}\" data-angle-deg=\"{a}\" \
         data-value=\"{v}\" data-contact=\"{c}\"",
        k = x.kind.name(),
        a = full(x.angle),
        v = x.value,
        c = x.contact.kind.name()
    )
}

fn extremum_style(kind: Kind) -> String {
    match kind {
        Kind::Min => format!("stroke=\"{}\" stroke-width=\"2\"", colour::MIN),
        Kind::Max => format!(
            "stroke=\"{}\" stroke-width=\"2\" stroke-dasharray=\"7 4\"",
            colour::MAX
        ),
    }
}

fn extremum_colour(kind: Kind) -> &'static str {
    match kind {
        Kind::Min => colour::MIN,
        Kind::Max => colour::MAX,
    }
}

fn extremum_title(svg: &mut Svg, a: &Analysis, x: &Extremum, sym: &str, pd: f64) {
    let _ = writeln!(
        svg,
        "<title>{} of {sym} at θ = {}°: {sym} = {}{} ({})</title>",
        if x.kind == Kind::Max {
            "local maximum"
        } else {
            "local minimum"
        },
        ang(x.angle, pd),
        num(x.value, 4),
        esc(&unit(a)),
        x.contact.kind.name()
    );
}

/// A jaw plate, drawn, and its pixel corners.
fn plate_path(svg: &mut Svg, f: &Frame, plate: &[Point; 4], fill: &str) -> Vec<(f64, f64)> {
    let px = f.pxs(plate);
    svg.path(
        &poly_d(&px, true),
        &format!(
            "class=\"jaw\" fill=\"{fill}\" stroke=\"{}\" stroke-width=\"1\"",
            colour::INK
        ),
    );
    px
}

/// Label candidates for a line's end `q` (the other end `o`): beyond the end first,
/// then beside it.
fn end_candidates(q: (f64, f64), o: (f64, f64), gap: f64) -> Vec<((f64, f64), Anchor)> {
    let out = (q.0 - o.0, q.1 - o.1);
    let mut c = Vec::new();
    // Outward, then turned by ±30°, ±60°, ±90°.
    for deg in [0.0f64, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0] {
        let (s, co) = deg.to_radians().sin_cos();
        c.extend(around(
            q,
            (out.0 * co - out.1 * s, out.0 * s + out.1 * co),
            gap,
        ));
    }
    c
}

fn draw_diameter_marks(
    svg: &mut Svg,
    a: &Analysis,
    f: &Frame,
    labels: &mut Labels,
    first_min: Option<&Extremum>,
    jaw_half: f64,
    thick: f64,
) {
    if let Some(m) = first_min {
        svg.open(&format!(
            "class=\"jaws\" data-angle-deg=\"{}\"",
            full(m.angle)
        ));
        for p in &jaw_plates(a, m.angle, jaw_half, thick) {
            let px = plate_path(svg, f, p, "#555555");
            labels.block_line(&px, true);
        }
        svg.close();
    }
    draw_ramps_diameter(svg, a, f);
    let chords: Vec<Option<(Px, Px)>> = a
        .diameter
        .extrema
        .iter()
        .map(|x| match x.contact.points.as_slice() {
            [p0, p1, ..] => Some((f.px(*p0), f.px(*p1))),
            _ => None,
        })
        .collect();
    for &(q0, q1) in chords.iter().flatten() {
        labels.block_line(&[q0, q1], false);
    }
    let label = a.diameter.extrema.len() <= LABEL_LIMIT;
    let step = a.diameter.extrema.len().div_ceil(CHORD_LIMIT).max(1);
    let class = if step > 1 {
        "extremum-sample"
    } else {
        "extremum"
    };
    for (x, chord) in a.diameter.extrema.iter().zip(&chords).step_by(step) {
        let Some((q0, q1)) = *chord else { continue };
        let c = extremum_colour(x.kind);
        svg.open(&extremum_attrs_as(x, "diameter", class));
        extremum_title(svg, a, x, "d", 180.0);
        svg.line(q0, q1, &extremum_style(x.kind));
        svg.circle(q0, 2.8, &format!("fill=\"{c}\""));
        svg.circle(q1, 2.8, &format!("fill=\"{c}\""));
        if label {
            let text = format!("{}° {}", ang(x.angle, 180.0), x.kind.name());
            let mut cand = end_candidates(q0, q1, 9.0);
            cand.extend(end_candidates(q1, q0, 9.0));
            let perp = (q1.1 - q0.1, q0.0 - q1.0);
            for t in [0.5, 0.25, 0.75, 0.12, 0.88] {
                let m = (q0.0 + t * (q1.0 - q0.0), q0.1 + t * (q1.1 - q0.1));
                cand.extend(around(m, perp, 8.0));
                cand.extend(around(m, (-perp.0, -perp.1), 8.0));
            }
            labels.place_text(svg, &cand, &text, c);
        }
        svg.close();
    }
}

fn draw_ramps_diameter(svg: &mut Svg, a: &Analysis, f: &Frame) {
    for r in &a.diameter.ramps {
        svg.open(&format!(
            "class=\"ramp\" data-function=\"diameter\" data-from-deg=\"{}\" data-to-deg=\"{}\"",
            full(r.from),
            full(r.to)
        ));
        let k = 48;
        let mut s1 = Vec::with_capacity(k + 1);
        let mut s2 = Vec::with_capacity(k + 1);
        for i in 0..=k {
            let th = r.from + (r.to - r.from) * i as f64 / k as f64;
            let phi = th + FRAC_PI_2;
            s1.push(f.px(a.hull.support(phi)));
            s2.push(f.px(a.hull.support(phi + HALF_TURN)));
        }
        let style = format!(
            "fill=\"none\" stroke=\"{}\" stroke-width=\"4.5\" stroke-linecap=\"round\" stroke-opacity=\"0.85\"",
            colour::RAMP
        );
        svg.path(&poly_d(&simplify(&s1, PIXEL_TOL), false), &style);
        svg.path(&poly_d(&simplify(&s2, PIXEL_TOL), false), &style);
        let mut fan = String::new();
        for i in 1..6 {
            let j = i * k / 6;
            let _ = write!(
                fan,
                "M{} {}L{} {}",
                n1(s1[j].0),
                n1(s1[j].1),
                n1(s2[j].0),
                n1(s2[j].1)
            );
        }
        svg.path(
            &fan,
            &format!(
                "fill=\"none\" stroke=\"{}\" stroke-width=\"1\" stroke-opacity=\"0.6\"",
                colour::RAMP
            ),
        );
        svg.close();
    }
}

fn draw_radius_marks(
    svg: &mut Svg,
    a: &Analysis,
    f: &Frame,
    labels: &mut Labels,
    r_max: f64,
    thick: f64,
) {
    let c = a.center_of_mass;
    for r in &a.radius.ramps {
        svg.open(&format!(
            "class=\"ramp\" data-function=\"radius\" data-from-deg=\"{}\" data-to-deg=\"{}\"",
            full(r.from),
            full(r.to)
        ));
        let k = 96;
        let pts: Vec<(f64, f64)> = (0..=k)
            .map(|i| {
                let th = r.from + (r.to - r.from) * i as f64 / k as f64;
                f.px(c + dir(th + FRAC_PI_2) * a.radius_at(th))
            })
            .collect();
        svg.path(
            &poly_d(&simplify(&pts, PIXEL_TOL), false),
            &format!(
                "fill=\"none\" stroke=\"{}\" stroke-width=\"4.5\" stroke-opacity=\"0.85\"",
                colour::RAMP
            ),
        );
        svg.close();
    }
    let cp = f.px(c);
    // The foot of each extremum's line on its supporting line, and its jaw plate.
    let marks: Vec<(Point, Option<[Point; 4]>)> = a
        .radius
        .extrema
        .iter()
        .map(|x| {
            let n = dir(x.angle + FRAC_PI_2);
            let foot = c + n * x.value;
            let plate = (x.kind == Kind::Min).then(|| {
                let t = dir(x.angle);
                let half = 0.22 * r_max;
                [
                    foot + t * half,
                    foot - t * half,
                    foot - t * half + n * (0.6 * thick),
                    foot + t * half + n * (0.6 * thick),
                ]
            });
            (foot, plate)
        })
        .collect();
    for (foot, plate) in &marks {
        labels.block_line(&[cp, f.px(*foot)], false);
        if let Some(p) = plate {
            labels.block_line(&f.pxs(p), true);
        }
    }
    let label = a.radius.extrema.len() <= LABEL_LIMIT;
    let step = a.radius.extrema.len().div_ceil(CHORD_LIMIT).max(1);
    let class = if step > 1 {
        "extremum-sample"
    } else {
        "extremum"
    };
    for (x, (foot, plate)) in a.radius.extrema.iter().zip(&marks).step_by(step) {
        let q = f.px(*foot);
        let col = extremum_colour(x.kind);
        svg.open(&extremum_attrs_as(x, "radius", class));
        extremum_title(svg, a, x, "r", 360.0);
        svg.line(cp, q, &extremum_style(x.kind));
        match plate {
            Some(p) => {
                plate_path(svg, f, p, "#555555");
            }
            None => svg.circle(q, 2.8, &format!("fill=\"{col}\"")),
        }
        if label {
            let text = format!("{}° {}", ang(x.angle, 360.0), x.kind.name());
            let cand = end_candidates(q, cp, if plate.is_some() { 12.0 } else { 8.0 });
            labels.place_text(svg, &cand, &text, col);
        }
        svg.close();
    }
}

/// Which of the two functions of the part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    /// The diameter function `d(θ)`, over `[0°, 180°)`.
    Diameter,
    /// The radius function `r(θ)` about the center of mass, over `[0°, 360°)`.
    Radius,
}

/// `(x_step, x_minor)` degree ticks for a period.
fn degree_ticks(period_deg: f64) -> (f64, f64) {
    if period_deg > 200.0 {
        (30.0, 10.0)
    } else {
        (15.0, 5.0)
    }
}

/// Intervals `[from, to)` (radians, lifted) cut into pieces inside `[0, period)`, each
/// with the shift `k·period` that brought it there.
fn windows(from: f64, to: f64, period: f64) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::new();
    if to <= from {
        return out;
    }
    let mut k = (from / period).floor();
    while k * period < to {
        let lo = from.max(k * period) - k * period;
        let hi = to.min((k + 1.0) * period) - k * period;
        if hi > lo {
            out.push((lo, hi, k * period));
        }
        k += 1.0;
        if out.len() > 64 {
            break;
        }
    }
    out
}

/// The diameter or radius function with its extrema and ramps (Fig. 2 top).
pub fn function_svg(a: &Analysis, which: Function) -> String {
    let (e, name, sym, fname): (&Extrema, &str, &str, &str) = match which {
        Function::Diameter => (&a.diameter, "Diameter function", "d", "diameter"),
        Function::Radius => (&a.radius, "Radius function", "r", "radius"),
    };
    let value = |th: f64| match which {
        Function::Diameter => a.diameter_at(th),
        Function::Radius => a.radius_at(th),
    };
    let u = unit(a);
    let period = e.period;
    let pd = deg(period).round();
    let (w, h) = (860.0, 470.0);
    let title = match which {
        Function::Diameter => format!("{name} d(θ) of {}", a.name),
        Function::Radius => format!("{name} r(θ) of {}, about the center of mass", a.name),
    };
    let mut svg = Svg::new(
        w,
        h,
        &format!("function-picture {fname}"),
        &title,
        &format!(
            "{name} over [0°, {pd}°) with its local maxima, minima and ramps marked and labelled \
             with their jaw directions."
        ),
    );
    svg.text(
        (20.0, 26.0),
        &title,
        "font-size=\"16\" font-weight=\"bold\"",
    );
    svg.text(
        (20.0, 45.0),
        &format!(
            "{} extrem{}, {}; symmetry period {}°",
            e.extrema.len(),
            if e.extrema.len() == 1 { "um" } else { "a" },
            plural(e.ramps.len(), "ramp"),
            num(symmetry_deg(e.period, e.symmetry), 4)
        ),
        &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
    );

    // The curve, sampled at four points per pixel and at every extremum and ramp end,
    // then simplified to the picture's resolution.
    let plot_w = 740.0;
    let samples = (4.0 * plot_w) as usize;
    let mut xs: Vec<f64> = (0..=samples)
        .map(|i| period * i as f64 / samples as f64)
        .collect();
    xs.extend(e.extrema.iter().map(|x| x.angle));
    for r in &e.ramps {
        for (lo, hi, _) in windows(r.from, r.to, period) {
            xs.push(lo);
            xs.push(hi);
        }
    }
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let vals: Vec<f64> = xs.iter().map(|&x| value(x)).collect();
    let (mut vmin, mut vmax) = vals
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    // Variations under 10⁻⁴ of the value are drawn flat, not magnified into noise.
    let span = vmax - vmin;
    let pad = if span > 1e-4 * vmax.abs().max(1e-300) {
        0.12 * span
    } else {
        0.5 * (2e-4 * vmax.abs().max(1e-300) - span) + 0.1 * vmax.abs().max(1e-300)
    };
    vmin -= pad;
    vmax += pad;
    let (ylo, yhi, _) = nice_ticks(vmin, vmax, 6);
    let ax = Axes {
        left: 90.0,
        top: 64.0,
        width: plot_w,
        height: 300.0,
        x_lo: 0.0,
        x_hi: pd,
        y_lo: ylo,
        y_hi: yhi,
    };

    // Ramps first, as bands under everything.
    for r in &e.ramps {
        svg.open(&format!(
            "class=\"ramp\" data-function=\"{fname}\" data-from-deg=\"{}\" data-to-deg=\"{}\" data-value=\"{}\"",
            full(r.from),
            full(r.to),
            r.value
        ));
        for (lo, hi, _) in windows(r.from, r.to, period) {
            svg.rect(
                ax.px(deg(lo)),
                ax.top,
                ax.px(deg(hi)) - ax.px(deg(lo)),
                ax.height,
                &format!("fill=\"{}\" fill-opacity=\"0.13\"", colour::RAMP),
            );
        }
        svg.close();
    }
    ax.draw(
        &mut svg,
        "jaw direction θ in the part's frame",
        &format!(
            "{sym}(θ){}",
            if u.is_empty() {
                String::new()
            } else {
                format!(" ({})", u.trim())
            }
        ),
        degree_ticks(pd),
        None,
    );

    let px: Vec<(f64, f64)> = xs
        .iter()
        .zip(&vals)
        .map(|(&x, &v)| ax.p(deg(x), v))
        .collect();
    let curve = if e.extrema.len() > MARK_LIMIT {
        // Extrema denser than the pixels: the function's exact range over each pixel
        // column (it is attained at the column's ends or at an extremum inside it).
        let env = envelope(&px, e, &ax);
        svg.path(
            &poly_d(&env, true),
            &format!(
                "class=\"curve envelope\" fill=\"{c}\" fill-opacity=\"0.35\" stroke=\"{c}\" stroke-width=\"1.5\" stroke-linejoin=\"round\"",
                c = colour::CURVE
            ),
        );
        env
    } else {
        let curve = simplify(&px, 0.15);
        svg.path(
            &poly_d(&curve, false),
            &format!(
                "class=\"curve\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\" stroke-linejoin=\"round\"",
                colour::CURVE
            ),
        );
        curve
    };
    let mut labels = Labels::within([4.0, ax.top - 14.0, w - 4.0, ax.bottom() - 2.0]);
    labels.block_line(&curve, false);
    for r in &e.ramps {
        for (lo, hi, _) in windows(r.from, r.to, period) {
            let (x0, x1) = (ax.px(deg(lo)), ax.px(deg(hi)));
            let y = ax.py(r.value);
            svg.line(
                (x0, y),
                (x1, y),
                &format!(
                    "stroke=\"{}\" stroke-width=\"5\" stroke-opacity=\"0.85\"",
                    colour::RAMP
                ),
            );
        }
        let text = format!(
            "ramp {}°–{}°",
            ang(r.from, pd),
            crate::report::plot::deg2(deg(r.from).rem_euclid(pd) + deg(r.to - r.from))
        );
        let (lo, hi, _) = windows(r.from, r.to, period)
            .into_iter()
            .max_by(|p, q| (p.1 - p.0).total_cmp(&(q.1 - q.0)))
            .unwrap_or((r.from, r.to, 0.0));
        let mid = ax.px(0.5 * deg(lo + hi));
        let cand = [
            ((mid, ax.top + 16.0), Anchor::Middle),
            ((mid, ax.top + 32.0), Anchor::Middle),
            ((mid, ax.bottom() - 10.0), Anchor::Middle),
        ];
        labels.place_text(&mut svg, &cand, &text, colour::RAMP);
    }
    if e.extrema.len() > MARK_LIMIT {
        dense_extrema(&mut svg, e, fname, &ax);
    } else {
        let label = e.extrema.len() <= LABEL_LIMIT;
        // Markers block their own places before any label is set.
        for x in &e.extrema {
            let p = ax.p(deg(x.angle), x.value);
            labels.block([p.0 - 6.0, p.1 - 6.0, p.0 + 6.0, p.1 + 6.0]);
        }
        for x in &e.extrema {
            let p = ax.p(deg(x.angle), x.value);
            let c = extremum_colour(x.kind);
            svg.open(&extremum_attrs(x, fname));
            let _ = writeln!(
                svg,
                "<title>{} at θ = {}°: {sym} = {}{} ({})</title>",
                if x.kind == Kind::Max {
                    "local maximum"
                } else {
                    "local minimum"
                },
                ang(x.angle, pd),
                num(x.value, 4),
                esc(&u),
                x.contact.kind.name()
            );
            if label {
                svg.line(
                (p.0, p.1),
                (p.0, ax.bottom()),
                &format!("stroke=\"{c}\" stroke-width=\"1\" stroke-dasharray=\"2 3\" stroke-opacity=\"0.8\""),
            );
            }
            svg.path(
                &triangle_d(p, 6.5, x.kind == Kind::Max),
                &format!("fill=\"{c}\" stroke=\"#ffffff\" stroke-width=\"0.8\""),
            );
            if label {
                let text = format!("{}°", ang(x.angle, pd));
                let dir_y = if x.kind == Kind::Max { -1.0 } else { 1.0 };
                let mut cand = Vec::new();
                for k in [1.0, 2.2, 3.4] {
                    cand.push((
                        (
                            p.0,
                            p.1 + dir_y * (10.0 + 13.0 * (k - 1.0))
                                + if dir_y > 0.0 { 12.0 } else { 0.0 },
                        ),
                        Anchor::Middle,
                    ));
                }
                cand.push(((p.0 + 9.0, p.1 + 4.0), Anchor::Start));
                cand.push(((p.0 - 9.0, p.1 + 4.0), Anchor::End));
                for k in [1.0, 2.2, 3.4] {
                    cand.push((
                        (
                            p.0,
                            p.1 - dir_y * (10.0 + 13.0 * (k - 1.0))
                                + if dir_y < 0.0 { 12.0 } else { 0.0 },
                        ),
                        Anchor::Middle,
                    ));
                }
                labels.place_text(&mut svg, &cand, &text, c);
            }
            svg.close();
        }
    }
    let curve_label = format!("{sym}(θ)");
    let range_label = format!("range of {sym}(θ) in a pixel column");
    let dense = e.extrema.len() > MARK_LIMIT;
    let legend_entries: Vec<(Key, &str)> = [
        (
            !dense,
            Key::Line(colour::CURVE, 2.0, ""),
            curve_label.as_str(),
        ),
        (dense, Key::Band(colour::CURVE, 0.5), range_label.as_str()),
        (!dense, Key::Triangle(colour::MAX, true), "local maximum"),
        (!dense, Key::Triangle(colour::MIN, false), "local minimum"),
        (
            !e.ramps.is_empty(),
            Key::Band(colour::RAMP, 0.25),
            "ramp (constant value)",
        ),
    ]
    .into_iter()
    .filter_map(|(show, k, l)| show.then_some((k, l)))
    .collect();
    legend(
        &mut svg,
        ax.left,
        ax.bottom() + 70.0,
        w - 20.0,
        &legend_entries,
    );
    svg.finish()
}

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
        for (x0, x1, _) in windows(piece.from, piece.to, period) {
            let (y0, y1) = match piece.kind {
                PieceKind::Step { to } => (snap(to, period), snap(to, period)),
                PieceKind::Ramp => (x0, x1),
            };
            let (p0, p1) = (ax.p(deg(x0), deg(y0)), ax.p(deg(x1), deg(y1)));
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
    svg.text(
        (ax.left + 8.0, ax.bottom() - 10.0),
        &format!(
            "{} pieces, too dense to draw one by one: the staircase at the picture's resolution",
            f.pieces.len()
        ),
        &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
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
    svg.text(
        (20.0, 26.0),
        &title,
        "font-size=\"16\" font-weight=\"bold\"",
    );
    svg.text(
        (20.0, 45.0),
        &format!(
            "{}; symmetry period {}°",
            plural(f.pieces.len(), "piece"),
            num(symmetry_deg(f.period, f.symmetry), 4)
        ),
        &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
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
            for (x0, x1, _) in windows(piece.from, piece.to, period) {
                let (y0, y1) = match piece.kind {
                    PieceKind::Step { to } => (snap(to, period), snap(to, period)),
                    PieceKind::Ramp => (x0, x1),
                };
                let (p0, p1) = (ax.p(deg(x0), deg(y0)), ax.p(deg(x1), deg(y1)));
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
            let wins = windows(piece.from, piece.to, period);
            let mut d = String::new();
            let mut ends = Vec::new();
            for &(x0, x1, s) in &wins {
                let (y0, y1) = match piece.kind {
                    PieceKind::Step { to } => {
                        let y = snap(to, period);
                        (y, y)
                    }
                    PieceKind::Ramp => (x0, x1),
                };
                let p0 = ax.p(deg(x0), deg(y0));
                let p1 = ax.p(deg(x1), deg(y1));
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
                if let Some(&(x0, x1, _)) = wins
                    .iter()
                    .max_by(|p, q| (p.1 - p.0).total_cmp(&(q.1 - q.0)))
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
    svg.text(
        (20.0, 26.0),
        &title,
        "font-size=\"16\" font-weight=\"bold\"",
    );
    let acts: Vec<String> = p
        .actions
        .iter()
        .map(|&x| format!("{}°", crate::report::plot::deg2(deg(x))))
        .collect();
    svg.text(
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
        &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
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
            svg.text(
                (20.0, y + 12.0),
                "the part at φ₀",
                &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
            );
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

/// The "no plan" panel.
fn no_plan_svg(a: &Analysis, title: &str, fname: &str, reason: &str) -> String {
    let w = 720.0;
    let lines = wrap_text(&capital(reason), 80);
    let h = 170.0 + 18.0 * lines.len() as f64;
    let mut svg = Svg::new(
        w,
        h,
        &format!("plan-picture {fname}"),
        title,
        &format!("No {fname} plan exists for this part: {reason}"),
    );
    svg.text((20.0, 26.0), title, "font-size=\"16\" font-weight=\"bold\"");
    svg.open(&format!(
        "class=\"no-plan\" data-plan=\"{fname}\" data-reason=\"{}\"",
        esc(reason)
    ));
    svg.rect(
        20.0,
        46.0,
        w - 40.0,
        h - 66.0,
        &format!(
            "rx=\"8\" fill=\"#fff4ec\" stroke=\"{}\" stroke-width=\"1.5\"",
            colour::MAX
        ),
    );
    svg.text(
        (44.0, 86.0),
        &format!("No {fname} plan for {}", a.name),
        &format!(
            "font-size=\"20\" font-weight=\"bold\" fill=\"{}\"",
            colour::MAX
        ),
    );
    let mut y = 116.0;
    for l in &lines {
        svg.text((44.0, y), l, "font-size=\"13\"");
        y += 18.0;
    }
    svg.text(
        (44.0, y + 8.0),
        "The part's analysis, its functions and its transfer functions are in the other pictures.",
        &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
    );
    svg.close();
    svg.finish()
}
