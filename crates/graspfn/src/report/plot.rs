//! What every picture of the report shares: one colour scheme, an SVG writer, degree
//! axes, legends, the equal-scale frame in which parts are drawn, and the simplification
//! of drawn curves to the picture's resolution.
//!
//! The SVG is written directly, without a plotting crate: the pictures need exact
//! control over markers, shaded intervals, symbols reused across the trace grids and
//! the `class` / `data-*` attributes that tests and scripts read, and a direct writer
//! keeps every file a few kilobytes with no dependency. Styles are presentation
//! attributes, never `<style>` sheets, so that the pictures can be inlined into one
//! HTML page without their rules leaking into each other.

use crate::curve::arc::Arc;
use crate::geom::Point;
use std::fmt::Write;

/// The colour scheme, the same in every picture (Okabe–Ito hues, safe for colour-blind
/// readers, on a white ground).
pub mod colour {
    /// Text, axes, jaws.
    pub const INK: &str = "#222222";
    /// Secondary text.
    pub const MUTED: &str = "#666666";
    /// Grid lines.
    pub const GRID: &str = "#e4e4e4";
    /// The functions `d`, `r` and the transfer functions.
    pub const CURVE: &str = "#1f3f66";
    /// Local maxima.
    pub const MAX: &str = "#d55e00";
    /// Local minima.
    pub const MIN: &str = "#0072b2";
    /// Ramps (intervals of constant value).
    pub const RAMP: &str = "#009e73";
    /// The planner's intervals.
    pub const PLAN: &str = "#cc79a7";
    /// Labels of the planner's intervals.
    pub const PLAN_TEXT: &str = "#8a3d6a";
    /// The part's region.
    pub const PART_FILL: &str = "#cfdbe8";
    /// The part's outline.
    pub const PART_LINE: &str = "#3d4b5c";
    /// The convex hull.
    pub const HULL: &str = "#7f7f7f";
    /// The pushing jaw.
    pub const PUSH: &str = "#e69f00";
}

/// The font of every picture.
pub const FONT: &str = "DejaVu Sans, Verdana, Helvetica, Arial, sans-serif";

/// `n thing` or `n things`.
pub fn plural(n: usize, thing: &str) -> String {
    format!("{n} {thing}{}", if n == 1 { "" } else { "s" })
}

/// The part's unit after a space, or nothing.
pub fn unit(a: &crate::analysis::Analysis) -> String {
    a.units.clone().map(|u| format!(" {u}")).unwrap_or_default()
}

/// A number for SVG: one decimal, no trailing `.0`, no `-0`.
pub fn n1(x: f64) -> String {
    num(x, 1)
}

/// A number for SVG with `d` decimals, trailing zeros trimmed.
pub fn num(x: f64, d: usize) -> String {
    if !x.is_finite() {
        return "0".into();
    }
    let mut s = format!("{x:.d$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".into();
    }
    s
}

/// An angle in degrees for people: two decimals.
pub fn deg2(x: f64) -> String {
    let s = format!("{x:.2}");
    if s == "-0.00" {
        "0.00".into()
    } else {
        s
    }
}

/// Escapes text for XML content and attribute values.
pub fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\n' && c != '\t' => {}
            c => out.push(c),
        }
    }
    out
}

/// An SVG document being written. Its size may change until [`Svg::finish`].
pub struct Svg {
    buf: String,
    class: String,
    title: String,
    desc: String,
    /// Width in pixels.
    pub w: f64,
    /// Height in pixels.
    pub h: f64,
}

impl Svg {
    /// A document of `w × h` pixels with a title (shown as a tooltip, read by screen
    /// readers), a description and a `class` on the root.
    pub fn new(w: f64, h: f64, class: &str, title: &str, desc: &str) -> Svg {
        Svg {
            buf: String::with_capacity(16 * 1024),
            class: class.into(),
            title: title.into(),
            desc: desc.into(),
            w,
            h,
        }
    }

    /// Appends raw markup.
    pub fn raw(&mut self, s: &str) {
        self.buf.push_str(s);
    }

    /// Opens a group with the given attributes.
    pub fn open(&mut self, attrs: &str) {
        let _ = writeln!(self.buf, "<g {attrs}>");
    }

