//! What the pictures share: pixel tolerances and limits, angle labels, the part's
//! outline in pixels, the marks of extrema, degree axes over a period, and the panel
//! drawn where a part has no plan.

use crate::analysis::Analysis;
use crate::extrema::{Extremum, Kind};
use crate::geom::{deg, wrap, wrap_snap, Point};
use crate::hull::feature::Edge;
use crate::part::Part;
use crate::report::json::STEP_SNAP;
use crate::report::plot::{
    colour, esc, loop_points, num, poly_d, simplify_closed, unit, wrap_text, Svg,
};
use std::fmt::Write;

/// A point in pixels.
pub(super) type Px = (f64, f64);

/// Drawn curves are simplified to this distance, in pixels.
pub(super) const PIXEL_TOL: f64 = 0.3;

/// More extrema than this and their labels are left off (the markers stay).
pub(super) const LABEL_LIMIT: usize = 40;

/// More extrema than this (about one per two pixels of the plot) and they are marked
/// per pixel column, not one by one: finer marks could not be told apart.
pub(super) const MARK_LIMIT: usize = 360;

/// More chords or lines than this in the part picture and an even sample is drawn.
pub(super) const CHORD_LIMIT: usize = 48;

/// The first letter in upper case.
pub(super) fn capital(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// `deg(x)` wrapped into `[0, period_deg)` and written with two decimals.
pub(super) fn ang(x: f64, period_deg: f64) -> String {
    let mut v = wrap(deg(x), period_deg);
    if period_deg - v < 0.005 {
        v = 0.0;
    }
    crate::report::plot::deg2(v)
}

/// A step target in `[0, period)` (see [`wrap_snap`]).
pub(super) fn snap(x: f64, period: f64) -> f64 {
    wrap_snap(x, period, STEP_SNAP)
}

/// A full-precision degree value for `data-*` attributes.
pub(super) fn full(x: f64) -> String {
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
pub(super) fn part_loops(part: &Part, scale: f64) -> Vec<Vec<Point>> {
    part.loops().map(|l| loop_points(&l.arcs, scale)).collect()
}

/// The part's loops in the pixels of `to_px`, simplified to the picture's resolution.
pub(super) fn part_px(
    loops: &[Vec<Point>],
    to_px: impl Fn(Point) -> (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    loops
        .iter()
        .map(|l| {
            let px: Vec<(f64, f64)> = l.iter().map(|&p| to_px(p)).collect();
            simplify_closed(&px, PIXEL_TOL)
        })
        .collect()
}

/// Path data of loops (outline and holes, for `fill-rule="evenodd"`).
pub(super) fn loops_d(loops: &[Vec<(f64, f64)>]) -> String {
    loops.iter().map(|l| poly_d(l, true)).collect()
}

pub(super) fn extremum_attrs(x: &Extremum, which: &str) -> String {
    extremum_attrs_as(x, which, "extremum")
}

/// The attributes of an extremum's mark, with its class (`extremum`, or
/// `extremum-sample` where only an even sample of the extrema is drawn).
pub(super) fn extremum_attrs_as(x: &Extremum, which: &str, class: &str) -> String {
    format!(
        "class=\"{class} {k}\" data-function=\"{which}\" data-kind=\"{k}\" data-angle-deg=\"{a}\" \
         data-value=\"{v}\" data-contact=\"{c}\"",
        k = x.kind.name(),
        a = full(x.angle),
        v = x.value,
        c = x.contact.kind.name()
    )
}

pub(super) fn extremum_style(kind: Kind) -> String {
    match kind {
        Kind::Min => format!("stroke=\"{}\" stroke-width=\"2\"", colour::MIN),
        Kind::Max => format!(
            "stroke=\"{}\" stroke-width=\"2\" stroke-dasharray=\"7 4\"",
            colour::MAX
        ),
    }
}

pub(super) fn extremum_colour(kind: Kind) -> &'static str {
    match kind {
        Kind::Min => colour::MIN,
        Kind::Max => colour::MAX,
    }
}

pub(super) fn extremum_title(svg: &mut Svg, a: &Analysis, x: &Extremum, sym: &str, pd: f64) {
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

/// `(x_step, x_minor)` degree ticks for a period.
pub(super) fn degree_ticks(period_deg: f64) -> (f64, f64) {
    if period_deg > 200.0 {
        (30.0, 10.0)
    } else {
        (15.0, 5.0)
    }
}

/// Intervals `[from, to)` (radians, lifted) cut into pieces inside `[0, period)`, each
/// with the shift `k·period` that brought it there.
pub(super) fn windows(from: f64, to: f64, period: f64) -> Vec<(f64, f64, f64)> {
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

/// The "no plan" panel.
pub(super) fn no_plan_svg(a: &Analysis, title: &str, fname: &str, reason: &str) -> String {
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
    svg.heading(title);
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
    svg.note(
        (44.0, y + 8.0),
        "The part's analysis, its functions and its transfer functions are in the other pictures.",
    );
    svg.close();
    svg.finish()
}
