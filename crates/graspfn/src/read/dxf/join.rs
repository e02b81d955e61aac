//! A DXF drawing's entities joined end to end into closed loops.
//!
//! A DXF file states no connectivity: an outline is entities whose ends meet. Ends meet
//! where they lie within the join tolerance ([`JoinTolerance`]) of each other, and each
//! end may meet exactly one other (a third end there makes the outline branch, which is
//! refused). The entities whose ends meet in a cycle are a loop; the gaps at its joints
//! (CAD exports close their loops only to `1e-7`–`1e-4` of a unit) are closed by moving
//! the end control point of a segment or Bézier piece onto the next start, a change of
//! the curve within the tolerance, or, between two circular arcs, which cannot move an
//! end, by a short segment across the gap. The loop handed to validation then meets to
//! rounding. Entities that make no cycle (a centre line, a lone arc, an open polyline)
//! are strays: they bound nothing and are not read.

use super::entity::Piece;
use crate::curve::arc::{Arc, CircularArc};
use crate::error::PartError;
use crate::geom::{bounding_box, Point};
use crate::read::drawing::{Curve, JoinTolerance, Outline};
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};

/// A gap closed at a joint of a loop.
#[derive(Clone, Debug)]
pub struct Gap {
    /// Its width, in the drawing's coordinates.
    pub len: f64,
    /// Where it is.
    pub at: Point,
    /// The arcs on either side (`SPLINE 2A piece 3 and SPLINE 2B piece 0`).
    pub between: String,
}

/// Entities joined into a chain that does not close.
#[derive(Clone, Debug)]
pub struct Stray {
    /// The entities, in order along the chain.
    pub names: Vec<String>,
    /// The chain's free ends.
    pub ends: (Point, Point),
    /// How far the nearest other free end is from one of its own (its other free end
    /// included), in the drawing's coordinates; infinite when there is none.
    pub nearest: f64,
}

impl Stray {
    /// The chain for messages: `LINE 1F, open between (0, 6) and (0, 0)`.
    pub fn describe(&self) -> String {
        let what = if self.names.len() == 1 {
            self.names[0].clone()
        } else {
            format!("the chain of {}", list(&self.names))
        };
        format!(
            "{what}, open between {} and {}",
            show_point(self.ends.0),
            show_point(self.ends.1)
        )
    }
}

/// A point for messages, to nine significant digits (`(43.3014002, 25)`, not
/// `(43.30140018922194, 24.999999999999996)`).
pub fn show_point(p: Point) -> String {
    let short = |x: f64| {
        let r: f64 = format!("{x:.8e}").parse().unwrap_or(x);
        if r == 0.0 {
            0.0
        } else {
            r
        }
    };
    format!("({}, {})", short(p.x), short(p.y))
}

/// The loops and strays of a drawing, and the gaps closed.
pub struct Joined {
    /// The closed loops.
    pub outlines: Vec<Outline>,
    /// The chains that do not close.
    pub strays: Vec<Stray>,
    /// How many gaps wider than rounding were closed.
    pub gaps: usize,
    /// The widest of them.
    pub widest: Option<Gap>,
}

/// The bounding box of the pieces (judged on a few points of each arc).
pub fn extent(pieces: &[Piece]) -> (Point, Point) {
    bounding_box(
        pieces
            .iter()
            .flat_map(|p| p.curves.iter().flat_map(|c| c.arc.sample(4))),
    )
}

fn list(names: &[String]) -> String {
    if names.len() <= 3 {
        names.join(", ")
    } else {
        format!("{}, {} and {} more", names[0], names[1], names.len() - 2)
    }
}

/// No mate: a free end.
const FREE: usize = usize::MAX;