    /// Closes a group.
    pub fn close(&mut self) {
        self.buf.push_str("</g>\n");
    }

    /// A straight line.
    pub fn line(&mut self, a: (f64, f64), b: (f64, f64), attrs: &str) {
        let _ = writeln!(
            self.buf,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {attrs}/>",
            n1(a.0),
            n1(a.1),
            n1(b.0),
            n1(b.1)
        );
    }

    /// A path.
    pub fn path(&mut self, d: &str, attrs: &str) {
        let _ = writeln!(self.buf, "<path d=\"{d}\" {attrs}/>");
    }

    /// A rectangle.
    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, attrs: &str) {
        let _ = writeln!(
            self.buf,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {attrs}/>",
            n1(x),
            n1(y),
            n1(w.max(0.0)),
            n1(h.max(0.0))
        );
    }

    /// A circle.
    pub fn circle(&mut self, c: (f64, f64), r: f64, attrs: &str) {
        let _ = writeln!(
            self.buf,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {attrs}/>",
            n1(c.0),
            n1(c.1),
            num(r, 2)
        );
    }

    /// Text (escaped) at `p`; `attrs` may set `text-anchor`, `font-size`, `fill`, ….
    pub fn text(&mut self, p: (f64, f64), s: &str, attrs: &str) {
        let _ = writeln!(
            self.buf,
            "<text x=\"{}\" y=\"{}\" {attrs}>{}</text>",
            n1(p.0),
            n1(p.1),
            esc(s)
        );
    }

    /// The finished document.
    pub fn finish(self) -> String {
        let mut out = String::with_capacity(self.buf.len() + 512);
        let _ = write!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" \
             class=\"{class}\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
             font-family=\"{FONT}\" font-size=\"13\" fill=\"{ink}\">\n<title>{t}</title>\n<desc>{d}</desc>\n\
             <rect width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n",
            class = esc(&self.class),
            w = n1(self.w),
            h = n1(self.h),
            ink = colour::INK,
            t = esc(&self.title),
            d = esc(&self.desc),
        );
        out.push_str(&self.buf);
        out.push_str("</svg>\n");
        out
    }
}

impl std::fmt::Write for Svg {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        self.buf.push_str(s);
        Ok(())
    }
}

/// Path data of a polyline (`closed` adds `Z`), coordinates to one decimal.
pub fn poly_d(pts: &[(f64, f64)], closed: bool) -> String {
    let mut d = String::with_capacity(pts.len() * 12);
    for (i, p) in pts.iter().enumerate() {
        d.push_str(match i {
            0 => "M",
            1 => "L",
            _ => " ",
        });
        d.push_str(&n1(p.0));
        d.push(' ');
        d.push_str(&n1(p.1));
    }
    if closed && !pts.is_empty() {
        d.push('Z');
    }
    d
}

/// A triangle marker pointing up (a maximum) or down (a minimum), centred at `c`.
pub fn triangle_d(c: (f64, f64), size: f64, up: bool) -> String {
    let s = if up { -size } else { size };
    poly_d(
        &[
            (c.0, c.1 + s),
            (c.0 + 0.87 * size, c.1 - 0.5 * s),
            (c.0 - 0.87 * size, c.1 - 0.5 * s),
        ],
        true,
    )
}

/// Estimated width of `s` in pixels at `size` (DejaVu Sans averages ~0.6 em).
pub fn text_width(s: &str, size: f64) -> f64 {
    s.chars().count() as f64 * 0.6 * size
}

/// Ramer–Douglas–Peucker: the points of `pts` to keep so that no dropped point is
/// farther than `tol` from the kept polyline (an open polyline; both ends kept).
pub fn simplify(pts: &[(f64, f64)], tol: f64) -> Vec<(f64, f64)> {
    let n = pts.len();
    if n <= 2 {
        return pts.to_vec();
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0usize, n - 1)];
    let tol2 = tol * tol;
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (ax, ay) = pts[a];
        let (bx, by) = pts[b];
        let (dx, dy) = (bx - ax, by - ay);
        let len2 = dx * dx + dy * dy;
        let mut best = (0.0, a);
        for (i, &(px, py)) in pts.iter().enumerate().take(b).skip(a + 1) {
            let d2 = if len2 == 0.0 {
                (px - ax).powi(2) + (py - ay).powi(2)
            } else {
                let c = (px - ax) * dy - (py - ay) * dx;
                c * c / len2
            };
            if d2 > best.0 {
                best = (d2, i);
            }
        }
        if best.0 > tol2 {
            keep[best.1] = true;
            stack.push((a, best.1));
            stack.push((best.1, b));
        }
    }
    pts.iter()
        .zip(keep)
        .filter_map(|(&p, k)| k.then_some(p))
        .collect()
}

