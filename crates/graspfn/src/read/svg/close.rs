//! Which subpaths are outlines, as a renderer draws them: a subpath closed by `Z` (or a
//! closed shape) is one; so is one whose ends miss each other by no more than the join
//! tolerance (its ends snapped together, as a CAD export means them); so is an open
//! subpath of a filled element, which SVG fills as if closed by a straight line
//! ("Painting: fill"), and graspfn closes by that line. The others bound nothing and
//! are set aside, with a word on `--join-tolerance` where their ends nearly meet.

use crate::curve::arc::Arc;
use crate::geom::{bounding_box, polygon_area, Point};
use crate::read::drawing::{closes_at, is_degenerate, list_at_most, Curve, JoinTolerance};
use crate::tolerance::AREA_REL;

/// An open subpath whose ends are within this much of the drawing's size is taken to be
/// meant closed, and its message suggests `--join-tolerance`.
const NEARLY_CLOSED_REL: f64 = 1e-2;

/// A subpath of a drawn element, in the part's frame.
#[derive(Clone, Debug)]
pub struct Drawn {
    /// Its name (`path#p`, `path#p subpath 2`, `path at 3:5`).
    pub name: String,
    /// Its pieces, none of them a single point.
    pub curves: Vec<Curve>,
    /// Whether the file closed it (`Z`, or a closed shape).
    pub closed: bool,
    /// Whether its element is filled (`fill` is not `none`).
    pub filled: bool,
    /// Whether it is a `line` element (filled or not, it bounds nothing).
    pub line: bool,
}

/// What closing a drawing's subpaths did, for its warnings.
#[derive(Clone, Debug, Default)]
pub struct Closures {
    /// Snapped within the join tolerance: name and gap (file units).
    pub snapped: Vec<(String, f64)>,
    /// Filled and open, closed by a straight line: name and gap.
    pub filled: Vec<(String, f64)>,
    /// Not outlines: the description of each.
    pub open: Vec<String>,
}

/// The area of a chain of curves closed by the line from its end to its start, of
/// sampled points: enough to tell a chain that bounds nothing (a line drawn there and
/// back) from one that bounds something.
fn sampled_area(curves: &[Curve]) -> (f64, f64) {
    let pts: Vec<Point> = curves.iter().flat_map(|c| c.arc.sample(16)).collect();
    let (lo, hi) = bounding_box(pts.iter().copied());
    (polygon_area(&pts).abs(), (hi - lo).hypot())
}

/// Moves the end of the chain onto its start: the last piece's end point, or, where
/// the last piece is a circular arc (exact, so not to be bent), a segment across.
fn snap(curves: &mut Vec<Curve>) {
    let start = curves[0].arc.start();
    let last = curves.len() - 1;
    let end = curves[last].arc.end();
    if let Arc::Circular(_) = curves[last].arc {
        let place = curves[last].place.clone();
        curves.push(Curve {
            arc: Arc::Segment {
                from: end,
                to: start,
            },
            place,
        });
        return;
    }
    curves[last].arc.snap_end(start);
    if curves.len() > 1 && is_degenerate(&curves[last].arc) {
        curves.pop();
    }
}

/// A gap relative to the drawing's size, for messages.
fn relative(gap: f64, j: &JoinTolerance) -> String {
    format!("{:.1e}", gap / j.size)
}

impl Closures {
    /// The curves of a subpath that is an outline, else `None` (and the subpath is
    /// named among the open ones).
    pub fn close(&mut self, mut d: Drawn, j: &JoinTolerance) -> Option<Vec<Curve>> {
        if d.closed {
            return Some(d.curves);
        }
        let (s, e) = (
            d.curves[0].arc.start(),
            d.curves[d.curves.len() - 1].arc.end(),
        );
        // Ends that meet to rounding: the part's own join takes them, as before.
        if closes_at(&d.curves, s, e) {
            return Some(d.curves);
        }
        let gap = (s - e).hypot();
        if d.line {
            self.open.push(format!("{} (a line)", d.name));
            return None;
        }
        if gap <= j.tol {
            snap(&mut d.curves);
            self.snapped.push((d.name, gap));
            return Some(d.curves);
        }
        if d.filled {
            let place = format!("{} closing line (filled, no Z)", d.name);
            d.curves.push(Curve {
                arc: Arc::Segment { from: e, to: s },
                place,
            });
            let (area, size) = sampled_area(&d.curves);
            if area > AREA_REL * size * size {
                self.filled.push((d.name, gap));
                return Some(d.curves);
            }
        }
        let mut what = format!("{}, whose ends are {:.6e} apart", d.name, gap * j.scale);
        if gap <= NEARLY_CLOSED_REL * j.size {
            what.push_str(&format!(
                " (more than the join tolerance, {}: --join-tolerance {} would join them)",
                j.show(j.tol),
                j.suggest(gap)
            ));
        }
        self.open.push(what);
        None
    }

    /// The warnings: ends joined, fills closed, subpaths not read (`None` for the last
    /// where no outline at all was found: the error says it).
    pub fn warnings(&self, j: &JoinTolerance, any_outline: bool) -> Vec<String> {
        let mut w = Vec::new();
        let largest = |v: &[(String, f64)]| v.iter().map(|x| x.1).fold(0.0, f64::max);
        if !self.snapped.is_empty() {
            let names: Vec<&str> = self.snapped.iter().map(|x| x.0.as_str()).collect();
            let g = largest(&self.snapped);
            w.push(format!(
                "joined the ends of {} subpath{} that missed each other by up to {} ({} of the drawing's size; the join tolerance is {}): {}",
                names.len(),
                if names.len() == 1 { "" } else { "s" },
                j.show(g),
                relative(g, j),
                j.show(j.tol),
                list_at_most(&names, 5, ", ")
            ));
        }
        if !self.filled.is_empty() {
            let each: Vec<String> = self
                .filled
                .iter()
                .map(|(n, g)| {
                    format!(
                        "{n}, a gap of {} ({} of the drawing's size)",
                        j.show(*g),
                        relative(*g, j)
                    )
                })
                .collect();
            let each: Vec<&str> = each.iter().map(String::as_str).collect();
            w.push(format!(
                "filled but open (no Z), so closed by a straight line from the end to the start, as it is filled: {}",
                list_at_most(&each, 5, "; ")
            ));
        }
        if any_outline && !self.open.is_empty() {
            let open: Vec<&str> = self.open.iter().map(String::as_str).collect();
            w.push(format!(
                "open subpaths and lines bound nothing, so are not read: {}",
                list_at_most(&open, 5, "; ")
            ));
        }
        w
    }
}
