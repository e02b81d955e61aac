//! The SVG writer, the colour scheme and the formatting of numbers and text that every
//! picture uses.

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

    /// The picture's heading, top left.
    pub fn heading(&mut self, title: &str) {
        self.text((20.0, 26.0), title, "font-size=\"16\" font-weight=\"bold\"");
    }

    /// A note in small muted type at `p`.
    pub fn note(&mut self, p: (f64, f64), s: &str) {
        self.text(
            p,
            s,
            &format!("font-size=\"12\" fill=\"{}\"", colour::MUTED),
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