/// A closed polyline simplified to `tol`: split at the first point and the point
/// farthest from it, each half simplified.
pub fn simplify_closed(pts: &[(f64, f64)], tol: f64) -> Vec<(f64, f64)> {
    let n = pts.len();
    if n <= 3 {
        return pts.to_vec();
    }
    let (x0, y0) = pts[0];
    let far = (1..n)
        .max_by(|&i, &j| {
            let di = (pts[i].0 - x0).powi(2) + (pts[i].1 - y0).powi(2);
            let dj = (pts[j].0 - x0).powi(2) + (pts[j].1 - y0).powi(2);
            di.total_cmp(&dj)
        })
        .unwrap_or(n / 2);
    let mut first = simplify(&pts[..=far], tol);
    let mut second: Vec<(f64, f64)> = pts[far..].to_vec();
    second.push(pts[0]);
    let second = simplify(&second, tol);
    first.pop();
    first.extend_from_slice(&second[..second.len() - 1]);
    first
}

/// Points along one arc, dense enough that straight pieces between them stray less
/// than a fraction of a pixel at `scale` pixels per unit (segments: the start only; the
/// end is the next arc's start).
pub fn arc_points(arc: &Arc, scale: f64, out: &mut Vec<Point>) {
    match arc {
        Arc::Segment { from, .. } => out.push(*from),
        _ => {
            // Length of a coarse sampling, in pixels, sets the density: one point per
            // 1.5 px, so the chord error is far below a pixel for any sane curvature.
            let coarse = arc.sample(16);
            let len: f64 = coarse.windows(2).map(|w| (w[1] - w[0]).hypot()).sum();
            let k = ((len * scale / 1.5).ceil() as usize).clamp(4, 2048);
            out.extend((0..k).map(|i| arc.point(i as f64 / k as f64)));
        }
    }
}

/// Points along a closed loop of arcs (see [`arc_points`]).
pub fn loop_points(arcs: &[Arc], scale: f64) -> Vec<Point> {
    let mut out = Vec::with_capacity(arcs.len() + 16);
    for a in arcs {
        arc_points(a, scale, &mut out);
    }
    out
}

/// A part-frame-to-pixels map with equal scales on both axes and `y` pointing up.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    /// Pixels per unit of length.
    pub scale: f64,
    /// Pixel position of the part-frame origin.
    pub origin: (f64, f64),
}

impl Frame {
    /// The frame that fits the box `lo..hi` (part units) centred in the pixel rectangle
    /// `(x, y, w, h)`.
    pub fn fit(lo: Point, hi: Point, rect: (f64, f64, f64, f64)) -> Frame {
        let bw = (hi.x - lo.x).max(1e-300);
        let bh = (hi.y - lo.y).max(1e-300);
        let scale = (rect.2 / bw).min(rect.3 / bh);
        let cx = 0.5 * (lo.x + hi.x);
        let cy = 0.5 * (lo.y + hi.y);
        let px = rect.0 + 0.5 * rect.2;
        let py = rect.1 + 0.5 * rect.3;
        Frame {
            scale,
            origin: (px - scale * cx, py + scale * cy),
        }
    }

    /// The pixel position of a part-frame point.
    pub fn px(&self, p: Point) -> (f64, f64) {
        (
            self.origin.0 + self.scale * p.x,
            self.origin.1 - self.scale * p.y,
        )
    }

    /// Pixel positions of many points.
    pub fn pxs(&self, pts: &[Point]) -> Vec<(f64, f64)> {
        pts.iter().map(|&p| self.px(p)).collect()
    }
}

