//! What every reader gives and takes: the reader's options, the loops it read with the
//! names of their places in the file, and the part and warnings it returns.

use crate::curve::arc::Arc;
use crate::error::PartError;
use crate::geom::Point;
use crate::part::{LoopInput, Part};

/// Choices that a file cannot make for itself (the command line's `--element`,
/// `--layer` and `--units`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadOptions {
    /// SVG: the `id` of the element whose outline is the part (else the closed outline
    /// of largest area).
    pub element: Option<String>,
    /// DXF: the layer whose entities make the part (else every layer).
    pub layer: Option<String>,
    /// The unit of length of the part: where the file says how long its unit is (an SVG's
    /// `width`/`height` with the `viewBox`, a DXF's `$INSUNITS`, a JSON file's `units`
    /// naming a known unit), coordinates are converted to this unit; where it does not,
    /// the coordinates are taken to be in it.
    pub units: Option<String>,
    /// SVG and DXF: how far apart the ends of two pieces may be and still be joined into
    /// one outline, a length in the part's units (those of the coordinates graspfn
    /// reports); by default [`JOIN_DRAWING_REL`](crate::tolerance::JOIN_DRAWING_REL) of
    /// the drawing's size.
    pub join_tolerance: Option<f64>,
}

/// A part as read, with what the reader has to tell about it.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The validated part.
    pub part: Part,
    /// Things the user should know (outlines not read, elements ignored, …), for people.
    pub warnings: Vec<String>,
    /// How the file names the part's arcs (for errors found later, in the analysis).
    pub places: Places,
}

impl Loaded {
    /// An error about the part in the file's own terms: `boundary arc 3` becomes
    /// `path#outline command 3 (C)` for an SVG drawing, `LINE 2A` for a DXF drawing.
    pub fn rename(&self, e: PartError) -> PartError {
        self.places.rename(e)
    }
}

/// The names that a drawing gives to the arcs of a part's loops (the outline first, then
/// the holes), to turn the part's own places (`boundary arc 3`, `holes[0]`) into the
/// file's. Empty for JSON, whose places are the part's.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Places {
    loops: Vec<LoopPlaces>,
}

/// The names of one loop: the whole, and each arc.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LoopPlaces {
    /// The loop as a whole (`path#outline`, `LWPOLYLINE 2A`, `chain of LINE 1F, ARC 20`).
    pub whole: String,
    /// Each arc, in the order given to [`Part::new`].
    pub arcs: Vec<String>,
}

impl Places {
    /// Places for the given loops (outline first).
    pub fn new(loops: Vec<LoopPlaces>) -> Self {
        Places { loops }
    }

    /// The error with the part's places replaced by the file's.
    pub fn rename(&self, e: PartError) -> PartError {
        if self.loops.is_empty() {
            return e;
        }
        let (place, own) = self.rename_place(&e.place);
        let message = self.rename_text(&e.message, own);
        PartError { place, message }
    }

    fn whole(&self, l: usize) -> Option<&str> {
        self.loops.get(l).map(|x| x.whole.as_str())
    }

    fn arc(&self, l: usize, i: usize) -> Option<&str> {
        self.loops
            .get(l)
            .and_then(|x| x.arcs.get(i))
            .map(String::as_str)
    }

    /// A part's place (`boundary`, `boundary arc 3`, `holes[1] arc 0`, …) in the file's
    /// terms, and the loop it is in.
    fn rename_place(&self, place: &str) -> (String, Option<usize>) {
        let (l, rest) = if let Some(r) = place.strip_prefix("boundary") {
            (0, r)
        } else if let Some((k, r)) = strip_hole(place) {
            (k + 1, r)
        } else {
            return (self.rename_text(place, None), None);
        };
        if rest.is_empty() {
            if let Some(w) = self.whole(l) {
                return (w.to_string(), Some(l));
            }
        }
        if let Some((i, r)) = strip_arc(rest.strip_prefix(' ').unwrap_or("")) {
            if let Some(a) = self.arc(l, i) {
                return (format!("{a}{r}"), Some(l));
            }
        }
        (place.to_string(), Some(l))
    }

