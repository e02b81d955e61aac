//! Placement of labels so that they overlap neither each other nor the marks they name.

use crate::report::plot::writer::{text_width, Svg};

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