/// Ticks `lo, lo + step, …` covering `[a, b]` with a 1-2-5 step, about `count` of them.
pub fn nice_ticks(a: f64, b: f64, count: usize) -> (f64, f64, f64) {
    let span = (b - a).abs().max(1e-300);
    let raw = span / count.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let step = mag
        * if f <= 1.0 {
            1.0
        } else if f <= 2.0 {
            2.0
        } else if f <= 2.5 {
            2.5
        } else if f <= 5.0 {
            5.0
        } else {
            10.0
        };
    let lo = (a / step).floor() * step;
    let hi = (b / step).ceil() * step;
    (lo, hi, step)
}

/// A tick label: as many decimals as the step needs.
pub fn tick_label(v: f64, step: f64) -> String {
    let mut d = 0usize;
    while d < 6 {
        let scaled = step * 10f64.powi(d as i32);
        if (scaled.round() - scaled).abs() <= 1e-9 * scaled.abs().max(1.0) {
            break;
        }
        d += 1;
    }
    let s = format!("{v:.d$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// A plot area with a degree axis `x ∈ [x_lo, x_hi]` and a value axis `y ∈ [y_lo, y_hi]`.
#[derive(Clone, Copy, Debug)]
pub struct Axes {
    /// Left pixel.
    pub left: f64,
    /// Top pixel.
    pub top: f64,
    /// Width in pixels.
    pub width: f64,
    /// Height in pixels.
    pub height: f64,
    /// Smallest x (degrees).
    pub x_lo: f64,
    /// Largest x (degrees).
    pub x_hi: f64,
    /// Smallest y.
    pub y_lo: f64,
    /// Largest y.
    pub y_hi: f64,
}

impl Axes {
    /// Pixel x of `x`.
    pub fn px(&self, x: f64) -> f64 {
        self.left + (x - self.x_lo) / (self.x_hi - self.x_lo) * self.width
    }

    /// Pixel y of `y`.
    pub fn py(&self, y: f64) -> f64 {
        self.top + self.height - (y - self.y_lo) / (self.y_hi - self.y_lo) * self.height
    }

    /// Pixel position of `(x, y)`.
    pub fn p(&self, x: f64, y: f64) -> (f64, f64) {
        (self.px(x), self.py(y))
    }

    /// Bottom pixel.
    pub fn bottom(&self) -> f64 {
        self.top + self.height
    }

    /// Right pixel.
    pub fn right(&self) -> f64 {
        self.left + self.width
    }

    /// Grid, frame, ticks and labels. `x_step` is the labelled degree step (minor ticks
    /// every `x_minor`); the y axis is in degrees too when `y_deg` is `Some((step,
    /// minor))`, else it gets 1-2-5 ticks.
    pub fn draw(
        &self,
        svg: &mut Svg,
        x_label: &str,
        y_label: &str,
        (x_step, x_minor): (f64, f64),
        y_deg: Option<(f64, f64)>,
    ) {
        svg.open("class=\"axes\"");
        // Grid.
        let mut grid = String::new();
        let mut x = self.x_lo;
        while x <= self.x_hi + 1e-9 {
            let p = self.px(x);
            let _ = write!(grid, "M{} {}V{}", n1(p), n1(self.top), n1(self.bottom()));
            x += x_step;
        }
        let (y_ticks, y_step) = match y_deg {
            Some((s, _)) => (ticks_from(self.y_lo, self.y_hi, s), s),
            None => {
                let (_, _, s) = nice_ticks(self.y_lo, self.y_hi, 6);
                (ticks_from(self.y_lo, self.y_hi, s), s)
            }
        };
        for &y in &y_ticks {
            let p = self.py(y);
            let _ = write!(grid, "M{} {}H{}", n1(self.left), n1(p), n1(self.right()));
        }
        svg.path(
            &grid,
            &format!(
                "stroke=\"{}\" stroke-width=\"1\" fill=\"none\"",
                colour::GRID
            ),
        );
        // Ticks.
        let mut ticks = String::new();
        let mut x = self.x_lo;
        while x <= self.x_hi + 1e-9 {
            let p = self.px(x);
            let major = ((x - self.x_lo) / x_step).round() * x_step + self.x_lo;
            let len = if (x - major).abs() < 1e-6 { 6.0 } else { 3.0 };
            let _ = write!(ticks, "M{} {}v{}", n1(p), n1(self.bottom()), n1(len));
            x += x_minor;
        }
        if let Some((_, minor)) = y_deg {
            for y in ticks_from(self.y_lo, self.y_hi, minor) {
                let len = if y_ticks.iter().any(|&t| (t - y).abs() < 1e-6) {
                    6.0
                } else {
                    3.0
                };
                let _ = write!(ticks, "M{} {}h{}", n1(self.left), n1(self.py(y)), n1(-len));
            }
        } else {
            for &y in &y_ticks {
                let _ = write!(ticks, "M{} {}h-6", n1(self.left), n1(self.py(y)));
            }
        }
        svg.path(
            &ticks,
            &format!(
                "stroke=\"{}\" stroke-width=\"1\" fill=\"none\"",
                colour::INK
            ),
        );
        svg.rect(
            self.left,
            self.top,
            self.width,
            self.height,
            &format!(
                "fill=\"none\" stroke=\"{}\" stroke-width=\"1\"",
                colour::INK
            ),
        );
        // Labels.
        let mut x = self.x_lo;
        while x <= self.x_hi + 1e-9 {
            svg.text(
                (self.px(x), self.bottom() + 20.0),
                &format!("{}°", tick_label(x, x_step)),
                "text-anchor=\"middle\" font-size=\"12\"",
            );
            x += x_step;
        }
        for &y in &y_ticks {
            let label = if y_deg.is_some() {
                format!("{}°", tick_label(y, y_step))
            } else {
                tick_label(y, y_step)
            };
            svg.text(
                (self.left - 9.0, self.py(y) + 4.0),
                &label,
                "text-anchor=\"end\" font-size=\"12\"",
            );
        }
        svg.text(
            (self.left + 0.5 * self.width, self.bottom() + 40.0),
            x_label,
            "text-anchor=\"middle\"",
        );
        let yl = (self.left - 52.0, self.top + 0.5 * self.height);
        svg.text(
            yl,
            y_label,
            &format!(
                "text-anchor=\"middle\" transform=\"rotate(-90 {} {})\"",
                n1(yl.0),
                n1(yl.1)
            ),
        );
        svg.close();
    }
}

/// Multiples of `step` in `[lo, hi]`.
pub fn ticks_from(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut k = (lo / step - 1e-9).ceil();
    while k * step <= hi + 1e-9 * step.abs().max(1.0) {
        out.push(k * step);
        k += 1.0;
        if out.len() > 1000 {
            break;
        }
    }
    out
}

/// How a legend entry is drawn.
#[derive(Clone, Copy, Debug)]
pub enum Key<'a> {
    /// A line in a colour, width and dash pattern (`""` for solid).
    Line(&'a str, f64, &'a str),
    /// A triangle marker, up (maximum) or down (minimum).
    Triangle(&'a str, bool),
    /// A shaded band with an opacity.
    Band(&'a str, f64),
    /// A filled shape with an outline.
    Fill(&'a str, &'a str),
    /// The center-of-mass symbol.
    Com,
    /// A dot, filled or open.
    Dot(&'a str, bool),
}

/// A legend row at `(x, y)` (baseline of the text), entries left to right, wrapping at
/// `max_x`; returns the y of the last row.
pub fn legend(svg: &mut Svg, x: f64, y: f64, max_x: f64, entries: &[(Key, &str)]) -> f64 {
    svg.open("class=\"legend\" font-size=\"12\"");
    let mut cx = x;
    let mut cy = y;
    for (key, label) in entries {
        let w = 26.0 + text_width(label, 12.0) + 18.0;
        if cx + w > max_x && cx > x {
            cx = x;
            cy += 20.0;
        }
        let mid = (cx + 10.0, cy - 4.0);
        match *key {
            Key::Line(c, width, dash) => {
                let dash = if dash.is_empty() {
                    String::new()
                } else {
                    format!(" stroke-dasharray=\"{dash}\"")
                };
                svg.line(
                    (cx, mid.1),
                    (cx + 20.0, mid.1),
                    &format!("stroke=\"{c}\" stroke-width=\"{width}\"{dash}"),
                );
            }
            Key::Triangle(c, up) => svg.path(&triangle_d(mid, 5.5, up), &format!("fill=\"{c}\"")),
            Key::Band(c, o) => svg.rect(
                cx,
                cy - 11.0,
                20.0,
                14.0,
                &format!("fill=\"{c}\" fill-opacity=\"{o}\""),
            ),
            Key::Fill(f, s) => svg.rect(
                cx,
                cy - 11.0,
                20.0,
                14.0,
                &format!("fill=\"{f}\" stroke=\"{s}\" stroke-width=\"1.2\""),
            ),
            Key::Com => com_symbol(svg, mid, 6.0, "com-key"),
            Key::Dot(c, filled) => svg.circle(
                mid,
                3.5,
                &if filled {
                    format!("fill=\"{c}\"")
                } else {
                    format!("fill=\"#ffffff\" stroke=\"{c}\" stroke-width=\"1.5\"")
                },
            ),
        }
        svg.text((cx + 26.0, cy), label, "");
        cx += w;
    }
    svg.close();
    cy
}

/// The center-of-mass symbol: a circle with two black quadrants (the engineers'
/// sign), radius `r`.
pub fn com_symbol(svg: &mut Svg, c: (f64, f64), r: f64, class: &str) {
    let (x, y) = c;
    svg.open(&format!("class=\"{class}\""));
    svg.circle(
        c,
        r,
        &format!(
            "fill=\"#ffffff\" stroke=\"{}\" stroke-width=\"1.3\"",
            colour::INK
        ),
    );
    let d = format!(
        "M{x0} {y0}H{x1}A{r} {r} 0 0 0 {x0} {y2}ZM{x0} {y0}H{x3}A{r} {r} 0 0 0 {x0} {y4}Z",
        x0 = n1(x),
        y0 = n1(y),
        x1 = n1(x + r),
        y2 = n1(y - r),
        x3 = n1(x - r),
        y4 = n1(y + r),
        r = n1(r)
    );
    svg.path(&d, &format!("fill=\"{}\"", colour::INK));
    svg.close();
}

/// Placed text boxes, so that labels do not overlap each other nor the lines drawn.
#[derive(Default)]
pub struct Labels {
    boxes: Vec<[f64; 4]>,
    segments: Vec<[(f64, f64); 2]>,
    /// Labels must stay inside this rectangle `[x0, y0, x1, y1]`, when set.
    pub bounds: Option<[f64; 4]>,
}

/// Whether the segment `a b` meets the rectangle `r = [x0, y0, x1, y1]` (Liang–Barsky).
fn segment_meets(a: (f64, f64), b: (f64, f64), r: [f64; 4]) -> bool {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    for (p, q) in [
        (-dx, a.0 - r[0]),
        (dx, r[2] - a.0),
        (-dy, a.1 - r[1]),
        (dy, r[3] - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

/// Where a label goes: its point and how it is anchored there.
pub type Spot = ((f64, f64), Anchor);

/// How a label is anchored at its point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// Text starts at the point.
    Start,
    /// Text is centred on the point.
    Middle,
    /// Text ends at the point.
    End,
}

impl Anchor {
    /// The SVG attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

impl Labels {
    /// Labels kept inside `bounds`.
    pub fn within(bounds: [f64; 4]) -> Labels {
        Labels {
            bounds: Some(bounds),
            ..Labels::default()
        }
    }

    /// Marks a rectangle as taken (a legend, a marker).
    pub fn block(&mut self, b: [f64; 4]) {
        self.boxes.push(b);
    }

    /// Marks the segments of a polyline as taken (a chord, a jaw, an outline).
    pub fn block_line(&mut self, pts: &[(f64, f64)], closed: bool) {
        for w in pts.windows(2) {
            self.segments.push([w[0], w[1]]);
        }
        if closed && pts.len() > 2 {
            self.segments.push([pts[pts.len() - 1], pts[0]]);
        }
    }

    fn bbox(p: (f64, f64), anchor: Anchor, text: &str, size: f64) -> [f64; 4] {
        let w = text_width(text, size);
        let x0 = match anchor {
            Anchor::Start => p.0,
            Anchor::Middle => p.0 - 0.5 * w,
            Anchor::End => p.0 - w,
        };
        [x0 - 1.0, p.1 - 0.8 * size, x0 + w + 1.0, p.1 + 0.25 * size]
    }

    /// Places a 12 px label in `colour` at the best of `candidates` (see
    /// [`Labels::place`]) and writes it; leaves it out where no candidate fits.
    pub fn place_text(
        &mut self,
        svg: &mut Svg,
        candidates: &[((f64, f64), Anchor)],
        text: &str,
        colour: &str,
    ) {
        if let Some((p, an)) = self.place(candidates, text, 12.0) {
            svg.text(
                p,
                text,
                &format!(
                    "font-size=\"12\" fill=\"{colour}\" text-anchor=\"{}\"",
                    an.name()
                ),
            );
        }
    }

    /// The first candidate where `text` fits without overlapping a placed label or a
    /// blocked line, which is then taken; failing that, the one that overlaps no label
    /// and crosses the fewest lines; `None` when every candidate overlaps a label or
    /// leaves the bounds.
    pub fn place(
        &mut self,
        candidates: &[((f64, f64), Anchor)],
        text: &str,
        size: f64,
    ) -> Option<((f64, f64), Anchor)> {
        let mut best: Option<(usize, [f64; 4], Spot)> = None;
        for &(p, a) in candidates {
            let b = Labels::bbox(p, a, text, size);
            if let Some(r) = self.bounds {
                if b[0] < r[0] || b[1] < r[1] || b[2] > r[2] || b[3] > r[3] {
                    continue;
                }
            }
            let free = self
                .boxes
                .iter()
                .all(|o| b[2] <= o[0] || o[2] <= b[0] || b[3] <= o[1] || o[3] <= b[1]);
            if !free {
                continue;
            }
            let crossings = self
                .segments
                .iter()
                .filter(|s| segment_meets(s[0], s[1], b))
                .count();
            if crossings == 0 {
                self.boxes.push(b);
                return Some((p, a));
            }
            if best.is_none_or(|(c, _, _)| crossings < c) {
                best = Some((crossings, b, (p, a)));
            }
        }
        let (_, b, at) = best?;
        self.boxes.push(b);
        Some(at)
    }
}

/// Splits text into lines of at most `width` characters, at spaces.
pub fn wrap_text(s: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut cur = String::new();
    for word in s.split_whitespace() {
        if !cur.is_empty() && cur.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut cur));
        }
        if !cur.is_empty() {
            cur.push(' ');
        }
        cur.push_str(word);
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(n1(3.0), "3");
        assert_eq!(n1(-0.04), "0");
        assert_eq!(n1(2.25), "2.2");
        assert_eq!(num(0.125, 2), "0.12");
        assert_eq!(tick_label(0.5, 0.5), "0.5");
        assert_eq!(tick_label(2.0, 0.25), "2.00");
        assert_eq!(tick_label(30.0, 30.0), "30");
    }

    #[test]
    fn simplification_keeps_corners_and_drops_collinear_points() {
        let mut pts: Vec<(f64, f64)> = (0..=100).map(|i| (i as f64, 0.0)).collect();
        pts.extend((1..=100).map(|i| (100.0, i as f64)));
        let s = simplify(&pts, 0.25);
        assert_eq!(s, vec![(0.0, 0.0), (100.0, 0.0), (100.0, 100.0)]);
        let circle: Vec<(f64, f64)> = (0..10_000)
            .map(|i| {
                let t = i as f64 / 10_000.0 * std::f64::consts::TAU;
                (200.0 * t.cos(), 200.0 * t.sin())
            })
            .collect();
        let s = simplify_closed(&circle, 0.25);
        assert!(s.len() < 200 && s.len() > 20, "{}", s.len());
    }

    #[test]
    fn frames_keep_equal_scales() {
        let f = Frame::fit(
            Point::new(0.0, 0.0),
            Point::new(4.0, 1.0),
            (0.0, 0.0, 400.0, 400.0),
        );
        assert_eq!(f.scale, 100.0);
        assert_eq!(f.px(Point::new(0.0, 0.0)), (0.0, 250.0));
        assert_eq!(f.px(Point::new(4.0, 1.0)), (400.0, 150.0));
    }
}