    /// The file's name for the loop reference at the start of `rest` (`boundary arc N`,
    /// `holes[k] arc N`, `holes[k]`, or a bare `arc N` of the loop `own`), and what
    /// follows it.
    fn rename_at<'s>(&self, rest: &'s str, own: Option<usize>) -> Option<(&str, &'s str)> {
        let arc_of = |l: usize, r: &'s str| {
            let (n, after) = digits(r)?;
            Some((self.arc(l, n)?, after))
        };
        if let Some(x) = rest
            .strip_prefix("boundary arc ")
            .and_then(|r| arc_of(0, r))
        {
            return Some(x);
        }
        if let Some((k, r)) = strip_hole(rest) {
            if let Some(x) = r.strip_prefix(" arc ").and_then(|r| arc_of(k + 1, r)) {
                return Some(x);
            }
            if let Some(w) = self.whole(k + 1) {
                return Some((w, r));
            }
        }
        arc_of(own?, rest.strip_prefix("arc ")?)
    }

    /// Replaces `boundary arc N`, `holes[k] arc N`, `holes[k]` and a bare `arc N` (of
    /// the loop `own`) in a message.
    fn rename_text(&self, s: &str, own: Option<usize>) -> String {
        let mut out = String::with_capacity(s.len());
        let mut i = 0;
        while i < s.len() {
            let rest = &s[i..];
            let at_word = i == 0
                || !s[..i]
                    .chars()
                    .next_back()
                    .is_some_and(|c| c.is_alphanumeric() || c == '_');
            if at_word {
                if let Some((name, r)) = self.rename_at(rest, own) {
                    out.push_str(name);
                    i = s.len() - r.len();
                    continue;
                }
            }
            let c = rest.chars().next().unwrap_or(' ');
            out.push(c);
            i += c.len_utf8();
        }
        out
    }
}

fn digits(s: &str) -> Option<(usize, &str)> {
    let end = s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len());
    if end == 0 {
        return None;
    }
    Some((s[..end].parse().ok()?, &s[end..]))
}

fn strip_hole(s: &str) -> Option<(usize, &str)> {
    let (k, r) = digits(s.strip_prefix("holes[")?)?;
    Some((k, r.strip_prefix(']')?))
}

fn strip_arc(s: &str) -> Option<(usize, &str)> {
    digits(s.strip_prefix("arc ")?)
}

/// A part before validation: what a reader found in the file.
#[derive(Clone, Debug, PartialEq)]
pub struct PartInput {
    /// The part's name.
    pub name: String,
    /// The unit of length, if the file names one.
    pub units: Option<String>,
    /// The outline.
    pub outline: LoopInput,
    /// The holes.
    pub holes: Vec<LoopInput>,
    /// The center of mass, if the file gives it.
    pub center_of_mass: Option<Point>,
}

impl PartInput {
    /// Validates the part.
    pub fn build(self) -> Result<Part, PartError> {
        Part::new(
            self.name,
            self.units,
            self.outline,
            self.holes,
            self.center_of_mass,
        )
    }

    /// Every length multiplied by `s > 0` (weights and angles unchanged).
    pub fn scaled(mut self, s: f64) -> Self {
        if s == 1.0 {
            return self;
        }
        let scale_loop = |l: &mut LoopInput| match l {
            LoopInput::Polygon(p) => p.iter_mut().for_each(|q| *q = scale_point(*q, s)),
            LoopInput::Arcs(a) => a.iter_mut().for_each(|x| *x = scale_arc(x, s)),
        };
        scale_loop(&mut self.outline);
        self.holes.iter_mut().for_each(scale_loop);
        self.center_of_mass = self.center_of_mass.map(|c| scale_point(c, s));
        self
    }
}

fn scale_point(p: Point, s: f64) -> Point {
    Point::new(p.x * s, p.y * s)
}

fn scale_arc(a: &Arc, s: f64) -> Arc {
    match a {
        Arc::Segment { from, to } => Arc::Segment {
            from: scale_point(*from, s),
            to: scale_point(*to, s),
        },
        Arc::Bezier(b) => {
            let mut b = b.clone();
            for c in &mut b.ctrl {
                c[0] *= s;
                c[1] *= s;
            }
            Arc::Bezier(b)
        }
        Arc::Circular(c) => {
            let mut c = *c;
            c.center = scale_point(c.center, s);
            c.radius *= s;
            Arc::Circular(c)
        }
    }
}
