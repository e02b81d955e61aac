//! `part.svg`: the part with its hull, center of mass, the contact chord of every
//! diameter extremum and the jaws at the first minimum (Figs. 7, 10); beside it the
//! radius extrema as lines from the center of mass (Fig. 14).

use crate::analysis::Analysis;
use crate::extrema::{Extremum, Kind, Ramp};
use crate::geom::{dir, Point, Vec2, HALF_TURN};
use crate::part::Part;
use crate::report::plot::{
    colour, com_symbol, legend, n1, nice_ticks, num, poly_d, simplify, simplify_closed, unit,
    Anchor, Frame, Key, Labels, Svg,
};
use crate::report::svg::common::{
    ang, extremum_attrs_as, extremum_colour, extremum_style, extremum_title, full, loops_d,
    max_radius, part_loops, part_px, Px, CHORD_LIMIT, LABEL_LIMIT, PIXEL_TOL,
};
use std::f64::consts::FRAC_PI_2;
use std::fmt::Write;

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
    let title = format!("{}: the part and its extrema", a.name);
    let mut svg = Svg::new(
        w,
        h,
        "part-picture",
        &title,
        "Left: the part, its convex hull, center of mass and the contact chord of every \
         diameter extremum (minima solid, maxima dashed), with the jaws at the first minimum. \
         Right: the radius extrema as lines from the center of mass.",
    );
    svg.heading(&title);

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
        svg.note((x0 + 10.0, y0 + 17.0), &sub);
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
    svg.note(
        (20.0, y + 24.0),
        "Angles are jaw directions θ in the part's frame; each chord or line is perpendicular to the jaws of its extremum.",
    );
    svg.h = y + 40.0;
    svg.finish()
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
    let (label, step, class) = sampling(a.diameter.extrema.len());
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

/// How many extrema a panel draws: labelled or not, every `step`th, and the class that
/// says whether all of them are drawn.
fn sampling(n: usize) -> (bool, usize, &'static str) {
    let step = n.div_ceil(CHORD_LIMIT).max(1);
    let class = if step > 1 {
        "extremum-sample"
    } else {
        "extremum"
    };
    (n <= LABEL_LIMIT, step, class)
}

/// Opens the group of a ramp of the diameter or radius function.
fn open_ramp(svg: &mut Svg, r: &Ramp, fname: &str) {
    svg.open(&format!(
        "class=\"ramp\" data-function=\"{fname}\" data-from-deg=\"{}\" data-to-deg=\"{}\"",
        full(r.from),
        full(r.to)
    ));
}

fn draw_ramps_diameter(svg: &mut Svg, a: &Analysis, f: &Frame) {
    for r in &a.diameter.ramps {
        open_ramp(svg, r, "diameter");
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
        open_ramp(svg, r, "radius");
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
    let (label, step, class) = sampling(a.radius.extrema.len());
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
