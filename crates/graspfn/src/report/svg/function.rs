//! `diameter.svg` and `radius.svg`: the diameter or radius function with its extrema
//! and ramps (Fig. 2 top).

use crate::analysis::Analysis;
use crate::extrema::{Extrema, Kind};
use crate::geom::deg;
use crate::report::json::symmetry_deg;
use crate::report::plot::{
    colour, legend, nice_ticks, num, plural, poly_d, simplify, triangle_d, unit, wrap_text, Anchor,
    Axes, Key, Labels, Svg,
};
use crate::report::svg::common::{
    ang, degree_ticks, extremum_attrs, extremum_colour, extremum_title, full, windows, Px,
    LABEL_LIMIT, MARK_LIMIT, PIXEL_TOL,
};
use std::fmt::Write;

/// Which of the two functions of the part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    /// The diameter function `d(θ)`, over `[0°, 180°)`.
    Diameter,
    /// The radius function `r(θ)` about the center of mass, over `[0°, 360°)`.
    Radius,
}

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
        svg.note((ax.left + 8.0, ax.top + 16.0 + 15.0 * k as f64), line);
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
    svg.heading(&title);
    svg.note(
        (20.0, 45.0),
        &format!(
            "{} extrem{}, {}; symmetry period {}°",
            e.extrema.len(),
            if e.extrema.len() == 1 { "um" } else { "a" },
            plural(e.ramps.len(), "ramp"),
            num(symmetry_deg(e.period, e.symmetry), 4)
        ),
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
            extremum_title(&mut svg, a, x, sym, pd);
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