/// Joins the pieces into loops with the tolerance `tol`.
pub fn join(pieces: Vec<Piece>, tol: &JoinTolerance) -> Result<Joined, PartError> {
    let mut joined = Joined {
        outlines: Vec::new(),
        strays: Vec::new(),
        gaps: 0,
        widest: None,
    };
    let mut open: Vec<Piece> = Vec::new();
    for p in pieces {
        if p.closed {
            joined.outlines.push(Outline::new(p.name, p.curves));
        } else {
            open.push(p);
        }
    }
    if open.is_empty() {
        return Ok(joined);
    }
    let mate = mates(&open, tol)?;
    let ends: Vec<Point> = open.iter().flat_map(|p| [p.start(), p.end()]).collect();
    let free: Vec<usize> = (0..ends.len()).filter(|&i| mate[i] == FREE).collect();
    let mut used = vec![false; open.len()];
    let mut slots: Vec<Option<Piece>> = open.into_iter().map(Some).collect();
    for first in 0..slots.len() {
        if used[first] {
            continue;
        }
        used[first] = true;
        // Forward from the first piece's end; (piece, reversed) in order.
        let mut chain = vec![(first, false)];
        let closed = walk(2 * first + 1, first, &mate, &mut used, &mut chain);
        if !closed {
            let mut back = Vec::new();
            walk(2 * first, first, &mate, &mut used, &mut back);
            // Walking back from the start meets the pieces before it, each run the
            // other way round.
            back.reverse();
            for b in &mut back {
                b.1 = !b.1;
            }
            back.extend(chain);
            chain = back;
        }
        let pieces: Vec<(Piece, bool)> = chain
            .iter()
            .map(|&(j, r)| (slots[j].take().expect("each piece once"), r))
            .collect();
        if closed {
            let outline = close(pieces, tol, &mut joined);
            joined.outlines.push(outline);
        } else {
            let (s, e) = (chain[0], chain[chain.len() - 1]);
            let start = 2 * s.0 + usize::from(s.1);
            let end = 2 * e.0 + usize::from(!e.1);
            let nearest = [start, end]
                .iter()
                .flat_map(|&i| {
                    let ends = &ends;
                    free.iter()
                        .filter(move |&&j| j != i)
                        .map(move |&j| (ends[j] - ends[i]).hypot())
                })
                .fold(f64::INFINITY, f64::min);
            joined.strays.push(Stray {
                names: pieces.into_iter().map(|(p, _)| p.name).collect(),
                ends: (ends[start], ends[end]),
                nearest,
            });
        }
    }
    Ok(joined)
}

/// Follows the mates from the end `at` (leaving that piece), pushing `(piece,
/// reversed)` for each piece met; true where it comes back to `first`.
fn walk(
    mut at: usize,
    first: usize,
    mate: &[usize],
    used: &mut [bool],
    chain: &mut Vec<(usize, bool)>,
) -> bool {
    loop {
        let m = mate[at];
        if m == FREE {
            return false;
        }
        let (j, at_start) = (m / 2, m % 2 == 0);
        if j == first {
            return true;
        }
        // Each end has at most one mate, and mates are mutual, so a piece is met once.
        used[j] = true;
        chain.push((j, !at_start));
        at = if at_start { 2 * j + 1 } else { 2 * j };
    }
}

/// Each end's mate, the one other end within the tolerance (`2i` is piece `i`'s start,
/// `2i + 1` its end), or [`FREE`]; an end that meets more than one is refused.
fn mates(open: &[Piece], tol: &JoinTolerance) -> Result<Vec<usize>, PartError> {
    let ends: Vec<Point> = open.iter().flat_map(|p| [p.start(), p.end()]).collect();
    let t = tol.tol;
    // A grid of cells of the tolerance: the ends within it of a point are in the 3 × 3
    // cells round it.
    let cell = |p: Point| ((p.x / t).floor() as i64, (p.y / t).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, &p) in ends.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(i);
    }
    let mut mate = vec![FREE; ends.len()];
    for (i, &p) in ends.iter().enumerate() {
        let (cx, cy) = cell(p);
        let mut found: Vec<(f64, usize)> = Vec::new();
        for dx in -1..=1 {
            for dy in -1..=1 {
                for &j in grid.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    let d = (ends[j] - p).hypot();
                    if j != i && d <= t {
                        found.push((d, j));
                    }
                }
            }
        }
        match found.len() {
            0 => {}
            1 => mate[i] = found[0].1,
            _ => {
                found.sort_by(|a, b| a.0.total_cmp(&b.0));
                let names: Vec<&str> = found
                    .iter()
                    .map(|&(_, j)| open[j / 2].name.as_str())
                    .collect();
                let (d0, d1) = (found[0].0, found[1].0);
                let hint = if d1 > d0 && d1 > tol.rounding {
                    format!(
                        "; they are {} and {} away: a --join-tolerance below {} joins only the nearest",
                        tol.show(d0),
                        tol.show(d1),
                        tol.show(d1)
                    )
                } else {
                    String::new()
                };
                return Err(PartError::new(
                    &open[i / 2].name,
                    format!(
                        "at {} it meets {} other ends, of {}: an outline may not branch (duplicate or overlapping entities?){hint}",
                        show_point(p),
                        found.len(),
                        names.join(", ")
                    ),
                ));
            }
        }
    }
    Ok(mate)
}

