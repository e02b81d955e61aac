//! Plot axes in degrees or lengths, with nice ticks, and legends.

use crate::report::plot::writer::{colour, com_symbol, n1, text_width, triangle_d, Svg};
use std::fmt::Write;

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