/// Whether an arc's end can move onto a point a little away by moving one control point.
fn movable(a: &Arc) -> bool {
    !matches!(a, Arc::Circular(_))
}

/// Moves the end of a circular arc along its circle to the angle of `p`, where the end
/// moves by no more than `gap` (the chord `2r·|sin(δ/2)|`) and the arc keeps its
/// direction (else leaves it, and the caller bridges the gap with a segment). It
/// accepted a turn of twice the gap along the arc, and a sweep that changed sign, which
/// doubled a short arc back on itself (found in review).
fn turn_end_toward(c: &mut CircularArc, p: Point, gap: f64) {
    let end = c.start + c.sweep;
    let delta = ((p - c.center).atan2() - end + PI).rem_euclid(TAU) - PI;
    let chord = 2.0 * c.radius * (0.5 * delta).sin().abs();
    let swept = c.sweep + delta;
    if chord <= gap && swept != 0.0 && swept.signum() == c.sweep.signum() && swept.abs() <= TAU {
        c.sweep = swept;
    }
}

/// The loop of the pieces in order (each reversed where flagged), its joints snapped
/// shut; the gaps wider than rounding are counted in `joined`.
fn close(pieces: Vec<(Piece, bool)>, tol: &JoinTolerance, joined: &mut Joined) -> Outline {
    let mut names = Vec::new();
    let mut curves: Vec<Curve> = Vec::new();
    for (p, reversed) in pieces {
        names.push(p.name);
        let mut cs = p.curves;
        if reversed {
            cs.reverse();
            for c in &mut cs {
                c.arc = c.arc.reversed();
            }
        }
        curves.extend(cs);
    }
    let mut out: Vec<Curve> = Vec::with_capacity(curves.len() + 1);
    let n = curves.len();
    for k in 0..n {
        let next = (k + 1) % n;
        let (e, s) = (curves[k].arc.end(), curves[next].arc.start());
        let gap = (e - s).hypot();
        let mut bridge = None;
        if gap > 0.0 {
            if movable(&curves[k].arc) {
                curves[k].arc.snap_end(s);
            } else if movable(&curves[next].arc) {
                curves[next].arc.snap_start(e);
                if next == 0 {
                    // The first arc was already passed on: move it there.
                    out[0].arc.snap_start(e);
                }
            } else {
                // Two circular arcs: the first turns along its circle to the angle of the
                // next start (a change within the gap), and a short segment bridges
                // what is left across the circles. A bridge straight across a gap
                // along the tangent would double back over the arcs.
                if let Arc::Circular(c) = &mut curves[k].arc {
                    turn_end_toward(c, s, gap);
                }
                let e = curves[k].arc.end();
                if (e - s).hypot() > tol.rounding {
                    bridge = Some(Curve {
                        arc: Arc::Segment { from: e, to: s },
                        place: format!(
                            "the joint of {} and {}",
                            curves[k].place, curves[next].place
                        ),
                    });
                }
            }
        }
        if gap > tol.rounding {
            joined.gaps += 1;
            if joined.widest.as_ref().is_none_or(|w| gap > w.len) {
                joined.widest = Some(Gap {
                    len: gap,
                    at: e.midpoint(s),
                    between: format!("{} and {}", curves[k].place, curves[next].place),
                });
            }
        }
        out.push(curves[k].clone());
        out.extend(bridge);
    }
    let name = if names.len() == 1 {
        names.remove(0)
    } else {
        format!("the loop of {}", list(&names))
    };
    Outline::new(name, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_arc_end_turns_by_no_more_than_the_gap_and_never_back() {
        let arc = CircularArc {
            center: Point::new(0.0, 0.0),
            radius: 1.0,
            start: 0.0,
            sweep: 0.1,
        };
        let at = |t: f64| Point::new(t.cos(), t.sin());
        // A chord of 0.05 is more than a gap of 0.03: left as it is.
        let mut c = arc;
        turn_end_toward(&mut c, at(0.15), 0.03);
        assert_eq!(c, arc);
        // Within the gap: turned onto the point.
        let mut c = arc;
        turn_end_toward(&mut c, at(0.12), 0.03);
        assert!((c.sweep - 0.12).abs() < 1e-12);
        // A turn that would reverse the arc: left, however wide the gap.
        let mut c = arc;
        turn_end_toward(&mut c, at(-0.05), 1.0);
        assert_eq!(c, arc);
    }
}
